/* Voxelization accuracy (DESIGN §7): one circle's area error converges at
 * second order; a pore over OpenVDB's default largest radius keeps its
 * area; the total void of pores >= 4 cells across is within 0.5% of
 * sum pi r^2; a pore across the periodic edge is split correctly; pores
 * under the resolution are deposited exactly. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "hotspot/circle_area.h"
#include "hotspot/voxelize.h"

static double voxel_area(double d_cells, double ox, double oy, hs_voxel_stats *st)
{
    const double dx = 1e-8;
    const size_t n = (size_t)ceil(d_cells) + 8;
    hs_mesh m = {n, n, dx, {0, 0}};
    hs_pore p = {(0.5 * (double)n + ox) * dx, (0.5 * (double)n + oy) * dx, 0.5 * d_cells * dx};
    double *vf = calloc(n * n, sizeof *vf);
    hs_error err;
    hs_voxel_params vp = {4.0, 4, NULL};
    hs_status s = hs_voxelize(&m, &p, 1, 0, &vp, vf, st, &err);
    CHECK_OK(s, err);
    free(vf);
    return st->area_voxel / (M_PI * p.r * p.r) - 1.0;
}

int main(void)
{
    const double sq_in[4] = {-1, -1, -1, -1}, sq_out[4] = {1, 1, 1, 1};
    const double half[4] = {-1, 1, 1, -1};
    CHECK_NEAR(hs_marching_square_area(sq_in), 1.0, 0.0);
    CHECK_NEAR(hs_marching_square_area(sq_out), 0.0, 0.0);
    CHECK_NEAR(hs_marching_square_area(half), 0.5, 1e-15);
    const double corner[4] = {-1, 1, 3, 1};
    CHECK_NEAR(hs_marching_square_area(corner), 0.125, 1e-15);

    /* Second-order convergence of one circle, averaged over offsets. */
    const double offsets[4][2] = {{0.13, 0.37}, {0.41, 0.07}, {0.29, 0.83}, {0.71, 0.55}};
    double err_prev = 0.0;
    hs_voxel_stats st;
    for (int level = 0; level < 4; ++level) {
        const double d = 4.0 * pow(2.0, level);
        double e = 0.0;
        for (int k = 0; k < 4; ++k)
            e += fabs(voxel_area(d, offsets[k][0], offsets[k][1], &st)) / 4.0;
        printf("d = %4.0f cells: mean |area error| = %.3e\n", d, e);
        CHECK(st.n_resolved == 1 && st.n_subgrid == 0, "the circle took the level-set path");
        if (level == 0)
            CHECK(e < 5e-3, "4-cell pore area error %.3e over 0.5%%", e);
        if (level > 0) {
            const double order = log2(err_prev / e);
            printf("  observed order %.2f\n", order);
            CHECK(order > 1.7, "observed order %.2f, expected about 2", order);
        }
        err_prev = e;
    }

    /* Pores over 100 voxels in radius (60 and 128 cells across at 4
     * voxels a cell), which OpenVDB's rasterizer skips unless told: each
     * keeps its area. */
    for (int k = 0; k < 2; ++k) {
        const double d = k == 0 ? 60.0 : 128.0;
        const double e = voxel_area(d, offsets[k][0], offsets[k][1], &st);
        printf("d = %4.0f cells: area error = %.3e\n", d, e);
        CHECK(st.n_resolved == 1 && fabs(e) < 1e-4, "a %.0f-cell pore's area error %.3e", d, e);
    }

    /* Many resolved pores (4 to 40 cells across) and a periodic straddler. */
    {
        const double dx = 2e-8;
        hs_mesh m = {200, 150, dx, {0, 0}};
        hs_pore pores[] = {
            {1.0 * dx, 40.3 * dx, 6.2 * dx},    /* across x = 0 */
            {199.5 * dx, 100.1 * dx, 3.1 * dx}, /* across x = width */
            {60.7 * dx, 70.2 * dx, 20.0 * dx},  {120.2 * dx, 30.9 * dx, 2.0 * dx},
            {150.3 * dx, 110.6 * dx, 9.4 * dx}, {100.0 * dx, 120.0 * dx, 2.6 * dx},
        };
        const size_t n = sizeof pores / sizeof pores[0];
        double *vf = calloc(200 * 150, sizeof *vf);
        hs_error err;
        hs_voxel_params vp = {4.0, 4, NULL};
        CHECK_OK(hs_voxelize(&m, pores, n, 1, &vp, vf, &st, &err), err);
        CHECK(st.n_resolved == n, "all %zu pores resolved (got %zu)", n, st.n_resolved);
        const double rel = st.area_voxel / st.area_exact - 1.0;
        printf("resolved set: total void error %.3e\n", rel);
        CHECK(fabs(rel) < 5e-3, "total void area error %.3e over 0.5%%", rel);
        /* Straddlers: void on both sides of the edge, each cell near exact. */
        double worst = 0.0;
        for (size_t j = 0; j < m.ny; ++j)
            for (size_t i = 0; i < m.nx; ++i) {
                double exact = 0.0;
                for (int sh = -1; sh <= 1; ++sh)
                    for (size_t k = 0; k < n; ++k)
                        exact +=
                            hs_circle_rect_area(pores[k].x + sh * 200 * dx, pores[k].y, pores[k].r,
                                                i * dx, (i + 1) * dx, j * dx, (j + 1) * dx) /
                            (dx * dx);
                if ((j > 30 && j < 50) || (j > 95 && j < 105))
                    worst = fmax(worst, fabs(vf[hs_cell(&m, i, j)] - exact));
            }
        CHECK(worst < 0.03, "worst cell fraction error near the periodic edge %.3g", worst);
        CHECK(vf[hs_cell(&m, 0, 40)] > 0.99 && vf[hs_cell(&m, 199, 40)] > 0.99,
              "straddler fills both edge cells: %g %g", vf[hs_cell(&m, 0, 40)],
              vf[hs_cell(&m, 199, 40)]);
        free(vf);
    }

    /* Sub-resolution pores: exact total, also across the periodic edge. */
    {
        const double dx = 2e-8;
        hs_mesh m = {50, 50, dx, {0, 0}};
        hs_pore pores[] = {{0.2 * dx, 10.5 * dx, 0.7 * dx},
                           {25.3 * dx, 25.8 * dx, 1.9 * dx},
                           {49.9 * dx, 40.1 * dx, 0.3 * dx}};
        double *vf = calloc(50 * 50, sizeof *vf);
        hs_error err;
        CHECK_OK(hs_voxelize(&m, pores, 3, 1, NULL, vf, &st, &err), err);
        CHECK(st.n_subgrid == 3, "3 sub-resolution pores (got %zu)", st.n_subgrid);
        CHECK_NEAR(st.area_voxel, st.area_exact, 1e-12 * st.area_exact);
        CHECK(vf[hs_cell(&m, 49, 10)] > 0.0 && vf[hs_cell(&m, 0, 40)] > 0.0,
              "small pores wrap across x");
        free(vf);
    }
    return check_report("voxelize");
}
