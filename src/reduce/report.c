/* Reduction reports (DESIGN §10): histogram.csv, hotspots.csv and
 * metrics.json. SI values with the unit in every name; non-finite numbers
 * are written as JSON null. The caller writes to a temporary name and
 * renames (hotspot/io/outputs.h). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/reduce.h"

static hs_status close_checked(FILE *f, const char *path, hs_error *err)
{
    const bool bad = ferror(f) != 0;
    if (fclose(f) != 0 || bad)
        return hs_fail(err, HS_ERUN, "%s: write failed: %s", path, strerror(errno));
    return HS_OK;
}

hs_status hs_write_histogram_csv(const char *path, const hs_histogram *h, hs_error *err)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return hs_fail(err, HS_ERUN, "%s: cannot write: %s", path, strerror(errno));
    fprintf(f, "T_lo_K,T_hi_K,area_m2,mass_kg%s\n", h->area_subgrid ? ",area_subgrid_m2" : "");
    for (size_t k = 0; k < h->n; ++k) {
        fprintf(f, "%.17g,%.17g,%.17g,%.17g", h->T_lo[k], h->T_hi[k], h->area[k], h->mass[k]);
        if (h->area_subgrid)
            fprintf(f, ",%.17g", h->area_subgrid[k]);
        fputc('\n', f);
    }
    return close_checked(f, path, err);
}

hs_status hs_write_hotspots_csv(const char *path, const hs_hotspots *h, hs_error *err)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return hs_fail(err, HS_ERUN, "%s: cannot write: %s", path, strerror(errno));
    fprintf(f, "id,area_m2,cells,mean_T_K,peak_T_K,potency_K_m2,centroid_x_m,centroid_y_m,"
               "diameter_m,subgrid\n");
    for (size_t k = 0; k < h->n; ++k) {
        const hs_hotspot *p = &h->spot[k];
        fprintf(f, "%zu,%.17g,%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n", k, p->area, p->cells,
                p->mean_T, p->peak_T, p->potency, p->x, p->y, p->diameter, p->subgrid ? 1 : 0);
    }
    return close_checked(f, path, err);
}

/* Add a number, or null when it is not finite (JSON has no inf or NaN). */
static bool add_number(cJSON *o, const char *key, double v)
{
    return (isfinite(v) ? cJSON_AddNumberToObject(o, key, v) : cJSON_AddNullToObject(o, key)) !=
           NULL;
}

/* Add item to o under key; item is freed if that fails. */
static bool add_item(cJSON *o, const char *key, cJSON *item)
{
    if (item && cJSON_AddItemToObject(o, key, item))
        return true;
    cJSON_Delete(item);
    return false;
}

static cJSON *bands_of(const hs_band *bands_in, size_t n, bool excess)
{
    cJSON *bands = cJSON_CreateArray();
    for (size_t b = 0; bands && b < n; ++b) {
        cJSON *band = cJSON_CreateObject();
        bool ok = band && add_number(band, "lo_K", bands_in[b].lo) &&
                  add_number(band, "hi_K", bands_in[b].hi) &&
                  add_number(band, "area_m2", bands_in[b].area) &&
                  add_number(band, "potency_K_m2", bands_in[b].potency);
        if (ok && excess)
            ok = add_number(band, "over_bulk_lo_K", HS_EXCESS_BAND_K[b]) &&
                 add_number(band, "over_bulk_hi_K", HS_EXCESS_BAND_K[b + 1]);
        if (!ok || !cJSON_AddItemToArray(bands, band)) {
            cJSON_Delete(band);
            cJSON_Delete(bands);
            return NULL;
        }
    }
    return bands;
}

static cJSON *bands_json(const hs_metrics *m)
{
    return bands_of(m->band, m->n_bands, false);
}

static cJSON *excess_bands_json(const hs_metrics *m)
{
    return bands_of(m->excess_band, HS_EXCESS_BANDS, true);
}

static cJSON *hotspots_json(const hs_hotspots *h)
{
    double count[HS_HOTSPOT_SIZE_BINS];
    for (size_t b = 0; b < HS_HOTSPOT_SIZE_BINS; ++b)
        count[b] = (double)h->size_count[b];
    cJSON *o = cJSON_CreateObject(), *dist = cJSON_CreateObject();
    const bool ok = o && dist && add_number(o, "count", (double)h->n) &&
                    add_item(dist, "diameter_lo_m",
                             cJSON_CreateDoubleArray(h->size_lo, HS_HOTSPOT_SIZE_BINS)) &&
                    add_item(dist, "diameter_hi_m",
                             cJSON_CreateDoubleArray(h->size_hi, HS_HOTSPOT_SIZE_BINS)) &&
                    add_item(dist, "count", cJSON_CreateDoubleArray(count, HS_HOTSPOT_SIZE_BINS)) &&
                    add_number(dist, "smaller", (double)h->n_smaller) &&
                    add_number(dist, "larger", (double)h->n_larger);
    if (!ok) {
        cJSON_Delete(o);
        cJSON_Delete(dist);
        return NULL;
    }
    if (!add_item(o, "size_distribution", dist) ||
        !add_number(o, "largest_area_m2", h->n ? h->spot[0].area : 0.0)) {
        cJSON_Delete(o);
        return NULL;
    }
    return o;
}

/* The area-weighted quantiles: {"p": [...], "T_K": [...]}. */
static cJSON *quantiles_json(const hs_metrics *m)
{
    cJSON *o = cJSON_CreateObject();
    if (!o || !add_item(o, "p", cJSON_CreateDoubleArray(HS_QUANTILE_P, HS_QUANTILES)) ||
        !add_item(o, "T_K", cJSON_CreateDoubleArray(m->quantile_T, HS_QUANTILES))) {
        cJSON_Delete(o);
        return NULL;
    }
    return o;
}

/* Hot area and potency at the threshold -/+ HS_THRESHOLD_DELTA. */
static cJSON *threshold_json(const hs_metrics *m)
{
    cJSON *o = cJSON_CreateObject();
    const bool ok = o && add_number(o, "delta_K", HS_THRESHOLD_DELTA) &&
                    add_number(o, "hot_area_minus_m2", m->at_minus.hot_area) &&
                    add_number(o, "hot_area_plus_m2", m->at_plus.hot_area) &&
                    add_number(o, "potency_minus_K_m2", m->at_minus.potency) &&
                    add_number(o, "potency_plus_K_m2", m->at_plus.potency);
    if (!ok) {
        cJSON_Delete(o);
        return NULL;
    }
    return o;
}

cJSON *hs_metrics_json(const hs_metrics *m, const hs_hotspots *spots, const hs_reduce_options *o)
{
    cJSON *root = cJSON_CreateObject(), *heat = cJSON_CreateObject();
    bool ok = root && heat;
    if (ok && o)
        ok = add_number(root, "bin_width_K", o->bin_width) &&
             add_number(root, "threshold_offset_K", o->threshold_offset);
    ok = ok && add_number(root, "bulk_temperature_K", m->bulk_T) &&
         add_number(root, "bulk_temperature_peak_bin_K", m->bulk_T_bin) &&
         add_number(root, "bulk_bandwidth_K", m->bulk_bandwidth) &&
         add_number(root, "threshold_K", m->threshold) &&
         add_item(root, "threshold_sensitivity", threshold_json(m)) &&
         add_number(root, "hot_area_m2", m->hot_area) &&
         add_number(root, "potency_K_m2", m->potency) &&
         add_number(root, "excess_potency_K_m2", m->excess_potency) &&
         add_number(root, "shocked_area_m2", m->shocked_area) &&
         add_number(root, "shocked_mass_kg", m->shocked_mass) &&
         add_number(root, "mean_temperature_K", m->mean_T) &&
         add_item(root, "temperature_quantiles", quantiles_json(m)) &&
         add_item(root, "bands", bands_json(m)) &&
         add_item(root, "excess_bands", excess_bands_json(m)) &&
         add_number(heat, "plastic_J_per_m", m->heat_plastic) &&
         add_number(heat, "viscous_J_per_m", m->heat_viscous) &&
         add_number(heat, "plastic_fraction", m->plastic_fraction) &&
         add_number(heat, "viscous_fraction", m->viscous_fraction);
    if (!ok) {
        cJSON_Delete(heat);
        cJSON_Delete(root);
        return NULL;
    }
    if (!add_item(root, "excess_heat", heat) ||
        (spots && !add_item(root, "hotspots", hotspots_json(spots)))) {
        cJSON_Delete(root);
        return NULL;
    }
    return root;
}

cJSON *hs_part_json(const hs_metrics *m, size_t n_spots)
{
    cJSON *o = cJSON_CreateObject();
    const bool ok = o && add_number(o, "hot_area_m2", m->hot_area) &&
                    add_number(o, "potency_K_m2", m->potency) &&
                    add_number(o, "excess_potency_K_m2", m->excess_potency) &&
                    add_number(o, "shocked_area_m2", m->shocked_area) &&
                    add_item(o, "bands", bands_json(m)) &&
                    add_item(o, "excess_bands", excess_bands_json(m)) &&
                    add_number(o, "hotspot_count", (double)n_spots);
    if (!ok) {
        cJSON_Delete(o);
        return NULL;
    }
    return o;
}

hs_status hs_write_json(const char *path, const cJSON *json, hs_error *err)
{
    char *text = cJSON_Print(json);
    if (!text)
        return hs_fail(err, HS_ERUN, "%s: out of memory printing JSON", path);
    FILE *f = fopen(path, "w");
    if (!f) {
        cJSON_free(text);
        return hs_fail(err, HS_ERUN, "%s: cannot write: %s", path, strerror(errno));
    }
    fputs(text, f);
    fputc('\n', f);
    cJSON_free(text);
    return close_checked(f, path, err);
}

cJSON *hs_read_json(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *text = NULL;
    long n = -1;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 &&
        (text = malloc((size_t)n + 1)) && fread(text, 1, (size_t)n, f) == (size_t)n)
        text[n] = '\0';
    else {
        free(text);
        text = NULL;
    }
    fclose(f);
    cJSON *j = text ? cJSON_Parse(text) : NULL;
    free(text);
    return j;
}
