/* hotspot study stability [CONFIG.ini] [-o DIR] [section.key=value ...]
 * (issue 6): CFL x piston velocity x strength model, then cell and pore
 * size, on one pore; each run stable, stopped by a guard, or silently
 * wrong. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "hotspot/io/outputs.h"
#include "hotspot/io/plot.h"
#include "hotspot/microstructure.h"
#include "hotspot/study.h"


/* ---- stability ------------------------------------------------------------ */

typedef enum { STABLE, GUARD, WRONG } stability_class;
static const char *const CLASS_NAMES[] = {"stable", "guard", "silently-wrong"};

/* stable: reached the shock's arrival with the energy budget within 5%, no
 * negative temperature and finite fields; guard: a guard stopped it;
 * silently wrong: it finished but the budget or the temperature is off. */
static stability_class classify(const hs_scene_run *r)
{
    if (!r->ok)
        return GUARD;
    if (!(fabs(r->energy_drift) <= 0.05) || !(r->min_T >= 0.0) || !r->finite)
        return WRONG;
    return STABLE;
}

static void stability_usage(FILE *out)
{
    fprintf(out,
            "usage: hotspot study stability [CONFIG.ini] [-o DIR] [section.key=value ...]\n"
            "  Sweeps CFL 0.1 ... 1.2 against piston velocity 0.3 ... 3 km/s for each strength\n"
            "  model, then cell size and pore size at the configured CFL, on one pore. Each\n"
            "  run is stable, stopped by a guard (its message kept) or silently wrong (energy\n"
            "  budget off by more than 5%%, or a negative temperature). DIR/stability.csv and\n"
            "  DIR/stability.png (DIR: stability). Default scene examples/stability-pore.ini.\n");
}

int hs_study_stability_cmd(int argc, char **argv)
{
    hs_error err = {HS_OK, ""};
    const char *config, *dir;
    hs_config cfg;
    const int code = hs_cli_scene(argc, argv, "study stability", stability_usage,
                                  HOTSPOT_DATADIR "/examples/stability-pore.ini", "stability", &cfg,
                                  &config, &dir);
    if (code >= 0)
        return code;
    hs_status st = HS_OK;
    size_t n_pores;
    const long pore_k = hs_study_pore(&cfg, &n_pores);
    if (n_pores != 1 || !hs_config_no_pores(&cfg)) {
        hs_fail(&err, HS_EINPUT, "%s: study stability needs one [region.*] void circle and "
                                 "[pores] distribution = none", config);
        return hs_cli_fail("study stability", &err);
    }
    static const double cfls[] = {0.1, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2};
    static const double ups[] = {300.0, 600.0, 1000.0, 2000.0, 3000.0};
    static const char *const models[] = {"none", "hydro", "sgl"};
    const double cell0 = cfg.mesh.cell, r0 = cfg.regions[pore_k].r;
    const size_t nx0 = (size_t)llround(cfg.slab.width / cell0);
    typedef struct {
        double cfl, up, cell, d;
        int model;
        hs_scene_run run;
        stability_class cls;
    } job;
    enum { MAX_JOBS = 7 * 5 * 3 + 3 * 5 * 3 * 2 };
    job *jobs = calloc(MAX_JOBS, sizeof *jobs);
    if (!jobs)
        return hs_cli_fail("study stability", &(hs_error){HS_ERUN, "out of memory"});
    size_t n = 0;
    for (int m = 0; m < 3; ++m)
        for (size_t u = 0; u < 5; ++u)
            for (size_t c = 0; c < 7; ++c)
                jobs[n++] = (job){.cfl = cfls[c], .up = ups[u], .cell = cell0, .d = 2.0 * r0, .model = m};
    /* cell size (x1, x1/2) and pore size (x1/2, x2) at the configured CFL */
    for (int m = 0; m < 3; ++m)
        for (size_t u = 0; u < 5; ++u) {
            jobs[n++] = (job){.cfl = cfg.run.cfl, .up = ups[u], .cell = 0.5 * cell0, .d = 2.0 * r0, .model = m};
            jobs[n++] = (job){.cfl = cfg.run.cfl, .up = ups[u], .cell = cell0, .d = r0, .model = m};
            jobs[n++] = (job){.cfl = cfg.run.cfl, .up = ups[u], .cell = cell0, .d = 4.0 * r0, .model = m};
        }
    printf("hotspot study stability: %s, %zu runs\n", config, n);
    size_t counts[3] = {0, 0, 0};
    const hs_cli_progress bar = hs_cli_progress_start("study stability", n);
    for (size_t k = 0; k < n && st == HS_OK; ++k) {
        hs_cli_progress_step(&bar, k);
        job *jb = &jobs[k];
        hs_config c = cfg;
        c.run.cfl = jb->cfl; /* the sweep goes past the accepted range on purpose */
        c.impact.up = jb->up;
        c.regions[pore_k].r = 0.5 * jb->d;
        const hs_variant v = {"", cfg.run.remap, cfg.run.interfaces, jb->model};
        const size_t nx = (size_t)llround((double)nx0 * cell0 / jb->cell);
        st = hs_study_scene(&c, &v, nx, NULL, &jb->run, &err);
        if (st != HS_OK)
            break;
        jb->cls = classify(&jb->run);
        ++counts[jb->cls];
    }
    hs_cli_progress_end(&bar);
    if (st == HS_OK && mkdir(dir, 0777) != 0 && errno != EEXIST)
        st = hs_fail(&err, HS_ERUN, "%s: cannot create folder: %s", dir, strerror(errno));
    if (st == HS_OK) {
        hs_outputs o;
        hs_outputs_init(&o);
        char p[2][HS_PATH_MAX];
        snprintf(p[0], sizeof p[0], "%s/stability.csv", dir);
        snprintf(p[1], sizeof p[1], "%s/stability.png", dir);
        const char *tmp0 = hs_outputs_add(&o, p[0]), *tmp1 = hs_outputs_add(&o, p[1]);
        FILE *csv = fopen(tmp0, "w");
        if (!csv)
            st = hs_fail(&err, HS_ERUN, "%s: cannot write: %s", p[0], strerror(errno));
        if (st == HS_OK) {
            fprintf(csv, "strength,cfl,up_m_s,cell_m,pore_d_m,class,steps,energy_drift,min_T_K,"
                         "message\n");
            for (size_t k = 0; k < n; ++k) {
                const job *jb = &jobs[k];
                char msg[300];
                snprintf(msg, sizeof msg, "%s", jb->run.failure);
                for (char *q = msg; *q; ++q)
                    if (*q == ',' || *q == '"')
                        *q = ';';
                fprintf(csv, "%s,%.3g,%.0f,%.6g,%.6g,%s,%ld,%.4g,%.6g,%s\n", models[jb->model],
                        jb->cfl, jb->up, jb->cell, jb->d, CLASS_NAMES[jb->cls], jb->run.steps,
                        jb->run.energy_drift, jb->run.ok ? jb->run.min_T : NAN, msg);
            }
            if (fclose(csv) != 0)
                st = hs_fail(&err, HS_ERUN, "%s: write failed", p[0]);
        }
        /* the map: CFL against Up (km/s, log axis), each model nudged in Up
         * (5% apart), marker by class, the legend beside it */
        double x[3][3][35], y[3][3][35];
        size_t cnt[3][3] = {{0}};
        for (size_t k = 0; k < 105; ++k) {
            const job *jb = &jobs[k];
            size_t *c = &cnt[jb->model][jb->cls];
            x[jb->model][jb->cls][*c] = jb->cfl;
            y[jb->model][jb->cls][*c] = 1e-3 * jb->up * (1.0 + 0.05 * (jb->model - 1));
            ++*c;
        }
        hs_plot_series s[9];
        char labels[9][64];
        static const int colours[] = {HS_PLOT_BLACK, HS_PLOT_RED, HS_PLOT_BLUE};
        static const int markers[] = {4, 5, 6};
        size_t ns = 0;
        for (int m = 0; m < 3; ++m)
            for (int cl = 0; cl < 3; ++cl)
                if (cnt[m][cl] > 0) {
                    snprintf(labels[ns], sizeof labels[ns], "%s %s", models[m], CLASS_NAMES[cl]);
                    s[ns] = (hs_plot_series){cnt[m][cl], x[m][cl], y[m][cl], colours[m], 1,
                                             labels[ns], markers[cl]};
                    ++ns;
                }
        const hs_plot_axes axes = {"CFL number", "piston velocity (km/s; models side by side)",
                                   "stability map (o stable, x guard, square silently wrong)", 0,
                                   1, 1};
        if (st == HS_OK)
            st = hs_plot_lines(tmp1, &axes, s, ns, &err);
        if (st == HS_OK)
            st = hs_outputs_commit(&o, &err);
        else
            hs_outputs_abort(&o);
    }
    if (st == HS_OK) {
        printf("%zu stable, %zu stopped by a guard, %zu silently wrong\n", counts[STABLE],
               counts[GUARD], counts[WRONG]);
        printf("largest stable CFL at every velocity, per model:\n");
        for (int m = 0; m < 3; ++m) {
            printf("  %-6s", models[m]);
            for (size_t u = 0; u < 5; ++u) {
                double best = 0.0;
                for (size_t c = 0; c < 7; ++c) {
                    const job *jb = &jobs[(size_t)m * 35 + u * 7 + c];
                    if (jb->cls != STABLE)
                        break;
                    best = jb->cfl;
                }
                printf("  %.1f km/s: %.1f", 1e-3 * ups[u], best);
            }
            printf("\n");
        }
        for (size_t k = 0; k < n; ++k)
            if (jobs[k].cls == GUARD && k < 105 && jobs[k].cfl <= cfg.run.cfl)
                printf("  note: guard at CFL %.1f, %s, %.0f m/s: %s\n", jobs[k].cfl,
                       models[jobs[k].model], jobs[k].up, jobs[k].run.failure);
        printf("wrote %s/stability.csv, %s/stability.png\n", dir, dir);
    }
    for (size_t k = 0; k < n; ++k)
        hs_scene_run_free(&jobs[k].run);
    free(jobs);
    return st == HS_OK ? 0 : hs_cli_fail("study stability", &err);
}

