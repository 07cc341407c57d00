/* Small HDF5 helpers for the data contract (DESIGN §10): chunked, deflated
 * float64 datasets and scalar or text attributes, each returning a status. */
#ifndef HOTSPOT_IO_H5_H
#define HOTSPOT_IO_H5_H

#include <hdf5.h>
#include <stdbool.h>
#include <stddef.h>

#include "hotspot/error.h"

/* A rows x cols float64 dataset (cols = 0: one-dimensional, rows long). */
/* true: let HDF5 run the filters (on one core); for test_h5, which checks
 * that both ways write the same bytes. */
extern bool hs_h5_serial_filters;
hs_status hs_h5_write_matrix(hid_t loc, const char *name, const double *data, size_t rows,
                             size_t cols, hs_error *err);
/* n datasets of the same shape, names[k] holding data[k]: their chunks are
 * compressed on every thread together. */
hs_status hs_h5_write_matrices(hid_t loc, size_t n, const char *const *names,
                               const double *const *data, size_t rows, size_t cols, hs_error *err);
hs_status hs_h5_attr_double(hid_t obj, const char *name, double value, hs_error *err);
hs_status hs_h5_attr_doubles(hid_t obj, const char *name, const double *values, size_t n,
                             hs_error *err);
hs_status hs_h5_attr_long(hid_t obj, const char *name, long value, hs_error *err);
hs_status hs_h5_attr_text(hid_t obj, const char *name, const char *text, hs_error *err);

/* Readers, for tests and for later stages (reduce reads outputs). */
hs_status hs_h5_read_matrix(hid_t loc, const char *name, double **data, size_t *rows, size_t *cols,
                            hs_error *err);
hs_status hs_h5_read_attr_double(hid_t obj, const char *name, double *value, hs_error *err);
hs_status hs_h5_read_attr_long(hid_t obj, const char *name, long *value, hs_error *err);
/* malloc'd text, NULL on failure. */
char *hs_h5_read_attr_text(hid_t obj, const char *name, hs_error *err);

/* H5Fclose of a file written at path (what = "run file", ...): HS_ERUN when
 * the last writes failed (disk full, a file-size limit). HDF5 1.10 keeps
 * such a file open and, at exit, closes it again and crashes inside
 * H5F__close_cb: hs_h5_close_failed then tells main to end the program
 * with _exit, past HDF5's exit handler. */
hs_status hs_h5_close_file(hid_t file, const char *path, const char *what, hs_error *err);
bool hs_h5_close_failed(void);

#endif
