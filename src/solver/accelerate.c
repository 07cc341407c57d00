/* Nodal acceleration from the stress divergence (Wilkins 1964 staggered
 * update; CloverLeaf's accelerate kernel generalised from -grad p): each
 * node takes a quarter of its four cells' mass and the forces of their
 * stresses sigma = phi (-(p + q) I + S) on the half faces it owns. Mixed
 * cells push with phi (p + q): void carries no pressure. */
#include "hotspot/solver.h"

void hs_accelerate(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = (long)f->mesh.ny;
    const double dx = f->mesh.dx, V = dx * dx, dt = s->dt;
    const double *restrict rho = f->rho, *restrict phi = f->vf_1;
    const double *restrict p = f->p, *restrict q = f->q;
    const double *restrict sxx = f->sxx, *restrict syy = f->syy, *restrict sxy = f->sxy;
#pragma omp parallel for schedule(static)
    for (long j = 0; j <= ny; ++j)
        for (long i = 0; i <= nx; ++i) {
            const size_t a = hs_c(f, i - 1, j - 1), b = hs_c(f, i, j - 1);
            const size_t c = hs_c(f, i - 1, j), d = hs_c(f, i, j);
            const double mass = 0.25 * V * (rho[a] + rho[b] + rho[c] + rho[d]);
            const size_t n = hs_n(f, i, j);
            if (!(mass > 1e-300)) {
                f->u_1[n] = f->u_0[n];
                f->v_1[n] = f->v_0[n];
                continue;
            }
            const double xa = phi[a] * (sxx[a] - p[a] - q[a]), xb = phi[b] * (sxx[b] - p[b] - q[b]);
            const double xc = phi[c] * (sxx[c] - p[c] - q[c]), xd = phi[d] * (sxx[d] - p[d] - q[d]);
            const double ya = phi[a] * (syy[a] - p[a] - q[a]), yb = phi[b] * (syy[b] - p[b] - q[b]);
            const double yc = phi[c] * (syy[c] - p[c] - q[c]), yd = phi[d] * (syy[d] - p[d] - q[d]);
            const double ta = phi[a] * sxy[a], tb = phi[b] * sxy[b];
            const double tc = phi[c] * sxy[c], td = phi[d] * sxy[d];
            const double fx = 0.5 * dx * ((xd - xc) + (xb - xa)) + 0.5 * dx * ((td - tb) + (tc - ta));
            const double fy = 0.5 * dx * ((yd - yb) + (yc - ya)) + 0.5 * dx * ((td - tc) + (tb - ta));
            f->u_1[n] = f->u_0[n] + dt * fx / mass;
            f->v_1[n] = f->v_0[n] + dt * fy / mass;
        }
    hs_halo_nodes(s, f->u_1, f->v_1);
}
