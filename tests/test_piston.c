/* A steady piston shock in pore-free HNS (DESIGN §12): at Up = 0.3, 0.6 and
 * 1.0 km/s the measured shock speed (lab frame, fitted to the detected front)
 * is within 0.5% of c0 + s Up, the post-shock pressure and density within
 * 1% and the temperature within 2 K of the EOS's own Hugoniot; mass is
 * conserved and the total energy drifts under 0.5%; the viscous heat tally
 * holds most of the shock's dissipation (the energy above the isentrope
 * through the initial state), never more. */
#include <stdlib.h>

#include "solver_scene.h"

static void piston(double up)
{
    const int ny = 200;
    const double H = 4e-6, dx = H / ny;
    char cell[64], upk[64], width[64];
    snprintf(cell, sizeof cell, "mesh.cell=%.17g", dx);
    snprintf(upk, sizeof upk, "impact.up=%.17g", up);
    snprintf(width, sizeof width, "slab.width=%.17g", 4 * dx);
    const char *ov[] = {"slab.height=4 um", width, cell, upk, NULL};
    hs_config cfg;
    if (scene_config(&cfg, ov))
        return;
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, 4 * dx, H, dx, &err), err);
    hs_solver s;
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);
    const hs_hugoniot h = hs_eos_hugoniot(&s.eos, up, 0.0);
    const hs_budget b0 = hs_solver_budget(&s);
    double st = 0, sy = 0, stt = 0, sty = 0;
    long nt = 0;
    for (;;) {
        if (hs_hydro_step(&s, 1.0, &err) != HS_OK) {
            CHECK_OK(HS_ERUN, err);
            break;
        }
        const double y = hs_shock_front(&s), top = hs_free_surface(&s);
        if (y > 0.6 * top)
            break;
        if (y > 0.15 * top) {
            st += s.t, sy += y, stt += s.t * s.t, sty += s.t * y;
            ++nt;
        }
    }
    const double us = (nt * sty - st * sy) / (nt * stt - st * st) + up;
    const size_t c = (m.ny / 10) * m.nx + 1;
    double *out = malloc(m.nx * m.ny * sizeof *out);
    hs_solver_output(&s, HS_OUT_DENSITY, out);
    const double rho = out[c];
    hs_solver_output(&s, HS_OUT_PRESSURE, out);
    const double p = out[c];
    hs_solver_output(&s, HS_OUT_TEMPERATURE, out);
    const double T = out[c];
    hs_solver_output(&s, HS_OUT_HEAT_VISCOUS, out);
    const double heat = out[c];
    free(out);
    /* the shock's dissipation: the energy above the isentrope through
     * (rho0, T0) at the shocked density, cv (T - T0 exp(Gamma0 eta)) */
    const double eta = 1.0 - s.eos.rho0 / rho;
    const double dissipated = s.eos.cv * (T - s.eos.T0 * exp(s.eos.gamma0 * eta));
    const hs_budget b1 = hs_solver_budget(&s);
    const double drift = (b1.kinetic + b1.internal) / (b0.kinetic + b0.internal) - 1.0;
    printf("Up = %4.0f m/s: Us %.1f (Hugoniot %.1f), rho %.2f (%.2f), p %.4g (%.4g), T %.2f "
           "(%.2f), energy drift %.2e, viscous heat tally %.4g J/kg (dissipated %.4g)\n",
           up, us, h.us, rho, h.rho, p, h.p, T, h.T, drift, heat, dissipated);
    /* measured 0.90, 0.85, 0.81 at 0.3, 0.6, 1 km/s (0.86, 0.79, 0.74 without
     * DeBar's return in the tally): the rest is the PdV work's own
     * dissipation across the discrete shock, which no tally sees */
    CHECK(heat <= dissipated && heat > 0.8 * dissipated,
          "the viscous heat tally holds 80-100%% of the shock's dissipation (%.4g of %.4g J/kg)",
          heat, dissipated);
    CHECK(fabs(us / h.us - 1.0) < 5e-3, "Us %.1f vs %.1f", us, h.us);
    CHECK(fabs(rho / h.rho - 1.0) < 1e-2, "rho %.2f vs %.2f", rho, h.rho);
    CHECK(fabs(p / h.p - 1.0) < 1e-2, "p %.4g vs %.4g", p, h.p);
    CHECK(fabs(T - h.T) < 2.0, "T %.2f vs %.2f", T, h.T);
    CHECK(fabs(b1.mass / b0.mass - 1.0) < 1e-12, "mass drift");
    CHECK(fabs(drift) < 5e-3, "energy drift %.3g", drift);
    hs_solver_free(&s);
}

int main(void)
{
    piston(300.0);
    piston(600.0);
    piston(1000.0);
    return check_report("piston");
}
