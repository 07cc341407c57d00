/* Viscous pore collapse in SGL's drag limit (issue 4, test 2): with C1 ->
 * infinity the thermal term vanishes and, with Y_A = 0 and a Peierls stress
 * out of reach, SGL is a Maxwell fluid of viscosity mu = C2 / 3 (von Mises
 * stress 3 mu times the equivalent strain rate) whose relaxation time mu / G
 * (66 ps) is short beside the collapse. A cylindrical pore of radius a in
 * HNS pre-pressurised to P (periodic box) then closes as an incompressible
 * viscous shell at low Reynolds number Re = a sqrt(rho P) / mu: dA/dt =
 * -(P / mu) A (Carroll & Holt, for the cylinder). The box is finite, so the
 * far-field pressure falls a little as the pore closes; the prediction
 * integrates the measured mean pressure of the material: ln(A(t1) / A(t0))
 * = -(1 / mu) * integral of P dt. Fitted rate within 5%. */
#include <stdlib.h>

#include "solver_scene.h"

/* The pore's area and the material's mean pressure. p is not kept between
 * steps (its storage holds the remap's scratch: fields.c), so it is made
 * from the state first, as the next step's EOS pass would. */
static double pore_area(hs_solver *s, double *mean_p)
{
    hs_thermo(s, s->f.rho, s->f.vf, s->f.e);
    const hs_fields *f = &s->f;
    const double V = f->mesh.dx * f->mesh.dx;
    double area = 0.0, pv = 0.0, vm = 0.0;
    for (long j = 0; j < (long)f->mesh.ny; ++j)
        for (long i = 0; i < (long)f->mesh.nx; ++i) {
            const size_t k = hs_c(f, i, j);
            area += (1.0 - f->vf[k]) * V;
            pv += f->p[k] * f->vf[k] * V;
            vm += f->vf[k] * V;
        }
    *mean_p = pv / vm;
    return area;
}

int main(void)
{
    const double a = 50e-9, L = 1.5e-6, P = 300e6;
    const int n = 180;
    char cell[64], width[64], height[64], pressure[64], radius[64], centre_x[64], centre_y[64];
    snprintf(cell, sizeof cell, "mesh.cell=%.17g", L / n);
    snprintf(width, sizeof width, "slab.width=%.17g", L);
    snprintf(height, sizeof height, "slab.height=%.17g", L);
    snprintf(pressure, sizeof pressure, "region.all.pressure=%.17g", P);
    snprintf(radius, sizeof radius, "region.pore.r=%.17g", a);
    snprintf(centre_x, sizeof centre_x, "region.pore.cx=%.17g", 0.5 * L);
    snprintf(centre_y, sizeof centre_y, "region.pore.cy=%.17g", 0.5 * L);
    const char *ov[] = {cell, width, height, "slab.bc_bottom=periodic", "slab.bc_top=periodic",
                        "impact.up=0", "run.strength=sgl", "material.C1=1e30", "material.Y_A=0",
                        "material.Y_P=1e15", "region.all.shape=rectangle", "region.all.x0=0",
                        "region.all.x1=1.5um", "region.all.y0=0", "region.all.y1=1.5um",
                        "region.all.material=hns", pressure, "region.pore.shape=circle", centre_x,
                        centre_y, radius, "region.pore.material=void", NULL};
    hs_config cfg;
    if (scene_config(&cfg, ov))
        return check_report("viscous_collapse");
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, L, L, L / n, &err), err);
    hs_solver s;
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);
    const double mu = s.str.C2 / 3.0, rho0 = s.eos.rho0;
    const double re = a * sqrt(rho0 * P) / mu;

    const double t0 = 0.1e-9, t1 = 0.7e-9;
    double p_mean, A0 = NAN, integral = 0.0, p_prev = NAN, t_prev = NAN;
    const double A_init = pore_area(&s, &p_mean);
    while (s.t < t1 * (1.0 - 1e-12)) {
        const double next = s.t < t0 ? t0 : t1;
        if (hs_hydro_step(&s, next - s.t, &err) != HS_OK) {
            CHECK_OK(HS_ERUN, err);
            break;
        }
        const double A = pore_area(&s, &p_mean);
        if (isnan(A0) && s.t >= t0 * (1.0 - 1e-12)) {
            A0 = A;
        } else if (!isnan(A0)) {
            integral += 0.5 * (p_mean + p_prev) * (s.t - t_prev);
        }
        p_prev = p_mean;
        t_prev = s.t;
    }
    const double A1 = pore_area(&s, &p_mean);
    const double measured = -log(A1 / A0), predicted = integral / mu;
    printf("viscous collapse: a = %.0f nm (%.1f cells), P = %.0f MPa, Re = %.3f, mu = %.4f Pa s: "
           "A/A(0) %.4f at %.2f ns, %.4f at %.2f ns; ln-decay %.4f measured, %.4f predicted "
           "(ratio %.4f), far-field p now %.1f MPa, %ld steps\n",
           1e9 * a, a / (L / n), 1e-6 * P, re, mu, A0 / A_init, 1e9 * t0, A1 / A_init, 1e9 * t1,
           measured, predicted, measured / predicted, 1e-6 * p_mean, s.step);
    CHECK(re < 0.1, "low Reynolds number: %.3f", re);
    CHECK(A1 < 0.9 * A0, "the pore closes: %.4f of its area", A1 / A0);
    CHECK(fabs(measured / predicted - 1.0) < 0.05, "rate %.4f vs %.4f", measured, predicted);
    hs_solver_free(&s);
    return check_report("viscous_collapse");
}
