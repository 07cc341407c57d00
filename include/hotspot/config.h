/* The run configuration (DESIGN §4): [slab], [pores], [mesh], [material],
 * [impact], [run] and any number of [region.NAME] sections, every key in SI
 * after parsing. */
#ifndef HOTSPOT_CONFIG_H
#define HOTSPOT_CONFIG_H

#include <stdbool.h>

#include "hotspot/keys.h"

typedef enum { HS_BC_PERIODIC, HS_BC_WALL, HS_BC_TRANSMISSIVE, HS_BC_VOID } hs_bc;
typedef enum { HS_MATERIAL_HNS, HS_MATERIAL_IDEAL_GAS, HS_MATERIAL_VOID } hs_material_name;
typedef enum { HS_STRENGTH_NONE, HS_STRENGTH_HYDRO, HS_STRENGTH_SGL } hs_strength_name;
typedef enum { HS_REMAP_VANLEER, HS_REMAP_DONOR } hs_remap_order;
/* The still material ahead of the shock: skipped (a window of the mesh is
 * stepped) or computed like the rest. */
typedef enum { HS_QUIESCENT_SKIP, HS_QUIESCENT_COMPUTE } hs_quiescent_mode;
typedef enum { HS_INTERFACE_PLIC, HS_INTERFACE_NONE } hs_interface_method;
typedef enum { HS_SHAPE_RECTANGLE, HS_SHAPE_CIRCLE } hs_shape;

enum { HS_MAX_REGIONS = 16 };

/* [region.NAME]: an initial state of a sub-area, applied after the fill in
 * file order. Unset values (NaN) keep what the fill put there. */
typedef struct {
    char name[64];
    int shape;                      /* hs_shape */
    double x0, x1, y0, y1;          /* rectangle, m */
    double cx, cy, r;               /* circle, m */
    int material;                   /* hs_material_name */
    double density, pressure, temperature, velocity_x, velocity_y;
    double velocity_r; /* circles: radial speed from the centre (negative: inward) */
} hs_region;

/* [material]: the one material of a run (with void); NaN: built-in value. */
typedef struct {
    int name; /* hs_material_name, not void */
    double rho0, c0, s, gamma0, cv, T0, conductivity;
    double G0, Y_A, T_m0, C1, C2, Y_P, U_K;
    double gamma;
} hs_material_config;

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
    struct {
        double diameter;     /* m: scale the scene so its pore has this diameter; NaN: as written */
        double cells_across; /* with diameter: the cell is diameter / cells_across */
    } scale;
    hs_material_config material;
    struct {
        double up; /* m/s: the material starts at -up toward the bottom wall */
    } impact;
    struct {
        int strength; /* hs_strength_name */
        double cfl;
        char end[HS_TEXT_MAX]; /* "shock" or a time */
        double end_time;       /* s, NaN: when the shock reaches the free surface */
        long snapshots, threads, max_steps;
        double q_quad, q_lin; /* artificial viscosity coefficients */
        double hourglass;     /* Flanagan-Belytschko viscous hourglass coefficient */
        int remap;            /* hs_remap_order */
        int interfaces;       /* hs_interface_method */
        int quiescent;        /* hs_quiescent_mode */
        double memory_limit;  /* B; NaN: 80% of this machine's memory */
        double checkpoint;    /* s of wall-clock time between checkpoints; NaN: none */
    } run;
    size_t n_regions;
    hs_region regions[HS_MAX_REGIONS];
    hs_keyset region_keys[HS_MAX_REGIONS];
    char region_sections[HS_MAX_REGIONS][80];
    hs_keyset keys;
} hs_config;

/* Is [pores] distribution = none (a scene without packed pores)? */
bool hs_config_no_pores(const hs_config *cfg);

/* Defaults (the built-in 15 x 25 um HNS slab of examples/hns-slab.ini). */
hs_status hs_config_init(hs_config *cfg, hs_error *err);
/* Read an INI file over the defaults. */
hs_status hs_config_load(hs_config *cfg, const char *path, hs_error *err);
/* One section.key=value override. */
hs_status hs_config_override(hs_config *cfg, const char *assignment, hs_error *err);
/* Resolve what depends on other keys (material built-ins, run.end) and
 * check across keys (d_min < d_max, cell smaller than the slab, regions). */
hs_status hs_config_validate(hs_config *cfg, hs_error *err);
/* The value of [section] key in resolved INI text (a run file's stored
 * configuration), into out; "" if absent. */
void hs_config_text_value(const char *text, const char *section, const char *key, char *out,
                          size_t size);
/* Do two resolved configuration texts (hs_config_echo) differ in a key
 * that changes the answer (all but [run] checkpoint, threads and
 * memory_limit)? If so, what names the first such line of each. */
bool hs_config_text_differs(const char *a, const char *b, char *what, size_t size);
/* A copy whose keys read and write the copy (a plain struct copy's keys
 * still point at the original: its echo would print the original's
 * values). */
void hs_config_copy(hs_config *dst, const hs_config *src);
/* Resolved INI text (malloc'd). */
char *hs_config_echo(const hs_config *cfg);
/* Key index by "section", "name" (for hs_keyset_fail). */
int hs_config_key(const hs_config *cfg, const char *section, const char *name);
/* Does a piston drive a shock through the slab ([impact] up > 0 and
 * [slab] bc_bottom = wall)? What end = shock, which waits for that shock
 * to reach the top, needs: without it the run would never end. */
bool hs_config_piston_drives(const hs_config *cfg);

/* The folder holding distributions/ and examples/ (the source tree, or
 * HOTSPOT_DATADIR in the environment). */
const char *hs_data_dir(void);

#endif
