/* The ensemble's figures (issue 16): the temperature histograms of the
 * paper's Fig. 7 as the mean over a point's seeds with a 95% confidence
 * envelope per bin (Student's t, as in the aggregate), Hydro and SGL
 * together for a slab ensemble; and each headline metric against each
 * numeric varied key, one marker per finished member. Figures are drawn
 * from the members' own outputs (histogram.csv) and records; they are
 * not part of the bitwise aggregate. */
#include <cjson/cJSON.h>
#include <errno.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hotspot/ensemble.h"
#include "hotspot/io/plot.h"
#include "hotspot/reduce.h"

enum { MAX_BINS = 4096 };

/* One histogram.csv's areas into area[bin] (bins of width w from T_first,
 * the first member's first bin), in um^2 per K so that bin widths do not
 * matter; returns false if it cannot be read. */
static bool read_histogram(const char *path, double T_first, double w, double *area)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return false;
    char line[512];
    bool ok = fgets(line, sizeof line, f) != NULL;
    while (ok && fgets(line, sizeof line, f)) {
        double lo, hi, a;
        if (sscanf(line, "%lf,%lf,%lf", &lo, &hi, &a) != 3)
            continue;
        const long b = lround((lo - T_first) / w);
        if (b >= 0 && b < MAX_BINS)
            area[b] += 1e12 * a / w;
    }
    fclose(f);
    return ok;
}

/* The bin width and first bin of a histogram.csv. */
static bool histogram_grid(const char *path, double *T_first, double *w)
{
    FILE *f = fopen(path, "r");
    char line[512];
    double lo, hi, a;
    const bool ok = f && fgets(line, sizeof line, f) && fgets(line, sizeof line, f) &&
                    sscanf(line, "%lf,%lf,%lf", &lo, &hi, &a) == 3 && hi > lo;
    if (f)
        fclose(f);
    if (ok) {
        *T_first = lo;
        *w = hi - lo;
    }
    return ok;
}

typedef struct {
    double T[MAX_BINS], mean[MAX_BINS], lo[MAX_BINS], hi[MAX_BINS];
    size_t n_bins, n;
} envelope;

/* Mean and 95% envelope per bin over the members m[0..n) of one label
 * (Hydro, SGL or reduce). */
static void histogram_envelope(const char *dir, const size_t *m, size_t n, const char *sub,
                               double T_first, double w, envelope *e)
{
    double *a = calloc(n * (size_t)MAX_BINS, sizeof *a), *x = malloc(n * sizeof *x);
    e->n = 0;
    e->n_bins = 0;
    for (size_t k = 0; a && x && k < n; ++k) {
        char path[HS_PATH_MAX + 64];
        snprintf(path, sizeof path, "%s/members/%05zu/out/%s/histogram.csv", dir, m[k], sub);
        if (read_histogram(path, T_first, w, a + e->n * MAX_BINS))
            ++e->n;
    }
    for (size_t b = 0; a && x && e->n && b < MAX_BINS; ++b) {
        bool any = false;
        for (size_t k = 0; k < e->n; ++k) {
            x[k] = a[k * MAX_BINS + b];
            any = any || x[k] > 0.0;
        }
        if (any)
            e->n_bins = b + 1;
        const double mean = gsl_stats_mean(x, 1, e->n);
        const double half = e->n >= 2 ? gsl_cdf_tdist_Pinv(0.975, (double)(e->n - 1)) *
                                            gsl_stats_sd_m(x, 1, e->n, mean) / sqrt((double)e->n)
                                      : 0.0;
        e->T[b] = T_first + (b + 0.5) * w;
        e->mean[b] = mean;
        e->lo[b] = mean - half;
        e->hi[b] = mean + half;
    }
    free(a);
    free(x);
}

static hs_status plot_point(const char *dir, const char *job, const size_t *m, size_t n,
                            const char *what, const char *path, hs_error *err)
{
    const bool slab = strcmp(job, "slab") == 0;
    static const char *const subs_slab[2] = {"Hydro", "SGL"}, *const subs_run[1] = {"reduce"};
    const char *const *subs = slab ? subs_slab : subs_run;
    const size_t n_subs = slab ? 2 : 1;
    char first[HS_PATH_MAX + 64];
    snprintf(first, sizeof first, "%s/members/%05zu/out/%s/histogram.csv", dir, m[0], subs[0]);
    double T_first, w;
    if (!histogram_grid(first, &T_first, &w))
        return hs_fail(err, HS_ERUN, "%s: unreadable", first);
    envelope *e = malloc(n_subs * sizeof *e);
    if (!e)
        return hs_fail(err, HS_ERUN, "out of memory");
    hs_plot_series s[6];
    char label[6][96];
    const int colour[2] = {HS_PLOT_BLUE, HS_PLOT_RED};
    size_t n_s = 0;
    for (size_t q = 0; q < n_subs; ++q) {
        histogram_envelope(dir, m, n, subs[q], T_first, w, &e[q]);
        snprintf(label[n_s], sizeof label[n_s], "%s, mean of %zu", subs[q], e[q].n);
        s[n_s] = (hs_plot_series){e[q].n_bins, e[q].T, e[q].mean, colour[q], 1, label[n_s], 0};
        ++n_s;
        snprintf(label[n_s], sizeof label[n_s], "%s, 95%% CI of the mean", subs[q]);
        s[n_s] = (hs_plot_series){e[q].n_bins, e[q].T, e[q].lo, colour[q], 2, label[n_s], 0};
        ++n_s;
        s[n_s] = (hs_plot_series){e[q].n_bins, e[q].T, e[q].hi, colour[q], 2, NULL, 0};
        ++n_s;
    }
    char title[256];
    snprintf(title, sizeof title, "shocked HNS at the shock's arrival, %s", what);
    const hs_plot_axes axes = {"temperature (K)", "area per kelvin (um^2/K)", title, 0, 1, 0};
    const hs_status st = hs_plot_lines(path, &axes, s, n_s, err);
    free(e);
    return st;
}

/* Headline metrics for the metric-against-key plots. */
static const char *const headline_slab[] = {"potency_ratio", "hydro_potency_K_m2",
                                            "sgl_potency_K_m2", NULL};
static const char *const headline_run[] = {"potency_K_m2", "hot_area_m2", NULL};
static const char *const headline_collapse[] = {"sgl_slope", "hydro_slope", NULL};

hs_status hs_ensemble_figures(const char *dir, size_t *written, hs_error *err)
{
    *written = 0;
    if (!hs_plot_available())
        return HS_OK;
    char path[HS_PATH_MAX + 64];
    snprintf(path, sizeof path, "%s/ensemble.json", dir);
    cJSON *agg = hs_read_json(path);
    snprintf(path, sizeof path, "%s/plan.json", dir);
    cJSON *plan = hs_read_json(path);
    if (!agg || !plan) {
        cJSON_Delete(agg);
        cJSON_Delete(plan);
        return hs_fail(err, HS_ERUN, "%s: the aggregate or the plan is unreadable", dir);
    }
    const char *job = cJSON_GetStringValue(cJSON_GetObjectItem(plan, "job"));
    const cJSON *members = cJSON_GetObjectItem(plan, "members");
    const size_t n = (size_t)cJSON_GetArraySize(members);
    const cJSON *points = cJSON_GetObjectItem(agg, "points");
    const size_t n_points = (size_t)cJSON_GetArraySize(points);
    size_t *m = malloc((n ? n : 1) * sizeof *m);
    cJSON **rec = calloc(n ? n : 1, sizeof *rec); /* the finished members' records */
    hs_status st = m && rec ? HS_OK : hs_fail(err, HS_ERUN, "out of memory");
    for (size_t k = 0; st == HS_OK && k < n; ++k) {
        snprintf(path, sizeof path, "%s/members/%05zu/member.json", dir, k);
        rec[k] = hs_read_json(path);
        const char *status = cJSON_GetStringValue(cJSON_GetObjectItem(rec[k], "status"));
        if (!status || strcmp(status, "ok") != 0) {
            cJSON_Delete(rec[k]);
            rec[k] = NULL;
        }
    }
    /* 1. histograms with their envelope, per point (the first 32) */
    if (st == HS_OK && job && strcmp(job, "collapse") != 0) {
        if (n_points > 1) {
            snprintf(path, sizeof path, "%s/figures", dir);
            if (mkdir(path, 0777) != 0 && errno != EEXIST)
                st = hs_fail(err, HS_ERUN, "%s: cannot create folder: %s", path, strerror(errno));
        }
        for (size_t p = 0; st == HS_OK && p < n_points && p < 32; ++p) {
            size_t k = 0;
            for (size_t q = 0; q < n; ++q) {
                const cJSON *row = cJSON_GetArrayItem(members, (int)q);
                if (rec[q] && (size_t)cJSON_GetNumberValue(cJSON_GetObjectItem(row, "point")) == p)
                    m[k++] = q;
            }
            if (k == 0)
                continue;
            char what[160] = "";
            size_t used = 0;
            const cJSON *v;
            cJSON_ArrayForEach(v, cJSON_GetObjectItem(cJSON_GetArrayItem(points, (int)p), "values"))
                used += (size_t)snprintf(what + used, used < sizeof what ? sizeof what - used : 0,
                                         "%s%s = %s", used ? ", " : "", v->string, v->valuestring);
            if (!used)
                snprintf(what, sizeof what, "%zu seeds", k);
            if (n_points > 1)
                snprintf(path, sizeof path, "%s/figures/histograms-ci-%05zu.png", dir, p);
            else
                snprintf(path, sizeof path, "%s/histograms-ci.png", dir);
            if ((st = plot_point(dir, job, m, k, what, path, err)) == HS_OK)
                ++*written;
        }
    }
    /* 2. each headline metric against each numeric varied key */
    const char *const *headline = !job                       ? NULL
                                  : strcmp(job, "slab") == 0 ? headline_slab
                                  : strcmp(job, "run") == 0  ? headline_run
                                                             : headline_collapse;
    const cJSON *key;
    cJSON_ArrayForEach(key, cJSON_GetObjectItem(plan, "varied"))
    {
        if (st != HS_OK || !headline)
            break;
        double *x = malloc((n ? n : 1) * sizeof *x), *y = malloc((n ? n : 1) * sizeof *y);
        for (size_t h = 0; x && y && st == HS_OK && headline[h]; ++h) {
            size_t k = 0;
            for (size_t q = 0; q < n; ++q) {
                if (!rec[q])
                    continue;
                const cJSON *v = cJSON_GetObjectItem(
                    cJSON_GetObjectItem(cJSON_GetArrayItem(members, (int)q), "values"),
                    key->valuestring);
                char *end;
                const double xv = v ? strtod(v->valuestring, &end) : NAN;
                if (!v || end == v->valuestring)
                    continue;
                const cJSON *mv =
                    cJSON_GetObjectItem(cJSON_GetObjectItem(rec[q], "metrics"), headline[h]);
                if (cJSON_IsNumber(mv)) {
                    x[k] = xv;
                    y[k++] = mv->valuedouble;
                }
            }
            if (k < 2)
                continue;
            snprintf(path, sizeof path, "%s/figures", dir);
            mkdir(path, 0777);
            snprintf(path, sizeof path, "%s/figures/%s-vs-%s.png", dir, headline[h],
                     key->valuestring);
            char title[200];
            snprintf(title, sizeof title, "%s against %s, %zu members", headline[h],
                     key->valuestring, k);
            /* the axis in the unit the plan wrote its values in */
            char x_label[128], unit[32] = "";
            const cJSON *v0 = cJSON_GetObjectItem(
                cJSON_GetObjectItem(cJSON_GetArrayItem(members, 0), "values"), key->valuestring);
            char *end;
            if (v0) {
                strtod(v0->valuestring, &end);
                sscanf(end, " %31s", unit);
            }
            snprintf(x_label, sizeof x_label, "%s%s%s%s", key->valuestring, unit[0] ? " (" : "",
                     unit, unit[0] ? ")" : "");
            const hs_plot_axes axes = {x_label, headline[h], title, 0, 0, 0};
            const hs_plot_series s = {k, x, y, HS_PLOT_BLACK, 1, "one member", 4};
            if ((st = hs_plot_lines(path, &axes, &s, 1, err)) == HS_OK)
                ++*written;
        }
        free(x);
        free(y);
    }
    for (size_t k = 0; rec && k < n; ++k)
        cJSON_Delete(rec[k]);
    free(rec);
    free(m);
    cJSON_Delete(agg);
    cJSON_Delete(plan);
    return st;
}
