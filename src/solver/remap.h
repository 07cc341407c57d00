/* Internal to the remap: a sweep direction as (along, across) coordinates
 * over the cell, node and face arrays. */
#ifndef HOTSPOT_SOLVER_REMAP_H
#define HOTSPOT_SOLVER_REMAP_H

#include <stddef.h>

#include "hotspot/solver.h"

typedef struct {
    int dir;       /* 0: x, 1: y */
    long n_along;  /* cells along the sweep */
    long n_across; /* cells across */
    double *flux;  /* face volume fluxes of this direction */
    double *mass_flux, *mat_flux;
} hs_sweep;

static inline size_t sweep_cell(const hs_fields *f, const hs_sweep *w, long a, long b)
{
    return w->dir == 0 ? hs_c(f, a, b) : hs_c(f, b, a);
}

/* Face a sits between cells a - 1 and a along the sweep; node layout. */
static inline size_t sweep_face(const hs_fields *f, const hs_sweep *w, long a, long b)
{
    return w->dir == 0 ? hs_n(f, a, b) : hs_n(f, b, a);
}

static inline size_t sweep_node(const hs_fields *f, const hs_sweep *w, long a, long b)
{
    return w->dir == 0 ? hs_n(f, a, b) : hs_n(f, b, a);
}

/* Loops over a box of (a, b) run along memory whatever the direction: rows
 * j outer (shared among threads), i inner. */
typedef struct {
    long o0, o1, i0, i1;
} sweep_box;

static inline sweep_box sweep_box_of(const hs_sweep *w, long a0, long a1, long b0, long b1)
{
    return w->dir == 0 ? (sweep_box){b0, b1, a0, a1} : (sweep_box){a0, a1, b0, b1};
}

static inline void sweep_ab(const hs_sweep *w, long o, long in, long *a, long *b)
{
    *a = w->dir == 0 ? in : o;
    *b = w->dir == 0 ? o : in;
}

/* One step along and across the sweep in the cell and the node (face)
 * arrays. Loops run along memory whatever the direction (rows j outer, i
 * inner), so a neighbour along or across is the index plus a stride that
 * is constant in the loop: no direction test inside it. */
static inline ptrdiff_t sweep_cell_along(const hs_fields *f, const hs_sweep *w)
{
    return w->dir == 0 ? 1 : (ptrdiff_t)f->sx;
}

static inline ptrdiff_t sweep_cell_across(const hs_fields *f, const hs_sweep *w)
{
    return w->dir == 0 ? (ptrdiff_t)f->sx : 1;
}

static inline ptrdiff_t sweep_node_along(const hs_fields *f, const hs_sweep *w)
{
    return w->dir == 0 ? 1 : (ptrdiff_t)f->snx;
}

static inline ptrdiff_t sweep_node_across(const hs_fields *f, const hs_sweep *w)
{
    return w->dir == 0 ? (ptrdiff_t)f->snx : 1;
}

void hs_sweep_cells(hs_solver *s, const hs_sweep *w, bool first);
void hs_sweep_momentum(hs_solver *s, const hs_sweep *w);
/* The window's top face in a y sweep (quiescent.c). */
void hs_quiescent_inflow(hs_solver *s, const hs_sweep *w);

#endif
