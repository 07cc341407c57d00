/* Two reduced runs compared (Hydro against SGL, the paper's Fig. 7):
 * compare.json and the PNG figures (DESIGN §9). */
#ifndef HOTSPOT_COMPARE_H
#define HOTSPOT_COMPARE_H

#include "hotspot/reduce_run.h"

typedef struct {
    double potency_ratio, excess_potency_ratio, hot_area_ratio; /* b / a */
    double bulk_T_difference;                                    /* b - a, K */
    double wasserstein;                                          /* K */
    size_t n_bands;
    double band_area_difference[HS_MAX_BANDS]; /* b - a, m^2 */
} hs_comparison;

void hs_compare(const hs_reduced_run *a, const hs_reduced_run *b, hs_comparison *c);
cJSON *hs_compare_json(const hs_reduced_run *a, const char *label_a, const hs_reduced_run *b,
                       const char *label_b, const hs_comparison *c, const hs_reduce_options *o);
/* DIR/compare.json, histograms.png (linear), histograms-log.png,
 * temperature-maps.png (side by side, pore outlines), hotspot-sizes.png
 * and histograms-maps.png (the paper's Fig. 7: the log histograms with
 * the maps as insets), all or nothing. Each figure's title names the
 * models, cell, times and seed. */
hs_status hs_compare_write(const hs_reduced_run *a, const char *label_a, const hs_reduced_run *b,
                           const char *label_b, const hs_comparison *c,
                           const hs_reduce_options *o, const char *dir, hs_error *err);

#endif
