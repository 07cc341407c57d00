/* Reading a run file back (DESIGN §10) for the reduction: one snapshot's
 * fields, the mesh, the arrival and the run's budget. A file that is not a
 * hotspot run, is truncated, did not finish (no status or history), holds
 * fields no run writes, or lacks the snapshot asked for is bad input. */
#include <hdf5.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/io/h5.h"
#include "hotspot/io/run_io.h"

static const char *const FIELDS[] = {"temperature", "void_fraction", "density",
                                     "shocked",     "heat_plastic",  "heat_viscous"};

static hs_status bad(hs_error *err, const char *path, const char *what)
{
    return hs_fail(err, HS_EINPUT, "%s: %s", path, what);
}

hs_status hs_run_read(const char *path, long snapshot, hs_run_snapshot *out, hs_error *err)
{
    memset(out, 0, sizeof *out);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    if (H5Fis_hdf5(path) <= 0)
        return bad(err, path, "not an HDF5 file (or truncated, or missing)");
    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0)
        return bad(err, path, "cannot be opened as HDF5 (truncated?)");
    hs_error why = {HS_OK, ""};
    char *program = hs_h5_read_attr_text(file, "program", &why);
    const bool ours = program && strcmp(program, "hotspot") == 0;
    free(program);
    hs_status st = HS_OK;
    hid_t mesh = -1, snaps = -1, g = -1;
    if (!ours)
        st = bad(err, path, "not a hotspot file (no program = hotspot attribute)");
    long nx = 0, ny = 0;
    if (st == HS_OK && (mesh = H5Gopen2(file, "mesh", H5P_DEFAULT)) < 0)
        st = bad(err, path, "no /mesh group: not a run file");
    if (st == HS_OK && (hs_h5_read_attr_long(mesh, "nx", &nx, &why) != HS_OK ||
                        hs_h5_read_attr_long(mesh, "ny", &ny, &why) != HS_OK ||
                        hs_h5_read_attr_double(mesh, "dx_m", &out->dx, &why) != HS_OK ||
                        nx <= 0 || ny <= 0 || !(out->dx > 0.0)))
        st = bad(err, path, "/mesh lacks nx, ny or dx_m");
    if (st == HS_OK && (snaps = H5Gopen2(file, "snapshots", H5P_DEFAULT)) < 0)
        st = bad(err, path, "no /snapshots group: not a run file (a microstructure?)");
    H5G_info_t info;
    if (st == HS_OK && H5Gget_info(snaps, &info) < 0)
        st = bad(err, path, "unreadable /snapshots (truncated?)");
    if (st == HS_OK) {
        out->nx = (size_t)nx;
        out->ny = (size_t)ny;
        out->n_snapshots = (long)info.nlinks;
        long arrival = -1;
        out->arrival = NAN;
        if (hs_h5_read_attr_long(file, "arrival_snapshot", &arrival, &why) != HS_OK)
            arrival = -1;
        hs_h5_read_attr_double(file, "shock_arrival_s", &out->arrival, &why);
        out->arrival_snapshot = arrival;
        long periodic = 1;
        if (hs_h5_read_attr_long(file, "periodic_x", &periodic, &why) == HS_OK)
            out->periodic_x = periodic != 0;
        else
            out->periodic_x = true;
        if (out->n_snapshots == 0)
            st = bad(err, path, "has no snapshots");
        else if (snapshot < 0)
            snapshot = arrival >= 0 ? arrival : out->n_snapshots - 1;
        if (st == HS_OK && snapshot >= out->n_snapshots) {
            st = hs_fail(err, HS_EINPUT, "%s: --snapshot %ld does not exist; accepted 0..%ld", path,
                         snapshot, out->n_snapshots - 1);
        }
        out->snapshot = snapshot;
    }
    char name[32];
    if (st == HS_OK) {
        snprintf(name, sizeof name, "%06ld", snapshot);
        if ((g = H5Gopen2(snaps, name, H5P_DEFAULT)) < 0 ||
            hs_h5_read_attr_double(g, "time_s", &out->time, &why) != HS_OK)
            st = bad(err, path, "a snapshot is unreadable (truncated?)");
    }
    double **dest[] = {&out->temperature,  &out->void_fraction, &out->density,
                       &out->shocked,      &out->heat_plastic,  &out->heat_viscous};
    for (size_t k = 0; st == HS_OK && k < sizeof FIELDS / sizeof FIELDS[0]; ++k) {
        size_t rows = 0, cols = 0;
        if (hs_h5_read_matrix(g, FIELDS[k], dest[k], &rows, &cols, &why) != HS_OK ||
            rows != out->ny || cols != out->nx)
            st = hs_fail(err, HS_EINPUT, "%s: /snapshots/%s/%s missing or not %zu x %zu", path,
                         name, FIELDS[k], out->ny, out->nx);
    }
    /* what the sub-grid model reads, where the file has it */
    if (st == HS_OK) {
        size_t rows = 0, cols = 0;
        if (hs_h5_read_matrix(g, "pressure", &out->pressure, &rows, &cols, &why) != HS_OK ||
            rows != out->ny || cols != out->nx) {
            free(out->pressure);
            out->pressure = NULL;
        }
        hid_t fields = H5Lexists(file, "fields", H5P_DEFAULT) > 0
                           ? H5Gopen2(file, "fields", H5P_DEFAULT)
                           : -1;
        if (fields < 0 ||
            hs_h5_read_matrix(fields, "void_fraction", &out->void0, &rows, &cols, &why) != HS_OK ||
            rows != out->ny || cols != out->nx) {
            free(out->void0);
            out->void0 = NULL;
        }
        if (fields >= 0)
            H5Gclose(fields);
        hid_t micro = H5Lexists(file, "microstructure", H5P_DEFAULT) > 0
                          ? H5Gopen2(file, "microstructure", H5P_DEFAULT)
                          : -1;
        if (micro >= 0 &&
            hs_h5_read_matrix(micro, "pores", &out->pores, &rows, &cols, &why) == HS_OK &&
            (cols == 3 || rows == 0))
            out->n_pores = rows;
        else {
            free(out->pores);
            out->pores = NULL;
        }
        if (micro >= 0)
            H5Gclose(micro);
        out->config = hs_h5_read_attr_text(file, "config", &why);
    }
    /* A run file is complete once closed: the status attribute and the
     * history are written last. Without them the run did not finish (a
     * killed run's temporary file, renamed), and its budget is unknown. */
    if (st == HS_OK) {
        out->status = hs_h5_read_attr_text(file, "status", &why);
        if (!out->status)
            st = bad(err, path,
                     "no status attribute: the run did not finish (a killed run's temporary "
                     "file?); nothing to reduce");
    }
    if (st == HS_OK) {
        double *h = NULL;
        size_t rows = 0, cols = 0;
        const bool ok_status = strcmp(out->status, "ok") == 0;
        if (hs_h5_read_matrix(file, "history", &h, &rows, &cols, &why) != HS_OK ||
            cols != HS_HISTORY_COLUMNS || (ok_status && rows == 0))
            st = bad(err, path, "no /history of the run's steps: the file is incomplete");
        else if (rows > 0) {
            out->steps = (long)h[(rows - 1) * cols];
            out->mass0 = h[3];
            out->mass1 = h[(rows - 1) * cols + 3];
            out->energy0 = h[4] + h[5];
            out->energy1 = h[(rows - 1) * cols + 4] + h[(rows - 1) * cols + 5];
        }
        free(h);
    }
    /* fields no run writes: the file is corrupt, or not what it claims */
    for (size_t c = 0, n = out->nx * out->ny; st == HS_OK && c < n; ++c) {
        const char *what = NULL;
        double v = 0.0;
        if (!(out->temperature[c] >= 0.0 && isfinite(out->temperature[c])))
            what = "temperature", v = out->temperature[c];
        else if (!(out->void_fraction[c] >= -1e-9 && out->void_fraction[c] <= 1.0 + 1e-9))
            what = "void_fraction", v = out->void_fraction[c];
        else if (!(out->density[c] >= 0.0 && isfinite(out->density[c])))
            what = "density", v = out->density[c];
        if (what)
            st = hs_fail(err, HS_EINPUT,
                         "%s: /snapshots/%s/%s: cell (%zu, %zu) holds %g, not a physical state "
                         "(a corrupt file?)",
                         path, name, what, c % out->nx, c / out->nx, v);
    }
    if (g >= 0)
        H5Gclose(g);
    if (snaps >= 0)
        H5Gclose(snaps);
    if (mesh >= 0)
        H5Gclose(mesh);
    H5Fclose(file);
    if (st != HS_OK)
        hs_run_snapshot_free(out);
    return st;
}

void hs_run_snapshot_free(hs_run_snapshot *r)
{
    double **arrays[] = {&r->temperature, &r->void_fraction, &r->density,
                         &r->shocked,     &r->heat_plastic,  &r->heat_viscous};
    for (size_t k = 0; k < sizeof arrays / sizeof arrays[0]; ++k) {
        free(*arrays[k]);
        *arrays[k] = NULL;
    }
    free(r->status);
    free(r->pressure);
    free(r->void0);
    free(r->pores);
    free(r->config);
    r->status = r->config = NULL;
    r->pressure = r->void0 = r->pores = NULL;
    r->n_pores = 0;
}
