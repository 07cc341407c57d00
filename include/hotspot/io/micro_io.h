/* Writing the microstructure stage's outputs (DESIGN §10): the HDF5 file
 * (root attributes, /microstructure, /mesh, /fields/void_fraction), the pore
 * list and size histogram as CSV, and reading the file back. */
#ifndef HOTSPOT_IO_MICRO_IO_H
#define HOTSPOT_IO_MICRO_IO_H

#include <hdf5.h>
#include <stdbool.h>

#include "hotspot/error.h"
#include "hotspot/microstructure.h"

/* config_text: the resolved configuration (root attribute "config"). */
hs_status hs_micro_write_h5(const char *path, const hs_micro *m, const char *config_text,
                            hs_error *err);

/* The /microstructure, /mesh and /fields groups into an open file (the
 * run file holds them too); with_void: also /fields/void_fraction. */
hs_status hs_micro_write_groups(hid_t file, const hs_micro *m, bool with_void, hs_error *err);

/* Root attributes program, version, config. */
hs_status hs_h5_root_attrs(hid_t file, const char *config_text, hs_error *err);

/* x_m,y_m,d_m,nearest_gap_m */
hs_status hs_micro_write_pores_csv(const char *path, const hs_micro *m, hs_error *err);

/* d_lo_m,d_hi_m,count,expected */
hs_status hs_micro_write_sizes_csv(const char *path, const hs_micro *m, hs_error *err);

/* Read back what hs_micro_write_h5 wrote: pores, mesh, void fraction and the
 * porosity attributes (enough for the solver and for tests). */
hs_status hs_micro_read_h5(const char *path, hs_micro *m, hs_error *err);

#endif
