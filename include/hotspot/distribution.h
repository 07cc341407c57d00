/* Number-weighted pore-diameter distributions (DESIGN §5). Every type gives
 * its CDF and quantile; truncation to [lo, hi] is exact, by the inverse CDF
 * on the truncated range, so sampling never rejects. GSL supplies the
 * distributions, the random numbers and (for mixtures) the root finder. */
#ifndef HOTSPOT_DISTRIBUTION_H
#define HOTSPOT_DISTRIBUTION_H

#include <gsl/gsl_histogram.h>
#include <gsl/gsl_rng.h>
#include <stddef.h>

#include "hotspot/error.h"
#include "hotspot/keys.h"

typedef enum {
    HS_DIST_LOGNORMAL,    /* a = median, b = sigma_ln */
    HS_DIST_NORMAL,       /* a = mean, b = sd (always truncated at 0) */
    HS_DIST_UNIFORM,      /* a = min, b = max */
    HS_DIST_WEIBULL,      /* a = scale, b = shape */
    HS_DIST_MONODISPERSE, /* a = d */
    HS_DIST_TABULATED,    /* piecewise-constant density from a CSV */
    HS_DIST_MIXTURE,      /* weighted parts, each a distribution file */
} hs_dist_type;

typedef struct hs_distribution {
    hs_dist_type type;
    double a, b;
    double lo, hi;            /* truncation, m (0 and INFINITY when none) */
    double F_lo, F_hi;        /* untruncated CDF at lo and hi */
    gsl_histogram_pdf *table; /* TABULATED */
    size_t n_parts;           /* MIXTURE */
    struct hs_distribution *parts;
    double *weights;          /* normalised */
    char source[HS_PATH_MAX]; /* the file it came from, "" if built in code */
    char *text;               /* that file's text, for provenance in outputs */
} hs_distribution;

/* A distribution of a closed-form type (not TABULATED or MIXTURE). */
hs_status hs_dist_make(hs_distribution *d, hs_dist_type type, double a, double b, hs_error *err);
/* Truncate to [lo, hi] (lo >= 0, hi may be INFINITY); fails if that range
 * holds no probability. */
hs_status hs_dist_truncate(hs_distribution *d, double lo, double hi, hs_error *err);

/* Truncated CDF and quantile. */
double hs_dist_cdf(const hs_distribution *d, double x);
double hs_dist_quantile(const hs_distribution *d, double p);
/* Probability of [x0, x1] under the truncated distribution. */
double hs_dist_mass(const hs_distribution *d, double x0, double x1);
/* One diameter from the truncated distribution. */
double hs_dist_sample(const hs_distribution *d, gsl_rng *rng);
/* One diameter conditioned on [x0, x1] (inside [lo, hi]); the caller checks
 * hs_dist_mass(d, x0, x1) > 0 first. */
double hs_dist_sample_range(const hs_distribution *d, double x0, double x1, gsl_rng *rng);

/* The smallest diameter the distribution can produce. */
double hs_dist_support_min(const hs_distribution *d);

/* Load a distribution file ([distribution] section). */
hs_status hs_dist_load(hs_distribution *d, const char *path, hs_error *err);
void hs_dist_free(hs_distribution *d);

const char *hs_dist_type_name(hs_dist_type type);

#endif
