/* Stability (issue 6): on the stability study's pore scene, the default
 * CFL (0.4), 1.5 times it and the main job's 0.7 (examples/hns-slab.ini)
 * are stable at every piston velocity from 0.3
 * to 3 km/s (0.3 and 3 tried here; `hotspot study stability` sweeps 0.3, 0.6,
 * 1, 2, 3) with strength none and sgl, so the default sits inside the
 * stable region with margin; every run that is not stable (CFL 1.2) was
 * stopped by a guard, none finished silently wrong (energy budget off by
 * more than 5%, a negative temperature, a non-finite field); and a run file
 * written up to a guard failure holds no NaN. */
#include <stdlib.h>
#include <string.h>

#include "hotspot/io/run_io.h"
#include "hotspot/run.h"
#include "hotspot/study.h"
#include "solver_scene.h"

static const char *const OV[] = {"slab.width=0.2 um", "slab.height=0.3 um", "mesh.cell=5 nm",
                                 "region.pore.shape=circle", "region.pore.cx=0.1 um",
                                 "region.pore.cy=0.12 um", "region.pore.r=25 nm",
                                 "region.pore.material=void", NULL};

int main(void)
{
    hs_config cfg;
    if (scene_config(&cfg, OV))
        return check_report("stability");
    static const double cfls[] = {0.4, 0.6, 0.7, 1.2}, ups[] = {300.0, 3000.0};
    static const int models[] = {HS_STRENGTH_NONE, HS_STRENGTH_SGL};
    hs_error err;
    int guards = 0;
    for (int m = 0; m < 2; ++m)
        for (int u = 0; u < 2; ++u)
            for (int c = 0; c < 4; ++c) {
                hs_config k = cfg;
                k.run.cfl = cfls[c];
                k.impact.up = ups[u];
                const hs_variant v = {"", HS_REMAP_VANLEER, HS_INTERFACE_PLIC, models[m]};
                hs_scene_run r;
                CHECK_OK(hs_study_scene(&k, &v, 40, NULL, &r, &err), err);
                const bool wrong = r.ok && (!(fabs(r.energy_drift) <= 0.05) || !(r.min_T >= 0.0) ||
                                            !r.finite);
                printf("  %s, CFL %.1f, %4.0f m/s: %s, %ld steps, drift %.2e%s%s\n",
                       models[m] ? "sgl" : "none", cfls[c], ups[u],
                       !r.ok ? "guard" : wrong ? "SILENTLY WRONG" : "stable", r.steps,
                       r.energy_drift, r.ok ? "" : ": ", r.failure);
                CHECK(!wrong, "never silently wrong (CFL %.1f, %.0f m/s)", cfls[c], ups[u]);
                if (cfls[c] <= 0.7)
                    CHECK(r.ok && !wrong, "CFL %.1f stable at %.0f m/s (model %d)", cfls[c],
                          ups[u], models[m]);
                guards += !r.ok;
                hs_scene_run_free(&r);
            }
    CHECK(guards > 0, "CFL 1.2 is caught by a guard (%d runs)", guards);

    /* a run file written up to a guard failure: snapshots so far, no NaN */
    hs_config k = cfg;
    k.run.cfl = 1.2;
    k.impact.up = 3000.0;
    k.run.snapshots = 2;
    hs_micro m;
    memset(&m, 0, sizeof m);
    m.width = k.slab.width;
    m.height = k.slab.height;
    m.periodic_x = true;
    CHECK_OK(hs_mesh_make(&m.mesh, m.width, m.height, k.mesh.cell, &err), err);
    const hs_run_options o = {"stability_guard", "test", false, false};
    hs_run_result res;
    const hs_status st = hs_run_simulation(&k, &m, &o, &res, &err);
    CHECK(st == HS_ERUN && res.failed, "the guard stopped the run: %s", err.msg);
    long checked = 0, bad = 0;
    for (long snap = 0; snap < (long)res.snapshots; ++snap) {
        hs_run_snapshot rs;
        hs_error rerr;
        if (hs_run_read("stability_guard.h5", snap, &rs, &rerr) != HS_OK) {
            CHECK_OK(HS_EINPUT, rerr);
            break;
        }
        const double *f[] = {rs.temperature, rs.void_fraction, rs.density, rs.shocked,
                             rs.heat_plastic, rs.heat_viscous};
        for (size_t q = 0; q < 6; ++q)
            for (size_t c = 0; c < rs.nx * rs.ny; ++c)
                bad += !isfinite(f[q][c]);
        ++checked;
        CHECK(rs.status && strncmp(rs.status, "failed:", 7) == 0, "status says what failed: %s",
              rs.status ? rs.status : "(none)");
        hs_run_snapshot_free(&rs);
    }
    printf("guarded run: %ld steps, %zu snapshots kept, %ld non-finite values; %s\n", res.steps,
           res.snapshots, bad, err.msg);
    CHECK(checked > 0 && bad == 0, "no NaN reached the run file (%ld snapshots)", checked);
    return check_report("stability");
}
