/* Artificial viscosity (von Neumann & Richtmyer 1950, with the linear term
 * of Landshoff 1955; Benson 1992 sec. 3.6), made monotonic by the
 * Christensen (1990) limiter as in Caramana, Shashkov & Whalen, J. Comput.
 * Phys. 144 (1998) 70: per direction, with du the velocity jump across the
 * cell (face averages) in compression,
 *   q_d = rho_m (1 - psi) (q_quad du^2 + q_lin c |du|),
 *   psi = max(0, min((r_l + r_r) / 2, 2 r_l, 2 r_r, 1)),
 * r_l, r_r the neighbours' jumps over this one. A linear velocity field
 * (smooth compression, e.g. the converging flow of Noh's problem) gets no
 * q; a shock does. A mixed cell whose void will not close in a step
 * compresses void, not material, and gets no q (void closure, DESIGN §8).
 * With strength the linear term scales with the longitudinal sound speed
 * sqrt(c^2 + 4 G / (3 rho)), the speed of the waves it damps (without it
 * the elastic precursor rings past the HEL by 3%). */
#include <math.h>

#include "hotspot/minmax.h"
#include "hotspot/solver.h"
#include "hotspot/wide.h"

static inline double limiter(double left, double centre, double right)
{
    const double rl = left / centre, rr = right / centre;
    return hs_max(0.0, hs_min(hs_min(0.5 * (rl + rr), 2.0 * rl), hs_min(2.0 * rr, 1.0)));
}

/* q of one row of n cells (k: its first cell; the node arrays offset to
 * its first node, sn: a row of nodes). Every cell is computed as if it
 * were compressed material in both directions and the terms that do not
 * apply dropped by selects (their divisions and square roots are not
 * kept), so that the loop vectorises; the neighbours' jumps read the ghost
 * nodes at the row's ends, as the per-cell form did. The arrays as
 * restrict parameters, ivdep for the row stride. */
__attribute__((always_inline)) static inline void
viscosity_row(long n, ptrdiff_t sn, double dx, double dt, double shear, double q_quad, double q_lin,
              double *restrict q, const double *restrict rho, const double *restrict vf,
              const double *restrict c_s, const double *restrict u, const double *restrict v)
{
#pragma GCC ivdep
    for (long i = 0; i < n; ++i) {
        /* the velocity jumps across cells i - 1, i, i + 1 along x (face
         * averages of u) and across rows j - 1, j, j + 1 along y (of v) */
        const double du_l = 0.5 * ((u[i] + u[i + sn]) - (u[i - 1] + u[i - 1 + sn]));
        const double du = 0.5 * ((u[i + 1] + u[i + 1 + sn]) - (u[i] + u[i + sn]));
        const double du_r = 0.5 * ((u[i + 2] + u[i + 2 + sn]) - (u[i + 1] + u[i + 1 + sn]));
        const double dv_b = 0.5 * ((v[i] + v[i + 1]) - (v[i - sn] + v[i + 1 - sn]));
        const double dv = 0.5 * ((v[i + sn] + v[i + 1 + sn]) - (v[i] + v[i + 1]));
        const double dv_t =
            0.5 * ((v[i + 2 * sn] + v[i + 1 + 2 * sn]) - (v[i + sn] + v[i + 1 + sn]));
        const double phi = vf[i];
        const double div = (du + dv) / dx;
        /* material, in compression, and not a mixed cell whose void takes
         * the compression */
        const bool active = phi > HS_VF_MIN && !(div >= 0.0 || 1.0 - phi > -div * dt);
        /* the signal speed of the linear term: longitudinal in a solid */
        const double rho_m = rho[i] / phi, c = sqrt(c_s[i] * c_s[i] + shear / rho_m);
        const double psi_x = limiter(du_l, du, du_r), psi_y = limiter(dv_b, dv, dv_t);
        const double term_x = (1.0 - psi_x) * (q_quad * du * du - q_lin * c * du);
        const double term_y = (1.0 - psi_y) * (q_quad * dv * dv - q_lin * c * dv);
        const double sum = (0.0 + (du < 0.0 ? term_x : 0.0)) + (dv < 0.0 ? term_y : 0.0);
        q[i] = active ? rho_m * sum : 0.0;
    }
}

__attribute__((always_inline)) static inline void viscosity_row_of(hs_solver *s, long j)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    const double shear = s->par.strength == HS_STRENGTH_NONE ? 0.0 : 4.0 / 3.0 * s->str.G0;
    const size_t k = hs_c(f, 0, j), nd = hs_n(f, 0, j);
    viscosity_row(nx, (ptrdiff_t)f->snx, f->mesh.dx, s->dt_prev, shear, s->par.q_quad, s->par.q_lin,
                  f->q + k, f->rho + k, f->vf + k, f->c + k, f->u_0 + nd, f->v_0 + nd);
}

/* the row twice (include/hotspot/wide.h) */
HS_WIDE_PAIR_VOID(viscosity_rows, viscosity_row_of, (hs_solver * s, long j), (s, j))

void hs_viscosity_row(hs_solver *s, long j)
{
    HS_WIDE_CALL(viscosity_rows, (s, j));
}
