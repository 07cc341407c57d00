/* The remap back to the fixed mesh (DESIGN §8): two directional sweeps,
 * x then y on one step and y then x on the next; each sweeps the cells,
 * refreshes their ghosts, then sweeps the nodal momentum. */
#include "hotspot/clock.h"
#include "remap.h"

/* The ghosts of every field a cell sweep reads from its donor cells:
 * before the first sweep and after each cell sweep (which moves them all).
 * The plastic heat, plastic strain and deviators (the last five) stay 0
 * without strength and are not filled. */
void hs_halo_remapped(hs_solver *s)
{
    hs_fields *f = &s->f;
    double *const arrays[] = {f->rho_1,  f->vf_1,    f->e_1,          f->heat_visc,
                              f->p_peak, f->shocked, f->heat_plastic, f->eps_p,
                              f->sxx,    f->syy,     f->sxy};
    static const int odd[] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3};
    const size_t all = sizeof arrays / sizeof arrays[0];
    hs_halo_cells(s, arrays, odd, s->par.strength == HS_STRENGTH_NONE ? all - 5 : all);
}

/* Ghosts that one sweep's cell or momentum stage leaves stale: the cell
 * masses the momentum sweep reads (the rows above the window included),
 * and after DeBar's return e and the viscous heat, which the next cell
 * sweep reads. */
static void halo_masses(hs_solver *s)
{
    double *const mass[] = {s->f.post_mass};
    static const int even[] = {0};
    hs_halo_cells(s, mass, even, 1);
    hs_quiescent_masses(s);
}

static void halo_returned(hs_solver *s)
{
    double *const returned[] = {s->f.e_1, s->f.heat_visc};
    static const int even[] = {0, 0};
    hs_halo_cells(s, returned, even, 2);
}

static void sweep(hs_solver *s, int dir, bool first)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const hs_sweep w = {dir,
                        dir == 0 ? nx : ny,
                        dir == 0 ? ny : nx,
                        dir == 0 ? f->vol_flux_x : f->vol_flux_y,
                        f->mass_flux,
                        f->mat_flux};
    double t = s->stage_wall ? hs_now() : 0.0;
    hs_sweep_cells(s, &w, first);
    hs_halo_remapped(s);
    halo_masses(s);
    hs_stage_lap(s, HS_STAGE_REMAP_CELLS, &t);
    hs_sweep_momentum(s, &w);
    hs_halo_nodes(s, f->u_1, f->v_1);
    halo_returned(s);
    hs_stage_lap(s, HS_STAGE_REMAP_MOMENTUM, &t);
}

void hs_remap(hs_solver *s)
{
    hs_fields_remap_in_old_level(&s->f);
    const int first = s->x_first ? 0 : 1;
    sweep(s, first, true);
    sweep(s, 1 - first, false);
    s->x_first = !s->x_first;
}
