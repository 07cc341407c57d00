/* Memory estimates: see include/hotspot/memory.h. The costs below are
 * estimates from peak resident sizes (/usr/bin/time -f %M) of `hotspot
 * pack examples/hns-slab.ini` on this project's machine:
 *   mesh.cell = 20 nm, 40 nm (0.94 M, 0.23 M cells; 1939 pores):
 *     338 MB, 106 MB: ~330 B per cell with the level set at supersample 4;
 *   150 x 100 um at 200 nm, 100 nm (0.38 M, 1.5 M cells; 73 893 pores):
 *     89 MB, 161 MB: ~64 B per cell without resolved pores, ~470 B per pore.
 * The level set's share grows with the supersampling squared. A run adds
 * the solver's fields, the still material's initial state, its output
 * buffer, the history and the snapshot writer's chunk buffers
 * (src/io/h5.c: per thread two compressed chunks, a plain one and a
 * shuffled one, of at most 1 MiB each). */
#include "hotspot/memory.h"

#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdio.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "hotspot/fields.h"
#include "hotspot/solver.h"

static const double BASE_BYTES = 40e6;          /* the program and its libraries */
static const double BYTES_PER_PORE = 600.0;     /* sampling, packing, CGAL, lists */
static const double VOXEL_BASE_PER_CELL = 80.0; /* void fraction and scratch */
static const double LEVEL_SET_PER_CELL = 300.0; /* at supersample 4 */

double hs_memory_limit(const hs_config *cfg)
{
    if (isfinite(cfg->run.memory_limit))
        return cfg->run.memory_limit;
    const double pages = (double)sysconf(_SC_PHYS_PAGES), page = (double)sysconf(_SC_PAGESIZE);
    return pages > 0 && page > 0 ? 0.8 * pages * page : INFINITY;
}

static double quantile_squared(double p, void *params)
{
    const double d = hs_dist_quantile(params, p);
    return d * d;
}

double hs_expected_pores(const hs_distribution *d, double target_area)
{
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
    gsl_function f = {quantile_squared, (void *)d};
    double mean_d2 = NAN, abserr;
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    if (!w || gsl_integration_qags(&f, 0.0, 1.0, 0.0, 1e-4, 200, w, &mean_d2, &abserr) != 0) {
        /* a slowly converging tail: the median's square, an upper estimate
         * of the count for the right-skewed distributions pores follow */
        const double m = hs_dist_quantile(d, 0.5);
        mean_d2 = m * m;
    }
    gsl_set_error_handler(old);
    gsl_integration_workspace_free(w);
    return mean_d2 > 0.0 ? target_area / (0.25 * M_PI * mean_d2) : INFINITY;
}

static hs_status verdict(const hs_config *cfg, hs_memory_estimate *e, const char *job,
                         const char *keys, hs_error *err)
{
    e->limit = hs_memory_limit(cfg);
    if (!(e->bytes <= e->limit))
        return hs_fail(err, HS_EINPUT,
                       "%s needs about %.3g GB (%.3g pores expected), more than [run] "
                       "memory_limit = %.3g GB%s; its size is set by %s",
                       job, 1e-9 * e->bytes, e->pores, 1e-9 * e->limit,
                       isfinite(cfg->run.memory_limit) ? "" : " (80% of this machine's memory)",
                       keys);
    return HS_OK;
}

hs_status hs_memory_check_micro(const hs_config *cfg, const hs_mesh *mesh,
                                const hs_distribution *dist, size_t n_pores, hs_memory_estimate *e,
                                hs_error *err)
{
    const double cells = (double)mesh->nx * (double)mesh->ny;
    e->pores =
        dist ? hs_expected_pores(dist, cfg->pores.porosity * cfg->slab.width * cfg->slab.height)
             : (double)n_pores;
    const double ss = (double)cfg->mesh.supersample / 4.0;
    e->bytes = BASE_BYTES + e->pores * BYTES_PER_PORE +
               cells * (VOXEL_BASE_PER_CELL + LEVEL_SET_PER_CELL * ss * ss);
    return verdict(cfg, e, "the microstructure",
                   "[slab] width and height, [mesh] cell and supersample, [pores] porosity and "
                   "distribution (or list)",
                   err);
}

hs_status hs_memory_check_run(const hs_config *cfg, const hs_mesh *mesh, size_t n_pores,
                              hs_memory_estimate *e, hs_error *err)
{
    const double cells = (double)mesh->nx * (double)mesh->ny;
    e->pores = (double)n_pores;
    double threads = 1.0;
#ifdef _OPENMP
    threads = (double)omp_get_max_threads();
#endif
    /* with the still material's initial state, kept whenever a window is
     * used */
    e->bytes = BASE_BYTES + (double)hs_fields_bytes(mesh) + (double)hs_quiescent_bytes(mesh) +
               cells * (double)(HS_OUT_COUNT + 2) * sizeof(double) + e->pores * BYTES_PER_PORE +
               threads * 4.0 * 1048576.0;
    return verdict(cfg, e, "the run", "[slab] width and height, [mesh] cell", err);
}
