/* One directional sweep of the cell remap (CloverLeaf's advec_cell, with
 * volume fractions): the Lagrangian cells are swept back onto the fixed
 * mesh through the face volume fluxes. The material volume crossing a face
 * is the donor's PLIC-truncated share of the swept slab (Youngs 1982); the
 * mass is that volume times the donor's material density, van Leer limited
 * in pure material; energy is mass-weighted, van Leer limited; tallies and
 * stresses are mass-weighted donor cell. A pore moving with the flow
 * neither heats nor loses mass (DESIGN §8, numerical pitfalls). */
#include <math.h>
#include <stddef.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "hotspot/minmax.h"
#include "hotspot/plic.h"
#include "hotspot/wide.h"
#include "remap.h"

/* GCC would otherwise sink the reads of the rows a select picks from under
 * the select (only one arm needs each), and a read under a condition becomes
 * a masked load, slow on AMD's cores (src/solver/README.md). It changes no
 * arithmetic. */
#pragma GCC optimize("no-tree-sink", "no-thread-jumps")

/* Van Leer's limited slope term for a donor value (CloverLeaf's form),
 * branch-free: 0 where the donor is an extremum. */
static inline double limited(double up, double donor, double down, double sigma)
{
    const double duw = donor - up, ddw = down - donor;
    const double auw = fabs(duw), adw = fabs(ddw);
    const double lim = hs_min(hs_min(auw, adw), ((1.0 + sigma) * auw + (2.0 - sigma) * adw) / 6.0);
    const double slope = (1.0 - sigma) * (ddw > 0.0 ? lim : -lim);
    return duw * ddw <= 0.0 ? 0.0 : slope;
}

/* A cell's volumes before and after the sweep, and its material density,
 * along one memory row of n cells (the cell arrays offset to the row's
 * first cell, the node arrays to its first node; sa: a step along the
 * sweep in the node arrays, snx: a row of nodes). First sweep of a
 * step: the cell starts from its Lagrangian volume (the mesh volume plus
 * both directions' fluxes) and ends with the other direction's; second
 * sweep: it ends on the mesh. The arrays as restrict parameters, no
 * condition on a read: the loop vectorises. */
__attribute__((always_inline)) static inline void
volumes_row(long n, double V, bool first, ptrdiff_t sa, ptrdiff_t snx, double *restrict rho_m,
            double *restrict pre_vol, double *restrict post_vol, const double *restrict vf,
            const double *restrict rho, const double *restrict flux, const double *restrict flux_x,
            const double *restrict flux_y)
{
#pragma GCC ivdep /* as in face_row */
    for (long i = 0; i < n; ++i) {
        const double dF = flux[i + sa] - flux[i];
        const double phi = vf[i];
        rho_m[i] = phi > HS_VF_MIN ? rho[i] / phi : 0.0; /* for face_fluxes */
        if (first) {
            const double dfx = flux_x[i + 1] - flux_x[i];
            const double dfy = flux_y[i + snx] - flux_y[i];
            const double pre = V + (dfx + dfy);
            pre_vol[i] = pre;
            post_vol[i] = pre - dF;
        } else {
            pre_vol[i] = V + dF;
            post_vol[i] = V;
        }
    }
}

static void volumes(hs_solver *s, const hs_sweep *w, bool first)
{
    hs_fields *f = &s->f;
    const double V = f->mesh.dx * f->mesh.dx;
    const ptrdiff_t sa = sweep_node_along(f, w), snx = (ptrdiff_t)f->snx;
    const sweep_box box = sweep_box_of(w, -HS_GHOST, (w->n_along + HS_GHOST) - 1, -1, w->n_across);
#pragma omp parallel for schedule(static)
    for (long o = box.o0; o <= box.o1; ++o) {
        const size_t k = hs_c(f, box.i0, o), nd = hs_n(f, box.i0, o);
        const long n = box.i1 - box.i0 + 1;
        if (first)
            volumes_row(n, V, true, sa, snx, f->rho_m + k, f->pre_vol + k, f->post_vol + k,
                        f->vf_1 + k, f->rho_1 + k, w->flux + nd, f->vol_flux_x + nd,
                        f->vol_flux_y + nd);
        else
            volumes_row(n, V, false, sa, snx, f->rho_m + k, f->pre_vol + k, f->post_vol + k,
                        f->vf_1 + k, f->rho_1 + k, w->flux + nd, f->vol_flux_x + nd,
                        f->vol_flux_y + nd);
    }
}

/* Neither void nor pure (NaN counts as mixed, as in face_flux). */
static inline bool mixed(double phi)
{
    return !(phi <= HS_VF_MIN) && !(phi >= 1.0 - HS_VF_MIN);
}

/* How many of the n fractions from vf are mixed, in a loop that
 * vectorises: most rows have none, and a row without one needs no
 * interface. A count, not a bool, as in face_row. */
static inline long count_mixed(long n, const double *restrict vf)
{
    long n_mixed = 0;
    for (long i = 0; i < n; ++i)
        n_mixed += mixed(vf[i]);
    return n_mixed;
}

/* Each mixed cell's PLIC interface (normal and alpha), memory row by
 * memory row; a row without a mixed cell is passed over after one
 * vectorised count. */
static void interfaces(hs_solver *s, const hs_sweep *w)
{
    hs_fields *f = &s->f;
    const double dx = f->mesh.dx;
    const long lo = -HS_GHOST, hi_a = w->n_along + HS_GHOST - 1;
    const sweep_box box2 = sweep_box_of(w, lo, hi_a, -1, w->n_across);
#pragma omp parallel for schedule(static)
    for (long o = box2.o0; o <= box2.o1; ++o) {
        if (count_mixed(box2.i1 - box2.i0 + 1, f->vf_1 + hs_c(f, box2.i0, o)) == 0)
            continue;
        for (long in = box2.i0; in <= box2.i1; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            const size_t k = sweep_cell(f, w, a, b);
            const double phi = f->vf_1[k];
            if (phi <= HS_VF_MIN || phi >= 1.0 - HS_VF_MIN)
                continue;
            double block[9];
            for (int db = -1; db <= 1; ++db)
                for (int da = -1; da <= 1; ++da) {
                    const long aa = a + da < lo ? lo : a + da > hi_a ? hi_a : a + da;
                    const long bb = b + db < -1 ? -1 : b + db > w->n_across ? w->n_across : b + db;
                    /* hs_plic_normal takes x along columns and y along rows */
                    block[3 * (db + 1) + (da + 1)] = f->vf_1[sweep_cell(f, w, aa, bb)];
                }
            double na, nb;
            hs_plic_normal(block, dx, dx, &na, &nb);
            if (na == 0.0 && nb == 0.0)
                na = 1.0;
            f->normal_x[k] = na;
            f->normal_y[k] = nb;
            f->alpha[k] = hs_plic_alpha(na, nb, f->pre_vol[k] / dx, dx, phi);
        }
    }
}

static inline long clamp_cell(long a, long n)
{
    return a < -HS_GHOST ? -HS_GHOST : a > n + 1 ? n + 1 : a;
}

/* The material volume, mass and energy through face (a, b): the donor is
 * the upwind cell, its neighbours clamped to the ghost range; a mixed
 * donor gives its PLIC-truncated share (or phi F without PLIC). The full
 * code for any face; face_row is its vectorised form for the faces with a
 * void or pure donor and unclamped neighbours. */
static void face_flux(hs_solver *s, const hs_sweep *w, long a, long b)
{
    hs_fields *f = &s->f;
    const double dx = f->mesh.dx;
    const bool second_order = s->par.remap == HS_REMAP_VANLEER;
    const bool plic = s->par.interfaces == HS_INTERFACE_PLIC;
    const size_t face = sweep_face(f, w, a, b);
    const double F = w->flux[face];
    const long donor = clamp_cell(F > 0.0 ? a - 1 : a, w->n_along);
    const long up = clamp_cell(F > 0.0 ? a - 2 : a + 1, w->n_along);
    const long down = clamp_cell(F > 0.0 ? a : a - 1, w->n_along);
    const size_t d = sweep_cell(f, w, donor, b);
    const double phi = f->vf_1[d];
    double mat;
    if (phi <= HS_VF_MIN) {
        mat = 0.0;
    } else if (phi >= 1.0 - HS_VF_MIN) {
        mat = F;
    } else if (!plic) {
        mat = phi * F;
    } else {
        const double width = f->pre_vol[d] / dx, delta = hs_min(fabs(F) / dx, width);
        const double x0 = F > 0.0 ? width - delta : 0.0;
        const double area =
            hs_plic_area(f->normal_x[d], f->normal_y[d], f->alpha[d], x0, x0 + delta, 0.0, dx);
        mat = copysign(hs_min(hs_max(area, 0.0), hs_min(fabs(F), phi * f->pre_vol[d])), F);
    }
    double mass = 0.0, ener = 0.0;
    if (mat != 0.0) {
        const size_t u = sweep_cell(f, w, up, b), v = sweep_cell(f, w, down, b);
        const double rho_d = f->rho_m[d];
        double lim_rho = 0.0, lim_e = 0.0;
        const bool smooth = second_order && phi >= 1.0 - HS_VF_MIN && f->vf_1[u] > HS_VF_MIN &&
                            f->vf_1[v] > HS_VF_MIN;
        if (smooth) {
            const double sigma = fabs(F) / f->pre_vol[d];
            lim_rho = limited(f->rho_m[u], rho_d, f->rho_m[v], sigma);
        }
        mass = mat * (rho_d + lim_rho);
        if (smooth) {
            const double sigma_m = fabs(mass) / (f->rho_1[d] * f->pre_vol[d]);
            lim_e = limited(f->e_1[u], f->e_1[d], f->e_1[v], hs_min(sigma_m, 1.0));
        }
        ener = mass * (f->e_1[d] + lim_e);
    }
    w->mat_flux[face] = mat;
    w->mass_flux[face] = mass;
    f->ener_flux[face] = ener;
}

/* face_row's mark of a face with a mixed donor. A NaN: any face whose
 * flux is NaN (a broken state, which the guard reports) is redone by
 * face_flux too, which is correct for any face. */
#define MIXED_MARK NAN

/* face_flux along a memory row of n faces whose neighbours need no clamp
 * (nd: the first face, k: the cell after it along the sweep, sa: a step
 * along the sweep in the cell arrays), as if every donor were void or
 * pure: all four candidate cells read and the donor's values selected (no
 * gathers, no condition on a read; the arrays as restrict parameters), so
 * that it vectorises. A face with a mixed donor gets MIXED_MARK as its
 * material flux, for face_flux to redo; returns whether the row has one. */
__attribute__((always_inline)) static inline bool
face_row(long n, bool second_order, ptrdiff_t sa, double *restrict mat_flux,
         double *restrict mass_flux, double *restrict ener_flux, const double *restrict flux,
         const double *restrict vf, const double *restrict rho_m, const double *restrict e,
         const double *restrict rho, const double *restrict pre_vol)
{
    /* a count, not a bool: GCC 12 does not vectorise a bool reduction */
    long n_mixed = 0;
    /* the neighbours along are a variable stride away: GCC 12 does not
     * use restrict to rule out a dependence on them, ivdep says it */
#pragma GCC ivdep
    for (long i = 0; i < n; ++i) {
        const double F = flux[i];
        const bool pos = F > 0.0;
        /* cells a - 2, a - 1, a, a + 1: donor a - 1 or a, upwind a - 2 or
         * a + 1, downwind a or a - 1 */
        const double f_m2 = vf[i - 2 * sa], f_m1 = vf[i - sa], f_0 = vf[i], f_p1 = vf[i + sa];
        const double phi = pos ? f_m1 : f_0;
        const double phi_u = pos ? f_m2 : f_p1, phi_v = pos ? f_0 : f_m1;
        const double r_m2 = rho_m[i - 2 * sa], r_m1 = rho_m[i - sa], r_0 = rho_m[i];
        const double r_p1 = rho_m[i + sa];
        const double e_m2 = e[i - 2 * sa], e_m1 = e[i - sa], e_0 = e[i], e_p1 = e[i + sa];
        const double rho_d = pos ? r_m1 : r_0, rho_u = pos ? r_m2 : r_p1, rho_v = pos ? r_0 : r_m1;
        const double e_d = pos ? e_m1 : e_0, e_u = pos ? e_m2 : e_p1, e_v = pos ? e_0 : e_m1;
        const double pv_m1 = pre_vol[i - sa], pv_0 = pre_vol[i];
        const double rh_m1 = rho[i - sa], rh_0 = rho[i];
        const double pv = pos ? pv_m1 : pv_0, rh = pos ? rh_m1 : rh_0;
        const bool mix = mixed(phi);
        n_mixed += mix;
        const double mat = phi <= HS_VF_MIN ? 0.0 : F;
        const bool smooth =
            second_order && phi >= 1.0 - HS_VF_MIN && phi_u > HS_VF_MIN && phi_v > HS_VF_MIN;
        const double lim_rho = smooth ? limited(rho_u, rho_d, rho_v, fabs(F) / pv) : 0.0;
        const double mass = mat * (rho_d + lim_rho);
        const double sigma_m = hs_min(fabs(mass) / (rh * pv), 1.0);
        const double lim_e = smooth ? limited(e_u, e_d, e_v, sigma_m) : 0.0;
        const double ener = mass * (e_d + lim_e);
        mat_flux[i] = mix ? MIXED_MARK : mat;
        mass_flux[i] = mat != 0.0 ? mass : 0.0;
        ener_flux[i] = mat != 0.0 ? ener : 0.0;
    }
    return n_mixed > 0;
}

/* face_row for the run's order, compiled twice (include/hotspot/wide.h):
 * the row holds more values than AVX2's 16 registers, and with AVX-512's
 * 32 it spills less, 8 faces a step (src/solver/README.md, AVX-512
 * copies). */
__attribute__((always_inline)) static inline bool
face_row_of(long n, bool second_order, ptrdiff_t sa, double *restrict mat_flux,
            double *restrict mass_flux, double *restrict ener_flux, const double *restrict flux,
            const double *restrict vf, const double *restrict rho_m, const double *restrict e,
            const double *restrict rho, const double *restrict pre_vol)
{
    return second_order ? face_row(n, true, sa, mat_flux, mass_flux, ener_flux, flux, vf, rho_m, e,
                                   rho, pre_vol)
                        : face_row(n, false, sa, mat_flux, mass_flux, ener_flux, flux, vf, rho_m, e,
                                   rho, pre_vol);
}

HS_WIDE_PAIR(bool, face_row_pair, face_row_of,
             (long n, bool second_order, ptrdiff_t sa, double *restrict mat_flux,
              double *restrict mass_flux, double *restrict ener_flux, const double *restrict flux,
              const double *restrict vf, const double *restrict rho_m, const double *restrict e,
              const double *restrict rho, const double *restrict pre_vol),
             (n, second_order, sa, mat_flux, mass_flux, ener_flux, flux, vf, rho_m, e, rho,
              pre_vol))

/* face_flux over the faces of memory row o in columns in0 .. in1; with
 * marked, only those face_row marked. */
static void faces_in_full(hs_solver *s, const hs_sweep *w, long o, long in0, long in1, bool marked)
{
    const double *mat = w->mat_flux + hs_n(&s->f, 0, o);
    for (long in = in0; in <= in1; ++in)
        if (!marked || isnan(mat[in])) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            face_flux(s, w, a, b);
        }
}

/* Every face of the sweep: face_row over the faces a = 0 .. n_along (their
 * neighbours a - 2 .. a + 1 lie in the ghost range), then face_flux over
 * the faces it marked and the two faces at each end. */
static void face_fluxes(hs_solver *s, const hs_sweep *w)
{
    hs_fields *f = &s->f;
    const bool second_order = s->par.remap == HS_REMAP_VANLEER;
    const long na = w->n_along;
    const ptrdiff_t sa = sweep_cell_along(f, w);
    const sweep_box box = sweep_box_of(w, -HS_GHOST, na + HS_GHOST, -1, w->n_across);
    const bool x = w->dir == 0;
#pragma omp parallel for schedule(static)
    for (long o = box.o0; o <= box.o1; ++o) {
        if (!x && (o < 0 || o > na)) { /* a row of end faces in a y sweep */
            faces_in_full(s, w, o, box.i0, box.i1, false);
            continue;
        }
        /* the faces face_row takes, in memory row o: columns c0 .. c1 */
        const long c0 = x ? 0 : box.i0, c1 = x ? na : box.i1;
        const size_t nd = hs_n(f, c0, o), k = hs_c(f, c0, o);
        const long n = c1 - c0 + 1;
        const bool any_mixed =
            HS_WIDE_CALL(face_row_pair, (n, second_order, sa, w->mat_flux + nd, w->mass_flux + nd,
                                         f->ener_flux + nd, w->flux + nd, f->vf_1 + k, f->rho_m + k,
                                         f->e_1 + k, f->rho_1 + k, f->pre_vol + k));
        if (any_mixed)
            faces_in_full(s, w, o, c0, c1, true);
        if (x) { /* the end faces of an x row */
            faces_in_full(s, w, o, box.i0, c0 - 1, false);
            faces_in_full(s, w, o, c1 + 1, box.i1, false);
        }
    }
}

/* Where x is periodic, the faces that lie in the x ghosts take their
 * images' fluxes: in an x sweep the end faces -2, -1 and n + 1, n + 2
 * (face_flux computed them with neighbours clamped to the ghost range,
 * and the momentum sweep's edge nodes read them), in a y sweep the faces
 * of ghost columns -1 and n (a mixed donor there had its PLIC normal from
 * a clamped block). Where y is periodic, the same in y: in a y sweep the
 * end face rows, in an x sweep the faces of ghost rows -1 and n. x goes
 * first, and the y copies take whole rows, x's ghosts included, so that a
 * corner is the image of its image. The seam is then not a place: every
 * flux that crosses or borders it is the one computed inside (test_seam),
 * as a tile edge that takes its neighbour's faces would have it. */
static void periodic_faces(hs_solver *s, const hs_sweep *w)
{
    hs_fields *f = &s->f;
    const long nx = (long)f->mesh.nx;
    const long ny = w->dir == 0 ? w->n_across : w->n_along; /* rows */
    const bool along_x = w->dir == 0;
    double *const arrays[] = {w->mass_flux, w->mat_flux, f->ener_flux};
    if (s->par.bc_x == HS_BC_PERIODIC) {
        const long o0 = along_x ? -1 : -HS_GHOST, o1 = along_x ? ny : ny + HS_GHOST;
        for (long o = o0; o <= o1; ++o)
            for (int q = 0; q < 3; ++q) {
                double *a = arrays[q];
                if (along_x) { /* the end faces */
                    for (long k = 1; k <= HS_GHOST; ++k) {
                        a[hs_n(f, -k, o)] = a[hs_n(f, nx - k, o)];
                        a[hs_n(f, nx + k, o)] = a[hs_n(f, k, o)];
                    }
                } else { /* the ghost columns' faces */
                    a[hs_n(f, -1, o)] = a[hs_n(f, nx - 1, o)];
                    a[hs_n(f, nx, o)] = a[hs_n(f, 0, o)];
                }
            }
    }
    if (s->par.bc_bottom == HS_BC_PERIODIC) {
        const long i0 = along_x ? -HS_GHOST : -1, i1 = along_x ? nx + HS_GHOST : nx;
        for (long i = i0; i <= i1; ++i)
            for (int q = 0; q < 3; ++q) {
                double *a = arrays[q];
                if (!along_x) { /* the end face rows */
                    for (long k = 1; k <= HS_GHOST; ++k) {
                        a[hs_n(f, i, -k)] = a[hs_n(f, i, ny - k)];
                        a[hs_n(f, i, ny + k)] = a[hs_n(f, i, k)];
                    }
                } else { /* the ghost rows' faces */
                    a[hs_n(f, i, -1)] = a[hs_n(f, i, ny - 1)];
                    a[hs_n(f, i, ny)] = a[hs_n(f, i, 0)];
                }
            }
    }
}

/* Mass-weighted donor-cell fields (tallies, stresses): the flux through a
 * face carries the donor's value before the sweep, so each line along the
 * sweep takes the fluxes of its faces first and then updates its cells.
 * Every field in one loop, so that the face's mass flux, its direction and
 * the cell's masses are read once for all of them and each field's rows
 * are read in sequence by a load of their own (one loop per field read the
 * shared arrays once per field, and in a y sweep the loads jumped from
 * field to field). Vectorised across memory: in an x sweep a row in strips
 * (the fluxes of a strip's faces, then its cells; the flux into a strip's
 * first cell is kept from the last strip), in a y sweep a row of cells at
 * a time, all columns together (the fluxes into the row's cells kept from
 * the last row, one line per field); threads share rows in an x sweep and
 * blocks of columns in a y sweep. n is 3 (strength none) or HS_TALLY_MAX,
 * a constant in each copy of the loops, so the loop over the fields is
 * unrolled. */
enum { TALLY_STRIP = 256 };

/* New value of a donor-cell field in a cell: pre and post its masses. */
static inline double tally_update(double t, double pre, double post, double in, double out)
{
    const double updated = (t * pre + in - out) / post;
    return post > 1e-300 ? updated : 0.0;
}

/* A strip of m cells of an x row (t: each field at the strip's first
 * cell; F, mflux at the face before it; face: the fluxes in through the
 * strip's faces, face[q][0] given), donor a - 1 or a, both read and one
 * selected (a load under a condition becomes a masked load, slow on AMD's
 * cores). */
__attribute__((always_inline)) static inline void
tally_strip_x(int n, long m, double *const *t, double (*face)[TALLY_STRIP + 1],
              const double *restrict pre, const double *restrict post, const double *restrict F,
              const double *restrict mflux)
{
    double *tq[HS_TALLY_MAX];
    for (int q = 0; q < n; ++q)
        tq[q] = t[q];
#pragma GCC ivdep
    for (long a = 1; a <= m; ++a) {
        const bool up = F[a] > 0.0;
        const double mf = mflux[a];
        for (int q = 0; q < n; ++q)
            face[q][a] = mf * (up ? tq[q][a - 1] : tq[q][a]);
    }
#pragma GCC ivdep
    for (long a = 0; a < m; ++a) {
        const double p0 = pre[a], p1 = post[a];
        for (int q = 0; q < n; ++q)
            tq[q][a] = tally_update(tq[q][a], p0, p1, face[q][a], face[q][a + 1]);
    }
    for (int q = 0; q < n; ++q)
        face[q][0] = face[q][m];
}

__attribute__((always_inline)) static inline void
tally_row_x(int n, hs_solver *s, const hs_sweep *w, double *const *t, long b)
{
    const hs_fields *f = &s->f;
    const long na = w->n_along;
    const ptrdiff_t k0 = (ptrdiff_t)hs_c(f, 0, b), n0 = (ptrdiff_t)hs_n(f, 0, b);
    const double *F = w->flux + n0, *mflux = w->mass_flux + n0;
    double face[HS_TALLY_MAX][TALLY_STRIP + 1];
    for (int q = 0; q < n; ++q) /* the flux in through face 0 */
        face[q][0] = mflux[0] * (F[0] > 0.0 ? t[q][k0 - 1] : t[q][k0]);
    for (long a0 = 0; a0 < na; a0 += TALLY_STRIP) {
        const long m = na - a0 < TALLY_STRIP ? na - a0 : TALLY_STRIP;
        double *ts[HS_TALLY_MAX];
        for (int q = 0; q < n; ++q)
            ts[q] = t[q] + k0 + a0;
        tally_strip_x(n, m, ts, face, f->pre_mass + k0 + a0, f->post_mass + k0 + a0, F + a0,
                      mflux + a0);
    }
}

static void tallies_x(hs_solver *s, const hs_sweep *w, double *const *t, int n)
{
    const long nb = w->n_across;
#pragma omp parallel for schedule(static)
    for (long b = 0; b < nb; ++b) {
        if (n == HS_TALLY_MAX)
            tally_row_x(HS_TALLY_MAX, s, w, t, b);
        else if (n == 3)
            tally_row_x(3, s, w, t, b);
        else
            tally_row_x(n, s, w, t, b);
    }
}

/* Row a of every field in a y sweep, columns b0 .. b1 - 1 (t: each field's
 * row; the row after it, sx on, is read and not written; line: the fluxes
 * in through the row's near faces, one line of sl per field, replaced by
 * those through its far faces, a + 1, donor a or a + 1, both read and one
 * selected as in tally_strip_x). */
__attribute__((always_inline)) static inline void
tally_row_y(int n, long b0, long b1, ptrdiff_t sx, double *const *t, double *line, ptrdiff_t sl,
            const double *restrict pre, const double *restrict post, const double *restrict F,
            const double *restrict mflux)
{
    double *tq[HS_TALLY_MAX], *lq[HS_TALLY_MAX];
    for (int q = 0; q < n; ++q) {
        tq[q] = t[q];
        lq[q] = line + q * sl;
    }
#pragma GCC ivdep
    for (long b = b0; b < b1; ++b) {
        const bool up = F[b] > 0.0;
        const double mf = mflux[b], p0 = pre[b], p1 = post[b];
        for (int q = 0; q < n; ++q) {
            const double here = tq[q][b], above = tq[q][b + sx];
            const double out = mf * (up ? here : above);
            tq[q][b] = tally_update(here, p0, p1, lq[q][b], out);
            lq[q][b] = out;
        }
    }
}

__attribute__((always_inline)) static inline void
tally_rows_y(int n, hs_solver *s, const hs_sweep *w, double *const *t, long b0, long b1)
{
    const hs_fields *f = &s->f;
    const long na = w->n_along;
    const ptrdiff_t sx = (ptrdiff_t)f->sx;
    /* the fluxes into each column's next cell, a line of sx per field */
    double *line = f->tally_line;
    const double *F = w->flux, *mflux = w->mass_flux;
    const ptrdiff_t k0 = (ptrdiff_t)hs_c(f, 0, 0), n0 = (ptrdiff_t)hs_n(f, 0, 0);
    for (int q = 0; q < n; ++q) {
        const double *tq = t[q];
        double *lq = line + (ptrdiff_t)q * sx;
        for (long b = b0; b < b1; ++b) {
            const double below = tq[k0 + b - sx], here = tq[k0 + b];
            lq[b] = mflux[n0 + b] * (F[n0 + b] > 0.0 ? below : here);
        }
    }
    for (long a = 0; a < na; ++a) {
        const ptrdiff_t k = (ptrdiff_t)hs_c(f, 0, a), n1 = (ptrdiff_t)hs_n(f, 0, a + 1);
        double *tr[HS_TALLY_MAX];
        for (int q = 0; q < n; ++q)
            tr[q] = t[q] + k;
        tally_row_y(n, b0, b1, sx, tr, line, sx, f->pre_mass + k, f->post_mass + k, F + n1,
                    mflux + n1);
    }
}

static void tallies_y(hs_solver *s, const hs_sweep *w, double *const *t, int n)
{
    const long nb = w->n_across;
#pragma omp parallel
    {
        long b0 = 0, b1 = nb;
#ifdef _OPENMP
        const long nt = omp_get_num_threads(), id = omp_get_thread_num();
        b0 = nb * id / nt;
        b1 = nb * (id + 1) / nt;
#endif
        if (n == HS_TALLY_MAX)
            tally_rows_y(HS_TALLY_MAX, s, w, t, b0, b1);
        else if (n == 3)
            tally_rows_y(3, s, w, t, b0, b1);
        else
            tally_rows_y(n, s, w, t, b0, b1);
    }
}

static void remap_tallies(hs_solver *s, const hs_sweep *w, double *const *t, int n)
{
    if (w->dir == 0)
        tallies_x(s, w, t, n);
    else
        tallies_y(s, w, t, n);
}

/* The cells of a memory row of n after the sweep: mass, energy, density
 * and material fraction from the fluxes through their two faces along the
 * sweep (k: the first cell, nd: its face before it, sa: a step along the
 * sweep in the face arrays). Vectorised: restrict parameters, selects. */
__attribute__((always_inline)) static inline void
update_row(long n, ptrdiff_t sa, double *restrict pre_mass, double *restrict post_mass,
           double *restrict e, double *restrict rho, double *restrict vf,
           const double *restrict pre_vol, const double *restrict post_vol,
           const double *restrict mass_flux, const double *restrict mat_flux,
           const double *restrict ener_flux)
{
#pragma GCC ivdep /* as in face_row */
    for (long i = 0; i < n; ++i) {
        const double pre = rho[i] * pre_vol[i];
        const double post = pre + mass_flux[i] - mass_flux[i + sa];
        const double mat = vf[i] * pre_vol[i] + mat_flux[i] - mat_flux[i + sa];
        pre_mass[i] = pre;
        post_mass[i] = post;
        const double carried = (e[i] * pre + ener_flux[i] - ener_flux[i + sa]) / post;
        e[i] = post > 1e-300 ? carried : 0.0;
        rho[i] = post / post_vol[i];
        vf[i] = hs_min(hs_max(mat / post_vol[i], 0.0), 1.0);
    }
}

void hs_sweep_cells(hs_solver *s, const hs_sweep *w, bool first)
{
    hs_fields *f = &s->f;
    volumes(s, w, first);
    if (s->par.interfaces == HS_INTERFACE_PLIC)
        interfaces(s, w);
    face_fluxes(s, w);
    if (w->dir == 1 && hs_windowed(s))
        hs_quiescent_inflow(s, w);
    if (s->par.bc_x == HS_BC_PERIODIC || s->par.bc_bottom == HS_BC_PERIODIC)
        periodic_faces(s, w);
    const ptrdiff_t sa = sweep_node_along(f, w);
    const sweep_box box = sweep_box_of(w, 0, (w->n_along) - 1, 0, (w->n_across) - 1);
#pragma omp parallel for schedule(static)
    for (long o = box.o0; o <= box.o1; ++o) {
        const size_t k = hs_c(f, box.i0, o), nd = hs_n(f, box.i0, o);
        update_row(box.i1 - box.i0 + 1, sa, f->pre_mass + k, f->post_mass + k, f->e_1 + k,
                   f->rho_1 + k, f->vf_1 + k, f->pre_vol + k, f->post_vol + k, w->mass_flux + nd,
                   w->mat_flux + nd, f->ener_flux + nd);
    }
    /* without strength the stresses, plastic strain and plastic heat stay 0 */
    double *tallies[] = {f->heat_visc, f->p_peak, f->shocked, f->heat_plastic,
                         f->eps_p,     f->sxx,    f->syy,     f->sxy};
    remap_tallies(s, w, tallies, s->par.strength == HS_STRENGTH_NONE ? 3 : HS_TALLY_MAX);
}
