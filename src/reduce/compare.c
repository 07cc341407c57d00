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

/* What the figures' titles say of the runs: each one's model, cell, heat
 * conduction where it is on, time and packing seed ("Hydro, 40 nm, k 0.25
 * W/(m K), 7.35 ns, seed 1") and both together ("Hydro vs SGL, 40 nm, k
 * 0.25 W/(m K), 7.35 / 7.30 ns, seed 1"; a value the two share once), the
 * times to the same decimals. */
typedef struct {
    char one[2][200], both[400];
} run_names;

static void name_runs(const hs_reduced_run *a, const char *la, const hs_reduced_run *b,
                      const char *lb, run_names *n)
{
    const hs_reduced_run *r[2] = {a, b};
    const char *label[2] = {la, lb};
    const double t_max = 1e9 * fmax(a->snap.time, b->snap.time);
    /* three significant digits on the later time */
    const int decimals = t_max > 0.0 ? (int)fmin(fmax(2.0 - floor(log10(t_max)), 0.0), 6.0) : 2;
    char seed[2][32], cell[2][32], time[2][32], k[2][48];
    for (int q = 0; q < 2; ++q) {
        seed[q][0] = k[q][0] = '\0';
        if (r[q]->snap.config) {
            hs_config_text_value(r[q]->snap.config, "pores", "seed", seed[q], sizeof seed[q]);
            hs_config_text_value(r[q]->snap.config, "material", "conductivity", k[q], sizeof k[q]);
        }
        snprintf(cell[q], sizeof cell[q], "%.3g", 1e9 * r[q]->view.dx);
        snprintf(time[q], sizeof time[q], "%.*f", decimals, 1e9 * r[q]->snap.time);
        snprintf(n->one[q], sizeof n->one[q], "%s, %s nm%s%s, %s ns%s%s", label[q], cell[q],
                 k[q][0] ? ", k " : "", k[q], time[q], seed[q][0] ? ", seed " : "", seed[q]);
    }
    char cells[160], seeds[80];
    if (strcmp(cell[0], cell[1]) == 0)
        snprintf(cells, sizeof cells, "%s nm", cell[0]);
    else
        snprintf(cells, sizeof cells, "%s / %s nm", cell[0], cell[1]);
    /* conduction where it is on (both adiabatic: nothing said) */
    if (strcmp(k[0], k[1]) != 0)
        snprintf(cells + strlen(cells), sizeof cells - strlen(cells), ", k %s / %s",
                 k[0][0] ? k[0] : "0", k[1][0] ? k[1] : "0");
    else if (k[0][0])
        snprintf(cells + strlen(cells), sizeof cells - strlen(cells), ", k %s", k[0]);
    if (strcmp(seed[0], seed[1]) == 0)
        snprintf(seeds, sizeof seeds, "%s%s", seed[0][0] ? ", seed " : "", seed[0]);
    else
        snprintf(seeds, sizeof seeds, ", seed %s / %s", seed[0][0] ? seed[0] : "-",
                 seed[1][0] ? seed[1] : "-");
    snprintf(n->both, sizeof n->both, "%s vs %s, %s, %s / %s ns%s", la, lb, cells, time[0], time[1],
             seeds);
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

/* The two histograms overlaid (log_y: on a log area axis, where an empty
 * bin breaks the line); with maps, the paper's Fig. 7: the temperature
 * maps as insets. */
static hs_status histograms(const char *path, const hs_reduced_run *a, const char *la,
                            const hs_reduced_run *b, const char *lb, const run_names *names,
                            int log_y, const hs_plot_map_set *maps, hs_error *err)
{
    double *xa = malloc(2 * (a->hist.n + 1) * sizeof *xa), *ya = malloc(2 * (a->hist.n + 1) * sizeof *ya);
    double *xb = malloc(2 * (b->hist.n + 1) * sizeof *xb), *yb = malloc(2 * (b->hist.n + 1) * sizeof *yb);
    hs_status st = HS_OK;
    if (!xa || !ya || !xb || !yb)
        st = hs_fail(err, HS_ERUN, "%s: out of memory", path);
    if (st == HS_OK) {
        const hs_plot_series s[2] = {{step_line(&a->hist, xa, ya), xa, ya, HS_PLOT_RED, 1, la, 0},
                                     {step_line(&b->hist, xb, yb), xb, yb, HS_PLOT_BLUE, 1, lb, 0}};
        char title[600];
        snprintf(title, sizeof title, "shocked HNS temperatures, %.1f K bins, %s area axis%s\n%s",
                 a->hist.bin_width, log_y ? "log" : "linear",
                 maps ? "; maps at the same times" : "", names->both);
        const hs_plot_axes axes = {"temperature (K)", "area per bin (#gmm#u2#d)", title, 0, log_y, 0};
        st = maps ? hs_plot_lines_with_maps(path, &axes, s, 2, maps, err)
                  : hs_plot_lines(path, &axes, s, 2, err);
    }
    free(xa), free(ya), free(xb), free(yb);
    return st;
}

static hs_status sizes(const char *path, const hs_reduced_run *a, const char *la,
                       const hs_reduced_run *b, const char *lb, const run_names *names,
                       hs_error *err)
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
    char title[500];
    snprintf(title, sizeof title, "hot-spot sizes (10 bins per decade)\n%s", names->both);
    const hs_plot_axes axes = {"hot-spot equivalent diameter (nm)", "hot spots per bin", title, 1,
                               0, 0};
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
    enum { N_OUT = 6 };
    char p[N_OUT][HS_PATH_MAX];
    const char *names[N_OUT] = {"compare.json",         "histograms.png",    "histograms-log.png",
                                "temperature-maps.png", "hotspot-sizes.png", "histograms-maps.png"};
    const char *tmp[N_OUT];
    for (int k = 0; k < N_OUT; ++k) {
        snprintf(p[k], sizeof p[k], "%s/%s", dir, names[k]);
        tmp[k] = hs_outputs_add(&out, p[k]);
    }
    cJSON *j = hs_compare_json(a, la, b, lb, c, o);
    hs_status st = j ? hs_write_json(tmp[0], j, err) : hs_fail(err, HS_ERUN, "out of memory");
    cJSON_Delete(j);
    run_names rn;
    name_runs(a, la, b, lb, &rn);
    if (st == HS_OK)
        st = histograms(tmp[1], a, la, b, lb, &rn, 0, NULL, err);
    if (st == HS_OK)
        st = histograms(tmp[2], a, la, b, lb, &rn, 1, NULL, err);
    /* the maps: each titled with its model, cell, time and packing; one
     * scale. They show the solver's field: the sub-grid model's hot spots
     * have no place inside their cells, and the cells it took their
     * material from would show as void */
    const hs_plot_map maps[2] = {{a->snap.temperature, a->snap.void_fraction, rn.one[0]},
                                 {b->snap.temperature, b->snap.void_fraction, rn.one[1]}};
    const double t_lo = fmin(a->metrics.bulk_T, b->metrics.bulk_T) - 150.0;
    const double T_lo = isfinite(t_lo) ? fmax(t_lo, 0.0) : 250.0;
    const double T_hi = fmax(a->metrics.bulk_T, b->metrics.bulk_T) + 600.0;
    if (st == HS_OK)
        st = hs_plot_maps(tmp[3], a->view.nx, a->view.ny, a->view.dx, maps, 2, T_lo, T_hi, err);
    if (st == HS_OK)
        st = sizes(tmp[4], a, la, b, lb, &rn, err);
    if (st == HS_OK) { /* the insets keyed by the models' names */
        const hs_plot_map keyed[2] = {{a->snap.temperature, a->snap.void_fraction, la},
                                      {b->snap.temperature, b->snap.void_fraction, lb}};
        const hs_plot_map_set set = {a->view.nx, a->view.ny, a->view.dx, keyed, 2, T_lo, T_hi};
        st = histograms(tmp[5], a, la, b, lb, &rn, 1, &set, err);
    }
    if (st == HS_OK)
        st = hs_outputs_commit(&out, err);
    else
        hs_outputs_abort(&out);
    return st;
}
