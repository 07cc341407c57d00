/* The remap back to the fixed mesh (DESIGN §8): two directional sweeps,
 * x then y on one step and y then x on the next; each sweeps the cells,
 * refreshes their ghosts, then sweeps the nodal momentum. */
#include "hotspot/clock.h"
#include "remap.h"

static void halo_after_cells(hs_solver *s)
{
    hs_fields *f = &s->f;
    double *const arrays[] = {f->rho_1, f->vf_1,   f->e_1,   f->post_mass, f->heat_visc,
                              f->heat_plastic, f->p_peak, f->shocked, f->eps_p,
                              f->sxx,   f->syy,    f->sxy};
    static const int odd[] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3};
    hs_halo_cells(s, arrays, odd, sizeof arrays / sizeof arrays[0]);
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
    halo_after_cells(s);
    hs_stage_lap(s, HS_STAGE_REMAP_CELLS, &t);
    hs_sweep_momentum(s, &w);
    hs_halo_nodes(s, f->u_1, f->v_1);
    hs_stage_lap(s, HS_STAGE_REMAP_MOMENTUM, &t);
}

void hs_remap(hs_solver *s)
{
    const int first = s->x_first ? 0 : 1;
    sweep(s, first, true);
    sweep(s, 1 - first, false);
    s->x_first = !s->x_first;
}
