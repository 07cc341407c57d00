/* The single-pore collapse study (issue 4, test 6): one run per strength
 * model and piston velocity on the same pore, the area of the pore's void
 * (below the free surface, above nothing else: the scene has no other
 * void) sampled every step after the shock reaches the pore. */
#include "hotspot/study.h"

#include <math.h>
#include <stdlib.h>

#include "hotspot/clock.h"
#include "hotspot/solver.h"

static int push(hs_collapse_run *r, size_t *cap, double x, double a)
{
    if (r->n == *cap) {
        *cap = *cap ? 2 * *cap : 1024;
        double *t = realloc(r->t_over_tau, *cap * sizeof *t);
        double *b = t ? realloc(r->area, *cap * sizeof *b) : NULL;
        if (!t || !b) {
            r->t_over_tau = t ? t : r->t_over_tau;
            return -1;
        }
        r->t_over_tau = t;
        r->area = b;
    }
    r->t_over_tau[r->n] = x;
    r->area[r->n++] = a;
    return 0;
}

static void fit(hs_collapse_run *r)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    size_t n = 0;
    r->t_half = NAN;
    for (size_t k = 0; k < r->n; ++k) {
        const double x = r->t_over_tau[k], y = r->area[k];
        if (y >= 0.2 && y <= 0.8) {
            sx += x, sy += y, sxx += x * x, sxy += x * y;
            ++n;
        }
        if (isnan(r->t_half) && k > 0 && r->area[k - 1] >= 0.5 && y < 0.5)
            r->t_half = r->t_over_tau[k - 1] + (r->area[k - 1] - 0.5) / (r->area[k - 1] - y) *
                                                    (x - r->t_over_tau[k - 1]);
    }
    r->slope = n >= 3 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : NAN;
}

hs_status hs_study_collapse(const hs_config *cfg_in, int model, double up, double t_max_over_tau,
                            hs_collapse_run *out, hs_error *err)
{
    *out = (hs_collapse_run){model, up, NAN, NAN, NAN, 0, NULL, NULL, NAN, NAN, false, 0, 0.0};
    const long k = hs_study_pore(cfg_in, NULL);
    const hs_region *pore = k >= 0 ? &cfg_in->regions[k] : NULL;
    if (!pore)
        return hs_fail(err, HS_EINPUT,
                       "study collapse: the scene needs a [region.*] circle of material = void "
                       "(the pore)");
    hs_config cfg = *cfg_in;
    cfg.run.strength = model;
    cfg.impact.up = up;
    hs_mesh m;
    hs_status st = hs_mesh_make(&m, cfg.slab.width, cfg.slab.height, cfg.mesh.cell, err);
    if (st != HS_OK)
        return st;
    hs_solver s;
    if ((st = hs_solver_init(&s, &cfg, &m, NULL, err)) != HS_OK)
        return st;
    const double t_start = hs_now();
    out->diameter = 2.0 * pore->r;
    out->us = hs_eos_hugoniot(&s.eos, up, 0.0).us;
    out->tau = out->diameter / out->us;
    const double window = pore->cy + 2.0 * pore->r;
    const double a0 = hs_study_void_below(&s, window);
    double t_arrival = NAN;
    size_t cap = 0;
    for (;;) {
        if ((st = hs_hydro_step(&s, INFINITY, err)) != HS_OK)
            break;
        /* before the shock the pore rides the material at -up */
        const double wall = pore->cy - pore->r - up * s.t;
        const double front = hs_shock_front(&s), top = hs_free_surface(&s);
        if (isnan(t_arrival) && front >= wall)
            t_arrival = s.t;
        if (!isnan(t_arrival)) {
            const double x = (s.t - t_arrival) / out->tau;
            const double a = hs_study_void_below(&s, fmin(window, top - out->diameter)) / a0;
            if (push(out, &cap, x, a)) {
                st = hs_fail(err, HS_ERUN, "study collapse: out of memory");
                break;
            }
            if (a < 0.01) {
                out->closed = true;
                break;
            }
            if (x >= t_max_over_tau)
                break;
        }
        if (front >= top - 2.0 * m.dx)
            break;
    }
    out->steps = s.step;
    out->wall_s = hs_now() - t_start;
    hs_solver_free(&s);
    if (st != HS_OK) {
        hs_collapse_run_free(out);
        return hs_wrap(err, "study collapse (%s, up = %g m/s)",
                       model == HS_STRENGTH_NONE ? "none" : model == HS_STRENGTH_HYDRO ? "hydro" : "sgl",
                       up);
    }
    fit(out);
    return HS_OK;
}

void hs_collapse_run_free(hs_collapse_run *r)
{
    free(r->t_over_tau);
    free(r->area);
    r->t_over_tau = r->area = NULL;
    r->n = 0;
}
