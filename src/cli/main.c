/* hotspot: mesoscale shock physics of porous explosives (DESIGN §11). */
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <cjson/cJSON.h>
#include <gsl/gsl_version.h>
#include <hdf5.h>
#include <plplot.h>

#include "cli.h"
#include "hotspot/adapters/apollonius.h"
#include "hotspot/adapters/levelset.h"
#include "hotspot/gsl_errors.h"
#include "hotspot/io/h5.h"
#include "hotspot/io/outputs.h"
#include "hotspot/wide.h"
#include "revision.h"

typedef struct {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *summary;
} command;

static const command commands[] = {
    {"sample", hs_cmd_sample, "DIST.ini [-n N] [--seed S]      diameters to stdout (CSV)"},
    {"pack", hs_cmd_pack, "CONFIG.ini [-o micro.h5]        pores + voxels + stats"},
    {"slab", hs_cmd_slab, "[CONFIG.ini] [-o DIR]           the main job"},
    {"run", hs_cmd_run, "CONFIG.ini [-o run.h5]          one simulation"},
    {"reduce", hs_cmd_reduce, "run.h5 [-o DIR]                 histograms, potency, hot spots"},
    {"compare", hs_cmd_compare, "a.h5 b.h5 [-o DIR]              two runs compared (Hydro vs SGL)"},
    {"bench", hs_cmd_bench, "pack [CONFIG.ini] [-n N ...]     packing benchmark"},
    {"ensemble", hs_cmd_ensemble, "PLAN.ini -o DIR                 many members (MPI, Slurm)"},
    {"study", hs_cmd_study, "collapse [CONFIG.ini] [-o DIR]   single-pore collapse study"},
};

static void usage(FILE *out)
{
    fprintf(out,
            "hotspot %s: mesoscale shock physics of porous explosives\n"
            "usage: hotspot COMMAND [options]   (hotspot COMMAND --help for more)\n",
            HOTSPOT_VERSION);
    for (size_t k = 0; k < sizeof commands / sizeof commands[0]; ++k)
        fprintf(out, "  %-8s %s\n", commands[k].name, commands[k].summary);
}

/* The version, the source revision and the libraries: those with a
 * run-time query as linked, the others as built against. */
static void print_version(void)
{
    unsigned h5[3] = {0, 0, 0};
    H5get_libversion(&h5[0], &h5[1], &h5[2]);
    char pl[80] = "", mpi[256];
    plgver(pl);
    hs_cli_mpi_version(mpi, sizeof mpi);
    printf("hotspot %s (revision %s), built for %s, AVX-512 row kernels %s\n", HOTSPOT_VERSION,
           HOTSPOT_REVISION, HOTSPOT_ISA, hs_wide_name());
    printf("  GSL %s, HDF5 %u.%u.%u, CGAL %s, OpenVDB %s, inih r%s, PLplot %s, cJSON %s,\n"
           "  OpenMP %d, %s\n",
           gsl_version, h5[0], h5[1], h5[2], hs_cgal_version(), hs_openvdb_version(),
           HOTSPOT_INIH_VERSION, pl, cJSON_Version(), _OPENMP, mpi);
}

/* A build for x86-64-v3 (meson option isa) on a CPU without AVX2 would
 * die of an illegal instruction somewhere in the solver: say so first. */
static bool cpu_supports_build(void)
{
#if defined(__x86_64__) && defined(__GNUC__)
    __builtin_cpu_init();
    if (strcmp(HOTSPOT_ISA, "x86-64-v3") == 0)
        return __builtin_cpu_supports("x86-64-v3");
    if (strcmp(HOTSPOT_ISA, "x86-64-v2") == 0)
        return __builtin_cpu_supports("x86-64-v2");
#endif
    return true;
}

int main(int argc, char **argv)
{
    if (!cpu_supports_build()) {
        fprintf(stderr,
                "hotspot: built for %s, which this CPU does not support; rebuild with "
                "`meson configure build -Disa=baseline && ninja -C build`\n",
                HOTSPOT_ISA);
        return 1;
    }
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(stdout);
        return 0;
    }
    if (strcmp(argv[1], "--version") == 0) {
        print_version();
        return 0;
    }
    for (size_t k = 0; k < sizeof commands / sizeof commands[0]; ++k)
        if (strcmp(argv[1], commands[k].name) == 0) {
            if (!commands[k].run) {
                fprintf(stderr, "hotspot %s: this stage is not built yet\n", argv[1]);
                return 1;
            }
            hs_gsl_errors_install();
            hs_outputs_install_signal_cleanup();
            const int rc = commands[k].run(argc - 1, argv + 1);
            hs_error err;
            if (hs_gsl_error_take(&err, argv[1]))
                fprintf(stderr, "hotspot %s: warning: a library error was not handled: %s\n",
                        argv[1], err.msg);
            if (hs_h5_close_failed()) { /* see h5.h: past HDF5's exit handler */
                fflush(NULL);
                _exit(rc);
            }
            return rc;
        }
    fprintf(stderr, "hotspot: unknown command '%s' (hotspot --help lists them)\n", argv[1]);
    return 2;
}
