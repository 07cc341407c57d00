/* A periodic seam is not a place (src/solver/README.md, Toward a domain
 * decomposition): with x periodic, a microstructure rolled by m columns
 * gives, after many steps, the same fields rolled by m, bitwise; with y
 * periodic too, rolled by m rows, the same. Every stage that maps indices
 * at the mesh's edges (the closure heat's 3 x 3 sharing, the hourglass
 * forces and void velocities, PLIC's block, the remap's end faces, the
 * momentum sweep's edge nodes and periodic image, DeBar's return,
 * conduction's ring) must then do at the seam exactly what it does inside,
 * in the same order: what a tile edge that reads its neighbour's cells
 * needs. Two pores straddle the x seam of the reference, one the y seam of
 * the y scenes, and each roll puts the seam elsewhere, through other pores
 * and through pure material; the pores collapse and heat. */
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

/* Every output field after the run, from the void fraction vf; with my
 * >= 0 (y periodic) the nodes start with the velocity v(y) = V sin(2 pi y /
 * H), rolled by my rows, so that material collides at one height and is
 * pulled apart at another. */
static double *run(const char *const *over, const double *vf, double t_end, long my)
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
    if (my >= 0) {
        for (long j = 0; j <= NY; ++j)
            for (long i = 0; i <= NX; ++i)
                s.f.v_0[hs_n(&s.f, i, j)] =
                    500.0 * sin(2.0 * M_PI * (double)((j - my + NY) % NY) / NY);
        hs_halo_nodes(&s, s.f.u_0, s.f.v_0);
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

/* Cell (i, j) of a roll by mx columns and my rows: cell (i - mx, j - my)
 * of the original. */
static size_t rolled(long i, long j, long mx, long my)
{
    return (size_t)(((j - my) % NY + NY) % NY * NX + ((i - mx) % NX + NX) % NX);
}

/* A scene (overrides over, named name) run from vf and from vf rolled by
 * each of rolls[] columns, or rows along_y, every output field compared. */
static void rolls_of(const char *const *over, const char *name, const double *vf, bool along_y)
{
    static const long rolls[] = {1, 7, 31};
    const double t_end = 0.3e-9;
    double *vr = malloc(NX * NY * sizeof *vr);
    double *a = run(over, vf, t_end, along_y ? 0 : -1);
    for (size_t r = 0; r < sizeof rolls / sizeof rolls[0]; ++r) {
        const long mx = along_y ? 0 : rolls[r], my = along_y ? rolls[r] : 0;
        for (long j = 0; j < NY; ++j)
            for (long i = 0; i < NX; ++i)
                vr[j * NX + i] = vf[rolled(i, j, mx, my)];
        double *b = run(over, vr, t_end, along_y ? my : -1);
        CHECK(a && b, "%s, roll %ld: runs completed", name, rolls[r]);
        if (!a || !b) {
            free(b);
            continue;
        }
        long differ = 0, first = -1;
        int field = -1;
        for (int k = 0; k < HS_OUT_COUNT; ++k)
            for (long j = 0; j < NY; ++j)
                for (long i = 0; i < NX; ++i) {
                    const double x = a[(size_t)k * NX * NY + rolled(i, j, mx, my)];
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
              "%s, rolled by %ld %s: the fields rolled, bitwise (%ld values differ, first field "
              "%d cell (%ld, %ld))",
              name, rolls[r], along_y ? "rows" : "columns", differ, field,
              first < 0 ? -1 : first % NX, first < 0 ? -1 : first / NX);
        free(b);
    }
    free(a);
    free(vr);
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
    double *vf = malloc(NX * NY * sizeof *vf), *vy = malloc(NX * NY * sizeof *vy);
    pores(vf);
    /* for the y seam, the pores moved down by 22 rows: the first straddles
     * it */
    for (long j = 0; j < NY; ++j)
        for (long i = 0; i < NX; ++i)
            vy[j * NX + i] = vf[rolled(i, j, 0, -22)];
    for (int y = 0; y < 2; ++y)
        for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
            const char *over[12] = {"slab.bc_x=periodic", "pores.distribution=none"};
            size_t n = 2;
            if (y) {
                over[n++] = "slab.bc_bottom=periodic";
                over[n++] = "slab.bc_top=periodic";
                over[n++] = "impact.up=0";
            }
            char name[160];
            snprintf(name, sizeof name, "%s%s%s%s", y ? "y periodic, " : "", cases[c][0],
                     cases[c][1] ? ", " : "", cases[c][1] ? cases[c][1] : "");
            for (size_t k = 0; cases[c][k]; ++k)
                over[n++] = cases[c][k];
            over[n] = NULL;
            rolls_of(over, name, y ? vy : vf, y);
        }
    free(vf);
    free(vy);
    return check_report("seam");
}
