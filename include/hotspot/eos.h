/* Equations of state behind one small interface (DESIGN §8, STYLE: PLUTO's
 * EOS directories): pressure and its derivatives, temperature, and the
 * inverses the initial conditions need. The sound speed is computed once,
 * generically, from the derivatives: c^2 = (dp/drho)_e + p/rho^2 (dp/de)_rho.
 * A material model knows no mesh and does no I/O. */
#ifndef HOTSPOT_EOS_H
#define HOTSPOT_EOS_H

#include <stdbool.h>
#include <stddef.h>

#include "hotspot/error.h"

typedef enum { HS_EOS_MIE_GRUNEISEN, HS_EOS_IDEAL_GAS } hs_eos_kind;

typedef struct {
    hs_eos_kind kind;
    /* Mie-Grueneisen, Hugoniot reference: Us = c0 + s up, Gamma rho = Gamma0 rho0 */
    double rho0, c0, s, gamma0, cv, T0;
    /* ideal gas: p = (gamma - 1) rho e, T = e / cv */
    double gamma;
    /* isentrope through (rho0, T0): e_s tabulated on a uniform eta = 1 - rho0/rho grid */
    size_t n_table;
    double eta_min, eta_max, deta;
    double *e_s;
    /* Hermite slopes at each interval's left and right node, (S) times deta,
     * evaluated where the interpolation always evaluated them */
    double *m_left, *m_right;
    /* the 0 K isentrope e_c = e_s - cv T0 exp(Gamma0 eta) on the same grid,
     * with its Hermite slopes (times deta): inside the table the temperature
     * (e - e_c) / cv and the heat above 0 K e - e_c need no exponential */
    double *e_c, *c_left, *c_right;
} hs_eos;

/* Check parameters and, for Mie-Grueneisen, tabulate the isentrope (GSL
 * quadrature). Fill the parameter fields first. */
hs_status hs_eos_init(hs_eos *eos, hs_error *err);
void hs_eos_free(hs_eos *eos);

double hs_eos_pressure(const hs_eos *eos, double rho, double e);
double hs_eos_dp_de(const hs_eos *eos, double rho, double e);   /* at fixed rho */
double hs_eos_dp_drho(const hs_eos *eos, double rho, double e); /* at fixed e */
double hs_eos_sound_speed2(const hs_eos *eos, double rho, double e);
double hs_eos_temperature(const hs_eos *eos, double rho, double e);
/* The temperature that the solver's strips compute (the SGL stress
 * update, src/solver/stress.c), for one cell: (e - e_c) / cv from the 0 K
 * isentrope's table inside it, hs_eos_temperature's (T) with vmath.h's
 * exponential outside. Within 1e-12 of hs_eos_temperature (tested). */
double hs_eos_temperature_cold(const hs_eos *eos, double rho, double e);
double hs_eos_energy_from_temperature(const hs_eos *eos, double rho, double T);
/* hs_eos_temperature(rho, e) >= 0, decided without the exponential where
 * the energy is above the isentrope (the solver's guard, every cell every
 * step); the same answer (tested). */
bool hs_eos_above_zero_kelvin(const hs_eos *eos, double rho, double e);
double hs_eos_energy_from_pressure(const hs_eos *eos, double rho, double p);

/* The principal Hugoniot from the reference state (rho0, e = 0 for
 * Mie-Grueneisen; rho0 and p0 for a gas) driven by a piston at up. */
typedef struct {
    double us, rho, p, e, T;
} hs_hugoniot;
hs_hugoniot hs_eos_hugoniot(const hs_eos *eos, double up, double p0);

/* hs_eos_state and the isentrope, inline for the solver's loops. */
#include "hotspot/eos_inline.h"

#endif
