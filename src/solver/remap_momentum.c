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
#include "remap_return.h"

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

/* Kinetic energy carried through dual face i of a row by the momentum
 * fluxes. */
static inline double ke_flux(const node_rows *r, ptrdiff_t i)
{
    const double F = r->F[i], mu = r->mu[i], mv = r->mv[i];
    return F != 0.0 ? 0.5 * (mu * mu + mv * mv) / F : 0.0;
}

/* lost_row is the first pass of DeBar's return (remap_return.c has the
 * others) for the nodes away from the mesh's edges: the arrays as
 * restrict parameters offset to the row's first node (n) or cell (k),
 * selects for the cells that are void, ivdep for the strides, so that it
 * vectorises; node_lost, for any node, gives exactly the same.
 *
 * What each node lost (gain per unit mass) or gained (take, negative) in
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

static void node_lost(hs_solver *s, const hs_sweep *w, const node_rows *r, long in, long a, long b,
                      const sweep_edges *e, double *gain, double *take)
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
    const edge_runs e = edge_runs_of(box4, inner, c0, c1);
    for (int q = 0; q < 2; ++q)
        for (long in = e.i0[q]; in <= e.i1[q]; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            node_lost(s, w, r, in, a, b, edges, gain, take);
            const size_t n = sweep_node(f, w, a, b);
            n_active += gain[n] != 0.0 || take[n] != 0.0;
        }
    f->row_active[o] = n_active > 0;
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
    hs_return_kinetic_energy(s, w, &edges);
}