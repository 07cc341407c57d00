/* Configuration: every error class names file, line, key and range; the
 * resolved echo parses back to itself; paths resolve against the file. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "hotspot/config.h"

static const char *write_ini(const char *name, const char *text)
{
    static char path[256];
    snprintf(path, sizeof path, "%s", name);
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
    return path;
}

/* Load text and expect failure with every needle in the message. */
static void expect_error(const char *text, const char *n1, const char *n2)
{
    hs_config cfg;
    hs_error err = {HS_OK, ""};
    CHECK_OK(hs_config_init(&cfg, &err), err);
    const char *path = write_ini("bad.ini", text);
    hs_status s = hs_config_load(&cfg, path, &err);
    if (s == HS_OK)
        s = hs_config_validate(&cfg, &err);
    CHECK(s == HS_EINPUT, "accepted: %s", text);
    CHECK(strstr(err.msg, n1) && (!n2 || strstr(err.msg, n2)), "message '%s' lacks '%s'/'%s'",
          err.msg, n1, n2 ? n2 : "");
    CHECK(strchr(err.msg, '\n') == NULL, "message is one line: %s", err.msg);
}

int main(void)
{
    hs_error err = {HS_OK, ""};
    hs_config cfg;
    CHECK_OK(hs_config_init(&cfg, &err), err);
    CHECK_NEAR(cfg.slab.width, 15e-6, 1e-18);
    CHECK_NEAR(cfg.slab.height, 25e-6, 1e-18);
    CHECK_NEAR(cfg.mesh.cell, 20e-9, 1e-22);
    CHECK_NEAR(cfg.pores.porosity, 0.05, 0.0);
    CHECK(cfg.slab.bc_x == HS_BC_PERIODIC && cfg.slab.bc_top == HS_BC_VOID, "default bcs");
    CHECK(isnan(cfg.pores.d_min), "d_min unset by default");
    CHECK(strstr(cfg.pores.distribution, "distributions/hns-damm.ini") != NULL,
          "default distribution %s", cfg.pores.distribution);

    /* A good file, with units, comments and a relative path. */
    const char *good = write_ini("good.ini", "; comment\n[slab]\nwidth = 2 um ; inline\n"
                                             "height = 3000 nm\n[pores]\nporosity = 0.1\n"
                                             "distribution = d/x.ini\nd_max = 0.5 um\n"
                                             "[mesh]\ncell = 10 nm\n");
    CHECK_OK(hs_config_load(&cfg, good, &err), err);
    CHECK_OK(hs_config_validate(&cfg, &err), err);
    CHECK_NEAR(cfg.slab.width, 2e-6, 1e-20);
    CHECK_NEAR(cfg.slab.height, 3e-6, 1e-20);
    CHECK_NEAR(cfg.pores.d_max, 0.5e-6, 1e-20);
    CHECK(strcmp(cfg.pores.distribution, "d/x.ini") == 0 ||
              strcmp(cfg.pores.distribution, "./d/x.ini") == 0,
          "relative to the file's folder: %s", cfg.pores.distribution);
    CHECK(hs_keyset_given(&cfg.keys, hs_config_key(&cfg, "slab", "width")), "width given");

    /* Overrides. */
    CHECK_OK(hs_config_override(&cfg, "mesh.cell=5 nm", &err), err);
    CHECK_NEAR(cfg.mesh.cell, 5e-9, 1e-22);
    CHECK_OK(hs_config_override(&cfg, "slab.bc_x=wall", &err), err);
    CHECK(cfg.slab.bc_x == HS_BC_WALL, "override bc");
    CHECK(hs_config_override(&cfg, "mesh.cel=5 nm", &err) == HS_EINPUT &&
              strstr(err.msg, "command line") && strstr(err.msg, "unknown key"),
          "%s", err.msg);
    CHECK(hs_config_override(&cfg, "nonsense", &err) == HS_EINPUT, "malformed override");
    CHECK(hs_config_override(&cfg, "solver.cfl=0.4", &err) == HS_EINPUT &&
              strstr(err.msg, "unknown section"),
          "%s", err.msg);

    /* Echo parses back to the same values and echoes identically. */
    char *echo = hs_config_echo(&cfg);
    CHECK(echo && strstr(echo, "[slab]") && strstr(echo, "cell = 5.0000000000000001e-09 m"),
          "echo:\n%s", echo ? echo : "(null)");
    hs_config back;
    CHECK_OK(hs_config_init(&back, &err), err);
    const char *round = write_ini("echo.ini", echo);
    CHECK_OK(hs_config_load(&back, round, &err), err);
    char *echo2 = hs_config_echo(&back);
    CHECK(echo2 && strcmp(echo, echo2) == 0, "echo round trip:\n%s\nvs\n%s", echo, echo2);
    free(echo);
    free(echo2);

    /* Every error class: file:line, key, accepted range. */
    expect_error("[slab]\nwidth = 15 um\n[pores]\nporsity = 0.1\n", "bad.ini:4", "unknown key");
    expect_error("[slabs]\nwidth = 15 um\n", "bad.ini:2", "unknown section");
    expect_error("[slab]\nwidth 15 um\n", "bad.ini:2", "malformed line");
    expect_error("[slab]\nwidth = -1 um\n", "bad.ini:2: [slab] width", "width > 0 m");
    expect_error("[slab]\nwidth = 0\n", "[slab] width", "out of range");
    expect_error("[slab]\nwidth = 3 km/s\n", "bad.ini:2", "is a velocity, expected a length");
    expect_error("[pores]\nseed = 1.5\n", "bad.ini:2: [pores] seed", "not an integer");
    expect_error("[pores]\nporosity = 0\n", "[pores] porosity", "0 < porosity <= 0.9069");
    expect_error("[pores]\nporosity = 0.95\n", "[pores] porosity", "out of range");
    expect_error("[slab]\nbc_x = sticky\n", "[slab] bc_x", "periodic|wall|transmissive");
    expect_error("[slab]\nwidth = 1 um\nwidth = 2 um\n", "bad.ini:3", "set twice");
    expect_error("[slab]\nbc_bottom = periodic\n", "[slab] bc_top", "both bc_bottom and bc_top");
    expect_error("[slab]\nbc_top = periodic\nbc_bottom = wall\n", "bad.ini:3: [slab] bc_bottom",
                 "with bc_top = periodic");
    expect_error("[pores]\nd_min = 1 um\nd_max = 0.5 um\n", "bad.ini:2: [pores] d_min",
                 "d_min <= d_max");
    expect_error("[pores]\nd_min = -3 nm\n", "[pores] d_min", "out of range");
    expect_error("[mesh]\ncell = 30 um\n", "bad.ini:2: [mesh] cell", "larger than the slab");
    expect_error("[mesh]\ncell = 0 nm\n", "[mesh] cell", "cell > 0 m");

    /* Regions: repeated sections, in file order, with their own checks. */
    {
        hs_config rc;
        CHECK_OK(hs_config_init(&rc, &err), err);
        const char *path = write_ini("regions.ini", "[slab]\nwidth = 1 um\nheight = 1 um\n"
                                                    "[region.left]\nshape = rectangle\n"
                                                    "x0 = 0\nx1 = 0.5 um\ny0 = 0\ny1 = 1 um\n"
                                                    "pressure = 1 GPa\n"
                                                    "[region.pore]\nshape = circle\n"
                                                    "cx = 0.5 um\ncy = 0.5 um\nr = 100 nm\n"
                                                    "material = void\n");
        CHECK_OK(hs_config_load(&rc, path, &err), err);
        CHECK_OK(hs_config_override(&rc, "region.pore.r=0.2 um", &err), err);
        CHECK_OK(hs_config_validate(&rc, &err), err);
        CHECK(rc.n_regions == 2 && strcmp(rc.regions[0].name, "left") == 0 &&
                  strcmp(rc.regions[1].name, "pore") == 0,
              "two regions in file order");
        CHECK_NEAR(rc.regions[0].pressure, 1e9, 1e-3);
        CHECK_NEAR(rc.regions[1].r, 0.2e-6, 1e-20);
        CHECK(rc.regions[1].material == HS_MATERIAL_VOID, "void region");
        CHECK_NEAR(rc.material.rho0, 1744.0, 0.0);
        CHECK_NEAR(rc.material.G0, 5686e6, 0.0);
        char *text = hs_config_echo(&rc);
        CHECK(text && strstr(text, "[region.pore]\nshape = circle") && strstr(text, "rho0 = 1744"),
              "echo has the regions and the resolved material:\n%s", text ? text : "");
        free(text);
        unlink("regions.ini");
    }
    expect_error("[region.a]\nshape = circle\ncx = 1 um\ncy = 1 um\nr = 0.1 um\nradius = 2\n",
                 "bad.ini:6: [region.a] radius: unknown key", NULL);
    expect_error("[region.a]\nshape = circle\ncx = 1 um\ncx = 2 um\n", "bad.ini:4", "set twice");
    expect_error("[region.a]\nshape = circle\ncx = 1 um\ncy = 1 um\n", "[region.a] shape",
                 "circle needs r");
    expect_error("[region.a]\nshape = rectangle\nx0 = 20 um\nx1 = 30 um\ny0 = 0\ny1 = 1 um\n",
                 "[region.a] shape", "reaches outside the slab");
    expect_error("[region.a]\nshape = circle\ncx = 0.05 um\ncy = 1 um\nr = 0.1 um\n"
                 "material = void\n",
                 "[region.a] shape", "a pore must lie inside it");
    expect_error("[region.a]\nshape = rectangle\nx0 = 0\nx1 = 1 um\ny0 = 0\ny1 = 1 um\n"
                 "velocity_r = -1\n",
                 "[region.a] velocity_r", "applies to circles only");
    expect_error("[region.a]\nshape = circle\ncx = 1 um\ncy = 1 um\nr = 0.1 um\n"
                 "material = ideal-gas\n",
                 "bad.ini:6: [region.a] material", "one material per run");
    expect_error("[region.a]\nshape = circle\ncx = 1 um\ncy = 1 um\nr = 30 nm\n"
                 "material = void\n",
                 "[region.a] r", "needs at least [mesh] resolve");
    expect_error("[region]\nshape = circle\n", "[region]: unknown section", NULL);
    expect_error("[run]\ncfl = 1.5\n", "[run] cfl", "0 < cfl <= 1");
    expect_error("[run]\ncfl = 0\n", "[run] cfl", "out of range");
    expect_error("[run]\nend = soon\n", "[run] end", "expected 'shock' or a time");
    expect_error("[material]\nname = unobtainium\n", "[material] name", "hns|ideal-gas");
    expect_error("[material]\nrho0 = 0\n", "[material] rho0", "rho0 > 0 kg/m3");
    expect_error("[material]\nc0 = -1 km/s\n", "[material] c0", "out of range");
    expect_error("[material]\ns = -0.5\n", "[material] s", "s >= 0");

    /* [scale] diameter: the single-pore scene (0.4 x 0.6 um, a 0.1 um pore
     * at (0.2, 0.25) um) scaled to a 2 um pore at 10 cells across; scaling
     * the scaled scene again (its echo read back) changes no bit */
    {
        const char *scene = "[slab]\nwidth = 0.4 um\nheight = 0.6 um\n[pores]\ndistribution = "
                            "none\n[mesh]\ncell = 5 nm\n[scale]\ndiameter = 2 um\ncells_across "
                            "= 10\n[region.pore]\nshape = circle\ncx = 0.2 um\ncy = 0.25 "
                            "um\nr = 0.05 um\nmaterial = void\n";
        hs_config sc, again;
        CHECK_OK(hs_config_init(&sc, &err), err);
        CHECK_OK(hs_config_load(&sc, write_ini("scale.ini", scene), &err), err);
        CHECK_OK(hs_config_validate(&sc, &err), err);
        CHECK(fabs(sc.slab.width - 8e-6) < 1e-18 && fabs(sc.slab.height - 12e-6) < 1e-18 &&
                  sc.regions[0].r == 1e-6 && fabs(sc.regions[0].cx - 4e-6) < 1e-18 &&
                  fabs(sc.regions[0].cy - 5e-6) < 1e-18 && sc.mesh.cell == 2e-6 / 10,
              "scaled scene: %g x %g m, pore r %g at (%g, %g), cell %g", sc.slab.width,
              sc.slab.height, sc.regions[0].r, sc.regions[0].cx, sc.regions[0].cy, sc.mesh.cell);
        char *e1 = hs_config_echo(&sc);
        CHECK_OK(hs_config_init(&again, &err), err);
        CHECK_OK(hs_config_load(&again, write_ini("scale2.ini", e1), &err), err);
        CHECK_OK(hs_config_validate(&again, &err), err);
        CHECK_OK(hs_config_validate(&again, &err), err);
        char *e2 = hs_config_echo(&again);
        CHECK(e1 && e2 && strcmp(e1, e2) == 0, "scaling a scaled scene changed it:\n%s\nvs\n%s",
              e1, e2);
        free(e1);
        free(e2);
        unlink("scale.ini");
        unlink("scale2.ini");
    }
    expect_error("[scale]\ndiameter = 1 um\n", "[scale] diameter",
                 "needs a [region.*] circle of material = void");
    expect_error("[slab]\nwidth = 0.4 um\nheight = 0.6 um\n[pores]\ndistribution = none\n"
                 "[scale]\ndiameter = 1 um\ncells_across = 7.3\n[region.p]\nshape = circle\n"
                 "cx = 0.2 um\ncy = 0.3 um\nr = 0.05 um\nmaterial = void\n",
                 "[scale] cells_across", "not a whole number of cells");
    expect_error("[scale]\ncells_across = 2\n", "[scale] cells_across", "out of range");
    expect_error("[pores]\ndistribution = none\n[scale]\ndiameter = 1e300 m\n[region.p]\n"
                 "shape = circle\ncx = 7 um\ncy = 9 um\nr = 1e-300 m\nmaterial = void\n",
                 "[scale] diameter", "gives a inf x inf m slab");

    hs_config missing;
    CHECK_OK(hs_config_init(&missing, &err), err);
    CHECK(hs_config_load(&missing, "no-such-file.ini", &err) == HS_EINPUT &&
              strstr(err.msg, "no-such-file.ini") && strstr(err.msg, "cannot open"),
          "%s", err.msg);
    unlink("bad.ini");
    unlink("good.ini");
    unlink("echo.ini");
    return check_report("config");
}
