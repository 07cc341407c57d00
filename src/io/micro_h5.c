/* The microstructure HDF5 file (DESIGN §10). Besides the contract's
 * attributes and datasets it stores the report: pores placed and rejected,
 * the size histogram against the target, and nearest-surface gaps. */
#include <hdf5.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/io/h5.h"
#include "hotspot/io/micro_io.h"

#define TRY(call)                                                                                  \
    do {                                                                                           \
        if ((st = (call)) != HS_OK)                                                                \
            goto done;                                                                             \
    } while (0)

hs_status hs_micro_write_groups(hid_t file, const hs_micro *m, bool with_void, hs_error *err)
{
    hid_t micro = -1, mesh = -1, fields = -1;
    double *rows = NULL;
    hs_status st = HS_OK;
    micro = H5Gcreate2(file, "microstructure", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    TRY(hs_h5_attr_double(micro, "width_m", m->width, err));
    TRY(hs_h5_attr_double(micro, "height_m", m->height, err));
    TRY(hs_h5_attr_double(micro, "porosity_target", m->porosity_target, err));
    TRY(hs_h5_attr_double(micro, "porosity_packed", m->porosity_packed, err));
    TRY(hs_h5_attr_double(micro, "porosity_resolved", m->porosity_resolved, err));
    TRY(hs_h5_attr_double(micro, "porosity_voxel", m->porosity_voxel, err));
    TRY(hs_h5_attr_long(micro, "seed", (long)m->seed, err));
    TRY(hs_h5_attr_text(micro, "distribution",
                        m->dist.text ? m->dist.text : m->n ? "(pore list)" : "(none)", err));
    TRY(hs_h5_attr_long(micro, "pores_placed", (long)m->n, err));
    TRY(hs_h5_attr_long(micro, "trials", (long)m->trials, err));
    TRY(hs_h5_attr_long(micro, "rejected", (long)m->rejected, err));
    TRY(hs_h5_attr_long(micro, "pores_subgrid", (long)m->voxel.n_subgrid, err));
    TRY(hs_h5_attr_double(micro, "ks_distance", m->stats.ks_distance, err));
    TRY(hs_h5_attr_double(micro, "gap_min_m", m->stats.gap_min, err));
    TRY(hs_h5_attr_double(micro, "gap_median_m", m->stats.gap_median, err));
    TRY(hs_h5_attr_double(micro, "gap_mean_m", m->stats.gap_mean, err));
    TRY(hs_h5_attr_double(micro, "mean_neighbours", m->stats.graph.mean_degree, err));

    rows = malloc((m->n ? m->n : 1) * 3 * sizeof *rows);
    for (size_t k = 0; k < m->n; ++k) {
        rows[3 * k] = m->pores[k].x;
        rows[3 * k + 1] = m->pores[k].y;
        rows[3 * k + 2] = m->pores[k].r;
    }
    TRY(hs_h5_write_matrix(micro, "pores", rows, m->n, 3, err));
    if (m->nearest_gap)
        TRY(hs_h5_write_matrix(micro, "nearest_gap_m", m->nearest_gap, m->n, 0, err));
    double hist[HS_SIZE_BINS * 4];
    for (size_t b = 0; b < m->stats.n_bins; ++b) {
        hist[4 * b] = m->stats.bin_lo[b];
        hist[4 * b + 1] = m->stats.bin_hi[b];
        hist[4 * b + 2] = m->stats.count[b];
        hist[4 * b + 3] = m->stats.expected[b];
    }
    if (m->stats.n_bins)
        TRY(hs_h5_write_matrix(micro, "size_histogram", hist, m->stats.n_bins, 4, err));

    mesh = H5Gcreate2(file, "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    TRY(hs_h5_attr_long(mesh, "nx", (long)m->mesh.nx, err));
    TRY(hs_h5_attr_long(mesh, "ny", (long)m->mesh.ny, err));
    TRY(hs_h5_attr_double(mesh, "dx_m", m->mesh.dx, err));
    TRY(hs_h5_attr_doubles(mesh, "origin_m", m->mesh.origin, 2, err));

    fields = H5Gcreate2(file, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (with_void && m->void_fraction)
        TRY(hs_h5_write_matrix(fields, "void_fraction", m->void_fraction, m->mesh.ny, m->mesh.nx,
                               err));
done:
    free(rows);
    if (fields >= 0)
        H5Gclose(fields);
    if (mesh >= 0)
        H5Gclose(mesh);
    if (micro >= 0)
        H5Gclose(micro);
    return st;
}

hs_status hs_h5_root_attrs(hid_t file, const char *config_text, hs_error *err)
{
    hs_status st = hs_h5_attr_text(file, "program", "hotspot", err);
    if (st == HS_OK)
        st = hs_h5_attr_text(file, "version", HOTSPOT_VERSION, err);
    if (st == HS_OK)
        st = hs_h5_attr_text(file, "config", config_text ? config_text : "", err);
    return st;
}

hs_status hs_micro_write_h5(const char *path, const hs_micro *m, const char *config_text,
                            hs_error *err)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t file = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0)
        return hs_fail(err, HS_ERUN, "%s: cannot create HDF5 file", path);
    hs_status st = hs_h5_root_attrs(file, config_text, err);
    if (st == HS_OK)
        st = hs_micro_write_groups(file, m, true, err);
    hs_error close_err;
    if (hs_h5_close_file(file, path, "microstructure", &close_err) != HS_OK && st == HS_OK) {
        *err = close_err;
        return HS_ERUN;
    }
    if (st != HS_OK)
        hs_wrap(err, "%s", path);
    return st;
}

hs_status hs_micro_read_h5(const char *path, hs_micro *m, hs_error *err)
{
    memset(m, 0, sizeof *m);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    if (H5Fis_hdf5(path) <= 0)
        return hs_fail(err, HS_EINPUT, "%s: not an HDF5 file", path);
    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0)
        return hs_fail(err, HS_EINPUT, "%s: cannot open", path);
    hid_t micro = -1, mesh = -1;
    double *rows = NULL;
    size_t nr = 0, nc = 0;
    long nx = 0, ny = 0, seed = 0;
    hs_status st = HS_OK;
    if (H5Lexists(file, "microstructure", H5P_DEFAULT) <= 0 ||
        H5Lexists(file, "mesh", H5P_DEFAULT) <= 0) {
        st = hs_fail(err, HS_EINPUT, "not a hotspot microstructure (no /microstructure, /mesh)");
        goto done;
    }
    micro = H5Gopen2(file, "microstructure", H5P_DEFAULT);
    mesh = H5Gopen2(file, "mesh", H5P_DEFAULT);
    TRY(hs_h5_read_attr_double(micro, "width_m", &m->width, err));
    TRY(hs_h5_read_attr_double(micro, "height_m", &m->height, err));
    TRY(hs_h5_read_attr_double(micro, "porosity_target", &m->porosity_target, err));
    TRY(hs_h5_read_attr_double(micro, "porosity_packed", &m->porosity_packed, err));
    TRY(hs_h5_read_attr_double(micro, "porosity_resolved", &m->porosity_resolved, err));
    TRY(hs_h5_read_attr_long(micro, "seed", &seed, err));
    m->seed = (unsigned long)seed;
    TRY(hs_h5_read_matrix(micro, "pores", &rows, &nr, &nc, err));
    if (nc != 3) {
        st = hs_fail(err, HS_EINPUT, "/microstructure/pores has %zu columns, expected 3", nc);
        goto done;
    }
    /* what no packing writes: the file is corrupt, or not what it claims */
    if (!(m->width > 0.0 && isfinite(m->width) && m->height > 0.0 && isfinite(m->height))) {
        st = hs_fail(err, HS_EINPUT, "/microstructure: width_m %g, height_m %g: not a slab",
                     m->width, m->height);
        goto done;
    }
    for (size_t k = 0; k < nr; ++k) {
        const double *p = &rows[3 * k];
        if (!(isfinite(p[0]) && isfinite(p[1]) && p[2] > 0.0 && isfinite(p[2]))) {
            st = hs_fail(err, HS_EINPUT, "/microstructure/pores row %zu: (%g, %g, %g) is not a pore",
                         k, p[0], p[1], p[2]);
            goto done;
        }
    }
    m->n = nr;
    m->pores = malloc((nr ? nr : 1) * sizeof *m->pores);
    if (!m->pores) {
        st = hs_fail(err, HS_ERUN, "out of memory for %zu pores", nr);
        goto done;
    }
    memcpy(m->pores, rows, nr * sizeof *m->pores);
    TRY(hs_h5_read_attr_long(mesh, "nx", &nx, err));
    TRY(hs_h5_read_attr_long(mesh, "ny", &ny, err));
    TRY(hs_h5_read_attr_double(mesh, "dx_m", &m->mesh.dx, err));
    if (nx <= 0 || ny <= 0 || !(m->mesh.dx > 0.0 && isfinite(m->mesh.dx))) {
        st = hs_fail(err, HS_EINPUT, "/mesh: %ld x %ld cells of %g m is not a mesh", nx, ny,
                     m->mesh.dx);
        goto done;
    }
    m->mesh.nx = (size_t)nx;
    m->mesh.ny = (size_t)ny;
    if (H5Lexists(file, "fields", H5P_DEFAULT) > 0) {
        hid_t fields = H5Gopen2(file, "fields", H5P_DEFAULT);
        st = hs_h5_read_matrix(fields, "void_fraction", &m->void_fraction, &nr, &nc, err);
        H5Gclose(fields);
        if (st == HS_OK && (nr != m->mesh.ny || nc != m->mesh.nx))
            st = hs_fail(err, HS_EINPUT, "void_fraction is %zu x %zu, mesh says %zu x %zu", nr, nc,
                         m->mesh.ny, m->mesh.nx);
        for (size_t c = 0; st == HS_OK && c < nr * nc; ++c)
            if (!(m->void_fraction[c] >= 0.0 && m->void_fraction[c] <= 1.0))
                st = hs_fail(err, HS_EINPUT,
                             "/fields/void_fraction: cell (%zu, %zu) holds %g, outside [0, 1]",
                             c % nc, c / nc, m->void_fraction[c]);
    }
done:
    free(rows);
    if (mesh >= 0)
        H5Gclose(mesh);
    if (micro >= 0)
        H5Gclose(micro);
    H5Fclose(file);
    if (st != HS_OK) {
        hs_wrap(err, "%s", path);
        hs_micro_free(m);
    }
    return st;
}
