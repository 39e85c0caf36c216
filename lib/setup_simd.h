/*
 * setup_simd.h - set-up's planes (fp_setup_planes) four at a time in AVX2
 * doubles, included by span_avx2.c (compiled with -mavx2 and
 * -ffp-contract=off: no FMA, so every lane rounds as the scalar code) and
 * chosen at validate (derived.planes, simd.c) when the context's SIMD
 * level is AVX2.
 *
 * Each lane does fp_setup_plane's IEEE operations in its order, and
 * fp_fix's rounding as setup.c's SSE2 pairs do: below 2^51, s + 1.5 * 2^52
 * rounds s to an integer k, and that double's bits minus those of
 * 1.5 * 2^52 are k.  A group of four whose values reach 2^51 (or are NaN or
 * infinite) is handed to the scalar fp_setup_plane.  So the registers and
 * the range bits are fp_setup_planes', bit for bit (tests/unit/
 * test_planes.c).  A last group of 1 to 3 planes loads its lanes with a
 * mask (the others are 0: a plane of zeros, computed and not written).
 */
#ifndef FP_SETUP_SIMD_H
#define FP_SETUP_SIMD_H

#include "setup.h"
#include <immintrin.h>

#define FP_SETUP_SIMD_INLINE inline __attribute__((always_inline))

/* The triangle's shared plane geometry in the four lanes (setup.c's
 * geom2); sc = 2^frac. */
typedef struct geom4 {
    __m256d gd1x, gd1y, gd2x, gd2y, det, gua, gva, sc;
    fp_reg ua, va;
} geom4;

/* The planes of the lanes live (all ones: the plane is written) into
 * out[0..n-1], n the number of live lanes, lanes 0 to n-1.  Returns 0
 * without writing unless |s| < 2^51 for the three values s of every lane,
 * tested on their sum (the rounded sum of non-negative terms is at least
 * each term; NaN and infinity fail).  *m accumulates the written
 * registers' range bits. */
static FP_SETUP_SIMD_INLINE int plane4(const geom4 *G, __m256d A0, __m256d A1, __m256d A2,
                                       __m256i live, int n, fp_linreg *out, uint64_t *m)
{
    const __m256d d1 = _mm256_sub_pd(A1, A0), d2 = _mm256_sub_pd(A2, A0);
    const __m256d magic = _mm256_set1_pd(6755399441055744.0);
    const __m256d lim = _mm256_set1_pd(2251799813685248.0), sign = _mm256_set1_pd(-0.0);
    const __m256i bias = _mm256_set1_epi64x((long long)((uint64_t)1 << 35));
    const __m256d gx = _mm256_div_pd(_mm256_sub_pd(_mm256_mul_pd(d1, G->gd2y),
                                                   _mm256_mul_pd(d2, G->gd1y)), G->det);
    const __m256d gy = _mm256_div_pd(_mm256_sub_pd(_mm256_mul_pd(d2, G->gd1x),
                                                   _mm256_mul_pd(d1, G->gd2x)), G->det);
    const __m256d val = _mm256_add_pd(_mm256_add_pd(A0, _mm256_mul_pd(gx, G->gua)),
                                      _mm256_mul_pd(gy, G->gva));
    const __m256d sx = _mm256_mul_pd(gx, G->sc), sy = _mm256_mul_pd(gy, G->sc);
    const __m256d sv = _mm256_mul_pd(val, G->sc);
    const __m256d sum = _mm256_add_pd(_mm256_add_pd(_mm256_andnot_pd(sign, sx),
                                                    _mm256_andnot_pd(sign, sy)),
                                      _mm256_andnot_pd(sign, sv));
    __m256i kx, ky, kv;
    int64_t K[3][4];
    int j;
    if (_mm256_movemask_pd(_mm256_cmp_pd(sum, lim, _CMP_LT_OQ)) != 15) return 0;
    kx = _mm256_sub_epi64(_mm256_castpd_si256(_mm256_add_pd(sx, magic)),
                          _mm256_castpd_si256(magic));
    ky = _mm256_sub_epi64(_mm256_castpd_si256(_mm256_add_pd(sy, magic)),
                          _mm256_castpd_si256(magic));
    kv = _mm256_sub_epi64(_mm256_castpd_si256(_mm256_add_pd(sv, magic)),
                          _mm256_castpd_si256(magic));
    {
        /* the increments' range bits, of the live lanes */
        const __m256i r = _mm256_and_si256(_mm256_or_si256(_mm256_add_epi64(kx, bias),
                                                           _mm256_add_epi64(ky, bias)), live);
        const __m128i h = _mm_or_si128(_mm256_castsi256_si128(r), _mm256_extracti128_si256(r, 1));
        *m |= (uint64_t)_mm_cvtsi128_si64(_mm_or_si128(h, _mm_unpackhi_epi64(h, h)));
    }
    _mm256_storeu_si256((__m256i *)K[0], kx);   /* unaligned: no realigned stack */
    _mm256_storeu_si256((__m256i *)K[1], ky);
    _mm256_storeu_si256((__m256i *)K[2], kv);
    for (j = 0; j < 4; j++)
        if (j < n) {
            /* the value carried from the anchor to the origin, modulo 2^64 */
            const fp_reg dx = (fp_reg)K[0][j], dy = (fp_reg)K[1][j];
            const fp_reg v = (fp_reg)K[2][j] - dx * G->ua - dy * G->va;
            out[j].v = v; out[j].dx = dx; out[j].dy = dy;
            *m |= v + ((uint64_t)1 << 35);
        }
    return 1;
}

/* fp_setup_planes with AVX2. */
static uint64_t fp_setup_planes_avx2(const fp_tri *t, int n, const double *a0, const double *a1,
                                     const double *a2, int frac, fp_linreg *out)
{
    static const int64_t lanes[4][4] = {
        { 0, 0, 0, 0 }, { -1, 0, 0, 0 }, { -1, -1, 0, 0 }, { -1, -1, -1, 0 } };
    const __m256i all = _mm256_set1_epi64x(-1);
    geom4 G;
    uint64_t m = 0;
    int k = 0, j;
    if (n <= 0) return 0;
    G.gd1x = _mm256_broadcast_sd(&t->gd1x); G.gd1y = _mm256_broadcast_sd(&t->gd1y);
    G.gd2x = _mm256_broadcast_sd(&t->gd2x); G.gd2y = _mm256_broadcast_sd(&t->gd2y);
    G.det = _mm256_broadcast_sd(&t->gdet);
    G.gua = _mm256_broadcast_sd(&t->gua); G.gva = _mm256_broadcast_sd(&t->gva);
    G.sc = _mm256_set1_pd(fp_pow2(frac));
    G.ua = (fp_reg)t->ua; G.va = (fp_reg)t->va;
    for (; k + 3 < n; k += 4)
        if (!plane4(&G, _mm256_loadu_pd(a0 + k), _mm256_loadu_pd(a1 + k), _mm256_loadu_pd(a2 + k),
                    all, 4, out + k, &m))
            for (j = k; j < k + 4; j++) {
                out[j] = fp_setup_plane(t, a0[j], a1[j], a2[j], frac);
                m |= fp_setup_range_bits(&out[j]);
            }
    if (k < n) {
        /* 1 to 3 left: plane4 for each count (its loop over the lanes
         * then has a constant bound) */
        const int r = n - k;
        const __m256i live = _mm256_loadu_si256((const __m256i *)lanes[r]);
        const __m256d A0 = _mm256_maskload_pd(a0 + k, live), A1 = _mm256_maskload_pd(a1 + k, live),
                      A2 = _mm256_maskload_pd(a2 + k, live);
        if (!(r == 1 ? plane4(&G, A0, A1, A2, live, 1, out + k, &m)
              : r == 2 ? plane4(&G, A0, A1, A2, live, 2, out + k, &m)
              : plane4(&G, A0, A1, A2, live, 3, out + k, &m)))
            for (j = k; j < n; j++) {
                out[j] = fp_setup_plane(t, a0[j], a1[j], a2[j], frac);
                m |= fp_setup_range_bits(&out[j]);
            }
    }
    return m;
}

const fp_planes_fn fp_planes_avx2 = fp_setup_planes_avx2;

#endif
