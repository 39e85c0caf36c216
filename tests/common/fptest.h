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

/* Shared meshes live in ../shared/data relative to the source tree; the
 * tests get the directory through FASTPHONG_SHARED_DATA (set by meson). */
static inline const char *fpt_shared_data(void)
{
    const char *d = getenv("FASTPHONG_SHARED_DATA");
    return d && d[0] ? d : NULL;
}

#endif
