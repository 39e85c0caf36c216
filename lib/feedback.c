/*
 * feedback.c - the geometry stage's output delivered instead of
 * rasterized (fp_feedback; fastphong.h): the sink GL's selection and
 * feedback modes are built on (lib/gl/glselect.c).
 *
 * While a sink is set, validate makes fp_raster_feedback the raster entry
 * geometry calls for each clipped triangle (in place of fp_raster_now /
 * fp_raster_queue), and the point and line stage (lines.c) hands its
 * clipped points and lines to fp_feedback_point / fp_feedback_line before
 * rasterizing them.  Culling is set-up's own test (fp_setup_face), so a
 * triangle reaches the sink exactly when it would reach the traversal's
 * set-up.  Window coordinates are made from the clip coordinates here, in
 * double, not snapped to the 1/256 grid the rasterizer uses.
 */
#include "context.h"
#include "raster.h"
#include "setup.h"

void fp_feedback(fp_context *ctx, fp_feedback_fn fn, void *user)
{
    OUTSIDE_BEGIN(ctx, "fp_feedback");   /* queued triangles drawn first */
    ctx->feedback_fn = fn;
    ctx->feedback_user = user;
    ctx->dirty |= FP_DIRTY_RASTER;
}

/* v in window coordinates (w > 0: clipped) with the colour of face. */
static void out_vertex(const fp_context *ctx, const fp_vertex *v, int face,
                       fp_feedback_vertex *o)
{
    double win[3];
    fp_geom_window_exact(ctx, v, win);
    o->window[0] = (float)win[0];
    o->window[1] = (float)win[1];
    o->window[2] = (float)win[2];
    o->window[3] = v->a[FP_VA_CLIP + 3];
    fp_geom_lit_color(ctx, v, face, o->color);
}

void fp_raster_feedback(fp_context *ctx, const fp_wvert *a, const fp_wvert *b,
                        const fp_wvert *c, const fp_vertex *provoking)
{
    fp_feedback_vertex v[3];
    int ccw, front, face;
    (void)provoking;
    if (!fp_setup_face(ctx, a, b, c, &ccw, &front, &ctx->stats)) return;   /* counted */
    face = !front && ctx->derived.two_side;
    out_vertex(ctx, a->v, face, &v[0]);
    out_vertex(ctx, b->v, face, &v[1]);
    out_vertex(ctx, c->v, face, &v[2]);
    ctx->feedback_fn(ctx->feedback_user, FP_TRIANGLES, 0, 3, v);
}

void fp_feedback_point(fp_context *ctx, const fp_vertex *v)
{
    fp_feedback_vertex o;
    out_vertex(ctx, v, 0, &o);
    ctx->feedback_fn(ctx->feedback_user, FP_POINTS, 0, 1, &o);
}

void fp_feedback_line(fp_context *ctx, const fp_vertex *a, const fp_vertex *b, int reset)
{
    fp_feedback_vertex o[2];
    out_vertex(ctx, a, 0, &o[0]);
    out_vertex(ctx, b, 0, &o[1]);
    ctx->feedback_fn(ctx->feedback_user, FP_LINES, reset, 2, o);
}
