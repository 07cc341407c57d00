/* One scene run for the studies: the solver driven to the shock's arrival
 * at the free surface (or a guard), timed, its final state reduced in
 * memory (histogram, potency), and for single-pore scenes the collapse time
 * of the pore. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/clock.h"
#include "hotspot/solver.h"
#include "hotspot/study.h"

long hs_study_pore(const hs_config *cfg, size_t *count)
{
    long first = -1;
    size_t n = 0;
    for (size_t r = 0; r < cfg->n_regions; ++r)
        if (cfg->regions[r].material == HS_MATERIAL_VOID &&
            cfg->regions[r].shape == HS_SHAPE_CIRCLE) {
            if (first < 0)
                first = (long)r;
            ++n;
        }
    if (count)
        *count = n;
    return first;
}

/* The pore of a single-pore scene: one void circle and no packed pores. */
static const hs_region *single_pore(const hs_config *cfg)
{
    size_t n;
    const long k = hs_study_pore(cfg, &n);
    return n == 1 && hs_config_no_pores(cfg) ? &cfg->regions[k] : NULL;
}

double hs_study_void_below(const hs_solver *s, double y_top)
{
    const hs_fields *f = &s->f;
    const double dx = f->mesh.dx;
    double area = 0.0;
    for (long j = 0; j < (long)f->mesh.ny && ((double)j + 0.5) * dx < y_top; ++j)
        for (long i = 0; i < (long)f->mesh.nx; ++i)
            area += (1.0 - hs_solver_vf(s, i, j)) * dx * dx;
    return area;
}

static hs_status reduce_state(const hs_solver *s, hs_scene_run *out, hs_error *err)
{
    const hs_mesh *m = &s->f.mesh;
    const size_t n = hs_mesh_cells(m);
    static const hs_output_field which[6] = {HS_OUT_TEMPERATURE, HS_OUT_VOID_FRACTION,
                                             HS_OUT_DENSITY,     HS_OUT_SHOCKED,
                                             HS_OUT_HEAT_PLASTIC, HS_OUT_HEAT_VISCOUS};
    double *a[6] = {NULL};
    hs_status st = HS_OK;
    for (int k = 0; k < 6 && st == HS_OK; ++k) {
        a[k] = malloc(n * sizeof *a[k]);
        if (!a[k])
            st = hs_fail(err, HS_ERUN, "study: out of memory");
        else
            hs_solver_output(s, which[k], a[k]);
    }
    out->min_T = INFINITY;
    out->finite = true;
    for (size_t k = 0; st == HS_OK && k < n; ++k) {
        for (int q = 0; q < 6; ++q)
            out->finite = out->finite && isfinite(a[q][k]);
        if (a[1][k] < 1.0 - 1e-6)
            out->min_T = fmin(out->min_T, a[0][k]);
    }
    if (st == HS_OK) {
        const hs_snapshot_view v = {m->nx, m->ny, m->dx, s->par.bc_x == HS_BC_PERIODIC,
                                    a[0],  a[1],  a[2],  a[3], a[4], a[5], 0};
        hs_reduce_options o;
        hs_reduce_options_default(&o);
        hs_metrics met;
        st = hs_histogram_build(&out->hist, &v, o.bin_width, err);
        if (st == HS_OK)
            st = hs_metrics_compute(&met, &v, &out->hist, &o, err);
        if (st == HS_OK) {
            out->potency = met.potency;
            out->excess_potency = met.excess_potency;
            out->bulk_T = met.bulk_T;
        }
    }
    for (int k = 0; k < 6; ++k)
        free(a[k]);
    return st;
}

hs_status hs_study_scene(const hs_config *cfg_in, const hs_variant *v, size_t nx,
                         const double *void0, hs_scene_run *out, hs_error *err)
{
    memset(out, 0, sizeof *out);
    out->variant = *v;
    out->collapse_time = NAN;
    hs_config cfg = *cfg_in;
    cfg.run.remap = v->remap;
    cfg.run.interfaces = v->interfaces;
    cfg.run.strength = v->strength;
    cfg.mesh.cell = cfg.slab.width / (double)nx;
    hs_mesh m;
    hs_status st = hs_mesh_make(&m, cfg.slab.width, cfg.slab.height, cfg.mesh.cell, err);
    if (st != HS_OK)
        return st;
    out->nx = m.nx;
    out->ny = m.ny;
    out->cell = m.dx;
    hs_solver s;
    if ((st = hs_solver_init(&s, &cfg, &m, void0, err)) != HS_OK)
        return st;
    const hs_region *pore = single_pore(&cfg);
    const double window = pore ? pore->cy + 2.0 * pore->r : 0.0;
    const double a0 = pore ? hs_study_void_below(&s, window) : 0.0;
    double t_arrival = NAN;
    const hs_budget b0 = hs_solver_budget(&s);
    const double t0 = hs_now();
    out->ok = true;
    for (;;) {
        hs_error why;
        if (hs_hydro_step(&s, INFINITY, &why) != HS_OK) {
            out->ok = false;
            snprintf(out->failure, sizeof out->failure, "%s", why.msg);
            break;
        }
        const double front = hs_shock_front(&s), top = hs_free_surface(&s);
        if (pore && isnan(out->collapse_time)) {
            if (isnan(t_arrival) && front >= pore->cy - pore->r - cfg.impact.up * s.t)
                t_arrival = s.t;
            if (!isnan(t_arrival) &&
                hs_study_void_below(&s, fmin(window, top - 2.0 * pore->r)) < 0.01 * a0)
                out->collapse_time = s.t - t_arrival;
        }
        if (front >= top - 2.0 * m.dx)
            break;
        if (s.step >= cfg.run.max_steps) {
            out->ok = false;
            snprintf(out->failure, sizeof out->failure, "max_steps reached");
            break;
        }
    }
    out->wall_s = hs_now() - t0;
    out->steps = s.step;
    out->t_end = s.t;
    out->grind_ns = s.step ? 1e9 * out->wall_s / s.cell_steps : 0;
    out->cell_steps = s.cell_steps;
    const hs_budget b1 = hs_solver_budget(&s);
    out->energy_drift = (b1.kinetic + b1.internal) / (b0.kinetic + b0.internal) - 1.0;
    if (out->ok)
        st = reduce_state(&s, out, err);
    hs_solver_free(&s);
    return st;
}

void hs_scene_run_free(hs_scene_run *r)
{
    hs_histogram_free(&r->hist);
}
