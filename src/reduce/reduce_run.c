/* A run file reduced (issue 5): the snapshot read back, its histogram,
 * metrics and hot spots, and the report files written all or nothing. */
#include "hotspot/reduce_run.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <stdlib.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "hotspot/io/outputs.h"
#include "hotspot/units.h"

/* The sub-grid model on the snapshot: the run's model, rho0, cv and resolve
 * from its configuration, the table checked against it. */
static hs_status apply_subgrid(hs_reduced_run *r, const hs_reduce_options *o, hs_error *err)
{
    const hs_run_snapshot *s = &r->snap;
    const char *table = o->subgrid_path ? o->subgrid_path : "the sub-grid table";
    if (!s->config || !s->pressure || !s->void0 || !s->pores)
        return hs_fail(err, HS_EINPUT,
                       "%s: --subgrid needs the run's configuration, pressure, initial void "
                       "fraction and pores; this file lacks one",
                       r->path);
    char strength[32], rho0_text[64], cv_text[64], resolve_text[64];
    hs_config_text_value(s->config, "run", "strength", strength, sizeof strength);
    hs_config_text_value(s->config, "material", "rho0", rho0_text, sizeof rho0_text);
    hs_config_text_value(s->config, "material", "cv", cv_text, sizeof cv_text);
    hs_config_text_value(s->config, "mesh", "resolve", resolve_text, sizeof resolve_text);
    const int model = strcmp(strength, "sgl") == 0     ? HS_STRENGTH_SGL
                      : strcmp(strength, "hydro") == 0 ? HS_STRENGTH_HYDRO
                                                       : HS_STRENGTH_NONE;
    hs_status st = hs_subgrid_table_matches(o->subgrid, table, s->config, model, err);
    double rho0 = NAN, cv = NAN, resolve = NAN;
    if (st == HS_OK)
        st = hs_parse_quantity(rho0_text, HS_DIM_DENSITY, &rho0, err);
    if (st == HS_OK)
        st = hs_parse_quantity(cv_text, HS_DIM_SPECIFIC_HEAT, &cv, err);
    if (st == HS_OK)
        st = hs_parse_quantity(resolve_text, HS_DIM_NONE, &resolve, err);
    if (st != HS_OK)
        return st;
    if (isfinite(o->subgrid_resolve))
        resolve = o->subgrid_resolve; /* --resolve */
    hs_pore *pores = malloc((s->n_pores ? s->n_pores : 1) * sizeof *pores);
    if (!pores)
        return hs_fail(err, HS_ERUN, "out of memory for %zu pores", s->n_pores);
    for (size_t p = 0; p < s->n_pores; ++p)
        pores[p] = (hs_pore){.x = s->pores[3 * p], .y = s->pores[3 * p + 1],
                             .r = s->pores[3 * p + 2]};
    st = hs_subgrid_apply(o->subgrid, model, &r->view, s->pressure, s->void0, rho0, cv, pores,
                          s->n_pores, resolve, &r->sub, err);
    free(pores);
    if (st != HS_OK)
        return st;
    r->subgrid = true;
    r->view = r->sub.view;
    return HS_OK;
}

/* The resolved and sub-grid parts: sums, histogram shares, hot spots. */
static hs_status subgrid_parts(hs_reduced_run *r, hs_error *err)
{
    const size_t grid = r->view.nx * r->view.ny, all = hs_view_cells(&r->view);
    hs_metrics_part(&r->part_resolved, &r->metrics, &r->view, 0, grid);
    hs_metrics_part(&r->part_subgrid, &r->metrics, &r->view, grid, all);
    hs_histogram *h = &r->hist;
    if (h->n && !(h->area_subgrid = calloc(h->n, sizeof *h->area_subgrid)))
        return hs_fail(err, HS_ERUN, "out of memory");
    const double dx2 = r->view.dx * r->view.dx;
    for (size_t k = grid; k < all && h->n; ++k) {
        if (!hs_cell_counts(&r->view, k))
            continue;
        const double T = r->view.temperature[k];
        long b = lround(floor((T - h->T_lo[0]) / h->bin_width));
        b = b < 0 ? 0 : b >= (long)h->n ? (long)h->n - 1 : b;
        while (b > 0 && T < h->T_lo[b])
            --b;
        while (b + 1 < (long)h->n && T >= h->T_hi[b])
            ++b;
        h->area_subgrid[b] += (1.0 - r->view.void_fraction[k]) * dx2;
    }
    const size_t n = r->sub.n_spots;
    double *xy = malloc(2 * (n ? n : 1) * sizeof *xy);
    size_t *fc = malloc(2 * (n ? n : 1) * sizeof *fc);
    hs_status st = xy && fc ? HS_OK : hs_fail(err, HS_ERUN, "out of memory");
    for (size_t p = 0; st == HS_OK && p < n; ++p) {
        xy[p] = r->sub.spot[p].x;
        xy[n + p] = r->sub.spot[p].y;
        fc[p] = r->sub.spot[p].first;
        fc[n + p] = r->sub.spot[p].n;
    }
    r->spots_resolved = r->spots.n;
    if (st == HS_OK)
        st = hs_hotspots_add_parcels(&r->spots, &r->view, r->metrics.threshold, n, xy, xy + n, fc,
                                     fc + n, err);
    r->spots_subgrid = r->spots.n - r->spots_resolved;
    free(xy);
    free(fc);
    return st;
}

hs_status hs_reduce_run(const char *path, long snapshot, const hs_reduce_options *o,
                        hs_reduced_run *r, hs_error *err)
{
    memset(r, 0, sizeof *r);
    hs_status st = hs_reduce_options_check(o, err);
    if (st == HS_OK)
        st = hs_run_read(path, snapshot, &r->snap, err);
    if (st != HS_OK)
        return st;
    snprintf(r->path, sizeof r->path, "%s", path);
    const hs_run_snapshot *s = &r->snap;
    r->view = (hs_snapshot_view){s->nx,      s->ny,      s->dx,           s->periodic_x,
                                 s->temperature, s->void_fraction, s->density, s->shocked,
                                 s->heat_plastic, s->heat_viscous, 0};
    st = hs_snapshot_view_check(&r->view, err);
    if (st == HS_OK && o->subgrid)
        st = apply_subgrid(r, o, err);
    if (st == HS_OK)
        st = hs_histogram_build(&r->hist, &r->view, o->bin_width, err);
    if (st == HS_OK)
        st = hs_metrics_compute(&r->metrics, &r->view, &r->hist, o, err);
    if (st == HS_OK)
        st = hs_hotspots_find(&r->spots, &r->view, r->metrics.threshold, err);
    if (st == HS_OK && r->subgrid)
        st = subgrid_parts(r, err);
    if (st != HS_OK) {
        hs_reduced_run_free(r);
        return hs_wrap(err, "reduce %s", path);
    }
    return HS_OK;
}

bool hs_reduced_run_incomplete(const hs_reduced_run *r, char *why, size_t size)
{
    const hs_run_snapshot *s = &r->snap;
    char end[64];
    hs_config_text_value(s->config, "run", "end", end, sizeof end);
    if (s->status && strcmp(s->status, "ok") != 0)
        snprintf(why, size, "the run did not finish (%s); snapshot %ld at %.4g ns is before its end",
                 s->status, s->snapshot, 1e9 * s->time);
    else if (strcmp(end, "shock") == 0 && s->arrival_snapshot < 0)
        snprintf(why, size, "the shock never reached the free surface; snapshot %ld at %.4g ns",
                 s->snapshot, 1e9 * s->time);
    else
        return false;
    return true;
}

void hs_reduced_run_free(hs_reduced_run *r)
{
    hs_subgrid_applied_free(&r->sub);
    hs_hotspots_free(&r->spots);
    hs_histogram_free(&r->hist);
    hs_run_snapshot_free(&r->snap);
}

cJSON *hs_reduced_run_json(const hs_reduced_run *r, const hs_reduce_options *o)
{
    cJSON *j = hs_metrics_json(&r->metrics, &r->spots, o);
    if (!j)
        return NULL;
    const hs_run_snapshot *s = &r->snap;
    cJSON *run = cJSON_AddObjectToObject(j, "run");
    cJSON_AddStringToObject(run, "file", r->path);
    cJSON_AddNumberToObject(run, "snapshot", (double)s->snapshot);
    cJSON_AddNumberToObject(run, "time_s", s->time);
    if (isfinite(s->arrival))
        cJSON_AddNumberToObject(run, "shock_arrival_s", s->arrival);
    else
        cJSON_AddNullToObject(run, "shock_arrival_s");
    cJSON_AddNumberToObject(run, "steps", (double)s->steps);
    cJSON_AddStringToObject(run, "status", s->status ? s->status : "unknown");
    char why[HS_ERROR_MSG + 128];
    cJSON_AddBoolToObject(run, "complete", !hs_reduced_run_incomplete(r, why, sizeof why));
    cJSON *b = cJSON_AddObjectToObject(j, "budget");
    cJSON_AddNumberToObject(b, "mass_start_kg_per_m", s->mass0);
    cJSON_AddNumberToObject(b, "mass_end_kg_per_m", s->mass1);
    cJSON_AddNumberToObject(b, "mass_drift", s->mass0 > 0 ? s->mass1 / s->mass0 - 1.0 : 0.0);
    cJSON_AddNumberToObject(b, "energy_start_J_per_m", s->energy0);
    cJSON_AddNumberToObject(b, "energy_end_J_per_m", s->energy1);
    cJSON_AddNumberToObject(b, "energy_drift",
                            s->energy0 > 0 ? s->energy1 / s->energy0 - 1.0 : 0.0);
    if (r->subgrid) {
        const hs_subgrid_stats *x = &r->sub.stats;
        cJSON *g = cJSON_AddObjectToObject(j, "subgrid");
        cJSON_AddStringToObject(g, "table", o->subgrid_path ? o->subgrid_path : "");
        cJSON_AddNumberToObject(g, "resolve_cells", x->resolve);
        cJSON_AddNumberToObject(g, "unresolved_pores", (double)x->unresolved);
        cJSON_AddNumberToObject(g, "shocked_pores", (double)x->shocked);
        cJSON_AddNumberToObject(g, "neighbourhoods", (double)x->groups);
        cJSON_AddNumberToObject(g, "scaled_down", (double)x->scaled);
        cJSON_AddNumberToObject(g, "outside_table", (double)x->clamped);
        cJSON_AddNumberToObject(g, "no_ring", (double)x->empty);
        cJSON_AddNumberToObject(g, "heat_solver_J_per_m", x->heat_solver);
        cJSON_AddNumberToObject(g, "heat_table_J_per_m", x->heat_table);
        cJSON_AddNumberToObject(g, "heat_placed_J_per_m", x->heat_placed);
        cJSON_AddNumberToObject(g, "lift_mean_K",
                                x->lifted ? x->lift_sum / (double)x->lifted : 0.0);
        cJSON_AddItemToObject(g, "resolved", hs_part_json(&r->part_resolved, r->spots_resolved));
        cJSON_AddItemToObject(g, "subgrid", hs_part_json(&r->part_subgrid, r->spots_subgrid));
    }
    return j;
}

hs_status hs_reduced_run_write(const hs_reduced_run *r, const hs_reduce_options *o,
                               const char *dir, hs_error *err)
{
    if (mkdir(dir, 0777) != 0 && errno != EEXIST)
        return hs_fail(err, HS_ERUN, "%s: cannot create folder: %s", dir, strerror(errno));
    hs_outputs out;
    hs_outputs_init(&out);
    char hist[HS_PATH_MAX], metrics[HS_PATH_MAX], spots[HS_PATH_MAX];
    snprintf(hist, sizeof hist, "%s/histogram.csv", dir);
    snprintf(metrics, sizeof metrics, "%s/metrics.json", dir);
    snprintf(spots, sizeof spots, "%s/hotspots.csv", dir);
    hs_status st = hs_write_histogram_csv(hs_outputs_add(&out, hist), &r->hist, err);
    if (st == HS_OK)
        st = hs_write_hotspots_csv(hs_outputs_add(&out, spots), &r->spots, err);
    if (st == HS_OK) {
        cJSON *j = hs_reduced_run_json(r, o);
        st = j ? hs_write_json(hs_outputs_add(&out, metrics), j, err)
               : hs_fail(err, HS_ERUN, "%s: out of memory", metrics);
        cJSON_Delete(j);
    }
    if (st == HS_OK)
        st = hs_outputs_commit(&out, err);
    else
        hs_outputs_abort(&out);
    return st;
}
