/* A run file reduced: one snapshot (default: the shock's arrival at the
 * free surface) read back and turned into its histogram, metrics and hot
 * spots (hotspot/reduce.h); written as DIR/histogram.csv, metrics.json and
 * hotspots.csv (DESIGN §9-10). */
#ifndef HOTSPOT_REDUCE_RUN_H
#define HOTSPOT_REDUCE_RUN_H

#include <cjson/cJSON.h>

#include "hotspot/io/run_io.h"
#include "hotspot/keys.h"
#include "hotspot/reduce.h"
#include "hotspot/subgrid.h"

typedef struct {
    char path[HS_PATH_MAX];
    hs_run_snapshot snap;
    hs_snapshot_view view;
    hs_histogram hist;
    hs_metrics metrics;
    hs_hotspots spots;
    /* with a sub-grid table (hs_reduce_options.subgrid): the model applied
     * (the view is its view), and the resolved and sub-grid parts */
    bool subgrid;
    hs_subgrid_applied sub;
    hs_metrics part_resolved, part_subgrid;
    size_t spots_resolved, spots_subgrid;
} hs_reduced_run;

/* snapshot < 0: the arrival (else the last). Bad files, snapshots or
 * options: HS_EINPUT. */
hs_status hs_reduce_run(const char *path, long snapshot, const hs_reduce_options *o,
                        hs_reduced_run *r, hs_error *err);
void hs_reduced_run_free(hs_reduced_run *r);

/* metrics.json's object: the metrics, the hot spots, the run and its
 * mass and energy budget. */
cJSON *hs_reduced_run_json(const hs_reduced_run *r, const hs_reduce_options *o);

/* DIR/histogram.csv, DIR/metrics.json, DIR/hotspots.csv, all or nothing. */
/* Whether the reduced snapshot is not the end its run asked for: the run
 * failed (its status is not "ok") or ran to the shock's arrival and never
 * saw it. why: one line for a warning. metrics.json's run.complete. */
bool hs_reduced_run_incomplete(const hs_reduced_run *r, char *why, size_t size);

hs_status hs_reduced_run_write(const hs_reduced_run *r, const hs_reduce_options *o,
                               const char *dir, hs_error *err);

#endif
