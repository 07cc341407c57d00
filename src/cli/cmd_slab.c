/* hotspot slab [CONFIG.ini] [-o DIR] [section.key=value ...]: the main job.
 * Today it runs the microstructure stage (pack, prove, voxelize, plot); the
 * simulation, reduction and comparison stages are not built yet and it says
 * so. Without CONFIG it uses the built-in default, the paper's 15 x 25 um
 * HNS slab (examples/hns-slab.ini holds the same values). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "hotspot/clock.h"

static void usage(FILE *out)
{
    fprintf(out, "usage: hotspot slab [CONFIG.ini] [-o DIR] [section.key=value ...]\n"
                 "  The main job: pack the slab, run Hydro and SGL, reduce and compare.\n"
                 "  Built so far: the microstructure stage, written to DIR/micro.* (default\n"
                 "  DIR: slab-out). Without CONFIG the built-in 15 x 25 um HNS slab is used.\n");
}

int hs_cmd_slab(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    hs_cli_args args;
    hs_status st = hs_cli_parse(argc, argv, "slab", false, &args, &err);
    if (st != HS_OK || args.help) {
        if (st == HS_OK)
            usage(stdout);
        hs_cli_args_free(&args);
        return st != HS_OK ? hs_cli_fail("slab", &err) : 0;
    }
    hs_config cfg;
    st = hs_cli_config(args.config, args.overrides, args.n_overrides, &cfg, &err);
    const char *config = args.config, *dir = args.output ? args.output : "slab-out";
    hs_cli_args_free(&args);
    if (st != HS_OK)
        return hs_cli_fail("slab", &err);
    const double t0 = hs_now();
    hs_micro m;
    if (hs_micro_build(&cfg, NULL, &m, &err) != HS_OK)
        return hs_cli_fail("slab", &err);
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        hs_fail(&err, HS_ERUN, "%s: cannot create folder: %s", dir, strerror(errno));
        hs_micro_free(&m);
        return hs_cli_fail("slab", &err);
    }
    char stem[4096];
    snprintf(stem, sizeof stem, "%s/micro", dir);
    st = hs_cli_write_micro(stem, &m, &cfg, &err);
    if (st == HS_OK) {
        printf("hotspot slab: %s\n", config ? config : "built-in default (15 x 25 um HNS slab)");
        printf("stage 1/4 microstructure: %s.h5 (%.2f s)\n", stem, hs_now() - t0);
        hs_cli_print_micro(&m, &cfg);
        printf("stages 2-4 (simulation with Hydro and SGL, reduction, comparison): not built "
               "yet; the microstructure above is ready for them.\n");
    }
    hs_micro_free(&m);
    return st == HS_OK ? 0 : hs_cli_fail("slab", &err);
}
