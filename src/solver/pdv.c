/* PdV: the Lagrangian volume change of each cell and the work it does
 * (CloverLeaf's PdV kernel). Predictor: half a step with the old
 * velocities; corrector: the whole step with the face volume fluxes of
 * hs_fluxes (time-centred velocities), so the remap starts from exactly the
 * volume the energy saw.
 *
 * With void in the cell (DESIGN §8, void closure): compression closes void
 * first, and the work matches the nodal forces, which a mixed cell exerts
 * with phi (p + q) (accelerate.c): de = -phi (p + q) dV / m, so the work of
 * a closing pore is dissipated where it closes and energy is conserved. In
 * expansion the material relaxes to zero pressure (dV_m = p V_m / (rho
 * c^2), first order) and the rest opens void, so material next to void is
 * never stretched into deep tension (a spray of HNS at half its density is
 * not a continuum); the work is again the one that matches the forces,
 * phi p dV, but never more than half the heat above the 0 K isentrope and
 * never less than the material's own p dV_m, so a cell that opens and
 * closes does not pump heat into its material. Everything beyond the
 * isentropic work (q, void closure) is tallied as viscous (shock and jet)
 * heating. No material is stretched below rho_min (the lowest density the
 * EOS is tabulated for, rho0 / 1.5 for HNS): past it the cell cavitates,
 * void opens, and a pure cell becomes a mixed one.
 *
 * The heat of closing void (the work beyond the material's own p dV_m) is
 * shared, in the corrector, among the material of the 3 x 3 cells around
 * the closing cell in proportion to their mass. Kept in the closing cell
 * alone it heats a sliver of material (phi of a few per cent) by the
 * sliver's own pressure times the cell's compression, so the hotter the
 * sliver the faster it heats: at 0.5 nm cells the last remnant of a
 * collapsed 0.1 um pore ran away to 1.3e5 K and 380 GPa and stopped the run
 * on the time step. The work is that of the closing void's neighbourhood
 * (the jet and the pore wall), and energy is conserved either way. */
#include <math.h>
#include <stddef.h>

#include "hotspot/minmax.h"
#include "hotspot/solver.h"

/* Cell (i + di, j + dj) of the stepped rows, mirrored when x ends at a wall
 * (the cell behind it is the image of the one in front: a closing cell next
 * to a mirror plane shares with its image as a periodic mesh would); across
 * a periodic edge the ghost cell, which holds its image as a tile's ghost
 * would (hs_exchange_cells); false past any other edge. */
static inline bool near_cell(const hs_solver *s, long i, long j, long di, long dj, size_t *k)
{
    long ii = i + di;
    const long jj = j + dj;
    const bool wall_x = s->par.bc_x == HS_BC_WALL;
    if ((s->par.bc_bottom != HS_BC_PERIODIC && (jj < 0 || jj >= s->rows)) ||
        (s->par.bc_x != HS_BC_PERIODIC &&
         !hs_edge_cell(&ii, (long)s->f.mesh.nx, false, wall_x, wall_x)))
        return false;
    *k = hs_c(&s->f, ii, jj);
    return true;
}

/* Did void close in row j or a row next to it (row_closed, whose ghost
 * rows hs_pdv_corrector sets)? */
static inline bool near_closed(const hs_solver *s, long j)
{
    const unsigned char *closed = s->f.row_closed;
    return closed[j - 1] || closed[j] || closed[j + 1];
}

/* The material mass of the 3 x 3 cells around each cell where void closed
 * (time level 0: the Lagrangian step keeps mass), in the rows where some
 * closed. */
static void near_mass(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double V = f->mesh.dx * f->mesh.dx;
#pragma omp parallel for schedule(static)
    for (long j = 0; j < ny; ++j) {
        if (!f->row_closed[j])
            continue;
        for (long i = 0; i < nx; ++i) {
            if (f->closure[hs_c(f, i, j)] == 0.0)
                continue;
            double sum = 0.0;
            for (long dj = -1; dj <= 1; ++dj)
                for (long di = -1; di <= 1; ++di) {
                    size_t k;
                    if (near_cell(s, i, j, di, dj, &k) && f->vf[k] > HS_VF_MIN)
                        sum += f->rho[k] * V;
                }
            f->near_mass[hs_c(f, i, j)] = sum;
        }
    }
}

/* The closure heat a cell gathers from the 3 x 3 cells around it that
 * closed void, per unit mass, in share_cell's order; for a row of cells
 * away from the mesh's edges (no mapping), vectorised: every neighbour's
 * share computed and those that did not close dropped (their near_mass
 * was not written: the division's value is not kept). k: the row's first
 * cell, sx: a row of cells. */
__attribute__((always_inline)) static inline void
share_row(long n, ptrdiff_t sx, double *restrict e, double *restrict heat,
          const double *restrict vf, const double *restrict closure,
          const double *restrict near_mass)
{
#pragma GCC ivdep
    for (long i = 0; i < n; ++i) {
        double per_mass = 0.0;
        for (ptrdiff_t dj = -1; dj <= 1; ++dj)
            for (ptrdiff_t di = -1; di <= 1; ++di) {
                const ptrdiff_t c = i + dj * sx + di;
                per_mass += closure[c] != 0.0 ? closure[c] / near_mass[c] : 0.0;
            }
        const bool material = vf[i] > HS_VF_MIN;
        e[i] = material ? e[i] + per_mass : e[i];
        heat[i] = material ? heat[i] + per_mass : heat[i];
    }
}

/* The same for any cell (i, j), its neighbours mapped by near_cell. */
static void share_cell(hs_solver *s, long i, long j)
{
    hs_fields *f = &s->f;
    const size_t k = hs_c(f, i, j);
    if (f->vf[k] <= HS_VF_MIN)
        return;
    double per_mass = 0.0;
    for (long dj = -1; dj <= 1; ++dj)
        for (long di = -1; di <= 1; ++di) {
            size_t n;
            if (near_cell(s, i, j, di, dj, &n) && f->closure[n] != 0.0)
                per_mass += f->closure[n] / f->near_mass[n];
        }
    f->e_1[k] += per_mass;
    f->heat_visc[k] += per_mass;
}

/* Each material cell gathers its mass share of the closure heat of the
 * 3 x 3 cells around it (no races), as energy and as viscous heat: the
 * rows and columns away from the edges by share_row, the others by
 * share_cell. Only the rows next to one where void closed: any other
 * cell would gather exactly 0. */
static void share_closure_heat(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
#pragma omp parallel for schedule(static)
    for (long j = 0; j < ny; ++j) {
        if (!near_closed(s, j))
            continue;
        const bool inner = j > 0 && j < ny - 1 && nx > 2;
        if (inner) {
            const size_t k = hs_c(f, 1, j);
            share_row(nx - 2, (ptrdiff_t)f->sx, f->e_1 + k, f->heat_visc + k, f->vf + k,
                      f->closure + k, f->near_mass + k);
        }
        for (long i = 0; i < nx; ++i)
            if (!inner || i == 0 || i == nx - 1)
                share_cell(s, i, j);
    }
}

/* The volume change of cell (i, j) this (half) step. */
static inline double cell_dV(const hs_solver *s, bool predict, long i, long j)
{
    const hs_fields *f = &s->f;
    const double dx = f->mesh.dx, dt = s->dt;
    const double *restrict u = f->u_0, *restrict v = f->v_0;
    if (predict) {
        const double ur = u[hs_n(f, i + 1, j)] + u[hs_n(f, i + 1, j + 1)];
        const double ul = u[hs_n(f, i, j)] + u[hs_n(f, i, j + 1)];
        const double vt = v[hs_n(f, i, j + 1)] + v[hs_n(f, i + 1, j + 1)];
        const double vb = v[hs_n(f, i, j)] + v[hs_n(f, i + 1, j)];
        return 0.25 * dt * dx * ((ur - ul) + (vt - vb));
    }
    return (f->vol_flux_x[hs_n(f, i + 1, j)] - f->vol_flux_x[hs_n(f, i, j)]) +
           (f->vol_flux_y[hs_n(f, i, j + 1)] - f->vol_flux_y[hs_n(f, i, j)]);
}

/* Is a cell neither void nor pure (void in it, or cavitating)? */
static inline int cell_special(double phi, double V, double m, double dV, double rho_min)
{
    const double Vm = phi * V;
    return (phi > HS_VF_MIN) &
           ((V - Vm > HS_VF_FULL * V) | ((dV > 0.0) & (rho_min > 0.0) & (dV > m / rho_min - Vm)));
}

/* Cell (i, j) in full: void, pure, mixed (void closing or opening) and
 * cavitating. Returns whether it closed void and left closure heat. */
static bool pdv_cell(hs_solver *s, bool predict, long i, long j)
{
    hs_fields *f = &s->f;
    const double V = f->mesh.dx * f->mesh.dx;
    const size_t k = hs_c(f, i, j);
    const double dV = cell_dV(s, predict, i, j);
    const double m = f->rho[k] * V, phi = f->vf[k];
    double Vm = phi * V, e1 = f->e[k];
    bool closed = false;
    if (!predict)
        f->closure[k] = 0.0;
    if (phi > HS_VF_MIN) {
        const double voids = V - Vm;
        double dVm = dV, work = (f->p[k] + f->q[k]) * dV;
        bool closing = false;
        if (voids > HS_VF_FULL * V) {
            if (dV < 0.0) {
                /* void closes first; the work matches the forces */
                closing = true;
                dVm = hs_min(0.0, dV + voids);
                work = phi * (f->p[k] + f->q[k]) * dV;
            } else {
                /* the material relaxes to zero pressure, then void opens */
                const double stiffness = (m / Vm) * f->c[k] * f->c[k];
                if (stiffness > 0.0)
                    dVm = hs_min(dV, hs_max(0.0, f->p[k] * Vm / stiffness));
                if (s->rho_min > 0.0)
                    dVm = hs_min(dVm, hs_max(0.0, m / s->rho_min - Vm));
                /* the work that matches the forces, but never more
                 * than half the heat above the 0 K isentrope */
                const double cold = hs_eos_energy_from_temperature(&s->eos, m / (Vm + dVm), 0.0);
                const double spare = 0.5 * m * hs_max(0.0, e1 - cold);
                work = hs_max(f->p[k] * dVm, hs_min(phi * f->p[k] * dV, spare));
            }
        }
        if (dV > 0.0 && s->rho_min > 0.0 && dVm > m / s->rho_min - Vm) {
            /* cavitation: no material below the EOS's lowest density */
            dVm = hs_max(0.0, m / s->rho_min - Vm);
            work = f->p[k] * dVm;
        }
        if (!predict && closing) {
            /* the closure heat goes to the neighbourhood */
            e1 -= f->p[k] * dVm / m;
            f->closure[k] = f->p[k] * dVm - work;
            closed = f->closure[k] != 0.0;
        } else {
            e1 -= work / m;
            if (!predict)
                f->heat_visc[k] += (f->p[k] * dVm - work) / m;
        }
        Vm += dVm;
    }
    const double vol = V + dV;
    f->vol_1[k] = vol;
    f->rho_1[k] = m / vol;
    f->vf_1[k] = Vm / vol;
    f->e_1[k] = e1;
    return closed;
}

/* The cells of one row as if each were void or pure: pdv_cell's arithmetic
 * for those, with no condition on a read so that the loop vectorises (the
 * arrays as restrict parameters: see accelerate.c); a special cell's
 * results are overwritten afterwards and its viscous heat left alone.
 * k0: cell (0, j); n0, n1: nodes (0, j) and (0, j + 1). Returns whether the
 * row has a special cell. */
__attribute__((always_inline)) static inline int
pdv_pure(long nx, bool predict, double V, double rho_min, double dtdx4, ptrdiff_t k0, ptrdiff_t n0,
         ptrdiff_t n1, const double *restrict u, const double *restrict v,
         const double *restrict flux_x, const double *restrict flux_y, const double *restrict rho,
         const double *restrict vf, const double *restrict e, const double *restrict p,
         const double *restrict q, double *restrict vol_1, double *restrict rho_1,
         double *restrict vf_1, double *restrict e_1, double *restrict heat,
         double *restrict closure)
{
    int special = 0;
    for (long i = 0; i < nx; ++i) {
        const ptrdiff_t k = k0 + i, a = n0 + i, c = n1 + i;
        double dV;
        if (predict) {
            const double ur = u[a + 1] + u[c + 1], ul = u[a] + u[c];
            const double vt = v[c] + v[c + 1], vb = v[a] + v[a + 1];
            dV = dtdx4 * ((ur - ul) + (vt - vb));
        } else {
            dV = (flux_x[a + 1] - flux_x[a]) + (flux_y[c] - flux_y[a]);
        }
        const double m = rho[k] * V, phi = vf[k], Vm = phi * V;
        const bool material = phi > HS_VF_MIN;
        const double work = (p[k] + q[k]) * dV;
        const int other = cell_special(phi, V, m, dV, rho_min);
        special |= other;
        const double vol = V + dV;
        vol_1[k] = vol;
        rho_1[k] = m / vol;
        vf_1[k] = (material ? Vm + dV : Vm) / vol;
        e_1[k] = material ? e[k] - work / m : e[k];
        if (!predict) {
            closure[k] = 0.0;
            const double add = (p[k] * dV - work) / m;
            heat[k] = material && !other ? heat[k] + add : heat[k];
        }
    }
    return special;
}

/* Row j: every cell as if void or pure, then pdv_cell for the others
 * (rare). Returns whether some cell closed void. */
__attribute__((always_inline)) static inline bool pdv_row(hs_solver *s, bool predict, long j)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    const double V = f->mesh.dx * f->mesh.dx, rho_min = s->rho_min;
    const ptrdiff_t k0 = (ptrdiff_t)hs_c(f, 0, j);
    const int special = pdv_pure(
        nx, predict, V, rho_min, 0.25 * s->dt * f->mesh.dx, k0, (ptrdiff_t)hs_n(f, 0, j),
        (ptrdiff_t)hs_n(f, 0, j + 1), f->u_0, f->v_0, f->vol_flux_x, f->vol_flux_y, f->rho, f->vf,
        f->e, f->p, f->q, f->vol_1, f->rho_1, f->vf_1, f->e_1, f->heat_visc, f->closure);
    bool closed = false;
    if (special)
        for (long i = 0; i < nx; ++i) {
            const ptrdiff_t k = k0 + i;
            if (cell_special(f->vf[k], V, f->rho[k] * V, cell_dV(s, predict, i, j), rho_min))
                closed |= pdv_cell(s, predict, i, j);
        }
    return closed;
}

void hs_pdv_predict_row(hs_solver *s, long j)
{
    pdv_row(s, true, j);
}

void hs_pdv_corrector(hs_solver *s)
{
    const long ny = s->rows;
    int closing_anywhere = 0;
    unsigned char *closed = s->f.row_closed;
#pragma omp parallel for schedule(static) reduction(| : closing_anywhere)
    for (long j = 0; j < ny; ++j) {
        closed[j] = pdv_row(s, false, j);
        closing_anywhere |= closed[j];
    }
    /* the two sharing passes only when some void closed this step; across
     * a periodic edge they read the images in the ghosts (a tile's
     * exchanges: the closure heat and the closed rows, then the masses) */
    if (closing_anywhere) {
        hs_fields *f = &s->f;
        const bool per_y = s->par.bc_bottom == HS_BC_PERIODIC;
        closed[-1] = per_y ? closed[ny - 1] : 0;
        closed[ny] = per_y ? closed[0] : 0;
        double *const closure[] = {f->closure}, *const mass[] = {f->near_mass};
        hs_exchange_cells(s, closure, 1);
        near_mass(s);
        hs_exchange_cells(s, mass, 1);
        share_closure_heat(s);
    }
}
