/* hotspot study collapse [CONFIG.ini] [-o DIR] [--up LIST] [--models LIST]
 * [section.key=value ...]: the single-pore collapse study (issue 4, test 6;
 * the paper's Fig. 3). Default scene examples/single-pore.ini; default
 * velocities 500, 750, 1250 m/s and models none, hydro, sgl. Writes
 * DIR/collapse.csv (the curves), DIR/slopes.csv (one row per run) and
 * DIR/collapse.png, all or nothing. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "hotspot/io/outputs.h"
#include "hotspot/io/plot.h"
#include "hotspot/microstructure.h"
#include "hotspot/study.h"

enum { MAX_UPS = 8, MAX_MODELS = 3 };

static const char *const MODEL_NAMES[] = {"none", "hydro", "sgl"};

static void usage(FILE *out)
{
    fprintf(out,
            "usage: hotspot study collapse [CONFIG.ini] [-o DIR] [--up LIST] [--models LIST]\n"
            "                              [section.key=value ...]\n"
            "  One pore hit by the piston shock at each velocity (m/s, default\n"
            "  500,750,1250) with each strength model (default none,hydro,sgl): the\n"
            "  normalized pore area against t/tau (tau = D/Us) in DIR/collapse.csv and\n"
            "  DIR/collapse.png, the collapse slopes in DIR/slopes.csv (DIR: collapse).\n"
            "  Default scene: examples/single-pore.ini.\n");
}

static hs_status parse_ups(const char *text, double *ups, size_t *n, hs_error *err)
{
    *n = 0;
    char buf[256];
    snprintf(buf, sizeof buf, "%s", text);
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        char *end;
        const double v = strtod(tok, &end);
        if (*end != '\0' || !(v > 0.0 && v <= 1e4) || *n == MAX_UPS)
            return hs_fail(err, HS_EINPUT,
                           "--up %s: expected up to %d velocities in m/s, 0 < up <= 10000, "
                           "comma separated",
                           text, MAX_UPS);
        ups[(*n)++] = v;
    }
    return *n ? HS_OK : hs_fail(err, HS_EINPUT, "--up: no velocity given");
}

static hs_status parse_models(const char *text, int *models, size_t *n, hs_error *err)
{
    *n = 0;
    char buf[256];
    snprintf(buf, sizeof buf, "%s", text);
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        int found = -1;
        for (int k = 0; k < MAX_MODELS; ++k)
            if (strcmp(tok, MODEL_NAMES[k]) == 0)
                found = k;
        if (found < 0 || *n == MAX_MODELS)
            return hs_fail(err, HS_EINPUT, "--models %s: '%s' is not one of none|hydro|sgl", text,
                           tok);
        models[(*n)++] = found;
    }
    return *n ? HS_OK : hs_fail(err, HS_EINPUT, "--models: no model given");
}

static hs_status write_outputs(const char *dir, hs_collapse_run *runs, size_t n_runs,
                               hs_error *err)
{
    if (mkdir(dir, 0777) != 0 && errno != EEXIST)
        return hs_fail(err, HS_ERUN, "%s: cannot create folder: %s", dir, strerror(errno));
    hs_outputs o;
    hs_outputs_init(&o);
    char path[3][HS_PATH_MAX];
    snprintf(path[0], sizeof path[0], "%s/collapse.csv", dir);
    snprintf(path[1], sizeof path[1], "%s/slopes.csv", dir);
    snprintf(path[2], sizeof path[2], "%s/collapse.png", dir);
    const char *tmp[3];
    for (int k = 0; k < 3; ++k)
        tmp[k] = hs_outputs_add(&o, path[k]);
    FILE *curves = fopen(tmp[0], "w"), *slopes = fopen(tmp[1], "w");
    hs_status st = HS_OK;
    if (!curves || !slopes)
        st = hs_fail(err, HS_ERUN, "%s: cannot write: %s", dir, strerror(errno));
    if (st == HS_OK) {
        fprintf(curves, "model,up_m_s,t_over_tau,area_norm\n");
        fprintf(slopes, "model,up_m_s,us_m_s,tau_s,diameter_m,slope,t_half_over_tau,closed,steps,"
                        "wall_s\n");
        for (size_t r = 0; r < n_runs; ++r) {
            const hs_collapse_run *c = &runs[r];
            for (size_t k = 0; k < c->n; ++k)
                fprintf(curves, "%s,%.17g,%.9g,%.9g\n", MODEL_NAMES[c->model], c->up,
                        c->t_over_tau[k], c->area[k]);
            fprintf(slopes, "%s,%.17g,%.17g,%.9g,%.17g,%.17g,%.17g,%d,%ld,%.3f\n",
                    MODEL_NAMES[c->model], c->up, c->us, c->tau, c->diameter, c->slope, c->t_half,
                    c->closed ? 1 : 0, c->steps, c->wall_s);
        }
    }
    if (curves && fclose(curves) != 0 && st == HS_OK)
        st = hs_fail(err, HS_ERUN, "%s: write failed", path[0]);
    if (slopes && fclose(slopes) != 0 && st == HS_OK)
        st = hs_fail(err, HS_ERUN, "%s: write failed", path[1]);
    if (st == HS_OK) {
        static const int colours[] = {HS_PLOT_BLACK, HS_PLOT_RED, HS_PLOT_BLUE};
        hs_plot_series series[MAX_UPS * MAX_MODELS];
        char labels[MAX_UPS * MAX_MODELS][64];
        double ups[MAX_UPS];
        size_t n_ups = 0;
        for (size_t r = 0; r < n_runs; ++r) {
            size_t u = 0;
            while (u < n_ups && ups[u] != runs[r].up)
                ++u;
            if (u == n_ups)
                ups[n_ups++] = runs[r].up;
            snprintf(labels[r], sizeof labels[r], "%s, Up %.2f km/s", MODEL_NAMES[runs[r].model],
                     1e-3 * runs[r].up);
            series[r] = (hs_plot_series){runs[r].n, runs[r].t_over_tau, runs[r].area,
                                         colours[runs[r].model], 1 + 2 * (int)u, labels[r], 0};
        }
        const hs_plot_axes axes = {"t / #gt (#gt = D / U#ds#u)", "A / A#d0#u",
                                   "single-pore collapse (black none, red hydro, blue sgl)", 0, 0, 0};
        st = hs_plot_lines(tmp[2], &axes, series, n_runs, err);
    }
    if (st == HS_OK)
        st = hs_outputs_commit(&o, err);
    else
        hs_outputs_abort(&o);
    return st;
}

int hs_study_collapse_cmd(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    double ups[MAX_UPS] = {500.0, 750.0, 1250.0};
    int models[MAX_MODELS] = {HS_STRENGTH_NONE, HS_STRENGTH_HYDRO, HS_STRENGTH_SGL};
    size_t n_ups = 3, n_models = 3;
    /* take --up and --models out, the rest is the common form */
    char **rest = calloc((size_t)argc + 1, sizeof *rest);
    int n_rest = 0;
    hs_status st = rest ? HS_OK : hs_fail(&err, HS_ERUN, "out of memory");
    for (int k = 0; st == HS_OK && k < argc; ++k) {
        if (strcmp(argv[k], "--up") == 0 && k + 1 < argc)
            st = parse_ups(argv[++k], ups, &n_ups, &err);
        else if (strcmp(argv[k], "--models") == 0 && k + 1 < argc)
            st = parse_models(argv[++k], models, &n_models, &err);
        else
            rest[n_rest++] = argv[k];
    }
    if (st != HS_OK) {
        free(rest);
        return hs_cli_fail("study collapse", &err);
    }
    const char *config, *dir;
    hs_config cfg;
    const int code = hs_cli_scene(n_rest, rest, "study collapse", usage,
                                  HOTSPOT_DATADIR "/examples/single-pore.ini", "collapse", &cfg,
                                  &config, &dir);
    free(rest);
    if (code >= 0)
        return code;
    hs_collapse_run runs[MAX_UPS * MAX_MODELS];
    size_t n_runs = 0;
    printf("hotspot study collapse: %s\n", config);
    printf("model  Up (m/s)  Us (m/s)  tau (ps)  slope dA/d(t/tau)  t_half/tau  closed  steps  "
           "wall (s)\n");
    for (size_t u = 0; u < n_ups && st == HS_OK; ++u)
        for (size_t m = 0; m < n_models && st == HS_OK; ++m) {
            hs_collapse_run *c = &runs[n_runs];
            st = hs_study_collapse(&cfg, models[m], ups[u], 10.0, c, &err);
            if (st != HS_OK)
                break;
            ++n_runs;
            printf("%-6s %8.0f  %8.1f  %8.2f  %17.4f  %10.3f  %6s  %5ld  %8.2f\n",
                   MODEL_NAMES[c->model], c->up, c->us, 1e12 * c->tau, c->slope, c->t_half,
                   c->closed ? "yes" : "no", c->steps, c->wall_s);
            fflush(stdout);
        }
    if (st == HS_OK)
        st = write_outputs(dir, runs, n_runs, &err);
    if (st == HS_OK)
        printf("wrote %s/collapse.csv, %s/slopes.csv, %s/collapse.png\n", dir, dir, dir);
    for (size_t r = 0; r < n_runs; ++r)
        hs_collapse_run_free(&runs[r]);
    return st == HS_OK ? 0 : hs_cli_fail("study collapse", &err);
}

