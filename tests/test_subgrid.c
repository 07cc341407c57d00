/* Sub-grid hot spots (include/hotspot/subgrid.h): the redistribution keeps
 * each neighbourhood's sum m T, mass, material area and heat tallies
 * exactly (also where two pores' unit cells overlap and share the cells
 * between them), leaves cells at or under the local bulk alone, and scales
 * down (and counts) a hot spot that
 * asks for more heat than there is; the table's lookup returns its entries
 * at its nodes and interpolates linearly in ln d and in p between them,
 * flagging what lies outside; a table of another material or without the
 * run's model is refused by name; a table built twice writes the same
 * bytes, and the shipped table's entries are what the code makes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hotspot/config.h"
#include "hotspot/subgrid.h"

#define CHECK_REL(a, b, tol)                                                                       \
    CHECK(fabs((double)(a) - (double)(b)) <= (tol)*fabs((double)(b)),                              \
          "%s = %.17g, %s = %.17g, rel %.3g > %.3g", #a, (double)(a), #b, (double)(b),             \
          fabs((double)(a) - (double)(b)) / fabs((double)(b)), (double)(tol))

/* A table of 2 diameters x 2 velocities, model hydro, porosity 5%: entry
 * (i, u) has area ratio 1 + i + u and slices dT_q = (q + 1) (10 + 30 i + 50 u)
 * / 8, pressure 3 GPa (u = 0) or 4 GPa (u = 1) at either diameter. */
static void make_table(hs_subgrid_table *t, double heat_factor)
{
    memset(t, 0, sizeof *t);
    t->n_d = 2;
    t->n_up = 2;
    t->n_models = 1;
    t->models[0] = HS_STRENGTH_HYDRO;
    t->d[0] = 10e-9;
    t->d[1] = 100e-9;
    t->up[0] = 500.0;
    t->up[1] = 700.0;
    t->porosity = 0.05;
    t->cells = 20.0;
    t->dT_min = HS_SUBGRID_DT_MIN;
    t->e = calloc(4, sizeof *t->e);
    for (size_t i = 0; i < 2; ++i)
        for (size_t u = 0; u < 2; ++u) {
            hs_subgrid_entry *e = hs_subgrid_at(t, 0, i, u);
            e->model = HS_STRENGTH_HYDRO;
            e->d = t->d[i];
            e->up = t->up[u];
            e->pressure = u ? 4e9 : 3e9;
            e->area_ratio = 1.0 + (double)i + (double)u;
            e->bulk_T = 425.0 + 4.0 * (double)i + 8.0 * (double)u;
            for (int q = 0; q < HS_SUBGRID_SLICES; ++q)
                e->dT[q] =
                    heat_factor * (q + 1) * (10.0 + 30.0 * (double)i + 50.0 * (double)u) / 8.0;
        }
}

static void test_lookup(void)
{
    hs_subgrid_table t;
    make_table(&t, 1.0);
    hs_error err = {HS_OK, ""};
    double r, dT[HS_SUBGRID_SLICES], tb;
    bool clamped;
    /* the nodes */
    for (size_t i = 0; i < 2; ++i)
        for (size_t u = 0; u < 2; ++u) {
            CHECK_OK(hs_subgrid_lookup(&t, HS_STRENGTH_HYDRO, t.d[i], u ? 4e9 : 3e9, &r, dT, &tb,
                                       &clamped, &err),
                     err);
            const hs_subgrid_entry *e = hs_subgrid_at(&t, 0, i, u);
            CHECK(r == e->area_ratio && !clamped, "node (%zu, %zu): ratio %g, clamped %d", i, u, r,
                  clamped);
            CHECK(memcmp(dT, e->dT, sizeof dT) == 0, "node (%zu, %zu): slices differ", i, u);
            CHECK(tb == e->bulk_T, "node (%zu, %zu): bulk %g, not %g", i, u, tb, e->bulk_T);
        }
    /* halfway in ln d (sqrt(10 x 100) nm) and in p (3.5 GPa): the mean of all four */
    CHECK_OK(hs_subgrid_lookup(&t, HS_STRENGTH_HYDRO, sqrt(10e-9 * 100e-9), 3.5e9, &r, dT, &tb,
                               &clamped, &err),
             err);
    CHECK_NEAR(r, 2.0, 1e-12);
    CHECK_NEAR(tb, 431.0, 1e-12);
    CHECK_NEAR(dT[7], (10.0 + 15.0 + 25.0), 1e-9);
    CHECK(!clamped, "inside the table flagged outside");
    /* a quarter of the way in p at d = 10 nm */
    CHECK_OK(hs_subgrid_lookup(&t, HS_STRENGTH_HYDRO, 10e-9, 3.25e9, &r, dT, &tb, &clamped, &err),
             err);
    CHECK_NEAR(r, 1.25, 1e-12);
    CHECK_NEAR(tb, 427.0, 1e-12);
    /* outside: the nearest edge, flagged */
    CHECK_OK(hs_subgrid_lookup(&t, HS_STRENGTH_HYDRO, 5e-9, 5e9, &r, dT, &tb, &clamped, &err), err);
    CHECK(clamped && r == hs_subgrid_at(&t, 0, 0, 1)->area_ratio, "outside: ratio %g, clamped %d",
          r, clamped);
    /* a model the table lacks */
    CHECK(hs_subgrid_lookup(&t, HS_STRENGTH_SGL, 10e-9, 3e9, &r, dT, &tb, &clamped, &err) ==
              HS_EINPUT,
          "sgl looked up in a hydro table");
    hs_subgrid_table_free(&t);
}

static void test_provenance(void)
{
    hs_error err = {HS_OK, ""};
    hs_config cfg;
    CHECK_OK(hs_config_init(&cfg, &err), err);
    CHECK_OK(hs_config_validate(&cfg, &err), err);
    char *echo = hs_config_echo(&cfg);
    hs_subgrid_table t;
    make_table(&t, 1.0);
    hs_subgrid_material_text(echo, t.material, sizeof t.material);
    CHECK(strstr(t.material, "rho0 = ") && !strstr(t.material, "[slab]"), "material text: %s",
          t.material);
    CHECK_OK(hs_subgrid_table_matches(&t, "t.h5", echo, HS_STRENGTH_HYDRO, &err), err);
    CHECK(hs_subgrid_table_matches(&t, "t.h5", echo, HS_STRENGTH_SGL, &err) == HS_EINPUT &&
              strstr(err.msg, "sgl"),
          "a model the table lacks: %s", err.msg);
    CHECK_OK(hs_config_override(&cfg, "pores.porosity=0.04", &err), err);
    char *porous = hs_config_echo(&cfg);
    CHECK(hs_subgrid_table_matches(&t, "t.h5", porous, HS_STRENGTH_HYDRO, &err) == HS_EINPUT &&
              strstr(err.msg, "porosity"),
          "another porosity: %s", err.msg);
    free(porous);
    CHECK_OK(hs_config_override(&cfg, "pores.porosity=0.05", &err), err);
    CHECK_OK(hs_config_override(&cfg, "material.rho0=1800 kg/m3", &err), err);
    char *other = hs_config_echo(&cfg);
    err = (hs_error){HS_OK, ""};
    CHECK(hs_subgrid_table_matches(&t, "t.h5", other, HS_STRENGTH_HYDRO, &err) == HS_EINPUT &&
              strstr(err.msg, "rho0") && strstr(err.msg, "t.h5"),
          "another material: %s", err.msg);
    free(echo);
    free(other);
    hs_subgrid_table_free(&t);
}

/* A 32 x 32 slab of 40 nm cells at 420 K (+-1 K of structure) with the
 * smeared heat of three unresolved pores: two close (their unit cells
 * overlap), one apart. */
typedef struct {
    size_t nx, ny;
    double dx, *T, *vf, *rho, *sh, *hp, *hv, *p, *void0;
} scene;

static scene make_scene(double rho0)
{
    scene s = {32, 32, 40e-9, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL};
    const size_t n = s.nx * s.ny;
    double **a[] = {&s.T, &s.vf, &s.rho, &s.sh, &s.hp, &s.hv, &s.p, &s.void0};
    for (int k = 0; k < 8; ++k)
        *a[k] = calloc(n, sizeof(double));
    for (size_t k = 0; k < n; ++k) {
        const long i = (long)(k % s.nx), j = (long)(k / s.nx);
        s.T[k] = 420.0 + sin(0.7 * (double)i) * cos(0.3 * (double)j);
        s.rho[k] = rho0;
        s.sh[k] = 1.0;
        s.hp[k] = 10.0 + (double)i;
        s.hv[k] = 5.0 + (double)j;
        s.p[k] = 3.5e9;
        const long c[3][2] = {{8, 8}, {10, 9}, {24, 22}};
        for (int q = 0; q < 3; ++q) {
            const long di = labs(i - c[q][0]), dj = labs(j - c[q][1]);
            if (di <= 1 && dj <= 1)
                s.T[k] += di == 0 && dj == 0 ? 300.0 : 60.0;
        }
    }
    return s;
}

static void scene_free(scene *s)
{
    double *a[] = {s->T, s->vf, s->rho, s->sh, s->hp, s->hv, s->p, s->void0};
    for (int k = 0; k < 8; ++k)
        free(a[k]);
}

typedef struct {
    double mT, m, a, mhp, mhv;
} totals;

static totals sum_view(const hs_snapshot_view *v)
{
    totals t = {0};
    const double dx2 = v->dx * v->dx;
    for (size_t k = 0; k < hs_view_cells(v); ++k) {
        if (!hs_cell_counts(v, k))
            continue;
        const double m = v->density[k] * dx2;
        t.mT += m * v->temperature[k];
        t.m += m;
        t.a += (1.0 - v->void_fraction[k]) * dx2;
        t.mhp += m * v->heat_plastic[k];
        t.mhv += m * v->heat_viscous[k];
    }
    return t;
}

/* bulk_shift moves the table's bulk temperatures: -40 K puts them under
 * the scene's, for a lift down */
static void test_redistribution(double heat_factor, bool expect_scaled, double bulk_shift)
{
    const double rho0 = 1744.0;
    scene sc = make_scene(rho0);
    const hs_snapshot_view v = {sc.nx,  sc.ny, sc.dx, true,  sc.T, sc.vf,
                                sc.rho, sc.sh, sc.hp, sc.hv, 0};
    /* cell centres of (8, 8), (10, 9), (24, 22); 30 nm and 20 nm pores */
    const hs_pore pores[3] = {{.x = 8.5 * sc.dx, .y = 8.5 * sc.dx, .r = 15e-9},
                              {.x = 10.5 * sc.dx, .y = 9.5 * sc.dx, .r = 10e-9},
                              {.x = 24.5 * sc.dx, .y = 22.5 * sc.dx, .r = 15e-9}};
    hs_subgrid_table t;
    make_table(&t, heat_factor);
    for (size_t i = 0; i < 4; ++i)
        t.e[i].bulk_T += bulk_shift;
    hs_error err = {HS_OK, ""};
    hs_subgrid_applied a;
    const double cv = 1000.0;
    CHECK_OK(hs_subgrid_apply(&t, HS_STRENGTH_HYDRO, &v, sc.p, sc.void0, rho0, cv, pores, 3, 4.0,
                              &a, &err),
             err);
    const totals before = sum_view(&v), after = sum_view(&a.view);
    CHECK_REL(after.mT, before.mT, 1e-13);
    CHECK_REL(after.m, before.m, 1e-13);
    CHECK_REL(after.a, before.a, 1e-13);
    CHECK_REL(after.mhp, before.mhp, 1e-13);
    CHECK_REL(after.mhv, before.mhv, 1e-13);
    CHECK(a.stats.unresolved == 3 && a.stats.shocked == 3 && a.stats.groups == 3,
          "unresolved %zu, shocked %zu, neighbourhoods %zu (expected 3, 3, 3)", a.stats.unresolved,
          a.stats.shocked, a.stats.groups);
    CHECK(a.view.n_extra > 0 && a.n_spots == 3, "%zu parcels, %zu spots", a.view.n_extra,
          a.n_spots);
    CHECK((a.stats.scaled > 0) == expect_scaled, "scaled %zu, expected %s", a.stats.scaled,
          expect_scaled ? "some" : "none");
    CHECK(a.stats.heat_placed <= a.stats.heat_table * (1.0 + 1e-12), "placed %g more than asked %g",
          a.stats.heat_placed, a.stats.heat_table);
    /* every parcel is at most one cell of material, at its pore's bulk + dT */
    size_t bad = 0;
    for (size_t k = sc.nx * sc.ny; k < hs_view_cells(&a.view); ++k)
        bad += !(a.view.void_fraction[k] >= 0.0 && a.view.void_fraction[k] < 1.0 &&
                 a.view.temperature[k] >= a.spot[0].bulk_T - 1.0);
    CHECK(bad == 0, "%zu parcels with a void fraction outside [0, 1) or under the bulk", bad);
    /* the placed heat is in J/m: cv sum m (T - T_bulk) over the parcels */
    const double dx2 = sc.dx * sc.dx;
    double placed = 0.0;
    for (size_t q = 0; q < a.n_spots; ++q)
        for (size_t c = 0; c < a.spot[q].n; ++c) {
            const size_t k = sc.nx * sc.ny + a.spot[q].first + c;
            placed += cv * a.view.density[k] * dx2 * (a.view.temperature[k] - a.spot[q].bulk_T);
        }
    CHECK_REL(a.stats.heat_placed, placed, 1e-12);
    /* the lone pore's neighbourhood (its 3 x 3 cells: its unit cell at
     * the table's porosity is under 3 cells across) is lifted to the
     * table's bulk at its diameter and local pressure (the table's
     * 425..437 K over the scene's ring at 420 K); each of its cells moves
     * by the lift less one beta times its excess over the ring's bulk, and
     * the cells around it do not move */
    double r, dT[HS_SUBGRID_SLICES], unit_bulk;
    bool clamped;
    CHECK_OK(hs_subgrid_lookup(&t, HS_STRENGTH_HYDRO, a.spot[2].d, a.spot[2].pressure, &r, dT,
                               &unit_bulk, &clamped, &err),
             err);
    const double ring_bulk = a.spot[2].bulk_T - a.spot[2].lift;
    const size_t kc = 22 * sc.nx + 24;
    const double beta =
        (sc.T[kc] + a.spot[2].lift - a.view.temperature[kc]) / (sc.T[kc] - ring_bulk);
    if (bulk_shift >= 0.0 && !expect_scaled) {
        CHECK(a.spot[2].lift > 0.0, "lift %g K: the table's bulk is above the ring's",
              a.spot[2].lift);
        CHECK_NEAR(a.spot[2].bulk_T, unit_bulk, 1e-9);
        CHECK(beta > 0.0 && beta <= 1.0 + 1e-12, "beta %.17g outside (0, 1]", beta);
    } else if (bulk_shift >= 0.0) {
        /* the hot spot has the first call on the excess: scaled down, it
         * leaves nothing to lift with, and the cells give up all of it */
        CHECK(a.spot[2].scale < 1.0 && a.spot[2].lift == 0.0,
              "scaled by %g, lift %g K: a scaled hot spot leaves no lift", a.spot[2].scale,
              a.spot[2].lift);
        CHECK(fabs(beta - 1.0) < 1e-9, "beta %.17g: a scaled hot spot takes all the excess", beta);
    } else {
        /* down, but only as far as leaves the hot cells' excess as it was
         * (beta 0): the model never warms a cell it takes a hot spot from */
        CHECK(a.spot[2].lift < 0.0 && a.spot[2].bulk_T > unit_bulk,
              "lift %g K to %g K: expected down, stopped above the table's %g K", a.spot[2].lift,
              a.spot[2].bulk_T, unit_bulk);
        CHECK(fabs(beta) < 1e-9,
              "beta %g: a lift down that cannot stop at the table's bulk "
              "stops at beta 0",
              beta);
    }
    size_t off = 0, moved = 0;
    for (size_t k = 0; k < sc.nx * sc.ny; ++k) {
        const long di = labs((long)(k % sc.nx) - 24), dj = labs((long)(k / sc.nx) - 22);
        if (di <= 1 && dj <= 1)
            off += fabs(a.view.temperature[k] -
                        (sc.T[k] + a.spot[2].lift - beta * fmax(sc.T[k] - ring_bulk, 0.0))) > 1e-9;
        else if (di <= 2 && dj <= 2)
            moved += a.view.temperature[k] != sc.T[k];
    }
    CHECK(off == 0 && moved == 0,
          "%zu neighbourhood cells off the lift-and-shrink rule, %zu ring cells moved", off, moved);
    CHECK(a.stats.lifted == 3 &&
              (bulk_shift >= 0.0 ? a.stats.lift_sum >= 0.0 : a.stats.lift_sum < 0.0),
          "%zu lifted, lifts sum %g K", a.stats.lifted, a.stats.lift_sum);
    if (!expect_scaled)
        CHECK_REL(a.stats.heat_placed, a.stats.heat_table, 1e-12);
    /* the histogram counts the parcels: its total is the material area */
    hs_histogram h;
    CHECK_OK(hs_histogram_build(&h, &a.view, 8.5, &err), err);
    CHECK_REL(h.area_total, before.a, 1e-13);
    hs_histogram_free(&h);
    hs_subgrid_applied_free(&a);
    hs_subgrid_table_free(&t);
    scene_free(&sc);
}

static void test_table_bitwise(void)
{
    hs_error err = {HS_OK, ""};
    hs_config cfg;
    CHECK_OK(hs_config_init(&cfg, &err), err);
    CHECK_OK(hs_config_validate(&cfg, &err), err);
    cfg.run.threads = 1;
    const double d = 20e-9, up = 600.0;
    const int model = HS_STRENGTH_HYDRO;
    char *echo = hs_config_echo(&cfg);
    const char *path[2] = {"subgrid_a.h5", "subgrid_b.h5"};
    hs_subgrid_table t[2];
    for (int k = 0; k < 2; ++k) {
        hs_status st =
            hs_subgrid_table_build(&cfg, &d, 1, &up, 1, &model, 1, 8.0, false, &t[k], &err);
        CHECK_OK(st, err);
        if (st != HS_OK) {
            free(echo);
            return;
        }
        CHECK_OK(hs_subgrid_table_write(path[k], &t[k], echo, &err), err);
    }
    const hs_subgrid_entry *e = hs_subgrid_at(&t[0], 0, 0, 0);
    CHECK(e->closed && e->area_ratio > 0.0 && e->pressure > 1e9 && e->dT[0] >= HS_SUBGRID_DT_MIN,
          "entry: closed %d, ratio %g, p %g, dT0 %g", e->closed, e->area_ratio, e->pressure,
          e->dT[0]);
    for (int q = 1; q < HS_SUBGRID_SLICES; ++q)
        CHECK(e->dT[q] >= e->dT[q - 1], "slices not ascending at %d", q);
    FILE *f[2] = {fopen(path[0], "rb"), fopen(path[1], "rb")};
    CHECK(f[0] && f[1], "tables not written");
    if (f[0] && f[1]) {
        long same = 1, n = 0;
        int a, b;
        do {
            a = fgetc(f[0]);
            b = fgetc(f[1]);
            same &= a == b;
            ++n;
        } while (a != EOF && b != EOF);
        CHECK(same, "the two tables' files differ (%ld bytes read)", n);
    }
    for (int k = 0; k < 2; ++k)
        if (f[k])
            fclose(f[k]);
    hs_subgrid_table back;
    CHECK_OK(hs_subgrid_table_read(path[0], &back, &err), err);
    if (back.e) {
        const hs_subgrid_entry *r = hs_subgrid_at(&back, 0, 0, 0);
        CHECK(memcmp(r->dT, e->dT, sizeof e->dT) == 0 && r->area_ratio == e->area_ratio &&
                  r->pressure == e->pressure && strcmp(back.material, t[0].material) == 0,
              "read back differs");
        hs_subgrid_table_free(&back);
    }
    CHECK(hs_subgrid_table_read("no-such-table.h5", &back, &err) == HS_EINPUT,
          "a missing table read");
    for (int k = 0; k < 2; ++k) {
        hs_subgrid_table_free(&t[k]);
        remove(path[k]);
    }
    free(echo);
}

/* A table run's column: HS_SUBGRID_STACK pores inside the box, apart
 * (periodic images too), W apart in y, at the configuration's porosity
 * (within the box width's rounding to whole cells), staggered where they
 * fit and on the axis where they do not. */
static void test_column(double phi, bool staggered)
{
    hs_error err = {HS_OK, ""};
    hs_config cfg, box;
    CHECK_OK(hs_config_init(&cfg, &err), err);
    cfg.pores.porosity = phi;
    const double d = 70e-9;
    CHECK_OK(hs_subgrid_column(&cfg, HS_STRENGTH_SGL, d, 600.0, 20.0, &box, &err), err);
    const double W = box.slab.width, dx = box.mesh.cell;
    CHECK(box.n_regions == HS_SUBGRID_STACK && box.slab.bc_x == HS_BC_PERIODIC &&
              box.run.strength == HS_STRENGTH_SGL && box.impact.up == 600.0,
          "phi %g: %zu regions, bc_x %d", phi, box.n_regions, (int)box.slab.bc_x);
    const double porosity = 0.25 * M_PI * d * d / (W * W);
    CHECK(fabs(porosity / phi - 1.0) < 2.0 * dx / W, "phi %g: the column's porosity is %g", phi,
          porosity);
    for (int k = 0; k < (int)box.n_regions; ++k) {
        const hs_region *r = &box.regions[k];
        CHECK(r->shape == HS_SHAPE_CIRCLE && r->material == HS_MATERIAL_VOID && r->r == 0.5 * d &&
                  r->cx - r->r > 0.0 && r->cx + r->r < W && r->cy - r->r > 0.0 &&
                  r->cy + r->r < box.slab.height,
              "phi %g: pore %d (%g, %g) nm not inside the %g x %g nm box", phi, k, 1e9 * r->cx,
              1e9 * r->cy, 1e9 * W, 1e9 * box.slab.height);
        CHECK((fabs(r->cx - 0.5 * W) > 0.1 * W) == staggered, "phi %g: pore %d at x %g of %g", phi,
              k, r->cx, W);
        if (k == 0)
            continue;
        const hs_region *b = &box.regions[k - 1];
        CHECK(fabs(r->cy - b->cy - W) < 1e-12 * W, "phi %g: pores %d, %d are %g apart in y", phi,
              k - 1, k, r->cy - b->cy);
        for (int shift = -1; shift <= 1; ++shift) {
            const double gap = hypot(r->cx - b->cx + shift * W, r->cy - b->cy) - d;
            CHECK(gap > 2.0 * dx, "phi %g: pores %d, %d overlap (gap %g nm)", phi, k - 1, k,
                  1e9 * gap);
        }
    }
}

/* The shipped tables (HS_SUBGRID_SHIPPED, with the main job's conduction,
 * and HS_SUBGRID_SHIPPED_ADIABATIC) are what `hotspot study subgrid` makes
 * now: two entries of each, rebuilt from examples/hns-slab.ini with
 * run.cfl=0.6 (and material.conductivity=0), as the commands in
 * distributions/subgrid/README.md make them, are the same bits (a solver
 * change that moves them needs the tables rebuilt with those commands). */
static void test_shipped(const char *file, const char *override)
{
    hs_error err = {HS_OK, ""};
    char path[HS_PATH_MAX];
    snprintf(path, sizeof path, "%s/%s", HOTSPOT_DATADIR, file);
    hs_subgrid_table t;
    hs_status st = hs_subgrid_table_read(path, &t, &err);
    CHECK_OK(st, err);
    if (st != HS_OK)
        return;
    hs_config cfg;
    CHECK_OK(hs_config_init(&cfg, &err), err);
    CHECK_OK(hs_config_load(&cfg, HOTSPOT_DATADIR "/examples/hns-slab.ini", &err), err);
    CHECK_OK(hs_config_override(&cfg, "run.cfl=0.6", &err), err);
    if (override)
        CHECK_OK(hs_config_override(&cfg, override, &err), err);
    CHECK_OK(hs_config_validate(&cfg, &err), err);
    char *echo = hs_config_echo(&cfg);
    CHECK(echo && hs_subgrid_table_matches(&t, path, echo, HS_STRENGTH_SGL, &err) == HS_OK,
          "%s fits its configuration: %s", file, err.msg);
    free(echo);
    for (size_t m = 0; m < t.n_models; ++m) {
        const hs_subgrid_entry *want = hs_subgrid_at(&t, m, 0, t.n_up / 2);
        hs_subgrid_entry got;
        CHECK_OK(hs_subgrid_entry_run(&cfg, want->model, want->d, want->up, t.cells, &got, &err),
                 err);
        CHECK(memcmp(got.dT, want->dT, sizeof got.dT) == 0 && got.area_ratio == want->area_ratio &&
                  got.pressure == want->pressure && got.bulk_T == want->bulk_T &&
                  got.t_read == want->t_read && got.steps == want->steps,
              "%s: entry (model %d, d %g nm, up %g m/s) is not what the code makes: ratio "
              "%.17g vs %.17g, p %.17g vs %.17g, steps %ld vs %ld",
              file, want->model, 1e9 * want->d, want->up, got.area_ratio, want->area_ratio,
              got.pressure, want->pressure, got.steps, want->steps);
    }
    hs_subgrid_table_free(&t);
}

int main(void)
{
    test_lookup();
    test_provenance();
    test_redistribution(1.0, false, 0.0);
    test_redistribution(40.0, true, 0.0);
    test_redistribution(1.0, false, -40.0);
    test_column(0.05, true);
    test_column(0.3, false);
    test_table_bitwise();
    test_shipped(HS_SUBGRID_SHIPPED, NULL);
    test_shipped(HS_SUBGRID_SHIPPED_ADIABATIC, "material.conductivity=0");
    return check_report("subgrid");
}
