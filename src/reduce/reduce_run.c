/* A run file reduced (issue 5): the snapshot read back, its histogram,
 * metrics and hot spots, and the report files written all or nothing. */
#include "hotspot/reduce_run.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "hotspot/io/outputs.h"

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
                                 s->heat_plastic, s->heat_viscous};
    st = hs_snapshot_view_check(&r->view, err);
    if (st == HS_OK)
        st = hs_histogram_build(&r->hist, &r->view, o->bin_width, err);
    if (st == HS_OK)
        st = hs_metrics_compute(&r->metrics, &r->view, &r->hist, o, err);
    if (st == HS_OK)
        st = hs_hotspots_find(&r->spots, &r->view, r->metrics.threshold, err);
    if (st != HS_OK) {
        hs_reduced_run_free(r);
        return hs_wrap(err, "reduce %s", path);
    }
    return HS_OK;
}

void hs_reduced_run_free(hs_reduced_run *r)
{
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
    cJSON *b = cJSON_AddObjectToObject(j, "budget");
    cJSON_AddNumberToObject(b, "mass_start_kg_per_m", s->mass0);
    cJSON_AddNumberToObject(b, "mass_end_kg_per_m", s->mass1);
    cJSON_AddNumberToObject(b, "mass_drift", s->mass0 > 0 ? s->mass1 / s->mass0 - 1.0 : 0.0);
    cJSON_AddNumberToObject(b, "energy_start_J_per_m", s->energy0);
    cJSON_AddNumberToObject(b, "energy_end_J_per_m", s->energy1);
    cJSON_AddNumberToObject(b, "energy_drift",
                            s->energy0 > 0 ? s->energy1 / s->energy0 - 1.0 : 0.0);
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
