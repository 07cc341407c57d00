/* The collapse-rate map (the paper's Fig. 4, issue 16): SGL's collapse rate
 * over pore diameter x piston velocity, reported against the shock
 * pressure. Its points come from `hotspot study map` (one process) or from a
 * collapse ensemble that varies [scale] diameter and [impact] up (`hotspot
 * ensemble`, spread over MPI ranks or a Slurm array); the analysis and the
 * outputs here are the same for both. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cjson/cJSON.h>

#include "hotspot/distribution.h"
#include "hotspot/io/outputs.h"
#include "hotspot/io/plot.h"
#include "hotspot/reduce.h"
#include "hotspot/study.h"

void hs_log_spaced(double lo, double hi, size_t n, double *out)
{
    for (size_t i = 0; i < n; ++i)
        out[i] = i == 0       ? lo
                 : i + 1 == n ? hi
                              : exp(log(lo) + (log(hi) - log(lo)) * (double)i / (double)(n - 1));
}

hs_map_point hs_map_point_of(double rho0, double d, double up, double us, double slope,
                             double t_half, bool closed, long steps, double wall)
{
    return (hs_map_point){d,      up,     us,     rho0 * us * up, rho0 * us / (us - up),
                          -slope, t_half, closed, steps,          wall};
}

/* Where the rate along one velocity crosses halfway between its extremes
 * (log-interpolated in diameter); NaN when the rise is not above noise:
 * under 5 times the largest change the convergence pairs measured (the
 * discretisation's own uncertainty in a rate; hs_map_analyse picks it). A rate that is not finite
 * (the pore did not collapse within the run) counts as 0. */
static double transition(const hs_map_point *row, size_t n, double noise)
{
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < n; ++i) {
        const double v = isfinite(row[i].rate) ? row[i].rate : 0.0;
        lo = fmin(lo, v);
        hi = fmax(hi, v);
    }
    if (!(hi - lo > 5.0 * noise))
        return NAN;
    const double half = 0.5 * (lo + hi);
    for (size_t i = 1; i < n; ++i) {
        const double a = isfinite(row[i - 1].rate) ? row[i - 1].rate : 0.0;
        const double b = isfinite(row[i].rate) ? row[i].rate : 0.0;
        if (a < half && b >= half) {
            const double w = (half - a) / (b - a);
            return exp(log(row[i - 1].d) + w * (log(row[i].d) - log(row[i - 1].d)));
        }
    }
    return NAN;
}

void hs_map_analyse(const hs_map *m, hs_map_result *r)
{
    r->worst = 0.0;
    for (size_t q = 0; q < m->n_conv; ++q)
        r->worst = fmax(r->worst, fabs(m->fine[q].rate - m->coarse[q].rate));
    double log_mu = 0.0;
    size_t n_mu = 0;
    for (size_t j = 0; j < m->n_up; ++j) {
        const hs_map_point *row = &m->points[j * m->n_d];
        /* the noise a row's rise is held against: its own pairs' largest
         * change where it has pairs, else the largest of all */
        double own = -1.0;
        for (size_t q = 0; q < m->n_conv; ++q)
            if (m->coarse[q].up == m->up[j])
                own = fmax(own, fabs(m->fine[q].rate - m->coarse[q].rate));
        r->noise[j] = own >= 0.0 ? own : r->worst;
        r->d_t[j] = transition(row, m->n_d, r->noise[j]);
        r->mu[j] = isfinite(r->d_t[j]) ? 0.5 * r->d_t[j] * sqrt(row->rho * row->p) : NAN;
        if (isfinite(r->mu[j])) {
            log_mu += log(r->mu[j]);
            ++n_mu;
        }
    }
    r->mu_fit = n_mu ? exp(log_mu / (double)n_mu) : NAN;
}

static hs_status write_tables(const char *csv, const char *conv, const hs_map *m, hs_error *err)
{
    FILE *f = fopen(csv, "w"), *g = fopen(conv, "w");
    hs_status st = f && g ? HS_OK : hs_fail(err, HS_ERUN, "%s: cannot write", f ? conv : csv);
    if (st == HS_OK) {
        fprintf(f,
                "diameter_m,up_m_s,us_m_s,pressure_Pa,density_kg_m3,cells_across,rate,"
                "t_half_over_tau,closed,steps,Re_mu_1Pas%s\n",
                m->with_wall ? ",wall_s" : "");
        for (size_t q = 0; q < m->n_d * m->n_up; ++q) {
            const hs_map_point *r = &m->points[q];
            fprintf(f, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%ld,%.9g", r->d, r->up, r->us,
                    r->p, r->rho, m->cells, r->rate, r->t_half, r->closed ? 1 : 0, r->steps,
                    0.5 * r->d * sqrt(r->rho * r->p));
            if (m->with_wall)
                fprintf(f, ",%.3f", r->wall);
            fputc('\n', f);
        }
        fprintf(g, "diameter_m,up_m_s,rate_%.0f_cells,rate_%.0f_cells,difference\n",
                m->coarse_cells, m->fine_cells);
        for (size_t q = 0; q < m->n_conv; ++q)
            fprintf(g, "%.9g,%.9g,%.9g,%.9g,%.9g\n", m->coarse[q].d, m->coarse[q].up,
                    m->coarse[q].rate, m->fine[q].rate, m->fine[q].rate - m->coarse[q].rate);
    }
    if (f && fclose(f) != 0 && st == HS_OK)
        st = hs_fail(err, HS_ERUN, "%s: write failed", csv);
    if (g && fclose(g) != 0 && st == HS_OK)
        st = hs_fail(err, HS_ERUN, "%s: write failed", conv);
    return st;
}

static hs_status write_summary(const char *path, const hs_map *m, const hs_map_result *r,
                               hs_error *err)
{
    cJSON *j = cJSON_CreateObject();
    cJSON_AddNumberToObject(j, "cells_across", m->cells);
    cJSON *tr = cJSON_AddArrayToObject(j, "transition");
    for (size_t q = 0; q < m->n_up; ++q) {
        cJSON *e = cJSON_CreateObject();
        cJSON_AddNumberToObject(e, "up_m_s", m->up[q]);
        cJSON_AddNumberToObject(e, "pressure_Pa", m->points[q * m->n_d].p);
        cJSON_AddNumberToObject(e, "convergence_rate_change", r->noise[q]);
        if (isfinite(r->d_t[q])) {
            cJSON_AddNumberToObject(e, "diameter_m", r->d_t[q]);
            cJSON_AddNumberToObject(e, "viscosity_Pa_s", r->mu[q]);
        } else {
            cJSON_AddNullToObject(e, "diameter_m");
            cJSON_AddNullToObject(e, "viscosity_Pa_s");
        }
        cJSON_AddItemToArray(tr, e);
    }
    if (isfinite(r->mu_fit))
        cJSON_AddNumberToObject(j, "viscosity_geometric_mean_Pa_s", r->mu_fit);
    else
        cJSON_AddNullToObject(j, "viscosity_geometric_mean_Pa_s");
    if (m->n_conv) {
        cJSON_AddNumberToObject(j, "convergence_cells_across", m->coarse_cells);
        cJSON_AddNumberToObject(j, "convergence_points", (double)m->n_conv);
        cJSON_AddNumberToObject(j, "convergence_max_rate_difference", r->worst);
    } else /* no pairs: the transition is not screened against discretisation noise */
        cJSON_AddNullToObject(j, "convergence_max_rate_difference");
    const hs_status st = hs_write_json(path, j, err);
    cJSON_Delete(j);
    return st;
}

/* The figure: the map, the Re = 1 lines, the pore-size distribution. */
static hs_status write_figure(const char *path, const hs_map *m, const hs_map_result *r,
                              hs_error *err)
{
    hs_distribution dist;
    char dist_path[HS_PATH_MAX];
    snprintf(dist_path, sizeof dist_path, "%s/distributions/hns-damm.ini", hs_data_dir());
    hs_error derr = {HS_OK, ""};
    const bool dist_ok = hs_dist_load(&dist, dist_path, &derr) == HS_OK;
    enum { BINS = 30 };
    double bin_lo[BINS], bin_hi[BINS], share[BINS];
    const double d0 = m->d[0], d1 = m->d[m->n_d - 1];
    for (int b = 0; b < BINS; ++b) {
        bin_lo[b] = exp(log(d0) + (log(d1) - log(d0)) * b / BINS);
        bin_hi[b] = exp(log(d0) + (log(d1) - log(d0)) * (b + 1) / BINS);
        share[b] = dist_ok ? hs_dist_mass(&dist, bin_lo[b], bin_hi[b]) : 0.0;
    }
    if (dist_ok)
        hs_dist_free(&dist);
    static const double mus[3] = {0.1, 1.0, 10.0};
    static const char *const mu_labels[3] = {"Re = 1, #gm = 0.1 Pa s", "Re = 1, #gm = 1 Pa s",
                                             "Re = 1, #gm = 10 Pa s"};
    double line_d[3 * HS_MAP_MAX_UP], pres[HS_MAP_MAX_UP];
    for (size_t q = 0; q < m->n_up; ++q)
        pres[q] = m->points[q * m->n_d].p;
    for (int l = 0; l < 3; ++l)
        for (size_t q = 0; q < m->n_up;
             ++q) /* Re = a0 sqrt(rho P) / mu = 1: D = 2 mu / sqrt(rho P) */
            line_d[l * m->n_up + q] = 2.0 * mus[l] / sqrt(m->points[q * m->n_d].rho * pres[q]);
    double *rate = malloc(m->n_d * m->n_up * sizeof *rate);
    if (!rate)
        return hs_fail(err, HS_ERUN, "out of memory");
    for (size_t q = 0; q < m->n_d * m->n_up; ++q)
        rate[q] = m->points[q].rate;
    char title[200], dist_label[200];
    snprintf(title, sizeof title,
             "SGL collapse rate, %.0f cells across (o: transition, #gm %.2g Pa s)", m->cells,
             r->mu_fit);
    snprintf(dist_label, sizeof dist_label, "HNS pore sizes (%s)",
             dist_ok ? "distributions/hns-damm.ini" : "not found");
    const hs_plot_rate_map_data md = {m->n_d, m->n_up,    m->d,  pres,   rate,      "-dA/d(t/#gt)",
                                      title,  dist_label, 3,     line_d, mu_labels, BINS,
                                      bin_lo, bin_hi,     share, r->d_t};
    const hs_status st = hs_plot_rate_map(path, &md, err);
    free(rate);
    return st;
}

hs_status hs_map_write(const char *dir, const hs_map *m, const hs_map_result *r, hs_error *err)
{
    if (m->n_up > HS_MAP_MAX_UP || m->n_d > HS_MAP_MAX_D || m->n_d < 2)
        return hs_fail(err, HS_EINPUT,
                       "map: %zu diameters x %zu velocities; accepted 2..%d x 1..%d", m->n_d,
                       m->n_up, HS_MAP_MAX_D, HS_MAP_MAX_UP);
    if (mkdir(dir, 0777) != 0 && errno != EEXIST)
        return hs_fail(err, HS_ERUN, "%s: cannot create folder: %s", dir, strerror(errno));
    hs_outputs o;
    hs_outputs_init(&o);
    char path[4][HS_PATH_MAX];
    const char *names[4] = {"map.csv", "convergence.csv", "map.json", "map.png"};
    const char *tmp[4];
    for (int q = 0; q < 4; ++q) {
        snprintf(path[q], sizeof path[q], "%s/%s", dir, names[q]);
        tmp[q] = hs_outputs_add(&o, path[q]);
    }
    hs_status st = write_tables(tmp[0], tmp[1], m, err);
    if (st == HS_OK)
        st = write_summary(tmp[2], m, r, err);
    if (st == HS_OK)
        st = write_figure(tmp[3], m, r, err);
    if (st == HS_OK)
        st = hs_outputs_commit(&o, err);
    else
        hs_outputs_abort(&o);
    return st;
}

void hs_map_print(FILE *out, const hs_map *m, const hs_map_result *r)
{
    fprintf(out, "transition (rate halfway between its extremes over the diameters):\n");
    for (size_t q = 0; q < m->n_up; ++q)
        fprintf(out, "  Up %5.0f m/s  P %6.3f GPa  D %s%.3g um  mu %.3g Pa s\n", m->up[q],
                1e-9 * m->points[q * m->n_d].p, isfinite(r->d_t[q]) ? "" : "(none) ",
                1e6 * r->d_t[q], r->mu[q]);
    if (m->n_conv)
        fprintf(out,
                "  shock viscosity (geometric mean) %.3g Pa s; convergence %.0f -> %.0f cells "
                "across (%zu points): largest rate change %.4f\n",
                r->mu_fit, m->coarse_cells, m->fine_cells, m->n_conv, r->worst);
    else
        fprintf(out, "  shock viscosity (geometric mean) %.3g Pa s; no convergence pairs\n",
                r->mu_fit);
}
