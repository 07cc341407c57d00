/* The exact Riemann solver for an ideal gas, after Toro ch. 4: the star
 * pressure is the root of f(p) = f_L(p) + f_R(p) + (u_R - u_L), each f_K a
 * shock (p > p_K) or rarefaction (p <= p_K) branch, found by Newton's method
 * from the two-rarefaction guess; the solution at xi = x/t is then sampled
 * through the wave pattern, rarefaction fans included. The right-hand side is
 * sampled as the left-hand side of the mirrored problem (x -> -x, u -> -u),
 * so each wave formula is written once.
 *
 * References:
 *   E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics",
 *   3rd ed., Springer (2009), ch. 4: eqs. (4.5)-(4.9) the pressure function
 *   and u*, (4.37) its derivative, (4.44) the convergence test,
 *   (4.46) the two-rarefaction guess, (4.40) the vacuum condition,
 *   (4.50)-(4.56) the sampled states and wave speeds. */
#include "hotspot/riemann.h"

#include <math.h>

enum { NEWTON_MAX_ITER = 100 };
static const double NEWTON_TOL = 1e-12; /* relative change, eq. (4.44) */

/* Constants of one gas side: sound speed and Toro's A_K, B_K (eq. (4.8)). */
typedef struct {
    double rho, u, p, c, a, b;
} side;

static side make_side(hs_gas_state s, double gamma)
{
    return (side){s.rho,
                  s.u,
                  s.p,
                  sqrt(gamma * s.p / s.rho),
                  2.0 / ((gamma + 1.0) * s.rho),
                  (gamma - 1.0) / (gamma + 1.0) * s.p};
}

/* f_K(p), eqs. (4.6)-(4.7) (one form for either side K), and its derivative,
 * eq. (4.37): the shock branch for p > p_K, the rarefaction branch below. */
static void pressure_function(const side *k, double gamma, double p, double *f, double *df)
{
    if (p > k->p) {
        const double q = sqrt(k->a / (p + k->b));
        *f = (p - k->p) * q;
        *df = q * (1.0 - 0.5 * (p - k->p) / (p + k->b));
    } else {
        const double z = (gamma - 1.0) / (2.0 * gamma);
        const double r = pow(p / k->p, z);
        *f = 2.0 * k->c / (gamma - 1.0) * (r - 1.0);
        *df = r / (k->rho * k->c * (p / k->p));
    }
}

/* Two-rarefaction guess, eq. (4.46): exact when both waves are fans. */
static double two_rarefaction_guess(const side *l, const side *r, double gamma)
{
    const double z = (gamma - 1.0) / (2.0 * gamma);
    const double num = l->c + r->c - 0.5 * (gamma - 1.0) * (r->u - l->u);
    const double den = l->c / pow(l->p, z) + r->c / pow(r->p, z);
    return pow(num / den, 1.0 / z);
}

static int valid_state(hs_gas_state s)
{
    return s.rho > 0.0 && s.p > 0.0 && isfinite(s.rho) && isfinite(s.p) && isfinite(s.u);
}

/* Newton iteration for the root of eq. (4.5). f is increasing and concave,
 * so a step from below never overshoots and one from above may land at or
 * below zero; a step is therefore cut to at most a factor ten downwards,
 * which keeps p positive without a pressure floor (p* near vacuum can be far
 * below any fixed floor). -1 if it has not converged in NEWTON_MAX_ITER. */
static int solve_star(const side *l, const side *r, double gamma, double *p_star, double *u_star)
{
    const double du = r->u - l->u;
    double p = two_rarefaction_guess(l, r, gamma);
    for (int it = 0; it < NEWTON_MAX_ITER; ++it) {
        double fl, dfl, fr, dfr;
        pressure_function(l, gamma, p, &fl, &dfl);
        pressure_function(r, gamma, p, &fr, &dfr);
        const double newton = p - (fl + fr + du) / (dfl + dfr);
        const double next = newton > 0.1 * p ? newton : 0.1 * p;
        const double change = 2.0 * fabs(next - p) / (next + p); /* eq. (4.44) */
        p = next;
        if (change <= NEWTON_TOL) {
            pressure_function(l, gamma, p, &fl, &dfl);
            pressure_function(r, gamma, p, &fr, &dfr);
            *p_star = p;
            *u_star = 0.5 * (l->u + r->u) + 0.5 * (fr - fl); /* eq. (4.9) */
            return 0;
        }
    }
    return -1;
}

int hs_riemann_star(hs_gas_state left, hs_gas_state right, double gamma, double *p_star,
                    double *u_star)
{
    if (!(gamma > 1.0) || !valid_state(left) || !valid_state(right))
        return -1;
    const side l = make_side(left, gamma), r = make_side(right, gamma);
    /* pressure positivity condition, eq. (4.40): otherwise vacuum forms */
    if (2.0 / (gamma - 1.0) * (l.c + r.c) <= r.u - l.u)
        return -1;
    return solve_star(&l, &r, gamma, p_star, u_star);
}

/* The solution left of the contact (xi <= u*): the left state, the left
 * star state, or inside the left fan. */
static hs_gas_state sample_left(const side *k, double gamma, double p_star, double u_star,
                                double xi)
{
    const double g1 = (gamma - 1.0) / (gamma + 1.0), pr = p_star / k->p;
    const hs_gas_state outer = {k->rho, k->u, k->p};
    if (p_star > k->p) {
        /* shock speed, eq. (4.52); star density, eq. (4.50) */
        const double s =
            k->u - k->c * sqrt((gamma + 1.0) / (2.0 * gamma) * pr + (gamma - 1.0) / (2.0 * gamma));
        const hs_gas_state star = {k->rho * (pr + g1) / (g1 * pr + 1.0), u_star, p_star};
        return xi <= s ? outer : star;
    }
    /* fan head and tail, eqs. (4.54)-(4.55); star density, eq. (4.53) */
    const double head = k->u - k->c;
    const double tail = u_star - k->c * pow(pr, (gamma - 1.0) / (2.0 * gamma));
    if (xi <= head)
        return outer;
    if (xi > tail)
        return (hs_gas_state){k->rho * pow(pr, 1.0 / gamma), u_star, p_star};
    /* inside the fan, eq. (4.56) */
    const double w = 2.0 / (gamma + 1.0) + g1 / k->c * (k->u - xi);
    return (hs_gas_state){k->rho * pow(w, 2.0 / (gamma - 1.0)),
                          2.0 / (gamma + 1.0) * (k->c + 0.5 * (gamma - 1.0) * k->u + xi),
                          k->p * pow(w, 2.0 * gamma / (gamma - 1.0))};
}

static hs_gas_state mirror(hs_gas_state s)
{
    return (hs_gas_state){s.rho, -s.u, s.p};
}

int hs_riemann_sample(hs_gas_state left, hs_gas_state right, double gamma, double xi,
                      hs_gas_state *out)
{
    double p_star, u_star;
    if (hs_riemann_star(left, right, gamma, &p_star, &u_star) != 0)
        return -1;
    if (xi <= u_star) {
        const side l = make_side(left, gamma);
        *out = sample_left(&l, gamma, p_star, u_star, xi);
    } else {
        /* the right waves are the left waves of the mirrored problem */
        const side r = make_side(mirror(right), gamma);
        *out = mirror(sample_left(&r, gamma, p_star, -u_star, -xi));
    }
    return 0;
}
