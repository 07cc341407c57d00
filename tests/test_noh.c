/* Cylindrical Noh problem (Noh, J. Comput. Phys. 72 (1987) 78): an ideal
 * gas (gamma = 5/3, rho = 1, p ~ 0) converging radially at unit speed on a
 * 2 x 2 square. At t = 0.6 the exact solution has a shock at r = 0.2 with a
 * plateau of density ((gamma+1)/(gamma-1))^2 = 16 inside.
 *
 * Fast tier (CI): 160^2 and 320^2 cells, no blow-up, plateau and shock
 * radius move toward the exact values, 160^2 within 20%. Fine tier
 * (`test_noh fine`, suite 'fine'): 640^2 cells within 5%. The wall-heated
 * core (Noh's own finding for every artificial-viscosity scheme) expands
 * into the plateau and keeps it 14% low at 160^2, 8% at 320^2 and 4% at
 * 640^2: the 5% the issue asks holds from 640^2 cells (64 across the
 * shocked disc). */
#include <stdlib.h>
#include <string.h>

#include "solver_scene.h"

static void noh(int n, double *plateau_out, double *radius_out)
{
    char cell[64];
    snprintf(cell, sizeof cell, "mesh.cell=%.17g", 2.0 / n);
    const char *ov[] = {"material.name=ideal-gas", "material.gamma=1.6666666666666667",
                        "slab.width=2", "slab.height=2", cell, "slab.bc_x=transmissive",
                        "slab.bc_bottom=transmissive", "slab.bc_top=transmissive",
                        "impact.up=0", "region.gas.shape=circle", "region.gas.cx=1",
                        "region.gas.cy=1", "region.gas.r=3", "region.gas.density=1",
                        "region.gas.pressure=1e-6", "region.gas.velocity_r=-1", NULL};
    hs_config cfg;
    if (scene_config(&cfg, ov))
        return;
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, 2.0, 2.0, 2.0 / n, &err), err);
    hs_solver s;
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);
    CHECK_OK(scene_run(&s, 0.6, &err), err);
    double *rho = malloc(hs_mesh_cells(&m) * sizeof *rho);
    hs_solver_output(&s, HS_OUT_DENSITY, rho);
    double plateau = 0.0, r_shock = 0.0;
    int n_plateau = 0, n_rays = 0;
    const double h = 2.0 / n;
    for (size_t j = 0; j < m.ny; ++j)
        for (size_t i = 0; i < m.nx; ++i) {
            const double r = hypot(((double)i + 0.5) * h - 1.0, ((double)j + 0.5) * h - 1.0);
            if (r > 0.06 && r < 0.14) {
                plateau += rho[hs_cell(&m, i, j)];
                ++n_plateau;
            }
        }
    plateau /= n_plateau;
    /* Shock radius along 64 rays: where rho falls through 10, midway between
     * the plateau (16) and the pre-shock density 1 + t/r = 4. */
    for (int q = 0; q < 64; ++q) {
        const double a = 2.0 * M_PI * (q + 0.5) / 64.0;
        double prev = 16.0;
        for (double r = 0.05; r < 0.5; r += 0.25 * h) {
            const long i = (long)floor((1.0 + r * cos(a)) / h), j = (long)floor((1.0 + r * sin(a)) / h);
            const double v = rho[hs_cell(&m, (size_t)i, (size_t)j)];
            if (prev >= 10.0 && v < 10.0) {
                r_shock += r;
                ++n_rays;
                break;
            }
            prev = v;
        }
    }
    r_shock /= n_rays;
    printf("Noh, %d^2 cells, t = 0.6 after %ld steps: plateau density %.3f (exact 16), shock "
           "radius %.4f (exact 0.2) from %d rays\n",
           n, s.step, plateau, r_shock, n_rays);
    CHECK(n_rays == 64, "shock found on every ray (%d)", n_rays);
    *plateau_out = plateau;
    *radius_out = r_shock;
    free(rho);
    hs_solver_free(&s);
}

int main(int argc, char **argv)
{
    double p1 = NAN, r1 = NAN, p2 = NAN, r2 = NAN;
    if (argc > 1 && strcmp(argv[1], "fine") == 0) {
        noh(640, &p1, &r1);
        CHECK(fabs(p1 / 16.0 - 1.0) < 0.05, "640^2 plateau within 5%%: %.3f", p1);
        CHECK(fabs(r1 / 0.2 - 1.0) < 0.05, "640^2 shock radius within 5%%: %.4f", r1);
        return check_report("noh (fine)");
    }
    noh(160, &p1, &r1);
    noh(320, &p2, &r2);
    CHECK(fabs(p2 - 16.0) < fabs(p1 - 16.0), "plateau converges: %.3f then %.3f", p1, p2);
    CHECK(fabs(r2 - 0.2) < fabs(r1 - 0.2), "shock radius converges: %.4f then %.4f", r1, r2);
    CHECK(fabs(p1 / 16.0 - 1.0) < 0.2 && fabs(r1 / 0.2 - 1.0) < 0.2,
          "160^2 within 20%%: plateau %.3f, radius %.4f", p1, r1);
    return check_report("noh");
}
