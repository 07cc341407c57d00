/* Determinism (DESIGN §12): the same configuration gives bitwise identical
 * fields on a rerun with the same thread count, and (every loop writes its
 * own cells; sums run in a fixed order) with a different one; for each
 * strength model. Three threads give each middle block of rows two
 * neighbours (the momentum sweep's pipelines, remap_momentum.c and
 * remap_return.c), and a solver made for one thread but run on three takes
 * the x sweep's work rows from the mesh's arrays instead of its threads'
 * buffers. Where the
 * CPU runs the AVX-512 copies of the row kernels (include/hotspot/wide.h),
 * the build's own copies give bitwise the same fields too. */
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "hotspot/wide.h"
#include "solver_scene.h"

/* A run made with made_for threads and stepped on threads. */
static double *run(int made_for, int threads, const char *model)
{
#ifdef _OPENMP
    omp_set_num_threads(made_for);
#else
    (void)made_for;
    (void)threads;
#endif
    const char *ov[] = {"slab.width=0.2 um", "slab.height=0.3 um", "mesh.cell=5 nm",
                        "region.pore.shape=circle", "region.pore.cx=0.1 um",
                        "region.pore.cy=0.12 um", "region.pore.r=30 nm",
                        "region.pore.material=void", model, NULL};
    hs_config cfg;
    if (scene_config(&cfg, ov))
        return NULL;
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, 0.2e-6, 0.3e-6, 5e-9, &err), err);
    hs_solver s;
    CHECK_OK(hs_solver_init(&s, &cfg, &m, NULL, &err), err);
#ifdef _OPENMP
    omp_set_num_threads(threads);
#endif
    CHECK_OK(scene_run(&s, 0.05e-9, &err), err);
    const size_t cells = hs_mesh_cells(&m);
    double *out = malloc((size_t)HS_OUT_COUNT * cells * sizeof *out);
    for (int k = 0; k < HS_OUT_COUNT; ++k)
        hs_solver_output(&s, (hs_output_field)k, out + (size_t)k * cells);
    hs_solver_free(&s);
    return out;
}

int main(void)
{
    const size_t bytes = (size_t)HS_OUT_COUNT * 40 * 60 * sizeof(double);
    static const char *const models[] = {"run.strength=none", "run.strength=hydro",
                                         "run.strength=sgl"};
    for (int k = 0; k < 3; ++k) {
        double *a = run(2, 2, models[k]), *b = run(2, 2, models[k]), *c = run(1, 1, models[k]);
        double *d = run(3, 3, models[k]), *e = run(1, 3, models[k]);
        const bool wide = hs_wide;
        hs_wide = false; /* the build's copies */
        double *g = wide ? run(2, 2, models[k]) : NULL;
        hs_wide = wide;
        if (wide) {
            CHECK(g && memcmp(a, g, bytes) == 0,
                  "%s, AVX-512 and the build's row kernels: bitwise identical", models[k]);
            free(g);
        }
        CHECK(a && b && c && d && e, "%s: runs completed", models[k]);
        if (a && b && c && d && e) {
            CHECK(memcmp(a, b, bytes) == 0, "%s, same threads: bitwise identical", models[k]);
            CHECK(memcmp(a, c, bytes) == 0, "%s, 1 and 2 threads: bitwise identical", models[k]);
            CHECK(memcmp(a, d, bytes) == 0, "%s, 2 and 3 threads: bitwise identical", models[k]);
            CHECK(memcmp(a, e, bytes) == 0,
                  "%s, 3 threads on fields made for 1: bitwise identical", models[k]);
        }
        free(a);
        free(b);
        free(c);
        free(d);
        free(e);
    }
    return check_report("determinism");
}
