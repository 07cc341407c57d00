/* PNG figures through PLplot's cairo driver, headless. PLplot exits the
 * process when it finds no driver, so every plot first checks that
 * pngcairo is there and fails with a status instead. */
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

#endif
