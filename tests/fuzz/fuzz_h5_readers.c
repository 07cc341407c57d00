/* The HDF5 readers: the run file (hs_run_read, what reduce and compare
 * read), the microstructure (hs_micro_read_h5, slab --micro) and the
 * checkpoint (hs_checkpoint_read, --restart). Bytes are not fed to HDF5's
 * own decoder (that would fuzz the library, not hotspot); the input drives
 * a writer instead, which builds a well-formed HDF5 file whose contents
 * are anything: groups and attributes present or missing, dimensions that
 * fit or not, values finite, negative, huge, NaN or infinite. The first
 * byte picks the reader. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"
#include "hotspot/config.h"
#include "hotspot/io/checkpoint_io.h"
#include "hotspot/io/h5.h"
#include "hotspot/io/micro_io.h"
#include "hotspot/io/run_io.h"

typedef struct {
    const uint8_t *data;
    size_t size, at;
} stream;

static unsigned take(stream *s)
{
    return s->at < s->size ? s->data[s->at++] : 0u;
}

/* A value: mostly plausible ones, sometimes the edges. */
static double value(stream *s)
{
    const unsigned c = take(s);
    switch (c % 16) {
    case 0:
        return NAN;
    case 1:
        return INFINITY;
    case 2:
        return -1.0;
    case 3:
        return 0.0;
    case 4:
        return 1e300;
    case 5: {
        double d = 0.0;
        for (int k = 0; k < 8; ++k)
            ((uint8_t *)&d)[k] = (uint8_t)take(s);
        return d;
    }
    case 6:
        return 2.0;
    default:
        return 300.0 + (double)c; /* a temperature, a density, a step number */
    }
}

static long integer(stream *s)
{
    const unsigned c = take(s);
    return c < 200 ? (long)(c % 8) : c < 250 ? -(long)(c % 4) - 1 : (long)1 << (c - 200);
}

static void matrix(stream *s, hid_t loc, const char *name, size_t rows, size_t cols)
{
    if (take(s) % 8 == 0) /* missing */
        return;
    if (take(s) % 8 == 0) /* another shape */
        rows = take(s) % 6, cols = take(s) % 4 == 0 ? 0 : take(s) % 9;
    const size_t n = rows * (cols ? cols : 1);
    double *v = malloc((n ? n : 1) * sizeof *v);
    const double fill = value(s);
    for (size_t k = 0; k < n; ++k)
        v[k] = take(s) % 4 == 0 ? value(s) : fill;
    hs_error ignored;
    hs_h5_write_matrix(loc, name, v, rows, cols, &ignored);
    free(v);
}

static void attr_long(stream *s, hid_t loc, const char *name, long usual)
{
    hs_error ignored;
    const unsigned c = take(s) % 8;
    if (c == 0)
        return;
    if (c == 1)
        hs_h5_attr_double(loc, name, value(s), &ignored); /* the wrong type */
    else
        hs_h5_attr_long(loc, name, c == 2 ? integer(s) : usual, &ignored);
}

static void attr_double(stream *s, hid_t loc, const char *name, double usual)
{
    hs_error ignored;
    const unsigned c = take(s) % 8;
    if (c == 0)
        return;
    if (c == 1)
        hs_h5_attr_text(loc, name, "text", &ignored);
    else
        hs_h5_attr_double(loc, name, c == 2 ? value(s) : usual, &ignored);
}

static void attr_text(stream *s, hid_t loc, const char *name, const char *usual)
{
    hs_error ignored;
    const unsigned c = take(s) % 8;
    if (c == 0)
        return;
    if (c == 1) {
        char text[32];
        size_t n = 0;
        while (n < sizeof text - 1 && s->at < s->size && s->data[s->at] != 0)
            text[n++] = (char)take(s);
        text[n] = '\0';
        hs_h5_attr_text(loc, name, text, &ignored);
    } else if (c == 2)
        hs_h5_attr_long(loc, name, 7, &ignored);
    else
        hs_h5_attr_text(loc, name, usual, &ignored);
}

static hid_t group(stream *s, hid_t loc, const char *name)
{
    if (take(s) % 16 == 0)
        return -1;
    return H5Gcreate2(loc, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
}

enum { NX = 4, NY = 3 };
static const char *const SNAPSHOT_FIELDS[] = {"temperature",  "void_fraction", "density", "shocked",
                                              "heat_plastic", "heat_viscous",  "pressure"};

/* The file, from the stream: what any of the three readers looks for. */
static void write_file(stream *s, const char *path, const char *config, hs_solver *solver)
{
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0)
        return;
    attr_text(s, f, "program", "hotspot");
    attr_text(s, f, "version", HOTSPOT_VERSION);
    attr_text(s, f, "format", "hotspot checkpoint 1");
    attr_text(s, f, "config", config);
    attr_text(s, f, "status", take(s) % 2 ? "ok" : "failed: a guard");
    attr_long(s, f, "arrival_snapshot", 0);
    attr_double(s, f, "shock_arrival_s", 1e-9);
    attr_long(s, f, "periodic_x", 1);
    hid_t g = group(s, f, "mesh");
    if (g >= 0) {
        attr_long(s, g, "nx", NX);
        attr_long(s, g, "ny", NY);
        attr_double(s, g, "dx_m", 1e-8);
        H5Gclose(g);
    }
    if ((g = group(s, f, "fields")) >= 0) {
        matrix(s, g, "void_fraction", NY, NX);
        H5Gclose(g);
    }
    if ((g = group(s, f, "microstructure")) >= 0) {
        static const char *const names[] = {"width_m", "height_m", "porosity_target",
                                            "porosity_packed", "porosity_resolved"};
        for (size_t k = 0; k < 5; ++k)
            attr_double(s, g, names[k], k < 2 ? 4e-8 : 0.05);
        attr_long(s, g, "seed", 1);
        matrix(s, g, "pores", 1 + take(s) % 3, 3);
        H5Gclose(g);
    }
    if ((g = group(s, f, "snapshots")) >= 0) {
        const unsigned n = take(s) % 4;
        for (unsigned k = 0; k < n; ++k) {
            char name[32];
            snprintf(name, sizeof name, "%06u", take(s) % 8 == 0 ? k + 1 : k);
            hid_t snap = H5Gcreate2(g, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
            if (snap < 0)
                continue;
            attr_double(s, snap, "time_s", 1e-10 * k);
            for (size_t q = 0; q < sizeof SNAPSHOT_FIELDS / sizeof *SNAPSHOT_FIELDS; ++q)
                matrix(s, snap, SNAPSHOT_FIELDS[q], NY, NX);
            H5Gclose(snap);
        }
        H5Gclose(g);
    }
    matrix(s, f, "history", 1 + take(s) % 3, HS_HISTORY_COLUMNS);
    if (solver && (g = group(s, f, "state")) >= 0) {
        double scalars[HS_STATE_SCALARS];
        hs_solver_state_get(solver, scalars);
        for (int k = 0; k < HS_STATE_SCALARS; ++k)
            attr_double(s, g, hs_state_scalar_names[k], scalars[k]);
        attr_long(s, g, "next_snapshot", 1);
        attr_double(s, g, "wall_s", 1.0);
        attr_long(s, g, "nx", NX);
        attr_long(s, g, "ny", NY);
        const char *names[HS_STATE_ARRAYS];
        double *arrays[HS_STATE_ARRAYS];
        size_t counts[HS_STATE_ARRAYS];
        const size_t n = hs_solver_state_arrays(solver, names, arrays, counts);
        for (size_t k = 0; k < n; ++k)
            matrix(s, g, names[k], counts[k], 0);
        matrix(s, g, "history", (size_t)solver->step, HS_HISTORY_COLUMNS);
        H5Gclose(g);
    }
    H5Fclose(f);
}

/* A 4 x 3 cell scene without pores, for the checkpoint reader. */
static hs_solver *scene(char **config)
{
    static hs_solver s;
    static char *echo;
    static int done;
    if (!done) {
        hs_config cfg;
        hs_error err;
        hs_mesh mesh;
        if (hs_config_init(&cfg, &err) != HS_OK ||
            hs_config_override(&cfg, "slab.width=40nm", &err) != HS_OK ||
            hs_config_override(&cfg, "slab.height=30nm", &err) != HS_OK ||
            hs_config_override(&cfg, "mesh.cell=10nm", &err) != HS_OK ||
            hs_config_override(&cfg, "pores.distribution=none", &err) != HS_OK ||
            hs_config_validate(&cfg, &err) != HS_OK ||
            hs_mesh_make(&mesh, cfg.slab.width, cfg.slab.height, cfg.mesh.cell, &err) != HS_OK ||
            hs_solver_init(&s, &cfg, &mesh, NULL, &err) != HS_OK)
            abort();
        echo = hs_config_echo(&cfg);
        done = 1;
    }
    *config = echo;
    return &s;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_init();
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    stream s = {data, size, 0};
    char *config;
    hs_solver *solver = scene(&config);
    const unsigned which = take(&s) % 3;
    static char path[64], run_path[64];
    const char *dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp"; /* memory: faster */
    snprintf(path, sizeof path, "%s/hotspot-fuzz-%ld.h5", dir, (long)getpid());
    write_file(&s, path, config, which == 2 ? solver : NULL);
    hs_error err;
    if (which == 0) {
        hs_run_snapshot snap;
        if (hs_run_read(path, (long)(int8_t)take(&s), &snap, &err) == HS_OK)
            hs_run_snapshot_free(&snap);
    } else if (which == 1) {
        hs_micro m;
        if (hs_micro_read_h5(path, &m, &err) == HS_OK)
            hs_micro_free(&m);
    } else {
        static double void0[NX * NY];
        hs_micro m;
        memset(&m, 0, sizeof m);
        m.mesh = solver->f.mesh;
        m.void_fraction = void0;
        snprintf(run_path, sizeof run_path, "%s/hotspot-fuzz-%ld.run.h5", dir, (long)getpid());
        hs_run_file rf;
        if (hs_run_file_open(&rf, run_path, config, &m, NULL, &err) == HS_OK) {
            hs_checkpoint_loop loop;
            if (hs_checkpoint_read(path, config, solver, &rf, &loop, &err) == HS_OK)
                free(loop.history);
            hs_run_file_close(&rf, NULL, 0, "fuzz", &err);
        }
    }
    hs_error ignored;
    hs_gsl_error_take(&ignored, "fuzz");
    return 0;
}
