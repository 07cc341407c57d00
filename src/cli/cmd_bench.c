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

#include "cli.h"
#include "hotspot/clock.h"
#include "hotspot/solver.h"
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
    fprintf(out, "usage: hotspot bench pack [CONFIG.ini] [-n N ...]\n"
                 "  Time sampling, packing and the CGAL non-overlap proof for N pores\n"
                 "  (default N = 1e4, 1e5, 1e6) on one core; voxelization is not timed.\n"
                 "usage: hotspot bench solver [-s STEPS]\n"
                 "  Grind time (ns per cell per step) of the hydrocode on a pore-free\n"
                 "  1000 x 1000 piston problem and on the default slab, strength none, hydro\n"
                 "  and sgl, 1 and 2 threads, every cell stepped ([run] quiescent = compute).\n");
}

/* Grind time of `steps` steps after 3 warm-up steps. */
static double grind(const hs_config *cfg, const hs_mesh *mesh, const double *vf, int threads,
                    long steps, hs_error *err)
{
#ifdef _OPENMP
    omp_set_num_threads(threads);
#else
    (void)threads;
#endif
    hs_solver s;
    if (hs_solver_init(&s, cfg, mesh, vf, err) != HS_OK)
        return NAN;
    double wall = NAN;
    for (long k = 0; k < steps + 3; ++k) {
        if (k == 3)
            wall = hs_now();
        if (hs_hydro_step(&s, 1.0, err) != HS_OK) {
            hs_solver_free(&s);
            return NAN;
        }
    }
    wall = hs_now() - wall;
    hs_solver_free(&s);
    return 1e9 * wall / ((double)steps * (double)hs_mesh_cells(mesh));
}

static int bench_solver(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    long steps = 20;
    for (int k = 2; k < argc; ++k) {
        if (strcmp(argv[k], "-s") == 0 && k + 1 < argc && atol(argv[k + 1]) > 0) {
            steps = atol(argv[++k]);
        } else {
            hs_fail(&err, HS_EINPUT, "unexpected argument %s (see hotspot bench --help)",
                    argv[k]);
            return hs_cli_fail("bench", &err);
        }
    }
    hs_config flat, slab;
    char *flat_over[] = {"pores.distribution=none", "slab.width=20 um", "slab.height=20 um"};
    if (hs_cli_config(NULL, flat_over, 3, &flat, &err) != HS_OK ||
        hs_cli_config(NULL, NULL, 0, &slab, &err) != HS_OK)
        return hs_cli_fail("bench", &err);
    hs_mesh flat_mesh;
    if (hs_mesh_make(&flat_mesh, flat.slab.width, flat.slab.height, flat.mesh.cell, &err) != HS_OK)
        return hs_cli_fail("bench", &err);
    hs_micro m;
    if (hs_micro_build(&slab, NULL, &m, &err) != HS_OK)
        return hs_cli_fail("bench", &err);
    printf("hotspot bench solver: %ld steps after 3 warm-up steps\n", steps);
    printf("%-34s %-6s %12s %12s\n", "problem", "model", "1 thread", "2 threads");
    static const char *const models[] = {"none", "hydro", "sgl"};
    const struct {
        const char *name;
        const hs_config *cfg;
        const hs_mesh *mesh;
        const double *vf;
    } cases[] = {{"pore-free piston, 1000 x 1000", &flat, &flat_mesh, NULL},
                 {"default slab, 750 x 1250", &slab, &m.mesh, m.void_fraction}};
    for (size_t c = 0; c < 2; ++c)
        for (int model = HS_STRENGTH_NONE; model <= HS_STRENGTH_SGL; ++model) {
            hs_config cfg = *cases[c].cfg;
            cfg.run.strength = model;
            /* every cell stepped: the grind of the solver itself */
            cfg.run.quiescent = HS_QUIESCENT_COMPUTE;
            const double g1 = grind(&cfg, cases[c].mesh, cases[c].vf, 1, steps, &err);
            const double g2 = grind(&cfg, cases[c].mesh, cases[c].vf, 2, steps, &err);
            if (isnan(g1) || isnan(g2)) {
                hs_micro_free(&m);
                return hs_cli_fail("bench", &err);
            }
            printf("%-34s %-6s %9.1f ns %9.1f ns   (speed-up %.2f)\n", cases[c].name,
                   models[model], g1, g2, g1 / g2);
            fflush(stdout);
        }
    hs_micro_free(&m);
    return 0;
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
