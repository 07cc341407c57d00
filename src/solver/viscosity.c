/* Artificial viscosity (von Neumann & Richtmyer 1950, with the linear term
 * of Landshoff 1955; Benson 1992 sec. 3.6): in compression, div u < 0,
 *   q = rho_m (q_quad (l div)^2 + q_lin c l |div|), l = dx.
 * A mixed cell whose void will not close in a step compresses void, not
 * material, and gets no q (void closure, DESIGN §8). */
#include <math.h>

#include "hotspot/solver.h"

void hs_viscosity(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = (long)f->mesh.ny;
    const double dx = f->mesh.dx, dt = s->dt_prev;
    const double *restrict u = f->u_0, *restrict v = f->v_0;
    double *restrict q = f->q;
#pragma omp parallel for schedule(static)
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            q[k] = 0.0;
            const double phi = f->vf[k];
            if (phi <= HS_VF_MIN)
                continue;
            const double ugrad = (u[hs_n(f, i + 1, j)] + u[hs_n(f, i + 1, j + 1)]) -
                                 (u[hs_n(f, i, j)] + u[hs_n(f, i, j + 1)]);
            const double vgrad = (v[hs_n(f, i, j + 1)] + v[hs_n(f, i + 1, j + 1)]) -
                                 (v[hs_n(f, i, j)] + v[hs_n(f, i + 1, j)]);
            const double div = 0.5 * (ugrad + vgrad) / dx;
            if (div >= 0.0)
                continue;
            if (1.0 - phi > -div * dt)
                continue;
            const double rho_m = f->rho[k] / phi, l = dx;
            q[k] = rho_m * (s->par.q_quad * l * l * div * div - s->par.q_lin * f->c[k] * l * div);
        }
}
