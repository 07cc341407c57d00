/* The deviatoric stress update (Wilkins 1964; DESIGN §8): after the
 * corrector, each material cell takes the velocity gradient of the
 * time-centred nodal velocities, and its deviator S goes through the
 * hypoelastic Jaumann predictor and the implicit return of its strength
 * model (src/physics/strength.c). The energy equation gets the deviatoric
 * work of the stress the forces used this step, S^n : D dt / rho_m (the
 * same phi S pushed the nodes in accelerate.c, so total energy is
 * conserved); the part dissipated by plasticity is tallied in heat_plastic
 * and the equivalent plastic strain grows; the work of the hourglass
 * forces is heat too (tallied as viscous). Void and near-void cells carry
 * no deviator. A no-op for strength `none`. */
#include "hotspot/solver.h"
#include "hotspot/strength.h"

void hs_stress(hs_solver *s)
{
    if (s->par.strength == HS_STRENGTH_NONE)
        return;
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx, ny = s->rows;
    const double h = 0.5 / f->mesh.dx, dt = s->dt, V = f->mesh.dx * f->mesh.dx;
    const bool hourglass = s->par.hourglass > 0.0; /* as in hs_accelerate */
    const double *restrict u0 = f->u_0, *restrict v0 = f->v_0;
    const double *restrict u1 = f->u_1, *restrict v1 = f->v_1;
    /* the cost of a cell varies (elastic, a plastic return, void): rows are
     * handed out in small chunks, and the plastic work summed by row */
#pragma omp parallel for schedule(dynamic, 4)
    for (long j = 0; j < ny; ++j) {
        double work = 0.0;
        for (long i = 0; i < nx; ++i) {
            const size_t k = hs_c(f, i, j);
            const double phi = f->vf_1[k];
            if (phi <= HS_VF_MIN) {
                f->sxx[k] = f->syy[k] = f->sxy[k] = 0.0;
                continue;
            }
            const size_t n00 = hs_n(f, i, j), n10 = hs_n(f, i + 1, j);
            const size_t n01 = hs_n(f, i, j + 1), n11 = hs_n(f, i + 1, j + 1);
            /* time-centred velocities (the work); h = 1 / (2 dx) */
            const double ua = 0.5 * (u0[n00] + u1[n00]), ub = 0.5 * (u0[n10] + u1[n10]);
            const double uc = 0.5 * (u0[n01] + u1[n01]), ud = 0.5 * (u0[n11] + u1[n11]);
            const double va = 0.5 * (v0[n00] + v1[n00]), vb = 0.5 * (v0[n10] + v1[n10]);
            const double vc = 0.5 * (v0[n01] + v1[n01]), vd = 0.5 * (v0[n11] + v1[n11]);
            const double l_xx = h * ((ub + ud) - (ua + uc)), l_xy = h * ((uc + ud) - (ua + ub));
            const double l_yx = h * ((vb + vd) - (va + vc)), l_yy = h * ((vc + vd) - (va + vb));
            const double rho_m = f->rho_1[k] / phi;
            double S[3] = {f->sxx[k], f->syy[k], f->sxy[k]};
            /* S^n : D (S is traceless, so S : D = S : D'), over the fixed
             * cell and with the phi that the forces used: per unit mass
             * phi S : D dt / (m / V) */
            const double w_dev =
                phi * dt * (S[0] * l_xx + S[1] * l_yy + S[2] * (l_xy + l_yx)) / f->rho[k];
            /* the constitutive update takes the new velocities: with the
             * time-centred ones the force-stress pair is unstable (growth
             * sqrt(1 + (omega dt)^2 / 2) per step for a shear wave of
             * frequency omega); with the new ones it is symplectic */
            const double n_xx = h * ((u1[n10] + u1[n11]) - (u1[n00] + u1[n01]));
            const double n_xy = h * ((u1[n01] + u1[n11]) - (u1[n00] + u1[n10]));
            const double n_yx = h * ((v1[n10] + v1[n11]) - (v1[n00] + v1[n01]));
            const double n_yy = h * ((v1[n01] + v1[n11]) - (v1[n00] + v1[n10]));
            /* unstressed and undeformed (ahead of the shock): nothing to do */
            if (S[0] == 0.0 && S[1] == 0.0 && S[2] == 0.0 && n_xx == 0.0 && n_xy == 0.0 &&
                n_yx == 0.0 && n_yy == 0.0 && w_dev == 0.0)
                continue;
            const double T = hs_eos_temperature(&s->eos, rho_m, f->e_1[k]);
            const hs_return r =
                hs_strength_update(&s->str, S, n_xx, n_xy, n_yx, n_yy, dt, T, rho_m);
            f->sxx[k] = S[0];
            f->syy[k] = S[1];
            f->sxy[k] = S[2];
            /* the work of the hourglass forces (accelerate.c) is heat; without
             * hourglass control its arrays hold another stage's scratch */
            const double h_u = 0.5 * (ua - ub + ud - uc), h_v = 0.5 * (va - vb + vd - vc);
            const double w_hg =
                hourglass ? 2.0 * (f->hg_u[k] * h_u + f->hg_v[k] * h_v) * dt / (f->rho[k] * V)
                          : 0.0;
            f->e_1[k] += w_dev + w_hg;
            f->heat_visc[k] += w_hg;
            f->heat_plastic[k] += r.work / rho_m;
            f->eps_p[k] += r.dep;
            work += r.work * phi * f->vol_1[k];
        }
        f->row_sum[j] = work;
    }
    for (long j = 0; j < ny; ++j)
        s->plastic_work += f->row_sum[j];
}
