/* Diagnostics of the solver state: mass, momentum and energy budgets (per
 * unit depth), the shock front and the free surface detected from the
 * fields, and cell-centred output fields in the lab frame. Sums run in a
 * fixed order so results do not depend on the thread count. */
#include <math.h>
#include <string.h>

#include "hotspot/solver.h"

hs_budget hs_solver_budget(const hs_solver *s)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = (long)f->mesh.ny;
    const double V = f->mesh.dx * f->mesh.dx;
    hs_budget b = {0, 0, 0, 0, 0};
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            b.mass += f->rho[k] * V;
            b.internal += f->rho[k] * V * f->e[k];
        }
    const long ni = s->par.bc_x == HS_BC_PERIODIC ? nx - 1 : nx;
    const long nj = s->par.bc_bottom == HS_BC_PERIODIC ? ny - 1 : ny;
    for (long j = 0; j <= nj; ++j)
        for (long i = 0; i <= ni; ++i) {
            const double m = 0.25 * V *
                             (f->rho[hs_c(f, i - 1, j - 1)] + f->rho[hs_c(f, i, j - 1)] +
                              f->rho[hs_c(f, i - 1, j)] + f->rho[hs_c(f, i, j)]);
            const size_t n = hs_n(f, i, j);
            b.kinetic += 0.5 * m * (f->u_0[n] * f->u_0[n] + f->v_0[n] * f->v_0[n]);
            b.momentum_x += m * f->u_0[n];
            b.momentum_y += m * f->v_0[n];
        }
    return b;
}

static double cell_v_lab(const hs_solver *s, long i, long j)
{
    const hs_fields *f = &s->f;
    return 0.25 * (f->v_0[hs_n(f, i, j)] + f->v_0[hs_n(f, i + 1, j)] + f->v_0[hs_n(f, i, j + 1)] +
                   f->v_0[hs_n(f, i + 1, j + 1)]) +
           s->par.up;
}

double hs_shock_front(const hs_solver *s)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = (long)f->mesh.ny;
    const double dx = f->mesh.dx, half = 0.5 * s->par.up;
    if (!(s->par.up > 0.0))
        return NAN;
    double sum = 0.0;
    long found = 0;
    for (long i = 0; i < nx; ++i) {
        long top = -1;
        for (long j = ny - 1; j >= 0; --j)
            if (f->vf[hs_c(f, i, j)] > 0.5 && cell_v_lab(s, i, j) >= half) {
                top = j;
                break;
            }
        if (top < 0)
            continue;
        double y = ((double)top + 0.5) * dx;
        if (top + 1 < ny && f->vf[hs_c(f, i, top + 1)] > 0.5) {
            const double a = cell_v_lab(s, i, top), b = cell_v_lab(s, i, top + 1);
            if (a > b)
                y += dx * (a - half) / (a - b);
        }
        sum += y;
        ++found;
    }
    return found ? sum / (double)found : NAN;
}

double hs_free_surface(const hs_solver *s)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = (long)f->mesh.ny;
    const double dx = f->mesh.dx;
    double sum = 0.0;
    long found = 0;
    for (long i = 0; i < nx; ++i)
        for (long j = ny - 1; j >= 0; --j)
            if (f->vf[hs_c(f, i, j)] > 0.5) {
                sum += ((double)j + 1.0) * dx;
                ++found;
                break;
            }
    return found ? sum / (double)found : NAN;
}

const char *hs_output_name(hs_output_field which)
{
    static const char *const names[HS_OUT_COUNT] = {
        "density",        "temperature",  "pressure",     "void_fraction",
        "eq_plastic_strain", "velocity_x", "velocity_y",  "heat_plastic",
        "heat_viscous",   "peak_pressure", "shocked"};
    return names[which];
}

void hs_solver_output(const hs_solver *s, hs_output_field which, double *out)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = (long)f->mesh.ny;
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            const double phi = f->vf[k];
            const bool material = phi > HS_VF_MIN;
            const double rho_m = material ? f->rho[k] / phi : 0.0;
            double v = 0.0;
            switch (which) {
            case HS_OUT_DENSITY: v = rho_m; break;
            case HS_OUT_TEMPERATURE:
                v = material ? hs_eos_temperature(&s->eos, rho_m, f->e[k]) : 0.0;
                break;
            case HS_OUT_PRESSURE:
                v = material ? hs_eos_pressure(&s->eos, rho_m, f->e[k]) : 0.0;
                break;
            case HS_OUT_VOID_FRACTION: v = 1.0 - phi; break;
            case HS_OUT_EQ_PLASTIC_STRAIN: v = f->eps_p[k]; break;
            case HS_OUT_VELOCITY_X:
                v = 0.25 * (f->u_0[hs_n(f, i, j)] + f->u_0[hs_n(f, i + 1, j)] +
                            f->u_0[hs_n(f, i, j + 1)] + f->u_0[hs_n(f, i + 1, j + 1)]);
                break;
            case HS_OUT_VELOCITY_Y: v = cell_v_lab(s, i, j); break;
            case HS_OUT_HEAT_PLASTIC: v = f->heat_plastic[k]; break;
            case HS_OUT_HEAT_VISCOUS: v = f->heat_visc[k]; break;
            case HS_OUT_PEAK_PRESSURE: v = f->p_peak[k]; break;
            case HS_OUT_SHOCKED: v = f->shocked[k]; break;
            case HS_OUT_COUNT: break;
            }
            out[(size_t)j * (size_t)nx + (size_t)i] = isfinite(v) ? v : 0.0;
        }
}
