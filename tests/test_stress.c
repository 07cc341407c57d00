/* The stress update (src/solver/stress.c) computes each row branch-free,
 * with the melt test by a bound on T without the exponential, and leaves
 * the cells that need more (an SGL return, T near or above melting, a
 * density outside the melt curve's monotone range, a state outside the
 * isentrope's table) to the exact per-cell code. Whatever the row decides,
 * the fields must be bitwise those of the plain update cell by cell: the
 * exact temperature (hs_eos_temperature, with its exponential; for SGL
 * hs_eos_temperature_cold, from the 0 K isentrope's table) and
 * hs_strength_update, with the work terms in the same order. Random states:
 * void, mixed and full cells; still cells (no deviator, no motion);
 * temperatures up to 2000 K, one in five within 2 K of T_m0 and one in ten
 * within 1e-6 of the melt curve; densities across the isentrope's table and
 * outside it, below rho0 and just above it (where T_m is near T_m0); deviators from zero to past
 * the yield surface; for hydro and sgl, with and without hourglass control. */
#include <string.h>

#include "check.h"
#include "hotspot/strength.h"
#include "solver_scene.h"

static unsigned long long lcg = 0x9E3779B97F4A7C15ULL;
static double uniform(void) /* [0, 1) */
{
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(lcg >> 11) * 0x1.0p-53;
}

/* The update of DESIGN §8 cell by cell, as the solver did it before its
 * rows were vectorised; independent of stress.c's code. */
static double plain_stress(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double h = 0.5 / f->mesh.dx, dt = s->dt, V = f->mesh.dx * f->mesh.dx;
    const double *u0 = f->u_0, *v0 = f->v_0, *u1 = f->u_1, *v1 = f->v_1;
    double total = 0.0;
    for (long j = 0; j < ny; ++j) {
        double work = 0.0;
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            const double phi = f->vf_1[k];
            if (phi <= HS_VF_MIN) {
                f->sxx[k] = f->syy[k] = f->sxy[k] = 0.0;
                continue;
            }
            const size_t n00 = hs_n(f, i, j), n10 = hs_n(f, i + 1, j);
            const size_t n01 = hs_n(f, i, j + 1), n11 = hs_n(f, i + 1, j + 1);
            const double ua = 0.5 * (u0[n00] + u1[n00]), ub = 0.5 * (u0[n10] + u1[n10]);
            const double uc = 0.5 * (u0[n01] + u1[n01]), ud = 0.5 * (u0[n11] + u1[n11]);
            const double va = 0.5 * (v0[n00] + v1[n00]), vb = 0.5 * (v0[n10] + v1[n10]);
            const double vc = 0.5 * (v0[n01] + v1[n01]), vd = 0.5 * (v0[n11] + v1[n11]);
            const double l_xx = h * ((ub + ud) - (ua + uc)), l_xy = h * ((uc + ud) - (ua + ub));
            const double l_yx = h * ((vb + vd) - (va + vc)), l_yy = h * ((vc + vd) - (va + vb));
            const double rho_m = f->rho_1[k] / phi;
            double S[3] = {f->sxx[k], f->syy[k], f->sxy[k]};
            const double w_dev =
                phi * dt * (S[0] * l_xx + S[1] * l_yy + S[2] * (l_xy + l_yx)) / f->rho[k];
            const double n_xx = h * ((u1[n10] + u1[n11]) - (u1[n00] + u1[n01]));
            const double n_xy = h * ((u1[n01] + u1[n11]) - (u1[n00] + u1[n10]));
            const double n_yx = h * ((v1[n10] + v1[n11]) - (v1[n00] + v1[n01]));
            const double n_yy = h * ((v1[n01] + v1[n11]) - (v1[n00] + v1[n10]));
            if (S[0] == 0.0 && S[1] == 0.0 && S[2] == 0.0 && n_xx == 0.0 && n_xy == 0.0 &&
                n_yx == 0.0 && n_yy == 0.0 && w_dev == 0.0)
                continue;
            /* SGL's rows take the temperature from the 0 K isentrope's table */
            const double T = s->par.strength == HS_STRENGTH_SGL
                                 ? hs_eos_temperature_cold(&s->eos, rho_m, f->e_1[k])
                                 : hs_eos_temperature(&s->eos, rho_m, f->e_1[k]);
            const hs_return r =
                hs_strength_update(&s->str, S, n_xx, n_xy, n_yx, n_yy, dt, T, rho_m);
            f->sxx[k] = S[0];
            f->syy[k] = S[1];
            f->sxy[k] = S[2];
            const double h_u = 0.5 * (ua - ub + ud - uc), h_v = 0.5 * (va - vb + vd - vc);
            const double w_hg =
                s->par.hourglass > 0.0
                    ? 2.0 * (f->hg_u[k] * h_u + f->hg_v[k] * h_v) * dt / (f->rho[k] * V)
                    : 0.0;
            f->e_1[k] += w_dev + w_hg;
            f->heat_visc[k] += w_hg;
            f->heat_plastic[k] += r.work / rho_m;
            f->eps_p[k] += r.dep;
            work += r.work * phi * f->vol_1[k];
        }
        total += work;
    }
    return total;
}

/* One random cell state and its four nodes' velocities (shared nodes are
 * overwritten by later cells: the state stays random). */
static void random_cell(hs_solver *s, long i, long j)
{
    hs_fields *f = &s->f;
    const hs_strength *m = &s->str;
    const size_t k = hs_c(f, i, j);
    const double r = uniform();
    const double phi = r < 0.08 ? 1e-7 * uniform() : r < 0.25 ? uniform() : 1.0;
    const double lo = s->eos.eta_min, hi = s->eos.eta_max, out = uniform();
    const double eta = out < 0.02   ? lo - 0.2 * uniform()
                       : out < 0.04 ? hi + 0.02 * uniform()
                       : out < 0.12 ? -0.05 * uniform() /* below rho0 */
                       : out < 0.2  ? 1e-5 * uniform()  /* just above: T_m near T_m0 */
                                    : lo + (hi - lo) * uniform();
    const double rho_m = s->eos.rho0 / (1.0 - eta);
    const double which = uniform();
    double T = 2000.0 * uniform();
    if (which < 0.2)
        T = m->T_m0 + 4.0 * (uniform() - 0.5); /* at the bound's margin */
    else if (which < 0.3)
        T = hs_strength_melt_temperature(m, rho_m) * (1.0 + 1e-6 * (uniform() - 0.5));
    f->vf_1[k] = phi;
    f->rho_1[k] = phi * rho_m;
    f->rho[k] = phi * rho_m * (1.0 + 0.01 * (uniform() - 0.5));
    f->vol_1[k] = f->mesh.dx * f->mesh.dx * (1.0 + 0.01 * (uniform() - 0.5));
    f->e_1[k] = hs_eos_energy_from_temperature(&s->eos, rho_m, T);
    f->heat_visc[k] = 1e4 * uniform();
    f->heat_plastic[k] = 1e4 * uniform();
    f->eps_p[k] = 0.1 * uniform();
    f->hg_u[k] = 1e3 * (uniform() - 0.5);
    f->hg_v[k] = 1e3 * (uniform() - 0.5);
    const bool still = uniform() < 0.15;
    /* deviators up to twice the largest yield stress */
    const double q_scale = 2.0 * (m->Y_A + m->Y_P) * uniform();
    f->sxx[k] = still ? 0.0 : q_scale * (uniform() - 0.5);
    f->syy[k] = still ? 0.0 : q_scale * (uniform() - 0.5);
    f->sxy[k] = still ? 0.0 : q_scale * (uniform() - 0.5);
    const size_t nodes[4] = {hs_n(f, i, j), hs_n(f, i + 1, j), hs_n(f, i, j + 1),
                             hs_n(f, i + 1, j + 1)};
    for (int q = 0; q < 4; ++q) {
        const size_t n = nodes[q];
        /* still: every node of the row at the same velocity */
        f->u_0[n] = still ? -600.0 : -600.0 + 50.0 * (uniform() - 0.5);
        f->v_0[n] = still ? 0.0 : 50.0 * (uniform() - 0.5);
        f->u_1[n] = still ? -600.0 : f->u_0[n] + 20.0 * (uniform() - 0.5);
        f->v_1[n] = still ? 0.0 : f->v_0[n] + 20.0 * (uniform() - 0.5);
    }
}

static bool same_array(const double *a, const double *b, size_t n, size_t *where)
{
    for (size_t k = 0; k < n; ++k)
        if (memcmp(&a[k], &b[k], sizeof a[k]) != 0) {
            *where = k;
            return false;
        }
    return true;
}

static void trials(const char *model, const char *hourglass, int n_trials)
{
    hs_config cfg;
    const char *over[] = {"slab.width=0.64 um",
                          "slab.height=0.3 um",
                          "mesh.cell=10 nm",
                          "impact.up=0",
                          "run.quiescent=compute",
                          model,
                          hourglass,
                          NULL};
    if (scene_config(&cfg, over) != 0)
        return;
    hs_solver a, b;
    hs_error err;
    hs_mesh mesh;
    CHECK_OK(hs_mesh_make(&mesh, 0.64e-6, 0.3e-6, 10e-9, &err), err);
    CHECK_OK(hs_solver_init(&a, &cfg, &mesh, NULL, &err), err);
    CHECK_OK(hs_solver_init(&b, &cfg, &mesh, NULL, &err), err);
    const long nx = (long)a.f.mesh.nx, ny = a.rows;
    double *const *fa[] = {&a.f.sxx,       &a.f.syy,          &a.f.sxy,  &a.f.e_1,
                           &a.f.heat_visc, &a.f.heat_plastic, &a.f.eps_p};
    double *const *fb[] = {&b.f.sxx,       &b.f.syy,          &b.f.sxy,  &b.f.e_1,
                           &b.f.heat_visc, &b.f.heat_plastic, &b.f.eps_p};
    static const char *const names[] = {"sxx",       "syy",          "sxy",  "e",
                                        "heat_visc", "heat_plastic", "eps_p"};
    const size_t cells = a.f.sx * a.f.sy;
    int mismatch = 0;
    for (int t = 0; t < n_trials; ++t) {
        for (long j = 0; j < ny; ++j)
            for (long i = 0; i < nx; ++i)
                random_cell(&a, i, j);
        a.dt = 1e-12 * (0.5 + uniform());
        /* b: the same state */
        const double *const in_a[] = {
            a.f.u_0, a.f.v_0,   a.f.u_1,       a.f.v_1,          a.f.vf_1, a.f.rho_1,
            a.f.rho, a.f.vol_1, a.f.hg_u,      a.f.hg_v,         a.f.e_1,  a.f.sxx,
            a.f.syy, a.f.sxy,   a.f.heat_visc, a.f.heat_plastic, a.f.eps_p};
        double *const in_b[] = {b.f.u_0,          b.f.v_0,  b.f.u_1,   b.f.v_1,  b.f.vf_1,
                                b.f.rho_1,        b.f.rho,  b.f.vol_1, b.f.hg_u, b.f.hg_v,
                                b.f.e_1,          b.f.sxx,  b.f.syy,   b.f.sxy,  b.f.heat_visc,
                                b.f.heat_plastic, b.f.eps_p};
        for (size_t q = 0; q < sizeof in_a / sizeof in_a[0]; ++q) {
            const bool node = q < 4;
            memcpy(in_b[q], in_a[q], (node ? a.f.snx * a.f.sny : cells) * sizeof(double));
        }
        b.dt = a.dt;
        a.plastic_work = b.plastic_work = 0.0;
        hs_stress(&a);
        const double plain = plain_stress(&b);
        bool same = memcmp(&a.plastic_work, &plain, sizeof plain) == 0;
        if (!same && mismatch < 3)
            fprintf(stderr, "%s %s trial %d: plastic work %.17g, plain %.17g\n", model, hourglass,
                    t, a.plastic_work, plain);
        for (size_t q = 0; q < sizeof fa / sizeof fa[0]; ++q) {
            size_t where;
            if (!same_array(*fa[q], *fb[q], cells, &where)) {
                if (mismatch < 3)
                    fprintf(stderr, "%s %s trial %d: %s differs at %zu: %.17g, plain %.17g\n",
                            model, hourglass, t, names[q], where, (*fa[q])[where], (*fb[q])[where]);
                same = false;
            }
        }
        mismatch += !same;
    }
    CHECK(mismatch == 0, "%s %s: the stress update is bitwise the plain one (%d of %d differ)",
          model, hourglass, mismatch, n_trials);
    hs_solver_free(&a);
    hs_solver_free(&b);
}

int main(void)
{
    trials("run.strength=hydro", "run.hourglass=0.1", 40);
    trials("run.strength=hydro", "run.hourglass=0", 20);
    trials("run.strength=sgl", "run.hourglass=0.1", 40);
    trials("run.strength=sgl", "run.hourglass=0", 20);
    return check_report("test_stress");
}
