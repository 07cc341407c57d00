/* The 2D Lagrange-remap hydrocode (DESIGN §8): staggered mesh, one material
 * (Mie-Grueneisen HNS or an ideal gas) with void, Youngs PLIC interfaces,
 * a CloverLeaf-style step (Mallinson et al. 2013) extended to solids:
 * stress divergence of sigma = -(p + q) I + S. Each stage is a function in
 * its own file; hs_hydro_step (src/solver/hydro.c) calls them in order. */
#ifndef HOTSPOT_SOLVER_H
#define HOTSPOT_SOLVER_H

#include <stdbool.h>

#include "hotspot/config.h"
#include "hotspot/eos.h"
#include "hotspot/error.h"
#include "hotspot/fields.h"
#include "hotspot/strength.h"

typedef struct {
    int bc_x, bc_bottom, bc_top; /* hs_bc */
    double cfl, q_quad, q_lin, hourglass;
    int remap;      /* hs_remap_order */
    int interfaces; /* hs_interface_method */
    int strength;   /* hs_strength_name */
    int quiescent;  /* hs_quiescent_mode */
    double up;      /* piston velocity: lab velocity = solver velocity + up */
    double conductivity; /* W/(m K); 0: adiabatic (conduction.c) */
} hs_solver_params;

typedef struct {
    hs_fields f;
    hs_eos eos;
    hs_strength str;
    hs_solver_params par;
    double t, dt, dt_prev;
    long step;
    bool x_first;  /* sweep order of this step's remap (alternates) */
    double dt_min;    /* guard: a step below this has collapsed */
    double node_mass_min; /* nodes lighter than this are void: they carry no force */
    double rho_min;       /* no material below this density: it cavitates (pdv.c) */
    double plastic_work;  /* plastic work done so far, J per m of depth (stress.c) */
    /* The window (quiescent.c): the stages step rows [0, rows) only; above
     * them the material is still the initial state (quiet_*, [ny][nx]
     * without ghosts) carried rigidly at -up, which is exact until a wave
     * reaches it. rows = ny: the whole mesh. */
    long rows;
    double *quiet_rho, *quiet_vf, *quiet_e;
    /* per row of quiet_*: the mass and the internal energy of its cells
     * (sum of rho V and rho e V; hs_solver_budget's still rows) */
    double *quiet_mass, *quiet_internal;
    double cell_steps; /* cells stepped, summed over the steps */
    /* wall seconds spent in each stage (hs_stage), summed over the steps;
     * NULL (the default) times nothing: hotspot bench solver --stages */
    double *stage_wall;
} hs_solver;

/* The stages of a step as timed by hotspot bench solver --stages. */
typedef enum {
    HS_STAGE_STATE,     /* still-material ghosts; EOS, viscosity, time step; halos */
    HS_STAGE_PREDICTOR, /* PdV predictor with the EOS at the half step, halos */
    HS_STAGE_ACCELERATE,
    HS_STAGE_FLUXES,
    HS_STAGE_CORRECTOR, /* PdV corrector with void closure */
    HS_STAGE_STRESS,
    HS_STAGE_TALLIES,   /* tallies and the Lagrangian state's halos */
    HS_STAGE_REMAP_CELLS,
    HS_STAGE_REMAP_MOMENTUM, /* with DeBar's return and the node halos */
    HS_STAGE_CONDUCTION, /* reset, heat conduction */
    HS_STAGE_GUARD,     /* void velocities, guard, window */
    HS_STAGE_COUNT
} hs_stage;
const char *hs_stage_name(hs_stage st);

/* Add the wall time since *t to stage st (when timing) and restart *t. */
void hs_stage_lap(hs_solver *s, hs_stage st, double *t);

/* Is the solver stepping a window below still material? */
static inline bool hs_windowed(const hs_solver *s) { return s->rows < (long)s->f.mesh.ny; }

/* A cell index c along a direction of n cells, mapped across the mesh's
 * edge: periodic wraps it, a wall mirrors it (the cell behind a wall is the
 * image of the one in front); false if outside with neither. */
static inline bool hs_edge_cell(long *c, long n, bool periodic, bool wall0, bool wall1)
{
    if (*c >= 0 && *c < n)
        return true;
    if (periodic) {
        *c += *c < 0 ? n : -n;
        return true;
    }
    if (*c < 0 && wall0) {
        *c = -1 - *c;
        return true;
    }
    if (*c >= n && wall1) {
        *c = 2 * n - 1 - *c;
        return true;
    }
    return false;
}

/* The initial state: material at (rho0, T0) moving at -up, the given void
 * fraction (or none), then the [region.*] states in file order. */
hs_status hs_solver_init(hs_solver *s, const hs_config *cfg, const hs_mesh *mesh,
                         const double *void_fraction, hs_error *err);
void hs_solver_free(hs_solver *s);

/* One time step of at most dt_max; a guard failure returns HS_ERUN naming
 * step, time, cell and field, with the state left as the failed step made
 * it. */
hs_status hs_hydro_step(hs_solver *s, double dt_max, hs_error *err);

/* Stages (one file each). The row kernels (_row) compute one row j of the
 * stepped window, for the fused passes of hydro.c. */
void hs_thermo(hs_solver *s, const double *rho, const double *vf, const double *e);
void hs_thermo_row(hs_solver *s, long j, const double *rho, const double *vf, const double *e);
void hs_halo_cells(hs_solver *s, double *const *arrays, const int *odd, size_t n);
void hs_halo_nodes(hs_solver *s, double *u, double *v);
/* Only hs_halo_nodes' copies across periodic edges: where a tile would
 * exchange its edge nodes with its neighbour. */
void hs_exchange_nodes(hs_solver *s, double *u, double *v);
/* The same for n cell arrays: hs_halo_cells' copies across periodic edges. */
void hs_exchange_cells(hs_solver *s, double *const *arrays, size_t n);
void hs_viscosity_row(hs_solver *s, long j);
/* the fastest signal of row j, and the time step from the fastest of all */
double hs_row_speed(const hs_solver *s, long j);
double hs_timestep(const hs_solver *s, double fastest);
void hs_pdv_predict_row(hs_solver *s, long j);
void hs_pdv_corrector(hs_solver *s);
void hs_accelerate(hs_solver *s);
void hs_void_velocities(hs_solver *s, double *u, double *v);
void hs_fluxes(hs_solver *s);
void hs_stress(hs_solver *s);
void hs_remap(hs_solver *s);
/* Fills the ghosts of every field the remap reads from donor cells. */
void hs_halo_remapped(hs_solver *s);
void hs_tallies(hs_solver *s);
void hs_conduction(hs_solver *s);
hs_status hs_guard(const hs_solver *s, hs_error *err);

/* The quiescent material ahead of every wave (quiescent.c): set up the
 * window at the start (whole mesh unless [run] quiescent = skip applies),
 * fill the top ghosts with the still material at the current time, grow the
 * window after a step when a wave comes near its top, and the state of any
 * cell (i, j) at or above the window's top at the current time. */
hs_status hs_quiescent_init(hs_solver *s, hs_error *err);
/* The bytes of the still material's initial state that a windowed run
 * keeps on mesh m (rho, vf and e of every row, ghost columns included). */
size_t hs_quiescent_bytes(const hs_mesh *m);
void hs_quiescent_ghosts(hs_solver *s);
/* The masses of the ghost rows above the window, as a cell sweep leaves
 * them (the still material moves as one: its mass stays), for the momentum
 * sweep. */
void hs_quiescent_masses(hs_solver *s);
void hs_quiescent_advance(hs_solver *s);
void hs_quiescent_cell(const hs_solver *s, long i, long j, double *rho, double *vf, double *e);
/* Material volume fraction of any cell of the mesh, inside the window or
 * above it. */
double hs_solver_vf(const hs_solver *s, long i, long j);

/* The state a step starts from (state.c), for checkpoints: the scalars
 * named in hs_state_scalar_names, as doubles (integers and the flag exact),
 * and the arrays that carry over between steps, whole (ghosts included).
 * hs_solver_state_set refuses values no solver could hold (false). */
enum { HS_STATE_SCALARS = 9, HS_STATE_ARRAYS = 16 };
extern const char *const hs_state_scalar_names[HS_STATE_SCALARS];
void hs_solver_state_get(const hs_solver *s, double *values);
bool hs_solver_state_set(hs_solver *s, const double *values);
/* Fills names, arrays and counts (entries each) for HS_STATE_ARRAYS
 * arrays; returns how many. */
size_t hs_solver_state_arrays(hs_solver *s, const char **names, double **arrays, size_t *counts);

/* Diagnostics. */
typedef struct {
    double mass, kinetic, internal; /* per unit depth: kg/m, J/m */
    double momentum_x, momentum_y;  /* kg/s per m, solver frame */
} hs_budget;
hs_budget hs_solver_budget(const hs_solver *s);

/* Mean height of the shock front (lab velocity up/2 crossing, per column),
 * and of the free surface (top of the material); NaN when not found. */
double hs_shock_front(const hs_solver *s);
double hs_free_surface(const hs_solver *s);

/* Cell-centred output fields, [ny][nx], lab frame, never NaN. */
typedef enum {
    HS_OUT_DENSITY,
    HS_OUT_TEMPERATURE,
    HS_OUT_PRESSURE,
    HS_OUT_VOID_FRACTION,
    HS_OUT_EQ_PLASTIC_STRAIN,
    HS_OUT_VELOCITY_X,
    HS_OUT_VELOCITY_Y,
    HS_OUT_HEAT_PLASTIC,
    HS_OUT_HEAT_VISCOUS,
    HS_OUT_PEAK_PRESSURE,
    HS_OUT_SHOCKED,
    HS_OUT_COUNT
} hs_output_field;
const char *hs_output_name(hs_output_field f);
void hs_solver_output(const hs_solver *s, hs_output_field which, double *out);

/* Build the EOS of a [material] section. */
hs_status hs_eos_from_config(hs_eos *eos, const hs_material_config *m, hs_error *err);

#endif
