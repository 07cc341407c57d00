/* One directional sweep of the nodal momentum remap (CloverLeaf's
 * advec_mom): node masses before and after from the cell masses and the
 * face mass fluxes, dual-face mass fluxes averaged from the four faces
 * around, and the velocity carried by them van Leer limited. Both velocity
 * components are remapped along each sweep direction. */
#include <math.h>

#include "remap.h"

static inline double limited_velocity(double up, double donor, double down, double sigma)
{
    const double duw = donor - up, ddw = down - donor;
    if (duw * ddw <= 0.0)
        return donor;
    const double auw = fabs(duw), adw = fabs(ddw);
    const double lim = fmin(fmin(auw, adw), ((2.0 - sigma) * adw + (1.0 + sigma) * auw) / 6.0);
    return donor + (1.0 - sigma) * (ddw > 0.0 ? lim : -lim);
}

static void carry(hs_solver *s, const hs_sweep *w, double *vel)
{
    hs_fields *f = &s->f;
    const bool second_order = s->par.remap == HS_REMAP_VANLEER;
    for (long b = 0; b <= w->n_across; ++b)
        for (long a = -1; a <= w->n_along; ++a) {
            const size_t n = sweep_node(f, w, a, b);
            const double F = f->node_flux[n];
            const long donor = F > 0.0 ? a : a + 1;
            const long up = F > 0.0 ? a - 1 : a + 2;
            const long down = F > 0.0 ? a + 1 : a;
            const size_t nd = sweep_node(f, w, donor, b);
            const double m = f->node_mass_pre[nd];
            const double sigma = m > 0.0 ? fmin(fabs(F) / m, 1.0) : 1.0;
            const double v = second_order
                                 ? limited_velocity(vel[sweep_node(f, w, up, b)], vel[nd],
                                                    vel[sweep_node(f, w, down, b)], sigma)
                                 : vel[nd];
            f->mom_flux[n] = v * F;
        }
    for (long b = 0; b <= w->n_across; ++b)
        for (long a = 0; a <= w->n_along; ++a) {
            const size_t n = sweep_node(f, w, a, b);
            const double post = f->node_mass_post[n];
            if (!(post > 1e-300))
                continue;
            vel[n] = (vel[n] * f->node_mass_pre[n] + f->mom_flux[sweep_node(f, w, a - 1, b)] -
                      f->mom_flux[n]) /
                     post;
        }
}

void hs_sweep_momentum(hs_solver *s, const hs_sweep *w)
{
    hs_fields *f = &s->f;
    for (long b = 0; b <= w->n_across; ++b)
        for (long a = -HS_GHOST; a <= w->n_along + 1; ++a) {
            const size_t n = sweep_node(f, w, a, b);
            f->node_flux[n] =
                0.25 * (w->mass_flux[sweep_face(f, w, a, b - 1)] + w->mass_flux[sweep_face(f, w, a, b)] +
                        w->mass_flux[sweep_face(f, w, a + 1, b - 1)] +
                        w->mass_flux[sweep_face(f, w, a + 1, b)]);
        }
    for (long b = 0; b <= w->n_across; ++b)
        for (long a = -1; a <= w->n_along + 1; ++a) {
            const size_t n = sweep_node(f, w, a, b);
            f->node_mass_post[n] =
                0.25 * (f->post_mass[sweep_cell(f, w, a - 1, b - 1)] + f->post_mass[sweep_cell(f, w, a, b - 1)] +
                        f->post_mass[sweep_cell(f, w, a - 1, b)] + f->post_mass[sweep_cell(f, w, a, b)]);
            f->node_mass_pre[n] = f->node_mass_post[n] - f->node_flux[sweep_node(f, w, a - 1, b)] +
                                  f->node_flux[n];
        }
    carry(s, w, f->u_1);
    carry(s, w, f->v_1);
}
