/* The run configuration (DESIGN §4): the [slab], [pores] and [mesh]
 * sections of a hotspot INI file, every key in SI after parsing. */
#ifndef HOTSPOT_CONFIG_H
#define HOTSPOT_CONFIG_H

#include "hotspot/keys.h"

typedef enum { HS_BC_PERIODIC, HS_BC_WALL, HS_BC_TRANSMISSIVE, HS_BC_VOID } hs_bc;

typedef struct {
    struct {
        double width, height;        /* m */
        int bc_x, bc_bottom, bc_top; /* hs_bc */
    } slab;
    struct {
        char distribution[HS_PATH_MAX];
        double porosity; /* target area fraction */
        long seed;
        double min_gap;         /* m, smallest surface-to-surface gap */
        double d_min, d_max;    /* m, NaN: the distribution file's own */
        char list[HS_PATH_MAX]; /* x,y,d CSV replacing sampling; "" if none */
    } pores;
    struct {
        double cell;      /* m */
        double resolve;   /* a pore is resolved at >= this many cells across */
        long supersample; /* level-set samples per cell edge */
    } mesh;
    hs_keyset keys;
} hs_config;

/* Defaults (the built-in 15 x 25 um HNS slab of examples/hns-slab.ini). */
hs_status hs_config_init(hs_config *cfg, hs_error *err);
/* Read an INI file over the defaults. */
hs_status hs_config_load(hs_config *cfg, const char *path, hs_error *err);
/* One section.key=value override. */
hs_status hs_config_override(hs_config *cfg, const char *assignment, hs_error *err);
/* Checks across keys (d_min < d_max, cell smaller than the slab, ...). */
hs_status hs_config_validate(const hs_config *cfg, hs_error *err);
/* Resolved INI text (malloc'd). */
char *hs_config_echo(const hs_config *cfg);
/* Key index by "section", "name" (for hs_keyset_fail). */
int hs_config_key(const hs_config *cfg, const char *section, const char *name);

/* The folder holding distributions/ and examples/ (the source tree, or
 * HOTSPOT_DATADIR in the environment). */
const char *hs_data_dir(void);

#endif
