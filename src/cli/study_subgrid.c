/* hotspot study subgrid [CONFIG.ini] [-o TABLE.h5] [--diameters N] [--d-min L]
 * [--d-max L] [--up LIST] [--models LIST] [--cells N] [section.key=value ...]:
 * the sub-grid hot-spot table (issue 14 B, include/hotspot/subgrid.h).
 * Default scene examples/hns-slab.ini; diameters log-spaced from the
 * distribution's smallest to the largest unresolved one ([mesh] resolve x
 * cell); velocities 400, 600, 800 m/s; models hydro and sgl; 20 cells
 * across. Writes TABLE.h5 (default subgrid.h5) under a temporary name, moved
 * into place when complete. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "hotspot/distribution.h"
#include "hotspot/io/outputs.h"
#include "hotspot/subgrid.h"
#include "hotspot/units.h"

static void usage(FILE *out)
{
    fprintf(out,
            "usage: hotspot study subgrid [CONFIG.ini] [-o TABLE.h5] [--diameters N] [--d-min L]\n"
            "                             [--d-max L] [--up LIST] [--models LIST] [--cells N]\n"
            "                             [section.key=value ...]\n"
            "  Resolved collapses of a column of five pores (N cells across, default 20;\n"
            "  x-periodic box at the configuration's porosity; the fourth pore is read) over\n"
            "  diameter (N log-spaced, default 6, from the distribution's d_min to [mesh]\n"
            "  resolve x cell) x piston velocity (m/s, default 400,600,800) x model\n"
            "  (default hydro,sgl): the hot spot each pore leaves, for\n"
            "  hotspot reduce/compare/slab --subgrid. Default CONFIG examples/hns-slab.ini,\n"
            "  TABLE subgrid.h5.\n");
}

hs_status hs_cli_subgrid_grid(const hs_config *cfg, size_t n_d, double d_lo, double d_hi, double *d,
                              hs_error *err)
{
    if (isnan(d_lo)) {
        d_lo = cfg->pores.d_min;
        if (isnan(d_lo)) {
            hs_distribution dist;
            hs_status st = hs_dist_load(&dist, cfg->pores.distribution, err);
            if (st != HS_OK)
                return st;
            d_lo = hs_dist_support_min(&dist);
            hs_dist_free(&dist);
        }
    }
    if (isnan(d_hi))
        d_hi = cfg->mesh.resolve * cfg->mesh.cell;
    if (!(d_lo > 0.0) || !(d_hi >= d_lo) || n_d < 1 || n_d > HS_SUBGRID_MAX_D ||
        (n_d == 1 && d_hi != d_lo))
        return hs_fail(err, HS_EINPUT,
                       "study subgrid: diameters %g..%g nm in %zu steps; accepted 0 < d_min <= "
                       "d_max, 1..%d diameters (1 only when d_min = d_max)",
                       1e9 * d_lo, 1e9 * d_hi, n_d, HS_SUBGRID_MAX_D);
    for (size_t i = 0; i < n_d; ++i)
        d[i] = n_d == 1 ? d_lo : d_lo * pow(d_hi / d_lo, (double)i / (double)(n_d - 1));
    return HS_OK;
}

static hs_status parse_list(const char *opt, const char *text, double *v, size_t max, size_t *n,
                            hs_error *err)
{
    *n = 0;
    char buf[256];
    snprintf(buf, sizeof buf, "%s", text);
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        char *end;
        const double x = strtod(tok, &end);
        if (*end != '\0' || !(x > 0.0 && x <= 1e4) || *n == max || (*n && !(x > v[*n - 1])))
            return hs_fail(err, HS_EINPUT,
                           "%s %s: expected up to %zu ascending velocities in m/s, 0 < up <= "
                           "10000, comma separated",
                           opt, text, max);
        v[(*n)++] = x;
    }
    return *n ? HS_OK : hs_fail(err, HS_EINPUT, "%s: nothing given", opt);
}

static hs_status parse_models(const char *text, int *models, size_t *n, hs_error *err)
{
    *n = 0;
    char buf[64];
    snprintf(buf, sizeof buf, "%s", text);
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        const int m = strcmp(tok, "hydro") == 0 ? HS_STRENGTH_HYDRO
                      : strcmp(tok, "sgl") == 0 ? HS_STRENGTH_SGL
                                                : -1;
        if (m < 0 || *n == 2 || (*n && models[0] == m))
            return hs_fail(err, HS_EINPUT, "--models %s: accepted hydro and/or sgl", text);
        models[(*n)++] = m;
    }
    return *n ? HS_OK : hs_fail(err, HS_EINPUT, "--models: nothing given");
}

int hs_study_subgrid_cmd(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    double up[HS_SUBGRID_MAX_UP] = {400.0, 600.0, 800.0}, cells = HS_SUBGRID_CELLS_DEFAULT;
    double d_lo = NAN, d_hi = NAN;
    size_t n_up = 3, n_models = 2, n_d = 6;
    int models[2] = {HS_STRENGTH_HYDRO, HS_STRENGTH_SGL};
    char **rest = calloc((size_t)argc + 1, sizeof *rest);
    int n_rest = 0;
    hs_status st = rest ? HS_OK : hs_fail(&err, HS_ERUN, "out of memory");
    for (int k = 0; st == HS_OK && k < argc; ++k) {
        const char *a = argv[k], *v = k + 1 < argc ? argv[k + 1] : NULL;
        char *end = NULL;
        if (strcmp(a, "--up") == 0 && v)
            st = parse_list(a, argv[++k], up, HS_SUBGRID_MAX_UP, &n_up, &err);
        else if (strcmp(a, "--models") == 0 && v)
            st = parse_models(argv[++k], models, &n_models, &err);
        else if (strcmp(a, "--diameters") == 0 && v) {
            n_d = (size_t)strtoul(argv[++k], &end, 10);
            if (*end || n_d < 1 || n_d > HS_SUBGRID_MAX_D)
                st =
                    hs_fail(&err, HS_EINPUT, "--diameters %s: accepted 1..%d", v, HS_SUBGRID_MAX_D);
        } else if (strcmp(a, "--cells") == 0 && v) {
            cells = strtod(argv[++k], &end);
            if (*end || !(cells >= 4.0 && cells <= 200.0))
                st = hs_fail(&err, HS_EINPUT, "--cells %s: accepted 4..200 cells across", v);
        } else if ((strcmp(a, "--d-min") == 0 || strcmp(a, "--d-max") == 0) && v) {
            st = hs_parse_quantity(argv[++k], HS_DIM_LENGTH,
                                   strcmp(a, "--d-min") == 0 ? &d_lo : &d_hi, &err);
            if (st != HS_OK)
                hs_wrap(&err, "%s", a);
        } else
            rest[n_rest++] = argv[k];
    }
    if (st != HS_OK) {
        free(rest);
        return hs_cli_fail("study subgrid", &err);
    }
    const char *config, *path;
    hs_config cfg;
    const int code =
        hs_cli_scene(n_rest, rest, "study subgrid", usage, HOTSPOT_DATADIR "/examples/hns-slab.ini",
                     "subgrid.h5", &cfg, &config, &path);
    free(rest);
    if (code >= 0)
        return code;
    double d[HS_SUBGRID_MAX_D];
    if ((st = hs_cli_subgrid_grid(&cfg, n_d, d_lo, d_hi, d, &err)) != HS_OK)
        return hs_cli_fail("study subgrid", &err);
    printf("hotspot study subgrid: %s -> %s\n", config, path);
    printf("  %zu diameters %.4g..%.4g nm x %zu velocities x %zu models, %.0f cells across, "
           "porosity %.4g\n",
           n_d, 1e9 * d[0], 1e9 * d[n_d - 1], n_up, n_models, cells, cfg.pores.porosity);
    fflush(stdout);
    hs_subgrid_table t;
    st = hs_subgrid_table_build(&cfg, d, n_d, up, n_up, models, n_models, cells,
                                isatty(STDERR_FILENO), &t, &err);
    if (st != HS_OK)
        return hs_cli_fail("study subgrid", &err);
    printf("model  d (nm)  up (m/s)  p_local (GPa)  bulk T (K)  A_hot/A_pore  mean dT (K)  "
           "max dT (K)  closed  steps  wall (s)\n");
    for (size_t m = 0; m < t.n_models; ++m)
        for (size_t i = 0; i < t.n_d; ++i)
            for (size_t u = 0; u < t.n_up; ++u) {
                const hs_subgrid_entry *e = hs_subgrid_at(&t, m, i, u);
                double mean = 0.0;
                for (int q = 0; q < HS_SUBGRID_SLICES; ++q)
                    mean += e->dT[q] / HS_SUBGRID_SLICES;
                printf("%-5s %7.2f %9.0f %14.4f %11.2f %13.4f %12.2f %11.1f %7s %6ld %9.2f\n",
                       e->model == HS_STRENGTH_SGL ? "sgl" : "hydro", 1e9 * e->d, e->up,
                       1e-9 * e->pressure, e->bulk_T, e->area_ratio, mean,
                       e->dT[HS_SUBGRID_SLICES - 1], e->closed ? "yes" : "no", e->steps, e->wall_s);
            }
    char *echo = hs_config_echo(&cfg);
    hs_outputs o;
    hs_outputs_init(&o);
    const char *tmp = hs_outputs_add(&o, path);
    st = echo ? hs_subgrid_table_write(tmp, &t, echo, &err)
              : hs_fail(&err, HS_ERUN, "out of memory");
    free(echo);
    if (st == HS_OK)
        st = hs_outputs_commit(&o, &err);
    else
        hs_outputs_abort(&o);
    hs_subgrid_table_free(&t);
    if (st != HS_OK)
        return hs_cli_fail("study subgrid", &err);
    printf("wrote %s\n", path);
    return 0;
}
