/* The hotspot key table (DESIGN §4) and the checks that span several keys.
 * Defaults are the paper's slab: 15 x 25 um of HNS, 5% porosity, 20 nm cells
 * (Wood et al., PRB 97 014109 (2018), Fig. 7). */
#include "hotspot/config.h"

#include <ini.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define OFF(field) offsetof(hs_config, field)

static const hs_choice bc_x_choices[] = {{"periodic", HS_BC_PERIODIC},
                                         {"wall", HS_BC_WALL},
                                         {"transmissive", HS_BC_TRANSMISSIVE},
                                         {NULL, 0}};
static const hs_choice bc_bottom_choices[] = {{"wall", HS_BC_WALL},
                                              {"periodic", HS_BC_PERIODIC},
                                              {"transmissive", HS_BC_TRANSMISSIVE},
                                              {NULL, 0}};
static const hs_choice bc_top_choices[] = {{"void", HS_BC_VOID},
                                           {"periodic", HS_BC_PERIODIC},
                                           {"transmissive", HS_BC_TRANSMISSIVE},
                                           {"wall", HS_BC_WALL},
                                           {NULL, 0}};

static const hs_choice material_choices[] = {
    {"hns", HS_MATERIAL_HNS}, {"ideal-gas", HS_MATERIAL_IDEAL_GAS}, {NULL, 0}};
static const hs_choice strength_choices[] = {{"none", HS_STRENGTH_NONE},
                                             {"hydro", HS_STRENGTH_HYDRO},
                                             {"sgl", HS_STRENGTH_SGL},
                                             {NULL, 0}};
static const hs_choice remap_choices[] = {
    {"vanleer", HS_REMAP_VANLEER}, {"donor", HS_REMAP_DONOR}, {NULL, 0}};
static const hs_choice quiescent_choices[] = {
    {"skip", HS_QUIESCENT_SKIP}, {"compute", HS_QUIESCENT_COMPUTE}, {NULL, 0}};
static const hs_choice interface_choices[] = {
    {"plic", HS_INTERFACE_PLIC}, {"none", HS_INTERFACE_NONE}, {NULL, 0}};

#define MAT(key, dim, lo, flags, help)                                                     \
    {"material", #key, HS_KEY_REAL, dim, "", lo, INFINITY, flags, NULL, OFF(material.key), help}

/* Densest packing of equal disks, pi / (2 sqrt 3): no porosity beyond it. */
#define HEX_PACKING 0.9068996821171089

static const hs_key config_keys[] = {
    {"slab", "width", HS_KEY_REAL, HS_DIM_LENGTH, "15 um", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(slab.width), "lateral size (x)"},
    {"slab", "height", HS_KEY_REAL, HS_DIM_LENGTH, "25 um", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(slab.height), "size along the shock (y)"},
    {"slab", "bc_x", HS_KEY_CHOICE, HS_DIM_NONE, "periodic", NAN, NAN, 0, bc_x_choices,
     OFF(slab.bc_x), "lateral boundaries"},
    {"slab", "bc_bottom", HS_KEY_CHOICE, HS_DIM_NONE, "wall", NAN, NAN, 0, bc_bottom_choices,
     OFF(slab.bc_bottom), "y = 0: the piston face"},
    {"slab", "bc_top", HS_KEY_CHOICE, HS_DIM_NONE, "void", NAN, NAN, 0, bc_top_choices,
     OFF(slab.bc_top), "y = height: free surface"},
    {"pores", "distribution", HS_KEY_PATH, HS_DIM_NONE, "distributions/hns-damm.ini", NAN, NAN, 0,
     NULL, OFF(pores.distribution), "pore-diameter distribution file"},
    {"pores", "porosity", HS_KEY_REAL, HS_DIM_NONE, "0.05", 0, HEX_PACKING, HS_KEY_MIN_OPEN, NULL,
     OFF(pores.porosity), "target area fraction"},
    {"pores", "seed", HS_KEY_INT, HS_DIM_NONE, "1", 0, 4294967295.0, 0, NULL, OFF(pores.seed),
     "random seed"},
    {"pores", "min_gap", HS_KEY_REAL, HS_DIM_LENGTH, "0 nm", 0, INFINITY, 0, NULL,
     OFF(pores.min_gap), "smallest surface gap between pores"},
    {"pores", "d_min", HS_KEY_REAL, HS_DIM_LENGTH, "", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(pores.d_min), "overrides the distribution's lower truncation"},
    {"pores", "d_max", HS_KEY_REAL, HS_DIM_LENGTH, "", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(pores.d_max), "overrides the distribution's upper truncation"},
    {"pores", "list", HS_KEY_PATH, HS_DIM_NONE, "", NAN, NAN, 0, NULL, OFF(pores.list),
     "x,y,d CSV of pores; replaces sampling"},
    {"mesh", "cell", HS_KEY_REAL, HS_DIM_LENGTH, "20 nm", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(mesh.cell), "square cell size"},
    {"mesh", "resolve", HS_KEY_REAL, HS_DIM_NONE, "4", 1, INFINITY, 0, NULL, OFF(mesh.resolve),
     "cells across a pore for it to count as resolved"},
    {"mesh", "supersample", HS_KEY_INT, HS_DIM_NONE, "4", 1, 16, 0, NULL, OFF(mesh.supersample),
     "level-set samples per cell edge in voxelization"},
    {"scale", "diameter", HS_KEY_REAL, HS_DIM_LENGTH, "", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(scale.diameter),
     "scale the slab and its regions so that the scene's pore (its first void circle) has this "
     "diameter (unset: as written)"},
    {"scale", "cells_across", HS_KEY_REAL, HS_DIM_NONE, "20", 4, 400, 0, NULL,
     OFF(scale.cells_across), "with diameter: the cell is diameter / cells_across"},
    {"material", "name", HS_KEY_CHOICE, HS_DIM_NONE, "hns", NAN, NAN, 0, material_choices,
     OFF(material.name), "the material (with void); unset values below are its built-in ones"},
    MAT(rho0, HS_DIM_DENSITY, 0, HS_KEY_MIN_OPEN, "reference density"),
    MAT(c0, HS_DIM_VELOCITY, 0, HS_KEY_MIN_OPEN, "Us = c0 + s up"),
    MAT(s, HS_DIM_NONE, 0, 0, "Us = c0 + s up"),
    MAT(gamma0, HS_DIM_NONE, 0, 0, "Grueneisen parameter, Gamma rho = Gamma0 rho0"),
    MAT(cv, HS_DIM_SPECIFIC_HEAT, 0, HS_KEY_MIN_OPEN, "specific heat"),
    MAT(T0, HS_DIM_TEMPERATURE, 0, HS_KEY_MIN_OPEN, "reference temperature"),
    MAT(conductivity, HS_DIM_CONDUCTIVITY, 0, 0,
        "thermal conductivity (unset or 0: none, adiabatic as in the paper)"),
    MAT(G0, HS_DIM_PRESSURE, 0, HS_KEY_MIN_OPEN, "shear modulus"),
    MAT(Y_A, HS_DIM_PRESSURE, 0, 0, "athermal yield strength"),
    MAT(T_m0, HS_DIM_TEMPERATURE, 0, HS_KEY_MIN_OPEN, "melt temperature at rho0"),
    MAT(C1, HS_DIM_RATE, 0, HS_KEY_MIN_OPEN, "SGL rate constant"),
    MAT(C2, HS_DIM_VISCOSITY, 0, 0, "SGL drag coefficient"),
    MAT(Y_P, HS_DIM_PRESSURE, 0, HS_KEY_MIN_OPEN, "SGL Peierls stress"),
    MAT(U_K, HS_DIM_TEMPERATURE, 0, 0, "SGL kink-pair energy / k"),
    {"material", "gamma", HS_KEY_REAL, HS_DIM_NONE, "", 1, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(material.gamma), "ideal gas: ratio of specific heats"},
    {"impact", "up", HS_KEY_REAL, HS_DIM_VELOCITY, "0.6 km/s", 0, INFINITY, 0, NULL, OFF(impact.up),
     "piston velocity (0: no impact)"},
    {"run", "strength", HS_KEY_CHOICE, HS_DIM_NONE, "none", NAN, NAN, 0, strength_choices,
     OFF(run.strength), "strength model"},
    {"run", "cfl", HS_KEY_REAL, HS_DIM_NONE, "0.4", 0, 1, HS_KEY_MIN_OPEN, NULL, OFF(run.cfl),
     "Courant number"},
    {"run", "end", HS_KEY_TEXT, HS_DIM_NONE, "shock", NAN, NAN, 0, NULL, OFF(run.end),
     "shock (the shock reaches the free surface) or a time"},
    {"run", "snapshots", HS_KEY_INT, HS_DIM_NONE, "8", 1, 10000, 0, NULL, OFF(run.snapshots),
     "snapshots written, evenly in time"},
    {"run", "threads", HS_KEY_INT, HS_DIM_NONE, "0", 0, 1024, 0, NULL, OFF(run.threads),
     "OpenMP threads (0: all cores)"},
    {"run", "max_steps", HS_KEY_INT, HS_DIM_NONE, "10000000", 1, 1e12, 0, NULL,
     OFF(run.max_steps), "guard: stop after this many steps"},
    {"run", "q_quad", HS_KEY_REAL, HS_DIM_NONE, "2.0", 0, 100, 0, NULL, OFF(run.q_quad),
     "quadratic artificial viscosity coefficient"},
    {"run", "q_lin", HS_KEY_REAL, HS_DIM_NONE, "0.15", 0, 100, 0, NULL, OFF(run.q_lin),
     "linear artificial viscosity coefficient"},
    {"run", "hourglass", HS_KEY_REAL, HS_DIM_NONE, "0.1", 0, 1, 0, NULL, OFF(run.hourglass),
     "viscous hourglass control with strength (Flanagan-Belytschko; 0: off)"},
    {"run", "remap", HS_KEY_CHOICE, HS_DIM_NONE, "vanleer", NAN, NAN, 0, remap_choices,
     OFF(run.remap), "remap order: vanleer (second) or donor (first)"},
    {"run", "interfaces", HS_KEY_CHOICE, HS_DIM_NONE, "plic", NAN, NAN, 0, interface_choices,
     OFF(run.interfaces), "material-void interfaces: Youngs PLIC or none (diffuse)"},
    {"run", "quiescent", HS_KEY_CHOICE, HS_DIM_NONE, "skip", NAN, NAN, 0, quiescent_choices,
     OFF(run.quiescent),
     "the still material ahead of the shock: skip (step only the rows a wave has reached) or "
     "compute"},
    {"run", "checkpoint", HS_KEY_REAL, HS_DIM_TIME, "", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(run.checkpoint),
     "wall-clock interval between checkpoints (unset: none; --restart continues from one)"},
    {"run", "memory_limit", HS_KEY_REAL, HS_DIM_BYTES, "", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     OFF(run.memory_limit), "refuse jobs estimated above this (unset: 80% of the machine's memory)"},
};

#define ROFF(field) offsetof(hs_region, field)
#define RLEN(key, lo, flags)                                                                \
    {"region", #key, HS_KEY_REAL, HS_DIM_LENGTH, "", lo, INFINITY, flags, NULL, ROFF(key), NULL}

enum { FILL_MATERIAL = -1 };

static const hs_choice shape_choices[] = {
    {"rectangle", HS_SHAPE_RECTANGLE}, {"circle", HS_SHAPE_CIRCLE}, {NULL, 0}};
static const hs_choice region_material_choices[] = {{"fill", FILL_MATERIAL},
                                                    {"hns", HS_MATERIAL_HNS},
                                                    {"ideal-gas", HS_MATERIAL_IDEAL_GAS},
                                                    {"void", HS_MATERIAL_VOID},
                                                    {NULL, 0}};

static const hs_key region_keys[] = {
    {"region", "shape", HS_KEY_CHOICE, HS_DIM_NONE, NULL, NAN, NAN, 0, shape_choices,
     ROFF(shape), "rectangle (x0 x1 y0 y1) or circle (cx cy r)"},
    RLEN(x0, -INFINITY, 0),
    RLEN(x1, -INFINITY, 0),
    RLEN(y0, -INFINITY, 0),
    RLEN(y1, -INFINITY, 0),
    RLEN(cx, -INFINITY, 0),
    RLEN(cy, -INFINITY, 0),
    RLEN(r, 0, HS_KEY_MIN_OPEN),
    {"region", "material", HS_KEY_CHOICE, HS_DIM_NONE, "fill", NAN, NAN, 0,
     region_material_choices, ROFF(material), "fill keeps the run's material"},
    {"region", "density", HS_KEY_REAL, HS_DIM_DENSITY, "", 0, INFINITY, HS_KEY_MIN_OPEN, NULL,
     ROFF(density), NULL},
    {"region", "pressure", HS_KEY_REAL, HS_DIM_PRESSURE, "", -INFINITY, INFINITY, 0, NULL,
     ROFF(pressure), NULL},
    {"region", "temperature", HS_KEY_REAL, HS_DIM_TEMPERATURE, "", 0, INFINITY, HS_KEY_MIN_OPEN,
     NULL, ROFF(temperature), NULL},
    {"region", "velocity_x", HS_KEY_REAL, HS_DIM_VELOCITY, "", -INFINITY, INFINITY, 0, NULL,
     ROFF(velocity_x), NULL},
    {"region", "velocity_y", HS_KEY_REAL, HS_DIM_VELOCITY, "", -INFINITY, INFINITY, 0, NULL,
     ROFF(velocity_y), NULL},
    {"region", "velocity_r", HS_KEY_REAL, HS_DIM_VELOCITY, "", -INFINITY, INFINITY, 0, NULL,
     ROFF(velocity_r), "circles: radial velocity (negative inward)"},
};
enum { N_REGION_KEYS = sizeof region_keys / sizeof region_keys[0] };

/* [region.NAME] sections: each name gets its own keyset over hs_region. */
static hs_status region_hook(hs_keyset *ks, const char *section, const char *name,
                             const char *value, int line, const char *dir, hs_error *err)
{
    hs_config *cfg = ks->hook_data;
    char where[HS_PATH_MAX + 32];
    if (line > 0)
        snprintf(where, sizeof where, "%s:%d", ks->file, line);
    else
        snprintf(where, sizeof where, "command line");
    if (strncmp(section, "region.", 7) != 0 || section[7] == '\0')
        return hs_fail(err, HS_EINPUT,
                       "%s: [%s]: unknown section; known: [slab], [pores], [mesh], [material], "
                       "[scale], [impact], [run], [region.NAME]",
                       where, section);
    size_t r = 0;
    while (r < cfg->n_regions && strcmp(cfg->region_sections[r], section) != 0)
        ++r;
    if (r == cfg->n_regions) {
        if (r == HS_MAX_REGIONS)
            return hs_fail(err, HS_EINPUT, "%s: [%s]: more than %d regions", where, section,
                           HS_MAX_REGIONS);
        if (strlen(section + 7) >= sizeof cfg->regions[r].name)
            return hs_fail(err, HS_EINPUT, "%s: [%s]: region name too long", where, section);
        hs_region *reg = &cfg->regions[r];
        memset(reg, 0, sizeof *reg);
        snprintf(reg->name, sizeof reg->name, "%s", section + 7);
        snprintf(cfg->region_sections[r], sizeof cfg->region_sections[r], "%s", section);
        hs_keyset *rks = &cfg->region_keys[r];
        hs_status st = hs_keyset_init(rks, region_keys, N_REGION_KEYS, reg, ".", err);
        if (st != HS_OK)
            return st;
        rks->section_name = cfg->region_sections[r];
        cfg->n_regions = r + 1;
    }
    hs_keyset *rks = &cfg->region_keys[r];
    snprintf(rks->file, sizeof rks->file, "%s", ks->file);
    const int k = hs_keyset_find(rks, "region", name);
    if (k < 0) {
        char list[512];
        hs_keyset_list_keys(rks, "region", list, sizeof list);
        return hs_fail(err, HS_EINPUT, "%s: [%s] %s: unknown key; [%s] takes %s", where, section,
                       name, section, list);
    }
    if (line > 0 && rks->line[k] > 0)
        return hs_fail(err, HS_EINPUT, "%s: [%s] %s: set twice (first on line %d)", where,
                       section, name, rks->line[k]);
    return hs_keyset_set(rks, k, value, dir, line, err);
}

const char *hs_data_dir(void)
{
    const char *env = getenv("HOTSPOT_DATADIR");
    return (env && env[0]) ? env : HOTSPOT_DATADIR;
}

hs_status hs_config_init(hs_config *cfg, hs_error *err)
{
    cfg->n_regions = 0;
    hs_status st = hs_keyset_init(&cfg->keys, config_keys,
                                  sizeof config_keys / sizeof config_keys[0], cfg, hs_data_dir(),
                                  err);
    cfg->keys.hook = region_hook;
    cfg->keys.hook_data = cfg;
    return st;
}

bool hs_config_no_pores(const hs_config *cfg)
{
    const char *slash = strrchr(cfg->pores.distribution, '/');
    return strcmp(slash ? slash + 1 : cfg->pores.distribution, "none") == 0;
}

hs_status hs_config_load(hs_config *cfg, const char *path, hs_error *err)
{
    return hs_keyset_load(&cfg->keys, path, err);
}

hs_status hs_config_override(hs_config *cfg, const char *assignment, hs_error *err)
{
    return hs_keyset_override(&cfg->keys, assignment, err);
}

int hs_config_key(const hs_config *cfg, const char *section, const char *name)
{
    return hs_keyset_find(&cfg->keys, section, name);
}

typedef struct {
    const char *section, *key;
    char *out;
    size_t size;
} text_lookup;

static int text_find(void *user, const char *section, const char *name, const char *value)
{
    text_lookup *l = user;
    if (strcmp(section, l->section) == 0 && strcmp(name, l->key) == 0)
        snprintf(l->out, l->size, "%s", value);
    return 1;
}

void hs_config_text_value(const char *text, const char *section, const char *key, char *out,
                          size_t size)
{
    text_lookup l = {section, key, out, size};
    out[0] = '\0';
    hs_ini_parse_text(text ? text : "", text_find, &l);
}

/* Is the line a key that does not change the answer: [run] checkpoint,
 * threads or memory_limit (set or commented out as unset)? */
static bool ignored_key(const char *section, const char *line, size_t len)
{
    if (strcmp(section, "run") != 0)
        return false;
    static const char *const keys[] = {"checkpoint", "threads", "memory_limit"};
    const char *p = line;
    if (len > 2 && p[0] == ';' && p[1] == ' ')
        p += 2;
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; ++k) {
        const size_t n = strlen(keys[k]);
        if ((size_t)(p - line) + n < len && strncmp(p, keys[k], n) == 0 && p[n] == ' ')
            return true;
    }
    return false;
}

/* The next line of text at *pos that counts (tracking its section);
 * false at the end. */
static bool next_line(const char *text, size_t *pos, char *section, size_t size,
                      const char **line, size_t *len)
{
    while (text[*pos]) {
        const char *start = text + *pos;
        const char *end = strchr(start, '\n');
        const size_t n = end ? (size_t)(end - start) : strlen(start);
        *pos += n + (end ? 1 : 0);
        if (n >= 2 && start[0] == '[') {
            const char *close = memchr(start, ']', n);
            if (close)
                snprintf(section, size, "%.*s", (int)(close - start - 1), start + 1);
        }
        if (n == 0 || ignored_key(section, start, n))
            continue;
        *line = start;
        *len = n;
        return true;
    }
    return false;
}

bool hs_config_text_differs(const char *a, const char *b, char *what, size_t size)
{
    size_t pa = 0, pb = 0;
    char sa[64] = "", sb[64] = "";
    for (;;) {
        const char *la = NULL, *lb = NULL;
        size_t na = 0, nb = 0;
        const bool ha = next_line(a, &pa, sa, sizeof sa, &la, &na);
        const bool hb = next_line(b, &pb, sb, sizeof sb, &lb, &nb);
        if (!ha && !hb)
            return false;
        if (ha != hb || na != nb || memcmp(la, lb, na) != 0) {
            snprintf(what, size, "[%s] '%.*s' against [%s] '%.*s'", sa,
                     ha ? (int)(na > 80 ? 80 : na) : 0, ha ? la : "", sb,
                     hb ? (int)(nb > 80 ? 80 : nb) : 0, hb ? lb : "");
            return true;
        }
    }
}

void hs_config_copy(hs_config *dst, const hs_config *src)
{
    *dst = *src;
    dst->keys.target = dst;
    for (size_t r = 0; r < dst->n_regions; ++r)
        dst->region_keys[r].target = &dst->regions[r];
}

char *hs_config_echo(const hs_config *cfg)
{
    char *text = hs_keyset_echo(&cfg->keys);
    for (size_t r = 0; text && r < cfg->n_regions; ++r) {
        char *part = hs_keyset_echo(&cfg->region_keys[r]);
        char *joined = part ? malloc(strlen(text) + strlen(part) + 2) : NULL;
        if (joined)
            sprintf(joined, "%s\n%s", text, part);
        free(text);
        free(part);
        text = joined;
    }
    return text;
}

/* Built-in material values (DESIGN §8 table): HNS from Wood et al., PRB 97
 * 014109 (2018), Table 1 (rho0, Gamma0, G0, Y_A, T_m0, C1, C2, Y_P, U_K);
 * c0, s and cv are estimates (no public HNS fit found). The ideal gas is
 * air-like (gamma 1.4, cv 717.5 J/(kg K)), for verification scenes. */
static void fill_material(hs_material_config *m)
{
    const bool gas = m->name == HS_MATERIAL_IDEAL_GAS;
    const struct {
        double *slot, hns, gas;
    } table[] = {
        {&m->rho0, 1744.0, 1.0},  {&m->c0, 2700.0, NAN},   {&m->s, 2.00, NAN},
        {&m->gamma0, 1.625, NAN}, {&m->cv, 1000.0, 717.5}, {&m->T0, 300.0, 300.0},
        {&m->G0, 5686e6, 0.0},    {&m->Y_A, 140e6, 0.0},   {&m->T_m0, 588.0, NAN},
        {&m->C1, 2.025e11, NAN},  {&m->C2, 1.125, NAN},    {&m->Y_P, 1114e6, NAN},
        {&m->U_K, 1576.0, NAN},   {&m->gamma, NAN, 1.4},
    };
    for (size_t k = 0; k < sizeof table / sizeof table[0]; ++k)
        if (isnan(*table[k].slot))
            *table[k].slot = gas ? table[k].gas : table[k].hns;
    /* no conduction, unset or 0, is one model, echoed as unset (so that a
     * sub-grid table built before the key existed still matches) */
    if (m->conductivity == 0.0)
        m->conductivity = NAN;
}

static hs_status check_region(const hs_config *cfg, size_t r, hs_error *err)
{
    const hs_region *g = &cfg->regions[r];
    const hs_keyset *ks = &cfg->region_keys[r];
    const double W = cfg->slab.width, H = cfg->slab.height, tol = 1e-12 * fmax(W, H);
    const int shape_key = hs_keyset_find(ks, "region", "shape");
    if (!hs_keyset_given(ks, shape_key))
        return hs_fail(err, HS_EINPUT, "%s: [%s] shape: required key missing", ks->file,
                       cfg->region_sections[r]);
    const char *need[2][4] = {{"x0", "x1", "y0", "y1"}, {"cx", "cy", "r", NULL}};
    const char *other[2][4] = {{"cx", "cy", "r", NULL}, {"x0", "x1", "y0", "y1"}};
    for (int q = 0; q < 4; ++q) {
        const char *n = need[g->shape][q], *o = other[g->shape][q];
        if (n && !hs_keyset_given(ks, hs_keyset_find(ks, "region", n)))
            return hs_keyset_fail(ks, shape_key, err, "%s needs %s",
                                  g->shape == HS_SHAPE_RECTANGLE ? "rectangle" : "circle", n);
        if (o && hs_keyset_given(ks, hs_keyset_find(ks, "region", o)))
            return hs_keyset_fail(ks, hs_keyset_find(ks, "region", o), err,
                                  "does not apply to shape = %s",
                                  g->shape == HS_SHAPE_RECTANGLE ? "rectangle" : "circle");
    }
    double bx0, bx1, by0, by1;
    if (g->shape == HS_SHAPE_RECTANGLE) {
        if (!(g->x1 > g->x0) || !(g->y1 > g->y0))
            return hs_keyset_fail(ks, hs_keyset_find(ks, "region", "x1"), err,
                                  "needs x0 < x1 and y0 < y1");
        bx0 = g->x0, bx1 = g->x1, by0 = g->y0, by1 = g->y1;
    } else {
        bx0 = g->cx - g->r, bx1 = g->cx + g->r, by0 = g->cy - g->r, by1 = g->cy + g->r;
    }
    /* a pore may cross a wall at x, a mirror plane: the part inside is the
     * half of a pore centred on it (examples/paper-pore.ini) */
    const bool mirror_x = cfg->slab.bc_x == HS_BC_WALL;
    const bool partly = (!mirror_x && (bx0 < -tol || bx1 > W + tol)) || by0 < -tol ||
                        by1 > H + tol;
    const bool misses = bx1 <= 0.0 || bx0 >= W || by1 <= 0.0 || by0 >= H;
    if (misses || (partly && g->material == HS_MATERIAL_VOID))
        return hs_keyset_fail(ks, shape_key, err,
                              "the region [%g, %g] x [%g, %g] m reaches outside the slab "
                              "[0, %g] x [0, %g] m%s",
                              bx0, bx1, by0, by1, W, H,
                              misses ? "" : " (a pore must lie inside it, or cross a wall at x)");
    const int mat_key = hs_keyset_find(ks, "region", "material");
    if (g->material != FILL_MATERIAL && g->material != HS_MATERIAL_VOID &&
        g->material != cfg->material.name)
        return hs_keyset_fail(ks, mat_key, err,
                              "one material per run (with void): [material] name is %s",
                              cfg->material.name == HS_MATERIAL_HNS ? "hns" : "ideal-gas");
    const char *state[] = {"density",    "pressure",   "temperature",
                           "velocity_x", "velocity_y", "velocity_r"};
    if (!isnan(g->velocity_r) && g->shape != HS_SHAPE_CIRCLE)
        return hs_keyset_fail(ks, hs_keyset_find(ks, "region", "velocity_r"), err,
                              "applies to circles only");
    if (g->material == HS_MATERIAL_VOID)
        for (int q = 0; q < 6; ++q)
            if (hs_keyset_given(ks, hs_keyset_find(ks, "region", state[q])))
                return hs_keyset_fail(ks, hs_keyset_find(ks, "region", state[q]), err,
                                      "void has no state; remove it or set a material");
    if (!isnan(g->pressure) && !isnan(g->temperature))
        return hs_keyset_fail(ks, hs_keyset_find(ks, "region", "temperature"), err,
                              "give pressure or temperature, not both");
    if (g->material == HS_MATERIAL_VOID && g->shape == HS_SHAPE_CIRCLE &&
        2.0 * g->r < cfg->mesh.resolve * cfg->mesh.cell)
        return hs_keyset_fail(ks, hs_keyset_find(ks, "region", "r"), err,
                              "a %g m pore is %.2f cells across at cell = %g m; it needs at "
                              "least [mesh] resolve = %g",
                              2.0 * g->r, 2.0 * g->r / cfg->mesh.cell, cfg->mesh.cell,
                              cfg->mesh.resolve);
    return HS_OK;
}

/* [scale] diameter: the slab, every region and the cell scaled so that
 * the first void circle (a single-pore scene's pore) has the diameter, with
 * cells_across cells across it (the paper's training geometry at any pore
 * size, for study map and collapse ensembles). Applying it to a scene it
 * has already scaled changes nothing, bit for bit: the pore's radius is
 * set to diameter / 2 exactly, so the factor is then exactly 1. */
static hs_status apply_scale(hs_config *cfg, hs_error *err)
{
    const double d = cfg->scale.diameter;
    if (isnan(d))
        return HS_OK;
    const hs_keyset *ks = &cfg->keys;
    long k = -1;
    for (size_t r = 0; r < cfg->n_regions && k < 0; ++r)
        if (cfg->regions[r].material == HS_MATERIAL_VOID &&
            cfg->regions[r].shape == HS_SHAPE_CIRCLE && cfg->regions[r].r > 0.0)
            k = (long)r;
    if (k < 0)
        return hs_keyset_fail(ks, hs_config_key(cfg, "scale", "diameter"), err,
                              "needs a [region.*] circle of material = void (the pore to scale)");
    const double f = d / (2.0 * cfg->regions[k].r);
    cfg->slab.width *= f;
    cfg->slab.height *= f;
    for (size_t r = 0; r < cfg->n_regions; ++r) {
        hs_region *g = &cfg->regions[r];
        g->x0 *= f, g->x1 *= f, g->y0 *= f, g->y1 *= f, g->cx *= f, g->cy *= f;
        g->r = (long)r == k ? 0.5 * d : g->r * f;
    }
    cfg->mesh.cell = d / cfg->scale.cells_across;
    if (!(isfinite(cfg->slab.width) && isfinite(cfg->slab.height) && cfg->slab.width > 0.0 &&
          cfg->slab.height > 0.0 && cfg->mesh.cell > 0.0))
        return hs_keyset_fail(ks, hs_config_key(cfg, "scale", "diameter"), err,
                              "%g m: scaling the scene by %g gives a %g x %g m slab", d, f,
                              cfg->slab.width, cfg->slab.height);
    const double nx = cfg->slab.width / cfg->mesh.cell, ny = cfg->slab.height / cfg->mesh.cell;
    if (fabs(nx - round(nx)) > 1e-6 * nx || fabs(ny - round(ny)) > 1e-6 * ny)
        return hs_keyset_fail(ks, hs_config_key(cfg, "scale", "cells_across"), err,
                              "%g: the scene (%.6g x %.6g pore diameters) is not a whole number "
                              "of cells at this many cells across the pore",
                              cfg->scale.cells_across, cfg->slab.width / d, cfg->slab.height / d);
    return HS_OK;
}

bool hs_config_piston_drives(const hs_config *cfg)
{
    return cfg->impact.up > 0.0 && cfg->slab.bc_bottom == HS_BC_WALL;
}

hs_status hs_config_validate(hs_config *cfg, hs_error *err)
{
    const hs_keyset *ks = &cfg->keys;
    fill_material(&cfg->material);
    hs_status scaled = apply_scale(cfg, err);
    if (scaled != HS_OK)
        return scaled;
    const int end_key = hs_config_key(cfg, "run", "end");
    if (strcmp(cfg->run.end, "shock") == 0) {
        cfg->run.end_time = NAN;
    } else {
        hs_error why;
        if (hs_parse_quantity(cfg->run.end, HS_DIM_TIME, &cfg->run.end_time, &why) != HS_OK)
            return hs_keyset_fail(ks, end_key, err, "expected 'shock' or a time: %s", why.msg);
        if (!(cfg->run.end_time > 0.0))
            return hs_keyset_fail(ks, end_key, err, "%s: accepted end > 0 s", cfg->run.end);
    }
    if (cfg->run.strength != HS_STRENGTH_NONE && cfg->material.name == HS_MATERIAL_IDEAL_GAS)
        return hs_keyset_fail(ks, hs_config_key(cfg, "run", "strength"), err,
                              "a gas has no strength; accepted with name = ideal-gas: none");
    if (cfg->material.name == HS_MATERIAL_IDEAL_GAS && hs_keyset_given(ks, hs_config_key(cfg, "material", "c0")))
        return hs_keyset_fail(ks, hs_config_key(cfg, "material", "c0"), err,
                              "does not apply to name = ideal-gas (it takes rho0, cv, T0, gamma, "
                              "conductivity)");
    for (size_t r = 0; r < cfg->n_regions; ++r) {
        hs_status st = check_region(cfg, r, err);
        if (st != HS_OK)
            return st;
    }
    /* periodic in y means both ends: one alone has no image to wrap to */
    const bool per_bottom = cfg->slab.bc_bottom == HS_BC_PERIODIC,
               per_top = cfg->slab.bc_top == HS_BC_PERIODIC;
    if (per_bottom != per_top)
        return hs_keyset_fail(ks, hs_config_key(cfg, "slab", per_bottom ? "bc_top" : "bc_bottom"),
                              err,
                              "must be periodic with %s = periodic; accepted: both bc_bottom "
                              "and bc_top periodic, or neither",
                              per_bottom ? "bc_bottom" : "bc_top");
    const double cell = cfg->mesh.cell;
    if (cell > cfg->slab.width || cell > cfg->slab.height)
        return hs_keyset_fail(ks, hs_config_key(cfg, "mesh", "cell"), err,
                              "%g m is larger than the slab (%g x %g m); accepted cell <= %g m",
                              cell, cfg->slab.width, cfg->slab.height,
                              fmin(cfg->slab.width, cfg->slab.height));
    const double d_min = cfg->pores.d_min, d_max = cfg->pores.d_max;
    if (!isnan(d_min) && !isnan(d_max) && d_min > d_max)
        return hs_keyset_fail(ks, hs_config_key(cfg, "pores", "d_min"), err,
                              "%g m is above d_max = %g m; accepted d_min <= d_max", d_min, d_max);
    if (!isnan(d_max) && d_max > fmin(cfg->slab.width, cfg->slab.height))
        return hs_keyset_fail(ks, hs_config_key(cfg, "pores", "d_max"), err,
                              "%g m does not fit in the slab; accepted d_max <= %g m", d_max,
                              fmin(cfg->slab.width, cfg->slab.height));
    return HS_OK;
}
