/*
 * fbaccess.h - the frame-buffer accessor (paper Section V): reads Z,
 * compares, and writes R, G, B, A and Z when the new Z wins.
 *
 * Depth is 32-bit unsigned: window z * (2^32 - 1).  The interpolated depth
 * register (FP_ZFRAC fractional bits) is rounded down and clamped to the
 * triangle's depth range.
 * Every address is inside the buffers: setup clamps the bounding box to
 * the buffer, and spans never leave it.
 */
#ifndef FP_FBACCESS_H
#define FP_FBACCESS_H

#include <stdint.h>
#include "fastphong.h"
#include "interp.h"

/* Depth of a pixel from its register, clamped to [lo, hi] (the triangle's
 * vertex depth range; interpolation inside a triangle cannot leave it). */
/* The accessor's target: colour and depth buffers and their state.  The
 * context owns one; the pipeline model (pipeline.c) owns a second. */
typedef struct fp_fb {
    uint8_t *color;
    size_t stride;          /* bytes per colour row */
    uint32_t *depth;
    size_t dstride;         /* depth values per row */
    uint32_t *counter;      /* optional write counter, dstride per row */
    uint8_t *stencil;       /* 8-bit stencil, dstride per row, or NULL */
    fp_enum depth_func;
    int depth_mask;
    const struct fp_fragment *frag;   /* per-fragment operations (fragment.c),
                                         NULL when none is on */
} fp_fb;

static inline uint32_t fp_fb_depth(fp_reg z, uint32_t lo, uint32_t hi)
{
    int64_t s = (int64_t)z;
    if (s < 0) return lo;
    s >>= FP_ZFRAC;
    return s < (int64_t)lo ? lo : (s > (int64_t)hi ? hi : (uint32_t)s);
}

static inline int fp_fb_depth_pass(fp_enum func, uint32_t z, uint32_t stored)
{
    switch (func) {
    case FP_NEVER:    return 0;
    case FP_LESS:     return z <  stored;
    case FP_EQUAL:    return z == stored;
    case FP_LEQUAL:   return z <= stored;
    case FP_GREATER:  return z >  stored;
    case FP_NOTEQUAL: return z != stored;
    case FP_GEQUAL:   return z >= stored;
    default:          return 1;   /* FP_ALWAYS */
    }
}

/* Float colour channel to 8 bits: c*255 rounded to nearest, ties to even,
 * as llvmpipe converts (measured: tests/regression).  Adding 2^23 makes the
 * float unit round the product to an integer in the default rounding mode. */
static inline uint8_t fp_fb_unorm8(float c)
{
    float big;
    if (!(c > 0.0f)) return 0;        /* also catches NaN */
    if (c >= 1.0f) return 255;
    big = c * 255.0f + 8388608.0f;    /* exact: no fast-math in this project */
    return (uint8_t)(big - 8388608.0f);
}

/* Colour bytes c into the pixel at px, but for the channels keep[k] = 0xff
 * holds (a clear under the colour mask). */
static inline void fp_fb_write_kept(uint8_t *px, const uint8_t c[4], const uint8_t keep[4])
{
    int k;
    for (k = 0; k < 4; k++) px[k] = (uint8_t)((px[k] & keep[k]) | (c[k] & ~keep[k]));
}

static inline void fp_fb_write(uint8_t *px, float r, float g, float b, float a)
{
    px[0] = fp_fb_unorm8(r);
    px[1] = fp_fb_unorm8(g);
    px[2] = fp_fb_unorm8(b);
    px[3] = fp_fb_unorm8(a);
}

#endif
