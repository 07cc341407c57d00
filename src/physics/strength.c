/* Strength models (DESIGN §8 "Materials"): "hydro", elastic-perfectly
 * plastic with Y = Y_A, and the reduced Steinberg-Guinan-Lund (SGL) law
 * fitted for HNS by Wood et al. With y = Y_T/Y_P and k = 2 U_K/T:
 *   Y = Y_A + Y_T,   0 <= Y_T <= Y_P                       (Y), Wood eq. (4)
 *   rate = 1 / [(1/C1) exp(k (1 - y)^2) + C2/Y_T]          (R), Wood eq. (5)
 *   T_m = T_m0 exp(2 Gamma0 (1 - rho0/rho)) (rho/rho0)^(-2/3)   (M), Wood eq. (8)
 * and Y = 0 (a fluid, S = 0) at T >= T_m. Von Mises, q = sqrt(3/2 S:S) <= Y, is
 * Wood's eq. (3); the Jaumann rate and the associated flow rule, eqs. (6)-(7).
 * (R) adds a thermally activated (Peierls) resistance and a phonon drag. In
 * log form, with d the log of the ratio of the two terms,
 *   d = k (1 - y)^2 + ln(Y_T / (C1 C2)),   ln rate = ln(Y_T/C2) - sp(d)   (L)
 * where sp(d) = ln(1 + e^d) is evaluated without overflow: rates from 1e-300
 * to 1e10 cost the same. A huge exponent means a tiny rate (the Peierls term
 * dominates), not the drag limit; the drag limit Y_T = C2 rate is e^d << 1.
 *
 * Return (backward Euler, radial, von Mises): q = q_tr - 3 G dep = Y(dep/dt).
 * With R = q_tr - Y_A and u = 3 G dep / Y_T, Y_T = R/(1 + u) and
 * dep = R u / (3 G (1 + u)) carry no cancellation however small dep is, and
 * 3 G dep = 3 G dt rate(Y_T) reads by (L), in the unknown v = ln u,
 *   F(v) = v - ln(3 G dt / C2) + sp(d(Y_T(v))) = 0                        (C)
 *   F'(v) = 1 + w u/(1 + u) (2 k y (1 - y) - 1),  w = e^d/(1 + e^d)       (C')
 * F is strictly increasing (F' > 0 for y <= 1). sp >= 0 bounds v above by
 * the drag-only root ln(3 G dt/C2); below, by Y_T = Y_P when R > Y_P (after
 * the saturation test g(Y_P) = R - Y_P - 3 G dt rate(Y_P) >= 0), else by
 * sp(d) <= max(d, 0) + ln 2. Safeguarded Newton on (C) in that bracket
 * (Numerical Recipes' rtsafe), bisection when a step leaves it.
 *
 * Jaumann, plane strain: S_dot = 2 G d' + W S - S W with w = (l_yx - l_xy)/2,
 *   sxx_dot = 2G d'xx - 2 w sxy,  syy_dot = 2G d'yy + 2 w sxy,
 *   sxy_dot = 2G d'xy + w (sxx - syy),   szz = -(sxx + syy),
 * integrated as the Hughes-Winget rotation S -> Q S Q^T, Q = (I - W dt/2)^-1
 * (I + W dt/2): exactly orthogonal, so a pure spin keeps q to round-off, and
 * rational, so no trigonometry in the hot loop.
 *
 * References: M. A. Wood et al., Phys. Rev. B 97, 014109 (2018), eqs. (3)-(8)
 * and Table 1; D. J. Steinberg & C. M. Lund, J. Appl. Phys. 65 (1989) 1528;
 * J. C. Simo & T. J. R. Hughes, Computational Inelasticity (1998), §3.3
 * (radial return); T. J. R. Hughes & J. Winget, Int. J. Numer. Methods Eng.
 * 15 (1980) 1862 (incremental objectivity). */
#include "hotspot/strength.h"

#include <math.h>
#include <stdbool.h>

#include "hotspot/minmax.h"

enum { SGL_MAX_ITER = 100 };
static const double SGL_TOL = 1e-12;      /* on ln u or ln Y_T: relative in dep, Y_T */
static const double SGL_K_FROZEN = 1e100; /* 2 U_K / T past this: the T -> 0+ limit */

/* ---- the log-form rate law ------------------------------------------------ */

/* sp(d) = ln(1 + e^d) and its slope w = e^d / (1 + e^d), overflow-free. */
static inline double softplus(double d, double *w)
{
    const double e = exp(-fabs(d));
    *w = d > 0.0 ? 1.0 / (1.0 + e) : e / (1.0 + e);
    return hs_max(d, 0.0) + log1p(e);
}

/* (R) at Y_T = Y_P, where the exponential is 1 whatever T. */
static inline double saturation_rate(const hs_strength *m)
{
    return m->C1 * m->Y_P / (m->Y_P + m->C1 * m->C2);
}

/* ---- safeguarded Newton for a strictly increasing residual ----------------- */

typedef struct {
    double f, df;
} sgl_residual;

typedef sgl_residual (*sgl_fn)(void *ctx, double z);

/* Root of fn in [lo, hi] with fn(lo) < 0 < fn(hi) (not evaluated), from z:
 * Newton while it stays in the bracket and shrinks |f| fast enough,
 * bisection otherwise. *z: the root; *step: the last step taken after the
 * last evaluation (so that the caller can correct what it evaluated there).
 * early: stop once the error left is estimated below the tolerance (below).
 * Returns the number of evaluations. */
static int solve_bracketed(sgl_fn fn, void *ctx, double lo, double hi, bool early, double *z,
                           double *step)
{
    double x = *z, dx = hi - lo, dx_old = dx;
    double last_newton = 0.0; /* the last step if it was Newton's, else 0 */
    int it = 0;
    while (it++ < SGL_MAX_ITER) {
        const sgl_residual r = fn(ctx, x);
        if (r.f < 0.0)
            lo = x;
        else if (r.f > 0.0)
            hi = x;
        else {
            dx = 0.0;
            break;
        }
        const double newton = -r.f / r.df;
        dx_old = dx;
        const bool is_newton =
            fabs(newton) <= SGL_TOL || /* converged, even where x + newton
                                          rounds to x */
            (x + newton > lo && x + newton < hi && fabs(2.0 * r.f) <= fabs(dx_old * r.df));
        dx = is_newton ? newton : lo + 0.5 * (hi - lo) - x;
        x += dx;
        if (fabs(dx) <= SGL_TOL || hi - lo <= SGL_TOL)
            break;
        /* early: after two Newton steps in a row, the error left after this
         * one is about C dx^2 with C = dx / dx_prev^2 (quadratic
         * convergence); stop when that is below the tolerance (and the step
         * small enough to be in that regime). That spares the evaluation
         * that would only confirm it: the return's accuracy against Brent
         * is unchanged (test_strength), in 2.2 evaluations instead of 2.7 */
        if (early && is_newton && last_newton != 0.0 && fabs(dx) < fabs(last_newton)) {
            const double ratio = dx / last_newton;
            if (fabs(dx) <= 1e-6 && fabs(dx) * ratio * ratio <= SGL_TOL)
                break;
        }
        last_newton = is_newton ? dx : 0.0;
    }
    *z = x;
    *step = dx;
    return it > SGL_MAX_ITER ? SGL_MAX_ITER : it;
}

/* ---- the return: (C) in v = ln u ------------------------------------------ */

typedef struct {
    double R, k, inv_y_p, ln_r_c1c2, c; /* c = ln(3 G dt / C2) */
    double r_c1c2;                      /* R / (C1 C2) */
    double u;                           /* at the last evaluation */
} return_problem;

/* Past this exponent e^d is taken in log form (softplus). */
static const double SGL_EXP_MAX = 600.0;

static sgl_residual return_residual(void *ctx, double v)
{
    return_problem *p = ctx;
    const double u = exp(v), s = u / (1.0 + u);
    const double y = p->R / (1.0 + u) * p->inv_y_p, om = 1.0 - y, kom2 = p->k * om * om;
    /* e^d = R/(C1 C2) e^{k om^2} / (1 + u) directly where it cannot
     * overflow: one exponential instead of a log and softplus's exponential */
    const double ed = kom2 < SGL_EXP_MAX ? p->r_c1c2 * exp(kom2) / (1.0 + u) : INFINITY;
    double w, sp;
    if (ed < 1e300) {
        sp = log1p(ed);
        w = ed / (1.0 + ed);
    } else {
        sp = softplus(kom2 + p->ln_r_c1c2 - log1p(u), &w); /* (L) */
    }
    p->u = u;
    return (sgl_residual){v - p->c + sp, 1.0 + w * s * (2.0 * p->k * y * om - 1.0)}; /* (C), (C') */
}

static inline hs_return plastic(double q, double dep, int iterations)
{
    return (hs_return){.dep = dep, .q = q, .work = q * dep, .iterations = iterations};
}

/* R = q_tr - Y_A > 0. */
static hs_return sgl_return(const hs_strength *m, double R, double G, double dt, double T)
{
    const double g3 = 3.0 * G, k = T > 0.0 ? 2.0 * m->U_K / T : INFINITY;
    if (!(k < SGL_K_FROZEN) || !(dt > 0.0)) {
        /* T -> 0+ or dt -> 0: rate(Y_T < Y_P) -> 0, so plastic flow only at Y_P */
        const double y_t = hs_min(R, m->Y_P);
        return plastic(m->Y_A + y_t, (R - y_t) / g3, 0);
    }
    if (R - m->Y_P >= g3 * dt * saturation_rate(m)) /* g(Y_P) >= 0: saturated */
        return plastic(m->Y_A + m->Y_P, (R - m->Y_P) / g3, 0);

    return_problem p = {.R = R,
                        .k = k,
                        .inv_y_p = 1.0 / m->Y_P,
                        .ln_r_c1c2 = log(R / (m->C1 * m->C2)),
                        .r_c1c2 = R / (m->C1 * m->C2),
                        .c = log(g3 * dt / m->C2)};
    const double hi = p.c; /* drag alone: Y_T = R / (1 + 3 G dt / C2) */
    double lo;
    if (R > m->Y_P) {
        lo = log((R - m->Y_P) / m->Y_P); /* Y_T = Y_P, F < 0 as not saturated */
    } else {
        const double om = 1.0 - R / (m->Y_P * (1.0 + g3 * dt / m->C2)); /* 1 - y at the drag root */
        lo = hi - hs_max(0.0, k * om * om + p.ln_r_c1c2) - 1.0;
    }
    double v = hi, step;
    const int it = solve_bracketed(return_residual, &p, lo, hi, true, &v, &step);
    const double u = p.u * (1.0 + step * (1.0 + 0.5 * step)); /* exp(step), |step| <= 1e-6 */
    const double y_t = R / (1.0 + u);
    return plastic(m->Y_A + y_t, y_t * u / g3, it);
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
    double x = log(lo), step;
    solve_bracketed(inverse_residual, &p, x, log(m->Y_P), false, &x, &step);
    return hs_min(exp(x), m->Y_P);
}

/* ---- public ---------------------------------------------------------------- */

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

/* At or above T_m the material is a fluid. T_m grows with rho on [rho0,
 * 3 Gamma0 rho0] (d ln T_m / d ln rho = 2 Gamma0 rho0 / rho - 2/3 >= 0), so
 * there T_m >= T_m0, and colder material is solid without the exponential. */
static bool melted(const hs_strength *m, double T, double rho)
{
    if (T < m->T_m0 && rho >= m->rho0 && rho <= 3.0 * m->gamma0 * m->rho0)
        return false;
    return !(T < hs_strength_melt_temperature(m, rho));
}

double hs_strength_flow_stress(const hs_strength *m, double rate, double T, double rho)
{
    if (m->model == HS_STRENGTH_NONE || melted(m, T, rho))
        return 0.0;
    if (m->model == HS_STRENGTH_HYDRO)
        return m->Y_A;
    return m->Y_A + hs_sgl_thermal_stress(m, rate, T); /* (Y) */
}

hs_return hs_strength_return(const hs_strength *m, double q_trial, double G, double dt, double T,
                             double rho)
{
    if (m->model == HS_STRENGTH_NONE)
        return (hs_return){0};
    if (melted(m, T, rho)) /* fluid: the whole trial deviator flows */
        return (hs_return){.dep = q_trial / (3.0 * G)};
    if (!(q_trial > m->Y_A))
        return (hs_return){.q = q_trial}; /* elastic */
    if (m->model == HS_STRENGTH_HYDRO)
        return plastic(m->Y_A, (q_trial - m->Y_A) / (3.0 * G), 0);
    return sgl_return(m, q_trial - m->Y_A, G, dt, T);
}

hs_return hs_strength_update(const hs_strength *m, double S[3], double l_xx, double l_xy,
                             double l_yx, double l_yy, double dt, double T, double rho)
{
    if (m->model == HS_STRENGTH_NONE) {
        S[0] = S[1] = S[2] = 0.0;
        return (hs_return){0};
    }
    double sxx = S[0], syy = S[1], sxy = S[2];
    const double q_tr = hs_strength_trial(m->G0, dt, l_xx, l_xy, l_yx, l_yy, &sxx, &syy, &sxy);
    const hs_return r = hs_strength_return(m, q_tr, m->G0, dt, T, rho);
    if (r.q != q_tr) {
        const double scale = q_tr > 0.0 ? r.q / q_tr : 0.0; /* radial return */
        sxx *= scale;
        syy *= scale;
        sxy *= scale;
    }
    S[0] = sxx;
    S[1] = syy;
    S[2] = sxy;
    return r;
}
