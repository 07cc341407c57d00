/* Helpers shared by the subcommands: configuration assembly, writing and
 * reporting the microstructure stage. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "hotspot/io/micro_io.h"
#include "hotspot/io/outputs.h"
#include "hotspot/io/plot.h"
#include "hotspot/io/xdmf.h"
#include "hotspot/textfile.h"

int hs_cli_fail(const char *cmd, const hs_error *err)
{
    fprintf(stderr, "hotspot %s: %s\n", cmd, err->msg);
    return err->status == HS_EINPUT ? 2 : err->status == HS_ESTOPPED ? 3 : 1;
}

static bool is_override(const char *arg)
{
    const char *eq = strchr(arg, '='), *dot = strchr(arg, '.');
    return arg[0] != '-' && eq && dot && dot < eq;
}

hs_status hs_cli_parse(int argc, char **argv, const char *cmd, bool with_vdb, hs_cli_args *a,
                       hs_error *err)
{
    *a = (hs_cli_args){NULL, NULL, NULL, calloc((size_t)argc + 1, sizeof(char *)), 0, false};
    if (!a->overrides)
        return hs_fail(err, HS_ERUN, "out of memory");
    for (int k = 1; k < argc; ++k) {
        const char *arg = argv[k];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0)
            a->help = true;
        else if (strcmp(arg, "-o") == 0 && k + 1 < argc) {
            a->output = argv[++k];
            if (a->output[0] == '\0')
                return hs_fail(err, HS_EINPUT, "-o: an empty output name (see hotspot %s --help)",
                               cmd);
        }
        else if (with_vdb && strcmp(arg, "--vdb") == 0 && k + 1 < argc)
            a->vdb = argv[++k];
        else if (is_override(arg))
            a->overrides[a->n_overrides++] = argv[k];
        else if (arg[0] != '-' && !a->config)
            a->config = arg;
        else
            return hs_fail(err, HS_EINPUT, "unexpected argument %s (see hotspot %s --help)", arg,
                           cmd);
    }
    return HS_OK;
}

void hs_cli_args_free(hs_cli_args *a)
{
    free(a->overrides);
    a->overrides = NULL;
}

hs_status hs_cli_config(const char *path, char **overrides, int n_overrides, hs_config *cfg,
                        hs_error *err)
{
    hs_status st = hs_config_init(cfg, err);
    if (st == HS_OK && path)
        st = hs_config_load(cfg, path, err);
    for (int k = 0; st == HS_OK && k < n_overrides; ++k)
        st = hs_config_override(cfg, overrides[k], err);
    if (st == HS_OK)
        st = hs_config_validate(cfg, err);
    return st;
}

int hs_cli_scene(int argc, char **argv, const char *cmd, void (*usage)(FILE *),
                 const char *default_config, const char *default_dir, hs_config *cfg,
                 const char **config, const char **dir)
{
    hs_error err = {HS_OK, ""};
    hs_cli_args args;
    hs_status st = hs_cli_parse(argc, argv, cmd, false, &args, &err);
    if (st != HS_OK || args.help) {
        if (st == HS_OK)
            usage(stdout);
        hs_cli_args_free(&args);
        return st != HS_OK ? hs_cli_fail(cmd, &err) : 0;
    }
    *config = args.config ? args.config : default_config;
    *dir = args.output ? args.output : default_dir;
    st = hs_cli_config(*config, args.overrides, args.n_overrides, cfg, &err);
    hs_cli_args_free(&args);
    return st != HS_OK ? hs_cli_fail(cmd, &err) : -1;
}

hs_status hs_cli_stem(const char *path, char *stem, size_t size, hs_error *err)
{
    if (strlen(path) + 16 >= size)
        return hs_fail(err, HS_EINPUT, "-o %.40s...: longer than %zu characters", path, size - 16);
    snprintf(stem, size, "%s", path);
    const size_t n = strlen(stem);
    if (n > 3 && strcmp(stem + n - 3, ".h5") == 0)
        stem[n - 3] = '\0';
    const char *slash = strrchr(stem, '/');
    const char *base = slash ? slash + 1 : stem;
    if (base[0] == '\0' || strcmp(base, ".") == 0 || strcmp(base, "..") == 0)
        return hs_fail(err, HS_EINPUT, "-o %s: names a folder, expected a file name (e.g. %s%s)",
                       path, path, slash && !slash[1] ? "name.h5" : "/name.h5");
    /* what the command writes: none may replace one of its inputs */
    static const char *const suffixes[] = {".h5", ".xdmf", ".config.ini", ".pores.csv",
                                           ".sizes.csv"};
    for (size_t k = 0; k < sizeof suffixes / sizeof suffixes[0]; ++k) {
        char out[HS_PATH_MAX + 16];
        snprintf(out, sizeof out, "%s%s", stem, suffixes[k]);
        if (hs_is_input_file(out))
            return hs_fail(err, HS_EINPUT,
                           "-o %s: would replace %s, one of this command's inputs; choose another "
                           "output name",
                           path, out);
    }
    return HS_OK;
}

static const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

hs_status hs_cli_write_micro(const char *stem, const hs_micro *m, const hs_config *cfg,
                             hs_error *err)
{
    char *config_text = hs_config_echo(cfg);
    if (!config_text)
        return hs_fail(err, HS_ERUN, "out of memory");
    hs_outputs out;
    hs_outputs_init(&out);
    char h5[HS_PATH_MAX], path[HS_PATH_MAX];
    snprintf(h5, sizeof h5, "%s.h5", stem);
    hs_status st = hs_micro_write_h5(hs_outputs_add(&out, h5), m, config_text, err);
    if (st == HS_OK) {
        snprintf(path, sizeof path, "%s.xdmf", stem);
        static const char *const fields[] = {"void_fraction"};
        const hs_xdmf_step step = {0.0, "/fields", fields, 1};
        st = hs_xdmf_write(hs_outputs_add(&out, path), base_name(h5), &m->mesh, &step, 1, err);
    }
    if (st == HS_OK) {
        snprintf(path, sizeof path, "%s.pores.csv", stem);
        st = hs_micro_write_pores_csv(hs_outputs_add(&out, path), m, err);
    }
    if (st == HS_OK) {
        snprintf(path, sizeof path, "%s.sizes.csv", stem);
        st = hs_micro_write_sizes_csv(hs_outputs_add(&out, path), m, err);
    }
    if (st == HS_OK) {
        snprintf(path, sizeof path, "%s.config.ini", stem);
        st = hs_write_text(hs_outputs_add(&out, path), config_text, err);
    }
    if (st == HS_OK) {
        snprintf(path, sizeof path, "%s.slab.png", stem);
        st = hs_plot_slab(hs_outputs_add(&out, path), m, err);
    }
    if (st == HS_OK) {
        snprintf(path, sizeof path, "%s.sizes.png", stem);
        st = hs_plot_sizes(hs_outputs_add(&out, path), m, err);
    }
    free(config_text);
    if (st == HS_OK)
        return hs_outputs_commit(&out, err);
    hs_outputs_abort(&out);
    return st;
}

static const char *bc_name(int bc)
{
    static const char *const names[] = {"periodic", "wall", "transmissive", "void"};
    return names[bc];
}

void hs_cli_print_micro(const hs_micro *m, const hs_config *cfg)
{
    const double slab = m->width * m->height;
    printf("  slab            %.4g x %.4g um, x %s, %zu x %zu cells of %.4g nm\n", m->width * 1e6,
           m->height * 1e6, bc_name(cfg->slab.bc_x), m->mesh.nx, m->mesh.ny, m->mesh.dx * 1e9);
    if (m->dist.source[0])
        printf("  distribution    %s (%s), d in [%.4g, %.4g] nm\n", hs_dist_type_name(m->dist.type),
               m->dist.source, hs_dist_quantile(&m->dist, 0.0) * 1e9,
               hs_dist_quantile(&m->dist, 1.0) * 1e9); /* the support as truncated */
    else
        printf("  pores from      %s\n", cfg->pores.list);
    printf("  porosity        target %.6f  packed %.6f  (target met to within %.3g m^2, one "
           "smallest pore)\n",
           m->porosity_target, m->porosity_packed,
           m->dist.source[0] ? m->sample.tolerance_area : 0.0);
    if (m->void_fraction)
        printf("                  resolved %.6f  voxelized %.6f (voxel/packed - 1 = %+.2e)\n",
               m->porosity_resolved, m->porosity_voxel,
               m->porosity_voxel / m->porosity_packed - 1.0);
    printf("  pores           placed %zu (%zu to fill the deficit)  trials %zu  rejected %zu  "
           "seed %lu\n",
           m->n, m->sample.fill_pores, m->trials, m->rejected, m->seed);
    if (m->void_fraction) {
        const double sub = (m->voxel.area_exact - m->voxel.area_resolved_exact) / slab;
        printf("  under-resolved  %zu pores under %.3g cells across carry porosity %.6f (%.1f%% "
               "of the void), deposited exactly\n",
               m->voxel.n_subgrid, cfg->mesh.resolve, sub,
               m->porosity_packed > 0 ? 100.0 * sub / m->porosity_packed : 0.0);
        if (m->voxel.n_resolved > 0)
            printf("  level set       %zu resolved pores, resolved void error %+.2e, %zu "
                   "narrow-band voxels\n",
                   m->voxel.n_resolved,
                   m->voxel.area_voxel_resolved / m->voxel.area_resolved_exact - 1.0,
                   m->voxel.active_voxels);
    }
    if (m->dist.source[0])
        printf("  sizes           Kolmogorov-Smirnov D = %.4f against the target (n = %zu)\n",
               m->stats.ks_distance, m->n);
    printf("  gaps (CGAL)     min %.4g nm  p10 %.4g nm  median %.4g nm  mean %.4g nm  p90 %.4g "
           "nm\n",
           m->stats.gap_min * 1e9, m->stats.gap_p10 * 1e9, m->stats.gap_median * 1e9,
           m->stats.gap_mean * 1e9, m->stats.gap_p90 * 1e9);
    printf("                  %zu neighbour pairs, %.2f neighbours per pore, %zu images; "
           "no overlap (min_gap %.4g nm)\n",
           m->stats.graph.n_pairs, m->stats.graph.mean_degree, m->stats.graph.n_images,
           cfg->pores.min_gap * 1e9);
    if (m->memory_bytes >= 1e9)
        printf("  memory          about %.3g GB estimated for this stage\n", 1e-9 * m->memory_bytes);
    printf("  wall time       sample %.3f s  pack %.3f s  check %.3f s  voxelize %.3f s\n",
           m->wall_sample, m->wall_pack, m->wall_check, m->wall_voxel);
}
