/* The ensemble's aggregate (DESIGN §14): DIR/ensemble.csv, one row per
 * member (its varied values, status, metrics, error), and
 * DIR/ensemble.json, per point (what varies except the seed) each
 * metric's count, mean, standard deviation and 95% confidence interval of
 * the mean over the point's seeds (Student's t with n - 1 degrees of
 * freedom: mean +- t(0.975, n - 1) sd / sqrt(n); GSL's statistics and t
 * quantile). A slab member's SGL/Hydro ratios and SGL - Hydro differences
 * are paired by construction (both models on the member's own packing), so
 * their statistics over seeds are the paired ones. It reads only
 * DIR/plan.json and the finished members' member.json, never a wall time:
 * the aggregate of an ensemble interrupted and resumed is bitwise that of
 * one run straight through. */
#include <cjson/cJSON.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/ensemble.h"
#include "hotspot/io/outputs.h"
#include "hotspot/reduce.h"

/* A CSV field: quoted when it holds a comma, a quote or a newline. */
static void csv_field(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; ++s) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s == '\n' ? ' ' : *s, f);
    }
    fputc('"', f);
}

/* The metrics' names: those of the first finished member in order, then
 * any others in the order met. */
static cJSON *metric_names(cJSON *const *rec, size_t n)
{
    cJSON *names = cJSON_CreateArray();
    for (size_t m = 0; m < n; ++m) {
        const cJSON *v;
        cJSON_ArrayForEach(v, cJSON_GetObjectItem(rec[m], "metrics"))
        {
            bool seen = false;
            const cJSON *q;
            cJSON_ArrayForEach(q, names) seen = seen || strcmp(q->valuestring, v->string) == 0;
            if (!seen)
                cJSON_AddItemToArray(names, cJSON_CreateString(v->string));
        }
    }
    return names;
}

/* One metric's statistics over values x[0..n). */
static cJSON *stats(const double *x, size_t n)
{
    cJSON *s = cJSON_CreateObject();
    cJSON_AddNumberToObject(s, "n", (double)n);
    if (n == 0)
        return s;
    const double mean = gsl_stats_mean(x, 1, n);
    cJSON_AddNumberToObject(s, "mean", mean);
    if (n >= 2) {
        const double sd = gsl_stats_sd_m(x, 1, n, mean);
        const double half = gsl_cdf_tdist_Pinv(0.975, (double)(n - 1)) * sd / sqrt((double)n);
        cJSON_AddNumberToObject(s, "sd", sd);
        cJSON_AddNumberToObject(s, "ci95_lo", mean - half);
        cJSON_AddNumberToObject(s, "ci95_hi", mean + half);
    } else {
        cJSON_AddNullToObject(s, "sd");
        cJSON_AddNullToObject(s, "ci95_lo");
        cJSON_AddNullToObject(s, "ci95_hi");
    }
    double lo = x[0], hi = x[0];
    for (size_t k = 1; k < n; ++k) {
        lo = fmin(lo, x[k]);
        hi = fmax(hi, x[k]);
    }
    cJSON_AddNumberToObject(s, "min", lo);
    cJSON_AddNumberToObject(s, "max", hi);
    return s;
}

static hs_status write_csv(const char *path, const cJSON *plan, cJSON *const *rec, size_t n,
                           const cJSON *names, hs_error *err)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return hs_fail(err, HS_ERUN, "%s: cannot write", path);
    const cJSON *members = cJSON_GetObjectItem(plan, "members");
    const cJSON *first = cJSON_GetArrayItem(members, 0), *v;
    fputs("member,point", f);
    cJSON_ArrayForEach(v, cJSON_GetObjectItem(first, "values"))
    {
        fputc(',', f);
        csv_field(f, v->string);
    }
    fputs(",status", f);
    cJSON_ArrayForEach(v, names) fprintf(f, ",%s", v->valuestring);
    fputs(",error\n", f);
    for (size_t m = 0; m < n; ++m) {
        const cJSON *row = cJSON_GetArrayItem(members, (int)m);
        fprintf(f, "%zu,%.0f", m, cJSON_GetNumberValue(cJSON_GetObjectItem(row, "point")));
        cJSON_ArrayForEach(v, cJSON_GetObjectItem(row, "values"))
        {
            fputc(',', f);
            csv_field(f, v->valuestring);
        }
        const cJSON *status = cJSON_GetObjectItem(rec[m], "status");
        fprintf(f, ",%s", cJSON_IsString(status) ? status->valuestring : "missing");
        const cJSON *metrics = cJSON_GetObjectItem(rec[m], "metrics");
        cJSON_ArrayForEach(v, names)
        {
            const cJSON *x = cJSON_GetObjectItem(metrics, v->valuestring);
            if (cJSON_IsNumber(x))
                fprintf(f, ",%.17g", x->valuedouble);
            else
                fputc(',', f);
        }
        fputc(',', f);
        const cJSON *e = cJSON_GetObjectItem(rec[m], "error");
        if (cJSON_IsString(e))
            csv_field(f, e->valuestring);
        fputc('\n', f);
    }
    return fclose(f) == 0 ? HS_OK : hs_fail(err, HS_ERUN, "%s: cannot write", path);
}

static cJSON *summary(const cJSON *plan, cJSON *const *rec, size_t n, const cJSON *names,
                      size_t *done, size_t *failed, size_t *missing)
{
    const cJSON *members = cJSON_GetObjectItem(plan, "members");
    const bool seeds = cJSON_IsTrue(cJSON_GetObjectItem(plan, "seeds"));
    cJSON *j = cJSON_CreateObject();
    cJSON_AddItemToObject(j, "plan", cJSON_Duplicate(cJSON_GetObjectItem(plan, "plan"), 1));
    cJSON_AddItemToObject(j, "job", cJSON_Duplicate(cJSON_GetObjectItem(plan, "job"), 1));
    cJSON_AddItemToObject(j, "varied", cJSON_Duplicate(cJSON_GetObjectItem(plan, "varied"), 1));
    *done = *failed = *missing = 0;
    cJSON *failures = cJSON_CreateArray();
    size_t n_points = 0;
    for (size_t m = 0; m < n; ++m) {
        const cJSON *status = cJSON_GetObjectItem(rec[m], "status");
        const size_t point = (size_t)cJSON_GetNumberValue(
            cJSON_GetObjectItem(cJSON_GetArrayItem(members, (int)m), "point"));
        n_points = point + 1 > n_points ? point + 1 : n_points;
        if (!cJSON_IsString(status))
            ++*missing;
        else if (strcmp(status->valuestring, "ok") == 0)
            ++*done;
        else {
            ++*failed;
            cJSON *fl = cJSON_CreateObject();
            cJSON_AddNumberToObject(fl, "member", (double)m);
            cJSON_AddItemToObject(fl, "values",
                                  cJSON_Duplicate(cJSON_GetObjectItem(rec[m], "values"), 1));
            cJSON_AddItemToObject(fl, "error",
                                  cJSON_Duplicate(cJSON_GetObjectItem(rec[m], "error"), 1));
            cJSON_AddItemToArray(failures, fl);
        }
    }
    cJSON_AddNumberToObject(j, "members", (double)n);
    cJSON_AddNumberToObject(j, "done", (double)*done);
    cJSON_AddNumberToObject(j, "failed", (double)*failed);
    cJSON_AddNumberToObject(j, "missing", (double)*missing);
    cJSON_AddItemToObject(j, "failures", failures);
    cJSON_AddStringToObject(j, "statistics",
                            seeds ? "per point over its seeds: mean, sd, 95% CI of the mean "
                                    "(Student's t, n - 1 degrees of freedom)"
                                  : "per point: one member each (no seeds varied)");
    cJSON *points = cJSON_AddArrayToObject(j, "points");
    double *x = malloc((n ? n : 1) * sizeof *x);
    for (size_t p = 0; p < n_points && x; ++p) {
        cJSON *pt = cJSON_CreateObject();
        cJSON_AddNumberToObject(pt, "point", (double)p);
        cJSON *values = cJSON_AddObjectToObject(pt, "values");
        size_t n_members = 0, n_ok = 0;
        for (size_t m = 0; m < n; ++m) {
            const cJSON *row = cJSON_GetArrayItem(members, (int)m);
            if ((size_t)cJSON_GetNumberValue(cJSON_GetObjectItem(row, "point")) != p)
                continue;
            if (n_members++ == 0) {
                const cJSON *v;
                cJSON_ArrayForEach(
                    v, cJSON_GetObjectItem(row, "values")) if (!seeds ||
                                                               strcmp(v->string, "pores.seed") != 0)
                    cJSON_AddStringToObject(values, v->string, v->valuestring);
            }
            const cJSON *status = cJSON_GetObjectItem(rec[m], "status");
            n_ok += cJSON_IsString(status) && strcmp(status->valuestring, "ok") == 0;
        }
        cJSON_AddNumberToObject(pt, "members", (double)n_members);
        cJSON_AddNumberToObject(pt, "done", (double)n_ok);
        cJSON *ms = cJSON_AddObjectToObject(pt, "metrics");
        const cJSON *name;
        cJSON_ArrayForEach(name, names)
        {
            size_t k = 0;
            for (size_t m = 0; m < n; ++m) {
                const cJSON *row = cJSON_GetArrayItem(members, (int)m);
                if ((size_t)cJSON_GetNumberValue(cJSON_GetObjectItem(row, "point")) != p)
                    continue;
                const cJSON *v =
                    cJSON_GetObjectItem(cJSON_GetObjectItem(rec[m], "metrics"), name->valuestring);
                if (cJSON_IsNumber(v) && isfinite(v->valuedouble))
                    x[k++] = v->valuedouble;
            }
            cJSON_AddItemToObject(ms, name->valuestring, stats(x, k));
        }
        cJSON_AddItemToArray(points, pt);
    }
    free(x);
    return j;
}

hs_status hs_ensemble_gather(const char *dir, size_t *done, size_t *failed, size_t *missing,
                             hs_error *err)
{
    char path[HS_PATH_MAX + 32];
    snprintf(path, sizeof path, "%s/plan.json", dir);
    cJSON *plan = hs_read_json(path);
    const cJSON *members = cJSON_GetObjectItem(plan, "members");
    if (!cJSON_IsArray(members) || cJSON_GetArraySize(members) < 1) {
        cJSON_Delete(plan);
        return hs_fail(err, HS_EINPUT, "%s: missing or unreadable: not an ensemble's folder", path);
    }
    const size_t n = (size_t)cJSON_GetArraySize(members);
    cJSON **rec = calloc(n, sizeof *rec);
    if (!rec) {
        cJSON_Delete(plan);
        return hs_fail(err, HS_ERUN, "out of memory");
    }
    for (size_t m = 0; m < n; ++m) {
        snprintf(path, sizeof path, "%s/members/%05zu/member.json", dir, m);
        cJSON *r = hs_read_json(path);
        /* a record of another configuration than the plan's is not this member's */
        const cJSON *h = cJSON_GetObjectItem(r, "hash"),
                    *want = cJSON_GetObjectItem(cJSON_GetArrayItem(members, (int)m), "hash");
        if (r && (!cJSON_IsString(h) || !cJSON_IsString(want) ||
                  strcmp(h->valuestring, want->valuestring) != 0)) {
            cJSON_Delete(r);
            r = NULL;
        }
        rec[m] = r ? r : cJSON_CreateObject();
    }
    cJSON *names = metric_names(rec, n);
    cJSON *j = summary(plan, rec, n, names, done, failed, missing);
    hs_outputs o;
    hs_outputs_init(&o);
    char csv[HS_PATH_MAX + 16], json[HS_PATH_MAX + 16];
    snprintf(csv, sizeof csv, "%s/ensemble.csv", dir);
    snprintf(json, sizeof json, "%s/ensemble.json", dir);
    hs_status st = write_csv(hs_outputs_add(&o, csv), plan, rec, n, names, err);
    if (st == HS_OK)
        st = hs_write_json(hs_outputs_add(&o, json), j, err);
    if (st == HS_OK)
        st = hs_outputs_commit(&o, err);
    else
        hs_outputs_abort(&o);
    cJSON_Delete(j);
    cJSON_Delete(names);
    for (size_t m = 0; m < n; ++m)
        cJSON_Delete(rec[m]);
    free(rec);
    cJSON_Delete(plan);
    return st;
}
