/* The run file (DESIGN §10): root attributes, the microstructure and mesh,
 * /fields/void_fraction (initial geometry), /snapshots/NNNNNN with the cell
 * fields, /history (one row per step) and a status attribute; an XDMF time
 * series beside it. Snapshots are written as the run goes, so a failed run
 * keeps its last good one. */
#ifndef HOTSPOT_IO_RUN_IO_H
#define HOTSPOT_IO_RUN_IO_H

#include <hdf5.h>
#include <stdbool.h>

#include "hotspot/error.h"
#include "hotspot/microstructure.h"

enum { HS_MAX_SNAPSHOTS = 10000, HS_HISTORY_COLUMNS = 7 };

typedef struct {
    hid_t file, snapshots;
    char path[HS_PATH_MAX + 32];
    hs_mesh mesh;
    size_t n_snapshots;
    double times[HS_MAX_SNAPSHOTS];
} hs_run_file;

/* micro: the microstructure (pores may be none); void0: [ny][nx]. */
hs_status hs_run_file_open(hs_run_file *rf, const char *path, const char *config_text,
                           const hs_micro *micro, const double *void0, hs_error *err);

/* One snapshot: n fields named names[k], each [ny][nx]. */
hs_status hs_run_file_snapshot(hs_run_file *rf, double time, long step, double shock_front,
                               const char *const *names, const double *const *fields, size_t n,
                               hs_error *err);

/* History rows (step, time_s, dt_s, mass_kg, kinetic_J, internal_J,
 * shock_front_m), the status text ("ok" or what failed), then close. */
hs_status hs_run_file_close(hs_run_file *rf, const double *history, size_t rows,
                            const char *status, hs_error *err);

/* The XDMF time series of a closed run file. */
hs_status hs_run_file_xdmf(const hs_run_file *rf, const char *xdmf_path, const char *h5_name,
                           const char *const *names, size_t n, hs_error *err);

/* One snapshot read back (run_read.c), with the mesh, the shock arrival
 * and the run's budget (first and last history rows). */
typedef struct {
    size_t nx, ny;
    double dx;
    bool periodic_x;
    long n_snapshots, arrival_snapshot, snapshot, steps;
    double time, arrival; /* s; arrival NaN if the run ended at a time */
    double *temperature, *void_fraction, *density, *shocked, *heat_plastic, *heat_viscous;
    double mass0, mass1, energy0, energy1; /* per unit depth */
    char *status;
    /* for the sub-grid model (NULL / 0 where the file lacks them): the
     * snapshot's pressure, the initial void fraction, the pores (x, y, r
     * rows, initial positions) and the resolved configuration text */
    double *pressure, *void0, *pores;
    size_t n_pores;
    char *config;
} hs_run_snapshot;

/* snapshot < 0: the one at the shock's arrival (else the last). A file that
 * is not a hotspot run, is truncated, or lacks the snapshot: HS_EINPUT. */
hs_status hs_run_read(const char *path, long snapshot, hs_run_snapshot *out, hs_error *err);
void hs_run_snapshot_free(hs_run_snapshot *r);

#endif
