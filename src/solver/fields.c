/* Allocation of the solver's fields (include/hotspot/fields.h). */
#include "hotspot/fields.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#ifdef _OPENMP
#include <omp.h>
#endif

typedef struct {
    double **slot;
    int on_nodes;
} field_slot;

static size_t slots(hs_fields *f, field_slot *out)
{
    double **cells[] = {&f->rho,       &f->vf,           &f->e,      &f->p,       &f->q,
                        &f->c,         &f->sxx,          &f->syy,    &f->sxy,     &f->eps_p,
                        &f->heat_visc, &f->heat_plastic, &f->p_peak, &f->shocked, &f->rho_1,
                        &f->vf_1,      &f->e_1,          &f->vol_1};
    double **nodes[] = {&f->u_0,
                        &f->v_0,
                        &f->u_1,
                        &f->v_1,
                        &f->node_mass_post,
                        &f->mom_flux,
                        &f->vol_flux_x,
                        &f->vol_flux_y,
                        &f->mass_flux,
                        &f->mat_flux,
                        &f->ener_flux,
                        &f->mom_flux_u};
    size_t n = 0;
    for (size_t k = 0; k < sizeof cells / sizeof cells[0]; ++k)
        out[n++] = (field_slot){cells[k], 0};
    for (size_t k = 0; k < sizeof nodes / sizeof nodes[0]; ++k)
        out[n++] = (field_slot){nodes[k], 1};
    return n;
}

/* Arrays whose lives do not overlap share storage (fields.h). The remap's
 * cell arrays live in the Lagrangian step's pressure, viscosity and sound
 * speed: those are made afresh at the start of each step (the EOS pass,
 * and hs_quiescent_ghosts for the rows above the window) and nothing
 * reads them after the tallies, so from the remap to the next step's EOS
 * pass their storage is free (the volumes after a sweep in p, the masses
 * after it in q, the momentum sweep's heat and the masses before a sweep
 * in c; heat conduction, after the remap, works in p too), and four more
 * in the start level (hs_fields_remap_in_old_level). The cell
 * sweep's other scratch lives in the momentum sweep's node arrays (a node
 * array holds a cell array; the sweeps alternate, and neither reads what
 * the other leaves), the corrector's void-closure heat and neighbourhood
 * mass in two of the remap's face arrays (written and read within the
 * corrector; the remap writes its own before it reads them), and the
 * hourglass forces (from the acceleration to the stress update) in two of
 * the momentum sweep's. */
static void share_scratch(hs_fields *f)
{
    f->post_vol = f->p;
    f->post_mass = f->q;
    f->heat = f->c;
    f->pre_mass = f->heat;
    f->closure = f->ener_flux;
    f->near_mass = f->mass_flux;
    f->hg_u = f->node_mass_post;
    f->hg_v = f->mom_flux;
    f->normal_y = f->node_mass_post;
    f->alpha = f->mom_flux;
    f->pre_vol = f->mom_flux_u;
    hs_fields_remap_in_old_level(f);
}

/* The step's start level (rho, vf, e, u_0, v_0) is dead from the
 * corrector's end until the remapped state replaces it (the remap reads
 * only the Lagrangian level, and the next step writes every cell and node
 * of this storage that it reads before it reads it: the predictor, the
 * acceleration and their ghost fills). The levels exchange their storage
 * each step, so the pointers are set again before each remap. */
void hs_fields_remap_in_old_level(hs_fields *f)
{
    f->rho_m = f->rho;
    f->normal_x = f->vf;
    f->node_flux = f->u_0;
    f->node_mass_pre = f->v_0;
}

/* The sizes of f's arrays for mesh m, their slots and offsets in one block
 * (returned: the block's bytes), f->bytes: everything the fields allocate. */
static size_t layout(hs_fields *f, const hs_mesh *m, field_slot *s, size_t *n, size_t *offset)
{
    memset(f, 0, sizeof *f);
    f->mesh = *m;
    f->sx = m->nx + 2 * HS_GHOST;
    f->sy = m->ny + 2 * HS_GHOST;
    f->snx = m->nx + 1 + 2 * HS_GHOST;
    f->sny = m->ny + 1 + 2 * HS_GHOST;
    *n = slots(f, s);
    /* One block for all the arrays, each starting 64 bytes further round
     * a 4096-byte page than the last: arrays that each start a page (as
     * large callocs do) share their cache sets and 4K-alias one another in
     * every loop that walks several of them in step. calloc maps the block
     * lazily, so an array never written is never resident. */
    size_t bytes = 0;
    for (size_t k = 0; k < *n; ++k) {
        const size_t count = s[k].on_nodes ? f->snx * f->sny : f->sx * f->sy;
        offset[k] = bytes + 64 * (k % 64);
        bytes = (offset[k] + count * sizeof(double) + 4095) / 4096 * 4096;
    }
#ifdef _OPENMP
    f->line_threads = omp_get_max_threads();
#else
    f->line_threads = 1;
#endif
    f->bytes = bytes + 4096 + f->sy * sizeof(double) + HS_TALLY_MAX * f->sx * sizeof(double) +
               2 * f->sny + (size_t)f->line_threads * HS_NODE_LINES * f->snx * sizeof(double);
    return bytes;
}

size_t hs_fields_bytes(const hs_mesh *m)
{
    hs_fields f;
    field_slot s[64];
    size_t n, offset[64];
    layout(&f, m, s, &n, offset);
    return f.bytes;
}

int hs_fields_alloc(hs_fields *f, const hs_mesh *m)
{
    field_slot s[64];
    size_t n, offset[64];
    const size_t bytes = layout(f, m, s, &n, offset);
    f->block = calloc(bytes + 4096, 1);
    if (!f->block) {
        hs_fields_free(f);
        return -1;
    }
    char *base = (char *)(((uintptr_t)f->block + 4095) / 4096 * 4096);
#ifdef MADV_HUGEPAGE
    /* transparent huge pages where the system leaves them to the program
     * (fewer TLB misses in loops that walk a dozen arrays at once); a hint */
    madvise(base, bytes, MADV_HUGEPAGE);
#endif
    for (size_t k = 0; k < n; ++k)
        *s[k].slot = (double *)(base + offset[k]);
    share_scratch(f);
    f->row_sum = calloc(f->sy, sizeof(double));
    f->tally_line = calloc(HS_TALLY_MAX * f->sx, sizeof(double));
    unsigned char *active = calloc(f->sny, 1);
    f->row_active = active ? active + 1 : NULL; /* entry -1: the ghost row below */
    unsigned char *closed = calloc(f->sny, 1);
    f->row_closed = closed ? closed + 1 : NULL; /* entry -1: the ghost row below */
    f->node_line = calloc((size_t)f->line_threads * HS_NODE_LINES * f->snx, sizeof(double));
    if (!f->row_sum || !f->tally_line || !f->row_active || !f->row_closed || !f->node_line) {
        hs_fields_free(f);
        return -1;
    }
    return 0;
}

void hs_fields_free(hs_fields *f)
{
    field_slot s[64];
    const size_t n = slots(f, s);
    for (size_t k = 0; k < n; ++k)
        *s[k].slot = NULL;
    share_scratch(f);
    free(f->block);
    f->block = NULL;
    free(f->row_sum);
    free(f->tally_line);
    if (f->row_active)
        free(f->row_active - 1);
    if (f->row_closed)
        free(f->row_closed - 1);
    free(f->node_line);
    f->row_sum = f->tally_line = f->node_line = NULL;
    f->row_active = f->row_closed = NULL;
}
