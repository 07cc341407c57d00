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

/* Velocity jump across cell (i, j) along x (dir 0) or y (dir 1). */
static inline double jump(const hs_fields *f, const double *u, const double *v, int dir, long i,
                          long j)
{
    if (dir == 0)
        return 0.5 * ((u[hs_n(f, i + 1, j)] + u[hs_n(f, i + 1, j + 1)]) -
                      (u[hs_n(f, i, j)] + u[hs_n(f, i, j + 1)]));
    return 0.5 * ((v[hs_n(f, i, j + 1)] + v[hs_n(f, i + 1, j + 1)]) -
                  (v[hs_n(f, i, j)] + v[hs_n(f, i + 1, j)]));
}

static inline double limiter(double left, double centre, double right)
{
    const double rl = left / centre, rr = right / centre;
    return hs_max(0.0, hs_min(hs_min(0.5 * (rl + rr), 2.0 * rl), hs_min(2.0 * rr, 1.0)));
}

void hs_viscosity(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double dx = f->mesh.dx, dt = s->dt_prev;
    const double *restrict u = f->u_0, *restrict v = f->v_0;
    double *restrict q = f->q;
    const double shear = s->par.strength == HS_STRENGTH_NONE ? 0.0 : 4.0 / 3.0 * s->str.G0;
#pragma omp parallel for schedule(static)
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            q[k] = 0.0;
            const double phi = f->vf[k];
            if (phi <= HS_VF_MIN)
                continue;
            const double du = jump(f, u, v, 0, i, j), dv = jump(f, u, v, 1, i, j);
            const double div = (du + dv) / dx;
            if (div >= 0.0 || 1.0 - phi > -div * dt)
                continue;
            /* the signal speed of the linear term: longitudinal in a solid */
            const double rho_m = f->rho[k] / phi, c = sqrt(f->c[k] * f->c[k] + shear / rho_m);
            double sum = 0.0;
            if (du < 0.0) {
                const double psi = limiter(jump(f, u, v, 0, i - 1, j), du, jump(f, u, v, 0, i + 1, j));
                sum += (1.0 - psi) * (s->par.q_quad * du * du - s->par.q_lin * c * du);
            }
            if (dv < 0.0) {
                const double psi = limiter(jump(f, u, v, 1, i, j - 1), dv, jump(f, u, v, 1, i, j + 1));
                sum += (1.0 - psi) * (s->par.q_quad * dv * dv - s->par.q_lin * c * dv);
            }
            q[k] = rho_m * sum;
        }
}
