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
#include "remap.h"

/* Van Leer's limited slope term for a donor value (CloverLeaf's form). */
static inline double limited(double up, double donor, double down, double sigma)
{
    const double duw = donor - up, ddw = down - donor;
    if (duw * ddw <= 0.0)
        return 0.0;
    const double auw = fabs(duw), adw = fabs(ddw);
    const double lim = hs_min(hs_min(auw, adw), ((1.0 + sigma) * auw + (2.0 - sigma) * adw) / 6.0);
    return (1.0 - sigma) * (ddw > 0.0 ? lim : -lim);
}

static void volumes(hs_solver *s, const hs_sweep *w, bool first)
{
    hs_fields *f = &s->f;
    const double V = f->mesh.dx * f->mesh.dx;
    const sweep_box box1 = sweep_box_of(w, -HS_GHOST, (w->n_along + HS_GHOST) - 1, -1, w->n_across);
#pragma omp parallel for schedule(static)
    for (long o = box1.o0; o <= box1.o1; ++o)
        for (long in = box1.i0; in <= box1.i1; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            const size_t k = sweep_cell(f, w, a, b);
            const double dF = w->flux[sweep_face(f, w, a + 1, b)] - w->flux[sweep_face(f, w, a, b)];
            const double phi = f->vf_1[k];
            f->rho_m[k] = phi > HS_VF_MIN ? f->rho_1[k] / phi : 0.0; /* for face_fluxes */
            if (first) {
                long i, j;
                sweep_ij(w, a, b, &i, &j);
                const double dfx = f->vol_flux_x[hs_n(f, i + 1, j)] - f->vol_flux_x[hs_n(f, i, j)];
                const double dfy = f->vol_flux_y[hs_n(f, i, j + 1)] - f->vol_flux_y[hs_n(f, i, j)];
                f->pre_vol[k] = V + (dfx + dfy);
                f->post_vol[k] = f->pre_vol[k] - dF;
            } else {
                f->pre_vol[k] = V + dF;
                f->post_vol[k] = V;
            }
        }
}

static void interfaces(hs_solver *s, const hs_sweep *w)
{
    hs_fields *f = &s->f;
    const double dx = f->mesh.dx;
    const long lo = -HS_GHOST, hi_a = w->n_along + HS_GHOST - 1;
    const sweep_box box2 = sweep_box_of(w, lo, hi_a, -1, w->n_across);
#pragma omp parallel for schedule(static)
    for (long o = box2.o0; o <= box2.o1; ++o)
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

static inline long clamp_cell(long a, long n) { return a < -HS_GHOST ? -HS_GHOST : a > n + 1 ? n + 1 : a; }

static void face_fluxes(hs_solver *s, const hs_sweep *w)
{
    hs_fields *f = &s->f;
    const double dx = f->mesh.dx;
    const bool second_order = s->par.remap == HS_REMAP_VANLEER;
    const bool plic = s->par.interfaces == HS_INTERFACE_PLIC;
    const sweep_box box3 = sweep_box_of(w, -HS_GHOST, w->n_along + HS_GHOST, -1, w->n_across);
#pragma omp parallel for schedule(static)
    for (long o = box3.o0; o <= box3.o1; ++o)
        for (long in = box3.i0; in <= box3.i1; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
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
                const double area = hs_plic_area(f->normal_x[d], f->normal_y[d], f->alpha[d], x0,
                                                 x0 + delta, 0.0, dx);
                mat = copysign(hs_min(hs_max(area, 0.0), hs_min(fabs(F), phi * f->pre_vol[d])), F);
            }
            double mass = 0.0, ener = 0.0;
            if (mat != 0.0) {
                const size_t u = sweep_cell(f, w, up, b), v = sweep_cell(f, w, down, b);
                const double rho_d = f->rho_m[d];
                double lim_rho = 0.0, lim_e = 0.0;
                const bool smooth = second_order && phi >= 1.0 - HS_VF_MIN &&
                                    f->vf_1[u] > HS_VF_MIN && f->vf_1[v] > HS_VF_MIN;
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
}

/* Mass-weighted donor-cell fields (tallies, stresses): the flux through a
 * face carries the donor's value before the sweep, so each line along the
 * sweep takes the fluxes of its faces first and then updates its cells.
 * Vectorised across memory: in an x sweep a row in strips (the fluxes of a
 * strip's faces, then its cells; the flux into a strip's first cell is
 * kept from the last strip), in a y sweep a row of cells at a time, all
 * columns together (the fluxes into the row's cells kept from the last
 * row, one line per field); threads share rows in an x sweep and blocks of
 * columns in a y sweep. */
enum { TALLY_STRIP = 256 };

/* New value of a donor-cell field in a cell: pre and post its masses. */
static inline double tally_update(double t, double pre, double post, double in, double out)
{
    const double updated = (t * pre + in - out) / post;
    return post > 1e-300 ? updated : 0.0;
}

static void tallies_x(hs_solver *s, const hs_sweep *w, double *const *t, int n)
{
    const hs_fields *f = &s->f;
    const long na = w->n_along, nb = w->n_across;
#pragma omp parallel for schedule(static)
    for (long b = 0; b < nb; ++b) {
        const double *restrict F = w->flux, *restrict mflux = w->mass_flux;
        const double *restrict pre = f->pre_mass, *restrict post = f->post_mass;
        const ptrdiff_t k0 = (ptrdiff_t)hs_c(f, 0, b), n0 = (ptrdiff_t)hs_n(f, 0, b);
        double face[HS_TALLY_MAX][TALLY_STRIP + 1];
        for (int q = 0; q < n; ++q) { /* the flux in through face 0 */
            const double *restrict tq = t[q];
            face[q][0] = mflux[n0] * (F[n0] > 0.0 ? tq[k0 - 1] : tq[k0]);
        }
        for (long a0 = 0; a0 < na; a0 += TALLY_STRIP) {
            const long m = na - a0 < TALLY_STRIP ? na - a0 : TALLY_STRIP;
            for (int q = 0; q < n; ++q) {
                double *restrict tq = t[q], *restrict fq = face[q];
                /* faces a0 + 1 .. a0 + m: donor a - 1 or a */
                for (long a = 1; a <= m; ++a) {
                    const ptrdiff_t nf = n0 + a0 + a, kf = k0 + a0 + a;
                    fq[a] = mflux[nf] * (F[nf] > 0.0 ? tq[kf - 1] : tq[kf]);
                }
                for (long a = 0; a < m; ++a) {
                    const ptrdiff_t k = k0 + a0 + a;
                    tq[k] = tally_update(tq[k], pre[k], post[k], fq[a], fq[a + 1]);
                }
                fq[0] = fq[m];
            }
        }
    }
}

static void tallies_y(hs_solver *s, const hs_sweep *w, double *const *t, int n)
{
    const hs_fields *f = &s->f;
    const long na = w->n_along, nb = w->n_across;
    const ptrdiff_t sx = (ptrdiff_t)f->sx;
    /* the fluxes into each column's next cell, a line of sx per field */
    double *line = f->tally_line;
#pragma omp parallel
    {
        long b0 = 0, b1 = nb;
#ifdef _OPENMP
        const long nt = omp_get_num_threads(), id = omp_get_thread_num();
        b0 = nb * id / nt;
        b1 = nb * (id + 1) / nt;
#endif
        const double *restrict F = w->flux, *restrict mflux = w->mass_flux;
        const double *restrict pre = f->pre_mass, *restrict post = f->post_mass;
        for (int q = 0; q < n; ++q) {
            const double *restrict tq = t[q];
            double *restrict lq = line + (ptrdiff_t)q * sx;
            const ptrdiff_t k0 = (ptrdiff_t)hs_c(f, 0, 0), n0 = (ptrdiff_t)hs_n(f, 0, 0);
            for (long b = b0; b < b1; ++b)
                lq[b] = mflux[n0 + b] * (F[n0 + b] > 0.0 ? tq[k0 + b - sx] : tq[k0 + b]);
        }
        for (long a = 0; a < na; ++a)
            for (int q = 0; q < n; ++q) {
                double *restrict tq = t[q], *restrict lq = line + (ptrdiff_t)q * sx;
                const ptrdiff_t k0 = (ptrdiff_t)hs_c(f, 0, a), n1 = (ptrdiff_t)hs_n(f, 0, a + 1);
                /* the far face (a + 1): donor a or a + 1 */
                for (long b = b0; b < b1; ++b) {
                    const ptrdiff_t k = k0 + b, nf = n1 + b;
                    const double out = mflux[nf] * (F[nf] > 0.0 ? tq[k] : tq[k + sx]);
                    tq[k] = tally_update(tq[k], pre[k], post[k], lq[b], out);
                    lq[b] = out;
                }
            }
    }
}

static void remap_tallies(hs_solver *s, const hs_sweep *w, double *const *t, int n)
{
    if (w->dir == 0)
        tallies_x(s, w, t, n);
    else
        tallies_y(s, w, t, n);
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
    const sweep_box box6 = sweep_box_of(w, 0, (w->n_along) - 1, 0, (w->n_across) - 1);
#pragma omp parallel for schedule(static)
    for (long o = box6.o0; o <= box6.o1; ++o)
        for (long in = box6.i0; in <= box6.i1; ++in) {
            long a, b;
            sweep_ab(w, o, in, &a, &b);
            const size_t k = sweep_cell(f, w, a, b);
            const size_t lf = sweep_face(f, w, a, b), rf = sweep_face(f, w, a + 1, b);
            const double pre_mass = f->rho_1[k] * f->pre_vol[k];
            const double post_mass = pre_mass + w->mass_flux[lf] - w->mass_flux[rf];
            const double mat = f->vf_1[k] * f->pre_vol[k] + w->mat_flux[lf] - w->mat_flux[rf];
            f->pre_mass[k] = pre_mass;
            f->post_mass[k] = post_mass;
            f->e_1[k] = post_mass > 1e-300
                            ? (f->e_1[k] * pre_mass + f->ener_flux[lf] - f->ener_flux[rf]) / post_mass
                            : 0.0;
            f->rho_1[k] = post_mass / f->post_vol[k];
            f->vf_1[k] = hs_min(hs_max(mat / f->post_vol[k], 0.0), 1.0);
        }
    /* without strength the stresses, plastic strain and plastic heat stay 0 */
    double *tallies[] = {f->heat_visc, f->p_peak, f->shocked, f->heat_plastic,
                         f->eps_p,     f->sxx,    f->syy,     f->sxy};
    remap_tallies(s, w, tallies, s->par.strength == HS_STRENGTH_NONE ? 3 : HS_TALLY_MAX);
}
