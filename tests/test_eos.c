/* Equations of state (src/physics/eos.c): the Mie-Grueneisen form must give
 * back its own Hugoniot, be thermodynamically consistent (Maxwell relation,
 * sound speed = isentropic derivative, long isentropes), reproduce the HNS
 * numbers of DESIGN §8, stay finite in tension, invert exactly, and match a
 * direct quadrature of the isentrope off the table's grid, and give the
 * same temperature from the 0 K isentrope's table; the ideal gas must
 * satisfy the Rankine-Hugoniot jumps; bad parameters are named. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <string.h>

#include "check.h"
#include "hotspot/eos.h"

/* |a - b| <= tol |b| */
#define CHECK_REL(a, b, tol)                                                                       \
    CHECK(fabs((double)(a) - (double)(b)) <= (tol)*fabs((double)(b)),                              \
          "%s = %.15g, %s = %.15g, rel %.3g > %.3g", #a, (double)(a), #b, (double)(b),             \
          fabs((double)(a) - (double)(b)) / fabs((double)(b)), (double)(tol))

static const double UPS[] = {300.0, 600.0, 1000.0, 1500.0}; /* m/s */

/* Built-in HNS (DESIGN §8): rho0, c0, s, Gamma0 (Wood et al. 2018), cv, T0. */
static hs_eos hns_params(void)
{
    return (hs_eos){.kind = HS_EOS_MIE_GRUNEISEN,
                    .rho0 = 1744.0,
                    .c0 = 2700.0,
                    .s = 2.0,
                    .gamma0 = 1.625,
                    .cv = 1000.0,
                    .T0 = 300.0};
}

static hs_eos air_params(void)
{
    return (hs_eos){.kind = HS_EOS_IDEAL_GAS, .rho0 = 1.2, .gamma = 1.4, .cv = 718.0};
}

/* One RK4 step of the isentrope de/dv = -p(1/v, e) from v to v + dv. */
static double isentrope_step(const hs_eos *eos, double v, double e, double dv)
{
    const double k1 = -hs_eos_pressure(eos, 1.0 / v, e);
    const double k2 = -hs_eos_pressure(eos, 1.0 / (v + 0.5 * dv), e + 0.5 * dv * k1);
    const double k3 = -hs_eos_pressure(eos, 1.0 / (v + 0.5 * dv), e + 0.5 * dv * k2);
    const double k4 = -hs_eos_pressure(eos, 1.0 / (v + dv), e + dv * k3);
    return e + dv / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

/* e at density rho_to on the isentrope through (rho, e), in n RK4 steps. */
static double isentrope_energy_at(const hs_eos *eos, double rho, double e, double rho_to, int n)
{
    const double v = 1.0 / rho, dv = (1.0 / rho_to - v) / n;
    for (int k = 0; k < n; ++k)
        e = isentrope_step(eos, v + k * dv, e, dv);
    return e;
}

/* (1) At (rho_H(up), up^2/2) the EOS gives p = rho0 Us up; and solving the
 * Rankine-Hugoniot energy jump e = p(rho, e) (v0 - v)/2 with the EOS alone
 * recovers e = up^2/2 and Us = c0 + s up from (p, rho). */
static void test_hugoniot_recovered(const hs_eos *eos)
{
    for (size_t k = 0; k < sizeof UPS / sizeof UPS[0]; ++k) {
        const double up = UPS[k], us = eos->c0 + eos->s * up;
        const double rho = eos->rho0 * us / (us - up), e = 0.5 * up * up;
        const double p = hs_eos_pressure(eos, rho, e);
        CHECK_REL(p, eos->rho0 * us * up, 1e-9);

        const double dv = 1.0 / eos->rho0 - 1.0 / rho;
        const double a = hs_eos_pressure(eos, rho, 0.0), b = hs_eos_dp_de(eos, rho, 0.0);
        const double e_rh = 0.5 * a * dv / (1.0 - 0.5 * b * dv);
        const double p_rh = hs_eos_pressure(eos, rho, e_rh);
        CHECK_REL(e_rh, e, 1e-9);
        CHECK_REL(e_rh, 0.5 * p_rh * dv, 1e-12);

        const double eta = 1.0 - eos->rho0 / rho;
        const double us_rec = sqrt(p_rh / (eos->rho0 * eta)), up_rec = eta * us_rec;
        CHECK_REL(us_rec, eos->c0 + eos->s * up_rec, 1e-6);

        const hs_hugoniot h = hs_eos_hugoniot(eos, up, 0.0);
        CHECK_REL(h.us, us, 1e-14);
        CHECK_REL(h.rho, rho, 1e-14);
        CHECK_REL(h.p, p, 1e-9);
        CHECK_REL(h.e, e, 1e-14);
        CHECK_REL(h.T, hs_eos_temperature(eos, rho, e), 1e-14);
    }
}

/* (2) Consistency, by central differences along isentropes integrated with
 * the EOS's own pressure: (dT/dv)_s = -Gamma0 rho0 T (Maxwell, with Gamma rho
 * = Gamma0 rho0) and c^2 = (dp/drho)_s. States are (rho/rho0, T). */
static const double STATES[][2] = {{0.75, 250.0}, {0.9, 300.0},  {1.0, 300.0},
                                   {1.0, 700.0},  {1.15, 400.0}, {1.3, 1200.0}};

static void test_consistency(const hs_eos *eos)
{
    for (size_t k = 0; k < sizeof STATES / sizeof STATES[0]; ++k) {
        const double rho = STATES[k][0] * eos->rho0;
        const double e = hs_eos_energy_from_temperature(eos, rho, STATES[k][1]);
        const double T = hs_eos_temperature(eos, rho, e);

        const double v = 1.0 / rho, hv = 1e-4 * v;
        const double e_lo = isentrope_step(eos, v, e, -hv), e_hi = isentrope_step(eos, v, e, hv);
        const double dT_dv = (hs_eos_temperature(eos, 1.0 / (v + hv), e_hi) -
                              hs_eos_temperature(eos, 1.0 / (v - hv), e_lo)) /
                             (2.0 * hv);
        CHECK_REL(dT_dv, -T * eos->gamma0 * eos->rho0, 1e-5);

        const double hr = 1e-5 * rho;
        const double p_hi =
            hs_eos_pressure(eos, rho + hr, isentrope_energy_at(eos, rho, e, rho + hr, 1));
        const double p_lo =
            hs_eos_pressure(eos, rho - hr, isentrope_energy_at(eos, rho, e, rho - hr, 1));
        const double c2 = hs_eos_sound_speed2(eos, rho, e);
        CHECK_REL(c2, (p_hi - p_lo) / (2.0 * hr), 1e-6);
        printf("  rho/rho0 %.2f T %6.1f K: dT/dv %.6e, c^2 %.6e m^2/s^2\n", STATES[k][0], T, dT_dv,
               c2);
    }
}

/* (2) Long isentropes: T = T1 exp(-Gamma0 rho0 (v - v1)) exactly, and the one
 * through (rho0, T0) is the tabulated reference T_s = T0 exp(Gamma0 eta). */
static void test_long_isentropes(const hs_eos *eos)
{
    const double ends[] = {0.7, 0.9, 1.2, 1.45};
    const double starts[] = {300.0, 800.0};
    for (size_t i = 0; i < 2; ++i) {
        const double e1 = hs_eos_energy_from_temperature(eos, eos->rho0, starts[i]);
        for (size_t k = 0; k < sizeof ends / sizeof ends[0]; ++k) {
            const double rho = ends[k] * eos->rho0;
            const double e = isentrope_energy_at(eos, eos->rho0, e1, rho, 4000);
            const double dv = 1.0 / rho - 1.0 / eos->rho0;
            const double T_exact = starts[i] * exp(-eos->gamma0 * eos->rho0 * dv);
            CHECK_NEAR(hs_eos_temperature(eos, rho, e), T_exact, 1e-6);
        }
    }
}

/* Round x and ref to three significant figures of ref and compare. */
static int same_3sf(double x, double ref)
{
    const double ulp3 = pow(10.0, floor(log10(fabs(ref))) - 2.0);
    return round(x / ulp3) == round(ref / ulp3);
}

/* (3) DESIGN §8: at up = 0.6 km/s, Us = 3.90 km/s, p = 4.08 GPa, rho = 2061
 * kg/m^3, T ~ 428 K. */
static void test_hns_design_point(const hs_eos *eos)
{
    const hs_hugoniot h = hs_eos_hugoniot(eos, 600.0, 0.0);
    printf("  HNS Hugoniot at up = 0.6 km/s: Us %.6g m/s, p %.6g Pa, rho %.6g kg/m^3, "
           "e %.6g J/kg, T %.4f K\n",
           h.us, h.p, h.rho, h.e, h.T);
    CHECK(same_3sf(h.us, 3900.0), "Us = %g", h.us);
    CHECK(same_3sf(h.p, 4.08e9), "p = %g", h.p);
    CHECK(same_3sf(h.rho, 2061.0), "rho = %g", h.rho);
    CHECK_NEAR(h.T, 428.0, 2.0);
}

/* (4) Tension down to 0.6 rho0: finite p, c^2, T, and p < 0 at e = 0. */
static void test_tension(const hs_eos *eos)
{
    const double ratios[] = {0.95, 0.8, 0.7, 0.6};
    for (size_t k = 0; k < sizeof ratios / sizeof ratios[0]; ++k) {
        const double rho = ratios[k] * eos->rho0;
        const double es[] = {0.0, hs_eos_energy_from_temperature(eos, rho, eos->T0)};
        for (size_t j = 0; j < 2; ++j) {
            const double p = hs_eos_pressure(eos, rho, es[j]);
            const double c2 = hs_eos_sound_speed2(eos, rho, es[j]);
            const double T = hs_eos_temperature(eos, rho, es[j]);
            CHECK(isfinite(p) && isfinite(c2) && isfinite(T), "rho %g e %g: p %g c2 %g T %g", rho,
                  es[j], p, c2, T);
            CHECK(j == 1 || p < 0.0, "rho %g e = 0: p = %g, expected tension", rho, p);
            printf("  rho/rho0 %.2f e %10.4g J/kg: p %11.4e Pa, c^2 %11.4e m^2/s^2, T %8.2f K\n",
                   ratios[k], es[j], p, c2, T);
        }
    }
}

/* (5) energy_from_temperature and energy_from_pressure invert temperature and
 * pressure, inside, below and above the table. */
static void test_inverses(const hs_eos *eos, const double *rhos, size_t n)
{
    const double Ts[] = {50.0, 300.0, 1500.0};
    const double ps[] = {-1e9, 1e5, 2e10};
    for (size_t k = 0; k < n; ++k) {
        for (size_t j = 0; j < 3; ++j) {
            const double e = hs_eos_energy_from_temperature(eos, rhos[k], Ts[j]);
            CHECK_REL(hs_eos_temperature(eos, rhos[k], e), Ts[j], 1e-10);
            /* relative to the pressure scale at this density, which far up the
             * Hugoniot dwarfs a 1e5 Pa target */
            const double e_p = hs_eos_energy_from_pressure(eos, rhos[k], ps[j]);
            const double scale = fabs(ps[j]) + fabs(hs_eos_pressure(eos, rhos[k], 0.0));
            CHECK_NEAR(hs_eos_pressure(eos, rhos[k], e_p), ps[j], 1e-10 * scale);
        }
    }
}

/* (6) Ideal gas: p, c^2 = gamma p/rho, and the Hugoniot from (rho0, p0) obeys
 * the mass, momentum and energy jumps; strong shocks compress by (g+1)/(g-1). */
static void test_ideal_gas(void)
{
    hs_eos gas = air_params();
    hs_error err;
    CHECK_OK(hs_eos_init(&gas, &err), err);
    CHECK(gas.e_s == NULL, "ideal gas allocated an isentrope table");
    const double rho = 2.0, e = 3e5, p = hs_eos_pressure(&gas, rho, e);
    CHECK_REL(p, 0.4 * rho * e, 1e-15);
    CHECK_REL(hs_eos_sound_speed2(&gas, rho, e), gas.gamma * p / rho, 1e-14);
    double p2, c2;
    hs_eos_state(&gas, rho, e, &p2, &c2);
    CHECK_REL(p2, p, 1e-15);
    CHECK_REL(c2, gas.gamma * p / rho, 1e-14);
    CHECK_REL(hs_eos_temperature(&gas, rho, e), e / gas.cv, 1e-15);

    const double p0 = 1e5, e0 = p0 / ((gas.gamma - 1.0) * gas.rho0);
    const double ups[] = {1.0, 100.0, 1000.0};
    for (size_t k = 0; k < 3; ++k) {
        const hs_hugoniot h = hs_eos_hugoniot(&gas, ups[k], p0);
        CHECK_REL(h.rho * (h.us - ups[k]), gas.rho0 * h.us, 1e-12);
        CHECK_REL(h.p - p0, gas.rho0 * h.us * ups[k], 1e-10);
        CHECK_REL(h.e - e0, 0.5 * (h.p + p0) * (1.0 / gas.rho0 - 1.0 / h.rho), 1e-8);
        CHECK_REL(hs_eos_pressure(&gas, h.rho, h.e), h.p, 1e-12);
        CHECK_REL(h.T, h.e / gas.cv, 1e-15);
    }
    const hs_hugoniot weak = hs_eos_hugoniot(&gas, 1e-3, p0);
    CHECK_REL(weak.us, sqrt(gas.gamma * p0 / gas.rho0), 1e-5);
    const hs_hugoniot strong = hs_eos_hugoniot(&gas, 1e6, p0);
    CHECK_REL(strong.rho / gas.rho0, (gas.gamma + 1.0) / (gas.gamma - 1.0), 1e-6);

    const double rhos[] = {0.1, 1.2, 50.0};
    test_inverses(&gas, rhos, 3);
    hs_eos_free(&gas);
}

/* (7) Non-physical parameters: HS_EINPUT, the parameter named, no table. */
static void rejects(hs_eos eos, const char *name)
{
    hs_error err = {HS_OK, ""};
    char needle[32];
    snprintf(needle, sizeof needle, ": %s = ", name);
    CHECK(hs_eos_init(&eos, &err) == HS_EINPUT, "%s accepted", name);
    CHECK(strstr(err.msg, needle) != NULL, "message '%s' lacks '%s'", err.msg, needle);
    CHECK(eos.e_s == NULL, "%s: table left allocated", name);
    hs_eos_free(&eos);
}

static void test_bad_parameters(void)
{
    hs_eos e = hns_params();
    e.rho0 = 0.0;
    rejects(e, "rho0");
    e = hns_params(), e.c0 = -1.0;
    rejects(e, "c0");
    e = hns_params(), e.s = -0.1;
    rejects(e, "s");
    e = hns_params(), e.gamma0 = -1.0;
    rejects(e, "gamma0");
    e = hns_params(), e.cv = 0.0;
    rejects(e, "cv");
    e = hns_params(), e.T0 = NAN;
    rejects(e, "T0");
    e = hns_params(), e.c0 = INFINITY;
    rejects(e, "c0");
    hs_eos g = air_params();
    g.gamma = 1.0;
    rejects(g, "gamma");
    g = air_params(), g.cv = -5.0;
    rejects(g, "cv");

    hs_error err = {HS_OK, ""};
    hs_eos k = hns_params();
    k.kind = (hs_eos_kind)7;
    CHECK(hs_eos_init(&k, &err) == HS_EINPUT && strstr(err.msg, "kind"), "kind: '%s'", err.msg);

    hs_eos edge = hns_params();
    edge.s = 0.0, edge.gamma0 = 0.0;
    CHECK_OK(hs_eos_init(&edge, &err), err);
    CHECK(isfinite(hs_eos_temperature(&edge, 1.5 * edge.rho0, 1e5)),
          "s = gamma0 = 0: T not finite");
    hs_eos_free(&edge);
    CHECK(edge.e_s == NULL, "hs_eos_free left e_s set");
}

/* e_s(eta) by one direct quadrature of the solution of (S), as in eos.c. */
static double direct_integrand(double x, void *params)
{
    const hs_eos *eos = params;
    const double d = 1.0 - eos->s * x;
    const double p_h = eos->rho0 * eos->c0 * eos->c0 * x / (d * d);
    return exp(-eos->gamma0 * x) * p_h / eos->rho0 * (1.0 - 0.5 * eos->gamma0 * x);
}

static double direct_temperature(const hs_eos *eos, double eta, double e)
{
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
    gsl_function f = {direct_integrand, (void *)eos};
    double I = 0.0, abserr;
    const int st =
        gsl_integration_qag(&f, 0.0, eta, 0.0, 1e-13, 200, GSL_INTEG_GAUSS61, w, &I, &abserr);
    gsl_integration_workspace_free(w);
    CHECK(st == GSL_SUCCESS, "direct quadrature to eta %g: %s", eta, gsl_strerror(st));
    const double e_s = exp(eos->gamma0 * eta) * I;
    return eos->T0 * exp(eos->gamma0 * eta) + (e - e_s) / eos->cv;
}

/* (8) Table against direct quadrature at off-grid points, at and around the
 * up = 0.6 km/s Hugoniot state and in tension. */
static void test_table_vs_direct(const hs_eos *eos)
{
    const hs_hugoniot h = hs_eos_hugoniot(eos, 600.0, 0.0);
    const double eta_h = 1.0 - eos->rho0 / h.rho;
    const double etas[] = {eta_h, eta_h + 0.31 * eos->deta, eta_h + 2.77 * eos->deta,
                           eos->eta_min + 1234.5 * eos->deta, eos->eta_min + 17.3 * eos->deta};
    double worst = 0.0;
    for (size_t k = 0; k < sizeof etas / sizeof etas[0]; ++k) {
        const double u = fmod((etas[k] - eos->eta_min) / eos->deta, 1.0);
        CHECK(u > 0.05 && u < 0.95, "eta %g is on the grid (u = %g)", etas[k], u);
        const double rho = eos->rho0 / (1.0 - etas[k]);
        const double T = hs_eos_temperature(eos, rho, h.e);
        const double d = fabs(T - direct_temperature(eos, etas[k], h.e));
        CHECK(d < 1e-3, "eta %g: |T_table - T_direct| = %g K", etas[k], d);
        worst = fmax(worst, d);
    }
    printf("  table vs direct quadrature: max |dT| = %.3g K\n", worst);
}

/* The solver's fused call equals the separate functions. */
static void test_state(const hs_eos *eos)
{
    const double rel[] = {0.67, 0.9, 1.0, 1.1, 1.3, 1.9};
    const double es[] = {-2e5, 0.0, 1e5, 3e6};
    for (size_t a = 0; a < sizeof rel / sizeof rel[0]; ++a)
        for (size_t b = 0; b < sizeof es / sizeof es[0]; ++b) {
            const double rho = rel[a] * eos->rho0;
            double p, c2;
            hs_eos_state(eos, rho, es[b], &p, &c2);
            CHECK(fabs(p - hs_eos_pressure(eos, rho, es[b])) <=
                      1e-13 * fabs(hs_eos_pressure(eos, rho, es[b])) + 1e-6,
                  "hs_eos_state p at rho %.1f, e %.3g", rho, es[b]);
            CHECK_REL(c2, hs_eos_sound_speed2(eos, rho, es[b]), 1e-12);
        }
}

/* The guard's test for energy below the 0 K isentrope decides as
 * hs_eos_temperature >= 0 does, on a grid of densities and energies that
 * straddles 0 K (and for the ideal gas). */
static void test_above_zero_kelvin(const hs_eos *eos)
{
    int disagree = 0, below = 0, total = 0;
    for (int a = 0; a <= 60; ++a) {
        const double rho = eos->rho0 * (0.67 + 0.02 * a);
        const double e0 = hs_eos_energy_from_temperature(eos, rho, 0.0);
        for (int b = -40; b <= 40; ++b) {
            const double e = e0 + (double)b * (b * b > 100 ? 1e3 : 1e-9 * fabs(e0) + 1e-9);
            const bool want = hs_eos_temperature(eos, rho, e) >= 0.0;
            disagree += hs_eos_above_zero_kelvin(eos, rho, e) != want;
            below += !want;
            ++total;
        }
    }
    CHECK(disagree == 0, "above 0 K decided as T >= 0 (%d of %d differ)", disagree, total);
    CHECK(below > total / 4, "the grid reaches below 0 K (%d of %d)", below, total);
}

/* The solver's temperature from the 0 K isentrope's table,
 * hs_eos_temperature_cold, against hs_eos_temperature's (T): within 1e-12 of
 * T + T0 inside the table (its Hermite error is ~1e-14 K there, an
 * estimate; the e_s slopes alone, uncorrected for the exponential, put it
 * ~0.1 K off) and outside, across densities from 0.6 rho0 to past the
 * table's end and temperatures from 0 to 3000 K. */
static void test_cold_temperature(const hs_eos *eos)
{
    int inside = 0, outside = 0, worst_k = -1;
    double worst = 0.0;
    for (int a = 0; a <= 400; ++a) {
        const double eta = -0.7 + 1.19 * a / 400.0; /* -0.7 .. 0.49: both ends outside */
        const double rho = eos->rho0 / (1.0 - eta);
        const double t = (hs_eos_eta(eos, rho) - eos->eta_min) / eos->deta;
        const bool in = t >= 0.0 && t < (double)(eos->n_table - 1);
        inside += in;
        outside += !in;
        for (int b = 0; b <= 30; ++b) {
            const double T = 100.0 * b;
            const double e = hs_eos_energy_from_temperature(eos, rho, T);
            const double d =
                fabs(hs_eos_temperature_cold(eos, rho, e) - hs_eos_temperature(eos, rho, e)) /
                (fabs(T) + eos->T0);
            if (d > worst) {
                worst = d;
                worst_k = a;
            }
        }
    }
    CHECK(worst <= 1e-12, "cold-table temperature off by %.3g of T + T0 (density %d)", worst,
          worst_k);
    CHECK(inside > 300 && outside > 20, "densities inside / outside the table: %d / %d", inside,
          outside);
    const hs_eos gas = air_params();
    CHECK(hs_eos_temperature_cold(&gas, 1.2, 2e5) == hs_eos_temperature(&gas, 1.2, 2e5),
          "ideal gas: cold-table temperature differs");
    printf("cold-table temperature: worst %.3g of T + T0 (%d densities inside, %d outside)\n",
           worst, inside, outside);
}

int main(void)
{
    gsl_set_error_handler_off();
    hs_eos hns = hns_params();
    hs_error err;
    CHECK_OK(hs_eos_init(&hns, &err), err);
    CHECK(hns.e_s != NULL && hns.n_table > 1000, "no isentrope table");

    test_hugoniot_recovered(&hns);
    test_consistency(&hns);
    test_long_isentropes(&hns);
    test_hns_design_point(&hns);
    test_tension(&hns);
    const double rhos[] = {0.6 * hns.rho0, hns.rho0, 2061.0, hns.rho0 / (1.0 - 0.48)};
    test_inverses(&hns, rhos, sizeof rhos / sizeof rhos[0]);
    test_ideal_gas();
    test_bad_parameters();
    test_table_vs_direct(&hns);
    test_above_zero_kelvin(&hns);
    test_state(&hns);
    test_cold_temperature(&hns);

    hs_eos_free(&hns);
    return check_report("eos");
}
