/* The equation-of-state evaluations that the solver's hot loops make for
 * every cell of every step, inline so that those loops can vectorise (the
 * caller chooses the material's kind once, outside its loop): pressure and
 * squared sound speed, and the energy of the isentrope through (rho0, T0)
 * that the temperature is measured from. The equations are those of
 * src/physics/eos.c, whose header comment derives them:
 *   eta = 1 - rho0/rho,  p_H = rho0 c0^2 eta / (1 - s eta)^2       (H1)
 *   e_H = p_H eta / (2 rho0)                                        (H2)
 *   p   = p_H + Gamma0 rho0 (e - e_H)                               (MG)
 *   de_s/deta = Gamma0 e_s + v0 p_H - Gamma0 e_H                    (S)
 * Included by hotspot/eos.h. */
#ifndef HOTSPOT_EOS_INLINE_H
#define HOTSPOT_EOS_INLINE_H

static inline double hs_eos_eta(const hs_eos *eos, double rho)
{
    return 1.0 - eos->rho0 / rho;
}

static inline double hs_eos_hugoniot_p(const hs_eos *eos, double eta) /* (H1) */
{
    const double d = 1.0 - eos->s * eta;
    return eos->rho0 * eos->c0 * eos->c0 * eta / (d * d);
}

static inline double hs_eos_hugoniot_e(const hs_eos *eos, double p_h, double eta) /* (H2) */
{
    return p_h * eta / (2.0 * eos->rho0);
}

/* Right-hand side of (S) at eta, given e_s there. */
static inline double hs_eos_isentrope_slope(const hs_eos *eos, double eta, double e_s)
{
    const double p_h = hs_eos_hugoniot_p(eos, eta);
    return eos->gamma0 * e_s + p_h / eos->rho0 - eos->gamma0 * hs_eos_hugoniot_e(eos, p_h, eta);
}

/* A tabulated curve inside its table, t = (eta - eta_min) / deta in
 * [0, n_table - 1): cubic Hermite with the slopes tabulated at the nodes. */
static inline double hs_eos_hermite(const double *y, const double *m_left, const double *m_right,
                                    double t)
{
    const int k = (int)t;
    const double u = t - (double)k;
    const double y0 = y[k], y1 = y[k + 1];
    const double m0 = m_left[k], m1 = m_right[k];
    const double v = 1.0 - u;
    return v * v * ((1.0 + 2.0 * u) * y0 + u * m0) + u * u * ((3.0 - 2.0 * u) * y1 - v * m1);
}

/* e_s(eta) inside the table, the slopes those of (S). */
static inline double hs_eos_isentrope_table(const hs_eos *eos, double t)
{
    return hs_eos_hermite(eos->e_s, eos->m_left, eos->m_right, t);
}

/* e_c(eta) of the 0 K isentrope inside the table, in the same way. */
static inline double hs_eos_cold_table(const hs_eos *eos, double t)
{
    return hs_eos_hermite(eos->e_c, eos->c_left, eos->c_right, t);
}

/* The tables' coordinate t of eta, and whether eta lies inside them (NaN
 * does not). */
static inline double hs_eos_table_t(const hs_eos *eos, double eta)
{
    return (eta - eos->eta_min) / eos->deta;
}

static inline bool hs_eos_in_table(const hs_eos *eos, double t)
{
    return t >= 0.0 && t < (double)(eos->n_table - 1);
}

/* e_s(eta) anywhere: outside the table, the tangent line at the end node
 * (finite, C1 at the joint). */
static inline double hs_eos_isentrope_energy(const hs_eos *eos, double eta)
{
    const double t = hs_eos_table_t(eos, eta);
    const size_t last = eos->n_table - 1;
    if (!hs_eos_in_table(eos, t)) {
        const size_t k = t >= (double)last ? last : 0;
        const double eta_k = eos->eta_min + (double)k * eos->deta;
        return eos->e_s[k] + hs_eos_isentrope_slope(eos, eta_k, eos->e_s[k]) * (eta - eta_k);
    }
    return hs_eos_isentrope_table(eos, t);
}

/* Mie-Grueneisen pressure (MG) and c^2 = (dp/drho)_e + p/rho^2 (dp/de)_rho,
 * sharing eta and p_H; d(MG)/drho = (dp_H/deta (1 - Gamma0 eta / 2) -
 * Gamma0 p_H / 2) rho0 / rho^2. */
static inline void hs_eos_state_mg(const hs_eos *eos, double rho, double e, double *p, double *c2)
{
    const double eta = hs_eos_eta(eos, rho), g = eos->gamma0, r0 = eos->rho0;
    const double d = 1.0 - eos->s * eta, k = r0 * eos->c0 * eos->c0 / (d * d);
    const double p_h = k * eta, dp_h = k * (1.0 + eos->s * eta) / d;
    *p = p_h + g * r0 * (e - hs_eos_hugoniot_e(eos, p_h, eta));
    const double dp_drho = (dp_h * (1.0 - 0.5 * g * eta) - 0.5 * g * p_h) * r0 / (rho * rho);
    *c2 = dp_drho + *p / (rho * rho) * g * r0;
}

/* Ideal gas: p = (gamma - 1) rho e, c^2 = (gamma - 1) e + p/rho^2 (gamma - 1) rho. */
static inline void hs_eos_state_gas(const hs_eos *eos, double rho, double e, double *p, double *c2)
{
    const double g1 = eos->gamma - 1.0;
    *p = g1 * rho * e;
    *c2 = g1 * e + *p / (rho * rho) * g1 * rho;
}

/* Pressure and squared sound speed in one call; equal to hs_eos_pressure and
 * hs_eos_sound_speed2 (tested). */
static inline void hs_eos_state(const hs_eos *eos, double rho, double e, double *p, double *c2)
{
    if (eos->kind == HS_EOS_IDEAL_GAS)
        hs_eos_state_gas(eos, rho, e, p, c2);
    else
        hs_eos_state_mg(eos, rho, e, p, c2);
}

#endif
