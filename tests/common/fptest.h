/*
 * fptest.h - minimal assertion helpers shared by the C tests.
 * A test is a program: exit 0 pass, 77 skip (meson's convention), else fail.
 */
#ifndef FPTEST_H
#define FPTEST_H

#include <stdio.h>
#include <stdlib.h>

static int fpt_failures = 0;

#define FPT_CHECK(cond, ...)                                                  \
    do {                                                                      \
        if (!(cond)) {                                                        \
            fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__,  \
                    #cond);                                                   \
            fprintf(stderr, __VA_ARGS__);                                     \
            fprintf(stderr, "\n");                                            \
            fpt_failures++;                                                   \
        }                                                                     \
    } while (0)

#define FPT_SKIP(...)                                                         \
    do {                                                                      \
        fprintf(stderr, "SKIP: ");                                            \
        fprintf(stderr, __VA_ARGS__);                                         \
        fprintf(stderr, "\n");                                                \
        exit(77);                                                             \
    } while (0)

static inline int fpt_finish(const char *name)
{
    if (fpt_failures) {
        fprintf(stderr, "%s: %d check(s) failed\n", name, fpt_failures);
        return 1;
    }
    printf("%s: all checks passed\n", name);
    return 0;
}

/* Deterministic PRNG (xorshift64*), so failures reproduce. */
typedef struct { unsigned long long s; } fpt_rng;
static inline unsigned long long fpt_next(fpt_rng *r)
{
    r->s ^= r->s >> 12; r->s ^= r->s << 25; r->s ^= r->s >> 27;
    return r->s * 2685821657736338717ULL;
}
static inline double fpt_uniform(fpt_rng *r) /* [0,1) */
{
    return (double)(fpt_next(r) >> 11) * (1.0 / 9007199254740992.0);
}
static inline long fpt_range(fpt_rng *r, long lo, long hi) /* [lo,hi] */
{
    return lo + (long)(fpt_next(r) % (unsigned long long)(hi - lo + 1));
}

/* FASTPHONG_TEST_SCALE: the one size knob of the heavy tests (budgets in
 * tests/README.md).  A positive number, 1 when unset: the full size, which
 * every normal build runs.  CI's sanitizer stage sets it below 1 (.ci/run).
 * A heavy test multiplies only the NUMBER of its random cases by it, through
 * fpt_scaled(), or, where its cases are the product of several factors,
 * runs fewer combinations that still take every value of every factor
 * (test_threads: each mode and traversal at each thread count); fixed
 * cases, kinds of case, traversals, modes and every assertion stay the
 * same at any scale.  Values above 1 run more cases
 * (a longer soak).  An unparsable or non-positive value is an error (exit 2),
 * so a typo cannot silently shrink a test. */
static inline double fpt_scale(void)
{
    static double scale = 0.0;
    if (scale == 0.0) {
        const char *s = getenv("FASTPHONG_TEST_SCALE");
        char *end = NULL;
        scale = 1.0;
        if (s && s[0]) {
            scale = strtod(s, &end);
            if (end == s || *end != '\0' || !(scale > 0.0) || scale > 1e6) {
                fprintf(stderr, "FASTPHONG_TEST_SCALE=%s: not a positive number\n", s);
                exit(2);
            }
        }
        if (scale != 1.0) printf("FASTPHONG_TEST_SCALE=%g: random case counts scaled\n", scale);
    }
    return scale;
}

/* n random cases at scale 1; at least min (>= 1) at any scale, rounded up. */
static inline long fpt_scaled(long n, long min)
{
    double v = (double)n * fpt_scale();
    long k = (long)v;
    if ((double)k < v) k++;
    if (min < 1) min = 1;
    return k < min ? min : k;
}

/* Shared meshes live in ../shared/data relative to the source tree; the
 * tests get the directory through FASTPHONG_SHARED_DATA (set by meson). */
static inline const char *fpt_shared_data(void)
{
    const char *d = getenv("FASTPHONG_SHARED_DATA");
    return d && d[0] ? d : NULL;
}

#endif
