/* The vector exp, log and log1p of include/hotspot/vmath.h against libm:
 * every result within 1 ulp of libm's (glibc's exp, log and log1p are
 * themselves correctly rounded in all but rare cases, so this bounds the
 * error at about 1 ulp), on random arguments over the whole range
 * (log-uniform magnitudes, subnormals included) and on the special values;
 * and a lane's result does not depend on what the other lanes hold. */
#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "hotspot/vmath.h"

/* On a baseline (SSE2) build vmath.h's vectors are wider than a register;
 * GCC warns, where they are inlined, that passing one would change the
 * ABI. None is passed. */
#pragma GCC diagnostic ignored "-Wpsabi"

static unsigned long long lcg = 0x9e3779b97f4a7c15ULL;
static double uniform(void) /* [0, 1) */
{
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(lcg >> 11) * 0x1.0p-53;
}

/* Distance in ulps between two finite doubles of the same sign (or zero). */
static double ulps(double a, double b)
{
    if (a == b)
        return 0.0;
    if (isnan(a) || isnan(b) || isinf(a) || isinf(b))
        return INFINITY;
    int64_t ia, ib;
    memcpy(&ia, &a, sizeof ia);
    memcpy(&ib, &b, sizeof ib);
    if (ia < 0)
        ia = INT64_MIN - ia;
    if (ib < 0)
        ib = INT64_MIN - ib;
    return fabs((double)(ia - ib));
}

typedef hs_vd (*vfn)(hs_vd);

static hs_vd v_exp(hs_vd x)
{
    return hs_v_exp(x);
}
static hs_vd v_log(hs_vd x)
{
    return hs_v_log(x);
}
static hs_vd v_log1p(hs_vd x)
{
    return hs_v_log1p(x);
}

/* Same value or both NaN. */
static bool same(double a, double b)
{
    return (isnan(a) && isnan(b)) || (a == b && signbit(a) == signbit(b));
}

/* n random arguments from gen; each lane's result against ref, and lane 2's
 * result again with other values in the other lanes. */
static void sweep(const char *name, vfn f, double (*ref)(double), double (*gen)(void), int n,
                  double bound)
{
    double worst = 0.0, at = 0.0;
    int independent = 1;
    for (int i = 0; i < n; ++i) {
        hs_vd x, x2;
        for (int l = 0; l < HS_VLANES; ++l)
            x[l] = gen();
        const hs_vd y = f(x);
        for (int l = 0; l < HS_VLANES; ++l) {
            const double e = ulps(y[l], ref(x[l]));
            if (e > worst) {
                worst = e;
                at = x[l];
            }
        }
        for (int l = 0; l < HS_VLANES; ++l)
            x2[l] = l == 2 ? x[2] : gen();
        independent &= same(f(x2)[2], y[2]);
    }
    CHECK(worst <= bound, "%s: %.0f ulps at %.17g", name, worst, at);
    CHECK(independent, "%s: a lane depends on the others", name);
    printf("%s: %d arguments, max error %.0f ulp against libm\n", name, HS_VLANES * n, worst);
}

static double gen_exp(void) /* over the whole domain, both underflow and overflow */
{
    return -760.0 + 1480.0 * uniform();
}
static double gen_exp_small(void) /* near 0, where e^x is near 1 */
{
    return (uniform() - 0.5) * pow(10.0, -20.0 * uniform());
}
static double gen_positive(void) /* log-uniform over [2^-1074, 2^1024) */
{
    return ldexp(1.0 + uniform(), (int)(-1075.0 + 2098.0 * uniform()));
}
static double gen_near_one(void)
{
    return 1.0 + (uniform() - 0.5) * pow(10.0, -16.0 * uniform());
}
static double gen_mid(void) /* [1/4, 4): e = -1 and 1, where e ln2 and ln m cancel */
{
    return 0.25 + 3.75 * uniform();
}
static double gen_log1p(void) /* [0, 1e300]: tiny to huge */
{
    return uniform() < 0.25 ? uniform() : pow(10.0, -300.0 + 600.0 * uniform());
}
static double gen_log1p_negative(void) /* (-1, 0) */
{
    return uniform() < 0.5 ? -uniform() : -pow(10.0, -30.0 * uniform());
}

static void test_special(void)
{
    const double inf = INFINITY, nan = NAN;
    const double xs[] = {0.0,  -0.0, 1.0,     -1.0,    inf,     -inf,   nan,         709.78,
                         710., -745, -745.14, DBL_MIN, DBL_MAX, 5e-324, DBL_EPSILON, 0.5};
    for (size_t i = 0; i < sizeof xs / sizeof *xs; ++i) {
        const double x = xs[i];
        const hs_vd v = hs_v_set1(x);
        const double e = hs_v_exp(v)[0], l = hs_v_log(v)[0], l1 = hs_v_log1p(v)[0];
        CHECK(same(e, exp(x)) || ulps(e, exp(x)) <= 1.0, "exp(%g) = %.17g, libm %.17g", x, e,
              exp(x));
        CHECK(same(l, log(x)) || ulps(l, log(x)) <= 1.0, "log(%g) = %.17g, libm %.17g", x, l,
              log(x));
        CHECK(same(l1, log1p(x)) || ulps(l1, log1p(x)) <= 1.0, "log1p(%g) = %.17g, libm %.17g", x,
              l1, log1p(x));
    }
    CHECK(hs_v_exp(hs_v_set1(0.0))[0] == 1.0, "exp(0) is 1 exactly");
    CHECK(hs_v_log(hs_v_set1(1.0))[0] == 0.0, "log(1) is 0 exactly");
}

int main(void)
{
    test_special();
    sweep("exp", v_exp, exp, gen_exp, 250000, 1.0);
    sweep("exp near 0", v_exp, exp, gen_exp_small, 50000, 1.0);
    sweep("log", v_log, log, gen_positive, 250000, 1.0);
    sweep("log near 1", v_log, log, gen_near_one, 50000, 1.0);
    sweep("log on [1/4, 4)", v_log, log, gen_mid, 250000, 1.0);
    sweep("log1p, x >= 0", v_log1p, log1p, gen_log1p, 250000, 1.0);
    sweep("log1p, -1 < x < 0", v_log1p, log1p, gen_log1p_negative, 100000, 1.0);
    return check_report("vmath");
}
