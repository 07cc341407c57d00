/* hotspot run CONFIG.ini [-o run.h5] [section.key=value ...]: one
 * simulation. Packs the pores (unless [pores] distribution = none), runs the
 * hydrocode to [run] end (a time, or until the detected shock reaches the
 * free surface), writing snapshots evenly in time, the per-step history and
 * an XDMF time series. A guard failure keeps the snapshots written so far,
 * records what failed in the file's status attribute and exits 1.
 * --restart continues from run.h5.checkpoint (written every [run]
 * checkpoint, and when a signal stops the run: exit 3). */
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
#include "hotspot/run.h"

static void usage(FILE *out)
{
    fprintf(out, "usage: hotspot run CONFIG.ini [-o run.h5] [--restart] [section.key=value ...]\n"
                 "  One simulation: pack (unless [pores] distribution = none), run to [run] end,\n"
                 "  write run.h5 (snapshots, history), run.xdmf and run.config.ini.\n"
                 "  [run] checkpoint = TIME writes run.h5.checkpoint every TIME of wall clock;\n"
                 "  SIGINT/SIGTERM stop at the end of a step with a checkpoint (exit 3).\n"
                 "  --restart: continue from run.h5.checkpoint (same configuration), to the\n"
                 "  same fields, bitwise, as a run never stopped.\n");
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

int hs_cmd_run(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    bool restart = false;
    int n = 0;
    for (int k = 0; k < argc; ++k) /* --restart out, the rest to hs_cli_parse */
        if (k > 0 && strcmp(argv[k], "--restart") == 0)
            restart = true;
        else
            argv[n++] = argv[k];
    argc = n;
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
    if (st == HS_OK)
        st = hs_cli_stem(args.output ? args.output : "run.h5", stem, sizeof stem, &err);
    hs_cli_args_free(&args);
    if (st != HS_OK)
        return hs_cli_fail("run", &err);
    if (isnan(cfg.run.end_time) && !hs_config_piston_drives(&cfg)) {
        hs_keyset_fail(&cfg.keys, hs_config_key(&cfg, "run", "end"), &err,
                       "end = shock needs [impact] up > 0 and [slab] bc_bottom = wall (a piston "
                       "that drives a shock); give a time");
        return hs_cli_fail("run", &err);
    }
#ifdef _OPENMP
    if (cfg.run.threads > 0)
        omp_set_num_threads((int)cfg.run.threads);
#endif
    char ckpt[HS_PATH_MAX + 16];
    snprintf(ckpt, sizeof ckpt, "%s.h5.checkpoint", stem);
    if (restart && access(ckpt, F_OK) != 0) { /* before the packing, which can take long */
        hs_fail(&err, HS_EINPUT,
                "%s: no checkpoint to restart from (a run leaves one when [run] checkpoint is "
                "set, or when stopped by SIGINT or SIGTERM)",
                ckpt);
        return hs_cli_fail("run", &err);
    }
    hs_micro m;
    if (build_scene(&cfg, &m, &err) != HS_OK)
        return hs_cli_fail("run", &err);
    const hs_run_options opt = {stem, "run", isatty(STDERR_FILENO), restart};
    hs_run_result r;
    st = hs_run_simulation(&cfg, &m, &opt, &r, &err);
    hs_micro_free(&m);
    if (st != HS_OK && !r.failed)
        return hs_cli_fail("run", &err); /* bad input, I/O, or stopped (exit 3) */
    printf("hotspot run: %s.h5: %ld steps, t = %.6g ns, %zu snapshots, %zu x %zu cells\n", stem,
           r.steps, r.t * 1e9, r.snapshots, r.nx, r.ny);
    if (!isnan(r.arrival))
        printf("  shock reached the free surface at %.6g ns\n", r.arrival * 1e9);
    /* a transmissive edge lets mass and energy through, and the budget
     * does not count what crossed it */
    const bool open = cfg.slab.bc_x == HS_BC_TRANSMISSIVE ||
                      cfg.slab.bc_bottom == HS_BC_TRANSMISSIVE ||
                      cfg.slab.bc_top == HS_BC_TRANSMISSIVE;
    printf("  mass drift %.2e, total energy drift %.2e%s\n", r.mass_drift, r.energy_drift,
           open ? " (with what crossed the transmissive edges)" : "");
    printf("  wall time %.2f s, %.1f ns per stepped cell per step, %.1f%% of the cells x steps "
           "stepped\n",
           r.wall_s, r.grind_ns, 100.0 * r.stepped);
    if (r.failed) {
        fprintf(stderr, "hotspot run: %s (last good snapshot kept in %s.h5)\n", err.msg, stem);
        return 1;
    }
    return 0;
}
