/* The heat of closing void (src/solver/pdv.c): the paper's single pore
 * (0.1 um, Up = 0.75 km/s, sgl) at 50 cells across, through its collapse
 * and the jet's impact. Closure heat shared among the closing cell's
 * neighbourhood, and no tension in material that shares its cell with
 * void (thermo.c), keep the slivers of material in mixed cells from heating
 * by their own pressure: the hottest mixed cell is at most 1.17 times as hot
 * as the hottest pure one at any step (measured; 1.54 with the closure heat
 * kept in the closing cell and tension next to void, where at 200 cells
 * across slivers ran away to 1.3e5 K); asserted at most 1.25. Energy and
 * mass are conserved, and the pore closes. Material at the cavitation floor
 * that shares its cell with void does not push: its pressure ramps from 0
 * at rho_min to the EOS value 1% above. The rest of the slivers' excess
 * heat is not tallied (DeBar's return of the kinetic energy the momentum
 * remap loses, next to light fast nodes): open work. */
#include <stdlib.h>

#include "solver_scene.h"

static void hottest(const hs_solver *s, double *mixed, double *pure)
{
    const hs_fields *f = &s->f;
    *mixed = *pure = 0.0;
    for (long j = 0; j < s->rows; ++j)
        for (long i = 0; i < (long)f->mesh.nx; ++i) {
            const size_t k = hs_c(f, i, j);
            const double phi = f->vf[k];
            if (phi <= 0.01)
                continue;
            const double T = hs_eos_temperature(&s->eos, f->rho[k] / phi, f->e[k]);
            if (phi < 0.99)
                *mixed = fmax(*mixed, T);
            else
                *pure = fmax(*pure, T);
        }
}

int main(void)
{
    const char *ov[] = {"slab.width=0.4 um",
                        "slab.height=0.3 um",
                        "mesh.cell=2 nm",
                        "impact.up=0.75 km/s",
                        "run.strength=sgl",
                        "region.pore.shape=circle",
                        "region.pore.cx=0.2 um",
                        "region.pore.cy=0.12 um",
                        "region.pore.r=0.05 um",
                        "region.pore.material=void",
                        NULL};
    hs_config cfg;
    if (scene_config(&cfg, ov))
        return check_report("closure");
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, 0.4e-6, 0.3e-6, 2e-9, &err), err);
    hs_solver s;
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);
    const hs_budget b0 = hs_solver_budget(&s);
    double worst_ratio = 0.0, worst_t = 0.0, peak = 0.0;
    hs_status st = HS_OK;
    while (st == HS_OK && s.t < 68e-12) {
        st = hs_hydro_step(&s, INFINITY, &err);
        double mixed, pure;
        hottest(&s, &mixed, &pure);
        peak = fmax(peak, fmax(mixed, pure));
        if (pure > 0.0 && mixed / pure > worst_ratio) {
            worst_ratio = mixed / pure;
            worst_t = s.t;
        }
    }
    CHECK_OK(st, err);
    double void_area = 0.0;
    for (long j = 0; j < (long)(0.2e-6 / 2e-9); ++j)
        for (long i = 0; i < (long)m.nx; ++i)
            void_area += 1.0 - hs_solver_vf(&s, i, j);
    const hs_budget b1 = hs_solver_budget(&s);
    const double de = (b1.kinetic + b1.internal) / (b0.kinetic + b0.internal) - 1.0;
    printf("%ld steps to %.1f ps: hottest mixed / hottest pure cell at most %.3f (%.1f ps), "
           "peak %.0f K; void left below 0.2 um %.2f cells; energy drift %.3g, mass %.3g\n",
           s.step, 1e12 * s.t, worst_ratio, 1e12 * worst_t, peak, void_area, de,
           b1.mass / b0.mass - 1.0);
    CHECK(worst_ratio <= 1.25, "mixed cells at most 1.25 x the hottest pure cell (%.3f)",
          worst_ratio);
    CHECK(void_area < 1.0, "the pore closed (%.2f cells of void left)", void_area);
    CHECK(fabs(de) < 1e-3, "energy conserved (%.3g)", de);
    CHECK(fabs(b1.mass / b0.mass - 1.0) < 1e-12, "mass conserved");

    /* material at the cavitation floor next to void does not push
     * (thermo.c): a hot sliver there pumped energy in at 0.5 nm cells */
    const size_t k = hs_c(&s.f, 10, 10);
    const double rho_min = s.rho_min, T_hot = 5000.0;
    double p_eos[3], c2;
    const double dens[3] = {rho_min, 1.005 * rho_min, 1.02 * rho_min};
    double p_mixed[3], p_pure;
    for (int q = 0; q < 3; ++q) {
        const double e = hs_eos_energy_from_temperature(&s.eos, dens[q], T_hot);
        hs_eos_state(&s.eos, dens[q], e, &p_eos[q], &c2);
        s.f.vf[k] = 0.5;
        s.f.rho[k] = 0.5 * dens[q];
        s.f.e[k] = e;
        hs_thermo(&s, s.f.rho, s.f.vf, s.f.e);
        p_mixed[q] = s.f.p[k];
    }
    s.f.vf[k] = 1.0;
    s.f.rho[k] = rho_min;
    s.f.e[k] = hs_eos_energy_from_temperature(&s.eos, rho_min, T_hot);
    hs_thermo(&s, s.f.rho, s.f.vf, s.f.e);
    p_pure = s.f.p[k];
    printf("at %.0f K: mixed cell at rho_min, +0.5%%, +2%%: p %.3g, %.3g, %.3g Pa (EOS %.3g, %.3g, "
           "%.3g); pure at rho_min %.3g\n",
           T_hot, p_mixed[0], p_mixed[1], p_mixed[2], p_eos[0], p_eos[1], p_eos[2], p_pure);
    CHECK(p_eos[0] > 1e9, "the EOS gives the hot floor material a pressure (%.3g)", p_eos[0]);
    CHECK(p_mixed[0] == 0.0, "no push at the floor next to void (%.3g)", p_mixed[0]);
    CHECK(fabs(p_mixed[1] / p_eos[1] - 0.5) < 0.01, "half way up the ramp (%.3g of %.3g)",
          p_mixed[1], p_eos[1]);
    CHECK(p_mixed[2] == p_eos[2], "the EOS pressure above the ramp");
    CHECK(p_pure == p_eos[0], "a pure cell at the floor keeps its pressure");
    hs_solver_free(&s);
    return check_report("closure");
}
