/* hotspot slab [CONFIG.ini] [-o DIR] [--micro micro.h5] [--subgrid TABLE.h5|off]
 * [section.key=value ...]:
 * the main job (issue 5). Pack the slab (or reuse a microstructure), run
 * strength `hydro` and `sgl` on the same microstructure until the shock
 * reaches the free surface, reduce both at that snapshot, compare them and
 * plot. Default configuration examples/hns-slab.ini. DIR (default
 * slab-out) gets micro.*, hydro.h5/.xdmf, sgl.h5/.xdmf, Hydro/ and SGL/
 * (histogram.csv, metrics.json, hotspots.csv), compare.json and the
 * figures. A short summary goes to stdout; progress to stderr when it is a
 * terminal. --restart resumes a job that was stopped or killed: a run
 * stage already complete with this configuration is kept, one with a
 * checkpoint continues from it, the rest run as usual. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "cli.h"
#include "hotspot/clock.h"
#include "hotspot/io/micro_io.h"
#include "hotspot/io/outputs.h"
#include "hotspot/run.h"
#include "hotspot/subgrid.h"

static void usage(FILE *out)
{
    fprintf(
        out,
        "usage: hotspot slab [CONFIG.ini] [-o DIR] [--micro micro.h5] [--subgrid TABLE.h5|off]\n"
        "                    [section.key=value ...]\n"
        "  The main job: pack the slab (or reuse --micro), run strength hydro and sgl on\n"
        "  the same microstructure until the shock reaches the free surface, reduce both\n"
        "  and compare them. Default CONFIG: examples/hns-slab.ini (heat conduction at\n"
        "  an estimated 0.25 W/(m K); material.conductivity=0: adiabatic, as in the\n"
        "  paper); DIR: slab-out.\n"
        "  Writes DIR/micro.*, DIR/hydro.h5, DIR/sgl.h5 (+ .xdmf), DIR/Hydro/ and DIR/SGL/\n"
        "  (histogram.csv, metrics.json, hotspots.csv), DIR/compare.json and figures.\n"
        "  Unresolved pores get sub-grid hot spots from a shipped HNS table\n"
        "  (" HS_SUBGRID_SHIPPED ", or its adiabatic twin) when one fits the\n"
        "  configuration, else from DIR/subgrid.h5, built (1-2 minutes) when\n"
        "  missing; --subgrid off: none.\n"
        "  --restart: resume a stopped or killed job: keep the runs already complete\n"
        "  with this configuration, continue those with a checkpoint (DIR/*.h5.checkpoint,\n"
        "  written every [run] checkpoint and when SIGINT/SIGTERM stop a run: exit 3).\n");
}

/* Does table t serve cfg's runs: its material, porosity and both models,
 * and diameters from the distribution's smallest to the largest unresolved? */
static bool table_serves(const hs_subgrid_table *t, const char *path, const hs_config *cfg,
                         const char *echo)
{
    hs_error why = {HS_OK, ""};
    if (hs_subgrid_table_matches(t, path, echo, HS_STRENGTH_HYDRO, &why) != HS_OK ||
        hs_subgrid_table_matches(t, path, echo, HS_STRENGTH_SGL, &why) != HS_OK)
        return false;
    double d[2]; /* the range's ends */
    if (hs_cli_subgrid_grid(cfg, 2, NAN, NAN, d, &why) != HS_OK)
        return false;
    return t->d[0] <= d[0] * (1.0 + 1e-9) && t->d[t->n_d - 1] >= d[1] * (1.0 - 1e-9);
}

/* The sub-grid table for cfg: the one named, else a shipped HNS table
 * (with conduction or adiabatic), else DIR/subgrid.h5 from an earlier
 * run, else one built now (and kept there). *source says which. */
static hs_status slab_table(const hs_config *cfg, const char *named, const char *dir,
                            bool progress, hs_subgrid_table *t, char *path, size_t size,
                            const char **source, hs_error *err)
{
    char *echo = hs_config_echo(cfg);
    if (!echo)
        return hs_fail(err, HS_ERUN, "out of memory");
    hs_status st = HS_OK;
    if (named) {
        snprintf(path, size, "%s", named);
        *source = "given";
        st = hs_subgrid_table_read(named, t, err);
        if (st == HS_OK && (st = hs_subgrid_table_matches(t, named, echo, HS_STRENGTH_HYDRO, err)) ==
                               HS_OK)
            st = hs_subgrid_table_matches(t, named, echo, HS_STRENGTH_SGL, err);
        free(echo);
        return st;
    }
    char shipped[HS_PATH_MAX], adiabatic[HS_PATH_MAX], cached[HS_PATH_MAX];
    snprintf(shipped, sizeof shipped, "%s/%s", hs_data_dir(), HS_SUBGRID_SHIPPED);
    snprintf(adiabatic, sizeof adiabatic, "%s/%s", hs_data_dir(), HS_SUBGRID_SHIPPED_ADIABATIC);
    snprintf(cached, sizeof cached, "%s/subgrid.h5", dir);
    const char *const candidates[][2] = {
        {shipped, "shipped"}, {adiabatic, "shipped"}, {cached, "cached"}};
    for (size_t c = 0; c < sizeof candidates / sizeof candidates[0]; ++c) {
        hs_error why = {HS_OK, ""};
        if (hs_subgrid_table_read(candidates[c][0], t, &why) != HS_OK)
            continue;
        if (table_serves(t, candidates[c][0], cfg, echo)) {
            snprintf(path, size, "%s", candidates[c][0]);
            *source = candidates[c][1];
            free(echo);
            return HS_OK;
        }
        hs_subgrid_table_free(t);
    }
    /* build one: the study's default grid for this configuration */
    double d[HS_SUBGRID_MAX_D];
    const double up[3] = {400.0, 600.0, 800.0};
    const int models[2] = {HS_STRENGTH_HYDRO, HS_STRENGTH_SGL};
    st = hs_cli_subgrid_grid(cfg, 6, NAN, NAN, d, err);
    if (st == HS_OK && mkdir(dir, 0777) != 0 && errno != EEXIST)
        st = hs_fail(err, HS_ERUN, "%s: cannot create folder: %s", dir, strerror(errno));
    if (st == HS_OK)
        st = hs_subgrid_table_build(cfg, d, 6, up, 3, models, 2, HS_SUBGRID_CELLS_DEFAULT,
                                    progress, t, err);
    if (st == HS_OK) {
        hs_outputs o;
        hs_outputs_init(&o);
        st = hs_subgrid_table_write(hs_outputs_add(&o, cached), t, echo, err);
        if (st == HS_OK)
            st = hs_outputs_commit(&o, err);
        else
            hs_outputs_abort(&o);
        if (st != HS_OK)
            hs_subgrid_table_free(t);
    }
    snprintf(path, size, "%s", cached);
    *source = "built";
    free(echo);
    return st;
}

/* --restart: is the run file complete ("ok") and written by this
 * configuration? Then r gets what the summary prints of it. */
static bool stage_done(const char *file, const hs_config *c, hs_run_result *r)
{
    if (access(file, F_OK) != 0)
        return false;
    char *echo = hs_config_echo(c);
    hs_run_snapshot snap;
    hs_error why = {HS_OK, ""};
    char what[256];
    bool done = echo && hs_run_read(file, -1, &snap, &why) == HS_OK;
    if (done) {
        done = strcmp(snap.status, "ok") == 0 && snap.config &&
               !hs_config_text_differs(snap.config, echo, what, sizeof what);
        memset(r, 0, sizeof *r);
        r->steps = snap.steps;
        r->arrival = snap.arrival;
        r->t = snap.time;
        r->nx = snap.nx;
        r->ny = snap.ny;
        r->mass_drift = snap.mass1 / snap.mass0 - 1.0;
        r->energy_drift = snap.energy1 / snap.energy0 - 1.0;
        hs_run_snapshot_free(&snap);
    }
    free(echo);
    return done;
}

static double band_area(const hs_reduced_run *r, size_t k)
{
    return k < r->metrics.n_bands ? r->metrics.band[k].area : NAN;
}

int hs_cmd_slab(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    const char *micro_path = NULL, *subgrid = NULL;
    bool subgrid_off = false, restart = false;
    char **rest = calloc((size_t)argc + 1, sizeof *rest);
    int n_rest = 0;
    if (!rest)
        return hs_cli_fail("slab", &(hs_error){HS_ERUN, "out of memory"});
    for (int k = 0; k < argc; ++k) {
        if (strcmp(argv[k], "--micro") == 0 && k + 1 < argc)
            micro_path = argv[++k];
        else if (strcmp(argv[k], "--subgrid") == 0 && k + 1 < argc) {
            subgrid = argv[++k];
            subgrid_off = strcmp(subgrid, "off") == 0;
        }
        else if (strcmp(argv[k], "--restart") == 0 && k > 0)
            restart = true;
        else
            rest[n_rest++] = argv[k];
    }
    const char *config, *dir;
    hs_config cfg;
    const int code =
        hs_cli_scene(n_rest, rest, "slab", usage, HOTSPOT_DATADIR "/examples/hns-slab.ini",
                     "slab-out", &cfg, &config, &dir);
    free(rest);
    if (code >= 0)
        return code;
    if (!isnan(cfg.run.end_time) || !hs_config_piston_drives(&cfg)) {
        hs_keyset_fail(&cfg.keys, hs_config_key(&cfg, "run", "end"), &err,
                       "slab runs until the shock reaches the free surface: needs end = shock, "
                       "[impact] up > 0 and [slab] bc_bottom = wall");
        return hs_cli_fail("slab", &err);
    }
#ifdef _OPENMP
    if (cfg.run.threads > 0)
        omp_set_num_threads((int)cfg.run.threads);
#endif
    const bool progress = isatty(STDERR_FILENO);
    const double t0 = hs_now();
    hs_status st;

    /* 0. the sub-grid table (before anything is written: a bad one is bad input) */
    hs_subgrid_table table = {0};
    char table_path[HS_PATH_MAX] = "";
    const char *table_source = "off";
    double t_table = 0.0;
    if (!subgrid_off) {
        const double t1 = hs_now();
        st = slab_table(&cfg, subgrid, dir, progress, &table, table_path, sizeof table_path,
                        &table_source, &err);
        if (st != HS_OK)
            return hs_cli_fail("slab", &err);
        t_table = hs_now() - t1;
    }

    /* 1. the microstructure */
    hs_micro m;
    if (micro_path)
        st = hs_micro_read_h5(micro_path, &m, &err);
    else
        st = hs_micro_build(&cfg, NULL, &m, &err);
    if (st != HS_OK)
        return hs_cli_fail("slab", &err);
    if (micro_path && (m.mesh.nx != (size_t)llround(cfg.slab.width / cfg.mesh.cell) ||
                       fabs(m.mesh.dx / cfg.mesh.cell - 1.0) > 1e-9)) {
        hs_fail(&err, HS_EINPUT,
                "--micro %s: its mesh (%zu x %zu cells of %.4g nm) is not the "
                "configuration's ([mesh] cell = %.4g nm)",
                micro_path, m.mesh.nx, m.mesh.ny, m.mesh.dx * 1e9, cfg.mesh.cell * 1e9);
        hs_micro_free(&m);
        return hs_cli_fail("slab", &err);
    }
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        hs_fail(&err, HS_ERUN, "%s: cannot create folder: %s", dir, strerror(errno));
        hs_micro_free(&m);
        return hs_cli_fail("slab", &err);
    }
    char stem[HS_PATH_MAX];
    snprintf(stem, sizeof stem, "%s/micro", dir);
    if (!micro_path && (st = hs_cli_write_micro(stem, &m, &cfg, &err)) != HS_OK) {
        hs_micro_free(&m);
        return hs_cli_fail("slab", &err);
    }
    const double t_micro = hs_now() - t0 - t_table;
    printf("hotspot slab: %s\n", config);
    printf("stage 1/4 microstructure: %s (%.2f s)\n", micro_path ? micro_path : "micro.h5",
           t_micro);
    hs_cli_print_micro(&m, &cfg);
    fflush(stdout);

    if (!subgrid_off)
        printf("  sub-grid table  %s (%s, %zu diameters %.4g..%.4g nm x %zu velocities, %.1f s)\n",
               table_path, table_source, table.n_d, 1e9 * table.d[0], 1e9 * table.d[table.n_d - 1],
               table.n_up, t_table);
    else
        printf("  sub-grid table  off\n");
    fflush(stdout);

    /* 2. Hydro and SGL on the same microstructure */
    static const int models[2] = {HS_STRENGTH_HYDRO, HS_STRENGTH_SGL};
    static const char *const names[2] = {"hydro", "sgl"}, *const labels[2] = {"Hydro", "SGL"};
    hs_run_result runs[2];
    char files[2][HS_PATH_MAX + 8];
    for (int k = 0; k < 2; ++k) {
        hs_config c;
        hs_config_copy(&c, &cfg); /* its echo in the run file names the model that ran */
        c.run.strength = models[k];
        char run_stem[HS_PATH_MAX], label[64];
        snprintf(run_stem, sizeof run_stem, "%s/%s", dir, names[k]);
        snprintf(files[k], sizeof files[k], "%s.h5", run_stem);
        snprintf(label, sizeof label, "slab [%d/4 %s]", 2 + k, names[k]);
        if (restart && stage_done(files[k], &c, &runs[k])) {
            printf("stage %d/4 %-5s run: %s kept (complete, same configuration), %ld steps, shock "
                   "at the free surface at %.4g ns, energy drift %.2e, mass %.1e\n",
                   2 + k, names[k], files[k], runs[k].steps, 1e9 * runs[k].arrival,
                   runs[k].energy_drift, runs[k].mass_drift);
            fflush(stdout);
            continue;
        }
        char ckpt[HS_PATH_MAX + 24];
        snprintf(ckpt, sizeof ckpt, "%s.checkpoint", files[k]);
        const hs_run_options o = {run_stem, label, progress, restart && access(ckpt, F_OK) == 0};
        st = hs_run_simulation(&c, &m, &o, &runs[k], &err);
        if (st != HS_OK) {
            hs_micro_free(&m);
            if (runs[k].failed)
                fprintf(stderr,
                        "hotspot slab: %s run failed: %s (kept %s with the snapshots so "
                        "far)\n",
                        names[k], err.msg, files[k]);
            return runs[k].failed ? 1 : hs_cli_fail("slab", &err);
        }
        printf("stage %d/4 %-5s run: %s, %ld steps, shock at the free surface at %.4g ns, energy "
               "drift %.2e, mass %.1e (%.1f s, %.0f ns per stepped cell per step, %.0f%% of "
               "cells x steps stepped)\n",
               2 + k, names[k], files[k], runs[k].steps, 1e9 * runs[k].arrival,
               runs[k].energy_drift, runs[k].mass_drift, runs[k].wall_s, runs[k].grind_ns,
               100.0 * runs[k].stepped);
        fflush(stdout);
    }
    hs_micro_free(&m);

    /* 3-4. reduce both at the arrival and compare */
    const double t_reduce = hs_now();
    hs_reduce_options ro;
    hs_reduce_options_default(&ro);
    if (!subgrid_off) {
        ro.subgrid = &table;
        ro.subgrid_path = table_path;
    }
    hs_comparison c;
    hs_reduced_run ra, rb;
    st = hs_cli_compare(files[0], labels[0], files[1], labels[1], -1, &ro, dir, &c, &ra, &rb, &err);
    if (st != HS_OK) {
        hs_subgrid_table_free(&table);
        return hs_cli_fail("slab", &err);
    }
    printf("stage 4/4 reduce and compare: %s/Hydro, %s/SGL, %s/compare.json, figures (%.2f s)\n",
           dir, dir, dir, hs_now() - t_reduce);
    printf("\nsummary (shocked HNS at the shock's arrival at the free surface; bins %.1f K, hot "
           "= bulk + %.0f K)\n",
           ro.bin_width, ro.threshold_offset);
    printf("  %-28s %14s %14s\n", "", "Hydro", "SGL");
    printf("  %-28s %14.4g %14.4g\n", "shock arrival (ns)", 1e9 * ra.snap.arrival,
           1e9 * rb.snap.arrival);
    printf("  %-28s %14.2f %14.2f\n", "bulk T (K)", ra.metrics.bulk_T, rb.metrics.bulk_T);
    printf("  %-28s %14.4g %14.4g\n", "hot area (um^2)", 1e12 * ra.metrics.hot_area,
           1e12 * rb.metrics.hot_area);
    printf("  %-28s %14.5g %14.5g\n", "potency (K um^2)", 1e12 * ra.metrics.potency,
           1e12 * rb.metrics.potency);
    printf("  %-28s %14.5g %14.5g\n", "excess potency (K um^2)", 1e12 * ra.metrics.excess_potency,
           1e12 * rb.metrics.excess_potency);
    /* how much of a difference is the cut: the threshold HS_THRESHOLD_DELTA lower, higher */
    char cut_a[2][40], cut_b[2][40], name_cut[2][40];
    const hs_metrics *ma = &ra.metrics, *mb = &rb.metrics;
    snprintf(cut_a[0], sizeof cut_a[0], "%.4g / %.4g", 1e12 * ma->at_minus.hot_area,
             1e12 * ma->at_plus.hot_area);
    snprintf(cut_b[0], sizeof cut_b[0], "%.4g / %.4g", 1e12 * mb->at_minus.hot_area,
             1e12 * mb->at_plus.hot_area);
    snprintf(cut_a[1], sizeof cut_a[1], "%.5g / %.5g", 1e12 * ma->at_minus.potency,
             1e12 * ma->at_plus.potency);
    snprintf(cut_b[1], sizeof cut_b[1], "%.5g / %.5g", 1e12 * mb->at_minus.potency,
             1e12 * mb->at_plus.potency);
    snprintf(name_cut[0], sizeof name_cut[0], "hot area, cut -/+%.0f K", HS_THRESHOLD_DELTA);
    snprintf(name_cut[1], sizeof name_cut[1], "potency, cut -/+%.0f K", HS_THRESHOLD_DELTA);
    for (int q = 0; q < 2; ++q)
        printf("  %-28s %14s %14s\n", name_cut[q], cut_a[q], cut_b[q]);
    for (size_t k = 0; k < ro.n_bands; ++k) {
        char name[64];
        if (isinf(ro.band_hi[k]))
            snprintf(name, sizeof name, "area >= %.0f K (um^2)", ro.band_lo[k]);
        else
            snprintf(name, sizeof name, "area %.0f-%.0f K (um^2)", ro.band_lo[k], ro.band_hi[k]);
        printf("  %-28s %14.5g %14.5g   (SGL - Hydro %+.4g)\n", name, 1e12 * band_area(&ra, k),
               1e12 * band_area(&rb, k), 1e12 * c.band_area_difference[k]);
    }
    for (size_t k = 0; k < HS_EXCESS_BANDS; ++k) {
        char name[64];
        if (isinf(HS_EXCESS_BAND_K[k + 1]))
            snprintf(name, sizeof name, "area >= bulk+%.0f K (um^2)", HS_EXCESS_BAND_K[k]);
        else
            snprintf(name, sizeof name, "area bulk+%.0f-%.0f K (um^2)", HS_EXCESS_BAND_K[k],
                     HS_EXCESS_BAND_K[k + 1]);
        const double a = ra.metrics.excess_band[k].area, b = rb.metrics.excess_band[k].area;
        printf("  %-28s %14.5g %14.5g   (SGL - Hydro %+.4g)\n", name, 1e12 * a, 1e12 * b,
               1e12 * (b - a));
    }
    printf("  %-28s %14.3f %14.3f\n", "plastic share of hot heat", ra.metrics.plastic_fraction,
           rb.metrics.plastic_fraction);
    printf("  %-28s %14zu %14zu\n", "hot spots", ra.spots.n, rb.spots.n);
    if (ra.subgrid && rb.subgrid) {
        const hs_reduced_run *r[2] = {&ra, &rb};
        char v[6][2][48];
        for (int k = 0; k < 2; ++k) {
            const hs_subgrid_stats *x = &r[k]->sub.stats;
            snprintf(v[0][k], sizeof v[0][k], "%.4g / %.4g", 1e12 * r[k]->part_resolved.hot_area,
                     1e12 * r[k]->part_subgrid.hot_area);
            snprintf(v[1][k], sizeof v[1][k], "%.5g / %.5g", 1e12 * r[k]->part_resolved.potency,
                     1e12 * r[k]->part_subgrid.potency);
            snprintf(v[2][k], sizeof v[2][k], "%zu / %zu", r[k]->spots_resolved,
                     r[k]->spots_subgrid);
            snprintf(v[3][k], sizeof v[3][k], "%zu of %zu", x->shocked, x->unresolved);
            snprintf(v[4][k], sizeof v[4][k], "%zu of %zu", x->scaled, x->groups);
            snprintf(v[5][k], sizeof v[5][k], "%zu", x->clamped);
        }
        static const char *const name[6] = {
            "hot area resolved/sub-grid", "potency resolved/sub-grid", "hot spots resolved/sub-grid",
            "sub-grid pores (shocked)", "neighbourhoods scaled down", "pores outside the table"};
        for (int q = 0; q < 6; ++q)
            printf("  %-28s %14s %14s\n", name[q], v[q][0], v[q][1]);
    }
    printf("  potency ratio SGL/Hydro %.4f, excess %.4f, 1-Wasserstein distance %.2f K\n",
           c.potency_ratio, c.excess_potency_ratio, c.wasserstein);
    printf("  wall time: sub-grid table %.1f s, microstructure %.1f s, hydro %.1f s, sgl %.1f s, "
           "reduce+compare %.1f s, total %.1f s\n",
           t_table, t_micro, runs[0].wall_s, runs[1].wall_s, hs_now() - t_reduce, hs_now() - t0);
    hs_reduced_run_free(&ra);
    hs_reduced_run_free(&rb);
    hs_subgrid_table_free(&table);
    return 0;
}
