/* The periodic seam is not a place (src/solver/README.md, Toward a domain
 * decomposition): with x periodic, a microstructure rolled by m columns
 * gives, after many steps, the same fields rolled by m, bitwise. Every
 * stage that maps indices at the mesh's x edges (the closure heat's 3 x 3
 * sharing, the hourglass forces and void velocities, PLIC's block, the
 * momentum sweep's edge nodes and periodic image, DeBar's return,
 * conduction's ring) must then do at the seam exactly what it does inside,
 * in the same order: what a tile edge that reads its neighbour's cells
 * needs. Two pores straddle the seam of the reference, and each roll puts
 * the seam elsewhere, through other pores and through pure material; the
 * pores collapse and heat. */
#include <stdlib.h>
#include <string.h>

#include "solver_scene.h"

enum { NX = 60, NY = 80, SUB = 8 };
static const double DX = 20e-9;

/* Material-free fraction of each cell: pores (centre x, y, radius in m),
 * periodic in x, sampled SUB x SUB per cell. */
static void pores(double *vf)
{
    static const double p[][3] = {{0.05e-6, 0.45e-6, 90e-9},
                                  {0.62e-6, 0.50e-6, 110e-9},
                                  {0.95e-6, 0.75e-6, 45e-9},
                                  {1.17e-6, 0.95e-6, 70e-9},
                                  {0.30e-6, 1.05e-6, 30e-9}};
    const double W = NX * DX;
    for (long j = 0; j < NY; ++j)
        for (long i = 0; i < NX; ++i) {
            int in = 0;
            for (int a = 0; a < SUB; ++a)
                for (int b = 0; b < SUB; ++b) {
                    const double x = (i + (a + 0.5) / SUB) * DX, y = (j + (b + 0.5) / SUB) * DX;
                    for (size_t q = 0; q < sizeof p / sizeof p[0]; ++q) {
                        double dx = fabs(x - p[q][0]);
                        dx = dx > 0.5 * W ? W - dx : dx;
                        const double dy = y - p[q][1];
                        if (dx * dx + dy * dy < p[q][2] * p[q][2]) {
                            ++in;
                            break;
                        }
                    }
                }
            vf[j * NX + i] = (double)in / (SUB * SUB);
        }
}

/* Every output field after the run, from the void fraction vf. */
static double *run(const char *const *over, const double *vf, double t_end)
{
    hs_config cfg;
    if (scene_config(&cfg, over))
        return NULL;
    hs_mesh m;
    hs_error err;
    CHECK_OK(hs_mesh_make(&m, NX * DX, NY * DX, DX, &err), err);
    hs_solver s;
    if (hs_solver_init(&s, &cfg, &m, vf, &err) != HS_OK) {
        CHECK_OK(err.status, err);
        return NULL;
    }
    const hs_status st = scene_run(&s, t_end, &err);
    CHECK_OK(st, err);
    double *out = NULL;
    if (st == HS_OK) {
        out = malloc((size_t)HS_OUT_COUNT * NX * NY * sizeof *out);
        for (int k = 0; k < HS_OUT_COUNT; ++k)
            hs_solver_output(&s, (hs_output_field)k, out + (size_t)k * NX * NY);
    }
    hs_solver_free(&s);
    return out;
}

/* Cell (i, j) of a roll by m: cell (i - m, j) of the original. */
static size_t rolled(long i, long j, long m)
{
    return (size_t)(j * NX + ((i - m) % NX + NX) % NX);
}

int main(void)
{
    static const char *const cases[][8] = {
        {"run.strength=sgl", NULL},
        {"run.strength=hydro", NULL},
        {"run.strength=none", "material.conductivity=0.25 W/(m K)", NULL},
        {"run.strength=none", "run.quiescent=compute", NULL},
        {"run.strength=sgl", "run.remap=donor", NULL},
        {"run.strength=hydro", "run.interfaces=none", NULL},
    };
    static const long rolls[] = {1, 7, 31};
    double *vf = malloc(NX * NY * sizeof *vf), *vr = malloc(NX * NY * sizeof *vr);
    pores(vf);
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        const char *over[8] = {"slab.bc_x=periodic", "pores.distribution=none"};
        size_t n = 2;
        for (size_t k = 0; cases[c][k]; ++k)
            over[n++] = cases[c][k];
        over[n] = NULL;
        const double t_end = 0.3e-9;
        double *a = run(over, vf, t_end);
        for (size_t r = 0; r < sizeof rolls / sizeof rolls[0]; ++r) {
            const long m = rolls[r];
            for (long j = 0; j < NY; ++j)
                for (long i = 0; i < NX; ++i)
                    vr[j * NX + i] = vf[rolled(i, j, m)];
            double *b = run(over, vr, t_end);
            CHECK(a && b, "%s, roll %ld: runs completed", cases[c][0], m);
            if (!a || !b) {
                free(b);
                continue;
            }
            long differ = 0, first = -1;
            int field = -1;
            for (int k = 0; k < HS_OUT_COUNT; ++k)
                for (long j = 0; j < NY; ++j)
                    for (long i = 0; i < NX; ++i) {
                        const double x = a[(size_t)k * NX * NY + rolled(i, j, m)];
                        const double y = b[(size_t)k * NX * NY + (size_t)(j * NX + i)];
                        if (memcmp(&x, &y, sizeof x) != 0) {
                            if (first < 0) {
                                first = j * NX + i;
                                field = k;
                            }
                            ++differ;
                        }
                    }
            CHECK(differ == 0,
                  "%s%s%s, rolled by %ld columns: the fields rolled, bitwise (%ld values differ, "
                  "first field %d cell (%ld, %ld))",
                  cases[c][0], cases[c][1] ? ", " : "", cases[c][1] ? cases[c][1] : "", m, differ,
                  field, first < 0 ? -1 : first % NX, first < 0 ? -1 : first / NX);
            free(b);
        }
        free(a);
    }
    free(vf);
    free(vr);
    return check_report("seam");
}
