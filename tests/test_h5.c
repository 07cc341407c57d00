/* The datasets hs_h5_write_matrix and hs_h5_write_matrices write read back
 * exactly, and the file is byte for byte the one HDF5's own filter pipeline
 * writes (hs_h5_serial_filters), on one thread and on several: the chunks
 * that src/io/h5.c shuffles and deflates itself are HDF5's. Shapes: one
 * chunk, several with a partial last chunk, a one-dimensional set longer
 * than a chunk, a single row, empty; data smooth (compressible), random
 * (not) and constant. */
#include <hdf5.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "check.h"
#include "hotspot/io/h5.h"

typedef struct {
    const char *name;
    size_t rows, cols;
} shape;

static const shape shapes[] = {
    {"one_chunk", 20, 30},  {"partial_last", 700, 400}, /* 3200 B rows: 327 a chunk, 3 chunks */
    {"long_1d", 300001, 0},                             /* 2^17 a chunk */
    {"one_row", 1, 5000},   {"empty", 0, 7},
};
enum { N_SHAPES = sizeof shapes / sizeof shapes[0] };

static double value(int kind, size_t k, unsigned *seed)
{
    switch (kind) {
    case 0:
        return 1.0 + 1e-3 * (double)(k % 977);
    case 1:
        *seed = *seed * 1664525u + 1013904223u;
        return (double)*seed / 4294967296.0 - 0.5;
    default:
        return 2.5;
    }
}

/* Every shape in its three variants of data, one dataset at a time; then
 * the three variants of "partial_last" in one hs_h5_write_matrices call. */
static void write_file(const char *path, double *const *data)
{
    hs_error err = {HS_OK, ""};
    hid_t file = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    CHECK(file >= 0, "%s: cannot create", path);
    for (int s = 0; s < N_SHAPES; ++s)
        for (int kind = 0; kind < 3; ++kind) {
            char name[64];
            snprintf(name, sizeof name, "%s_%d", shapes[s].name, kind);
            CHECK_OK(hs_h5_write_matrix(file, name, data[3 * s + kind], shapes[s].rows,
                                        shapes[s].cols, &err),
                     err);
        }
    const char *names[3] = {"together_0", "together_1", "together_2"};
    const double *fields[3] = {data[3], data[4], data[5]};
    CHECK_OK(hs_h5_write_matrices(file, 3, names, fields, shapes[1].rows, shapes[1].cols, &err),
             err);
    CHECK_OK(hs_h5_close_file(file, path, "test file", &err), err);
}

/* Files a and b hold the same bytes (and are not empty). */
static void same_bytes(const char *a, const char *b)
{
    FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
    size_t total = 0;
    bool same = fa && fb;
    while (same) {
        unsigned char x[65536], y[65536];
        const size_t na = fread(x, 1, sizeof x, fa), nb = fread(y, 1, sizeof y, fb);
        same = na == nb && memcmp(x, y, na) == 0;
        total += na;
        if (na < sizeof x)
            break;
    }
    CHECK(same && total > 0, "%s and %s differ (after %zu bytes)", a, b, total);
    if (fa)
        fclose(fa);
    if (fb)
        fclose(fb);
}

int main(void)
{
    double *data[3 * N_SHAPES];
    unsigned seed = 12345u;
    for (int s = 0; s < N_SHAPES; ++s) {
        const size_t n = shapes[s].rows * (shapes[s].cols ? shapes[s].cols : 1);
        for (int kind = 0; kind < 3; ++kind) {
            double *d = malloc((n ? n : 1) * sizeof *d);
            for (size_t k = 0; k < n; ++k)
                d[k] = value(kind, k, &seed);
            data[3 * s + kind] = d;
        }
    }

    hs_h5_serial_filters = true;
    write_file("h5_serial.h5", data);
    hs_h5_serial_filters = false;
#ifdef _OPENMP
    omp_set_num_threads(1);
#endif
    write_file("h5_direct_1.h5", data);
#ifdef _OPENMP
    omp_set_num_threads(3);
#endif
    write_file("h5_direct_3.h5", data);
    same_bytes("h5_serial.h5", "h5_direct_1.h5");
    same_bytes("h5_serial.h5", "h5_direct_3.h5");

    /* and the values read back */
    hs_error err = {HS_OK, ""};
    hid_t file = H5Fopen("h5_direct_3.h5", H5F_ACC_RDONLY, H5P_DEFAULT);
    CHECK(file >= 0, "cannot open h5_direct_3.h5");
    for (int s = 0; s < N_SHAPES; ++s)
        for (int kind = 0; kind < 3; ++kind) {
            char name[64];
            snprintf(name, sizeof name, "%s_%d", shapes[s].name, kind);
            double *back = NULL;
            size_t rows = 0, cols = 0;
            CHECK_OK(hs_h5_read_matrix(file, name, &back, &rows, &cols, &err), err);
            const size_t n = shapes[s].rows * (shapes[s].cols ? shapes[s].cols : 1);
            CHECK(rows == shapes[s].rows, "%s: %zu rows, wrote %zu", name, rows, shapes[s].rows);
            CHECK(back && (n == 0 || memcmp(back, data[3 * s + kind], n * sizeof *back) == 0),
                  "%s: does not read back as written", name);
            free(back);
        }
    H5Fclose(file);
    for (int k = 0; k < 3 * N_SHAPES; ++k)
        free(data[k]);
    return check_report("test_h5");
}
