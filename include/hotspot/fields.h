/* The solver's state: struct-of-arrays on the staggered mesh (DESIGN §8).
 * Cell arrays (density, energy, stress, fractions, tallies) have
 * (nx + 2G) x (ny + 2G) entries, node arrays (velocities) (nx + 1 + 2G) x
 * (ny + 1 + 2G), both with ghost width G and row-major j (y) slow. Face
 * arrays share the node layout: x-face (i, j) is the left face of cell
 * (i, j), y-face (i, j) its bottom face. Time levels show in names: *_0 at
 * the start of a step, *_1 after the Lagrangian step. */
#ifndef HOTSPOT_FIELDS_H
#define HOTSPOT_FIELDS_H

#include <stddef.h>

#include "hotspot/mesh.h"

enum { HS_GHOST = 2, HS_NODE_LINES = 5 };
/* Most donor-cell fields the remap carries (remap_cells.c). */
enum { HS_TALLY_MAX = 8 };

/* Below this material fraction a cell is void for the thermodynamics (its
 * mass is kept). */
#define HS_VF_MIN 1e-6
/* A cell with less than this void fraction holds no void (pdv.c: void
 * closure; thermo.c: no tension next to void). */
#define HS_VF_FULL 1e-12

typedef struct {
    hs_mesh mesh;
    size_t sx, sy;   /* cell array strides: row length and rows */
    size_t snx, sny; /* node array row length and rows */

    /* cells */
    double *rho;      /* mixture density m / V (kg/m^3), CloverLeaf's density0 */
    double *vf;       /* material volume fraction phi */
    double *e;        /* material specific internal energy (J/kg) */
    /* material pressure, artificial viscosity (Pa) and sound speed (m/s):
     * from the EOS pass to the tallies; the remap's scratch after that
     * (fields.c), so they hold nothing between steps */
    double *p, *q;
    double *c;
    double *sxx, *syy, *sxy; /* deviatoric stress (Pa); szz = -(sxx + syy) */
    double *eps_p;           /* equivalent plastic strain */
    double *heat_visc, *heat_plastic; /* specific heat tallies (J/kg) */
    double *p_peak;  /* peak pressure seen by the material (Pa) */
    double *shocked; /* mass-weighted shocked flag in [0, 1] */
    /* hourglass force amplitude per cell (N/m), accelerate.c; from the
     * acceleration to the stress update, in the storage of node_mass_post
     * and mom_flux (fields.c) */
    double *hg_u, *hg_v;
    /* void-closure heat (J/m) and the material mass around each cell
     * (kg/m), pdv.c: the corrector's own, in the storage of ener_flux and
     * mass_flux (fields.c) */
    double *closure, *near_mass;
    /* after the Lagrangian step */
    double *rho_1, *vf_1, *e_1, *vol_1; /* vol_1: Lagrangian cell volume */
    /* remap scratch: post_mass lives from a cell sweep to the momentum
     * sweep after it; the others are the cell sweep's own (remap_cells.c).
     * None has storage of its own (fields.c): post_vol is p's, post_mass
     * q's, heat and pre_mass c's; rho_m rho's and normal_x vf's (the start
     * level's: hs_fields_remap_in_old_level), normal_y node_mass_post's,
     * alpha mom_flux's, pre_vol mom_flux_u's */
    double *pre_vol, *post_vol, *pre_mass, *post_mass;
    double *heat; /* a cell's heat above 0 K next to a node that takes (remap_return.c) */
    double *rho_m; /* material density rho_1 / vf_1 before a sweep (0 in void) */
    double *normal_x, *normal_y, *alpha; /* PLIC line per mixed cell */

    /* nodes */
    double *u_0, *v_0, *u_1, *v_1;
    /* the momentum sweep's (remap_momentum.c); node_flux and node_mass_pre
     * in the storage of u_0 and v_0 (hs_fields_remap_in_old_level) */
    double *node_flux, *node_mass_pre, *node_mass_post, *mom_flux;

    /* faces */
    double *vol_flux_x, *vol_flux_y;
    /* the mass and material volume fluxes of the sweep in progress (each
     * sweep makes and uses its own: one array for both directions) */
    double *mass_flux, *mat_flux;
    /* per-sweep scratch in the node layout: the energy fluxes of the cell
     * sweep, then (remap_momentum.c) the nodes' kinetic energy before the
     * sweep; the u-momentum fluxes (mom_flux holds the v ones) */
    double *ener_flux, *mom_flux_u;

    /* per-row partial sums (sy entries), added in row order afterwards so
     * that a sum does not depend on the threads or their schedule */
    double *row_sum;
    /* the tally fluxes into each column's next cell in a y sweep
     * (HS_TALLY_MAX per column, sx columns; remap_cells.c) */
    double *tally_line;
    /* node rows with kinetic energy to return in a momentum sweep, with a
     * ghost row each side (entries -1 .. sny - 2; remap_momentum.c) */
    unsigned char *row_active;
    /* stepped rows where void closed in the corrector, with a ghost row
     * each side (entries -1 .. sny - 2; pdv.c) */
    unsigned char *row_closed;
    /* the x momentum sweep's work rows: HS_NODE_LINES node rows (snx
     * entries each) for each of line_threads threads (remap_momentum.c) */
    double *node_line;
    int line_threads;
    void *block;  /* the allocation that holds every array above (fields.c) */
    size_t bytes; /* allocated for the fields, in all */
} hs_fields;

static inline size_t hs_c(const hs_fields *f, long i, long j)
{
    return (size_t)(j + HS_GHOST) * f->sx + (size_t)(i + HS_GHOST);
}

static inline size_t hs_n(const hs_fields *f, long i, long j)
{
    return (size_t)(j + HS_GHOST) * f->snx + (size_t)(i + HS_GHOST);
}

int hs_fields_alloc(hs_fields *f, const hs_mesh *m);
/* What hs_fields_alloc would allocate for m, in bytes (nothing allocated). */
size_t hs_fields_bytes(const hs_mesh *m);
void hs_fields_free(hs_fields *f);
/* Points the remap's scratch rho_m, normal_x, node_flux and node_mass_pre
 * at the start level's rho, vf, u_0 and v_0 (dead during the remap): before
 * each remap, since the levels exchange their storage (fields.c). */
void hs_fields_remap_in_old_level(hs_fields *f);

#endif
