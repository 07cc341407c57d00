/* The simulation stage: the solver driven to the end of a run, written as a
 * run file (include/hotspot/run.h). */
#include "hotspot/run.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hotspot/clock.h"
#include "hotspot/io/checkpoint_io.h"
#include "hotspot/io/h5.h"
#include "hotspot/io/outputs.h"
#include "hotspot/io/run_io.h"
#include "hotspot/memory.h"
#include "hotspot/solver.h"

typedef struct {
    double *rows;
    size_t n, cap;
} history;

static int history_add(history *h, const hs_solver *s, double front)
{
    if (h->n == h->cap) {
        const size_t cap = h->cap ? 2 * h->cap : 1024;
        double *rows = realloc(h->rows, cap * HS_HISTORY_COLUMNS * sizeof *rows);
        if (!rows)
            return -1;
        h->rows = rows;
        h->cap = cap;
    }
    const hs_budget b = hs_solver_budget(s);
    double *r = &h->rows[h->n++ * HS_HISTORY_COLUMNS];
    r[0] = (double)s->step;
    r[1] = s->t;
    r[2] = s->dt_prev;
    r[3] = b.mass;
    r[4] = b.kinetic;
    r[5] = b.internal;
    r[6] = isfinite(front) ? front : 0.0;
    return 0;
}

static hs_status snapshot(hs_run_file *rf, const hs_solver *s, double front, double *buffer,
                          hs_error *err)
{
    const size_t cells = hs_mesh_cells(&s->f.mesh);
    const char *names[HS_OUT_COUNT];
    const double *fields[HS_OUT_COUNT];
    for (int k = 0; k < HS_OUT_COUNT; ++k) {
        names[k] = hs_output_name((hs_output_field)k);
        fields[k] = buffer + (size_t)k * cells;
        hs_solver_output(s, (hs_output_field)k, buffer + (size_t)k * cells);
    }
    return hs_run_file_snapshot(rf, s->t, s->step, isfinite(front) ? front : 0.0, names, fields,
                                HS_OUT_COUNT, err);
}

static const char *signal_name(int sig)
{
    return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : sig == SIGHUP ? "SIGHUP" : "a signal";
}

/* The checkpoint (checkpoint_io.h) under its temporary name, renamed onto
 * path when whole. */
static hs_status checkpoint(const char *path, hs_solver *s, const hs_run_file *rf,
                            const char *config_text, const history *h, long next, double wall_s,
                            hs_error *err)
{
    hs_outputs out;
    hs_outputs_init(&out);
    const hs_checkpoint_loop loop = {h->rows, h->n, next, wall_s};
    hs_status st = hs_checkpoint_write(hs_outputs_add(&out, path), s, rf, config_text, &loop, err);
    if (st == HS_OK)
        return hs_outputs_commit(&out, err);
    hs_outputs_abort(&out);
    return st;
}

/* A run given up before its time loop: nothing of it is kept. */
static hs_status abandon(hs_outputs *out, double *buffer, char *config_text, hs_solver *s,
                         hs_status st)
{
    hs_outputs_abort(out);
    hs_stop_defer(false);
    free(buffer);
    free(config_text);
    hs_solver_free(s);
    return st;
}

hs_status hs_run_simulation(const hs_config *cfg, const hs_micro *m, const hs_run_options *o,
                            hs_run_result *r, hs_error *err)
{
    memset(r, 0, sizeof *r);
    r->arrival = NAN;
    r->nx = m->mesh.nx;
    r->ny = m->mesh.ny;
    const double wall0 = hs_now();
    hs_memory_estimate e;
    hs_status st = hs_memory_check_run(cfg, &m->mesh, m->n, &e, err);
    r->memory_bytes = e.bytes;
    if (st != HS_OK)
        return st;
    hs_solver s;
    st = hs_solver_init(&s, cfg, &m->mesh, m->void_fraction, err);
    if (st != HS_OK)
        return st;
    const size_t cells = hs_mesh_cells(&m->mesh);
    double *buffer = malloc((size_t)HS_OUT_COUNT * cells * sizeof *buffer);
    char *config_text = hs_config_echo(cfg);
    if (!buffer || !config_text) {
        free(buffer);
        free(config_text);
        hs_solver_free(&s);
        return hs_fail(err, HS_ERUN, "run: out of memory for %zu cells", cells);
    }
    hs_solver_output(&s, HS_OUT_VOID_FRACTION, buffer);
    const hs_budget b0 = hs_solver_budget(&s); /* the initial state's, restarted or not */
    hs_outputs out;
    hs_outputs_init(&out);
    char h5[HS_PATH_MAX + 8], xdmf[HS_PATH_MAX + 8], ini[HS_PATH_MAX + 16];
    snprintf(h5, sizeof h5, "%s.h5", o->stem);
    snprintf(xdmf, sizeof xdmf, "%s.xdmf", o->stem);
    snprintf(ini, sizeof ini, "%s.config.ini", o->stem);
    /* from the run file's creation on, SIGINT, SIGTERM and SIGHUP stop the
     * run at the end of a step (the loop checks) */
    hs_stop_defer(true);
    hs_run_file rf;
    st = hs_run_file_open(&rf, hs_outputs_add(&out, h5), config_text, m, buffer, err);
    if (st != HS_OK)
        return abandon(&out, buffer, config_text, &s, st);

    char ckpt[HS_PATH_MAX + 16];
    snprintf(ckpt, sizeof ckpt, "%s.h5.checkpoint", o->stem);
    /* a checkpoint's part file left by a process killed while writing it:
     * a run without checkpoints would otherwise never remove it */
    hs_outputs_remove_stale(ckpt);
    history hist = {NULL, 0, 0};
    long next = 0;
    double wall_before = 0.0;
    if (o->restart) {
        hs_checkpoint_loop loop;
        st = hs_checkpoint_read(ckpt, config_text, &s, &rf, &loop, err);
        if (st != HS_OK) {
            hs_error ignored;
            hs_run_file_close(&rf, NULL, 0, "failed: restart", &ignored);
            return abandon(&out, buffer, config_text, &s, st);
        }
        hist = (history){loop.history, loop.rows, loop.rows};
        next = loop.next_snapshot;
        wall_before = loop.wall_s;
    } else if (access(ckpt, F_OK) == 0) {
        fprintf(stderr, "hotspot %s: %s is there: this run starts afresh and replaces it "
                        "(--restart continues from it)\n", o->label, ckpt);
    }

    const bool to_shock = isnan(cfg->run.end_time);
    const double t_end = to_shock ? cfg->slab.height / hs_eos_hugoniot(&s.eos, cfg->impact.up, 0.0).us
                                  : cfg->run.end_time;
    const long n_snap = cfg->run.snapshots;
    long arrival_snapshot = -1;
    hs_status run_status = HS_OK;
    double last_report = hs_now(), last_checkpoint = hs_now();
    const double interval = cfg->run.checkpoint; /* NaN: none */
    bool stopped = false;
    for (;;) {
        const double t_next = n_snap > 1 ? t_end * (double)next / (double)(n_snap - 1) : t_end;
        if (next < n_snap && s.t >= t_next * (1.0 - 1e-12)) {
            if ((run_status = snapshot(&rf, &s, hs_shock_front(&s), buffer, err)) != HS_OK)
                break;
            ++next;
            if (!to_shock && next == n_snap)
                break;
            continue;
        }
        /* here the loop's state is all in s, hist, next and rf's snapshots:
         * a checkpoint of them restarts the loop at this point */
        const int sig = hs_stop_requested();
        if (sig || (interval > 0.0 && hs_now() - last_checkpoint >= interval)) {
            hs_error why = {HS_OK, ""};
            const hs_status cs = checkpoint(ckpt, &s, &rf, config_text, &hist, next,
                                            wall_before + hs_now() - wall0, &why);
            last_checkpoint = hs_now();
            if (sig) {
                hs_stop_clear();
                stopped = true;
                run_status =
                    cs != HS_OK
                        ? hs_fail(err, HS_ERUN, "stopped by %s at step %ld, but the checkpoint "
                                  "failed: %s", signal_name(sig), s.step, why.msg)
                        : hs_fail(err, HS_ESTOPPED, "stopped by %s at step %ld, t = %.6g ns; "
                                  "checkpoint %s written (--restart continues from it)",
                                  signal_name(sig), s.step, s.t * 1e9, ckpt);
                break;
            }
            if (cs != HS_OK)
                fprintf(stderr, "\nhotspot %s: warning: step %ld: %s (the run goes on)\n",
                        o->label, s.step, why.msg);
        }
        double dt_max = next < n_snap ? t_next - s.t : INFINITY;
        if (!to_shock)
            dt_max = fmin(dt_max, t_end - s.t);
        if ((run_status = hs_hydro_step(&s, dt_max, err)) != HS_OK)
            break;
        const double front = hs_shock_front(&s);
        if (history_add(&hist, &s, front)) {
            run_status = hs_fail(err, HS_ERUN, "run: out of memory for the history");
            break;
        }
        if (to_shock && front >= hs_free_surface(&s) - 2.0 * m->mesh.dx) {
            r->arrival = s.t;
            arrival_snapshot = (long)rf.n_snapshots;
            run_status = snapshot(&rf, &s, front, buffer, err);
            break;
        }
        if (s.step >= cfg->run.max_steps) {
            run_status = hs_fail(err, HS_ERUN, "step %ld, t = %.6g s: [run] max_steps reached",
                                 s.step, s.t);
            break;
        }
        if (o->progress && hs_now() - last_report > 1.0) {
            last_report = hs_now();
            const double frac = to_shock ? front / cfg->slab.height : s.t / t_end;
            fprintf(stderr, "\rhotspot %s: step %ld, t = %.4g ns, %.0f%%, ETA %.0f s   ",
                    o->label, s.step, s.t * 1e9, 100.0 * frac,
                    frac > 0 ? (hs_now() - wall0) * (1.0 - frac) / frac : 0.0);
        }
    }
    if (o->progress)
        fprintf(stderr, "\n");
    if (stopped) { /* the checkpoint holds it all: nothing else is kept */
        hs_error ignored;
        hs_run_file_close(&rf, hist.rows, hist.n, "stopped", &ignored);
        hs_outputs_abort(&out);
        r->steps = s.step;
        r->t = s.t;
        r->snapshots = rf.n_snapshots;
        free(hist.rows);
        free(buffer);
        free(config_text);
        hs_solver_free(&s);
        hs_stop_defer(false);
        return run_status;
    }
    char status[HS_ERROR_MSG + 16] = "ok";
    if (run_status != HS_OK)
        snprintf(status, sizeof status, "failed: %s", err->msg);
    hs_error close_err = {HS_OK, ""};
    const char *names[HS_OUT_COUNT];
    for (int k = 0; k < HS_OUT_COUNT; ++k)
        names[k] = hs_output_name((hs_output_field)k);
    hs_status cst = hs_h5_attr_double(rf.file, "shock_arrival_s", r->arrival, &close_err);
    if (cst == HS_OK)
        cst = hs_h5_attr_long(rf.file, "periodic_x", cfg->slab.bc_x == HS_BC_PERIODIC, &close_err);
    if (cst == HS_OK)
        cst = hs_h5_attr_long(rf.file, "arrival_snapshot", arrival_snapshot, &close_err);
    const hs_status closed = hs_run_file_close(&rf, hist.rows, hist.n, status, &close_err);
    if (cst == HS_OK)
        cst = closed;
    const char *base = strrchr(h5, '/') ? strrchr(h5, '/') + 1 : h5;
    if (cst == HS_OK)
        cst = hs_run_file_xdmf(&rf, hs_outputs_add(&out, xdmf), base, names, HS_OUT_COUNT,
                               &close_err);
    if (cst == HS_OK)
        cst = hs_write_text(hs_outputs_add(&out, ini), config_text, &close_err);
    if (cst == HS_OK)
        cst = hs_outputs_commit(&out, &close_err);
    else
        hs_outputs_abort(&out);
    if (cst == HS_OK)
        unlink(ckpt); /* the run file says how it ended: the checkpoint has served */
    const hs_budget b1 = hs_solver_budget(&s);
    r->steps = s.step;
    r->t = s.t;
    r->snapshots = rf.n_snapshots;
    r->mass_drift = b1.mass / b0.mass - 1.0;
    r->energy_drift = (b1.kinetic + b1.internal) / (b0.kinetic + b0.internal) - 1.0;
    r->wall_s = wall_before + hs_now() - wall0;
    r->grind_ns = s.step ? 1e9 * r->wall_s / s.cell_steps : 0.0;
    r->stepped = s.step ? s.cell_steps / ((double)s.step * (double)cells) : 1.0;
    r->failed = run_status != HS_OK;
    free(hist.rows);
    free(buffer);
    free(config_text);
    hs_solver_free(&s);
    hs_stop_defer(false); /* a signal after the last step ends the program here */
    if (cst != HS_OK) {
        *err = close_err;
        return cst;
    }
    return run_status;
}
