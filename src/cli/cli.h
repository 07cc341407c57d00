/* The hotspot program's subcommands and their shared helpers. Only the CLI
 * prints to the user and picks exit codes: 0 success, 1 run failure, 2 bad
 * input (DESIGN §11), 3 stopped by a signal with a checkpoint written. */
#ifndef HOTSPOT_CLI_H
#define HOTSPOT_CLI_H

#include <stdbool.h>

#include "hotspot/config.h"
#include "hotspot/error.h"
#include "hotspot/compare.h"
#include "hotspot/microstructure.h"

int hs_cmd_sample(int argc, char **argv);
/* The MPI library's version line (cmd_ensemble.c, the one file that uses
 * MPI), for hotspot --version. */
void hs_cli_mpi_version(char *out, size_t size);
int hs_cmd_pack(int argc, char **argv);
int hs_cmd_slab(int argc, char **argv);
int hs_cmd_bench(int argc, char **argv);
int hs_cmd_run(int argc, char **argv);
int hs_cmd_study(int argc, char **argv);
int hs_cmd_ensemble(int argc, char **argv);
int hs_study_collapse_cmd(int argc, char **argv);
int hs_study_convergence_cmd(int argc, char **argv);
int hs_study_stability_cmd(int argc, char **argv);
int hs_study_subgrid_cmd(int argc, char **argv);
int hs_study_map_cmd(int argc, char **argv);
/* The sub-grid table's diameters: n log-spaced from d_lo (NaN: the
 * distribution's smallest) to d_hi (NaN: [mesh] resolve x cell). */
hs_status hs_cli_subgrid_grid(const hs_config *cfg, size_t n, double d_lo, double d_hi, double *d,
                              hs_error *err);
int hs_cmd_reduce(int argc, char **argv);
int hs_cmd_compare(int argc, char **argv);

/* Print "hotspot CMD: message" on stderr and return the exit code. */
int hs_cli_fail(const char *cmd, const hs_error *err);

/* The arguments of pack and slab: [CONFIG.ini] [-o OUT] [--vdb FILE]
 * [section.key=value ...]. */
typedef struct {
    const char *config; /* NULL if none */
    const char *output; /* NULL if not given */
    const char *vdb;    /* NULL if not given */
    char **overrides;
    int n_overrides;
    bool help;
} hs_cli_args;

/* Parse them; --vdb only where with_vdb. Unknown options are HS_EINPUT. */
hs_status hs_cli_parse(int argc, char **argv, const char *cmd, bool with_vdb, hs_cli_args *a,
                       hs_error *err);
void hs_cli_args_free(hs_cli_args *a);

/* Defaults, then the file (if any), then the overrides, then validation. */
hs_status hs_cli_config(const char *path, char **overrides, int n_overrides, hs_config *cfg,
                        hs_error *err);

/* The common front of the scene commands (slab and the studies), their own
 * options already taken out: parse [CONFIG.ini] [-o DIR] [section.key=value
 * ...], print usage on --help, load the configuration (default_config and
 * default_dir when not given). Returns -1 to go on, else the exit code. */
int hs_cli_scene(int argc, char **argv, const char *cmd, void (*usage)(FILE *),
                 const char *default_config, const char *default_dir, hs_config *cfg,
                 const char **config, const char **dir);

/* The stem of an output path: "run/micro.h5" -> "run/micro"; HS_EINPUT when
 * it names a folder ("out/") or its outputs would replace an input read so
 * far (e.g. -o X.h5 with X.config.ini as the configuration). */
hs_status hs_cli_stem(const char *path, char *stem, size_t size, hs_error *err);

/* Write a built microstructure's outputs under stem (stem.h5, stem.xdmf,
 * stem.pores.csv, stem.sizes.csv, stem.slab.png, stem.sizes.png,
 * stem.config.ini), all or nothing. */
hs_status hs_cli_write_micro(const char *stem, const hs_micro *m, const hs_config *cfg,
                             hs_error *err);

/* Reduce two run files, compare them and write DIR/compare.json, the
 * figures and DIR/LABEL/ reductions of each; the reduced runs are left in
 * ra and rb for the caller to print and free (on success). */
hs_status hs_cli_compare(const char *file_a, const char *label_a, const char *file_b,
                   const char *label_b, long snapshot, const hs_reduce_options *o,
                   const char *dir, hs_comparison *c, hs_reduced_run *ra, hs_reduced_run *rb,
                   hs_error *err);

/* The sub-grid model's lines of a reduced run (nothing when it was off). */
void hs_cli_print_subgrid(const hs_reduced_run *r);

/* The pack report on stdout. */
void hs_cli_print_micro(const hs_micro *m, const hs_config *cfg);

/* A study's progress on a terminal (progress.c): "hotspot LABEL: run K of
 * N, ETA T s" on stderr, rewritten in place, when stderr is a terminal;
 * nothing otherwise. hs_cli_progress_clear wipes the line before a line
 * of stdout, hs_cli_progress_end ends it. */
typedef struct {
    bool on;
    const char *label;
    size_t total;
    double t0;
} hs_cli_progress;

hs_cli_progress hs_cli_progress_start(const char *label, size_t total);
void hs_cli_progress_step(const hs_cli_progress *p, size_t done);
void hs_cli_progress_clear(const hs_cli_progress *p);
void hs_cli_progress_end(const hs_cli_progress *p);

#endif
