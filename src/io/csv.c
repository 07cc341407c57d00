/* CSV reports of the microstructure: SI values, unit in every header. */
#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "hotspot/io/micro_io.h"

hs_status hs_micro_write_pores_csv(const char *path, const hs_micro *m, hs_error *err)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return hs_fail(err, HS_ERUN, "%s: cannot write: %s", path, strerror(errno));
    fprintf(f, "x_m,y_m,d_m,nearest_gap_m\n");
    for (size_t k = 0; k < m->n; ++k)
        fprintf(f, "%.17g,%.17g,%.17g,%.17g\n", m->pores[k].x, m->pores[k].y, 2.0 * m->pores[k].r,
                m->nearest_gap ? m->nearest_gap[k] : 0.0);
    const bool failed = ferror(f) != 0;
    if (fclose(f) != 0 || failed)
        return hs_fail(err, HS_ERUN, "%s: write failed: %s", path, strerror(errno));
    return HS_OK;
}

hs_status hs_micro_write_sizes_csv(const char *path, const hs_micro *m, hs_error *err)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return hs_fail(err, HS_ERUN, "%s: cannot write: %s", path, strerror(errno));
    fprintf(f, "d_lo_m,d_hi_m,count,expected\n");
    for (size_t b = 0; b < m->stats.n_bins; ++b)
        fprintf(f, "%.9g,%.9g,%.0f,%.6g\n", m->stats.bin_lo[b], m->stats.bin_hi[b],
                m->stats.count[b], m->stats.expected[b]);
    const bool failed = ferror(f) != 0;
    if (fclose(f) != 0 || failed)
        return hs_fail(err, HS_ERUN, "%s: write failed: %s", path, strerror(errno));
    return HS_OK;
}
