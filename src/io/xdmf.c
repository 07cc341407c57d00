/* XDMF 2 writer: see include/hotspot/io/xdmf.h.
 * The mesh is 3DCoRectMesh with (z, y, x) node counts (2, ny+1, nx+1), so
 * the slab lies in the X-Y plane (a 2DCoRectMesh lands in Y-Z in ParaView).
 * Each attribute names the [ny][nx] dataset with the 3D dimensions
 * [1][ny][nx]: checked in ParaView 5.11 with both its Xdmf2 and Xdmf3
 * readers (a HyperSlab wrapper loses the array in Xdmf3; plain 2D
 * dimensions fail in Xdmf2). */
#include "hotspot/io/xdmf.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

static void write_grid(FILE *f, const char *indent, const char *h5, const hs_mesh *m,
                       const hs_xdmf_step *s, size_t index, int timed)
{
    fprintf(f, "%s<Grid Name=\"slab_%06zu\" GridType=\"Uniform\">\n", indent, index);
    if (timed)
        fprintf(f, "%s  <Time Value=\"%.17g\"/>\n", indent, s->time);
    fprintf(f, "%s  <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"2 %zu %zu\"/>\n", indent,
            m->ny + 1, m->nx + 1);
    fprintf(f, "%s  <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n", indent);
    fprintf(f,
            "%s    <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" "
            "Format=\"XML\">0 %.17g %.17g</DataItem>\n",
            indent, m->origin[1], m->origin[0]);
    fprintf(f,
            "%s    <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" "
            "Format=\"XML\">%.17g %.17g %.17g</DataItem>\n",
            indent, m->dx, m->dx, m->dx);
    fprintf(f, "%s  </Geometry>\n", indent);
    for (size_t k = 0; k < s->n_fields; ++k) {
        fprintf(f,
                "%s  <Attribute Name=\"%s\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
                "%s    <DataItem Dimensions=\"1 %zu %zu\" NumberType=\"Float\" Precision=\"8\" "
                "Format=\"HDF\">%s:%s/%s</DataItem>\n"
                "%s  </Attribute>\n",
                indent, s->fields[k], indent, m->ny, m->nx, h5, s->group, s->fields[k], indent);
    }
    fprintf(f, "%s</Grid>\n", indent);
}

hs_status hs_xdmf_write(const char *path, const char *h5_name, const hs_mesh *mesh,
                        const hs_xdmf_step *steps, size_t n_steps, hs_error *err)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return hs_fail(err, HS_ERUN, "%s: cannot write: %s", path, strerror(errno));
    fprintf(f, "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
               "<Xdmf Version=\"2.0\">\n  <Domain>\n");
    if (n_steps == 1) {
        write_grid(f, "    ", h5_name, mesh, &steps[0], 0, 0);
    } else {
        fprintf(f, "    <Grid Name=\"series\" GridType=\"Collection\" "
                   "CollectionType=\"Temporal\">\n");
        for (size_t k = 0; k < n_steps; ++k)
            write_grid(f, "      ", h5_name, mesh, &steps[k], k, 1);
        fprintf(f, "    </Grid>\n");
    }
    fprintf(f, "  </Domain>\n</Xdmf>\n");
    const bool failed = ferror(f) != 0;
    if (fclose(f) != 0 || failed)
        return hs_fail(err, HS_ERUN, "%s: write failed: %s", path, strerror(errno));
    return HS_OK;
}
