/* Thermodynamics per cell (CloverLeaf's ideal_gas kernel, for any EOS):
 * the material density of a mixed cell is m / (phi V) = rho / phi; pressure
 * and sound speed come from it; cells under HS_VF_MIN are void (p = c = 0).
 * Deep tension can make c^2 negative (a spinodal of the EOS): c is then 0
 * and the time step is set by the flow speed. */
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
            } else {
                p[k] = 0.0;
                c[k] = 0.0;
            }
        }
}
