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

#include "hotspot/minmax.h"
#include "hotspot/solver.h"

/* Cell (i + di, j + dj) of the stepped rows, wrapped across x when x is
 * periodic, mirrored when x ends at a wall (the cell behind it is the
 * image of the one in front: a closing cell next to a mirror plane shares
 * with its image as a periodic mesh would); false outside. */
static inline bool near_cell(const hs_solver *s, long i, long j, long di, long dj, size_t *k)
{
    long ii = i + di;
    const long jj = j + dj;
    if (jj < 0 || jj >= s->rows ||
        !hs_edge_cell(&ii, (long)s->f.mesh.nx, s->par.bc_x == HS_BC_PERIODIC,
                      s->par.bc_x == HS_BC_WALL, s->par.bc_x == HS_BC_WALL))
        return false;
    *k = hs_c(&s->f, ii, jj);
    return true;
}

/* The material mass of the 3 x 3 cells around each cell where void closed
 * (time level 0: the Lagrangian step keeps mass). */
static void near_mass(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double V = f->mesh.dx * f->mesh.dx;
#pragma omp parallel for schedule(static)
    for (long j = 0; j < ny; ++j)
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

/* Each material cell gathers its mass share of the closure heat of the
 * 3 x 3 cells around it (no races), as energy and as viscous heat. */
static void share_closure_heat(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
#pragma omp parallel for schedule(static)
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            if (f->vf[k] <= HS_VF_MIN)
                continue;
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
}

void hs_pdv(hs_solver *s, bool predict)
{
    hs_fields *f = &s->f;
    int closing_anywhere = 0;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double dx = f->mesh.dx, V = dx * dx, dt = s->dt;
    const double *restrict u = f->u_0, *restrict v = f->v_0;
#pragma omp parallel for schedule(static) reduction(| : closing_anywhere)
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            double dV;
            if (predict) {
                const double ur = u[hs_n(f, i + 1, j)] + u[hs_n(f, i + 1, j + 1)];
                const double ul = u[hs_n(f, i, j)] + u[hs_n(f, i, j + 1)];
                const double vt = v[hs_n(f, i, j + 1)] + v[hs_n(f, i + 1, j + 1)];
                const double vb = v[hs_n(f, i, j)] + v[hs_n(f, i + 1, j)];
                dV = 0.25 * dt * dx * ((ur - ul) + (vt - vb));
            } else {
                dV = (f->vol_flux_x[hs_n(f, i + 1, j)] - f->vol_flux_x[hs_n(f, i, j)]) +
                     (f->vol_flux_y[hs_n(f, i, j + 1)] - f->vol_flux_y[hs_n(f, i, j)]);
            }
            const double m = f->rho[k] * V, phi = f->vf[k];
            double Vm = phi * V, e1 = f->e[k];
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
                        const double cold = hs_eos_energy_from_temperature(
                            &s->eos, m / (Vm + dVm), 0.0);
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
                    closing_anywhere |= f->closure[k] != 0.0;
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
        }
    /* the two sharing passes only when some void closed this step */
    if (!predict && closing_anywhere) {
        near_mass(s);
        share_closure_heat(s);
    }
}
