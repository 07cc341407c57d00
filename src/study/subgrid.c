/* One entry of the sub-grid table (include/hotspot/subgrid.h): a resolved
 * collapse and the hot spot it leaves.
 *
 * The box (hs_subgrid_column): an x-periodic column as wide as the slab's
 * porosity phi needs for one pore (W = d sqrt(pi / (4 phi))), holding
 * HS_SUBGRID_STACK pores of diameter d, `cells` cells across, W apart (so
 * the column has the slab's porosity), the first one box width above the
 * piston wall, alternately a quarter and three quarters across. The hot
 * spot read is the last pore but one's: like a pore inside the slab, it
 * meets a shock that has crossed pores and is released by them, and it
 * has a neighbour above. (A single pore one box width above the wall was
 * read in a state the wall's reflection of its own release had reached,
 * and its unit cell held less heat than a slab's: src/reduce/README.md.)
 * The box is tall enough for the shock to run 60 d past the last pore
 * before it reaches the free surface. After the shock the material is at
 * rest, its rows compressed by 1 - up/Us (the Hugoniot of the solid): the
 * read pore's unit cell is the band of rows that was W tall around it.
 *
 * The hot spot is read HS_SUBGRID_READ_AFTER collapse durations after the
 * pore closed, t_close + 3 (t_close - t_arrival): a pore in the slab is
 * read long after it closed (up to the whole transit, 7 ns against tens
 * of ps), and a hydro hot spot's heat settles by then (d = 70 nm at
 * 0.6 km/s: 328, 435, 421, 434 K per unit pore area read 1, 3, 6 and 10
 * durations after; sgl keeps rising, 534, 583, 623, 693, from plastic work
 * that goes on). In
 * the unit cell the local bulk is the median temperature of the material
 * farther than d from the pore's centre (the slab's model takes the median
 * of the cells around a neighbourhood alike); the hot spot is every counted
 * cell at least
 * HS_SUBGRID_DT_MIN above it, stored as HS_SUBGRID_SLICES equal-area
 * slices of its excess temperature; the local pressure is the mean over
 * the unit cell's other counted cells. */
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/clock.h"
#include "hotspot/solver.h"
#include "hotspot/subgrid.h"

static const char *model_name(int model)
{
    return model == HS_STRENGTH_NONE ? "none" : model == HS_STRENGTH_HYDRO ? "hydro" : "sgl";
}

/* Void area of rows [j0, j1). */
static double void_rows(const hs_solver *s, long j0, long j1)
{
    const double dx = s->f.mesh.dx;
    double a = 0.0;
    for (long j = j0; j < j1; ++j)
        for (long i = 0; i < (long)s->f.mesh.nx; ++i)
            a += (1.0 - hs_solver_vf(s, i, j)) * dx * dx; /* vf: material fraction */
    return a;
}

/* Equal-area slices of the hot cells' excess temperatures (sorted
 * ascending, areas a): the mean excess of each slice, cells split between
 * slices by area. */
static void slices(const double *dT, const double *a, size_t n, double total, double *out)
{
    const double per = total / HS_SUBGRID_SLICES;
    size_t k = 0;
    double left = n ? a[0] : 0.0; /* area of cell k not yet given to a slice */
    for (int q = 0; q < HS_SUBGRID_SLICES; ++q) {
        double need = per, sum = 0.0;
        while (need > 0.0 && k < n) {
            const double take = fmin(need, left);
            sum += take * dT[k];
            need -= take;
            left -= take;
            if (left <= 0.0 && ++k < n)
                left = a[k];
        }
        /* rounding can leave the last slice a hair short: its mean stands */
        out[q] = sum / (per - need);
    }
}

static hs_status read_hot_spot(const hs_solver *s, long j0, long j1, double d, double xc, double yc,
                               hs_subgrid_entry *e, hs_error *err)
{
    const hs_mesh *m = &s->f.mesh;
    const size_t nx = m->nx, rows = (size_t)(j1 - j0), n = nx * rows, all = hs_mesh_cells(m);
    static const hs_output_field which[5] = {HS_OUT_TEMPERATURE, HS_OUT_VOID_FRACTION,
                                             HS_OUT_DENSITY, HS_OUT_SHOCKED, HS_OUT_PRESSURE};
    double *f = malloc(5 * all * sizeof *f), *dT = malloc(2 * n * sizeof *dT);
    if (!f || !dT) {
        free(f);
        free(dT);
        return hs_fail(err, HS_ERUN, "study subgrid: out of memory for %zu cells", all);
    }
    for (int k = 0; k < 5; ++k)
        hs_solver_output(s, which[k], f + (size_t)k * all);
    const size_t off = (size_t)j0 * nx;
    const double *T = f + off, *vf = f + all + off, *p = f + 4 * all + off;
    const double *rho = f + 2 * all + off, *sh = f + 3 * all + off;
    const hs_snapshot_view v = {nx, rows, m->dx, true, T, vf, rho, sh, NULL, NULL, 0};
    /* the local bulk: the median of the unit cell's material farther than
     * d from the pore's centre (as the slab's model takes the median of the
     * cells around a neighbourhood) */
    size_t nb = 0;
    const double cy = yc - (double)j0 * m->dx, width = (double)nx * m->dx;
    for (size_t k = 0; k < n; ++k) {
        double x = ((double)(k % nx) + 0.5) * m->dx - xc; /* x-periodic */
        x = x > 0.5 * width ? x - width : x < -0.5 * width ? x + width : x;
        const double y = ((double)(k / nx) + 0.5) * m->dx - cy;
        if (hs_cell_counts(&v, k) && x * x + y * y > d * d)
            dT[nb++] = T[k];
    }
    hs_status st = HS_OK;
    if (nb == 0)
        st = hs_fail(err, HS_ERUN, "study subgrid: the pore's unit cell is not shocked");
    else {
        gsl_sort(dT, 1, nb);
        e->bulk_T = gsl_stats_median_from_sorted_data(dT, 1, nb);
    }
    if (st == HS_OK) {
        double *a = dT + n, hot = 0.0, p_sum = 0.0, p_area = 0.0;
        size_t nh = 0;
        const double dx2 = m->dx * m->dx;
        for (size_t k = 0; k < n; ++k) {
            if (!hs_cell_counts(&v, k))
                continue;
            const double area = (1.0 - vf[k]) * dx2, x = T[k] - e->bulk_T;
            if (x >= HS_SUBGRID_DT_MIN) {
                dT[nh] = x;
                a[nh++] = area;
                hot += area;
            } else {
                p_sum += area * p[k];
                p_area += area;
            }
        }
        gsl_sort2(dT, 1, a, 1, nh);
        e->pressure = p_area > 0.0 ? p_sum / p_area : NAN;
        e->area_ratio = hot / (0.25 * M_PI * d * d);
        if (nh)
            slices(dT, a, nh, hot, e->dT);
        else
            for (int q = 0; q < HS_SUBGRID_SLICES; ++q)
                e->dT[q] = 0.0;
    }
    free(f);
    free(dT);
    return st;
}

_Static_assert(HS_SUBGRID_READ >= 0 && (int)HS_SUBGRID_STACK <= (int)HS_MAX_REGIONS,
               "a table run's column must fit the configuration's regions");

hs_status hs_subgrid_column(const hs_config *cfg_in, int model, double d, double up, double cells,
                            hs_config *out, hs_error *err)
{
    const double phi = cfg_in->pores.porosity;
    if (!(phi > 0.0 && phi < 0.5) || !(d > 0.0) || !(up > 0.0) || !(cells >= 4.0))
        return hs_fail(err, HS_EINPUT,
                       "study subgrid: porosity %g (accepted 0 < phi < 0.5), diameter %g m, "
                       "velocity %g m/s, %g cells across (accepted >= 4)",
                       phi, d, up, cells);
    const double dx = d / cells;
    const long nx = lround(d * sqrt(M_PI / (4.0 * phi)) / dx);
    /* the column: HS_SUBGRID_STACK pores W apart, the first one box width
     * above the wall, alternately at a quarter and three quarters of the
     * box where they fit there (W >= 2 d + 4 dx: porosity under 0.16 at 20
     * cells across), else on its axis; HS_SUBGRID_READ is read */
    const double W = (double)nx * dx, y_first = W + 0.5 * d;
    const bool stagger = W >= 2.0 * d + 4.0 * dx;
    const long ny = lround(ceil((y_first + (double)(HS_SUBGRID_STACK - 1) * W + 60.0 * d) / dx));
    hs_config cfg = *cfg_in;
    cfg.slab.width = W;
    cfg.slab.height = (double)ny * dx;
    cfg.slab.bc_x = HS_BC_PERIODIC;
    cfg.slab.bc_bottom = HS_BC_WALL;
    cfg.slab.bc_top = HS_BC_VOID;
    snprintf(cfg.pores.distribution, sizeof cfg.pores.distribution, "none");
    cfg.pores.list[0] = '\0';
    cfg.mesh.cell = dx;
    cfg.run.strength = model;
    cfg.impact.up = up;
    cfg.n_regions = HS_SUBGRID_STACK;
    cfg.regions[0] = (hs_region){.name = "pore",
                                 .shape = HS_SHAPE_CIRCLE,
                                 .x0 = NAN,
                                 .x1 = NAN,
                                 .y0 = NAN,
                                 .y1 = NAN,
                                 .cx = stagger ? 0.25 * W : 0.5 * W,
                                 .cy = y_first,
                                 .r = 0.5 * d,
                                 .material = HS_MATERIAL_VOID,
                                 .density = NAN,
                                 .pressure = NAN,
                                 .temperature = NAN,
                                 .velocity_x = NAN,
                                 .velocity_y = NAN,
                                 .velocity_r = NAN};
    for (int k = 1; k < HS_SUBGRID_STACK; ++k) {
        cfg.regions[k] = cfg.regions[0];
        cfg.regions[k].cx = stagger ? (k % 2 ? 0.75 : 0.25) * W : 0.5 * W;
        cfg.regions[k].cy = y_first + (double)k * W;
    }
    *out = cfg;
    return HS_OK;
}

hs_status hs_subgrid_entry_run(const hs_config *cfg_in, int model, double d, double up,
                               double cells, hs_subgrid_entry *e, hs_error *err)
{
    *e = (hs_subgrid_entry){.model = model,
                            .d = d,
                            .up = up,
                            .pressure = NAN,
                            .bulk_T = NAN,
                            .t_arrival = NAN,
                            .t_close = NAN,
                            .t_read = NAN};
    hs_config cfg;
    hs_status st = hs_subgrid_column(cfg_in, model, d, up, cells, &cfg, err);
    if (st != HS_OK)
        return st;
    const double dx = cfg.mesh.cell, W = cfg.slab.width, yc = cfg.regions[HS_SUBGRID_READ].cy;
    hs_mesh m;
    st = hs_mesh_make(&m, cfg.slab.width, cfg.slab.height, dx, err);
    if (st != HS_OK)
        return st;
    hs_solver s;
    if ((st = hs_solver_init(&s, &cfg, &m, NULL, err)) != HS_OK)
        return st;
    const double t0 = hs_now();
    const double us = hs_eos_hugoniot(&s.eos, up, 0.0).us, tau = d / us;
    /* the unit cell once shocked: rows that were [yc - W/2, yc + W/2) */
    const double squeeze = 1.0 - up / us;
    const long j0 = lround((yc - 0.5 * W) * squeeze / dx),
               j1 = lround((yc + 0.5 * W) * squeeze / dx);
    const double a0 = 0.25 * M_PI * d * d;
    for (;;) {
        if ((st = hs_hydro_step(&s, INFINITY, err)) != HS_OK)
            break;
        const double front = hs_shock_front(&s), top = hs_free_surface(&s);
        if (isnan(e->t_arrival) && front >= yc - 0.5 * d - up * s.t)
            e->t_arrival = s.t;
        if (!isnan(e->t_arrival) && isnan(e->t_close) && void_rows(&s, j0, j1) < 0.01 * a0) {
            e->t_close = s.t;
            e->closed = true;
            e->t_read = s.t + HS_SUBGRID_READ_AFTER * (s.t - e->t_arrival);
        }
        if (!isnan(e->t_arrival) && isnan(e->t_close) && s.t - e->t_arrival >= 10.0 * tau)
            e->t_read = s.t;
        if (!isnan(e->t_read) && s.t >= e->t_read) {
            e->t_read = s.t;
            break;
        }
        if (front >= top - 2.0 * dx) {
            st = hs_fail(err, HS_ERUN,
                         "the shock reached the free surface before the hot spot "
                         "was read (box too short)");
            break;
        }
        if (s.step >= cfg.run.max_steps) {
            st = hs_fail(err, HS_ERUN, "max_steps (%ld) reached", cfg.run.max_steps);
            break;
        }
    }
    if (st == HS_OK)
        st = read_hot_spot(&s, j0, j1, d, cfg.regions[HS_SUBGRID_READ].cx, yc * squeeze, e, err);
    e->steps = s.step;
    e->wall_s = hs_now() - t0;
    hs_solver_free(&s);
    if (st != HS_OK)
        return hs_wrap(err, "study subgrid (%s, d = %.4g nm, up = %g m/s)", model_name(model),
                       1e9 * d, up);
    return HS_OK;
}

hs_status hs_subgrid_table_build(const hs_config *cfg, const double *d, size_t n_d,
                                 const double *up, size_t n_up, const int *models, size_t n_models,
                                 double cells, bool progress, hs_subgrid_table *t, hs_error *err)
{
    memset(t, 0, sizeof *t);
    if (n_d < 1 || n_d > HS_SUBGRID_MAX_D || n_up < 1 || n_up > HS_SUBGRID_MAX_UP || n_models < 1 ||
        n_models > 2)
        return hs_fail(err, HS_EINPUT,
                       "study subgrid: %zu diameters (accepted 1..%d), %zu velocities (1..%d), "
                       "%zu models (1..2)",
                       n_d, HS_SUBGRID_MAX_D, n_up, HS_SUBGRID_MAX_UP, n_models);
    t->n_d = n_d;
    t->n_up = n_up;
    t->n_models = n_models;
    memcpy(t->d, d, n_d * sizeof *d);
    memcpy(t->up, up, n_up * sizeof *up);
    memcpy(t->models, models, n_models * sizeof *models);
    t->porosity = cfg->pores.porosity;
    t->cells = cells;
    t->dT_min = HS_SUBGRID_DT_MIN;
    snprintf(t->version, sizeof t->version, "%s", HOTSPOT_VERSION);
    char *echo = hs_config_echo(cfg);
    if (!echo)
        return hs_fail(err, HS_ERUN, "study subgrid: out of memory");
    hs_subgrid_material_text(echo, t->material, sizeof t->material);
    free(echo);
    t->e = calloc(n_models * n_d * n_up, sizeof *t->e);
    if (!t->e)
        return hs_fail(err, HS_ERUN, "study subgrid: out of memory");
    const double t0 = hs_now();
    size_t done = 0, total = n_models * n_d * n_up;
    for (size_t m = 0; m < n_models; ++m)
        for (size_t i = 0; i < n_d; ++i)
            for (size_t u = 0; u < n_up; ++u) {
                hs_status st = hs_subgrid_entry_run(cfg, models[m], d[i], up[u], cells,
                                                    hs_subgrid_at(t, m, i, u), err);
                if (st != HS_OK) {
                    hs_subgrid_table_free(t);
                    return st;
                }
                ++done;
                if (progress) {
                    const double el = hs_now() - t0;
                    fprintf(
                        stderr,
                        "\rhotspot study subgrid: %zu/%zu collapses, %.0f s, about %.0f s left ",
                        done, total, el, el / (double)done * (double)(total - done));
                    fflush(stderr);
                }
            }
    if (progress)
        fprintf(stderr, "\n");
    return HS_OK;
}
