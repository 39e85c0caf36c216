/*
 * span_sse2.c - the SIMD span functions with SSE2 (the x86-64 baseline),
 * 4 pixels per step, and the vertex phase 4 vertices per step.  The spans
 * themselves are in span_simd.h, the vertices in vertex_simd.h.
 */
#include "context.h"
#include "simd.h"
#include "fbaccess.h"
#include "fpmath.h"

#ifdef FP_HAVE_SIMD
#include <emmintrin.h>
#include <string.h>

#define W 4
#define FP_SIMD_LOG2W 2
#define FP_SIMD_SFX sse2
#define FP_SIMD_INLINE inline __attribute__((always_inline))

typedef __m128 VF;
typedef __m128i VI;
typedef struct { __m128i a, b; } VQ;   /* lanes 0-1, 2-3 */

static inline VF vf1(float x) { return _mm_set1_ps(x); }
static inline VF vadd(VF a, VF b) { return _mm_add_ps(a, b); }
static inline VF vsub(VF a, VF b) { return _mm_sub_ps(a, b); }
static inline VF vmul(VF a, VF b) { return _mm_mul_ps(a, b); }
static inline VF vdiv(VF a, VF b) { return _mm_div_ps(a, b); }
static inline VF vsqrt(VF a) { return _mm_sqrt_ps(a); }
static inline VF vmin(VF a, VF b) { return _mm_min_ps(a, b); }
static inline VF vgt(VF a, VF b) { return _mm_cmpgt_ps(a, b); }
static inline VF vneq(VF a, VF b) { return _mm_cmpneq_ps(a, b); }
static inline VF vand(VF a, VF b) { return _mm_and_ps(a, b); }
static inline VF vsel(VF m, VF a, VF b) { return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)); }
static inline int vmovemask(VF m) { return _mm_movemask_ps(m); }
/* p[0], p[n], p[2n], ... (vertex_simd.h's array records) */
static inline VF vfload_stride(const float *p, int n) { return _mm_setr_ps(p[0], p[n], p[2 * n], p[3 * n]); }
static inline VF vneg(VF a) { return _mm_xor_ps(a, _mm_set1_ps(-0.0f)); }   /* -a: the sign bit */
static inline VF vor(VF a, VF b) { return _mm_or_ps(a, b); }

typedef struct { __m128d a, b; } VD;   /* W doubles: lanes 0-1, 2-3 */
#define VDH(op) _mm_##op##_pd   /* a half of VD (vertex_simd.h) */
static inline VD vf2d(VF x)
{
    VD d;
    d.a = _mm_cvtps_pd(x);
    d.b = _mm_cvtps_pd(_mm_movehl_ps(x, x));
    return d;
}
static inline VF vd2f(VD d) { return _mm_movelh_ps(_mm_cvtpd_ps(d.a), _mm_cvtpd_ps(d.b)); }
/* The low (vdlo) and high (vdhi) 32 bits of each lane's double. */
static inline VI vdlo(VD x)
{
    return _mm_unpacklo_epi64(_mm_shuffle_epi32(_mm_castpd_si128(x.a), _MM_SHUFFLE(2, 0, 2, 0)),
                              _mm_shuffle_epi32(_mm_castpd_si128(x.b), _MM_SHUFFLE(2, 0, 2, 0)));
}
static inline VI vdhi(VD x)
{
    return _mm_unpacklo_epi64(_mm_shuffle_epi32(_mm_castpd_si128(x.a), _MM_SHUFFLE(3, 1, 3, 1)),
                              _mm_shuffle_epi32(_mm_castpd_si128(x.b), _MM_SHUFFLE(3, 1, 3, 1)));
}
/* x < 0 ? 0 : (x > 1 ? 1 : x) per lane */
static inline __m128d vdclamp01_(__m128d x)
{
    __m128d one = _mm_set1_pd(1.0), gt = _mm_cmpgt_pd(x, one);
    x = _mm_or_pd(_mm_and_pd(gt, one), _mm_andnot_pd(gt, x));
    return _mm_andnot_pd(_mm_cmplt_pd(x, _mm_setzero_pd()), x);
}
static inline VD vdclamp01(VD x) { x.a = vdclamp01_(x.a); x.b = vdclamp01_(x.b); return x; }
/* Lane j of rows r[0..W-1] to dst[j * stride + 0..W-1]: a 4x4 transpose. */
static inline void vstore_columns(float *dst, size_t stride, const VF *r)
{
    __m128 a = r[0], b = r[1], c = r[2], d = r[3];
    _MM_TRANSPOSE4_PS(a, b, c, d);
    _mm_storeu_ps(dst, a);
    _mm_storeu_ps(dst + stride, b);
    _mm_storeu_ps(dst + 2 * stride, c);
    _mm_storeu_ps(dst + 3 * stride, d);
}

static inline VI vi1(int32_t x) { return _mm_set1_epi32(x); }
static inline VI viload(const int32_t *p) { return _mm_loadu_si128((const __m128i *)(const void *)p); }
static inline void vistore(int32_t *p, VI v) { _mm_storeu_si128((__m128i *)(void *)p, v); }
static inline VI viadd(VI a, VI b) { return _mm_add_epi32(a, b); }
static inline VI visub(VI a, VI b) { return _mm_sub_epi32(a, b); }
static inline VI viand(VI a, VI b) { return _mm_and_si128(a, b); }
static inline VI vior(VI a, VI b) { return _mm_or_si128(a, b); }
static inline VI vixor(VI a, VI b) { return _mm_xor_si128(a, b); }
#define vislli(a, n) _mm_slli_epi32((a), (n))
#define visrai(a, n) _mm_srai_epi32((a), (n))
static inline VI vigt(VI a, VI b) { return _mm_cmpgt_epi32(a, b); }
static inline VI vcvtt(VF a) { return _mm_cvttps_epi32(a); }
static inline VF vtof(VI a) { return _mm_cvtepi32_ps(a); }
static inline VF vasf(VI a) { return _mm_castsi128_ps(a); }
static inline VI vasi(VF a) { return _mm_castps_si128(a); }

static inline VF vgather(const float *tab, VI i)
{
    int32_t k[4];
    vistore(k, i);
    return _mm_setr_ps(tab[k[0]], tab[k[1]], tab[k[2]], tab[k[3]]);
}

static inline VQ vqload(const int64_t *p)
{
    VQ q;
    q.a = _mm_loadu_si128((const __m128i *)(const void *)p);
    q.b = _mm_loadu_si128((const __m128i *)(const void *)(p + 2));
    return q;
}
static inline void vqstore(int64_t *p, VQ q)
{
    _mm_storeu_si128((__m128i *)(void *)p, q.a);
    _mm_storeu_si128((__m128i *)(void *)(p + 2), q.b);
}
/* dst[k * W + j] = src[j * 8 + k] for j < W, k < 8: W rows of 8 int64
 * turned into 8 rows of W, in 2x2 blocks. */
static inline void vqtranspose8(const int64_t *src, int64_t *dst)
{
    int j0, k0;
    for (j0 = 0; j0 < 4; j0 += 2)
        for (k0 = 0; k0 < 8; k0 += 2) {
            __m128i a = _mm_loadu_si128((const __m128i *)(const void *)(src + j0 * 8 + k0));
            __m128i b = _mm_loadu_si128((const __m128i *)(const void *)(src + j0 * 8 + 8 + k0));
            _mm_storeu_si128((__m128i *)(void *)(dst + k0 * 4 + j0), _mm_unpacklo_epi64(a, b));
            _mm_storeu_si128((__m128i *)(void *)(dst + k0 * 4 + 4 + j0), _mm_unpackhi_epi64(a, b));
        }
}
static inline VQ vqadd(VQ q, uint64_t c)
{
    __m128i v = _mm_set1_epi64x((long long)c);
    q.a = _mm_add_epi64(q.a, v);
    q.b = _mm_add_epi64(q.b, v);
    return q;
}
static inline VQ vqaddv(VQ q, VQ r)
{
    q.a = _mm_add_epi64(q.a, r.a);
    q.b = _mm_add_epi64(q.b, r.b);
    return q;
}
#define vqshl(q, n) vqshl_((q), (n))
static inline VQ vqshl_(VQ q, int n)
{
    q.a = _mm_sll_epi64(q.a, _mm_cvtsi32_si128(n));
    q.b = _mm_sll_epi64(q.b, _mm_cvtsi32_si128(n));
    return q;
}

/* Two int64 lanes -> double, exactly rounded: hi * 2^32 + (unsigned) lo. */
static inline __m128d q2d(__m128i v)
{
    __m128i hi = _mm_shuffle_epi32(v, _MM_SHUFFLE(3, 1, 3, 1));
    __m128i lo = _mm_xor_si128(_mm_shuffle_epi32(v, _MM_SHUFFLE(2, 0, 2, 0)),
                               _mm_set1_epi32((int32_t)0x80000000));
    __m128d dh = _mm_mul_pd(_mm_cvtepi32_pd(hi), _mm_set1_pd(4294967296.0));
    __m128d dl = _mm_add_pd(_mm_cvtepi32_pd(lo), _mm_set1_pd(2147483648.0));
    return _mm_add_pd(dh, dl);
}

/* int64 -> double (-> times scale unless 0) -> float, per lane. */
static inline VF d2f(__m128d a, __m128d b, double scale)
{
    if (scale != 0) {
        a = _mm_mul_pd(a, _mm_set1_pd(scale));
        b = _mm_mul_pd(b, _mm_set1_pd(scale));
    }
    return _mm_movelh_ps(_mm_cvtpd_ps(a), _mm_cvtpd_ps(b));
}
static inline VF vq2f(VQ q, double scale) { return d2f(q2d(q.a), q2d(q.b), scale); }

/* The same for lanes in [-2^51, 2^51): 1.5 * 2^52 + r is a double whose
 * bits are 0x4338000000000000 + r, so one integer addition and one exact
 * subtraction give (double) r. */
static inline __m128d q2d_near(__m128i v)
{
    __m128i b = _mm_add_epi64(v, _mm_set1_epi64x(0x4338000000000000LL));
    return _mm_sub_pd(_mm_castsi128_pd(b), _mm_set1_pd(6755399441055744.0));
}
static inline VF vq2f_near(VQ q, double scale)
{
    return d2f(q2d_near(q.a), q2d_near(q.b), scale);
}

/* Bits 16..47 of each lane (lanes in [0, 2^48)). */
static inline VI vqdepth(VQ q)
{
    __m128i a = _mm_shuffle_epi32(_mm_srli_epi64(q.a, FP_ZFRAC), _MM_SHUFFLE(2, 0, 2, 0));
    __m128i b = _mm_shuffle_epi32(_mm_srli_epi64(q.b, FP_ZFRAC), _MM_SHUFFLE(2, 0, 2, 0));
    return _mm_unpacklo_epi64(a, b);
}

/* Lanes v + d*j, j the lane's pixel index (iota), modulo 2^64: the low
 * and high halves of d times j (j < 2^32) with the 32x32->64 multiply. */
static inline __m128i mul64s(__m128i d, __m128i j)
{
    __m128i lo = _mm_mul_epu32(d, j);
    __m128i hi = _mm_slli_epi64(_mm_mul_epu32(_mm_srli_epi64(d, 32), j), 32);
    return _mm_add_epi64(lo, hi);
}
static inline VQ vqiota(uint64_t v, uint64_t d, VQ j)
{
    __m128i vv = _mm_set1_epi64x((long long)v), dd = _mm_set1_epi64x((long long)d);
    VQ q;
    q.a = _mm_add_epi64(vv, mul64s(dd, j.a));
    q.b = _mm_add_epi64(vv, mul64s(dd, j.b));
    return q;
}
/* Pixel index of each lane (pixel j in lane j, or W-1-j when dir < 0) and
 * j(j-1)/2 of it. */
static inline VQ vqlanes(int dir)
{
    VQ q;
    q.a = dir > 0 ? _mm_set_epi64x(1, 0) : _mm_set_epi64x(2, 3);
    q.b = dir > 0 ? _mm_set_epi64x(3, 2) : _mm_set_epi64x(0, 1);
    return q;
}
/* Lanes d * j modulo 2^64 for one j < 2^32 (span_avx2.c). */
static inline VQ vqmul32(VQ d, uint64_t j)
{
    const __m128i jj = _mm_set1_epi64x((long long)j);
    VQ q;
    q.a = mul64s(d.a, jj);
    q.b = mul64s(d.b, jj);
    return q;
}
/* Depth registers in interleaved lanes (span_avx2.c): .a the pixels of
 * output lanes 0 and 2, .b of 1 and 3; vqdepth_il: vqdepth's depths in
 * output order (.a >> 16 has zero high halves below 2^48; .b << 16 has
 * bits 16..47 in its high halves, its low halves masked off). */
static inline VQ vqlanes_il(int dir)
{
    VQ q;
    q.a = dir > 0 ? _mm_set_epi64x(2, 0) : _mm_set_epi64x(1, 3);
    q.b = dir > 0 ? _mm_set_epi64x(3, 1) : _mm_set_epi64x(0, 2);
    return q;
}
static inline VI vqdepth_il(VQ q)
{
    return _mm_or_si128(_mm_srli_epi64(q.a, FP_ZFRAC),
                        _mm_and_si128(_mm_slli_epi64(q.b, 32 - FP_ZFRAC),
                                      _mm_set_epi32(-1, 0, -1, 0)));
}
static inline VQ vqtri(int dir)
{
    VQ q;
    q.a = dir > 0 ? _mm_set_epi64x(0, 0) : _mm_set_epi64x(1, 3);
    q.b = dir > 0 ? _mm_set_epi64x(3, 1) : _mm_set_epi64x(0, 0);
    return q;
}

/* Tails: lanes klo..klo+m-1 of W consecutive values from p (the lanes
 * outside are neither read nor written). */
static inline VI vivalid(int klo, int m)
{
    int32_t v[4];
    int k;
    for (k = 0; k < 4; k++) v[k] = k >= klo && k < klo + m ? -1 : 0;
    return viload(v);
}
static inline VI viload_part(const int32_t *p, VI valid, int klo, int m)
{
    int32_t v[4] = { 0, 0, 0, 0 };
    (void)valid;
    /* memcpy: the colour buffer may sit at any byte address */
    if (m > 0) memcpy(&v[klo], (const char *)p + 4 * klo, (size_t)m * sizeof v[0]);
    return viload(v);
}
static inline void vistore_part(int32_t *p, VI x, VI valid, int klo, int m)
{
    int32_t v[4];
    (void)valid;
    vistore(v, x);
    if (m > 0) memcpy((char *)p + 4 * klo, &v[klo], (size_t)m * sizeof v[0]);
}

/* Unsigned clamp of each lane to [lo, hi], lo <= hi. */
static inline VI vuclamp(VI d, VI lo, VI hi)
{
    const VI s = _mm_set1_epi32((int32_t)0x80000000);
    VI ds = _mm_xor_si128(d, s), los = _mm_xor_si128(lo, s), his = _mm_xor_si128(hi, s);
    VI m = _mm_cmpgt_epi32(los, ds);
    ds = _mm_or_si128(_mm_and_si128(m, los), _mm_andnot_si128(m, ds));
    m = _mm_cmpgt_epi32(ds, his);
    ds = _mm_or_si128(_mm_and_si128(m, his), _mm_andnot_si128(m, ds));
    return _mm_xor_si128(ds, s);
}

/* Shorter spans go to the scalar twin, linear ones to span_short.h's
 * pixel-at-a-time path (fewer instructions there, by callgrind on the
 * default scene and the bunny at 1024^2): flat spans under 4 pixels,
 * linear ones under 12 (Gouraud, FASTPHONG_SIMD=sse2: teapot 49.1 M
 * instructions at 4, 47.5 M at 6, 46.0 M at 8, 44.3 M at 12; bunny
 * 195.7 M, 187.0 M, 186.2 M, 186.2 M), shaded ones under 2. */
#define FP_SIMD_MIN_SPAN_FLAT 4
#define FP_SIMD_MIN_SPAN_LINEAR 12
/* The batch form's (span_avx2.c): with four lanes a vector step costs
 * about as many instructions as four pixels of span_short.h (Gouraud,
 * FASTPHONG_SIMD=sse2, callgrind, 1024^2: at 12 spot 37.47 M, teapot
 * 35.08 M, bunny 2048^2 218.45 M; at 24: 31.83, 31.21, 216.67 M; at 40:
 * 31.49, 28.76, 216.67 M; at 64: 31.49, 28.33 M, default scene 29.46 M;
 * never: 31.53, 28.36, 29.50 M). */
#define FP_SIMD_MIN_RUN_LINEAR 64
#define FP_SIMD_MIN_SPAN 2

#include "span_simd.h"
#include "vertex_simd.h"

#endif
