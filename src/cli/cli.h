/* The hotspot program's subcommands and their shared helpers. Only the CLI
 * prints to the user and picks exit codes: 0 success, 1 run failure, 2 bad
 * input (DESIGN §11). */
#ifndef HOTSPOT_CLI_H
#define HOTSPOT_CLI_H

#include <stdbool.h>

#include "hotspot/config.h"
#include "hotspot/error.h"
#include "hotspot/microstructure.h"

int hs_cmd_sample(int argc, char **argv);
int hs_cmd_pack(int argc, char **argv);
int hs_cmd_slab(int argc, char **argv);
int hs_cmd_bench(int argc, char **argv);

/* Print "hotspot CMD: message" on stderr and return the exit code. */
int hs_cli_fail(const char *cmd, const hs_error *err);

/* Is arg a section.key=value override? */
bool hs_cli_is_override(const char *arg);

/* Defaults, then the file (if any), then the overrides, then validation. */
hs_status hs_cli_config(const char *path, char **overrides, int n_overrides, hs_config *cfg,
                        hs_error *err);

/* Write a built microstructure's outputs under stem (stem.h5, stem.xdmf,
 * stem.pores.csv, stem.sizes.csv, stem.slab.png, stem.sizes.png,
 * stem.config.ini), all or nothing. */
hs_status hs_cli_write_micro(const char *stem, const hs_micro *m, const hs_config *cfg,
                             hs_error *err);

/* The pack report on stdout. */
void hs_cli_print_micro(const hs_micro *m, const hs_config *cfg);

#endif
