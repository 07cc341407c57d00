/* The map of a collapse ensemble (issue 16): a plan with job = collapse
 * that varies [scale] diameter and [impact] up (and, for convergence
 * evidence, [scale] cells_across) is the paper's Fig. 4 spread over ranks
 * (examples/map-fine.ini). Once every member has finished, their SGL rows
 * are the map's points, at the largest cells_across; the next smaller cells_across gives
 * the convergence pairs. The analysis and the outputs are study map's
 * (src/study/map.c); no wall time enters, so a resumed ensemble's map is
 * bitwise that of one run straight through. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/ensemble.h"
#include "hotspot/reduce.h"
#include "hotspot/study.h"

typedef struct {
    double cells;
    hs_map_point pt;
} map_member;

static bool varies(const cJSON *plan, const char *key)
{
    const cJSON *v;
    cJSON_ArrayForEach(v, cJSON_GetObjectItem(plan, "varied")) if (cJSON_IsString(v) &&
                                                                   strcmp(v->valuestring, key) ==
                                                                       0) return true;
    return false;
}

/* Member m's SGL row and scene, if it finished: 1; 0 if it did not, -1 if
 * it ran no SGL. */
static int read_member(const char *dir, size_t m, const cJSON *want_hash, map_member *out)
{
    char path[HS_PATH_MAX + 64];
    snprintf(path, sizeof path, "%s/members/%05zu/member.json", dir, m);
    cJSON *r = hs_read_json(path);
    const cJSON *st = cJSON_GetObjectItem(r, "status"), *h = cJSON_GetObjectItem(r, "hash");
    const bool ok = cJSON_IsString(st) && strcmp(st->valuestring, "ok") == 0 && cJSON_IsString(h) &&
                    cJSON_IsString(want_hash) &&
                    strcmp(h->valuestring, want_hash->valuestring) == 0;
    cJSON_Delete(r);
    if (!ok)
        return 0;
    hs_config c;
    hs_error err = {HS_OK, ""};
    snprintf(path, sizeof path, "%s/members/%05zu/config.ini", dir, m);
    if (hs_config_init(&c, &err) != HS_OK || hs_config_load(&c, path, &err) != HS_OK ||
        hs_config_validate(&c, &err) != HS_OK)
        return 0;
    snprintf(path, sizeof path, "%s/members/%05zu/out/slopes.csv", dir, m);
    FILE *f = fopen(path, "r");
    char line[512];
    int found = -1;
    if (f && fgets(line, sizeof line, f))
        while (found < 0 && fgets(line, sizeof line, f)) {
            double us, slope, half;
            int closed;
            long steps;
            if (strncmp(line, "sgl,", 4) == 0 && sscanf(line + 4, "%*f,%lf,%*f,%*f,%lf,%lf,%d,%ld",
                                                        &us, &slope, &half, &closed, &steps) == 5) {
                out->cells = c.scale.cells_across;
                out->pt = hs_map_point_of(c.material.rho0, c.scale.diameter, c.impact.up, us, slope,
                                          half, closed != 0, steps, NAN);
                found = 1;
            }
        }
    if (f)
        fclose(f);
    return found;
}

static int compare_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The distinct values of x[0..n) (exact), sorted, into v; their count. */
static size_t distinct(const double *x, size_t n, double *v, size_t max)
{
    size_t k = 0;
    for (size_t i = 0; i < n; ++i) {
        size_t q = 0;
        while (q < k && v[q] != x[i])
            ++q;
        if (q == k) {
            if (k == max)
                return max + 1;
            v[k++] = x[i];
        }
    }
    qsort(v, k, sizeof *v, compare_double);
    return k;
}

static size_t index_of(const double *v, size_t n, double x)
{
    for (size_t i = 0; i < n; ++i)
        if (v[i] == x)
            return i;
    return n;
}

hs_status hs_ensemble_map(const char *dir, bool *drawn, char *why, size_t why_size,
                          hs_map_result *res, hs_map_summary *sum, hs_error *err)
{
    *drawn = false;
    why[0] = '\0';
    char path[HS_PATH_MAX + 32];
    snprintf(path, sizeof path, "%s/plan.json", dir);
    cJSON *plan = hs_read_json(path);
    const cJSON *job = cJSON_GetObjectItem(plan, "job"),
                *members = cJSON_GetObjectItem(plan, "members");
    if (!cJSON_IsString(job) || strcmp(job->valuestring, "collapse") != 0 ||
        !varies(plan, "scale.diameter") || !varies(plan, "impact.up") || !cJSON_IsArray(members)) {
        cJSON_Delete(plan); /* not a map */
        return HS_OK;
    }
    const size_t n = (size_t)cJSON_GetArraySize(members);
    map_member *mm = calloc(n ? n : 1, sizeof *mm);
    double *x = malloc((n ? n : 1) * sizeof *x);
    hs_status st = mm && x ? HS_OK : hs_fail(err, HS_ERUN, "out of memory");
    size_t got = 0, no_sgl = 0;
    for (size_t m = 0; st == HS_OK && m < n; ++m) {
        const int r = read_member(
            dir, m, cJSON_GetObjectItem(cJSON_GetArrayItem(members, (int)m), "hash"), &mm[got]);
        got += r > 0;
        no_sgl += r < 0;
    }
    cJSON_Delete(plan);
    size_t n_cells = 0, n_d = 0, n_up = 0;
    double cells[8];
    if (st == HS_OK) {
        for (size_t i = 0; i < got; ++i)
            x[i] = mm[i].cells;
        n_cells = distinct(x, got, cells, 8);
    }
    const double fine = n_cells >= 1 && n_cells <= 8 ? cells[n_cells - 1] : NAN;
    const double coarse = n_cells >= 2 && n_cells <= 8 ? cells[n_cells - 2] : NAN;
    /* the grid: every diameter and velocity the plan's members have */
    if (st == HS_OK && no_sgl)
        snprintf(why, why_size, "its members run no SGL (set [ensemble] models = sgl)");
    if (st == HS_OK && !why[0] && got < n)
        snprintf(why, why_size, "%zu of its %zu members have not finished, or failed", n - got, n);
    if (st == HS_OK && !why[0] && n_cells > 8)
        snprintf(why, why_size, "more than 8 values of [scale] cells_across");
    if (st == HS_OK && !why[0]) {
        size_t k = 0;
        for (size_t i = 0; i < got; ++i)
            x[k++] = mm[i].pt.d;
        n_d = distinct(x, k, sum->d, HS_MAP_MAX_D);
        k = 0;
        for (size_t i = 0; i < got; ++i)
            x[k++] = mm[i].pt.up;
        n_up = distinct(x, k, sum->up, HS_MAP_MAX_UP);
        if (n_d > HS_MAP_MAX_D || n_up > HS_MAP_MAX_UP || n_d < 2)
            snprintf(why, why_size, "%zu diameters x %zu velocities; a map takes 2..%d x 1..%d",
                     n_d, n_up, HS_MAP_MAX_D, HS_MAP_MAX_UP);
    }
    if (st == HS_OK && !why[0]) {
        bool *have = calloc(n_d * n_up, sizeof *have), *have_c = calloc(n_d * n_up, sizeof *have_c);
        if (!have || !have_c)
            st = hs_fail(err, HS_ERUN, "out of memory");
        for (size_t i = 0; st == HS_OK && i < got && !why[0]; ++i) {
            const size_t q =
                index_of(sum->up, n_up, mm[i].pt.up) * n_d + index_of(sum->d, n_d, mm[i].pt.d);
            bool *slot = mm[i].cells == fine ? have : mm[i].cells == coarse ? have_c : NULL;
            if (slot && slot[q])
                snprintf(why, why_size,
                         "two members at D = %g m, Up = %g m/s and %g cells across: a map plan "
                         "varies [scale] diameter, [impact] up and [scale] cells_across only",
                         mm[i].pt.d, mm[i].pt.up, mm[i].cells);
            else if (slot == have) {
                sum->points[q] = mm[i].pt;
                have[q] = true;
            } else if (slot) {
                sum->coarse_at[q] = mm[i].pt;
                have_c[q] = true;
            }
        }
        /* every member finished and none twice: the plan's product fills the grid */
        sum->n_conv = 0;
        for (size_t q = 0; st == HS_OK && !why[0] && q < n_d * n_up; ++q)
            if (have_c[q]) {
                sum->coarse[sum->n_conv] = sum->coarse_at[q];
                sum->fine[sum->n_conv++] = sum->points[q];
            }
        free(have);
        free(have_c);
    }
    if (st == HS_OK && !why[0]) {
        sum->map = (hs_map){n_d,         n_up,        sum->d,    sum->up, fine, sum->points,
                            sum->n_conv, sum->coarse, sum->fine, coarse,  fine, false};
        hs_map_analyse(&sum->map, res);
        st = hs_map_write(dir, &sum->map, res, err);
        *drawn = st == HS_OK;
    }
    free(mm);
    free(x);
    return st;
}
