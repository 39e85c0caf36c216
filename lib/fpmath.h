/*
 * fpmath.h - the per-pixel arithmetic the span functions share, written as
 * a fixed sequence of IEEE single- and double-precision operations so that
 * the scalar spans (funit.c) and the SIMD spans (span_simd.h) give the same
 * bits: each vector lane performs exactly these operations, in this order.
 *
 *   fp_reg_f(r)    register (int64) -> double (exactly rounded, once)
 *                  -> float (rounded once more).  The vector code converts
 *                  int64 -> double as hi * 2^32 + (unsigned) lo, both parts
 *                  exact, one rounding in the sum: the same double.
 *   fp_powf(x, p)  x^p for x > 0 (specular N.H^shininess), as
 *                  exp2(p log2 x) from polynomials (no libm, no table).
 *                  log2: x = m 2^e, m in [sqrt(1/2), sqrt(2)),
 *                  t = (m-1)/(m+1), log2 m = c1 t + c3 t^3 + c5 t^5 + c7 t^7
 *                  (series of 2 atanh(t)/ln 2; truncation < 5e-8 absolute);
 *                  exp2: y = k + f, k an integer, |f| <= 1/2, 2^f by the
 *                  degree-7 Taylor polynomial (truncation < 1e-8 relative).
 *                  With float rounding the result is within about 1e-6
 *                  relative of powf for results above 2^-100 (p <= 128);
 *                  results below 2^-125 come out as 2^-125 times the
 *                  polynomial (they are 0 after 8-bit rounding).
 */
#ifndef FP_FPMATH_H
#define FP_FPMATH_H

#include <stdint.h>
#include <string.h>

static inline float fp_reg_f(uint64_t r)
{
    return (float)(double)(int64_t)r;
}

/* Register with frac fractional bits to float: the scaling by 2^-frac is
 * done in double, exactly. */
static inline float fp_reg_fs(uint64_t r, double scale)
{
    return (float)((double)(int64_t)r * scale);
}

static inline int32_t fp_f2bits(float f) { int32_t i; memcpy(&i, &f, 4); return i; }
static inline float fp_bits2f(int32_t i) { float f; memcpy(&f, &i, 4); return f; }

#define FP_LOG2_C1 2.885390081777927f      /* 2/ln 2 */
#define FP_LOG2_C3 0.9617966939259756f     /* c1/3   */
#define FP_LOG2_C5 0.5770780163555854f     /* c1/5   */
#define FP_LOG2_C7 0.4121985831111324f     /* c1/7   */
#define FP_EXP2_C1 0.6931471805599453f     /* ln2^k / k! */
#define FP_EXP2_C2 0.2402265069591007f
#define FP_EXP2_C3 0.05550410866482158f
#define FP_EXP2_C4 0.009618129107628477f
#define FP_EXP2_C5 0.0013333558146428443f
#define FP_EXP2_C6 0.00015403530393381608f
#define FP_EXP2_C7 1.525273380405984e-05f

/* x^p for finite x > 0 and finite p >= 0 (the callers' ranges). */
static inline float fp_powf(float x, float p)
{
    int32_t bits = fp_f2bits(x), e, k;
    float m, t, t2, l, y, f, q;
    e = (bits >> 23) - 127;
    m = fp_bits2f((bits & 0x007fffff) | 0x3f800000);
    if (m > 1.41421356f) { m = m * 0.5f; e = e + 1; }
    t = (m - 1.0f) / (m + 1.0f);
    t2 = t * t;
    l = (float)e + t * (FP_LOG2_C1 + t2 * (FP_LOG2_C3 + t2 * (FP_LOG2_C5 + t2 * FP_LOG2_C7)));
    y = p * l;
    if (y < -125.0f) y = -125.0f;
    if (y > 125.0f) y = 125.0f;
    f = y + 0.5f;
    k = (int32_t)f;                  /* truncation ... */
    if ((float)k > f) k = k - 1;     /* ... to floor: k = round(y) */
    f = y - (float)k;
    q = 1.0f + f * (FP_EXP2_C1 + f * (FP_EXP2_C2 + f * (FP_EXP2_C3 + f * (FP_EXP2_C4
              + f * (FP_EXP2_C5 + f * (FP_EXP2_C6 + f * FP_EXP2_C7))))));
    return q * fp_bits2f((k + 127) << 23);
}

#endif
