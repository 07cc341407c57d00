/* Per-cell tallies carried with the material (DESIGN §8): peak pressure and
 * the shocked flag (lab-frame speed past half the piston's). The viscous
 * and plastic heat tallies are accumulated where the work is done (pdv.c,
 * the strength update). */
#include <math.h>

#include "hotspot/minmax.h"
#include "hotspot/solver.h"

void hs_tallies(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double up = s->par.up;
#pragma omp parallel for schedule(static)
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            if (f->vf[k] <= HS_VF_MIN)
                continue;
            f->p_peak[k] = hs_max(f->p_peak[k], f->p[k]);
            if (up > 0.0) {
                const double v = 0.25 * (f->v_1[hs_n(f, i, j)] + f->v_1[hs_n(f, i + 1, j)] +
                                         f->v_1[hs_n(f, i, j + 1)] + f->v_1[hs_n(f, i + 1, j + 1)]);
                if (v + up > 0.5 * up)
                    f->shocked[k] = 1.0;
            }
        }
}
