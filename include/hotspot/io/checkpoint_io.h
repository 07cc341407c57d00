/* Checkpoints (DESIGN §15): the whole state of a run in progress, in a file
 * of its own beside the run file (STEM.h5.checkpoint), written under a
 * temporary name and renamed into place, so that a kill at any moment
 * leaves the previous checkpoint or the new one, whole. It holds the
 * solver's state (solver.h: hs_solver_state_*), the snapshots written so
 * far (copied from the run file), the history rows so far, the index of
 * the next snapshot and the resolved configuration. A restart rebuilds
 * the initial state from the same configuration, then takes the
 * checkpoint's state and snapshots: the run goes on bitwise as if never
 * stopped. */
#ifndef HOTSPOT_IO_CHECKPOINT_IO_H
#define HOTSPOT_IO_CHECKPOINT_IO_H

#include "hotspot/error.h"
#include "hotspot/io/run_io.h"
#include "hotspot/solver.h"

typedef struct {
    double *history; /* rows x HS_HISTORY_COLUMNS */
    size_t rows;
    long next_snapshot; /* index of the next snapshot due */
    double wall_s;      /* wall seconds the run has taken so far */
} hs_checkpoint_loop;

/* Write the checkpoint file at path (a temporary name: the caller renames
 * it): the state of s, the snapshots of the open run file rf, the loop's
 * state and the configuration text. */
hs_status hs_checkpoint_write(const char *path, hs_solver *s, const hs_run_file *rf,
                              const char *config_text, const hs_checkpoint_loop *loop,
                              hs_error *err);

/* Restart: check that the checkpoint at path was written by config_text
 * (all keys but [run] checkpoint, threads and memory_limit, which do not
 * change the answer), load its state into s (initialized from the same
 * configuration), copy its snapshots into the open run file rf and its
 * history into loop->history (malloc'd). A missing file, another
 * configuration or another mesh: HS_EINPUT, one line. */
hs_status hs_checkpoint_read(const char *path, const char *config_text, hs_solver *s,
                             hs_run_file *rf, hs_checkpoint_loop *loop, hs_error *err);

#endif
