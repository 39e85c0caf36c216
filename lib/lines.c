/*
 * lines.c - points and lines (GL_POINTS, GL_LINES, GL_LINE_STRIP,
 * GL_LINE_LOOP), aliased, as GL 1.1 sec. 3.3-3.4 specifies, at any
 * integer point size and line width (fp_point_size, fp_line_width).
 *
 *   clipping:  a point is kept when its clip coordinates lie inside the
 *              view volume and the enabled user clip planes; a line is
 *              clipped against the six planes in homogeneous space and the
 *              user planes (Liang-Barsky), attributes interpolated.
 *   points:    the fragment at (floor(xw), floor(yw)) of the window
 *              position (GL: the pixel whose square holds the point).
 *   lines:     the diamond-exit rule for x- or y-major lines: for every
 *              pixel column (x-major) whose centre lies in [xa, xb) of the
 *              snapped window end points, the pixel in that column whose
 *              centre is nearest to the line (ties go down/left), so a
 *              strip's shared end point is drawn once.  Width w > 1: in
 *              each such column the pixels whose centres lie in
 *              [v - w/2, v + w/2) of the line's minor coordinate v at the
 *              column's centre, with the column's attributes (GL's
 *              aliased wide lines; llvmpipe draws the same parallelogram
 *              and interpolates along the major axis only).
 *   stipple:   while FP_LINE_STIPPLE is on (fp_line_stipple), the
 *              fragments of a line are counted from its first vertex, one
 *              per column (x-major; row, y-major), and those whose bit of
 *              the pattern is 0 are dropped (GL 1.1 sec. 3.4.2); the count
 *              restarts at each line of FP_LINES and each primitive, and
 *              runs on along a strip, a loop and a polygon's edges.
 *   colours:   the lit vertex colours (flat: the provoking, i.e. second,
 *              vertex's; smooth: interpolated perspective-correctly, as
 *              Mesa does), the fog coordinate likewise, depth linearly in
 *              window space; all go through the frame-buffer accessor's
 *              depth test and write (fbaccess.h).
 *              Per-pixel (Phong) shading is for polygons only: points and
 *              lines use the per-vertex colours in every shading mode.
 * Every pixel written lies inside the viewport and the buffer.
 */
#include "context.h"
#include "setup.h"
#include <math.h>
#include <string.h>

typedef struct box { int x0, y0, x1, y1; } box;   /* pixels, inclusive */

static int draw_box(const fp_context *ctx, box *b)
{
    b->x0 = ctx->vp_x > 0 ? ctx->vp_x : 0;
    b->y0 = ctx->vp_y > 0 ? ctx->vp_y : 0;
    b->x1 = (ctx->vp_x + ctx->vp_w < ctx->width ? ctx->vp_x + ctx->vp_w : ctx->width) - 1;
    b->y1 = (ctx->vp_y + ctx->vp_h < ctx->height ? ctx->vp_y + ctx->vp_h : ctx->height) - 1;
    if (ctx->enables & FP_EN_SCISSOR) {
        b->x1++; b->y1++;
        fp_scissor_clamp(ctx, &b->x0, &b->y0, &b->x1, &b->y1);
        b->x1--; b->y1--;
    }
    return b->x0 <= b->x1 && b->y0 <= b->y1;
}

static const float *lit(const fp_vertex *v)
{
    return &v->a[FP_VA_LIT0];
}

/* The fog coordinate of a vertex: |z_eye| (fragment.c). */
static double fog_coord(const fp_vertex *v)
{
    return fabs((double)v->a[FP_VA_EYE + 2]);
}

void fp_line_width(fp_context *ctx, float width)
{
    OUTSIDE_BEGIN(ctx, "fp_line_width");
    if (!(width > 0.0f) || width != width || width > 1e30f) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_line_width: %g", (double)width);
        return;
    }
    width = (float)floor(width + 0.5);
    ctx->line_width = width < 1.0f ? 1 : width > FP_MAX_LINE_WIDTH ? FP_MAX_LINE_WIDTH : (int)width;
}

void fp_line_stipple(fp_context *ctx, int factor, unsigned pattern)
{
    OUTSIDE_BEGIN(ctx, "fp_line_stipple");
    ctx->stipple_factor = factor < 1 ? 1 : factor > 256 ? 256 : factor;
    ctx->stipple_pattern = pattern & 0xffffu;
}

void fp_point_size(fp_context *ctx, float size)
{
    double s;
    OUTSIDE_BEGIN(ctx, "fp_point_size");
    if (!(size > 0.0f) || size != size || size > 1e30f) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_point_size: %g", (double)size);
        return;
    }
    s = floor((floor(size * 256.0 + 0.5) + 127.0) / 256.0);   /* ties down, as llvmpipe */
    ctx->point_size = s < 1.0 ? 1 : s > FP_MAX_LINE_WIDTH ? FP_MAX_LINE_WIDTH : (int)s;
}

void fp_geom_point(fp_context *ctx, const fp_vertex *v)
{
    fp_geom_point_offset(ctx, v, 0.0);
}

void fp_geom_point_offset(fp_context *ctx, const fp_vertex *v, double zoff)
{
    fp_wvert w;
    box b;
    double x, y;
    if (v->bad) {
        ctx->stats.triangles_dropped++;
        fp_set_error(ctx, FP_INVALID_VALUE, "non-finite vertex coordinate or attribute: point dropped");
        return;
    }
    if (v->clipmask) return;
    if (ctx->feedback_fn) { fp_feedback_point(ctx, v); return; }   /* feedback.c */
    if (!draw_box(ctx, &b)) return;
    fp_geom_window(ctx, v, &w);
    x = floor(w.x / 256.0);
    y = floor(w.y / 256.0);
    if (ctx->point_size > 1) {
        /* a square of s pixels: odd s centred on the pixel (x, y), even s
         * on the pixel corner nearest to the point */
        int s = ctx->point_size, i, j;
        double x0 = s & 1 ? x - (s - 1) / 2 : floor(w.x / 256.0 + 0.5) - s / 2;
        double y0 = s & 1 ? y - (s - 1) / 2 : floor(w.y / 256.0 + 0.5) - s / 2;
        for (j = 0; j < s; j++)
            for (i = 0; i < s; i++) {
                double px = x0 + i, py = y0 + j;
                if (px < b.x0 || px > b.x1 || py < b.y0 || py > b.y1) continue;
                fp_fragment_write(ctx, (int)px, (int)py, w.z + zoff, lit(v), fog_coord(v));
            }
        return;
    }
    if (x < b.x0 || x > b.x1 || y < b.y0 || y > b.y1) return;
    fp_fragment_write(ctx, (int)x, (int)y, w.z + zoff, lit(v), fog_coord(v));
}

/* The fragments of column c (row r, centre vv) of a line the stipple
 * drops: counted as covered and stipple_rejected where they would have
 * been written. */
static void stipple_drop(fp_context *ctx, const box *bx, int xmajor, long c, long r, double vv)
{
    long r0 = r, r1 = r, rr;
    if (ctx->line_width > 1) {
        double hw = 0.5 * ctx->line_width;
        r0 = (long)ceil(vv - hw - 0.5);
        r1 = (long)ceil(vv + hw - 0.5) - 1;
    }
    for (rr = r0; rr <= r1; rr++) {
        long px = xmajor ? c : rr, py = xmajor ? rr : c;
        if (px < bx->x0 || px > bx->x1 || py < bx->y0 || py > bx->y1) continue;
        ctx->stats.covered++;
        ctx->stats.stipple_rejected++;
    }
}

/* Clip the segment a-b to the view volume and the enabled user clip
 * planes: parameters t0 < t1 on it. */
static int clip_segment(const fp_context *ctx, const fp_vertex *a, const fp_vertex *b,
                        double *t0, double *t1)
{
    unsigned both = a->clipmask | b->clipmask;
    int k;
    *t0 = 0.0;
    *t1 = 1.0;
    for (k = 0; k < FP_CLIP_USER_BIT + FP_MAX_CLIP_PLANES; k++) {
        double dp, dq;
        if (k == 6 || (k > 6 && !(both & (1u << k)))) continue;   /* 6: w <= 0 */
        dp = fp_geom_plane_dist(ctx, a, k);
        dq = fp_geom_plane_dist(ctx, b, k);
        if (dp < 0.0 && dq < 0.0) return 0;
        if (dp < 0.0) { double t = dp / (dp - dq); if (t > *t0) *t0 = t; }
        else if (dq < 0.0) { double t = dp / (dp - dq); if (t < *t1) *t1 = t; }
    }
    return *t0 < *t1;
}

static void lerp_vertex(const fp_vertex *a, const fp_vertex *b, double t, fp_vertex *out)
{
    int k;
    for (k = 0; k < FP_VA_COUNT; k++)
        out->a[k] = (float)(a->a[k] + t * ((double)b->a[k] - a->a[k]));
    out->clipmask = 0;
    out->bad = 0;
}

void fp_geom_line(fp_context *ctx, const fp_vertex *a, const fp_vertex *b,
                  const fp_vertex *provoking)
{
    fp_geom_line_offset(ctx, a, b, provoking, 0.0);
}

void fp_geom_line_offset(fp_context *ctx, const fp_vertex *a, const fp_vertex *b,
                         const fp_vertex *provoking, double zoff)
{
    fp_vertex ca, cb;
    fp_wvert wa, wb;
    double t0, t1, dx, dy;
    int flat = ctx->shade_model == FP_FLAT, xmajor, k;
    int stipple = (ctx->enables & FP_EN_LINE_STIPPLE) != 0;
    box bx;
    int reset = 0;
    /* the stipple count runs on from the last line when this one is the
     * next of the same strip (the primitive assembly's vertex count one
     * more), a loop's closing line or another edge of the same polygon
     * (the same count); it restarts at a new primitive (fp_validate marks
     * it) and at each line of FP_LINES (counts 2 apart) */
    {
        long at = ctx->asm_state.count;
        if (ctx->stipple_restart || !(at == ctx->stipple_at + 1 || at == ctx->stipple_at)) {
            ctx->stipple_counter = 0;
            reset = 1;
        }
        ctx->stipple_restart = 0;
        ctx->stipple_at = at;
    }
    if (a->bad || b->bad) {
        ctx->stats.triangles_dropped++;
        fp_set_error(ctx, FP_INVALID_VALUE, "non-finite vertex coordinate or attribute: line dropped");
        return;
    }
    if ((a->clipmask & b->clipmask) || (!ctx->feedback_fn && !draw_box(ctx, &bx))) return;
    if (a->clipmask | b->clipmask) {
        if (!clip_segment(ctx, a, b, &t0, &t1)) return;
        lerp_vertex(a, b, t0, &ca);
        lerp_vertex(a, b, t1, &cb);
        a = &ca;
        b = &cb;
        if (!(a->a[FP_VA_CLIP + 3] > 0.0f) || !(b->a[FP_VA_CLIP + 3] > 0.0f)) return;
    }
    if (ctx->feedback_fn) {   /* feedback.c; the provoking colour is not applied */
        fp_feedback_line(ctx, a, b, reset);
        return;
    }
    fp_geom_window(ctx, a, &wa);
    fp_geom_window(ctx, b, &wb);
    dx = (wb.x - wa.x) / 256.0;
    dy = (wb.y - wa.y) / 256.0;
    if (dx == 0.0 && dy == 0.0) return;
    xmajor = fabs(dx) >= fabs(dy);
    {
        double foga = fog_coord(a), fogb = fog_coord(b);
        /* major axis u, minor v, in pixels */
        double ua = (xmajor ? wa.x : wa.y) / 256.0, ub = (xmajor ? wb.x : wb.y) / 256.0;
        double va = (xmajor ? wa.y : wa.x) / 256.0, vb = (xmajor ? wb.y : wb.x) / 256.0;
        double du = ub - ua, slope = (vb - va) / du;
        double lo = ua < ub ? ua : ub, hi = ua < ub ? ub : ua;
        long c, c0 = (long)floor(lo) - 1, c1 = (long)floor(hi) + 1, i;
        /* from a to b, the order of the stipple count */
        for (i = 0; i <= c1 - c0; i++) {
            double cu, vv, t, rc;
            long r, x, y, r0, r1, rr;
            int crossed, ina, inb;
            float col[4];
            double den, tp, z, fog;
            c = du > 0.0 ? c0 + i : c1 - i;
            cu = c + 0.5;
            vv = va + slope * (cu - ua);
            t = (cu - ua) / du;
            r = (long)ceil(vv) - 1;   /* the row whose square the line crosses;
                                         on a pixel border the lower one */
            rc = r + 0.5;
            crossed = cu >= lo && cu <= hi;
            ina = fabs(ua - cu) + fabs(va - rc) < 0.5;
            inb = fabs(ub - cu) + fabs(vb - rc) < 0.5;
            x = xmajor ? c : r;
            y = xmajor ? r : c;
            r0 = r1 = r;
            /* diamond exit: the segment meets the diamond and leaves it */
            if (inb || !(crossed || ina)) continue;
            if (stipple) {   /* GL's s counts every fragment produced */
                uint32_t s = ctx->stipple_counter++;
                if (!(ctx->stipple_pattern >> ((s / (uint32_t)ctx->stipple_factor) & 15u) & 1u)) {
                    stipple_drop(ctx, &bx, xmajor, c, r, vv);
                    continue;
                }
            }
            /* width 1: the end columns take the end points' values; wider,
             * the values extrapolated to the column's centre (llvmpipe's
             * plane equations), colours clamped below */
            if (ctx->line_width == 1) {
                if (t < 0.0) t = 0.0;
                if (t > 1.0) t = 1.0;
            }
            if (ctx->line_width > 1) {
                /* rows (x-major) whose centres lie in [vv - w/2, vv + w/2) */
                double hw = 0.5 * ctx->line_width;
                r0 = (long)ceil(vv - hw - 0.5);
                r1 = (long)ceil(vv + hw - 0.5) - 1;
                if (xmajor ? (x < bx.x0 || x > bx.x1) : (y < bx.y0 || y > bx.y1)) continue;
            } else if (x < bx.x0 || x > bx.x1 || y < bx.y0 || y > bx.y1) {
                continue;
            }
            /* attributes perspective-correctly: parameter tp along the
             * segment in clip space for window parameter t */
            den = (1.0 - t) * wa.invw + t * wb.invw;
            tp = den > 0.0 ? t * wb.invw / den : t;
            for (k = 0; k < 4; k++)
                col[k] = flat ? lit(provoking)[k]
                              : (float)(lit(a)[k] + tp * ((double)lit(b)[k] - lit(a)[k]));
            z = wa.z + t * (wb.z - wa.z) + zoff;
            fog = foga + tp * (fogb - foga);
            if (ctx->line_width > 1)
                for (k = 0; k < 4; k++) col[k] = col[k] < 0.0f ? 0.0f : col[k] > 1.0f ? 1.0f : col[k];
            if (r0 == r1) {
                fp_fragment_write(ctx, (int)x, (int)y, z, col, (float)fog);
                continue;
            }
            for (rr = r0; rr <= r1; rr++) {
                long px = xmajor ? c : rr, py = xmajor ? rr : c;
                if (px < bx.x0 || px > bx.x1 || py < bx.y0 || py > bx.y1) continue;
                fp_fragment_write(ctx, (int)px, (int)py, z, col, (float)fog);
            }
        }
    }
}
