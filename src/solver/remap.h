/* Internal to the remap: a sweep direction as (along, across) coordinates
 * over the cell, node and face arrays. */
#ifndef HOTSPOT_SOLVER_REMAP_H
#define HOTSPOT_SOLVER_REMAP_H

#include "hotspot/solver.h"

typedef struct {
    int dir;        /* 0: x, 1: y */
    long n_along;   /* cells along the sweep */
    long n_across;  /* cells across */
    double *flux;   /* face volume fluxes of this direction */
    double *mass_flux, *mat_flux;
} hs_sweep;

static inline void sweep_ij(const hs_sweep *w, long a, long b, long *i, long *j)
{
    *i = w->dir == 0 ? a : b;
    *j = w->dir == 0 ? b : a;
}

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

void hs_sweep_cells(hs_solver *s, const hs_sweep *w, bool first);
void hs_sweep_momentum(hs_solver *s, const hs_sweep *w);
/* The window's top face in a y sweep (quiescent.c). */
void hs_quiescent_inflow(hs_solver *s, const hs_sweep *w);

#endif
