/* Mesh construction: a whole number of square cells across the slab. */
#include "hotspot/mesh.h"

#include <math.h>

hs_status hs_mesh_make(hs_mesh *m, double width, double height, double cell, hs_error *err)
{
    const double fx = width / cell, fy = height / cell;
    const double nx = round(fx), ny = round(fy);
    if (fabs(fx - nx) > 1e-6 || fabs(fy - ny) > 1e-6 || nx < 1 || ny < 1)
        return hs_fail(err, HS_EINPUT,
                       "the slab (%g x %g m) is not a whole number of %g m cells (%.4f x %.4f)",
                       width, height, cell, fx, fy);
    if (nx * ny > 4e9)
        return hs_fail(err, HS_EINPUT, "%.0f x %.0f cells is beyond this build's limit", nx, ny);
    m->nx = (size_t)nx;
    m->ny = (size_t)ny;
    m->dx = cell;
    m->origin[0] = 0.0;
    m->origin[1] = 0.0;
    return HS_OK;
}
