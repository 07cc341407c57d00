/* Thermodynamics per cell (CloverLeaf's ideal_gas kernel, for any EOS):
 * the material density of a mixed cell is m / (phi V) = rho / phi; pressure
 * and sound speed come from it; cells under HS_VF_MIN are void (p = c = 0).
 * Deep tension can make c^2 negative (a spinodal of the EOS): c is then 0
 * and the time step is set by the flow speed.
 *
 * Material that shares its cell with void holds no tension (p >= 0): the
 * void's surface is free, and a cell that has cavitated has spalled. With
 * tension there, void opening under it turned the work against the
 * tension into heat of the sliver left in the cell (heat tally, not
 * stretching: the material's own volume stays), and in the spall zone
 * behind a collapsed pore at 0.5 nm cells such slivers ran away to 3e4 K. */
#include <math.h>

#include "hotspot/solver.h"

void hs_thermo(hs_solver *s, const double *restrict rho, const double *restrict vf,
               const double *restrict e)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    double *restrict p = f->p, *restrict c = f->c;
#pragma omp parallel for schedule(static)
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            if (vf[k] > HS_VF_MIN) {
                const double rho_m = rho[k] / vf[k];
                double c2;
                hs_eos_state(&s->eos, rho_m, e[k], &p[k], &c2);
                c[k] = sqrt(fmax(c2, 0.0));
                if (vf[k] < 1.0 - HS_VF_FULL)
                    p[k] = fmax(p[k], 0.0);
            } else {
                p[k] = 0.0;
                c[k] = 0.0;
            }
        }
}
