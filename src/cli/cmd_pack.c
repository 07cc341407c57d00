/* hotspot pack CONFIG.ini [-o micro.h5] [--vdb FILE] [section.key=value ...] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "hotspot/keys.h"

static void usage(FILE *out)
{
    fprintf(out,
            "usage: hotspot pack CONFIG.ini [-o micro.h5] [--vdb FILE] [section.key=value ...]\n"
            "  Sample pore diameters, pack them into the slab (random sequential addition,\n"
            "  largest first), prove non-overlap with CGAL and voxelize them with OpenVDB.\n"
            "  Writes micro.h5 (+ .xdmf), micro.pores.csv, micro.sizes.csv, micro.slab.png,\n"
            "  micro.sizes.png and micro.config.ini (the resolved configuration).\n"
            "keys:\n");
    hs_config cfg;
    hs_error err;
    if (hs_config_init(&cfg, &err) == HS_OK)
        hs_keyset_describe(cfg.keys.keys, cfg.keys.n, out);
}

/* The stem of an output path: "run/micro.h5" -> "run/micro". */
static void stem_of(const char *path, char *stem, size_t size)
{
    snprintf(stem, size, "%s", path);
    const size_t n = strlen(stem);
    if (n > 3 && strcmp(stem + n - 3, ".h5") == 0)
        stem[n - 3] = '\0';
}

int hs_cmd_pack(int argc, char **argv)
{
    const char *config = NULL, *output = "micro.h5", *vdb = NULL;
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
            output = argv[++k];
        } else if (strcmp(argv[k], "--vdb") == 0 && k + 1 < argc) {
            vdb = argv[++k];
        } else if (hs_cli_is_override(argv[k])) {
            overrides[n_over++] = argv[k];
        } else if (argv[k][0] == '-') {
            hs_fail(&err, HS_EINPUT, "unknown option %s (see hotspot pack --help)", argv[k]);
            free(overrides);
            return hs_cli_fail("pack", &err);
        } else if (!config) {
            config = argv[k];
        } else {
            hs_fail(&err, HS_EINPUT, "one configuration file expected, got also %s", argv[k]);
            free(overrides);
            return hs_cli_fail("pack", &err);
        }
    }
    if (!config) {
        usage(stderr);
        free(overrides);
        return 2;
    }
    hs_config cfg;
    hs_status st = hs_cli_config(config, overrides, n_over, &cfg, &err);
    free(overrides);
    if (st != HS_OK)
        return hs_cli_fail("pack", &err);
    hs_micro m;
    const hs_micro_options opt = {vdb, 0};
    if (hs_micro_build(&cfg, &opt, &m, &err) != HS_OK)
        return hs_cli_fail("pack", &err);
    char stem[HS_PATH_MAX];
    stem_of(output, stem, sizeof stem);
    st = hs_cli_write_micro(stem, &m, &cfg, &err);
    if (st == HS_OK) {
        printf("hotspot pack: %s -> %s.h5\n", config, stem);
        hs_cli_print_micro(&m, &cfg);
    }
    hs_micro_free(&m);
    return st == HS_OK ? 0 : hs_cli_fail("pack", &err);
}
