/* The state a time step starts from, for checkpoints (DESIGN §15): what
 * carries over from one step to the next. Everything else in hs_solver is
 * fixed by the configuration (the EOS, the strength model, the parameters,
 * the still material above the window) or rebuilt by every step before it
 * is read. p, q and c are among the latter (each step's EOS and viscosity
 * set them first; the outputs recompute pressure from the EOS); they are
 * kept anyway, so that a stage that comes to read one early restarts the
 * same. */
#include "hotspot/solver.h"

#include <math.h>

const char *const hs_state_scalar_names[HS_STATE_SCALARS] = {
    "t", "dt", "dt_prev", "step", "x_first", "dt_min", "plastic_work", "rows", "cell_steps"};

void hs_solver_state_get(const hs_solver *s, double *v)
{
    const double values[HS_STATE_SCALARS] = {
        s->t,      s->dt,           s->dt_prev,      (double)s->step, s->x_first ? 1.0 : 0.0,
        s->dt_min, s->plastic_work, (double)s->rows, s->cell_steps};
    for (int k = 0; k < HS_STATE_SCALARS; ++k)
        v[k] = values[k];
}

bool hs_solver_state_set(hs_solver *s, const double *v)
{
    const double step = v[3], rows = v[7];
    if (!(step >= 0.0 && step <= 9e15 && step == (double)(long)step) ||
        !(rows >= 1.0 && rows <= (double)s->f.mesh.ny && rows == (double)(long)rows) ||
        !(v[4] == 0.0 || v[4] == 1.0))
        return false;
    for (int k = 0; k < HS_STATE_SCALARS; ++k)
        if (!isfinite(v[k]))
            return false;
    s->t = v[0];
    s->dt = v[1];
    s->dt_prev = v[2];
    s->step = (long)step;
    s->x_first = v[4] == 1.0;
    s->dt_min = v[5];
    s->plastic_work = v[6];
    s->rows = (long)rows;
    s->cell_steps = v[8];
    return true;
}

/* p, q and c hold the remap's scratch between steps (fields.c) and the
 * next step makes them afresh before it reads them: they stay in the
 * checkpoint's layout, and a restart is bitwise the run never stopped
 * (test_checkpoint) whatever they hold. */
size_t hs_solver_state_arrays(hs_solver *s, const char **names, double **arrays, size_t *counts)
{
    hs_fields *f = &s->f;
    double *const cells[] = {f->rho,       f->vf,           f->e,      f->p,      f->q,
                             f->c,         f->sxx,          f->syy,    f->sxy,    f->eps_p,
                             f->heat_visc, f->heat_plastic, f->p_peak, f->shocked};
    static const char *const cell_names[] = {
        "rho",       "vf",           "e",      "p",      "q", "c", "sxx", "syy", "sxy", "eps_p",
        "heat_visc", "heat_plastic", "p_peak", "shocked"};
    size_t n = 0;
    for (size_t k = 0; k < sizeof cells / sizeof cells[0]; ++k, ++n) {
        names[n] = cell_names[k];
        arrays[n] = cells[k];
        counts[n] = f->sx * f->sy;
    }
    double *const nodes[] = {f->u_0, f->v_0};
    static const char *const node_names[] = {"u", "v"};
    for (size_t k = 0; k < 2; ++k, ++n) {
        names[n] = node_names[k];
        arrays[n] = nodes[k];
        counts[n] = f->snx * f->sny;
    }
    return n;
}
