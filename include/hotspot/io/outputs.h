/* A set of output files written as one: each is written under a temporary
 * name beside its final one and renamed only when all succeeded, so a
 * failing command leaves the last good outputs and nothing half-written. */
#ifndef HOTSPOT_IO_OUTPUTS_H
#define HOTSPOT_IO_OUTPUTS_H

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

/* Once at start-up: SIGINT, SIGTERM and SIGHUP remove every temporary file
 * of the sets not yet committed or aborted, then end the program with that
 * signal. A set's add also removes FINAL.part<PID> files of processes that
 * no longer exist (left by SIGKILL or a crash). */
void hs_outputs_install_signal_cleanup(void);

/* Write text to a file. */
hs_status hs_write_text(const char *path, const char *text, hs_error *err);

#endif
