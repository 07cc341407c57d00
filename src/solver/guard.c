/* Guards (DESIGN §8): non-finite values, non-positive material density or
 * Lagrangian volume, negative temperature (energy below the 0 K isentrope),
 * out-of-range fractions: stop naming the step, time, cell and field. The
 * first failing cell in row-major order is reported, whatever the threads. */
#include <limits.h>
#include <math.h>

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

hs_status hs_guard(const hs_solver *s, hs_error *err)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    long bad = LONG_MAX;
#pragma omp parallel for schedule(static) reduction(min : bad)
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            const double phi = f->vf[k];
            bool ok = isfinite(f->rho[k]) && isfinite(f->e[k]) && phi >= 0.0 && phi <= 1.0 &&
                      f->vol_1[k] > 0.0 && isfinite(f->u_0[hs_n(f, i, j)]) &&
                      isfinite(f->v_0[hs_n(f, i, j)]);
            if (ok && phi > HS_VF_MIN)
                ok = f->rho[k] > 0.0 && hs_eos_above_zero_kelvin(&s->eos, f->rho[k] / phi, f->e[k]);
            if (!ok) {
                const long index = j * nx + i;
                if (index < bad)
                    bad = index;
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
