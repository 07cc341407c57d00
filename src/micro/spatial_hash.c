/* Multi-level spatial hash: see include/hotspot/spatial_hash.h.
 * Largest-first insertion means every stored disk is at least as large as
 * the one queried, so each non-empty level is scanned over at most 3 x 3
 * cells: the query costs O(levels), independent of the size spread. */
#include "hotspot/spatial_hash.h"

#include <math.h>
#include <stdlib.h>

static inline size_t level_of(const hs_spatial_hash *h, double r)
{
    const double ratio = 2.0 * r / h->c0;
    if (ratio <= 1.0)
        return 0;
    size_t k = (size_t)ceil(log2(ratio));
    return k < HS_HASH_LEVELS ? k : HS_HASH_LEVELS - 1;
}

static inline size_t bucket(const hs_spatial_hash *h, size_t level, long ix, long iy)
{
    uint64_t key = (uint64_t)ix * 0x9E3779B97F4A7C15ull;
    key ^= (uint64_t)iy * 0xC2B2AE3D27D4EB4Full;
    key ^= (uint64_t)level * 0x165667B19E3779F9ull;
    key ^= key >> 31;
    key *= 0xD6E8FEB86659FD93ull;
    key ^= key >> 32;
    return (size_t)key & h->mask;
}

int hs_hash_init(hs_spatial_hash *h, const hs_pore *pores, size_t capacity, double d_small,
                 double width, int periodic_x)
{
    h->pores = pores;
    h->width = width;
    h->periodic_x = periodic_x;
    h->c0 = d_small > 0.0 ? d_small : 1e-9;
    for (size_t k = 0; k < HS_HASH_LEVELS; ++k) {
        h->count[k] = 0;
        h->rmax[k] = 0.0;
    }
    size_t buckets = 1024;
    while (buckets < 2 * capacity)
        buckets *= 2;
    h->mask = buckets - 1;
    h->head = malloc(buckets * sizeof *h->head);
    h->next = malloc((capacity ? capacity : 1) * sizeof *h->next);
    if (!h->head || !h->next) {
        hs_hash_free(h);
        return -1;
    }
    for (size_t b = 0; b < buckets; ++b)
        h->head[b] = UINT32_MAX;
    return 0;
}

void hs_hash_free(hs_spatial_hash *h)
{
    free(h->head);
    free(h->next);
    h->head = NULL;
    h->next = NULL;
}

void hs_hash_insert(hs_spatial_hash *h, size_t index)
{
    const hs_pore *p = &h->pores[index];
    const size_t k = level_of(h, p->r);
    const double c = ldexp(h->c0, (int)k);
    const size_t b = bucket(h, k, (long)floor(p->x / c), (long)floor(p->y / c));
    h->next[index] = h->head[b];
    h->head[b] = (uint32_t)index;
    h->count[k] += 1;
    if (p->r > h->rmax[k])
        h->rmax[k] = p->r;
}

/* Scan one level around (x, y) without periodic images. */
static bool level_overlaps(const hs_spatial_hash *h, size_t k, double x, double y, double r,
                           double gap)
{
    const double c = ldexp(h->c0, (int)k);
    const double reach = r + h->rmax[k] + gap;
    const long i0 = (long)floor((x - reach) / c), i1 = (long)floor((x + reach) / c);
    const long j0 = (long)floor((y - reach) / c), j1 = (long)floor((y + reach) / c);
    for (long j = j0; j <= j1; ++j)
        for (long i = i0; i <= i1; ++i)
            for (uint32_t q = h->head[bucket(h, k, i, j)]; q != UINT32_MAX; q = h->next[q]) {
                const hs_pore *o = &h->pores[q];
                const double dx = o->x - x, dy = o->y - y, sep = o->r + r + gap;
                if (dx * dx + dy * dy < sep * sep)
                    return true;
            }
    return false;
}

bool hs_hash_overlaps(const hs_spatial_hash *h, double x, double y, double r, double gap)
{
    for (size_t k = 0; k < HS_HASH_LEVELS; ++k) {
        if (h->count[k] == 0)
            continue;
        if (level_overlaps(h, k, x, y, r, gap))
            return true;
        if (!h->periodic_x)
            continue;
        const double reach = r + h->rmax[k] + gap;
        if (x - reach < 0.0 && level_overlaps(h, k, x + h->width, y, r, gap))
            return true;
        if (x + reach > h->width && level_overlaps(h, k, x - h->width, y, r, gap))
            return true;
    }
    return false;
}
