/* Distribution files (every type, truncation, nested mixtures through the
 * shipped parts) and, when one loads, its CDF, quantiles and sampling. */
#include <math.h>

#include "fuzz_common.h"
#include "hotspot/distribution.h"
#include "hotspot/rng.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_init();
    const char *path = fuzz_file(data, size, ".dist.ini");
    if (!path)
        return 0;
    hs_distribution d;
    hs_error err;
    if (hs_dist_load(&d, path, &err) == HS_OK) {
        gsl_rng *rng = hs_rng_new(1);
        for (int k = 0; k <= 8; ++k) {
            const double x = hs_dist_quantile(&d, k / 8.0);
            (void)hs_dist_cdf(&d, x);
        }
        for (int k = 0; rng && k < 16; ++k)
            (void)hs_dist_sample(&d, rng);
        gsl_rng_free(rng);
        hs_dist_free(&d);
    }
    hs_error ignored;
    hs_gsl_error_take(&ignored, "fuzz");
    return 0;
}
