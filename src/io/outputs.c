/* All-or-nothing output sets: see include/hotspot/io/outputs.h. */
#include "hotspot/io/outputs.h"

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "hotspot/textfile.h"

/* ---- the temporary files alive in this process, for the signal handler -- */

enum { MAX_LIVE = 128 };
static char live_path[MAX_LIVE][HS_PATH_MAX + 32];
static volatile sig_atomic_t live_used[MAX_LIVE];

static void live_add(const char *path)
{
    for (int k = 0; k < MAX_LIVE; ++k)
        if (!live_used[k]) {
            snprintf(live_path[k], sizeof live_path[k], "%s", path);
            __atomic_signal_fence(__ATOMIC_SEQ_CST); /* the name before the flag */
            live_used[k] = 1;
            return;
        }
}

static void live_remove(const char *path)
{
    for (int k = 0; k < MAX_LIVE; ++k)
        if (live_used[k] && strcmp(live_path[k], path) == 0) {
            live_used[k] = 0;
            return;
        }
}

/* SIGINT, SIGTERM, SIGHUP: remove what is half-written (unlink is
 * async-signal-safe), then die of the signal as if uncaught, so the exit
 * status says which (130, 143, 129 in a shell). While stops are deferred
 * (a run's time loop), the first signal is only recorded. */
static volatile sig_atomic_t deferring, stop_signal;
static struct timespec stop_time; /* when stop_signal came */

void hs_outputs_remove_temporaries(void)
{
    for (int k = 0; k < MAX_LIVE; ++k)
        if (live_used[k])
            unlink(live_path[k]);
}

static void die_of(int sig)
{
    hs_outputs_remove_temporaries();
    signal(sig, SIG_DFL);
    raise(sig);
}

/* A repeat of the stop's own signal within a second is the same request
 * delivered twice (timeout(1), for one, signals its child and then the
 * child's process group): it is ignored. Another signal, or a repeat
 * later, ends the program at once. clock_gettime is async-signal-safe. */
static void on_signal(int sig)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (deferring && !stop_signal) {
        stop_time = now;
        stop_signal = sig;
        return;
    }
    if (deferring && sig == stop_signal &&
        (double)(now.tv_sec - stop_time.tv_sec) + 1e-9 * (double)(now.tv_nsec - stop_time.tv_nsec) <
            1.0)
        return;
    die_of(sig);
}

void hs_stop_defer(bool on)
{
    deferring = on;
    if (!on && stop_signal) {
        const int sig = stop_signal;
        stop_signal = 0;
        die_of(sig);
    }
}

int hs_stop_requested(void)
{
    return stop_signal;
}

void hs_stop_clear(void)
{
    stop_signal = 0;
}

void hs_outputs_install_signal_cleanup(void)
{
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
    for (size_t k = 0; k < sizeof sigs / sizeof sigs[0]; ++k) {
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(sigs[k], &sa, NULL);
    }
}

/* ---- stale temporary files of processes that died (SIGKILL, a crash) ---- */

/* Remove FINAL.part<PID> beside final_path for every PID that is no longer
 * a process: what a killed command left behind. A FINAL.old<PID> (a commit
 * killed part-way) is the previous FINAL: removed if FINAL exists, else
 * put back. */
void hs_outputs_remove_stale(const char *final_path)
{
    char dir[HS_PATH_MAX];
    hs_dirname(final_path, dir, sizeof dir);
    const char *slash = strrchr(final_path, '/');
    const char *base = slash ? slash + 1 : final_path;
    const size_t n = strlen(base);
    DIR *d = opendir(dir);
    if (!d)
        return;
    const struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        const bool part = strncmp(e->d_name + n, ".part", 5) == 0;
        if (strncmp(e->d_name, base, n) != 0 || (!part && strncmp(e->d_name + n, ".old", 4) != 0))
            continue;
        const char *digits = e->d_name + n + (part ? 5 : 4);
        char *end;
        const long pid = strtol(digits, &end, 10);
        if (end == digits || *end != '\0' || pid <= 0 || pid == (long)getpid())
            continue;
        if (kill((pid_t)pid, 0) == 0 || errno != ESRCH)
            continue; /* alive (or not ours to ask): leave it */
        char path[2 * HS_PATH_MAX + 8];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (part || access(final_path, F_OK) == 0)
            unlink(path);
        else
            rename(path, final_path);
    }
    closedir(d);
}

/* ---- the set ---------------------------------------------------------- */

void hs_outputs_init(hs_outputs *o)
{
    o->n = 0;
}

const char *hs_outputs_add(hs_outputs *o, const char *final_path)
{
    if (o->n == HS_MAX_OUTPUTS)
        return NULL;
    snprintf(o->final[o->n], sizeof o->final[o->n], "%s", final_path);
    snprintf(o->temp[o->n], sizeof o->temp[o->n], "%s.part%ld", final_path, (long)getpid());
    hs_outputs_remove_stale(final_path);
    live_add(o->temp[o->n]);
    return o->temp[o->n++];
}

static void forget(hs_outputs *o)
{
    for (size_t k = 0; k < o->n; ++k)
        live_remove(o->temp[k]);
    o->n = 0;
}

/* Every check first (no final name may be a folder or one of the inputs),
 * then each existing final file is kept under a backup name (a hard link:
 * the final name never goes missing) while the new ones move in; if a
 * rename fails part-way, the finals already moved get their old files (or
 * nothing) back. */
hs_status hs_outputs_commit(hs_outputs *o, hs_error *err)
{
    hs_status st = HS_OK;
    for (size_t k = 0; st == HS_OK && k < o->n; ++k) {
        struct stat sb;
        if (lstat(o->final[k], &sb) == 0 && S_ISDIR(sb.st_mode))
            st = hs_fail(err, HS_ERUN, "%s: is a folder; no output was moved into place",
                         o->final[k]);
        else if (hs_is_input_file(o->final[k]))
            st = hs_fail(err, HS_EINPUT,
                         "%s: is one of this command's inputs; not replaced (choose another output "
                         "name)",
                         o->final[k]);
    }
    if (st != HS_OK) {
        hs_outputs_abort(o);
        return st;
    }
    char backup[HS_MAX_OUTPUTS][HS_PATH_MAX + 32];
    bool had_old[HS_MAX_OUTPUTS];
    size_t moved = 0;
    for (; moved < o->n; ++moved) {
        const size_t k = moved;
        snprintf(backup[k], sizeof backup[k], "%s.old%ld", o->final[k], (long)getpid());
        had_old[k] = access(o->final[k], F_OK) == 0;
        if (had_old[k] && link(o->final[k], backup[k]) != 0 &&
            rename(o->final[k], backup[k]) != 0) {
            st = hs_fail(err, HS_ERUN, "%s: cannot keep the previous file: %s", o->final[k],
                         strerror(errno));
            break;
        }
        if (rename(o->temp[k], o->final[k]) != 0) {
            st = hs_fail(err, HS_ERUN, "%s: cannot move into place: %s", o->final[k],
                         strerror(errno));
            if (had_old[k])
                rename(backup[k], o->final[k]);
            break;
        }
    }
    if (st != HS_OK) {
        for (size_t q = 0; q < moved; ++q) {
            if (had_old[q])
                rename(backup[q], o->final[q]);
            else
                unlink(o->final[q]);
        }
        for (size_t q = moved; q < o->n; ++q)
            unlink(o->temp[q]);
        forget(o);
        return st;
    }
    for (size_t k = 0; k < o->n; ++k)
        if (had_old[k])
            unlink(backup[k]);
    forget(o);
    return HS_OK;
}

void hs_outputs_abort(hs_outputs *o)
{
    for (size_t k = 0; k < o->n; ++k)
        unlink(o->temp[k]);
    forget(o);
}

hs_status hs_write_text(const char *path, const char *text, hs_error *err)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return hs_fail(err, HS_ERUN, "%s: cannot write: %s", path, strerror(errno));
    const bool written = fputs(text, f) >= 0 && !ferror(f);
    if (fclose(f) != 0 || !written)
        return hs_fail(err, HS_ERUN, "%s: write failed: %s", path, strerror(errno));
    return HS_OK;
}
