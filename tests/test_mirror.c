/* The paper's single pore (0.1 um, Up = 0.75 km/s, sgl) is mirror
 * symmetric: the periodic domain 0.4 um wide with the pore at its centre
 * equals the half 0.2 um wide between two walls with the pore's centre on
 * one of them (examples/paper-pore.ini runs that half). At 4 nm cells,
 * through the collapse and the jet's impact: the full run is symmetric
 * about the pore's axis to roundoff, and the half run gives the full run's
 * right half: hot area, potency, peak temperature, half the mass and
 * energy. A wall is a mirror for every stage: hourglass forces of the
 * cells behind it, void-node velocities, the closure heat's neighbourhood
 * and DeBar's return all see the image cells, and the budget counts half
 * of each node on a wall. */
#include <stdlib.h>

#include "solver_scene.h"

static hs_status run(hs_solver *s, const char *width, const char *cx, const char *bc, double w,
                     hs_mesh *m, hs_error *err)
{
    const char *ov[] = {width,
                        "slab.height=0.3 um",
                        bc,
                        "mesh.cell=4 nm",
                        "impact.up=0.75 km/s",
                        "run.strength=sgl",
                        "region.pore.shape=circle",
                        cx,
                        "region.pore.cy=0.12 um",
                        "region.pore.r=0.05 um",
                        "region.pore.material=void",
                        NULL};
    hs_config cfg;
    if (scene_config(&cfg, ov))
        return HS_ERUN;
    hs_status st = hs_mesh_make(m, w, 0.3e-6, 4e-9, err);
    if (st == HS_OK)
        st = hs_solver_init(s, &cfg, m, NULL, err);
    if (st == HS_OK)
        st = scene_run(s, 70e-12, err);
    return st;
}

static double temperature(const hs_solver *s, long i, long j)
{
    const size_t k = hs_c(&s->f, i, j);
    const double phi = s->f.vf[k];
    return phi > HS_VF_MIN ? hs_eos_temperature(&s->eos, s->f.rho[k] / phi, s->f.e[k]) : 0.0;
}

int main(void)
{
    hs_error err;
    hs_mesh mf, mh;
    hs_solver full, half;
    CHECK_OK(run(&full, "slab.width=0.4 um", "region.pore.cx=0.2 um", "slab.bc_x=periodic",
                 0.4e-6, &mf, &err),
             err);
    CHECK_OK(run(&half, "slab.width=0.2 um", "region.pore.cx=0 um", "slab.bc_x=wall", 0.2e-6,
                 &mh, &err),
             err);
    const long nx = (long)mh.nx, ny = (long)mh.ny;
    double sym = 0.0, dT = 0.0, dphi = 0.0, Tmax = 0.0, hot_h = 0.0, hot_f = 0.0, pot_h = 0.0,
           pot_f = 0.0, peak_h = 0.0;
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            const double Tr = temperature(&full, nx + i, j), Tl = temperature(&full, nx - 1 - i, j);
            Tmax = fmax(Tmax, Tr);
            sym = fmax(sym, fabs(Tr - Tl));
            dT = fmax(dT, fabs(temperature(&half, i, j) - Tr));
            dphi = fmax(dphi, fabs(hs_solver_vf(&half, i, j) - hs_solver_vf(&full, nx + i, j)));
            const double Th = temperature(&half, i, j);
            if (Th > 600.0)
                hot_h += hs_solver_vf(&half, i, j), pot_h += hs_solver_vf(&half, i, j) * Th;
            if (Tr > 600.0)
                hot_f += hs_solver_vf(&full, nx + i, j), pot_f += hs_solver_vf(&full, nx + i, j) * Tr;
            peak_h = fmax(peak_h, Th);
        }
    const hs_budget bf = hs_solver_budget(&full), bh = hs_solver_budget(&half);
    const double dm = 2.0 * bh.mass / bf.mass - 1.0;
    const double de = 2.0 * (bh.internal + bh.kinetic) / (bf.internal + bf.kinetic) - 1.0;
    printf("to %.1f / %.1f ps in %ld / %ld steps: full run's asymmetry %.3g K, half against "
           "full %.3g K and phi %.3g (peak %.0f K); mass %.3g, energy %.3g\n",
           1e12 * full.t, 1e12 * half.t, full.step, half.step, sym, dT, dphi, Tmax, dm, de);
    printf("above 600 K: %.2f / %.2f cells, potency %.1f / %.1f K cells, peak %.0f / %.0f K\n", hot_h,
           hot_f, pot_h, pot_f, peak_h, Tmax);
    CHECK(Tmax > 1000.0, "the pore collapsed and heated (peak %.0f K)", Tmax);
    CHECK(sym < 1e-6 * Tmax, "the full run is mirror symmetric (%.3g K)", sym);
    CHECK(full.step == half.step, "the same steps (%ld, %ld)", full.step, half.step);
    /* Not bitwise: the periodic run leaves roundoff mass (1e-15 kg/m^3)
     * in void cells next to its mirror plane, where the walled half has
     * exact zeros, and the jet amplifies the difference (measured: 31 K in
     * the worst cell, hot area 0.5%, potency 0.4%, peak 0.25%, energy
     * 1.1e-4). Asserted at about 4 times those. */
    CHECK(fabs(hot_h / hot_f - 1.0) < 0.02, "hot area within 2%% (%.2f, %.2f cells)", hot_h, hot_f);
    CHECK(fabs(pot_h / pot_f - 1.0) < 0.02, "potency within 2%% (%.1f, %.1f)", pot_h, pot_f);
    CHECK(fabs(peak_h / Tmax - 1.0) < 0.01, "peak within 1%% (%.0f, %.0f K)", peak_h, Tmax);
    CHECK(dT < 0.05 * Tmax, "no cell off by 5%% of the peak (%.3g K)", dT);
    CHECK(dphi < 1e-3, "volume fractions within 1e-3 (%.3g)", dphi);
    CHECK(fabs(dm) < 1e-12, "half the mass (%.3g)", dm);
    CHECK(fabs(de) < 5e-4, "half the energy (%.3g)", de);
    hs_solver_free(&full);
    hs_solver_free(&half);
    return check_report("mirror");
}
