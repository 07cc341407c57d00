/* One simulation to a run file (DESIGN §10): the solver stepped to [run]
 * end (a time, or the detected shock arrival at the free surface),
 * snapshots evenly in time plus one at the arrival, the per-step history,
 * an XDMF time series and the resolved configuration, all under temporary
 * names and moved into place together. A guard failure keeps what was
 * written (the file's status attribute says what failed) and returns
 * HS_ERUN with the result filled.
 *
 * Checkpoints (DESIGN §15): every [run] checkpoint of wall-clock time, and
 * when SIGINT, SIGTERM or SIGHUP arrives, the run's whole state goes to
 * stem.h5.checkpoint (include/hotspot/io/checkpoint_io.h). A signal stops
 * the run at the end of its step: the checkpoint is written, the temporary
 * outputs are removed and HS_ESTOPPED is returned. A run that ends (done or
 * failed) removes the checkpoint. restart: continue from the checkpoint,
 * to the same fields, bitwise, as a run never stopped. */
#ifndef HOTSPOT_RUN_H
#define HOTSPOT_RUN_H

#include <stdbool.h>

#include "hotspot/config.h"
#include "hotspot/error.h"
#include "hotspot/microstructure.h"

typedef struct {
    const char *stem;  /* writes stem.h5, stem.xdmf, stem.config.ini */
    const char *label; /* progress lines: "hotspot LABEL: step ..." */
    bool progress;     /* progress with step, time and ETA on stderr */
    bool restart;      /* continue from stem.h5.checkpoint (checkpoint_io.h) */
} hs_run_options;

typedef struct {
    long steps;
    double t, arrival; /* s; arrival NaN when the run ended at a time */
    size_t snapshots, nx, ny;
    double mass_drift, energy_drift, wall_s, grind_ns; /* grind: per stepped cell */
    double stepped; /* share of the cells x steps stepped (the rest was still material) */
    bool failed; /* a guard stopped the run (err says where) */
    double memory_bytes; /* estimated peak (memory.h) */
} hs_run_result;

hs_status hs_run_simulation(const hs_config *cfg, const hs_micro *m, const hs_run_options *o,
                            hs_run_result *r, hs_error *err);

/* The attributes run files carry besides DESIGN §10's: root
 * "shock_arrival_s" (NaN if none) and "arrival_snapshot" (index, -1). */

#endif
