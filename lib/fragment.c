/*
 * fragment.c - the frame-buffer accessor's per-fragment operations beyond
 * the depth test (GL 1.1 sec. 4.1): alpha test, blending (the GL 1.1
 * factors, GL_FUNC_ADD) and the colour mask.
 *
 * Used only while one of them is on (fp_fragment_update sets fb.frag), so
 * the fast paths stay as they are.  The span of a triangle is then drawn
 * by the generic span function of the table into the buffers as usual,
 * and this stage rewrites the pixels it wrote: the destination colour and
 * depth of the span are saved first, and every pixel the span wrote (the
 * accessor's write counter, on a scratch array) is
 *   - restored (colour and depth) when the alpha test fails,
 *   - else blended: C = Cs*S + Cd*D per channel in float, Cs the written
 *     8-bit colour, Cd the saved one, clamped and rounded as fp_fb_unorm8,
 *   - and masked: channels off in the colour mask keep Cd.
 * Points and lines (lines.c) pass their fragments through fp_fragment_pixel.
 * The arithmetic is per pixel and independent of the traversal.
 * Numerics: the source is the 8-bit colour (llvmpipe also blends 8-bit
 * values); results may differ from Mesa by 1/255 where its fixed-point
 * blend rounds differently.
 */
#include "context.h"
#include "setup.h"
#include <stdlib.h>
#include <string.h>

static int valid_factor(fp_enum f, int dst)
{
    switch (f) {
    case FP_FACTOR_ZERO: case FP_FACTOR_ONE: case FP_SRC_ALPHA: case FP_ONE_MINUS_SRC_ALPHA:
    case FP_DST_ALPHA: case FP_ONE_MINUS_DST_ALPHA:
        return 1;
    case FP_SRC_COLOR: case FP_ONE_MINUS_SRC_COLOR: return dst;
    case FP_DST_COLOR: case FP_ONE_MINUS_DST_COLOR: case FP_SRC_ALPHA_SATURATE: return !dst;
    default: return 0;
    }
}

void fp_blend_func(fp_context *ctx, fp_enum sfactor, fp_enum dfactor)
{
    OUTSIDE_BEGIN(ctx, "fp_blend_func");
    if (!valid_factor(sfactor, 0) || !valid_factor(dfactor, 1)) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_blend_func: bad factors 0x%04x, 0x%04x",
                     sfactor, dfactor);
        return;
    }
    ctx->frag.sfactor = sfactor;
    ctx->frag.dfactor = dfactor;
}

void fp_alpha_func(fp_context *ctx, fp_enum func, float ref)
{
    OUTSIDE_BEGIN(ctx, "fp_alpha_func");
    if (func < FP_NEVER || func > FP_ALWAYS) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_alpha_func: bad function 0x%04x", func);
        return;
    }
    ctx->frag.alpha_func = func;
    ctx->frag.alpha_ref = ref > 1.0f ? 1.0f : (ref > 0.0f ? ref : 0.0f);
}

void fp_color_mask(fp_context *ctx, int r, int g, int b, int a)
{
    OUTSIDE_BEGIN(ctx, "fp_color_mask");
    ctx->frag.mask[0] = r != 0; ctx->frag.mask[1] = g != 0;
    ctx->frag.mask[2] = b != 0; ctx->frag.mask[3] = a != 0;
    fp_fragment_update(ctx);
}

void fp_fragment_defaults(fp_fragment *f)
{
    memset(f, 0, sizeof *f);
    f->sfactor = FP_FACTOR_ONE;
    f->dfactor = FP_FACTOR_ZERO;
    f->alpha_func = FP_ALWAYS;
    f->mask[0] = f->mask[1] = f->mask[2] = f->mask[3] = 1;
}

void fp_fragment_update(fp_context *ctx)
{
    fp_fragment *f = &ctx->frag;
    f->blend = (ctx->enables & FP_EN_BLEND) != 0;
    f->alpha = (ctx->enables & FP_EN_ALPHA_TEST) != 0;
    f->masked = !(f->mask[0] && f->mask[1] && f->mask[2] && f->mask[3]);
    ctx->fb.frag = (f->blend || f->alpha || f->masked) ? f : NULL;
    ctx->dirty |= FP_DIRTY_RASTER;   /* validate picks the span and the entry */
    if (ctx->fb.frag && (!f->scratch || f->scratch_n != (size_t)ctx->width * ctx->height)) {
        free(f->scratch);
        f->scratch_n = (size_t)ctx->width * ctx->height;
        f->scratch = (uint32_t *)calloc(f->scratch_n, sizeof(uint32_t));
        if (!f->scratch) {
            f->scratch_n = 0;
            ctx->fb.frag = NULL;
            fp_set_error(ctx, FP_OUT_OF_MEMORY, "per-fragment operations: scratch buffer");
        }
    }
}

static float factor(fp_enum f, const float s[4], const float d[4], int k)
{
    switch (f) {
    case FP_FACTOR_ZERO: return 0.0f;
    case FP_FACTOR_ONE: return 1.0f;
    case FP_SRC_COLOR: return s[k];
    case FP_ONE_MINUS_SRC_COLOR: return 1.0f - s[k];
    case FP_DST_COLOR: return d[k];
    case FP_ONE_MINUS_DST_COLOR: return 1.0f - d[k];
    case FP_SRC_ALPHA: return s[3];
    case FP_ONE_MINUS_SRC_ALPHA: return 1.0f - s[3];
    case FP_DST_ALPHA: return d[3];
    case FP_ONE_MINUS_DST_ALPHA: return 1.0f - d[3];
    default: /* SRC_ALPHA_SATURATE */
        if (k == 3) return 1.0f;
        return s[3] < 1.0f - d[3] ? s[3] : 1.0f - d[3];
    }
}

/* Combine a written colour px (8-bit) with the saved destination dst.
 * Returns 0 when the alpha test rejects the fragment. */
static int combine(const fp_fragment *f, uint8_t px[4], const uint8_t dst[4])
{
    float s[4], d[4];
    int k;
    for (k = 0; k < 4; k++) { s[k] = px[k] / 255.0f; d[k] = dst[k] / 255.0f; }
    if (f->alpha) {
        /* the reference in the buffer's precision, as an 8-bit target does */
        uint8_t ref = fp_fb_unorm8(f->alpha_ref);
        if (!fp_fb_depth_pass(f->alpha_func, px[3], ref)) return 0;
    }
    if (f->blend)
        for (k = 0; k < 4; k++)
            px[k] = fp_fb_unorm8(s[k] * factor(f->sfactor, s, d, k) +
                                 d[k] * factor(f->dfactor, s, d, k));
    for (k = 0; k < 4; k++)
        if (!f->mask[k]) px[k] = dst[k];
    return 1;
}

int fp_fragment_pixel(const fp_fragment *f, uint8_t *px, const float c[4])
{
    uint8_t dst[4], src[4];
    memcpy(dst, px, 4);
    src[0] = fp_fb_unorm8(c[0]); src[1] = fp_fb_unorm8(c[1]);
    src[2] = fp_fb_unorm8(c[2]); src[3] = fp_fb_unorm8(c[3]);
    if (!combine(f, src, dst)) return 0;
    memcpy(px, src, 4);
    return 1;
}

#define FP_FRAG_SPAN_MAX 256   /* spans are done in pieces of this many */

/* Advance a span's registers by n pixels (exact integer steps: linear
 * registers by n increments, quadratics by n forward differences). */
static void advance(const fp_tri *t, fp_span *s, int n)
{
    fp_reg m = (fp_reg)n, tri = (fp_reg)((int64_t)n * (n - 1) / 2);
    int k;
    s->x += n * s->dir;
    s->z += m * s->dz;
    for (k = 0; k < t->nlin; k++) s->lin[k] += m * s->dlin[k];
    for (k = 0; k < t->nquad; k++) {
        s->qf[k] += m * s->qd[k] + tri * s->qdd[k];
        s->qd[k] += m * s->qdd[k];
    }
}

void fp_fragment_span(const fp_fb *fb, fp_tri *t, fp_span *s)
{
    const fp_span_fn inner = fp_choose_span(FP_SK_FLAT, 0, FP_DM_GENERIC, 0, 0)->fn;
    const fp_fragment *f = fb->frag;
    fp_fb tmp;
    fp_span cur;
    int done = 0;
    if (!f) { inner(fb, t, s); return; }
    tmp = *fb;
    tmp.counter = f->scratch;
    cur = *s;
    while (done < s->n) {
        uint8_t col[FP_FRAG_SPAN_MAX][4];
        uint32_t dep[FP_FRAG_SPAN_MAX];
        int n = s->n - done > FP_FRAG_SPAN_MAX ? FP_FRAG_SPAN_MAX : s->n - done, i;
        size_t row = (size_t)cur.y * fb->dstride;
        uint32_t rejected = 0;
        fp_span piece = cur;
        for (i = 0; i < n; i++) {
            size_t x = (size_t)(cur.x + i * cur.dir);
            memcpy(col[i], fb->color + (size_t)cur.y * fb->stride + 4 * x, 4);
            dep[i] = fb->depth[row + x];
        }
        piece.n = n;
        inner(&tmp, t, &piece);
        for (i = 0; i < n; i++) {
            size_t x = (size_t)(cur.x + i * cur.dir);
            uint8_t *px = fb->color + (size_t)cur.y * fb->stride + 4 * x;
            if (!f->scratch[row + x]) continue;
            f->scratch[row + x] = 0;
            if (!combine(f, px, col[i])) {
                memcpy(px, col[i], 4);
                fb->depth[row + x] = dep[i];
                rejected++;
                continue;
            }
            if (fb->counter) fb->counter[row + x]++;
        }
        t->st.written -= rejected;
        advance(t, &cur, n);
        done += n;
    }
}
