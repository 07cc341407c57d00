/* One directional sweep of the nodal momentum remap (CloverLeaf's
 * advec_mom): node masses before and after from the cell masses and the
 * face mass fluxes, dual-face mass fluxes averaged from the four faces
 * around, and the velocity carried by them van Leer limited. Both velocity
 * components are remapped along each sweep direction.
 *
 * The remap conserves momentum but not kinetic energy: what a node loses
 * beyond the kinetic energy its dual faces carry is returned to the
 * internal energy of its cells (DeBar's fix; Benson 1992 sec. 6.4), so that
 * total energy is conserved and a shock heats as the Hugoniot says. A node
 * that gains kinetic energy (limited fluxes can steepen a profile) takes it
 * from its cells, but never more than half their thermal energy above the
 * 0 K isentrope, so cold material stays above absolute zero. */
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

static double node_ke(const hs_fields *f, size_t n, double mass)
{
    return 0.5 * mass * (f->u_1[n] * f->u_1[n] + f->v_1[n] * f->v_1[n]);
}

/* Return the kinetic energy the sweep dissipated at each node to its cells. */
static void return_kinetic_energy(hs_solver *s, const hs_sweep *w, const double *ke_pre)
{
    hs_fields *f = &s->f;
    const bool periodic = w->dir == 0 ? s->par.bc_x == HS_BC_PERIODIC
                                      : s->par.bc_bottom == HS_BC_PERIODIC;
    const long last = periodic ? w->n_along - 1 : w->n_along;
    for (long b = 0; b <= w->n_across; ++b)
        for (long a = -1; a <= w->n_along; ++a) {
            const size_t n = sweep_node(f, w, a, b);
            const double F = f->node_flux[n];
            const double mu = f->tally_flux[n], mv = f->mom_flux[n];
            f->mom_flux[n] = F != 0.0 ? 0.5 * (mu * mu + mv * mv) / F : 0.0;
        }
    for (long b = 0; b <= w->n_across; ++b)
        for (long a = 0; a <= last; ++a) {
            const size_t n = sweep_node(f, w, a, b);
            double lost = ke_pre[n] + f->mom_flux[sweep_node(f, w, a - 1, b)] - f->mom_flux[n] -
                          node_ke(f, n, f->node_mass_post[n]);
            size_t cells[4];
            double mass = 0.0, thermal = 0.0, heat[4];
            int count = 0;
            for (int db = -1; db <= 0; ++db)
                for (int da = -1; da <= 0; ++da) {
                    const long ca = a + da, cb = b + db;
                    if (ca < 0 || cb < 0 || ca >= w->n_along || cb >= w->n_across)
                        continue;
                    const size_t k = sweep_cell(f, w, ca, cb);
                    if (f->vf_1[k] <= HS_VF_MIN)
                        continue;
                    heat[count] = 0.0;
                    if (lost < 0.0) {
                        const double rho_m = f->rho_1[k] / f->vf_1[k];
                        const double cold = hs_eos_energy_from_temperature(&s->eos, rho_m, 0.0);
                        heat[count] = f->post_mass[k] * fmax(0.0, f->e_1[k] - cold);
                        thermal += heat[count];
                    }
                    cells[count++] = k;
                    mass += f->post_mass[k];
                }
            if (lost >= 0.0) {
                for (int q = 0; q < count && mass > 0.0; ++q)
                    f->e_1[cells[q]] += lost / mass;
            } else if (thermal > 0.0) {
                /* each cell gives in proportion to its heat, at most half of it */
                lost = fmax(lost, -0.5 * thermal);
                for (int q = 0; q < count; ++q)
                    f->e_1[cells[q]] += lost * heat[q] / thermal / f->post_mass[cells[q]];
            }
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
    double *ke_pre = f->ener_flux;
    for (long b = 0; b <= w->n_across; ++b)
        for (long a = 0; a <= w->n_along; ++a) {
            const size_t n = sweep_node(f, w, a, b);
            ke_pre[n] = node_ke(f, n, f->node_mass_pre[n]);
        }
    carry(s, w, f->u_1);
    for (long b = 0; b <= w->n_across; ++b)
        for (long a = -1; a <= w->n_along; ++a) {
            const size_t n = sweep_node(f, w, a, b);
            f->tally_flux[n] = f->mom_flux[n];
        }
    carry(s, w, f->v_1);
    return_kinetic_energy(s, w, ke_pre);
}
