/* A run file reads back only when it is whole and physical (issue 15):
 * a tiny run is written, then copies of it are damaged the ways a killed
 * or corrupted run would be, and each must be refused (HS_EINPUT, a message
 * saying what is wrong), while the whole file reads and reduces. */
#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hotspot/io/run_io.h"
#include "hotspot/reduce_run.h"
#include "hotspot/run.h"

static void copy_file(const char *from, const char *to)
{
    FILE *a = fopen(from, "rb"), *b = fopen(to, "wb");
    char buf[65536];
    size_t n;
    while (a && b && (n = fread(buf, 1, sizeof buf, a)) > 0)
        fwrite(buf, 1, n, b);
    if (a)
        fclose(a);
    if (b)
        fclose(b);
}

typedef void (*damage_fn)(hid_t file);

static void drop_status(hid_t file)
{
    H5Adelete(file, "status");
}
static void drop_history(hid_t file)
{
    H5Ldelete(file, "history", H5P_DEFAULT);
}
static void set_cell(hid_t file, const char *field, double v)
{
    char path[64];
    snprintf(path, sizeof path, "snapshots/000001/%s", field);
    hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
    hid_t space = H5Dget_space(d);
    hsize_t dims[2];
    H5Sget_simple_extent_dims(space, dims, NULL);
    double *buf = malloc(dims[0] * dims[1] * sizeof *buf);
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
    buf[dims[1] + 3] = v;
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
    free(buf);
    H5Sclose(space);
    H5Dclose(d);
}
static void negative_temperature(hid_t file)
{
    set_cell(file, "temperature", -5.0);
}
static void void_fraction_seven(hid_t file)
{
    set_cell(file, "void_fraction", 7.0);
}
static void nan_density(hid_t file)
{
    set_cell(file, "density", NAN);
}

static void expect_refused(const char *name, damage_fn damage, const char *needle)
{
    char path[64];
    snprintf(path, sizeof path, "damaged-%s.h5", name);
    copy_file("whole.h5", path);
    hid_t file = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    damage(file);
    H5Fclose(file);
    hs_run_snapshot snap;
    hs_error err = {HS_OK, ""};
    const hs_status st = hs_run_read(path, -1, &snap, &err);
    CHECK(st == HS_EINPUT, "%s: read back with status %d", name, (int)st);
    CHECK(strstr(err.msg, needle) != NULL, "%s: message '%s' lacks '%s'", name, err.msg, needle);
    if (st == HS_OK)
        hs_run_snapshot_free(&snap);
    remove(path);
}

int main(void)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hs_config cfg;
    hs_error err = {HS_OK, ""};
    CHECK_OK(hs_config_init(&cfg, &err), err);
    const char *overrides[] = {
        "slab.width=0.4um", "slab.height=0.3um", "mesh.cell=20nm", "pores.distribution=none",
        "run.end=5ps",      "run.snapshots=2",   "run.threads=1"};
    for (size_t k = 0; k < sizeof overrides / sizeof overrides[0]; ++k)
        CHECK_OK(hs_config_override(&cfg, overrides[k], &err), err);
    CHECK_OK(hs_config_validate(&cfg, &err), err);
    hs_micro m;
    memset(&m, 0, sizeof m);
    m.width = cfg.slab.width;
    m.height = cfg.slab.height;
    m.periodic_x = true;
    CHECK_OK(hs_mesh_make(&m.mesh, m.width, m.height, cfg.mesh.cell, &err), err);
    const hs_run_options opt = {"whole", "test", false, false};
    hs_run_result r;
    CHECK_OK(hs_run_simulation(&cfg, &m, &opt, &r, &err), err);

    hs_run_snapshot snap;
    CHECK_OK(hs_run_read("whole.h5", -1, &snap, &err), err);
    CHECK(snap.n_snapshots == 2 && snap.status && strcmp(snap.status, "ok") == 0,
          "whole run: %ld snapshots, status %s", snap.n_snapshots, snap.status);
    hs_run_snapshot_free(&snap);

    expect_refused("status", drop_status, "the run did not finish");
    expect_refused("history", drop_history, "no /history");
    expect_refused("temperature", negative_temperature, "temperature: cell (3, 1) holds -5");
    expect_refused("void", void_fraction_seven, "void_fraction: cell (3, 1) holds 7");
    expect_refused("density", nan_density, "density: cell (3, 1) holds nan");

    /* A run that failed keeps its file and reads back, flagged incomplete. */
    copy_file("whole.h5", "failed.h5");
    hid_t file = H5Fopen("failed.h5", H5F_ACC_RDWR, H5P_DEFAULT);
    H5Adelete(file, "status");
    hid_t space = H5Screate(H5S_SCALAR), type = H5Tcopy(H5T_C_S1);
    const char *failed = "failed: step 3: guard";
    H5Tset_size(type, strlen(failed) + 1);
    hid_t a = H5Acreate2(file, "status", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, failed);
    H5Aclose(a);
    H5Tclose(type);
    H5Sclose(space);
    H5Fclose(file);
    hs_reduce_options o;
    hs_reduce_options_default(&o);
    hs_reduced_run red;
    CHECK_OK(hs_reduce_run("failed.h5", -1, &o, &red, &err), err);
    if (err.status == HS_OK) {
        char why[HS_ERROR_MSG + 128] = "";
        CHECK(hs_reduced_run_incomplete(&red, why, sizeof why), "a failed run reads as complete");
        CHECK(strstr(why, "did not finish (failed: step 3: guard)") != NULL, "why: %s", why);
        hs_reduced_run_free(&red);
    }
    CHECK_OK(hs_reduce_run("whole.h5", -1, &o, &red, &err), err);
    if (err.status == HS_OK) {
        char why[HS_ERROR_MSG + 128] = "";
        CHECK(!hs_reduced_run_incomplete(&red, why, sizeof why), "whole run incomplete: %s", why);
        hs_reduced_run_free(&red);
    }
    remove("failed.h5");
    remove("whole.h5");
    remove("whole.xdmf");
    remove("whole.config.ini");
    return check_report("run_file");
}
