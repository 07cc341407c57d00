/* A set of output files written as one: each is written under a temporary
 * name beside its final one and renamed only when all succeeded, so a
 * failing command leaves the last good outputs and nothing half-written. */
#ifndef HOTSPOT_IO_OUTPUTS_H
#define HOTSPOT_IO_OUTPUTS_H

#include <stdbool.h>

#include "hotspot/error.h"
#include "hotspot/keys.h"

enum { HS_MAX_OUTPUTS = 32 };

typedef struct {
    size_t n;
    char final[HS_MAX_OUTPUTS][HS_PATH_MAX];
    char temp[HS_MAX_OUTPUTS][HS_PATH_MAX + 32];
} hs_outputs;

void hs_outputs_init(hs_outputs *o);
/* Register a final path; returns the temporary path to write, or NULL when
 * the set is full. */
const char *hs_outputs_add(hs_outputs *o, const char *final_path);
/* Rename every temporary file onto its final name, all or none: nothing
 * moves when a final name is a folder or an input, and a rename failing
 * part-way puts back the files it replaced. */
hs_status hs_outputs_commit(hs_outputs *o, hs_error *err);
/* Remove the temporary files. */
void hs_outputs_abort(hs_outputs *o);
/* Remove FINAL.part<PID> beside final_path for every PID that no longer
 * exists (and settle a FINAL.old<PID>), as hs_outputs_add does: for a file
 * that a command may not write itself this time (a run's checkpoint). */
void hs_outputs_remove_stale(const char *final_path);

/* Once at start-up: SIGINT, SIGTERM and SIGHUP remove every temporary file
 * of the sets not yet committed or aborted, then end the program with that
 * signal. A set's add also removes FINAL.part<PID> files of processes that
 * no longer exist (left by SIGKILL or a crash). */
void hs_outputs_install_signal_cleanup(void);
/* Remove every temporary file of the sets not yet committed or aborted, for
 * an exit that cannot return through them (a library that exits: PLplot's
 * plexit, io/plot.c). Async-signal-safe. */
void hs_outputs_remove_temporaries(void);

/* Deferred stops (a run's time loop, run/simulate.c): while on, the first
 * SIGINT, SIGTERM or SIGHUP is only recorded, for the loop to stop at the
 * end of its step; a second one acts at once, as above (the same signal
 * again within a second is taken for the first delivered twice, and
 * ignored). Turning deferral
 * off with a stop still recorded acts on it then. hs_stop_requested: the
 * recorded signal, 0 if none; hs_stop_clear: forget it (handled). */
void hs_stop_defer(bool on);
int hs_stop_requested(void);
void hs_stop_clear(void);

/* Write text to a file. */
hs_status hs_write_text(const char *path, const char *text, hs_error *err);

#endif
