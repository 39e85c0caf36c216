/*
 * resize.c - fp_resize: give a context new colour and depth buffers of
 * another size (an OSMesa context bound to an image of a different size
 * keeps its GL state).  Only for contexts that own their colour buffer.
 */
#include "context.h"
#include <stdlib.h>

void fp_resize(fp_context *ctx, int width, int height)
{
    uint8_t *color;
    uint32_t *depth;
    uint8_t *stencil;
    size_t i, n;
    OUTSIDE_BEGIN(ctx, "fp_resize");
    if (width < 1 || height < 1 || width > FP_MAX_SIZE || height > FP_MAX_SIZE) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_resize: size %dx%d outside 1..%d",
                     width, height, FP_MAX_SIZE);
        return;
    }
    if (!ctx->owns_color) {
        fp_set_error(ctx, FP_INVALID_OPERATION, "fp_resize: the colour buffer belongs to the caller");
        return;
    }
    if (ctx->pm) {
        fp_set_error(ctx, FP_INVALID_OPERATION, "fp_resize: turn the pipeline model off first");
        return;
    }
    if (ctx->fb.counter) {
        /* the caller's array holds width*height counts of the old size */
        fp_set_error(ctx, FP_INVALID_OPERATION, "fp_resize: remove the write counter first");
        return;
    }
    if (width == ctx->width && height == ctx->height) return;
    n = (size_t)width * (size_t)height;
    color = (uint8_t *)calloc(n, 4);
    depth = (uint32_t *)malloc(n * sizeof(uint32_t));
    stencil = ctx->stencil ? (uint8_t *)calloc(n, 1) : NULL;
    if (!color || !depth || (ctx->stencil && !stencil)) {
        free(color);
        free(depth);
        free(stencil);
        fp_set_error(ctx, FP_OUT_OF_MEMORY, "fp_resize: %dx%d", width, height);
        return;
    }
    for (i = 0; i < n; i++) depth[i] = 0xffffffffu;
    free(ctx->color);
    free(ctx->depth);
    free(ctx->stencil);
    ctx->stencil = stencil;
    ctx->fb.stencil = stencil;
    ctx->color = color;
    ctx->depth = depth;
    ctx->width = width;
    ctx->height = height;
    ctx->dirty |= FP_DIRTY_RASTER;   /* derived.clip */
    ctx->stride = 4 * width;
    ctx->fb.color = color;
    ctx->fb.stride = (size_t)ctx->stride;
    ctx->fb.depth = depth;
    ctx->fb.dstride = (size_t)width;
    fp_fragment_update(ctx);   /* its scratch follows the size */
}
