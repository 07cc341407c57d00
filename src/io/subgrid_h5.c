/* The sub-grid table file (include/hotspot/subgrid.h):
 *
 *   /            attrs program = hotspot, kind = subgrid-table, version,
 *                config (the resolved INI of the study), material (its
 *                [material] lines: the provenance a run must match),
 *                porosity, cells_across, dT_min_K, slices,
 *                diameters_m [n_d], velocities_m_s [n_up], models ("hydro,sgl")
 *   /hydro, /sgl float64 [n_d n_up][COLS], row d-major: the columns of
 *                COLUMNS, then the slices' excess temperatures (K)
 *
 * Datasets carry no time stamps (hs_h5_write_matrix), so a table built
 * twice writes the same bytes. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/io/h5.h"
#include "hotspot/io/micro_io.h"
#include "hotspot/subgrid.h"

enum { FIXED = 10, COLS = FIXED + HS_SUBGRID_SLICES };
static const char COLUMNS[] = "d_m,up_m_s,pressure_Pa,bulk_T_K,area_ratio,t_arrival_s,t_close_s,"
                              "t_read_s,closed,steps,dT_K[64]";

static const char *model_key(int model)
{
    return model == HS_STRENGTH_HYDRO ? "hydro" : model == HS_STRENGTH_SGL ? "sgl" : "none";
}

void hs_subgrid_table_free(hs_subgrid_table *t)
{
    free(t->e);
    t->e = NULL;
}

hs_subgrid_entry *hs_subgrid_at(const hs_subgrid_table *t, size_t model, size_t d, size_t up)
{
    return &t->e[(model * t->n_d + d) * t->n_up + up];
}

hs_status hs_subgrid_table_write(const char *path, const hs_subgrid_table *t,
                                 const char *config_text, hs_error *err)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t file = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0)
        return hs_fail(err, HS_ERUN, "%s: cannot create HDF5 file", path);
    const size_t rows = t->n_d * t->n_up;
    double *m = malloc((rows ? rows : 1) * COLS * sizeof *m);
    hs_status st =
        m ? hs_h5_root_attrs(file, config_text, err) : hs_fail(err, HS_ERUN, "out of memory");
    char models[32] = "";
    for (size_t k = 0; k < t->n_models; ++k)
        snprintf(models + strlen(models), sizeof models - strlen(models), "%s%s", k ? "," : "",
                 model_key(t->models[k]));
    if (st == HS_OK)
        st = hs_h5_attr_text(file, "kind", "subgrid-table", err);
    if (st == HS_OK)
        st = hs_h5_attr_text(file, "material", t->material, err);
    if (st == HS_OK)
        st = hs_h5_attr_text(file, "models", models, err);
    if (st == HS_OK)
        st = hs_h5_attr_text(file, "columns", COLUMNS, err);
    if (st == HS_OK)
        st = hs_h5_attr_double(file, "porosity", t->porosity, err);
    if (st == HS_OK)
        st = hs_h5_attr_double(file, "cells_across", t->cells, err);
    if (st == HS_OK)
        st = hs_h5_attr_double(file, "dT_min_K", t->dT_min, err);
    if (st == HS_OK)
        st = hs_h5_attr_long(file, "slices", HS_SUBGRID_SLICES, err);
    if (st == HS_OK)
        st = hs_h5_attr_doubles(file, "diameters_m", t->d, t->n_d, err);
    if (st == HS_OK)
        st = hs_h5_attr_doubles(file, "velocities_m_s", t->up, t->n_up, err);
    for (size_t k = 0; st == HS_OK && k < t->n_models; ++k) {
        for (size_t r = 0; r < rows; ++r) {
            const hs_subgrid_entry *e = &t->e[k * rows + r];
            double *row = m + r * COLS;
            const double fixed[FIXED] = {e->d,
                                         e->up,
                                         e->pressure,
                                         e->bulk_T,
                                         e->area_ratio,
                                         e->t_arrival,
                                         e->t_close,
                                         e->t_read,
                                         e->closed ? 1.0 : 0.0,
                                         (double)e->steps};
            memcpy(row, fixed, sizeof fixed);
            memcpy(row + FIXED, e->dT, sizeof e->dT);
        }
        st = hs_h5_write_matrix(file, model_key(t->models[k]), m, rows, COLS, err);
    }
    free(m);
    hs_error close_err;
    if (hs_h5_close_file(file, path, "sub-grid table", &close_err) != HS_OK && st == HS_OK) {
        *err = close_err;
        return HS_ERUN;
    }
    return st == HS_OK ? HS_OK : hs_wrap(err, "%s", path);
}

static hs_status bad(hs_error *err, const char *path, const char *what)
{
    return hs_fail(err, HS_EINPUT, "%s: %s", path, what);
}

static hs_status read_array(hid_t file, const char *path, const char *name, double *out, size_t max,
                            size_t *n, hs_error *err)
{
    if (H5Aexists(file, name) <= 0)
        return hs_fail(err, HS_EINPUT, "%s: no attribute %s: not a sub-grid table", path, name);
    hid_t a = H5Aopen(file, name, H5P_DEFAULT);
    hid_t space = H5Aget_space(a);
    hssize_t count = H5Sget_simple_extent_npoints(space);
    hs_status st = HS_OK;
    if (count < 1 || (size_t)count > max)
        st = hs_fail(err, HS_EINPUT, "%s: %s has %lld values; accepted 1..%zu", path, name,
                     (long long)count, max);
    else if (H5Aread(a, H5T_NATIVE_DOUBLE, out) < 0)
        st = hs_fail(err, HS_EINPUT, "%s: cannot read %s", path, name);
    *n = count > 0 ? (size_t)count : 0;
    H5Sclose(space);
    H5Aclose(a);
    return st;
}

hs_status hs_subgrid_table_read(const char *path, hs_subgrid_table *t, hs_error *err)
{
    memset(t, 0, sizeof *t);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    if (H5Fis_hdf5(path) <= 0)
        return bad(err, path, "not an HDF5 file (or truncated, or missing)");
    hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0)
        return bad(err, path, "cannot be opened as HDF5");
    hs_error why = {HS_OK, ""};
    char *kind = hs_h5_read_attr_text(file, "kind", &why);
    char *material = kind ? hs_h5_read_attr_text(file, "material", &why) : NULL;
    char *models = material ? hs_h5_read_attr_text(file, "models", &why) : NULL;
    char *version = models ? hs_h5_read_attr_text(file, "version", &why) : NULL;
    hs_status st = HS_OK;
    long slices = 0;
    if (!version || strcmp(kind, "subgrid-table") != 0)
        st = bad(err, path, "not a hotspot sub-grid table (kind = subgrid-table)");
    if (st == HS_OK && (hs_h5_read_attr_long(file, "slices", &slices, &why) != HS_OK ||
                        slices != HS_SUBGRID_SLICES))
        st = hs_fail(err, HS_EINPUT, "%s: slices = %ld; this hotspot reads %d", path, slices,
                     HS_SUBGRID_SLICES);
    if (st == HS_OK)
        st = read_array(file, path, "diameters_m", t->d, HS_SUBGRID_MAX_D, &t->n_d, err);
    if (st == HS_OK)
        st = read_array(file, path, "velocities_m_s", t->up, HS_SUBGRID_MAX_UP, &t->n_up, err);
    if (st == HS_OK && (hs_h5_read_attr_double(file, "porosity", &t->porosity, err) ||
                        hs_h5_read_attr_double(file, "cells_across", &t->cells, err) ||
                        hs_h5_read_attr_double(file, "dT_min_K", &t->dT_min, err)))
        st = hs_wrap(err, "%s", path);
    if (st == HS_OK) {
        snprintf(t->material, sizeof t->material, "%s", material);
        snprintf(t->version, sizeof t->version, "%s", version);
        for (char *tok = strtok(models, ","); tok && t->n_models < 2; tok = strtok(NULL, ","))
            t->models[t->n_models++] =
                strcmp(tok, "sgl") == 0 ? HS_STRENGTH_SGL : HS_STRENGTH_HYDRO;
        if (!t->n_models)
            st = bad(err, path, "no models");
    }
    const size_t rows = t->n_d * t->n_up;
    if (st == HS_OK && !(t->e = calloc(rows * t->n_models, sizeof *t->e)))
        st = hs_fail(err, HS_ERUN, "out of memory");
    for (size_t k = 0; st == HS_OK && k < t->n_models; ++k) {
        double *m = NULL;
        size_t r = 0, c = 0;
        st = hs_h5_read_matrix(file, model_key(t->models[k]), &m, &r, &c, err);
        if (st == HS_OK && (r != rows || c != COLS))
            st = hs_fail(err, HS_EINPUT, "%s: /%s is %zu x %zu; expected %zu x %d", path,
                         model_key(t->models[k]), r, c, rows, COLS);
        for (size_t q = 0; st == HS_OK && q < rows; ++q) {
            const double *row = m + q * COLS;
            hs_subgrid_entry *e = &t->e[k * rows + q];
            *e = (hs_subgrid_entry){.model = t->models[k],
                                    .d = row[0],
                                    .up = row[1],
                                    .pressure = row[2],
                                    .bulk_T = row[3],
                                    .area_ratio = row[4],
                                    .t_arrival = row[5],
                                    .t_close = row[6],
                                    .t_read = row[7],
                                    .closed = row[8] != 0.0,
                                    .steps = (long)row[9]};
            memcpy(e->dT, row + FIXED, sizeof e->dT);
            if (!isfinite(e->pressure) || !isfinite(e->area_ratio))
                st = hs_fail(err, HS_EINPUT, "%s: /%s row %zu has no hot spot (pressure %g Pa)",
                             path, model_key(t->models[k]), q, e->pressure);
        }
        free(m);
    }
    free(kind);
    free(material);
    free(models);
    free(version);
    H5Fclose(file);
    if (st != HS_OK)
        hs_subgrid_table_free(t);
    return st;
}
