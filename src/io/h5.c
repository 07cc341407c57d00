/* HDF5 helpers: see include/hotspot/io/h5.h. Datasets are chunked by rows,
 * byte-shuffled and deflated (level 1) so that fields of mostly intact
 * material stay small; attributes are scalars, fixed arrays or
 * variable-free strings. The filters are what a run waits for while it
 * writes a snapshot (zlib runs on one core): against deflate level 4
 * without the shuffle, the 40 nm hydro slab run takes 20.6 s instead of
 * 21.8 s and writes 61.4 MB instead of 67.7 (`build/hotspot run
 * examples/hns-slab.ini -o X.h5 run.strength=hydro`, alternately, twice). */
#include "hotspot/io/h5.h"

#include <stdlib.h>
#include <string.h>

static bool close_failed;

hs_status hs_h5_close_file(hid_t file, const char *path, const char *what, hs_error *err)
{
    if (H5Fclose(file) >= 0)
        return HS_OK;
    close_failed = true;
    return hs_fail(err, HS_ERUN, "%s: cannot finish writing the %s (disk full, or a file-size "
                   "limit?)", path, what);
}

bool hs_h5_close_failed(void)
{
    return close_failed;
}

hs_status hs_h5_write_matrix(hid_t loc, const char *name, const double *data, size_t rows,
                             size_t cols, hs_error *err)
{
    const int rank = cols ? 2 : 1;
    hsize_t dims[2] = {rows, cols};
    hid_t space = H5Screate_simple(rank, dims, NULL);
    hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_obj_track_times(plist, 0); /* no time stamps: the same data writes the same bytes */
    if (rows > 0) {
        hsize_t chunk[2] = {rows, cols};
        const size_t row_bytes = (cols ? cols : 1) * sizeof(double);
        const size_t target = 1u << 20;
        if ((size_t)chunk[0] * row_bytes > target)
            chunk[0] = target / row_bytes ? target / row_bytes : 1;
        if (!cols && chunk[0] > (1u << 17))
            chunk[0] = 1u << 17;
        H5Pset_chunk(plist, rank, chunk);
        H5Pset_shuffle(plist);
        H5Pset_deflate(plist, 1);
    }
    hid_t set = H5Dcreate2(loc, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
    herr_t rc =
        set < 0 ? -1 : H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    if (set >= 0)
        H5Dclose(set);
    H5Pclose(plist);
    H5Sclose(space);
    if (rc < 0)
        return hs_fail(err, HS_ERUN, "hdf5: cannot write dataset %s", name);
    return HS_OK;
}

static hs_status write_attr(hid_t obj, const char *name, hid_t type, hid_t space, const void *value,
                            hs_error *err)
{
    hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    herr_t rc = attr < 0 ? -1 : H5Awrite(attr, type, value);
    if (attr >= 0)
        H5Aclose(attr);
    H5Sclose(space);
    if (rc < 0)
        return hs_fail(err, HS_ERUN, "hdf5: cannot write attribute %s", name);
    return HS_OK;
}

hs_status hs_h5_attr_double(hid_t obj, const char *name, double value, hs_error *err)
{
    return write_attr(obj, name, H5T_NATIVE_DOUBLE, H5Screate(H5S_SCALAR), &value, err);
}

hs_status hs_h5_attr_doubles(hid_t obj, const char *name, const double *values, size_t n,
                             hs_error *err)
{
    hsize_t dims[1] = {n};
    return write_attr(obj, name, H5T_NATIVE_DOUBLE, H5Screate_simple(1, dims, NULL), values, err);
}

hs_status hs_h5_attr_long(hid_t obj, const char *name, long value, hs_error *err)
{
    return write_attr(obj, name, H5T_NATIVE_LONG, H5Screate(H5S_SCALAR), &value, err);
}

hs_status hs_h5_attr_text(hid_t obj, const char *name, const char *text, hs_error *err)
{
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, strlen(text) + 1);
    H5Tset_strpad(type, H5T_STR_NULLTERM);
    hs_status st = write_attr(obj, name, type, H5Screate(H5S_SCALAR), text, err);
    H5Tclose(type);
    return st;
}

hs_status hs_h5_read_matrix(hid_t loc, const char *name, double **data, size_t *rows, size_t *cols,
                            hs_error *err)
{
    *data = NULL;
    if (H5Lexists(loc, name, H5P_DEFAULT) <= 0)
        return hs_fail(err, HS_EINPUT, "hdf5: no dataset %s", name);
    hid_t set = H5Dopen2(loc, name, H5P_DEFAULT);
    if (set < 0)
        return hs_fail(err, HS_EINPUT, "hdf5: cannot open dataset %s", name);
    hid_t space = H5Dget_space(set);
    hsize_t dims[2] = {0, 0};
    const int rank = H5Sget_simple_extent_ndims(space);
    hs_status st = HS_OK;
    if (rank < 1 || rank > 2) {
        st = hs_fail(err, HS_EINPUT, "hdf5: dataset %s has rank %d, expected 1 or 2", name, rank);
    } else {
        H5Sget_simple_extent_dims(space, dims, NULL);
        const size_t n = (size_t)dims[0] * (rank == 2 ? (size_t)dims[1] : 1);
        *data = malloc((n ? n : 1) * sizeof **data);
        if (!*data || H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, *data) < 0) {
            free(*data);
            *data = NULL;
            st = hs_fail(err, HS_EINPUT, "hdf5: cannot read dataset %s", name);
        }
        *rows = (size_t)dims[0];
        *cols = rank == 2 ? (size_t)dims[1] : 0;
    }
    H5Sclose(space);
    H5Dclose(set);
    return st;
}

static hs_status read_attr(hid_t obj, const char *name, hid_t type, void *value, hs_error *err)
{
    if (H5Aexists(obj, name) <= 0)
        return hs_fail(err, HS_EINPUT, "hdf5: no attribute %s", name);
    hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
    herr_t rc = attr < 0 ? -1 : H5Aread(attr, type, value);
    if (attr >= 0)
        H5Aclose(attr);
    if (rc < 0)
        return hs_fail(err, HS_EINPUT, "hdf5: cannot read attribute %s", name);
    return HS_OK;
}

hs_status hs_h5_read_attr_double(hid_t obj, const char *name, double *value, hs_error *err)
{
    return read_attr(obj, name, H5T_NATIVE_DOUBLE, value, err);
}

hs_status hs_h5_read_attr_long(hid_t obj, const char *name, long *value, hs_error *err)
{
    return read_attr(obj, name, H5T_NATIVE_LONG, value, err);
}

char *hs_h5_read_attr_text(hid_t obj, const char *name, hs_error *err)
{
    if (H5Aexists(obj, name) <= 0) {
        hs_fail(err, HS_EINPUT, "hdf5: no attribute %s", name);
        return NULL;
    }
    hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
    hid_t type = H5Aget_type(attr);
    char *text = NULL;
    if (H5Tget_class(type) == H5T_STRING && !H5Tis_variable_str(type)) {
        const size_t size = H5Tget_size(type);
        text = calloc(size + 1, 1);
        hid_t mem = H5Tcopy(H5T_C_S1);
        H5Tset_size(mem, size);
        if (text && H5Aread(attr, mem, text) < 0) {
            free(text);
            text = NULL;
        }
        H5Tclose(mem);
    }
    H5Tclose(type);
    H5Aclose(attr);
    if (!text)
        hs_fail(err, HS_EINPUT, "hdf5: attribute %s is not a fixed-length string", name);
    return text;
}
