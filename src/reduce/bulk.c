/* The bulk temperature: the mode of the area-weighted temperature
 * distribution of the shocked material, read from the cells themselves by
 * a kernel density estimate, so that it does not depend on where the
 * histogram's bins begin or how wide they are.
 *
 * The estimate is f(T) = sum_k a_k K((T - T_k) / h) with Epanechnikov's
 * kernel K(u) = 1 - u^2 on |u| < 1 (compact: the hot tail beyond h of the
 * peak does not pull the mode; no exponentials). The bandwidth is
 * Silverman's robust rule for that kernel, h = 2.34 min(sigma, IQR / 1.349)
 * n^(-1/5) (Silverman 1986, eqs. (3.28)-(3.31); 2.34 = 1.06 times the
 * Epanechnikov/Gaussian canonical-bandwidth ratio 2.214), with area-weighted
 * sigma and quartiles and n the effective number of cells (sum a)^2 / sum
 * a^2; never below HS_BULK_H_MIN (cells at one temperature give IQR = 0).
 *
 * The mode is searched within HS_BULK_WINDOW bins either side of the centre
 * of the histogram's highest bin, the seed (which a shift of the bins'
 * origin moves by at most one bin): f on a grid of step h / 4, then GSL's Brent
 * minimiser on -f around the grid's maximum. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_sort_double.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdlib.h>

#include "hotspot/reduce.h"

typedef struct {
    const double *T, *a; /* sorted by T */
    size_t n;
    double h;
} bulk_kde;

/* First index with T[i] >= t. */
static size_t lower_bound(const double *T, size_t n, double t)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        const size_t mid = lo + (hi - lo) / 2;
        if (T[mid] < t)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

/* f(t), unnormalised (the mode does not need 3 / (4 h sum a)). */
static double kde_at(const bulk_kde *k, double t)
{
    double f = 0.0;
    for (size_t i = lower_bound(k->T, k->n, t - k->h); i < k->n && k->T[i] < t + k->h; ++i) {
        const double u = (t - k->T[i]) / k->h;
        f += k->a[i] * (1.0 - u * u);
    }
    return f;
}

static double minus_kde(double t, void *k)
{
    return -kde_at(k, t);
}

/* The area-weighted quantile q of sorted T (the first T whose cumulative
 * area reaches q of the total). */
static double weighted_quantile(const double *T, const double *a, size_t n, double total, double q)
{
    double cum = 0.0;
    for (size_t i = 0; i < n; ++i) {
        cum += a[i];
        if (cum >= q * total)
            return T[i];
    }
    return T[n - 1];
}

static double bandwidth(const double *T, const double *a, size_t n, double sum)
{
    double sum2 = 0.0;
    for (size_t i = 0; i < n; ++i)
        sum2 += a[i] * a[i];
    const double n_eff = sum * sum / sum2;
    const double sigma = n > 1 ? gsl_stats_wsd(a, 1, T, 1, n) : 0.0;
    const double iqr =
        weighted_quantile(T, a, n, sum, 0.75) - weighted_quantile(T, a, n, sum, 0.25);
    const double spread = fmin(isfinite(sigma) ? sigma : 0.0, iqr / 1.349);
    return fmax(2.34 * spread * pow(n_eff, -0.2), HS_BULK_H_MIN);
}

/* The grid's maximum refined by Brent on -f in [t - step, t + step]; t
 * itself where f is not strictly lower at both ends (a flat top). */
static double refine(bulk_kde *k, double t, double step)
{
    const double lo = t - step, hi = t + step, f = kde_at(k, t);
    if (!(f > kde_at(k, lo) && f > kde_at(k, hi)))
        return t;
    gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    if (!m)
        return t;
    gsl_function fn = {minus_kde, k};
    double best = t;
    if (gsl_min_fminimizer_set(m, &fn, t, lo, hi) == GSL_SUCCESS) {
        for (int it = 0; it < 100; ++it) {
            if (gsl_min_fminimizer_iterate(m) != GSL_SUCCESS)
                break;
            best = gsl_min_fminimizer_x_minimum(m);
            const double a = gsl_min_fminimizer_x_lower(m), b = gsl_min_fminimizer_x_upper(m);
            if (gsl_min_test_interval(a, b, 1e-6, 0.0) == GSL_SUCCESS)
                break;
        }
    }
    gsl_min_fminimizer_free(m);
    return best;
}

hs_status hs_bulk_temperature(const hs_snapshot_view *s, double seed, double bin_width,
                              double *T_bulk, double *h_out, double *quantile_T, hs_error *err)
{
    *T_bulk = NAN;
    *h_out = NAN;
    for (size_t q = 0; quantile_T && q < HS_QUANTILES; ++q)
        quantile_T[q] = NAN;
    if (!isfinite(seed))
        return HS_OK;
    const size_t ncell = hs_view_cells(s);
    size_t n = 0;
    for (size_t c = 0; c < ncell; ++c)
        n += hs_cell_counts(s, c);
    double *T = malloc(2 * n * sizeof *T);
    if (!T)
        return hs_fail(err, HS_ERUN, "bulk temperature: out of memory for %zu cells", n);
    double *a = T + n;
    const double dx2 = s->dx * s->dx;
    size_t i = 0;
    for (size_t c = 0; c < ncell; ++c)
        if (hs_cell_counts(s, c)) {
            T[i] = s->temperature[c];
            a[i++] = (1.0 - s->void_fraction[c]) * dx2;
        }
    gsl_sort2(T, 1, a, 1, n);
    double total = 0.0;
    for (size_t c = 0; c < n; ++c)
        total += a[c];
    for (size_t q = 0; quantile_T && q < HS_QUANTILES; ++q)
        quantile_T[q] = weighted_quantile(T, a, n, total, HS_QUANTILE_P[q]);

    bulk_kde k = {T, a, n, bandwidth(T, a, n, total)};
    const double half = HS_BULK_WINDOW * bin_width, step = 0.25 * k.h;
    const size_t points = (size_t)ceil(2.0 * half / step);
    double best_t = seed, best_f = -1.0;
    for (size_t g = 0; g <= points; ++g) {
        const double t = seed - half + (double)g * step, f = kde_at(&k, t);
        if (f > best_f) {
            best_f = f;
            best_t = t;
        }
    }
    *T_bulk = refine(&k, best_t, step);
    *h_out = k.h;
    free(T);
    return HS_OK;
}
