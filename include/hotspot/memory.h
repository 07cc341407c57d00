/* Knowing a job's size before doing it (issue 15): the pores a distribution
 * will place, and the bytes the microstructure and the run will take, are
 * estimated first; a job estimated above the limit ([run] memory_limit,
 * else 80% of this machine's memory) is refused with one line naming the
 * keys that set its size. The per-cell and per-pore costs are estimates
 * from measured peak resident sizes (see memory.c), on the high side. */
#ifndef HOTSPOT_MEMORY_H
#define HOTSPOT_MEMORY_H

#include <stddef.h>

#include "hotspot/config.h"
#include "hotspot/distribution.h"
#include "hotspot/mesh.h"

typedef struct {
    double pores; /* expected number placed */
    double bytes; /* estimated peak */
    double limit; /* bytes */
} hs_memory_estimate;

/* [run] memory_limit, else 80% of the physical memory. */
double hs_memory_limit(const hs_config *cfg);
/* The number of pores of d whose disks fill target_area: target_area /
 * E[pi d^2 / 4], E[d^2] by GSL quadrature of the quantile squared. */
double hs_expected_pores(const hs_distribution *d, double target_area);
/* The microstructure stage for cfg on mesh: pores (n_pores when known, e.g.
 * a pore list; else expected from dist) and voxelization. */
hs_status hs_memory_check_micro(const hs_config *cfg, const hs_mesh *mesh,
                                const hs_distribution *dist, size_t n_pores, hs_memory_estimate *e,
                                hs_error *err);
/* A run on mesh with n_pores kept: the solver's fields (hs_fields_bytes),
 * the output buffer and the microstructure. */
hs_status hs_memory_check_run(const hs_config *cfg, const hs_mesh *mesh, size_t n_pores,
                              hs_memory_estimate *e, hs_error *err);

#endif
