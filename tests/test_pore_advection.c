/* A pore carried by uniform flow through ambient HNS (DESIGN §12): moving
 * diagonally two diameters through periodic boundaries, the void area is
 * kept within 1%, the material stays within 2 K of 300 K and the pressure
 * noise under 1 MPa, mass to round-off. */
#include <stdlib.h>

#include "solver_scene.h"

static double void_area(const hs_solver *s)
{
    const hs_fields *f = &s->f;
    double a = 0.0;
    for (long j = 0; j < (long)f->mesh.ny; ++j)
        for (long i = 0; i < (long)f->mesh.nx; ++i)
            a += (1.0 - f->vf[hs_c(f, i, j)]) * f->mesh.dx * f->mesh.dx;
    return a;
}

int main(void)
{
    const char *ov[] = {"slab.width=0.4 um", "slab.height=0.4 um", "mesh.cell=5 nm",
                        "slab.bc_x=periodic", "slab.bc_bottom=periodic", "slab.bc_top=periodic",
                        "impact.up=0", "region.flow.shape=rectangle", "region.flow.x0=0",
                        "region.flow.x1=0.4 um", "region.flow.y0=0", "region.flow.y1=0.4 um",
                        "region.flow.velocity_x=300 m/s", "region.flow.velocity_y=200 m/s",
                        "region.pore.shape=circle", "region.pore.cx=0.2 um",
                        "region.pore.cy=0.2 um", "region.pore.r=50 nm",
                        "region.pore.material=void", NULL};
    hs_config cfg;
    if (scene_config(&cfg, ov))
        return check_report("pore_advection");
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, 0.4e-6, 0.4e-6, 5e-9, &err), err);
    hs_solver s;
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);
    const double a0 = void_area(&s);
    const hs_budget b0 = hs_solver_budget(&s);
    CHECK_NEAR(a0, M_PI * 50e-9 * 50e-9, 1e-3 * a0);
    const double t_end = 0.2e-6 / 300.0;
    CHECK_OK(scene_run(&s, t_end, &err), err);
    const double a1 = void_area(&s);
    const hs_budget b1 = hs_solver_budget(&s);
    double *T = malloc(hs_mesh_cells(&m) * sizeof *T), *p = malloc(hs_mesh_cells(&m) * sizeof *p);
    hs_solver_output(&s, HS_OUT_TEMPERATURE, T);
    hs_solver_output(&s, HS_OUT_PRESSURE, p);
    double dT = 0.0, dp = 0.0;
    for (size_t j = 0; j < m.ny; ++j)
        for (size_t i = 0; i < m.nx; ++i) {
            if (s.f.vf[hs_c(&s.f, (long)i, (long)j)] < 0.5)
                continue;
            dT = fmax(dT, fabs(T[hs_cell(&m, i, j)] - 300.0));
            dp = fmax(dp, fabs(p[hs_cell(&m, i, j)]));
        }
    printf("%ld steps: void area %.4f of initial, max |T - 300 K| = %.3g K, max |p| = %.3g Pa, "
           "mass drift %.1e\n",
           s.step, a1 / a0, dT, dp, b1.mass / b0.mass - 1.0);
    CHECK(fabs(a1 / a0 - 1.0) < 0.01, "void area changed by %.3g", a1 / a0 - 1.0);
    CHECK(dT < 2.0, "temperature excursion %.3g K", dT);
    CHECK(dp < 1e6, "pressure noise %.3g Pa", dp);
    CHECK(fabs(b1.mass / b0.mass - 1.0) < 1e-12, "mass drift");
    free(T);
    free(p);
    hs_solver_free(&s);
    return check_report("pore_advection");
}
