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
    const char *config = NULL, *dir = "slab-out";
    char **overrides = calloc((size_t)argc, sizeof *overrides);
    int n_over = 0;
    hs_error err = {HS_OK, ""};
    for (int k = 1; k < argc; ++k) {
        if (strcmp(argv[k], "--help") == 0 || strcmp(argv[k], "-h") == 0) {
            usage(stdout);
            free(overrides);
            return 0;
        }
        if (strcmp(argv[k], "-o") == 0 && k + 1 < argc) {
            dir = argv[++k];
        } else if (hs_cli_is_override(argv[k])) {
            overrides[n_over++] = argv[k];
        } else if (argv[k][0] == '-' || config) {
            hs_fail(&err, HS_EINPUT, "unexpected argument %s (see hotspot slab --help)",
                    argv[k]);
            free(overrides);
            return hs_cli_fail("slab", &err);
        } else {
            config = argv[k];
        }
    }
    hs_config cfg;
    hs_status st = hs_cli_config(config, overrides, n_over, &cfg, &err);
    free(overrides);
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
