/* The hotspot key table (DESIGN §4) and the checks that span several keys.
 * Defaults are the paper's slab: 15 x 25 um of HNS, 5% porosity, 20 nm cells
 * (Wood et al., PRB 97 014109 (2018), Fig. 7). */
#include "hotspot/config.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#define OFF(field) offsetof(hs_config, field)

static const hs_choice bc_x_choices[] = {{"periodic", HS_BC_PERIODIC},
                                         {"wall", HS_BC_WALL},
                                         {"transmissive", HS_BC_TRANSMISSIVE},
                                         {NULL, 0}};
static const hs_choice bc_bottom_choices[] = {{"wall", HS_BC_WALL},
                                              {"periodic", HS_BC_PERIODIC},
                                              {"transmissive", HS_BC_TRANSMISSIVE},
                                              {NULL, 0}};
static const hs_choice bc_top_choices[] = {{"void", HS_BC_VOID},
                                           {"periodic", HS_BC_PERIODIC},
                                           {"transmissive", HS_BC_TRANSMISSIVE},
                                           {"wall", HS_BC_WALL},
                                           {NULL, 0}};

/* Densest packing of equal disks, pi / (2 sqrt 3): no porosity beyond it. */
#define HEX_PACKING 0.9068996821171089

static const hs_key config_keys[] = {
    {"slab", "width", HS_KEY_REAL, HS_DIM_LENGTH, "15 um", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(slab.width), "lateral size (x)"},
    {"slab", "height", HS_KEY_REAL, HS_DIM_LENGTH, "25 um", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(slab.height), "size along the shock (y)"},
    {"slab", "bc_x", HS_KEY_CHOICE, HS_DIM_NONE, "periodic", NAN, NAN, 0, bc_x_choices,
     OFF(slab.bc_x), "lateral boundaries"},
    {"slab", "bc_bottom", HS_KEY_CHOICE, HS_DIM_NONE, "wall", NAN, NAN, 0, bc_bottom_choices,
     OFF(slab.bc_bottom), "y = 0: the piston face"},
    {"slab", "bc_top", HS_KEY_CHOICE, HS_DIM_NONE, "void", NAN, NAN, 0, bc_top_choices,
     OFF(slab.bc_top), "y = height: free surface"},
    {"pores", "distribution", HS_KEY_PATH, HS_DIM_NONE, "distributions/hns-damm.ini", NAN, NAN, 0,
     NULL, OFF(pores.distribution), "pore-diameter distribution file"},
    {"pores", "porosity", HS_KEY_REAL, HS_DIM_NONE, "0.05", 0, HEX_PACKING, HS_KEY_MIN_OPEN, NULL,
     OFF(pores.porosity), "target area fraction"},
    {"pores", "seed", HS_KEY_INT, HS_DIM_NONE, "1", 0, 4294967295.0, 0, NULL, OFF(pores.seed),
     "random seed"},
    {"pores", "min_gap", HS_KEY_REAL, HS_DIM_LENGTH, "0 nm", 0, INFINITY, 0, NULL,
     OFF(pores.min_gap), "smallest surface gap between pores"},
    {"pores", "d_min", HS_KEY_REAL, HS_DIM_LENGTH, "", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(pores.d_min), "overrides the distribution's lower truncation"},
    {"pores", "d_max", HS_KEY_REAL, HS_DIM_LENGTH, "", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(pores.d_max), "overrides the distribution's upper truncation"},
    {"pores", "list", HS_KEY_PATH, HS_DIM_NONE, "", NAN, NAN, 0, NULL, OFF(pores.list),
     "x,y,d CSV of pores; replaces sampling"},
    {"mesh", "cell", HS_KEY_REAL, HS_DIM_LENGTH, "20 nm", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(mesh.cell), "square cell size"},
    {"mesh", "resolve", HS_KEY_REAL, HS_DIM_NONE, "4", 1, INFINITY, 0, NULL, OFF(mesh.resolve),
     "cells across a pore for it to count as resolved"},
    {"mesh", "supersample", HS_KEY_INT, HS_DIM_NONE, "4", 1, 16, 0, NULL, OFF(mesh.supersample),
     "level-set samples per cell edge in voxelization"},
};

const char *hs_data_dir(void)
{
    const char *env = getenv("HOTSPOT_DATADIR");
    return (env && env[0]) ? env : HOTSPOT_DATADIR;
}

hs_status hs_config_init(hs_config *cfg, hs_error *err)
{
    return hs_keyset_init(&cfg->keys, config_keys, sizeof config_keys / sizeof config_keys[0], cfg,
                          hs_data_dir(), err);
}

hs_status hs_config_load(hs_config *cfg, const char *path, hs_error *err)
{
    return hs_keyset_load(&cfg->keys, path, err);
}

hs_status hs_config_override(hs_config *cfg, const char *assignment, hs_error *err)
{
    return hs_keyset_override(&cfg->keys, assignment, err);
}

int hs_config_key(const hs_config *cfg, const char *section, const char *name)
{
    return hs_keyset_find(&cfg->keys, section, name);
}

char *hs_config_echo(const hs_config *cfg)
{
    return hs_keyset_echo(&cfg->keys);
}

hs_status hs_config_validate(const hs_config *cfg, hs_error *err)
{
    const hs_keyset *ks = &cfg->keys;
    const double cell = cfg->mesh.cell;
    if (cell > cfg->slab.width || cell > cfg->slab.height)
        return hs_keyset_fail(ks, hs_config_key(cfg, "mesh", "cell"), err,
                              "%g m is larger than the slab (%g x %g m); accepted cell <= %g m",
                              cell, cfg->slab.width, cfg->slab.height,
                              fmin(cfg->slab.width, cfg->slab.height));
    const double d_min = cfg->pores.d_min, d_max = cfg->pores.d_max;
    if (!isnan(d_min) && !isnan(d_max) && d_min > d_max)
        return hs_keyset_fail(ks, hs_config_key(cfg, "pores", "d_min"), err,
                              "%g m is above d_max = %g m; accepted d_min <= d_max", d_min, d_max);
    if (!isnan(d_max) && d_max > fmin(cfg->slab.width, cfg->slab.height))
        return hs_keyset_fail(ks, hs_config_key(cfg, "pores", "d_max"), err,
                              "%g m does not fit in the slab; accepted d_max <= %g m", d_max,
                              fmin(cfg->slab.width, cfg->slab.height));
    return HS_OK;
}
