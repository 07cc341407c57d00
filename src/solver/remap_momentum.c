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
#ifdef _OPENMP
#include <omp.h>
#endif

#include "hotspot/minmax.h"
#include "isentrope.h"
#include "remap.h"

/* GCC would otherwise sink a read that only one arm of a select needs
 * under the select (the table's reads under the choice between the table
 * and its tangent lines, the candidate nodes' values), and a read under a
 * condition keeps a loop scalar or becomes a masked load, slow on AMD's
 * cores; jump threading copies a row's blocks of selects into paths, with
 * the same effect (src/solver/README.md). Neither changes the arithmetic. */
#pragma GCC optimize("no-tree-sink", "no-thread-jumps")

#pragma GCC diagnostic ignored "-Wpsabi" /* as in strength.c */

/* Van Leer's limited velocity for a donor value, branch-free (selects).
 */
static inline double limited_velocity(double up, double donor, double down, double sigma)
{
    const double duw = donor - up, ddw = down - donor;
    const double auw = fabs(duw), adw = fabs(ddw);
    const double lim = hs_min(hs_min(auw, adw), ((2.0 - sigma) * adw + (1.0 + sigma) * auw) / 6.0);
    const double limited = donor + (1.0 - sigma) * (ddw > 0.0 ? lim : -lim);
    return duw * ddw <= 0.0 ? donor : limited;
}

/* A node's momentum flux across its dual face along the sweep for one
 * velocity component (vel at the node, n): donor n or n + sa, upwind
 * n - sa or n + 2 sa, downwind n + sa or n; all four read and the values
 * selected, so that the reads are contiguous (a selected index would be a
 * gather). */
__attribute__((always_inline)) static inline double
momentum_flux(const double *restrict vel, ptrdiff_t sa, bool pos, double F, double sigma,
              bool second_order)
{
    const double v_m = vel[-sa], v_0 = vel[0], v_1 = vel[sa], v_2 = vel[2 * sa];
    const double donor = pos ? v_0 : v_1;
    const double v =
        second_order ? limited_velocity(pos ? v_m : v_2, donor, pos ? v_1 : v_0, sigma) : donor;
    return v * F;
}

/* The momentum sweep's work arrays of one memory row o of the nodes, each
 * pointing at the row's node i = 0 (indexed by i, from -HS_GHOST): the
 * dual-face mass fluxes F, the node masses after the sweep, the kinetic
 * energy before it and the two momentum fluxes. The y sweep points them
 * into the mesh's arrays (node_flux, node_mass_post, ener_flux,
 * mom_flux_u, mom_flux), since a row there reads its neighbour rows at
 * the row stride; the x sweep, whose rows read only themselves, into a
 * row buffer of its thread (fields.node_line), so that they never leave
 * the cache, or into the mesh's arrays where more threads run than the
 * fields were made for. */
typedef struct {
    double *F, *post, *ke, *mu, *mv;
} node_rows;

static inline node_rows mesh_rows(hs_fields *f, long o)
{
    const size_t n0 = hs_n(f, 0, o);
    return (node_rows){f->node_flux + n0, f->node_mass_post + n0, f->ener_flux + n0,
                       f->mom_flux_u + n0, f->mom_flux + n0};
}

/* Thread id's row buffer (fields.node_line: HS_NODE_LINES node rows). */
static inline node_rows line_rows(hs_fields *f, int id)
{
    double *line = f->node_line + (size_t)id * HS_NODE_LINES * f->snx + HS_GHOST;
    return (node_rows){line, line + f->snx, line + 2 * f->snx, line + 3 * f->snx,
                       line + 4 * f->snx};
}

/* Both velocity components carried across the dual faces, in one pass
 * for the fluxes and one for the update (u and v share the face's mass
 * flux, donor mass and Courant number, and the node masses): the momentum
 * fluxes go to the row's mu and mv (kept for DeBar's return), the
 * velocities are updated in place. Each is a row function (memory row o,
 * columns i0 .. i1) that the sweep's passes call. */
static inline void carry_flux_row(hs_fields *f, const hs_sweep *w, const node_rows *r,
                                  bool second_order, long o, long i0, long i1)
{
    const ptrdiff_t sa = sweep_node_along(f, w);
    /* restrict pointers are declared here, not shared through OpenMP's
     * data block: those do not vectorise */
    const double *restrict flux = r->F, *restrict mass_pre = f->node_mass_pre;
    const double *restrict u_in = f->u_1, *restrict v_in = f->v_1;
    double *restrict flux_u = r->mu, *restrict flux_v = r->mv;
    const ptrdiff_t n0 = (ptrdiff_t)hs_n(f, 0, o);
#pragma GCC ivdep /* reads at n +- sa, writes at n only (src/solver/README.md) */
    for (long in = i0; in <= i1; ++in) {
        const ptrdiff_t n = n0 + in;
        const double F = flux[in];
        const bool pos = F > 0.0;
        const double m = pos ? mass_pre[n] : mass_pre[n + sa];
        const double sigma = m > 0.0 ? hs_min(fabs(F) / m, 1.0) : 1.0;
        flux_u[in] = momentum_flux(u_in + n, sa, pos, F, sigma, second_order);
        flux_v[in] = momentum_flux(v_in + n, sa, pos, F, sigma, second_order);
    }
}

static inline void carry_update_row(hs_solver *s, const hs_sweep *w, const node_rows *r, long o,
                                    long i0, long i1)
{
    hs_fields *f = &s->f;
    const ptrdiff_t sa = sweep_node_along(f, w);
    const double *restrict mass_pre = f->node_mass_pre, *restrict mass_post = r->post;
    const double *restrict flux_u = r->mu, *restrict flux_v = r->mv;
    double *restrict u_out = f->u_1, *restrict v_out = f->v_1;
    const double mass_min = s->node_mass_min;
    const ptrdiff_t n0 = (ptrdiff_t)hs_n(f, 0, o);
#pragma GCC ivdep
    for (long in = i0; in <= i1; ++in) {
        const ptrdiff_t n = n0 + in;
        const double post = mass_post[in], pre = mass_pre[n];
        const double cu = (u_out[n] * pre + flux_u[in - sa] - flux_u[in]) / post;
        const double cv = (v_out[n] * pre + flux_v[in - sa] - flux_v[in]) / post;
        u_out[n] = post >= mass_min ? cu : u_out[n];
        v_out[n] = post >= mass_min ? cv : v_out[n];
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

/* The Mie-Grueneisen heat above the 0 K isentrope at eta outside the
 * table: hs_eos_energy_from_temperature at 0 K with isentrope.h's
 * exponential. */
static inline double heat_outside(const hs_eos *eos, double eta, double e)
{
    const double cold = hs_eos_isentrope_energy(eos, eta) +
                        eos->cv * (0.0 - eos->T0 * hs_isentrope_exp1(eos->gamma0 * eta));
    return hs_max(0.0, e - cold);
}

/* Specific thermal energy above the 0 K isentrope of material cell k (the
 * share a node that gained kinetic energy may take back); 0 in void. For
 * Mie-Grueneisen, e - e_c from the 0 K isentrope's table inside it, as
 * heat_strip has it, heat_outside elsewhere. */
static inline double cell_heat(const hs_solver *s, size_t k)
{
    const hs_fields *f = &s->f;
    const hs_eos *eos = &s->eos;
    if (f->vf_1[k] <= HS_VF_MIN)
        return 0.0;
    const double rho_m = f->rho_1[k] / f->vf_1[k];
    if (eos->kind != HS_EOS_MIE_GRUNEISEN)
        return hs_max(0.0, f->e_1[k] - hs_eos_energy_from_temperature(eos, rho_m, 0.0));
    const double eta = 1.0 - eos->rho0 / rho_m, t = hs_eos_table_t(eos, eta);
    if (hs_eos_in_table(eos, t))
        return hs_max(0.0, f->e_1[k] - hs_eos_cold_table(eos, t));
    return heat_outside(eos, eta, f->e_1[k]);
}

/* Sum over the material cells around node (a, b) of their mass, or (given
 * heat) of their mass times their heat. A node on a wall counts its interior
 * cells' images behind the wall: it stands for its mirror half too, so the
 * kinetic energy it loses (its whole mass's) is shared with the images, and
 * the interior takes its own half (before, it took all, and the cells along
 * a wall at x heated twice as much as those on a mirror plane inside a
 * periodic mesh). */
static double node_material_sum(const hs_solver *s, const hs_sweep *w, long a, long b,
                                const sweep_edges *e, const double *heat)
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
                sum += f->post_mass[k] * (heat ? heat[k] : 1.0);
        }
    return sum;
}

/* Kinetic energy carried through dual face i of a row by the momentum
 * fluxes. */
static inline double ke_flux(const node_rows *r, ptrdiff_t i)
{
    const double F = r->F[i], mu = r->mu[i], mv = r->mv[i];
    return F != 0.0 ? 0.5 * (mu * mu + mv * mv) / F : 0.0;
}

/* The four nodes of cell (ca, cb) in gathering order, the last along or
 * across wrapped to 0 where the mesh is periodic (last_a, last_b: the last
 * node of each direction that is not an image). */
static inline void cell_nodes(const hs_fields *f, const hs_sweep *w, long ca, long cb, long last_a,
                              long last_b, size_t nodes[4])
{
    for (int q = 0; q < 4; ++q) {
        const long na = ca + (q & 1), nb = cb + (q >> 1);
        nodes[q] = sweep_node(f, w, na > last_a ? 0 : na, nb > last_b ? 0 : nb);
    }
}

/* Does cell row o touch a flagged node row (o or o + 1, the last wrapping
 * to 0 when periodic in y)? */
static inline bool near_active(const unsigned char *active, long o, long last_y)
{
    return active[o] || active[o + 1 > last_y ? 0 : o + 1];
}

/* The row kernels of return_kinetic_energy for the nodes and cells away
 * from the mesh's edges (no edge to map, no wrap): the arrays as restrict
 * parameters offset to the row's first node (n) or cell (k), selects for
 * the cells that are void, ivdep for the strides along and across (sa, sb
 * in the node arrays, ca, cb in the cell arrays; as in remap_cells.c's
 * face_row), so that they vectorise. Each gives exactly what the per-node
 * or per-cell code (node_lost, node_take, cell_gather) gives. */

/* A cell's term in node_material_sum: its weight if it holds material. */
static inline double material_term(double phi, double weight)
{
    return phi > HS_VF_MIN ? weight : 0.0;
}

/* What each node lost (gain per unit mass) or gained (take, negative) in
 * kinetic energy; returns how many have something to return. */
__attribute__((always_inline)) static inline long
lost_row(long len, ptrdiff_t sa, ptrdiff_t ca, ptrdiff_t cb, double *restrict gain,
         double *restrict take, const double *restrict ke_pre, const double *restrict F,
         const double *restrict mu, const double *restrict mv, const double *restrict u,
         const double *restrict v, const double *restrict mass_post, const double *restrict vf,
         const double *restrict post_mass)
{
    long active = 0;
#pragma GCC ivdep
    for (long i = 0; i < len; ++i) {
        const double kf_in =
            F[i - sa] != 0.0 ? 0.5 * (mu[i - sa] * mu[i - sa] + mv[i - sa] * mv[i - sa]) / F[i - sa]
                             : 0.0;
        const double kf_out = F[i] != 0.0 ? 0.5 * (mu[i] * mu[i] + mv[i] * mv[i]) / F[i] : 0.0;
        const double ke = 0.5 * mass_post[i] * (u[i] * u[i] + v[i] * v[i]);
        const double lost = ke_pre[i] + kf_in - kf_out - ke;
        /* node_material_sum's order: cells (a - 1, b - 1), (a, b - 1),
         * (a - 1, b), (a, b) */
        const double mass = (((0.0 + material_term(vf[i - ca - cb], post_mass[i - ca - cb])) +
                              material_term(vf[i - cb], post_mass[i - cb])) +
                             material_term(vf[i - ca], post_mass[i - ca])) +
                            material_term(vf[i], post_mass[i]);
        const double g = lost > 0.0 && mass > 0.0 ? lost / mass : 0.0;
        const double t = lost < 0.0 ? lost : 0.0;
        gain[i] = g;
        take[i] = t;
        active += (g != 0.0) + (t != 0.0); /* not ||: that does not vectorise */
    }
    return active;
}

/* A node that gained kinetic energy: its share of its cells' heat. */
__attribute__((always_inline)) static inline void
take_row(long len, ptrdiff_t ca, ptrdiff_t cb, double *restrict take, const double *restrict vf,
         const double *restrict post_mass, const double *restrict heat)
{
#pragma GCC ivdep
    for (long i = 0; i < len; ++i) {
        const double thermal =
            (((0.0 + material_term(vf[i - ca - cb], post_mass[i - ca - cb] * heat[i - ca - cb])) +
              material_term(vf[i - cb], post_mass[i - cb] * heat[i - cb])) +
             material_term(vf[i - ca], post_mass[i - ca] * heat[i - ca])) +
            material_term(vf[i], post_mass[i] * heat[i]);
        const double share = thermal > 0.0 ? hs_max(take[i], -0.125 * thermal) / thermal : 0.0;
        take[i] = take[i] == 0.0 ? take[i] : share;
    }
}

/* heat_row's mark of a cell next to a node that takes (a heat is never
 * negative: cell_heat is a max with 0). */
static const double TAKES = -1.0;

/* Each cell's heat 0, or TAKES where one of its four nodes takes. */
__attribute__((always_inline)) static inline void
heat_row(long len, ptrdiff_t sa, ptrdiff_t sb, double *restrict heat, const double *restrict take)
{
#pragma GCC ivdep
    for (long i = 0; i < len; ++i) {
        const bool takes = (take[i] < 0.0) | (take[i + sa] < 0.0) | (take[i + sb] < 0.0) |
                           (take[i + sa + sb] < 0.0);
        heat[i] = takes ? TAKES : 0.0;
    }
}

/* cell_heat for the Mie-Grueneisen cells of a row that heat_row marked,
 * in strips: a vectorised pass of the heat above the 0 K isentrope's table
 * (isentrope.h), then heat_outside for the marked cells outside the table
 * (rare: material expanded below rho0 / 1.5 or compressed past the table's
 * end). The same operations in the same order as cell_heat: bitwise its
 * result. With the exponential in every cell (vmath.h's, four lanes at a
 * time) the pass took 3-4 ns more per stepped cell in midrun. */
enum { HEAT_STRIP = 256 };

__attribute__((always_inline)) static inline void
heat_strip(long m, const hs_eos *eos_p, const hs_isentrope c, double *restrict heat,
           const double *restrict rho, const double *restrict vf, const double *restrict e)
{
    const hs_eos eos = *eos_p; /* a local copy: its table pointers stay in registers */
    /* the table's reads in a loop of their own: GCC does not vectorise
     * gathers in a loop that stores to heat (it cannot rule out an alias) */
    double cold[HEAT_STRIP];
    long outside[HEAT_STRIP]; /* longs, as wide as the doubles: the loop vectorises */
    for (long i = 0; i < m; ++i) {
        const double t = hs_isentrope_t(&c, 1.0 - c.rho0 / (rho[i] / vf[i]));
        outside[i] = hs_isentrope_inside(&c, t) ^ 1;
        cold[i] = hs_isentrope_cold_sel(&eos, &c, t);
    }
    long n_outside = 0; /* a count, not a bool, as in face_row */
    for (long i = 0; i < m; ++i) {
        const double h = hs_max(0.0, e[i] - cold[i]);
        const long material = vf[i] > HS_VF_MIN, marked = heat[i] == TAKES;
        heat[i] = marked ? (material ? h : 0.0) : heat[i];
        const long redo = marked & material & outside[i];
        outside[i] = redo;
        n_outside += redo;
    }
    if (n_outside == 0)
        return;
    for (long i = 0; i < m; ++i)
        if (outside[i])
            heat[i] = heat_outside(eos_p, 1.0 - c.rho0 / (rho[i] / vf[i]), e[i]);
}

static void heat_marked_row(long len, const hs_eos *eos, const hs_isentrope c, double *heat,
                            const double *rho, const double *vf, const double *e)
{
    for (long i0 = 0; i0 < len; i0 += HEAT_STRIP) {
        const long m = len - i0 < HEAT_STRIP ? len - i0 : HEAT_STRIP;
        heat_strip(m, eos, c, heat + i0, rho + i0, vf + i0, e + i0);
    }
}

/* Each material cell gathers from its four nodes, in cell_nodes' order. */
__attribute__((always_inline)) static inline void
gather_row(long len, ptrdiff_t sa, ptrdiff_t sb, double *restrict e, double *restrict heat_visc,
           const double *restrict vf, const double *restrict heat, const double *restrict gain,
           const double *restrict take)
{
#pragma GCC ivdep
    for (long i = 0; i < len; ++i) {
        const double h = heat[i];
        const double add = (((0.0 + (gain[i] + take[i] * h)) + (gain[i + sa] + take[i + sa] * h)) +
                            (gain[i + sb] + take[i + sb] * h)) +
                           (gain[i + sa + sb] + take[i + sa + sb] * h);
        const bool material = vf[i] > HS_VF_MIN;
        e[i] = material ? e[i] + add : e[i];
        /* the remap's share of shock and jet dissipation */
        heat_visc[i] = material ? heat_visc[i] + add : heat_visc[i];
    }
}

/* The per-node and per-cell code of return_kinetic_energy, for any node or
 * cell (those at the edges; the kernels above do the others). */
static void node_lost(hs_solver *s, const hs_sweep *w, const node_rows *r, long in, long a,
                      long b, const sweep_edges *e, double *gain, double *take)
{
    const hs_fields *f = &s->f;
    const size_t n = sweep_node(f, w, a, b);
    const ptrdiff_t sa = sweep_node_along(f, w);
    const double lost =
        r->ke[in] + ke_flux(r, in - sa) - ke_flux(r, in) - node_ke(f, n, r->post[in]);
    double mass = 0.0;
    if (lost > 0.0)
        mass = node_material_sum(s, w, a, b, e, NULL);
    gain[n] = lost > 0.0 && mass > 0.0 ? lost / mass : 0.0;
    take[n] = lost < 0.0 ? lost : 0.0;
}

static void node_take(hs_solver *s, const hs_sweep *w, long a, long b, const sweep_edges *e,
                      double *take)
{
    const size_t n = sweep_node(&s->f, w, a, b);
    if (take[n] == 0.0)
        return;
    const double thermal = node_material_sum(s, w, a, b, e, s->f.heat);
    take[n] = thermal > 0.0 ? hs_max(take[n], -0.125 * thermal) / thermal : 0.0;
}

static void cell_gather(hs_solver *s, const hs_sweep *w, long ca, long cb, long last_a, long last_b,
                        const double *gain, const double *take)
{
    hs_fields *f = &s->f;
    const size_t k = sweep_cell(f, w, ca, cb);
    if (f->vf_1[k] <= HS_VF_MIN)
        return;
    size_t nodes[4];
    cell_nodes(f, w, ca, cb, last_a, last_b, nodes);
    const double heat = f->heat[k];
    double add = 0.0;
    for (int q = 0; q < 4; ++q)
        add += gain[nodes[q]] + take[nodes[q]] * heat;
    f->e_1[k] += add;
    /* the remap's share of shock and jet dissipation */
    f->heat_visc[k] += add;
}

/* The columns [*c0, *c1] of memory row o that a kernel takes, given the
 * ranges of a and b it takes; false if none. */
static bool kernel_columns(const hs_sweep *w, long o, long a0, long a1, long b0, long b1, long *c0,
                           long *c1)
{
    const bool x = w->dir == 0;
    const long lo = x ? b0 : a0, hi = x ? b1 : a1; /* the row's range */
    *c0 = x ? a0 : b0;
    *c1 = x ? a1 : b1;
    return o >= lo && o <= hi && *c0 <= *c1;
}

/* How the cells around a node continue past the mesh's edges in sweep w. */
static sweep_edges edges_of(const hs_solver *s, const hs_sweep *w)
{
    const bool per_x = s->par.bc_x == HS_BC_PERIODIC, per_y = s->par.bc_bottom == HS_BC_PERIODIC;
    const bool wall_x = s->par.bc_x == HS_BC_WALL, wall_y0 = s->par.bc_bottom == HS_BC_WALL;
    /* the window's top (quiescent.c) is an inflow, not a wall */
    const bool wall_y1 = s->par.bc_top == HS_BC_WALL && s->rows == (long)s->f.mesh.ny;
    return w->dir == 0 ? (sweep_edges){per_x, per_y, wall_x, wall_x, wall_y0, wall_y1}
                       : (sweep_edges){per_y, per_x, wall_y0, wall_y1, wall_x, wall_x};
}

/* The first pass of DeBar's return for memory row o of the nodes (b in
 * 0 .. last_b when the sweep is along x, a in 0 .. last_a along y): what
 * each node lost or gained (gain, in the storage of the pre-sweep node
 * masses, and take, in this direction's material face fluxes: both dead
 * once the velocities are carried), lost_row away from the edges and
 * node_lost at them; the row is flagged if any node has something to
 * return. */
static inline void lost_pass_row(hs_solver *s, const hs_sweep *w, const node_rows *r,
                                 const sweep_edges *edges, long o)
{
    hs_fields *f = &s->f;
    const long na = w->n_along, nb = w->n_across;
    const long last_a = edges->per_a ? na - 1 : na, last_b = edges->per_b ? nb - 1 : nb;
    const ptrdiff_t sa = sweep_node_along(f, w);
    const ptrdiff_t ca = sweep_cell_along(f, w), cb = sweep_cell_across(f, w);
    double *gain = f->node_mass_pre, *take = w->mat_flux;
    const sweep_box box4 = sweep_box_of(w, 0, last_a, 0, last_b);
    long c0, c1, n_active = 0;
    const bool inner = kernel_columns(w, o, 1, na - 1, 1, nb - 1, &c0, &c1);
    if (inner) {
        const size_t n = hs_n(f, c0, o), k = hs_c(f, c0, o);
        n_active = lost_row(c1 - c0 + 1, sa, ca, cb, gain + n, take + n, r->ke + c0, r->F + c0,
                            r->mu + c0, r->mv + c0, f->u_1 + n, f->v_1 + n, r->post + c0,
                            f->vf_1 + k, f->post_mass + k);
    }
    for (long in = box4.i0; in <= box4.i1; ++in) {
        if (inner && in >= c0 && in <= c1)
            continue;
        long a, b;
        sweep_ab(w, o, in, &a, &b);
        node_lost(s, w, r, in, a, b, edges, gain, take);
        const size_t n = sweep_node(f, w, a, b);
        n_active += gain[n] != 0.0 || take[n] != 0.0;
    }
    f->row_active[o] = n_active > 0;
}

/* Where DeBar's return takes place, for the row functions below: the
 * sweep's extents, strides and work arrays. */
typedef struct {
    long na, nb, last_a, last_b, last_y;
    ptrdiff_t sa, sb, ca, cb;
    double *gain, *take;
    const unsigned char *active;
    bool mg;
    hs_isentrope hc;
} return_rows;

/* The heat of cell row o's cells next to a node that takes (0 elsewhere),
 * once per cell: heat_row marks those cells away from the edges and
 * zeroes the others, then only the marked ones and the edges get
 * cell_heat. Reads the takes of node rows o and o + 1 before take_pass_row
 * turns them into shares. */
static void heat_pass_row(hs_solver *s, const hs_sweep *w, const return_rows *q, long o)
{
    hs_fields *f = &s->f;
    if (!near_active(q->active, o, q->last_y))
        return;
    const sweep_box box5 = sweep_box_of(w, 0, q->na - 1, 0, q->nb - 1);
    long c0, c1;
    const bool inner = kernel_columns(w, o, 0, q->last_a - 1, 0, q->last_b - 1, &c0, &c1);
    if (inner) {
        const size_t n = hs_n(f, c0, o), k = hs_c(f, c0, o);
        heat_row(c1 - c0 + 1, q->sa, q->sb, f->heat + k, q->take + n);
        if (q->mg)
            heat_marked_row(c1 - c0 + 1, &s->eos, q->hc, f->heat + k, f->rho_1 + k, f->vf_1 + k,
                            f->e_1 + k);
    }
    for (long in = box5.i0; in <= box5.i1; ++in) {
        long a, b;
        sweep_ab(w, o, in, &a, &b);
        const size_t k = sweep_cell(f, w, a, b);
        if (inner && in >= c0 && in <= c1) {
            if (f->heat[k] == TAKES)
                f->heat[k] = cell_heat(s, k);
            continue;
        }
        size_t nodes[4];
        cell_nodes(f, w, a, b, q->last_a, q->last_b, nodes);
        bool takes = false;
        for (int m = 0; m < 4; ++m)
            takes = takes || q->take[nodes[m]] < 0.0;
        f->heat[k] = takes ? cell_heat(s, k) : 0.0;
    }
}

/* Node row o's takes made shares of its cells' heat (cell rows o - 1 and
 * o): a node that gained kinetic energy takes it from its cells' heat,
 * each in proportion; an eighth at most per node, so a cell (four nodes)
 * keeps at least half its heat. */
static void take_pass_row(hs_solver *s, const hs_sweep *w, const return_rows *q,
                          const sweep_edges *edges, long o)
{
    hs_fields *f = &s->f;
    if (!q->active[o])
        return;
    const sweep_box box4 = sweep_box_of(w, 0, q->last_a, 0, q->last_b);
    long c0, c1;
    const bool inner = kernel_columns(w, o, 1, q->na - 1, 1, q->nb - 1, &c0, &c1);
    if (inner) {
        const size_t n = hs_n(f, c0, o), k = hs_c(f, c0, o);
        take_row(c1 - c0 + 1, q->ca, q->cb, q->take + n, f->vf_1 + k, f->post_mass + k,
                 f->heat + k);
    }
    for (long in = box4.i0; in <= box4.i1; ++in)
        if (!inner || in < c0 || in > c1) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            node_take(s, w, a, b, edges, q->take);
        }
}

/* Cell row o's cells gather from their four nodes (node rows o and o + 1,
 * their shares made). */
static void gather_pass_row(hs_solver *s, const hs_sweep *w, const return_rows *q, long o)
{
    hs_fields *f = &s->f;
    if (!near_active(q->active, o, q->last_y))
        return;
    const sweep_box box5 = sweep_box_of(w, 0, q->na - 1, 0, q->nb - 1);
    long c0, c1;
    /* cells whose nodes need no wrap: a in 0 .. last_a - 1, b in 0 ..
     * last_b - 1 */
    const bool inner = kernel_columns(w, o, 0, q->last_a - 1, 0, q->last_b - 1, &c0, &c1);
    if (inner) {
        const size_t n = hs_n(f, c0, o), k = hs_c(f, c0, o);
        gather_row(c1 - c0 + 1, q->sa, q->sb, f->e_1 + k, f->heat_visc + k, f->vf_1 + k,
                   f->heat + k, q->gain + n, q->take + n);
    }
    for (long in = box5.i0; in <= box5.i1; ++in)
        if (!inner || in < c0 || in > c1) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            cell_gather(s, w, a, b, q->last_a, q->last_b, q->gain, q->take);
        }
}

/* Return the kinetic energy the sweep dissipated at each node to its cells:
 * per node the energy per unit mass to add (gain) or the share of heat to
 * take (take: lost_pass_row, fused into the sweep's passes), then each
 * cell gathers from its four nodes (no races). Sparse: a node whose
 * kinetic energy balances exactly (a uniform flow; in a pore-free piston
 * 99.5% of the nodes) has nothing to return, so the node rows that have
 * something are flagged (row_active, by memory row j, which is the outer
 * loop of every box whatever the sweep's direction) and the heat and
 * gather passes visit only the rows next to them; the cells' heat is
 * evaluated only next to a node that takes. A skipped node or cell would
 * have added exactly zero. Each pass runs its row kernel over the nodes or
 * cells away from the edges and the per-node or per-cell code over the
 * rest.
 *
 * The three passes (heat, take, gather) run fused, as a pipeline over
 * each thread's block of cell rows [r0, r1], so that a row's arrays are
 * still in cache when the next pass reads them: at row t, the heat of cell
 * row t (it reads the takes of node rows t and t + 1 before they become
 * shares), the shares of node row t (the heats of cell rows t - 1 and t),
 * and the gathering of cell row t - 1 (the shares of node rows t - 1 and
 * t). Each cell's heat is evaluated before its energy changes, as in
 * separate passes. Across the blocks: the heat of each block's last row,
 * which reads the next block's takes, comes first, before a barrier; the
 * gathering of each block's last row, which reads the next block's shares
 * (row 0's where the mesh is periodic in y), comes last, after one. The
 * node row past the last cell row (a mesh not periodic in y) is the last
 * block's. The results are those of the separate passes. */
static void return_kinetic_energy(hs_solver *s, const hs_sweep *w, const sweep_edges *edges)
{
    hs_fields *f = &s->f;
    const long na = w->n_along, nb = w->n_across;
    /* node rows: the cells of row j gather from rows j and j + 1 (the last
     * wraps to 0 when periodic in y) */
    const bool per_y = s->par.bc_bottom == HS_BC_PERIODIC;
    const long ny = s->rows, last_y = per_y ? ny - 1 : ny;
    const bool mg = s->eos.kind == HS_EOS_MIE_GRUNEISEN;
    const return_rows q = {
        .na = na,
        .nb = nb,
        .last_a = edges->per_a ? na - 1 : na,
        .last_b = edges->per_b ? nb - 1 : nb,
        .last_y = last_y,
        .sa = sweep_node_along(f, w),
        .sb = sweep_node_across(f, w),
        .ca = sweep_cell_along(f, w),
        .cb = sweep_cell_across(f, w),
        .gain = f->node_mass_pre,
        .take = w->mat_flux,
        .active = f->row_active,
        .mg = mg,
        .hc = mg ? hs_isentrope_of(&s->eos) : (hs_isentrope){0},
    };
#pragma omp parallel
    {
        long r0 = 0, r1 = ny - 1; /* this thread's cell rows */
        bool last = true;
#ifdef _OPENMP
        const long nt = omp_get_num_threads(), id = omp_get_thread_num();
        r0 = ny * id / nt;
        r1 = ny * (id + 1) / nt - 1;
        last = id == nt - 1;
#endif
        if (r0 <= r1)
            heat_pass_row(s, w, &q, r1);
#pragma omp barrier
        for (long t = r0; t <= r1; ++t) {
            if (t < r1)
                heat_pass_row(s, w, &q, t);
            take_pass_row(s, w, &q, edges, t);
            if (t > r0)
                gather_pass_row(s, w, &q, t - 1);
        }
        const bool tail = last && last_y == ny; /* node row ny: this block's */
        if (tail) {
            take_pass_row(s, w, &q, edges, ny);
            gather_pass_row(s, w, &q, r1);
        }
#pragma omp barrier
        if (r0 <= r1 && !tail)
            gather_pass_row(s, w, &q, r1);
    }
}

/* The dual-face mass fluxes of memory row o (the mean of the four faces
 * around), the node masses after and before the sweep, and the kinetic
 * energy before it: into the row's F, post and ke, and node_mass_pre. The
 * dual flux of the node before along the sweep, which the pre-sweep mass
 * needs, is computed again here from the face fluxes, by the same
 * expression, rather than read: then no row waits on another, in either
 * direction. */
static inline void flux_mass_row(hs_fields *f, const hs_sweep *w, const node_rows *r, long o,
                                 long i0, long i1)
{
    const ptrdiff_t na = sweep_node_along(f, w), nb = sweep_node_across(f, w);
    const ptrdiff_t ca = sweep_cell_along(f, w), cb = sweep_cell_across(f, w);
    const double *restrict mass_flux = w->mass_flux, *restrict post_mass = f->post_mass;
    const double *restrict u = f->u_1, *restrict v = f->v_1;
    double *restrict node_flux = r->F, *restrict ke_pre = r->ke;
    double *restrict mass_pre = f->node_mass_pre, *restrict mass_post = r->post;
    const ptrdiff_t n0 = (ptrdiff_t)hs_n(f, 0, o), k0 = (ptrdiff_t)hs_c(f, 0, o);
#pragma GCC ivdep /* neighbours a variable stride away; writes at n only */
    for (long in = i0; in <= i1; ++in) {
        /* faces (a, b - 1), (a, b), (a + 1, b - 1), (a + 1, b); cells
         * (a - 1, b - 1), (a, b - 1), (a - 1, b), (a, b) */
        const ptrdiff_t n = n0 + in, k = k0 + in, m = n - na;
        const double F =
            0.25 * (mass_flux[n - nb] + mass_flux[n] + mass_flux[n + na - nb] + mass_flux[n + na]);
        const double F_before =
            0.25 * (mass_flux[m - nb] + mass_flux[m] + mass_flux[m + na - nb] + mass_flux[m + na]);
        const double post =
            0.25 * (post_mass[k - ca - cb] + post_mass[k - cb] + post_mass[k - ca] + post_mass[k]);
        const double pre = post - F_before + F;
        node_flux[in] = F;
        mass_post[in] = post;
        mass_pre[n] = pre;
        ke_pre[in] = 0.5 * pre * (u[n] * u[n] + v[n] * v[n]);
    }
}

/* The y sweep's carry and the first pass of DeBar's return, fused. A node
 * row's momentum flux (carry_flux_row) reads the velocities of the rows
 * from o - 1 to o + 2 and the pre-sweep masses of rows o and o + 1 as they
 * were before the sweep; its update (carry_update_row) reads the fluxes of
 * rows o - 1 and o and overwrites its velocities, and lost_pass_row then
 * overwrites its pre-sweep masses with the gains. So each thread takes a
 * block of rows [r0, r1] and runs them as a pipeline: the flux of row t,
 * then the update and the return of row t - 1. The fluxes that read a
 * neighbour block's rows (those of rows r0, r1 - 1 and r1) are computed
 * first, before any thread updates a row: then a barrier. The results are
 * those of the separate passes. */
static void carry_lost_y(hs_solver *s, const hs_sweep *w, const sweep_edges *edges,
                         bool second_order)
{
    hs_fields *f = &s->f;
    const long nl = w->n_along, last_a = edges->per_a ? nl - 1 : nl;
    const long nx = w->n_across;
    const long lo = -1, hi = nl; /* the fluxes' rows; updates 0 .. nl, returns 0 .. last_a */
#pragma omp parallel
    {
        long r0 = lo, r1 = hi;
#ifdef _OPENMP
        const long nt = omp_get_num_threads(), id = omp_get_thread_num();
        r0 = lo + (hi - lo + 1) * id / nt;
        r1 = lo + (hi - lo + 1) * (id + 1) / nt - 1;
#endif
        /* the block's edge rows, r0 and the two at its top */
        for (long t = r0; t <= r1; ++t)
            if (t == r0 || t >= r1 - 1) {
                const node_rows r = mesh_rows(f, t);
                carry_flux_row(f, w, &r, second_order, t, 0, nx);
            }
#pragma omp barrier
        for (long t = r0; t <= r1 + 1; ++t) {
            if (t > r0 && t < r1 - 1) {
                const node_rows r = mesh_rows(f, t);
                carry_flux_row(f, w, &r, second_order, t, 0, nx);
            }
            const long o = t - 1;
            if (o >= r0 && o >= 0) {
                const node_rows r = mesh_rows(f, o);
                carry_update_row(s, w, &r, o, 0, nx);
                if (o <= last_a)
                    lost_pass_row(s, w, &r, edges, o);
            }
        }
    }
}

/* The sweep: dual-face fluxes, node masses, the carry of u and v, and
 * DeBar's return. Along x each of the first five passes reads only its own
 * memory row of the node arrays (and the cell sweep's results of the rows
 * below and above, which it does not change), so they run fused, row by
 * row, with the row's work arrays in a buffer of the thread (node_rows).
 * Along y a node row reads its neighbour rows from the pass before: the
 * dual fluxes and the masses make one pass (flux_mass_row), the carry,
 * the update and the return's first pass a second (carry_lost_y). Either
 * way each value is computed by the same arithmetic in the same order as
 * by the separate passes. */
void hs_sweep_momentum(hs_solver *s, const hs_sweep *w)
{
    hs_fields *f = &s->f;
    const bool second_order = s->par.remap == HS_REMAP_VANLEER;
    const sweep_edges edges = edges_of(s, w);
    const long nl = w->n_along, nx = w->n_across;
    const long last_b = edges.per_b ? nx - 1 : nx;
    if (w->dir == 0) {
#pragma omp parallel
        {
            int id = 0, nt = 1;
#ifdef _OPENMP
            id = omp_get_thread_num();
            nt = omp_get_num_threads();
#endif
            /* more threads than the fields were made for: the mesh's arrays */
            const bool own = nt <= f->line_threads;
#pragma omp for schedule(static)
            for (long o = 0; o <= nx; ++o) {
                const node_rows r = own ? line_rows(f, id) : mesh_rows(f, o);
                flux_mass_row(f, w, &r, o, -1, nl + 1);
                carry_flux_row(f, w, &r, second_order, o, -1, nl);
                carry_update_row(s, w, &r, o, 0, nl);
                if (o <= last_b)
                    lost_pass_row(s, w, &r, &edges, o);
            }
        }
    } else {
#pragma omp parallel for schedule(static)
        for (long o = -1; o <= nl + 1; ++o) {
            const node_rows r = mesh_rows(f, o);
            flux_mass_row(f, w, &r, o, 0, nx);
        }
        carry_lost_y(s, w, &edges, second_order);
    }
    return_kinetic_energy(s, w, &edges);
}
