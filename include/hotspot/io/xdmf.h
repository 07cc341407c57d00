/* XDMF sidecars that ParaView and VisIt open (DESIGN §10): the slab as a
 * one-cell-thick 3D co-rectilinear mesh in the X-Y plane, cell-centred
 * attributes read from the [ny][nx] HDF5 datasets through hyperslabs. */
#ifndef HOTSPOT_IO_XDMF_H
#define HOTSPOT_IO_XDMF_H

#include <stddef.h>

#include "hotspot/error.h"
#include "hotspot/mesh.h"

typedef struct {
    double time;               /* s */
    const char *group;         /* HDF5 group holding the fields, e.g. "/fields" */
    const char *const *fields; /* dataset names in that group */
    size_t n_fields;
} hs_xdmf_step;

/* Write path (the .xdmf) pointing at h5_name (a path relative to it).
 * One step: a uniform grid; several: a temporal collection. */
hs_status hs_xdmf_write(const char *path, const char *h5_name, const hs_mesh *mesh,
                        const hs_xdmf_step *steps, size_t n_steps, hs_error *err);

#endif
