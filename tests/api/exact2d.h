/*
 * exact2d.h - helpers shared by the API tests that need window coordinates
 * known exactly: a context whose object coordinates map to window
 * coordinates bit for bit, and an independent brute-force fill-rule
 * reference.  Header-only, static functions.
 *
 * Mapping: viewport (-8192, -8192, 16384, 16384) and
 * fp_ortho(-8192, 8192, -8192, 8192, -1, 1).  The projection then scales x
 * and y by exactly 2^-13 and translates by 0, so for an object coordinate
 * k/256 with |k| < 2^21 (exact in float) the clip coordinate k * 2^-21 is
 * exact, and the viewport transform of lib/geometry.c,
 *     window = vp_x + (x_clip / w + 1) * 0.5 * vp_w   (in double),
 * gives exactly k/256 again; it snaps to k.  Every such vertex is inside
 * the view volume, so triangles up to 256 times the size of a 64x64
 * buffer need no clipping.
 *
 * Reference fill rule (y up, as lib/setup.c documents: the top-left rule of
 * a y-down raster, llvmpipe's): orient the triangle counter-clockwise; the
 * directed edge a->b with A = ya - yb, B = xb - xa owns its centres iff
 * A > 0 || (A == 0 && B > 0); a pixel centre
 * (256x + 128, 256y + 128) is covered when it is strictly left of all three
 * edges, or on an edge only if that edge is top-left.  Zero-area triangles
 * cover nothing.
 */
#ifndef FP_TESTS_API_EXACT2D_H
#define FP_TESTS_API_EXACT2D_H

#include "fastphong.h"
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FPX_KMAX ((1L << 21) - 1)    /* |k| <= FPX_KMAX: |x| < 8192 pixels */

/* (b - a) x (p - a): > 0 when p is left of a->b. */
static inline int64_t fpx_cross(int64_t ax, int64_t ay, int64_t bx, int64_t by,
                         int64_t px, int64_t py)
{
    return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

/* A triangle prepared for point tests. */
typedef struct {
    int64_t x[3], y[3];
    int tl[3];
    int empty;            /* zero area */
} fpx_tri;

static inline void fpx_prepare(fpx_tri *t, const long *xs, const long *ys)
{
    int i;
    int64_t area2;
    for (i = 0; i < 3; i++) { t->x[i] = xs[i]; t->y[i] = ys[i]; }
    area2 = fpx_cross(t->x[0], t->y[0], t->x[1], t->y[1], t->x[2], t->y[2]);
    t->empty = area2 == 0;
    if (area2 < 0) {                    /* make it counter-clockwise */
        int64_t tx = t->x[1], ty = t->y[1];
        t->x[1] = t->x[2]; t->y[1] = t->y[2]; t->x[2] = tx; t->y[2] = ty;
    }
    for (i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        int64_t A = t->y[i] - t->y[j], B = t->x[j] - t->x[i];
        t->tl[i] = A > 0 || (A == 0 && B > 0);
    }
}

/* Is the point (cx, cy), in 1/256 units, covered by the fill rule? */
static inline int fpx_covers(const fpx_tri *t, int64_t cx, int64_t cy)
{
    int i;
    if (t->empty) return 0;
    for (i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        int64_t e = fpx_cross(t->x[i], t->y[i], t->x[j], t->y[j], cx, cy);
        if (e < 0 || (e == 0 && !t->tl[i])) return 0;
    }
    return 1;
}

/* Adds the triangle's coverage of the w x h buffer's centres to acc (when
 * non-NULL) and returns the number of covered centres. */
static inline long fpx_accumulate(const long *xs, const long *ys, int w, int h,
                           uint32_t *acc)
{
    fpx_tri t;
    long n = 0;
    int px, py;
    int64_t xmin, xmax, ymin, ymax;
    int x0, x1, y0, y1, i;
    fpx_prepare(&t, xs, ys);
    if (t.empty) return 0;
    /* pixel range of the bounding box (a speed-up only: the test below is
     * exact on its own) */
    xmin = xmax = t.x[0]; ymin = ymax = t.y[0];
    for (i = 1; i < 3; i++) {
        if (t.x[i] < xmin) xmin = t.x[i];
        if (t.x[i] > xmax) xmax = t.x[i];
        if (t.y[i] < ymin) ymin = t.y[i];
        if (t.y[i] > ymax) ymax = t.y[i];
    }
    x0 = xmin / 256 - 1 < 0 ? 0 : (int)(xmin / 256 - 1);
    y0 = ymin / 256 - 1 < 0 ? 0 : (int)(ymin / 256 - 1);
    x1 = xmax / 256 + 1 >= w ? w - 1 : (int)(xmax / 256 + 1);
    y1 = ymax / 256 + 1 >= h ? h - 1 : (int)(ymax / 256 + 1);
    for (py = y0; py <= y1; py++)
        for (px = x0; px <= x1; px++)
            if (fpx_covers(&t, 256 * (int64_t)px + 128, 256 * (int64_t)py + 128)) {
                if (acc) acc[py * w + px]++;
                n++;
            }
    return n;
}

/* A context for exact window coordinates: depth test, culling and lighting
 * off, flat shading, writes counted into counts (w*h entries, may be NULL). */
static fp_context *fpx_context(int w, int h, uint32_t *counts)
{
    fp_enum err = 0;
    fp_context *ctx = fp_context_create(NULL, w, h, 0, &err);
    if (!ctx) {
        fprintf(stderr, "fp_context_create(%d, %d) failed: 0x%x\n", w, h, err);
        exit(1);
    }
    fp_viewport(ctx, -8192, -8192, 16384, 16384);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_load_identity(ctx);
    fp_ortho(ctx, -8192, 8192, -8192, 8192, -1, 1);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_load_identity(ctx);
    fp_disable(ctx, FP_DEPTH_TEST);
    fp_disable(ctx, FP_CULL_FACE);
    fp_disable(ctx, FP_LIGHTING);
    fp_shade_model(ctx, FP_FLAT);
    fp_color3f(ctx, 1.0f, 0.5f, 0.25f);
    fp_set_write_counter(ctx, counts);
    return ctx;
}

/* Object coordinate of k (exact). */
static inline float fpx_f(long k) { return (float)k / 256.0f; }

#endif
