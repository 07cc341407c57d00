/* Voxelization: pores -> void area fraction per cell (see voxelize.h).
 *
 * Resolved pores: the OpenVDB level set (src/adapters/levelset.cpp) is built
 * with voxel dx / s; every cell within one cell of a resolved pore's bounding
 * box samples its (s+1)^2 nodes and sums the marching-squares areas of its
 * s^2 sub-squares. Polygon vertices sit on sub-square edges where the linear
 * interpolant of the signed distance vanishes: the area error is O((dx/s)^2).
 * Sub-resolution pores: exact disk-cell intersection areas (circle_area.c).
 * Periodic x: the level set holds image disks; the exact deposit wraps. */
#include "hotspot/voxelize.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/adapters/levelset.h"
#include "hotspot/circle_area.h"

double hs_marching_square_area(const double phi[4])
{
    static const double cx[4] = {0.0, 1.0, 1.0, 0.0}, cy[4] = {0.0, 0.0, 1.0, 1.0};
    int inside = 0;
    for (int k = 0; k < 4; ++k)
        inside += phi[k] < 0.0;
    if (inside == 0)
        return 0.0;
    if (inside == 4)
        return 1.0;
    const bool saddle = inside == 2 && (phi[0] < 0.0) == (phi[2] < 0.0);
    if (saddle && 0.25 * (phi[0] + phi[1] + phi[2] + phi[3]) >= 0.0) {
        /* Two separate corners: two triangles. */
        double area = 0.0;
        for (int k = 0; k < 4; ++k) {
            if (!(phi[k] < 0.0))
                continue;
            const double a = phi[k] / (phi[k] - phi[(k + 1) % 4]);
            const double b = phi[k] / (phi[k] - phi[(k + 3) % 4]);
            area += 0.5 * a * b;
        }
        return area;
    }
    double px[8], py[8];
    int n = 0;
    for (int k = 0; k < 4; ++k) {
        const int q = (k + 1) % 4;
        if (phi[k] < 0.0) {
            px[n] = cx[k];
            py[n] = cy[k];
            ++n;
        }
        if ((phi[k] < 0.0) != (phi[q] < 0.0)) {
            const double t = phi[k] / (phi[k] - phi[q]);
            px[n] = cx[k] + t * (cx[q] - cx[k]);
            py[n] = cy[k] + t * (cy[q] - cy[k]);
            ++n;
        }
    }
    double twice = 0.0;
    for (int k = 0; k < n; ++k) {
        const int q = (k + 1) % n;
        twice += px[k] * py[q] - px[q] * py[k];
    }
    return 0.5 * fabs(twice);
}

static long wrap(long i, long n)
{
    return ((i % n) + n) % n;
}

/* Mark the cells the level-set path must integrate. */
static void mark_cells(const hs_mesh *m, const hs_pore *p, int periodic_x, uint8_t *mark)
{
    const double dx = m->dx;
    const long nx = (long)m->nx, ny = (long)m->ny;
    const long i0 = (long)floor((p->x - p->r) / dx) - 1, i1 = (long)floor((p->x + p->r) / dx) + 1;
    const long j0 = (long)floor((p->y - p->r) / dx) - 1, j1 = (long)floor((p->y + p->r) / dx) + 1;
    for (long j = j0 > 0 ? j0 : 0; j <= j1 && j < ny; ++j)
        for (long i = i0; i <= i1; ++i) {
            const long ii = periodic_x ? wrap(i, nx) : i;
            if (ii >= 0 && ii < nx)
                mark[j * nx + ii] = 1;
        }
}

/* Exact deposit of one small disk, images across x included. */
static void deposit_exact(const hs_mesh *m, const hs_pore *p, int periodic_x, double *vf)
{
    const double dx = m->dx, cell_area = dx * dx, width = (double)m->nx * dx;
    const long nx = (long)m->nx, ny = (long)m->ny;
    const long i0 = (long)floor((p->x - p->r) / dx), i1 = (long)floor((p->x + p->r) / dx);
    const long j0 = (long)floor((p->y - p->r) / dx), j1 = (long)floor((p->y + p->r) / dx);
    for (long j = j0 > 0 ? j0 : 0; j <= j1 && j < ny; ++j)
        for (long i = i0; i <= i1; ++i) {
            long ii = i;
            double shift = 0.0;
            if (periodic_x && i < 0) {
                ii = i + nx;
                shift = width;
            } else if (periodic_x && i >= nx) {
                ii = i - nx;
                shift = -width;
            }
            if (ii < 0 || ii >= nx)
                continue;
            const double a =
                hs_circle_rect_area(p->x + shift, p->y, p->r, (double)ii * dx,
                                    (double)(ii + 1) * dx, (double)j * dx, (double)(j + 1) * dx);
            vf[j * nx + ii] += a / cell_area;
        }
}

hs_status hs_voxelize(const hs_mesh *m, const hs_pore *pores, size_t n, int periodic_x,
                      const hs_voxel_params *vp, double *vf, hs_voxel_stats *st, hs_error *err)
{
    const size_t ncell = hs_mesh_cells(m);
    const double dx = m->dx, width = (double)m->nx * dx;
    const double min_across = vp && vp->min_cells_across > 0 ? vp->min_cells_across : 4.0;
    const int s = vp && vp->supersample > 0 ? vp->supersample : 4;
    if (s > HS_MAX_SUPERSAMPLE)
        return hs_fail(err, HS_EINPUT, "voxelize: supersample %d is above %d", s,
                       HS_MAX_SUPERSAMPLE);
    memset(st, 0, sizeof *st);
    memset(vf, 0, ncell * sizeof *vf);

    size_t n_res = 0;
    for (size_t k = 0; k < n; ++k) {
        const double a = M_PI * pores[k].r * pores[k].r;
        st->area_exact += a;
        if (2.0 * pores[k].r >= min_across * dx) {
            ++n_res;
            st->area_resolved_exact += a;
        }
    }
    st->n_resolved = n_res;
    st->n_subgrid = n - n_res;

    if (n_res > 0) {
        double *xyr = malloc(3 * n_res * sizeof *xyr);
        uint8_t *mark = calloc(ncell, 1);
        if (!xyr || !mark) {
            free(xyr);
            free(mark);
            return hs_fail(err, HS_ERUN, "voxelize: out of memory");
        }
        size_t q = 0;
        for (size_t k = 0; k < n; ++k)
            if (2.0 * pores[k].r >= min_across * dx) {
                xyr[3 * q] = pores[k].x;
                xyr[3 * q + 1] = pores[k].y;
                xyr[3 * q + 2] = pores[k].r;
                ++q;
                mark_cells(m, &pores[k], periodic_x, mark);
            }
        hs_levelset *ls = NULL;
        hs_status status = hs_levelset_build(xyr, n_res, dx / s, width, periodic_x, &ls, err);
        free(xyr);
        if (status == HS_OK && vp && vp->vdb_path)
            status = hs_levelset_write_vdb(ls, vp->vdb_path, err);
        if (status != HS_OK) {
            hs_levelset_free(ls);
            free(mark);
            return hs_wrap(err, "voxelize");
        }
        st->active_voxels = hs_levelset_active_voxels(ls);
        const size_t nodes = (size_t)(s + 1);
        double area = 0.0;
#pragma omp parallel for schedule(dynamic, 16) reduction(+ : area)
        for (size_t j = 0; j < m->ny; ++j) {
            double phi[(HS_MAX_SUPERSAMPLE + 1) * (HS_MAX_SUPERSAMPLE + 1)];
            for (size_t i = 0; i < m->nx; ++i) {
                const size_t c = hs_cell(m, i, j);
                if (!mark[c])
                    continue;
                hs_levelset_sample(ls, (long)(i * (size_t)s), (long)(j * (size_t)s), nodes, nodes,
                                   phi);
                double frac = 0.0;
                for (size_t b = 0; b < (size_t)s; ++b)
                    for (size_t a = 0; a < (size_t)s; ++a) {
                        const double corner[4] = {phi[b * nodes + a], phi[b * nodes + a + 1],
                                                  phi[(b + 1) * nodes + a + 1],
                                                  phi[(b + 1) * nodes + a]};
                        frac += hs_marching_square_area(corner);
                    }
                vf[c] = frac / (double)(s * s);
                area += vf[c] * dx * dx;
            }
        }
        st->area_voxel_resolved = area;
        hs_levelset_free(ls);
        free(mark);
    }

    for (size_t k = 0; k < n; ++k)
        if (2.0 * pores[k].r < min_across * dx)
            deposit_exact(m, &pores[k], periodic_x, vf);

    double total = 0.0;
    for (size_t c = 0; c < ncell; ++c) {
        if (vf[c] > 1.0)
            vf[c] = 1.0;
        total += vf[c];
    }
    st->area_voxel = total * dx * dx;
    return HS_OK;
}
