/* The fixed uniform Eulerian mesh: square cells, row-major [ny][nx], j (y,
 * the shock direction) slow, i (x, lateral) fast (DESIGN §3). */
#ifndef HOTSPOT_MESH_H
#define HOTSPOT_MESH_H

#include <stddef.h>

#include "hotspot/error.h"

typedef struct {
    size_t nx, ny;
    double dx;        /* cell size, m */
    double origin[2]; /* lower-left corner, m */
} hs_mesh;

/* Cell index of (i, j). */
static inline size_t hs_cell(const hs_mesh *m, size_t i, size_t j)
{
    return j * m->nx + i;
}

static inline size_t hs_mesh_cells(const hs_mesh *m)
{
    return m->nx * m->ny;
}

/* A mesh of width x height in cells of size cell; the slab must hold a whole
 * number of cells each way (to 1e-6 of a cell). */
hs_status hs_mesh_make(hs_mesh *m, double width, double height, double cell, hs_error *err);

#endif
