/* Nodal acceleration from the stress divergence (Wilkins 1964 staggered
 * update; CloverLeaf's accelerate kernel generalised from -grad p): each
 * node takes a quarter of its four cells' mass and the forces of their
 * stresses sigma = phi (-(p + q) I + S) on the half faces it owns. Mixed
 * cells push with phi (p + q): void carries no pressure. A node lighter
 * than node_mass_min (a thousandth of a full node) is void: it would take
 * any force as a huge acceleration, so it takes none, and its velocity is
 * the mean of its material neighbours' (hs_void_velocities), so that the
 * void next to a surface moves with it. */
#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#include "hotspot/solver.h"

/* Viscous hourglass control (Flanagan & Belytschko, Int. J. Numer. Meth.
 * Eng. 17 (1981) 679) for solids: one-point stress integration leaves the
 * checkerboard velocity mode (+1, -1, +1, -1 around a square cell) without
 * resistance, and shear stress drives it (a pore in a viscous solid grows a
 * checkerboard in a few hundred steps). Each cell resists the mode's
 * amplitude h = (u_a - u_b + u_d - u_c) / 4 with a force of amplitude
 * kappa phi rho_m c_L dx h on its nodes; the work it does is heat
 * (hs_stress). Off without strength: the remap damps the mode in a fluid. */
/* One row of hourglass force amplitudes, cells -1..nx (m of them from k0),
 * in two vectorised loops: every cell's amplitude with no condition (the
 * arrays as restrict parameters, as in accelerate_nodes), then those of
 * cells that do not push (void; every cell of a row that stands for
 * nothing: phi_min infinite) set to zero. */
__attribute__((always_inline)) static inline void
hourglass_cells(long m, ptrdiff_t k0, ptrdiff_t a0, ptrdiff_t c0, double kappa, double shear,
                double dx, double phi_min, const double *restrict rho, const double *restrict vf,
                const double *restrict c, const double *restrict u, const double *restrict v,
                double *restrict hu, double *restrict hv)
{
    for (long i = 0; i < m; ++i) {
        const ptrdiff_t k = k0 + i, a = a0 + i, b = a + 1, cc = c0 + i, d = cc + 1;
        const double phi = vf[k], rho_m = rho[k] / phi;
        const double coef = kappa * phi * rho_m * sqrt(c[k] * c[k] + shear / rho_m) * dx;
        hu[k] = coef * 0.25 * (u[a] - u[b] + u[d] - u[cc]);
        hv[k] = coef * 0.25 * (v[a] - v[b] + v[d] - v[cc]);
    }
    for (long i = 0; i < m; ++i) {
        const ptrdiff_t k = k0 + i;
        const bool push = vf[k] > phi_min;
        hu[k] = push ? hu[k] : 0.0;
        hv[k] = push ? hv[k] : 0.0;
    }
}

static void hourglass_forces(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double dx = f->mesh.dx, kappa = s->par.hourglass, shear = 4.0 / 3.0 * s->str.G0;
    /* ghost cells that stand for real material push: across periodic
     * edges, and behind walls, where they mirror the cells in front (a
     * wall is a mirror plane: examples/paper-pore.ini, test_mirror) */
    const bool images_x = s->par.bc_x == HS_BC_PERIODIC || s->par.bc_x == HS_BC_WALL;
    const bool periodic_y = s->par.bc_bottom == HS_BC_PERIODIC;
    const bool images_y0 = periodic_y || s->par.bc_bottom == HS_BC_WALL;
    const bool images_y1 = periodic_y || (s->par.bc_top == HS_BC_WALL && ny == (long)f->mesh.ny);
#pragma omp parallel for schedule(static)
    for (long j = -1; j <= ny; ++j) {
        const bool row = !((j < 0 && !images_y0) || (j >= ny && !images_y1));
        const ptrdiff_t k0 = (ptrdiff_t)hs_c(f, -1, j);
        hourglass_cells(nx + 2, k0, (ptrdiff_t)hs_n(f, -1, j), (ptrdiff_t)hs_n(f, -1, j + 1), kappa,
                        shear, dx, row ? HS_VF_MIN : INFINITY, f->rho, f->vf, f->c, f->u_0, f->v_0,
                        f->hg_u, f->hg_v);
        if (!images_x) /* the cells beside the mesh stand for nothing */
            f->hg_u[k0] = f->hg_v[k0] = f->hg_u[k0 + nx + 1] = f->hg_v[k0 + nx + 1] = 0.0;
    }
}

/* Nodes 0..nx of a row, every node as if it could take a force, with no
 * condition in the loop so that it vectorises (a condition turns its reads
 * into masked loads, which lose the restrict). The arrays come as restrict
 * parameters: GCC honours restrict on parameters, not on local pointers,
 * and without it the loop needs more run-time alias checks than the
 * vectoriser will make. Without strength the
 * deviators (all zero) are not read, without hourglass control its forces
 * are not. c0: cell (-1, j - 1), dc: the cell row stride, n0: node (0, j). */
__attribute__((always_inline)) static inline void
accelerate_nodes(long nx, ptrdiff_t c0, ptrdiff_t dc, ptrdiff_t n0, double dx, double dt,
                 bool deviators, bool hourglass, const double *restrict rho,
                 const double *restrict phi, const double *restrict p, const double *restrict q,
                 const double *restrict sxx, const double *restrict syy, const double *restrict sxy,
                 const double *restrict hu, const double *restrict hv, const double *restrict u0,
                 const double *restrict v0, double *restrict u1, double *restrict v1)
{
    const double V = dx * dx;
    for (long i = 0; i <= nx; ++i) {
        /* cells a, b below the node's row and c, d above */
        const ptrdiff_t a = c0 + i, b = a + 1, c = a + dc, d = c + 1;
        const double mass = 0.25 * V * (rho[a] + rho[b] + rho[c] + rho[d]);
        const double sxa = deviators ? sxx[a] : 0.0, sxb = deviators ? sxx[b] : 0.0;
        const double sxc = deviators ? sxx[c] : 0.0, sxd = deviators ? sxx[d] : 0.0;
        const double sya = deviators ? syy[a] : 0.0, syb = deviators ? syy[b] : 0.0;
        const double syc = deviators ? syy[c] : 0.0, syd = deviators ? syy[d] : 0.0;
        const double xa = phi[a] * (sxa - p[a] - q[a]), xb = phi[b] * (sxb - p[b] - q[b]);
        const double xc = phi[c] * (sxc - p[c] - q[c]), xd = phi[d] * (sxd - p[d] - q[d]);
        const double ya = phi[a] * (sya - p[a] - q[a]), yb = phi[b] * (syb - p[b] - q[b]);
        const double yc = phi[c] * (syc - p[c] - q[c]), yd = phi[d] * (syd - p[d] - q[d]);
        const double ta = phi[a] * (deviators ? sxy[a] : 0.0);
        const double tb = phi[b] * (deviators ? sxy[b] : 0.0);
        const double tc = phi[c] * (deviators ? sxy[c] : 0.0);
        const double td = phi[d] * (deviators ? sxy[d] : 0.0);
        double fx = 0.5 * dx * ((xd - xc) + (xb - xa)) + 0.5 * dx * ((td - tb) + (tc - ta));
        double fy = 0.5 * dx * ((yd - yb) + (yc - ya)) + 0.5 * dx * ((td - tc) + (tb - ta));
        if (hourglass) {
            /* this node is corner d of cell a, c of b, b of c, a of d */
            fx -= (hu[a] - hu[b] - hu[c] + hu[d]);
            fy -= (hv[a] - hv[b] - hv[c] + hv[d]);
        }
        u1[n0 + i] = u0[n0 + i] + dt * fx / mass;
        v1[n0 + i] = v0[n0 + i] + dt * fy / mass;
    }
}

/* Is any node of row j lighter than min, its mass taken as factor times
 * the sum of its four cells' densities? Branch-free, so that it
 * vectorises: most rows have none (void is rare), and those are passed
 * over by the passes that treat light nodes. */
static bool row_has_light(const hs_fields *f, double min, long j, double factor)
{
    const long nx = (long)f->mesh.nx;
    const double *restrict rho = f->rho;
    const ptrdiff_t a0 = (ptrdiff_t)hs_c(f, -1, j - 1), dc = (ptrdiff_t)f->sx;
    int any = 0;
    for (long i = 0; i <= nx; ++i) {
        const ptrdiff_t a = a0 + i, c = a + dc;
        any |= !(factor * (rho[a] + rho[a + 1] + rho[c] + rho[c + 1]) >= min);
    }
    return any;
}

/* Row j: every node accelerated, then a node too light to take a force
 * given back its velocity (hs_void_velocities then sets it from its
 * neighbours), in the rows that have one. */
/* always inlined, so that each of hs_accelerate's loops gets its own copy
 * with the switches as constants (GCC would keep one copy, switches and
 * all, and the reads under them would not vectorise) */
__attribute__((always_inline)) static inline void accelerate_row(const hs_solver *s, long j,
                                                                 bool deviators, bool hourglass)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    const double dx = f->mesh.dx, V = dx * dx, min = s->node_mass_min;
    const ptrdiff_t c0 = (ptrdiff_t)hs_c(f, -1, j - 1), dc = (ptrdiff_t)f->sx;
    const ptrdiff_t n0 = (ptrdiff_t)hs_n(f, 0, j);
    accelerate_nodes(nx, c0, dc, n0, dx, s->dt, deviators, hourglass, f->rho, f->vf_1, f->p, f->q,
                     f->sxx, f->syy, f->sxy, f->hg_u, f->hg_v, f->u_0, f->v_0, f->u_1, f->v_1);
    if (!row_has_light(f, min, j, 0.25 * V))
        return;
    for (long i = 0; i <= nx; ++i) {
        const ptrdiff_t a = c0 + i, c = a + dc, n = n0 + i;
        const double mass = 0.25 * V * (f->rho[a] + f->rho[a + 1] + f->rho[c] + f->rho[c + 1]);
        if (!(mass >= min)) {
            f->u_1[n] = f->u_0[n];
            f->v_1[n] = f->v_0[n];
        }
    }
}

void hs_accelerate(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long ny = s->rows;
    const bool deviators = s->par.strength != HS_STRENGTH_NONE;
    const bool hourglass = deviators && s->par.hourglass > 0.0;
    if (hourglass)
        hourglass_forces(s);
    /* the feature switches as constants, one loop each */
    if (hourglass) {
#pragma omp parallel for schedule(static)
        for (long j = 0; j <= ny; ++j)
            accelerate_row(s, j, true, true);
    } else if (deviators) {
#pragma omp parallel for schedule(static)
        for (long j = 0; j <= ny; ++j)
            accelerate_row(s, j, true, false);
    } else {
#pragma omp parallel for schedule(static)
        for (long j = 0; j <= ny; ++j)
            accelerate_row(s, j, false, false);
    }
    hs_exchange_nodes(s, f->u_1, f->v_1); /* the images hs_void_velocities reads */
    hs_void_velocities(s, f->u_1, f->v_1);
    hs_halo_nodes(s, f->u_1, f->v_1);
}

static inline bool light(const hs_fields *f, double min, long i, long j)
{
    const double *rho = f->rho;
    const double mass = 0.25 * f->mesh.dx * f->mesh.dx *
                        (rho[hs_c(f, i - 1, j - 1)] + rho[hs_c(f, i, j - 1)] +
                         rho[hs_c(f, i - 1, j)] + rho[hs_c(f, i, j)]);
    return !(mass >= min);
}

/* Every light node of the stepped rows takes the mean velocity of its
 * material neighbours (of the 3 x 3 nodes around it): behind a wall the
 * mirror image of a node in front, across a periodic edge the ghost node
 * that holds its image (the caller's hs_exchange_nodes), nothing past any
 * other edge. A light node reads only nodes that are not light, which it
 * does not change, so the nodes may be updated in place. */
void hs_void_velocities(hs_solver *s, double *u, double *v)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double min = s->node_mass_min;
    const bool wall_x = s->par.bc_x == HS_BC_WALL, wall_y = s->par.bc_bottom == HS_BC_WALL;
    const bool per_x = s->par.bc_x == HS_BC_PERIODIC, per_y = s->par.bc_bottom == HS_BC_PERIODIC;
    /* the nodes a neighbour may be: across a periodic edge the ghost row or
     * column (the image, hs_exchange_nodes), as a tile's ghosts would be */
    const long i_lo = per_x ? -1 : 0, i_hi = per_x ? nx + 1 : nx;
    const long j_lo = per_y ? -1 : 0, j_hi = per_y ? ny + 1 : ny;
#pragma omp parallel for schedule(static)
    for (long j = 0; j <= ny; ++j) {
        if (!row_has_light(f, min, j, 0.25 * f->mesh.dx * f->mesh.dx))
            continue;
        for (long i = 0; i <= nx; ++i) {
            if (!light(f, min, i, j))
                continue;
            double su = 0.0, sv = 0.0;
            int count = 0;
            for (long dj = -1; dj <= 1; ++dj)
                for (long di = -1; di <= 1; ++di) {
                    long ii = i + di, jj = j + dj;
                    double sx = 1.0, sy = 1.0;
                    /* behind a wall: the mirror image of the node in front */
                    if (wall_x && (ii < 0 || ii > nx)) {
                        ii = ii < 0 ? -ii : 2 * nx - ii;
                        sx = -1.0;
                    }
                    if (wall_y && jj < 0) {
                        jj = -jj;
                        sy = -1.0;
                    }
                    if ((di == 0 && dj == 0) || ii < i_lo || jj < j_lo || ii > i_hi || jj > j_hi ||
                        light(f, min, ii, jj))
                        continue;
                    su += sx * u[hs_n(f, ii, jj)];
                    sv += sy * v[hs_n(f, ii, jj)];
                    ++count;
                }
            if (count > 0) {
                u[hs_n(f, i, j)] = su / count;
                v[hs_n(f, i, j)] = sv / count;
            }
        }
    }
}
