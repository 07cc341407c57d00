/* What strength.c (the return) and sgl_law.c (the law's own functions)
 * both use: the solvers' tolerances, the overflow-free softplus of the
 * log-form rate law (L), safeguarded Newton for a strictly increasing
 * residual, the saturation rate, and the melt test. The law and its
 * notation: strength.c's header. Private to src/physics. */
#ifndef HS_SGL_LAW_H
#define HS_SGL_LAW_H

#include <math.h>
#include <stdbool.h>

#include "hotspot/minmax.h"
#include "hotspot/strength.h"

enum { SGL_MAX_ITER = 100 };
static const double SGL_TOL = 1e-12;      /* on ln u or ln Y_T: relative in dep, Y_T */
static const double SGL_K_FROZEN = 1e100; /* 2 U_K / T past this: the T -> 0+ limit */

/* ---- the log-form rate law ------------------------------------------------ */

/* sp(d) = ln(1 + e^d) and its slope w = e^d / (1 + e^d), overflow-free. */
static inline double softplus(double d, double *w)
{
    const double e = exp(-fabs(d));
    *w = d > 0.0 ? 1.0 / (1.0 + e) : e / (1.0 + e);
    return hs_max(d, 0.0) + log1p(e);
}

/* ---- safeguarded Newton for a strictly increasing residual ----------------- */

typedef struct {
    double f, df;
} sgl_residual;

typedef sgl_residual (*sgl_fn)(void *ctx, double z);

/* Root of fn in [lo, hi] with fn(lo) < 0 < fn(hi) (not evaluated), from z:
 * Newton while it stays in the bracket and shrinks |f| fast enough,
 * bisection otherwise. *z: the root. Returns the number of evaluations.
 * The inverse's solver; the return runs the same steps in vector lanes
 * (strength.c's lanes_advance), with an early stop of its own. */
static inline int solve_bracketed(sgl_fn fn, void *ctx, double lo, double hi, double *z)
{
    double x = *z, dx = hi - lo, dx_old = dx;
    int it = 0;
    while (it++ < SGL_MAX_ITER) {
        const sgl_residual r = fn(ctx, x);
        if (r.f < 0.0)
            lo = x;
        else if (r.f > 0.0)
            hi = x;
        else
            break;
        const double newton = -r.f / r.df;
        dx_old = dx;
        const bool is_newton =
            fabs(newton) <= SGL_TOL || /* converged, even where x + newton
                                          rounds to x */
            (x + newton > lo && x + newton < hi && fabs(2.0 * r.f) <= fabs(dx_old * r.df));
        dx = is_newton ? newton : lo + 0.5 * (hi - lo) - x;
        x += dx;
        if (fabs(dx) <= SGL_TOL || hi - lo <= SGL_TOL)
            break;
    }
    *z = x;
    return it > SGL_MAX_ITER ? SGL_MAX_ITER : it;
}

/* (R) at Y_T = Y_P, where the exponential is 1 whatever T. */
static inline double saturation_rate(const hs_strength *m)
{
    return m->C1 * m->Y_P / (m->Y_P + m->C1 * m->C2);
}

/* At or above T_m the material is a fluid. T_m grows with rho on [rho0,
 * 3 Gamma0 rho0] (d ln T_m / d ln rho = 2 Gamma0 rho0 / rho - 2/3 >= 0), so
 * there T_m >= T_m0, and colder material is solid without the exponential. */
__attribute__((always_inline)) static inline int cold_solid(const hs_strength *m, double T,
                                                            double rho)
{
    return (T < m->T_m0) & (rho >= m->rho0) & (rho <= 3.0 * m->gamma0 * m->rho0);
}

static inline bool melted(const hs_strength *m, double T, double rho)
{
    if (cold_solid(m, T, rho))
        return false;
    return !(T < hs_strength_melt_temperature(m, rho));
}

#endif
