/* Two reduced runs compared (DESIGN §9, the paper's Fig. 7): each run's
 * metrics, the band-area differences, the potency ratio and the
 * 1-Wasserstein distance between the histograms; compare.json and the
 * figures, all or nothing. */
#include "hotspot/compare.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hotspot/io/outputs.h"
#include "hotspot/io/plot.h"

void hs_compare(const hs_reduced_run *a, const hs_reduced_run *b, hs_comparison *c)
{
    memset(c, 0, sizeof *c);
    c->potency_ratio = b->metrics.potency / a->metrics.potency;
    c->excess_potency_ratio = b->metrics.excess_potency / a->metrics.excess_potency;
    c->hot_area_ratio = b->metrics.hot_area / a->metrics.hot_area;
    c->wasserstein = hs_histogram_wasserstein1(&a->hist, &b->hist);
    c->bulk_T_difference = b->metrics.bulk_T - a->metrics.bulk_T;
    c->n_bands = a->metrics.n_bands;
    for (size_t k = 0; k < c->n_bands; ++k)
        c->band_area_difference[k] = b->metrics.band[k].area - a->metrics.band[k].area;
}

static void number(cJSON *o, const char *key, double v)
{
    if (isfinite(v))
        cJSON_AddNumberToObject(o, key, v);
    else
        cJSON_AddNullToObject(o, key);
}

cJSON *hs_compare_json(const hs_reduced_run *a, const char *label_a, const hs_reduced_run *b,
                       const char *label_b, const hs_comparison *c, const hs_reduce_options *o)
{
    cJSON *j = cJSON_CreateObject();
    cJSON *runs = cJSON_AddObjectToObject(j, "runs");
    cJSON_AddItemToObject(runs, label_a, hs_reduced_run_json(a, o));
    cJSON_AddItemToObject(runs, label_b, hs_reduced_run_json(b, o));
    cJSON_AddStringToObject(j, "a", label_a);
    cJSON_AddStringToObject(j, "b", label_b);
    number(j, "potency_ratio", c->potency_ratio);
    number(j, "excess_potency_ratio", c->excess_potency_ratio);
    number(j, "hot_area_ratio", c->hot_area_ratio);
    number(j, "bulk_temperature_difference_K", c->bulk_T_difference);
    number(j, "wasserstein1_K", c->wasserstein);
    cJSON *bands = cJSON_AddArrayToObject(j, "band_area_difference");
    for (size_t k = 0; k < c->n_bands; ++k) {
        cJSON *e = cJSON_CreateObject();
        number(e, "lo_K", a->metrics.band[k].lo);
        number(e, "hi_K", a->metrics.band[k].hi);
        number(e, "b_minus_a_m2", c->band_area_difference[k]);
        number(e, "a_m2", a->metrics.band[k].area);
        number(e, "b_m2", b->metrics.band[k].area);
        cJSON_AddItemToArray(bands, e);
    }
    return j;
}

/* The histogram as a step line: area per bin (um^2) against T. */
static size_t step_line(const hs_histogram *h, double *x, double *y)
{
    size_t n = 0;
    for (size_t k = 0; k < h->n; ++k) {
        x[n] = h->T_lo[k], y[n++] = 1e12 * h->area[k];
        x[n] = h->T_hi[k], y[n++] = 1e12 * h->area[k];
    }
    return n;
}

static hs_status histograms(const char *path, const hs_reduced_run *a, const char *la,
                            const hs_reduced_run *b, const char *lb, int log_y, hs_error *err)
{
    double *xa = malloc(2 * (a->hist.n + 1) * sizeof *xa), *ya = malloc(2 * (a->hist.n + 1) * sizeof *ya);
    double *xb = malloc(2 * (b->hist.n + 1) * sizeof *xb), *yb = malloc(2 * (b->hist.n + 1) * sizeof *yb);
    hs_status st = HS_OK;
    if (!xa || !ya || !xb || !yb)
        st = hs_fail(err, HS_ERUN, "%s: out of memory", path);
    if (st == HS_OK) {
        const hs_plot_series s[2] = {{step_line(&a->hist, xa, ya), xa, ya, HS_PLOT_RED, 1, la, 0},
                                     {step_line(&b->hist, xb, yb), xb, yb, HS_PLOT_BLUE, 1, lb, 0}};
        char title[160];
        snprintf(title, sizeof title, "shocked HNS, %.1f K bins (%s axis)", a->hist.bin_width,
                 log_y ? "log" : "linear");
        const hs_plot_axes axes = {"temperature (K)", "area per bin (#gmm#u2#d)", title, 0, log_y, 0};
        st = hs_plot_lines(path, &axes, s, 2, err);
    }
    free(xa), free(ya), free(xb), free(yb);
    return st;
}

static hs_status sizes(const char *path, const hs_reduced_run *a, const char *la,
                       const hs_reduced_run *b, const char *lb, hs_error *err)
{
    double xa[HS_HOTSPOT_SIZE_BINS], ya[HS_HOTSPOT_SIZE_BINS], xb[HS_HOTSPOT_SIZE_BINS],
        yb[HS_HOTSPOT_SIZE_BINS];
    for (size_t k = 0; k < HS_HOTSPOT_SIZE_BINS; ++k) {
        xa[k] = xb[k] = 1e9 * sqrt(a->spots.size_lo[k] * a->spots.size_hi[k]);
        ya[k] = (double)a->spots.size_count[k];
        yb[k] = (double)b->spots.size_count[k];
    }
    const hs_plot_series s[2] = {{HS_HOTSPOT_SIZE_BINS, xa, ya, HS_PLOT_RED, 1, la, 0},
                                 {HS_HOTSPOT_SIZE_BINS, xb, yb, HS_PLOT_BLUE, 1, lb, 0}};
    const hs_plot_axes axes = {"hot-spot equivalent diameter (nm)", "hot spots per bin",
                               "hot-spot sizes (10 bins per decade)", 1, 0, 0};
    return hs_plot_lines(path, &axes, s, 2, err);
}

hs_status hs_compare_write(const hs_reduced_run *a, const char *la, const hs_reduced_run *b,
                           const char *lb, const hs_comparison *c, const hs_reduce_options *o,
                           const char *dir, hs_error *err)
{
    if (mkdir(dir, 0777) != 0 && errno != EEXIST)
        return hs_fail(err, HS_ERUN, "%s: cannot create folder: %s", dir, strerror(errno));
    hs_outputs out;
    hs_outputs_init(&out);
    char p[5][HS_PATH_MAX];
    const char *names[5] = {"compare.json", "histograms.png", "histograms-log.png",
                            "temperature-maps.png", "hotspot-sizes.png"};
    const char *tmp[5];
    for (int k = 0; k < 5; ++k) {
        snprintf(p[k], sizeof p[k], "%s/%s", dir, names[k]);
        tmp[k] = hs_outputs_add(&out, p[k]);
    }
    cJSON *j = hs_compare_json(a, la, b, lb, c, o);
    hs_status st = j ? hs_write_json(tmp[0], j, err) : hs_fail(err, HS_ERUN, "out of memory");
    cJSON_Delete(j);
    if (st == HS_OK)
        st = histograms(tmp[1], a, la, b, lb, 0, err);
    if (st == HS_OK)
        st = histograms(tmp[2], a, la, b, lb, 1, err);
    if (st == HS_OK) {
        /* each map's title: its model, cell, time and packing */
        char title[2][160];
        const hs_reduced_run *r[2] = {a, b};
        const char *lab[2] = {la, lb};
        for (int q = 0; q < 2; ++q) {
            char seed[32] = "";
            if (r[q]->snap.config)
                hs_config_text_value(r[q]->snap.config, "pores", "seed", seed, sizeof seed);
            snprintf(title[q], sizeof title[q], "%s, %.3g nm, %.3g ns%s%s", lab[q],
                     1e9 * r[q]->view.dx, 1e9 * r[q]->snap.time, seed[0] ? ", seed " : "", seed);
        }
        const hs_plot_map maps[2] = {{a->view.temperature, a->view.void_fraction, title[0]},
                                     {b->view.temperature, b->view.void_fraction, title[1]}};
        const double t_lo = fmin(a->metrics.bulk_T, b->metrics.bulk_T) - 150.0;
        st = hs_plot_maps(tmp[3], a->view.nx, a->view.ny, a->view.dx, maps, 2,
                          isfinite(t_lo) ? fmax(t_lo, 0.0) : 250.0,
                          fmax(a->metrics.bulk_T, b->metrics.bulk_T) + 600.0, err);
    }
    if (st == HS_OK)
        st = sizes(tmp[4], a, la, b, lb, err);
    if (st == HS_OK)
        st = hs_outputs_commit(&out, err);
    else
        hs_outputs_abort(&out);
    return st;
}
