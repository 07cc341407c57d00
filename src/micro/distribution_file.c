/* Distribution files (DESIGN §5): one [distribution] section, read through
 * the same key table machinery as the run configuration, so every error
 * names file, line and key. Tabulated data come from a two-column CSV with a
 * unit in the first header (d_nm,cdf or d_nm,density); mixtures name their
 * parts as other distribution files. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/distribution.h"
#include "hotspot/gsl_errors.h"
#include "hotspot/textfile.h"

typedef struct {
    int type;
    double median, sigma_ln, mean, sd, min, max, scale, shape, d, d_min, d_max;
    char file[HS_PATH_MAX];
    char parts[HS_TEXT_MAX];
    char weights[HS_TEXT_MAX];
} dist_spec;

#define OFF(field) offsetof(dist_spec, field)
#define LEN(name, help)                                                                            \
    {                                                                                              \
        "distribution", #name, HS_KEY_REAL, HS_DIM_LENGTH, "", 0, INFINITY, 0, NULL, OFF(name),    \
            help                                                                                   \
    }

static const hs_choice type_choices[] = {
    {"lognormal", HS_DIST_LOGNORMAL},       {"normal", HS_DIST_NORMAL},
    {"uniform", HS_DIST_UNIFORM},           {"weibull", HS_DIST_WEIBULL},
    {"monodisperse", HS_DIST_MONODISPERSE}, {"tabulated", HS_DIST_TABULATED},
    {"mixture", HS_DIST_MIXTURE},           {NULL, 0}};

static const hs_key dist_keys[] = {
    {"distribution", "type", HS_KEY_CHOICE, HS_DIM_NONE, NULL, NAN, NAN, 0, type_choices, OFF(type),
     "distribution family"},
    LEN(median, "lognormal: median diameter"),
    {"distribution", "sigma_ln", HS_KEY_REAL, HS_DIM_NONE, "", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(sigma_ln), "lognormal: s.d. of ln d"},
    LEN(mean, "normal: mean diameter"),
    LEN(sd, "normal: standard deviation"),
    LEN(min, "uniform: lower end"),
    LEN(max, "uniform: upper end"),
    LEN(scale, "weibull: scale"),
    {"distribution", "shape", HS_KEY_REAL, HS_DIM_NONE, "", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(shape), "weibull: shape"},
    LEN(d, "monodisperse: the diameter"),
    {"distribution", "file", HS_KEY_PATH, HS_DIM_NONE, "", NAN, NAN, 0, NULL, OFF(file),
     "tabulated: CSV of d,cdf or bin edges,density"},
    {"distribution", "parts", HS_KEY_TEXT, HS_DIM_NONE, "", NAN, NAN, 0, NULL, OFF(parts),
     "mixture: comma-separated distribution files"},
    {"distribution", "weights", HS_KEY_TEXT, HS_DIM_NONE, "", NAN, NAN, 0, NULL, OFF(weights),
     "mixture: comma-separated number fractions"},
    LEN(d_min, "lower truncation"),
    LEN(d_max, "upper truncation"),
};

/* Which keys each type needs: the rest must stay unset. */
static const char *const type_keys[][3] = {
    [HS_DIST_LOGNORMAL] = {"median", "sigma_ln", NULL},
    [HS_DIST_NORMAL] = {"mean", "sd", NULL},
    [HS_DIST_UNIFORM] = {"min", "max", NULL},
    [HS_DIST_WEIBULL] = {"scale", "shape", NULL},
    [HS_DIST_MONODISPERSE] = {"d", NULL, NULL},
    [HS_DIST_TABULATED] = {"file", NULL, NULL},
    [HS_DIST_MIXTURE] = {"parts", "weights", NULL},
};

static bool needed(int type, const char *name)
{
    for (int q = 0; q < 3 && type_keys[type][q]; ++q)
        if (strcmp(type_keys[type][q], name) == 0)
            return true;
    return false;
}

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    const long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = malloc((size_t)(n > 0 ? n : 0) + 1);
    if (text) {
        const size_t got = fread(text, 1, (size_t)(n > 0 ? n : 0), f);
        text[got] = '\0';
    }
    fclose(f);
    return text;
}

/* The length unit in a CSV header such as "d_nm" or "diameter [um]". */
static double header_unit(const char *header)
{
    char unit[32] = "";
    const char *open = strchr(header, '[');
    const char *under = strrchr(header, '_');
    if (open && strchr(open, ']'))
        snprintf(unit, sizeof unit, "%.*s", (int)(strchr(open, ']') - open - 1), open + 1);
    else if (under)
        snprintf(unit, sizeof unit, "%s", under + 1);
    return hs_unit_factor(unit, HS_DIM_LENGTH);
}

static hs_status load_table(hs_distribution *dist, const char *path, hs_error *err)
{
    hs_lines in;
    hs_status st = hs_lines_open(&in, path, err);
    if (st != HS_OK)
        return st;
    const int first = hs_lines_next(&in, err);
    if (first <= 0) {
        hs_lines_close(&in);
        return first < 0 ? HS_EINPUT
                         : hs_fail(err, HS_EINPUT,
                                   "%s:1: empty file; expected a header d_<unit>,cdf", path);
    }
    char *line = in.text;
    char *comma = strchr(line, ',');
    if (!comma) {
        hs_lines_close(&in);
        return hs_fail(err, HS_EINPUT, "%s:1: header needs two columns: d_<unit>,cdf|density",
                       path);
    }
    *comma = '\0';
    const double unit = header_unit(line);
    char second[64];
    snprintf(second, sizeof second, "%s", comma + 1);
    second[strcspn(second, " \r\n")] = '\0';
    const bool is_cdf = strcmp(second, "cdf") == 0;
    if (!(unit > 0.0) || (!is_cdf && strcmp(second, "density") != 0)) {
        hs_lines_close(&in);
        return hs_fail(err, HS_EINPUT,
                       "%s:1: header must be d_<length unit>,cdf or d_<length unit>,density "
                       "(e.g. d_nm,cdf)",
                       path);
    }
    size_t n = 0, cap = 64;
    double *x = malloc(cap * sizeof *x), *y = malloc(cap * sizeof *y);
    int got_line;
    while ((got_line = hs_lines_next(&in, err)) > 0) {
        const int lineno = in.line;
        char *p = in.text;
        while (isspace((unsigned char)*p))
            ++p;
        if (*p == '\0' || *p == '#')
            continue;
        char *end;
        const double xv = strtod(p, &end);
        if (end == p || *end != ',') {
            st = hs_fail(err, HS_EINPUT, "%s:%d: expected two numbers separated by a comma", path,
                         lineno);
            break;
        }
        p = end + 1;
        const double yv = strtod(p, &end);
        while (end != p && isspace((unsigned char)*end))
            ++end;
        if (end == p || *end != '\0' || !isfinite(xv * unit) || !isfinite(yv) || yv < 0.0 ||
            xv < 0.0) {
            st = hs_fail(err, HS_EINPUT, "%s:%d: expected a diameter >= 0 and a %s >= 0", path,
                         lineno, is_cdf ? "cdf" : "density");
            break;
        }
        if (n > 0 && !(xv * unit > x[n - 1])) {
            st = hs_fail(err, HS_EINPUT, "%s:%d: diameters must increase", path, lineno);
            break;
        }
        if (is_cdf && n > 0 && yv < y[n - 1]) {
            st = hs_fail(err, HS_EINPUT, "%s:%d: cdf must not decrease", path, lineno);
            break;
        }
        if (n == cap) {
            cap *= 2;
            double *gx = realloc(x, cap * sizeof *x);
            x = gx ? gx : x;
            double *gy = gx ? realloc(y, cap * sizeof *y) : NULL;
            y = gy ? gy : y;
            if (!gx || !gy) {
                st = hs_fail(err, HS_ERUN, "%s: out of memory at %zu rows", path, n);
                break;
            }
        }
        x[n] = xv * unit;
        y[n] = yv;
        ++n;
    }
    if (got_line < 0)
        st = HS_EINPUT;
    hs_lines_close(&in);
    if (st == HS_OK && n < 2)
        st = hs_fail(err, HS_EINPUT, "%s: needs at least two rows", path);
    if (st == HS_OK) {
        gsl_histogram *h = gsl_histogram_alloc(n - 1);
        gsl_histogram_set_ranges(h, x, n);
        double total = 0.0;
        for (size_t k = 0; k + 1 < n; ++k) {
            h->bin[k] = is_cdf ? y[k + 1] - y[k] : y[k] * (x[k + 1] - x[k]);
            total += h->bin[k];
        }
        if (!(total > 0.0)) {
            st = hs_fail(err, HS_EINPUT, "%s: the table holds no probability", path);
        } else {
            dist->table = gsl_histogram_pdf_alloc(n - 1);
            gsl_histogram_pdf_init(dist->table, h);
        }
        gsl_histogram_free(h);
    }
    free(x);
    free(y);
    return st;
}

static hs_status load_depth(hs_distribution *dist, const char *path, int depth, hs_error *err);

static hs_status load_mixture(hs_distribution *dist, const dist_spec *spec, const hs_keyset *ks,
                              int depth, hs_error *err)
{
    char parts[HS_TEXT_MAX], weights[HS_TEXT_MAX], dir[HS_PATH_MAX];
    snprintf(parts, sizeof parts, "%s", spec->parts);
    snprintf(weights, sizeof weights, "%s", spec->weights);
    hs_dirname(ks->file, dir, sizeof dir);
    size_t n = 1;
    for (const char *c = parts; *c; ++c)
        n += *c == ',';
    dist->parts = calloc(n, sizeof *dist->parts);
    dist->weights = calloc(n, sizeof *dist->weights);
    char *save_p = NULL, *save_w = NULL;
    char *tok = strtok_r(parts, ",", &save_p);
    char *wtok = strtok_r(weights, ",", &save_w);
    double total = 0.0;
    size_t k = 0;
    for (; tok; tok = strtok_r(NULL, ",", &save_p), wtok = strtok_r(NULL, ",", &save_w), ++k) {
        while (isspace((unsigned char)*tok))
            ++tok;
        tok[strcspn(tok, " \t")] = '\0';
        char *end = NULL;
        const double w = wtok ? strtod(wtok, &end) : NAN;
        if (end)
            while (isspace((unsigned char)*end))
                ++end;
        if (!wtok || end == wtok || *end != '\0' || !(w > 0.0) || !isfinite(w))
            return hs_keyset_fail(ks, hs_keyset_find(ks, "distribution", "weights"), err,
                                  "needs one finite weight > 0 per part, a plain number "
                                  "(%zu part%s)",
                                  n, n == 1 ? "" : "s");
        char part_path[HS_PATH_MAX];
        hs_resolve_path(dir, tok, part_path, sizeof part_path);
        dist->n_parts = k + 1;
        hs_status st = load_depth(&dist->parts[k], part_path, depth + 1, err);
        if (st != HS_OK)
            return hs_wrap(err, "%s: part %zu", ks->file, k + 1);
        dist->weights[k] = w;
        total += w;
    }
    if (wtok)
        return hs_keyset_fail(ks, hs_keyset_find(ks, "distribution", "weights"), err,
                              "more weights than parts (%zu part%s)", n, n == 1 ? "" : "s");
    for (size_t q = 0; q < dist->n_parts; ++q)
        dist->weights[q] /= total;
    return HS_OK;
}

static hs_status load_depth(hs_distribution *dist, const char *path, int depth, hs_error *err)
{
    memset(dist, 0, sizeof *dist);
    if (depth > 4)
        return hs_fail(err, HS_EINPUT, "%s: mixtures nested deeper than 4 levels", path);
    dist_spec spec;
    hs_keyset ks;
    hs_status st =
        hs_keyset_init(&ks, dist_keys, sizeof dist_keys / sizeof dist_keys[0], &spec, ".", err);
    if (st == HS_OK)
        st = hs_keyset_load(&ks, path, err);
    if (st != HS_OK)
        return st;
    snprintf(dist->source, sizeof dist->source, "%s", path);
    dist->text = read_text(path);

    for (size_t k = 1; k < ks.n; ++k) {
        const char *name = dist_keys[k].name;
        if (strcmp(name, "d_min") == 0 || strcmp(name, "d_max") == 0)
            continue;
        if (needed(spec.type, name) && !hs_keyset_given(&ks, (int)k))
            return hs_fail(err, HS_EINPUT, "%s: [distribution] %s: required for type = %s", path,
                           name, hs_dist_type_name((hs_dist_type)spec.type));
        if (!needed(spec.type, name) && hs_keyset_given(&ks, (int)k))
            return hs_keyset_fail(&ks, (int)k, err, "does not apply to type = %s (it takes %s%s%s)",
                                  hs_dist_type_name((hs_dist_type)spec.type),
                                  type_keys[spec.type][0], type_keys[spec.type][1] ? ", " : "",
                                  type_keys[spec.type][1] ? type_keys[spec.type][1] : "");
    }

    const int type_key = 0;
    double a = NAN, b = NAN;
    switch ((hs_dist_type)spec.type) {
    case HS_DIST_LOGNORMAL:
        a = spec.median;
        b = spec.sigma_ln;
        break;
    case HS_DIST_NORMAL:
        a = spec.mean;
        b = spec.sd;
        break;
    case HS_DIST_UNIFORM:
        a = spec.min;
        b = spec.max;
        break;
    case HS_DIST_WEIBULL:
        a = spec.scale;
        b = spec.shape;
        break;
    case HS_DIST_MONODISPERSE:
        a = spec.d;
        b = 0.0;
        break;
    case HS_DIST_TABULATED:
    case HS_DIST_MIXTURE:
        break;
    }
    if (spec.type == HS_DIST_TABULATED) {
        dist->type = HS_DIST_TABULATED;
        st = load_table(dist, spec.file, err);
    } else if (spec.type == HS_DIST_MIXTURE) {
        dist->type = HS_DIST_MIXTURE;
        st = load_mixture(dist, &spec, &ks, depth, err);
    } else {
        char *text = dist->text;
        dist->text = NULL;
        st = hs_dist_make(dist, (hs_dist_type)spec.type, a, b, err);
        dist->text = text;
        snprintf(dist->source, sizeof dist->source, "%s", path);
        if (st != HS_OK)
            return hs_keyset_fail(&ks, type_key, err, "%s", err->msg);
    }
    if (st != HS_OK)
        return st;
    const double lo = isnan(spec.d_min) ? 0.0 : spec.d_min;
    const double hi = isnan(spec.d_max) ? INFINITY : spec.d_max;
    st = hs_dist_truncate(dist, lo, hi, err);
    if (st != HS_OK)
        return hs_keyset_fail(
            &ks, hs_keyset_find(&ks, "distribution", isnan(spec.d_min) ? "d_max" : "d_min"), err,
            "%s", err->msg);
    return HS_OK;
}

hs_status hs_dist_load(hs_distribution *d, const char *path, hs_error *err)
{
    hs_status st = load_depth(d, path, 0, err);
    if (st == HS_OK && hs_gsl_error_take(err, path))
        st = HS_EINPUT;
    if (st != HS_OK)
        hs_dist_free(d);
    return st;
}
