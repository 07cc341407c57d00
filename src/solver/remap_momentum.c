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
 * 0 K isentrope in one sweep, so cold material stays above absolute zero.
 * What is returned is tallied as viscous heat: with q it is the shock's and
 * the jet's dissipation (the plastic share of the hot heat would otherwise
 * leave it out). */
#include <math.h>

#include "hotspot/minmax.h"
#include "remap.h"

static inline double limited_velocity(double up, double donor, double down, double sigma)
{
    const double duw = donor - up, ddw = down - donor;
    if (duw * ddw <= 0.0)
        return donor;
    const double auw = fabs(duw), adw = fabs(ddw);
    const double lim = hs_min(hs_min(auw, adw), ((2.0 - sigma) * adw + (1.0 + sigma) * auw) / 6.0);
    return donor + (1.0 - sigma) * (ddw > 0.0 ? lim : -lim);
}

/* One velocity component carried across the dual faces: the momentum
 * fluxes go to mom_flux (kept for DeBar's return), the velocities are
 * updated in place. */
static void carry(hs_solver *s, const hs_sweep *w, double *vel, double *mom_flux)
{
    hs_fields *f = &s->f;
    const bool second_order = s->par.remap == HS_REMAP_VANLEER;
    const sweep_box box1 = sweep_box_of(w, -1, w->n_along, 0, w->n_across);
#pragma omp parallel for schedule(static)
    for (long o = box1.o0; o <= box1.o1; ++o)
        for (long in = box1.i0; in <= box1.i1; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            const size_t n = sweep_node(f, w, a, b);
            const double F = f->node_flux[n];
            const long donor = F > 0.0 ? a : a + 1;
            const long up = F > 0.0 ? a - 1 : a + 2;
            const long down = F > 0.0 ? a + 1 : a;
            const size_t nd = sweep_node(f, w, donor, b);
            const double m = f->node_mass_pre[nd];
            const double sigma = m > 0.0 ? hs_min(fabs(F) / m, 1.0) : 1.0;
            const double v = second_order
                                 ? limited_velocity(vel[sweep_node(f, w, up, b)], vel[nd],
                                                    vel[sweep_node(f, w, down, b)], sigma)
                                 : vel[nd];
            mom_flux[n] = v * F;
        }
    const sweep_box box2 = sweep_box_of(w, 0, w->n_along, 0, w->n_across);
#pragma omp parallel for schedule(static)
    for (long o = box2.o0; o <= box2.o1; ++o)
        for (long in = box2.i0; in <= box2.i1; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            const size_t n = sweep_node(f, w, a, b);
            const double post = f->node_mass_post[n];
            if (!(post >= s->node_mass_min))
                continue;
            vel[n] = (vel[n] * f->node_mass_pre[n] + mom_flux[sweep_node(f, w, a - 1, b)] -
                      mom_flux[n]) /
                     post;
        }
}

static double node_ke(const hs_fields *f, size_t n, double mass)
{
    return 0.5 * mass * (f->u_1[n] * f->u_1[n] + f->v_1[n] * f->v_1[n]);
}

/* How the cells around a node continue past the mesh's edges along and
 * across a sweep: periodic, mirrored by a wall, or not at all. */
typedef struct {
    bool per_a, per_b;
    bool wall_a0, wall_a1, wall_b0, wall_b1; /* low and high edges */
} sweep_edges;

/* Specific thermal energy above the 0 K isentrope of material cell k (the
 * share a node that gained kinetic energy may take back); 0 in void. */
static inline double cell_heat(const hs_solver *s, size_t k)
{
    const hs_fields *f = &s->f;
    if (f->vf_1[k] <= HS_VF_MIN)
        return 0.0;
    const double rho_m = f->rho_1[k] / f->vf_1[k];
    return hs_max(0.0, f->e_1[k] - hs_eos_energy_from_temperature(&s->eos, rho_m, 0.0));
}

/* Sum over the material cells around node (a, b) of their mass, or (thermal)
 * of their mass times their heat. A node on a wall counts its interior
 * cells' images behind the wall: it stands for its mirror half too, so the
 * kinetic energy it loses (its whole mass's) is shared with the images, and
 * the interior takes its own half (before, it took all, and the cells along
 * a wall at x heated twice as much as those on a mirror plane inside a
 * periodic mesh). */
static double node_material_sum(const hs_solver *s, const hs_sweep *w, long a, long b,
                                const sweep_edges *e, bool thermal)
{
    const hs_fields *f = &s->f;
    double sum = 0.0;
    const bool inside = a > 0 && a < w->n_along && b > 0 && b < w->n_across;
    for (int db = -1; db <= 0; ++db)
        for (int da = -1; da <= 0; ++da) {
            long ca = a + da, cb = b + db;
            if (!inside && /* else the four cells are in the mesh: no edge to map */
                (!hs_edge_cell(&ca, w->n_along, e->per_a, e->wall_a0, e->wall_a1) ||
                 !hs_edge_cell(&cb, w->n_across, e->per_b, e->wall_b0, e->wall_b1)))
                continue;
            const size_t k = sweep_cell(f, w, ca, cb);
            if (f->vf_1[k] > HS_VF_MIN)
                sum += f->post_mass[k] * (thermal ? cell_heat(s, k) : 1.0);
        }
    return sum;
}

/* Kinetic energy carried through dual face n by the momentum fluxes. */
static inline double ke_flux(const hs_fields *f, size_t n)
{
    const double F = f->node_flux[n], mu = f->mom_flux_u[n], mv = f->mom_flux[n];
    return F != 0.0 ? 0.5 * (mu * mu + mv * mv) / F : 0.0;
}

/* Return the kinetic energy the sweep dissipated at each node to its cells:
 * per node the energy per unit mass to add (gain) or the share of heat to
 * take (take), then each cell gathers from its four nodes (no races).
 * Sparse: a node whose kinetic energy balances exactly (a uniform flow; in
 * a pore-free piston 99.5% of the nodes) has nothing to return, so the
 * node rows that have something are flagged (row_active, by memory row
 * j, which is the outer loop of every box whatever the sweep's direction)
 * and the heat and gather passes visit only the rows next to them; the
 * cells' heat is evaluated only next to a node that takes. A skipped node
 * or cell would have added exactly zero. */
static void return_kinetic_energy(hs_solver *s, const hs_sweep *w, const double *ke_pre)
{
    hs_fields *f = &s->f;
    const bool per_x = s->par.bc_x == HS_BC_PERIODIC, per_y = s->par.bc_bottom == HS_BC_PERIODIC;
    const bool wall_x = s->par.bc_x == HS_BC_WALL, wall_y0 = s->par.bc_bottom == HS_BC_WALL;
    /* the window's top (quiescent.c) is an inflow, not a wall */
    const bool wall_y1 = s->par.bc_top == HS_BC_WALL && s->rows == (long)f->mesh.ny;
    const sweep_edges edges = w->dir == 0
                                  ? (sweep_edges){per_x, per_y, wall_x, wall_x, wall_y0, wall_y1}
                                  : (sweep_edges){per_y, per_x, wall_y0, wall_y1, wall_x, wall_x};
    const bool per_a = edges.per_a, per_b = edges.per_b;
    const long last_a = per_a ? w->n_along - 1 : w->n_along;
    const long last_b = per_b ? w->n_across - 1 : w->n_across;
    /* gain reuses the pre-sweep node masses, take this direction's material
     * face fluxes: both are dead once the velocities are carried */
    double *gain = f->node_mass_pre, *take = w->mat_flux;
    unsigned char *active = f->row_active;
    const sweep_box box4 = sweep_box_of(w, 0, last_a, 0, last_b);
#pragma omp parallel for schedule(static)
    for (long o = box4.o0; o <= box4.o1; ++o) {
        bool any = false;
        for (long in = box4.i0; in <= box4.i1; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            const size_t n = sweep_node(f, w, a, b);
            const double lost = ke_pre[n] + ke_flux(f, sweep_node(f, w, a - 1, b)) -
                                ke_flux(f, n) - node_ke(f, n, f->node_mass_post[n]);
            double mass = 0.0;
            if (lost > 0.0)
                mass = node_material_sum(s, w, a, b, &edges, false);
            gain[n] = lost > 0.0 && mass > 0.0 ? lost / mass : 0.0;
            take[n] = lost < 0.0 ? lost : 0.0;
            any = any || gain[n] != 0.0 || take[n] != 0.0;
        }
        active[o] = any;
    }
    /* node rows: the cells of row j gather from rows j and j + 1 (the last
     * wraps to 0 when periodic in y) */
    const long ny = s->rows, last_y = per_y ? ny - 1 : ny;
    /* a node that gained kinetic energy takes it from its cells' heat, each
     * in proportion; an eighth at most per node, so a cell (four nodes)
     * keeps at least half its heat */
#pragma omp parallel for schedule(static)
    for (long o = box4.o0; o <= box4.o1; ++o) {
        if (!active[o])
            continue;
        for (long in = box4.i0; in <= box4.i1; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            const size_t n = sweep_node(f, w, a, b);
            if (take[n] == 0.0)
                continue;
            const double thermal = node_material_sum(s, w, a, b, &edges, true);
            take[n] = thermal > 0.0 ? hs_max(take[n], -0.125 * thermal) / thermal : 0.0;
        }
    }
    const sweep_box box5 = sweep_box_of(w, 0, (w->n_along) - 1, 0, (w->n_across) - 1);
#pragma omp parallel for schedule(static)
    for (long o = box5.o0; o <= box5.o1; ++o) {
        if (!active[o] && !active[o + 1 > last_y ? 0 : o + 1])
            continue;
        for (long in = box5.i0; in <= box5.i1; ++in) {
            long ca, cb;
            sweep_ab(w, o, in, &ca, &cb);
            const size_t k = sweep_cell(f, w, ca, cb);
            if (f->vf_1[k] <= HS_VF_MIN)
                continue;
            size_t nodes[4];
            bool takes = false;
            for (int q = 0; q < 4; ++q) {
                const long na = ca + (q & 1), nb = cb + (q >> 1);
                nodes[q] = sweep_node(f, w, na > last_a ? 0 : na, nb > last_b ? 0 : nb);
                takes = takes || take[nodes[q]] != 0.0;
            }
            const double heat = takes ? cell_heat(s, k) : 0.0;
            double add = 0.0;
            for (int q = 0; q < 4; ++q)
                add += gain[nodes[q]] + take[nodes[q]] * heat;
            f->e_1[k] += add;
            /* the remap's share of shock and jet dissipation */
            f->heat_visc[k] += add;
        }
    }
}

void hs_sweep_momentum(hs_solver *s, const hs_sweep *w)
{
    hs_fields *f = &s->f;
    const sweep_box box6 = sweep_box_of(w, -HS_GHOST, w->n_along + 1, 0, w->n_across);
#pragma omp parallel for schedule(static)
    for (long o = box6.o0; o <= box6.o1; ++o)
        for (long in = box6.i0; in <= box6.i1; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            const size_t n = sweep_node(f, w, a, b);
            f->node_flux[n] =
                0.25 * (w->mass_flux[sweep_face(f, w, a, b - 1)] + w->mass_flux[sweep_face(f, w, a, b)] +
                        w->mass_flux[sweep_face(f, w, a + 1, b - 1)] +
                        w->mass_flux[sweep_face(f, w, a + 1, b)]);
        }
    /* node masses, and the kinetic energy before the sweep */
    double *ke_pre = f->ener_flux;
    const sweep_box box7 = sweep_box_of(w, -1, w->n_along + 1, 0, w->n_across);
#pragma omp parallel for schedule(static)
    for (long o = box7.o0; o <= box7.o1; ++o)
        for (long in = box7.i0; in <= box7.i1; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            const size_t n = sweep_node(f, w, a, b);
            f->node_mass_post[n] =
                0.25 * (f->post_mass[sweep_cell(f, w, a - 1, b - 1)] + f->post_mass[sweep_cell(f, w, a, b - 1)] +
                        f->post_mass[sweep_cell(f, w, a - 1, b)] + f->post_mass[sweep_cell(f, w, a, b)]);
            f->node_mass_pre[n] = f->node_mass_post[n] - f->node_flux[sweep_node(f, w, a - 1, b)] +
                                  f->node_flux[n];
            ke_pre[n] = node_ke(f, n, f->node_mass_pre[n]);
        }
    carry(s, w, f->u_1, f->mom_flux_u);
    carry(s, w, f->v_1, f->mom_flux);
    return_kinetic_energy(s, w, ke_pre);
}
