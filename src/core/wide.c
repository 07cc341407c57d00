/* The choice between the build's row kernels and their AVX-512 copies
 * (include/hotspot/wide.h), made once before main. */
#include "hotspot/wide.h"

#include <stdlib.h>
#include <string.h>

bool hs_wide = false;

#if HS_WIDE_KERNELS
__attribute__((constructor)) static void wide_init(void)
{
    __builtin_cpu_init();
    const char *env = getenv("HOTSPOT_AVX512");
    hs_wide = __builtin_cpu_supports("x86-64-v4") && !(env && strcmp(env, "0") == 0);
}
#endif

const char *hs_wide_name(void)
{
    return hs_wide ? "x86-64-v4 (512-bit)" : "off";
}
