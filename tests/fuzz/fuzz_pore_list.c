/* Pore lists ([pores] list): the x,y,d CSV with units in its header. */
#include <stdlib.h>

#include "fuzz_common.h"
#include "hotspot/microstructure.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_init();
    const char *path = fuzz_file(data, size, ".csv");
    if (!path)
        return 0;
    hs_pore *pores = NULL;
    size_t n = 0;
    hs_error err;
    if (hs_read_pore_list(path, &pores, &n, &err) == HS_OK)
        free(pores);
    return 0;
}
