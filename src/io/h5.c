/* HDF5 helpers: see include/hotspot/io/h5.h. Datasets are chunked by rows,
 * byte-shuffled and deflated (level 1) so that fields of mostly intact
 * material stay small; attributes are scalars, fixed arrays or
 * variable-free strings. The filters are what a run waits for while it
 * writes a snapshot: against deflate level 4 without the shuffle, the 40 nm
 * hydro slab run takes 20.6 s instead of 21.8 s and writes 61.4 MB instead
 * of 67.7 (`build/hotspot run examples/hns-slab.ini -o X.h5
 * run.strength=hydro mesh.cell=40nm run.cfl=0.6`, alternately, twice). HDF5 runs its filters on one
 * core, so hs_h5_write_matrices does their work itself, the chunks on every
 * thread, and hands HDF5 the finished chunks (H5Dwrite_chunk): the same
 * shuffle and the same compress2 call as HDF5's filters, so the file is
 * byte for byte the one H5Dwrite writes (test_h5). */
#include "hotspot/io/h5.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>
#ifdef _OPENMP
#include <omp.h>
#endif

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

bool hs_h5_serial_filters = false;

/* HDF5's shuffle filter (H5Zshuffle.c) for 8-byte elements: byte b of
 * element i goes to b n + i. */
static void shuffle8(unsigned char *restrict out, const unsigned char *restrict in, size_t n)
{
    for (size_t i = 0; i < n; ++i)
        for (size_t b = 0; b < 8; ++b)
            out[b * n + i] = in[8 * i + b];
}

/* The rows of a chunk of a rows x cols dataset: about 1 MiB, and at most
 * 2^17 values of a one-dimensional one. */
static size_t chunk_rows_of(size_t rows, size_t cols)
{
    size_t chunk = rows;
    const size_t row_bytes = (cols ? cols : 1) * sizeof(double);
    const size_t target = 1u << 20;
    if (chunk * row_bytes > target)
        chunk = target / row_bytes ? target / row_bytes : 1;
    if (!cols && chunk > (1u << 17))
        chunk = 1u << 17;
    return chunk;
}

/* Chunk c of a dataset of rows x width doubles chunked by chunk_rows rows,
 * shuffled and deflated as HDF5's filters do it: the chunk whole (the rows
 * past the dataset's end are the fill value, 0), then compress2 at level 1
 * into a buffer of H5Zdeflate.c's size. Returns the compressed size, 0 on
 * failure. */
static size_t filter_chunk(const double *data, size_t rows, size_t width, size_t chunk_rows,
                           size_t c, double *plain, unsigned char *shuffled, unsigned char *out,
                           size_t out_size)
{
    const size_t r0 = c * chunk_rows, n = chunk_rows * width;
    const size_t have = (rows - r0 < chunk_rows ? rows - r0 : chunk_rows) * width;
    memcpy(plain, data + r0 * width, have * sizeof *plain);
    memset(plain + have, 0, (n - have) * sizeof *plain);
    shuffle8(shuffled, (const unsigned char *)plain, n);
    uLongf size = (uLongf)out_size;
    if (compress2(out, &size, shuffled, (uLong)(n * sizeof(double)), 1) != Z_OK)
        return 0;
    return (size_t)size;
}

static size_t deflate_bound(size_t bytes)
{
    return (size_t)ceil((double)bytes * 1.001) + 12; /* H5Zdeflate.c's output buffer */
}

/* Create dataset name in loc as HDF5 would with the filters of
 * hs_h5_write_matrix; -1 on failure. */
static hid_t create_set(hid_t loc, const char *name, size_t rows, size_t cols)
{
    const int rank = cols ? 2 : 1;
    hsize_t dims[2] = {rows, cols};
    hid_t space = H5Screate_simple(rank, dims, NULL);
    hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_obj_track_times(plist, 0); /* no time stamps: the same data writes the same bytes */
    if (rows > 0) {
        hsize_t chunk[2] = {chunk_rows_of(rows, cols), cols};
        H5Pset_chunk(plist, rank, chunk);
        H5Pset_shuffle(plist);
        H5Pset_deflate(plist, 1);
    }
    hid_t set = H5Dcreate2(loc, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
    H5Pclose(plist);
    H5Sclose(space);
    return set;
}

hs_status hs_h5_write_matrices(hid_t loc, size_t n, const char *const *names,
                               const double *const *data, size_t rows, size_t cols, hs_error *err)
{
    const size_t width = cols ? cols : 1, chunk_rows = rows ? chunk_rows_of(rows, cols) : 0;
    const size_t per_set = rows ? (rows + chunk_rows - 1) / chunk_rows : 0;
    bool direct = per_set > 0 && !hs_h5_serial_filters &&
                  H5Tequal(H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE) > 0; /* else HDF5 converts */
    for (size_t k = 0; k < n; ++k)
        direct = direct && data[k]; /* no data: H5Dwrite refuses it, as before */
    if (!direct) {
        for (size_t k = 0; k < n; ++k) {
            hid_t set = create_set(loc, names[k], rows, cols);
            herr_t rc =
                set < 0 ? -1
                        : H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data[k]);
            if (set >= 0)
                H5Dclose(set);
            if (rc < 0)
                return hs_fail(err, HS_ERUN, "hdf5: cannot write dataset %s", names[k]);
        }
        return HS_OK;
    }
    /* every dataset's chunks in one list, a batch at a time (two per
     * thread: what is held is a few chunks), filtered in parallel; then,
     * in order, each dataset created before its first chunk is written, so
     * that the file's layout is H5Dwrite's */
    const size_t total = n * per_set;
    const size_t bytes = chunk_rows * width * sizeof(double), out_size = deflate_bound(bytes);
    int threads = 1;
#ifdef _OPENMP
    if (!omp_in_parallel())
        threads = omp_get_max_threads();
#endif
    const size_t batch = total < 2 * (size_t)threads ? total : 2 * (size_t)threads;
    unsigned char *out = malloc(batch * out_size);
    size_t *size = malloc(batch * sizeof *size);
    double *plain = malloc((size_t)threads * bytes);
    unsigned char *shuffled = malloc((size_t)threads * bytes);
    hs_status st = HS_OK;
    if (!out || !size || !plain || !shuffled)
        st = hs_fail(err, HS_ERUN, "hdf5: out of memory for the chunks of dataset %s", names[0]);
    hid_t set = -1;
    for (size_t c0 = 0; st == HS_OK && c0 < total; c0 += batch) {
        const long m = (long)(total - c0 < batch ? total - c0 : batch);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
        for (long q = 0; q < m; ++q) {
            int id = 0;
#ifdef _OPENMP
            id = omp_get_thread_num();
#endif
            const size_t c = c0 + (size_t)q;
            size[q] =
                filter_chunk(data[c / per_set], rows, width, chunk_rows, c % per_set,
                             plain + (size_t)id * chunk_rows * width, shuffled + (size_t)id * bytes,
                             out + (size_t)q * out_size, out_size);
        }
        for (long q = 0; st == HS_OK && q < m; ++q) {
            const size_t c = c0 + (size_t)q, k = c / per_set;
            if (c % per_set == 0)
                set = create_set(loc, names[k], rows, cols);
            const hsize_t offset[2] = {(hsize_t)((c % per_set) * chunk_rows), 0};
            if (set < 0 || !size[q] ||
                H5Dwrite_chunk(set, H5P_DEFAULT, 0, offset, size[q], out + (size_t)q * out_size) <
                    0)
                st = hs_fail(err, HS_ERUN, "hdf5: cannot write dataset %s", names[k]);
            if (set >= 0 && (st != HS_OK || c % per_set == per_set - 1)) {
                H5Dclose(set);
                set = -1;
            }
        }
    }
    free(out);
    free(size);
    free(plain);
    free(shuffled);
    return st;
}

hs_status hs_h5_write_matrix(hid_t loc, const char *name, const double *data, size_t rows,
                             size_t cols, hs_error *err)
{
    return hs_h5_write_matrices(loc, 1, &name, &data, rows, cols, err);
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
