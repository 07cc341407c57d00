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

void hs_sweep_cells(hs_solver *s, const hs_sweep *w, bool first);
void hs_sweep_momentum(hs_solver *s, const hs_sweep *w);

#endif
