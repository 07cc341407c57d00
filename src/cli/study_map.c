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
 * DIR/convergence.csv and DIR/map.json, all or nothing. */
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
            "  map.json (the transition diameters and the shock viscosity; DIR: map).\n");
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

/* The scene scaled so that its pore has diameter d and cells across it. */
static hs_status scaled(const hs_config *scene, long k, double d, double cells, hs_config *c,
                        hs_error *err)
{
    hs_config_copy(c, scene);
    const double f = d / (2.0 * scene->regions[k].r);
    c->slab.width *= f;
    c->slab.height *= f;
    c->mesh.cell = d / cells;
    c->regions[k].cx *= f;
    c->regions[k].cy *= f;
    c->regions[k].r *= f;
    const double nx = c->slab.width / c->mesh.cell, ny = c->slab.height / c->mesh.cell;
    if (fabs(nx - round(nx)) > 1e-6 * nx || fabs(ny - round(ny)) > 1e-6 * ny)
        return hs_fail(err, HS_EINPUT,
                       "study map: the scene (%g x %g pore diameters) is not a whole number of "
                       "cells at %g cells across the pore",
                       scene->slab.width / (2.0 * scene->regions[k].r),
                       scene->slab.height / (2.0 * scene->regions[k].r), cells);
    return HS_OK;
}

typedef struct {
    double d, up, us, p, rho, rate, t_half, wall;
    bool closed;
    long steps;
} map_run;

static hs_status one(const hs_config *scene, long k, double d, double up, double cells, map_run *r,
                     hs_error *err)
{
    hs_config c;
    hs_status st = scaled(scene, k, d, cells, &c, err);
    hs_collapse_run cr;
    if (st == HS_OK)
        st = hs_study_collapse(&c, HS_STRENGTH_SGL, up, 10.0, &cr, err);
    if (st != HS_OK)
        return st;
    const double rho0 = scene->material.rho0;
    *r = (map_run){d, up, cr.us, rho0 * cr.us * up, rho0 * cr.us / (cr.us - up), -cr.slope,
                   cr.t_half, cr.wall_s, cr.closed, cr.steps};
    hs_collapse_run_free(&cr);
    return HS_OK;
}

/* Where the rate along one pressure crosses halfway between its extremes
 * (log-interpolated in diameter); NaN when the rise is not above noise:
 * under 5 times the largest change the convergence runs measured (the
 * discretisation's own uncertainty in a rate). */
static double transition(const map_run *row, size_t n, double noise)
{
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < n; ++i) {
        const double v = isfinite(row[i].rate) ? row[i].rate : 0.0;
        lo = fmin(lo, v);
        hi = fmax(hi, v);
    }
    if (!(hi - lo > 5.0 * noise))
        return NAN;
    const double half = 0.5 * (lo + hi);
    for (size_t i = 1; i < n; ++i) {
        const double a = isfinite(row[i - 1].rate) ? row[i - 1].rate : 0.0;
        const double b = isfinite(row[i].rate) ? row[i].rate : 0.0;
        if (a < half && b >= half) {
            const double w = (half - a) / (b - a);
            return exp(log(row[i - 1].d) + w * (log(row[i].d) - log(row[i - 1].d)));
        }
    }
    return NAN;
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
    const long k = hs_study_pore(&scene, NULL);
    if (k < 0) {
        hs_fail(&err, HS_EINPUT, "study map: %s needs a [region.*] circle of material = void",
                config);
        return hs_cli_fail("study map", &err);
    }
    double d[MAX_D];
    for (size_t i = 0; i < n_d; ++i)
        d[i] = exp(log(d_range[0]) + (log(d_range[1]) - log(d_range[0])) * (double)i /
                                         (double)(n_d - 1));
    /* check every scaled scene before the first run */
    for (size_t i = 0; i < n_d; ++i) {
        hs_config c;
        if (scaled(&scene, k, d[i], cells, &c, &err) != HS_OK ||
            scaled(&scene, k, d[i], 2 * cells, &c, &err) != HS_OK)
            return hs_cli_fail("study map", &err);
    }
    map_run *runs = calloc(n_d * n_up, sizeof *runs);
    if (!runs)
        return hs_cli_fail("study map", &(hs_error){HS_ERUN, "out of memory"});
    const double t0 = hs_now();
    printf("hotspot study map: %s, SGL, %zu diameters %.3g..%.3g um x %zu velocities, %.0f cells "
           "across\n",
           config, n_d, 1e6 * d[0], 1e6 * d[n_d - 1], n_up, cells);
    printf("   D (um)  Up (m/s)  P (GPa)  rate -dA/d(t/tau)  t_half/tau  closed  steps  wall (s)\n");
    for (size_t j = 0; j < n_up && st == HS_OK; ++j)
        for (size_t i = 0; i < n_d && st == HS_OK; ++i) {
            map_run *r = &runs[j * n_d + i];
            st = one(&scene, k, d[i], ups[j], cells, r, &err);
            if (st == HS_OK)
                printf("%9.4g  %8.0f  %7.3f  %17.4f  %10.3f  %6s  %5ld  %8.2f\n", 1e6 * r->d,
                       r->up, 1e-9 * r->p, r->rate, r->t_half, r->closed ? "yes" : "no",
                       r->steps, r->wall);
            fflush(stdout);
        }
    /* convergence: twice the cells across, lowest velocity, three diameters */
    map_run conv[3][2];
    const size_t pick[3] = {0, n_d / 2, n_d - 1};
    for (int q = 0; q < 3 && st == HS_OK; ++q) {
        conv[q][0] = runs[pick[q]];
        st = one(&scene, k, d[pick[q]], ups[0], 2 * cells, &conv[q][1], &err);
    }
    /* the transition and the viscosity per pressure */
    double d_t[MAX_UP], mu[MAX_UP], log_mu = 0.0, worst = 0.0;
    size_t n_mu = 0;
    for (int q = 0; q < 3 && st == HS_OK; ++q)
        worst = fmax(worst, fabs(conv[q][1].rate - conv[q][0].rate));
    for (size_t j = 0; j < n_up && st == HS_OK; ++j) {
        d_t[j] = transition(&runs[j * n_d], n_d, worst);
        mu[j] = isfinite(d_t[j]) ? 0.5 * d_t[j] * sqrt(runs[j * n_d].rho * runs[j * n_d].p) : NAN;
        if (isfinite(mu[j])) {
            log_mu += log(mu[j]);
            ++n_mu;
        }
    }
    const double mu_fit = n_mu ? exp(log_mu / (double)n_mu) : NAN;
    if (st != HS_OK) {
        free(runs);
        return hs_cli_fail("study map", &err);
    }

    /* outputs */
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        hs_fail(&err, HS_ERUN, "%s: cannot create folder: %s", dir, strerror(errno));
        free(runs);
        return hs_cli_fail("study map", &err);
    }
    hs_outputs o;
    hs_outputs_init(&o);
    char path[4][HS_PATH_MAX];
    const char *names[4] = {"map.csv", "convergence.csv", "map.json", "map.png"};
    const char *tmp[4];
    for (int q = 0; q < 4; ++q) {
        snprintf(path[q], sizeof path[q], "%s/%s", dir, names[q]);
        tmp[q] = hs_outputs_add(&o, path[q]);
    }
    FILE *f = fopen(tmp[0], "w"), *g = fopen(tmp[1], "w");
    if (!f || !g)
        st = hs_fail(&err, HS_ERUN, "%s: cannot write", dir);
    if (st == HS_OK) {
        fprintf(f, "diameter_m,up_m_s,us_m_s,pressure_Pa,density_kg_m3,cells_across,rate,"
                   "t_half_over_tau,closed,steps,Re_mu_1Pas,wall_s\n");
        for (size_t q = 0; q < n_d * n_up; ++q) {
            const map_run *r = &runs[q];
            fprintf(f, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%ld,%.9g,%.3f\n", r->d, r->up,
                    r->us, r->p, r->rho, cells, r->rate, r->t_half, r->closed ? 1 : 0, r->steps,
                    0.5 * r->d * sqrt(r->rho * r->p), r->wall);
        }
        fprintf(g, "diameter_m,up_m_s,rate_%.0f_cells,rate_%.0f_cells,difference\n", cells,
                2 * cells);
        for (int q = 0; q < 3; ++q)
            fprintf(g, "%.9g,%.9g,%.9g,%.9g,%.9g\n", conv[q][0].d, conv[q][0].up, conv[q][0].rate,
                    conv[q][1].rate, conv[q][1].rate - conv[q][0].rate);
    }
    if (f && fclose(f) != 0 && st == HS_OK)
        st = hs_fail(&err, HS_ERUN, "%s: write failed", path[0]);
    if (g && fclose(g) != 0 && st == HS_OK)
        st = hs_fail(&err, HS_ERUN, "%s: write failed", path[1]);
    cJSON *j = cJSON_CreateObject();
    cJSON_AddNumberToObject(j, "cells_across", cells);
    cJSON *tr = cJSON_AddArrayToObject(j, "transition");
    for (size_t q = 0; q < n_up; ++q) {
        cJSON *e = cJSON_CreateObject();
        cJSON_AddNumberToObject(e, "up_m_s", ups[q]);
        cJSON_AddNumberToObject(e, "pressure_Pa", runs[q * n_d].p);
        if (isfinite(d_t[q])) {
            cJSON_AddNumberToObject(e, "diameter_m", d_t[q]);
            cJSON_AddNumberToObject(e, "viscosity_Pa_s", mu[q]);
        }
        else {
            cJSON_AddNullToObject(e, "diameter_m");
            cJSON_AddNullToObject(e, "viscosity_Pa_s");
        }
        cJSON_AddItemToArray(tr, e);
    }
    if (isfinite(mu_fit))
        cJSON_AddNumberToObject(j, "viscosity_geometric_mean_Pa_s", mu_fit);
    else
        cJSON_AddNullToObject(j, "viscosity_geometric_mean_Pa_s");
    cJSON_AddNumberToObject(j, "convergence_max_rate_difference", worst);
    if (st == HS_OK)
        st = hs_write_json(tmp[2], j, &err);
    cJSON_Delete(j);

    /* the figure: the map, the Re = 1 lines, the pore-size distribution */
    hs_distribution dist;
    char dist_path[HS_PATH_MAX];
    snprintf(dist_path, sizeof dist_path, "%s/distributions/hns-damm.ini", hs_data_dir());
    hs_error derr = {HS_OK, ""};
    const bool dist_ok = hs_dist_load(&dist, dist_path, &derr) == HS_OK;
    enum { BINS = 30 };
    double bin_lo[BINS], bin_hi[BINS], share[BINS];
    for (int b = 0; b < BINS; ++b) {
        bin_lo[b] = exp(log(d[0]) + (log(d[n_d - 1]) - log(d[0])) * b / BINS);
        bin_hi[b] = exp(log(d[0]) + (log(d[n_d - 1]) - log(d[0])) * (b + 1) / BINS);
        share[b] = dist_ok ? hs_dist_mass(&dist, bin_lo[b], bin_hi[b]) : 0.0;
    }
    if (dist_ok)
        hs_dist_free(&dist);
    static const double mus[3] = {0.1, 1.0, 10.0};
    static const char *const mu_labels[3] = {"Re = 1, #gm = 0.1 Pa s", "Re = 1, #gm = 1 Pa s",
                                             "Re = 1, #gm = 10 Pa s"};
    double line_d[3 * MAX_UP];
    for (int l = 0; l < 3; ++l)
        for (size_t q = 0; q < n_up; ++q) /* Re = a0 sqrt(rho P) / mu = 1: D = 2 mu / sqrt(rho P) */
            line_d[l * n_up + q] = 2.0 * mus[l] / sqrt(runs[q * n_d].rho * runs[q * n_d].p);
    double *rate = malloc(n_d * n_up * sizeof *rate), *pres = malloc(n_up * sizeof *pres);
    char title[200], dist_label[200];
    snprintf(title, sizeof title, "SGL collapse rate, %.0f cells across (transition #gm %.2g Pa s)",
             cells, mu_fit);
    snprintf(dist_label, sizeof dist_label, "HNS pore sizes (%s)",
             dist_ok ? "distributions/hns-damm.ini" : "not found");
    if (st == HS_OK && rate && pres) {
        for (size_t q = 0; q < n_d * n_up; ++q)
            rate[q] = runs[q].rate;
        for (size_t q = 0; q < n_up; ++q)
            pres[q] = runs[q * n_d].p;
        const hs_plot_rate_map_data md = {n_d, n_up, d, pres, rate, "-dA/d(t/#gt)", title,
                                          dist_label, 3, line_d, mu_labels, BINS, bin_lo, bin_hi,
                                          share};
        st = hs_plot_rate_map(tmp[3], &md, &err);
    }
    free(rate);
    free(pres);
    if (st == HS_OK)
        st = hs_outputs_commit(&o, &err);
    else
        hs_outputs_abort(&o);
    if (st == HS_OK) {
        printf("\ntransition (rate halfway between its extremes over the diameters):\n");
        for (size_t q = 0; q < n_up; ++q)
            printf("  Up %5.0f m/s  P %6.3f GPa  D %s%.3g um  mu %.3g Pa s\n", ups[q],
                   1e-9 * runs[q * n_d].p, isfinite(d_t[q]) ? "" : "(none) ",
                   1e6 * d_t[q], mu[q]);
        printf("  shock viscosity (geometric mean) %.3g Pa s; convergence at %.0f cells across: "
               "largest rate change %.4f\n",
               mu_fit, 2 * cells, worst);
        printf("wrote %s/map.csv, %s/map.png, %s/convergence.csv, %s/map.json (%.1f s)\n", dir,
               dir, dir, dir, hs_now() - t0);
    }
    free(runs);
    return st == HS_OK ? 0 : hs_cli_fail("study map", &err);
}
