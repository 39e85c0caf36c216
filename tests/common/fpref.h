/*
 * fpref.h - independent references shared by the white-box tests: the fill
 * rule at a pixel centre and the exact plane through three vertex values,
 * written from their definitions (not from lib/setup.c).
 */
#ifndef FPREF_H
#define FPREF_H

#include <stdint.h>

/* FPREF_ORACLE marks a test's per-pixel checker: code that recomputes
 * from their definitions the values the library delivered and compares
 * them (these references, test_stress's and test_forward_diff's span
 * checkers).  It is compiled without the sanitizers' instrumentation:
 * under ASan+UBSan it is the library that is checked, and the library's
 * code (set-up, traversal, the interp.h register functions the checkers
 * call) keeps its instrumentation; the checkers only read the span handed
 * to them and the test's own state, and compute the same results in every
 * build.  Instrumented, they took two thirds of the CPU of those tests
 * under ASan+UBSan (every pixel of three 4096-px triangles checked in
 * __int128 and long double arithmetic). */
#if defined(__SANITIZE_ADDRESS__)   /* GCC's -fsanitize=address */
#define FPREF_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FPREF_ASAN 1
#endif
#endif
#ifdef FPREF_ASAN
#define FPREF_ORACLE __attribute__((no_sanitize("address", "undefined")))
#else
/* (not in other builds: GCC does not inline across differing sanitizer
 * attributes, which made the checkers 25% slower there) */
#define FPREF_ORACLE
#endif

#if defined(__SIZEOF_INT128__)
__extension__ typedef __int128 fpref_wide;   /* exact at every coordinate */
#else
typedef long long fpref_wide;                /* exact in the API's ranges */
#endif

/* Is the centre of pixel (x, y) covered by the CCW triangle (1/256-pixel
 * vertices)?  Strictly left of every edge, or on an edge that owns its
 * centres: edges going down (ey < 0: interior to the right) and horizontal
 * edges going right (interior above, the top edge of a y-down raster). */
FPREF_ORACLE static inline int fpref_inside(const int32_t vx[3], const int32_t vy[3],
                               int64_t x, int64_t y)
{
    fpref_wide px = 256 * (fpref_wide)x + 128, py = 256 * (fpref_wide)y + 128;
    int i;
    for (i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        fpref_wide ex = (fpref_wide)vx[j] - vx[i], ey = (fpref_wide)vy[j] - vy[i];
        fpref_wide c = ex * (py - vy[i]) - ey * (px - vx[i]);   /* > 0: inside */
        if (c < 0) return 0;
        if (c == 0 && !(ey < 0 || (ey == 0 && ex > 0))) return 0;
    }
    return 1;
}

/* Barycentric numerators (twice the areas of (p, v_j, v_k)) at the centre
 * of pixel (x, y), exact. */
FPREF_ORACLE static inline void fpref_bary(const int32_t vx[3], const int32_t vy[3], int x, int y,
                              int64_t n[3])
{
    int64_t px = 256 * (int64_t)x + 128, py = 256 * (int64_t)y + 128;
    int i;
    for (i = 0; i < 3; i++) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        n[i] = ((int64_t)vx[j] - px) * ((int64_t)vy[k] - py) -
               ((int64_t)vx[k] - px) * ((int64_t)vy[j] - py);
    }
}

/* The plane through vertex values a[] at barycentric numerators n (D their
 * sum, twice the triangle's area), in long double. */
FPREF_ORACLE static inline long double fpref_plane(const int64_t n[3], int64_t D, const double a[3])
{
    return ((long double)a[0] * n[0] + (long double)a[1] * n[1] +
            (long double)a[2] * n[2]) / (long double)D;
}

#endif
