/* The microstructure stage as one unit: distribution -> diameters -> packed
 * pores -> CGAL non-overlap proof and gap statistics -> void fraction on the
 * solver mesh, with the report of DESIGN §6-7. */
#ifndef HOTSPOT_MICROSTRUCTURE_H
#define HOTSPOT_MICROSTRUCTURE_H

#include <stddef.h>

#include "hotspot/adapters/apollonius.h"
#include "hotspot/config.h"
#include "hotspot/distribution.h"
#include "hotspot/mesh.h"
#include "hotspot/packing.h"
#include "hotspot/voxelize.h"

enum { HS_SIZE_BINS = 24 };

typedef struct {
    /* sizes: number of pores per log-spaced diameter bin, placed vs target */
    size_t n_bins;
    double bin_lo[HS_SIZE_BINS], bin_hi[HS_SIZE_BINS];
    double count[HS_SIZE_BINS], expected[HS_SIZE_BINS];
    double ks_distance; /* Kolmogorov-Smirnov D of the diameters vs the target CDF */
    /* nearest-surface gaps (CGAL Apollonius graph) */
    hs_apollonius_stats graph;
    double gap_min, gap_p10, gap_median, gap_mean, gap_p90; /* m, over pores with a neighbour */
} hs_micro_stats;

typedef struct {
    hs_distribution dist; /* empty when the pores came from a list */
    hs_mesh mesh;
    hs_pore *pores; /* largest first */
    size_t n;
    double *nearest_gap;   /* per pore, m */
    double *void_fraction; /* [ny][nx] */
    int periodic_x;
    double width, height;
    double porosity_target, porosity_packed, porosity_resolved, porosity_voxel;
    unsigned long seed;
    double memory_bytes; /* the stage's estimated peak (memory.h) */
    hs_sample_stats sample;
    size_t trials, rejected;
    hs_voxel_stats voxel;
    hs_micro_stats stats;
    double wall_sample, wall_pack, wall_check, wall_voxel; /* s */
} hs_micro;

typedef struct {
    const char *vdb_path; /* also export the level set, or NULL */
    int skip_voxels;      /* pack and check only (benchmarks) */
} hs_micro_options;

/* Build the microstructure for a validated configuration. */
hs_status hs_micro_build(const hs_config *cfg, const hs_micro_options *opt, hs_micro *out,
                         hs_error *err);
void hs_micro_free(hs_micro *m);

/* The CGAL proof: every pore inside the slab in y (and x when walled), no
 * pair closer than min_gap, none hidden; fills nearest_gap and stats. */
hs_status hs_pack_check(const hs_pore *pores, size_t n, double width, double height, int periodic_x,
                        double min_gap, double *nearest_gap, hs_apollonius_stats *graph,
                        hs_error *err);

/* Size histogram and gap statistics for a placed set. dist may be NULL. */
void hs_micro_statistics(const hs_distribution *dist, const hs_pore *pores, size_t n,
                         const double *nearest_gap, hs_micro_stats *stats);

/* Read an x,y,d pore list (CSV with unit headers, e.g. x_um,y_um,d_um). */
hs_status hs_read_pore_list(const char *path, hs_pore **pores, size_t *n, hs_error *err);

#endif
