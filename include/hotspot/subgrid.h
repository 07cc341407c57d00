/* Sub-grid hot spots (issue 14 B): pores that the mesh does not resolve
 * get the hot spot that a resolved simulation of the same pore gives.
 *
 * The table (src/study/subgrid.c builds an entry, src/io/subgrid_h5.c
 * stores it): resolved collapses, one per strength model x pore diameter x
 * piston velocity, each of a column of pores HS_SUBGRID_CELLS_DEFAULT
 * cells across in an x-periodic box whose porosity is the slab's. Each
 * entry keeps the hot spot the pore forms after it has closed: its area per
 * unit pore area and its excess temperatures above the local bulk as
 * HS_SUBGRID_SLICES equal-area slices (a quantile function), indexed by
 * the local pressure of the matrix around the pore.
 *
 * The model (src/reduce/subgrid.c): for each unresolved pore the shock has
 * passed, the material of its neighbourhood (the cells around where it
 * now lies; where unit cells overlap a cell goes to the nearer pore) is
 * split into the table's hot spot and the rest, and lifted toward the
 * table's bulk (the matrix state the resolved collapse leaves around the
 * pore) with what the hot spot leaves of the solver's heat. The hot spot
 * stands at the lifted bulk plus the slices' excess; the rest's excess
 * over the ring's bulk shrinks so that the neighbourhood's sum of m T (its
 * thermal energy, cv constant) is exactly what the solver computed. */
#ifndef HOTSPOT_SUBGRID_H
#define HOTSPOT_SUBGRID_H

#include <stdbool.h>
#include <stddef.h>

#include "hotspot/config.h"
#include "hotspot/error.h"
#include "hotspot/microstructure.h"
#include "hotspot/reduce.h"

/* The shipped tables for the HNS slab, relative to the data folder: with
 * the main job's heat conduction, and adiabatic (material.conductivity=0,
 * the paper's model). */
#define HS_SUBGRID_SHIPPED "distributions/subgrid/hns-slab.h5"
#define HS_SUBGRID_SHIPPED_ADIABATIC "distributions/subgrid/hns-slab-adiabatic.h5"

enum { HS_SUBGRID_SLICES = 64, HS_SUBGRID_MAX_D = 16, HS_SUBGRID_MAX_UP = 8 };
#define HS_SUBGRID_CELLS_DEFAULT 20.0 /* cells across a table pore */
#define HS_SUBGRID_DT_MIN 20.0        /* K above the local bulk: part of the hot spot */
#define HS_SUBGRID_AREA_MAX 0.9       /* most of a neighbourhood's material a hot spot takes */
#define HS_SUBGRID_READ_AFTER 3.0     /* collapse durations after closing: the hot spot is read */
/* pores in a table run's column, and the one read (the last but one) */
enum { HS_SUBGRID_STACK = 5, HS_SUBGRID_READ = HS_SUBGRID_STACK - 2 };

/* One resolved collapse. */
typedef struct {
    int model;                         /* hs_strength_name */
    double d, up;                      /* m, m/s */
    double pressure;                   /* Pa: mean of the pore's unit cell outside the hot spot */
    double bulk_T;                     /* K: the unit cell's bulk (hs_bulk_temperature) */
    double area_ratio;                 /* hot-spot area / pore area */
    double dT[HS_SUBGRID_SLICES];      /* K above the bulk: mean of equal-area slices, ascending */
    double t_arrival, t_close, t_read; /* s: shock at the pore, void < 1%, hot spot read */
    bool closed;
    long steps;
    double wall_s; /* not stored in the table */
} hs_subgrid_entry;

/* The configuration of a table run: cfg's material in an x-periodic box
 * as wide as cfg's porosity needs for one pore, W = d sqrt(pi / 4 phi) in
 * whole cells of d / cells, piston wall below, free surface above; in it a
 * column of HS_SUBGRID_STACK pores of diameter d, W apart, the first W
 * above the wall. The hot spot read is that of regions[HS_SUBGRID_READ]. */
hs_status hs_subgrid_column(const hs_config *cfg, int model, double d, double up, double cells,
                            hs_config *out, hs_error *err);

/* The resolved collapse of that column with strength model at piston
 * velocity up, in the material of cfg. The read pore's hot spot is read at
 * t_close + HS_SUBGRID_READ_AFTER (t_close - t_arrival), or at 10 D/Us
 * after the arrival if the pore does not close. */
hs_status hs_subgrid_entry_run(const hs_config *cfg, int model, double d, double up, double cells,
                               hs_subgrid_entry *e, hs_error *err);

typedef struct hs_subgrid_table {
    size_t n_d, n_up, n_models;
    double d[HS_SUBGRID_MAX_D];   /* m, ascending */
    double up[HS_SUBGRID_MAX_UP]; /* m/s, ascending */
    int models[2];                /* hs_strength_name: hydro and/or sgl */
    hs_subgrid_entry *e;          /* [model][d][up] */
    double porosity, cells, dT_min;
    char material[1024]; /* provenance: the [material] section as resolved */
    char version[32];
} hs_subgrid_table;

/* Every entry of a table: models x diameters (m, ascending) x velocities
 * (m/s, ascending), progress on stderr when asked. */
hs_status hs_subgrid_table_build(const hs_config *cfg, const double *d, size_t n_d,
                                 const double *up, size_t n_up, const int *models, size_t n_models,
                                 double cells, bool progress, hs_subgrid_table *t, hs_error *err);
void hs_subgrid_table_free(hs_subgrid_table *t);
hs_subgrid_entry *hs_subgrid_at(const hs_subgrid_table *t, size_t model, size_t d, size_t up);

/* The [material] section of resolved INI text (hs_config_echo's), its key
 * lines with a value only (unset keys left out), into out. */
void hs_subgrid_material_text(const char *config_text, char *out, size_t size);

/* Refuse a table whose material, porosity or models differ from a run's
 * (its resolved configuration text): HS_EINPUT with what differs. */
hs_status hs_subgrid_table_matches(const hs_subgrid_table *t, const char *table_path,
                                   const char *config_text, int model, hs_error *err);

/* The hot spot of a pore of diameter d (m) at local pressure p (Pa) for a
 * model: bilinear in (ln d, p) between the table's entries (p between the
 * two velocities whose entries bracket it at each diameter), the area
 * ratio, each slice's excess and the unit cell's bulk temperature
 * interpolated alike. Outside the table the nearest edge is used and
 * *clamped set. */
hs_status hs_subgrid_lookup(const hs_subgrid_table *t, int model, double d, double p,
                            double *area_ratio, double dT[HS_SUBGRID_SLICES], double *bulk_T,
                            bool *clamped, hs_error *err);

/* What the model did to one snapshot. */
typedef struct {
    double resolve;    /* cells across: the model took the pores under it */
    size_t unresolved; /* pores under the resolved size */
    size_t shocked;    /* of those, passed by the shock: the model applied */
    size_t groups;     /* neighbourhoods (one per pore that owns cells) */
    size_t scaled;  /* neighbourhoods whose hot spots asked for more heat or area than there was */
    size_t clamped; /* pores looked up outside the table */
    size_t empty;   /* neighbourhoods with no material around them (left alone) */
    double heat_solver; /* J/m: cv sum m (T - T_bulk,local) over the neighbourhoods */
    double heat_table;  /* J/m: what the table's hot spots asked for */
    double heat_placed; /* J/m: what they got */
    size_t lifted;      /* neighbourhoods given hot spots (and lifted) */
    double lift_sum;    /* K: their lifts, summed */
} hs_subgrid_stats;

/* A sub-grid hot spot (one per pore the model applied to). */
typedef struct {
    double x, y, d;  /* m: where the pore now lies, its diameter */
    double pressure; /* Pa, local */
    double bulk_T;   /* K: the bulk its hot spot stands on (the ring's + lift) */
    double lift;     /* K: its neighbourhood's lift to the table's bulk */
    double scale;    /* 1, or the factor the hot spot was scaled by */
    size_t first, n; /* its parcels: view cells [nx ny + first, + n) */
} hs_subgrid_spot;

/* The snapshot with the model applied: arrays of nx ny + n_extra cells
 * (the extra ones are the hot spots' parcels, each at most one cell of
 * material), the view over them, and the spots. */
typedef struct {
    hs_snapshot_view view;
    double *buffer;
    size_t n_spots;
    hs_subgrid_spot *spot;
    hs_subgrid_stats stats;
} hs_subgrid_applied;

/* The model on snapshot s (pressure: its pressure field, Pa) of a run whose
 * pores are pores (initial positions), whose initial void fraction is
 * void0, initial material density rho0, specific heat cv (for the heats
 * in stats), with strength model and pores under resolve cells across
 * unresolved. */
hs_status hs_subgrid_apply(const hs_subgrid_table *t, int model, const hs_snapshot_view *s,
                           const double *pressure, const double *void0, double rho0, double cv,
                           const hs_pore *pores, size_t n_pores, double resolve,
                           hs_subgrid_applied *out, hs_error *err);
void hs_subgrid_applied_free(hs_subgrid_applied *a);

/* The table file (src/io/subgrid_h5.c). Writing: no time stamps, so the
 * same table writes the same bytes. */
hs_status hs_subgrid_table_write(const char *path, const hs_subgrid_table *t,
                                 const char *config_text, hs_error *err);
hs_status hs_subgrid_table_read(const char *path, hs_subgrid_table *t, hs_error *err);

#endif
