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
 * no deviator. A no-op for strength `none`.
 *
 * For speed (src/solver/README.md) a row is computed in strips. Both
 * models first take every cell's kinematics, work terms and elastic trial
 * in one vectorised pass (trial_row). A hydro row then takes, branch-free
 * (hydro_return_row, vectorised), the return (elastic, or plastic at Y_A)
 * of every cell that is certainly solid, the melt test by an upper bound
 * on T that needs no exponential. The cells that need more (a temperature
 * near or above melting, a density outside the melt curve's monotone
 * range, a state outside the isentrope's table) are left to stress_cell,
 * the update in full, which computes hs_strength_update's expressions in
 * the same order: the result is bitwise that of stress_cell alone
 * (test_stress). An SGL row, where most moving cells need the iterative
 * return, takes the returns of the strip's moving cells together
 * (hs_strength_returns, strength.c: Newton in vector lanes), again bitwise
 * stress_cell's result. */
#include <math.h>

#include "hotspot/minmax.h"
#include "hotspot/solver.h"
#include "hotspot/strength.h"
#include "hotspot/wide.h"
#include "isentrope.h"

/* Jump threading duplicates the row's blocks of selects into paths, and
 * if-conversion then turns their stores into masked stores (slow on AMD's
 * cores; src/solver/README.md); sinking moves a read that only one arm of a
 * select needs under the select, where it becomes a masked load. Neither
 * changes the arithmetic. */
#pragma GCC optimize("no-thread-jumps", "no-tree-sink")

/* A cell's velocity gradients from its four nodes (the arrays at its
 * lower-left node, sn a row of nodes; h = 1 / (2 dx)): l from the
 * time-centred velocities (the work), n from the new ones (the
 * constitutive update: with the time-centred ones the force-stress pair is
 * unstable, growth sqrt(1 + (omega dt)^2 / 2) per step for a shear wave of
 * frequency omega; with the new ones it is symplectic), and the
 * time-centred hourglass amplitudes. Inline in stress_cell and trial_row. */
typedef struct {
    double l_xx, l_xy, l_yx, l_yy, n_xx, n_xy, n_yx, n_yy, h_u, h_v;
} cell_motion;

__attribute__((always_inline)) static inline cell_motion
motion(double h, ptrdiff_t sn, const double *restrict u0, const double *restrict v0,
       const double *restrict u1, const double *restrict v1)
{
    const ptrdiff_t n00 = 0, n10 = 1, n01 = sn, n11 = sn + 1;
    const double ua = 0.5 * (u0[n00] + u1[n00]), ub = 0.5 * (u0[n10] + u1[n10]);
    const double uc = 0.5 * (u0[n01] + u1[n01]), ud = 0.5 * (u0[n11] + u1[n11]);
    const double va = 0.5 * (v0[n00] + v1[n00]), vb = 0.5 * (v0[n10] + v1[n10]);
    const double vc = 0.5 * (v0[n01] + v1[n01]), vd = 0.5 * (v0[n11] + v1[n11]);
    return (cell_motion){.l_xx = h * ((ub + ud) - (ua + uc)),
                         .l_xy = h * ((uc + ud) - (ua + ub)),
                         .l_yx = h * ((vb + vd) - (va + vc)),
                         .l_yy = h * ((vc + vd) - (va + vb)),
                         .n_xx = h * ((u1[n10] + u1[n11]) - (u1[n00] + u1[n01])),
                         .n_xy = h * ((u1[n01] + u1[n11]) - (u1[n00] + u1[n10])),
                         .n_yx = h * ((v1[n10] + v1[n11]) - (v1[n00] + v1[n01])),
                         .n_yy = h * ((v1[n01] + v1[n11]) - (v1[n00] + v1[n10])),
                         .h_u = 0.5 * (ua - ub + ud - uc),
                         .h_v = 0.5 * (va - vb + vd - vc)};
}

/* Cell (i, j) in full: the update of DESIGN §8 through hs_eos_temperature
 * and hs_strength_update. Returns its plastic work (J) for the row's sum. */
static double stress_cell(hs_solver *s, long i, long j)
{
    hs_fields *f = &s->f;
    const double h = 0.5 / f->mesh.dx, dt = s->dt, V = f->mesh.dx * f->mesh.dx;
    const double *u0 = f->u_0, *v0 = f->v_0, *u1 = f->u_1, *v1 = f->v_1;
    const size_t k = hs_c(f, i, j);
    const double phi = f->vf_1[k];
    if (phi <= HS_VF_MIN) {
        f->sxx[k] = f->syy[k] = f->sxy[k] = 0.0;
        return 0.0;
    }
    const size_t n00 = hs_n(f, i, j);
    const cell_motion g = motion(h, (ptrdiff_t)f->snx, u0 + n00, v0 + n00, u1 + n00, v1 + n00);
    const double l_xx = g.l_xx, l_xy = g.l_xy, l_yx = g.l_yx, l_yy = g.l_yy;
    const double rho_m = f->rho_1[k] / phi;
    double S[3] = {f->sxx[k], f->syy[k], f->sxy[k]};
    /* S^n : D (S is traceless, so S : D = S : D'), over the fixed
     * cell and with the phi that the forces used: per unit mass
     * phi S : D dt / (m / V) */
    const double w_dev = phi * dt * (S[0] * l_xx + S[1] * l_yy + S[2] * (l_xy + l_yx)) / f->rho[k];
    const double n_xx = g.n_xx, n_xy = g.n_xy, n_yx = g.n_yx, n_yy = g.n_yy;
    /* unstressed and undeformed (ahead of the shock): nothing to do */
    if (S[0] == 0.0 && S[1] == 0.0 && S[2] == 0.0 && n_xx == 0.0 && n_xy == 0.0 && n_yx == 0.0 &&
        n_yy == 0.0 && w_dev == 0.0)
        return 0.0;
    const double T = hs_eos_temperature(&s->eos, rho_m, f->e_1[k]);
    const hs_return r = hs_strength_update(&s->str, S, n_xx, n_xy, n_yx, n_yy, dt, T, rho_m);
    f->sxx[k] = S[0];
    f->syy[k] = S[1];
    f->sxy[k] = S[2];
    /* the work of the hourglass forces (accelerate.c) is heat; without
     * hourglass control its arrays hold another stage's scratch */
    const double w_hg = s->par.hourglass > 0.0
                            ? 2.0 * (f->hg_u[k] * g.h_u + f->hg_v[k] * g.h_v) * dt / (f->rho[k] * V)
                            : 0.0;
    f->e_1[k] += w_dev + w_hg;
    f->heat_visc[k] += w_hg;
    f->heat_plastic[k] += r.work / rho_m;
    f->eps_p[k] += r.dep;
    return r.work * phi * f->vol_1[k];
}

/* What a row of the update reads that does not change within the step. */
typedef struct {
    double h, dt, V, G0, g3;  /* h = 1 / (2 dx); 3 G0 */
    double Y_A, T_melt_below; /* T_m0 less a margin for round-off */
    double rho_lo, rho_hi;    /* where T_m(rho) >= T_m0 (strength.c's melted) */
    double T0, gamma0, cv, eta_min, deta, last_in, last;
    double rho0_eos;
} stress_const;

enum { STRESS_STRIP = 256 };

/* n cells of a row from its first (cell arrays at the first cell; node
 * arrays at its lower-left node, sn a row of nodes): each cell's elastic
 * trial (t*, q_tr), material density, work terms and whether it is a
 * material cell that moves or carries a deviator (moves), in stress_cell's
 * expressions, branch-free so that the row vectorises (the trial's square
 * root and divisions above all). The first pass of both models' rows. */
__attribute__((always_inline)) static inline void
trial_row(long n, ptrdiff_t sn, const stress_const c, bool hourglass, const double *restrict u0,
          const double *restrict v0, const double *restrict u1, const double *restrict v1,
          const double *restrict vf_1, const double *restrict rho_1, const double *restrict rho,
          const double *restrict hg_u, const double *restrict hg_v, const double *restrict sxx,
          const double *restrict syy, const double *restrict sxy, double *restrict txx,
          double *restrict tyy, double *restrict txy, double *restrict q_tr, double *restrict rho_m,
          double *restrict w_e, double *restrict w_hg, unsigned char *restrict moves)
{
#pragma GCC ivdep
    for (long i = 0; i < n; ++i) {
        const double phi = vf_1[i];
        const cell_motion g = motion(c.h, sn, u0 + i, v0 + i, u1 + i, v1 + i);
        const double s0 = sxx[i], s1 = syy[i], s2 = sxy[i];
        const double w_dev =
            phi * c.dt * (s0 * g.l_xx + s1 * g.l_yy + s2 * (g.l_xy + g.l_yx)) / rho[i];
        const int still = (s0 == 0.0) & (s1 == 0.0) & (s2 == 0.0) & (g.n_xx == 0.0) &
                          (g.n_xy == 0.0) & (g.n_yx == 0.0) & (g.n_yy == 0.0) & (w_dev == 0.0);
        double a = s0, b = s1, d = s2;
        q_tr[i] = hs_strength_trial(c.G0, c.dt, g.n_xx, g.n_xy, g.n_yx, g.n_yy, &a, &b, &d);
        txx[i] = a;
        tyy[i] = b;
        txy[i] = d;
        rho_m[i] = rho_1[i] / phi;
        const double w_hg_all = 2.0 * (hg_u[i] * g.h_u + hg_v[i] * g.h_v) * c.dt / (rho[i] * c.V);
        const double w = hourglass ? w_hg_all : 0.0;
        w_hg[i] = w;
        w_e[i] = w_dev + w;
        moves[i] = (unsigned char)((phi > HS_VF_MIN) & (still ^ 1));
    }
}

/* The second pass of n cells of a hydro row (trial_row's results in the
 * strip arrays; cell arrays at the first cell): every cell that moves and
 * is certainly solid is updated as stress_cell would, the return (elastic,
 * or plastic at Y_A) by selects; the other moving cells are marked in
 * left[] and their fields untouched; work[] gets each updated cell's
 * plastic work. Certainly solid: T below T_m0 by an upper bound that needs
 * no exponential, and rho where T_m(rho) >= T_m0 (strength.c's melted); the
 * isentrope read at an index clamped into its table (gathers), a cell
 * outside the table left. Every value is computed in every lane and the
 * selects only choose among them: an expression inside a select's arm
 * makes GCC branch, and a store under such a branch becomes a masked store.
 * The tallies add a selected 0 where a cell is not updated (none of them
 * is ever -0, so x + 0 is x). Two passes rather than one: the row in one
 * loop held more values than the registers and spilled. */
__attribute__((always_inline)) static inline void
hydro_return_row(long n, const stress_const c, hs_eos_kind kind, const hs_eos *eos,
                 const double *restrict txx, const double *restrict tyy, const double *restrict txy,
                 const double *restrict q_tr_row, const double *restrict rho_m_row,
                 const double *restrict w_e_row, const double *restrict w_hg_row,
                 const unsigned char *restrict moves_row, const double *restrict vf_1,
                 const double *restrict vol_1, double *restrict e_1, double *restrict sxx,
                 double *restrict syy, double *restrict sxy, double *restrict heat_visc,
                 double *restrict heat_plastic, double *restrict eps_p, double *restrict work,
                 unsigned char *restrict left)
{
#pragma GCC ivdep
    for (long i = 0; i < n; ++i) {
        /* every read first, none under a select (it would be a masked load) */
        const double phi = vf_1[i], rho_m = rho_m_row[i], q_tr = q_tr_row[i];
        const double t_xx = txx[i], t_yy = tyy[i], t_xy = txy[i], w_e = w_e_row[i];
        const double w_hg = w_hg_row[i], s0 = sxx[i], s1 = syy[i], s2 = sxy[i];
        const int material = phi > HS_VF_MIN;
        double T_up;
        int bounded = 1;
        if (kind == HS_EOS_IDEAL_GAS) {
            T_up = e_1[i] / c.cv;
        } else {
            /* T = T0 exp(Gamma0 eta) + (e - e_s) / cv with exp(x) <=
             * (2 + x) / (2 - x) for 0 <= x < 2 (the Pade form of
             * exp(2 atanh(x/2)), and atanh(y) >= y), <= 1 for x <= 0 */
            const double eta = 1.0 - c.rho0_eos / rho_m;
            const double t = (eta - c.eta_min) / c.deta;
            bounded = (t >= 0.0) & (t < c.last);
            const double e_s = hs_eos_isentrope_table(eos, hs_min(hs_max(t, 0.0), c.last_in));
            const double x = c.gamma0 * eta, pade = (2.0 + x) / (2.0 - x);
            const double exp_up = x > 0.0 ? pade : 1.0;
            bounded &= x < 1.0;
            T_up = c.T0 * exp_up + (e_1[i] - e_s) / c.cv;
        }
        const int solid =
            bounded & (T_up < c.T_melt_below) & (rho_m >= c.rho_lo) & (rho_m <= c.rho_hi);

        /* hs_strength_return for a solid hydro cell, then the radial scaling */
        const int yields = q_tr > c.Y_A;
        const double dep_y = (q_tr - c.Y_A) / c.g3, w_y = c.Y_A * dep_y;
        const double dep = yields ? dep_y : 0.0;
        const double q = yields ? c.Y_A : q_tr;
        const double w_pl = yields ? w_y : 0.0;
        const double ratio = q / q_tr;
        const double scale = q_tr > 0.0 ? ratio : 0.0;
        const int scaled = q != q_tr;
        const double rxx = t_xx * scale, ryy = t_yy * scale, rxy = t_xy * scale;
        const double uxx = scaled ? rxx : t_xx, uyy = scaled ? ryy : t_yy,
                     uxy = scaled ? rxy : t_xy;
        const double h_pl = w_pl / rho_m, w_cell = w_pl * phi * vol_1[i];

        const int moves = moves_row[i];
        const int update = moves & solid;
        left[i] = (unsigned char)(moves & (solid ^ 1));
        const double kxx = material ? s0 : 0.0, kyy = material ? s1 : 0.0,
                     kxy = material ? s2 : 0.0;
        sxx[i] = update ? uxx : kxx;
        syy[i] = update ? uyy : kyy;
        sxy[i] = update ? uxy : kxy;
        const double add_e = update ? w_e : 0.0, add_hg = update ? w_hg : 0.0;
        const double add_pl = update ? h_pl : 0.0, add_dep = update ? dep : 0.0;
        e_1[i] += add_e;
        heat_visc[i] += add_hg;
        heat_plastic[i] += add_pl;
        eps_p[i] += add_dep;
        work[i] = update ? w_cell : 0.0;
    }
}

/* Hydro row j: strips of trial_row and hydro_return_row (one copy per EOS
 * kind and hourglass setting), the cells they leave by stress_cell; the
 * plastic work summed in cell order. */
__attribute__((always_inline)) static inline double
stress_rows(hs_solver *s, const stress_const *c, hs_eos_kind kind, bool hourglass, long j)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    double txx[STRESS_STRIP], tyy[STRESS_STRIP], txy[STRESS_STRIP], q_tr[STRESS_STRIP];
    double rho_m[STRESS_STRIP], w_e[STRESS_STRIP], w_hg[STRESS_STRIP], work[STRESS_STRIP];
    unsigned char moves[STRESS_STRIP], left[STRESS_STRIP];
    double sum = 0.0;
    for (long i0 = 0; i0 < nx; i0 += STRESS_STRIP) {
        const long m = nx - i0 < STRESS_STRIP ? nx - i0 : STRESS_STRIP;
        const size_t k = hs_c(f, i0, j), n = hs_n(f, i0, j);
        trial_row(m, (ptrdiff_t)f->snx, *c, hourglass, f->u_0 + n, f->v_0 + n, f->u_1 + n,
                  f->v_1 + n, f->vf_1 + k, f->rho_1 + k, f->rho + k, f->hg_u + k, f->hg_v + k,
                  f->sxx + k, f->syy + k, f->sxy + k, txx, tyy, txy, q_tr, rho_m, w_e, w_hg, moves);
        hydro_return_row(m, *c, kind, &s->eos, txx, tyy, txy, q_tr, rho_m, w_e, w_hg, moves,
                         f->vf_1 + k, f->vol_1 + k, f->e_1 + k, f->sxx + k, f->syy + k, f->sxy + k,
                         f->heat_visc + k, f->heat_plastic + k, f->eps_p + k, work, left);
        for (long i = 0; i < m; ++i) {
            if (left[i])
                work[i] = stress_cell(s, i0 + i, j);
            sum += work[i];
        }
    }
    return sum;
}

/* SGL row j in strips: every cell's trial (trial_row) and temperature
 * (temperature_strip), then the returns of the cells that move together
 * (hs_strength_returns, which solves the iterative ones many at a time),
 * then each finished as stress_cell finishes it: bitwise stress_cell's
 * result with hs_eos_temperature_cold's temperature (test_stress). Returns
 * the row's plastic work, in cell order. */
enum { SGL_STRIP = 256 };

/* The temperature of m cells from their material density and energy,
 * bitwise hs_eos_temperature_cold: (e - e_c) / cv from the 0 K isentrope's
 * table in one vectorised pass (isentrope.h), then the cells that move
 * (trial_row's moves) outside the table (rare) one at a time. The other
 * cells outside it get a value that no one keeps.
 * Cell by cell with libm's exponential, the stage took 6-7 ns more per
 * stepped cell in midrun. */
__attribute__((always_inline)) static inline void
temperature_strip(long m, const hs_eos *eos_p, const hs_isentrope *ic, const double *restrict rho_m,
                  const double *restrict e, const unsigned char *restrict moves, double *restrict T)
{
    const hs_eos eos = *eos_p; /* a local copy: its table pointers stay in registers */
    if (eos.kind != HS_EOS_MIE_GRUNEISEN) {
        for (long i = 0; i < m; ++i)
            T[i] = e[i] / eos.cv;
        return;
    }
    const hs_isentrope c = *ic;
    unsigned char outside[SGL_STRIP];
    long n_outside = 0; /* a count, not a bool, as in face_row */
    for (long i = 0; i < m; ++i) {
        const double t = hs_isentrope_t(&c, 1.0 - c.rho0 / rho_m[i]);
        const int inside = hs_isentrope_inside(&c, t);
        T[i] = (e[i] - hs_isentrope_cold_sel(&eos, &c, t)) / c.cv;
        const int redo = moves[i] & (inside ^ 1);
        outside[i] = (unsigned char)redo;
        n_outside += redo;
    }
    if (n_outside == 0)
        return;
    for (long i = 0; i < m; ++i)
        if (outside[i])
            T[i] = hs_eos_temperature_cold(eos_p, rho_m[i], e[i]);
}

__attribute__((always_inline)) static inline double
stress_sgl_row(hs_solver *s, const stress_const *c, const hs_isentrope *ic, bool hourglass, long j)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    double txx[SGL_STRIP], tyy[SGL_STRIP], txy[SGL_STRIP], q_tr[SGL_STRIP], rho_m[SGL_STRIP];
    double w_e[SGL_STRIP], w_hg[SGL_STRIP];
    unsigned char moves[SGL_STRIP];
    double T[SGL_STRIP], q_m[SGL_STRIP], T_m[SGL_STRIP], rho_mm[SGL_STRIP];
    long at[SGL_STRIP];
    hs_return r[SGL_STRIP];
    double sum = 0.0;
    for (long i0 = 0; i0 < nx; i0 += SGL_STRIP) {
        const long m = nx - i0 < SGL_STRIP ? nx - i0 : SGL_STRIP;
        const size_t k0 = hs_c(f, i0, j), n0 = hs_n(f, i0, j);
        trial_row(m, (ptrdiff_t)f->snx, *c, hourglass, f->u_0 + n0, f->v_0 + n0, f->u_1 + n0,
                  f->v_1 + n0, f->vf_1 + k0, f->rho_1 + k0, f->rho + k0, f->hg_u + k0, f->hg_v + k0,
                  f->sxx + k0, f->syy + k0, f->sxy + k0, txx, tyy, txy, q_tr, rho_m, w_e, w_hg,
                  moves);
        long n_moves = 0; /* a strip with none (still material) needs no temperature */
        for (long i = 0; i < m; ++i)
            n_moves += moves[i];
        if (n_moves > 0)
            temperature_strip(m, &s->eos, ic, rho_m, f->e_1 + k0, moves, T);
        long n = 0;
        for (long i = 0; i < m; ++i) {
            const size_t k = k0 + (size_t)i;
            if (f->vf_1[k] <= HS_VF_MIN) {
                f->sxx[k] = f->syy[k] = f->sxy[k] = 0.0;
                continue;
            }
            if (!moves[i])
                continue; /* unstressed and undeformed */
            q_m[n] = q_tr[i];
            T_m[n] = T[i];
            rho_mm[n] = rho_m[i];
            at[n++] = i;
        }
        hs_strength_returns(&s->str, n, q_m, c->G0, c->dt, T_m, rho_mm, r);
        for (long q = 0; q < n; ++q) {
            const long i = at[q];
            const size_t k = k0 + (size_t)i;
            double sxx = txx[i], syy = tyy[i], sxy = txy[i];
            if (r[q].q != q_tr[i]) { /* radial return, as hs_strength_update */
                const double scale = q_tr[i] > 0.0 ? r[q].q / q_tr[i] : 0.0;
                sxx *= scale;
                syy *= scale;
                sxy *= scale;
            }
            f->sxx[k] = sxx;
            f->syy[k] = syy;
            f->sxy[k] = sxy;
            f->e_1[k] += w_e[i];
            f->heat_visc[k] += w_hg[i];
            f->heat_plastic[k] += r[q].work / rho_m[i];
            f->eps_p[k] += r[q].dep;
            sum += r[q].work * f->vf_1[k] * f->vol_1[k];
        }
    }
    return sum;
}

/* Row j's update for the run's model, EOS and hourglass control (each a
 * constant within the row functions), and its plastic work. */
__attribute__((always_inline)) static inline double
stress_row_of(hs_solver *s, const stress_const *c, const hs_isentrope *ic, long j)
{
    const bool hourglass = s->par.hourglass > 0.0; /* as in hs_accelerate */
    if (s->par.strength == HS_STRENGTH_SGL)
        return hourglass ? stress_sgl_row(s, c, ic, true, j) : stress_sgl_row(s, c, ic, false, j);
    if (s->eos.kind == HS_EOS_IDEAL_GAS)
        return hourglass ? stress_rows(s, c, HS_EOS_IDEAL_GAS, true, j)
                         : stress_rows(s, c, HS_EOS_IDEAL_GAS, false, j);
    return hourglass ? stress_rows(s, c, HS_EOS_MIE_GRUNEISEN, true, j)
                     : stress_rows(s, c, HS_EOS_MIE_GRUNEISEN, false, j);
}

/* the row twice (include/hotspot/wide.h) */
HS_WIDE_PAIR(double, stress_row_pair, stress_row_of,
             (hs_solver * s, const stress_const *c, const hs_isentrope *ic, long j), (s, c, ic, j))

void hs_stress(hs_solver *s)
{
    if (s->par.strength == HS_STRENGTH_NONE)
        return;
    hs_fields *f = &s->f;
    const hs_strength *m = &s->str;
    const hs_eos *eos = &s->eos;
    const long ny = s->rows;
    const bool gas = eos->kind == HS_EOS_IDEAL_GAS;
    const double last = (double)(eos->n_table - 1);
    const stress_const c = {.h = 0.5 / f->mesh.dx,
                            .dt = s->dt,
                            .V = f->mesh.dx * f->mesh.dx,
                            .G0 = m->G0,
                            .g3 = 3.0 * m->G0,
                            .Y_A = m->Y_A,
                            /* T_up and T differ by round-off too: a cell this
                             * close to T_m0 is left to the exact test */
                            .T_melt_below = m->T_m0 * (1.0 - 1e-9),
                            .rho_lo = m->rho0,
                            .rho_hi = 3.0 * m->gamma0 * m->rho0,
                            .T0 = eos->T0,
                            .gamma0 = eos->gamma0,
                            .cv = eos->cv,
                            .eta_min = eos->eta_min,
                            .deta = eos->deta,
                            .last = last,
                            /* the last t in the table (its node k + 1 exists) */
                            .last_in = nextafter(last, 0.0),
                            .rho0_eos = eos->rho0};
    const hs_isentrope ic = gas ? (hs_isentrope){0} : hs_isentrope_of(eos);
    /* the cost of a row varies (elastic, plastic returns, void): rows are
     * handed out in small chunks, and the plastic work summed by row */
#pragma omp parallel for schedule(dynamic, 4)
    for (long j = 0; j < ny; ++j) {
        const double w = HS_WIDE_CALL(stress_row_pair, (s, &c, &ic, j));
        f->row_sum[j] = w;
    }
    for (long j = 0; j < ny; ++j)
        s->plastic_work += f->row_sum[j];
}
