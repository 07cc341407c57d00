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
 * behind a collapsed pore at 0.5 nm cells such slivers ran away to 3e4 K.
 *
 * Nor does material at the cavitation floor (rho_min, pdv.c) that shares
 * its cell with void push: it has spalled, it cannot expand further, so it
 * can do no work, and its EOS pressure at that density is the extrapolation
 * of a hot solid to where it has become a spray. The pressure ramps from
 * zero at rho_min to the EOS value 1% above it (FLOOR_RAMP, an estimate: a
 * step there rings). With the full pressure, a hot sliver at the floor
 * (phi = 0.004, 9500 K) was squeezed and released by its light nodes each
 * step: squeezing heated it by the full phi p dV, and release could take
 * back at most half its heat, so each cycle pumped energy in. In the
 * paper's pore at 0.5 nm cells the total energy grew by a factor of 3.5
 * within 0.2 ps and the run stopped on the time step at 68.8 ps. */
#include <math.h>

#include "hotspot/minmax.h"
#include "hotspot/solver.h"
#include "hotspot/wide.h"

/* the relative density span above rho_min over which a mixed cell's
 * pressure ramps up from zero */
#define FLOOR_RAMP 0.01

/* One row, for one kind of EOS (a constant after inlining): branch-free,
 * so that the loop vectorises. Void cells evaluate the EOS at the
 * reference density and keep none of it. */
static inline void thermo_row(const hs_solver *s, hs_eos_kind kind, long j,
                              const double *restrict rho, const double *restrict vf,
                              const double *restrict e, double *restrict p, double *restrict c)
{
    const hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    const double rho_min = s->rho_min, rho0 = s->eos.rho0 > 0.0 ? s->eos.rho0 : 1.0;
    const hs_eos eos = s->eos; /* in registers, not reloaded per cell */
    const size_t k0 = hs_c(f, 0, j);
    for (long i = 0; i < nx; ++i) {
        const size_t k = k0 + (size_t)i;
        const double phi = vf[k];
        const bool material = phi > HS_VF_MIN, mixed = phi < 1.0 - HS_VF_FULL;
        const double rho_m = material ? rho[k] / phi : rho0;
        double pk, c2;
        if (kind == HS_EOS_IDEAL_GAS)
            hs_eos_state_gas(&eos, rho_m, e[k], &pk, &c2);
        else
            hs_eos_state_mg(&eos, rho_m, e[k], &pk, &c2);
        /* next to void: no tension, and no push at the cavitation floor */
        const double ramp = hs_min(1.0, hs_max(0.0, (rho_m / rho_min - 1.0) / FLOOR_RAMP));
        const double p_mixed = rho_min > 0.0 ? hs_max(pk, 0.0) * ramp : hs_max(pk, 0.0);
        p[k] = material ? (mixed ? p_mixed : pk) : 0.0;
        c[k] = material ? sqrt(hs_max(c2, 0.0)) : 0.0;
    }
}

__attribute__((always_inline)) static inline void thermo_row_kind(hs_solver *s, long j,
                                                                  const double *restrict rho,
                                                                  const double *restrict vf,
                                                                  const double *restrict e)
{
    hs_fields *f = &s->f;
    if (s->eos.kind == HS_EOS_IDEAL_GAS)
        thermo_row(s, HS_EOS_IDEAL_GAS, j, rho, vf, e, f->p, f->c);
    else
        thermo_row(s, HS_EOS_MIE_GRUNEISEN, j, rho, vf, e, f->p, f->c);
}

/* the row twice (include/hotspot/wide.h) */
HS_WIDE_PAIR_VOID(thermo_rows, thermo_row_kind,
                  (hs_solver * s, long j, const double *restrict rho, const double *restrict vf,
                   const double *restrict e),
                  (s, j, rho, vf, e))

void hs_thermo_row(hs_solver *s, long j, const double *restrict rho, const double *restrict vf,
                   const double *restrict e)
{
    HS_WIDE_CALL(thermo_rows, (s, j, rho, vf, e));
}

void hs_thermo(hs_solver *s, const double *restrict rho, const double *restrict vf,
               const double *restrict e)
{
    const long ny = s->rows;
#pragma omp parallel for schedule(static)
    for (long j = 0; j < ny; ++j)
        hs_thermo_row(s, j, rho, vf, e);
}
