/* The microstructure stage end to end on a small slab: build, write the
 * HDF5 file, read it back, and check the contract's names and values. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hotspot/config.h"
#include "hotspot/io/h5.h"
#include "hotspot/io/micro_io.h"
#include "hotspot/io/xdmf.h"
#include "hotspot/microstructure.h"

int main(void)
{
    hs_error err = {HS_OK, ""};
    hs_config cfg;
    CHECK_OK(hs_config_init(&cfg, &err), err);
    CHECK_OK(hs_config_override(&cfg, "slab.width=3 um", &err), err);
    CHECK_OK(hs_config_override(&cfg, "slab.height=4 um", &err), err);
    CHECK_OK(hs_config_override(&cfg, "pores.seed=7", &err), err);
    CHECK_OK(hs_config_validate(&cfg, &err), err);
    hs_micro m;
    CHECK_OK(hs_micro_build(&cfg, NULL, &m, &err), err);
    CHECK(m.mesh.nx == 150 && m.mesh.ny == 200, "mesh %zu x %zu", m.mesh.nx, m.mesh.ny);
    CHECK(fabs(m.porosity_packed - 0.05) < 1e-3, "packed porosity %g", m.porosity_packed);
    CHECK(fabs(m.porosity_voxel / m.porosity_packed - 1.0) < 5e-3, "voxel porosity %g vs %g",
          m.porosity_voxel, m.porosity_packed);
    CHECK(m.stats.graph.n_hidden == 0 && m.stats.gap_min >= 0.0, "CGAL: no overlap");
    CHECK(m.stats.n_bins > 0 && m.stats.ks_distance > 0.0 && m.stats.ks_distance < 0.2,
          "size histogram, KS %g", m.stats.ks_distance);
    double counted = 0.0;
    for (size_t b = 0; b < m.stats.n_bins; ++b)
        counted += m.stats.count[b];
    CHECK_NEAR(counted, (double)m.n, 0.0);

    char *config_text = hs_config_echo(&cfg);
    CHECK_OK(hs_micro_write_h5("micro-test.h5", &m, config_text, &err), err);
    hs_micro back;
    CHECK_OK(hs_micro_read_h5("micro-test.h5", &back, &err), err);
    CHECK(back.n == m.n && memcmp(back.pores, m.pores, m.n * sizeof *m.pores) == 0,
          "pores round trip");
    CHECK(back.mesh.nx == m.mesh.nx && back.mesh.ny == m.mesh.ny && back.mesh.dx == m.mesh.dx,
          "mesh round trip");
    CHECK(memcmp(back.void_fraction, m.void_fraction,
                 hs_mesh_cells(&m.mesh) * sizeof *m.void_fraction) == 0,
          "void fraction round trip");
    CHECK(back.seed == 7 && back.porosity_target == m.porosity_target, "attributes round trip");

    /* Contract names, read with plain HDF5 calls. */
    hid_t f = H5Fopen("micro-test.h5", H5F_ACC_RDONLY, H5P_DEFAULT);
    char *stored = hs_h5_read_attr_text(f, "config", &err);
    CHECK(stored && strcmp(stored, config_text) == 0, "root attribute config = resolved INI");
    free(stored);
    char *program = hs_h5_read_attr_text(f, "program", &err);
    CHECK(program && strcmp(program, "hotspot") == 0, "program attribute");
    free(program);
    hid_t g = H5Gopen2(f, "microstructure", H5P_DEFAULT);
    const char *attrs[] = {"width_m",           "height_m", "porosity_target", "porosity_packed",
                           "porosity_resolved", "seed",     "distribution"};
    for (size_t k = 0; k < sizeof attrs / sizeof attrs[0]; ++k)
        CHECK(H5Aexists(g, attrs[k]) > 0, "/microstructure@%s", attrs[k]);
    H5Gclose(g);
    CHECK(H5Lexists(f, "/fields/void_fraction", H5P_DEFAULT) > 0, "/fields/void_fraction");
    hid_t mesh = H5Gopen2(f, "mesh", H5P_DEFAULT);
    CHECK(H5Aexists(mesh, "origin_m") > 0 && H5Aexists(mesh, "dx_m") > 0, "/mesh attributes");
    H5Gclose(mesh);
    H5Fclose(f);
    free(config_text);

    /* A truncated file is refused with a message, not a crash. */
    FILE *full = fopen("micro-test.h5", "rb");
    FILE *cut = fopen("micro-cut.h5", "wb");
    char buf[4096];
    size_t got = fread(buf, 1, sizeof buf, full);
    fwrite(buf, 1, got, cut);
    fclose(full);
    fclose(cut);
    hs_micro bad;
    CHECK(hs_micro_read_h5("micro-cut.h5", &bad, &err) == HS_EINPUT, "truncated file refused");
    CHECK(hs_micro_read_h5("no-such.h5", &bad, &err) == HS_EINPUT, "missing file refused");

    /* Values no packing writes are refused, naming them: a pore with a NaN
     * radius, a mesh of no cells, a void fraction outside [0, 1]. */
    struct {
        double r;
        long nx;
        double vf;
        const char *needle;
    } corrupt[] = {{NAN, 150, 0.5, "/microstructure/pores row 0"},
                   {-1e-9, 150, 0.5, "/microstructure/pores row 0"},
                   {m.pores[0].r, -3, 0.5, "/mesh: -3 x 200 cells"},
                   {m.pores[0].r, 150, 7.0, "/fields/void_fraction: cell (0, 0) holds 7"}};
    for (size_t k = 0; k < sizeof corrupt / sizeof corrupt[0]; ++k) {
        hs_micro c = m;
        hs_pore pores[1] = {m.pores[0]};
        pores[0].r = corrupt[k].r;
        c.pores = pores;
        c.n = 1;
        c.mesh.nx = (size_t)corrupt[k].nx;
        c.void_fraction = calloc(hs_mesh_cells(&m.mesh), sizeof(double));
        c.void_fraction[0] = corrupt[k].vf;
        hid_t w = H5Fcreate("micro-bad.h5", H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        hs_h5_root_attrs(w, "", &err);
        c.mesh.nx = 150; /* the fields' shape; the attribute below says otherwise */
        hs_micro_write_groups(w, &c, true, &err);
        hid_t g2 = H5Gopen2(w, "mesh", H5P_DEFAULT);
        H5Adelete(g2, "nx");
        hs_h5_attr_long(g2, "nx", corrupt[k].nx, &err);
        H5Gclose(g2);
        H5Fclose(w);
        free(c.void_fraction);
        hs_error why = {HS_OK, ""};
        CHECK(hs_micro_read_h5("micro-bad.h5", &bad, &why) == HS_EINPUT &&
                  strstr(why.msg, corrupt[k].needle),
              "corrupt microstructure %zu: '%s' lacks '%s'", k, why.msg, corrupt[k].needle);
    }
    remove("micro-bad.h5");

    /* XDMF: a one-cell-thick 3D mesh over the slab, cells matching the mesh. */
    static const char *const fields[] = {"void_fraction"};
    const hs_xdmf_step step = {0.0, "/fields", fields, 1};
    CHECK_OK(hs_xdmf_write("micro-test.xdmf", "micro-test.h5", &m.mesh, &step, 1, &err), err);
    FILE *x = fopen("micro-test.xdmf", "r");
    char xml[8192];
    const size_t n = fread(xml, 1, sizeof xml - 1, x);
    xml[n] = '\0';
    fclose(x);
    CHECK(strstr(xml, "TopologyType=\"3DCoRectMesh\" Dimensions=\"2 201 151\""), "topology");
    CHECK(strstr(xml, "Dimensions=\"1 200 150\""), "cell data dims");
    CHECK(strstr(xml, "micro-test.h5:/fields/void_fraction"), "dataset path");
    remove("micro-test.h5");
    remove("micro-cut.h5");
    remove("micro-test.xdmf");
    hs_micro_free(&m);
    hs_micro_free(&back);
    return check_report("micro_h5");
}
