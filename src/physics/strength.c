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
#include "hotspot/vmath.h"

/* On a baseline (SSE2) build vmath.h's vectors are wider than a register;
 * GCC warns, where they are inlined, that passing one would change the
 * ABI. None is passed. */
#pragma GCC diagnostic ignored "-Wpsabi"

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
 * bisection otherwise. *z: the root. Returns the number of evaluations.
 * The inverse's solver; the return runs the same steps in vector lanes
 * (lanes_step), with an early stop of its own. */
static int solve_bracketed(sgl_fn fn, void *ctx, double lo, double hi, double *z)
{
    double x = *z, dx = hi - lo, dx_old = dx;
    int it = 0;
    while (it++ < SGL_MAX_ITER) {
        const sgl_residual r = fn(ctx, x);
        if (r.f < 0.0)
            lo = x;
        else if (r.f > 0.0)
            hi = x;
        else
            break;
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
    }
    *z = x;
    return it > SGL_MAX_ITER ? SGL_MAX_ITER : it;
}

/* ---- the return: (C) in v = ln u, many points at a time --------------------- */

/* Past this exponent e^d is taken in log form (softplus). */
static const double SGL_EXP_MAX = 600.0;

/* The residual (C) and its slope (C') at v, lane by lane; *u_out = e^v. The
 * arithmetic is the scalar derivation's, lane by lane, with vmath.h's exp,
 * log and log1p, so a lane's result is independent of the others. */
typedef struct {
    hs_vd R, k, ln_r_c1c2, c, r_c1c2; /* c = ln(3 G dt / C2), r_c1c2 = R/(C1 C2) */
    double inv_y_p;
} return_problem;

__attribute__((always_inline)) static inline void
return_residual(const return_problem *p, hs_vd v, hs_vd *f, hs_vd *df, hs_vd *u_out)
{
    const hs_vd u = hs_v_exp(v), s = u / (1.0 + u);
    const hs_vd y = p->R / (1.0 + u) * p->inv_y_p, om = 1.0 - y, kom2 = p->k * om * om;
    /* e^d = R/(C1 C2) e^{k om^2} / (1 + u) directly where it cannot
     * overflow: one exponential instead of a log and softplus's exponential */
    const hs_vi small = kom2 < SGL_EXP_MAX;
    const hs_vd ed = hs_v_sel(small, p->r_c1c2 * hs_v_exp(kom2) / (1.0 + u),
                                hs_v_set1(__builtin_inf()));
    const hs_vi direct = ed < 1e300;
    hs_vd sp = hs_v_log1p(ed), w = ed / (1.0 + ed);
    if (hs_v_any(~direct)) {
        /* (L): sp(d) = max(d, 0) + ln(1 + e^-|d|), w = e^d / (1 + e^d) */
        const hs_vd d = kom2 + p->ln_r_c1c2 - hs_v_log1p(u);
        const hs_vd e = hs_v_exp(-hs_v_abs(d));
        const hs_vd w_l = hs_v_sel(d > 0.0, 1.0 / (1.0 + e), e / (1.0 + e));
        const hs_vd sp_l = hs_v_sel(d > 0.0, d, hs_v_set1(0.0)) + hs_v_log1p(e);
        sp = hs_v_sel(direct, sp, sp_l);
        w = hs_v_sel(direct, w, w_l);
    }
    *u_out = u;
    *f = v - p->c + sp;                                 /* (C) */
    *df = 1.0 + w * s * (2.0 * p->k * y * om - 1.0); /* (C') */
}

static inline hs_return plastic(double q, double dep, int iterations)
{
    return (hs_return){.dep = dep, .q = q, .work = q * dep, .iterations = iterations};
}

/* The points of one call past hs_strength_return's early exits (R = q_tr -
 * Y_A > 0, 0 < 2 U_K / T < SGL_K_FROZEN, dt > 0, not saturated), with one
 * G and dt: each point's problem and the bottom of its bracket (the top,
 * c, is the drag-only root and the same for all). */
enum { SGL_CHUNK = 256 };

typedef struct {
    double c;
    double R[SGL_CHUNK], k[SGL_CHUNK], r_c1c2[SGL_CHUNK], ln_r_c1c2[SGL_CHUNK], lo[SGL_CHUNK];
} return_points;

/* Points [i, i + HS_VLANES) of pts from their R and T (lanes past n
 * repeat the last point, for the logs' sake). */
static void points_setup(const hs_strength *m, double G, double dt, long i, long n,
                         const double *T_in, return_points *pts)
{
    const double g3 = 3.0 * G;
    hs_vd R, T;
    for (int l = 0; l < HS_VLANES; ++l) {
        const long at = i + l < n ? i + l : n - 1;
        R[l] = pts->R[at];
        T[l] = T_in[at];
    }
    const hs_vd k = 2.0 * m->U_K / T, r_c1c2 = R / (m->C1 * m->C2);
    const hs_vd ln_r_c1c2 = hs_v_log(r_c1c2);
    /* lo: Y_T = Y_P where R > Y_P (F < 0 as not saturated), else from
     * sp(d) <= max(d, 0) + ln 2 at the drag root */
    const hs_vi above = R > m->Y_P;
    /* its logarithm only where a lane needs it (rarely: most points are
     * saturated there, an early exit) */
    const hs_vd lo_above = hs_v_any(above) ? hs_v_log((R - m->Y_P) / m->Y_P) : hs_v_set1(0.0);
    const hs_vd om0 = 1.0 - R / (m->Y_P * (1.0 + g3 * dt / m->C2)); /* 1 - y at the drag root */
    const hs_vd d0 = k * om0 * om0 + ln_r_c1c2;
    const hs_vd lo_below = pts->c - hs_v_sel(d0 > 0.0, d0, hs_v_set1(0.0)) - 1.0;
    const hs_vd lo = hs_v_sel(above, lo_above, lo_below);
    for (int l = 0; l < HS_VLANES && i + l < n; ++l) {
        pts->k[i + l] = k[l];
        pts->r_c1c2[i + l] = r_c1c2[l];
        pts->ln_r_c1c2[i + l] = ln_r_c1c2[l];
        pts->lo[i + l] = lo[l];
    }
}

/* One vector of lanes in flight: each lane's point, problem and Newton
 * state. A lane whose point has stopped takes the next point. */
typedef struct {
    return_problem p;
    hs_vd x, lo, hi, dx, last_newton, u_last;
    hs_vi active;
    long at[HS_VLANES];
    int it[HS_VLANES];
} return_lanes;

/* Lane l starts point i: Newton from the bracket's top. */
static inline void lane_load(return_lanes *z, int l, const return_points *pts, long i)
{
    z->p.R[l] = pts->R[i];
    z->p.k[l] = pts->k[i];
    z->p.r_c1c2[l] = pts->r_c1c2[i];
    z->p.ln_r_c1c2[l] = pts->ln_r_c1c2[i];
    z->lo[l] = pts->lo[i];
    z->hi[l] = z->x[l] = pts->c;
    z->dx[l] = pts->c - pts->lo[i];
    z->last_newton[l] = z->u_last[l] = 0.0;
    z->active[l] = -1;
    z->at[l] = i;
    z->it[l] = 0;
}

/* One iteration of safeguarded Newton on (C) in each active lane's
 * bracket: solve_bracketed's step and stops as selects, and one more stop:
 * after two Newton steps in a row, the error left after this one is about
 * C dx^2 with C = dx / dx_prev^2 (quadratic convergence), so a lane stops
 * when that is below the tolerance (and the step small enough to be in
 * that regime). That spares the evaluation that would only confirm it: the
 * return's accuracy against Brent is unchanged (test_strength), in 2.2
 * evaluations instead of 2.7. Returns the lanes that stopped. */
__attribute__((always_inline)) static inline hs_vi lanes_step(return_lanes *z)
{
    const hs_vi active = z->active;
    const hs_vd x = z->x, lo0 = z->lo, hi0 = z->hi;
    hs_vd f, df, u;
    return_residual(&z->p, x, &f, &df, &u);
    z->u_last = hs_v_sel(active, u, z->u_last);
    const hs_vi neg = f < 0.0, pos = f > 0.0, root = ~(neg | pos);
    const hs_vd lo = hs_v_sel(active & neg, x, lo0), hi = hs_v_sel(active & pos, x, hi0);
    const hs_vd newton = -f / df, dx_old = z->dx, xn = x + newton;
    const hs_vi is_newton =
        (hs_v_abs(newton) <= SGL_TOL) | /* converged, even where x + newton rounds to x */
        ((xn > lo) & (xn < hi) & (hs_v_abs(2.0 * f) <= hs_v_abs(dx_old * df)));
    const hs_vd step = hs_v_sel(is_newton, newton, lo + 0.5 * (hi - lo) - x);
    const hs_vd adx = hs_v_abs(step), last = z->last_newton;
    const hs_vi converged = (adx <= SGL_TOL) | (hi - lo <= SGL_TOL);
    const hs_vd ratio = step / last; /* the early stop */
    const hs_vi early = is_newton & (last != 0.0) & (adx < hs_v_abs(last)) & (adx <= 1e-6) &
                        (adx * ratio * ratio <= SGL_TOL);
    const hs_vi moves = active & ~root;
    z->lo = lo;
    z->hi = hi;
    z->dx = hs_v_sel(active & root, hs_v_set1(0.0), hs_v_sel(moves, step, dx_old));
    z->x = hs_v_sel(moves, x + step, x);
    z->last_newton = hs_v_sel(moves, hs_v_sel(is_newton, step, hs_v_set1(0.0)), last);
    return active & (root | converged | early);
}

/* Lane l's point has stopped: its return, from e^x at the last evaluation
 * and the step after it (|step| <= 1e-6). */
static inline hs_return lane_result(const hs_strength *m, double G, const return_lanes *z, int l)
{
    const double dx = z->dx[l], u = z->u_last[l] * (1.0 + dx * (1.0 + 0.5 * dx));
    const double y_t = z->p.R[l] / (1.0 + u);
    return plastic(m->Y_A + y_t, y_t * u / (3.0 * G), z->it[l]);
}

/* The returns of pts' n points: SGL_GROUPS vectors of lanes stepped
 * together, so that the latency of one vector's chain of exponentials and
 * logarithms (each evaluation waits on the one before) is filled by the
 * other's work, and each lane refilled with the next point as soon as its
 * own stops, so that no lane idles while another converges. A point's
 * iterations and result are what it gets alone. */
enum { SGL_GROUPS = 2 };

static void solve_points(const hs_strength *m, double G, long n, const return_points *pts,
                         hs_return *out)
{
    return_lanes z[SGL_GROUPS];
    long next = 0;
    for (int g = 0; g < SGL_GROUPS; ++g) {
        z[g].p.c = hs_v_set1(pts->c);
        z[g].p.inv_y_p = 1.0 / m->Y_P;
        for (int l = 0; l < HS_VLANES; ++l) {
            lane_load(&z[g], l, pts, next < n ? next : n - 1); /* idle lanes copy a point */
            if (next < n)
                ++next;
            else
                z[g].active[l] = 0;
        }
    }
    for (;;) {
        int busy = 0;
        for (int g = 0; g < SGL_GROUPS; ++g) {
            if (!hs_v_any(z[g].active))
                continue;
            busy = 1;
            const hs_vi stops = lanes_step(&z[g]);
            for (int l = 0; l < HS_VLANES; ++l) {
                if (!z[g].active[l])
                    continue;
                if (!stops[l] && ++z[g].it[l] < SGL_MAX_ITER)
                    continue;
                if (stops[l])
                    ++z[g].it[l];
                out[z[g].at[l]] = lane_result(m, G, &z[g], l);
                if (next < n)
                    lane_load(&z[g], l, pts, next++);
                else
                    z[g].active[l] = 0;
            }
        }
        if (!busy)
            return;
    }
}

/* R = q_tr - Y_A > 0: the return's early exits, or true (the Newton solve
 * is needed). */
static bool sgl_return_exits(const hs_strength *m, double R, double G, double dt, double T,
                             hs_return *r)
{
    const double g3 = 3.0 * G, k = T > 0.0 ? 2.0 * m->U_K / T : INFINITY;
    if (!(k < SGL_K_FROZEN) || !(dt > 0.0)) {
        /* T -> 0+ or dt -> 0: rate(Y_T < Y_P) -> 0, so plastic flow only at Y_P */
        const double y_t = hs_min(R, m->Y_P);
        *r = plastic(m->Y_A + y_t, (R - y_t) / g3, 0);
        return false;
    }
    if (R - m->Y_P >= g3 * dt * saturation_rate(m)) { /* g(Y_P) >= 0: saturated */
        *r = plastic(m->Y_A + m->Y_P, (R - m->Y_P) / g3, 0);
        return false;
    }
    return true;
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

/* One point up to the SGL Newton solve: true (and *R = q_trial - Y_A) when
 * it is needed, else false with the return in *r. */
static bool return_exits(const hs_strength *m, double q_trial, double G, double dt, double T,
                         double rho, hs_return *r, double *R)
{
    if (m->model == HS_STRENGTH_NONE) {
        *r = (hs_return){0};
        return false;
    }
    if (melted(m, T, rho)) { /* fluid: the whole trial deviator flows */
        *r = (hs_return){.dep = q_trial / (3.0 * G)};
        return false;
    }
    if (!(q_trial > m->Y_A)) {
        *r = (hs_return){.q = q_trial}; /* elastic */
        return false;
    }
    if (m->model == HS_STRENGTH_HYDRO) {
        *r = plastic(m->Y_A, (q_trial - m->Y_A) / (3.0 * G), 0);
        return false;
    }
    *R = q_trial - m->Y_A;
    return sgl_return_exits(m, *R, G, dt, T, r);
}

/* The gathered points' returns: setup in vectors, then solve_points. */
static void solve_gathered(const hs_strength *m, double G, double dt, long k, const double *T,
                           return_points *pts, const long *at, hs_return *out)
{
    hs_return r[SGL_CHUNK];
    for (long i = 0; i < k; i += HS_VLANES)
        points_setup(m, G, dt, i, k, T, pts);
    solve_points(m, G, k, pts, r);
    for (long i = 0; i < k; ++i)
        out[at[i]] = r[i];
}

void hs_strength_returns(const hs_strength *m, long n, const double *q_trial, double G, double dt,
                         const double *T, const double *rho, hs_return *out)
{
    return_points pts;
    pts.c = log(3.0 * G * dt / m->C2);
    double T_k[SGL_CHUNK];
    long at[SGL_CHUNK], k = 0;
    for (long i = 0; i < n; ++i) {
        if (!return_exits(m, q_trial[i], G, dt, T[i], rho[i], &out[i], &pts.R[k]))
            continue;
        T_k[k] = T[i];
        at[k++] = i;
        if (k == SGL_CHUNK) {
            solve_gathered(m, G, dt, k, T_k, &pts, at, out);
            k = 0;
        }
    }
    if (k > 0)
        solve_gathered(m, G, dt, k, T_k, &pts, at, out);
}

hs_return hs_strength_return(const hs_strength *m, double q_trial, double G, double dt, double T,
                             double rho)
{
    hs_return r;
    hs_strength_returns(m, 1, &q_trial, G, dt, &T, &rho, &r);
    return r;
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
