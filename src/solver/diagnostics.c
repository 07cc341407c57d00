/* Diagnostics of the solver state: mass, momentum and energy budgets (per
 * unit depth), the shock front and the free surface detected from the
 * fields, and cell-centred output fields in the lab frame. Sums run in a
 * fixed order so results do not depend on the thread count. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/solver.h"

/* The share of a node's mass that is the mesh's own: a node on a wall
 * stands for itself and its mirror image (its mass counts the cells behind
 * the wall, which mirror those in front), so half of it is inside. */
static inline double on_wall(const hs_solver *s, long i, long j)
{
    double share = 1.0;
    if (s->par.bc_x == HS_BC_WALL && (i == 0 || i == (long)s->f.mesh.nx))
        share *= 0.5;
    if ((s->par.bc_bottom == HS_BC_WALL && j == 0) ||
        (s->par.bc_top == HS_BC_WALL && j == (long)s->f.mesh.ny))
        share *= 0.5;
    return share;
}

/* Rows are summed in parallel into per-row partial sums, which are then
 * added in row order: the result does not depend on the thread count.
 * Above a window (quiescent.c) the still material counts row by row
 * (from its initial rows' sums), moving at -up; the window's top nodes
 * take only their lower cells' share of mass. */
hs_budget hs_solver_budget(const hs_solver *s)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = (long)f->mesh.ny;
    const double V = f->mesh.dx * f->mesh.dx;
    const long ni = s->par.bc_x == HS_BC_PERIODIC ? nx - 1 : nx;
    const long nj = s->par.bc_bottom == HS_BC_PERIODIC ? ny - 1 : ny;
    const long rows = (ny > nj + 1 ? ny : nj + 1);
    double *part = malloc((size_t)rows * 5 * sizeof *part);
    hs_budget b = {0, 0, 0, 0, 0};
    if (!part)
        return (hs_budget){NAN, NAN, NAN, NAN, NAN};
    const bool window = hs_windowed(s);
    const long top = s->rows;
    const double up = s->par.up;
    /* rows the still material has moved down (quiescent.c) */
    const double z = window ? up * s->t / f->mesh.dx : 0.0, n_moved = floor(z),
                 w_moved = z - n_moved;
#pragma omp parallel for schedule(static)
    for (long j = 0; j < rows; ++j) {
        double mass = 0.0, internal = 0.0, kinetic = 0.0, px = 0.0, py = 0.0;
        if (j < top)
            for (long i = 0; i < nx; ++i) {
                const size_t k = hs_c(f, i, j);
                mass += f->rho[k] * V;
                internal += f->rho[k] * V * f->e[k];
            }
        else if (j < ny) {
            /* hs_quiescent_cell's overlap of two initial cells, a row at
             * once: rho and rho e are both (1 - w) of one plus w of the
             * other */
            const long ja = j + (long)n_moved;
            const double m_a = ja < ny ? s->quiet_mass[ja] : 0.0;
            const double m_b = ja + 1 < ny ? s->quiet_mass[ja + 1] : 0.0;
            const double i_a = ja < ny ? s->quiet_internal[ja] : 0.0;
            const double i_b = ja + 1 < ny ? s->quiet_internal[ja + 1] : 0.0;
            mass = (1.0 - w_moved) * m_a + w_moved * m_b;
            internal = (1.0 - w_moved) * i_a + w_moved * i_b;
            kinetic = 0.5 * mass * up * up;
            py = -mass * up;
        }
        if (j <= nj && (j <= top || !window))
            for (long i = 0; i <= ni; ++i) {
                /* the window's top row of nodes: its lower cells' share */
                const bool upper = !window || j < top;
                const double m4 = 0.25 * V *
                                 (f->rho[hs_c(f, i - 1, j - 1)] + f->rho[hs_c(f, i, j - 1)] +
                                  (upper ? f->rho[hs_c(f, i - 1, j)] : 0.0) +
                                  (upper ? f->rho[hs_c(f, i, j)] : 0.0));
                const size_t n = hs_n(f, i, j);
                const double m = on_wall(s, i, j) * m4;
                kinetic += 0.5 * m * (f->u_0[n] * f->u_0[n] + f->v_0[n] * f->v_0[n]);
                px += m * f->u_0[n];
                py += m * f->v_0[n];
            }
        double *r = &part[5 * j];
        r[0] = mass, r[1] = internal, r[2] = kinetic, r[3] = px, r[4] = py;
    }
    for (long j = 0; j < rows; ++j) {
        const double *r = &part[5 * j];
        b.mass += r[0], b.internal += r[1], b.kinetic += r[2];
        b.momentum_x += r[3], b.momentum_y += r[4];
    }
    free(part);
    return b;
}

static double cell_v_lab(const hs_solver *s, long i, long j)
{
    const hs_fields *f = &s->f;
    return 0.25 * (f->v_0[hs_n(f, i, j)] + f->v_0[hs_n(f, i + 1, j)] + f->v_0[hs_n(f, i, j + 1)] +
                   f->v_0[hs_n(f, i + 1, j + 1)]) +
           s->par.up;
}

/* Per column, the highest material cell whose lab velocity has reached
 * half the piston's, interpolated to the crossing; the mean over the
 * columns. Rows are scanned from the top, contiguous in memory, until every
 * column has found its cell. */
double hs_shock_front(const hs_solver *s)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = (long)f->mesh.ny;
    const double dx = f->mesh.dx, half = 0.5 * s->par.up;
    if (!(s->par.up > 0.0))
        return NAN;
    long *top = malloc((size_t)nx * sizeof *top);
    if (!top)
        return NAN;
    for (long i = 0; i < nx; ++i)
        top[i] = -1;
    long left = nx;
    /* nothing above a window moves (quiescent.c) */
    for (long j = s->rows - 1; j >= 0 && left > 0; --j)
        for (long i = 0; i < nx; ++i)
            if (top[i] < 0 && f->vf[hs_c(f, i, j)] > 0.5 && cell_v_lab(s, i, j) >= half) {
                top[i] = j;
                --left;
            }
    double sum = 0.0;
    long found = 0;
    for (long i = 0; i < nx; ++i) {
        if (top[i] < 0)
            continue;
        double y = ((double)top[i] + 0.5) * dx;
        if (top[i] + 1 < ny && hs_solver_vf(s, i, top[i] + 1) > 0.5) {
            const double a = cell_v_lab(s, i, top[i]), b = cell_v_lab(s, i, top[i] + 1);
            if (a > b)
                y += dx * (a - half) / (a - b);
        }
        sum += y;
        ++found;
    }
    free(top);
    return found ? sum / (double)found : NAN;
}

double hs_free_surface(const hs_solver *s)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = (long)f->mesh.ny;
    const double dx = f->mesh.dx;
    char *done = calloc((size_t)nx, 1);
    if (!done)
        return NAN;
    double sum = 0.0;
    long found = 0;
    for (long j = ny - 1; j >= 0 && found < nx; --j)
        for (long i = 0; i < nx; ++i)
            if (!done[i] && hs_solver_vf(s, i, j) > 0.5) {
                done[i] = 1;
                sum += ((double)j + 1.0) * dx;
                ++found;
            }
    free(done);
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

/* An output field of the still material above a window: at rest in the
 * lab frame, untouched (no heat, strain or shock; its peak pressure its
 * own). */
static double still_output(const hs_solver *s, hs_output_field which, long i, long j)
{
    double rho, phi, e;
    hs_quiescent_cell(s, i, j, &rho, &phi, &e);
    const bool material = phi > HS_VF_MIN;
    const double rho_m = material ? rho / phi : 0.0;
    const double p = material ? hs_eos_pressure(&s->eos, rho_m, e) : 0.0;
    switch (which) {
    case HS_OUT_DENSITY: return rho_m;
    case HS_OUT_TEMPERATURE: return material ? hs_eos_temperature(&s->eos, rho_m, e) : 0.0;
    case HS_OUT_PRESSURE: return p;
    case HS_OUT_VOID_FRACTION: return 1.0 - phi;
    case HS_OUT_PEAK_PRESSURE: return material ? fmax(0.0, p) : 0.0;
    default: return 0.0;
    }
}

void hs_solver_output(const hs_solver *s, hs_output_field which, double *out)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = (long)f->mesh.ny;
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            if (j >= s->rows) {
                out[(size_t)j * (size_t)nx + (size_t)i] = still_output(s, which, i, j);
                continue;
            }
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
