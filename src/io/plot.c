/* Figures with PLplot (pngcairo): the microstructure, line plots,
 * temperature maps, and the two together (the paper's Fig. 7). */
#include "hotspot/io/plot.h"

#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <plplot/plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/io/outputs.h"
#include "hotspot/keys.h"

int hs_plot_available(void)
{
    /* plgDevs fills caller-owned arrays of *n entries. */
    enum { MAX_DEVICES = 256 };
    const char *menu_store[MAX_DEVICES], *name_store[MAX_DEVICES];
    const char **menus = menu_store, **names = name_store;
    int n = MAX_DEVICES;
    plgDevs(&menus, &names, &n);
    for (int k = 0; k < n; ++k)
        if (strcmp(names[k], "pngcairo") == 0)
            return 1;
    return 0;
}

/* PLplot reports an error through process-wide handlers that take no
 * pointer of ours (plsabort, plsexit), else prints it and goes on without
 * the operation, or exits: the figure being drawn and its first error are
 * kept here. One figure at a time, as PLplot draws on one global stream. */
static struct {
    char path[HS_PATH_MAX + 32];
    char error[HS_ERROR_MSG];
    char quiet[2048]; /* plsError's buffer: PLplot writes its message there, not
                         to stderr (its messages are under 1024 characters) */
} figure;

/* A message on one line: newlines to spaces, trailing blanks dropped. */
static void one_line(char *s)
{
    for (char *c = s; *c; ++c)
        if (*c == '\n' || *c == '\r')
            *c = ' ';
    for (size_t n = strlen(s); n > 0 && s[n - 1] == ' '; --n)
        s[n - 1] = '\0';
}

/* plabort: PLplot skipped an operation; the figure fails at its end. */
static void plplot_abort(PLCHAR_VECTOR msg)
{
    if (figure.error[0])
        return;
    snprintf(figure.error, sizeof figure.error, "%s", msg && msg[0] ? msg : "an operation failed");
    one_line(figure.error);
}

/* plexit: PLplot exits when this returns, and a longjmp out of its
 * half-done call would leave its stream undefined; so the exit is ours:
 * one line, the unfinished outputs removed, status 1 (a run failure). */
static int plplot_exit(PLCHAR_VECTOR msg)
{
    char line[HS_ERROR_MSG];
    snprintf(line, sizeof line, "%s", msg && msg[0] ? msg : "fatal error");
    one_line(line);
    fprintf(stderr, "hotspot: %s: PLplot: %s (unfinished outputs removed)\n", figure.path, line);
    hs_outputs_remove_temporaries();
    exit(1);
}

static hs_status begin(const char *path, int width_px, int height_px, hs_error *err)
{
    if (!hs_plot_available())
        return hs_fail(err, HS_ERUN,
                       "%s: PLplot has no pngcairo driver (install plplot-driver-cairo)", path);
    /* PLplot retries a file it cannot open, printing each try, then exits:
     * the file is tried here first */
    FILE *f = fopen(path, "wb");
    if (!f)
        return hs_fail(err, HS_ERUN, "%s: cannot write: %s", path, strerror(errno));
    fclose(f);
    snprintf(figure.path, sizeof figure.path, "%s", path);
    figure.error[0] = '\0';
    plsabort(plplot_abort);
    plsexit(plplot_exit);
    plsError(NULL, figure.quiet); /* the stream's: plend clears it */
    plsdev("pngcairo");
    plsfnam(path);
    char geometry[32];
    snprintf(geometry, sizeof geometry, "%dx%d", width_px, height_px);
    plsetopt("geometry", geometry);
    plscolbg(255, 255, 255);
    plscol0(15, 0, 0, 0);    /* axes and text */
    plscol0(1, 200, 30, 30); /* red */
    plscol0(9, 30, 60, 200); /* blue */
    plscol0(3, 20, 140, 40); /* green */
    plinit();
    plcol0(15);
    return HS_OK;
}

/* End the plot and check it: no operation PLplot skipped, and the file it
 * wrote whole. PLplot reports no write errors (a full disk or a file-size
 * limit leaves a truncated PNG behind), so the file must start with PNG's
 * signature and end with its IEND chunk. */
static hs_status finish(const char *path, hs_error *err)
{
    plend();
    if (figure.error[0])
        return hs_fail(err, HS_ERUN, "%s: PLplot: %s", path, figure.error);
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    static const unsigned char iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
    unsigned char head[8], tail[12];
    FILE *f = fopen(path, "rb");
    bool whole = f && fread(head, 1, 8, f) == 8 && memcmp(head, signature, 8) == 0 &&
                 fseek(f, -12, SEEK_END) == 0 && fread(tail, 1, 12, f) == 12 &&
                 memcmp(tail, iend, 12) == 0;
    if (f)
        fclose(f);
    if (!whole)
        return hs_fail(err, HS_ERUN, "%s: the PNG was not written whole (disk full or a file-size "
                       "limit?)", path);
    return HS_OK;
}

/* The title over the frame: one line, or two where it holds a '\n' (the
 * second smaller: the runs or the packing it shows). */
static void title(const char *t)
{
    const char *nl = t ? strchr(t, '\n') : NULL;
    if (!nl) {
        plmtex("t", 2.0, 0.5, 0.5, t ? t : "");
        return;
    }
    char first[HS_ERROR_MSG];
    snprintf(first, sizeof first, "%.*s", (int)(nl - t), t);
    plmtex("t", 3.2, 0.5, 0.5, first);
    plschr(0.0, 0.85);
    plmtex("t", 1.9, 0.5, 0.5, nl + 1);
    plschr(0.0, 1.0);
}

/* The packing a micro figure shows: its cell and, for sampled pores, seed. */
static void packing_name(const hs_micro *m, char *out, size_t size)
{
    if (m->dist.source[0])
        snprintf(out, size, "%.3g nm cells, seed %lu", 1e9 * m->mesh.dx, m->seed);
    else
        snprintf(out, size, "%.3g nm cells, pores from a list", 1e9 * m->mesh.dx);
}

/* A matrix drawn on the colour scale lo..hi: plimage would stretch the
 * scale to the data's own range, so a map with no cell at hi (or none at
 * lo) would not match its colour bar, nor two maps each other. */
static void image_on_scale(const double **cols, size_t nx, size_t ny, double x0, double x1,
                           double y0, double y1, double lo, double hi)
{
    plimagefr(cols, (PLINT)nx, (PLINT)ny, x0, x1, y0, y1, lo, hi, lo, hi, NULL, NULL);
}

hs_status hs_plot_slab(const char *path, const hs_micro *m, hs_error *err)
{
    const size_t nx = m->mesh.nx, ny = m->mesh.ny;
    if (!m->void_fraction)
        return hs_fail(err, HS_ERUN, "%s: no void fraction to plot", path);
    const double w_um = m->width * 1e6, h_um = m->height * 1e6;
    const int height_px = 1000;
    const int width_px = (int)fmax(300.0, round(height_px * w_um / h_um * 1.25));
    hs_status st = begin(path, width_px, height_px, err);
    if (st != HS_OK)
        return st;
    double *store = malloc(nx * ny * sizeof *store);
    const double **cols = malloc(nx * sizeof *cols);
    for (size_t i = 0; i < nx; ++i) {
        for (size_t j = 0; j < ny; ++j)
            store[i * ny + j] = m->void_fraction[j * nx + i];
        cols[i] = &store[i * ny];
    }
    const double pos[2] = {0.0, 1.0}, r[2] = {0.93, 0.08}, g[2] = {0.86, 0.08}, b[2] = {0.70, 0.14};
    plscmap1l(1, 2, pos, r, g, b, NULL);
    plenv(0.0, w_um, 0.0, h_um, 1, 0);
    image_on_scale(cols, nx, ny, 0.0, w_um, 0.0, h_um, 0.0, 1.0);
    plcol0(15);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    char packing[96], text[256];
    packing_name(m, packing, sizeof packing);
    snprintf(text, sizeof text, "%zu pores, porosity %.4f (target %.4f)\n%s", m->n,
             m->porosity_packed, m->porosity_target, packing);
    pllab("x (#gmm)", "y (#gmm), shock direction", "");
    title(text);
    const hs_status done = finish(path, err);
    free(cols);
    free(store);
    return done;
}

hs_status hs_plot_sizes(const char *path, const hs_micro *m, hs_error *err)
{
    const hs_micro_stats *s = &m->stats;
    if (s->n_bins == 0)
        return hs_fail(err, HS_ERUN, "%s: no size histogram to plot", path);
    hs_status st = begin(path, 900, 600, err);
    if (st != HS_OK)
        return st;
    const double x0 = log10(s->bin_lo[0] * 1e9), x1 = log10(s->bin_hi[s->n_bins - 1] * 1e9);
    double ymax = 1.0;
    for (size_t b = 0; b < s->n_bins; ++b)
        ymax = fmax(ymax, fmax(s->count[b], s->expected[b]));
    plenv(x0, x1, 0.0, 1.15 * ymax, 0, 10);
    double xs[2 * HS_SIZE_BINS + 2], ys[2 * HS_SIZE_BINS + 2];
    size_t n = 0;
    xs[n] = x0;
    ys[n++] = 0.0;
    for (size_t b = 0; b < s->n_bins; ++b) {
        xs[n] = log10(s->bin_lo[b] * 1e9);
        ys[n++] = s->count[b];
        xs[n] = log10(s->bin_hi[b] * 1e9);
        ys[n++] = s->count[b];
    }
    xs[n] = x1;
    ys[n++] = 0.0;
    plcol0(9);
    plwidth(2.0);
    plline((PLINT)n, xs, ys);
    if (m->dist.source[0]) {
        double xc[HS_SIZE_BINS], yc[HS_SIZE_BINS];
        for (size_t b = 0; b < s->n_bins; ++b) {
            xc[b] = 0.5 * (log10(s->bin_lo[b] * 1e9) + log10(s->bin_hi[b] * 1e9));
            yc[b] = s->expected[b];
        }
        plcol0(1);
        plline((PLINT)s->n_bins, xc, yc);
        plpoin((PLINT)s->n_bins, xc, yc, 17);
    }
    plwidth(1.0);
    plcol0(15);
    char packing[96], text[256];
    packing_name(m, packing, sizeof packing);
    snprintf(text, sizeof text, "%zu pores placed (blue) vs target (red), KS D = %.4f\n%s", m->n,
             s->ks_distance, packing);
    pllab("pore diameter (nm)", "pores per bin", "");
    title(text);
    return finish(path, err);
}

static double axis_value(double v, int log_axis)
{
    return log_axis ? (v > 0.0 ? log10(v) : NAN) : v;
}

/* One legend entry at height ly: the series' line from lx0 to lx1 (or its
 * marker at lx1), its label from text_x, in world coordinates; text at
 * scale `text`. */
static void legend_entry(const hs_plot_series *s, double lx0, double lx1, double ly, double text_x,
                         double text)
{
    const double lx[2] = {lx0, lx1}, lyy[2] = {ly, ly};
    plcol0(s->colour);
    pllsty(s->style >= 1 && s->style <= 8 ? s->style : 1);
    plwidth(2.0);
    if (s->marker > 0)
        plpoin(1, &lx[1], &lyy[1], s->marker);
    else
        plline(2, lx, lyy);
    pllsty(1);
    plwidth(1.0);
    plcol0(15);
    plschr(0.0, 0.8 * text);
    plptex(text_x, ly, 1.0, 0.0, 0.0, s->label);
    plschr(0.0, text);
}

/* The series' extent in axis units (log10 on a log axis) and the window's
 * height around it: room above for the legend. */
typedef struct {
    double x0, x1, y0, y1, pad; /* the data (x widened for markers); a 20th of its height */
    double wy0, wy1;            /* the window's bottom and top */
} extent;

static bool lines_extent(const hs_plot_axes *axes, const hs_plot_series *series, size_t n_series,
                         extent *e)
{
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (size_t s = 0; s < n_series; ++s)
        for (size_t k = 0; k < series[s].n; ++k) {
            const double x = axis_value(series[s].x[k], axes->log_x);
            const double y = axis_value(series[s].y[k], axes->log_y);
            if (!isfinite(x) || !isfinite(y))
                continue;
            x0 = fmin(x0, x), x1 = fmax(x1, x), y0 = fmin(y0, y), y1 = fmax(y1, y);
        }
    if (!(x1 > x0))
        x1 = x0 + 1.0;
    if (!(y1 > y0))
        y1 = y0 + 1.0;
    if (!isfinite(x0) || !isfinite(y0))
        return false;
    /* markers at the ends of the data stay inside the frame */
    bool markers = false;
    for (size_t s = 0; s < n_series; ++s)
        markers = markers || series[s].marker > 0;
    if (markers) {
        const double dx = 0.05 * (x1 - x0);
        x0 -= dx;
        x1 += dx;
    }
    const double pad = 0.05 * (y1 - y0);
    *e = (extent){x0, x1, y0, y1, pad, axes->log_y ? y0 - pad : fmin(0.0, y0), y1 + 3.0 * pad};
    return true;
}

/* The highest point of the lines (axis units) over x in [xa, xb], a line's
 * segment counting by its ends: where an inset can go. -INF: none. */
static double lines_top(const hs_plot_axes *axes, const hs_plot_series *series, size_t n_series,
                        double xa, double xb)
{
    double top = -INFINITY;
    for (size_t s = 0; s < n_series; ++s) {
        double px = NAN, py = NAN;
        for (size_t k = 0; k < series[s].n; ++k) {
            const double x = axis_value(series[s].x[k], axes->log_x);
            const double y = axis_value(series[s].y[k], axes->log_y);
            if (!isfinite(x) || !isfinite(y)) {
                px = py = NAN;
                continue;
            }
            if (x >= xa && x <= xb)
                top = fmax(top, y);
            if (series[s].marker == 0 && isfinite(px) && fmin(px, x) <= xb && fmax(px, x) >= xa)
                top = fmax(top, fmax(py, y));
            px = x, py = y;
        }
    }
    return top;
}

/* The series in the current window, each run of plottable points its own
 * line: a gap (a zero on a log axis, a NaN) is not bridged. With
 * legend_inside, an entry per labelled series, top right in the frame. */
static hs_status draw_series(const char *path, const hs_plot_axes *axes,
                             const hs_plot_series *series, size_t n_series, const extent *e,
                             bool legend_inside, hs_error *err)
{
    double *xs = NULL, *ys = NULL;
    size_t cap = 0;
    size_t row = 0; /* of the legend */
    for (size_t s = 0; s < n_series; ++s) {
        if (series[s].n > cap) {
            cap = series[s].n;
            double *nx = realloc(xs, cap * sizeof *xs), *ny = nx ? realloc(ys, cap * sizeof *ys) : NULL;
            if (!nx || !ny) {
                free(nx ? nx : xs);
                free(ys);
                return hs_fail(err, HS_ERUN, "%s: out of memory", path);
            }
            xs = nx, ys = ny;
        }
        plcol0(series[s].colour);
        pllsty(series[s].style >= 1 && series[s].style <= 8 ? series[s].style : 1);
        plwidth(2.0);
        size_t n = 0;
        for (size_t k = 0; k <= series[s].n; ++k) {
            const double x = k < series[s].n ? axis_value(series[s].x[k], axes->log_x) : NAN;
            const double y = k < series[s].n ? axis_value(series[s].y[k], axes->log_y) : NAN;
            if (isfinite(x) && isfinite(y)) {
                xs[n] = x, ys[n++] = y;
                continue;
            }
            if (n > 0 && series[s].marker > 0)
                plpoin((PLINT)n, xs, ys, series[s].marker);
            else if (n > 1)
                plline((PLINT)n, xs, ys);
            n = 0;
        }
        pllsty(1);
        plwidth(1.0);
        /* legend entry: a short line and the label, one per row (none for
         * a series without a label: a second line of the same kind) */
        if (!series[s].label || !legend_inside)
            continue;
        const double x0 = e->x0, x1 = e->x1, y0 = e->y0, y1 = e->y1, pad = e->pad;
        legend_entry(&series[s], x0 + 0.62 * (x1 - x0), x0 + 0.68 * (x1 - x0),
                     y1 + 2.5 * pad - (double)row++ * 0.045 * (y1 - y0 + 3.0 * pad),
                     x0 + 0.69 * (x1 - x0), 1.0);
    }
    free(xs);
    free(ys);
    plcol0(15);
    return HS_OK;
}

static const char *box_options(int log_axis, bool y)
{
    return log_axis ? (y ? "bcnstvl" : "bcnstl") : (y ? "bcnstv" : "bcnst");
}

hs_status hs_plot_lines(const char *path, const hs_plot_axes *axes, const hs_plot_series *series,
                        size_t n_series, hs_error *err)
{
    extent e;
    if (!lines_extent(axes, series, n_series, &e))
        return hs_fail(err, HS_ERUN, "%s: nothing to plot", path);
    hs_status st = begin(path, 1000, 700, err);
    if (st != HS_OK)
        return st;
    if (axes->legend_right) { /* the frame on the left, the legend in the margin */
        pladv(0);
        plvpor(0.1, 0.74, 0.12, 0.9);
        plwind(e.x0, e.x1, e.wy0, e.wy1);
        plcol0(15);
        plbox(box_options(axes->log_x, false), 0.0, 0, box_options(axes->log_y, true), 0.0, 0);
    }
    else
        plenv(e.x0, e.x1, e.wy0, e.wy1, 0, (axes->log_x ? 10 : 0) + (axes->log_y ? 20 : 0));
    if ((st = draw_series(path, axes, series, n_series, &e, !axes->legend_right, err)) != HS_OK) {
        plend();
        return st;
    }
    pllab(axes->x_label, axes->y_label, "");
    title(axes->title);
    if (axes->legend_right) { /* one entry per labelled series, top down */
        plvpor(0.76, 0.99, 0.12, 0.9);
        plwind(0.0, 1.0, 0.0, 1.0);
        size_t row = 0;
        for (size_t s = 0; s < n_series; ++s) {
            if (!series[s].label)
                continue;
            legend_entry(&series[s], 0.02, 0.12, 0.97 - (double)row++ * 0.06, 0.17, 1.0);
        }
    }
    return finish(path, err);
}

typedef struct {
    double h; /* cell size in um */
} grid_map;

static void cell_centre(PLFLT i, PLFLT j, PLFLT *x, PLFLT *y, PLPointer data)
{
    const grid_map *g = data;
    *x = (i + 0.5) * g->h;
    *y = (j + 0.5) * g->h;
}

/* Where maps go: a box of the page (normalized), their text at a scale;
 * with keys (insets, the legend of the lines under them) map m's label
 * follows a sample of series m's line, else it is followed by the colour
 * range. */
typedef struct {
    double x0, x1, y0, y1;
    double text;
    const hs_plot_series *keys;
} map_box;

/* The maps side by side in the box (86% of its width), their one colour
 * bar at its right: they share the scale T_lo..T_hi. */
static hs_status draw_maps(const char *path, const hs_plot_map_set *set, const map_box *b,
                           hs_error *err)
{
    const size_t nx = set->nx, ny = set->ny, n_maps = set->n_maps;
    const double T_lo = set->T_lo, T_hi = set->T_hi;
    const double w_um = (double)nx * set->dx * 1e6, h_um = (double)ny * set->dx * 1e6;
    double *store = malloc(nx * ny * sizeof *store), *vstore = malloc(nx * ny * sizeof *vstore);
    const double **cols = malloc(nx * sizeof *cols), **vcols = malloc(nx * sizeof *vcols);
    if (!store || !vstore || !cols || !vcols) {
        free(store), free(vstore), free(cols), free(vcols);
        return hs_fail(err, HS_ERUN, "%s: out of memory", path);
    }
    /* dark for void, then blue - yellow - red - white for temperature */
    const double pos[5] = {0.0, 0.001, 0.35, 0.7, 1.0};
    const double r[5] = {0.05, 0.15, 0.95, 0.85, 1.0}, g[5] = {0.05, 0.25, 0.85, 0.15, 1.0},
                 bl[5] = {0.05, 0.65, 0.20, 0.05, 1.0};
    plscmap1l(1, 5, pos, r, g, bl, NULL);
    grid_map gm = {set->dx * 1e6};
    const double bw = b->x1 - b->x0, bh = b->y1 - b->y0;
    const double pw = 0.86 * bw / (double)n_maps; /* each map's share of the box */
    plschr(0.0, b->text);
    for (size_t m = 0; m < n_maps; ++m) {
        const hs_plot_map *map = &set->maps[m];
        for (size_t i = 0; i < nx; ++i) {
            for (size_t j = 0; j < ny; ++j) {
                const size_t k = j * nx + i;
                const double phi = 1.0 - map->void_fraction[k];
                const double t = fmin(fmax(map->temperature[k], T_lo), T_hi);
                /* a void cell shows at the bottom of the map */
                store[i * ny + j] = phi < 0.5 ? T_lo - 1e-3 * (T_hi - T_lo) : t;
                vstore[i * ny + j] = map->void_fraction[k];
            }
            cols[i] = &store[i * ny];
            vcols[i] = &vstore[i * ny];
        }
        /* y length over x length */
        plvpas(b->x0 + (double)m * pw + 0.2 * pw, b->x0 + (double)(m + 1) * pw - 0.03 * pw,
               b->y0 + 0.14 * bh, b->y0 + 0.9 * bh, h_um / w_um);
        plwind(0.0, w_um, 0.0, h_um);
        image_on_scale(cols, nx, ny, 0.0, w_um, 0.0, h_um, T_lo - 1e-3 * (T_hi - T_lo), T_hi);
        const double level = 0.5;
        plcol0(15);
        plwidth(0.5);
        plcont(vcols, (PLINT)nx, (PLINT)ny, 1, (PLINT)nx, 1, (PLINT)ny, &level, 1, cell_centre, &gm);
        plwidth(1.0);
        /* insets share their y axis: it is labelled once */
        const bool y_text = !b->keys || m == 0;
        plbox("bcnst", 0.0, 0, y_text ? "bcnstv" : "bcst", 0.0, 0);
        pllab("x (#gmm)", y_text ? "y (#gmm)" : "", "");
        if (b->keys) { /* its legend entry in a strip over it */
            PLFLT vx0, vx1, vy0, vy1, def, ht, sx0, sx1, sy0, sy1;
            plgvpd(&vx0, &vx1, &vy0, &vy1);
            plgchr(&def, &ht);
            plgspa(&sx0, &sx1, &sy0, &sy1);
            const double ch = ht / (sy1 - sy0); /* a character's height, normalized */
            plvpor(vx0, vx1, vy1 + 0.3 * ch, vy1 + 2.3 * ch);
            plwind(0.0, 1.0, 0.0, 1.0);
            hs_plot_series key = b->keys[m];
            key.label = map->label ? map->label : key.label;
            legend_entry(&key, 0.08, 0.3, 0.5, 0.36, b->text);
        }
        else {
            char label[200];
            snprintf(label, sizeof label, "%s; T %.0f-%.0f K", map->label ? map->label : "", T_lo,
                     T_hi);
            plschr(0.0, 0.8 * b->text);
            plmtex("t", 2.0, 0.5, 0.5, label);
            plschr(0.0, b->text);
        }
    }
    /* one colour bar for all: the maps share their scale */
    enum { BAR = 256 };
    PLFLT bar[2][BAR];
    const PLFLT *bar_cols[2] = {bar[0], bar[1]};
    for (int k = 0; k < BAR; ++k)
        bar[0][k] = bar[1][k] = T_lo + (T_hi - T_lo) * (k + 0.5) / BAR;
    plvpor(b->x0 + 0.885 * bw, b->x0 + 0.905 * bw, b->y0 + 0.14 * bh, b->y0 + 0.9 * bh);
    plwind(0.0, 1.0, T_lo, T_hi);
    image_on_scale(bar_cols, 2, BAR, 0.0, 1.0, T_lo, T_hi, T_lo - 1e-3 * (T_hi - T_lo), T_hi);
    plcol0(15);
    plbox("bc", 0.0, 0, "bcmstv", 0.0, 0);
    if (b->keys) /* an inset's: over the bar, clear of the lines' frame */
        plmtex("t", 1.0, 0.5, 0.5, "T (K)");
    else
        plmtex("r", 4.2, 0.5, 0.5, "T (K)");
    plschr(0.0, 1.0);
    free(store), free(vstore), free(cols), free(vcols);
    return HS_OK;
}

hs_status hs_plot_maps(const char *path, size_t nx, size_t ny, double dx, const hs_plot_map *maps,
                       size_t n_maps, double T_lo, double T_hi, hs_error *err)
{
    const double w_um = (double)nx * dx * 1e6, h_um = (double)ny * dx * 1e6;
    const int height_px = 1000;
    /* the maps share 86% of the width, the colour bar takes the rest */
    const int width_px =
        (int)fmax(700.0, round((double)n_maps * height_px * w_um / h_um * 1.15 / 0.86));
    hs_status st = begin(path, width_px, height_px, err);
    if (st != HS_OK)
        return st;
    pladv(0);
    const hs_plot_map_set set = {nx, ny, dx, maps, n_maps, T_lo, T_hi};
    if ((st = draw_maps(path, &set, &(map_box){0.0, 1.0, 0.0, 1.0, 1.0, NULL}, err)) != HS_OK) {
        plend();
        return st;
    }
    return finish(path, err);
}

hs_status hs_plot_lines_with_maps(const char *path, const hs_plot_axes *axes,
                                  const hs_plot_series *series, size_t n_series,
                                  const hs_plot_map_set *insets, hs_error *err)
{
    if (insets->n_maps > n_series)
        return hs_fail(err, HS_ERUN, "%s: %zu maps for %zu series (each map is keyed by one)", path,
                       insets->n_maps, n_series);
    extent e;
    if (!lines_extent(axes, series, n_series, &e))
        return hs_fail(err, HS_ERUN, "%s: nothing to plot", path);
    /* the insets take the frame's upper part on the side where the lines
     * are lower (on the right for a histogram that falls off at high T),
     * and the window grows upward until the lines pass under them */
    enum { WIDTH_PX = 1500, HEIGHT_PX = 1100 };
    const double share_x = 0.52, share_y = 0.55;
    const double span = share_x * (e.x1 - e.x0);
    const double top_right = lines_top(axes, series, n_series, e.x1 - span, e.x1);
    const double top_left = lines_top(axes, series, n_series, e.x0, e.x0 + span);
    const bool right = top_right <= top_left;
    const double top = right ? top_right : top_left;
    double wy1 = e.wy1;
    /* the lines under the box, a 30th of the height apart; at most 4 x the height */
    if (isfinite(top))
        wy1 = fmin(fmax(wy1, e.wy0 + (top - e.wy0) / (1.0 - share_y - 0.035)),
                   e.wy0 + 4.0 * (e.wy1 - e.wy0));
    hs_status st = begin(path, WIDTH_PX, HEIGHT_PX, err);
    if (st != HS_OK)
        return st;
    pladv(0);
    plvsta();
    plwind(e.x0, e.x1, e.wy0, wy1);
    plcol0(15);
    plbox(box_options(axes->log_x, false), 0.0, 0, box_options(axes->log_y, true), 0.0, 0);
    if ((st = draw_series(path, axes, series, n_series, &e, false, err)) != HS_OK) {
        plend();
        return st;
    }
    pllab(axes->x_label, axes->y_label, "");
    title(axes->title);
    PLFLT fx0, fx1, fy0, fy1; /* the frame, normalized */
    plgvpd(&fx0, &fx1, &fy0, &fy1);
    const double fw = fx1 - fx0, fh = fy1 - fy0;
    /* the box clear of the frame's ticks: the colour bar's labels inside */
    const double bx0 = right ? fx1 - share_x * fw : fx0 + 0.01 * fw;
    const map_box b = {bx0, bx0 + (share_x - 0.05) * fw, fy1 - share_y * fh, fy1 - 0.01 * fh,
                       0.62, series};
    if ((st = draw_maps(path, insets, &b, err)) != HS_OK) {
        plend();
        return st;
    }
    return finish(path, err);
}

hs_status hs_plot_rate_map(const char *path, const hs_plot_rate_map_data *m, hs_error *err)
{
    const size_t nx = m->n_d, ny = m->n_p;
    PLFLT **z = NULL;
    plAlloc2dGrid(&z, (PLINT)nx, (PLINT)ny);
    double *xg = malloc(nx * sizeof *xg), *yg = malloc(ny * sizeof *yg);
    if (!z || !xg || !yg) {
        if (z)
            plFree2dGrid(z, (PLINT)nx, (PLINT)ny);
        free(xg), free(yg);
        return hs_fail(err, HS_ERUN, "%s: out of memory", path);
    }
    double z_lo = INFINITY, z_hi = -INFINITY;
    for (size_t i = 0; i < nx; ++i)
        for (size_t j = 0; j < ny; ++j) {
            const double v = m->rate[j * nx + i];
            z[i][j] = isfinite(v) ? v : 0.0; /* no collapse measured: rate 0 */
            z_lo = fmin(z_lo, z[i][j]);
            z_hi = fmax(z_hi, z[i][j]);
        }
    if (!(z_hi > z_lo))
        z_hi = z_lo + 1.0;
    for (size_t i = 0; i < nx; ++i)
        xg[i] = log10(m->d[i] * 1e6);
    for (size_t j = 0; j < ny; ++j) /* log pressure: the weak shocks, where size matters, apart */
        yg[j] = log10(m->p[j] * 1e-9);
    hs_status st = begin(path, 1000, 1000, err);
    if (st != HS_OK) {
        plFree2dGrid(z, (PLINT)nx, (PLINT)ny);
        free(xg), free(yg);
        return st;
    }
    /* blue (slow, viscoplastic) - green - yellow - red (fast, hydrodynamic) */
    const double pos[4] = {0.0, 0.35, 0.65, 1.0}, r[4] = {0.1, 0.2, 0.95, 0.8},
                 g[4] = {0.2, 0.7, 0.85, 0.1}, b[4] = {0.8, 0.3, 0.2, 0.1};
    plscmap1l(1, 4, pos, r, g, b, NULL);
    const double x0 = xg[0], x1 = xg[nx - 1], y0 = yg[0], y1 = yg[ny - 1];
    /* top: the map */
    pladv(0);
    plvpor(0.12, 0.82, 0.42, 0.92);
    plwind(x0, x1, y0, y1);
    enum { LEVELS = 21 };
    PLFLT clevel[LEVELS];
    for (int k = 0; k < LEVELS; ++k)
        clevel[k] = z_lo + (z_hi - z_lo) * k / (LEVELS - 1);
    PLcGrid grid = {xg, yg, NULL, (PLINT)nx, (PLINT)ny, 0};
    plshades((const PLFLT *const *)z, (PLINT)nx, (PLINT)ny, NULL, x0, x1, y0, y1, clevel, LEVELS,
             0.0, 0, 0.0, plfill, 1, pltr1, &grid);
    /* the lines Re = 1 for each viscosity */
    for (size_t l = 0; l < m->n_lines; ++l) {
        double *lx = malloc(ny * sizeof *lx);
        if (!lx)
            continue;
        for (size_t j = 0; j < ny; ++j)
            lx[j] = log10(m->line_d[l * ny + j] * 1e6);
        plcol0(15);
        plwidth(2.0);
        pllsty((PLINT)(1 + l));
        plline((PLINT)ny, lx, yg);
        /* its label beside its lowest point inside the frame, where the
         * lines lie furthest apart: left of the line (right-justified)
         * where the frame has room for it there, else right of it */
        for (size_t j = 0; j < ny; ++j)
            if (lx[j] > x0 && lx[j] < x1) {
                const bool left = lx[j] > x0 + 0.35 * (x1 - x0);
                plschr(0.0, 0.7);
                plptex(lx[j] + (left ? -0.02 : 0.02) * (x1 - x0), yg[j] + 0.03 * (y1 - y0), 1.0,
                       0.0, left ? 1.0 : 0.0, m->line_label[l]);
                plschr(0.0, 1.0);
                break;
            }
        pllsty(1);
        plwidth(1.0);
        free(lx);
    }
    /* the marked diameters (the transition), circles */
    if (m->mark_d)
        for (size_t j = 0; j < ny; ++j)
            if (isfinite(m->mark_d[j]) && m->mark_d[j] > 0.0) {
                PLFLT mx = log10(m->mark_d[j] * 1e6), my = yg[j];
                plcol0(15);
                plssym(0.0, 0.8);
                plpoin(1, &mx, &my, 4);
                plssym(0.0, 1.0);
            }
    plcol0(15);
    plbox("bclst", 0.0, 0, "bcnstvl", 0.0, 0);
    pllab("", "shock pressure (GPa)", m->title);
    /* its colour bar */
    PLINT opt[1] = {PL_COLORBAR_SHADE | PL_COLORBAR_SHADE_LABEL};
    PLINT n_values[1] = {LEVELS};
    const PLFLT *values[1] = {clevel};
    const char *labels[1] = {m->rate_label};
    const char *axis_opts[1] = {"bcvtm"};
    PLFLT axis_ticks[1] = {0.0};
    PLINT axis_subticks[1] = {0};
    PLFLT cw, ch;
    plcolorbar(&cw, &ch, PL_COLORBAR_SHADE | PL_COLORBAR_LABEL_RIGHT, PL_POSITION_RIGHT, 0.02, 0.0,
               0.04, 0.9, 0, 1, 1, 0.0, 0.0, 0, 0.0, 1, opt, labels, 1, axis_opts, axis_ticks,
               axis_subticks, n_values, values);
    (void)opt;
    /* below, on the same axis: the pore-size distribution */
    plvpor(0.12, 0.82, 0.1, 0.34);
    double share_hi = 0.0;
    for (size_t k = 0; k < m->n_bins; ++k)
        share_hi = fmax(share_hi, m->share[k]);
    plwind(x0, x1, 0.0, share_hi > 0.0 ? 1.1 * share_hi : 1.0);
    plcol0(9);
    for (size_t k = 0; k < m->n_bins; ++k) {
        const double a = log10(m->bin_lo[k] * 1e6), c = log10(m->bin_hi[k] * 1e6);
        const double bx[4] = {a, a, c, c}, by[4] = {0.0, m->share[k], m->share[k], 0.0};
        if (m->share[k] > 0.0)
            plfill(4, bx, by);
    }
    plcol0(15);
    plbox("bcnstl", 0.0, 0, "bcnstv", 0.0, 0);
    pllab("pore diameter (#gmm)", "pores per bin", m->dist_label);
    const hs_status done = finish(path, err);
    plFree2dGrid(z, (PLINT)nx, (PLINT)ny);
    free(xg), free(yg);
    return done;
}
