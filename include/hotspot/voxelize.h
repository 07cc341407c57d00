/* From the pore list to the per-cell void area fraction on the solver mesh
 * (DESIGN §7). Pores at least min_cells_across cells across go through an
 * OpenVDB level set sampled on a supersampled grid and integrated by
 * marching squares (second order in the sample spacing); smaller pores are
 * deposited exactly (disk-cell intersection areas), so total porosity and
 * mean density stay exact while they are reported as under-resolved. */
#ifndef HOTSPOT_VOXELIZE_H
#define HOTSPOT_VOXELIZE_H

#include <stddef.h>

#include "hotspot/error.h"
#include "hotspot/mesh.h"
#include "hotspot/packing.h"

enum { HS_MAX_SUPERSAMPLE = 16 };

typedef struct {
    double min_cells_across; /* resolved: d >= this many cells (default 4) */
    int supersample; /* level-set samples per cell edge (default 4, at most HS_MAX_SUPERSAMPLE) */
    const char *vdb_path; /* write the level set here if not NULL */
} hs_voxel_params;

typedef struct {
    size_t n_resolved, n_subgrid;
    double area_exact;          /* sum of pi r^2, m^2 */
    double area_resolved_exact; /* the same over resolved pores */
    double area_voxel;          /* sum of void fraction x cell area */
    double area_voxel_resolved; /* the level-set path's share of it */
    size_t active_voxels;       /* level-set narrow band */
} hs_voxel_stats;

/* void_fraction: hs_mesh_cells(m) doubles, row-major [ny][nx]. */
hs_status hs_voxelize(const hs_mesh *m, const hs_pore *pores, size_t n, int periodic_x,
                      const hs_voxel_params *vp, double *void_fraction, hs_voxel_stats *stats,
                      hs_error *err);

/* Area of {phi < 0} in a unit square from its corner values (counter-
 * clockwise from (0,0)), linear along edges, saddles split by the mean. */
double hs_marching_square_area(const double phi[4]);

#endif
