/* The microstructure stage: sample -> pack -> check -> voxelize for one
 * configuration (DESIGN §5-7). Each step's failure names the config key it
 * comes from. */
#include "hotspot/microstructure.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/clock.h"
#include "hotspot/gsl_errors.h"
#include "hotspot/memory.h"
#include "hotspot/rng.h"

enum { MAX_TRIALS_PER_PORE = 20000 };

static int descending_radius(const void *a, const void *b)
{
    const double x = ((const hs_pore *)a)->r, y = ((const hs_pore *)b)->r;
    return (x < y) - (x > y);
}

static hs_status load_distribution(const hs_config *cfg, hs_distribution *dist, hs_error *err)
{
    const hs_keyset *ks = &cfg->keys;
    const int key = hs_config_key(cfg, "pores", "distribution");
    hs_status st = hs_dist_load(dist, cfg->pores.distribution, err);
    if (st != HS_OK)
        return hs_keyset_fail(ks, key, err, "%s", err->msg);
    const bool lo_given = !isnan(cfg->pores.d_min), hi_given = !isnan(cfg->pores.d_max);
    if (lo_given || hi_given) {
        const double lo = lo_given ? cfg->pores.d_min : dist->lo;
        const double hi = hi_given ? cfg->pores.d_max : dist->hi;
        st = hs_dist_truncate(dist, lo, hi, err);
        if (st != HS_OK)
            return hs_keyset_fail(ks, hs_config_key(cfg, "pores", lo_given ? "d_min" : "d_max"),
                                  err, "%s", err->msg);
    }
    return HS_OK;
}

static hs_status place_pores(const hs_config *cfg, hs_micro *m, hs_error *err)
{
    const double slab_area = m->width * m->height;
    hs_status st;
    if (cfg->pores.list[0]) {
        st = hs_read_pore_list(cfg->pores.list, &m->pores, &m->n, err);
        if (st != HS_OK)
            return hs_keyset_fail(&cfg->keys, hs_config_key(cfg, "pores", "list"), err, "%s",
                                  err->msg);
        qsort(m->pores, m->n, sizeof *m->pores, descending_radius);
        double area = 0.0;
        for (size_t k = 0; k < m->n; ++k) {
            area += M_PI * m->pores[k].r * m->pores[k].r;
            if (m->periodic_x)
                m->pores[k].x -= m->width * floor(m->pores[k].x / m->width);
        }
        m->porosity_target = area / slab_area;
        hs_memory_estimate e;
        st = hs_memory_check_micro(cfg, &m->mesh, NULL, m->n, &e, err);
        m->memory_bytes = e.bytes;
        return st;
    }
    st = load_distribution(cfg, &m->dist, err);
    if (st != HS_OK)
        return st;
    /* the pores and the voxels' bytes before any is sampled */
    hs_memory_estimate e;
    st = hs_memory_check_micro(cfg, &m->mesh, &m->dist, 0, &e, err);
    m->memory_bytes = e.bytes;
    if (st != HS_OK)
        return st;
    gsl_rng *rng = hs_rng_new(m->seed);
    if (!rng)
        return hs_fail(err, HS_ERUN, "pack: out of memory");
    double t0 = hs_now();
    double *d = NULL;
    size_t n = 0;
    st =
        hs_sample_diameters(&m->dist, m->porosity_target * slab_area, rng, &d, &n, &m->sample, err);
    m->wall_sample = hs_now() - t0;
    if (st == HS_OK) {
        hs_pack_params pp = {m->width, m->height, m->periodic_x, cfg->pores.min_gap,
                             MAX_TRIALS_PER_PORE};
        hs_packing packing;
        t0 = hs_now();
        st = hs_pack(&pp, d, n, rng, &packing, err);
        m->wall_pack = hs_now() - t0;
        if (st == HS_OK) {
            m->pores = packing.pores;
            m->n = packing.n;
            m->trials = packing.trials;
            m->rejected = packing.rejected;
        }
    }
    free(d);
    gsl_rng_free(rng);
    if (st != HS_OK)
        return hs_keyset_fail(&cfg->keys, hs_config_key(cfg, "pores", "porosity"), err, "%s",
                              err->msg);
    return HS_OK;
}

hs_status hs_micro_build(const hs_config *cfg, const hs_micro_options *opt, hs_micro *m,
                         hs_error *err)
{
    memset(m, 0, sizeof *m);
    m->width = cfg->slab.width;
    m->height = cfg->slab.height;
    m->periodic_x = cfg->slab.bc_x == HS_BC_PERIODIC;
    m->seed = (unsigned long)cfg->pores.seed;
    m->porosity_target = cfg->pores.porosity;
    hs_status st = hs_mesh_make(&m->mesh, m->width, m->height, cfg->mesh.cell, err);
    if (st != HS_OK)
        return hs_keyset_fail(&cfg->keys, hs_config_key(cfg, "mesh", "cell"), err, "%s", err->msg);
    st = place_pores(cfg, m, err);
    if (st == HS_OK && hs_gsl_error_take(err, "pack: sampling the pore sizes"))
        st = HS_ERUN;
    if (st != HS_OK) {
        hs_micro_free(m);
        return st;
    }
    const double slab_area = m->width * m->height;
    double area = 0.0;
    for (size_t k = 0; k < m->n; ++k)
        area += M_PI * m->pores[k].r * m->pores[k].r;
    m->porosity_packed = area / slab_area;

    m->nearest_gap = malloc((m->n ? m->n : 1) * sizeof *m->nearest_gap);
    double t0 = hs_now();
    st = hs_pack_check(m->pores, m->n, m->width, m->height, m->periodic_x, cfg->pores.min_gap,
                       m->nearest_gap, &m->stats.graph, err);
    m->wall_check = hs_now() - t0;
    if (st != HS_OK) {
        if (cfg->pores.list[0])
            st = hs_keyset_fail(&cfg->keys, hs_config_key(cfg, "pores", "list"), err, "%s",
                                err->msg);
        hs_micro_free(m);
        return st;
    }
    hs_micro_statistics(cfg->pores.list[0] ? NULL : &m->dist, m->pores, m->n, m->nearest_gap,
                        &m->stats);

    if (!(opt && opt->skip_voxels)) {
        m->void_fraction = malloc(hs_mesh_cells(&m->mesh) * sizeof *m->void_fraction);
        if (!m->void_fraction) {
            hs_micro_free(m);
            return hs_fail(err, HS_ERUN, "voxelize: out of memory for %zu x %zu cells", m->mesh.nx,
                           m->mesh.ny);
        }
        hs_voxel_params vp = {cfg->mesh.resolve, (int)cfg->mesh.supersample,
                              opt ? opt->vdb_path : NULL};
        t0 = hs_now();
        st = hs_voxelize(&m->mesh, m->pores, m->n, m->periodic_x, &vp, m->void_fraction, &m->voxel,
                         err);
        m->wall_voxel = hs_now() - t0;
        if (st != HS_OK) {
            hs_micro_free(m);
            return st;
        }
        m->porosity_resolved = m->voxel.area_resolved_exact / slab_area;
        m->porosity_voxel = m->voxel.area_voxel / slab_area;
    }
    return HS_OK;
}

void hs_micro_free(hs_micro *m)
{
    hs_dist_free(&m->dist);
    free(m->pores);
    free(m->nearest_gap);
    free(m->void_fraction);
    m->pores = NULL;
    m->nearest_gap = NULL;
    m->void_fraction = NULL;
    m->n = 0;
}
