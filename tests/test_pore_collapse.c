/* One empty pore hit by the 0.6 km/s shock in HNS (DESIGN §12), D = 0.1 um
 * and 1 um, 20 cells across: the pore collapses fully before the shock
 * reaches the free surface, the upstream wall runs in faster than the
 * downstream wall (the jet forms from the upstream side), mass is conserved
 * to round-off and the total energy drifts under 0.5% (the walls are at
 * rest in the piston frame: no boundary work). */
#include <stdlib.h>

#include "solver_scene.h"

typedef struct {
    double area, y_lo, y_hi;
} pore_shape;

/* Void below y_cut (the pore, not the void above the free surface). */
static pore_shape measure(const hs_solver *s, double y_cut)
{
    const hs_fields *f = &s->f;
    const double dx = f->mesh.dx;
    pore_shape p = {0.0, INFINITY, -INFINITY};
    for (long j = 0; j < (long)f->mesh.ny && ((double)j + 0.5) * dx < y_cut; ++j)
        for (long i = 0; i < (long)f->mesh.nx; ++i) {
            const double v = 1.0 - f->vf[hs_c(f, i, j)];
            p.area += v * dx * dx;
            if (v > 0.5) {
                p.y_lo = fmin(p.y_lo, ((double)j + 0.5) * dx);
                p.y_hi = fmax(p.y_hi, ((double)j + 0.5) * dx);
            }
        }
    return p;
}

static void collapse(double D)
{
    const double dx = D / 20.0, W = 4.0 * D, H = 6.0 * D;
    char k[8][80];
    snprintf(k[0], 80, "slab.width=%.17g", W);
    snprintf(k[1], 80, "slab.height=%.17g", H);
    snprintf(k[2], 80, "mesh.cell=%.17g", dx);
    snprintf(k[3], 80, "region.pore.cx=%.17g", 0.5 * W);
    snprintf(k[4], 80, "region.pore.cy=%.17g", 2.5 * D);
    snprintf(k[5], 80, "region.pore.r=%.17g", 0.5 * D);
    const char *ov[] = {k[0], k[1], k[2], "impact.up=0.6 km/s", "region.pore.shape=circle",
                        k[3], k[4], k[5], "region.pore.material=void", NULL};
    hs_config cfg;
    if (scene_config(&cfg, ov))
        return;
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, W, H, dx, &err), err);
    hs_solver s;
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);
    const hs_budget b0 = hs_solver_budget(&s);
    const pore_shape p0 = measure(&s, 4.0 * D);
    double upstream = NAN, downstream = NAN, t_half = NAN, t_closed = NAN;
    for (;;) {
        if (hs_hydro_step(&s, 1.0, &err) != HS_OK) {
            CHECK_OK(HS_ERUN, err);
            break;
        }
        const pore_shape p = measure(&s, 4.0 * D);
        if (isnan(t_half) && p.area < 0.5 * p0.area) {
            t_half = s.t;
            /* lab frame: the solver's material moves at -up before the shock */
            upstream = p.y_lo - p0.y_lo + s.par.up * s.t;
            downstream = p0.y_hi - p.y_hi - s.par.up * s.t;
        }
        if (isnan(t_closed) && p.area < 0.01 * p0.area)
            t_closed = s.t;
        if (hs_shock_front(&s) >= hs_free_surface(&s) - 2.0 * dx)
            break;
    }
    const hs_budget b1 = hs_solver_budget(&s);
    const double drift = (b1.kinetic + b1.internal) / (b0.kinetic + b0.internal) - 1.0;
    double *T = malloc(hs_mesh_cells(&m) * sizeof *T);
    hs_solver_output(&s, HS_OUT_TEMPERATURE, T);
    double T_max = 0.0;
    for (size_t c = 0; c < hs_mesh_cells(&m); ++c)
        T_max = fmax(T_max, T[c]);
    free(T);
    printf("D = %.2g um: half area at %.4g ns (upstream wall moved %.3g D, downstream %.3g D), "
           "closed at %.4g ns, shock out at %.4g ns, T_max %.0f K, energy drift %.2e, mass "
           "drift %.1e\n",
           D * 1e6, t_half * 1e9, upstream / D, downstream / D, t_closed * 1e9, s.t * 1e9, T_max,
           drift, b1.mass / b0.mass - 1.0);
    CHECK(!isnan(t_closed) && t_closed < s.t, "the pore collapses fully");
    CHECK(upstream > 2.0 * downstream, "jet from the upstream wall: %.3g D vs %.3g D",
          upstream / D, downstream / D);
    CHECK(T_max > 600.0, "a hot spot forms (T_max %.0f K)", T_max);
    CHECK(fabs(b1.mass / b0.mass - 1.0) < 1e-12, "mass drift %.2g", b1.mass / b0.mass - 1.0);
    CHECK(fabs(drift) < 5e-3, "energy drift %.3g", drift);
    hs_solver_free(&s);
}

int main(void)
{
    collapse(0.1e-6);
    collapse(1e-6);
    return check_report("pore_collapse");
}
