/* Strength models (src/physics/strength.c): the SGL return must agree with
 * GSL's Brent on the same consistency condition written directly in dep,
 * the rate law must invert, the drag and saturation limits and the hydro and
 * melt cases must come out exactly, a homogeneous uniaxial-strain driver must
 * flow at the model's stress and rate, plastic work must be the dissipation of
 * an elastic-plastic cycle, a pure spin must rotate the deviator without
 * changing it, and nothing may be NaN at extreme T and rho. */
#include <float.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_roots.h>
#include <string.h>

#include "check.h"
#include "hotspot/clock.h"
#include "hotspot/rng.h"
#include "hotspot/strength.h"
#include "hotspot/wide.h"

/* |a - b| <= tol |b| */
#define CHECK_REL(a, b, tol)                                                                       \
    CHECK(fabs((double)(a) - (double)(b)) <= (tol)*fabs((double)(b)),                              \
          "%s = %.15g, %s = %.15g, rel %.3g > %.3g", #a, (double)(a), #b, (double)(b),             \
          fabs((double)(a) - (double)(b)) / fabs((double)(b)), (double)(tol))

static const double TS[] = {250.0, 300.0, 400.0, 500.0, 700.0, 1000.0, 1500.0, 2000.0}; /* K */
static const double DTS[] = {1e-14, 1e-12, 1e-10};                                      /* s */
enum { N_T = sizeof TS / sizeof TS[0], N_DT = sizeof DTS / sizeof DTS[0], PER_DECADE = 4 };

/* Built-in HNS (DESIGN §8, Wood et al. 2018 Table 1). */
static hs_strength hns(int model)
{
    return (hs_strength){.model = model,
                         .G0 = 5686e6,
                         .Y_A = 140e6,
                         .T_m0 = 588.0,
                         .gamma0 = 1.625,
                         .rho0 = 1744.0,
                         .C1 = 2.025e11,
                         .C2 = 1.125,
                         .Y_P = 1114e6,
                         .U_K = 1576.0};
}

static double rel(double a, double b)
{
    return fabs(a - b) / fabs(b);
}

/* ---- an independent reference: the rate law as written, and GSL Brent ------ */

static double ref_rate(const hs_strength *m, double y_t, double T)
{
    const double om = 1.0 - y_t / m->Y_P;
    return 1.0 / (exp(2.0 * m->U_K / T * om * om) / m->C1 + m->C2 / y_t);
}

static double ref_saturation(const hs_strength *m)
{
    return 1.0 / (1.0 / m->C1 + m->C2 / m->Y_P);
}

static double brent(gsl_function *f, double lo, double hi, double epsrel)
{
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(s, f, lo, hi);
    double x = 0.5 * (lo + hi);
    for (int it = 0; it < 500; ++it) {
        gsl_root_fsolver_iterate(s);
        x = gsl_root_fsolver_root(s);
        lo = gsl_root_fsolver_x_lower(s);
        hi = gsl_root_fsolver_x_upper(s);
        if (gsl_root_test_interval(lo, hi, 0.0, epsrel) == GSL_SUCCESS)
            break;
    }
    gsl_root_fsolver_free(s);
    return x;
}

typedef struct {
    const hs_strength *m;
    double T, rate, q_trial, G, dt;
} ref_problem;

static double ln_rate_gap(double y_t, void *ctx)
{
    const ref_problem *p = ctx;
    return log(ref_rate(p->m, y_t, p->T) / p->rate);
}

/* Y_T(rate) by Brent on ln rate(Y_T) - ln rate in [C2 rate/2, Y_P]. */
static double ref_thermal_stress(const hs_strength *m, double rate, double T)
{
    if (!(rate > 0.0))
        return 0.0;
    if (rate >= ref_saturation(m))
        return m->Y_P;
    ref_problem p = {.m = m, .T = T, .rate = rate};
    gsl_function f = {ln_rate_gap, &p};
    return brent(&f, 0.5 * m->C2 * rate, m->Y_P, 1e-15);
}

/* The consistency condition in dep: q_trial - 3 G dep - Y_A - Y_T(dep/dt). */
static double consistency(double dep, void *ctx)
{
    const ref_problem *p = ctx;
    return p->q_trial - 3.0 * p->G * dep - p->m->Y_A - ref_thermal_stress(p->m, dep / p->dt, p->T);
}

static double ref_dep(const hs_strength *m, double q_trial, double G, double dt, double T)
{
    ref_problem p = {.m = m, .T = T, .q_trial = q_trial, .G = G, .dt = dt};
    gsl_function f = {consistency, &p};
    return brent(&f, 0.0, (q_trial - m->Y_A) / (3.0 * G), 1e-14);
}

static double von_mises(const double S[3])
{
    const double szz = -(S[0] + S[1]);
    return sqrt(1.5 * (S[0] * S[0] + S[1] * S[1] + szz * szz + 2.0 * S[2] * S[2]));
}

/* ---- tests ------------------------------------------------------------------ */

/* (1) Return vs Brent on rates 1e3..1e10 (4 per decade), T 250..2000 K, three
 * dt; rho = 3 rho0 puts T_m at 2465 K, above the grid. */
static void test_return_vs_brent(void)
{
    const hs_strength m = hns(HS_STRENGTH_SGL);
    const double rho = 3.0 * m.rho0, G = m.G0;
    CHECK(hs_strength_melt_temperature(&m, rho) > TS[N_T - 1], "grid below melt");
    double err_dep = 0.0, err_rate = 0.0;
    int max_it = 0, n = 0;
    for (int it = 0; it < N_T; ++it)
        for (int id = 0; id < N_DT; ++id)
            for (int j = 0; j <= 7 * PER_DECADE; ++j) {
                const double T = TS[it], dt = DTS[id],
                             rate = pow(10.0, 3.0 + (double)j / PER_DECADE);
                const double q_trial =
                    m.Y_A + ref_thermal_stress(&m, rate, T) + 3.0 * G * rate * dt;
                const hs_return r = hs_strength_return(&m, q_trial, G, dt, T, rho);
                const double dep = ref_dep(&m, q_trial, G, dt, T);
                CHECK_REL(r.dep, dep, 1e-9);
                CHECK_REL(r.dep / dt, rate, 1e-9);
                CHECK_REL(r.q, q_trial - 3.0 * G * r.dep, 1e-12);
                err_dep = fmax(err_dep, rel(r.dep, dep));
                err_rate = fmax(err_rate, rel(r.dep / dt, rate));
                max_it = r.iterations > max_it ? r.iterations : max_it;
                ++n;
            }
    CHECK(max_it <= 8, "max Newton iterations %d", max_it);
    printf("return vs Brent: %d points, max rel err dep %.2e, rate %.2e, max iterations %d\n", n,
           err_dep, err_rate, max_it);
}

/* (1b) Cold material, T = 4 K (2 U_K / T = 788): as Y_T at the drag root
 * falls from 0.18 to 0.08 Y_P, k om0^2 passes 600 and the return leaves
 * its vector form (Cu) for the log form (C) (strength.c, lanes_fit); rates
 * of 1e-270..1e-230 / s, where Brent's reference overflows. Both forms
 * must satisfy the rate law itself: dep / dt = rate(q - Y_A) and q = q_trial -
 * 3 G dep. */
static void test_cold_return(void)
{
    const hs_strength m = hns(HS_STRENGTH_SGL);
    const double T = 4.0, dt = 1e-12, G = m.G0, k = 2.0 * m.U_K / T;
    const double uc = 3.0 * G * dt / m.C2;
    int n_vector = 0, n_log = 0, max_it = 0;
    double err = 0.0;
    for (int j = 0; j <= 40; ++j) {
        const double y0 = 0.18 - 0.0025 * j, R = y0 * m.Y_P * (1.0 + uc);
        const double om0 = 1.0 - R / (m.Y_P * (1.0 + uc));
        *(k * om0 * om0 < 600.0 ? &n_vector : &n_log) += 1;
        const double q_trial = m.Y_A + R;
        const hs_return r = hs_strength_return(&m, q_trial, G, dt, T, m.rho0);
        const double rate = hs_sgl_rate(&m, r.q - m.Y_A, T);
        CHECK(rate > 1e-280 && rate < 1e-200, "rate %g at y0 %g", rate, y0);
        CHECK_REL(r.dep / dt, rate, 1e-9);
        CHECK_REL(r.q, q_trial - 3.0 * G * r.dep, 1e-12);
        err = fmax(err, rel(r.dep / dt, rate));
        max_it = r.iterations > max_it ? r.iterations : max_it;
    }
    CHECK(n_vector > 5 && n_log > 5, "points in each form: %d vector, %d log", n_vector, n_log);
    CHECK(max_it <= 8, "max Newton iterations %d", max_it);
    printf("cold return (4 K): %d points in (Cu), %d in log form, max rel err rate %.2e, max "
           "iterations %d\n",
           n_vector, n_log, err, max_it);
}

/* (1c) The rate law itself over states far from a shock's: T 6..580 K,
 * dt 1e-15..1e-10 s, R = q_trial - Y_A from 1e-8 to 10 Y_P (81 a decade
 * set): every iterative return must satisfy dep / dt = rate(q - Y_A) and q =
 * q_trial - 3 G dep. Where the bracket spans decades (cold, long steps) the
 * solve bisects; a bisection that lost its point to rounding once returned
 * dep = 0 here. */
static void test_return_sweep(void)
{
    const hs_strength m = hns(HS_STRENGTH_SGL);
    const double temps[] = {6.0, 20.0, 100.0, 300.0, 580.0}, dts[] = {1e-15, 1e-12, 1e-10};
    double err = 0.0;
    int n = 0, max_it = 0;
    for (size_t a = 0; a < 3; ++a)
        for (size_t b = 0; b < 5; ++b)
            for (int j = 0; j <= 80; ++j) {
                const double R = m.Y_P * pow(10.0, -8.0 + 0.1125 * j), q_trial = m.Y_A + R;
                const hs_return r = hs_strength_return(&m, q_trial, m.G0, dts[a], temps[b],
                                                       3.0 * m.rho0);
                if (r.iterations == 0)
                    continue; /* an early exit: saturated, elastic */
                const double rate = hs_sgl_rate(&m, r.q - m.Y_A, temps[b]);
                CHECK_REL(r.dep / dts[a], rate, 1e-8);
                CHECK_REL(r.q, q_trial - 3.0 * m.G0 * r.dep, 1e-12);
                err = fmax(err, rel(r.dep / dts[a], rate));
                max_it = r.iterations > max_it ? r.iterations : max_it;
                ++n;
            }
    CHECK(n > 1000, "%d iterative returns", n);
    CHECK(max_it <= 20, "max Newton iterations %d", max_it);
    printf("return sweep: %d points, max rel err rate %.2e, max iterations %d\n", n, err, max_it);
}

/* (1d) The sweep's points in one call per dt (486 points, past one chunk
 * of 256; lanes refilled from many points): each return bitwise what the
 * point gets alone, and, where the CPU runs the AVX-512 copy (8 lanes,
 * include/hotspot/wide.h), what the build's own copy (4 lanes) gives. */
static int same_return(const hs_return *a, const hs_return *b)
{
    return memcmp(&a->dep, &b->dep, sizeof a->dep) == 0 && memcmp(&a->q, &b->q, sizeof a->q) == 0 &&
           memcmp(&a->work, &b->work, sizeof a->work) == 0 && a->iterations == b->iterations;
}

static void test_returns_batched(void)
{
    const hs_strength m = hns(HS_STRENGTH_SGL);
    /* cold to melting; rho in and outside melted()'s monotone range */
    const double temps[] = {6.0, 20.0, 100.0, 300.0, 580.0, 700.0};
    const double rhos[] = {0.8, 1.0, 1.7, 3.0 * m.gamma0 + 0.1}, dts[] = {1e-15, 1e-12, 1e-10};
    enum { N = 6 * 81 };
    static double q_trial[N], T[N], rho[N];
    static hs_return out[N], narrow[N], unsorted[N];
    int same_alone = 1, same_copies = 1, same_unsorted = 1;
    const bool wide = hs_wide;
    for (size_t a = 0; a < 3; ++a) {
        long n = 0;
        for (size_t b = 0; b < 6; ++b)
            for (int j = 0; j <= 80; ++j, ++n) {
                q_trial[n] = m.Y_A + m.Y_P * pow(10.0, -8.0 + 0.1125 * j);
                q_trial[n] = j % 9 == 4 ? 0.5 * m.Y_A : q_trial[n]; /* some elastic */
                T[n] = temps[b];
                rho[n] = (j % 4 == 0 ? rhos[(b + (size_t)j / 4) % 4] : 3.0) * m.rho0;
            }
        hs_strength_returns(&m, N, q_trial, m.G0, dts[a], T, rho, out);
        for (long i = 0; i < N; ++i) {
            const hs_return r = hs_strength_return(&m, q_trial[i], m.G0, dts[a], T[i], rho[i]);
            same_alone &= same_return(&r, &out[i]);
        }
        hs_wide = false;
        hs_strength_returns(&m, N, q_trial, m.G0, dts[a], T, rho, narrow);
        hs_wide = wide;
        for (long i = 0; i < N; ++i)
            same_copies &= same_return(&out[i], &narrow[i]);
        hs_strength_sort_points = false; /* every point through the full exits */
        hs_strength_returns(&m, N, q_trial, m.G0, dts[a], T, rho, unsorted);
        hs_strength_sort_points = true;
        for (long i = 0; i < N; ++i)
            same_unsorted &= same_return(&out[i], &unsorted[i]);
    }
    CHECK(same_alone, "returns in one call: bitwise those of one point a call");
    CHECK(same_unsorted, "returns with the points sorted by vectorised tests and without: "
                         "bitwise the same");
    CHECK(same_copies, "returns of the AVX-512 copy (%s) and the build's: bitwise the same",
          wide ? "ran" : "not on this CPU");
    printf("batched returns: 3 x %d points, bitwise alone, unsorted and across copies (AVX-512 "
           "%s)\n",
           N,
           hs_wide_name());
}

/* (2) The inverse both ways: rates 1e-30..1e9, Y_T/Y_P 1e-6..0.99. */
static void test_inverse(void)
{
    const hs_strength m = hns(HS_STRENGTH_SGL);
    const double temps[] = {50.0, 250.0, 300.0, 500.0, 1000.0, 2000.0, 1e4};
    double err_rate = 0.0, err_y = 0.0;
    for (size_t it = 0; it < sizeof temps / sizeof temps[0]; ++it) {
        const double T = temps[it];
        for (int j = 0; j < 39 * PER_DECADE; ++j) { /* up to 10^8.75, below saturation */
            const double rate = pow(10.0, -30.0 + (double)j / PER_DECADE);
            const double y_t = hs_sgl_thermal_stress(&m, rate, T);
            CHECK(y_t > 0.0 && y_t < m.Y_P, "Y_T(%g, %g) = %g", rate, T, y_t);
            CHECK_REL(hs_sgl_rate(&m, y_t, T), rate, 1e-10);
            err_rate = fmax(err_rate, rel(hs_sgl_rate(&m, y_t, T), rate));
        }
        for (int j = 0; j <= 60; ++j) {
            const double y = j < 60 ? pow(10.0, -6.0 + 0.1 * j) : 0.99, y_t = y * m.Y_P;
            const double back = hs_sgl_thermal_stress(&m, hs_sgl_rate(&m, y_t, T), T);
            CHECK_REL(back, y_t, 1e-10);
            CHECK_REL(hs_sgl_rate(&m, y_t, T), ref_rate(&m, y_t, T), 1e-13);
            err_y = fmax(err_y, rel(back, y_t));
        }
    }
    printf("inverse: max rel err rate(Y_T(rate)) %.2e, Y_T(rate(Y_T)) %.2e\n", err_rate, err_y);
}

/* (3) C1 -> 1e30: the Peierls term vanishes and Y_T = C2 rate; the return
 * is then dep = (q_trial - Y_A) / (3 G + C2/dt) exactly. */
static void test_drag_limit(void)
{
    hs_strength m = hns(HS_STRENGTH_SGL);
    m.C1 = 1e30;
    double err = 0.0;
    for (int it = 0; it < N_T; ++it)
        for (int j = 0; j <= 5 * PER_DECADE; ++j) {
            const double rate = pow(10.0, 3.0 + (double)j / PER_DECADE), T = TS[it];
            CHECK_REL(hs_sgl_thermal_stress(&m, rate, T), m.C2 * rate, 1e-9);
            err = fmax(err, rel(hs_sgl_thermal_stress(&m, rate, T), m.C2 * rate));
            const double q_trial = m.Y_A + 2.0 * m.C2 * rate, dt = 1e-12;
            const hs_return r = hs_strength_return(&m, q_trial, m.G0, dt, T, 3.0 * m.rho0);
            CHECK_REL(r.dep, (q_trial - m.Y_A) / (3.0 * m.G0 + m.C2 / dt), 1e-9);
        }
    printf("drag limit: max rel err Y_T - C2 rate %.2e\n", err);
}

/* (4) Saturation at 1/(1/C1 + C2/Y_P). */
static void test_saturation(void)
{
    const hs_strength m = hns(HS_STRENGTH_SGL);
    const double sat = ref_saturation(&m);
    CHECK(sat > 9.80e8 && sat < 9.90e8, "saturation rate %.6g", sat);
    CHECK_REL(hs_sgl_rate(&m, m.Y_P, 300.0), sat, 1e-15);
    for (int it = 0; it < N_T; ++it) {
        CHECK(hs_sgl_thermal_stress(&m, sat * 1.001, TS[it]) == m.Y_P, "above saturation");
        CHECK(hs_sgl_thermal_stress(&m, sat * 10.0, TS[it]) == m.Y_P, "far above saturation");
        CHECK(hs_sgl_thermal_stress(&m, sat * 0.999, TS[it]) < m.Y_P, "below saturation");
    }
    /* a return past it lands on Y_A + Y_P with dep/dt the trial's rate */
    const double dt = 1e-12, q_trial = m.Y_A + m.Y_P + 3.0 * m.G0 * 5e9 * dt;
    const hs_return r = hs_strength_return(&m, q_trial, m.G0, dt, 400.0, m.rho0);
    CHECK(r.q == m.Y_A + m.Y_P, "saturated q %.15g", r.q);
    CHECK_REL(r.dep / dt, 5e9, 1e-9);
    printf("saturation: rate(Y_P) = %.6g 1/s\n", sat);
}

/* (5) Hydro: elastic below Y_A, on Y_A exactly above. */
static void test_hydro(void)
{
    const hs_strength m = hns(HS_STRENGTH_HYDRO);
    hs_return r = hs_strength_return(&m, 0.9 * m.Y_A, m.G0, 1e-12, 300.0, m.rho0);
    CHECK(r.dep == 0.0 && r.q == 0.9 * m.Y_A && r.work == 0.0, "elastic: dep %g q %g", r.dep, r.q);
    r = hs_strength_return(&m, 3.0 * m.Y_A, m.G0, 1e-12, 300.0, m.rho0);
    CHECK(r.q == m.Y_A, "q %.17g", r.q);
    CHECK_REL(r.dep, 2.0 * m.Y_A / (3.0 * m.G0), 1e-15);
    CHECK(r.work == r.q * r.dep, "work");
    double S[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < 200; ++k)
        r = hs_strength_update(&m, S, 0.0, 1e7, 1e7, 0.0, 1e-11, 300.0, m.rho0); /* pure shear */
    CHECK_REL(von_mises(S), m.Y_A, 1e-14);
    CHECK_REL(S[2], m.Y_A / sqrt(3.0), 1e-14);
}

/* (6) Melt: T_m(rho0) = T_m0, zero strength above. */
static void test_melt(void)
{
    const hs_strength m = hns(HS_STRENGTH_SGL), h = hns(HS_STRENGTH_HYDRO);
    CHECK_REL(hs_strength_melt_temperature(&m, m.rho0), m.T_m0, 1e-15);
    const double rho = 1.2 * m.rho0, T_m = hs_strength_melt_temperature(&m, rho);
    CHECK_REL(T_m, m.T_m0 * exp(2.0 * m.gamma0 * (1.0 - 1.0 / 1.2)) * pow(1.2, -2.0 / 3.0), 1e-14);
    CHECK(hs_strength_flow_stress(&m, 1e6, T_m * 0.999, rho) > m.Y_A, "below melt");
    CHECK(hs_strength_flow_stress(&m, 1e6, T_m, rho) == 0.0, "at melt");
    CHECK(hs_strength_flow_stress(&h, 1e6, T_m + 1.0, rho) == 0.0, "hydro above melt");
    CHECK(hs_strength_return(&m, 2e8, m.G0, 1e-12, T_m, rho).q == 0.0, "return at melt");
    for (int k = 0; k < 2; ++k) {
        double S[3] = {1e8, -3e7, 5e7};
        const hs_return r =
            hs_strength_update(k ? &h : &m, S, 1e6, 2e5, -1e5, -1e6, 1e-11, T_m + 1.0, rho);
        CHECK(S[0] == 0.0 && S[1] == 0.0 && S[2] == 0.0, "S = (%g, %g, %g)", S[0], S[1], S[2]);
        CHECK(r.q == 0.0 && r.work == 0.0, "melted q %g work %g", r.q, r.work);
    }
    /* the shortcut for cold compressed material (strength.c) against T_m
     * itself, on densities 0.5..6 rho0 (across its range, 3 Gamma0 rho0 =
     * 4.875 rho0) and temperatures straddling both T_m0 and T_m(rho) */
    int n = 0;
    for (int a = 0; a <= 110; ++a)
        for (int b = -20; b <= 20; ++b) {
            const double r = m.rho0 * (0.5 + 0.05 * a);
            const double T_melt = hs_strength_melt_temperature(&m, r);
            for (int c = 0; c < 2; ++c) {
                const double T = (c ? T_melt : m.T_m0) * (1.0 + 1e-3 * b);
                const bool fluid = !(T < T_melt);
                CHECK((hs_strength_flow_stress(&m, 1e6, T, r) == 0.0) == fluid,
                      "melt at rho %g, T %g: T_m %g", r, T, T_melt);
                CHECK((hs_strength_return(&m, 3e8, m.G0, 1e-12, T, r).q == 0.0) == fluid,
                      "return at rho %g, T %g: T_m %g", r, T, T_melt);
                ++n;
            }
        }
    printf("melt: %d (rho, T) points, fluid exactly at T >= T_m\n", n);
}

/* (7) Homogeneous uniaxial strain, l_yy = -eps_dot: at steady flow the
 * plastic rate is 2/3 eps_dot and q = Y(2/3 eps_dot, T). */
static void test_uniaxial_strain(void)
{
    const hs_strength m = hns(HS_STRENGTH_SGL);
    const double cases[][2] = {{300.0, 1.0}, {500.0, 1.0}, {600.0, 1.2}}; /* T, rho/rho0 */
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        const double T = cases[c][0], rho = cases[c][1] * m.rho0;
        CHECK(T < hs_strength_melt_temperature(&m, rho), "case %zu below melt", c);
        for (int e = 5; e <= 9; ++e) {
            /* strain 2: ~30 relaxation strains (dY/dln rate)/(3 G) at 1e9 1/s */
            const double eps_dot = pow(10.0, e), dt = 2.0 / (eps_dot * 4000);
            double S[3] = {0.0, 0.0, 0.0};
            hs_return r = {0};
            for (int k = 0; k < 4000; ++k)
                r = hs_strength_update(&m, S, 0.0, 0.0, 0.0, -eps_dot, dt, T, rho);
            const double Y = hs_strength_flow_stress(&m, 2.0 / 3.0 * eps_dot, T, rho);
            CHECK_REL(von_mises(S), Y, 0.01);
            CHECK_REL(r.dep / dt, 2.0 / 3.0 * eps_dot, 0.01);
            CHECK_REL(S[0] - S[1], Y, 0.01); /* uniaxial: q = |sxx - syy| */
            printf("uniaxial T %4.0f K rho %.2f rho0 eps_dot 1e%d: q %.6e Y %.6e (rel %.1e), "
                   "rate_p/(2/3 eps_dot) - 1 = %.1e\n",
                   T, cases[c][1], e, von_mises(S), Y, rel(von_mises(S), Y),
                   r.dep / dt / (2.0 / 3.0 * eps_dot) - 1.0);
        }
    }
}

/* Deviatoric work of one step with the trapezoidal stress: 1/2 (S0 + S1) : d' dt. */
static double step_work(const double S0[3], const double S1[3], double lxx, double lyy, double dt)
{
    const double tr3 = (lxx + lyy) / 3.0;
    double w = 0.0;
    const double d[3] = {lxx - tr3, lyy - tr3, -tr3};
    const double a[3] = {S0[0] + S1[0], S0[1] + S1[1], -(S0[0] + S0[1] + S1[0] + S1[1])};
    for (int i = 0; i < 3; ++i)
        w += 0.5 * a[i] * d[i] * dt;
    return w;
}

static double elastic_energy(const double S[3], double G) /* S:S / (4G) */
{
    const double szz = -(S[0] + S[1]);
    return (S[0] * S[0] + S[1] * S[1] + szz * szz + 2.0 * S[2] * S[2]) / (4.0 * G);
}

/* (8) Plastic work: >= 0 and q dep over random states; over an isochoric
 * strain cycle, work done = elastic energy change + plastic work. */
static void test_plastic_work(void)
{
    gsl_rng *rng = hs_rng_new(20240611);
    long bad = 0, plastic = 0;
    for (int k = 0; k < 100000; ++k) {
        const hs_strength m = hns(k % 2 ? HS_STRENGTH_SGL : HS_STRENGTH_HYDRO);
        double S[3];
        for (int i = 0; i < 3; ++i)
            S[i] = gsl_ran_flat(rng, -1.5e9, 1.5e9) * gsl_rng_uniform(rng);
        double l[4];
        for (int i = 0; i < 4; ++i)
            l[i] = (gsl_rng_uniform(rng) - 0.5) * pow(10.0, gsl_ran_flat(rng, 3.0, 10.0));
        const double dt = pow(10.0, gsl_ran_flat(rng, -14.0, -9.0));
        const double T = gsl_ran_flat(rng, 250.0, 3000.0),
                     rho = gsl_ran_flat(rng, 0.8, 2.0) * m.rho0;
        const hs_return r = hs_strength_update(&m, S, l[0], l[1], l[2], l[3], dt, T, rho);
        const double q = von_mises(S);
        bad += !(r.work >= 0.0 && r.dep >= 0.0 && r.work == r.q * r.dep &&
                 fabs(q - r.q) <= 1e-12 * r.q);
        plastic += r.dep > 0.0 && r.q > 0.0;
    }
    gsl_rng_free(rng);
    CHECK(bad == 0, "%ld of 1e5 random steps with work < 0, dep < 0, work != q dep or q off", bad);
    CHECK(plastic > 10000, "only %ld plastic steps", plastic);

    for (int model = HS_STRENGTH_HYDRO; model <= HS_STRENGTH_SGL; ++model) {
        const hs_strength m = hns(model);
        const int n = 5000;
        const double e = 1e7, dt = 0.1 / (e * n); /* strain amplitude 0.1, ~6 yield strains */
        double S[3] = {0.0, 0.0, 0.0}, work = 0.0, wp = 0.0;
        for (int k = 0; k < 4 * n; ++k) {
            const double sign = (k < n || k >= 3 * n) ? 1.0 : -1.0;
            const double S0[3] = {S[0], S[1], S[2]};
            wp += hs_strength_update(&m, S, sign * e, 0.0, 0.0, -sign * e, dt, 400.0, m.rho0).work;
            work += step_work(S0, S, sign * e, -sign * e, dt);
        }
        const double du = elastic_energy(S, m.G0);
        CHECK(fabs(work - du - wp) <= 0.01 * wp, "work %g, dU %g, W_p %g", work, du, wp);
        printf("energy cycle (%s): W_dev %.6e J/m^3, dU_el %.3e, sum W_p %.6e, rel gap %.1e\n",
               model == HS_STRENGTH_SGL ? "sgl" : "hydro", work, du, wp, fabs(work - du - wp) / wp);
    }
}

/* (9) Jaumann: under a pure spin q is unchanged to round-off and S is the
 * rotated S0; the strain increment and the rotation terms have their signs. */
static void test_jaumann(void)
{
    const hs_strength m = hns(HS_STRENGTH_HYDRO);
    const double omega = 1e9, dt = 1e-12; /* omega dt = 1e-3 */
    const int n = 10000;
    double S[3] = {6e7, -2e7, 3e7};
    const double q0 = von_mises(S), a0 = 0.5 * (S[0] - S[1]), mean = 0.5 * (S[0] + S[1]);
    const double s0 = S[2];
    double dq = 0.0;
    for (int k = 0; k < n; ++k) {
        hs_strength_update(&m, S, 0.0, -omega, omega, 0.0, dt, 300.0, m.rho0);
        dq = fmax(dq, rel(von_mises(S), q0));
    }
    const double th = 2.0 * omega * dt * n; /* S turns by twice the body's angle */
    const double a = a0 * cos(th) - s0 * sin(th), sxy = a0 * sin(th) + s0 * cos(th);
    const double err =
        fmax(fmax(fabs(S[0] - (mean + a)), fabs(S[1] - (mean - a))), fabs(S[2] - sxy));
    CHECK(dq <= 4.0 * n * DBL_EPSILON, "q drift %.3g", dq); /* round-off, n steps */
    CHECK(err <= 1e-5 * q0, "rotation error %.3g of q", err / q0);
    printf("spin: 10 rad in 1e4 steps, q drift %.1e, |S - Q S0 Q^T| / q %.1e\n", dq, err / q0);

    /* the elastic increment alone: S = 2 G dt d', d'xy = (l_xy + l_yx)/2 */
    const double lxx = 3e6, lxy = 2e6, lyx = -5e5, lyy = -1e6, tr3 = (lxx + lyy) / 3.0, h = 1e-9;
    double E[3] = {0.0, 0.0, 0.0};
    hs_strength_update(&m, E, lxx, lxy, lyx, lyy, h, 300.0, m.rho0);
    CHECK_REL(E[0], 2.0 * m.G0 * h * (lxx - tr3), 1e-14);
    CHECK_REL(E[1], 2.0 * m.G0 * h * (lyy - tr3), 1e-14);
    CHECK_REL(E[2], m.G0 * h * (lxy + lyx), 1e-14);
    /* one step of spin and strain against the Jaumann rate written out:
     * sxx' = 2G d'xx - 2 w sxy, syy' = 2G d'yy + 2 w sxy, sxy' = 2G d'xy + w (sxx - syy) */
    const double w = 0.5 * (lyx - lxy), dt1 = 1e-11; /* w dt = -1.25e-5 */
    double J[3] = {6e7, -2e7, 3e7};
    const double rate[3] = {2.0 * m.G0 * (lxx - tr3) - 2.0 * w * J[2],
                            2.0 * m.G0 * (lyy - tr3) + 2.0 * w * J[2],
                            m.G0 * (lxy + lyx) + w * (J[0] - J[1])};
    const double J0[3] = {J[0], J[1], J[2]};
    hs_strength_update(&m, J, lxx, lxy, lyx, lyy, dt1, 300.0, m.rho0);
    for (int i = 0; i < 3; ++i)
        CHECK_NEAR(J[i], J0[i] + dt1 * rate[i], 1e-8 * q0); /* O((w dt)^2) apart */
}

/* (10) Finite everywhere at extreme T and rho; T = 0 is the T -> 0+ limit. */
static void test_finite(void)
{
    const double temps[] = {1e-3, 0.0, 1e4}, rhos[] = {0.5, 3.0};
    const double qs[] = {0.0, 1e8, 2e8, 1.2e9, 1e12}, dts[] = {0.0, 1e-15, 1e-12, 1e-6};
    const double rates[] = {0.0, 1e-300, 1.0, 1e6, 1e12}, ys[] = {0.0, 1e-300, 1e3, 5e8, 1114e6};
    long bad = 0;
    for (int model = HS_STRENGTH_NONE; model <= HS_STRENGTH_SGL; ++model) {
        const hs_strength m = hns(model);
        for (size_t it = 0; it < 3; ++it)
            for (size_t ir = 0; ir < 2; ++ir) {
                const double T = temps[it], rho = rhos[ir] * m.rho0;
                bad += !isfinite(hs_strength_melt_temperature(&m, rho));
                for (size_t k = 0; k < 5; ++k) {
                    bad += !isfinite(hs_sgl_rate(&m, ys[k], T));
                    bad += !isfinite(hs_sgl_thermal_stress(&m, rates[k], T));
                    bad += !isfinite(hs_strength_flow_stress(&m, rates[k], T, rho));
                    for (size_t d = 0; d < 4; ++d) {
                        const hs_return r = hs_strength_return(&m, qs[k], m.G0, dts[d], T, rho);
                        bad += !(isfinite(r.dep) && isfinite(r.q) && r.work >= 0.0);
                        double S[3] = {qs[k], -0.5 * qs[k], 0.3 * qs[k]};
                        hs_strength_update(&m, S, 1e9, 1e8, -3e8, -2e9, dts[d], T, rho);
                        bad += !(isfinite(S[0]) && isfinite(S[1]) && isfinite(S[2]));
                    }
                }
            }
    }
    CHECK(bad == 0, "%ld non-finite results", bad);
    /* T = 0 and T = 1e-3 K agree: both flow only at Y_A + Y_P */
    const hs_strength m = hns(HS_STRENGTH_SGL);
    for (size_t k = 1; k < 5; ++k) {
        const hs_return a = hs_strength_return(&m, qs[k], m.G0, 1e-12, 0.0, m.rho0);
        const hs_return b = hs_strength_return(&m, qs[k], m.G0, 1e-12, 1e-3, m.rho0);
        CHECK_REL(b.q, a.q, 1e-9);
    }
}

/* Cost of one SGL return on plastic states (no assertion: a number to quote). */
static void time_return(void)
{
    const hs_strength m = hns(HS_STRENGTH_SGL);
    gsl_rng *rng = hs_rng_new(7);
    enum { N = 200000 };
    static double q[N], T[N];
    for (int k = 0; k < N; ++k) {
        q[k] = m.Y_A * (1.0 + pow(10.0, gsl_ran_flat(rng, -6.0, 1.0)));
        T[k] = gsl_ran_flat(rng, 300.0, 580.0);
    }
    gsl_rng_free(rng);
    double sum = 0.0;
    long iters = 0;
    const double t0 = hs_now();
    for (int k = 0; k < N; ++k) {
        const hs_return r = hs_strength_return(&m, q[k], m.G0, 1e-12, T[k], m.rho0);
        sum += r.dep;
        iters += r.iterations;
    }
    const double t = hs_now() - t0;
    printf("timing: %.0f ns per plastic SGL return, %.2f iterations on average (sum %g)\n",
           1e9 * t / N, (double)iters / N, sum);
}

int main(void)
{
    gsl_set_error_handler_off();
    test_return_vs_brent();
    test_cold_return();
    test_return_sweep();
    test_returns_batched();
    test_inverse();
    test_drag_limit();
    test_saturation();
    test_hydro();
    test_melt();
    test_uniaxial_strain();
    test_plastic_work();
    test_jaumann();
    test_finite();
    time_return();
    return check_report("strength");
}
