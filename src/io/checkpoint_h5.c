/* Checkpoint files: see include/hotspot/io/checkpoint_io.h. Layout: root
 * attributes program, version, config and format; /snapshots/NNNNNN as in
 * the run file; /state with one attribute per solver scalar plus
 * next_snapshot and wall_s, one dataset per state array (whole, ghosts
 * included) and history. */
#include "hotspot/io/checkpoint_io.h"

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hotspot/config.h"
#include "hotspot/io/h5.h"
#include "hotspot/io/micro_io.h"

#define FORMAT "hotspot checkpoint 1"

hs_status hs_checkpoint_write(const char *path, hs_solver *s, const hs_run_file *rf,
                              const char *config_text, const hs_checkpoint_loop *loop,
                              hs_error *err)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t file = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0)
        return hs_fail(err, HS_ERUN, "%s: cannot create the checkpoint", path);
    hs_status st = hs_h5_root_attrs(file, config_text, err);
    if (st == HS_OK)
        st = hs_h5_attr_text(file, "format", FORMAT, err);
    hid_t snaps = H5Gcreate2(file, "snapshots", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (size_t k = 0; st == HS_OK && k < rf->n_snapshots; ++k) {
        char name[32];
        snprintf(name, sizeof name, "%06zu", k);
        if (snaps < 0 || H5Ocopy(rf->snapshots, name, snaps, name, H5P_DEFAULT, H5P_DEFAULT) < 0)
            st = hs_fail(err, HS_ERUN, "%s: cannot copy snapshot %s", path, name);
    }
    hid_t g = H5Gcreate2(file, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (st == HS_OK && g < 0)
        st = hs_fail(err, HS_ERUN, "%s: cannot create /state", path);
    double scalars[HS_STATE_SCALARS];
    hs_solver_state_get(s, scalars);
    for (int k = 0; st == HS_OK && k < HS_STATE_SCALARS; ++k)
        st = hs_h5_attr_double(g, hs_state_scalar_names[k], scalars[k], err);
    if (st == HS_OK)
        st = hs_h5_attr_long(g, "next_snapshot", loop->next_snapshot, err);
    if (st == HS_OK)
        st = hs_h5_attr_double(g, "wall_s", loop->wall_s, err);
    if (st == HS_OK)
        st = hs_h5_attr_long(g, "nx", (long)s->f.mesh.nx, err);
    if (st == HS_OK)
        st = hs_h5_attr_long(g, "ny", (long)s->f.mesh.ny, err);
    const char *names[HS_STATE_ARRAYS];
    double *arrays[HS_STATE_ARRAYS];
    size_t counts[HS_STATE_ARRAYS];
    const size_t n = hs_solver_state_arrays(s, names, arrays, counts);
    for (size_t k = 0; st == HS_OK && k < n; ++k)
        st = hs_h5_write_matrix(g, names[k], arrays[k], counts[k], 0, err);
    if (st == HS_OK)
        st = hs_h5_write_matrix(g, "history", loop->history, loop->rows, HS_HISTORY_COLUMNS, err);
    if (g >= 0)
        H5Gclose(g);
    if (snaps >= 0)
        H5Gclose(snaps);
    hs_error close_err;
    if (hs_h5_close_file(file, path, "checkpoint", &close_err) != HS_OK && st == HS_OK) {
        *err = close_err;
        st = HS_ERUN;
    }
    return st;
}

static hs_status read_state(hid_t g, const char *path, hs_solver *s, hs_checkpoint_loop *loop,
                            hs_error *err)
{
    long nx = -1, ny = -1;
    hs_status st = hs_h5_read_attr_long(g, "nx", &nx, err);
    if (st == HS_OK)
        st = hs_h5_read_attr_long(g, "ny", &ny, err);
    if (st == HS_OK && (nx != (long)s->f.mesh.nx || ny != (long)s->f.mesh.ny))
        return hs_fail(err, HS_EINPUT, "%s: its mesh is %ld x %ld cells, this run's %zu x %zu",
                       path, nx, ny, s->f.mesh.nx, s->f.mesh.ny);
    double scalars[HS_STATE_SCALARS];
    for (int k = 0; st == HS_OK && k < HS_STATE_SCALARS; ++k)
        st = hs_h5_read_attr_double(g, hs_state_scalar_names[k], &scalars[k], err);
    if (st == HS_OK)
        st = hs_h5_read_attr_long(g, "next_snapshot", &loop->next_snapshot, err);
    if (st == HS_OK)
        st = hs_h5_read_attr_double(g, "wall_s", &loop->wall_s, err);
    if (st != HS_OK)
        return hs_wrap(err, "%s: /state", path);
    if (!hs_solver_state_set(s, scalars))
        return hs_fail(err, HS_EINPUT, "%s: /state holds values no run could reach", path);
    const char *names[HS_STATE_ARRAYS];
    double *arrays[HS_STATE_ARRAYS];
    size_t counts[HS_STATE_ARRAYS];
    const size_t n = hs_solver_state_arrays(s, names, arrays, counts);
    for (size_t k = 0; k < n; ++k) {
        double *data;
        size_t rows, cols;
        if ((st = hs_h5_read_matrix(g, names[k], &data, &rows, &cols, err)) != HS_OK)
            return hs_wrap(err, "%s: /state", path);
        if (rows != counts[k] || cols != 0) {
            free(data);
            return hs_fail(err, HS_EINPUT, "%s: /state/%s has %zu values, expected %zu", path,
                           names[k], rows, counts[k]);
        }
        memcpy(arrays[k], data, counts[k] * sizeof *data);
        free(data);
    }
    size_t rows, cols;
    if ((st = hs_h5_read_matrix(g, "history", &loop->history, &rows, &cols, err)) != HS_OK)
        return hs_wrap(err, "%s: /state", path);
    loop->rows = rows;
    if ((rows && cols != HS_HISTORY_COLUMNS) || rows != (size_t)s->step)
        return hs_fail(err, HS_EINPUT, "%s: /state/history has %zu rows of %zu, expected %ld of %d",
                       path, rows, cols, s->step, HS_HISTORY_COLUMNS);
    return HS_OK;
}

/* The checkpoint's snapshots into the run file, in order, with their times. */
static hs_status copy_snapshots(hid_t file, const char *path, hs_run_file *rf, long next,
                                hs_error *err)
{
    hid_t snaps = H5Gopen2(file, "snapshots", H5P_DEFAULT);
    if (snaps < 0)
        return hs_fail(err, HS_EINPUT, "%s: no /snapshots", path);
    hs_status st = HS_OK;
    size_t k = 0;
    for (;; ++k) {
        char name[32];
        snprintf(name, sizeof name, "%06zu", k);
        if (H5Lexists(snaps, name, H5P_DEFAULT) <= 0)
            break;
        if (k == HS_MAX_SNAPSHOTS) {
            st = hs_fail(err, HS_EINPUT, "%s: more than %d snapshots", path, HS_MAX_SNAPSHOTS);
            break;
        }
        hid_t g = H5Gopen2(snaps, name, H5P_DEFAULT);
        double t = 0.0;
        st = g < 0 ? hs_fail(err, HS_EINPUT, "%s: cannot open /snapshots/%s", path, name)
                   : hs_h5_read_attr_double(g, "time_s", &t, err);
        if (g >= 0)
            H5Gclose(g);
        if (st == HS_OK && H5Ocopy(snaps, name, rf->snapshots, name, H5P_DEFAULT, H5P_DEFAULT) < 0)
            st = hs_fail(err, HS_ERUN, "%s: cannot copy /snapshots/%s into the run file", path,
                         name);
        if (st != HS_OK)
            break;
        rf->times[k] = t;
    }
    H5Gclose(snaps);
    rf->n_snapshots = k;
    if (st == HS_OK && (long)k != next)
        st = hs_fail(err, HS_EINPUT, "%s: %zu snapshots, but the next one due is %ld", path, k,
                     next);
    if (st == HS_OK)
        H5Fflush(rf->file, H5F_SCOPE_GLOBAL);
    return st;
}

hs_status hs_checkpoint_read(const char *path, const char *config_text, hs_solver *s,
                             hs_run_file *rf, hs_checkpoint_loop *loop, hs_error *err)
{
    memset(loop, 0, sizeof *loop);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    if (access(path, F_OK) != 0)
        return hs_fail(err, HS_EINPUT,
                       "%s: no checkpoint to restart from (a run leaves one when [run] checkpoint "
                       "is set, or when stopped by SIGINT or SIGTERM)",
                       path);
    if (H5Fis_hdf5(path) <= 0)
        return hs_fail(err, HS_EINPUT, "%s: not an HDF5 file", path);
    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0)
        return hs_fail(err, HS_EINPUT, "%s: cannot open", path);
    hs_status st = HS_OK;
    char *format = hs_h5_read_attr_text(file, "format", err);
    char *version = format ? hs_h5_read_attr_text(file, "version", err) : NULL;
    char *config = version ? hs_h5_read_attr_text(file, "config", err) : NULL;
    char what[256];
    if (!config)
        st = hs_wrap(err, "%s: not a hotspot checkpoint", path);
    else if (strcmp(format, FORMAT) != 0)
        st = hs_fail(err, HS_EINPUT, "%s: format '%s', this hotspot reads '%s'", path, format,
                     FORMAT);
    else if (strcmp(version, HOTSPOT_VERSION) != 0)
        st = hs_fail(err, HS_EINPUT,
                     "%s: written by hotspot %s, this is %s (a restart must run the same code)",
                     path, version, HOTSPOT_VERSION);
    else if (hs_config_text_differs(config, config_text, what, sizeof what))
        st = hs_fail(err, HS_EINPUT,
                     "%s: written by another configuration (the checkpoint's %s this run's); "
                     "restart with the one it was "
                     "written by, or run afresh without --restart",
                     path, what);
    free(format);
    free(version);
    free(config);
    if (st == HS_OK) {
        hid_t g = H5Gopen2(file, "state", H5P_DEFAULT);
        st = g < 0 ? hs_fail(err, HS_EINPUT, "%s: no /state", path)
                   : read_state(g, path, s, loop, err);
        if (g >= 0)
            H5Gclose(g);
    }
    if (st == HS_OK)
        st = copy_snapshots(file, path, rf, loop->next_snapshot, err);
    H5Fclose(file);
    if (st != HS_OK) {
        free(loop->history);
        loop->history = NULL;
        loop->rows = 0;
    }
    return st;
}
