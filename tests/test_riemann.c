/* The exact Riemann solver against Toro's five test problems (Toro, "Riemann
 * Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., Table 4.1 and
 * the star values tabulated with it), and against the physics it must obey:
 * Rankine-Hugoniot conditions across the shocks, isentropy and the
 * characteristic relations inside the fans, continuity of p and u across the
 * contact, the input states outside the wave fan, mirror symmetry, and the
 * vacuum condition. */
#include <math.h>
#include <stdint.h>

#include "check.h"
#include "hotspot/riemann.h"

static const double GAMMA = 1.4;

typedef struct {
    hs_gas_state left, right;
    double p_star, u_star, rho_star_left, rho_star_right; /* Toro's tabulated values */
} toro_test;

static const toro_test TORO[5] = {
    {{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.30313, 0.92745, 0.42632, 0.26557},
    {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.00189, 0.0, 0.02185, 0.02185},
    {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 460.894, 19.5975, 0.57506, 5.99924},
    {{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 46.0950, -6.19633, 5.99242, 0.57511},
    {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 1691.64, 8.68975, 14.2823, 31.0426},
};

/* |a - b| <= tol |b|, or <= tol where b is 0 */
static int near_rel(double a, double b, double tol)
{
    return fabs(a - b) <= tol * (b != 0.0 ? fabs(b) : 1.0);
}

/* Toro's star values are printed to six figures or five decimals, and test
 * 5's inputs are themselves the rounded star states of tests 3 and 4: agree
 * to half a unit in the fifth decimal plus 1e-5 relative. */
static int table_match(double computed, double table)
{
    return fabs(computed - table) <= 5e-6 + 1e-5 * fabs(table);
}

static hs_gas_state sample(hs_gas_state l, hs_gas_state r, double gamma, double xi)
{
    hs_gas_state s = {NAN, NAN, NAN};
    const int rc = hs_riemann_sample(l, r, gamma, xi, &s);
    CHECK(rc == 0, "sample at xi = %g returned %d", xi, rc);
    return s;
}

static int same_state(hs_gas_state a, hs_gas_state b, double tol)
{
    return near_rel(a.rho, b.rho, tol) && near_rel(a.u, b.u, tol) && near_rel(a.p, b.p, tol);
}

static void test_toro_tables(void)
{
    for (int k = 0; k < 5; ++k) {
        const toro_test *t = &TORO[k];
        double p, u;
        CHECK(hs_riemann_star(t->left, t->right, GAMMA, &p, &u) == 0, "test %d", k + 1);
        const hs_gas_state sl = sample(t->left, t->right, GAMMA, u - 1e-9);
        const hs_gas_state sr = sample(t->left, t->right, GAMMA, u + 1e-9);
        printf("Toro test %d: p* = %.9g, u* = %.9g, rho*L = %.9g, rho*R = %.9g\n", k + 1, p, u,
               sl.rho, sr.rho);
        CHECK(table_match(p, t->p_star), "test %d: p* = %.8g, Toro %.8g", k + 1, p, t->p_star);
        CHECK(table_match(u, t->u_star), "test %d: u* = %.8g, Toro %.8g", k + 1, u, t->u_star);
        CHECK(table_match(sl.rho, t->rho_star_left), "test %d: rho*L = %.8g, Toro %.8g", k + 1,
              sl.rho, t->rho_star_left);
        CHECK(table_match(sr.rho, t->rho_star_right), "test %d: rho*R = %.8g, Toro %.8g", k + 1,
              sr.rho, t->rho_star_right);
        /* p and u are continuous across the contact */
        CHECK(near_rel(sl.p, p, 1e-14) && near_rel(sr.p, p, 1e-14), "test %d: p", k + 1);
        CHECK(near_rel(sl.u, u, 1e-14) && near_rel(sr.u, u, 1e-14), "test %d: u", k + 1);
        /* outside the wave fan, the input states */
        CHECK(same_state(sample(t->left, t->right, GAMMA, -1e3), t->left, 0.0), "test %d", k + 1);
        CHECK(same_state(sample(t->left, t->right, GAMMA, 1e3), t->right, 0.0), "test %d", k + 1);
    }
}

/* The discontinuity in density between xi = a and xi = b, by bisection. */
static double locate_jump(hs_gas_state l, hs_gas_state r, double gamma, double a, double b)
{
    const double rho_a = sample(l, r, gamma, a).rho, rho_b = sample(l, r, gamma, b).rho;
    const double mid_rho = 0.5 * (rho_a + rho_b);
    for (int it = 0; it < 200 && b - a > 1e-15 * fabs(b); ++it) {
        const double m = 0.5 * (a + b);
        if ((sample(l, r, gamma, m).rho > mid_rho) == (rho_a > mid_rho))
            a = m;
        else
            b = m;
    }
    return 0.5 * (a + b);
}

/* Relative residuals of the mass, momentum and energy jump conditions in the
 * frame of a discontinuity moving at s, eqs. (3.56)-(3.58) of Toro. */
static double rankine_hugoniot(hs_gas_state a, hs_gas_state b, double s, double gamma)
{
    const double ma = a.rho * (a.u - s), mb = b.rho * (b.u - s);
    const double pa = ma * a.u + a.p, pb = mb * b.u + b.p;
    const double ea = a.p / (gamma - 1.0) + 0.5 * a.rho * a.u * a.u;
    const double eb = b.p / (gamma - 1.0) + 0.5 * b.rho * b.u * b.u;
    const double fa = ea * (a.u - s) + a.p * a.u, fb = eb * (b.u - s) + b.p * b.u;
    const double mass = fabs(ma - mb) / fmax(fabs(ma), fabs(mb));
    const double mom = fabs(pa - pb) / fmax(fabs(pa), fabs(pb));
    const double energy = fabs(fa - fb) / fmax(fabs(fa), fabs(fb));
    return fmax(mass, fmax(mom, energy));
}

/* A shock between xi = a and b (constant states either side): locate it in
 * the sampled solution and check its jump conditions. */
static double shock_residual(hs_gas_state l, hs_gas_state r, double gamma, double a, double b,
                             double *speed)
{
    const double s = locate_jump(l, r, gamma, a, b);
    const double d = 1e-9 * fmax(1.0, fabs(s));
    *speed = s;
    return rankine_hugoniot(sample(l, r, gamma, s - d), sample(l, r, gamma, s + d), s, gamma);
}

static void test_shocks(void)
{
    const toro_test *sod = &TORO[0];
    double p, u, s;
    hs_riemann_star(sod->left, sod->right, GAMMA, &p, &u);
    const double res = shock_residual(sod->left, sod->right, GAMMA, u + 1e-6, 10.0, &s);
    /* eq. (4.59): the right shock speed from p* */
    const double c = sqrt(GAMMA * sod->right.p / sod->right.rho);
    const double s_toro = sod->right.u + c * sqrt((GAMMA + 1) / (2 * GAMMA) * p / sod->right.p +
                                                  (GAMMA - 1) / (2 * GAMMA));
    printf("Sod shock: speed %.12g (eq. 4.59: %.12g), Rankine-Hugoniot residual %.2e\n", s, s_toro,
           res);
    CHECK(res <= 1e-12, "Sod Rankine-Hugoniot residual %.3g", res);
    CHECK(near_rel(s, s_toro, 1e-12), "shock speed %.15g vs %.15g", s, s_toro);

    /* Toro test 5, two shocks; and a gamma = 5/3 shock tube */
    const toro_test *t5 = &TORO[4];
    hs_riemann_star(t5->left, t5->right, GAMMA, &p, &u);
    double sl, sr;
    const double rl = shock_residual(t5->left, t5->right, GAMMA, -50.0, u - 1e-6, &sl);
    const double rr = shock_residual(t5->left, t5->right, GAMMA, u + 1e-6, 50.0, &sr);
    const hs_gas_state hl = {10.0, 2.0, 100.0}, hr = {1.0, -1.0, 1.0};
    double p53, u53, s53;
    hs_riemann_star(hl, hr, 5.0 / 3.0, &p53, &u53);
    const double r53 = shock_residual(hl, hr, 5.0 / 3.0, u53 + 1e-6, 50.0, &s53);
    printf("test 5 shocks at %.6g, %.6g: residuals %.2e, %.2e; gamma 5/3 shock %.2e\n", sl, sr, rl,
           rr, r53);
    CHECK(rl <= 1e-12 && rr <= 1e-12 && r53 <= 1e-12, "residuals %.3g %.3g %.3g", rl, rr, r53);
}

/* Inside a left fan: p / rho^gamma and u + 2c/(gamma-1) keep their left
 * values (isentropic, Riemann invariant), and u - c = xi (the characteristic
 * through the origin), eqs. (4.53)-(4.56). */
static double fan_residual(hs_gas_state l, hs_gas_state r, double gamma, double xi)
{
    const hs_gas_state s = sample(l, r, gamma, xi);
    const double c = sqrt(gamma * s.p / s.rho), cl = sqrt(gamma * l.p / l.rho);
    const double entropy = fabs(s.p / pow(s.rho, gamma) / (l.p / pow(l.rho, gamma)) - 1.0);
    const double jl = l.u + 2.0 * cl / (gamma - 1.0);
    const double invariant = fabs(s.u + 2.0 * c / (gamma - 1.0) - jl) / fabs(jl);
    const double characteristic = fabs(s.u - c - xi) / cl;
    return fmax(entropy, fmax(invariant, characteristic));
}

static void test_fans(void)
{
    const toro_test *sod = &TORO[0];
    double p, u;
    hs_riemann_star(sod->left, sod->right, GAMMA, &p, &u);
    const double cl = sqrt(GAMMA * sod->left.p / sod->left.rho);
    const double head = sod->left.u - cl;
    const double tail = u - cl * pow(p / sod->left.p, (GAMMA - 1) / (2 * GAMMA));
    double worst = 0.0;
    for (int k = 1; k < 50; ++k)
        worst = fmax(worst,
                     fan_residual(sod->left, sod->right, GAMMA, head + (tail - head) * k / 50.0));
    /* the fan joins the outer and star states continuously */
    const hs_gas_state at_head = sample(sod->left, sod->right, GAMMA, head + 1e-12);
    const hs_gas_state at_tail = sample(sod->left, sod->right, GAMMA, tail - 1e-12);
    const hs_gas_state star = sample(sod->left, sod->right, GAMMA, tail + 1e-12);
    printf("Sod fan [%.6g, %.6g]: max isentropy/invariant residual %.2e\n", head, tail, worst);
    CHECK(worst <= 1e-13, "fan residual %.3g", worst);
    CHECK(same_state(at_head, sod->left, 1e-10), "fan head rho %.15g", at_head.rho);
    CHECK(same_state(at_tail, star, 1e-10), "fan tail rho %.15g vs %.15g", at_tail.rho, star.rho);

    /* Toro test 2: both waves fans; the right one, via the mirrored sampler */
    const toro_test *t2 = &TORO[1];
    double p2, u2;
    hs_riemann_star(t2->left, t2->right, GAMMA, &p2, &u2);
    CHECK(u2 == 0.0, "123 problem u* = %.3g", u2);
    double worst2 = 0.0;
    for (int k = 1; k < 50; ++k) {
        const double xi = -2.5 + 2.5 * k / 50.0; /* inside [uL - cL, u* - c*L] = [-2.75, ~-0.2] */
        const double xr = -xi;
        const hs_gas_state sl = sample(t2->left, t2->right, GAMMA, xi);
        const hs_gas_state sr = sample(t2->left, t2->right, GAMMA, xr);
        if (sl.p < t2->left.p && sl.p > 1.01 * p2)
            worst2 = fmax(worst2, fan_residual(t2->left, t2->right, GAMMA, xi));
        CHECK(same_state(sl, (hs_gas_state){sr.rho, -sr.u, sr.p}, 1e-14), "123 symmetry");
    }
    printf("123 problem: max fan residual %.2e\n", worst2);
    CHECK(worst2 <= 1e-12, "123 fan residual %.3g", worst2);
}

/* Swapping the states and reversing velocities mirrors the solution:
 * W'(xi) = (rho, -u, p)(-xi). */
static void test_mirror(void)
{
    double worst = 0.0;
    for (int k = 0; k < 5; ++k) {
        const toro_test *t = &TORO[k];
        const hs_gas_state ml = {t->right.rho, -t->right.u, t->right.p};
        const hs_gas_state mr = {t->left.rho, -t->left.u, t->left.p};
        double p, u, pm, um;
        hs_riemann_star(t->left, t->right, GAMMA, &p, &u);
        hs_riemann_star(ml, mr, GAMMA, &pm, &um);
        CHECK(near_rel(pm, p, 1e-14) && fabs(um + u) <= 1e-14 * fmax(1.0, fabs(u)),
              "test %d mirrored star", k + 1);
        for (int j = 0; j < 101; ++j) {
            const double xi = (j - 50) * 0.987654321; /* avoids the waves themselves */
            const hs_gas_state a = sample(t->left, t->right, GAMMA, xi);
            const hs_gas_state b = sample(ml, mr, GAMMA, -xi);
            const double d =
                fmax(fabs(b.rho - a.rho) / a.rho,
                     fmax(fabs(b.p - a.p) / a.p, fabs(b.u + a.u) / fmax(1.0, fabs(a.u))));
            worst = fmax(worst, d);
        }
    }
    printf("mirror symmetry: max relative difference %.2e\n", worst);
    CHECK(worst <= 1e-13, "mirror %.3g", worst);
}

/* Toro's f_K, eqs. (4.6)-(4.7), written again here so that the check of the
 * root is independent of the solver's own evaluation. */
static double wave_curve(hs_gas_state k, double gamma, double p)
{
    const double c = sqrt(gamma * k.p / k.rho);
    if (p > k.p)
        return (p - k.p) *
               sqrt(2.0 / ((gamma + 1.0) * k.rho) / (p + (gamma - 1.0) / (gamma + 1.0) * k.p));
    return 2.0 * c / (gamma - 1.0) * (pow(p / k.p, (gamma - 1.0) / (2.0 * gamma)) - 1.0);
}

/* Random states over six decades of p and rho: Newton must converge and the
 * left and right wave curves must meet, u_L - f_L(p*) = u_R + f_R(p*). */
static void test_random_states(void)
{
    uint64_t seed = 12345u;
    double worst = 0.0;
    int solved = 0;
    for (int k = 0; k < 20000; ++k) {
        double x[6];
        for (int j = 0; j < 6; ++j) {
            seed = seed * 6364136223846793005ull + 1442695040888963407ull;
            x[j] = (double)(seed >> 11) * 0x1.0p-53;
        }
        const hs_gas_state l = {pow(10.0, 6 * x[0] - 3), 20 * x[1] - 10, pow(10.0, 6 * x[2] - 3)};
        const hs_gas_state r = {pow(10.0, 6 * x[3] - 3), 20 * x[4] - 10, pow(10.0, 6 * x[5] - 3)};
        const double gamma = k % 2 ? 1.4 : 5.0 / 3.0;
        const double cl = sqrt(gamma * l.p / l.rho), cr = sqrt(gamma * r.p / r.rho);
        double p, u;
        const int rc = hs_riemann_star(l, r, gamma, &p, &u);
        if (2.0 / (gamma - 1.0) * (cl + cr) <= r.u - l.u) {
            CHECK(rc == -1, "vacuum case %d not flagged", k);
            continue;
        }
        CHECK(rc == 0 && p > 0.0, "case %d: rc %d, p* %g", k, rc, p);
        if (rc != 0)
            continue;
        ++solved;
        const double gap = (l.u - wave_curve(l, gamma, p)) - (r.u + wave_curve(r, gamma, p));
        worst = fmax(worst, fabs(gap) / (cl + cr + fabs(l.u) + fabs(r.u)));
    }
    printf("random states: %d solved, max wave-curve gap %.2e (relative)\n", solved, worst);
    CHECK(worst <= 1e-11, "wave-curve gap %.3g", worst);
}

static void test_vacuum(void)
{
    const hs_gas_state l = {1.0, -6.0, 0.4}, r = {1.0, 6.0, 0.4};
    const double c = sqrt(GAMMA * 0.4), crit = 2.0 / (GAMMA - 1.0) * 2.0 * c;
    double p = 0.0, u = 0.0;
    hs_gas_state s;
    CHECK(crit <= r.u - l.u, "setup: critical %.6g", crit);
    CHECK(hs_riemann_star(l, r, GAMMA, &p, &u) == -1, "vacuum star");
    CHECK(hs_riemann_sample(l, r, GAMMA, 0.0, &s) == -1, "vacuum sample");

    /* just short of vacuum, two fans, where the two-rarefaction formula
     * (4.46) is exact: p* = p [1 - (u_R - u_L) / crit]^(2 gamma/(gamma-1)) */
    const double margins[3] = {0.02, 1e-3, 1e-6};
    for (int k = 0; k < 3; ++k) {
        const double v = 0.5 * (1.0 - margins[k]) * crit;
        const int rc = hs_riemann_star((hs_gas_state){1.0, -v, 0.4}, (hs_gas_state){1.0, v, 0.4},
                                       GAMMA, &p, &u);
        const double exact = 0.4 * pow(margins[k], 2.0 * GAMMA / (GAMMA - 1.0));
        printf("near vacuum (margin %.0e): p* = %.6e, exact %.6e, u* = %.1e\n", margins[k], p,
               exact, u);
        CHECK(rc == 0 && fabs(p / exact - 1.0) < 1e-9 && fabs(u) < 1e-12, "rc %d, p* %g", rc, p);
    }

    CHECK(hs_riemann_star((hs_gas_state){-1.0, 0.0, 1.0}, r, GAMMA, &p, &u) == -1,
          "negative density");
    CHECK(hs_riemann_star(l, r, 1.0, &p, &u) == -1, "gamma = 1");
}

int main(void)
{
    test_toro_tables();
    test_shocks();
    test_fans();
    test_mirror();
    test_random_states();
    test_vacuum();
    return check_report("riemann");
}
