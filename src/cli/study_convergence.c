/* hotspot study convergence [CONFIG.ini] [-o DIR] [--cells LIST] [--variants LIST]
 * [section.key=value ...] (issue 6): one scene at a ladder of cell sizes and
 * method variants, each run to the shock's arrival; cost and errors against
 * the finest run of the same variant, observed orders, Pareto charts. */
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

int hs_study_convergence_cmd(int argc, char **argv)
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
    if (st != HS_OK) {
        free(rest);
        return hs_cli_fail("study convergence", &err);
    }
    const char *config, *dir;
    hs_config cfg;
    const int code = hs_cli_scene(n_rest, rest, "study convergence", convergence_usage,
                                  HOTSPOT_DATADIR "/examples/convergence-pore.ini", "convergence",
                                  &cfg, &config, &dir);
    free(rest);
    if (code >= 0)
        return code;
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
    const hs_cli_progress bar = hs_cli_progress_start("study convergence", n_ladder * n_variants);
    size_t done = 0;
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
            hs_cli_progress_step(&bar, done);
            st = hs_study_scene(&cfg, &variants[v], ladder[a], have_micro ? mic.void_fraction : NULL,
                                r, &err);
            hs_cli_progress_clear(&bar);
            if (st != HS_OK)
                break;
            ++done;
            printf("%-15s %6zu %9.3f %7ld %13.4g %9.2f %6.0f ns %12.5g %7.2f ps %12.2e%s\n",
                   r->variant.name, r->nx, 1e9 * r->cell, r->steps,
                   r->cell_steps, r->wall_s, r->grind_ns,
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
                            r->cell_steps, r->wall_s, r->grind_ns,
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
                                       "error against cost, one curve per method", 1, 1, 0};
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

