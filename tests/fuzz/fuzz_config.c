/* The run configuration: the INI loader (inih behind the whole-line
 * reader), the key table, the [region.NAME] hook and the validation. The
 * input's first line is also tried as a section.key=value override, and
 * the input as text is compared with the resolved configuration as a
 * restart compares a checkpoint's (hs_config_text_differs). */
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"
#include "hotspot/config.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_init();
    const char *path = fuzz_file(data, size, ".ini");
    if (!path)
        return 0;
    hs_config cfg;
    hs_error err;
    if (hs_config_init(&cfg, &err) == HS_OK && hs_config_load(&cfg, path, &err) == HS_OK) {
        hs_config_validate(&cfg, &err);
        char *echo = hs_config_echo(&cfg);
        char *text = malloc(size + 1);
        if (echo && text) {
            memcpy(text, data, size);
            text[size] = '\0';
            char what[256];
            hs_config_text_differs(text, echo, what, sizeof what);
            hs_config_text_differs(echo, echo, what, sizeof what);
        }
        free(text);
        free(echo);
    }
    char line[512];
    const size_t n = size < sizeof line - 1 ? size : sizeof line - 1;
    memcpy(line, data, n);
    line[n] = '\0';
    line[strcspn(line, "\n")] = '\0';
    if (hs_config_init(&cfg, &err) == HS_OK && hs_config_override(&cfg, line, &err) == HS_OK)
        hs_config_validate(&cfg, &err);
    hs_error ignored;
    hs_gsl_error_take(&ignored, "fuzz");
    return 0;
}
