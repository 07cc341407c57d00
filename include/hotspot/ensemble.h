/* Ensembles (DESIGN §14, issue 16): a plan names a base configuration, the
 * job each member runs and what varies between members (pores.seed values,
 * lists of any key's values, quasi-random samples over ranges); members are
 * the product. Each member is one child process of this program (the job's
 * own command, so a member's outputs are what that command writes), in its
 * own folder DIR/members/NNNNN/, made under a temporary name and renamed
 * when complete; the aggregate reads only those folders. */
#ifndef HOTSPOT_ENSEMBLE_H
#define HOTSPOT_ENSEMBLE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "hotspot/config.h"
#include "hotspot/error.h"
#include "hotspot/study.h"

typedef enum { HS_JOB_SLAB, HS_JOB_RUN, HS_JOB_COLLAPSE } hs_job;

enum { HS_ENSEMBLE_MAX_KEYS = 16, HS_ENSEMBLE_MAX_VALUES = 64, HS_ENSEMBLE_MAX_SEEDS = 4096 };

/* One varied key: a list ([vary]) or a range ([range], for the sample). */
typedef struct {
    char key[96];  /* section.name */
    int line;      /* in the plan */
    bool is_range; /* [range] LO..HI, else [vary] values */
    size_t n;      /* values of a list */
    char values[HS_ENSEMBLE_MAX_VALUES][64];
    double lo, hi; /* a range's ends, in the unit as written */
    char unit[32]; /* a range's unit as written, "" for none */
} hs_plan_key;

typedef struct {
    char path[HS_PATH_MAX];    /* the plan file */
    char base[HS_PATH_MAX];    /* its base configuration, resolved; "" for the built-in */
    int job;                   /* hs_job */
    char subgrid[HS_PATH_MAX]; /* slab only: "", "off" or a table's path */
    char models[64];           /* collapse only: --models, "" for the study's default */
    long threads;              /* per member; 0: the rank's share of its node */
    size_t n_seeds;            /* 0: the base's own seed */
    long *seeds;               /* malloc'd */
    size_t n_sample;           /* quasi-random points, 0 for none */
    double *sample;            /* n_sample x (number of ranges), in [0, 1); malloc'd */
    size_t n_keys;
    hs_plan_key keys[HS_ENSEMBLE_MAX_KEYS];
    size_t n_points;  /* varied points (lists' product x sample) */
    size_t n_members; /* n_points x max(1, n_seeds) */
} hs_plan;

/* Read and check a plan: every key and value is applied to the base
 * configuration once, so an unknown key, an empty range or a value of the
 * wrong unit is a one-line error (plan file, line, key) before anything
 * runs. */
hs_status hs_plan_read(const char *path, hs_plan *p, hs_error *err);
void hs_plan_free(hs_plan *p);
/* Print the [ensemble] keys (for --help). */
void hs_plan_describe(FILE *out);
const char *hs_job_name(int job);

/* Member m's varied values as "section.key=value" overrides (pores.seed
 * last), into out[k] (each HS_TEXT_MAX); returns how many. */
size_t hs_plan_member_overrides(const hs_plan *p, size_t m, char out[][HS_TEXT_MAX]);
/* Member m's resolved configuration (base, then its overrides). */
hs_status hs_plan_member_config(const hs_plan *p, size_t m, hs_config *cfg, hs_error *err);
/* The member's point (what varies except the seed) and seed index. */
size_t hs_plan_member_point(const hs_plan *p, size_t m);

/* FNV-1a 64 of a resolved configuration's text, the lines that do not
 * change an answer ([run] threads, checkpoint, memory_limit) left out. */
uint64_t hs_config_text_hash(const char *text);

/* Where an ensemble lives. */
typedef struct {
    char dir[HS_PATH_MAX];
    char exe[HS_PATH_MAX]; /* this program, for the members' processes */
} hs_ensemble;

/* Write DIR/plan.json (what the aggregate needs besides the members) and
 * create DIR/members/; refuse (HS_EINPUT) a member folder present with
 * another configuration's hash. *todo gets the members still to run, in
 * order, and *n_todo their count (malloc'd). */
hs_status hs_ensemble_prepare(const hs_ensemble *e, const hs_plan *p, size_t **todo, size_t *n_todo,
                              hs_error *err);

typedef enum { HS_MEMBER_OK, HS_MEMBER_FAILED, HS_MEMBER_INTERRUPTED } hs_member_outcome;

/* A member's process, started by hs_member_start, ended by
 * hs_member_finish once it has exited. */
typedef struct {
    size_t index;
    int pid;
    int lock; /* DIR/members/NNNNN.lock, held until the folder has its final name */
    double t0;
    char tmp[HS_PATH_MAX], final[HS_PATH_MAX];
    char hash[20];
} hs_member_proc;

/* Start member m with threads threads (its folder under a temporary name,
 * its resolved configuration, its job's process; a partial folder of the
 * same configuration is resumed). */
hs_status hs_member_start(const hs_ensemble *e, const hs_plan *p, size_t m, long threads,
                          hs_member_proc *mp, hs_error *err);
/* Record the exited process's outcome (status from waitpid): its metrics,
 * or its error when it failed, into member.json, and rename the folder
 * into place. A member stopped by a signal or with a checkpoint is left
 * under its temporary name for a rerun to resume. */
hs_status hs_member_finish(const hs_ensemble *e, const hs_plan *p, hs_member_proc *mp,
                           int wait_status, hs_member_outcome *outcome, hs_error *err);
/* Start and wait: one member, in this process. */
hs_status hs_member_run(const hs_ensemble *e, const hs_plan *p, size_t m, long threads,
                        hs_member_outcome *outcome, hs_error *err);

/* Aggregate whatever members have finished: DIR/ensemble.csv (one row per
 * member), DIR/ensemble.json (per point: each metric's mean, sd and 95%
 * confidence interval over seeds, t distribution); written whole or not
 * at all. Counts go to *done, *failed, *missing. */
hs_status hs_ensemble_gather(const char *dir, size_t *done, size_t *failed, size_t *missing,
                             hs_error *err);

/* The figures of an aggregated ensemble: per point, the temperature
 * histograms' mean with a 95% envelope per bin (DIR/histograms-ci.png, or
 * DIR/figures/histograms-ci-NNNNN.png for several points), and each
 * headline metric against each numeric varied key
 * (DIR/figures/METRIC-vs-KEY.png). *written counts them. */
hs_status hs_ensemble_figures(const char *dir, size_t *written, hs_error *err);

/* The map of a collapse ensemble that varies [scale] diameter and [impact]
 * up (the paper's Fig. 4 over ranks; examples/map-fine.ini): its points
 * the finished members' SGL rows at the largest [scale] cells_across, its
 * convergence pairs those at the next smaller one. */
typedef struct {
    double d[HS_MAP_MAX_D], up[HS_MAP_MAX_UP];
    hs_map_point points[HS_MAP_MAX_D * HS_MAP_MAX_UP], coarse_at[HS_MAP_MAX_D * HS_MAP_MAX_UP];
    hs_map_point coarse[HS_MAP_MAX_D * HS_MAP_MAX_UP], fine[HS_MAP_MAX_D * HS_MAP_MAX_UP];
    size_t n_conv;
    hs_map map;
} hs_map_summary;

/* Write DIR/map.csv, convergence.csv, map.json and map.png (src/study/map.c)
 * when DIR's plan is a map and all its points have finished (*drawn);
 * otherwise why says what is missing ("" when the plan is not a map). */
hs_status hs_ensemble_map(const char *dir, bool *drawn, char *why, size_t why_size,
                          hs_map_result *res, hs_map_summary *sum, hs_error *err);

/* The Slurm job-array script DIR/ensemble.sbatch: one array task per
 * member, each `hotspot ensemble PLAN -o DIR --member $SLURM_ARRAY_TASK_ID`. */
hs_status hs_ensemble_write_slurm(const hs_ensemble *e, const hs_plan *p, const char *plan_path,
                                  char *script, size_t size, hs_error *err);

#endif
