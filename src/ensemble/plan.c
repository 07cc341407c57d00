/* An ensemble's plan (DESIGN §14): [ensemble] base, job, seeds, sample,
 * threads, subgrid; [vary] KEY = V1, V2, ... [UNIT]; [range] KEY = LO..HI
 * [UNIT]. Members are the product of the lists, times the sample's points
 * (GSL's quasi-random generators over the ranges), times the seeds; member
 * m is point m / n_seeds with seed m % n_seeds. Every value is tried on the
 * base configuration while the plan is read, so that a bad plan fails
 * before anything runs, naming the plan's line. */
#include "hotspot/ensemble.h"

#include <ctype.h>
#include <errno.h>
#include <gsl/gsl_qrng.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/keys.h"
#include "hotspot/study.h"
#include "hotspot/textfile.h"

/* The [ensemble] section's values as read. */
typedef struct {
    char base[HS_PATH_MAX];
    int job;
    char seeds[HS_TEXT_MAX];
    char sample[HS_TEXT_MAX];
    long threads;
    char subgrid[HS_TEXT_MAX];
    char models[HS_TEXT_MAX];
} plan_section;

#define OFF(field) offsetof(plan_section, field)

static const hs_choice job_choices[] = {
    {"slab", HS_JOB_SLAB}, {"run", HS_JOB_RUN}, {"collapse", HS_JOB_COLLAPSE}, {NULL, 0}};

static const hs_key plan_keys[] = {
    {"ensemble", "base", HS_KEY_PATH, HS_DIM_NONE, "", NAN, NAN, 0, NULL, OFF(base),
     "the configuration every member starts from (relative to the plan); empty: built-in"},
    {"ensemble", "job", HS_KEY_CHOICE, HS_DIM_NONE, "slab", NAN, NAN, 0, job_choices, OFF(job),
     "what each member runs: slab (pack, hydro, sgl, reduce, compare), run (+ reduce), "
     "collapse (hotspot study collapse)"},
    {"ensemble", "seeds", HS_KEY_TEXT, HS_DIM_NONE, "", NAN, NAN, 0, NULL, OFF(seeds),
     "pores.seed values: a list and/or ranges, e.g. 1..8 or 1, 5, 9..12; empty: the base's"},
    {"ensemble", "sample", HS_KEY_TEXT, HS_DIM_NONE, "", NAN, NAN, 0, NULL, OFF(sample),
     "quasi-random points over [range]: sobol N, halton N, reversehalton N or niederreiter N"},
    {"ensemble", "threads", HS_KEY_INT, HS_DIM_NONE, "0", 0, 1024, 0, NULL, OFF(threads),
     "OpenMP threads per member; 0: the cores of the rank's node shared among its ranks"},
    {"ensemble", "subgrid", HS_KEY_TEXT, HS_DIM_NONE, "", NAN, NAN, 0, NULL, OFF(subgrid),
     "slab only: --subgrid for every member (off, or a table's path); empty: slab's default"},
    {"ensemble", "models", HS_KEY_TEXT, HS_DIM_NONE, "", NAN, NAN, 0, NULL, OFF(models),
     "collapse only: the strength models each member runs, e.g. sgl; empty: none,hydro,sgl"},
};

void hs_plan_describe(FILE *out)
{
    hs_keyset_describe(plan_keys, sizeof plan_keys / sizeof plan_keys[0], out);
    fprintf(out,
            "  [vary]  KEY = V1, V2, ... [unit]   any configuration key: members = product\n"
            "          KEY = LO..HI [unit] log N  N values, log-spaced (lin N: linearly)\n"
            "  [range] KEY = LO..HI [unit]        any numeric key: sampled by [ensemble] sample\n");
}

const char *hs_job_name(int job)
{
    return job == HS_JOB_RUN ? "run" : job == HS_JOB_COLLAPSE ? "collapse" : "slab";
}

static char *trim(char *s)
{
    while (isspace((unsigned char)*s))
        ++s;
    size_t n = strlen(s);
    while (n > 0 && isspace((unsigned char)s[n - 1]))
        s[--n] = '\0';
    return s;
}

/* A number followed by an optional unit: the number, and the unit trimmed. */
static bool number_unit(const char *text, double *v, char *unit, size_t size)
{
    char *end;
    *v = strtod(text, &end);
    if (end == text || !isfinite(*v))
        return false;
    char buf[64];
    snprintf(buf, sizeof buf, "%s", end);
    snprintf(unit, size, "%s", trim(buf));
    return true;
}

typedef struct {
    hs_plan *p;
    const char *path;
} hook_data;

/* A value as text that reads back as exactly v: the shortest of %.15g,
 * %.16g and %.17g that does. */
static void exact_text(double v, const char *unit, char *out, size_t size)
{
    for (int digits = 15; digits <= 17; ++digits) {
        snprintf(out, size, "%.*g%s%s", digits, v, unit[0] ? " " : "", unit);
        if (strtod(out, NULL) == v)
            return;
    }
}

/* [vary] KEY = LO..HI [unit] log N (or lin N): N values from LO to HI,
 * evenly spaced in log (lin: linearly), both ends included exactly, in the
 * unit as written (the ends' units must agree). */
static hs_status spaced_list(hs_plan_key *k, char *buf, const char *path, int line,
                             const char *name, const char *value, hs_error *err)
{
    char *dots = strstr(buf, ".."), *sp = NULL;
    for (char *q = buf; (q = strpbrk(q, " \t")); ++q)
        if (strncmp(q + 1, "log ", 4) == 0 || strncmp(q + 1, "lin ", 4) == 0)
            sp = q;
    double lo, hi;
    char ulo[32], uhi[32], extra;
    long n = 0;
    bool ok = sp && sp > dots && sscanf(sp + 5, "%ld %c", &n, &extra) == 1 && n >= 2 &&
              n <= HS_ENSEMBLE_MAX_VALUES;
    const bool log_spaced = ok && sp[1] == 'l' && sp[2] == 'o';
    if (ok) {
        *dots = '\0';
        *sp = '\0';
        ok = number_unit(buf, &lo, ulo, sizeof ulo) && number_unit(dots + 2, &hi, uhi, sizeof uhi);
    }
    if (!ok)
        return hs_fail(err, HS_EINPUT,
                       "%s:%d: [vary] %s = %s: expected V1, V2, ... [unit] or LO..HI [unit] "
                       "log N or lin N (2 <= N <= %d)",
                       path, line, name, value, HS_ENSEMBLE_MAX_VALUES);
    if (ulo[0] && uhi[0] && strcmp(ulo, uhi) != 0)
        return hs_fail(err, HS_EINPUT, "%s:%d: [vary] %s = %s: the ends' units differ", path,
                       line, name, value);
    if (!(hi > lo) || (log_spaced && !(lo > 0.0)))
        return hs_fail(err, HS_EINPUT, "%s:%d: [vary] %s = %s: needs LO < HI%s", path, line,
                       name, value, log_spaced ? " and LO > 0 (log spacing)" : "");
    double v[HS_ENSEMBLE_MAX_VALUES];
    if (log_spaced)
        hs_log_spaced(lo, hi, (size_t)n, v);
    else
        for (long i = 0; i < n; ++i)
            v[i] = i == 0 ? lo : i == n - 1 ? hi : lo + (hi - lo) * (double)i / (double)(n - 1);
    for (long i = 0; i < n; ++i)
        exact_text(v[i], uhi[0] ? uhi : ulo, k->values[i], sizeof k->values[i]);
    k->n = (size_t)n;
    return HS_OK;
}

/* [vary] and [range] entries: stored as read, checked once the whole plan
 * is in (hs_plan_read). */
static hs_status vary_hook(hs_keyset *ks, const char *section, const char *name, const char *value,
                           int line, const char *dir, hs_error *err)
{
    (void)dir;
    hook_data *h = ks->hook_data;
    hs_plan *p = h->p;
    const bool range = strcmp(section, "range") == 0;
    if (!range && strcmp(section, "vary") != 0)
        return hs_fail(err, HS_EINPUT,
                       "%s:%d: [%s]: unknown section; known: [ensemble], [vary], "
                       "[range]",
                       h->path, line, section);
    if (line < 0)
        return hs_fail(err, HS_EINPUT, "[%s] %s: varied keys belong in the plan file", section,
                       name);
    for (size_t k = 0; k < p->n_keys; ++k)
        if (strcmp(p->keys[k].key, name) == 0)
            return hs_fail(err, HS_EINPUT, "%s:%d: [%s] %s: varied twice (first on line %d)",
                           h->path, line, section, name, p->keys[k].line);
    if (p->n_keys == HS_ENSEMBLE_MAX_KEYS)
        return hs_fail(err, HS_EINPUT, "%s:%d: [%s] %s: more than %d varied keys", h->path, line,
                       section, name, HS_ENSEMBLE_MAX_KEYS);
    if (!strchr(name, '.') || strlen(name) >= sizeof p->keys[0].key)
        return hs_fail(err, HS_EINPUT,
                       "%s:%d: [%s] %s: expected a configuration key as section.name (e.g. "
                       "impact.up)",
                       h->path, line, section, name);
    hs_plan_key *k = &p->keys[p->n_keys];
    memset(k, 0, sizeof *k);
    snprintf(k->key, sizeof k->key, "%s", name);
    k->line = line;
    k->is_range = range;
    char buf[HS_LINE_MAX];
    snprintf(buf, sizeof buf, "%s", value);
    if (range) {
        char *dots = strstr(buf, "..");
        double lo, hi;
        char ulo[32], uhi[32];
        if (!dots)
            return hs_fail(err, HS_EINPUT, "%s:%d: [range] %s = %s: expected LO..HI [unit]",
                           h->path, line, name, value);
        *dots = '\0';
        if (!number_unit(buf, &lo, ulo, sizeof ulo) || !number_unit(dots + 2, &hi, uhi, sizeof uhi))
            return hs_fail(err, HS_EINPUT,
                           "%s:%d: [range] %s = %s: expected LO..HI [unit] with "
                           "numbers LO and HI",
                           h->path, line, name, value);
        if (ulo[0] && uhi[0] && strcmp(ulo, uhi) != 0)
            return hs_fail(err, HS_EINPUT, "%s:%d: [range] %s = %s: the ends' units differ",
                           h->path, line, name, value);
        if (!(hi > lo))
            return hs_fail(err, HS_EINPUT, "%s:%d: [range] %s = %s: an empty range (needs LO < HI)",
                           h->path, line, name, value);
        k->lo = lo;
        k->hi = hi;
        snprintf(k->unit, sizeof k->unit, "%s", uhi[0] ? uhi : ulo);
    } else if (strstr(buf, "..")) {
        hs_status st = spaced_list(k, buf, h->path, line, name, value, err);
        if (st != HS_OK)
            return st;
    } else {
        /* V1, V2, ..., VN [unit]: a unit after the last value applies to
         * the bare numbers before it */
        char *toks[HS_ENSEMBLE_MAX_VALUES + 1];
        size_t n = 0;
        for (char *t = strtok(buf, ","); t; t = strtok(NULL, ",")) {
            if (n == HS_ENSEMBLE_MAX_VALUES)
                return hs_fail(err, HS_EINPUT, "%s:%d: [vary] %s: more than %d values", h->path,
                               line, name, HS_ENSEMBLE_MAX_VALUES);
            toks[n++] = trim(t);
        }
        if (n == 0)
            return hs_fail(err, HS_EINPUT, "%s:%d: [vary] %s: no values", h->path, line, name);
        double v;
        char unit[32] = "", u[32];
        if (number_unit(toks[n - 1], &v, u, sizeof u))
            snprintf(unit, sizeof unit, "%s", u);
        for (size_t q = 0; q < n; ++q) {
            if (toks[q][0] == '\0')
                return hs_fail(err, HS_EINPUT, "%s:%d: [vary] %s: an empty value", h->path, line,
                               name);
            const bool bare = number_unit(toks[q], &v, u, sizeof u) && u[0] == '\0';
            const int w = snprintf(k->values[q], sizeof k->values[q], "%s%s%s", toks[q],
                                   bare && unit[0] ? " " : "", bare ? unit : "");
            if (w >= (int)sizeof k->values[q])
                return hs_fail(err, HS_EINPUT, "%s:%d: [vary] %s: value '%s' too long", h->path,
                               line, name, toks[q]);
            for (size_t r = 0; r < q; ++r)
                if (strcmp(k->values[r], k->values[q]) == 0)
                    return hs_fail(err, HS_EINPUT, "%s:%d: [vary] %s: '%s' listed twice", h->path,
                                   line, name, k->values[q]);
        }
        k->n = n;
    }
    p->n_keys++;
    return HS_OK;
}

/* seeds = 1..8 or 1, 5, 9..12: each a pores.seed value (0 .. 2^32 - 1). */
static hs_status parse_seeds(hs_plan *p, const char *text, const char *where, hs_error *err)
{
    char buf[HS_TEXT_MAX];
    snprintf(buf, sizeof buf, "%s", text);
    for (char *t = strtok(buf, ","); t; t = strtok(NULL, ",")) {
        t = trim(t);
        char *dots = strstr(t, ".."), *end;
        long a, b;
        errno = 0;
        a = strtol(t, &end, 10);
        bool ok = end != t && (dots ? end == dots : *end == '\0');
        b = a;
        if (ok && dots) {
            b = strtol(dots + 2, &end, 10);
            ok = end != dots + 2 && *trim(end) == '\0';
        }
        if (!ok || errno || a < 0 || b < a || b > 4294967295L)
            return hs_fail(err, HS_EINPUT,
                           "%s: [ensemble] seeds: '%s' is not a seed or a range A..B of seeds "
                           "(0 <= A <= B <= 4294967295)",
                           where, t);
        if (p->n_seeds + (size_t)(b - a) + 1 > HS_ENSEMBLE_MAX_SEEDS)
            return hs_fail(err, HS_EINPUT, "%s: [ensemble] seeds: more than %d seeds", where,
                           HS_ENSEMBLE_MAX_SEEDS);
        for (long s = a; s <= b; ++s) {
            for (size_t q = 0; q < p->n_seeds; ++q)
                if (p->seeds[q] == s)
                    return hs_fail(err, HS_EINPUT, "%s: [ensemble] seeds: %ld listed twice", where,
                                   s);
            p->seeds[p->n_seeds++] = s;
        }
    }
    if (p->n_seeds == 0)
        return hs_fail(err, HS_EINPUT, "%s: [ensemble] seeds: no seed in '%s'", where, text);
    return HS_OK;
}

/* sample = sobol N: the generator and the count. */
static hs_status parse_sample(hs_plan *p, const char *text, const char *where,
                              const gsl_qrng_type **type, hs_error *err)
{
    static const struct {
        const char *name;
        const gsl_qrng_type *const *type;
    } gens[] = {{"sobol", &gsl_qrng_sobol},
                {"halton", &gsl_qrng_halton},
                {"reversehalton", &gsl_qrng_reversehalton},
                {"niederreiter", &gsl_qrng_niederreiter_2}};
    char name[32];
    long n;
    char extra;
    if (sscanf(text, "%31s %ld %c", name, &n, &extra) == 2)
        for (size_t g = 0; g < sizeof gens / sizeof gens[0]; ++g)
            if (strcmp(name, gens[g].name) == 0 && n >= 1 && n <= 100000) {
                *type = *gens[g].type;
                p->n_sample = (size_t)n;
                return HS_OK;
            }
    return hs_fail(err, HS_EINPUT,
                   "%s: [ensemble] sample = %s: expected sobol N, halton N, reversehalton N or "
                   "niederreiter N with 1 <= N <= 100000",
                   where, text);
}

/* The sample's points: n_sample x (number of ranges), in [0, 1). */
static double *sample_points(const hs_plan *p, const gsl_qrng_type *type, hs_error *err)
{
    size_t dim = 0;
    for (size_t k = 0; k < p->n_keys; ++k)
        dim += p->keys[k].is_range;
    double *x = malloc(p->n_sample * dim * sizeof *x);
    gsl_qrng *q = x ? gsl_qrng_alloc(type, (unsigned)dim) : NULL;
    if (!q) {
        free(x);
        hs_fail(err, HS_ERUN, "out of memory (or %zu dimensions beyond the generator's)", dim);
        return NULL;
    }
    for (size_t s = 0; s < p->n_sample; ++s)
        gsl_qrng_get(q, x + s * dim);
    gsl_qrng_free(q);
    return x;
}

/* The value of a list or range key at a point, as text for an override. */
static void key_value(const hs_plan *p, size_t k, size_t point, char *out, size_t size)
{
    const size_t n_s = p->n_sample ? p->n_sample : 1;
    size_t combo = point / n_s, s = point % n_s, dim = 0, r = 0;
    for (size_t q = 0; q < p->n_keys; ++q)
        dim += p->keys[q].is_range;
    const hs_plan_key *key = &p->keys[k];
    if (key->is_range) {
        for (size_t q = 0; q < k; ++q)
            r += p->keys[q].is_range;
        const double u = p->sample[s * dim + r];
        snprintf(out, size, "%.12g%s%s", key->lo + u * (key->hi - key->lo), key->unit[0] ? " " : "",
                 key->unit);
        return;
    }
    /* mixed radix over the lists, the first list slowest */
    size_t stride = 1;
    for (size_t q = k + 1; q < p->n_keys; ++q)
        if (!p->keys[q].is_range)
            stride *= p->keys[q].n;
    snprintf(out, size, "%s", key->values[(combo / stride) % key->n]);
}

size_t hs_plan_member_point(const hs_plan *p, size_t m)
{
    return m / (p->n_seeds ? p->n_seeds : 1);
}

size_t hs_plan_member_overrides(const hs_plan *p, size_t m, char out[][HS_TEXT_MAX])
{
    const size_t point = hs_plan_member_point(p, m);
    size_t n = 0;
    for (size_t k = 0; k < p->n_keys; ++k) {
        char v[128];
        key_value(p, k, point, v, sizeof v);
        snprintf(out[n++], HS_TEXT_MAX, "%s=%s", p->keys[k].key, v);
    }
    if (p->n_seeds)
        snprintf(out[n++], HS_TEXT_MAX, "pores.seed=%ld", p->seeds[m % p->n_seeds]);
    return n;
}

static hs_status base_config(const hs_plan *p, hs_config *cfg, hs_error *err)
{
    hs_status st = hs_config_init(cfg, err);
    if (st == HS_OK && p->base[0])
        st = hs_config_load(cfg, p->base, err);
    return st;
}

hs_status hs_plan_member_config(const hs_plan *p, size_t m, hs_config *cfg, hs_error *err)
{
    char ov[HS_ENSEMBLE_MAX_KEYS + 1][HS_TEXT_MAX];
    const size_t n = hs_plan_member_overrides(p, m, ov);
    hs_status st = base_config(p, cfg, err);
    for (size_t k = 0; st == HS_OK && k < n; ++k)
        st = hs_config_override(cfg, ov[k], err);
    if (st == HS_OK)
        st = hs_config_override(cfg, "run.threads=0", err);
    if (st == HS_OK)
        st = hs_config_validate(cfg, err);
    if (st != HS_OK)
        hs_wrap(err, "%s: member %zu", p->path, m);
    return st;
}

/* Apply one value of a varied key to the base: a bad key or value is the
 * plan's error at the key's line. */
static hs_status try_value(const hs_plan *p, const hs_config *base, const hs_plan_key *k,
                           const char *value, hs_error *err)
{
    hs_config c;
    hs_config_copy(&c, base);
    char assignment[HS_TEXT_MAX];
    snprintf(assignment, sizeof assignment, "%s=%s", k->key, value);
    hs_error why = {HS_OK, ""};
    hs_status st = hs_config_override(&c, assignment, &why);
    if (st == HS_OK)
        st = hs_config_validate(&c, &why);
    if (st != HS_OK) {
        /* the override's own "command line: " says nothing here */
        const char *msg = why.msg;
        if (strncmp(msg, "command line: ", 14) == 0)
            msg += 14;
        return hs_fail(err, HS_EINPUT, "%s:%d: [%s] %s = %s: %s", p->path, k->line,
                       k->is_range ? "range" : "vary", k->key, value, msg);
    }
    return HS_OK;
}

static hs_status check_plan(hs_plan *p, const plan_section *s, hs_error *err)
{
    const bool slab = p->job == HS_JOB_SLAB;
    size_t n_ranges = 0;
    for (size_t k = 0; k < p->n_keys; ++k) {
        const hs_plan_key *key = &p->keys[k];
        n_ranges += key->is_range;
        const char *why = NULL;
        if (strcmp(key->key, "pores.seed") == 0 && p->n_seeds)
            why = "the seeds are [ensemble] seeds; vary one or the other";
        else if (strcmp(key->key, "run.threads") == 0)
            why = "threads do not change an answer: [ensemble] threads sets them";
        else if (slab && strcmp(key->key, "run.strength") == 0)
            why = "a slab member runs both hydro and sgl";
        if (why)
            return hs_fail(err, HS_EINPUT, "%s:%d: [%s] %s: %s", p->path, key->line,
                           key->is_range ? "range" : "vary", key->key, why);
    }
    if (n_ranges && !p->n_sample)
        return hs_fail(err, HS_EINPUT, "%s: [range] needs [ensemble] sample (e.g. sobol 64)",
                       p->path);
    if (!n_ranges && p->n_sample)
        return hs_fail(err, HS_EINPUT, "%s: [ensemble] sample = %s: no [range] to sample", p->path,
                       s->sample);
    if (s->subgrid[0] && !slab)
        return hs_fail(err, HS_EINPUT, "%s: [ensemble] subgrid: only for job = slab", p->path);
    if (s->models[0]) {
        if (p->job != HS_JOB_COLLAPSE)
            return hs_fail(err, HS_EINPUT, "%s: [ensemble] models: only for job = collapse",
                           p->path);
        char buf[HS_TEXT_MAX];
        snprintf(buf, sizeof buf, "%s", s->models);
        size_t n = 0;
        for (char *t = strtok(buf, ","); t; t = strtok(NULL, ","), ++n) {
            t = trim(t);
            if (strcmp(t, "none") != 0 && strcmp(t, "hydro") != 0 && strcmp(t, "sgl") != 0)
                return hs_fail(err, HS_EINPUT,
                               "%s: [ensemble] models = %s: '%s' is not one of none|hydro|sgl",
                               p->path, s->models, t);
            snprintf(p->models + strlen(p->models), sizeof p->models - strlen(p->models), "%s%s",
                     n ? "," : "", t);
        }
    }
    /* the count, before anything is allocated for it */
    double points = p->n_sample ? (double)p->n_sample : 1.0;
    for (size_t k = 0; k < p->n_keys; ++k)
        if (!p->keys[k].is_range)
            points *= (double)p->keys[k].n;
    const double members = points * (double)(p->n_seeds ? p->n_seeds : 1);
    if (members > 99999)
        return hs_fail(err, HS_EINPUT,
                       "%s: %.0f members (the lists' product x sample x seeds); at most 99999",
                       p->path, members);
    p->n_points = (size_t)points;
    p->n_members = (size_t)members;

    hs_config base;
    hs_status st = base_config(p, &base, err);
    if (st == HS_OK && (st = hs_config_validate(&base, err)) != HS_OK)
        return st;
    for (size_t k = 0; st == HS_OK && k < p->n_keys; ++k) {
        const hs_plan_key *key = &p->keys[k];
        if (key->is_range) {
            char v[2][96];
            snprintf(v[0], sizeof v[0], "%.17g%s%s", key->lo, key->unit[0] ? " " : "", key->unit);
            snprintf(v[1], sizeof v[1], "%.17g%s%s", key->hi, key->unit[0] ? " " : "", key->unit);
            for (int e = 0; st == HS_OK && e < 2; ++e)
                st = try_value(p, &base, key, v[e], err);
        } else
            for (size_t q = 0; st == HS_OK && q < key->n; ++q)
                st = try_value(p, &base, key, key->values[q], err);
    }
    if (st == HS_OK && slab && (!isnan(base.run.end_time) || !hs_config_piston_drives(&base)))
        st = hs_fail(err, HS_EINPUT,
                     "%s: job = slab runs until the shock reaches the free surface: the base "
                     "needs [run] end = shock, [impact] up > 0 and [slab] bc_bottom = wall",
                     p->path);
    /* every member as it will run (cross-key checks of combined values) */
    for (size_t m = 0; st == HS_OK && m < p->n_members; ++m) {
        hs_config c;
        st = hs_plan_member_config(p, m, &c, err);
    }
    return st;
}

/* The absolute path of an existing file, so that members run from any
 * folder (a Slurm task's) read the same files. */
static bool absolute(const char *path, char *out, size_t size)
{
    char *r = realpath(path, NULL);
    const bool ok = r && strlen(r) < size;
    if (ok)
        snprintf(out, size, "%s", r);
    free(r);
    return ok;
}

hs_status hs_plan_read(const char *path, hs_plan *p, hs_error *err)
{
    memset(p, 0, sizeof *p);
    snprintf(p->path, sizeof p->path, "%s", path);
    p->seeds = malloc(HS_ENSEMBLE_MAX_SEEDS * sizeof *p->seeds);
    if (!p->seeds)
        return hs_fail(err, HS_ERUN, "out of memory");
    plan_section s;
    hs_keyset ks;
    hook_data h = {p, path};
    char dir[HS_PATH_MAX];
    hs_dirname(path, dir, sizeof dir);
    hs_status st =
        hs_keyset_init(&ks, plan_keys, sizeof plan_keys / sizeof plan_keys[0], &s, dir, err);
    ks.hook = vary_hook;
    ks.hook_data = &h;
    if (st == HS_OK)
        st = hs_input_file_check(path, err);
    if (st == HS_OK)
        st = hs_keyset_load(&ks, path, err);
    if (st == HS_OK) {
        p->job = s.job;
        p->threads = s.threads;
        if (s.base[0] && !absolute(s.base, p->base, sizeof p->base))
            st = hs_keyset_fail(&ks, hs_keyset_find(&ks, "ensemble", "base"), err,
                                "%s: cannot be read", s.base);
    }
    if (st == HS_OK && s.subgrid[0]) {
        if (strcmp(s.subgrid, "off") == 0)
            snprintf(p->subgrid, sizeof p->subgrid, "off");
        else {
            char rel[HS_PATH_MAX];
            hs_resolve_path(dir, s.subgrid, rel, sizeof rel);
            if (!absolute(rel, p->subgrid, sizeof p->subgrid))
                st = hs_keyset_fail(&ks, hs_keyset_find(&ks, "ensemble", "subgrid"), err,
                                    "%s: cannot be read", rel);
        }
    }
    char where[HS_PATH_MAX + 16];
    if (st == HS_OK && s.seeds[0]) {
        snprintf(where, sizeof where, "%s:%d", path,
                 ks.line[hs_keyset_find(&ks, "ensemble", "seeds")]);
        st = parse_seeds(p, s.seeds, where, err);
    }
    const gsl_qrng_type *type = NULL;
    if (st == HS_OK && s.sample[0]) {
        snprintf(where, sizeof where, "%s:%d", path,
                 ks.line[hs_keyset_find(&ks, "ensemble", "sample")]);
        st = parse_sample(p, s.sample, where, &type, err);
    }
    if (st == HS_OK && p->n_sample) {
        size_t n_ranges = 0;
        for (size_t k = 0; k < p->n_keys; ++k)
            n_ranges += p->keys[k].is_range;
        if (n_ranges && !(p->sample = sample_points(p, type, err)))
            st = HS_ERUN;
    }
    if (st == HS_OK)
        st = check_plan(p, &s, err);
    if (st != HS_OK)
        hs_plan_free(p);
    return st;
}

void hs_plan_free(hs_plan *p)
{
    free(p->seeds);
    free(p->sample);
    p->seeds = NULL;
    p->sample = NULL;
}

uint64_t hs_config_text_hash(const char *text)
{
    uint64_t h = 1469598103934665603ull; /* FNV-1a 64: offset basis, prime 2^40 + 2^8 + 0xb3 */
    bool in_run = false;
    for (const char *line = text; *line;) {
        const char *eol = strchr(line, '\n');
        const size_t n = eol ? (size_t)(eol - line) : strlen(line);
        char head[64];
        snprintf(head, sizeof head, "%.*s", (int)(n < 63 ? n : 63), line);
        if (head[0] == '[')
            in_run = strncmp(head, "[run]", 5) == 0;
        char key[64] = "";
        sscanf(head, " %63[A-Za-z0-9_]", key);
        const bool skip =
            in_run && (strcmp(key, "threads") == 0 || strcmp(key, "checkpoint") == 0 ||
                       strcmp(key, "memory_limit") == 0);
        if (!skip) {
            for (size_t q = 0; q < n; ++q) {
                h ^= (unsigned char)line[q];
                h *= 1099511628211ull;
            }
            h ^= (unsigned char)'\n';
            h *= 1099511628211ull;
        }
        line += n + (eol ? 1 : 0);
    }
    return h;
}
