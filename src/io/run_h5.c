/* The run file: see include/hotspot/io/run_io.h. */
#include <stdio.h>
#include <stdlib.h>

#include "hotspot/io/h5.h"
#include "hotspot/io/micro_io.h"
#include "hotspot/io/run_io.h"
#include "hotspot/io/xdmf.h"

hs_status hs_run_file_open(hs_run_file *rf, const char *path, const char *config_text,
                           const hs_micro *micro, const double *void0, hs_error *err)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    rf->n_snapshots = 0;
    rf->mesh = micro->mesh;
    rf->snapshots = -1;
    snprintf(rf->path, sizeof rf->path, "%s", path);
    rf->file = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (rf->file < 0)
        return hs_fail(err, HS_ERUN, "%s: cannot create HDF5 file", path);
    hs_status st = hs_h5_root_attrs(rf->file, config_text, err);
    if (st == HS_OK)
        st = hs_micro_write_groups(rf->file, micro, false, err);
    if (st == HS_OK) {
        hid_t fields = H5Gopen2(rf->file, "fields", H5P_DEFAULT);
        st = hs_h5_write_matrix(fields, "void_fraction", void0, micro->mesh.ny, micro->mesh.nx,
                                err);
        H5Gclose(fields);
    }
    if (st == HS_OK)
        rf->snapshots = H5Gcreate2(rf->file, "snapshots", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (st != HS_OK) {
        hs_error ignored;
        hs_h5_close_file(rf->file, path, "run file", &ignored);
        rf->file = -1;
    }
    return st;
}

hs_status hs_run_file_snapshot(hs_run_file *rf, double time, long step, double shock_front,
                               const char *const *names, const double *const *fields, size_t n,
                               hs_error *err)
{
    if (rf->n_snapshots == HS_MAX_SNAPSHOTS)
        return hs_fail(err, HS_ERUN, "more than %d snapshots", HS_MAX_SNAPSHOTS);
    char name[32];
    snprintf(name, sizeof name, "%06zu", rf->n_snapshots);
    hid_t g = H5Gcreate2(rf->snapshots, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0)
        return hs_fail(err, HS_ERUN, "hdf5: cannot create /snapshots/%s", name);
    hs_status st = hs_h5_attr_double(g, "time_s", time, err);
    if (st == HS_OK)
        st = hs_h5_attr_long(g, "step", step, err);
    if (st == HS_OK)
        st = hs_h5_attr_double(g, "shock_front_m", shock_front, err);
    if (st == HS_OK)
        st = hs_h5_write_matrices(g, n, names, fields, rf->mesh.ny, rf->mesh.nx, err);
    H5Gclose(g);
    if (st == HS_OK) {
        rf->times[rf->n_snapshots++] = time;
        H5Fflush(rf->file, H5F_SCOPE_GLOBAL);
    }
    return st;
}

hs_status hs_run_file_close(hs_run_file *rf, const double *history, size_t rows,
                            const char *status, hs_error *err)
{
    hs_status st = hs_h5_write_matrix(rf->file, "history", history, rows, HS_HISTORY_COLUMNS, err);
    if (st == HS_OK) {
        hid_t set = H5Dopen2(rf->file, "history", H5P_DEFAULT);
        st = hs_h5_attr_text(set, "columns",
                             "step,time_s,dt_s,mass_kg,kinetic_J,internal_J,shock_front_m", err);
        if (st == HS_OK)
            st = hs_h5_attr_text(set, "units", "per unit depth: kg/m, J/m", err);
        H5Dclose(set);
    }
    if (st == HS_OK)
        st = hs_h5_attr_text(rf->file, "status", status, err);
    if (rf->snapshots >= 0)
        H5Gclose(rf->snapshots);
    hs_error close_err;
    if (hs_h5_close_file(rf->file, rf->path, "run file", &close_err) != HS_OK && st == HS_OK) {
        *err = close_err;
        st = HS_ERUN;
    }
    rf->file = -1;
    return st;
}

hs_status hs_run_file_xdmf(const hs_run_file *rf, const char *xdmf_path, const char *h5_name,
                           const char *const *names, size_t n, hs_error *err)
{
    hs_xdmf_step *steps = calloc(rf->n_snapshots ? rf->n_snapshots : 1, sizeof *steps);
    char(*groups)[32] = calloc(rf->n_snapshots ? rf->n_snapshots : 1, sizeof *groups);
    for (size_t k = 0; k < rf->n_snapshots; ++k) {
        snprintf(groups[k], sizeof groups[k], "/snapshots/%06zu", k);
        steps[k] = (hs_xdmf_step){rf->times[k], groups[k], names, n};
    }
    hs_status st = hs_xdmf_write(xdmf_path, h5_name, &rf->mesh, steps, rf->n_snapshots, err);
    free(steps);
    free(groups);
    return st;
}
