/* Strength models behind one small interface (DESIGN §8 "Materials", STYLE:
 * strength models share one interface): the melt curve, the reduced
 * Steinberg-Guinan-Lund rate law and its inverse, the flow stress, the
 * implicit radial return to the von Mises surface, and one plane-strain
 * material-point step (hypoelastic, Jaumann). A material point knows no mesh
 * and does no I/O; every function is pure and cheap enough for a per-cell,
 * per-step loop. Stresses in Pa, rates in 1/s, T in K, rho in kg/m^3. */
#ifndef HOTSPOT_STRENGTH_H
#define HOTSPOT_STRENGTH_H

#include "hotspot/config.h" /* hs_strength_name: HS_STRENGTH_NONE/HYDRO/SGL */

#include <math.h>

typedef struct {
    int model; /* hs_strength_name */
    double G0, Y_A, T_m0, gamma0, rho0;
    double C1, C2, Y_P, U_K;
} hs_strength;

/* T_m(rho) = T_m0 exp(2 Gamma0 (1 - rho0/rho)) (rho/rho0)^(-2/3); 0 for
 * rho <= 0 (no solid there). */
double hs_strength_melt_temperature(const hs_strength *m, double rho);

/* SGL equivalent plastic strain rate at thermal stress y_t and temperature T:
 * 1 / [(1/C1) exp((2 U_K/T)(1 - y_t/Y_P)^2) + C2/y_t]. 0 for y_t <= 0; the
 * saturation rate 1/(1/C1 + C2/Y_P) for y_t >= Y_P. T <= 0 is the T -> 0+
 * limit (0 below Y_P). Never overflows: a huge exponent gives a tiny rate. */
double hs_sgl_rate(const hs_strength *m, double y_t, double T);

/* The inverse: the thermal stress Y_T in [0, Y_P] at which hs_sgl_rate gives
 * rate (bracketed Newton in ln Y_T); Y_P at and above the saturation rate,
 * 0 for rate <= 0. T <= 0: Y_P for any rate > 0 (the T -> 0+ limit). */
double hs_sgl_thermal_stress(const hs_strength *m, double rate, double T);

/* Total flow stress Y at equivalent plastic strain rate `rate`: Y_A (hydro),
 * Y_A + Y_T(rate, T) (sgl); 0 at or above the melt temperature and for
 * HS_STRENGTH_NONE. */
double hs_strength_flow_stress(const hs_strength *m, double rate, double T, double rho);

/* The result of a return: plastic increment, final equivalent stress,
 * plastic work per unit volume (q * dep >= 0) and solver iterations. */
typedef struct {
    double dep, q, work;
    int iterations;
} hs_return;

/* Implicit return of a von Mises trial stress q_trial (elastic predictor with
 * shear modulus G > 0 over a step dt): elastic if q_trial <= Y_A, else the
 * dep > 0 with q_trial - 3 G dep = Y(dep/dt, T). Above melt q = 0 and
 * dep = q_trial/(3G); NONE gives all zeros. The caller scales the trial
 * deviator by q/q_trial. */
hs_return hs_strength_return(const hs_strength *m, double q_trial, double G, double dt, double T,
                             double rho);

/* hs_strength_return of n points with one G and dt, out[i] for point i:
 * SGL's iterative returns are solved HS_VLANES at a time (strength.c), each
 * bitwise what hs_strength_return gives for that point alone. */
void hs_strength_returns(const hs_strength *m, long n, const double *q_trial, double G, double dt,
                         const double *T, const double *rho, hs_return *out);

/* Whether hs_strength_returns sorts SGL's points by vectorised tests
 * before the full early exits (true; a test turns it off to compare). */
extern bool hs_strength_sort_points;

/* The elastic trial of one plane-strain step with shear modulus G0 (the
 * Jaumann rotation by the spin of the velocity gradient, as the
 * Hughes-Winget rotation of strength.c, then the increment 2 G0 dt d'), in
 * place; returns the trial's equivalent stress q = sqrt(3/2 S:S).
 * Branch-free (a zero spin keeps S as it is by a select), so that the
 * solver's row of cells vectorises with it inline. */
static inline double hs_strength_trial(double G0, double dt, double l_xx, double l_xy, double l_yx,
                                       double l_yy, double *sxx_, double *syy_, double *sxy_)
{
    double sxx = *sxx_, syy = *syy_, sxy = *sxy_;
    const double h = 0.25 * (l_yx - l_xy) * dt; /* tan(phi/2) = w dt/2 */
    /* Q turns by phi: cos = (1-h^2)/(1+h^2), sin = 2h/(1+h^2); Q S Q^T turns
     * ((sxx - syy)/2, sxy) by 2 phi */
    const double n = 1.0 / (1.0 + h * h), c = (1.0 - h * h) * n, s = 2.0 * h * n;
    const double c2 = c * c - s * s, s2 = 2.0 * s * c;
    const double a = 0.5 * (sxx - syy), mean = 0.5 * (sxx + syy);
    const double a2 = a * c2 - sxy * s2;
    const int turns = h != 0.0;
    sxy = turns ? a * s2 + sxy * c2 : sxy;
    sxx = turns ? mean + a2 : sxx;
    syy = turns ? mean - a2 : syy;
    const double g2dt = 2.0 * G0 * dt, tr3 = (l_xx + l_yy) / 3.0;
    sxx += g2dt * (l_xx - tr3); /* d'xx; d'zz = -tr/3 keeps szz = -(sxx + syy) */
    syy += g2dt * (l_yy - tr3);
    sxy += 0.5 * g2dt * (l_xy + l_yx);
    const double szz = -(sxx + syy);
    *sxx_ = sxx;
    *syy_ = syy;
    *sxy_ = sxy;
    return sqrt(1.5 * (sxx * sxx + syy * syy + szz * szz + 2.0 * sxy * sxy));
}

/* One plane-strain material-point step with shear modulus G0: S = (sxx, syy,
 * sxy), szz = -(sxx + syy), is rotated objectively by the spin of the
 * velocity gradient (l_xx = du/dx, l_xy = du/dy, l_yx = dv/dx, l_yy = dv/dy),
 * gets the elastic increment 2 G0 dt d', and is returned to the yield
 * surface in place. Above melt, and for NONE, S = 0. */
hs_return hs_strength_update(const hs_strength *m, double S[3], double l_xx, double l_xy,
                             double l_yx, double l_yy, double dt, double T, double rho);

#endif
