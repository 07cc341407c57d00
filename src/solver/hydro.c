/* The time step, as the algorithm reads (CloverLeaf's hydro loop, Benson
 * 1992): the still material above the stepped window; equation of state,
 * viscosity, time step; Lagrangian predictor, acceleration, corrector;
 * tallies; remap back to the fixed mesh; guards; the window grows ahead of
 * the waves. */
#include <math.h>

#include "hotspot/solver.h"

static void halo(hs_solver *s, double *a, double *b, double *c)
{
    double *const arrays[] = {a, b, c};
    static const int odd[] = {0, 0, 0};
    hs_halo_cells(s, arrays, odd, c ? 3 : b ? 2 : 1);
}

static void swap(double **a, double **b)
{
    double *t = *a;
    *a = *b;
    *b = t;
}

/* The remapped state becomes the state of the next step (CloverLeaf's
 * reset_field), by exchanging the time levels rather than copying. */
static void reset(hs_solver *s)
{
    hs_fields *f = &s->f;
    swap(&f->rho, &f->rho_1);
    swap(&f->vf, &f->vf_1);
    swap(&f->e, &f->e_1);
    swap(&f->u_0, &f->u_1);
    swap(&f->v_0, &f->v_1);
}

hs_status hs_hydro_step(hs_solver *s, double dt_max, hs_error *err)
{
    hs_fields *f = &s->f;
    hs_quiescent_ghosts(s);
    hs_thermo(s, f->rho, f->vf, f->e);
    halo(s, f->p, f->c, NULL);
    hs_viscosity(s);
    halo(s, f->q, NULL, NULL);
    const double dt_cfl = hs_timestep(s);
    if (s->step == 0)
        s->dt_min = 1e-4 * dt_cfl;
    s->dt = fmin(dt_cfl, dt_max);
    if (!(dt_cfl > s->dt_min))
        return hs_fail(err, HS_ERUN,
                       "step %ld, t = %.6g s: the time step collapsed to %.3g s (under 1e-4 of "
                       "the first)",
                       s->step, s->t, dt_cfl);

    hs_pdv(s, true);
    hs_thermo(s, f->rho_1, f->vf_1, f->e_1);
    halo(s, f->p, f->vf_1, NULL);
    hs_accelerate(s);
    hs_fluxes(s);
    hs_pdv(s, false);
    hs_stress(s);
    hs_tallies(s);
    halo(s, f->rho_1, f->vf_1, f->e_1);

    hs_remap(s);
    reset(s);
    hs_void_velocities(s, f->u_0, f->v_0);
    hs_halo_nodes(s, f->u_0, f->v_0);
    s->t += s->dt;
    s->dt_prev = s->dt;
    s->step += 1;
    s->cell_steps += (double)s->rows * (double)f->mesh.nx;
    const hs_status st = hs_guard(s, err);
    if (st == HS_OK)
        hs_quiescent_advance(s);
    return st;
}
