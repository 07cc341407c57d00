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
 * where sp(d) = ln(1 + e^d) is evaluated without overflow, for rates from
 * 1e-300 to 1e10. A huge exponent means a tiny rate (the Peierls term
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
 * sp(d) <= max(d, 0) + ln 2. The solver takes (C) multiplied out, in u
 * ((Cu) below: one exponential an evaluation instead of three), wherever
 * its terms cannot overflow, by safeguarded Halley, and (C) itself
 * elsewhere, by safeguarded Newton (Numerical Recipes' rtsafe); in the
 * bracket either way, bisection when a step leaves it.
 *
 * Jaumann, plane strain: S_dot = 2 G d' + W S - S W with w = (l_yx - l_xy)/2,
 *   sxx_dot = 2G d'xx - 2 w sxy,  syy_dot = 2G d'yy + 2 w sxy,
 *   sxy_dot = 2G d'xy + w (sxx - syy),   szz = -(sxx + syy),
 * integrated as the Hughes-Winget rotation S -> Q S Q^T, Q = (I - W dt/2)^-1
 * (I + W dt/2): exactly orthogonal, so a pure spin keeps q to round-off, and
 * rational, so no trigonometry in the hot loop.
 *
 * This file holds the return; the law's own functions (the rate, its
 * inverse, the melt curve, the flow stress) are sgl_law.c's, and what both
 * use (tolerances, softplus, solve_bracketed, the melt test) sgl_law.h's.
 *
 * References: M. A. Wood et al., Phys. Rev. B 97, 014109 (2018), eqs. (3)-(8)
 * and Table 1; D. J. Steinberg & C. M. Lund, J. Appl. Phys. 65 (1989) 1528;
 * J. C. Simo & T. J. R. Hughes, Computational Inelasticity (1998), §3.3
 * (radial return); T. J. R. Hughes & J. Winget, Int. J. Numer. Methods Eng.
 * 15 (1980) 1862 (incremental objectivity). */
#include "hotspot/strength.h"

#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "hotspot/minmax.h"
#include "hotspot/vmath.h"
#include "hotspot/wide.h"
#include "sgl_law.h"

/* This file is compiled twice where the AVX-512 copies are built: as
 * itself, and by strength_wide.c for AVX-512 with 8 lanes a vector, which
 * keeps only the returns (hs_strength_returns_wide); hs_strength_returns
 * picks one (include/hotspot/wide.h). Each lane's arithmetic is the same
 * in both: bitwise the same returns. */
void hs_strength_returns_wide(const hs_strength *m, long n, const double *q_trial, double G,
                              double dt, const double *T, const double *rho, hs_return *out);
#ifdef HS_STRENGTH_WIDE_COPY
#define RETURNS_IN_LANES void hs_strength_returns_wide
#else
#define RETURNS_IN_LANES static void returns_in_lanes
#endif

/* On a baseline (SSE2) build vmath.h's vectors are wider than a register;
 * GCC warns, where they are inlined, that passing one would change the
 * ABI. None is passed. */
#pragma GCC diagnostic ignored "-Wpsabi"

/* ---- the return: (C) multiplied out, in u, many points at a time ------------ */

/* With u_c = 3 G dt / C2 (the drag-only root) and
 * e^d = (R / (C1 C2)) e^{k om^2} / (1 + u), e^F times u_c, less u_c, is
 *   H(u) = u (1 + e^d) - u_c = 0                                          (Cu)
 *   H'(u) = 1 + e^d g,  g = a + 2 k y om u a,  a = 1/(1 + u)              (Cu')
 *   H''(u) = e^d (a (2 k om y - 1) g + 2 k a^2 y (om + u (y - om)) - a^2)  (Cu'')
 * H = u_c (e^F - 1): (C)'s root, and strictly increasing (H' > 0 for
 * 0 <= y <= 1). One exponential an evaluation against (C)'s three (e^v,
 * e^{k om^2}, sp), and nearly linear in u at both ends (u << 1: e^d is
 * fixed; u >> 1: u e^d is) while k om^2 varies little across the bracket:
 * in a run, Newton from u_c takes as many steps as on (C), and Halley's
 * step (Newton's corrected by the curvature H'') one fewer. The
 * bracket: u_c above (H(u_c) = u_c e^d > 0); below, u where Y_T = Y_P,
 * (R - Y_P)/Y_P, where R > Y_P, and u_c / (1 + R/(C1 C2) e^{k om0^2}),
 * om0 = 1 - y at u_c, since the root has 0 <= om <= om0 and so
 * e^d <= R/(C1 C2) e^{k om0^2}. Bisection, where a step leaves it, at the
 * geometric mean, since the bracket can span many decades. (Cu)'s terms are
 * finite and normal only where e^d is bounded, and its steps are fast
 * only where k om^2 varies little (lanes_fit); elsewhere (T under about 5
 * K, R or dt far outside a shock's) the point takes (C) in log form, one at
 * a time (log_return). */

/* Past this exponent e^d is taken in log form (softplus). */
static const double SGL_EXP_MAX = 600.0;
/* (Cu) only where k om^2 varies by less than this over the bracket: where
 * it varies more, H is an exponential wall in u, which Newton descends a
 * unit of its logarithm a step (Halley hardly faster), and (C) in log form
 * is the faster. */
static const double SGL_EXP_RANGE = 4.0;

/* What the early exits of one call (one G and dt) compare with, once: the
 * saturation test's threshold, the frozen test's T, and lanes_fit's bounds
 * as products, so that no point needs a division. */
typedef struct {
    double g3, uc, saturated, T_frozen, T_fit, W, fit_a, R_fit;
    double inv_w2, inv_y_p2, range_a; /* 1/W^2, 1/Y_P^2, SGL_EXP_RANGE / (2 U_K) */
} exit_bounds;

static exit_bounds exits_of(const hs_strength *m, double G, double dt)
{
    const double g3 = 3.0 * G, uc = g3 * dt / m->C2, W = m->Y_P * (1.0 + uc);
    return (exit_bounds){.g3 = g3,
                         .uc = uc,
                         .saturated = g3 * dt * saturation_rate(m),
                         .T_frozen = 2.0 * m->U_K / SGL_K_FROZEN,
                         .T_fit = 2.0 * m->U_K / 1e6,
                         .W = W,
                         .fit_a = SGL_EXP_MAX * W * W / (2.0 * m->U_K),
                         .R_fit = uc < 1e200 ? fmin(1e20, 1e19 * uc) * (m->C1 * m->C2) : 0.0,
                         .inv_w2 = 1.0 / (W * W),
                         .inv_y_p2 = 1.0 / (m->Y_P * m->Y_P),
                         .range_a = SGL_EXP_RANGE / (2.0 * m->U_K)};
}

/* Whether (Cu) holds no overflow for a point: k om0^2 < SGL_EXP_MAX bounds
 * e^{k om^2} by 3.8e260, R/(C1 C2) < 1e20 e^d u by 3.8e280 and H' by 1e286
 * (k om <= (k SGL_EXP_MAX)^(1/2), k < 1e6), and R/(C1 C2) < 1e19 u_c keeps
 * the bracket's bottom above 1e-280. With om0 = (W - R)/W, W = Y_P (1 +
 * u_c), and k = 2 U_K / T, the first test is (W - R)^2 < fit_a T. And the
 * exponent's range: k (om0^2 - om_lo^2) < SGL_EXP_RANGE, om_lo = 1 - R/Y_P
 * (u -> 0; 0 where R > Y_P, the bracket then ending at Y_T = Y_P). */
__attribute__((always_inline)) static inline int lanes_fit(const exit_bounds *b,
                                                           const hs_strength *m, double R, double T)
{
    const double w = b->W - R, w_lo = hs_max(m->Y_P - R, 0.0);
    const double range = w * w * b->inv_w2 - w_lo * w_lo * b->inv_y_p2; /* om0^2 - om_lo^2 */
    /* & rather than &&: classify_points' loop vectorises */
    return (w * w < b->fit_a * T) & (T > b->T_fit) & (R < b->R_fit) & (range < b->range_a * T);
}

/* The residual (Cu), its slope (Cu') and curvature (Cu'') at u, lane by
 * lane, with vmath.h's exp, so a lane's result is independent of the
 * others: return_om gives om at u, return_residual H, H' and H'' from E =
 * e^{k om^2}. */
typedef struct {
    hs_vd R, k, r_c1c2, uc; /* r_c1c2 = R/(C1 C2) */
    double inv_y_p;
} return_problem;

__attribute__((always_inline)) static inline hs_vd return_om(const return_problem *p, hs_vd u)
{
    return 1.0 - p->R / (1.0 + u) * p->inv_y_p;
}

__attribute__((always_inline)) static inline void
return_residual(const return_problem *p, hs_vd u, hs_vd om, hs_vd E, hs_vd *h, hs_vd *dh,
                hs_vd *d2h)
{
    const hs_vd inv = 1.0 / (1.0 + u), y = 1.0 - om, ed = p->r_c1c2 * E * inv;
    const hs_vd k2 = 2.0 * p->k, g = inv + k2 * y * om * (u * inv);
    *h = (u - p->uc) + u * ed; /* (Cu) */
    *dh = 1.0 + ed * g;        /* (Cu') */
    /* (Cu''): with a = 1/(1 + u), d om/du = y a, d e^d/du = e^d a (2 k om y - 1) */
    const hs_vd a2 = inv * inv, dg = k2 * a2 * y * (om + u * (y - om)) - a2;
    *d2h = ed * (inv * (k2 * om * y - 1.0) * g + dg);
}

static inline hs_return plastic(double q, double dep, int iterations)
{
    return (hs_return){.dep = dep, .q = q, .work = q * dep, .iterations = iterations};
}

/* The solver's state for HS_VLANES points: each lane's point, problem and
 * iterate. In solve_points a lane whose point has stopped takes the next
 * point. */
typedef struct {
    return_problem p;
    hs_vd x, lo, hi, dx, last_step;
    hs_vi active, lo_seen; /* lo_seen: lo is a point evaluated, not the bound */
    long at[HS_VLANES];
    int it[HS_VLANES];
} return_lanes;

/* One step of safeguarded Halley on (Cu) in each active lane's bracket from
 * H, H' and H'' at its iterate, with tolerances relative to u:
 * solve_bracketed's step and stops as selects, with Halley's step for
 * Newton's (a step is taken where it stays in the bracket and is at most
 * half the one before, else the bracket is bisected: on an exponential wall
 * Halley's steps shrink too slowly), the bisection at the geometric mean,
 * and one more stop. Halley's
 * step is Newton's n = -H/H' divided by 1 + n H''/(2 H') (written so, its
 * products stay finite wherever (Cu)'s are), or Newton's itself where that
 * factor is under 1/2 (far from the root, where the curvature's correction
 * would more than double the step). Its error falls cubically: after two
 * Halley steps in a row, the error left after this one is about C dx^3
 * with C = dx / dx_prev^3, so a lane stops when that is below the
 * tolerance (and the step small enough to be in that regime). That spares
 * the evaluation that would only confirm it. Returns the lanes that
 * stopped. */
__attribute__((always_inline)) static inline hs_vi lanes_advance(return_lanes *z, hs_vd h,
                                                                 hs_vd dh, hs_vd d2h)
{
    const hs_vi active = z->active;
    const hs_vd x = z->x;
    const hs_vi neg = h < 0.0, pos = h > 0.0, root = ~(neg | pos);
    const hs_vd lo = hs_v_sel(active & neg, x, z->lo), hi = hs_v_sel(active & pos, x, z->hi);
    const hs_vi lo_seen = z->lo_seen | (active & neg);
    const hs_vd newton = -h / dh, bend = 1.0 + 0.5 * newton * (d2h / dh);
    const hs_vd halley = hs_v_sel(bend >= 0.5, newton / bend, newton);
    const hs_vd dx_old = z->dx, xn = x + halley, tol = SGL_TOL * x;
    const hs_vi is_halley =
        (hs_v_abs(halley) <= tol) | /* converged, even where x + step rounds to x */
        ((xn > lo) & (xn < hi) & (hs_v_abs(2.0 * halley) <= hs_v_abs(dx_old)));
    /* a step past a bottom not yet evaluated: the root is close to it (H is
     * concave there, and the bound tight), so the next point is the bottom
     * itself, from which the steps climb to the root */
    const hs_vi to_lo = ~is_halley & (xn <= lo) & ~lo_seen;
    /* the next iterate: Halley's x + step, else a point set directly (x +
     * (mid - x) can round to 0 where mid << x) */
    hs_vd step = hs_v_sel(to_lo, lo - x, halley), next = hs_v_sel(to_lo, lo, xn);
    if (hs_v_any(active & ~is_halley & ~to_lo)) { /* rare: bisection */
        hs_vd mid;
        for (int l = 0; l < HS_VLANES; ++l)
            mid[l] = sqrt(lo[l]) * sqrt(hi[l]);
        step = hs_v_sel(is_halley | to_lo, step, mid - x);
        next = hs_v_sel(is_halley | to_lo, next, mid);
    }
    const hs_vd adx = hs_v_abs(step), last = z->last_step;
    const hs_vi converged = (adx <= tol) | (hi - lo <= SGL_TOL * hi);
    const hs_vd ratio = hs_v_abs(step / last); /* the early stop */
    const hs_vi early = is_halley & (last != 0.0) & (adx < hs_v_abs(last)) & (adx <= 1e-4 * x) &
                        (adx * ratio * ratio * ratio <= tol);
    const hs_vi moves = active & ~root;
    z->lo = lo;
    z->hi = hi;
    z->lo_seen = lo_seen;
    z->dx = hs_v_sel(active & root, hs_v_set1(0.0), hs_v_sel(moves, step, dx_old));
    z->x = hs_v_sel(moves, next, x);
    z->last_step = hs_v_sel(moves, hs_v_sel(is_halley, step, hs_v_set1(0.0)), last);
    return active & (root | converged | early);
}

/* The return of lane l's point from u after its last step, in it
 * evaluations. */
static inline hs_return lane_result(const hs_strength *m, double G, const return_lanes *z, int l,
                                    int it)
{
    const double u = z->x[l], y_t = z->p.R[l] / (1.0 + u);
    return plastic(m->Y_A + y_t, y_t * u / (3.0 * G), it);
}

/* The points of one call past hs_strength_return's early exits (R = q_tr -
 * Y_A > 0, 0 < 2 U_K / T < SGL_K_FROZEN, dt > 0, not saturated, lanes_fit),
 * with one G and dt, as points_setup and points_step leave them. The
 * arrays hold whole vectors: past the last point, copies of it. */
enum { SGL_CHUNK = 256, SGL_PAD = SGL_CHUNK + HS_VLANES };

typedef struct {
    double uc;
    double R[SGL_PAD], T[SGL_PAD], k[SGL_PAD], r_c1c2[SGL_PAD];
    double x[SGL_PAD], lo[SGL_PAD], hi[SGL_PAD], dx[SGL_PAD], last_step[SGL_PAD];
    int64_t lo_seen[SGL_PAD], stopped[SGL_PAD];
} return_points;

__attribute__((always_inline)) static inline hs_vd load_vd(const double *a)
{
    hs_vd v;
    memcpy(&v, a, sizeof v);
    return v;
}

__attribute__((always_inline)) static inline void store_vd(double *a, hs_vd v)
{
    memcpy(a, &v, sizeof v);
}

/* The iterates of points [i, i + HS_VLANES) back into pts, and which of
 * them have stopped. */
__attribute__((always_inline)) static inline void lanes_store(return_points *pts, long i,
                                                              const return_lanes *z, hs_vi stopped)
{
    store_vd(pts->x + i, z->x);
    store_vd(pts->lo + i, z->lo);
    store_vd(pts->hi + i, z->hi);
    store_vd(pts->dx + i, z->dx);
    store_vd(pts->last_step + i, z->last_step);
    memcpy(pts->lo_seen + i, &z->lo_seen, sizeof z->lo_seen);
    memcpy(pts->stopped + i, &stopped, sizeof stopped);
}

/* The returns of the lanes in stops (points i.. of n), each in it
 * evaluations. */
static inline void lanes_results(const hs_strength *m, double G, const return_lanes *z, hs_vi stops,
                                 int it, long i, long n, hs_return *out)
{
    for (int l = 0; l < HS_VLANES && i + l < n; ++l)
        if (stops[l])
            out[i + l] = lane_result(m, G, z, l, it);
}

/* Points [i, i + HS_VLANES) of pts: each one's problem, its bracket, and
 * the first step from u_c. That step's exponential, e^{k om0^2}, is also
 * the one that the bracket's bottom needs, so the first evaluation costs a
 * few products, and it runs here, where the points are independent and
 * their exponentials overlap, not in solve_points' chains, which wait on
 * each one. A point that stops at once has its result in out. */
static void points_setup(const hs_strength *m, double G, long i, long n, return_points *pts,
                         hs_return *out)
{
    return_lanes z;
    z.p.R = load_vd(pts->R + i);
    z.p.k = 2.0 * m->U_K / load_vd(pts->T + i);
    z.p.uc = hs_v_set1(pts->uc);
    z.p.inv_y_p = 1.0 / m->Y_P;
    z.p.r_c1c2 = z.p.R / (m->C1 * m->C2);
    const hs_vd om0 = return_om(&z.p, z.p.uc), E0 = hs_v_exp(z.p.k * om0 * om0);
    const hs_vd lo_below = z.p.uc / (1.0 + z.p.r_c1c2 * E0);
    const hs_vd lo_above = (z.p.R - m->Y_P) / m->Y_P; /* negative where R < Y_P */
    z.lo = hs_v_sel(lo_above > lo_below, lo_above, lo_below);
    z.x = z.hi = z.p.uc;
    z.dx = hs_v_set1(__builtin_inf()); /* the first step may cross the bracket */
    z.last_step = hs_v_set1(0.0);
    z.active = ~(hs_vi){0}; /* all */
    z.lo_seen = (hs_vi){0};
    hs_vd h, dh, d2h;
    return_residual(&z.p, z.x, om0, E0, &h, &dh, &d2h);
    const hs_vi stops = lanes_advance(&z, h, dh, d2h);
    store_vd(pts->k + i, z.p.k);
    store_vd(pts->r_c1c2 + i, z.p.r_c1c2);
    lanes_store(pts, i, &z, stops);
    if (hs_v_any(stops))
        lanes_results(m, G, &z, stops, 1, i, n, out);
}

/* The second evaluation of points [i, i + HS_VLANES) that points_setup
 * left, in the same way: in a run, the last for nearly every point (two
 * steps of Halley from u_c, then the early stop), so that nearly no point
 * is left to solve_points' chains. */
static void points_step(const hs_strength *m, double G, long i, long n, return_points *pts,
                        hs_return *out)
{
    return_lanes z;
    hs_vi stopped;
    memcpy(&stopped, pts->stopped + i, sizeof stopped);
    z.active = ~stopped;
    if (!hs_v_any(z.active))
        return;
    z.p.R = load_vd(pts->R + i);
    z.p.k = load_vd(pts->k + i);
    z.p.r_c1c2 = load_vd(pts->r_c1c2 + i);
    z.p.uc = hs_v_set1(pts->uc);
    z.p.inv_y_p = 1.0 / m->Y_P;
    z.x = load_vd(pts->x + i);
    z.lo = load_vd(pts->lo + i);
    z.hi = load_vd(pts->hi + i);
    z.dx = load_vd(pts->dx + i);
    z.last_step = load_vd(pts->last_step + i);
    memcpy(&z.lo_seen, pts->lo_seen + i, sizeof z.lo_seen);
    hs_vd h, dh, d2h;
    const hs_vd om = return_om(&z.p, z.x);
    return_residual(&z.p, z.x, om, hs_v_exp(z.p.k * om * om), &h, &dh, &d2h);
    const hs_vi stops = lanes_advance(&z, h, dh, d2h);
    lanes_store(pts, i, &z, stopped | stops);
    if (hs_v_any(stops))
        lanes_results(m, G, &z, stops, 2, i, n, out);
}

/* Lane l takes point i where points_step left it. */
static inline void lane_load(return_lanes *z, int l, const return_points *pts, long i)
{
    z->p.R[l] = pts->R[i];
    z->p.k[l] = pts->k[i];
    z->p.r_c1c2[l] = pts->r_c1c2[i];
    z->x[l] = pts->x[i];
    z->lo[l] = pts->lo[i];
    z->hi[l] = pts->hi[i];
    z->dx[l] = pts->dx[i];
    z->last_step[l] = pts->last_step[i];
    z->lo_seen[l] = pts->lo_seen[i];
    z->active[l] = -1;
    z->at[l] = i;
    z->it[l] = 2;
}

/* The next point that has not stopped in points_setup or points_step,
 * from *next. */
static inline long next_point(const return_points *pts, long n, long *next)
{
    while (*next < n && pts->stopped[*next])
        ++*next;
    return *next < n ? (*next)++ : -1;
}

/* The returns of pts' n points after points_step: SGL_GROUPS vectors of
 * lanes stepped together, so that the latency of one vector's chain (each
 * evaluation waits on the one before) is filled by the other's work, and
 * each lane refilled with the next point as soon as its own stops, so that
 * no lane idles while another converges. A point's iterations and result
 * are what it gets alone. */
enum { SGL_GROUPS = 2 };

static void solve_points(const hs_strength *m, double G, long n, const return_points *pts,
                         hs_return *out)
{
    long next = 0;
    const long first = next_point(pts, n, &next);
    if (first < 0)
        return; /* every point stopped at its first step */
    return_lanes z[SGL_GROUPS];
    for (int g = 0; g < SGL_GROUPS; ++g) {
        z[g].p.uc = hs_v_set1(pts->uc);
        z[g].p.inv_y_p = 1.0 / m->Y_P;
        for (int l = 0; l < HS_VLANES; ++l) {
            const long i = g == 0 && l == 0 ? first : next_point(pts, n, &next);
            lane_load(&z[g], l, pts, i >= 0 ? i : first); /* idle lanes copy a point */
            if (i < 0)
                z[g].active[l] = 0;
        }
    }
    for (;;) {
        int busy = 0;
        for (int g = 0; g < SGL_GROUPS; ++g) {
            if (!hs_v_any(z[g].active))
                continue;
            busy = 1;
            hs_vd h, dh, d2h;
            const hs_vd om = return_om(&z[g].p, z[g].x);
            return_residual(&z[g].p, z[g].x, om, hs_v_exp(z[g].p.k * om * om), &h, &dh, &d2h);
            const hs_vi stops = lanes_advance(&z[g], h, dh, d2h);
            for (int l = 0; l < HS_VLANES; ++l) {
                if (!z[g].active[l])
                    continue;
                if (!stops[l] && ++z[g].it[l] < SGL_MAX_ITER)
                    continue;
                if (stops[l])
                    ++z[g].it[l];
                out[z[g].at[l]] = lane_result(m, G, &z[g], l, z[g].it[l]);
                const long i = next_point(pts, n, &next);
                if (i >= 0)
                    lane_load(&z[g], l, pts, i);
                else
                    z[g].active[l] = 0;
            }
        }
        if (!busy)
            return;
    }
}

/* ---- the return in log form, one point: where (Cu) could overflow ---------- */

typedef struct {
    double R, k, ln_r_c1c2, c, inv_y_p; /* c = ln(3 G dt / C2) = ln u_c */
} log_problem;

/* (C) and (C') at v = ln u, with softplus for sp(d) (L). */
static sgl_residual log_residual(void *ctx, double v)
{
    const log_problem *p = ctx;
    const double u = exp(v), s = u / (1.0 + u);
    const double y = p->R / (1.0 + u) * p->inv_y_p, om = 1.0 - y;
    double w;
    const double sp = softplus(p->k * om * om + p->ln_r_c1c2 - log1p(u), &w);
    return (sgl_residual){v - p->c + sp, 1.0 + w * s * (2.0 * p->k * y * om - 1.0)};
}

/* Safeguarded Newton on (C). The bracket's bottom: Y_T = Y_P where R > Y_P
 * (F < 0 there, as not saturated), else from sp(d) <= max(d, 0) + ln 2,
 * d <= d0 = d at u_c: F(c - max(d0, 0) - 1) < 0. The start: v = c -
 * max(d0, 0), the root where u << 1 (then d is d0) and sp(d) is d or 0. */
static hs_return log_return(const hs_strength *m, double R, double G, double dt, double k)
{
    const double uc = 3.0 * G * dt / m->C2;
    log_problem p = {.R = R,
                     .k = k,
                     .ln_r_c1c2 = log(R / (m->C1 * m->C2)),
                     .c = log(uc),
                     .inv_y_p = 1.0 / m->Y_P};
    const double om0 = 1.0 - R / (m->Y_P * (1.0 + uc)), d0 = k * om0 * om0 + p.ln_r_c1c2;
    const double lo = R > m->Y_P ? log((R - m->Y_P) / m->Y_P) : p.c - hs_max(d0, 0.0) - 1.0;
    double v = hs_max(lo, p.c - hs_max(d0, 0.0));
    const int it = solve_bracketed(log_residual, &p, lo, p.c, &v);
    const double u = exp(v), y_t = R / (1.0 + u);
    return plastic(m->Y_A + y_t, y_t * u / (3.0 * G), it);
}

/* R = q_tr - Y_A > 0: the return's early exits, or true (the Newton solve
 * is needed). */
static bool sgl_return_exits(const hs_strength *m, const exit_bounds *b, double R, double G,
                             double dt, double T, hs_return *r)
{
    if (!(T > b->T_frozen) || !(dt > 0.0)) { /* 2 U_K / T >= SGL_K_FROZEN */
        /* T -> 0+ or dt -> 0: rate(Y_T < Y_P) -> 0, so plastic flow only at Y_P */
        const double y_t = hs_min(R, m->Y_P);
        *r = plastic(m->Y_A + y_t, (R - y_t) / b->g3, 0);
        return false;
    }
    if (R - m->Y_P >= b->saturated) { /* g(Y_P) >= 0: saturated */
        *r = plastic(m->Y_A + m->Y_P, (R - m->Y_P) / b->g3, 0);
        return false;
    }
    if (!lanes_fit(b, m, R, T)) {
        *r = log_return(m, R, G, dt, 2.0 * m->U_K / T);
        return false;
    }
    return true;
}

/* One point up to the SGL Newton solve: true (and *R = q_trial - Y_A) when
 * it is needed, else false with the return in *r. */
static bool return_exits(const hs_strength *m, const exit_bounds *b, double q_trial, double G,
                         double dt, double T, double rho, hs_return *r, double *R)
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
    return sgl_return_exits(m, b, *R, G, dt, T, r);
}

/* The gathered points' returns: setup in vectors, then solve_points. */
static void solve_gathered(const hs_strength *m, double G, long k, return_points *pts,
                           const long *at, hs_return *out)
{
    hs_return r[SGL_CHUNK];
    for (long i = k; i < k + HS_VLANES - 1; ++i) { /* whole vectors */
        pts->R[i] = pts->R[k - 1];
        pts->T[i] = pts->T[k - 1];
    }
    for (long i = 0; i < k; i += HS_VLANES)
        points_setup(m, G, i, k, pts, r);
    for (long i = 0; i < k; i += HS_VLANES)
        points_step(m, G, i, k, pts, r);
    solve_points(m, G, k, pts, r);
    for (long i = 0; i < k; ++i)
        out[at[i]] = r[i];
}

/* Which way each of n points goes (SGL, dt > 0): 0 elastic, 1 Newton on
 * (Cu) (cls, with R = q_tr - Y_A in R), 2 return_exits in full (melting
 * near, frozen, saturated, or log form). return_exits' tests on its fast
 * path, in its order and with its expressions, as selects, so that the
 * loop vectorises: a point is 0 or 1 exactly where return_exits would give
 * the elastic return or ask for the Newton solve. */
__attribute__((always_inline)) static inline void
classify_points(const hs_strength *m, const exit_bounds *b, long n, const double *restrict q_trial,
                const double *restrict T, const double *restrict rho, double *restrict R,
                unsigned char *restrict cls)
{
    for (long i = 0; i < n; ++i) {
        const double q = q_trial[i], t = T[i], r = rho[i], dR = q - m->Y_A;
        const int solid = cold_solid(m, t, r), yields = q > m->Y_A;
        const int newton =
            yields & (t > b->T_frozen) & (dR - m->Y_P < b->saturated) & lanes_fit(b, m, dR, t);
        const int elastic = solid & (yields ^ 1), to_newton = solid & newton; /* exclusive */
        cls[i] = (unsigned char)(2 - 2 * elastic - to_newton);
        R[i] = dR;
    }
}

/* The returns themselves, in this file's copy: HS_VLANES lanes, for the
 * build's instruction set, or (strength_wide.c) 8 lanes for AVX-512. In
 * chunks of SGL_CHUNK points: each classified (classify_points, or every
 * point through return_exits for another model or dt), the Newton points
 * gathered (branch-free: each point is written at k, which advances past
 * those that go to Newton), the rest through return_exits, then the
 * Newton solves. */
RETURNS_IN_LANES(const hs_strength *m, long n, const double *q_trial, double G, double dt,
                 const double *T, const double *rho, hs_return *out)
{
    const exit_bounds b = exits_of(m, G, dt);
    return_points pts;
    pts.uc = b.uc;
    const bool fast = hs_strength_sort_points && m->model == HS_STRENGTH_SGL && dt > 0.0;
    for (long c0 = 0; c0 < n; c0 += SGL_CHUNK) {
        const long len = n - c0 < SGL_CHUNK ? n - c0 : SGL_CHUNK;
        const double *q = q_trial + c0, *t = T + c0, *r = rho + c0;
        double R[SGL_CHUNK];
        unsigned char cls[SGL_CHUNK];
        if (fast) {
            classify_points(m, &b, len, q, t, r, R, cls);
        } else {
            memset(cls, 2, (size_t)len);
            memset(R, 0, (size_t)len * sizeof R[0]); /* gathered below, then unused */
        }
        long at[SGL_CHUNK], others[SGL_CHUNK], k = 0, n_others = 0;
        for (long i = 0; i < len; ++i) {
            out[c0 + i] = (hs_return){.q = q[i]}; /* elastic; the others overwrite it */
            pts.R[k] = R[i];
            pts.T[k] = t[i];
            at[k] = i;
            k += cls[i] == 1;
            others[n_others] = i;
            n_others += cls[i] == 2;
        }
        for (long o = 0; o < n_others; ++o) {
            const long i = others[o];
            if (!return_exits(m, &b, q[i], G, dt, t[i], r[i], &out[c0 + i], &pts.R[k]))
                continue;
            pts.T[k] = t[i];
            at[k++] = i;
        }
        if (k > 0)
            solve_gathered(m, G, k, &pts, at, out + c0);
    }
}

#ifndef HS_STRENGTH_WIDE_COPY
bool hs_strength_sort_points = true;

void hs_strength_returns(const hs_strength *m, long n, const double *q_trial, double G, double dt,
                         const double *T, const double *rho, hs_return *out)
{
#if HS_WIDE_KERNELS
    if (hs_wide) {
        hs_strength_returns_wide(m, n, q_trial, G, dt, T, rho, out);
        return;
    }
#endif
    returns_in_lanes(m, n, q_trial, G, dt, T, rho, out);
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
#endif
