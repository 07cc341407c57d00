/* hotspot study map [CONFIG.ini] [-o DIR] [--diameters N] [--d-range LO,HI]
 * [--ups LIST] [--cells N] [--fine] [section.key=value ...]: the paper's
 * Fig. 4 (issue 16). The collapse rate of its Fig. 3 (-dA/d(t/tau) of the
 * normalised pore area, tau = D/Us, hotspot study collapse) for SGL over
 * pore diameter x piston velocity, on the training geometry scaled to each
 * pore (the scene's slab, pore and cell all times D / D_scene, so every run
 * has the same cells across the pore), reported against the shock pressure
 * (p = rho0 Us up, the Hugoniot jump from rest). From the map: per pressure
 * the transition diameter (where the rate crosses halfway between its
 * smallest and largest over the diameters, log-interpolated), the shock
 * viscosity mu whose Re = 1 line passes through it (the paper's Eq. 2,
 * Re = a0 sqrt(rho P) / mu, with rho the shocked density), and the lines
 * Re = 1 for mu = 0.1, 1, 10 Pa s over the map. Convergence evidence: the
 * smallest, middle and largest diameters at the lowest velocity are run
 * again with twice the cells across. Writes DIR/map.csv, DIR/map.png,
 * DIR/convergence.csv and DIR/map.json, all or nothing (src/study/map.c,
 * shared with the map of a collapse ensemble, examples/map-fine.ini). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cjson/cJSON.h>

#include "cli.h"
#include "hotspot/clock.h"
#include "hotspot/distribution.h"
#include "hotspot/io/outputs.h"
#include "hotspot/io/plot.h"
#include "hotspot/reduce.h"
#include "hotspot/study.h"

enum { MAX_D = 32, MAX_UP = 16 };

static void usage(FILE *out)
{
    fprintf(out,
            "usage: hotspot study map [CONFIG.ini] [-o DIR] [--diameters N] [--d-range LO,HI]\n"
            "                         [--ups LIST] [--cells N] [--fine] [section.key=value ...]\n"
            "  The paper's Fig. 4: SGL's collapse rate -dA/d(t/tau) over pore diameter (N\n"
            "  log-spaced, default 13 over 10 nm..10 um, in m: --d-range 1e-8,1e-5) x piston\n"
            "  velocity (m/s, default 11 from 250 to 2000) on the training geometry scaled\n"
            "  to each pore, N cells across it (default 20); --fine: 25 diameters, 16\n"
            "  velocities, 40 cells (about half an hour on 2 cores). Default scene\n"
            "  examples/single-pore.ini. Writes DIR/map.csv, map.png, convergence.csv and\n"
            "  map.json (the transition diameters and the shock viscosity; DIR: map).\n"
            "  The same map spread over MPI ranks or a Slurm array: an ensemble plan,\n"
            "  examples/map-fine.ini (hotspot ensemble --help).\n");
}

static hs_status parse_list(const char *opt, const char *text, double *v, size_t max, size_t *n,
                            double lo, double hi, hs_error *err)
{
    char buf[512];
    snprintf(buf, sizeof buf, "%s", text);
    *n = 0;
    for (char *t = strtok(buf, ","); t; t = strtok(NULL, ",")) {
        char *end;
        const double x = strtod(t, &end);
        if (*end != '\0' || !(x >= lo && x <= hi) || *n == max)
            return hs_fail(err, HS_EINPUT, "%s %s: expected up to %zu numbers in %g..%g, comma "
                           "separated", opt, text, max, lo, hi);
        v[(*n)++] = x;
    }
    return *n ? HS_OK : hs_fail(err, HS_EINPUT, "%s: no value", opt);
}

/* The scene scaled so that its pore has diameter d and cells across it:
 * [scale] diameter and cells_across, as an ensemble member's are. */
static hs_status scaled(const hs_config *scene, double d, double cells, hs_config *c,
                        hs_error *err)
{
    hs_config_copy(c, scene);
    char a[64], b[64];
    snprintf(a, sizeof a, "scale.diameter=%.17g m", d);
    snprintf(b, sizeof b, "scale.cells_across=%.17g", cells);
    hs_status st = hs_config_override(c, a, err);
    if (st == HS_OK)
        st = hs_config_override(c, b, err);
    return st == HS_OK ? hs_config_validate(c, err) : st;
}

static hs_status one(const hs_config *scene, double d, double up, double cells, hs_map_point *r,
                     hs_error *err)
{
    hs_config c;
    hs_status st = scaled(scene, d, cells, &c, err);
    hs_collapse_run cr;
    if (st == HS_OK)
        st = hs_study_collapse(&c, HS_STRENGTH_SGL, up, 10.0, &cr, err);
    if (st != HS_OK)
        return st;
    *r = hs_map_point_of(scene->material.rho0, d, up, cr.us, cr.slope, cr.t_half, cr.closed,
                         cr.steps, cr.wall_s);
    hs_collapse_run_free(&cr);
    return HS_OK;
}

int hs_study_map_cmd(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    double d_range[2] = {1e-8, 1e-5},
           ups[MAX_UP] = {250, 325, 400, 500, 600, 750, 900, 1100, 1300, 1600, 2000};
    size_t n_d = 13, n_up = 11, n_range;
    double cells = 20;
    bool fine = false, set_d = false, set_up = false, set_cells = false;
    char **rest = calloc((size_t)argc + 1, sizeof *rest);
    int n_rest = 0;
    hs_status st = rest ? HS_OK : hs_fail(&err, HS_ERUN, "out of memory");
    for (int a = 0; st == HS_OK && a < argc; ++a) {
        double v[1];
        size_t n1;
        if (strcmp(argv[a], "--diameters") == 0 && a + 1 < argc) {
            st = parse_list("--diameters", argv[++a], v, 1, &n1, 2, MAX_D, &err);
            n_d = (size_t)v[0];
            set_d = true;
        }
        else if (strcmp(argv[a], "--d-range") == 0 && a + 1 < argc) {
            st = parse_list("--d-range", argv[++a], d_range, 2, &n_range, 1e-9, 1e-3, &err);
            if (st == HS_OK && (n_range != 2 || !(d_range[1] > d_range[0])))
                st = hs_fail(&err, HS_EINPUT, "--d-range %s: expected LO,HI in m with LO < HI",
                             argv[a]);
        }
        else if (strcmp(argv[a], "--ups") == 0 && a + 1 < argc) {
            st = parse_list("--ups", argv[++a], ups, MAX_UP, &n_up, 1, 1e4, &err);
            set_up = true;
        }
        else if (strcmp(argv[a], "--cells") == 0 && a + 1 < argc) {
            st = parse_list("--cells", argv[++a], v, 1, &n1, 4, 400, &err);
            cells = v[0];
            set_cells = true;
        }
        else if (strcmp(argv[a], "--fine") == 0 && a > 0)
            fine = true;
        else
            rest[n_rest++] = argv[a];
    }
    if (st != HS_OK) {
        free(rest);
        return hs_cli_fail("study map", &err);
    }
    if (fine) {
        if (!set_d)
            n_d = 25;
        if (!set_cells)
            cells = 40;
        if (!set_up) {
            static const double f[16] = {250,  300,  350,  400,  450,  500,  600,  700,
                                         800,  900,  1000, 1200, 1400, 1600, 1800, 2000};
            memcpy(ups, f, sizeof f);
            n_up = 16;
        }
    }
    const char *config, *dir;
    hs_config scene;
    const int code = hs_cli_scene(n_rest, rest, "study map", usage,
                                  HOTSPOT_DATADIR "/examples/single-pore.ini", "map", &scene,
                                  &config, &dir);
    free(rest);
    if (code >= 0)
        return code;
    if (hs_study_pore(&scene, NULL) < 0) {
        hs_fail(&err, HS_EINPUT, "study map: %s needs a [region.*] circle of material = void",
                config);
        return hs_cli_fail("study map", &err);
    }
    double d[MAX_D];
    hs_log_spaced(d_range[0], d_range[1], n_d, d);
    /* check every scaled scene before the first run */
    for (size_t i = 0; i < n_d; ++i) {
        hs_config c;
        if (scaled(&scene, d[i], cells, &c, &err) != HS_OK ||
            scaled(&scene, d[i], 2 * cells, &c, &err) != HS_OK)
            return hs_cli_fail("study map", &err);
    }
    hs_map_point *runs = calloc(n_d * n_up, sizeof *runs);
    if (!runs)
        return hs_cli_fail("study map", &(hs_error){HS_ERUN, "out of memory"});
    const double t0 = hs_now();
    printf("hotspot study map: %s, SGL, %zu diameters %.3g..%.3g um x %zu velocities, %.0f cells "
           "across\n",
           config, n_d, 1e6 * d[0], 1e6 * d[n_d - 1], n_up, cells);
    printf("   D (um)  Up (m/s)  P (GPa)  rate -dA/d(t/tau)  t_half/tau  closed  steps  wall (s)\n");
    const hs_cli_progress bar = hs_cli_progress_start("study map", n_d * n_up + 3);
    for (size_t j = 0; j < n_up && st == HS_OK; ++j)
        for (size_t i = 0; i < n_d && st == HS_OK; ++i) {
            hs_map_point *r = &runs[j * n_d + i];
            hs_cli_progress_step(&bar, j * n_d + i);
            st = one(&scene, d[i], ups[j], cells, r, &err);
            hs_cli_progress_clear(&bar);
            if (st == HS_OK)
                printf("%9.4g  %8.0f  %7.3f  %17.4f  %10.3f  %6s  %5ld  %8.2f\n", 1e6 * r->d,
                       r->up, 1e-9 * r->p, r->rate, r->t_half, r->closed ? "yes" : "no",
                       r->steps, r->wall);
            fflush(stdout);
        }
    /* convergence: twice the cells across, lowest velocity, three diameters */
    hs_map_point coarse[3], finer[3];
    const size_t pick[3] = {0, n_d / 2, n_d - 1};
    for (int q = 0; q < 3 && st == HS_OK; ++q) {
        coarse[q] = runs[pick[q]];
        hs_cli_progress_step(&bar, n_d * n_up + (size_t)q);
        st = one(&scene, d[pick[q]], ups[0], 2 * cells, &finer[q], &err);
    }
    hs_cli_progress_end(&bar);
    const hs_map m = {n_d, n_up, d, ups, cells, runs, 3, coarse, finer, cells, 2 * cells, true};
    hs_map_result res;
    if (st == HS_OK) {
        hs_map_analyse(&m, &res);
        st = hs_map_write(dir, &m, &res, &err);
    }
    if (st == HS_OK) {
        printf("\n");
        hs_map_print(stdout, &m, &res);
        printf("wrote %s/map.csv, %s/map.png, %s/convergence.csv, %s/map.json (%.1f s)\n", dir,
               dir, dir, dir, hs_now() - t0);
    }
    free(runs);
    return st == HS_OK ? 0 : hs_cli_fail("study map", &err);
}
