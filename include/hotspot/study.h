/* Studies: many runs of one scene with a parameter swept, reduced to the
 * numbers a method comparison needs. */
#ifndef HOTSPOT_STUDY_H
#define HOTSPOT_STUDY_H

#include <stdbool.h>
#include <stddef.h>

#include "hotspot/config.h"
#include "hotspot/error.h"
#include "hotspot/solver.h"

/* Single-pore collapse (the paper's training geometry, its Fig. 3): the
 * normalized pore area A(t)/A(0) against t/tau, tau = D/Us, with t counted
 * from the shock's arrival at the pore's upstream wall. */
typedef struct {
    int model;                   /* hs_strength_name */
    double up, us, tau, diameter; /* m/s, m/s (EOS Hugoniot), s, m */
    size_t n;
    double *t_over_tau, *area;   /* the samples, one per step after arrival */
    double slope;  /* dA/d(t/tau), least squares over 0.2 <= A <= 0.8 (NaN: too few) */
    double t_half; /* t/tau at A = 0.5 (NaN: not reached) */
    bool closed;   /* A fell under 0.01 */
    long steps;
    double wall_s;
} hs_collapse_run;

/* Run cfg (one void circle region: the pore) with strength model and piston
 * velocity up until the pore closes, t/tau reaches t_max_over_tau or the
 * shock reaches the free surface. */
hs_status hs_study_collapse(const hs_config *cfg, int model, double up, double t_max_over_tau,
                            hs_collapse_run *out, hs_error *err);
void hs_collapse_run_free(hs_collapse_run *r);

/* The first [region.*] void circle of cfg (a study's pore), or -1; *count
 * (if given) gets how many there are. */
long hs_study_pore(const hs_config *cfg, size_t *count);

/* The void area below height y_top (a pore's area, when nothing else is
 * void there). */
double hs_study_void_below(const hs_solver *s, double y_top);


/* ---- convergence and cost (issue 6) ------------------------------------ */

#include "hotspot/reduce.h"

/* A method variant: remap order, interface reconstruction, strength. */
typedef struct {
    char name[32];
    int remap, interfaces, strength; /* hs_remap_order, hs_interface_method, hs_strength_name */
} hs_variant;

/* One run of a scene at a cell size, to the shock's arrival at the free
 * surface: cost, and what the errors are measured on. */
typedef struct {
    hs_variant variant;
    size_t nx, ny;
    double cell;
    long steps;
    double wall_s, grind_ns; /* grind: per stepped cell */
    double cell_steps;       /* cells stepped, summed over the steps */
    bool ok;            /* false: a guard stopped it (message kept) */
    char failure[256];
    double t_end, potency, excess_potency, bulk_T;
    double collapse_time; /* single-pore scenes: from the shock's arrival at the pore to
                             A/A0 < 0.01 (NaN: none or not closed) */
    double energy_drift;
    double min_T;   /* K, over the material cells at the end */
    bool finite;    /* every output field finite at the end */
    hs_histogram hist; /* of the shocked HNS at the end */
} hs_scene_run;

/* Run cfg with the variant on square cells of width / nx (the height must
 * be a whole number of them) with micro void fraction void0 (NULL: none)
 * built for that mesh. */
hs_status hs_study_scene(const hs_config *cfg, const hs_variant *v, size_t nx,
                         const double *void0, hs_scene_run *out, hs_error *err);
void hs_scene_run_free(hs_scene_run *r);

/* ---- the collapse-rate map (the paper's Fig. 4, issue 16) --------------- */

enum { HS_MAP_MAX_D = 64, HS_MAP_MAX_UP = 64 };

/* n values from lo to hi, evenly spaced in log (the ends exactly lo, hi). */
void hs_log_spaced(double lo, double hi, size_t n, double *out);

/* One point of the map: a collapse run of SGL at pore diameter d. */
typedef struct {
    double d, up, us;  /* m, m/s, m/s */
    double p, rho;     /* the Hugoniot jump from rest: rho0 Us up, rho0 Us / (Us - up) */
    double rate;       /* -dA/d(t/tau) (NaN: the area never fell through 0.2..0.8) */
    double t_half;     /* t/tau at A = 0.5 */
    bool closed;
    long steps;
    double wall;       /* s (NaN: not recorded) */
} hs_map_point;

hs_map_point hs_map_point_of(double rho0, double d, double up, double us, double slope,
                             double t_half, bool closed, long steps, double wall);

/* A map: n_up x n_d points (diameter fastest) at cells across the pore,
 * and convergence pairs, the same (d, up) at coarse_cells and fine_cells. */
typedef struct {
    size_t n_d, n_up;
    const double *d, *up; /* increasing */
    double cells;
    const hs_map_point *points;
    size_t n_conv;
    const hs_map_point *coarse, *fine;
    double coarse_cells, fine_cells;
    bool with_wall; /* map.csv carries each run's wall time */
} hs_map;

/* What the map says: per velocity the transition diameter (the rate
 * halfway between its extremes over the diameters, log-interpolated; NaN
 * when the rise is under 5 times the noise: the largest rate change of
 * the velocity's own convergence pairs, or of all pairs where it has none)
 * and the viscosity mu = a0 sqrt(rho P) (a0 = D / 2) whose Re = 1 line
 * passes through it; their geometric mean; worst: the largest change. */
typedef struct {
    double d_t[HS_MAP_MAX_UP], mu[HS_MAP_MAX_UP], noise[HS_MAP_MAX_UP];
    double mu_fit, worst;
} hs_map_result;

void hs_map_analyse(const hs_map *m, hs_map_result *r);
/* DIR/map.csv, convergence.csv, map.json and map.png, all or nothing. */
hs_status hs_map_write(const char *dir, const hs_map *m, const hs_map_result *r, hs_error *err);
/* The transition table and the viscosity, as the study prints them. */
void hs_map_print(FILE *out, const hs_map *m, const hs_map_result *r);

#endif
