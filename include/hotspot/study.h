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

#endif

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
