/* Heat conduction (Fourier's law, [material] conductivity k; unset or 0,
 * the built-in default, is the paper's adiabatic model and skips the
 * stage; examples/hns-slab.ini, the main job, sets 0.25 W/(m K)).
 * Operator split after the remap, on the fixed mesh: per unit depth, the
 * heat that crosses the face between cells a and b in a step of dt is
 *   Q_ab = dt k w_ab (T_b - T_a),   w_ab = min(w_a, w_b)               (F)
 * (the face's length dx over the distance dx between the centres, times
 * the share of the face where material meets material), and a cell's
 * specific energy changes by the sum over its four faces over its mass
 * rho dx^2:
 *   e_a += dt k / dx^2 sum_b w_ab (T_b - T_a) / rho_a                  (E)
 * Each face's heat enters one cell as it leaves the other, so the total
 * energy is conserved (to round-off: test_conduction). A cell's conducting
 * share w = min(1, rho / rho0) is its material's, by mass: 1 in a full cell
 * at or above the reference density, about phi in a mixed one, 0 in void.
 * By mass rather than by phi, because the density of a near-void sliver
 * (rho / phi) can be anything: at fixed density dT = de / cv for both
 * EOSs, so (E) moves T_a by at most dt k w / (rho_a cv dx^2) <= lambda =
 * dt k / (rho0 cv dx^2) per unit of each neighbour's difference, whatever
 * the cell holds, and the explicit step is monotone (no new extrema)
 * while 4 lambda <= 1. The stage takes as many equal substeps of the hydro
 * step as keep lambda <= 0.2: on the slab's meshes one. (Expanded material,
 * below rho0, conducts less in proportion: a spalled region's gaps. For the
 * ideal gas, whose conductivity does not fall with density, that is an
 * underestimate in rarefactions.)
 *
 * Boundaries are adiabatic (walls, the void above the free surface, the
 * top of the stepped window, whose still material is at T0 on both sides)
 * or periodic. The temperatures are the EOS's (T) with isentrope.h's
 * exponential. The heat tallies count heat made (viscous, plastic), not
 * where it has gone. Scratch: the remap's pre_vol and post_vol, dead
 * between steps. */
#include <math.h>

#include "hotspot/minmax.h"
#include "hotspot/solver.h"
#include "isentrope.h"

enum { COND_STRIP = 256 };

/* The temperatures T and conducting shares w of row j (T = 0 and w = 0 in
 * void). */
static void row_state(const hs_solver *s, const hs_isentrope *ic, long j, double *restrict T,
                      double *restrict w)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    const double *restrict rho = f->rho, *restrict vf = f->vf, *restrict e = f->e;
    const hs_eos eos = s->eos; /* a local copy: its table pointers stay in registers */
    const hs_isentrope c = *ic;
    const bool mg = eos.kind == HS_EOS_MIE_GRUNEISEN;
    const double inv_rho0 = 1.0 / eos.rho0;
    for (long i0 = 0; i0 < nx; i0 += COND_STRIP) {
        const long m = nx - i0 < COND_STRIP ? nx - i0 : COND_STRIP;
        const size_t k0 = hs_c(f, i0, j);
        double e_s[COND_STRIP], x[COND_STRIP];
        for (long i = 0; i < m; ++i) {
            const size_t k = k0 + (size_t)i;
            const bool material = vf[k] > HS_VF_MIN;
            const double eta = material ? 1.0 - c.rho0 * (vf[k] / rho[k]) : 0.0;
            e_s[i] = mg ? hs_isentrope_energy_sel(&eos, &c, eta) : 0.0;
            x[i] = c.gamma0 * eta;
        }
        if (mg)
            hs_isentrope_exp_strip(m, x);
        for (long i = 0; i < m; ++i) {
            const size_t k = k0 + (size_t)i;
            const bool material = vf[k] > HS_VF_MIN;
            const double t = mg ? c.T0 * x[i] + (e[k] - e_s[i]) / c.cv : e[k] / eos.cv;
            T[k] = material ? t : 0.0;
            w[k] = material ? hs_min(1.0, rho[k] * inv_rho0) : 0.0;
        }
    }
}

/* The ring of ghosts around rows [0, rows) of a: periodic images, or
 * copies of the edge cells (no temperature difference: adiabatic). */
static void ring(const hs_solver *s, double *a)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const bool per_x = s->par.bc_x == HS_BC_PERIODIC;
    for (long j = 0; j < ny; ++j) {
        a[hs_c(f, -1, j)] = a[hs_c(f, per_x ? nx - 1 : 0, j)];
        a[hs_c(f, nx, j)] = a[hs_c(f, per_x ? 0 : nx - 1, j)];
    }
    /* periodic in y only over the whole mesh (a window's top is open) */
    const bool per_y = s->par.bc_bottom == HS_BC_PERIODIC && s->par.bc_top == HS_BC_PERIODIC &&
                       ny == (long)f->mesh.ny;
    for (long i = 0; i < nx; ++i) {
        a[hs_c(f, i, -1)] = a[hs_c(f, i, per_y ? ny - 1 : 0)];
        a[hs_c(f, i, ny)] = a[hs_c(f, i, per_y ? 0 : ny - 1)];
    }
}

/* (E) on row j with a = dt k / dx^2. The four terms are summed in a fixed
 * order, so a cell's result does not depend on the threads. */
static void row_update(const hs_solver *s, long j, double a, const double *restrict T,
                       const double *restrict w)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    const ptrdiff_t sx = (ptrdiff_t)f->sx;
    double *restrict e = f->e;
    const double *restrict rho = f->rho;
    const size_t k0 = hs_c(f, 0, j);
    for (long i = 0; i < nx; ++i) {
        const size_t k = k0 + (size_t)i;
        const double Ta = T[k], wa = w[k];
        const double sum =
            ((hs_min(wa, w[k - 1]) * (T[k - 1] - Ta) + hs_min(wa, w[k + 1]) * (T[k + 1] - Ta)) +
             hs_min(wa, w[k - sx]) * (T[k - sx] - Ta)) +
            hs_min(wa, w[k + sx]) * (T[k + sx] - Ta);
        e[k] = wa > 0.0 ? e[k] + a * sum / rho[k] : e[k];
    }
}

void hs_conduction(hs_solver *s)
{
    const double k = s->par.conductivity;
    if (!(k > 0.0) || !(s->dt > 0.0))
        return;
    hs_fields *f = &s->f;
    const long ny = s->rows;
    const double dx = f->mesh.dx, cv = s->eos.cv;
    double *T = f->post_vol, *w = f->pre_vol;
    const hs_isentrope ic =
        s->eos.kind == HS_EOS_MIE_GRUNEISEN ? hs_isentrope_of(&s->eos) : (hs_isentrope){0};
    /* the substeps: lambda = dt k / (rho0 cv dx^2) <= 0.2 */
    const double lambda = s->dt * k / (s->eos.rho0 * cv * dx * dx);
    const long n_sub = lambda > 0.2 ? (long)ceil(lambda / 0.2) : 1;
    const double a = s->dt / (double)n_sub * k / (dx * dx);
    for (long sub = 0; sub < n_sub; ++sub) {
#pragma omp parallel for schedule(static)
        for (long j = 0; j < ny; ++j)
            row_state(s, &ic, j, T, w);
        ring(s, T);
        ring(s, w);
#pragma omp parallel for schedule(static)
        for (long j = 0; j < ny; ++j)
            row_update(s, j, a, T, w);
    }
}
