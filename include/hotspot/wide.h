/* Row kernels compiled twice: for the build's instruction set and for
 * AVX-512 with 512-bit vectors (x86-64-v4), the second chosen at run time
 * on a CPU that has it. Only the kernels measured to run faster that way
 * are (src/solver/README.md, How the loops are written); others run slower
 * with 512-bit vectors on this project's machine and keep the build's.
 * Both copies give bitwise the same results: the same IEEE operations
 * lane by lane, with no fused multiply-add (-ffp-contract=off) and nothing
 * reassociated.
 *
 * A kernel is written once, as an always_inline function body(params)
 * (a plain inline one may stay out of line, and both copies then call the
 * build's: so it was with the stress rows), and
 * HS_WIDE_PAIR(ret, name, body, params, args) defines its two copies,
 * name_wide and name_narrow; HS_WIDE_CALL(name, args) calls the one that
 * runs.
 * hs_wide is set before main: the CPU supports x86-64-v4 and the
 * environment does not say HOTSPOT_AVX512=0 (for comparisons). The meson
 * option avx512=false leaves the second copy out. */
#ifndef HOTSPOT_WIDE_H
#define HOTSPOT_WIDE_H

#include <stdbool.h>

#if defined(HOTSPOT_AVX512) && defined(__x86_64__) && defined(__GNUC__)
#define HS_WIDE_KERNELS 1
#define HS_WIDE_TARGET __attribute__((target("arch=x86-64-v4,prefer-vector-width=512"), noinline))
#else
#define HS_WIDE_KERNELS 0
#define HS_WIDE_TARGET __attribute__((noinline))
#endif

/* clang-format off */
#define HS_WIDE_PAIR(ret, name, body, params, args)                                            \
    HS_WIDE_TARGET static ret name##_wide params { return body args; }                         \
    __attribute__((noinline)) static ret name##_narrow params { return body args; }
#define HS_WIDE_PAIR_VOID(name, body, params, args)                                            \
    HS_WIDE_TARGET static void name##_wide params { body args; }                               \
    __attribute__((noinline)) static void name##_narrow params { body args; }
#define HS_WIDE_CALL(name, args) (hs_wide ? name##_wide args : name##_narrow args)
/* clang-format on */

/* whether the wide copies run (false where they are not built) */
extern bool hs_wide;

/* "x86-64-v4 (512-bit)" or "off": for the bench's and run's reports */
const char *hs_wide_name(void);

#endif
