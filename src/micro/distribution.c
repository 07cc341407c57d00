/* Pore-diameter distributions: untruncated CDF and quantile per type from
 * GSL (gsl_cdf_*), then exact truncation F_T(x) = (F(x) - F(lo)) / (F(hi) -
 * F(lo)), Q_T(p) = Q(F(lo) + p (F(hi) - F(lo))). Mixtures invert their CDF
 * with GSL's Brent solver, bracketed by the parts' own quantiles. */
#include "hotspot/distribution.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *hs_dist_type_name(hs_dist_type type)
{
    static const char *const names[] = {"lognormal",    "normal",    "uniform", "weibull",
                                        "monodisperse", "tabulated", "mixture"};
    return names[type];
}

static double table_cdf(const gsl_histogram_pdf *t, double x)
{
    if (x <= t->range[0])
        return 0.0;
    if (x >= t->range[t->n])
        return 1.0;
    size_t lo = 0, hi = t->n;
    while (hi - lo > 1) {
        const size_t mid = (lo + hi) / 2;
        if (t->range[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    const double f = (x - t->range[lo]) / (t->range[lo + 1] - t->range[lo]);
    return t->sum[lo] + f * (t->sum[lo + 1] - t->sum[lo]);
}

static double raw_cdf(const hs_distribution *d, double x)
{
    switch (d->type) {
    case HS_DIST_LOGNORMAL:
        return x <= 0.0 ? 0.0 : gsl_cdf_lognormal_P(x, log(d->a), d->b);
    case HS_DIST_NORMAL:
        return gsl_cdf_gaussian_P(x - d->a, d->b);
    case HS_DIST_UNIFORM:
        return gsl_cdf_flat_P(x, d->a, d->b);
    case HS_DIST_WEIBULL:
        return x <= 0.0 ? 0.0 : gsl_cdf_weibull_P(x, d->a, d->b);
    case HS_DIST_MONODISPERSE:
        return x >= d->a ? 1.0 : 0.0;
    case HS_DIST_TABULATED:
        return table_cdf(d->table, x);
    case HS_DIST_MIXTURE: {
        double F = 0.0;
        for (size_t k = 0; k < d->n_parts; ++k)
            F += d->weights[k] * hs_dist_cdf(&d->parts[k], x);
        return F;
    }
    }
    return NAN;
}

typedef struct {
    const hs_distribution *d;
    double p;
} root_args;

static double mixture_residual(double x, void *params)
{
    const root_args *r = params;
    return raw_cdf(r->d, x) - r->p;
}

/* The smallest atom (a monodisperse part's diameter, at any depth) in
 * (lo, hi], or INFINITY. */
static double first_atom(const hs_distribution *d, double lo, double hi)
{
    if (d->type == HS_DIST_MONODISPERSE)
        return d->a > lo && d->a <= hi ? d->a : INFINITY;
    double a = INFINITY;
    for (size_t k = 0; d->type == HS_DIST_MIXTURE && k < d->n_parts; ++k)
        a = fmin(a, first_atom(&d->parts[k], lo, hi));
    return a;
}

static double mixture_quantile(const hs_distribution *d, double p)
{
    double x0 = INFINITY, x1 = -INFINITY;
    for (size_t k = 0; k < d->n_parts; ++k) {
        const double q = hs_dist_quantile(&d->parts[k], p);
        x0 = fmin(x0, q);
        x1 = fmax(x1, q);
    }
    if (x1 - x0 <= 1e-15 * x1)
        return x0;
    /* The generalized inverse inf{x : F(x) >= p} lies in [x0, x1]: F < p
     * left of every part's quantile, F >= p at the largest. A part with an
     * atom (monodisperse) makes F jump, so F(x0) may already reach p (x0 is
     * the answer), and round-off in the weights may leave F(x1) a hair
     * under p; Brent needs F - p to change sign between the ends. */
    if (raw_cdf(d, x0) >= p)
        return x0;
    if (raw_cdf(d, x1) < p)
        return x1;
    root_args args = {d, p};
    gsl_function f = {mixture_residual, &args};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(s, &f, x0, x1);
    for (int it = 0; it < 200; ++it) {
        gsl_root_fsolver_iterate(s);
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0.0,
                                   1e-13) == GSL_SUCCESS)
            break;
    }
    /* The bracket keeps F(lower) < p <= F(upper): upper is the inverse to
     * within the tolerance, on the side where F reaches p. When the bracket
     * closed on a jump, the inverse is the atom itself. */
    const double lower = gsl_root_fsolver_x_lower(s), upper = gsl_root_fsolver_x_upper(s);
    gsl_root_fsolver_free(s);
    const double atom = first_atom(d, lower, upper);
    return atom <= upper && raw_cdf(d, atom) >= p ? atom : upper;
}

static double raw_quantile(const hs_distribution *d, double p)
{
    p = fmin(fmax(p, 0.0), 1.0);
    switch (d->type) {
    case HS_DIST_LOGNORMAL:
        return p > 0.5 ? d->a * exp(d->b * gsl_cdf_ugaussian_Qinv(1.0 - p))
                       : d->a * exp(d->b * gsl_cdf_ugaussian_Pinv(p));
    case HS_DIST_NORMAL:
        return p > 0.5 ? d->a + gsl_cdf_gaussian_Qinv(1.0 - p, d->b)
                       : d->a + gsl_cdf_gaussian_Pinv(p, d->b);
    case HS_DIST_UNIFORM:
        return d->a + p * (d->b - d->a);
    case HS_DIST_WEIBULL:
        return p > 0.5 ? gsl_cdf_weibull_Qinv(1.0 - p, d->a, d->b)
                       : gsl_cdf_weibull_Pinv(p, d->a, d->b);
    case HS_DIST_MONODISPERSE:
        return d->a;
    case HS_DIST_TABULATED: {
        /* gsl_histogram_pdf_sample is the table's inverse CDF on [0, S),
         * S its cumulative total: 1 after normalisation, or just under it
         * by round-off, where a u of 1 - 1e-16 fails */
        const gsl_histogram_pdf *t = d->table;
        const double u = fmin(p, nextafter(t->sum[t->n], 0.0));
        return gsl_histogram_pdf_sample(d->table, u);
    }
    case HS_DIST_MIXTURE:
        return mixture_quantile(d, p);
    }
    return NAN;
}

double hs_dist_support_min(const hs_distribution *d)
{
    return fmax(d->lo, raw_quantile(d, 0.0));
}

static hs_status check_params(hs_dist_type type, double a, double b, hs_error *err)
{
    const char *what = hs_dist_type_name(type);
    switch (type) {
    case HS_DIST_LOGNORMAL:
        if (!(a > 0.0) || !(b > 0.0))
            return hs_fail(err, HS_EINPUT, "%s needs median > 0 and sigma_ln > 0", what);
        break;
    case HS_DIST_NORMAL:
        if (!(b > 0.0))
            return hs_fail(err, HS_EINPUT, "%s needs sd > 0", what);
        break;
    case HS_DIST_UNIFORM:
        if (!(a >= 0.0) || !(b > a))
            return hs_fail(err, HS_EINPUT, "%s needs 0 <= min < max", what);
        break;
    case HS_DIST_WEIBULL:
        if (!(a > 0.0) || !(b > 0.0))
            return hs_fail(err, HS_EINPUT, "%s needs scale > 0 and shape > 0", what);
        break;
    case HS_DIST_MONODISPERSE:
        if (!(a > 0.0))
            return hs_fail(err, HS_EINPUT, "%s needs d > 0", what);
        break;
    default:
        return hs_fail(err, HS_EINPUT, "%s cannot be made from two parameters", what);
    }
    return HS_OK;
}

hs_status hs_dist_make(hs_distribution *d, hs_dist_type type, double a, double b, hs_error *err)
{
    memset(d, 0, sizeof *d);
    hs_status st = check_params(type, a, b, err);
    if (st != HS_OK)
        return st;
    d->type = type;
    d->a = a;
    d->b = b;
    return hs_dist_truncate(d, 0.0, INFINITY, err);
}

hs_status hs_dist_truncate(hs_distribution *d, double lo, double hi, hs_error *err)
{
    if (!(lo >= 0.0) || !(hi > lo))
        return hs_fail(err, HS_EINPUT, "truncation needs 0 <= d_min < d_max (got %g, %g m)", lo,
                       hi);
    d->lo = lo;
    d->hi = hi;
    d->F_lo = raw_cdf(d, lo);
    d->F_hi = isinf(hi) ? 1.0 : raw_cdf(d, hi);
    if (d->type == HS_DIST_MONODISPERSE) {
        if (d->a < lo || d->a > hi)
            return hs_fail(err, HS_EINPUT, "monodisperse d = %g m lies outside [%g, %g] m", d->a,
                           lo, hi);
        d->F_lo = 0.0;
        d->F_hi = 1.0;
    }
    if (!(d->F_hi - d->F_lo > 1e-300))
        return hs_fail(err, HS_EINPUT,
                       "%s distribution has no probability between d_min = %g m and d_max = %g m",
                       hs_dist_type_name(d->type), lo, hi);
    return HS_OK;
}

double hs_dist_cdf(const hs_distribution *d, double x)
{
    if (x < d->lo)
        return 0.0;
    if (x >= d->hi)
        return 1.0;
    if (d->type == HS_DIST_MONODISPERSE)
        return raw_cdf(d, x);
    const double F = (raw_cdf(d, x) - d->F_lo) / (d->F_hi - d->F_lo);
    return fmin(fmax(F, 0.0), 1.0);
}

double hs_dist_quantile(const hs_distribution *d, double p)
{
    const double x = raw_quantile(d, d->F_lo + p * (d->F_hi - d->F_lo));
    return fmin(fmax(x, d->lo), d->hi);
}

double hs_dist_mass(const hs_distribution *d, double x0, double x1)
{
    return hs_dist_cdf(d, x1) - hs_dist_cdf(d, x0);
}

double hs_dist_sample_range(const hs_distribution *d, double x0, double x1, gsl_rng *rng)
{
    const double F0 = hs_dist_cdf(d, x0), F1 = hs_dist_cdf(d, x1);
    const double x = hs_dist_quantile(d, F0 + gsl_rng_uniform(rng) * (F1 - F0));
    return fmin(fmax(x, fmax(x0, d->lo)), fmin(x1, d->hi));
}

double hs_dist_sample(const hs_distribution *d, gsl_rng *rng)
{
    return hs_dist_quantile(d, gsl_rng_uniform(rng));
}

void hs_dist_free(hs_distribution *d)
{
    if (d->table)
        gsl_histogram_pdf_free(d->table);
    for (size_t k = 0; k < d->n_parts; ++k)
        hs_dist_free(&d->parts[k]);
    free(d->parts);
    free(d->weights);
    free(d->text);
    memset(d, 0, sizeof *d);
}
