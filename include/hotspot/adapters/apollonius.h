/* CGAL's Apollonius graph (additively weighted Delaunay graph) of a set of
 * disjoint disks, behind a C interface. For disjoint disks each disk's
 * nearest neighbour by surface gap |ci - cj| - ri - rj is one of its
 * Apollonius neighbours, so the graph yields exact nearest-surface gaps and,
 * by checking every graph edge, an independent proof that no two disks come
 * closer than a given gap. Periodic in x is handled with image disks. */
#ifndef HOTSPOT_ADAPTERS_APOLLONIUS_H
#define HOTSPOT_ADAPTERS_APOLLONIUS_H

#include <stddef.h>

#include "hotspot/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The CGAL version built against (for hotspot --version). */
const char *hs_cgal_version(void);

typedef struct {
    size_t n_pores;     /* disks analysed */
    size_t n_images;    /* periodic image disks added */
    size_t n_hidden;    /* disks CGAL found hidden (contained in another): overlap */
    size_t n_pairs;     /* distinct neighbour pairs among the original disks */
    double mean_degree; /* mean number of distinct neighbours per disk */
    double min_gap;     /* smallest surface gap over all neighbour pairs (m) */
    size_t min_pair[2]; /* the pair that has it */
} hs_apollonius_stats;

/* xyr: n rows of (x, y, r) in metres. width: slab width, used when
 * periodic_x != 0 (x is then taken modulo width, minimum image).
 * gap[i]: surface gap from disk i to its nearest neighbour (HUGE_VAL if none);
 * nearest[i]: that neighbour's index (SIZE_MAX if none); either may be NULL.
 * Returns HS_OK, or HS_ERUN with a message if CGAL fails. Overlap is not an
 * error here: the caller compares stats.min_gap and n_hidden with its rule. */
hs_status hs_apollonius_gaps(const double *xyr, size_t n, double width, int periodic_x, double *gap,
                             size_t *nearest, hs_apollonius_stats *stats, hs_error *err);

#ifdef __cplusplus
}
#endif
#endif
