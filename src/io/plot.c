/* Figures with PLplot (pngcairo): the microstructure and line plots. */
#include "hotspot/io/plot.h"

#include <math.h>
#include <stdbool.h>
#include <plplot/plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

static hs_status begin(const char *path, int width_px, int height_px, hs_error *err)
{
    if (!hs_plot_available())
        return hs_fail(err, HS_ERUN,
                       "%s: PLplot has no pngcairo driver (install plplot-driver-cairo)", path);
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

/* End the plot and check the file it wrote: PLplot reports no write errors
 * (a full disk or a file-size limit leaves a truncated PNG behind), so the
 * file must start with PNG's signature and end with its IEND chunk. */
static hs_status finish(const char *path, hs_error *err)
{
    plend();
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
    plimage(cols, (PLINT)nx, (PLINT)ny, 0.0, w_um, 0.0, h_um, 0.0, 1.0, 0.0, w_um, 0.0, h_um);
    plcol0(15);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    char title[160];
    snprintf(title, sizeof title, "%zu pores, porosity %.4f (target %.4f)", m->n,
             m->porosity_packed, m->porosity_target);
    pllab("x (#gmm)", "y (#gmm), shock direction", title);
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
    char title[200];
    snprintf(title, sizeof title, "%zu pores placed (blue) vs target (red), KS D = %.4f", m->n,
             s->ks_distance);
    pllab("pore diameter (nm)", "pores per bin", title);
    return finish(path, err);
}

static double axis_value(double v, int log_axis)
{
    return log_axis ? (v > 0.0 ? log10(v) : NAN) : v;
}

/* One legend entry at height ly: the series' line from lx0 to lx1 (or its
 * marker at lx1), its label from text_x, in world coordinates. */
static void legend_entry(const hs_plot_series *s, double lx0, double lx1, double ly, double text_x)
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
    plschr(0.0, 0.8);
    plptex(text_x, ly, 1.0, 0.0, 0.0, s->label);
    plschr(0.0, 1.0);
}

hs_status hs_plot_lines(const char *path, const hs_plot_axes *axes, const hs_plot_series *series,
                        size_t n_series, hs_error *err)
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
        return hs_fail(err, HS_ERUN, "%s: nothing to plot", path);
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
    hs_status st = begin(path, 1000, 700, err);
    if (st != HS_OK)
        return st;
    const double wy0 = axes->log_y ? y0 - pad : fmin(0.0, y0), wy1 = y1 + 3.0 * pad;
    if (axes->legend_right) { /* the frame on the left, the legend in the margin */
        pladv(0);
        plvpor(0.1, 0.74, 0.12, 0.9);
        plwind(x0, x1, wy0, wy1);
        plcol0(15);
        plbox(axes->log_x ? "bcnstl" : "bcnst", 0.0, 0, axes->log_y ? "bcnstvl" : "bcnstv", 0.0,
              0);
    }
    else
        plenv(x0, x1, wy0, wy1, 0, (axes->log_x ? 10 : 0) + (axes->log_y ? 20 : 0));
    double *xs = NULL, *ys = NULL;
    size_t cap = 0;
    size_t row = 0; /* of the legend */
    for (size_t s = 0; s < n_series; ++s) {
        if (series[s].n > cap) {
            cap = series[s].n;
            double *nx = realloc(xs, cap * sizeof *xs), *ny = nx ? realloc(ys, cap * sizeof *ys) : NULL;
            if (!nx || !ny) {
                free(nx ? nx : xs);
                plend();
                return hs_fail(err, HS_ERUN, "%s: out of memory", path);
            }
            xs = nx, ys = ny;
        }
        plcol0(series[s].colour);
        pllsty(series[s].style >= 1 && series[s].style <= 8 ? series[s].style : 1);
        plwidth(2.0);
        /* each run of plottable points is its own line: a gap (a zero on a
         * log axis) is not bridged */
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
        /* legend entry: a short line and the label, top right, one per row
         * (none for a series without a label: a second line of the same kind) */
        if (!series[s].label || axes->legend_right) {
            pllsty(1);
            plwidth(1.0);
            continue;
        }
        legend_entry(&series[s], x0 + 0.62 * (x1 - x0), x0 + 0.68 * (x1 - x0),
                     y1 + 2.5 * pad - (double)row++ * 0.045 * (y1 - y0 + 3.0 * pad),
                     x0 + 0.69 * (x1 - x0));
    }
    free(xs);
    free(ys);
    plcol0(15);
    pllab(axes->x_label, axes->y_label, axes->title);
    if (axes->legend_right) { /* one entry per labelled series, top down */
        plvpor(0.76, 0.99, 0.12, 0.9);
        plwind(0.0, 1.0, 0.0, 1.0);
        row = 0;
        for (size_t s = 0; s < n_series; ++s) {
            if (!series[s].label)
                continue;
            legend_entry(&series[s], 0.02, 0.12, 0.97 - (double)row++ * 0.06, 0.17);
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

hs_status hs_plot_maps(const char *path, size_t nx, size_t ny, double dx, const hs_plot_map *maps,
                       size_t n_maps, double T_lo, double T_hi, hs_error *err)
{
    const double w_um = (double)nx * dx * 1e6, h_um = (double)ny * dx * 1e6;
    const int height_px = 1000;
    /* the maps share 86% of the width, the colour bar takes the rest */
    const int width_px =
        (int)fmax(700.0, round((double)n_maps * height_px * w_um / h_um * 1.15 / 0.86));
    double *store = malloc(nx * ny * sizeof *store), *vstore = malloc(nx * ny * sizeof *vstore);
    const double **cols = malloc(nx * sizeof *cols), **vcols = malloc(nx * sizeof *vcols);
    if (!store || !vstore || !cols || !vcols) {
        free(store), free(vstore), free(cols), free(vcols);
        return hs_fail(err, HS_ERUN, "%s: out of memory", path);
    }
    hs_status st = begin(path, width_px, height_px, err);
    if (st != HS_OK) {
        free(store), free(vstore), free(cols), free(vcols);
        return st;
    }
    /* dark for void, then blue - yellow - red - white for temperature */
    const double pos[5] = {0.0, 0.001, 0.35, 0.7, 1.0};
    const double r[5] = {0.05, 0.15, 0.95, 0.85, 1.0}, g[5] = {0.05, 0.25, 0.85, 0.15, 1.0},
                 b[5] = {0.05, 0.65, 0.20, 0.05, 1.0};
    plscmap1l(1, 5, pos, r, g, b, NULL);
    grid_map gm = {dx * 1e6};
    const double pw = 0.86 / (double)n_maps; /* each map's share of the page */
    pladv(0);
    for (size_t m = 0; m < n_maps; ++m) {
        for (size_t i = 0; i < nx; ++i) {
            for (size_t j = 0; j < ny; ++j) {
                const size_t k = j * nx + i;
                const double phi = 1.0 - maps[m].void_fraction[k];
                const double t = fmin(fmax(maps[m].temperature[k], T_lo), T_hi);
                /* a void cell shows at the bottom of the map */
                store[i * ny + j] = phi < 0.5 ? T_lo - 1e-3 * (T_hi - T_lo) : t;
                vstore[i * ny + j] = maps[m].void_fraction[k];
            }
            cols[i] = &store[i * ny];
            vcols[i] = &vstore[i * ny];
        }
        /* y length over x length */
        plvpas((double)m * pw + 0.2 * pw, (double)(m + 1) * pw - 0.03 * pw, 0.14, 0.9,
               h_um / w_um);
        plwind(0.0, w_um, 0.0, h_um);
        plimage(cols, (PLINT)nx, (PLINT)ny, 0.0, w_um, 0.0, h_um, T_lo - 1e-3 * (T_hi - T_lo),
                T_hi, 0.0, w_um, 0.0, h_um);
        const double level = 0.5;
        plcol0(15);
        plwidth(0.5);
        plcont(vcols, (PLINT)nx, (PLINT)ny, 1, (PLINT)nx, 1, (PLINT)ny, &level, 1, cell_centre, &gm);
        plwidth(1.0);
        plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
        char title[200];
        snprintf(title, sizeof title, "%s; T %.0f-%.0f K", maps[m].label ? maps[m].label : "",
                 T_lo, T_hi);
        pllab("x (#gmm)", "y (#gmm)", "");
        plschr(0.0, 0.8);
        plmtex("t", 2.0, 0.5, 0.5, title);
        plschr(0.0, 1.0);
    }
    /* one colour bar for all: the maps share their scale */
    enum { BAR = 256 };
    PLFLT bar[2][BAR];
    const PLFLT *bar_cols[2] = {bar[0], bar[1]};
    for (int k = 0; k < BAR; ++k)
        bar[0][k] = bar[1][k] = T_lo + (T_hi - T_lo) * (k + 0.5) / BAR;
    plvpor(0.885, 0.905, 0.14, 0.9);
    plwind(0.0, 1.0, T_lo, T_hi);
    plimage(bar_cols, 2, BAR, 0.0, 1.0, T_lo, T_hi, T_lo - 1e-3 * (T_hi - T_lo), T_hi, 0.0, 1.0,
            T_lo, T_hi);
    plcol0(15);
    plbox("bc", 0.0, 0, "bcmstv", 0.0, 0);
    plmtex("r", 4.2, 0.5, 0.5, "T (K)");
    const hs_status done = finish(path, err);
    free(store), free(vstore), free(cols), free(vcols);
    return done;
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
