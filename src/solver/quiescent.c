/* The still material ahead of every wave (issue 6: cells the shock has not
 * reached do nothing). In the piston frame (DESIGN §8) the material ahead
 * of the shock, and of its elastic precursor, moves rigidly at -up with its
 * pores: nothing acts on it (zero pressure, no deviator, one velocity)
 * until a wave arrives. So the solver steps only a window of rows
 * [0, rows) next to the wall, and above it the material is the initial
 * state translated by up t, evaluated exactly when asked: the initial
 * cells are piecewise constant, so a cell's content is the overlap of two
 * of them.
 *
 * The window's top is an inflow: its ghost cells hold that material, its
 * nodes move at -up, and the material volume, mass and energy that cross it
 * in a step are the exact integrals over the strip that enters (so mass and
 * energy are conserved to rounding, window and still material together).
 * The window grows when a node within MARGIN rows of its top has moved off
 * (0, -up) by more than TOL up, to 2 MARGIN rows above that node: a step
 * carries information a few cells at most (the stencils are two cells
 * wide), so no wave reaches the top.
 *
 * What this leaves out, against stepping the whole mesh: velocity
 * disturbances below TOL up ahead of the window, and the remap's numerical
 * transport of the pores through the fixed mesh before a wave reaches them
 * (here they arrive exactly as they started). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "remap.h"

enum { MARGIN = 16 };
static const double TOL = 1e-9;

/* A pressure this small (relative to rho0 c0^2) moves nothing in the time
 * of a run: 1e-9 rho0 c0^2 is 20 Pa in HNS, which moves a free surface by
 * 1e-11 m in 10 ns. */
static const double P_REST = 1e-9;

/* Rows the still material has moved down since the start. */
static double travelled(const hs_solver *s)
{
    return s->par.up * s->t / s->f.mesh.dx;
}

/* The initial state of the mesh's rows is kept in columns -HS_GHOST ..
 * nx + HS_GHOST - 1 (the ghost columns as the initial halo fill made them,
 * as a tile keeps its own): a row of quiet_row entries per field. */
static inline size_t quiet_row(const hs_mesh *m)
{
    return m->nx + 2 * HS_GHOST;
}

size_t hs_quiescent_bytes(const hs_mesh *m)
{
    return 3 * quiet_row(m) * m->ny * sizeof(double);
}

/* Where the initial cell (i, jr) is kept. */
static inline size_t quiet_index(const hs_solver *s, long i, long jr)
{
    return (size_t)jr * quiet_row(&s->f.mesh) + (size_t)(i + HS_GHOST);
}

/* Initial cell (i, jr) of column i in [-HS_GHOST, nx + HS_GHOST); void
 * above the mesh (the void that flows in behind the free surface). */
static void initial(const hs_solver *s, long i, long jr, double *rho, double *vf, double *e)
{
    const long ny = (long)s->f.mesh.ny;
    if (jr >= ny) {
        *rho = *vf = *e = 0.0;
        return;
    }
    const size_t k = quiet_index(s, i, jr);
    *rho = s->quiet_rho[k];
    *vf = s->quiet_vf[k];
    *e = s->quiet_e[k];
}

void hs_quiescent_cell(const hs_solver *s, long i, long j, double *rho, double *vf, double *e)
{
    const double z = travelled(s), n = floor(z), w = z - n;
    const long ja = j + (long)n;
    double ra, va, ea, rb, vb, eb;
    initial(s, i, ja, &ra, &va, &ea);
    initial(s, i, ja + 1, &rb, &vb, &eb);
    *rho = (1.0 - w) * ra + w * rb;
    *vf = (1.0 - w) * va + w * vb;
    if (w == 0.0 || rb == 0.0 || ea == eb)
        *e = ea;
    else if (ra == 0.0)
        *e = eb;
    else
        *e = ((1.0 - w) * ra * ea + w * rb * eb) / *rho;
}

double hs_solver_vf(const hs_solver *s, long i, long j)
{
    if (j < s->rows)
        return s->f.vf[hs_c(&s->f, i, j)];
    double rho, vf, e;
    hs_quiescent_cell(s, i, j, &rho, &vf, &e);
    return vf;
}

/* Cell k holds still material (rho, vf, e) at both time levels, with the
 * pressure and sound speed of its state and no viscosity, stress or
 * tallies (the peak pressure is its own, as hs_tallies would keep it).
 * The remap's masses in these rows are hs_quiescent_masses' (their
 * storage is p, q and c's: fields.c). */
static void set_still(hs_solver *s, size_t k, double rho, double vf, double e)
{
    hs_fields *f = &s->f;
    const double V = f->mesh.dx * f->mesh.dx;
    double p = 0.0, c = 0.0;
    if (vf > HS_VF_MIN) {
        double c2;
        hs_eos_state(&s->eos, rho / vf, e, &p, &c2);
        c = sqrt(fmax(c2, 0.0));
        if (vf < 1.0 - HS_VF_FULL)
            p = fmax(p, 0.0); /* as hs_thermo */
    }
    f->rho[k] = f->rho_1[k] = rho;
    f->vf[k] = f->vf_1[k] = vf;
    f->e[k] = f->e_1[k] = e;
    f->p[k] = p;
    f->c[k] = c;
    f->q[k] = 0.0;
    f->vol_1[k] = V;
    f->heat_visc[k] = f->heat_plastic[k] = f->shocked[k] = f->eps_p[k] = 0.0;
    f->sxx[k] = f->syy[k] = f->sxy[k] = 0.0;
    f->p_peak[k] = vf > HS_VF_MIN ? fmax(0.0, p) : 0.0;
}

static void fill_rows(hs_solver *s, long j0, long j1)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    for (long j = j0; j < j1; ++j)
        for (long i = -HS_GHOST; i < nx + HS_GHOST; ++i) {
            double rho, vf, e;
            hs_quiescent_cell(s, i, j, &rho, &vf, &e);
            set_still(s, hs_c(f, i, j), rho, vf, e);
        }
}

/* Node rows j0..j1 move with the still material (both time levels: the
 * step exchanges them). */
static void still_nodes(hs_solver *s, long j0, long j1)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    for (long j = j0; j <= j1; ++j)
        for (long i = -HS_GHOST; i <= nx + HS_GHOST; ++i) {
            const size_t n = hs_n(f, i, j);
            f->u_0[n] = f->u_1[n] = 0.0;
            f->v_0[n] = f->v_1[n] = -s->par.up;
        }
}

void hs_quiescent_ghosts(hs_solver *s)
{
    if (hs_windowed(s))
        fill_rows(s, s->rows, s->rows + HS_GHOST);
}

void hs_quiescent_masses(hs_solver *s)
{
    if (!hs_windowed(s))
        return;
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    const double V = f->mesh.dx * f->mesh.dx;
    for (long j = s->rows; j < s->rows + HS_GHOST; ++j)
        for (long i = -HS_GHOST; i < nx + HS_GHOST; ++i) {
            const size_t k = hs_c(f, i, j);
            f->post_mass[k] = f->rho_1[k] * V;
        }
}

/* Is the material at rest in the piston frame: no pressure to speak of
 * (void, or material at P_REST rho0 c0^2 or less)? */
static bool cell_at_rest(const hs_solver *s, size_t k)
{
    const hs_fields *f = &s->f;
    if (f->vf[k] <= HS_VF_MIN)
        return true;
    const double p = hs_eos_pressure(&s->eos, f->rho[k] / f->vf[k], f->e[k]);
    return fabs(p) <= P_REST * s->eos.rho0 * s->eos.c0 * s->eos.c0;
}

static bool node_at_rest(const hs_solver *s, size_t n, double tol)
{
    return fabs(s->f.u_0[n]) <= tol && fabs(s->f.v_0[n] + s->par.up) <= tol;
}

hs_status hs_quiescent_init(hs_solver *s, hs_error *err)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = (long)f->mesh.ny;
    s->rows = ny;
    if (s->par.quiescent != HS_QUIESCENT_SKIP || !(s->par.up > 0.0) ||
        s->par.bc_bottom != HS_BC_WALL || s->par.bc_top != HS_BC_VOID)
        return HS_OK;
    /* the highest row with anything not at rest: a region with its own
     * velocity, pressure or temperature is stepped from the start */
    long busy = 0;
    for (long j = 0; j <= ny; ++j)
        for (long i = 0; i <= nx; ++i)
            if ((i < nx && j < ny && !cell_at_rest(s, hs_c(f, i, j))) ||
                !node_at_rest(s, hs_n(f, i, j), 0.0))
                busy = j;
    const long rows = busy + 2 * MARGIN;
    if (rows >= ny)
        return HS_OK;
    const size_t bytes = hs_quiescent_bytes(&f->mesh) / 3; /* each field's */
    s->quiet_rho = malloc(bytes);
    s->quiet_vf = malloc(bytes);
    s->quiet_e = malloc(bytes);
    s->quiet_mass = malloc(2 * (size_t)ny * sizeof(double));
    if (!s->quiet_rho || !s->quiet_vf || !s->quiet_e || !s->quiet_mass)
        return hs_fail(err, HS_ERUN, "solver: out of memory for the still material");
    s->quiet_internal = s->quiet_mass + ny;
    const double V = f->mesh.dx * f->mesh.dx;
    for (long j = 0; j < ny; ++j) {
        double mass = 0.0, internal = 0.0;
        for (long i = -HS_GHOST; i < nx + HS_GHOST; ++i) {
            const size_t k = hs_c(f, i, j), q = quiet_index(s, i, j);
            s->quiet_rho[q] = f->rho[k];
            s->quiet_vf[q] = f->vf[k];
            s->quiet_e[q] = f->e[k];
        }
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            mass += f->rho[k] * V;
            internal += f->rho[k] * V * f->e[k];
        }
        s->quiet_mass[j] = mass;
        s->quiet_internal[j] = internal;
    }
    s->rows = rows;
    hs_quiescent_ghosts(s);
    still_nodes(s, rows, ny + HS_GHOST);
    return HS_OK;
}

void hs_quiescent_advance(hs_solver *s)
{
    if (!hs_windowed(s))
        return;
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = (long)f->mesh.ny;
    const double tol = TOL * s->par.up;
    long top = -1;
    for (long j = s->rows - 1; j >= 0 && j >= s->rows - MARGIN && top < 0; --j)
        for (long i = 0; i <= nx; ++i)
            if (!node_at_rest(s, hs_n(f, i, j), tol)) {
                top = j;
                break;
            }
    if (top < 0)
        return;
    const long rows = top + 2 * MARGIN < ny ? top + 2 * MARGIN : ny;
    fill_rows(s, s->rows, rows);
    still_nodes(s, s->rows, rows + HS_GHOST);
    s->rows = rows;
    if (!hs_windowed(s)) {
        /* the whole mesh now: the top ghosts are the void inflow again */
        double *const state[] = {f->rho, f->vf, f->e};
        static const int even[] = {0, 0, 0};
        hs_halo_cells(s, state, even, 3);
    }
}

/* The top face of the window in the y sweep: what crosses it is the still
 * material of the strip that enters, integrated exactly (at most two
 * initial cells per column: the strip is thinner than a cell). */
void hs_quiescent_inflow(hs_solver *s, const hs_sweep *w)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    const double dx = f->mesh.dx, V = dx * dx;
    const double z0 = (double)s->rows + travelled(s);
    for (long i = -1; i <= nx; ++i) {
        const size_t face = hs_n(f, i, s->rows);
        const double F = w->flux[face];
        if (!(F < 0.0))
            continue;
        const double z1 = z0 - F / V;
        double vol = 0.0, mass = 0.0, ener = 0.0;
        for (long k = (long)floor(z0); (double)k < z1; ++k) {
            const double len = fmin(z1, (double)k + 1.0) - fmax(z0, (double)k);
            double rho, vf, e;
            initial(s, i, k, &rho, &vf, &e);
            vol += len * vf;
            mass += len * rho;
            ener += len * rho * e;
        }
        w->mat_flux[face] = -V * vol;
        w->mass_flux[face] = -V * mass;
        f->ener_flux[face] = -V * ener;
    }
}
