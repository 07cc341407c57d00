/* Internal to the momentum remap: what DeBar's return (remap_return.c)
 * shares with the sweep that finds each node's loss (remap_momentum.c). */
#ifndef HOTSPOT_SOLVER_REMAP_RETURN_H
#define HOTSPOT_SOLVER_REMAP_RETURN_H

#include "remap.h"

/* How the cells around a node continue past the mesh's edges along and
 * across a sweep: periodic, mirrored by a wall, or not at all. */
typedef struct {
    bool per_a, per_b;
    bool wall_a0, wall_a1, wall_b0, wall_b1; /* low and high edges */
} sweep_edges;

/* Sum over the material cells around node (a, b) of their mass, or (given
 * heat) of their mass times their heat; across a periodic edge the ghost
 * cells, which hold their images as a tile's would (the cell sweep's
 * halos; the heat: heat_pass_row). A node on a wall counts its interior
 * cells' images behind the wall: it stands for its mirror half too, so the
 * kinetic energy it loses (its whole mass's) is shared with the images, and
 * the interior takes its own half (before, it took all, and the cells along
 * a wall at x heated twice as much as those on a mirror plane inside a
 * periodic mesh). */
static inline double node_material_sum(const hs_solver *s, const hs_sweep *w, long a, long b,
                                       const sweep_edges *e, const double *heat)
{
    const hs_fields *f = &s->f;
    double sum = 0.0;
    const bool inside = a > 0 && a < w->n_along && b > 0 && b < w->n_across;
    for (int db = -1; db <= 0; ++db)
        for (int da = -1; da <= 0; ++da) {
            long ca = a + da, cb = b + db;
            if (!inside && /* else the four cells are in the mesh: no edge to map */
                ((!e->per_a && !hs_edge_cell(&ca, w->n_along, false, e->wall_a0, e->wall_a1)) ||
                 (!e->per_b && !hs_edge_cell(&cb, w->n_across, false, e->wall_b0, e->wall_b1))))
                continue;
            const size_t k = sweep_cell(f, w, ca, cb);
            if (f->vf_1[k] > HS_VF_MIN)
                sum += f->post_mass[k] * (heat ? heat[k] : 1.0);
        }
    return sum;
}

/* A cell's term in node_material_sum: its weight if it holds material. */
static inline double material_term(double phi, double weight)
{
    return phi > HS_VF_MIN ? weight : 0.0;
}

/* The columns [*c0, *c1] of memory row o that a kernel takes, given the
 * ranges of a and b it takes; false if none. */
static inline bool kernel_columns(const hs_sweep *w, long o, long a0, long a1, long b0, long b1,
                                  long *c0, long *c1)
{
    const bool x = w->dir == 0;
    const long lo = x ? b0 : a0, hi = x ? b1 : a1; /* the row's range */
    *c0 = x ? a0 : b0;
    *c1 = x ? a1 : b1;
    return o >= lo && o <= hi && *c0 <= *c1;
}

/* The columns of a row's box [i0, i1] that its row kernel (columns c0 ..
 * c1, kernel_columns) did not take, left to the per-node or per-cell code:
 * two runs, i0 .. c0 - 1 and c1 + 1 .. i1, or the whole box and an empty
 * run where the kernel took none. */
typedef struct {
    long i0[2], i1[2];
} edge_runs;

static inline edge_runs edge_runs_of(sweep_box box, bool inner, long c0, long c1)
{
    if (!inner)
        return (edge_runs){{box.i0, 1}, {box.i1, 0}};
    return (edge_runs){{box.i0, c1 + 1}, {c0 - 1, box.i1}};
}

/* Return what each node lost or gained in kinetic energy (gain and take,
 * which the sweep left in node_mass_pre and the sweep's mat_flux, with
 * row_active flagging the node rows that have any) to its cells. */
void hs_return_kinetic_energy(hs_solver *s, const hs_sweep *w, const sweep_edges *edges);

#endif
