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
            fprintf(slopes, "%s,%.17g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%ld,%.3f\n",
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
                                   "single-pore collapse (black none, red hydro, blue sgl)", 0, 0};
        st = hs_plot_lines(tmp[2], &axes, series, n_runs, err);
    }
    if (st == HS_OK)
        st = hs_outputs_commit(&o, err);
    else
        hs_outputs_abort(&o);
    return st;
}

static int study_collapse(int argc, char **argv)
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
    hs_cli_args args = {0};
    if (st == HS_OK)
        st = hs_cli_parse(n_rest, rest, "study collapse", false, &args, &err);
    free(rest);
    if (st != HS_OK || args.help) {
        if (st == HS_OK)
            usage(stdout);
        hs_cli_args_free(&args);
        return st != HS_OK ? hs_cli_fail("study collapse", &err) : 0;
    }
    const char *config = args.config ? args.config : HOTSPOT_DATADIR "/examples/single-pore.ini";
    const char *dir = args.output ? args.output : "collapse";
    hs_config cfg;
    st = hs_cli_config(config, args.overrides, args.n_overrides, &cfg, &err);
    hs_cli_args_free(&args);
    if (st != HS_OK)
        return hs_cli_fail("study collapse", &err);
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

/* ---- convergence and cost ------------------------------------------------ */

enum { MAX_LADDER = 12, MAX_VARIANTS = 8 };

static const hs_variant VARIANTS[] = {
    {"vanleer-plic", HS_REMAP_VANLEER, HS_INTERFACE_PLIC, HS_STRENGTH_NONE},
    {"donor-plic", HS_REMAP_DONOR, HS_INTERFACE_PLIC, HS_STRENGTH_NONE},
    {"vanleer-noplic", HS_REMAP_VANLEER, HS_INTERFACE_NONE, HS_STRENGTH_NONE},
    {"hydro", HS_REMAP_VANLEER, HS_INTERFACE_PLIC, HS_STRENGTH_HYDRO},
    {"sgl", HS_REMAP_VANLEER, HS_INTERFACE_PLIC, HS_STRENGTH_SGL},
};
enum { N_VARIANTS = sizeof VARIANTS / sizeof VARIANTS[0] };

static void convergence_usage(FILE *out)
{
    fprintf(out,
            "usage: hotspot study convergence [CONFIG.ini] [-o DIR] [--cells LIST]\n"
            "                                 [--variants LIST] [section.key=value ...]\n"
            "  One scene at a ladder of cell sizes (--cells: cells across the width,\n"
            "  default 20,28,40,56,80,112,160; the last is the reference) and method\n"
            "  variants (default vanleer-plic,donor-plic,vanleer-noplic,hydro,sgl), each\n"
            "  run to the shock's arrival at the free surface: wall time, cells x steps,\n"
            "  grind time, and errors against the finest run of the same variant\n"
            "  (potency, 1-Wasserstein distance of the histogram, pore collapse time).\n"
            "  DIR/convergence.csv, DIR/orders.csv, DIR/pareto.png, DIR/pareto-w1.png\n"
            "  (DIR: convergence). Default scene examples/convergence-pore.ini (0.6 km/s).\n");
}

/* slope of log(err) against log(cell) over the runs with a positive error */
static double order(const hs_scene_run *r, const double *err, size_t n)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    size_t m = 0;
    for (size_t k = 0; k < n; ++k)
        if (r[k].ok && err[k] > 0.0 && isfinite(err[k])) {
            const double x = log(r[k].cell), y = log(err[k]);
            sx += x, sy += y, sxx += x * x, sxy += x * y;
            ++m;
        }
    return m >= 2 ? (m * sxy - sx * sy) / (m * sxx - sx * sx) : NAN;
}

static int study_convergence(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    size_t ladder[MAX_LADDER] = {20, 28, 40, 56, 80, 112, 160}, n_ladder = 7;
    hs_variant variants[MAX_VARIANTS];
    size_t n_variants = N_VARIANTS;
    memcpy(variants, VARIANTS, sizeof VARIANTS);
    char **rest = calloc((size_t)argc + 1, sizeof *rest);
    int n_rest = 0;
    hs_status st = rest ? HS_OK : hs_fail(&err, HS_ERUN, "out of memory");
    for (int k = 0; st == HS_OK && k < argc; ++k) {
        if (strcmp(argv[k], "--cells") == 0 && k + 1 < argc) {
            char buf[256];
            snprintf(buf, sizeof buf, "%s", argv[++k]);
            n_ladder = 0;
            for (char *tok = strtok(buf, ","); tok && st == HS_OK; tok = strtok(NULL, ",")) {
                char *end;
                const long v = strtol(tok, &end, 10);
                if (*end || v < 2 || v > 100000 || n_ladder == MAX_LADDER)
                    st = hs_fail(&err, HS_EINPUT,
                                 "--cells %s: expected up to %d cell counts across the width, "
                                 "2..100000, comma separated",
                                 argv[k], MAX_LADDER);
                else
                    ladder[n_ladder++] = (size_t)v;
            }
            for (size_t a = 1; st == HS_OK && a < n_ladder; ++a)
                if (ladder[a] <= ladder[a - 1])
                    st = hs_fail(&err, HS_EINPUT, "--cells %s: expected increasing counts",
                                 argv[k]);
            if (st == HS_OK && n_ladder < 2)
                st = hs_fail(&err, HS_EINPUT, "--cells %s: at least two sizes", argv[k]);
        } else if (strcmp(argv[k], "--variants") == 0 && k + 1 < argc) {
            char buf[256];
            snprintf(buf, sizeof buf, "%s", argv[++k]);
            n_variants = 0;
            for (char *tok = strtok(buf, ","); tok && st == HS_OK; tok = strtok(NULL, ",")) {
                size_t found = N_VARIANTS;
                for (size_t v = 0; v < N_VARIANTS; ++v)
                    if (strcmp(tok, VARIANTS[v].name) == 0)
                        found = v;
                if (found == N_VARIANTS || n_variants == MAX_VARIANTS)
                    st = hs_fail(&err, HS_EINPUT,
                                 "--variants %s: '%s' is not one of vanleer-plic|donor-plic|"
                                 "vanleer-noplic|hydro|sgl",
                                 argv[k], tok);
                else
                    variants[n_variants++] = VARIANTS[found];
            }
        } else {
            rest[n_rest++] = argv[k];
        }
    }
    hs_cli_args args = {0};
    if (st == HS_OK)
        st = hs_cli_parse(n_rest, rest, "study convergence", false, &args, &err);
    free(rest);
    if (st != HS_OK || args.help) {
        if (st == HS_OK)
            convergence_usage(stdout);
        hs_cli_args_free(&args);
        return st != HS_OK ? hs_cli_fail("study convergence", &err) : 0;
    }
    const char *config =
        args.config ? args.config : HOTSPOT_DATADIR "/examples/convergence-pore.ini";
    const char *dir = args.output ? args.output : "convergence";
    hs_config cfg;
    st = hs_cli_config(config, args.overrides, args.n_overrides, &cfg, &err);
    hs_cli_args_free(&args);
    if (st != HS_OK)
        return hs_cli_fail("study convergence", &err);
    /* every rung must fit the slab and resolve its void regions */
    for (size_t a = 0; a < n_ladder; ++a) {
        hs_config c = cfg;
        c.mesh.cell = cfg.slab.width / (double)ladder[a];
        hs_mesh m;
        if (hs_mesh_make(&m, c.slab.width, c.slab.height, c.mesh.cell, &err) != HS_OK ||
            hs_config_validate(&c, &err) != HS_OK) {
            hs_wrap(&err, "--cells: %zu across", ladder[a]);
            return hs_cli_fail("study convergence", &err);
        }
    }
    const size_t n_runs = n_ladder * n_variants;
    hs_scene_run *runs = calloc(n_runs, sizeof *runs);
    double *e_pot = calloc(n_runs, sizeof *e_pot), *e_w1 = calloc(n_runs, sizeof *e_w1);
    double *e_col = calloc(n_runs, sizeof *e_col);
    if (!runs || !e_pot || !e_w1 || !e_col) {
        free(runs), free(e_pot), free(e_w1), free(e_col);
        return hs_cli_fail("study convergence", &(hs_error){HS_ERUN, "out of memory"});
    }
    printf("hotspot study convergence: %s, %zu sizes x %zu variants\n", config, n_ladder,
           n_variants);
    printf("%-15s %6s %9s %7s %13s %9s %9s %12s %10s %12s\n", "variant", "nx", "cell (nm)",
           "steps", "cells x steps", "wall (s)", "grind", "potency", "collapse", "drift");
    for (size_t a = 0; a < n_ladder && st == HS_OK; ++a) {
        hs_micro mic;
        bool have_micro = false;
        if (!hs_config_no_pores(&cfg)) {
            hs_config c = cfg;
            c.mesh.cell = cfg.slab.width / (double)ladder[a];
            if ((st = hs_micro_build(&c, NULL, &mic, &err)) != HS_OK)
                break;
            have_micro = true;
        }
        for (size_t v = 0; v < n_variants && st == HS_OK; ++v) {
            hs_scene_run *r = &runs[v * n_ladder + a];
            st = hs_study_scene(&cfg, &variants[v], ladder[a], have_micro ? mic.void_fraction : NULL,
                                r, &err);
            if (st != HS_OK)
                break;
            printf("%-15s %6zu %9.3f %7ld %13.4g %9.2f %6.0f ns %12.5g %7.2f ps %12.2e%s\n",
                   r->variant.name, r->nx, 1e9 * r->cell, r->steps,
                   (double)r->steps * (double)(r->nx * r->ny), r->wall_s, r->grind_ns,
                   1e12 * r->potency, 1e12 * r->collapse_time, r->energy_drift,
                   r->ok ? "" : "  (stopped by a guard)");
            fflush(stdout);
        }
        if (have_micro)
            hs_micro_free(&mic);
    }
    if (st == HS_OK) {
        for (size_t v = 0; v < n_variants; ++v) {
            const hs_scene_run *ref = &runs[v * n_ladder + n_ladder - 1];
            for (size_t a = 0; a < n_ladder; ++a) {
                const hs_scene_run *r = &runs[v * n_ladder + a];
                const size_t k = v * n_ladder + a;
                e_pot[k] = r->ok && ref->ok ? fabs(r->potency / ref->potency - 1.0) : NAN;
                e_w1[k] = r->ok && ref->ok ? hs_histogram_wasserstein1(&r->hist, &ref->hist) : NAN;
                e_col[k] = r->ok && ref->ok ? fabs(r->collapse_time / ref->collapse_time - 1.0)
                                            : NAN;
            }
        }
        if (mkdir(dir, 0777) != 0 && errno != EEXIST)
            st = hs_fail(&err, HS_ERUN, "%s: cannot create folder: %s", dir, strerror(errno));
    }
    if (st == HS_OK) {
        hs_outputs o;
        hs_outputs_init(&o);
        char p[4][HS_PATH_MAX];
        const char *names[4] = {"convergence.csv", "orders.csv", "pareto.png", "pareto-w1.png"};
        const char *tmp[4];
        for (int k = 0; k < 4; ++k) {
            snprintf(p[k], sizeof p[k], "%s/%s", dir, names[k]);
            tmp[k] = hs_outputs_add(&o, p[k]);
        }
        FILE *csv = fopen(tmp[0], "w"), *ord = fopen(tmp[1], "w");
        if (!csv || !ord)
            st = hs_fail(&err, HS_ERUN, "%s: cannot write: %s", dir, strerror(errno));
        if (st == HS_OK) {
            fprintf(csv, "variant,nx,ny,cell_m,steps,cells_x_steps,wall_s,grind_ns,potency_K_m2,"
                         "potency_rel_error,wasserstein1_K,collapse_time_s,collapse_rel_error,"
                         "energy_drift,ok\n");
            fprintf(ord, "variant,order_potency,order_wasserstein1,order_collapse_time\n");
            printf("\nobserved orders (slope of log error against log cell, against the finest "
                   "run):\n");
            for (size_t v = 0; v < n_variants; ++v) {
                for (size_t a = 0; a < n_ladder; ++a) {
                    const hs_scene_run *r = &runs[v * n_ladder + a];
                    const size_t k = v * n_ladder + a;
                    fprintf(csv, "%s,%zu,%zu,%.9g,%ld,%.6g,%.4f,%.2f,%.9g,%.6g,%.6g,%.9g,%.6g,%.3g,%d\n",
                            r->variant.name, r->nx, r->ny, r->cell, r->steps,
                            (double)r->steps * (double)(r->nx * r->ny), r->wall_s, r->grind_ns,
                            r->potency, e_pot[k], e_w1[k], r->collapse_time, e_col[k],
                            r->energy_drift, r->ok ? 1 : 0);
                }
                const hs_scene_run *rv = &runs[v * n_ladder];
                const double o1 = order(rv, e_pot + v * n_ladder, n_ladder - 1);
                const double o2 = order(rv, e_w1 + v * n_ladder, n_ladder - 1);
                const double o3 = order(rv, e_col + v * n_ladder, n_ladder - 1);
                fprintf(ord, "%s,%.4g,%.4g,%.4g\n", variants[v].name, o1, o2, o3);
                printf("  %-15s potency %.2f, 1-Wasserstein %.2f, collapse time %.2f\n",
                       variants[v].name, o1, o2, o3);
            }
        }
        if (csv && fclose(csv) != 0 && st == HS_OK)
            st = hs_fail(&err, HS_ERUN, "%s: write failed", p[0]);
        if (ord && fclose(ord) != 0 && st == HS_OK)
            st = hs_fail(&err, HS_ERUN, "%s: write failed", p[1]);
        static const int colours[] = {HS_PLOT_BLACK, HS_PLOT_GREEN, HS_PLOT_BLACK, HS_PLOT_RED,
                                      HS_PLOT_BLUE, HS_PLOT_GREEN, HS_PLOT_RED, HS_PLOT_BLUE};
        static const int styles[] = {1, 1, 3, 1, 1, 3, 3, 3};
        for (int fig = 0; fig < 2 && st == HS_OK; ++fig) {
            hs_plot_series s[MAX_VARIANTS];
            double x[MAX_VARIANTS][MAX_LADDER], y[MAX_VARIANTS][MAX_LADDER];
            for (size_t v = 0; v < n_variants; ++v) {
                for (size_t a = 0; a + 1 < n_ladder; ++a) {
                    x[v][a] = runs[v * n_ladder + a].wall_s;
                    y[v][a] = (fig == 0 ? e_pot : e_w1)[v * n_ladder + a];
                }
                s[v] = (hs_plot_series){n_ladder - 1, x[v], y[v], colours[v], styles[v],
                                        variants[v].name, 0};
            }
            const hs_plot_axes axes = {"wall time (s)",
                                       fig == 0 ? "potency error (relative to the finest)"
                                                : "1-Wasserstein distance to the finest (K)",
                                       "error against cost, one curve per method", 1, 1};
            st = hs_plot_lines(tmp[2 + fig], &axes, s, n_variants, &err);
        }
        if (st == HS_OK)
            st = hs_outputs_commit(&o, &err);
        else
            hs_outputs_abort(&o);
    }
    for (size_t k = 0; k < n_runs; ++k)
        hs_scene_run_free(&runs[k]);
    free(runs), free(e_pot), free(e_w1), free(e_col);
    if (st == HS_OK)
        printf("wrote %s/convergence.csv, %s/orders.csv, %s/pareto.png, %s/pareto-w1.png\n", dir,
               dir, dir, dir);
    return st == HS_OK ? 0 : hs_cli_fail("study convergence", &err);
}

/* ---- stability ------------------------------------------------------------ */

typedef enum { STABLE, GUARD, WRONG } stability_class;
static const char *const CLASS_NAMES[] = {"stable", "guard", "silently-wrong"};

/* stable: reached the shock's arrival with the energy budget within 5%, no
 * negative temperature and finite fields; guard: a guard stopped it;
 * silently wrong: it finished but the budget or the temperature is off. */
static stability_class classify(const hs_scene_run *r)
{
    if (!r->ok)
        return GUARD;
    if (!(fabs(r->energy_drift) <= 0.05) || !(r->min_T >= 0.0) || !r->finite)
        return WRONG;
    return STABLE;
}

static void stability_usage(FILE *out)
{
    fprintf(out,
            "usage: hotspot study stability [CONFIG.ini] [-o DIR] [section.key=value ...]\n"
            "  Sweeps CFL 0.1 ... 1.2 against piston velocity 0.3 ... 3 km/s for each strength\n"
            "  model, then cell size and pore size at the configured CFL, on one pore. Each\n"
            "  run is stable, stopped by a guard (its message kept) or silently wrong (energy\n"
            "  budget off by more than 5%%, or a negative temperature). DIR/stability.csv and\n"
            "  DIR/stability.png (DIR: stability). Default scene examples/stability-pore.ini.\n");
}

static int study_stability(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    hs_cli_args args;
    hs_status st = hs_cli_parse(argc, argv, "study stability", false, &args, &err);
    if (st != HS_OK || args.help) {
        if (st == HS_OK)
            stability_usage(stdout);
        hs_cli_args_free(&args);
        return st != HS_OK ? hs_cli_fail("study stability", &err) : 0;
    }
    const char *config =
        args.config ? args.config : HOTSPOT_DATADIR "/examples/stability-pore.ini";
    const char *dir = args.output ? args.output : "stability";
    hs_config cfg;
    st = hs_cli_config(config, args.overrides, args.n_overrides, &cfg, &err);
    hs_cli_args_free(&args);
    if (st != HS_OK)
        return hs_cli_fail("study stability", &err);
    const hs_region *pore = NULL;
    for (size_t r = 0; r < cfg.n_regions; ++r)
        if (cfg.regions[r].material == HS_MATERIAL_VOID && cfg.regions[r].shape == HS_SHAPE_CIRCLE)
            pore = &cfg.regions[r];
    if (!pore || !hs_config_no_pores(&cfg)) {
        hs_fail(&err, HS_EINPUT, "%s: study stability needs one [region.*] void circle and "
                                 "[pores] distribution = none", config);
        return hs_cli_fail("study stability", &err);
    }
    static const double cfls[] = {0.1, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2};
    static const double ups[] = {300.0, 600.0, 1000.0, 2000.0, 3000.0};
    static const char *const models[] = {"none", "hydro", "sgl"};
    const double cell0 = cfg.mesh.cell, r0 = pore->r;
    const size_t nx0 = (size_t)llround(cfg.slab.width / cell0);
    typedef struct {
        double cfl, up, cell, d;
        int model;
        hs_scene_run run;
        stability_class cls;
    } job;
    enum { MAX_JOBS = 7 * 5 * 3 + 3 * 5 * 3 * 2 };
    job *jobs = calloc(MAX_JOBS, sizeof *jobs);
    if (!jobs)
        return hs_cli_fail("study stability", &(hs_error){HS_ERUN, "out of memory"});
    size_t n = 0;
    for (int m = 0; m < 3; ++m)
        for (size_t u = 0; u < 5; ++u)
            for (size_t c = 0; c < 7; ++c)
                jobs[n++] = (job){.cfl = cfls[c], .up = ups[u], .cell = cell0, .d = 2.0 * r0, .model = m};
    /* cell size (x1, x1/2) and pore size (x1/2, x2) at the configured CFL */
    for (int m = 0; m < 3; ++m)
        for (size_t u = 0; u < 5; ++u) {
            jobs[n++] = (job){.cfl = cfg.run.cfl, .up = ups[u], .cell = 0.5 * cell0, .d = 2.0 * r0, .model = m};
            jobs[n++] = (job){.cfl = cfg.run.cfl, .up = ups[u], .cell = cell0, .d = r0, .model = m};
            jobs[n++] = (job){.cfl = cfg.run.cfl, .up = ups[u], .cell = cell0, .d = 4.0 * r0, .model = m};
        }
    printf("hotspot study stability: %s, %zu runs\n", config, n);
    size_t counts[3] = {0, 0, 0};
    for (size_t k = 0; k < n && st == HS_OK; ++k) {
        job *jb = &jobs[k];
        hs_config c = cfg;
        c.run.cfl = jb->cfl; /* the sweep goes past the accepted range on purpose */
        c.impact.up = jb->up;
        for (size_t r = 0; r < c.n_regions; ++r)
            if (c.regions[r].material == HS_MATERIAL_VOID && c.regions[r].shape == HS_SHAPE_CIRCLE)
                c.regions[r].r = 0.5 * jb->d;
        const hs_variant v = {"", cfg.run.remap, cfg.run.interfaces, jb->model};
        const size_t nx = (size_t)llround((double)nx0 * cell0 / jb->cell);
        st = hs_study_scene(&c, &v, nx, NULL, &jb->run, &err);
        if (st != HS_OK)
            break;
        jb->cls = classify(&jb->run);
        ++counts[jb->cls];
    }
    if (st == HS_OK && mkdir(dir, 0777) != 0 && errno != EEXIST)
        st = hs_fail(&err, HS_ERUN, "%s: cannot create folder: %s", dir, strerror(errno));
    if (st == HS_OK) {
        hs_outputs o;
        hs_outputs_init(&o);
        char p[2][HS_PATH_MAX];
        snprintf(p[0], sizeof p[0], "%s/stability.csv", dir);
        snprintf(p[1], sizeof p[1], "%s/stability.png", dir);
        const char *tmp0 = hs_outputs_add(&o, p[0]), *tmp1 = hs_outputs_add(&o, p[1]);
        FILE *csv = fopen(tmp0, "w");
        if (!csv)
            st = hs_fail(&err, HS_ERUN, "%s: cannot write: %s", p[0], strerror(errno));
        if (st == HS_OK) {
            fprintf(csv, "strength,cfl,up_m_s,cell_m,pore_d_m,class,steps,energy_drift,min_T_K,"
                         "message\n");
            for (size_t k = 0; k < n; ++k) {
                const job *jb = &jobs[k];
                char msg[300];
                snprintf(msg, sizeof msg, "%s", jb->run.failure);
                for (char *q = msg; *q; ++q)
                    if (*q == ',' || *q == '"')
                        *q = ';';
                fprintf(csv, "%s,%.3g,%.0f,%.6g,%.6g,%s,%ld,%.4g,%.6g,%s\n", models[jb->model],
                        jb->cfl, jb->up, jb->cell, jb->d, CLASS_NAMES[jb->cls], jb->run.steps,
                        jb->run.energy_drift, jb->run.ok ? jb->run.min_T : NAN, msg);
            }
            if (fclose(csv) != 0)
                st = hs_fail(&err, HS_ERUN, "%s: write failed", p[0]);
        }
        /* the map: CFL against Up (km/s), each model nudged in Up, marker by class */
        double x[3][3][35], y[3][3][35];
        size_t cnt[3][3] = {{0}};
        for (size_t k = 0; k < 105; ++k) {
            const job *jb = &jobs[k];
            size_t *c = &cnt[jb->model][jb->cls];
            x[jb->model][jb->cls][*c] = jb->cfl;
            y[jb->model][jb->cls][*c] = 1e-3 * jb->up + 0.08 * (jb->model - 1);
            ++*c;
        }
        hs_plot_series s[9];
        char labels[9][64];
        static const int colours[] = {HS_PLOT_BLACK, HS_PLOT_RED, HS_PLOT_BLUE};
        static const int markers[] = {4, 5, 6};
        size_t ns = 0;
        for (int m = 0; m < 3; ++m)
            for (int cl = 0; cl < 3; ++cl)
                if (cnt[m][cl] > 0) {
                    snprintf(labels[ns], sizeof labels[ns], "%s %s", models[m], CLASS_NAMES[cl]);
                    s[ns] = (hs_plot_series){cnt[m][cl], x[m][cl], y[m][cl], colours[m], 1,
                                             labels[ns], markers[cl]};
                    ++ns;
                }
        const hs_plot_axes axes = {"CFL number", "piston velocity (km/s; models side by side)",
                                   "stability map (o stable, x guard, square silently wrong)", 0,
                                   0};
        if (st == HS_OK)
            st = hs_plot_lines(tmp1, &axes, s, ns, &err);
        if (st == HS_OK)
            st = hs_outputs_commit(&o, &err);
        else
            hs_outputs_abort(&o);
    }
    if (st == HS_OK) {
        printf("%zu stable, %zu stopped by a guard, %zu silently wrong\n", counts[STABLE],
               counts[GUARD], counts[WRONG]);
        printf("largest stable CFL at every velocity, per model:\n");
        for (int m = 0; m < 3; ++m) {
            printf("  %-6s", models[m]);
            for (size_t u = 0; u < 5; ++u) {
                double best = 0.0;
                for (size_t c = 0; c < 7; ++c) {
                    const job *jb = &jobs[(size_t)m * 35 + u * 7 + c];
                    if (jb->cls != STABLE)
                        break;
                    best = jb->cfl;
                }
                printf("  %.1f km/s: %.1f", 1e-3 * ups[u], best);
            }
            printf("\n");
        }
        for (size_t k = 0; k < n; ++k)
            if (jobs[k].cls == GUARD && k < 105 && jobs[k].cfl <= cfg.run.cfl)
                printf("  note: guard at CFL %.1f, %s, %.0f m/s: %s\n", jobs[k].cfl,
                       models[jobs[k].model], jobs[k].up, jobs[k].run.failure);
        printf("wrote %s/stability.csv, %s/stability.png\n", dir, dir);
    }
    for (size_t k = 0; k < n; ++k)
        hs_scene_run_free(&jobs[k].run);
    free(jobs);
    return st == HS_OK ? 0 : hs_cli_fail("study stability", &err);
}

int hs_cmd_study(int argc, char **argv)
{
    if (argc >= 2 && strcmp(argv[1], "stability") == 0)
        return study_stability(argc - 1, argv + 1);
    if (argc >= 2 && strcmp(argv[1], "collapse") == 0)
        return study_collapse(argc - 1, argv + 1);
    if (argc >= 2 && strcmp(argv[1], "convergence") == 0)
        return study_convergence(argc - 1, argv + 1);
    if (argc >= 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
        usage(stdout);
        return 0;
    }
    fprintf(stderr, "hotspot study: expected collapse, convergence or stability\n");
    return 2;
}
