/* Sod's shock tube (ideal gas, gamma = 1.4) against the exact Riemann
 * solution (src/physics/riemann_exact.c), along x and along y, at 100, 200
 * and 400 cells: the L1 density error falls with resolution, mass is
 * conserved to round-off, the observed order is at least 0.8. */
#include <stdlib.h>

#include "hotspot/riemann.h"
#include "solver_scene.h"

static double sod_l1(int n, int dir, double *mass_drift)
{
    const double h = 1.0 / n, t_end = 0.2;
    char cell[64], width[64], height[64];
    snprintf(cell, sizeof cell, "mesh.cell=%.17g", h);
    snprintf(width, sizeof width, "slab.width=%.17g", dir == 0 ? 1.0 : 4 * h);
    snprintf(height, sizeof height, "slab.height=%.17g", dir == 0 ? 4 * h : 1.0);
    char l[8][64], r[8][64];
    const char *lo = dir == 0 ? "x" : "y", *hi = dir == 0 ? "y" : "x";
    snprintf(l[0], 64, "region.left.%s0=0", lo);
    snprintf(l[1], 64, "region.left.%s1=0.5", lo);
    snprintf(l[2], 64, "region.left.%s0=0", hi);
    snprintf(l[3], 64, "region.left.%s1=%.17g", hi, 4 * h);
    snprintf(r[0], 64, "region.right.%s0=0.5", lo);
    snprintf(r[1], 64, "region.right.%s1=1", lo);
    snprintf(r[2], 64, "region.right.%s0=0", hi);
    snprintf(r[3], 64, "region.right.%s1=%.17g", hi, 4 * h);
    const char *ov[] = {"material.name=ideal-gas", "material.gamma=1.4", width, height, cell,
                        dir == 0 ? "slab.bc_x=transmissive" : "slab.bc_x=periodic",
                        dir == 0 ? "slab.bc_bottom=periodic" : "slab.bc_bottom=transmissive",
                        dir == 0 ? "slab.bc_top=periodic" : "slab.bc_top=transmissive",
                        "impact.up=0", "region.left.shape=rectangle", l[0], l[1], l[2], l[3],
                        "region.left.density=1", "region.left.pressure=1",
                        "region.right.shape=rectangle", r[0], r[1], r[2], r[3],
                        "region.right.density=0.125", "region.right.pressure=0.1", NULL};
    hs_config cfg;
    if (scene_config(&cfg, ov))
        return NAN;
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, dir == 0 ? 1.0 : 4 * h, dir == 0 ? 4 * h : 1.0, h, &err), err);
    hs_solver s;
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);
    const hs_budget b0 = hs_solver_budget(&s);
    CHECK_OK(scene_run(&s, t_end, &err), err);
    const hs_budget b1 = hs_solver_budget(&s);
    *mass_drift = b1.mass / b0.mass - 1.0;
    double *rho = malloc(m.nx * m.ny * sizeof *rho);
    hs_solver_output(&s, HS_OUT_DENSITY, rho);
    const hs_gas_state L = {1.0, 0.0, 1.0}, R = {0.125, 0.0, 0.1};
    double l1 = 0.0;
    for (int k = 0; k < n; ++k) {
        hs_gas_state exact;
        hs_riemann_sample(L, R, 1.4, (((double)k + 0.5) * h - 0.5) / t_end, &exact);
        const double got = dir == 0 ? rho[k] : rho[(size_t)k * m.nx];
        l1 += fabs(got - exact.rho) * h;
    }
    free(rho);
    hs_solver_free(&s);
    return l1;
}

int main(void)
{
    for (int dir = 0; dir < 2; ++dir) {
        double e[3], drift;
        const int n[3] = {100, 200, 400};
        for (int k = 0; k < 3; ++k) {
            e[k] = sod_l1(n[k], dir, &drift);
            printf("Sod along %c, %d cells: L1 density error %.4e, mass drift %.1e\n",
                   dir ? 'y' : 'x', n[k], e[k], drift);
            CHECK(fabs(drift) < 1e-12, "mass drift %.3g", drift);
        }
        const double order = log2(e[0] / e[2]) / 2.0;
        printf("  observed order %.2f\n", order);
        CHECK(e[2] < 2.5e-3, "L1 at 400 cells %.3g", e[2]);
        CHECK(e[1] < e[0] && e[2] < e[1], "error falls with resolution");
        CHECK(order >= 0.8, "observed order %.2f, expected >= 0.8", order);
    }
    return check_report("sod");
}
