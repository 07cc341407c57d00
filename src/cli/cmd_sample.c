/* hotspot sample DIST.ini [-n N] [--seed S]: diameters to stdout (CSV). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "hotspot/distribution.h"
#include "hotspot/rng.h"

static void usage(FILE *out)
{
    fprintf(out, "usage: hotspot sample DIST.ini [-n N] [--seed S]\n"
                 "  Draw N pore diameters (default 1000) from a distribution file with seed S\n"
                 "  (default 1) and print them as CSV (header d_m, metres).\n");
}

static int parse_count(const char *text, unsigned long *value)
{
    char *end;
    errno = 0;
    const unsigned long long v = strtoull(text, &end, 10);
    if (end == text || *end || errno || text[0] == '-')
        return -1;
    *value = (unsigned long)v;
    return 0;
}

int hs_cmd_sample(int argc, char **argv)
{
    const char *path = NULL;
    unsigned long n = 1000, seed = 1;
    hs_error err = {HS_OK, ""};
    for (int k = 1; k < argc; ++k) {
        if (strcmp(argv[k], "--help") == 0 || strcmp(argv[k], "-h") == 0) {
            usage(stdout);
            return 0;
        }
        if ((strcmp(argv[k], "-n") == 0 || strcmp(argv[k], "--seed") == 0) && k + 1 < argc) {
            unsigned long *slot = argv[k][1] == 'n' ? &n : &seed;
            if (parse_count(argv[k + 1], slot) || (slot == &n && (n == 0 || n > 100000000ul))) {
                hs_fail(&err, HS_EINPUT, "%s '%s': expected an integer in [%s, %s]", argv[k],
                        argv[k + 1], slot == &n ? "1" : "0",
                        slot == &n ? "100000000" : "4294967295");
                return hs_cli_fail("sample", &err);
            }
            ++k;
        } else if (argv[k][0] == '-') {
            hs_fail(&err, HS_EINPUT, "unknown option %s (see hotspot sample --help)", argv[k]);
            return hs_cli_fail("sample", &err);
        } else if (!path) {
            path = argv[k];
        } else {
            hs_fail(&err, HS_EINPUT, "one distribution file expected, got also %s", argv[k]);
            return hs_cli_fail("sample", &err);
        }
    }
    if (!path) {
        usage(stderr);
        return 2;
    }
    hs_distribution dist;
    if (hs_dist_load(&dist, path, &err) != HS_OK)
        return hs_cli_fail("sample", &err);
    gsl_rng *rng = hs_rng_new(seed);
    printf("d_m\n");
    for (unsigned long k = 0; k < n; ++k)
        printf("%.17g\n", hs_dist_sample(&dist, rng));
    gsl_rng_free(rng);
    hs_dist_free(&dist);
    return 0;
}
