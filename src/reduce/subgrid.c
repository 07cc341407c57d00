/* The sub-grid hot-spot model (include/hotspot/subgrid.h): the table
 * looked up and the unresolved pores' neighbourhoods redistributed.
 *
 * Where a pore lies now: its initial height y0 in the three columns around
 * it holds a mass of material below it (initial void fraction, rho0); the
 * snapshot's columns are searched for the height with that mass below it
 * (the slab flows along y; lateral flow is local). The centre is then
 * moved to the hottest of the cell found and the cells above and below it:
 * the pore's closure heat sits there. The neighbourhood is the pore's unit
 * cell at the table's porosity phi, the square of side W = d sqrt(pi / 4 phi)
 * around that centre in whole cells (half-width round(W / 2 dx), at least
 * 1: the 3 x 3 cells the solver shares a closing mixed cell's heat over):
 * the table's hot spot was measured over the same unit cell, so the
 * solver's heat is taken from where the resolved pore put its own. Where
 * unit cells overlap, a cell goes to the pore it is nearest to in units of
 * each one's half-width (a Voronoi partition weighted by size), so close
 * pores share the cells between them and every neighbourhood stays one
 * pore's. The local bulk is the median temperature, the local pressure the
 * area-weighted mean pressure, of the counted cells bordering the
 * neighbourhood (8-connected, outside it).
 *
 * Redistribution of a neighbourhood's counted cells with material area A, mass
 * M and S = sum m T: each pore's hot spot is area_ratio x its area, in
 * HS_SUBGRID_SLICES parcels at T_bulk + dT_q with mass (M / A) x area. If
 * the parcels ask for more excess heat than the cells have above
 * its local bulk, or more than HS_SUBGRID_AREA_MAX of its area, they are
 * scaled down together (counted). The cells keep a share 1 - f of
 * their material (f = parcel area / A), and each cell's excess above the
 * bulk shrinks by one factor, T' = T - beta (T - T_bulk)^+, with beta such
 * that sum m T over the neighbourhood is exactly S: the solver's heat the hot spots
 * take comes from where the solver smeared it, and cells at or under the
 * bulk keep their temperature (the bulk's mode is not moved). Plastic and viscous
 * heat per mass: the parcels take the neighbourhood's mean, the cells keep theirs,
 * so both totals are kept too. */
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <ini.h>
#include <math.h>
#include <stdint.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/subgrid.h"

/* ---- provenance ------------------------------------------------------- */

typedef struct {
    char *out;
    size_t size, used;
} material_lines;

static int material_line(void *user, const char *section, const char *name, const char *value)
{
    material_lines *m = user;
    /* an unset key: written "key = " by older echoes, left out by newer */
    if (strcmp(section, "material") == 0 && value[0] != '\0' && m->used < m->size) {
        const int w = snprintf(m->out + m->used, m->size - m->used, "%s = %s\n", name, value);
        m->used += w > 0 ? (size_t)w : 0;
    }
    return 1;
}

void hs_subgrid_material_text(const char *config_text, char *out, size_t size)
{
    material_lines m = {out, size, 0};
    out[0] = '\0';
    hs_ini_parse_text(config_text ? config_text : "", material_line, &m);
    if (m.used >= size)
        out[size - 1] = '\0';
}

static long model_index(const hs_subgrid_table *t, int model)
{
    for (size_t k = 0; k < t->n_models; ++k)
        if (t->models[k] == model)
            return (long)k;
    return -1;
}

hs_status hs_subgrid_table_matches(const hs_subgrid_table *t, const char *table_path,
                                   const char *config_text, int model, hs_error *err)
{
    char mine[sizeof t->material], theirs[sizeof t->material];
    hs_subgrid_material_text(config_text, mine, sizeof mine);
    /* the table's lines as hs_subgrid_material_text gives them: a table
     * built by an older version lists unset keys as "key = " */
    size_t used = 0;
    for (const char *line = t->material; *line && used + 1 < sizeof theirs;) {
        const size_t n = strcspn(line, "\n");
        const char *eq = memchr(line, '=', n);
        const bool unset = eq && strspn(eq + 1, " \t") == (size_t)(line + n - eq - 1);
        if (!unset && used + n + 2 <= sizeof theirs) {
            memcpy(theirs + used, line, n);
            used += n;
            theirs[used++] = '\n';
        }
        line += n + (line[n] == '\n');
    }
    theirs[used] = '\0';
    if (strcmp(mine, theirs) != 0) {
        /* name the first line that differs */
        const char *a = mine, *b = theirs;
        while (*a && *a == *b)
            ++a, ++b;
        while (a > mine && a[-1] != '\n')
            --a;
        char line[160];
        snprintf(line, sizeof line, "%.*s", (int)strcspn(a, "\n"), a);
        return hs_fail(err, HS_EINPUT,
                       "%s: the table's material is not the run's (the run's [material] has "
                       "'%s'); build one with hotspot study subgrid on the run's configuration",
                       table_path, line[0] ? line : "fewer keys");
    }
    char porosity[64];
    hs_config_text_value(config_text, "pores", "porosity", porosity, sizeof porosity);
    const double phi = strtod(porosity, NULL);
    if (!(fabs(phi / t->porosity - 1.0) <= 1e-6))
        return hs_fail(err, HS_EINPUT,
                       "%s: the table's porosity %.6g is not the run's ([pores] porosity = %.6g): "
                       "its pores' unit cells differ; build one with hotspot study subgrid on the "
                       "run's configuration",
                       table_path, t->porosity, phi);
    if (model_index(t, model) < 0)
        return hs_fail(err, HS_EINPUT, "%s: the table has no entries for strength %s", table_path,
                       model == HS_STRENGTH_SGL     ? "sgl"
                       : model == HS_STRENGTH_HYDRO ? "hydro"
                                                    : "none");
    return HS_OK;
}

/* ---- lookup ----------------------------------------------------------- */

/* At diameter index i: interpolated in p between velocities. */
static void at_diameter(const hs_subgrid_table *t, size_t mi, size_t i, double p, double *ratio,
                        double *dT, double *bulk_T, bool *clamped)
{
    size_t u0 = 0, u1 = 0;
    double w = 0.0;
    const size_t n = t->n_up;
    if (p <= hs_subgrid_at(t, mi, i, 0)->pressure) {
        *clamped |= p < hs_subgrid_at(t, mi, i, 0)->pressure;
    } else if (p >= hs_subgrid_at(t, mi, i, n - 1)->pressure) {
        u0 = u1 = n - 1;
        *clamped |= p > hs_subgrid_at(t, mi, i, n - 1)->pressure;
    } else {
        while (u1 + 1 < n && hs_subgrid_at(t, mi, i, u1)->pressure <= p)
            ++u1;
        u0 = u1 - 1;
        const double p0 = hs_subgrid_at(t, mi, i, u0)->pressure;
        w = (p - p0) / (hs_subgrid_at(t, mi, i, u1)->pressure - p0);
    }
    const hs_subgrid_entry *a = hs_subgrid_at(t, mi, i, u0), *b = hs_subgrid_at(t, mi, i, u1);
    *ratio = (1.0 - w) * a->area_ratio + w * b->area_ratio;
    *bulk_T = (1.0 - w) * a->bulk_T + w * b->bulk_T;
    for (int q = 0; q < HS_SUBGRID_SLICES; ++q)
        dT[q] = (1.0 - w) * a->dT[q] + w * b->dT[q];
}

hs_status hs_subgrid_lookup(const hs_subgrid_table *t, int model, double d, double p,
                            double *area_ratio, double dT[HS_SUBGRID_SLICES], double *bulk_T,
                            bool *clamped, hs_error *err)
{
    *clamped = false;
    const long mi = model_index(t, model);
    if (mi < 0 || !t->n_d || !t->n_up || !(d > 0.0) || !isfinite(p))
        return hs_fail(err, HS_EINPUT, "subgrid lookup: no entry for model %d, d %g m, p %g Pa",
                       model, d, p);
    for (size_t i = 0; i < t->n_d; ++i)
        for (size_t u = 1; u < t->n_up; ++u)
            if (!(hs_subgrid_at(t, (size_t)mi, i, u)->pressure >
                  hs_subgrid_at(t, (size_t)mi, i, u - 1)->pressure))
                return hs_fail(err, HS_EINPUT,
                               "subgrid table: pressure does not rise with velocity at d = %g "
                               "nm; it cannot be indexed by pressure",
                               1e9 * t->d[i]);
    size_t i0 = 0, i1 = 0;
    double w = 0.0;
    if (d <= t->d[0]) {
        *clamped |= d < t->d[0] * (1.0 - 1e-12);
    } else if (d >= t->d[t->n_d - 1]) {
        i0 = i1 = t->n_d - 1;
        *clamped |= d > t->d[t->n_d - 1] * (1.0 + 1e-12);
    } else {
        while (i1 + 1 < t->n_d && t->d[i1] <= d)
            ++i1;
        i0 = i1 - 1;
        w = log(d / t->d[i0]) / log(t->d[i1] / t->d[i0]);
    }
    double r0, r1, a[HS_SUBGRID_SLICES], b[HS_SUBGRID_SLICES], t0, t1;
    at_diameter(t, (size_t)mi, i0, p, &r0, a, &t0, clamped);
    at_diameter(t, (size_t)mi, i1, p, &r1, b, &t1, clamped);
    *area_ratio = (1.0 - w) * r0 + w * r1;
    *bulk_T = (1.0 - w) * t0 + w * t1;
    for (int q = 0; q < HS_SUBGRID_SLICES; ++q)
        dT[q] = (1.0 - w) * a[q] + w * b[q];
    return HS_OK;
}

/* ---- redistribution --------------------------------------------------- */

typedef struct {
    double area, mass, T, hp, hv;
    size_t spot; /* its pore's hs_subgrid_spot */
} parcel;

typedef struct {
    parcel *p;
    size_t n, cap;
} parcel_list;

/* The list is sized before the first push (HS_SUBGRID_SLICES per pore the
 * model applies to): a push past it is a bug, refused. */
static int push(parcel_list *l, parcel p)
{
    if (l->n == l->cap)
        return -1;
    l->p[l->n++] = p;
    return 0;
}

/* Height (m) in columns [i - 1, i + 1] with the mass below it that was
 * below y0 at the start. */
static double current_height(const hs_snapshot_view *s, const double *void0, double rho0, long i,
                             double y0)
{
    const long nx = (long)s->nx, ny = (long)s->ny;
    const double dx = s->dx;
    long cols[3];
    int nc = 0;
    for (long c = i - 1; c <= i + 1; ++c) {
        if (s->periodic_x)
            cols[nc++] = (c + nx) % nx;
        else if (c >= 0 && c < nx)
            cols[nc++] = c;
    }
    double m0 = 0.0;
    for (long j = 0; j < ny && (double)j * dx < y0; ++j) {
        const double part = fmin(1.0, (y0 - (double)j * dx) / dx);
        for (int c = 0; c < nc; ++c)
            m0 += rho0 * (1.0 - void0[j * nx + cols[c]]) * part;
    }
    double m = 0.0;
    for (long j = 0; j < ny; ++j) {
        double row = 0.0;
        for (int c = 0; c < nc; ++c)
            row += s->density[j * nx + cols[c]];
        if (m + row >= m0)
            return ((double)j + (row > 0.0 ? (m0 - m) / row : 0.5)) * dx;
        m += row;
    }
    return (double)ny * dx;
}

void hs_subgrid_applied_free(hs_subgrid_applied *a)
{
    free(a->buffer);
    free(a->spot);
    *a = (hs_subgrid_applied){0};
}

hs_status hs_subgrid_apply(const hs_subgrid_table *t, int model, const hs_snapshot_view *s,
                           const double *pressure, const double *void0, double rho0, double cv,
                           const hs_pore *pores, size_t n_pores, double resolve,
                           hs_subgrid_applied *out, hs_error *err)
{
    *out = (hs_subgrid_applied){.stats.resolve = resolve};
    hs_status st = hs_snapshot_view_check(s, err);
    if (st)
        return st;
    if (model_index(t, model) < 0)
        return hs_fail(err, HS_EINPUT, "subgrid: the table has no entries for this run's model");
    if (!pressure || !void0 || !(rho0 > 0.0) || !(cv > 0.0))
        return hs_fail(err, HS_EINPUT,
                       "subgrid: the run file lacks the pressure, the initial void fraction, "
                       "rho0 or cv");
    const long nx = (long)s->nx, ny = (long)s->ny;
    const size_t ncell = s->nx * s->ny;
    const double dx = s->dx, dx2 = dx * dx;
    int32_t *owner = malloc((ncell ? ncell : 1) * sizeof *owner);
    long *centre = malloc((n_pores ? n_pores : 1) * sizeof *centre);
    int32_t *stamp = malloc((ncell ? ncell : 1) * sizeof *stamp);
    double *nearness = malloc((ncell ? ncell : 1) * sizeof *nearness);
    out->spot = calloc(n_pores ? n_pores : 1, sizeof *out->spot);
    double *ring = NULL;
    parcel_list pl = {0};
    if (!owner || !centre || !stamp || !nearness || !out->spot) {
        st = hs_fail(err, HS_ERUN, "subgrid: out of memory for %zu cells, %zu pores", ncell,
                     n_pores);
        goto done;
    }
    for (size_t k = 0; k < ncell; ++k)
        owner[k] = stamp[k] = -1;

    /* 1. the unresolved pores the shock has passed, where they lie, their
     * neighbourhoods (each cell in one at most) */
    for (size_t p = 0; p < n_pores; ++p) {
        centre[p] = -1;
        const double d = 2.0 * pores[p].r;
        if (d >= resolve * dx)
            continue;
        ++out->stats.unresolved;
        long i = (long)floor(pores[p].x / dx);
        i = i < 0 ? 0 : i >= nx ? nx - 1 : i;
        const long j = (long)floor(current_height(s, void0, rho0, i, pores[p].y) / dx);
        long best = -1;
        for (long jj = j - 1; jj <= j + 1; ++jj) {
            if (jj < 0 || jj >= ny)
                continue;
            const size_t k = (size_t)(jj * nx + i);
            if (hs_cell_counts(s, k) && (best < 0 || s->temperature[k] > s->temperature[best]))
                best = (long)k;
        }
        if (best < 0)
            continue; /* not shocked (or no material there) */
        ++out->stats.shocked;
        centre[p] = best;
        /* the pore's unit cell at the table's porosity (where the table
         * measured its hot spot), at least the 3 x 3 cells the solver
         * shares a closing cell's heat over */
        const double unit = d * sqrt(M_PI / (4.0 * t->porosity));
        const long w = lround(fmax(1.0, 0.5 * unit / dx)), ci = best % nx, cj = best / nx;
        for (long jj = cj - w; jj <= cj + w; ++jj)
            for (long ii = ci - w; ii <= ci + w; ++ii) {
                long iw = ii;
                if (s->periodic_x)
                    iw = (ii % nx + nx) % nx;
                if (jj < 0 || jj >= ny || iw < 0 || iw >= nx)
                    continue;
                const size_t k = (size_t)(jj * nx + iw);
                /* a cell in several unit cells goes to the pore it is
                 * nearest to, in units of each one's half-width */
                const double di = (double)(ii - ci), dj = (double)(jj - cj);
                const double score = (di * di + dj * dj) / ((double)w * (double)w);
                if (owner[k] < 0 || score < nearness[k]) {
                    owner[k] = (int32_t)p;
                    nearness[k] = score;
                }
            }
    }

    /* the parcels: at most HS_SUBGRID_SLICES per shocked pore */
    pl.cap = HS_SUBGRID_SLICES * out->stats.shocked;
    if (pl.cap && !(pl.p = malloc(pl.cap * sizeof *pl.p))) {
        st = hs_fail(err, HS_ERUN, "subgrid: out of memory for %zu parcels (%zu MB)", pl.cap,
                     pl.cap * sizeof *pl.p >> 20);
        goto done;
    }

    /* 2. each neighbourhood g (pore g's cells): its ring, its members'
     * parcels. Cells are gathered per owner by a counting sort. */
    size_t n_owned = 0;
    for (size_t k = 0; k < ncell; ++k)
        n_owned += owner[k] >= 0;
    size_t *start = calloc(n_pores + 1, sizeof *start);
    size_t *cells = malloc((n_owned ? n_owned : 1) * sizeof *cells);
    ring = malloc(3 * (8 * n_owned + 1) * sizeof *ring);
    double *T_new = malloc((ncell ? ncell : 1) * sizeof *T_new);
    double *keep = malloc((ncell ? ncell : 1) * sizeof *keep);
    if (!start || !cells || !ring || !T_new || !keep) {
        free(start), free(cells), free(T_new), free(keep);
        st = hs_fail(err, HS_ERUN, "subgrid: out of memory for %zu neighbourhood cells", n_owned);
        goto done;
    }
    for (size_t k = 0; k < ncell; ++k) {
        T_new[k] = s->temperature[k];
        keep[k] = 1.0;
        if (owner[k] >= 0)
            ++start[owner[k] + 1];
    }
    for (size_t p = 0; p < n_pores; ++p)
        start[p + 1] += start[p];
    {
        size_t *fill = malloc((n_pores ? n_pores : 1) * sizeof *fill);
        if (!fill) {
            free(start), free(cells), free(T_new), free(keep);
            st = hs_fail(err, HS_ERUN, "subgrid: out of memory");
            goto done;
        }
        memcpy(fill, start, n_pores * sizeof *fill);
        for (size_t k = 0; k < ncell; ++k)
            if (owner[k] >= 0)
                cells[fill[owner[k]]++] = k;
        free(fill);
    }
    for (size_t g = 0; g < n_pores && st == HS_OK; ++g) {
        if (start[g + 1] == start[g])
            continue;
        ++out->stats.groups;
        double A = 0.0, M = 0.0, S = 0.0, HP = 0.0, HV = 0.0;
        size_t nr = 0;
        double *rT = ring, *rp = ring + 8 * n_owned + 1, *ra = rp + 8 * n_owned + 1;
        for (size_t c = start[g]; c < start[g + 1]; ++c) {
            const size_t k = cells[c];
            if (hs_cell_counts(s, k)) {
                const double a = (1.0 - s->void_fraction[k]) * dx2, m = s->density[k] * dx2;
                A += a;
                M += m;
                S += m * s->temperature[k];
                HP += s->heat_plastic ? m * s->heat_plastic[k] : 0.0;
                HV += s->heat_viscous ? m * s->heat_viscous[k] : 0.0;
            }
            const long ci = (long)(k % s->nx), cj = (long)(k / s->nx);
            for (long jj = cj - 1; jj <= cj + 1; ++jj)
                for (long ii = ci - 1; ii <= ci + 1; ++ii) {
                    const long iw = s->periodic_x ? (ii % nx + nx) % nx : ii;
                    if (jj < 0 || jj >= ny || iw < 0 || iw >= nx)
                        continue;
                    const size_t q = (size_t)(jj * nx + iw);
                    if (owner[q] == (int32_t)g || stamp[q] == (int32_t)g || !hs_cell_counts(s, q))
                        continue;
                    stamp[q] = (int32_t)g;
                    rT[nr] = s->temperature[q];
                    rp[nr] = pressure[q];
                    ra[nr++] = (1.0 - s->void_fraction[q]) * dx2;
                }
        }
        if (nr == 0 || !(A > 0.0) || !(M > 0.0)) {
            ++out->stats.empty;
            continue;
        }
        double p_sum = 0.0, a_sum = 0.0;
        for (size_t r = 0; r < nr; ++r)
            p_sum += ra[r] * rp[r], a_sum += ra[r];
        const double p_local = p_sum / a_sum;
        gsl_sort(rT, 1, nr);
        const double T_bulk = gsl_stats_median_from_sorted_data(rT, 1, nr);
        const double rho = M / A, excess = S - M * T_bulk;
        double P = 0.0; /* sum m (T - T_bulk)^+: the excess of the cells above the bulk */
        for (size_t c = start[g]; c < start[g + 1]; ++c)
            if (hs_cell_counts(s, cells[c]))
                P += s->density[cells[c]] * dx2 * fmax(s->temperature[cells[c]] - T_bulk, 0.0);
        /* the members' hot spots, unscaled */
        const size_t first_parcel = pl.n, first_spot = out->n_spots;
        double want = 0.0, area = 0.0, lift = 0.0;
        for (size_t p = 0; p < n_pores && st == HS_OK; ++p) {
            /* the members: the pores whose centre cell is g's (g itself,
             * and a pore that found the same centre after g) */
            if (centre[p] < 0 || owner[centre[p]] != (int32_t)g)
                continue;
            double ratio, dT[HS_SUBGRID_SLICES], unit_bulk;
            bool clamped;
            const double d = 2.0 * pores[p].r, a_pore = 0.25 * M_PI * d * d;
            if ((st = hs_subgrid_lookup(t, model, d, p_local, &ratio, dT, &unit_bulk, &clamped,
                                        err)))
                break;
            out->stats.clamped += clamped;
            lift += unit_bulk - T_bulk;
            hs_subgrid_spot *sp = &out->spot[out->n_spots++];
            *sp = (hs_subgrid_spot){((double)(centre[p] % nx) + 0.5) * dx,
                                    ((double)(centre[p] / nx) + 0.5) * dx,
                                    d,
                                    p_local,
                                    T_bulk,
                                    0.0,
                                    1.0,
                                    0,
                                    0};
            const double a_q = fmax(ratio, 0.0) * a_pore / HS_SUBGRID_SLICES;
            for (int q = 0; q < HS_SUBGRID_SLICES && a_q > 0.0; ++q) {
                if (push(&pl, (parcel){a_q, rho * a_q, T_bulk + dT[q], HP / M, HV / M,
                                       out->n_spots - 1})) {
                    st = hs_fail(err, HS_ERUN, "subgrid: more parcels than sized (%zu)", pl.cap);
                    break;
                }
                want += rho * a_q * dT[q];
                area += a_q;
            }
        }
        if (st != HS_OK)
            break;
        out->stats.heat_solver += cv * excess;
        out->stats.heat_table += cv * want;
        /* the lift: the neighbourhood's bulk goes from the ring's median
         * toward the members' unit-cell bulk in the table (the matrix
         * state a resolved pore leaves around it). The hot spot has the
         * first call on the cells' excess P above the ring's bulk (with
         * what a lift down frees); a lift up is paid from what it leaves.
         * beta <= 1 below needs scale (want + f1 (P - excess)) <= P -
         * lift M. */
        if (out->n_spots > first_spot)
            lift /= (double)(out->n_spots - first_spot);
        const double f1 = rho * area / M, need = want + f1 * (P - excess);
        const double budget = P + (lift < 0.0 ? -lift * M : 0.0);
        double scale = 1.0;
        if (need > budget)
            scale = budget > 0.0 ? budget / need : 0.0;
        if (lift > 0.0)
            lift = fmin(lift, fmax(P - scale * need, 0.0) / M);
        if (scale * area > HS_SUBGRID_AREA_MAX * A)
            scale = HS_SUBGRID_AREA_MAX * A / area;
        /* a parcel under 1e-5 of a cell would fall below HS_MATERIAL_MIN
         * when split: no hot spot at all then */
        if (pl.n > first_parcel && scale * pl.p[first_parcel].area < 1e-5 * dx2)
            scale = 0.0;
        if (scale < 1.0)
            ++out->stats.scaled;
        double m_hot = 0.0, mT_hot = 0.0;
        for (size_t q = first_parcel; q < pl.n; ++q) {
            pl.p[q].area *= scale;
            pl.p[q].mass *= scale;
            m_hot += pl.p[q].mass;
            mT_hot += pl.p[q].mass * pl.p[q].T;
        }
        if (scale == 0.0) {
            pl.n = first_parcel; /* no parcels: the neighbourhood stays as the solver left it */
            for (size_t sp = first_spot; sp < out->n_spots; ++sp)
                out->spot[sp].scale = 0.0;
            continue;
        }
        /* the cells keep 1 - f of their material, all of it lifted; their
         * excess above the ring's bulk shrinks by beta so that sum m T
         * stays S: (1 - f)(S + lift M - beta P) + mT_hot = S with the
         * parcels at T_bulk + lift + dT, which is
         * beta = (lift M + want' - f excess) / ((1 - f) P). Where that
         * would be negative (a lift down, or a hot spot taking less than
         * its share f of the excess) the lift is raised to beta = 0: the
         * surplus is spread evenly, and no cell above the bulk is
         * warmed. */
        const double f = m_hot / M;
        lift = fmax(lift, (f * excess - (mT_hot - m_hot * T_bulk)) / M);
        double beta = 0.0;
        if (P > 0.0)
            beta = fmax((lift * M + (mT_hot - m_hot * T_bulk) - f * excess) / ((1.0 - f) * P), 0.0);
        mT_hot = 0.0;
        for (size_t q = first_parcel; q < pl.n; ++q) {
            pl.p[q].T += lift;
            mT_hot += pl.p[q].mass * pl.p[q].T;
        }
        for (size_t sp = first_spot; sp < out->n_spots; ++sp) {
            out->spot[sp].scale = scale;
            out->spot[sp].lift = lift;
            out->spot[sp].bulk_T = T_bulk + lift;
        }
        if (out->n_spots > first_spot) {
            out->stats.lift_sum += lift;
            ++out->stats.lifted;
        }
        out->stats.heat_placed += cv * (mT_hot - m_hot * (T_bulk + lift));
        for (size_t c = start[g]; c < start[g + 1]; ++c)
            if (hs_cell_counts(s, cells[c])) {
                const double T = s->temperature[cells[c]];
                T_new[cells[c]] = T + lift - beta * fmax(T - T_bulk, 0.0);
                keep[cells[c]] = 1.0 - f;
            }
    }

    /* 3. the arrays: the grid's cells (the neighbourhoods' at their rest share and
     * temperature), then the parcels, split into pieces of at most a cell */
    size_t n_extra = 0;
    for (size_t q = 0; q < pl.n; ++q)
        n_extra += (size_t)ceil(pl.p[q].area / dx2);
    const size_t n = ncell + n_extra;
    if (st == HS_OK && !(out->buffer = malloc(6 * (n ? n : 1) * sizeof *out->buffer)))
        st = hs_fail(err, HS_ERUN, "subgrid: out of memory for %zu parcels", n_extra);
    if (st == HS_OK) {
        double *T = out->buffer, *vf = T + n, *rho = vf + n, *sh = rho + n, *hp = sh + n,
               *hv = hp + n;
        for (size_t k = 0; k < ncell; ++k) {
            T[k] = T_new[k];
            vf[k] =
                keep[k] < 1.0 ? 1.0 - (1.0 - s->void_fraction[k]) * keep[k] : s->void_fraction[k];
            rho[k] = s->density[k] * keep[k];
            sh[k] = s->shocked[k];
            hp[k] = s->heat_plastic ? s->heat_plastic[k] : 0.0;
            hv[k] = s->heat_viscous ? s->heat_viscous[k] : 0.0;
        }
        size_t e = ncell;
        for (size_t q = 0; q < pl.n; ++q) {
            const size_t pieces = (size_t)ceil(pl.p[q].area / dx2);
            hs_subgrid_spot *sp = &out->spot[pl.p[q].spot];
            if (sp->n == 0)
                sp->first = e - ncell;
            sp->n += pieces;
            for (size_t c = 0; c < pieces; ++c, ++e) {
                const double a = pl.p[q].area / (double)pieces;
                T[e] = pl.p[q].T;
                vf[e] = 1.0 - a / dx2;
                rho[e] = pl.p[q].mass / (double)pieces / dx2;
                sh[e] = 1.0;
                hp[e] = pl.p[q].hp;
                hv[e] = pl.p[q].hv;
            }
        }
        out->view = *s;
        out->view.temperature = T;
        out->view.void_fraction = vf;
        out->view.density = rho;
        out->view.shocked = sh;
        out->view.heat_plastic = s->heat_plastic ? hp : NULL;
        out->view.heat_viscous = s->heat_viscous ? hv : NULL;
        out->view.n_extra = n_extra;
    }
    free(start), free(cells), free(T_new), free(keep);
done:
    free(owner);
    free(centre);
    free(stamp);
    free(nearness);
    free(ring);
    free(pl.p);
    if (st != HS_OK)
        hs_subgrid_applied_free(out);
    return st;
}
