/* Quantities with units: SI conversion, bare numbers, wrong dimensions. */
#include <string.h>

#include "check.h"
#include "hotspot/units.h"

static double parse(const char *text, hs_dim dim)
{
    double v = -1.0;
    hs_error err;
    hs_status s = hs_parse_quantity(text, dim, &v, &err);
    CHECK(s == HS_OK, "'%s': %s", text, err.msg);
    return v;
}

static void rejects(const char *text, hs_dim dim, const char *needle)
{
    double v = 0.0;
    hs_error err = {HS_OK, ""};
    hs_status s = hs_parse_quantity(text, dim, &v, &err);
    CHECK(s == HS_EINPUT, "'%s' accepted", text);
    CHECK(strstr(err.msg, needle) != NULL, "'%s': message '%s' lacks '%s'", text, err.msg, needle);
}

int main(void)
{
    CHECK_NEAR(parse("15 um", HS_DIM_LENGTH), 15e-6, 1e-20);
    CHECK_NEAR(parse("20nm", HS_DIM_LENGTH), 20e-9, 1e-22);
    CHECK_NEAR(parse("0.6 km/s", HS_DIM_VELOCITY), 600.0, 1e-12);
    CHECK_NEAR(parse("4 GPa", HS_DIM_PRESSURE), 4e9, 1e-3);
    CHECK_NEAR(parse("300 K", HS_DIM_TEMPERATURE), 300.0, 0.0);
    CHECK_NEAR(parse("1.744 g/cc", HS_DIM_DENSITY), 1744.0, 1e-9);
    CHECK_NEAR(parse("2.5e-9", HS_DIM_LENGTH), 2.5e-9, 0.0);
    CHECK_NEAR(parse("1.125 Pa s", HS_DIM_VISCOSITY), 1.125, 0.0);
    CHECK_NEAR(parse("  7  ", HS_DIM_NONE), 7.0, 0.0);
    CHECK_NEAR(parse("10 min", HS_DIM_TIME), 600.0, 0.0);
    CHECK_NEAR(parse("1.5 h", HS_DIM_TIME), 5400.0, 0.0);
    CHECK_NEAR(parse("250 ms", HS_DIM_TIME), 0.25, 1e-16);
    rejects("3 km/s", HS_DIM_LENGTH, "is a velocity, expected a length");
    rejects("15 furlongs", HS_DIM_LENGTH, "unknown unit 'furlongs'");
    rejects("abc", HS_DIM_LENGTH, "not a number");
    rejects("0.05 m", HS_DIM_NONE, "expected a dimensionless number");
    rejects("1e999 m", HS_DIM_LENGTH, "not a number");
    return check_report("units");
}
