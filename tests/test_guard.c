/* The guard (src/solver/guard.c) tests each row with a fast branch-free
 * bound and only rows that fail it cell by cell. Whatever the fast test
 * decides, the guard must report exactly what the plain test would: the
 * first cell in row-major order whose density, energy or velocity is not
 * finite, whose volume fraction is outside [0, 1], whose Lagrangian volume
 * is not positive, or whose material has a non-positive density or a
 * temperature below 0 K (hs_eos_temperature, with its exponential). Random
 * states lie within a millikelvin of 0 K on either side, sit outside the
 * isentrope's table (deep tension and compression) or in its last half
 * interval (where the row test's clamp into the table must leave t as it
 * is), in void and in mixed cells, for HNS and the ideal gas. */
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "solver_scene.h"

static unsigned long long lcg = 88172645463325252ULL;
static double uniform(void) /* [0, 1) */
{
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(lcg >> 11) * 0x1.0p-53;
}

/* The plain test of DESIGN §8, independent of the guard's code. */
static bool plain_ok(const hs_solver *s, long i, long j)
{
    const hs_fields *f = &s->f;
    const size_t k = hs_c(f, i, j), n = hs_n(f, i, j);
    const double phi = f->vf[k];
    if (!isfinite(f->rho[k]) || !isfinite(f->e[k]) || !(phi >= 0.0 && phi <= 1.0) ||
        !(f->vol_1[k] > 0.0) || !isfinite(f->u_0[n]) || !isfinite(f->v_0[n]))
        return false;
    if (phi <= HS_VF_MIN)
        return true;
    return f->rho[k] > 0.0 && hs_eos_temperature(&s->eos, f->rho[k] / phi, f->e[k]) >= 0.0;
}

/* One random cell state; most are sound, a few of every kind are not. */
static void random_cell(hs_solver *s, size_t k, size_t n, double bad_rate)
{
    hs_fields *f = &s->f;
    const double r = uniform();
    const double phi = r < 0.1 ? 0.0 : r < 0.3 ? uniform() : 1.0;
    /* densities across the isentrope's table (for HNS eta from -0.5 to
     * 0.95 / s) and, 1 in 100, outside it on either side; temperatures up
     * to 2000 K, 1 in 200 within a millikelvin of 0 K (where the guard's
     * row test leaves the decision to the exact test). Rare, so that most
     * rows pass the row test and a wrong row test would show. */
    const double lo = s->eos.e_s ? s->eos.eta_min : -0.5, hi = s->eos.e_s ? s->eos.eta_max : 0.5;
    const double out = uniform();
    /* 1 in 10 000 in the table's last half interval, half of those just
     * below 0 K */
    const bool last_half = out >= 0.01 && out < 0.0101 && s->eos.e_s;
    const double eta = out < 0.005  ? lo - 0.2 * uniform()
                       : out < 0.01 ? hi + 0.02 * uniform()
                       : last_half  ? hi - 0.5 * s->eos.deta * uniform()
                                    : lo + (hi - lo) * uniform();
    const double rho_m = s->eos.rho0 / (1.0 - eta);
    const double T = last_half && uniform() < 0.5 ? -1e-3 * uniform()
                     : uniform() < 0.005          ? 1e-3 * uniform()
                                                  : 2000.0 * uniform();
    f->vf[k] = phi;
    f->rho[k] = phi * rho_m;
    f->e[k] = hs_eos_energy_from_temperature(&s->eos, rho_m, T);
    f->vol_1[k] = 1.0;
    f->u_0[n] = f->v_0[n] = 10.0;
    if (uniform() < bad_rate) {
        const int what = (int)(7.0 * uniform());
        if (what == 0)
            f->rho[k] = NAN;
        else if (what == 1)
            f->e[k] = INFINITY;
        else if (what == 2)
            f->vf[k] = 1.0 + 1e-9;
        else if (what == 3)
            f->vol_1[k] = 0.0;
        else if (what == 4)
            f->v_0[n] = NAN;
        else if (what == 5)
            f->rho[k] = phi > HS_VF_MIN ? -1.0 : f->rho[k];
        else /* just below 0 K */
            f->e[k] = hs_eos_energy_from_temperature(&s->eos, rho_m, -1e-6 * uniform());
    }
}

static void trials(const char *material, int n_trials)
{
    hs_config cfg;
    const char *over[] = {"slab.width=0.64 um",
                          "slab.height=0.48 um",
                          "mesh.cell=10 nm",
                          "impact.up=0",
                          material,
                          NULL};
    if (scene_config(&cfg, over) != 0)
        return;
    hs_solver s;
    hs_error err;
    hs_mesh m;
    CHECK_OK(hs_mesh_make(&m, 0.64e-6, 0.48e-6, 10e-9, &err), err);
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);
    const long nx = (long)s.f.mesh.nx, ny = s.rows;
    int reported = 0, clean = 0, mismatch = 0;
    for (int t = 0; t < n_trials; ++t) {
        const double bad_rate = t % 3 == 0 ? 0.0 : t % 3 == 1 ? 2e-4 : 2e-3;
        long first = -1;
        for (long j = 0; j < ny; ++j)
            for (long i = 0; i < nx; ++i) {
                random_cell(&s, hs_c(&s.f, i, j), hs_n(&s.f, i, j), bad_rate);
                if (first < 0 && !plain_ok(&s, i, j))
                    first = j * nx + i;
            }
        const hs_status st = hs_guard(&s, &err);
        char want[64] = "";
        if (first >= 0)
            snprintf(want, sizeof want, "cell (%ld, %ld)", first % nx, first / nx);
        const bool same = first < 0 ? st == HS_OK : st == HS_ERUN && strstr(err.msg, want);
        mismatch += !same;
        if (!same && mismatch <= 3)
            fprintf(stderr, "%s trial %d: expected %s, guard said %s\n", material, t,
                    first < 0 ? "no failure" : want, st == HS_OK ? "ok" : err.msg);
        reported += first >= 0;
        clean += first < 0;
    }
    CHECK(mismatch == 0, "%s: the guard reports the plain test's first failure (%d of %d differ)",
          material, mismatch, n_trials);
    CHECK(reported > n_trials / 4 && clean > n_trials / 10,
          "%s: the trials have both failures (%d) and sound states (%d)", material, reported,
          clean);
    hs_solver_free(&s);
}

int main(void)
{
    trials("material.name=hns", 300);
    trials("material.name=ideal-gas", 100);
    return check_report("test_guard");
}
