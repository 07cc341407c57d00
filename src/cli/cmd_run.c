/* hotspot run CONFIG.ini [-o run.h5] [section.key=value ...]: one
 * simulation. Packs the pores (unless [pores] distribution = none), runs the
 * hydrocode to [run] end (a time, or until the detected shock reaches the
 * free surface), writing snapshots evenly in time, the per-step history and
 * an XDMF time series. A guard failure keeps the snapshots written so far,
 * records what failed in the file's status attribute and exits 1. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "cli.h"
#include "hotspot/clock.h"
#include "hotspot/io/outputs.h"
#include "hotspot/io/run_io.h"
#include "hotspot/solver.h"

static void usage(FILE *out)
{
    fprintf(out, "usage: hotspot run CONFIG.ini [-o run.h5] [section.key=value ...]\n"
                 "  One simulation: pack (unless [pores] distribution = none), run to [run] end,\n"
                 "  write run.h5 (snapshots, history), run.xdmf and run.config.ini.\n");
}

static hs_status build_scene(const hs_config *cfg, hs_micro *m, hs_error *err)
{
    if (!hs_config_no_pores(cfg))
        return hs_micro_build(cfg, NULL, m, err);
    memset(m, 0, sizeof *m);
    m->width = cfg->slab.width;
    m->height = cfg->slab.height;
    m->periodic_x = cfg->slab.bc_x == HS_BC_PERIODIC;
    hs_status st = hs_mesh_make(&m->mesh, m->width, m->height, cfg->mesh.cell, err);
    if (st != HS_OK)
        return hs_keyset_fail(&cfg->keys, hs_config_key(cfg, "mesh", "cell"), err, "%s",
                              err->msg);
    return HS_OK;
}

typedef struct {
    double *rows;
    size_t n, cap;
} history;

static void history_add(history *h, const hs_solver *s, double front)
{
    if (h->n == h->cap) {
        h->cap = h->cap ? 2 * h->cap : 1024;
        h->rows = realloc(h->rows, h->cap * HS_HISTORY_COLUMNS * sizeof *h->rows);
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

int hs_cmd_run(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    hs_cli_args args;
    hs_status st = hs_cli_parse(argc, argv, "run", false, &args, &err);
    if (st != HS_OK || args.help || !args.config) {
        if (st == HS_OK)
            usage(args.help ? stdout : stderr);
        hs_cli_args_free(&args);
        return st != HS_OK ? hs_cli_fail("run", &err) : args.help ? 0 : 2;
    }
    hs_config cfg;
    st = hs_cli_config(args.config, args.overrides, args.n_overrides, &cfg, &err);
    char stem[HS_PATH_MAX];
    hs_cli_stem(args.output ? args.output : "run.h5", stem, sizeof stem);
    hs_cli_args_free(&args);
    if (st != HS_OK)
        return hs_cli_fail("run", &err);
    if (isnan(cfg.run.end_time) && !(cfg.impact.up > 0.0)) {
        hs_keyset_fail(&cfg.keys, hs_config_key(&cfg, "run", "end"), &err,
                       "end = shock needs [impact] up > 0; give a time");
        return hs_cli_fail("run", &err);
    }
#ifdef _OPENMP
    if (cfg.run.threads > 0)
        omp_set_num_threads((int)cfg.run.threads);
#endif
    const double wall0 = hs_now();
    hs_micro m;
    if (build_scene(&cfg, &m, &err) != HS_OK)
        return hs_cli_fail("run", &err);
    hs_solver s;
    if (hs_solver_init(&s, &cfg, &m.mesh, m.void_fraction, &err) != HS_OK) {
        hs_micro_free(&m);
        return hs_cli_fail("run", &err);
    }
    const size_t cells = hs_mesh_cells(&m.mesh);
    double *buffer = malloc((size_t)HS_OUT_COUNT * cells * sizeof *buffer);
    hs_solver_output(&s, HS_OUT_VOID_FRACTION, buffer);
    char *config_text = hs_config_echo(&cfg);
    hs_outputs out;
    hs_outputs_init(&out);
    char h5[HS_PATH_MAX + 8], xdmf[HS_PATH_MAX + 8], ini[HS_PATH_MAX + 16];
    snprintf(h5, sizeof h5, "%s.h5", stem);
    snprintf(xdmf, sizeof xdmf, "%s.xdmf", stem);
    snprintf(ini, sizeof ini, "%s.config.ini", stem);
    hs_run_file rf;
    st = hs_run_file_open(&rf, hs_outputs_add(&out, h5), config_text, &m, buffer, &err);
    if (st != HS_OK) {
        hs_outputs_abort(&out);
        return hs_cli_fail("run", &err);
    }

    const bool to_shock = isnan(cfg.run.end_time);
    const double t_end = to_shock ? cfg.slab.height / hs_eos_hugoniot(&s.eos, cfg.impact.up, 0.0).us
                                  : cfg.run.end_time;
    const long n_snap = cfg.run.snapshots;
    long next = 0;
    history hist = {NULL, 0, 0};
    hs_budget b0 = hs_solver_budget(&s);
    char status[HS_ERROR_MSG + 16] = "ok";
    hs_status run_status = HS_OK;
    double arrival = NAN, last_report = hs_now();
    const bool progress = isatty(STDERR_FILENO);
    for (;;) {
        const double t_next = n_snap > 1 ? t_end * (double)next / (double)(n_snap - 1) : t_end;
        if (next < n_snap && s.t >= t_next * (1.0 - 1e-12)) {
            if ((run_status = snapshot(&rf, &s, hs_shock_front(&s), buffer, &err)) != HS_OK)
                break;
            ++next;
            if (!to_shock && next == n_snap)
                break;
            continue;
        }
        double dt_max = next < n_snap ? t_next - s.t : INFINITY;
        if (!to_shock)
            dt_max = fmin(dt_max, t_end - s.t);
        if ((run_status = hs_hydro_step(&s, dt_max, &err)) != HS_OK)
            break;
        const double front = hs_shock_front(&s);
        history_add(&hist, &s, front);
        if (to_shock && front >= hs_free_surface(&s) - 2.0 * m.mesh.dx) {
            arrival = s.t;
            run_status = snapshot(&rf, &s, front, buffer, &err);
            break;
        }
        if (s.step >= cfg.run.max_steps) {
            run_status = hs_fail(&err, HS_ERUN, "step %ld, t = %.6g s: [run] max_steps reached",
                                 s.step, s.t);
            break;
        }
        if (progress && hs_now() - last_report > 1.0) {
            last_report = hs_now();
            const double frac = to_shock ? front / cfg.slab.height : s.t / t_end;
            fprintf(stderr, "\rhotspot run: step %ld, t = %.4g ns, %.0f%%, ETA %.0f s   ", s.step,
                    s.t * 1e9, 100.0 * frac,
                    frac > 0 ? (hs_now() - wall0) * (1.0 - frac) / frac : 0.0);
        }
    }
    if (progress)
        fprintf(stderr, "\n");
    if (run_status != HS_OK)
        snprintf(status, sizeof status, "failed: %s", err.msg);
    hs_error close_err = {HS_OK, ""};
    const char *names[HS_OUT_COUNT];
    for (int k = 0; k < HS_OUT_COUNT; ++k)
        names[k] = hs_output_name((hs_output_field)k);
    hs_status cst = hs_run_file_close(&rf, hist.rows, hist.n, status, &close_err);
    if (cst == HS_OK)
        cst = hs_run_file_xdmf(&rf, hs_outputs_add(&out, xdmf), strrchr(h5, '/') ? strrchr(h5, '/') + 1 : h5,
                               names, HS_OUT_COUNT, &close_err);
    if (cst == HS_OK)
        cst = hs_write_text(hs_outputs_add(&out, ini), config_text, &close_err);
    if (cst == HS_OK)
        cst = hs_outputs_commit(&out, &close_err);
    else
        hs_outputs_abort(&out);
    const hs_budget b1 = hs_solver_budget(&s);
    const double wall = hs_now() - wall0;
    printf("hotspot run: %s.h5: %ld steps, t = %.6g ns, %zu snapshots, %zu x %zu cells\n", stem,
           s.step, s.t * 1e9, rf.n_snapshots, m.mesh.nx, m.mesh.ny);
    if (to_shock)
        printf("  shock reached the free surface at %.6g ns\n", arrival * 1e9);
    printf("  mass drift %.2e, total energy drift %.2e\n", b1.mass / b0.mass - 1.0,
           (b1.kinetic + b1.internal) / (b0.kinetic + b0.internal) - 1.0);
    printf("  wall time %.2f s, %.1f ns per cell per step\n", wall,
           s.step ? 1e9 * wall / ((double)s.step * (double)cells) : 0.0);
    free(hist.rows);
    free(buffer);
    free(config_text);
    hs_solver_free(&s);
    hs_micro_free(&m);
    if (cst != HS_OK)
        return hs_cli_fail("run", &close_err);
    if (run_status != HS_OK) {
        fprintf(stderr, "hotspot run: %s (last good snapshot kept in %s.h5)\n", err.msg, stem);
        return 1;
    }
    return 0;
}
