/* The time step, as the algorithm reads (CloverLeaf's hydro loop, Benson
 * 1992): the still material above the stepped window; equation of state,
 * viscosity, time step (one fused pass); Lagrangian predictor (fused with
 * the EOS at the half step), acceleration, corrector;
 * tallies; remap back to the fixed mesh; guards; the window grows ahead of
 * the waves. */
#include <math.h>

#include "hotspot/clock.h"
#include "hotspot/minmax.h"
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

/* Fused: the EOS, the viscosity and the signal speed, row by row (one
 * parallel pass instead of three). Row j's q reads its own cells' sound
 * speed and the nodes' velocities, which the pass does not write, and its
 * speed reads its own cells' c and q: no row needs another's result, so
 * each row's three stages run while its fields are in cache, and the
 * results are bitwise those of the three passes. Returns the fastest
 * signal. */
static double state_and_speed(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long ny = s->rows;
    double fastest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : fastest)
    for (long j = 0; j < ny; ++j) {
        hs_thermo_row(s, j, f->rho, f->vf, f->e);
        hs_viscosity_row(s, j);
        fastest = hs_max(fastest, hs_row_speed(s, j));
    }
    return fastest;
}

/* Fused: the PdV predictor and the EOS at the half step, row by row. The
 * predictor of row j reads its own cells' p, q and c (and the nodes'
 * velocities), and the EOS then overwrites that row's p and c: no row
 * reads another's. */
static void predictor(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long ny = s->rows;
#pragma omp parallel for schedule(static)
    for (long j = 0; j < ny; ++j) {
        hs_pdv_predict_row(s, j);
        hs_thermo_row(s, j, f->rho_1, f->vf_1, f->e_1);
    }
}

const char *hs_stage_name(hs_stage st)
{
    static const char *const names[HS_STAGE_COUNT] = {
        "eos+q+dt", "predictor",   "accelerate",     "fluxes",     "corrector", "stress",
        "tallies",  "remap cells", "remap momentum", "conduction", "guard"};
    return st < HS_STAGE_COUNT ? names[st] : "?";
}

void hs_stage_lap(hs_solver *s, hs_stage st, double *t)
{
    if (!s->stage_wall)
        return;
    const double now = hs_now();
    s->stage_wall[st] += now - *t;
    *t = now;
}

hs_status hs_hydro_step(hs_solver *s, double dt_max, hs_error *err)
{
    hs_fields *f = &s->f;
    double t = s->stage_wall ? hs_now() : 0.0; /* the stage laps (bench --stages) */
    hs_quiescent_ghosts(s);
    const double dt_cfl = hs_timestep(s, state_and_speed(s));
    halo(s, f->p, f->c, f->q);
    hs_stage_lap(s, HS_STAGE_STATE, &t);
    if (s->step == 0)
        s->dt_min = 1e-4 * dt_cfl;
    s->dt = fmin(dt_cfl, dt_max);
    if (!(dt_cfl > s->dt_min))
        return hs_fail(err, HS_ERUN,
                       "step %ld, t = %.6g s: the time step collapsed to %.3g s (under 1e-4 of "
                       "the first)",
                       s->step, s->t, dt_cfl);

    predictor(s);
    halo(s, f->p, f->vf_1, f->c); /* c: the half step's, for the hourglass control */
    hs_stage_lap(s, HS_STAGE_PREDICTOR, &t);
    hs_accelerate(s);
    hs_stage_lap(s, HS_STAGE_ACCELERATE, &t);
    hs_fluxes(s);
    hs_stage_lap(s, HS_STAGE_FLUXES, &t);
    hs_pdv_corrector(s);
    hs_stage_lap(s, HS_STAGE_CORRECTOR, &t);
    hs_stress(s);
    hs_stage_lap(s, HS_STAGE_STRESS, &t);
    hs_tallies(s);
    hs_halo_remapped(s); /* the first sweep's donor cells at the edges */
    hs_stage_lap(s, HS_STAGE_TALLIES, &t);

    hs_remap(s); /* laps its cell and momentum sweeps itself */
    t = s->stage_wall ? hs_now() : 0.0;
    reset(s);
    hs_conduction(s);
    hs_stage_lap(s, HS_STAGE_CONDUCTION, &t);
    hs_void_velocities(s, f->u_0, f->v_0); /* the remap's last node fill made the images */
    hs_halo_nodes(s, f->u_0, f->v_0);
    s->t += s->dt;
    s->dt_prev = s->dt;
    s->step += 1;
    s->cell_steps += (double)s->rows * (double)f->mesh.nx;
    const hs_status st = hs_guard(s, err);
    if (st == HS_OK)
        hs_quiescent_advance(s);
    hs_stage_lap(s, HS_STAGE_GUARD, &t);
    return st;
}
