/* Internal to the solver: the Mie-Grueneisen EOS's isentropes for strips of
 * cells that vectorise. The 0 K isentrope's energy e_c(eta) from its own
 * table (hs_eos's e_c): DeBar's return takes the heat above it, e - e_c,
 * every step (remap_momentum.c), and SGL's stress update the temperature
 * (e - e_c) / cv (stress.c), with no exponential inside the table; the
 * caller takes the cells outside it one at a time. The isentrope through
 * (rho0, T0), e_s(eta), and its temperature term T0 exp(Gamma0 eta): heat
 * conduction's temperatures (conduction.c, when it is on). The exponential
 * is vmath.h's (within 1 ulp of libm's), four lanes at a time in a strip and
 * in one lane for one cell, so that a cell gets bitwise the same value
 * either way; e_s is hs_eos_isentrope_energy's, the table or its tangent
 * lines, chosen by selects. */
#ifndef HOTSPOT_SOLVER_ISENTROPE_H
#define HOTSPOT_SOLVER_ISENTROPE_H

#include <math.h>
#include <string.h>

#include "hotspot/eos.h"
#include "hotspot/minmax.h"
#include "hotspot/vmath.h"

/* What a strip reads besides the table: the EOS's constants and the
 * tangent lines at the table's first (0) and last (1) node, as
 * hs_eos_isentrope_energy computes them. */
typedef struct {
    double rho0, cv, T0, gamma0, eta_min, deta, last, last_in;
    double e_0, slope_0, eta_0, e_1, slope_1, eta_1;
} hs_isentrope;

static inline hs_isentrope hs_isentrope_of(const hs_eos *eos)
{
    const size_t last = eos->n_table - 1;
    hs_isentrope c = {.rho0 = eos->rho0,
                      .cv = eos->cv,
                      .T0 = eos->T0,
                      .gamma0 = eos->gamma0,
                      .eta_min = eos->eta_min,
                      .deta = eos->deta,
                      .last = (double)last,
                      /* the last t in the table (its node k + 1 exists) */
                      .last_in = nextafter((double)last, 0.0),
                      .eta_0 = eos->eta_min, /* + 0 deta, as hs_eos_isentrope_energy has it */
                      .eta_1 = eos->eta_min + (double)last * eos->deta,
                      .e_0 = eos->e_s[0],
                      .e_1 = eos->e_s[last]};
    c.slope_0 = hs_eos_isentrope_slope(eos, c.eta_0, c.e_0);
    c.slope_1 = hs_eos_isentrope_slope(eos, c.eta_1, c.e_1);
    return c;
}

/* hs_eos_isentrope_energy(eos, eta), bitwise, without a branch: the table
 * read at an index clamped into it (NaN goes to 0, so that the reads stay
 * inside it; the value is kept only in the table), the tangent lines
 * elsewhere. eos: a local copy in the caller's loop, so that its table
 * pointers stay in registers. */
__attribute__((always_inline)) static inline double
hs_isentrope_energy_sel(const hs_eos *eos, const hs_isentrope *c, double eta)
{
    const double t = (eta - c->eta_min) / c->deta;
    const int in_table = (t >= 0.0) & (t < c->last);
    const double inside = hs_eos_isentrope_table(eos, hs_min(hs_max(t, 0.0), c->last_in));
    const int high = t >= c->last;
    const double e_k = high ? c->e_1 : c->e_0, slope = high ? c->slope_1 : c->slope_0;
    const double eta_k = high ? c->eta_1 : c->eta_0;
    const double outside = e_k + slope * (eta - eta_k);
    return in_table ? inside : outside;
}

/* The 0 K isentrope's energy e_c(eta) from its table at t = (eta -
 * eta_min) / deta, read at an index clamped into it as in
 * hs_isentrope_energy_sel; the value holds where hs_isentrope_inside(t):
 * outside, the caller takes e_s's tangent line and the exponential, a cell
 * at a time (hs_eos_temperature_cold's order). */
__attribute__((always_inline)) static inline double hs_isentrope_t(const hs_isentrope *c,
                                                                   double eta)
{
    return (eta - c->eta_min) / c->deta;
}

__attribute__((always_inline)) static inline int hs_isentrope_inside(const hs_isentrope *c,
                                                                     double t)
{
    return (t >= 0.0) & (t < c->last);
}

__attribute__((always_inline)) static inline double
hs_isentrope_cold_sel(const hs_eos *eos, const hs_isentrope *c, double t)
{
    return hs_eos_cold_table(eos, hs_min(hs_max(t, 0.0), c->last_in));
}

/* exp(x[i]) in place for i < m, four lanes at a time; x has room for m
 * rounded up to whole vectors (the lanes past m are set to 0 first). */
static inline void hs_isentrope_exp_strip(long m, double *x)
{
    const long mv = (m + HS_VLANES - 1) / HS_VLANES * HS_VLANES;
    for (long i = m; i < mv; ++i)
        x[i] = 0.0;
    for (long i = 0; i < mv; i += HS_VLANES) {
        hs_vd v;
        memcpy(&v, x + i, sizeof v);
        v = hs_v_exp(v);
        memcpy(x + i, &v, sizeof v);
    }
}

/* The same exponential in one lane. */
static inline double hs_isentrope_exp1(double x)
{
    return hs_v_exp(hs_v_set1(x))[0];
}

#endif
