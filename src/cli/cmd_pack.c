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

int hs_cmd_pack(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    hs_cli_args args;
    hs_status st = hs_cli_parse(argc, argv, "pack", true, &args, &err);
    if (st != HS_OK || args.help || !args.config) {
        if (st == HS_OK)
            usage(args.help ? stdout : stderr);
        hs_cli_args_free(&args);
        return st != HS_OK ? hs_cli_fail("pack", &err) : args.help ? 0 : 2;
    }
    hs_config cfg;
    st = hs_cli_config(args.config, args.overrides, args.n_overrides, &cfg, &err);
    const char *config = args.config, *output = args.output ? args.output : "micro.h5";
    const hs_micro_options opt = {args.vdb, 0};
    hs_cli_args_free(&args);
    char stem[HS_PATH_MAX];
    if (st == HS_OK)
        st = hs_cli_stem(output, stem, sizeof stem, &err);
    if (st != HS_OK)
        return hs_cli_fail("pack", &err);
    hs_micro m;
    if (hs_micro_build(&cfg, &opt, &m, &err) != HS_OK)
        return hs_cli_fail("pack", &err);
    st = hs_cli_write_micro(stem, &m, &cfg, &err);
    if (st == HS_OK) {
        printf("hotspot pack: %s -> %s.h5\n", config, stem);
        hs_cli_print_micro(&m, &cfg);
    }
    hs_micro_free(&m);
    return st == HS_OK ? 0 : hs_cli_fail("pack", &err);
}
