/* Distributions (DESIGN §5): every type's sampler against its CDF by a
 * Kolmogorov-Smirnov test at a fixed seed (significance 1%: the asymptotic
 * critical value 1.628 / sqrt(n)), truncated means against closed forms,
 * quantile/CDF inverses, the shipped files, and file errors. */
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_sf_erf.h>
#include <gsl/gsl_sf_gamma.h>
#include <gsl/gsl_sort.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hotspot/distribution.h"
#include "hotspot/rng.h"

enum { N = 20000 };

/* Independent reference CDFs, written from the textbook forms (gsl_sf_erf,
 * exp), so the KS test does not trust the code under test's own CDF. */
typedef struct {
    double (*F)(double x, const double *p);
    double p[2], lo, hi;
} reference_cdf;

static double ref_cdf(const reference_cdf *r, double x)
{
    const double Fa = r->F(r->lo, r->p), Fb = isinf(r->hi) ? 1.0 : r->F(r->hi, r->p);
    return (r->F(x, r->p) - Fa) / (Fb - Fa);
}

static double F_lognormal(double x, const double *p)
{
    return x <= 0 ? 0.0 : 0.5 * (1.0 + gsl_sf_erf(log(x / p[0]) / (p[1] * M_SQRT2)));
}
static double F_normal(double x, const double *p)
{
    return 0.5 * (1.0 + gsl_sf_erf((x - p[0]) / (p[1] * M_SQRT2)));
}
static double F_uniform(double x, const double *p)
{
    return x <= p[0] ? 0.0 : x >= p[1] ? 1.0 : (x - p[0]) / (p[1] - p[0]);
}
static double F_weibull(double x, const double *p)
{
    return x <= 0 ? 0.0 : 1.0 - exp(-pow(x / p[0], p[1]));
}

static const reference_cdf *current_ref = NULL;

static double ks_distance(const hs_distribution *d, double *x, size_t n)
{
    gsl_sort(x, 1, n);
    double D = 0.0;
    for (size_t k = 0; k < n; ++k) {
        const double F = current_ref ? ref_cdf(current_ref, x[k]) : hs_dist_cdf(d, x[k]);
        D = fmax(D, fmax(F - (double)k / (double)n, (double)(k + 1) / (double)n - F));
    }
    return D;
}

/* Sample n, return KS D and the sample mean and s.d. */
static double sample_stats(const hs_distribution *d, unsigned long seed, double *mean, double *sd)
{
    static double x[N];
    gsl_rng *rng = hs_rng_new(seed);
    double s = 0.0, s2 = 0.0;
    for (size_t k = 0; k < N; ++k) {
        x[k] = hs_dist_sample(d, rng);
        CHECK(x[k] >= d->lo && x[k] <= d->hi, "sample %g outside [%g, %g]", x[k], d->lo, d->hi);
        s += x[k];
        s2 += x[k] * x[k];
    }
    gsl_rng_free(rng);
    *mean = s / N;
    *sd = sqrt(fmax(0.0, s2 / N - *mean * *mean));
    return ks_distance(d, x, N);
}

static void check_ks(const char *name, const hs_distribution *d, double expected_mean)
{
    static unsigned long seed = 12345;
    double mean, sd;
    const double D = sample_stats(d, seed++, &mean, &sd);
    const double crit = 1.628 / sqrt((double)N);
    printf("%-28s KS D = %.4f (critical %.4f), mean %.4g (closed form %.4g)\n", name, D, crit, mean,
           expected_mean);
    CHECK(D < crit, "%s: KS D = %.4f >= %.4f", name, D, crit);
    if (!isnan(expected_mean))
        CHECK(fabs(mean - expected_mean) < 4.0 * sd / sqrt((double)N),
              "%s: sample mean %.6g vs closed form %.6g (4 s.e. = %.3g)", name, mean, expected_mean,
              4.0 * sd / sqrt((double)N));
}

static void check_inverse(const char *name, const hs_distribution *d)
{
    double worst = 0.0;
    for (int k = 1; k < 100; ++k) {
        const double p = k / 100.0;
        worst = fmax(worst, fabs(hs_dist_cdf(d, hs_dist_quantile(d, p)) - p));
    }
    CHECK(worst < 1e-9, "%s: |F(Q(p)) - p| up to %.3g", name, worst);
}

static hs_distribution make(hs_dist_type t, double a, double b, double lo, double hi)
{
    hs_distribution d;
    hs_error err;
    CHECK_OK(hs_dist_make(&d, t, a, b, &err), err);
    CHECK_OK(hs_dist_truncate(&d, lo, hi, &err), err);
    return d;
}

static hs_distribution load(const char *rel)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/distributions/%s", HOTSPOT_DATADIR, rel);
    hs_distribution d;
    hs_error err;
    CHECK_OK(hs_dist_load(&d, path, &err), err);
    return d;
}

static void expect_file_error(const char *text, const char *needle)
{
    FILE *f = fopen("bad-dist.ini", "w");
    fputs(text, f);
    fclose(f);
    hs_distribution d;
    hs_error err = {HS_OK, ""};
    CHECK(hs_dist_load(&d, "bad-dist.ini", &err) == HS_EINPUT, "accepted: %s", text);
    CHECK(strstr(err.msg, needle) != NULL, "message '%s' lacks '%s'", err.msg, needle);
    remove("bad-dist.ini");
}

int main(void)
{
    /* Lognormal truncated to [a, b]: E = e^(mu + s^2/2) [Phi(beta - s) - Phi(alpha - s)] /
     * [Phi(beta) - Phi(alpha)] with alpha, beta the standardised log bounds. */
    {
        const double med = 71e-9, s = 0.688, a = 10e-9, b = 2e-6, mu = log(med);
        const double al = (log(a) - mu) / s, be = (log(b) - mu) / s;
        const double mean = exp(mu + 0.5 * s * s) *
                            (gsl_cdf_ugaussian_P(be - s) - gsl_cdf_ugaussian_P(al - s)) /
                            (gsl_cdf_ugaussian_P(be) - gsl_cdf_ugaussian_P(al));
        hs_distribution d = make(HS_DIST_LOGNORMAL, med, s, a, b);
        const reference_cdf ref = {F_lognormal, {med, s}, a, b};
        current_ref = &ref;
        check_ks("lognormal [10 nm, 2 um]", &d, mean);
        check_inverse("lognormal", &d);
        /* A tight truncation, where naive rejection would be slow. */
        hs_distribution t = make(HS_DIST_LOGNORMAL, med, s, 400e-9, 500e-9);
        const reference_cdf ref2 = {F_lognormal, {med, s}, 400e-9, 500e-9};
        current_ref = &ref2;
        const double al2 = (log(400e-9) - mu) / s, be2 = (log(500e-9) - mu) / s;
        check_ks("lognormal [400, 500 nm]", &t,
                 exp(mu + 0.5 * s * s) *
                     (gsl_cdf_ugaussian_P(be2 - s) - gsl_cdf_ugaussian_P(al2 - s)) /
                     (gsl_cdf_ugaussian_P(be2) - gsl_cdf_ugaussian_P(al2)));
        current_ref = NULL;
    }
    /* Normal, always truncated at 0: E = mu + sigma (phi(al) - phi(be)) / (Phi(be) - Phi(al)). */
    {
        const double mu = 90e-9, sg = 70e-9, a = 0.0, b = INFINITY;
        const double al = (a - mu) / sg;
        const double phi_al = exp(-0.5 * al * al) / sqrt(2 * M_PI);
        const double mean = mu + sg * phi_al / (1.0 - gsl_cdf_ugaussian_P(al));
        hs_distribution d = make(HS_DIST_NORMAL, mu, sg, a, b);
        const reference_cdf ref = {F_normal, {mu, sg}, a, b};
        current_ref = &ref;
        check_ks("normal, truncated at 0", &d, mean);
        current_ref = NULL;
        check_inverse("normal", &d);
    }
    {
        hs_distribution d = make(HS_DIST_UNIFORM, 20e-9, 200e-9, 50e-9, 300e-9);
        const reference_cdf ref = {F_uniform, {20e-9, 200e-9}, 50e-9, 300e-9};
        current_ref = &ref;
        check_ks("uniform [20, 200] cut at 50", &d, 125e-9);
        current_ref = NULL;
        check_inverse("uniform", &d);
    }
    /* Weibull truncated: E = lambda [P(1 + 1/k, (b/l)^k) - P(1 + 1/k, (a/l)^k)] G(1 + 1/k) /
     * [F(b) - F(a)], P the regularised lower incomplete gamma. */
    {
        const double l = 100e-9, k = 1.7, a = 20e-9, b = 400e-9;
        const double ua = pow(a / l, k), ub = pow(b / l, k);
        const double mass = exp(-ua) - exp(-ub);
        const double mean =
            l * gsl_sf_gamma(1 + 1 / k) *
            (gsl_sf_gamma_inc_P(1 + 1 / k, ub) - gsl_sf_gamma_inc_P(1 + 1 / k, ua)) / mass;
        hs_distribution d = make(HS_DIST_WEIBULL, l, k, a, b);
        const reference_cdf ref = {F_weibull, {l, k}, a, b};
        current_ref = &ref;
        check_ks("weibull [20, 400 nm]", &d, mean);
        current_ref = NULL;
        check_inverse("weibull", &d);
    }
    {
        hs_distribution d = make(HS_DIST_MONODISPERSE, 100e-9, 0, 0, INFINITY);
        gsl_rng *rng = hs_rng_new(3);
        bool all = true;
        for (int q = 0; q < 100; ++q)
            all = all && hs_dist_sample(&d, rng) == 100e-9;
        gsl_rng_free(rng);
        CHECK(all, "monodisperse draws its one diameter");
        hs_error err;
        CHECK(hs_dist_truncate(&d, 200e-9, 300e-9, &err) == HS_EINPUT, "d outside truncation");
    }
    /* Conditioned draws stay in range and follow the conditional CDF. */
    {
        hs_distribution d = make(HS_DIST_LOGNORMAL, 71e-9, 0.688, 10e-9, 2e-6);
        gsl_rng *rng = hs_rng_new(99);
        static double x[N];
        const double x0 = 10e-9, x1 = 35e-9;
        for (size_t q = 0; q < N; ++q)
            x[q] = hs_dist_sample_range(&d, x0, x1, rng);
        gsl_rng_free(rng);
        gsl_sort(x, 1, N);
        double D = 0.0;
        const double F0 = hs_dist_cdf(&d, x0), F1 = hs_dist_cdf(&d, x1);
        for (size_t q = 0; q < N; ++q) {
            const double F = (hs_dist_cdf(&d, x[q]) - F0) / (F1 - F0);
            D = fmax(D, fmax(F - (double)q / N, (double)(q + 1) / N - F));
        }
        CHECK(x[0] >= x0 && x[N - 1] <= x1, "conditioned draws in [%g, %g]", x0, x1);
        CHECK(D < 1.628 / sqrt((double)N), "conditioned KS D = %.4f", D);
    }

    /* The shipped files. */
    {
        hs_distribution d = load("hns-damm.ini");
        CHECK(d.type == HS_DIST_LOGNORMAL && fabs(d.a - 71e-9) < 1e-15 && d.b == 0.688,
              "hns-damm: lognormal 71 nm, 0.688");
        CHECK(d.lo == 10e-9 && fabs(d.hi - 2e-6) < 1e-18, "hns-damm truncated to 10 nm - 2 um");
        CHECK(d.text && strstr(d.text, "0.09 +- 0.07 um"), "provenance comment kept");
        check_ks("hns-damm.ini", &d, NAN);
        hs_dist_free(&d);
    }
    {
        hs_distribution d = load("monodisperse-100nm.ini");
        CHECK(d.type == HS_DIST_MONODISPERSE && fabs(d.a - 100e-9) < 1e-20, "monodisperse file");
        hs_dist_free(&d);
    }
    {
        hs_distribution d = load("tabulated-example.ini");
        CHECK(d.type == HS_DIST_TABULATED, "tabulated file");
        CHECK_NEAR(hs_dist_cdf(&d, 70e-9), 0.4907, 1e-9);
        CHECK_NEAR(hs_dist_cdf(&d, 60e-9), 0.5 * (0.3036 + 0.4907), 1e-9);
        check_ks("tabulated-example.ini", &d, NAN);
        check_inverse("tabulated", &d);
        hs_dist_free(&d);
    }
    {
        hs_distribution d = load("bimodal-fine-coarse.ini");
        CHECK(d.type == HS_DIST_MIXTURE && d.n_parts == 2, "mixture of two parts");
        CHECK_NEAR(d.weights[0], 0.95, 1e-12);
        /* The mixture CDF is the weighted sum of the parts' (then truncated). */
        const double x = 300e-9;
        const double raw = 0.95 * hs_dist_cdf(&d.parts[0], x) + 0.05 * hs_dist_cdf(&d.parts[1], x);
        const double lo =
            0.95 * hs_dist_cdf(&d.parts[0], 10e-9) + 0.05 * hs_dist_cdf(&d.parts[1], 10e-9);
        const double hi =
            0.95 * hs_dist_cdf(&d.parts[0], 2e-6) + 0.05 * hs_dist_cdf(&d.parts[1], 2e-6);
        CHECK_NEAR(hs_dist_cdf(&d, x), (raw - lo) / (hi - lo), 1e-12);
        check_ks("bimodal-fine-coarse.ini", &d, NAN);
        check_inverse("mixture", &d);
        hs_dist_free(&d);
    }

    {
        /* A mixture with an atom (a monodisperse part): its generalized
         * inverse inf{x : F(x) >= p} is the atom for every p inside the
         * jump; Brent's bracket would not hold there (GSL aborted). */
        FILE *f = fopen("atom-mix.ini", "w");
        fprintf(f, "[distribution]\ntype = mixture\nparts = %s/distributions/monodisperse-100nm.ini,"
                   " %s/distributions/parts/fine-50nm.ini\nweights = 0.3, 0.7\n",
                HOTSPOT_DATADIR, HOTSPOT_DATADIR);
        fclose(f);
        hs_distribution d;
        hs_error err;
        CHECK_OK(hs_dist_load(&d, "atom-mix.ini", &err), err);
        remove("atom-mix.ini");
        const double atom = d.parts[0].a; /* 100 nm as parsed */
        CHECK_NEAR(atom, 100e-9, 1e-21);
        const double F_below = hs_dist_cdf(&d, atom * (1.0 - 1e-12)), F_at = hs_dist_cdf(&d, atom);
        CHECK_NEAR(F_at - F_below, 0.3, 1e-9);
        double worst = 0.0;
        for (int k = 1; k < 200; ++k) {
            const double p = k / 200.0, x = hs_dist_quantile(&d, p);
            /* Q(p) = x exactly when F(x-) < p <= F(x) */
            const bool in_jump = p > F_below && p <= F_at;
            if (in_jump)
                CHECK(x == atom, "Q(%g) = %.17g, expected the atom 100 nm", p, x);
            else
                worst = fmax(worst, fabs(hs_dist_cdf(&d, x) - p));
        }
        CHECK(worst < 1e-9, "atom mixture off the jump: |F(Q(p)) - p| up to %.3g", worst);
        gsl_rng *rng = hs_rng_new(5);
        size_t at_atom = 0;
        for (int k = 0; k < N; ++k)
            at_atom += hs_dist_sample(&d, rng) == atom;
        gsl_rng_free(rng);
        /* binomial(N, 0.3): 3 standard deviations */
        CHECK(fabs((double)at_atom / N - 0.3) < 3.0 * sqrt(0.3 * 0.7 / N), "atom drawn %zu of %d",
              at_atom, N);
        hs_dist_free(&d);
    }

    /* File errors name the file, line and key. */
    expect_file_error("[distribution]\ntype = lognormal\nmedian = 71 nm\n",
                      "sigma_ln: required for type = lognormal");
    expect_file_error(
        "[distribution]\ntype = lognormal\nmedian = 71 nm\nsigma_ln = 0.5\nsd = 3 nm\n",
        "bad-dist.ini:5: [distribution] sd: does not apply to type = lognormal");
    expect_file_error("[distribution]\ntype = gamma\n", "'gamma' is not one of");
    expect_file_error("[distribution]\ntype = uniform\nmin = 50 nm\nmax = 20 nm\n",
                      "0 <= min < max");
    expect_file_error("[distribution]\ntype = lognormal\nmedian = 71 nm\nsigma_ln = 0.5\n"
                      "d_min = 3 um\nd_max = 1 um\n",
                      "truncation needs");
    expect_file_error("[distribution]\ntype = monodisperse\nd = 100 nm\nd_min = 200 nm\n",
                      "lies outside");
    expect_file_error("[distribution]\ntype = tabulated\nfile = nope.csv\n", "nope.csv");
    expect_file_error("[distribution]\nmedian = 71 nm\n", "type: required key missing");
    return check_report("distribution");
}
