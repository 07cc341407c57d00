/* The SGL law's own functions (strength.c's header gives the law, Wood et
 * al. eqs. (4), (5) and (8), and its notation): the melt curve (M), the
 * rate (R), its inverse, Y_T at a given rate and T in the log form (L) by
 * safeguarded Newton, and the flow stress (Y). The return to the yield
 * surface, which the solver calls, is strength.c's. */
#include <math.h>

#include "hotspot/minmax.h"
#include "hotspot/strength.h"
#include "sgl_law.h"

double hs_strength_melt_temperature(const hs_strength *m, double rho)
{
    if (!(rho > 0.0))
        return 0.0;
    const double x = rho / m->rho0, c = cbrt(x);
    return m->T_m0 * exp(2.0 * m->gamma0 * (1.0 - 1.0 / x)) / (c * c); /* (M) */
}

double hs_sgl_rate(const hs_strength *m, double y_t, double T)
{
    if (!(y_t > 0.0))
        return 0.0;
    if (y_t >= m->Y_P)
        return saturation_rate(m);
    if (!(T > 0.0))
        return 0.0;
    const double om = 1.0 - y_t / m->Y_P;
    const double t = m->C1 * exp(-2.0 * m->U_K / T * om * om); /* 1/Peierls term: underflows */
    return t * y_t / (y_t + m->C2 * t);                        /* (R) */
}

/* ---- the inverse: ln rate(Y_T) = ln rate in x = ln Y_T ----------------------- */

typedef struct {
    double k, inv_y_p, ln_c1c2, ln_c2_rate;
} inverse_problem;

static sgl_residual inverse_residual(void *ctx, double x)
{
    const inverse_problem *p = ctx;
    const double y = exp(x) * p->inv_y_p, om = 1.0 - y;
    double w;
    const double sp = softplus(p->k * om * om + x - p->ln_c1c2, &w); /* (L) */
    return (sgl_residual){x - p->ln_c2_rate - sp, 1.0 - w * (1.0 - 2.0 * p->k * y * om)};
}

double hs_sgl_thermal_stress(const hs_strength *m, double rate, double T)
{
    if (!(rate > 0.0))
        return 0.0;
    const double k = T > 0.0 ? 2.0 * m->U_K / T : INFINITY;
    if (rate >= saturation_rate(m) || !(k < SGL_K_FROZEN))
        return m->Y_P;
    /* Lower bounds, each term of (R) alone: drag C2 rate, Peierls A(Y_T) = 1/rate */
    double lo = m->C2 * rate;
    const double ln_c1_rate = log(m->C1 / rate);
    if (ln_c1_rate < k)
        lo = hs_max(lo, m->Y_P * (1.0 - sqrt(ln_c1_rate / k)));
    if (!(lo < m->Y_P))
        return m->Y_P;
    inverse_problem p = {.k = k,
                         .inv_y_p = 1.0 / m->Y_P,
                         .ln_c1c2 = log(m->C1 * m->C2),
                         .ln_c2_rate = log(m->C2 * rate)};
    double x = log(lo);
    solve_bracketed(inverse_residual, &p, x, log(m->Y_P), &x);
    return hs_min(exp(x), m->Y_P);
}

double hs_strength_flow_stress(const hs_strength *m, double rate, double T, double rho)
{
    if (m->model == HS_STRENGTH_NONE || melted(m, T, rho))
        return 0.0;
    if (m->model == HS_STRENGTH_HYDRO)
        return m->Y_A;
    return m->Y_A + hs_sgl_thermal_stress(m, rate, T); /* (Y) */
}
