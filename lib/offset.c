/*
 * offset.c - polygon offset (GL 1.1 sec. 3.5.5) for filled polygons:
 * with FP_POLYGON_OFFSET_FILL enabled every triangle's window depth is
 * moved by  o = factor * m + units * r,  m = max(|dz/dx|, |dz/dy|) of the
 * triangle (its depth plane's gradient, window z per pixel) and r the
 * depth buffer's resolution 1/(2^32-1).  The depth register's plane is
 * shifted by o in its own units (z*(2^32-1), FP_ZFRAC fraction bits) and
 * the triangle's depth range [zlo, zhi] with it, clamped to [0, 1].
 * The setter, fp_polygon_offset, is with the others in context.c.
 */
#include "context.h"
#include "setup.h"
#include <math.h>

void fp_offset_triangle(const fp_context *ctx, fp_tri *t)
{
    const double scale = 65536.0;   /* 2^FP_ZFRAC */
    double gx = fabs((double)(int64_t)t->z.dx) / scale, gy = fabs((double)(int64_t)t->z.dy) / scale;
    double o = ctx->offset_factor * (gx > gy ? gx : gy) + ctx->offset_units;   /* z*(2^32-1) units */
    double lo = (double)t->zlo + o, hi = (double)t->zhi + o;
    if (o == 0.0) return;
    t->z.v += (fp_reg)(int64_t)llround(o * scale);
    t->zlo = (uint32_t)(lo < 0.0 ? 0.0 : lo > 4294967295.0 ? 4294967295.0 : lo);
    t->zhi = (uint32_t)(hi < 0.0 ? 0.0 : hi > 4294967295.0 ? 4294967295.0 : hi);
}
