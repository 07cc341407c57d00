/* Tabulated distributions: the CSV of d_<unit>,cdf or d_<unit>,density
 * behind a fixed [distribution] file, then the table's CDF and inverse. */
#include <stdio.h>

#include "fuzz_common.h"
#include "hotspot/distribution.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_init();
    const char *csv = fuzz_file(data, size, ".csv");
    if (!csv)
        return 0;
    char ini[80], text[160];
    snprintf(ini, sizeof ini, "%s.ini", csv);
    snprintf(text, sizeof text, "[distribution]\ntype = tabulated\nfile = %s\n", csv);
    FILE *f = fopen(ini, "w");
    if (!f)
        return 0;
    fputs(text, f);
    fclose(f);
    hs_distribution d;
    hs_error err;
    if (hs_dist_load(&d, ini, &err) == HS_OK) {
        for (int k = 0; k <= 8; ++k)
            (void)hs_dist_cdf(&d, hs_dist_quantile(&d, k / 8.0));
        hs_dist_free(&d);
    }
    hs_error ignored;
    hs_gsl_error_take(&ignored, "fuzz");
    return 0;
}
