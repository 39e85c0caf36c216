/*
 * interp.h - the interpolator of the paper's Fig. 5, in exact integers.
 *
 * Every interpolated quantity lives in registers that hold fixed-point
 * integers and are stepped by integer additions only:
 *
 *   linear  (E1..E3, Z, colours, normals, eye positions)
 *     X_ref   value at the reference point
 *     dX_x    increment per pixel in +x        (dX_y likewise for +y)
 *     scanline: X = X_ref +- dX_x, then X = X +- dX_x;
 *     vertical move: X_ref = X_ref +- dX_y; horizontal move: X_ref = X.
 *
 *   quadratic  F(u,v) = t0 + t1 u + t2 v + t3 uv + t4 u^2 + t5 v^2  (eq. 3)
 *     F      value at the pixel
 *     Fx     forward difference  F(u+1,v) - F(u,v) = t1 + t3 v + t4 (2u+1)
 *     Fy     forward difference  F(u,v+1) - F(u,v) = t2 + t3 u + t5 (2v+1)
 *     constants Fxx = 2 t4, Fxy = t3, Fyy = 2 t5.
 *     step +x: F += Fx; Fx += Fxx; Fy += Fxy        (eq. 4 and 5)
 *     step +y: F += Fy; Fy += Fyy; Fx += Fxy
 *     and the exact inverses for -x and -y.
 *
 * Drift.  Forward differencing in floating point accumulates rounding: the
 * second difference is added n times into the first and the first n times
 * into F, so after n steps F drifts by about n(n-1)/2 ulps of the second
 * difference (tests/unit/test_stress.c measures 1.6e-5 in float after 4096
 * steps).  These registers drift by zero: see below.
 *
 * Because the coefficients are integers, stepping is exact: the register
 * value at pixel (u,v) equals the integer polynomial evaluated directly at
 * (u,v), whatever path the traversal took to get there.  So every traversal
 * gives bit-identical images, and the only error is the one-time rounding of
 * the coefficients (bounded below).  Arithmetic is done in uint64_t, i.e.
 * modulo 2^64 (defined behaviour in C): values at positions far outside the
 * triangle may wrap, but any value whose true integer fits in int64_t is
 * exact.  Linear planes are anchored next to a vertex (setup.c), so their
 * values inside the triangle are exact even when the bounding-box corner
 * lies far away; quadratics are range-checked over the whole bounding box
 * (funit.c).
 *
 * Formats (value = integer / 2^frac):
 *   edge functions E1..E3   exact integers, 1/256-pixel units squared
 *                           (8 sub-pixel bits), no fraction at all.
 *   depth Z                 FP_ZFRAC = 16 fractional bits of z*(2^32-1).
 *                           Increments up to 2^46 depth units per pixel fit
 *                           (a full-range depth change over 1/2^14 pixel).
 *                           Rounding error <= 2^-17 (1 + |u-ua| + |v-va|),
 *                           (ua,va) the anchor pixel (setup.c): < 1/4 depth
 *                           unit (of 2^32) on a 16384-pixel triangle.
 *                           Set-up computes the plane in double, which adds
 *                           a relative 2^-52 of the terms it combines (a
 *                           fraction of a depth unit; tests/unit measure it).
 *   linear attributes       FP_LFRAC = 32 fractional bits.  Error at (u,v)
 *                           <= 2^-33 (1 + |u-ua| + |v-va|), plus, as for Z,
 *                           set-up's double rounding of the gradient: about
 *                           2^-52 |gradient| per pixel from the anchor, which
 *                           only matters on near-degenerate triangles (their
 *                           gradients reach 2^28: 1e-5 of a unit, 0.003 of an
 *                           8-bit step, over the few pixels they cover).
 *   quadratics              FP_QFRAC = 40 fractional bits.  Error at (u,v)
 *                           <= 2^-41 (1 + |u| + |v| + |uv| + u^2 + v^2),
 *                           u,v measured from the triangle's bounding-box
 *                           corner: < 2^-15 on a 4096-pixel triangle.
 */
#ifndef FP_INTERP_H
#define FP_INTERP_H

#include <stdint.h>
#include <math.h>
#include <float.h>

#define FP_ZFRAC 16
#define FP_LFRAC 32
#define FP_QFRAC 40

typedef uint64_t fp_reg;   /* two's-complement register, modulo 2^64 */

typedef struct fp_linreg {
    fp_reg v;   /* value at the local origin (u = v = 0) */
    fp_reg dx;  /* dX_x */
    fp_reg dy;  /* dX_y */
} fp_linreg;

typedef struct fp_quadreg {
    fp_reg f, fx, fy;      /* F, dF_x, dF_y at the local origin */
    fp_reg fxx, fxy, fyy;  /* second differences (constants) */
} fp_quadreg;

/* 2^frac as a double, for frac in 0..62 (exact). */
static inline double fp_pow2(int frac)
{
    return (double)((uint64_t)1 << frac);
}

/* Round to the nearest integer, ties to even, as llrint in the default
 * rounding mode, for |s| <= 2^62, without a libm call: below 2^51 adding
 * and subtracting 1.5 * 2^52 rounds to an integer (C99 double arithmetic
 * with FLT_EVAL_METHOD 0: no excess precision); from 2^52 on a double is
 * an integer already; in [2^51, 2^52) only halves occur, which llrint
 * settles. */
static inline int64_t fp_rint(double s)
{
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
    if (s < 2251799813685248.0 && s > -2251799813685248.0)     /* |s| < 2^51 */
        return (int64_t)((s + 6755399441055744.0) - 6755399441055744.0);
    if (s >= 4503599627370496.0 || s <= -4503599627370496.0)   /* |s| >= 2^52 */
        return (int64_t)s;
#endif
    return (int64_t)llrint(s);
}

/* Round a double to a fixed-point register with frac fractional bits,
 * saturating at +-2^62 (non-finite input gives 0).  Scaling by 2^frac is
 * exact. */
static inline fp_reg fp_fix(double x, int frac)
{
    double s = x * fp_pow2(frac);
    if (!(s == s)) return 0;
    if (s > 4611686018427387904.0) s = 4611686018427387904.0;
    if (s < -4611686018427387904.0) s = -4611686018427387904.0;
    return (fp_reg)fp_rint(s);
}

static inline double fp_unfix(fp_reg r, int frac)
{
    return (double)(int64_t)r / fp_pow2(frac);   /* exact: a power of two */
}

/* floor(v / 256): pixel of a 1/256-pixel coordinate (8 sub-pixel bits). */
static inline int64_t fp_floor_div256(int64_t v)
{
    return v >= 0 ? v / 256 : -((-v + 255) / 256);
}

/* Linear register value at local (u, v), exact. */
static inline fp_reg fp_lin_at(const fp_linreg *r, int64_t u, int64_t v)
{
    return r->v + r->dx * (fp_reg)u + r->dy * (fp_reg)v;
}

/* Quadratic registers moved from the local origin to (u, v), exact:
 * the same integers k steps of eq. (4)/(5) would produce. */
static inline void fp_quad_at(const fp_quadreg *q, int64_t u, int64_t v,
                              fp_reg *f, fp_reg *fx, fp_reg *fy)
{
    /* t4 = fxx/2 etc.; use the doubled forms to stay in integers:
     * F(u,v) = f + u fx + v fy + u v fxy + (u(u-1)/2) fxx + (v(v-1)/2) fyy */
    fp_reg uu = (fp_reg)u, vv = (fp_reg)v;
    fp_reg tu = (fp_reg)((u * (u - 1)) / 2), tv = (fp_reg)((v * (v - 1)) / 2);
    *f  = q->f + uu * q->fx + vv * q->fy + uu * vv * q->fxy
        + tu * q->fxx + tv * q->fyy;
    *fx = q->fx + uu * q->fxx + vv * q->fxy;
    *fy = q->fy + vv * q->fyy + uu * q->fxy;
}

/* ---- Stepping: the one vocabulary for moving registers ------------------
 *
 * The cycle model (pipeline.c) steps the paper's registers with these; the
 * traversal (traverse.c) moves its quadratics with them and makes linear
 * registers with fp_lin_at; the span forms at the end are the per-pixel
 * and n-pixel steps of an fp_span for the span functions (funit.c,
 * fragment.c, SIMD lanes).  They work on any register
 * format above (the fraction only scales the value: Z in FP_ZFRAC, linear
 * attributes in FP_LFRAC, quadratics in FP_QFRAC; the edge functions, plain
 * int64_t, step in boundary.h) because a step is an integer addition
 * modulo 2^64.  dir is +1 or
 * -1; k and n are any pixel counts (negative: backwards).  Exact: k steps of
 * one pixel equal one move by k, whatever the path.
 *
 * Linear register X (value at the current position), increment dX:
 *   fp_lin_step   X = X +- dX: a scanline step (dX_x) or a vertical move (dX_y)
 *   fp_lin_move   X = X + k dX: k steps at once (a horizontal move)
 * Quadratic registers F, dF_x, dF_y at the current position (fp_quadreg
 * holds the constants Fxx, Fxy, Fyy):
 *   fp_quad_step_x  one pixel in x: eq. (4) with (5), or its exact inverse
 *   fp_quad_step_y  one pixel in y, likewise
 *   fp_quad_move_x  k pixels in x at once
 * Along a span (fp_span, tri.h) the direction is folded in: a linear
 * register steps by +dX_x or -dX_x (fp_lin_dir) and a quadratic is a 1-D
 * forward difference, value f, difference d towards the next pixel in dir
 * (fp_quad_span_d), constant dd = Fxx in both directions:
 *   fp_quad_span_step  one pixel along the span
 *   fp_quad_span_move  n pixels along the span at once (pieces of a span,
 *                      or lane i of a SIMD block: n = i)
 */

static inline void fp_lin_step(fp_reg *x, fp_reg d, int dir)
{
    if (dir > 0) *x += d; else *x -= d;
}

static inline void fp_lin_move(fp_reg *x, fp_reg d, int64_t k)
{
    *x += (fp_reg)k * d;
}

static inline void fp_quad_step_x(fp_reg *f, fp_reg *fx, fp_reg *fy,
                                  const fp_quadreg *q, int dir)
{
    if (dir > 0) { *f += *fx; *fx += q->fxx; *fy += q->fxy; }
    else         { *fx -= q->fxx; *fy -= q->fxy; *f -= *fx; }
}

static inline void fp_quad_step_y(fp_reg *f, fp_reg *fx, fp_reg *fy,
                                  const fp_quadreg *q, int dir)
{
    if (dir > 0) { *f += *fy; *fy += q->fyy; *fx += q->fxy; }
    else         { *fx -= q->fxy; *fy -= q->fyy; *f -= *fy; }
}

static inline void fp_quad_move_x(fp_reg *f, fp_reg *fx, fp_reg *fy,
                                  const fp_quadreg *q, int64_t k)
{
    fp_reg kk = (fp_reg)k, tk = (fp_reg)((k * (k - 1)) / 2);
    *f += kk * *fx + tk * q->fxx;
    *fx += kk * q->fxx;
    *fy += kk * q->fxy;
}

/* The increment of a linear register along a span in direction dir. */
static inline fp_reg fp_lin_dir(fp_reg d, int dir)
{
    return dir > 0 ? d : (fp_reg)0 - d;
}

/* A quadratic's difference towards the next pixel in dir, from dF_x at the
 * span's first pixel: +x: dF_x; -x: -(dF_x at x-1) = Fxx - dF_x. */
static inline fp_reg fp_quad_span_d(fp_reg fx, const fp_quadreg *q, int dir)
{
    return dir > 0 ? fx : q->fxx - fx;
}

static inline void fp_quad_span_step(fp_reg *f, fp_reg *d, fp_reg dd)
{
    *f += *d;
    *d += dd;
}

static inline void fp_quad_span_move(fp_reg *f, fp_reg *d, fp_reg dd, int64_t n)
{
    fp_reg m = (fp_reg)n, tn = (fp_reg)((n * (n - 1)) / 2);
    *f += m * *d + tn * dd;
    *d += m * dd;
}

#endif
