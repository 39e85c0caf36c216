/*
 * span_sse2.c - the SIMD span functions with SSE2 (the x86-64 baseline),
 * 4 pixels per step.  The spans themselves are in span_simd.h.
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
static inline VF vq2f(VQ q, double scale)
{
    __m128d a = q2d(q.a), b = q2d(q.b);
    if (scale != 0) {
        a = _mm_mul_pd(a, _mm_set1_pd(scale));
        b = _mm_mul_pd(b, _mm_set1_pd(scale));
    }
    return _mm_movelh_ps(_mm_cvtpd_ps(a), _mm_cvtpd_ps(b));
}

/* Bits 16..47 of each lane (lanes in [0, 2^48)). */
static inline VI vqdepth(VQ q)
{
    __m128i a = _mm_shuffle_epi32(_mm_srli_epi64(q.a, FP_ZFRAC), _MM_SHUFFLE(2, 0, 2, 0));
    __m128i b = _mm_shuffle_epi32(_mm_srli_epi64(q.b, FP_ZFRAC), _MM_SHUFFLE(2, 0, 2, 0));
    return _mm_unpacklo_epi64(a, b);
}

#include "span_simd.h"

#endif
