/* Strength in the solver (issue 4, tests 4, 5 and the stability
 * requirement):
 * - a 0.1 um pore collapsed by the 0.6 km/s shock with `hydro` and `sgl`:
 *   the plastic heat tally is non-negative everywhere and its total (mass
 *   times specific heat) equals the plastic work the stress stage did
 *   within 1%; mass is conserved and the total energy drifts under 0.5%;
 * - melt: a piston into HNS at 1000 K, above the melt curve before and
 *   after the shock, carries no deviatoric stress anywhere and makes one
 *   wave; the same piston at 300 K carries stress (the control);
 * - stability: an SGL piston at half the cell size and the same CFL runs
 *   stably and takes twice the steps (a dx^2 limit from SGL's drag would
 *   take four times). */
#include <stdlib.h>
#include <string.h>

#include "solver_scene.h"

static void pore(const char *model)
{
    const double D = 0.1e-6, dx = D / 20.0, W = 4.0 * D, H = 6.0 * D;
    char k[8][80];
    snprintf(k[0], 80, "slab.width=%.17g", W);
    snprintf(k[1], 80, "slab.height=%.17g", H);
    snprintf(k[2], 80, "mesh.cell=%.17g", dx);
    snprintf(k[3], 80, "region.pore.cx=%.17g", 0.5 * W);
    snprintf(k[4], 80, "region.pore.cy=%.17g", 2.5 * D);
    snprintf(k[5], 80, "region.pore.r=%.17g", 0.5 * D);
    snprintf(k[6], 80, "run.strength=%s", model);
    const char *ov[] = {k[0], k[1], k[2], "impact.up=0.6 km/s", "region.pore.shape=circle", k[3],
                        k[4], k[5], "region.pore.material=void", k[6], NULL};
    hs_config cfg;
    if (scene_config(&cfg, ov))
        return;
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, W, H, dx, &err), err);
    hs_solver s;
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);
    const hs_budget b0 = hs_solver_budget(&s);
    for (;;) {
        if (hs_hydro_step(&s, 1.0, &err) != HS_OK) {
            CHECK_OK(HS_ERUN, err);
            break;
        }
        if (hs_shock_front(&s) >= hs_free_surface(&s) - 2.0 * dx)
            break;
    }
    const hs_budget b1 = hs_solver_budget(&s);
    const hs_fields *f = &s.f;
    double tally = 0.0, min_heat = INFINITY, max_heat = 0.0, max_eps = 0.0;
    for (long j = 0; j < (long)m.ny; ++j)
        for (long i = 0; i < (long)m.nx; ++i) {
            const size_t c = hs_c(f, i, j);
            tally += f->rho[c] * dx * dx * f->heat_plastic[c];
            min_heat = fmin(min_heat, f->heat_plastic[c]);
            max_heat = fmax(max_heat, f->heat_plastic[c]);
            max_eps = fmax(max_eps, f->eps_p[c]);
        }
    const double drift = (b1.kinetic + b1.internal) / (b0.kinetic + b0.internal) - 1.0;
    printf("%s pore collapse, %ld steps: plastic work %.6e J/m, tally %.6e J/m (ratio %.6f), "
           "heat_plastic in [%.3g, %.3g] J/kg, max eps_p %.3g, energy drift %.2e, mass drift "
           "%.1e\n",
           model, s.step, s.plastic_work, tally, tally / s.plastic_work, min_heat, max_heat,
           max_eps, drift, b1.mass / b0.mass - 1.0);
    CHECK(s.plastic_work > 0.0, "%s: plastic work done", model);
    CHECK(min_heat >= 0.0, "%s: plastic heat never negative (%.3g)", model, min_heat);
    CHECK(fabs(tally / s.plastic_work - 1.0) < 0.01, "%s: tally %.6e vs work %.6e", model, tally,
          s.plastic_work);
    CHECK(fabs(drift) < 5e-3, "%s: energy drift %.3g", model, drift);
    CHECK(fabs(b1.mass / b0.mass - 1.0) < 1e-12, "%s: mass drift", model);
    hs_solver_free(&s);
}

/* A pore-free piston column; returns the steps to t_end and the largest
 * |S| seen at the end, and the two fronts of the lab velocity. */
typedef struct {
    long steps;
    double s_max, y_hi, y_lo, drift;
    int ok;
} column;

static column piston(const char *model, double up, double T0, int ny, double t_end)
{
    column out = {0, 0.0, NAN, NAN, NAN, 0};
    const double H = 4e-6, dx = H / ny;
    char k[6][80];
    snprintf(k[0], 80, "slab.width=%.17g", 4 * dx);
    snprintf(k[1], 80, "mesh.cell=%.17g", dx);
    snprintf(k[2], 80, "impact.up=%.17g", up);
    snprintf(k[3], 80, "run.strength=%s", model);
    snprintf(k[4], 80, "material.T0=%.17g", T0);
    const char *ov[] = {"slab.height=4 um", k[0], k[1], k[2], k[3], k[4], NULL};
    hs_config cfg;
    if (scene_config(&cfg, ov))
        return out;
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, 4 * dx, H, dx, &err), err);
    hs_solver s;
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);
    const hs_budget b0 = hs_solver_budget(&s);
    hs_status st = scene_run(&s, t_end, &err);
    CHECK_OK(st, err);
    out.ok = st == HS_OK;
    const hs_budget b1 = hs_solver_budget(&s);
    out.drift = (b1.kinetic + b1.internal) / (b0.kinetic + b0.internal) - 1.0;
    out.steps = s.step;
    double *v = malloc(hs_mesh_cells(&m) * sizeof *v);
    hs_solver_output(&s, HS_OUT_VELOCITY_Y, v);
    for (size_t j = 0; j < m.ny; ++j) {
        const size_t c = hs_c(&s.f, 1, (long)j);
        out.s_max = fmax(out.s_max, fmax(fabs(s.f.sxx[c]), fmax(fabs(s.f.syy[c]), fabs(s.f.sxy[c]))));
        const double y = ((double)j + 0.5) * dx, vy = v[hs_cell(&m, 1, j)];
        if (vy > 0.05 * up)
            out.y_hi = y;
        if (vy > 0.95 * up)
            out.y_lo = y;
    }
    free(v);
    hs_solver_free(&s);
    return out;
}

int main(void)
{
    pore("hydro");
    pore("sgl");

    /* melt: HNS at 1000 K is above T_m = 588 K at rho0 and above the
     * Hugoniot's melt at 0.3 km/s */
    const column hot = piston("hydro", 300.0, 1000.0, 200, 0.6e-9);
    const column cold = piston("hydro", 300.0, 300.0, 200, 0.6e-9);
    printf("melt: 1000 K column, max |S| %.3g Pa, front spread %.3g um; 300 K column, max |S| "
           "%.3g Pa, front spread %.3g um\n",
           hot.s_max, 1e6 * (hot.y_hi - hot.y_lo), cold.s_max, 1e6 * (cold.y_hi - cold.y_lo));
    CHECK(hot.ok && hot.s_max == 0.0, "above melt no deviatoric stress (%.3g Pa)", hot.s_max);
    CHECK(cold.s_max > 1e7, "the solid control carries stress (%.3g Pa)", cold.s_max);

    /* stability at half the cell size and the same CFL */
    const column coarse = piston("sgl", 600.0, 300.0, 200, 0.6e-9);
    const column fine = piston("sgl", 600.0, 300.0, 400, 0.6e-9);
    const double ratio = (double)fine.steps / (double)coarse.steps;
    printf("sgl piston to 0.6 ns: %ld steps at 20 nm, %ld at 10 nm (ratio %.3f), max |S| %.3g "
           "and %.3g Pa, energy drift %.2e and %.2e\n",
           coarse.steps, fine.steps, ratio, coarse.s_max, fine.s_max, coarse.drift, fine.drift);
    CHECK(coarse.ok && fine.ok, "both stable");
    CHECK(ratio > 1.9 && ratio < 2.1, "steps grow as 1/dx: ratio %.3f", ratio);
    CHECK(fabs(fine.drift) < 5e-3 && fabs(coarse.drift) < 5e-3, "energy drift %.3g, %.3g",
          coarse.drift, fine.drift);
    return check_report("strength_scenes");
}
