/* PNG figures through PLplot's cairo driver, headless. PLplot exits the
 * process when it finds no driver or cannot open its file, so every plot
 * first checks both and fails with a status instead; an operation PLplot
 * refuses (plabort) fails the figure with PLplot's message, and an error
 * PLplot cannot go on from (plexit: out of memory) ends the program with
 * one line, the unfinished outputs removed (hotspot/io/outputs.h). A
 * title may hold one '\n': two lines, the second smaller. */
#ifndef HOTSPOT_IO_PLOT_H
#define HOTSPOT_IO_PLOT_H

#include "hotspot/error.h"
#include "hotspot/microstructure.h"

/* Is PLplot's pngcairo device available? */
int hs_plot_available(void);

/* The voxelized slab: void fraction per cell, axes in um. */
hs_status hs_plot_slab(const char *path, const hs_micro *m, hs_error *err);

/* Placed pore sizes against the target distribution (log diameter axis). */
hs_status hs_plot_sizes(const char *path, const hs_micro *m, hs_error *err);

/* Line plots with a legend: each series in a colour (HS_PLOT_BLACK, _RED,
 * _BLUE, _GREEN) and a line style (1 solid, 2-8 dashed kinds). */
enum { HS_PLOT_BLACK = 15, HS_PLOT_RED = 1, HS_PLOT_BLUE = 9, HS_PLOT_GREEN = 3 };
typedef struct {
    size_t n;
    const double *x, *y;
    int colour, style;
    const char *label; /* NULL: no legend entry */
    int marker; /* 0: a line; else points with this PLplot symbol (2 +, 4 circle, 5 x, 6 square) */
} hs_plot_series;
typedef struct {
    const char *x_label, *y_label, *title;
    int log_x, log_y; /* logarithmic axes: values <= 0 are left out */
    int legend_right; /* the legend beside the frame, never over the data */
} hs_plot_axes;
hs_status hs_plot_lines(const char *path, const hs_plot_axes *axes, const hs_plot_series *series,
                        size_t n_series, hs_error *err);

/* Temperature maps side by side ([ny][nx] fields, cell dx), colour from
 * T_lo to T_hi, void dark, the pore outlines (void fraction 1/2) drawn. */
typedef struct {
    const double *temperature, *void_fraction;
    const char *label;
} hs_plot_map;
hs_status hs_plot_maps(const char *path, size_t nx, size_t ny, double dx, const hs_plot_map *maps,
                       size_t n_maps, double T_lo, double T_hi, hs_error *err);

/* The paper's Fig. 7: line plots (as hs_plot_lines) with temperature maps
 * (as hs_plot_maps, one colour bar) as insets in the frame's upper part,
 * on the side where the lines are lower, the window raised until the
 * lines pass under them. The legend is in the insets: map m's label
 * follows a sample of series m's line (n_maps <= n_series). */
typedef struct {
    size_t nx, ny;
    double dx;
    const hs_plot_map *maps;
    size_t n_maps;
    double T_lo, T_hi;
} hs_plot_map_set;
hs_status hs_plot_lines_with_maps(const char *path, const hs_plot_axes *axes,
                                  const hs_plot_series *series, size_t n_series,
                                  const hs_plot_map_set *insets, hs_error *err);

/* A rate over pore diameter (log axis) x shock pressure, shaded with a
 * colour bar, lines drawn over it (one diameter per pressure each: e.g.
 * Re = 1 for a viscosity), and below it on the same axis a pore-size
 * distribution as bars (the paper's Fig. 4). rate is [n_p][n_d]; a NaN
 * (no collapse measured) is drawn as 0. */
typedef struct {
    size_t n_d, n_p;
    const double *d, *p, *rate; /* m, Pa */
    const char *rate_label, *title, *dist_label;
    size_t n_lines;
    const double *line_d; /* [n_lines][n_p], m */
    const char *const *line_label;
    size_t n_bins;
    const double *bin_lo, *bin_hi, *share; /* m, m, fraction of pores */
    const double *mark_d; /* [n_p], m: a marked diameter per pressure (the
                             transition; NaN: none), NULL for none */
} hs_plot_rate_map_data;
hs_status hs_plot_rate_map(const char *path, const hs_plot_rate_map_data *m, hs_error *err);

#endif
