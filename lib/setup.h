/*
 * setup.h - triangle setup: snapped vertices, exact integer edge functions
 * with the top-left rule, bounding box, and the register block (paper
 * Section V) that the traversal and the function unit step.
 */
#ifndef FP_SETUP_H
#define FP_SETUP_H

#include "tri.h"

struct fp_context;



/* Set-up of one window-space triangle: orientation, face culling (on
 * validate's derived.cull), edge functions, box (within derived.clip),
 * the depth plane and the perspective weight q (t->qv, t->persp, its
 * plane t->q).  Returns
 *   FP_SETUP_REJECT  zero area or culled (counted in fs): no record;
 *   FP_SETUP_EMPTY   no pixel centre in the box: t->st holds the box;
 *   FP_SETUP_DRAW    t is ready for the function unit;
 * w receives the vertices counter-clockwise, *front the face. */
enum { FP_SETUP_REJECT = 0, FP_SETUP_EMPTY = 1, FP_SETUP_DRAW = 2 };

/* Orientation and face culling, on validate's derived.cull and
 * derived.front_ccw (passed in: this header does not know the context):
 * -1 (counted in fs) for a triangle of zero area or a culled one, else
 * its orientation (1 counter-clockwise in the window, 0 clockwise) with
 * *front its face.  Inline: the driver's one-triangle path (raster.c)
 * tests it before it makes a triangle's frame. */
static inline int fp_setup_orient(unsigned cull, int front_ccw, const fp_wvert *a,
                                  const fp_wvert *b, const fp_wvert *c, int *front,
                                  fp_frame_stats *fs)
{
    const int64_t area2 = (int64_t)(b->x - a->x) * (c->y - a->y) -
                          (int64_t)(c->x - a->x) * (b->y - a->y);
    int o;
    if (area2 == 0) { fs->triangles_degenerate++; return -1; }
    o = area2 > 0;
    *front = o == front_ccw;
    if ((cull >> o) & 1u) {
        fs->triangles_culled++;
        return -1;
    }
    return o;
}

/* The box of pixel centres 256 X + 128 inside the vertices' extent,
 * clamped to clip (inclusive x0, y0, x1, y1); 0 when it is empty. */
static inline int fp_setup_box_of(const int32_t vx[3], const int32_t vy[3], int cx0, int cy0,
                                  int cx1, int cy1, int box[4])
{
    int32_t xmin = vx[0], xmax = vx[0], ymin = vy[0], ymax = vy[0];
    int i;
    for (i = 1; i < 3; i++) {
        if (vx[i] < xmin) xmin = vx[i];
        if (vx[i] > xmax) xmax = vx[i];
        if (vy[i] < ymin) ymin = vy[i];
        if (vy[i] > ymax) ymax = vy[i];
    }
    box[0] = (int)-fp_floor_div256(-((int64_t)xmin - 128));   /* ceil */
    box[1] = (int)-fp_floor_div256(-((int64_t)ymin - 128));
    box[2] = (int)fp_floor_div256((int64_t)xmax - 128);
    box[3] = (int)fp_floor_div256((int64_t)ymax - 128);
    if (box[0] < cx0) box[0] = cx0;
    if (box[1] < cy0) box[1] = cy0;
    if (box[2] > cx1) box[2] = cx1;
    if (box[3] > cy1) box[3] = cy1;
    return box[0] <= box[2] && box[1] <= box[3];
}

/* The binning loop's test (raster.c), inline: fp_setup_orient on
 * validate's derived.cull and derived.front_ccw (passed in), then the box:
 * FP_SETUP_REJECT (counted in fs), FP_SETUP_EMPTY (no pixel centre in the
 * box), or FP_SETUP_DRAW with w the vertices counter-clockwise, *front
 * the face and box the box of pixel centres inside the vertices' extent
 * (1/256 pixel), clamped to clip. */
static inline int fp_setup_bin(unsigned cull, int front_ccw, const fp_wvert *a,
                               const fp_wvert *b, const fp_wvert *c, const int clip[4],
                               const fp_wvert *w[3], int *front, int box[4],
                               fp_frame_stats *fs)
{
    int32_t vx[3], vy[3];
    const int o = fp_setup_orient(cull, front_ccw, a, b, c, front, fs);
    if (o < 0) return FP_SETUP_REJECT;
    w[0] = a;
    w[1] = o ? b : c;
    w[2] = o ? c : b;
    vx[0] = a->x; vx[1] = b->x; vx[2] = c->x;
    vy[0] = a->y; vy[1] = b->y; vy[2] = c->y;
    return fp_setup_box_of(vx, vy, clip[0], clip[1], clip[2], clip[3], box) ? FP_SETUP_DRAW
                                                                           : FP_SETUP_EMPTY;
}

/* The first steps of fp_setup_triangle, for a caller that decides before
 * set-up where a triangle goes (raster.c's binning and fp_raster_now):
 * fp_setup_clip_box: the pixel rectangle triangles are clamped to, as
 *   inclusive bounds box[0..3] = x0, y0, x1, y1 (the viewport within the
 *   buffer, and the scissor box when enabled);
 * fp_setup_face: 0 for a triangle of zero area or a culled one (counted
 *   in fs), else 1 with *ccw its orientation and *front its face
 *   (feedback.c). */
void fp_setup_clip_box(const struct fp_context *ctx, int box[4]);
int fp_setup_face(const struct fp_context *ctx, const fp_wvert *a, const fp_wvert *b,
                  const fp_wvert *c, int *ccw, int *front, fp_frame_stats *fs);
/* The rest of fp_setup_triangle for a triangle fp_setup_bin or
 * fp_setup_orient passed (w counter-clockwise, clip the same clip box:
 * fp_setup_clip_box's, or validate's copy derived.clip): FP_SETUP_EMPTY
 * or FP_SETUP_DRAW, t as fp_setup_triangle makes it. */
int fp_setup_triangle_ccw(const struct fp_context *ctx, fp_tri *t, const fp_wvert *const w[3],
                          const int clip[4]);
int fp_setup_triangle(const struct fp_context *ctx, fp_tri *t, const fp_wvert *a,
                      const fp_wvert *b, const fp_wvert *c, const fp_wvert *w[3],
                      int *front, fp_frame_stats *fs);

/* Edge functions, top-left bias and bounding box of a counter-clockwise
 * triangle (1/256-pixel vertices), the box clamped to the pixel rectangle
 * [cx0,cx1] x [cy0,cy1].  Clears t->st, the attribute registers and
 * t->runs (the span's batch form).
 * Returns 0 when the box holds no pixel centre. */
int fp_setup_edges(fp_tri *t, const int32_t vx[3], const int32_t vy[3],
                   int cx0, int cy0, int cx1, int cy1);

/* Plane through three vertex values, as a linear register in the local
 * frame of t with frac fractional bits.
 *
 * The value is rounded at an anchor pixel next to vertex 0, where it is of
 * the size of the vertex values, and carried to the local origin in
 * modular integer arithmetic: the origin of a long sliver's bounding box
 * may lie far outside the triangle, where the plane's value can exceed any
 * register, yet every pixel inside gets the exact integer plane value
 * anchored there.  Only the increments are rounded (and saturate on
 * triangles whose height is a tiny fraction of a pixel; setup.c's depth
 * clamp keeps even those inside the triangle's depth range).  Inline: a
 * triangle sets up several planes, and frac is a constant at each call. */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline fp_linreg fp_setup_plane(const fp_tri *t, double a0, double a1, double a2,
                                       int frac)
{
    fp_linreg r;
    double gx = ((a1 - a0) * t->gd2y - (a2 - a0) * t->gd1y) / t->gdet;
    double gy = ((a2 - a0) * t->gd1x - (a1 - a0) * t->gd2x) / t->gdet;
    r.dx = fp_fix(gx, frac);
    r.dy = fp_fix(gy, frac);
    r.v = fp_fix(a0 + gx * t->gua + gy * t->gva, frac)
          - r.dx * (fp_reg)t->ua - r.dy * (fp_reg)t->va;
    return r;
}

/* The range bits of a linear register: v, dx and dy each plus 2^35
 * modulo 2^64, or'ed; below 2^36 exactly when all three lie in
 * [-2^35, 2^35) (funit.c's range check). */
static inline uint64_t fp_setup_range_bits(const fp_linreg *r)
{
    const uint64_t h = (uint64_t)1 << 35;
    return (r->v + h) | (r->dx + h) | (r->dy + h);
}

/* n planes at once, out[k] = fp_setup_plane(t, a0[k], a1[k], a2[k], frac),
 * bit for bit: on x86-64 two at a time in SSE2 doubles (setup.c).
 * Returns the OR of the n registers' range bits (0 for n <= 0). */
uint64_t fp_setup_planes(const fp_tri *t, int n, const double *a0, const double *a1,
                         const double *a2, int frac, fp_linreg *out);

/* fp_setup_planes or a SIMD twin (the same registers and range bits,
 * bit for bit): validate's choice, derived.planes (simd.c). */
typedef uint64_t (*fp_planes_fn)(const fp_tri *t, int n, const double *a0,
                                 const double *a1, const double *a2, int frac,
                                 fp_linreg *out);

/* Screen-space gradient of a vertex quantity (per pixel) and its value at
 * local (u,v) = (0,0); used by planes and by fast-Phong set-up. */
void fp_setup_gradient(const fp_tri *t, double a0, double a1, double a2,
                       double *dadx, double *dady, double *a_origin);

#endif
