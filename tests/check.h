/* A minimal test harness: each CHECK counts, a failure prints where and why,
 * and the test's exit status is the number of failures (0 = pass). */
#ifndef HOTSPOT_TESTS_CHECK_H
#define HOTSPOT_TESTS_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_failures = 0;
static int check_count = 0;

#define CHECK(cond, ...)                                                                           \
    do {                                                                                           \
        ++check_count;                                                                             \
        if (!(cond)) {                                                                             \
            ++check_failures;                                                                      \
            fprintf(stderr, "%s:%d: CHECK(%s) failed: ", __FILE__, __LINE__, #cond);               \
            fprintf(stderr, __VA_ARGS__);                                                          \
            fputc('\n', stderr);                                                                   \
        }                                                                                          \
    } while (0)

/* |a - b| <= tol */
#define CHECK_NEAR(a, b, tol)                                                                      \
    CHECK(fabs((double)(a) - (double)(b)) <= (tol), "%s = %.12g, %s = %.12g, tol %.3g", #a,        \
          (double)(a), #b, (double)(b), (double)(tol))

#define CHECK_OK(status, err) CHECK((status) == HS_OK, "status %d: %s", (int)(status), (err).msg)

static inline int check_report(const char *name)
{
    printf("%s: %d checks, %d failed\n", name, check_count, check_failures);
    return check_failures ? 1 : 0;
}

#endif
