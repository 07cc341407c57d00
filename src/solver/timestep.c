/* The time step (DESIGN §8): CFL on the longitudinal wave speed, with the
 * viscous stiffening sqrt(c^2 + 2 q / rho) of CloverLeaf's calc_dt, plus
 * the flow speed at the cell's nodes; no more than 1.5 x the last step. */
#include <math.h>

#include "hotspot/minmax.h"
#include "hotspot/solver.h"

double hs_timestep(const hs_solver *s)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double dx = f->mesh.dx;
    /* the longitudinal modulus K + 4G/3 with strength */
    const double shear = s->par.strength == HS_STRENGTH_NONE ? 0.0 : 4.0 / 3.0 * s->str.G0;
    double dt = INFINITY;
#pragma omp parallel for schedule(static) reduction(min : dt)
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            double speed2 = 0.0;
            const size_t nodes[4] = {hs_n(f, i, j), hs_n(f, i + 1, j), hs_n(f, i, j + 1),
                                     hs_n(f, i + 1, j + 1)};
            for (int q = 0; q < 4; ++q) {
                const double u = f->u_0[nodes[q]], v = f->v_0[nodes[q]];
                speed2 = hs_max(speed2, u * u + v * v);
            }
            double speed = sqrt(speed2);
            if (f->vf[k] > HS_VF_MIN) {
                const double rho_m = f->rho[k] / f->vf[k];
                speed += sqrt(f->c[k] * f->c[k] + shear / rho_m + 2.0 * f->q[k] / rho_m);
            }
            if (speed > 0.0)
                dt = hs_min(dt, s->par.cfl * dx / speed);
        }
    if (s->dt_prev > 0.0)
        dt = hs_min(dt, 1.5 * s->dt_prev);
    return dt;
}
