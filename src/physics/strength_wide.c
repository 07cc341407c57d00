/* strength.c's returns compiled again for AVX-512 (x86-64-v4), 8 lanes a
 * vector: hs_strength_returns_wide, which hs_strength_returns calls where
 * the CPU has AVX-512 (include/hotspot/wide.h). `midrun` sgl, 1 thread:
 * the stress stage 35.6-36.3 -> 32.5-33.9 ns per stepped cell against the
 * 4-lane copy (src/solver/README.md, AVX-512 copies). */
#include "hotspot/wide.h"

#if HS_WIDE_KERNELS
#pragma GCC target("arch=x86-64-v4,prefer-vector-width=512")
/* the copy keeps only the returns: the rest of strength.c's static
 * functions serve its public functions, which are not copied */
#pragma GCC diagnostic ignored "-Wunused-function"
#define HS_VMATH_LANES 8
#define HS_STRENGTH_WIDE_COPY 1
#include "strength.c"
#else
typedef int hs_strength_wide_unused; /* ISO C: a file declares something */
#endif
