/* Per-cell tallies carried with the material (DESIGN §8): peak pressure and
 * the shocked flag (lab-frame speed past half the piston's). The viscous
 * and plastic heat tallies are accumulated where the work is done (pdv.c,
 * the strength update). */
#include <math.h>

#include "hotspot/minmax.h"
#include "hotspot/solver.h"

/* One row of n cells (cell arrays at its first cell; v_1 at its lower-left
 * node, sn a row of nodes), branch-free so that it vectorises: a material
 * cell (NaN counts) keeps its peak pressure and is flagged once its mean
 * nodal speed passes half the piston's (with a piston: shock is a constant
 * after inlining); the others keep theirs. */
__attribute__((always_inline)) static inline void
tally_row(long n, bool shock, double up, ptrdiff_t sn, const double *restrict vf,
          const double *restrict p, const double *restrict v_1, double *restrict p_peak,
          double *restrict shocked)
{
    for (long i = 0; i < n; ++i) {
        const bool material = !(vf[i] <= HS_VF_MIN);
        p_peak[i] = material ? hs_max(p_peak[i], p[i]) : p_peak[i];
        if (shock) {
            const double v = 0.25 * (v_1[i] + v_1[i + 1] + v_1[i + sn] + v_1[i + sn + 1]);
            shocked[i] = material && v + up > 0.5 * up ? 1.0 : shocked[i];
        }
    }
}

void hs_tallies(hs_solver *s)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double up = s->par.up;
    const ptrdiff_t sn = (ptrdiff_t)f->snx;
#pragma omp parallel for schedule(static)
    for (long j = 0; j < ny; ++j) {
        const size_t k = hs_c(f, 0, j), n = hs_n(f, 0, j);
        if (up > 0.0)
            tally_row(nx, true, up, sn, f->vf + k, f->p + k, f->v_1 + n, f->p_peak + k,
                      f->shocked + k);
        else
            tally_row(nx, false, up, sn, f->vf + k, f->p + k, f->v_1 + n, f->p_peak + k,
                      f->shocked + k);
    }
}
