/* Piecewise-linear interface calculation (Youngs 1982) for one material and
 * void in rectangular cells: the interface normal from volume fractions, the
 * line constant that reproduces a cell's fraction, and the material area in
 * any sub-rectangle (what a remap sweep fluxes). Material is the side
 * n.x <= alpha, with n pointing from material toward void. */
#ifndef HOTSPOT_PLIC_H
#define HOTSPOT_PLIC_H

/* Youngs normal from a 3 x 3 block of fractions f[3*b + a] (b: row, y; a:
 * column, x; the centre cell is f[4]) of cells dx by dy. Unit vector
 * -grad f / |grad f|; (0, 0) when the gradient vanishes. */
void hs_plic_normal(const double f[9], double dx, double dy, double *nx, double *ny);

/* alpha with area({n.x <= alpha} within [0,w]x[0,h]) = frac w h, for a unit
 * normal (nx, ny) and 0 <= frac <= 1. */
double hs_plic_alpha(double nx, double ny, double w, double h, double frac);

/* Area of {n.x <= alpha} within [x0,x1]x[y0,y1]. */
double hs_plic_area(double nx, double ny, double alpha, double x0, double x1, double y0,
                    double y1);

#endif
