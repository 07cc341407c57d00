/* Equations of state (DESIGN §8 "Materials"): the complete Mie-Grueneisen
 * form with the principal Hugoniot as reference, for HNS, and an ideal gas for
 * verification.
 *
 * Mie-Grueneisen, with eta = 1 - rho0/rho and v = 1/rho = v0 (1 - eta):
 *   p_H = rho0 c0^2 eta / (1 - s eta)^2                          (H1)
 *   e_H = p_H eta / (2 rho0)           (Rankine-Hugoniot, e = 0 at rho0) (H2)
 *   p   = p_H + Gamma0 rho0 (e - e_H)  (Gamma rho = Gamma0 rho0)         (MG)
 * Temperature is referred to the isentrope through (rho0, T0), on which
 * Gamma rho = const gives T_s = T0 exp(Gamma0 eta):
 *   T   = T_s(eta) + (e - e_s(eta)) / cv                          (T)
 * and e_s follows de_s/dv = -p_s, which in eta is the linear ODE
 *   de_s/deta = Gamma0 e_s + v0 p_H - Gamma0 e_H,   e_s(0) = 0       (S)
 *   e_s(eta)  = exp(Gamma0 eta) int_0^eta exp(-Gamma0 x) (v0 p_H - Gamma0 e_H) dx
 * tabulated once on a uniform eta grid by GSL quadrature. It is evaluated by
 * cubic Hermite interpolation whose node slopes come exactly from (S): linear
 * interpolation is accurate enough in value (~1e-4 K) but its piecewise-
 * constant slope breaks the Maxwell relation (dT/dv)_s = -Gamma0 rho0 T by
 * ~1e-3 relative, which tests/test_eos.c checks to 1e-5.
 *
 * References: R. Menikoff, "Complete Mie-Grueneisen equation of state",
 * LA-UR-12-22592 (2012), for (MG), (T) and (S); M. A. Wood et al., Phys. Rev.
 * B 97, 014109 (2018), Table 1, for Gamma0 of HNS; the sound speed is
 * c^2 = (dp/drho)_e + p/rho^2 (dp/de)_rho for any EOS (see eos.h). */
#include "hotspot/eos.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>

#include "hotspot/vmath.h"

#pragma GCC diagnostic ignored "-Wpsabi" /* as in strength.c */

enum { EOS_TABLE_POINTS = 4001, EOS_QUAD_LIMIT = 64 };
static const double EOS_ETA_MIN = -0.5;      /* rho = rho0 / 1.5: deep tension */
static const double EOS_ETA_MAX_S = 0.95;    /* eta_max = 0.95 / s, below the pole 1/s */
static const double EOS_QUAD_EPSREL = 1e-13; /* per table interval */

/* ---- Hugoniot reference, as functions of eta ---------------------------- */

static inline double hugoniot_dp_deta(const hs_eos *eos, double eta) /* d(H1)/deta */
{
    const double d = 1.0 - eos->s * eta;
    return eos->rho0 * eos->c0 * eos->c0 * (1.0 + eos->s * eta) / (d * d * d);
}

/* ---- isentrope table ----------------------------------------------------- */

/* Integrand of the solution of (S): exp(-Gamma0 x) (v0 p_H - Gamma0 e_H). */
static double isentrope_integrand(double x, void *params)
{
    const hs_eos *eos = params;
    const double p_h = hs_eos_hugoniot_p(eos, x);
    return exp(-eos->gamma0 * x) * (p_h / eos->rho0 - eos->gamma0 * hs_eos_hugoniot_e(eos, p_h, x));
}

static hs_status integrate(const hs_eos *eos, double a, double b, gsl_integration_workspace *w,
                           double *result, hs_error *err)
{
    gsl_function f = {isentrope_integrand, (void *)eos};
    const double epsabs = 1e-16 * eos->c0 * eos->c0; /* J/kg: 1e-9 for HNS */
    double abserr;
    const int st = gsl_integration_qag(&f, a, b, epsabs, EOS_QUAD_EPSREL, EOS_QUAD_LIMIT,
                                       GSL_INTEG_GAUSS21, w, result, &abserr);
    if (st != GSL_SUCCESS)
        return hs_fail(err, HS_ERUN,
                       "eos mie-gruneisen: isentrope quadrature on eta in [%g, %g]: %s", a, b,
                       gsl_strerror(st));
    return HS_OK;
}

/* I_k = int_0^{eta_k} of the integrand, accumulated interval by interval
 * outward from the node k0 nearest eta = 0; then e_s[k] = exp(Gamma0 eta_k) I_k. */
static hs_status fill_isentrope(hs_eos *eos, gsl_integration_workspace *w, hs_error *err)
{
    const size_t n = eos->n_table;
    double *I = eos->e_s;
    const size_t k0 = (size_t)lround(-eos->eta_min / eos->deta);
    const double eta0 = eos->eta_min + (double)k0 * eos->deta;
    hs_status st = integrate(eos, 0.0, eta0, w, &I[k0], err);
    for (size_t k = k0 + 1; k < n && st == HS_OK; ++k) {
        double piece;
        st = integrate(eos, eos->eta_min + (double)(k - 1) * eos->deta,
                       eos->eta_min + (double)k * eos->deta, w, &piece, err);
        I[k] = I[k - 1] + piece;
    }
    for (size_t k = k0; k-- > 0 && st == HS_OK;) {
        double piece;
        st = integrate(eos, eos->eta_min + (double)k * eos->deta,
                       eos->eta_min + (double)(k + 1) * eos->deta, w, &piece, err);
        I[k] = I[k + 1] - piece;
    }
    for (size_t k = 0; k < n; ++k)
        I[k] *= exp(eos->gamma0 * (eos->eta_min + (double)k * eos->deta));
    for (size_t k = 0; k + 1 < n; ++k) {
        const double eta0 = eos->eta_min + (double)k * eos->deta;
        eos->m_left[k] = hs_eos_isentrope_slope(eos, eta0, I[k]) * eos->deta;
        eos->m_right[k] = hs_eos_isentrope_slope(eos, eta0 + eos->deta, I[k + 1]) * eos->deta;
    }
    /* the 0 K isentrope: e_s less the thermal part cv T0 exp(Gamma0 eta),
     * its slope less that part's derivative, at the same nodes */
    const double cT = eos->cv * eos->T0, g = eos->gamma0;
    for (size_t k = 0; k < n; ++k)
        eos->e_c[k] = I[k] - cT * exp(g * (eos->eta_min + (double)k * eos->deta));
    for (size_t k = 0; k + 1 < n; ++k) {
        const double eta0 = eos->eta_min + (double)k * eos->deta;
        eos->c_left[k] = eos->m_left[k] - cT * g * exp(g * eta0) * eos->deta;
        eos->c_right[k] = eos->m_right[k] - cT * g * exp(g * (eta0 + eos->deta)) * eos->deta;
    }
    return st;
}

static hs_status tabulate_isentrope(hs_eos *eos, hs_error *err)
{
    eos->n_table = EOS_TABLE_POINTS;
    eos->eta_min = EOS_ETA_MIN;
    eos->eta_max = EOS_ETA_MAX_S / fmax(eos->s, 1.0); /* also keeps eta < 1 for s < 1 */
    eos->deta = (eos->eta_max - eos->eta_min) / (double)(eos->n_table - 1);
    eos->e_s = malloc(eos->n_table * sizeof *eos->e_s);
    eos->m_left = malloc(eos->n_table * sizeof *eos->m_left);
    eos->m_right = malloc(eos->n_table * sizeof *eos->m_right);
    eos->e_c = malloc(eos->n_table * sizeof *eos->e_c);
    eos->c_left = malloc(eos->n_table * sizeof *eos->c_left);
    eos->c_right = malloc(eos->n_table * sizeof *eos->c_right);
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(EOS_QUAD_LIMIT);
    if (!eos->e_s || !eos->m_left || !eos->m_right || !eos->e_c || !eos->c_left || !eos->c_right ||
        !w) {
        gsl_integration_workspace_free(w);
        hs_eos_free(eos);
        return hs_fail(err, HS_ERUN, "eos mie-gruneisen: out of memory for the isentrope table");
    }
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    const hs_status st = fill_isentrope(eos, w, err);
    gsl_set_error_handler(old);
    gsl_integration_workspace_free(w);
    if (st != HS_OK)
        hs_eos_free(eos);
    return st;
}

/* ---- parameters ---------------------------------------------------------- */

/* A finite value above lo (or at lo when allowed); NaN and inf are rejected. */
static hs_status require(const char *model, const char *name, double value, double lo,
                         bool lo_allowed, const char *unit, hs_error *err)
{
    const bool ok = isfinite(value) && (value > lo || (lo_allowed && value == lo));
    if (ok)
        return HS_OK;
    return hs_fail(err, HS_EINPUT, "eos %s: %s = %g is out of range; expected finite %s %s %g%s%s",
                   model, name, value, name, lo_allowed ? ">=" : ">", lo, unit[0] ? " " : "", unit);
}

static hs_status check_mie_gruneisen(const hs_eos *eos, hs_error *err)
{
    const char *m = "mie-gruneisen";
    hs_status st = require(m, "rho0", eos->rho0, 0.0, false, "kg/m^3", err);
    if (st == HS_OK)
        st = require(m, "c0", eos->c0, 0.0, false, "m/s", err);
    if (st == HS_OK)
        st = require(m, "s", eos->s, 0.0, true, "", err);
    if (st == HS_OK)
        st = require(m, "gamma0", eos->gamma0, 0.0, true, "", err);
    if (st == HS_OK)
        st = require(m, "cv", eos->cv, 0.0, false, "J/(kg K)", err);
    if (st == HS_OK)
        st = require(m, "T0", eos->T0, 0.0, false, "K", err);
    return st;
}

static hs_status check_ideal_gas(const hs_eos *eos, hs_error *err)
{
    hs_status st = require("ideal-gas", "gamma", eos->gamma, 1.0, false, "", err);
    if (st == HS_OK)
        st = require("ideal-gas", "cv", eos->cv, 0.0, false, "J/(kg K)", err);
    return st;
}

hs_status hs_eos_init(hs_eos *eos, hs_error *err)
{
    eos->e_s = eos->m_left = eos->m_right = NULL;
    eos->e_c = eos->c_left = eos->c_right = NULL;
    switch (eos->kind) {
    case HS_EOS_IDEAL_GAS:
        return check_ideal_gas(eos, err);
    case HS_EOS_MIE_GRUNEISEN: {
        const hs_status st = check_mie_gruneisen(eos, err);
        return st == HS_OK ? tabulate_isentrope(eos, err) : st;
    }
    }
    return hs_fail(err, HS_EINPUT, "eos: unknown kind %d; expected mie-gruneisen or ideal-gas",
                   (int)eos->kind);
}

void hs_eos_free(hs_eos *eos)
{
    free(eos->e_s);
    free(eos->m_left);
    free(eos->m_right);
    free(eos->e_c);
    free(eos->c_left);
    free(eos->c_right);
    eos->e_s = eos->m_left = eos->m_right = NULL;
    eos->e_c = eos->c_left = eos->c_right = NULL;
}

/* ---- Mie-Grueneisen ------------------------------------------------------ */

static double mg_pressure(const hs_eos *eos, double rho, double e)
{
    const double eta = hs_eos_eta(eos, rho);
    const double p_h = hs_eos_hugoniot_p(eos, eta);
    return p_h + eos->gamma0 * eos->rho0 * (e - hs_eos_hugoniot_e(eos, p_h, eta)); /* (MG) */
}

/* d(MG)/drho at fixed e = (dp_H/deta - Gamma0 rho0 de_H/deta) deta/drho, with
 * de_H/deta = (p_H + eta dp_H/deta) / (2 rho0) and deta/drho = rho0/rho^2. */
static double mg_dp_drho(const hs_eos *eos, double rho)
{
    const double eta = hs_eos_eta(eos, rho);
    const double p_h = hs_eos_hugoniot_p(eos, eta);
    const double dp_h = hugoniot_dp_deta(eos, eta);
    const double g = eos->gamma0;
    return (dp_h * (1.0 - 0.5 * g * eta) - 0.5 * g * p_h) * eos->rho0 / (rho * rho);
}

static double mg_temperature(const hs_eos *eos, double rho, double e) /* (T) */
{
    const double eta = hs_eos_eta(eos, rho);
    return eos->T0 * exp(eos->gamma0 * eta) + (e - hs_eos_isentrope_energy(eos, eta)) / eos->cv;
}

static double mg_energy_from_temperature(const hs_eos *eos, double rho, double T) /* (T) */
{
    const double eta = hs_eos_eta(eos, rho);
    return hs_eos_isentrope_energy(eos, eta) + eos->cv * (T - eos->T0 * exp(eos->gamma0 * eta));
}

/* (MG) solved for e; with Gamma0 = 0 the pressure does not depend on e and
 * there is no inverse: NaN, for the caller's guards to catch. */
static double mg_energy_from_pressure(const hs_eos *eos, double rho, double p)
{
    if (eos->gamma0 == 0.0)
        return NAN;
    const double eta = hs_eos_eta(eos, rho);
    const double p_h = hs_eos_hugoniot_p(eos, eta);
    return hs_eos_hugoniot_e(eos, p_h, eta) + (p - p_h) / (eos->gamma0 * eos->rho0);
}

/* From rest at (rho0, e = 0): Us = c0 + s up, mass and momentum jumps; the
 * energy jump gives e = up^2 / 2. */
static hs_hugoniot mg_hugoniot(const hs_eos *eos, double up)
{
    hs_hugoniot h;
    h.us = eos->c0 + eos->s * up;
    h.rho = eos->rho0 * h.us / (h.us - up);
    h.p = eos->rho0 * h.us * up;
    h.e = 0.5 * up * up;
    h.T = mg_temperature(eos, h.rho, h.e);
    return h;
}

/* ---- ideal gas ----------------------------------------------------------- */

/* From (rho0, p0) at rest: the Rankine-Hugoniot jumps give
 * Us = a up + sqrt((a up)^2 + c0^2), a = (gamma + 1)/4, c0^2 = gamma p0/rho0. */
static hs_hugoniot gas_hugoniot(const hs_eos *eos, double up, double p0)
{
    const double a = 0.25 * (eos->gamma + 1.0) * up;
    hs_hugoniot h;
    h.us = a + sqrt(a * a + eos->gamma * p0 / eos->rho0);
    h.rho = eos->rho0 * h.us / (h.us - up);
    h.p = p0 + eos->rho0 * h.us * up;
    h.e = h.p / ((eos->gamma - 1.0) * h.rho);
    h.T = h.e / eos->cv;
    return h;
}

/* ---- the interface ------------------------------------------------------- */

static inline bool is_gas(const hs_eos *eos)
{
    return eos->kind == HS_EOS_IDEAL_GAS;
}

double hs_eos_pressure(const hs_eos *eos, double rho, double e)
{
    return is_gas(eos) ? (eos->gamma - 1.0) * rho * e : mg_pressure(eos, rho, e);
}

double hs_eos_dp_de(const hs_eos *eos, double rho, double e)
{
    (void)e;
    return is_gas(eos) ? (eos->gamma - 1.0) * rho : eos->gamma0 * eos->rho0;
}

double hs_eos_dp_drho(const hs_eos *eos, double rho, double e)
{
    return is_gas(eos) ? (eos->gamma - 1.0) * e : mg_dp_drho(eos, rho);
}

double hs_eos_sound_speed2(const hs_eos *eos, double rho, double e)
{
    const double p = hs_eos_pressure(eos, rho, e);
    return hs_eos_dp_drho(eos, rho, e) + p / (rho * rho) * hs_eos_dp_de(eos, rho, e);
}

double hs_eos_temperature(const hs_eos *eos, double rho, double e)
{
    return is_gas(eos) ? e / eos->cv : mg_temperature(eos, rho, e);
}

bool hs_eos_above_zero_kelvin(const hs_eos *eos, double rho, double e)
{
    if (is_gas(eos))
        return e / eos->cv >= 0.0;
    /* T = T0 exp(Gamma0 eta) + thermal / cv: the first term is positive */
    const double eta = hs_eos_eta(eos, rho);
    const double thermal = (e - hs_eos_isentrope_energy(eos, eta)) / eos->cv;
    return thermal >= 0.0 || eos->T0 * exp(eos->gamma0 * eta) + thermal >= 0.0;
}

double hs_eos_temperature_cold(const hs_eos *eos, double rho, double e)
{
    if (is_gas(eos))
        return e / eos->cv;
    const double eta = hs_eos_eta(eos, rho), t = hs_eos_table_t(eos, eta);
    if (hs_eos_in_table(eos, t))
        return (e - hs_eos_cold_table(eos, t)) / eos->cv;
    const double x = hs_v_exp(hs_v_set1(eos->gamma0 * eta))[0];
    return eos->T0 * x + (e - hs_eos_isentrope_energy(eos, eta)) / eos->cv;
}

double hs_eos_energy_from_temperature(const hs_eos *eos, double rho, double T)
{
    return is_gas(eos) ? eos->cv * T : mg_energy_from_temperature(eos, rho, T);
}

double hs_eos_energy_from_pressure(const hs_eos *eos, double rho, double p)
{
    return is_gas(eos) ? p / ((eos->gamma - 1.0) * rho) : mg_energy_from_pressure(eos, rho, p);
}

hs_hugoniot hs_eos_hugoniot(const hs_eos *eos, double up, double p0)
{
    return is_gas(eos) ? gas_hugoniot(eos, up, p0) : mg_hugoniot(eos, up);
}
