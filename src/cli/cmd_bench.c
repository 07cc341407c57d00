/* hotspot bench pack | solver: packing and hydrocode benchmarks.
 * pack [CONFIG.ini] [-n N ...]: wall time of sampling, packing and the CGAL
 * proof for N pores, the slab scaled (15:25 aspect) so that N
 * pores of the distribution make the configured porosity. The expected pore
 * area E[pi d^2 / 4] = pi/4 int_0^1 Q(p)^2 dp comes from GSL quadrature. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "hotspot/clock.h"
#include "hotspot/solver.h"
#include "hotspot/wide.h"
#ifdef _OPENMP
#include <omp.h>
#endif

static double quantile_squared(double p, void *params)
{
    const double d = hs_dist_quantile(params, p);
    return d * d;
}

static double mean_pore_area(const hs_distribution *d)
{
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
    gsl_function f = {quantile_squared, (void *)d};
    double result = NAN, abserr;
    gsl_set_error_handler_off();
    gsl_integration_qags(&f, 0.0, 1.0, 0.0, 1e-8, 1000, w, &result, &abserr);
    gsl_integration_workspace_free(w);
    return 0.25 * M_PI * result;
}

static void usage(FILE *out)
{
    fprintf(out,
            "usage: hotspot bench pack [CONFIG.ini] [-n N ...]\n"
            "  Time sampling, packing and the CGAL non-overlap proof for N pores\n"
            "  (default N = 1e4, 1e5, 1e6) on one core; voxelization is not timed.\n"
            "usage: hotspot bench solver [-s STEPS] [--case LIST] [--model LIST] [--threads LIST]\n"
            "                            [--stages]\n"
            "  Grind time (ns per stepped cell per step) of the hydrocode after 3 warm-up\n"
            "  steps (default 20 steps), and the solver's bytes per cell: allocated, and\n"
            "  resident (its RSS over its cells: pages never written do not count). Cases\n"
            "  (default all):\n"
            "    flat    pore-free 1000 x 1000 HNS piston, every cell stepped\n"
            "    slab    the default slab (15 x 25 um, 20 nm: 750 x 1250), its first steps,\n"
            "            every cell stepped\n"
            "    midrun  a 15 x 6 um strip of the default slab's microstructure at 20 nm,\n"
            "            run until the shock is 4 um in (pores collapsed behind it, hot\n"
            "            spots, mixed cells; [run] quiescent = skip as in a real run),\n"
            "            then timed: the cost per stepped cell of a real run\n"
            "  --model LIST    none,hydro,sgl (default all)\n"
            "  --threads LIST  thread counts, each timed in turn (default 1,2); in midrun\n"
            "                  each count continues from where the last one stopped\n"
            "  --stages        also the time of each stage of the step per cell-step\n"
            "  First the machine's memory bandwidth (a STREAM-style triad) on each thread\n"
            "  count: what the streaming passes of the step are bound by.\n");
}

/* Resident bytes of this process (Linux /proc/self/statm). */
static double resident_bytes(void)
{
    FILE *fp = fopen("/proc/self/statm", "r");
    long pages = 0, resident = 0;
    if (fp) {
        if (fscanf(fp, "%ld %ld", &pages, &resident) != 2)
            resident = 0;
        fclose(fp);
    }
    return (double)resident * (double)sysconf(_SC_PAGESIZE);
}

static void set_threads(int threads)
{
#ifdef _OPENMP
    omp_set_num_threads(threads);
#else
    (void)threads;
#endif
}

/* This machine's memory bandwidth on `threads` threads: a STREAM-style
 * triad c = a + 3 b over 3 x 320 MiB, best of 5, counting 24 bytes per
 * element (what the solver's streaming passes are bound by). 0 when out of
 * memory. */
static double triad_bandwidth(int threads)
{
    const size_t n = (size_t)40 << 20;
    double *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b), *c = malloc(n * sizeof *c);
    double best = INFINITY;
    if (a && b && c) {
        set_threads(threads);
#pragma omp parallel for schedule(static)
        for (size_t i = 0; i < n; ++i) {
            a[i] = 1.0;
            b[i] = 2.0;
            c[i] = 0.0;
        }
        for (int r = 0; r < 5; ++r) {
            const double t0 = hs_now();
#pragma omp parallel for schedule(static)
            for (size_t i = 0; i < n; ++i)
                c[i] = a[i] + 3.0 * b[i];
            best = fmin(best, hs_now() - t0);
        }
    }
    free(a);
    free(b);
    free(c);
    return isfinite(best) ? 3.0 * (double)n * sizeof(double) / best : 0.0;
}

typedef struct {
    double grind;                    /* ns per stepped cell per step */
    double stage[HS_STAGE_COUNT];    /* ns per stepped cell per step */
} timing;

/* `steps` steps of s on `threads` threads, timed. */
static hs_status time_steps(hs_solver *s, int threads, long steps, bool stages, timing *out,
                            hs_error *err)
{
    set_threads(threads);
    double wall_stage[HS_STAGE_COUNT] = {0};
    s->stage_wall = stages ? wall_stage : NULL;
    const double cells0 = s->cell_steps, wall0 = hs_now();
    hs_status st = HS_OK;
    for (long k = 0; k < steps && st == HS_OK; ++k)
        st = hs_hydro_step(s, 1.0, err);
    const double wall = hs_now() - wall0, cells = s->cell_steps - cells0;
    s->stage_wall = NULL;
    out->grind = 1e9 * wall / cells;
    for (int k = 0; k < HS_STAGE_COUNT; ++k)
        out->stage[k] = 1e9 * wall_stage[k] / cells;
    return st;
}

/* Run s (quiescent skip) until its shock front is at height y. */
static hs_status run_to_front(hs_solver *s, double y, hs_error *err)
{
    hs_status st = HS_OK;
    for (long k = 0; st == HS_OK; ++k) {
        if (k % 20 == 0) {
            const double front = hs_shock_front(s);
            if (isfinite(front) && front >= y)
                break;
        }
        st = hs_hydro_step(s, 1.0, err);
    }
    return st;
}

typedef struct {
    const char *name, *label;
    hs_config cfg;
    hs_micro micro; /* its mesh and void fraction */
    bool midrun;
} bench_case;

static bool listed(const char *list, const char *name)
{
    if (!list)
        return true;
    const size_t n = strlen(name);
    for (const char *p = list; (p = strstr(p, name)) != NULL; p += n)
        if ((p == list || p[-1] == ',') && (p[n] == ',' || p[n] == '\0'))
            return true;
    return false;
}

static void print_stages(const timing *t)
{
    printf("    stages (ns per cell-step):");
    for (int k = 0; k < HS_STAGE_COUNT; ++k)
        printf("%s %s %.1f", k ? "," : "", hs_stage_name((hs_stage)k), t->stage[k]);
    printf("\n");
}

static hs_status bench_case_run(const bench_case *c, int model, const int *threads, int n_threads,
                                long steps, bool stages, hs_error *err)
{
    static const char *const models[] = {"none", "hydro", "sgl"};
    hs_config cfg = c->cfg;
    cfg.run.strength = model;
    hs_solver s;
    const double rss0 = resident_bytes();
    if (hs_solver_init(&s, &cfg, &c->micro.mesh, c->micro.void_fraction, err) != HS_OK)
        return HS_ERUN;
    hs_status st = HS_OK;
    if (c->midrun)
        st = run_to_front(&s, 4e-6, err);
    for (long k = 0; k < 3 && st == HS_OK; ++k) /* warm-up */
        st = hs_hydro_step(&s, 1.0, err);
    const double cells = (double)hs_mesh_cells(&c->micro.mesh);
    printf("%-8s %-6s", c->name, models[model]);
    timing t[8];
    for (int k = 0; k < n_threads && st == HS_OK; ++k) {
        st = time_steps(&s, threads[k], steps, stages, &t[k], err);
        printf(" %8.1f ns (%d)", t[k].grind, threads[k]);
    }
    if (st == HS_OK) {
        const double quiet = s.quiet_rho ? (double)hs_quiescent_bytes(&s.f.mesh) : 0.0;
        printf("   %5.0f B/cell allocated, %5.0f resident", ((double)s.f.bytes + quiet) / cells,
               (resident_bytes() - rss0) / cells);
        if (c->midrun)
            printf("   %3.0f%% of rows stepped", 100.0 * (double)s.rows / (double)s.f.mesh.ny);
        printf("\n");
        if (stages)
            for (int k = 0; k < n_threads; ++k) {
                printf("  %d thread%s\n", threads[k], threads[k] > 1 ? "s" : "");
                print_stages(&t[k]);
            }
    }
    fflush(stdout);
    hs_solver_free(&s);
    return st;
}

static int bench_solver(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    long steps = 20;
    const char *case_list = NULL, *model_list = NULL;
    int threads[8] = {1, 2}, n_threads = 2;
    bool stages = false;
    for (int k = 2; k < argc; ++k) {
        if (strcmp(argv[k], "-s") == 0 && k + 1 < argc && atol(argv[k + 1]) > 0) {
            steps = atol(argv[++k]);
        } else if (strcmp(argv[k], "--case") == 0 && k + 1 < argc) {
            case_list = argv[++k];
        } else if (strcmp(argv[k], "--model") == 0 && k + 1 < argc) {
            model_list = argv[++k];
        } else if (strcmp(argv[k], "--threads") == 0 && k + 1 < argc) {
            n_threads = 0;
            for (char *p = argv[++k], *end; *p && n_threads < 8; p = *end ? end + 1 : end) {
                const long n = strtol(p, &end, 10);
                if (end == p || n < 1 || n > 1024 || (*end && *end != ',')) {
                    hs_fail(&err, HS_EINPUT, "--threads %s: expected a list of counts in [1, 1024]",
                            argv[k]);
                    return hs_cli_fail("bench", &err);
                }
                threads[n_threads++] = (int)n;
            }
        } else if (strcmp(argv[k], "--stages") == 0) {
            stages = true;
        } else {
            hs_fail(&err, HS_EINPUT, "unexpected argument %s (see hotspot bench --help)",
                    argv[k]);
            return hs_cli_fail("bench", &err);
        }
    }
    /* every listed name must be a case or a model */
    static const char *const case_names[] = {"flat", "slab", "midrun"};
    static const char *const model_names[] = {"none", "hydro", "sgl"};
    const char *const lists[] = {case_list, model_list};
    const char *const *names[] = {case_names, model_names};
    for (int l = 0; l < 2; ++l) {
        if (!lists[l])
            continue;
        char copy[256];
        snprintf(copy, sizeof copy, "%s", lists[l]);
        for (char *save = NULL, *name = strtok_r(copy, ",", &save); name;
             name = strtok_r(NULL, ",", &save)) {
            bool known = false;
            for (int k = 0; k < 3; ++k)
                known = known || strcmp(name, names[l][k]) == 0;
            if (!known) {
                hs_fail(&err, HS_EINPUT, "%s %s: unknown %s '%s'; expected a list of %s",
                        l == 0 ? "--case" : "--model", lists[l], l == 0 ? "case" : "model", name,
                        l == 0 ? "flat, slab, midrun" : "none, hydro, sgl");
                return hs_cli_fail("bench", &err);
            }
        }
    }
    bench_case cases[3];
    memset(cases, 0, sizeof cases);
    cases[0].name = "flat";
    cases[0].label = "pore-free piston, 1000 x 1000";
    cases[1].name = "slab";
    cases[1].label = "default slab, 750 x 1250, first steps";
    cases[2].name = "midrun";
    cases[2].label = "default slab's pores, 750 x 300, shock 4 um in";
    cases[2].midrun = true;
    char *flat_over[] = {"pores.distribution=none", "slab.width=20 um", "slab.height=20 um",
                         "run.quiescent=compute"};
    char *slab_over[] = {"run.quiescent=compute"};
    char *mid_over[] = {"slab.height=6 um", "run.quiescent=skip"};
    char **over[] = {flat_over, slab_over, mid_over};
    const int n_over[] = {4, 1, 2};
    for (int c = 0; c < 3; ++c) {
        if (!listed(case_list, cases[c].name))
            continue;
        if (hs_cli_config(NULL, over[c], n_over[c], &cases[c].cfg, &err) != HS_OK)
            return hs_cli_fail("bench", &err);
    }
    printf("hotspot bench solver (%s, AVX-512 rows %s): %ld steps after 3 warm-up steps; ns per "
           "stepped cell per step (threads)\n",
           HOTSPOT_ISA, hs_wide_name(), steps);
    printf("memory (triad, 24 B per element):");
    for (int k = 0; k < n_threads; ++k)
        printf(" %.1f GB/s (%d)", 1e-9 * triad_bandwidth(threads[k]), threads[k]);
    printf("\n");
    static const char *const models[] = {"none", "hydro", "sgl"};
    int rc = 0;
    for (int c = 0; c < 3 && rc == 0; ++c) {
        if (!listed(case_list, cases[c].name))
            continue;
        hs_micro *m = &cases[c].micro;
        if (hs_config_no_pores(&cases[c].cfg)) {
            memset(m, 0, sizeof *m);
            if (hs_mesh_make(&m->mesh, cases[c].cfg.slab.width, cases[c].cfg.slab.height,
                             cases[c].cfg.mesh.cell, &err) != HS_OK)
                return hs_cli_fail("bench", &err);
        } else if (hs_micro_build(&cases[c].cfg, NULL, m, &err) != HS_OK) {
            return hs_cli_fail("bench", &err);
        }
        printf("%s:\n", cases[c].label);
        for (int model = HS_STRENGTH_NONE; model <= HS_STRENGTH_SGL && rc == 0; ++model)
            if (listed(model_list, models[model]) &&
                bench_case_run(&cases[c], model, threads, n_threads, steps, stages, &err) != HS_OK)
                rc = hs_cli_fail("bench", &err);
        hs_micro_free(&cases[c].micro);
    }
    return rc;
}

int hs_cmd_bench(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    if (argc >= 2 && strcmp(argv[1], "solver") == 0)
        return bench_solver(argc, argv);
    if (argc < 2 || strcmp(argv[1], "pack") != 0) {
        if (argc >= 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
            usage(stdout);
            return 0;
        }
        usage(stderr);
        return 2;
    }
    const char *config = NULL;
    double counts[16];
    int n_counts = 0;
    for (int k = 2; k < argc; ++k) {
        if (strcmp(argv[k], "-n") == 0 && k + 1 < argc && n_counts < 16) {
            counts[n_counts] = strtod(argv[++k], NULL);
            if (!(counts[n_counts] >= 1 && counts[n_counts] <= 1e8)) {
                hs_fail(&err, HS_EINPUT, "-n %s: expected a count in [1, 1e8]", argv[k]);
                return hs_cli_fail("bench", &err);
            }
            ++n_counts;
        } else if (argv[k][0] != '-' && !config) {
            config = argv[k];
        } else {
            hs_fail(&err, HS_EINPUT, "unexpected argument %s (see hotspot bench --help)", argv[k]);
            return hs_cli_fail("bench", &err);
        }
    }
    if (n_counts == 0) {
        counts[0] = 1e4;
        counts[1] = 1e5;
        counts[2] = 1e6;
        n_counts = 3;
    }
    hs_config cfg;
    if (hs_cli_config(config, NULL, 0, &cfg, &err) != HS_OK)
        return hs_cli_fail("bench", &err);
    hs_distribution dist;
    if (hs_dist_load(&dist, cfg.pores.distribution, &err) != HS_OK)
        return hs_cli_fail("bench", &err);
    const double area = mean_pore_area(&dist);
    hs_dist_free(&dist);
    printf("hotspot bench pack: %s, porosity %.3g, E[pore area] = %.4g m^2 (GSL quadrature)\n",
           cfg.pores.distribution, cfg.pores.porosity, area);
    printf("%10s %10s %14s %9s %9s %9s %9s\n", "N asked", "N placed", "slab (um)", "sample s",
           "pack s", "CGAL s", "total s");
    for (int c = 0; c < n_counts; ++c) {
        const double slab = counts[c] * area / cfg.pores.porosity;
        const double cell = cfg.mesh.cell;
        const double width = cell * ceil(sqrt(slab * 15.0 / 25.0) / cell);
        const double height = cell * ceil(width * 25.0 / 15.0 / cell);
        cfg.slab.width = width;
        cfg.slab.height = height;
        hs_micro m;
        const hs_micro_options opt = {NULL, 1};
        const double t0 = hs_now();
        if (hs_micro_build(&cfg, &opt, &m, &err) != HS_OK)
            return hs_cli_fail("bench", &err);
        const double total = hs_now() - t0;
        char size[32];
        snprintf(size, sizeof size, "%.0f x %.0f", width * 1e6, height * 1e6);
        printf("%10.0f %10zu %14s %9.3f %9.3f %9.3f %9.3f\n", counts[c], m.n, size, m.wall_sample,
               m.wall_pack, m.wall_check, total);
        fflush(stdout);
        hs_micro_free(&m);
    }
    return 0;
}
