/* Ghost cells and boundary nodes (DESIGN §8): x periodic, wall or
 * transmissive; bottom wall (the piston face), periodic or transmissive; top
 * void (void flows in behind the free surface), periodic, transmissive or
 * wall. Walls reflect: cells mirror (odd fields change sign), the normal
 * velocity vanishes on the wall nodes. While the solver steps a window of
 * the rows (quiescent.c), the top ghosts are the still material above it. */
#include "hotspot/solver.h"

/* Fill the x ghosts of one cell array for rows j0..j1 (x has no void
 * boundary). */
static void cells_x(const hs_solver *s, double *a, int odd, long j0, long j1)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    const double sign = odd ? -1.0 : 1.0;
    for (long j = j0; j <= j1; ++j)
        for (long k = 1; k <= HS_GHOST; ++k) {
            double *lo = &a[hs_c(f, -k, j)], *hi = &a[hs_c(f, nx - 1 + k, j)];
            switch (s->par.bc_x) {
            case HS_BC_PERIODIC:
                *lo = a[hs_c(f, nx - k, j)];
                *hi = a[hs_c(f, k - 1, j)];
                break;
            case HS_BC_WALL:
                *lo = sign * a[hs_c(f, k - 1, j)];
                *hi = sign * a[hs_c(f, nx - k, j)];
                break;
            default:
                *lo = a[hs_c(f, 0, j)];
                *hi = a[hs_c(f, nx - 1, j)];
                break;
            }
        }
}

static void cells_y(const hs_solver *s, double *a, int odd, double void_value)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double sign = odd ? -1.0 : 1.0;
    for (long i = -HS_GHOST; i < nx + HS_GHOST; ++i)
        for (long k = 1; k <= HS_GHOST; ++k) {
            double *lo = &a[hs_c(f, i, -k)], *hi = &a[hs_c(f, i, ny - 1 + k)];
            switch (s->par.bc_bottom) {
            case HS_BC_PERIODIC:
                *lo = a[hs_c(f, i, ny - k)];
                break;
            case HS_BC_WALL:
                *lo = sign * a[hs_c(f, i, k - 1)];
                break;
            default:
                *lo = a[hs_c(f, i, 0)];
                break;
            }
            switch (s->par.bc_top) {
            case HS_BC_PERIODIC:
                *hi = a[hs_c(f, i, k - 1)];
                break;
            case HS_BC_WALL:
                *hi = sign * a[hs_c(f, i, ny - k)];
                break;
            case HS_BC_VOID:
                /* a window of the mesh: the ghosts hold the quiescent
                 * material above it (hs_quiescent_ghosts) */
                if (!hs_windowed(s))
                    *hi = void_value;
                break;
            default:
                *hi = a[hs_c(f, i, ny - 1)];
                break;
            }
        }
}

/* Only the copies across the periodic edges, in hs_halo_cells' order (the
 * rows' x ghosts, then the y ghost rows, corners included): where a tile
 * would exchange its edge cells with its neighbour. */
void hs_exchange_cells(hs_solver *s, double *const *arrays, size_t n)
{
    const long ny = s->rows;
    for (size_t q = 0; q < n; ++q) {
        if (s->par.bc_x == HS_BC_PERIODIC)
            cells_x(s, arrays[q], 0, 0, ny - 1);
        if (s->par.bc_bottom == HS_BC_PERIODIC) /* then bc_top is too (config.c) */
            cells_y(s, arrays[q], 0, 0.0);
    }
}

/* odd[k]: bit 0 odd under x reflection, bit 1 under y reflection; bit 2:
 * the array is a volume (its void ghost value is the cell volume). */
void hs_halo_cells(hs_solver *s, double *const *arrays, const int *odd, size_t n)
{
    const long ny = s->rows;
    const double V = s->f.mesh.dx * s->f.mesh.dx;
    for (size_t q = 0; q < n; ++q) {
        const double void_value = (odd[q] & 4) ? V : 0.0;
        cells_x(s, arrays[q], odd[q] & 1, 0, ny - 1);
        cells_y(s, arrays[q], odd[q] & 2, void_value);
    }
}

/* The node copies across a periodic edge (for tiles, the exchange with
 * the neighbour): along x in node row j, the last node (nx, the image of
 * node 0) and the ghosts; along y in node column i, the bottom row (the
 * image of row ny) and the ghosts below, then the ghosts above. */
static void nodes_images_x(const hs_fields *f, double *u, double *v, long j)
{
    const long nx = (long)f->mesh.nx;
    u[hs_n(f, nx, j)] = u[hs_n(f, 0, j)];
    v[hs_n(f, nx, j)] = v[hs_n(f, 0, j)];
    for (long k = 1; k <= HS_GHOST; ++k) {
        u[hs_n(f, -k, j)] = u[hs_n(f, nx - k, j)];
        v[hs_n(f, -k, j)] = v[hs_n(f, nx - k, j)];
        u[hs_n(f, nx + k, j)] = u[hs_n(f, k, j)];
        v[hs_n(f, nx + k, j)] = v[hs_n(f, k, j)];
    }
}

static void nodes_images_y_low(const hs_fields *f, double *u, double *v, long i, long ny)
{
    u[hs_n(f, i, 0)] = u[hs_n(f, i, ny)];
    v[hs_n(f, i, 0)] = v[hs_n(f, i, ny)];
    for (long k = 1; k <= HS_GHOST; ++k) {
        u[hs_n(f, i, -k)] = u[hs_n(f, i, ny - k)];
        v[hs_n(f, i, -k)] = v[hs_n(f, i, ny - k)];
    }
}

static void nodes_images_y_high(const hs_fields *f, double *u, double *v, long i, long ny)
{
    for (long k = 1; k <= HS_GHOST; ++k) {
        u[hs_n(f, i, ny + k)] = u[hs_n(f, i, k)];
        v[hs_n(f, i, ny + k)] = v[hs_n(f, i, k)];
    }
}

/* Only the copies across the periodic edges, as hs_halo_nodes makes them
 * (in its order: the rows along x, then the columns along y, corners
 * included); the other edges' nodes are left as they are. */
void hs_exchange_nodes(hs_solver *s, double *u, double *v)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    if (s->par.bc_x == HS_BC_PERIODIC)
        for (long j = 0; j <= ny; ++j)
            nodes_images_x(f, u, v, j);
    if (s->par.bc_bottom == HS_BC_PERIODIC) /* then bc_top is too (config.c) */
        for (long i = -HS_GHOST; i <= nx + HS_GHOST; ++i) {
            nodes_images_y_low(f, u, v, i, ny);
            nodes_images_y_high(f, u, v, i, ny);
        }
}

void hs_halo_nodes(hs_solver *s, double *u, double *v)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    for (long j = 0; j <= ny; ++j) {
        switch (s->par.bc_x) {
        case HS_BC_PERIODIC:
            nodes_images_x(f, u, v, j);
            break;
        case HS_BC_WALL:
            u[hs_n(f, 0, j)] = 0.0;
            u[hs_n(f, nx, j)] = 0.0;
            for (long k = 1; k <= HS_GHOST; ++k) {
                u[hs_n(f, -k, j)] = -u[hs_n(f, k, j)];
                v[hs_n(f, -k, j)] = v[hs_n(f, k, j)];
                u[hs_n(f, nx + k, j)] = -u[hs_n(f, nx - k, j)];
                v[hs_n(f, nx + k, j)] = v[hs_n(f, nx - k, j)];
            }
            break;
        default:
            for (long k = 1; k <= HS_GHOST; ++k) {
                u[hs_n(f, -k, j)] = u[hs_n(f, 0, j)];
                v[hs_n(f, -k, j)] = v[hs_n(f, 0, j)];
                u[hs_n(f, nx + k, j)] = u[hs_n(f, nx, j)];
                v[hs_n(f, nx + k, j)] = v[hs_n(f, nx, j)];
            }
            break;
        }
    }
    for (long i = -HS_GHOST; i <= nx + HS_GHOST; ++i) {
        switch (s->par.bc_bottom) {
        case HS_BC_PERIODIC:
            nodes_images_y_low(f, u, v, i, ny);
            break;
        case HS_BC_WALL:
            v[hs_n(f, i, 0)] = 0.0;
            for (long k = 1; k <= HS_GHOST; ++k) {
                u[hs_n(f, i, -k)] = u[hs_n(f, i, k)];
                v[hs_n(f, i, -k)] = -v[hs_n(f, i, k)];
            }
            break;
        default:
            for (long k = 1; k <= HS_GHOST; ++k) {
                u[hs_n(f, i, -k)] = u[hs_n(f, i, 0)];
                v[hs_n(f, i, -k)] = v[hs_n(f, i, 0)];
            }
            break;
        }
        switch (s->par.bc_top) {
        case HS_BC_PERIODIC:
            nodes_images_y_high(f, u, v, i, ny);
            break;
        case HS_BC_WALL:
            v[hs_n(f, i, ny)] = 0.0;
            for (long k = 1; k <= HS_GHOST; ++k) {
                u[hs_n(f, i, ny + k)] = u[hs_n(f, i, ny - k)];
                v[hs_n(f, i, ny + k)] = -v[hs_n(f, i, ny - k)];
            }
            break;
        default:
            if (hs_windowed(s)) {
                /* the window's top and the quiescent material above it
                 * move with the piston frame's inflow */
                for (long k = 0; k <= HS_GHOST; ++k) {
                    u[hs_n(f, i, ny + k)] = 0.0;
                    v[hs_n(f, i, ny + k)] = -s->par.up;
                }
                break;
            }
            for (long k = 1; k <= HS_GHOST; ++k) {
                u[hs_n(f, i, ny + k)] = u[hs_n(f, i, ny)];
                v[hs_n(f, i, ny + k)] = v[hs_n(f, i, ny)];
            }
            break;
        }
    }
}
