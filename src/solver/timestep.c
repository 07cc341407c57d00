/* The time step (DESIGN §8): CFL on the longitudinal wave speed, with the
 * viscous stiffening sqrt(c^2 + 2 q / rho) of CloverLeaf's calc_dt, plus
 * the flow speed at the cell's nodes; no more than 1.5 x the last step. */
#include <math.h>

#include "hotspot/minmax.h"
#include "hotspot/solver.h"

enum { SPEED_STRIP = 256 };

/* The fastest signal of row j: flow speed at the cell's nodes plus the
 * longitudinal wave speed. The speeds of a strip of cells are computed
 * branch-free, so that the loop vectorises (void cells evaluate the wave
 * speed at density 1 and keep none of it); their max is taken after it,
 * passing over a NaN speed as the time step always did. */
double hs_row_speed(const hs_solver *s, long j)
{
    /* the longitudinal modulus K + 4G/3 with strength */
    const double shear = s->par.strength == HS_STRENGTH_NONE ? 0.0 : 4.0 / 3.0 * s->str.G0;
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    const double *restrict u = f->u_0, *restrict v = f->v_0;
    const double *restrict rho = f->rho, *restrict vf = f->vf, *restrict c = f->c,
                           *restrict q = f->q;
    double fastest = 0.0, speed[SPEED_STRIP];
    for (long i0 = 0; i0 < nx; i0 += SPEED_STRIP) {
        const long m = nx - i0 < SPEED_STRIP ? nx - i0 : SPEED_STRIP;
        const size_t k0 = hs_c(f, i0, j), a0 = hs_n(f, i0, j), c0 = hs_n(f, i0, j + 1);
        for (long i = 0; i < m; ++i) {
            const size_t k = k0 + (size_t)i, a = a0 + (size_t)i, b = a + 1;
            const size_t cc = c0 + (size_t)i, d = cc + 1;
            double speed2 = hs_max(0.0, u[a] * u[a] + v[a] * v[a]);
            speed2 = hs_max(speed2, u[b] * u[b] + v[b] * v[b]);
            speed2 = hs_max(speed2, u[cc] * u[cc] + v[cc] * v[cc]);
            speed2 = hs_max(speed2, u[d] * u[d] + v[d] * v[d]);
            const bool material = vf[k] > HS_VF_MIN;
            const double rho_m = material ? rho[k] / vf[k] : 1.0;
            const double wave = sqrt(c[k] * c[k] + shear / rho_m + 2.0 * q[k] / rho_m);
            speed[i] = sqrt(speed2) + (material ? wave : 0.0);
        }
        for (long i = 0; i < m; ++i)
            fastest = speed[i] > fastest ? speed[i] : fastest;
    }
    return fastest;
}

/* min over cells of cfl dx / speed is cfl dx / (max speed): division is
 * monotone, so one division after a max gives the same step. */
double hs_timestep(const hs_solver *s, double fastest)
{
    double dt = fastest > 0.0 ? s->par.cfl * s->f.mesh.dx / fastest : INFINITY;
    if (s->dt_prev > 0.0)
        dt = hs_min(dt, 1.5 * s->dt_prev);
    return dt;
}
