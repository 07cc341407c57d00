/* The still material ahead of the shock (issue 6; src/solver/quiescent.c):
 * stepping only the rows a wave has reached gives the answer of stepping
 * the whole mesh. Without pores the two agree to rounding (the still
 * material is uniform, so the full mesh's remap moves it exactly too), for
 * each strength model (hydro and sgl have an elastic precursor ahead of the
 * shock); with pores they differ only by the remap's transport of the pores
 * before the shock reaches them, which the window does not do. Mass and
 * energy are conserved with the window as without it, the work falls, and
 * the window never lets a wave reach its top. */
#include <stdlib.h>
#include <string.h>

#include "solver_scene.h"

typedef struct {
    double *out;       /* all output fields */
    double mass_drift; /* relative */
    double energy_drift;
    double stepped; /* cells stepped / (cells x steps) */
    long rows_mid;  /* window rows half way */
    long steps;
    bool top_quiet; /* the window's top rows never moved off -up by 1e-9 up */
} result;

static int run(const char *model, const char *mode, bool pores, double width, double height,
               double t_end, result *r)
{
    char w[64], h[64];
    snprintf(w, sizeof w, "slab.width=%g um", width * 1e6);
    snprintf(h, sizeof h, "slab.height=%g um", height * 1e6);
    const char *plain[] = {w, h, "mesh.cell=5 nm", model, mode, NULL};
    const char *porous[] = {w,
                            h,
                            "mesh.cell=5 nm",
                            model,
                            mode,
                            "region.a.shape=circle",
                            "region.a.cx=0.05 um",
                            "region.a.cy=0.2 um",
                            "region.a.r=22 nm",
                            "region.a.material=void",
                            "region.b.shape=circle",
                            "region.b.cx=0.14 um",
                            "region.b.cy=0.33 um",
                            "region.b.r=31 nm",
                            "region.b.material=void",
                            "region.c.shape=circle",
                            "region.c.cx=0.08 um",
                            "region.c.cy=0.47 um",
                            "region.c.r=12 nm",
                            "region.c.material=void",
                            NULL};
    hs_config cfg;
    if (scene_config(&cfg, pores ? porous : plain))
        return -1;
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, width, height, 5e-9, &err), err);
    hs_solver s;
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);
    const hs_budget b0 = hs_solver_budget(&s);
    r->top_quiet = true;
    r->rows_mid = -1;
    hs_status st = HS_OK;
    while (st == HS_OK && s.t < t_end * (1.0 - 1e-12)) {
        st = hs_hydro_step(&s, t_end - s.t, &err);
        if (r->rows_mid < 0 && s.t >= 0.5 * t_end)
            r->rows_mid = s.rows;
        if (hs_windowed(&s))
            for (long j = s.rows - 4; j <= s.rows; ++j)
                for (long i = 0; i <= (long)m.nx; ++i) {
                    const size_t n = hs_n(&s.f, i, j);
                    if (fabs(s.f.u_0[n]) > 1e-9 * s.par.up ||
                        fabs(s.f.v_0[n] + s.par.up) > 1e-9 * s.par.up)
                        r->top_quiet = false;
                }
    }
    CHECK_OK(st, err);
    const hs_budget b1 = hs_solver_budget(&s);
    r->mass_drift = b1.mass / b0.mass - 1.0;
    r->energy_drift = (b1.kinetic + b1.internal) / (b0.kinetic + b0.internal) - 1.0;
    r->stepped = s.cell_steps / ((double)s.step * (double)hs_mesh_cells(&m));
    r->steps = s.step;
    const size_t cells = hs_mesh_cells(&m);
    r->out = malloc((size_t)HS_OUT_COUNT * cells * sizeof *r->out);
    for (int k = 0; k < HS_OUT_COUNT; ++k)
        hs_solver_output(&s, (hs_output_field)k, r->out + (size_t)k * cells);
    hs_solver_free(&s);
    return st == HS_OK ? 0 : -1;
}

/* Largest difference of one output field, relative to its largest value. */
static double field_diff(const result *a, const result *b, hs_output_field k, size_t cells)
{
    double d = 0.0, scale = 0.0;
    for (size_t c = 0; c < cells; ++c) {
        const double x = a->out[(size_t)k * cells + c], y = b->out[(size_t)k * cells + c];
        d = fmax(d, fabs(x - y));
        scale = fmax(scale, fmax(fabs(x), fabs(y)));
    }
    return scale > 0.0 ? d / scale : d;
}

/* Mean temperature of the shocked material, area-weighted. */
static double shocked_mean_T(const result *r, size_t cells)
{
    double sum = 0.0, area = 0.0;
    for (size_t c = 0; c < cells; ++c) {
        const double phi = 1.0 - r->out[(size_t)HS_OUT_VOID_FRACTION * cells + c];
        if (r->out[(size_t)HS_OUT_SHOCKED * cells + c] < 0.5 || phi < 0.5)
            continue;
        sum += phi * r->out[(size_t)HS_OUT_TEMPERATURE * cells + c];
        area += phi;
    }
    return area > 0.0 ? sum / area : NAN;
}

/* Hot area: material above 500 K. */
static double hot_area(const result *r, size_t cells)
{
    double area = 0.0;
    for (size_t c = 0; c < cells; ++c) {
        const double phi = 1.0 - r->out[(size_t)HS_OUT_VOID_FRACTION * cells + c];
        if (r->out[(size_t)HS_OUT_TEMPERATURE * cells + c] > 500.0)
            area += phi;
    }
    return area;
}

int main(void)
{
    static const char *const models[] = {"run.strength=none", "run.strength=hydro",
                                         "run.strength=sgl"};
    /* no pores: 20 x 200 cells, the shock half way up */
    const double w0 = 0.1e-6, h0 = 1.0e-6, t0 = 0.15e-9;
    const size_t cells0 = 20 * 200;
    for (int k = 0; k < 3; ++k) {
        result a, b;
        if (run(models[k], "run.quiescent=skip", false, w0, h0, t0, &a) ||
            run(models[k], "run.quiescent=compute", false, w0, h0, t0, &b))
            return check_report("quiescent");
        double worst = 0.0;
        for (int f = 0; f < HS_OUT_COUNT; ++f)
            worst = fmax(worst, field_diff(&a, &b, (hs_output_field)f, cells0));
        printf("%s, no pores: %ld / %ld steps, stepped %.3f, window half way %ld of 200 rows, "
               "largest field difference %.3g\n",
               models[k], a.steps, b.steps, a.stepped, a.rows_mid, worst);
        CHECK(a.steps == b.steps, "%s: the same steps (%ld, %ld)", models[k], a.steps, b.steps);
        CHECK(worst < 1e-9, "%s: skip = compute to rounding without pores (%.3g)", models[k],
              worst);
        CHECK(a.stepped < 0.8 && b.stepped == 1.0, "%s: work skipped (%.3f)", models[k], a.stepped);
        CHECK(a.rows_mid > 0 && a.rows_mid < 200, "%s: a window half way (%ld rows)", models[k],
              a.rows_mid);
        CHECK(a.top_quiet, "%s: no wave reached the window's top", models[k]);
        CHECK(fabs(a.mass_drift) < 1e-12, "%s: mass conserved with the window (%.3g)", models[k],
              a.mass_drift);
        CHECK(fabs(a.energy_drift - b.energy_drift) < 1e-9,
              "%s: the energy budget as without it (%.3g, %.3g)", models[k], a.energy_drift,
              b.energy_drift);
        free(a.out);
        free(b.out);
    }

    /* three pores ahead of the shock, 40 x 120 cells, until the shock has
     * passed them all */
    const double w1 = 0.2e-6, h1 = 0.6e-6, t1 = 0.16e-9;
    const size_t cells1 = 40 * 120;
    for (int k = 0; k < 3; k += 2) {
        result a, b;
        if (run(models[k], "run.quiescent=skip", true, w1, h1, t1, &a) ||
            run(models[k], "run.quiescent=compute", true, w1, h1, t1, &b))
            return check_report("quiescent");
        const double Ta = shocked_mean_T(&a, cells1), Tb = shocked_mean_T(&b, cells1);
        const double ha = hot_area(&a, cells1), hb = hot_area(&b, cells1);
        printf("%s, pores: stepped %.3f; shocked mean T %.3f / %.3f K; hot cells %.2f / %.2f; "
               "mass drift %.2g / %.2g; energy drift %.3g / %.3g\n",
               models[k], a.stepped, Ta, Tb, ha, hb, a.mass_drift, b.mass_drift, a.energy_drift,
               b.energy_drift);
        CHECK(a.stepped < 0.9, "%s, pores: work skipped (%.3f)", models[k], a.stepped);
        CHECK(fabs(Ta - Tb) < 0.5, "%s, pores: shocked mean temperature within 0.5 K", models[k]);
        CHECK(fabs(ha - hb) < 0.1 * hb, "%s, pores: hot area within 10%%", models[k]);
        CHECK(fabs(a.mass_drift) < 1e-12, "%s, pores: mass conserved (%.3g)", models[k],
              a.mass_drift);
        CHECK(fabs(a.energy_drift) < 2.0 * fabs(b.energy_drift) + 1e-6,
              "%s, pores: energy drift no worse (%.3g vs %.3g)", models[k], a.energy_drift,
              b.energy_drift);
        CHECK(a.top_quiet, "%s, pores: no wave reached the window's top", models[k]);
        free(a.out);
        free(b.out);
    }
    return check_report("quiescent");
}
