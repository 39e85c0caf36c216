/*
 * span_short.h - linear (Gouraud) spans too short to fill a vector of
 * pixels, one pixel at a time with its four colour channels in the four
 * lanes of a vector (short_c: one AVX2 register of four int64, or two
 * SSE2 ones).  Included by span_simd.h in span_sse2.c and span_avx2.c.
 *
 * Per pixel these are the scalar span's operations (funit.c span_linear,
 * fpmath.h, fbaccess.h) in the same order: depth in scalar integers, each
 * channel register int64 -> double (one integer addition and one exact
 * subtraction, as vq2f_near: registers within +-2^51, so the triangle must
 * not be FP_WIDE_LIN), times 2^-FP_LFRAC in double (affine) or -> float
 * times 1/q in float (perspective, 1/q from the scalar fp_reg_f), then
 * fp_fb_unorm8.  So the bytes are the scalar span's.  Measured on the
 * bunny at 1024^2 (Gouraud, callgrind, AVX2; 158 k runs of the batch form,
 * 2.3 pixels on average): about 76 instructions per pixel of these runs,
 * the per-run and per-batch work included (91 with two SSE2 vectors, the
 * depth clamp in branches and the rounding by 2^23).
 */
#ifndef FP_SPAN_SHORT_H
#define FP_SPAN_SHORT_H

#include <emmintrin.h>

/* The four colour channel registers of a pixel, channel k in lane k:
 * with AVX2 one vector of four int64 (span_avx2.c compiles this file
 * with -mavx2), else two of two.  short_c_f gives the channels as floats
 * the way the scalar span does: each register in [-2^51, 2^51) -> double,
 * exactly (one integer addition and one exact subtraction, as vq2f_near),
 * then times 2^-FP_LFRAC in double -> float (affine), or -> float times
 * inv in float (perspective). */
#if defined(__AVX2__)
#include <immintrin.h>
typedef __m256i short_c;

static inline short_c short_c_make(__m128i c01, __m128i c23)
{
    return _mm256_inserti128_si256(_mm256_castsi128_si256(c01), c23, 1);
}

static inline short_c short_c_add(short_c c, short_c d) { return _mm256_add_epi64(c, d); }

static inline __m128 short_c_f(short_c c, const int persp, float inv)
{
    __m256i b = _mm256_add_epi64(c, _mm256_set1_epi64x(0x4338000000000000LL));
    __m256d d = _mm256_sub_pd(_mm256_castsi256_pd(b), _mm256_set1_pd(6755399441055744.0));
    if (persp) return _mm_mul_ps(_mm256_cvtpd_ps(d), _mm_set1_ps(inv));
    return _mm256_cvtpd_ps(_mm256_mul_pd(d, _mm256_set1_pd(LIN_SCALE)));
}
#else
typedef struct { __m128i a, b; } short_c;   /* channels 0, 1 and 2, 3 */

static inline short_c short_c_make(__m128i c01, __m128i c23)
{
    short_c c;
    c.a = c01; c.b = c23;
    return c;
}

static inline short_c short_c_add(short_c c, short_c d)
{
    c.a = _mm_add_epi64(c.a, d.a);
    c.b = _mm_add_epi64(c.b, d.b);
    return c;
}

/* Two int64 registers in [-2^51, 2^51) -> two doubles, exactly. */
static inline __m128d short_q2d(__m128i v)
{
    __m128i b = _mm_add_epi64(v, _mm_set1_epi64x(0x4338000000000000LL));
    return _mm_sub_pd(_mm_castsi128_pd(b), _mm_set1_pd(6755399441055744.0));
}

static inline __m128 short_c_f(short_c c, const int persp, float inv)
{
    __m128d a = short_q2d(c.a), b = short_q2d(c.b);
    if (persp)
        return _mm_mul_ps(_mm_movelh_ps(_mm_cvtpd_ps(a), _mm_cvtpd_ps(b)), _mm_set1_ps(inv));
    {
        const __m128d sc = _mm_set1_pd(LIN_SCALE);
        return _mm_movelh_ps(_mm_cvtpd_ps(_mm_mul_pd(a, sc)), _mm_cvtpd_ps(_mm_mul_pd(b, sc)));
    }
}
#endif

/* fp_fb_unorm8 of four channels, packed into the pixel's four bytes: c *
 * 255 clamped to 255 (and to 0 where c is not > 0, NaN included) and
 * rounded to the nearest integer, ties to even, as vunorm8's (x + 2^23) -
 * 2^23 rounds in [0, 255] (x above 255 is 255 either way). */
static inline uint32_t short_pack(__m128 c)
{
    __m128 big = _mm_min_ps(_mm_mul_ps(c, _mm_set1_ps(255.0f)), _mm_set1_ps(255.0f));
    __m128 pos = _mm_cmpgt_ps(c, _mm_setzero_ps());
    __m128i v = _mm_cvtps_epi32(_mm_and_ps(pos, big));
    v = _mm_packs_epi32(v, v);
    v = _mm_packus_epi16(v, v);
    return (uint32_t)_mm_cvtsi128_si32(v);
}

/* fp_fb_depth as selects rather than branches: a negative register gives
 * s = -1, below lo, so lo as fp_fb_depth's first test; then its two
 * clamps in its order (so also when lo > hi). */
static FP_SIMD_INLINE uint32_t short_depth(fp_reg z, uint32_t lo, uint32_t hi)
{
    const int64_t s = (int64_t)z < 0 ? -1 : (int64_t)z >> FP_ZFRAC;
    const int64_t r = s > (int64_t)hi ? (int64_t)hi : s;
    return (uint32_t)(s < (int64_t)lo ? (int64_t)lo : r);
}

/* One pixel of short_linear: the depth test and, when it passes, the
 * colour and depth stores; useq: perspective with q (its register's
 * value in q).  Returns 1 when written. */
static FP_SIMD_INLINE uint32_t short_pixel(uint8_t *px, uint32_t *zb, fp_reg z, fp_reg q,
                                           short_c c, uint32_t zlo, uint32_t zhi,
                                           const int useq, const int dm)
{
    const uint32_t d = short_depth(z, zlo, zhi);
    if (dm == FP_DM_OFF || d < *zb) {
        const uint32_t p = short_pack(short_c_f(c, useq, useq ? 1.0f / fp_reg_f(q) : 0.0f));
        memcpy(px, &p, 4);
        if (dm == FP_DM_LESS) *zb = d;
        return 1;
    }
    return 0;
}

/* The linear span of t, one pixel per step; 0 (nothing drawn) when the
 * registers may leave +-2^50 (fp_tri.wide): the scalar span takes it.
 * The increments are loaded only when there is a second pixel (most of
 * these spans have one or two). */
static FP_SIMD_INLINE int short_linear(const fp_fb *fb, fp_tri *t, fp_span *s, const int persp,
                               const int dm)
{
    const fp_shade *sh = &t->sh;
    const int lc = sh->lin_c, lq = persp ? sh->lin_q : -1;
    const int n = s->n;
    const uint32_t zlo = t->zlo, zhi = t->zhi;
    uint8_t *px = fb->color + (size_t)s->y * fb->stride + 4 * (size_t)s->x;
    uint32_t *zb = fb->depth + (size_t)s->y * fb->dstride + (size_t)s->x;
    short_c c;
    fp_reg z = s->z, q = lq >= 0 ? s->lin[lq] : 0;
    uint32_t written;
    if (t->wide & FP_WIDE_LIN) return 0;
    c = short_c_make(_mm_loadu_si128((const __m128i *)(const void *)&s->lin[lc]),
                     _mm_loadu_si128((const __m128i *)(const void *)&s->lin[lc + 2]));
    if (lq >= 0) written = short_pixel(px, zb, z, q, c, zlo, zhi, 1, dm);
    else written = short_pixel(px, zb, z, q, c, zlo, zhi, 0, dm);
    if (n > 1) {
        const ptrdiff_t step = s->dir;
        const short_c d =
            short_c_make(_mm_loadu_si128((const __m128i *)(const void *)&s->dlin[lc]),
                         _mm_loadu_si128((const __m128i *)(const void *)&s->dlin[lc + 2]));
        const fp_reg dz = s->dz, dq = lq >= 0 ? s->dlin[lq] : 0;
        int i;
        for (i = 1; i < n; i++) {
            z += dz;
            q += dq;
            c = short_c_add(c, d);
            px += 4 * step;
            zb += step;
            if (lq >= 0) written += short_pixel(px, zb, z, q, c, zlo, zhi, 1, dm);
            else written += short_pixel(px, zb, z, q, c, zlo, zhi, 0, dm);
        }
    }
    t->st.depth_rejected += (uint32_t)n - written;
    t->st.written += written;
    return 1;
}

#endif
