/* A multi-level spatial hash for disks whose sizes span decades: level k
 * has square cells of size c0 2^k and holds the disks with c0 2^(k-1) < 2r
 * <= c0 2^k, hashed by (level, cell) into one bucket table. An overlap query
 * visits, per non-empty level, only the cells within r + r_level + gap. */
#ifndef HOTSPOT_SPATIAL_HASH_H
#define HOTSPOT_SPATIAL_HASH_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "hotspot/packing.h"

enum { HS_HASH_LEVELS = 48 };

typedef struct {
    const hs_pore *pores; /* storage owned by the caller */
    double width;
    int periodic_x;
    double c0;
    size_t count[HS_HASH_LEVELS];
    double rmax[HS_HASH_LEVELS];
    uint32_t *head; /* bucket -> first disk, UINT32_MAX if empty */
    uint32_t *next; /* disk -> next disk in its bucket */
    size_t mask;
} hs_spatial_hash;

/* Room for capacity disks, the smallest of diameter d_small. */
int hs_hash_init(hs_spatial_hash *h, const hs_pore *pores, size_t capacity, double d_small,
                 double width, int periodic_x);
void hs_hash_free(hs_spatial_hash *h);

/* Insert pores[index]. */
void hs_hash_insert(hs_spatial_hash *h, size_t index);

/* Does a disk (x, y, r) come closer than gap to any stored disk? */
bool hs_hash_overlaps(const hs_spatial_hash *h, double x, double y, double r, double gap);

#endif
