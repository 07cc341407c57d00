/* exp, log and log1p on HS_VLANES doubles at once, for the hot loop of the SGL
 * return (src/physics/strength.c), where libm's scalar calls were half of
 * the strength update's time (src/solver/README.md). GCC vector extensions:
 * one AVX2 register per value on an x86-64-v3 build, two SSE2 registers on
 * a baseline build, with the same IEEE operations in the same order, so both
 * builds give bitwise the same results. No FMA (the build has
 * -ffp-contract=off): a lane's result depends on its argument alone, never
 * on its neighbours.
 *
 * Accuracy against libm (tests/test_vmath.c, 5.6e6 random arguments over
 * the whole double range, subnormals included, and the special values):
 * exp, log and log1p within 1 ulp.
 *
 * Method (the classic ones, e.g. J.-M. Muller, Elementary Functions, 3rd ed.
 * (2016), ch. 11; W. J. Cody & W. Waite, Software Manual for the Elementary
 * Functions (1980)):
 *   exp: x = n ln2 + r with |r| <= ln2/2 (Cody-Waite: ln2 in two parts, the
 *        first with trailing zeros so that n ln2_hi is exact), e^r by its
 *        Taylor polynomial to degree 13 (truncation < 6e-18 relative,
 *        evaluated by Estrin's scheme), and
 *        2^n applied as two exact powers of two so that subnormal results
 *        round once.
 *   log: x = 2^e m with m in [sqrt(1/2), sqrt(2)), f = m - 1, s = f/(2 + f),
 *        ln m = 2 atanh(s) = f - s (f - R(s^2)), R = sum 2 s^2k / (2k + 1)
 *        to k = 10 (|s| <= 0.172, truncation < 1e-18 relative; Estrin's
 *        scheme); then
 *        e ln2_hi + (e ln2_lo + ln m).
 *   log1p: u = 1 + x, ln u + (x - (u - 1)) / u (the rounding of u corrected
 *        to first order), x itself where u rounds to 1. */
#ifndef HOTSPOT_VMATH_H
#define HOTSPOT_VMATH_H

#include <stdint.h>

/* Lanes per vector: 4, one AVX2 register. GCC turns the comparisons of
 * wider vectors into scalar code on AVX2; strength.c keeps two vectors in
 * flight instead (src/solver/README.md). A file compiled for AVX-512 may
 * ask for 8 (HS_VMATH_LANES before this header: strength_wide.c). */
#ifndef HS_VMATH_LANES
#define HS_VMATH_LANES 4
#endif
enum { HS_VLANES = HS_VMATH_LANES };
typedef double hs_vd __attribute__((vector_size(8 * HS_VLANES)));
typedef int64_t hs_vi __attribute__((vector_size(8 * HS_VLANES))); /* comparisons: -1 or 0 */

#define HS_VMATH_INLINE __attribute__((always_inline)) static inline

/* On a baseline (SSE2) build a vector is wider than a register, and GCC
 * warns that passing one would change the ABI; these functions are always
 * inline, and no vector crosses a call. */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

HS_VMATH_INLINE hs_vd hs_v_set1(double x)
{
    return (hs_vd){0} + x;
}

/* m ? a : b, lane by lane (m from a comparison) */
HS_VMATH_INLINE hs_vd hs_v_sel(hs_vi m, hs_vd a, hs_vd b)
{
    return (hs_vd)(((hs_vi)a & m) | ((hs_vi)b & ~m));
}

HS_VMATH_INLINE hs_vd hs_v_abs(hs_vd x)
{
    return (hs_vd)((hs_vi)x & INT64_MAX);
}

HS_VMATH_INLINE int hs_v_any(hs_vi m)
{
    int64_t a = 0;
    for (int l = 0; l < HS_VLANES; ++l)
        a |= m[l];
    return a != 0;
}

HS_VMATH_INLINE hs_vd hs_v_exp(hs_vd x)
{
    const double log2e = 0x1.71547652b82fep0;
    const double ln2_hi = 0x1.62e42feep-1;         /* 32 bits: n ln2_hi exact */
    const double ln2_lo = 0x1.a39ef35793c7673p-33; /* ln 2 - ln2_hi */
    const double shift = 0x1.8p52;                 /* t = y + shift rounds y to an integer */
    /* past these e^x is 0 or inf whatever n is; NaN passes through */
    x = hs_v_sel(x < -746.0, hs_v_set1(-746.0), x);
    x = hs_v_sel(x > 710.0, hs_v_set1(710.0), x);
    const hs_vd t = x * log2e + shift;
    const hs_vd n = t - shift;
    const hs_vi ni = (hs_vi)t - (hs_vi)hs_v_set1(shift); /* n as an integer */
    const hs_vd r = (x - n * ln2_hi) - n * ln2_lo;
    /* e^r = 1 + (r + r^2 Q(r)), Q = sum_{k=0..11} r^k / (k + 2)!, Q by
     * Estrin's scheme (pairs, then pairs of pairs in r^2, r^4, r^8): the
     * chain of dependent operations is 4 multiply-adds long instead of
     * Horner's 13 (the return is bound by that latency), and the leading
     * 1 + r is added last, as Horner's form adds it, for the last bit */
    const hs_vd r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    const hs_vd a0 = 0.5 + r * (1.0 / 6.0), a1 = 1.0 / 24.0 + r * (1.0 / 120.0);
    const hs_vd a2 = 1.0 / 720.0 + r * (1.0 / 5040.0), a3 = 1.0 / 40320.0 + r * (1.0 / 362880.0);
    const hs_vd a4 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0);
    const hs_vd a5 = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
    const hs_vd q = (a0 + a1 * r2) + (a2 + a3 * r2) * r4 + (a4 + a5 * r2) * r8;
    const hs_vd p = 1.0 + (r + r2 * q);
    /* 2^n = 2^n1 2^n2, n1 = floor(n/2): each factor a normal double for
     * n in [-1077, 1025], and p 2^n1 exact */
    const hs_vi n1 = ni >> 1, n2 = ni - n1;
    const hs_vd s1 = (hs_vd)((n1 + 1023) << 52), s2 = (hs_vd)((n2 + 1023) << 52);
    return (p * s1) * s2;
}

HS_VMATH_INLINE hs_vd hs_v_log(hs_vd x)
{
    const double ln2_hi = 0x1.62e42feep-1, ln2_lo = 0x1.a39ef35793c7673p-33;
    /* subnormals: scaled up by 2^54 first */
    const hs_vi tiny = x < 0x1p-1022;
    const hs_vd xs = hs_v_sel(tiny, x * 0x1p54, x);
    const hs_vi bits = (hs_vi)xs;
    /* e: the exponent after m is moved into [sqrt(1/2), sqrt(2)) */
    const hs_vi e_int = (bits - 0x3fe6a09e667f3bcdLL) >> 52;
    const hs_vd m = (hs_vd)(bits - (e_int << 52));
    /* e as a double without an int64 conversion (none in AVX2): the bits
     * of 2^52 + 2^51 + e */
    const hs_vd shift = hs_v_set1(0x1.8p52);
    hs_vd e = (hs_vd)((hs_vi)shift + e_int) - shift;
    e = hs_v_sel(tiny, e - 54.0, e);
    const hs_vd f = m - 1.0, s = f / (f + 2.0), z = s * s;
    /* R = sum_{k=1..10} 2 z^k / (2k + 1), Estrin's scheme as in hs_v_exp */
    const hs_vd z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
    const hs_vd c0 = 2.0 / 3.0 + z * (2.0 / 5.0), c1 = 2.0 / 7.0 + z * (2.0 / 9.0);
    const hs_vd c2 = 2.0 / 11.0 + z * (2.0 / 13.0), c3 = 2.0 / 15.0 + z * (2.0 / 17.0);
    const hs_vd c4 = 2.0 / 19.0 + z * (2.0 / 21.0);
    const hs_vd R = z * ((c0 + c1 * z2) + (c2 + c3 * z2) * z4 + c4 * z8);
    const hs_vd ln_m = f - s * (f - R);
    hs_vd y = e * ln2_hi + (e * ln2_lo + ln_m);
    /* 0 -> -inf, negative -> NaN, +inf -> +inf, NaN -> NaN */
    y = hs_v_sel(x == 0.0, hs_v_set1(-__builtin_inf()), y);
    y = hs_v_sel(x < 0.0, hs_v_set1(__builtin_nan("")), y);
    y = hs_v_sel((x == __builtin_inf()) | (x != x), x, y);
    return y;
}

HS_VMATH_INLINE hs_vd hs_v_log1p(hs_vd x)
{
    const hs_vd u = x + 1.0, ln_u = hs_v_log(u);
    const hs_vd y = ln_u + (x - (u - 1.0)) / u;
    /* u == 1: ln(1 + x) = x to the last bit; -1 -> -inf and +inf -> +inf
     * by the log, which the correction would turn into NaN */
    const hs_vd y1 = hs_v_sel(u == 1.0, x, y);
    return hs_v_sel((u == 0.0) | (u == __builtin_inf()), ln_u, y1);
}

#pragma GCC diagnostic pop

#endif
