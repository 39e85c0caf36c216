/*
 * scissor.c - the scissor test (GL 1.1 sec. 4.1.2).  A rectangle test is
 * a clamp of every primitive's pixel box (setup.c, lines.c) and of the
 * cleared area: the span functions never see it, and scissored pixels are
 * never visited.  fp_context_create leaves the box at (0, 0, width,
 * height); the test is off until FP_SCISSOR_TEST is enabled.  The
 * setter, fp_scissor, is with the others in context.c.
 */
#include "context.h"
#include "pipeline.h"
#include <string.h>

/* [x0, x1) x [y0, y1) half-open here, as setup.c holds its box. */
void fp_scissor_clamp(const fp_context *ctx, int *x0, int *y0, int *x1, int *y1)
{
    long sx0, sy0, sx1, sy1;
    if (!ctx->sc_set) return;   /* the initial box is the whole buffer */
    sx0 = ctx->sc_x; sy0 = ctx->sc_y;
    sx1 = (long)ctx->sc_x + ctx->sc_w; sy1 = (long)ctx->sc_y + ctx->sc_h;
    if (*x0 < sx0) *x0 = (int)sx0;
    if (*y0 < sy0) *y0 = (int)sy0;
    if (*x1 > sx1) *x1 = (int)(sx1 > *x0 ? sx1 : *x0);
    if (*y1 > sy1) *y1 = (int)(sy1 > *y0 ? sy1 : *y0);
}

void fp_scissor_clear(fp_context *ctx, unsigned mask)
{
    int x0 = 0, y0 = 0, x1 = ctx->width, y1 = ctx->height, x, y, partial;
    uint8_t px[4], keep[4];
    uint32_t d = (uint32_t)(ctx->clear_depth * 4294967295.0);
    mask = fp_clear_writable(ctx, mask, keep, &partial);
    fp_scissor_clamp(ctx, &x0, &y0, &x1, &y1);
    px[0] = fp_fb_unorm8(ctx->clear_color[0]);
    px[1] = fp_fb_unorm8(ctx->clear_color[1]);
    px[2] = fp_fb_unorm8(ctx->clear_color[2]);
    px[3] = fp_fb_unorm8(ctx->clear_color[3]);
    for (y = y0; y < y1; y++)
        for (x = x0; x < x1; x++) {
            size_t i = (size_t)y * (size_t)ctx->width + (size_t)x;
            if (mask & FP_COLOR_BUFFER_BIT) {
                fp_fb_write_kept(ctx->color + (size_t)y * (size_t)ctx->stride + 4 * (size_t)x,
                                 px, keep);
                if (ctx->pm) fp_fb_write_kept(ctx->pm->color + 4 * i, px, keep);
            }
            if ((mask & FP_STENCIL_BUFFER_BIT) && ctx->stencil) {
                uint8_t m = (uint8_t)ctx->frag.stencil_wmask;
                ctx->stencil[i] = (uint8_t)((ctx->stencil[i] & ~m) |
                                            ((uint8_t)ctx->frag.clear_stencil & m));
            }
            if (mask & FP_DEPTH_BUFFER_BIT) {
                ctx->depth[i] = d;
                if (ctx->pm) ctx->pm->depth[i] = d;
            }
        }
}
