/*
 * span_short.h - linear (Gouraud) spans too short to fill a vector of
 * pixels, one pixel at a time with its four colour channels in the four
 * lanes of an SSE2 register.  Included by span_simd.h in span_sse2.c and
 * span_avx2.c (there the same intrinsics are VEX-encoded).
 *
 * Per pixel these are the scalar span's operations (funit.c span_linear,
 * fpmath.h, fbaccess.h) in the same order: depth in scalar integers, each
 * channel register int64 -> double (one integer addition and one exact
 * subtraction, as vq2f_near: registers within +-2^51, so the triangle must
 * not be FP_WIDE_LIN), times 2^-FP_LFRAC in double (affine) or -> float
 * times 1/q in float (perspective, 1/q from the scalar fp_reg_f), then
 * fp_fb_unorm8 as vunorm8 does it.  So the bytes are the scalar span's.
 * Measured on the bunny at 1024^2 (Gouraud, callgrind; 126 k spans of
 * 1-3 pixels, 1.8 on average): about 100 instructions per pixel of these
 * spans, the per-span work included, against 153 for the scalar span.
 */
#ifndef FP_SPAN_SHORT_H
#define FP_SPAN_SHORT_H

#include <emmintrin.h>

/* Two int64 registers in [-2^51, 2^51) -> two doubles, exactly. */
static inline __m128d short_q2d(__m128i v)
{
    __m128i b = _mm_add_epi64(v, _mm_set1_epi64x(0x4338000000000000LL));
    return _mm_sub_pd(_mm_castsi128_pd(b), _mm_set1_pd(6755399441055744.0));
}

/* fp_fb_unorm8 of four channels, packed into the pixel's four bytes. */
static inline uint32_t short_pack(__m128 c)
{
    __m128 big = _mm_sub_ps(_mm_add_ps(_mm_mul_ps(c, _mm_set1_ps(255.0f)),
                                       _mm_set1_ps(8388608.0f)),
                            _mm_set1_ps(8388608.0f));
    __m128 pos = _mm_cmpgt_ps(c, _mm_setzero_ps());
    __m128i v;
    big = _mm_and_ps(pos, _mm_min_ps(big, _mm_set1_ps(255.0f)));
    v = _mm_cvttps_epi32(big);
    v = _mm_packs_epi32(v, v);
    v = _mm_packus_epi16(v, v);
    return (uint32_t)_mm_cvtsi128_si32(v);
}

/* One pixel of short_linear: the depth test and, when it passes, the
 * colour and depth stores.  Returns 1 when written. */
static FP_SIMD_INLINE uint32_t short_pixel(uint8_t *px, uint32_t *zb, fp_reg z, fp_reg q,
                                           __m128i c01, __m128i c23, uint32_t zlo,
                                           uint32_t zhi, const int lq, const int dm)
{
    const uint32_t d = fp_fb_depth(z, zlo, zhi);
    if (dm == FP_DM_OFF || d < *zb) {
        __m128d a = short_q2d(c01), b = short_q2d(c23);
        __m128 c;
        uint32_t p;
        if (lq >= 0) {
            float inv = 1.0f / fp_reg_f(q);
            c = _mm_mul_ps(_mm_movelh_ps(_mm_cvtpd_ps(a), _mm_cvtpd_ps(b)),
                           _mm_set1_ps(inv));
        } else {
            const __m128d sc = _mm_set1_pd(LIN_SCALE);
            c = _mm_movelh_ps(_mm_cvtpd_ps(_mm_mul_pd(a, sc)),
                              _mm_cvtpd_ps(_mm_mul_pd(b, sc)));
        }
        p = short_pack(c);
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
    __m128i c01, c23;
    fp_reg z = s->z, q = lq >= 0 ? s->lin[lq] : 0;
    uint32_t written;
    if (t->wide & FP_WIDE_LIN) return 0;
    c01 = _mm_set_epi64x((long long)s->lin[lc + 1], (long long)s->lin[lc]);
    c23 = _mm_set_epi64x((long long)s->lin[lc + 3], (long long)s->lin[lc + 2]);
    written = short_pixel(px, zb, z, q, c01, c23, zlo, zhi, lq, dm);
    if (n > 1) {
        const ptrdiff_t step = s->dir;
        const __m128i d01 = _mm_set_epi64x((long long)s->dlin[lc + 1], (long long)s->dlin[lc]);
        const __m128i d23 = _mm_set_epi64x((long long)s->dlin[lc + 3], (long long)s->dlin[lc + 2]);
        const fp_reg dz = s->dz, dq = lq >= 0 ? s->dlin[lq] : 0;
        int i;
        for (i = 1; i < n; i++) {
            z += dz;
            q += dq;
            c01 = _mm_add_epi64(c01, d01);
            c23 = _mm_add_epi64(c23, d23);
            px += 4 * step;
            zb += step;
            written += short_pixel(px, zb, z, q, c01, c23, zlo, zhi, lq, dm);
        }
    }
    t->st.depth_rejected += (uint32_t)n - written;
    t->st.written += written;
    return 1;
}

#endif
