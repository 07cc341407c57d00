/* hotspot reduce run.h5 [-o DIR] [--snapshot N] [--bin K] [--offset K]
 *                [--bands LO:HI,...] [--subgrid TABLE.h5|off] [--resolve N]
 * hotspot compare a.h5 b.h5 [-o DIR] [--labels A,B] [same options]
 * The reduction (DESIGN §9): histogram.csv, metrics.json, hotspots.csv of
 * one run; compare.json and the figures of two. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "hotspot/compare.h"

typedef struct {
    const char *files[2];
    size_t n_files;
    const char *dir;
    long snapshot;
    char labels[2][64];
    hs_reduce_options opt;
    const char *subgrid; /* the table's file, NULL: off */
    hs_subgrid_table table;
    bool help;
} reduce_args;

/* Load the table --subgrid names (if any) into a->table for a->opt. */
static hs_status load_table(reduce_args *a, hs_error *err)
{
    if (!a->subgrid)
        return HS_OK;
    hs_status st = hs_subgrid_table_read(a->subgrid, &a->table, err);
    if (st == HS_OK) {
        a->opt.subgrid = &a->table;
        a->opt.subgrid_path = a->subgrid;
    }
    return st;
}

static hs_status parse_bands(const char *text, hs_reduce_options *o, hs_error *err)
{
    char buf[512];
    snprintf(buf, sizeof buf, "%s", text);
    o->n_bands = 0;
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        char *colon = strchr(tok, ':'), *end1, *end2;
        if (!colon || o->n_bands == HS_MAX_BANDS)
            return hs_fail(err, HS_EINPUT,
                           "--bands %s: expected up to %d bands LO:HI in K (HI may be inf), comma "
                           "separated",
                           text, HS_MAX_BANDS);
        *colon = '\0';
        const double lo = strtod(tok, &end1), hi = strtod(colon + 1, &end2);
        if (*end1 != '\0' || *end2 != '\0' || end1 == tok || end2 == colon + 1)
            return hs_fail(err, HS_EINPUT, "--bands %s: '%s:%s' is not LO:HI in K", text, tok,
                           colon + 1);
        o->band_lo[o->n_bands] = lo;
        o->band_hi[o->n_bands++] = hi;
    }
    return hs_reduce_options_check(o, err);
}

static hs_status parse(int argc, char **argv, size_t want_files, reduce_args *a, hs_error *err)
{
    memset(a, 0, sizeof *a);
    a->snapshot = -1;
    snprintf(a->labels[0], sizeof a->labels[0], "a");
    snprintf(a->labels[1], sizeof a->labels[1], "b");
    hs_reduce_options_default(&a->opt);
    for (int k = 1; k < argc; ++k) {
        const char *arg = argv[k], *val = k + 1 < argc ? argv[k + 1] : NULL;
        char *end = NULL;
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            a->help = true;
        } else if (strcmp(arg, "-o") == 0 && val) {
            a->dir = argv[++k];
        } else if (strcmp(arg, "--snapshot") == 0 && val) {
            a->snapshot = strtol(argv[++k], &end, 10);
            if (*end != '\0' || a->snapshot < 0)
                return hs_fail(err, HS_EINPUT, "--snapshot %s: expected an index >= 0", val);
        } else if (strcmp(arg, "--bin") == 0 && val) {
            a->opt.bin_width = strtod(argv[++k], &end);
            if (*end != '\0' || !(a->opt.bin_width > 0.0))
                return hs_fail(err, HS_EINPUT, "--bin %s: expected a bin width > 0 K", val);
        } else if (strcmp(arg, "--offset") == 0 && val) {
            a->opt.threshold_offset = strtod(argv[++k], &end);
            if (*end != '\0' || !isfinite(a->opt.threshold_offset))
                return hs_fail(err, HS_EINPUT, "--offset %s: expected K above the bulk", val);
        } else if (strcmp(arg, "--subgrid") == 0 && val) {
            a->subgrid = strcmp(val, "off") == 0 ? NULL : val;
            ++k;
        } else if (strcmp(arg, "--resolve") == 0 && val) {
            a->opt.subgrid_resolve = strtod(argv[++k], &end);
            if (*end != '\0' || !(a->opt.subgrid_resolve > 0.0 && a->opt.subgrid_resolve <= 1e3))
                return hs_fail(err, HS_EINPUT,
                               "--resolve %s: expected cells across, 0 < N <= 1000 (the model "
                               "takes the pores under N cells across)",
                               val);
        } else if (strcmp(arg, "--bands") == 0 && val) {
            hs_status st = parse_bands(argv[++k], &a->opt, err);
            if (st != HS_OK)
                return st;
        } else if (want_files == 2 && strcmp(arg, "--labels") == 0 && val) {
            const char *comma = strchr(val, ',');
            if (!comma || comma == val || !comma[1] || strchr(comma + 1, ',') ||
                strpbrk(val, " \"\\/"))
                return hs_fail(err, HS_EINPUT, "--labels %s: expected two names A,B", val);
            snprintf(a->labels[0], sizeof a->labels[0], "%.*s", (int)(comma - val), val);
            snprintf(a->labels[1], sizeof a->labels[1], "%s", comma + 1);
            ++k;
        } else if (arg[0] != '-' && a->n_files < want_files) {
            a->files[a->n_files++] = arg;
        } else {
            return hs_fail(err, HS_EINPUT, "unexpected argument %s (see hotspot %s --help)", arg,
                           argv[0]);
        }
    }
    if (!a->help && a->n_files != want_files)
        return hs_fail(err, HS_EINPUT, "expected %zu run file%s (see hotspot %s --help)",
                       want_files, want_files > 1 ? "s" : "", argv[0]);
    return hs_reduce_options_check(&a->opt, err);
}

static void print_metrics(const char *label, const hs_reduced_run *r)
{
    char why[HS_ERROR_MSG + 128];
    if (hs_reduced_run_incomplete(r, why, sizeof why))
        fprintf(stderr, "hotspot: warning: %s: %s\n", r->path, why);
    const hs_metrics *m = &r->metrics;
    printf("%-6s snapshot %ld at %.4g ns: shocked area %.4g um^2, bulk T %.2f K, hot area %.4g "
           "um^2 (T >= %.2f K), potency %.5g K um^2, excess %.5g K um^2, %zu hot spots\n",
           label, r->snap.snapshot, 1e9 * r->snap.time, 1e12 * m->shocked_area, m->bulk_T,
           1e12 * m->hot_area, m->threshold, 1e12 * m->potency, 1e12 * m->excess_potency,
           r->spots.n);
    for (size_t k = 0; k < m->n_bands; ++k)
        printf("       band %4.0f-%-4.0f K: area %.4g um^2, potency %.5g K um^2\n", m->band[k].lo,
               m->band[k].hi, 1e12 * m->band[k].area, 1e12 * m->band[k].potency);
    printf("       excess heat: plastic %.3g, viscous %.3g (fractions %.3f / %.3f)\n",
           m->heat_plastic, m->heat_viscous, m->plastic_fraction, m->viscous_fraction);
    hs_cli_print_subgrid(r);
}

void hs_cli_print_subgrid(const hs_reduced_run *r)
{
    if (!r->subgrid)
        return;
    const hs_subgrid_stats *x = &r->sub.stats;
    printf("       sub-grid: %zu unresolved pores, %zu shocked, %zu neighbourhoods (%zu scaled "
           "down, %zu outside the table); heat %.4g J/m in them, the table asked %.4g, placed "
           "%.4g; mean lift to the table's bulk %.2f K\n",
           x->unresolved, x->shocked, x->groups, x->scaled, x->clamped, x->heat_solver,
           x->heat_table, x->heat_placed, x->lifted ? x->lift_sum / (double)x->lifted : 0.0);
    printf("       resolved: hot area %.4g um^2, potency %.5g K um^2, %zu hot spots; sub-grid: "
           "hot area %.4g um^2, potency %.5g K um^2, %zu hot spots\n",
           1e12 * r->part_resolved.hot_area, 1e12 * r->part_resolved.potency, r->spots_resolved,
           1e12 * r->part_subgrid.hot_area, 1e12 * r->part_subgrid.potency, r->spots_subgrid);
}

int hs_cmd_reduce(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    reduce_args a;
    hs_status st = parse(argc, argv, 1, &a, &err);
    if (st == HS_OK && a.help) {
        printf("usage: hotspot reduce run.h5 [-o DIR] [--snapshot N] [--bin K] [--offset K]\n"
               "                      [--bands LO:HI,...] [--subgrid TABLE.h5|off] [--resolve N]\n"
               "  Temperature histogram of the shocked HNS (void and unshocked material\n"
               "  excluded), potency, bands and hot spots of one snapshot (default: the\n"
               "  shock's arrival at the free surface): DIR/histogram.csv, metrics.json,\n"
               "  hotspots.csv (DIR: reduce). Defaults: --bin 8.5 --offset 50\n"
               "  --bands 400:600,600:1000,1000:inf. --subgrid TABLE.h5 (from hotspot study\n"
               "  subgrid) gives the unresolved pores the table's hot spots; default off.\n"
               "  --resolve N: the model takes the pores under N cells across (default: the\n"
               "  run's [mesh] resolve; the solver's own hot spots of the others are kept).\n");
        return 0;
    }
    if (st == HS_OK)
        st = load_table(&a, &err);
    if (st != HS_OK)
        return hs_cli_fail("reduce", &err);
    hs_reduced_run r;
    st = hs_reduce_run(a.files[0], a.snapshot, &a.opt, &r, &err);
    if (st != HS_OK) {
        hs_subgrid_table_free(&a.table);
        return hs_cli_fail("reduce", &err);
    }
    const char *dir = a.dir ? a.dir : "reduce";
    st = hs_reduced_run_write(&r, &a.opt, dir, &err);
    if (st == HS_OK) {
        print_metrics("run", &r);
        printf("wrote %s/histogram.csv, %s/metrics.json, %s/hotspots.csv\n", dir, dir, dir);
    }
    hs_reduced_run_free(&r);
    hs_subgrid_table_free(&a.table);
    return st == HS_OK ? 0 : hs_cli_fail("reduce", &err);
}

hs_status hs_cli_compare(const char *file_a, const char *label_a, const char *file_b,
                   const char *label_b, long snapshot, const hs_reduce_options *o,
                   const char *dir, hs_comparison *c, hs_reduced_run *ra, hs_reduced_run *rb,
                   hs_error *err)
{
    hs_status st = hs_reduce_run(file_a, snapshot, o, ra, err);
    if (st != HS_OK)
        return st;
    if ((st = hs_reduce_run(file_b, snapshot, o, rb, err)) != HS_OK) {
        hs_reduced_run_free(ra);
        return st;
    }
    if (ra->view.nx != rb->view.nx || ra->view.ny != rb->view.ny || ra->view.dx != rb->view.dx)
        st = hs_fail(err, HS_EINPUT, "compare: %s and %s are on different meshes", file_a, file_b);
    if (st == HS_OK) {
        hs_compare(ra, rb, c);
        char sub_a[HS_PATH_MAX], sub_b[HS_PATH_MAX];
        snprintf(sub_a, sizeof sub_a, "%s/%s", dir, label_a);
        snprintf(sub_b, sizeof sub_b, "%s/%s", dir, label_b);
        st = hs_compare_write(ra, label_a, rb, label_b, c, o, dir, err);
        if (st == HS_OK)
            st = hs_reduced_run_write(ra, o, sub_a, err);
        if (st == HS_OK)
            st = hs_reduced_run_write(rb, o, sub_b, err);
    }
    if (st != HS_OK) {
        hs_reduced_run_free(ra);
        hs_reduced_run_free(rb);
    }
    return st;
}

int hs_cmd_compare(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    reduce_args a;
    hs_status st = parse(argc, argv, 2, &a, &err);
    if (st == HS_OK && a.help) {
        printf("usage: hotspot compare a.h5 b.h5 [-o DIR] [--labels A,B] [--snapshot N]\n"
               "                       [--bin K] [--offset K] [--bands LO:HI,...] [--subgrid T]\n"
               "                       [--resolve N]\n"
               "  Both runs reduced (DIR/A/, DIR/B/), and DIR/compare.json (each run's\n"
               "  metrics, band-area differences, potency ratio b/a, 1-Wasserstein distance\n"
               "  of the histograms) with DIR/histograms.png, histograms-log.png,\n"
               "  temperature-maps.png, hotspot-sizes.png and histograms-maps.png (the\n"
               "  paper's Fig. 7: both histograms, the maps as insets) (DIR: compare).\n"
               "  The maps show the solver's temperatures, on one colour scale.\n"
               "  --subgrid TABLE.h5|off and --resolve N as for hotspot reduce.\n");
        return 0;
    }
    if (st == HS_OK)
        st = load_table(&a, &err);
    if (st != HS_OK)
        return hs_cli_fail("compare", &err);
    const char *dir = a.dir ? a.dir : "compare";
    hs_comparison c;
    hs_reduced_run ra, rb;
    st = hs_cli_compare(a.files[0], a.labels[0], a.files[1], a.labels[1], a.snapshot, &a.opt, dir,
                        &c, &ra, &rb, &err);
    if (st != HS_OK) {
        hs_subgrid_table_free(&a.table);
        return hs_cli_fail("compare", &err);
    }
    print_metrics(a.labels[0], &ra);
    print_metrics(a.labels[1], &rb);
    printf("potency ratio %s/%s %.4f, excess %.4f, 1-Wasserstein %.3f K\n", a.labels[1],
           a.labels[0], c.potency_ratio, c.excess_potency_ratio, c.wasserstein);
    printf("wrote %s/compare.json and figures\n", dir);
    hs_reduced_run_free(&ra);
    hs_reduced_run_free(&rb);
    hs_subgrid_table_free(&a.table);
    return 0;
}
