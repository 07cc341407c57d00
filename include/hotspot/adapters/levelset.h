/* OpenVDB behind a C interface: disks (cylindrical pores, plane strain) are
 * rasterized as spheres centred in the z = 0 plane into a narrow-band level
 * set, whose z = 0 slice is the signed distance to the nearest circle inside
 * the band (negative inside a pore). The voxelizer (src/micro/voxelize.c)
 * turns nodal distances into cell area fractions. */
#ifndef HOTSPOT_ADAPTERS_LEVELSET_H
#define HOTSPOT_ADAPTERS_LEVELSET_H

#include <stddef.h>

#include "hotspot/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The OpenVDB library's version (for hotspot --version). */
const char *hs_openvdb_version(void);

typedef struct hs_levelset hs_levelset;

/* xyr: n rows (x, y, r) in metres, every r >= 1.5 voxel. Voxel (i, j, 0) sits
 * at world (i voxel, j voxel, 0). periodic_x: disks that reach within the
 * band of x = 0 or x = width are also rasterized at x -+ width. */
hs_status hs_levelset_build(const double *xyr, size_t n, double voxel, double width, int periodic_x,
                            hs_levelset **out, hs_error *err);

/* phi[j*ni + i] = signed distance (m) at voxel (i0 + i, j0 + j, 0), for
 * i < ni, j < nj; +-(half band) outside the band. Safe to call from several
 * threads at once. */
void hs_levelset_sample(const hs_levelset *ls, long i0, long j0, size_t ni, size_t nj, double *phi);

/* Active voxels in the narrow band (a cost figure for reports). */
size_t hs_levelset_active_voxels(const hs_levelset *ls);

/* Write the grid (name "pores") as an OpenVDB file. */
hs_status hs_levelset_write_vdb(const hs_levelset *ls, const char *path, hs_error *err);

void hs_levelset_free(hs_levelset *ls);

#ifdef __cplusplus
}
#endif
#endif
