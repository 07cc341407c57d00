/* Guards (DESIGN §8): non-finite values, non-positive material density or
 * Lagrangian volume, negative temperature (energy below the 0 K isentrope),
 * out-of-range fractions: stop naming the step, time, cell and field. The
 * first failing cell in row-major order is reported, whatever the threads.
 * Each row is first tested with a fast conservative test (row_sound), and
 * only a row that fails it cell by cell (cell_ok); tests/test_guard.c
 * checks the two together against the plain test. */
#include <limits.h>
#include <math.h>

#include "hotspot/minmax.h"
#include "hotspot/solver.h"

static hs_status report(const hs_solver *s, long i, long j, const char *field, double value,
                        hs_error *err)
{
    const double dx = s->f.mesh.dx;
    return hs_fail(err, HS_ERUN,
                   "step %ld, t = %.6g s: cell (%ld, %ld) at (%.4g, %.4g) um: %s = %.6g", s->step,
                   s->t, i, j, ((double)i + 0.5) * dx * 1e6, ((double)j + 0.5) * dx * 1e6, field,
                   value);
}

/* The exact test of one cell, as reported. */
static bool cell_ok(const hs_solver *s, long i, long j)
{
    const hs_fields *f = &s->f;
    const size_t k = hs_c(f, i, j);
    const double phi = f->vf[k];
    bool ok = isfinite(f->rho[k]) && isfinite(f->e[k]) && phi >= 0.0 && phi <= 1.0 &&
              f->vol_1[k] > 0.0 && isfinite(f->u_0[hs_n(f, i, j)]) &&
              isfinite(f->v_0[hs_n(f, i, j)]);
    if (ok && phi > HS_VF_MIN)
        ok = f->rho[k] > 0.0 && hs_eos_above_zero_kelvin(&s->eos, f->rho[k] / phi, f->e[k]);
    return ok;
}

enum { GUARD_STRIP = 256 };

/* Does row j pass a test that no cell the exact test fails passes, and
 * that almost every cell of a sound state passes: all of the exact test
 * but the temperature, where it bounds T from below without the
 * exponential (inside the isentrope's table; elsewhere the cell fails).
 * Branch-free for one kind of EOS (a constant after inlining), so that it
 * vectorises; in strips, the first of which reads the table at a valid
 * index in every cell (a read under a condition keeps a loop scalar). A
 * row that fails it is tested cell by cell exactly. */
static inline bool row_sound(const hs_solver *s, hs_eos_kind kind, long j)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    const hs_eos eos = s->eos;
    /* the last t in the table (its node k + 1 exists) */
    const double last = (double)(eos.n_table - 1), last_in = nextafter(last, 0.0);
    /* a cell this close to 0 K is left to the exact test, so that round-off
     * cannot pass what the exact test fails */
    const double margin = 1e-6 * eos.T0;
    const double inv_deta = 1.0 / eos.deta, inv_cv = 1.0 / eos.cv;
    const double *restrict rho = f->rho, *restrict e = f->e, *restrict vf = f->vf,
                           *restrict vol = f->vol_1, *restrict u = f->u_0, *restrict v = f->v_0;
    int sound = 1; /* & rather than &&: no branches */
    double t_low[GUARD_STRIP];
    for (long i0 = 0; i0 < nx; i0 += GUARD_STRIP) {
        const long m = nx - i0 < GUARD_STRIP ? nx - i0 : GUARD_STRIP;
        const size_t k0 = hs_c(f, i0, j), n0 = hs_n(f, i0, j);
        if (kind == HS_EOS_IDEAL_GAS) {
            for (long i = 0; i < m; ++i)
                t_low[i] = e[k0 + (size_t)i] >= 0.0 ? margin : -1.0;
        } else {
            for (long i = 0; i < m; ++i) {
                const size_t k = k0 + (size_t)i;
                /* 1 - rho0 / (rho / phi) and the table's index with one
                 * division: a bound, so round-off here is far under the
                 * margin */
                const double eta = 1.0 - eos.rho0 * vf[k] / rho[k];
                const double t = (eta - eos.eta_min) * inv_deta;
                const int in_table = (t >= 0.0) & (t < last);
                /* clamped into the table by min and max, not a select (NaN
                 * goes to 0): the reads are then gathers */
                const double e_s = hs_eos_isentrope_table(&eos, hs_min(hs_max(t, 0.0), last_in));
                /* T = T0 exp(Gamma0 eta) + (e - e_s) / cv, and exp(x) is at
                 * least its Taylor polynomial of odd order (the remainder
                 * x^6 e^c / 720 is not negative): within 0.1 K of T at 300 K
                 * and x = 0.8 */
                const double x = eos.gamma0 * eta;
                const double exp_low =
                    1.0 + x * (1.0 + x * (0.5 + x * (1.0 / 6 + x * (1.0 / 24 + x * (1.0 / 120)))));
                const double low = eos.T0 * exp_low + (e[k] - e_s) * inv_cv;
                /* arithmetic rather than a select, which would put the
                 * bound's evaluation under a branch */
                t_low[i] = low - (in_table ? 0.0 : INFINITY);
            }
        }
        for (long i = 0; i < m; ++i) {
            const size_t k = k0 + (size_t)i, n = n0 + (size_t)i;
            const double phi = vf[k];
            const int basic = isfinite(rho[k]) & isfinite(e[k]) & (phi >= 0.0) & (phi <= 1.0) &
                              (vol[k] > 0.0) & isfinite(u[n]) & isfinite(v[n]);
            sound &= basic & ((phi <= HS_VF_MIN) | ((rho[k] > 0.0) & (t_low[i] >= margin)));
        }
    }
    return sound;
}

hs_status hs_guard(const hs_solver *s, hs_error *err)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    long bad = LONG_MAX;
#pragma omp parallel for schedule(static) reduction(min : bad)
    for (long j = 0; j < ny; ++j) {
        if (s->eos.kind == HS_EOS_IDEAL_GAS ? row_sound(s, HS_EOS_IDEAL_GAS, j)
                                            : row_sound(s, HS_EOS_MIE_GRUNEISEN, j))
            continue;
        for (long i = 0; i < nx; ++i)
            if (!cell_ok(s, i, j)) {
                bad = j * nx + i < bad ? j * nx + i : bad;
                break;
            }
    }
    if (bad == LONG_MAX)
        return HS_OK;
    const long i = bad % nx, j = bad / nx;
    const size_t k = hs_c(f, i, j);
    const double phi = f->vf[k];
    if (!isfinite(f->rho[k]))
        return report(s, i, j, "density", f->rho[k], err);
    if (!isfinite(f->e[k]))
        return report(s, i, j, "energy", f->e[k], err);
    if (!(phi >= 0.0 && phi <= 1.0))
        return report(s, i, j, "volume fraction", phi, err);
    if (!(f->vol_1[k] > 0.0))
        return report(s, i, j, "Lagrangian volume", f->vol_1[k], err);
    if (!isfinite(f->u_0[hs_n(f, i, j)]) || !isfinite(f->v_0[hs_n(f, i, j)]))
        return report(s, i, j, "velocity", f->u_0[hs_n(f, i, j)], err);
    if (!(f->rho[k] > 0.0))
        return report(s, i, j, "density", f->rho[k], err);
    return report(s, i, j, "temperature (energy below the 0 K isentrope)",
                  hs_eos_temperature(&s->eos, f->rho[k] / phi, f->e[k]), err);
}
