/* Face volume fluxes of the step from time-centred velocities (CloverLeaf's
 * flux_calc): the volume each face sweeps, over the whole ghost range so
 * that the remap can reconstruct donor cells next to the boundaries. */
#include "hotspot/solver.h"

void hs_fluxes(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double w = 0.25 * s->dt * f->mesh.dx;
    const double *restrict u0 = f->u_0, *restrict u1 = f->u_1;
    const double *restrict v0 = f->v_0, *restrict v1 = f->v_1;
#pragma omp parallel for schedule(static)
    for (long j = -HS_GHOST; j < ny + HS_GHOST; ++j)
        for (long i = -HS_GHOST; i <= nx + HS_GHOST; ++i) {
            const size_t a = hs_n(f, i, j), b = hs_n(f, i, j + 1);
            f->vol_flux_x[a] = w * (u0[a] + u0[b] + u1[a] + u1[b]);
        }
#pragma omp parallel for schedule(static)
    for (long j = -HS_GHOST; j <= ny + HS_GHOST; ++j)
        for (long i = -HS_GHOST; i < nx + HS_GHOST; ++i) {
            const size_t a = hs_n(f, i, j), b = hs_n(f, i + 1, j);
            f->vol_flux_y[a] = w * (v0[a] + v0[b] + v1[a] + v1[b]);
        }
}
