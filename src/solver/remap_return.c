/* DeBar's return of the kinetic energy that the momentum remap dissipates
 * (Benson 1992 sec. 6.4; remap_momentum.c finds what each node lost or
 * gained): a node that lost kinetic energy adds it to the internal energy
 * of its material cells in proportion to their mass; a node that gained
 * some takes it from its cells' heat above the 0 K isentrope, an eighth of
 * that heat at most, so that a cell (four nodes) keeps at least half. What
 * is returned is tallied as viscous heat. */
#include <math.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "hotspot/minmax.h"
#include "isentrope.h"
#include "remap_return.h"

/* as in remap_momentum.c: no sinking of reads under selects, no jump
 * threading (src/solver/README.md) */
#pragma GCC optimize("no-tree-sink", "no-thread-jumps")

#pragma GCC diagnostic ignored "-Wpsabi" /* as in strength.c */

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

/* The four nodes of cell (ca, cb) in gathering order (across a periodic
 * edge the last node is the image of node 0, exchange_nodes). */
static inline void cell_nodes(const hs_fields *f, const hs_sweep *w, long ca, long cb,
                              size_t nodes[4])
{
    for (int q = 0; q < 4; ++q)
        nodes[q] = sweep_node(f, w, ca + (q & 1), cb + (q >> 1));
}

/* Does cell row o touch a flagged node row (o or o + 1; across a periodic
 * edge a ghost row's flag is its image's, exchange_nodes)? */
static inline bool near_active(const unsigned char *active, long o)
{
    return active[o] || active[o + 1];
}

/* The row kernels for the nodes and cells away from the mesh's edges (no
 * edge to map, no image to read): the arrays as restrict parameters offset to the
 * row's first node (n) or cell (k), selects for the cells that are void,
 * ivdep for the strides along and across (sa, sb in the node arrays, ca,
 * cb in the cell arrays; as in remap_cells.c's face_row), so that they
 * vectorise. Each gives exactly what the per-node or per-cell code
 * (node_take, cell_gather) gives. */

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

/* The per-node and per-cell code, for any node or cell (those at the
 * edges; the kernels above do the others). */
static void node_take(hs_solver *s, const hs_sweep *w, long a, long b, const sweep_edges *e,
                      double *take)
{
    const size_t n = sweep_node(&s->f, w, a, b);
    if (take[n] == 0.0)
        return;
    const double thermal = node_material_sum(s, w, a, b, e, s->f.heat);
    take[n] = thermal > 0.0 ? hs_max(take[n], -0.125 * thermal) / thermal : 0.0;
}

static void cell_gather(hs_solver *s, const hs_sweep *w, long ca, long cb, const double *gain,
                        const double *take)
{
    hs_fields *f = &s->f;
    const size_t k = sweep_cell(f, w, ca, cb);
    if (f->vf_1[k] <= HS_VF_MIN)
        return;
    size_t nodes[4];
    cell_nodes(f, w, ca, cb, nodes);
    const double heat = f->heat[k];
    double add = 0.0;
    for (int q = 0; q < 4; ++q)
        add += gain[nodes[q]] + take[nodes[q]] * heat;
    f->e_1[k] += add;
    /* the remap's share of shock and jet dissipation */
    f->heat_visc[k] += add;
}

/* Where DeBar's return takes place, for the row functions below: the
 * sweep's extents, strides and work arrays. */
typedef struct {
    long na, nb, last_a, last_b;
    ptrdiff_t sa, sb, ca, cb;
    double *gain, *take;
    const unsigned char *active;
    bool mg;
    hs_isentrope hc;
} return_rows;

/* Cell row o as the cell passes take it: whether it is visited at all
 * (next to a flagged node row), the cells they visit (box), and those that
 * the row kernels take (columns c0 .. c1, len of them, from node n and
 * cell k, if inner): the cells none of whose nodes is an image, a in
 * 0 .. last_a - 1 and b in 0 .. last_b - 1. */
typedef struct {
    bool visit, inner;
    sweep_box box;
    long c0, c1, len;
    size_t n, k;
} cell_span;

static inline cell_span cell_span_of(const hs_fields *f, const hs_sweep *w, const return_rows *q,
                                     long o, bool ghosts)
{
    cell_span c = {.visit = near_active(q->active, o)};
    if (!c.visit)
        return c;
    /* with ghosts: the ghost cells before a periodic edge too */
    const long a0 = ghosts && q->last_a < q->na ? -1 : 0;
    const long b0 = ghosts && q->last_b < q->nb ? -1 : 0;
    c.box = sweep_box_of(w, a0, q->na - 1, b0, q->nb - 1);
    c.inner = kernel_columns(w, o, 0, q->last_a - 1, 0, q->last_b - 1, &c.c0, &c.c1);
    if (c.inner) {
        c.len = c.c1 - c.c0 + 1;
        c.n = hs_n(f, c.c0, o);
        c.k = hs_c(f, c.c0, o);
    }
    return c;
}

/* The heat of cell row o's cells next to a node that takes (0 elsewhere),
 * once per cell: heat_row marks those cells away from the edges and
 * zeroes the others, then only the marked ones and the edges get
 * cell_heat. Reads the takes of node rows o and o + 1 before take_pass_row
 * turns them into shares. Across a periodic edge the ghost cells get their
 * heat too (o = -1 is the ghost row), from their own state and nodes,
 * which hold their images: what the nodes at the edge read, as a tile
 * would compute its ghosts' heat. */
static void heat_pass_row(hs_solver *s, const hs_sweep *w, const return_rows *q, long o)
{
    hs_fields *f = &s->f;
    const cell_span c = cell_span_of(f, w, q, o, true);
    if (!c.visit)
        return;
    if (c.inner) {
        heat_row(c.len, q->sa, q->sb, f->heat + c.k, q->take + c.n);
        if (q->mg) /* leaves no cell marked */
            heat_marked_row(c.len, &s->eos, q->hc, f->heat + c.k, f->rho_1 + c.k, f->vf_1 + c.k,
                            f->e_1 + c.k);
        else /* the span lies along memory from cell k */
            for (size_t k = c.k; k < c.k + (size_t)c.len; ++k)
                if (f->heat[k] == TAKES)
                    f->heat[k] = cell_heat(s, k);
    }
    const edge_runs e = edge_runs_of(c.box, c.inner, c.c0, c.c1);
    for (int r = 0; r < 2; ++r)
        for (long in = e.i0[r]; in <= e.i1[r]; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            const size_t k = sweep_cell(f, w, a, b);
            size_t nodes[4];
            cell_nodes(f, w, a, b, nodes);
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
    const edge_runs e = edge_runs_of(box4, inner, c0, c1);
    for (int r = 0; r < 2; ++r)
        for (long in = e.i0[r]; in <= e.i1[r]; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            node_take(s, w, a, b, edges, q->take);
        }
    if (s->par.bc_x == HS_BC_PERIODIC) /* the share of node 0's image, for the gathering */
        q->take[hs_n(f, (long)f->mesh.nx, o)] = q->take[hs_n(f, 0, o)];
}

/* Cell row o's cells gather from their four nodes (node rows o and o + 1,
 * their shares made). */
static void gather_pass_row(hs_solver *s, const hs_sweep *w, const return_rows *q, long o)
{
    hs_fields *f = &s->f;
    const cell_span c = cell_span_of(f, w, q, o, false);
    if (!c.visit)
        return;
    if (c.inner)
        gather_row(c.len, q->sa, q->sb, f->e_1 + c.k, f->heat_visc + c.k, f->vf_1 + c.k,
                   f->heat + c.k, q->gain + c.n, q->take + c.n);
    const edge_runs e = edge_runs_of(c.box, c.inner, c.c0, c.c1);
    for (int r = 0; r < 2; ++r)
        for (long in = e.i0[r]; in <= e.i1[r]; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            cell_gather(s, w, a, b, q->gain, q->take);
        }
}

/* The gains and takes of the nodes across the periodic edges, as a tile
 * would receive them from its neighbours: the last node (nx, or row ny) is
 * the image of the first, the ghost node before the first that of the last
 * real one (corners included: the rows first, then the columns of every
 * row), and so are the flags of node rows ny and -1. Not hs_exchange_nodes:
 * that copies node row ny into row 0, as the velocities' fill does, while
 * here row 0 is the one the sweep computed and row ny is left to be its
 * image. */
static void exchange_nodes(hs_solver *s, double *gain, double *take)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const bool per_x = s->par.bc_x == HS_BC_PERIODIC, per_y = s->par.bc_bottom == HS_BC_PERIODIC;
    if (per_y) {
        for (long i = 0; i < nx; ++i) {
            const size_t first = hs_n(f, i, 0), last = hs_n(f, i, ny - 1);
            gain[hs_n(f, i, ny)] = gain[first];
            take[hs_n(f, i, ny)] = take[first];
            gain[hs_n(f, i, -1)] = gain[last];
            take[hs_n(f, i, -1)] = take[last];
        }
        f->row_active[ny] = f->row_active[0];
        f->row_active[-1] = f->row_active[ny - 1];
    }
    if (per_x)
        for (long j = per_y ? -1 : 0; j <= ny; ++j) {
            const size_t first = hs_n(f, 0, j), last = hs_n(f, nx - 1, j);
            gain[hs_n(f, nx, j)] = gain[first];
            take[hs_n(f, nx, j)] = take[first];
            gain[hs_n(f, -1, j)] = gain[last];
            take[hs_n(f, -1, j)] = take[last];
        }
}

/* Node row 0's shares into its image, row ny (periodic in y), once row 0's
 * takes are shares and before the last cell row gathers. */
static void share_images_y(hs_solver *s, double *take)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    for (long i = 0; i <= nx; ++i)
        take[hs_n(f, i, ny)] = take[hs_n(f, i, 0)];
}

/* Return the kinetic energy the sweep dissipated at each node to its cells:
 * per node the energy per unit mass to add (gain) or the share of heat to
 * take (take: remap_momentum.c's lost_pass_row, fused into the sweep's
 * passes), then each cell gathers from its four nodes (no races). Sparse: a node whose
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
 * which reads the next block's takes, comes first, before a barrier (and,
 * periodic in y, the heat of the ghost row below row 0, by the block that
 * holds row 0); the gathering of each block's last row, which reads the
 * next block's shares (periodic in y, those of node row ny, which the block
 * that holds row 0 copies from it before the barrier), comes last, after
 * one. The node row past the last cell row (a mesh not periodic in y) is
 * the last block's. The results are those of the separate passes. */
void hs_return_kinetic_energy(hs_solver *s, const hs_sweep *w, const sweep_edges *edges)
{
    hs_fields *f = &s->f;
    const long na = w->n_along, nb = w->n_across;
    /* node rows: the cells of row j gather from rows j and j + 1 (row ny,
     * periodic in y, the image of row 0) */
    const bool per_y = s->par.bc_bottom == HS_BC_PERIODIC;
    const long ny = s->rows, last_y = per_y ? ny - 1 : ny;
    const bool mg = s->eos.kind == HS_EOS_MIE_GRUNEISEN;
    const return_rows q = {
        .na = na,
        .nb = nb,
        .last_a = edges->per_a ? na - 1 : na,
        .last_b = edges->per_b ? nb - 1 : nb,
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
    exchange_nodes(s, q.gain, q.take);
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
        const bool first = r0 == 0 && r0 <= r1; /* this block holds row 0 */
        if (r0 <= r1)
            heat_pass_row(s, w, &q, r1);
        if (first && per_y) /* the ghost row's heat, for node row 0's take */
            heat_pass_row(s, w, &q, -1);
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
        if (first && per_y && q.active[0])
            share_images_y(s, q.take);
#pragma omp barrier
        if (r0 <= r1 && !tail)
            gather_pass_row(s, w, &q, r1);
    }
}
