/* The exact solution of the Riemann problem for an ideal gas (Toro,
 * "Riemann Solvers and Numerical Methods for Fluid Dynamics", ch. 4): the
 * reference the Sod verification measures the hydrocode against. */
#ifndef HOTSPOT_RIEMANN_H
#define HOTSPOT_RIEMANN_H

typedef struct {
    double rho, u, p;
} hs_gas_state;

/* The state at similarity coordinate xi = (x - x0) / t for left and right
 * states and ratio of specific heats gamma. Returns 0, or -1 if the data
 * produce vacuum. */
int hs_riemann_sample(hs_gas_state left, hs_gas_state right, double gamma, double xi,
                      hs_gas_state *out);

/* The star-region pressure and velocity. */
int hs_riemann_star(hs_gas_state left, hs_gas_state right, double gamma, double *p_star,
                    double *u_star);

#endif
