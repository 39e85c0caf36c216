/*
 * span_avx2.c - the SIMD span functions with AVX2, 8 pixels per step,
 * compiled with -mavx2 and -ffp-contract=off (lib/meson.build): no FMA, so
 * every lane rounds exactly as the scalar code.  Called only when the CPU
 * supports AVX2 (simd.c).  The spans themselves are in span_simd.h; the
 * vertex phase, 8 vertices per step, in vertex_simd.h; set-up's planes,
 * 4 per step, in setup_simd.h.
 */
#include "context.h"
#include "simd.h"
#include "fbaccess.h"
#include "fpmath.h"

#if defined(FP_HAVE_SIMD) && defined(__AVX2__)
#include <immintrin.h>
#include <string.h>

#define W 8
#define FP_SIMD_LOG2W 3
#define FP_SIMD_SFX avx2
#define FP_SIMD_INLINE inline __attribute__((always_inline))

typedef __m256 VF;
typedef __m256i VI;
typedef struct { __m256i a, b; } VQ;   /* lanes 0-3, 4-7 */

static inline VF vf1(float x) { return _mm256_set1_ps(x); }
static inline VF vadd(VF a, VF b) { return _mm256_add_ps(a, b); }
static inline VF vsub(VF a, VF b) { return _mm256_sub_ps(a, b); }
static inline VF vmul(VF a, VF b) { return _mm256_mul_ps(a, b); }
static inline VF vdiv(VF a, VF b) { return _mm256_div_ps(a, b); }
static inline VF vsqrt(VF a) { return _mm256_sqrt_ps(a); }
static inline VF vmin(VF a, VF b) { return _mm256_min_ps(a, b); }
static inline VF vgt(VF a, VF b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
static inline VF vneq(VF a, VF b) { return _mm256_cmp_ps(a, b, _CMP_NEQ_UQ); }
static inline VF vand(VF a, VF b) { return _mm256_and_ps(a, b); }
static inline VF vsel(VF m, VF a, VF b) { return _mm256_blendv_ps(b, a, m); }
static inline int vmovemask(VF m) { return _mm256_movemask_ps(m); }
/* p[0], p[n], p[2n], ... (vertex_simd.h's array records) */
static inline VF vfload_stride(const float *p, int n)
{
    return _mm256_setr_ps(p[0], p[n], p[2 * n], p[3 * n], p[4 * n], p[5 * n], p[6 * n], p[7 * n]);
}
static inline VF vneg(VF a) { return _mm256_xor_ps(a, _mm256_set1_ps(-0.0f)); }   /* -a: the sign bit */
static inline VF vor(VF a, VF b) { return _mm256_or_ps(a, b); }

typedef struct { __m256d a, b; } VD;   /* W doubles: lanes 0-3, 4-7 */
#define VDH(op) _mm256_##op##_pd   /* a half of VD (vertex_simd.h) */
static inline VD vf2d(VF x)
{
    VD d;
    d.a = _mm256_cvtps_pd(_mm256_castps256_ps128(x));
    d.b = _mm256_cvtps_pd(_mm256_extractf128_ps(x, 1));
    return d;
}
static inline VF vd2f(VD d)
{
    return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm256_cvtpd_ps(d.a)),
                                _mm256_cvtpd_ps(d.b), 1);
}
/* The low (vdlo) and high (vdhi) 32 bits of each lane's double. */
static inline __m128i vdwords_(__m256d x, int odd)
{
    __m256i v = _mm256_castpd_si256(x);
    __m256i s = odd ? _mm256_shuffle_epi32(v, _MM_SHUFFLE(3, 1, 3, 1))
                    : _mm256_shuffle_epi32(v, _MM_SHUFFLE(2, 0, 2, 0));
    return _mm256_castsi256_si128(_mm256_permute4x64_epi64(s, _MM_SHUFFLE(3, 1, 2, 0)));
}
static inline VI vdlo(VD x)
{
    return _mm256_inserti128_si256(_mm256_castsi128_si256(vdwords_(x.a, 0)), vdwords_(x.b, 0), 1);
}
static inline VI vdhi(VD x)
{
    return _mm256_inserti128_si256(_mm256_castsi128_si256(vdwords_(x.a, 1)), vdwords_(x.b, 1), 1);
}
/* x < 0 ? 0 : (x > 1 ? 1 : x) per lane */
static inline __m256d vdclamp01_(__m256d x)
{
    __m256d one = _mm256_set1_pd(1.0), zero = _mm256_setzero_pd();
    x = _mm256_blendv_pd(x, one, _mm256_cmp_pd(x, one, _CMP_GT_OQ));
    return _mm256_blendv_pd(x, zero, _mm256_cmp_pd(x, zero, _CMP_LT_OQ));
}
static inline VD vdclamp01(VD x) { x.a = vdclamp01_(x.a); x.b = vdclamp01_(x.b); return x; }
/* Lane j of rows r[0..W-1] to dst[j * stride + 0..W-1]: an 8x8 transpose
 * (written out: as loops over arrays the compiler keeps them in memory). */
static inline void vstore_columns(float *dst, size_t stride, const VF *r)
{
    __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
    __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
    __m256 t4 = _mm256_unpacklo_ps(r[4], r[5]), t5 = _mm256_unpackhi_ps(r[4], r[5]);
    __m256 t6 = _mm256_unpacklo_ps(r[6], r[7]), t7 = _mm256_unpackhi_ps(r[6], r[7]);
    /* rows 0-3 (u0..u3) and 4-7 (u4..u7) of columns k and k + 4 */
    __m256 u0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
    __m256 u1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
    __m256 u2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
    __m256 u3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
    __m256 u4 = _mm256_shuffle_ps(t4, t6, _MM_SHUFFLE(1, 0, 1, 0));
    __m256 u5 = _mm256_shuffle_ps(t4, t6, _MM_SHUFFLE(3, 2, 3, 2));
    __m256 u6 = _mm256_shuffle_ps(t5, t7, _MM_SHUFFLE(1, 0, 1, 0));
    __m256 u7 = _mm256_shuffle_ps(t5, t7, _MM_SHUFFLE(3, 2, 3, 2));
    _mm256_storeu_ps(dst, _mm256_permute2f128_ps(u0, u4, 0x20));
    _mm256_storeu_ps(dst + stride, _mm256_permute2f128_ps(u1, u5, 0x20));
    _mm256_storeu_ps(dst + 2 * stride, _mm256_permute2f128_ps(u2, u6, 0x20));
    _mm256_storeu_ps(dst + 3 * stride, _mm256_permute2f128_ps(u3, u7, 0x20));
    _mm256_storeu_ps(dst + 4 * stride, _mm256_permute2f128_ps(u0, u4, 0x31));
    _mm256_storeu_ps(dst + 5 * stride, _mm256_permute2f128_ps(u1, u5, 0x31));
    _mm256_storeu_ps(dst + 6 * stride, _mm256_permute2f128_ps(u2, u6, 0x31));
    _mm256_storeu_ps(dst + 7 * stride, _mm256_permute2f128_ps(u3, u7, 0x31));
}

static inline VI vi1(int32_t x) { return _mm256_set1_epi32(x); }
static inline VI viload(const int32_t *p) { return _mm256_loadu_si256((const __m256i *)(const void *)p); }
static inline void vistore(int32_t *p, VI v) { _mm256_storeu_si256((__m256i *)(void *)p, v); }
static inline VI viadd(VI a, VI b) { return _mm256_add_epi32(a, b); }
static inline VI visub(VI a, VI b) { return _mm256_sub_epi32(a, b); }
static inline VI viand(VI a, VI b) { return _mm256_and_si256(a, b); }
static inline VI vior(VI a, VI b) { return _mm256_or_si256(a, b); }
static inline VI vixor(VI a, VI b) { return _mm256_xor_si256(a, b); }
#define vislli(a, n) _mm256_slli_epi32((a), (n))
#define visrai(a, n) _mm256_srai_epi32((a), (n))
static inline VI vigt(VI a, VI b) { return _mm256_cmpgt_epi32(a, b); }
static inline VI vcvtt(VF a) { return _mm256_cvttps_epi32(a); }
static inline VF vtof(VI a) { return _mm256_cvtepi32_ps(a); }
static inline VF vasf(VI a) { return _mm256_castsi256_ps(a); }
static inline VI vasi(VF a) { return _mm256_castps_si256(a); }

static inline VF vgather(const float *tab, VI i) { return _mm256_i32gather_ps(tab, i, 4); }

static inline VQ vqload(const int64_t *p)
{
    VQ q;
    q.a = _mm256_loadu_si256((const __m256i *)(const void *)p);
    q.b = _mm256_loadu_si256((const __m256i *)(const void *)(p + 4));
    return q;
}
static inline void vqstore(int64_t *p, VQ q)
{
    _mm256_storeu_si256((__m256i *)(void *)p, q.a);
    _mm256_storeu_si256((__m256i *)(void *)(p + 4), q.b);
}
static inline VQ vqadd(VQ q, uint64_t c)
{
    __m256i v = _mm256_set1_epi64x((long long)c);
    q.a = _mm256_add_epi64(q.a, v);
    q.b = _mm256_add_epi64(q.b, v);
    return q;
}
static inline VQ vqaddv(VQ q, VQ r)
{
    q.a = _mm256_add_epi64(q.a, r.a);
    q.b = _mm256_add_epi64(q.b, r.b);
    return q;
}
#define vqshl(q, n) vqshl_((q), (n))
static inline VQ vqshl_(VQ q, int n)
{
    q.a = _mm256_sll_epi64(q.a, _mm_cvtsi32_si128(n));
    q.b = _mm256_sll_epi64(q.b, _mm_cvtsi32_si128(n));
    return q;
}

/* The 4 even (lo) or odd (hi) dwords of 4 int64 lanes, in lane order. */
static inline __m128i dwords(__m256i v, int odd)
{
    __m256i s = odd ? _mm256_shuffle_epi32(v, _MM_SHUFFLE(3, 1, 3, 1))
                    : _mm256_shuffle_epi32(v, _MM_SHUFFLE(2, 0, 2, 0));
    return _mm256_castsi256_si128(_mm256_permute4x64_epi64(s, _MM_SHUFFLE(3, 1, 2, 0)));
}

/* Four int64 lanes -> double, exactly rounded: hi * 2^32 + (unsigned) lo. */
static inline __m256d q2d(__m256i v)
{
    __m128i hi = dwords(v, 1);
    __m128i lo = _mm_xor_si128(dwords(v, 0), _mm_set1_epi32((int32_t)0x80000000));
    __m256d dh = _mm256_mul_pd(_mm256_cvtepi32_pd(hi), _mm256_set1_pd(4294967296.0));
    __m256d dl = _mm256_add_pd(_mm256_cvtepi32_pd(lo), _mm256_set1_pd(2147483648.0));
    return _mm256_add_pd(dh, dl);
}

/* Two halves of doubles (times scale unless 0) -> 8 floats. */
static inline VF d2f(__m256d a, __m256d b, double scale)
{
    if (scale != 0) {
        a = _mm256_mul_pd(a, _mm256_set1_pd(scale));
        b = _mm256_mul_pd(b, _mm256_set1_pd(scale));
    }
    return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm256_cvtpd_ps(a)),
                                _mm256_cvtpd_ps(b), 1);
}
static inline VF vq2f(VQ q, double scale) { return d2f(q2d(q.a), q2d(q.b), scale); }

/* The same for lanes in [-2^51, 2^51) (span_sse2.c's q2d_near). */
static inline __m256d q2d_near(__m256i v)
{
    __m256i b = _mm256_add_epi64(v, _mm256_set1_epi64x(0x4338000000000000LL));
    return _mm256_sub_pd(_mm256_castsi256_pd(b), _mm256_set1_pd(6755399441055744.0));
}
static inline VF vq2f_near(VQ q, double scale)
{
    return d2f(q2d_near(q.a), q2d_near(q.b), scale);
}

static inline VI vqdepth(VQ q)
{
    __m128i a = dwords(_mm256_srli_epi64(q.a, FP_ZFRAC), 0);
    __m128i b = dwords(_mm256_srli_epi64(q.b, FP_ZFRAC), 0);
    return _mm256_inserti128_si256(_mm256_castsi128_si256(a), b, 1);
}

static inline __m256i mul64s(__m256i d, __m256i j)
{
    __m256i lo = _mm256_mul_epu32(d, j);
    __m256i hi = _mm256_slli_epi64(_mm256_mul_epu32(_mm256_srli_epi64(d, 32), j), 32);
    return _mm256_add_epi64(lo, hi);
}
/* Lanes v + d*j modulo 2^64, j the lane's pixel index (span_sse2.c). */
static inline VQ vqiota(uint64_t v, uint64_t d, VQ j)
{
    __m256i vv = _mm256_set1_epi64x((long long)v), dd = _mm256_set1_epi64x((long long)d);
    VQ q;
    q.a = _mm256_add_epi64(vv, mul64s(dd, j.a));
    q.b = _mm256_add_epi64(vv, mul64s(dd, j.b));
    return q;
}
static inline VQ vqlanes(int dir)
{
    VQ q;
    q.a = dir > 0 ? _mm256_set_epi64x(3, 2, 1, 0) : _mm256_set_epi64x(4, 5, 6, 7);
    q.b = dir > 0 ? _mm256_set_epi64x(7, 6, 5, 4) : _mm256_set_epi64x(0, 1, 2, 3);
    return q;
}
/* Lanes d * j modulo 2^64 for one j < 2^32 (closed forms at a run's
 * first pixel: fp_lin_at's products, u and v below 2^32). */
static inline VQ vqmul32(VQ d, uint64_t j)
{
    const __m256i jj = _mm256_set1_epi64x((long long)j);
    VQ q;
    q.a = mul64s(d.a, jj);
    q.b = mul64s(d.b, jj);
    return q;
}
/* Depth registers in interleaved lanes: .a holds the pixels of the even
 * output lanes 0, 2, 4, 6 and .b those of the odd ones (pixel j in lane
 * j, or W-1-j when dir < 0); vqdepth_il then makes vqdepth's 32-bit
 * depths in output order with one blend: bits 16..47 of .a are the low
 * halves of .a >> 16 (its high halves are 0 below 2^48), those of .b
 * the high halves of .b << 16. */
static inline VQ vqlanes_il(int dir)
{
    VQ q;
    q.a = dir > 0 ? _mm256_set_epi64x(6, 4, 2, 0) : _mm256_set_epi64x(1, 3, 5, 7);
    q.b = dir > 0 ? _mm256_set_epi64x(7, 5, 3, 1) : _mm256_set_epi64x(0, 2, 4, 6);
    return q;
}
static inline VI vqdepth_il(VQ q)
{
    return _mm256_blend_epi32(_mm256_srli_epi64(q.a, FP_ZFRAC), _mm256_slli_epi64(q.b, 32 - FP_ZFRAC),
                              0xAA);
}
static inline VQ vqtri(int dir)   /* j(j-1)/2 */
{
    VQ q;
    q.a = dir > 0 ? _mm256_set_epi64x(3, 1, 0, 0) : _mm256_set_epi64x(6, 10, 15, 21);
    q.b = dir > 0 ? _mm256_set_epi64x(21, 15, 10, 6) : _mm256_set_epi64x(0, 0, 1, 3);
    return q;
}

/* dst[k * W + j] = src[j * 8 + k] for j < W, k < 8: W rows of 8 int64
 * turned into 8 rows of W, in 4x4 blocks. */
static inline void vqtranspose8(const int64_t *src, int64_t *dst)
{
    int j0, k0;
    for (j0 = 0; j0 < 8; j0 += 4)
        for (k0 = 0; k0 < 8; k0 += 4) {
            const int64_t *p = src + j0 * 8 + k0;
            __m256i a0 = _mm256_loadu_si256((const __m256i *)(const void *)p);
            __m256i a1 = _mm256_loadu_si256((const __m256i *)(const void *)(p + 8));
            __m256i a2 = _mm256_loadu_si256((const __m256i *)(const void *)(p + 16));
            __m256i a3 = _mm256_loadu_si256((const __m256i *)(const void *)(p + 24));
            __m256i t0 = _mm256_unpacklo_epi64(a0, a1), t1 = _mm256_unpackhi_epi64(a0, a1);
            __m256i t2 = _mm256_unpacklo_epi64(a2, a3), t3 = _mm256_unpackhi_epi64(a2, a3);
            int64_t *q = dst + k0 * 8 + j0;
            _mm256_storeu_si256((__m256i *)(void *)q, _mm256_permute2x128_si256(t0, t2, 0x20));
            _mm256_storeu_si256((__m256i *)(void *)(q + 8), _mm256_permute2x128_si256(t1, t3, 0x20));
            _mm256_storeu_si256((__m256i *)(void *)(q + 16), _mm256_permute2x128_si256(t0, t2, 0x31));
            _mm256_storeu_si256((__m256i *)(void *)(q + 24), _mm256_permute2x128_si256(t1, t3, 0x31));
        }
}

/* Tails: masked loads and stores touch only lanes klo..klo+m-1. */
static inline VI vivalid(int klo, int m)
{
    __m256i k = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    return _mm256_andnot_si256(_mm256_cmpgt_epi32(_mm256_set1_epi32(klo), k),
                               _mm256_cmpgt_epi32(_mm256_set1_epi32(klo + m), k));
}
static inline VI viload_part(const int32_t *p, VI valid, int klo, int m)
{
    (void)klo; (void)m;
    return _mm256_maskload_epi32((const int *)p, valid);
}
static inline void vistore_part(int32_t *p, VI x, VI valid, int klo, int m)
{
    (void)klo; (void)m;
    _mm256_maskstore_epi32((int *)p, valid, x);
}

/* Unsigned clamp of each lane to [lo, hi], lo <= hi. */
static inline VI vuclamp(VI d, VI lo, VI hi)
{
    return _mm256_min_epu32(_mm256_max_epu32(d, lo), hi);
}

/* Shorter spans go to the scalar twin, linear ones to span_short.h's
 * pixel-at-a-time path (fewer instructions there, by callgrind on the
 * default scene and the bunny at 1024^2): flat spans under 4 pixels,
 * linear ones under 8 (Gouraud: teapot 36.1 M instructions at 4, 35.6 M at
 * 6 and 8, 35.8 M at 12; bunny 189.0 M, 185.8 M, 185.8 M, 185.8 M), shaded
 * ones under 2 (with the one-addition conversion: bunny fast Phong 336.7 M
 * instructions at 3, 326.0 M at 2, 343.4 M at 1). */
#define FP_SIMD_MIN_SPAN_FLAT 4
#define FP_SIMD_MIN_SPAN_LINEAR 8
/* The batch linear span (span_simd.h's runs_linear) takes runs under 24
 * pixels one pixel at a time (span_short.h, one AVX2 vector of colour
 * registers): Gouraud, 1024^2 unless said, callgrind: at 8 bunny 108.83 M
 * instructions, spot 29.88 M, teapot 25.31 M, bunny 2048^2 201.09 M; at
 * 12: 109.20, 28.13, 24.50, 192.42 M (default scene 26.26 M); at 16:
 * 109.20, 27.53, 24.22, 192.11 M; at 24: 109.20, 27.38, 24.10, 192.09 M
 * (default 25.71 M); at 32: 109.20, 27.40, 24.23, 192.09 M. */
#define FP_SIMD_MIN_RUN_LINEAR 24
#define FP_SIMD_MIN_SPAN 2

#include "span_simd.h"
#include "vertex_simd.h"
#include "setup_simd.h"

#elif defined(FP_HAVE_SIMD)
/* built without -mavx2: no AVX2 spans (simd.c then never picks them) */
const fp_span_entry fp_span_table_avx2[1] = { { -2, -2, -2, -2, 0, "", 0 } };
const int fp_span_table_avx2_n = 0;
const fp_vertices_fn fp_vertices_avx2 = NULL;
const fp_planes_fn fp_planes_avx2 = NULL;
#endif
