/*
 * fragment.c - the frame-buffer accessor's per-fragment operations beyond
 * the depth test (GL 1.1 sec. 4.1): alpha test, blending (the GL 1.1
 * factors, GL_FUNC_ADD) and the colour mask; and fog (sec. 3.9), which GL
 * applies to the fragment's colour just before them.
 *
 * Used only while one of them is on (fp_fragment_update sets fb.frag), so
 * the fast paths stay as they are.  The span of a triangle is then drawn
 * by the generic span function of the table into the buffers as usual,
 * and this stage rewrites the pixels it wrote: the destination colour and
 * depth of the span are saved first, and every pixel the span wrote (the
 * accessor's write counter, on a scratch array) is
 *   - restored (colour and depth) when the polygon stipple's bit at the
 *     pixel is 0 (fp_polygon_stipple: the fragment is not produced; in
 *     the stencil path below too, before any test),
 *   - restored (colour and depth) when the alpha test fails,
 *   - fogged: Cs = f*Cs + (1-f)*Cfog for R, G, B in float, f from the
 *     fog coordinate at the pixel (below),
 *   - else blended: C = Cs*S + Cd*D per channel in float, Cs the written
 *     8-bit colour, Cd the saved one, clamped and rounded as fp_fb_unorm8,
 *   - and masked: channels off in the colour mask keep Cd.
 * Points and lines (lines.c) and the rectangles of fp_draw_fragments (the
 * GL layer's bitmaps and pixel rectangles) pass their fragments one at a
 * time through fp_fragment_write (the end of this file): stencil, depth
 * test, then fp_fragment_pixel.
 * Stencil (GL 1.1 sec. 4.1.4): while the test is on, the generic span is
 * run with the depth test ALWAYS and depth writes on, so every covered
 * pixel is written and holds the fragment's colour and depth; then per
 * pixel in GL's order: fog and alpha test (failing: restored, stencil
 * untouched), stencil test (failing: restored, op fail), the depth test
 * against the saved depth (failing: restored, op zfail), else op zpass,
 * the saved depth put back unless the depth test is on with writes on,
 * and blending and the colour mask.  Stencil values are bytes; the ops'
 * results go through the writemask.  (With fog and blending both on, the
 * stencilled path blends the fogged colour rounded to 8 bits, the other
 * path the float one: at most 1/255 apart.)  Points and lines take
 * fp_fragment_pixel_stencil, in the same order.
 * The arithmetic is per pixel and independent of the traversal.
 * Fog coordinate: c = |z_eye| per vertex (Mesa's default,
 * GL_EYE_PLANE_ABSOLUTE_NV), interpolated as the function unit does its
 * colours: fp_fragment_setup appends the planes of c*q and, unless the
 * triangle has one already, of q (q = (1/w)/max(1/w), funit.c) to the
 * triangle's linear registers, so the span function steps them with the
 * others (FP_LFRAC fixed point, interp.h), and the pixel's c is
 * (c*q)/q.  The fog factor follows Mesa's (prog_statevars.c):
 *   LINEAR f = c * (-1/(end-start)) + end/(end-start),
 *   EXP    f = 2^-(c * density/ln 2),  EXP2 f = 2^-((c * density/sqrt(ln 2))^2),
 * clamped to [0,1], in float.
 * Numerics: the source is the 8-bit colour (llvmpipe also blends 8-bit
 * values); results may differ from Mesa by 1/255 where its fixed-point
 * blend rounds differently, and by 1/255 where fog of the already rounded
 * 8-bit colour rounds differently from fog of the float colour.
 */
#include "context.h"
#include "setup.h"
#include <math.h>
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

void fp_logic_op(fp_context *ctx, fp_enum op)
{
    OUTSIDE_BEGIN(ctx, "fp_logic_op");
    if (op < FP_LOGIC_CLEAR || op > FP_LOGIC_SET) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_logic_op: bad operation 0x%04x", op);
        return;
    }
    ctx->frag.logic_op = op;
}

void fp_polygon_stipple(fp_context *ctx, const uint8_t mask[128])
{
    OUTSIDE_BEGIN(ctx, "fp_polygon_stipple");
    if (!mask) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_polygon_stipple: NULL mask");
        return;
    }
    memcpy(ctx->frag.stipple, mask, sizeof ctx->frag.stipple);
}

/* The polygon stipple's bit at window pixel (x, y) (fastphong.h). */
static int stipple_bit(const fp_fragment *f, int x, int y)
{
    return (f->stipple[4 * (y & 31) + ((x & 31) >> 3)] >> (7 - (x & 7))) & 1;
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

static int valid_stencil_op(fp_enum op)
{
    return op == FP_KEEP || op == FP_FACTOR_ZERO || op == FP_REPLACE || op == FP_INCR ||
           op == FP_DECR || op == FP_INVERT;
}

void fp_stencil_func(fp_context *ctx, fp_enum func, int ref, unsigned mask)
{
    OUTSIDE_BEGIN(ctx, "fp_stencil_func");
    if (func < FP_NEVER || func > FP_ALWAYS) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_stencil_func: bad function 0x%04x", func);
        return;
    }
    ctx->frag.stencil_func = func;
    ctx->frag.stencil_ref = ref;
    ctx->frag.stencil_vmask = mask;
}

void fp_stencil_op(fp_context *ctx, fp_enum fail, fp_enum zfail, fp_enum zpass)
{
    OUTSIDE_BEGIN(ctx, "fp_stencil_op");
    if (!valid_stencil_op(fail) || !valid_stencil_op(zfail) || !valid_stencil_op(zpass)) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_stencil_op: bad operations 0x%04x, 0x%04x, 0x%04x",
                     fail, zfail, zpass);
        return;
    }
    ctx->frag.stencil_op[0] = fail;
    ctx->frag.stencil_op[1] = zfail;
    ctx->frag.stencil_op[2] = zpass;
}

void fp_stencil_mask(fp_context *ctx, unsigned mask)
{
    OUTSIDE_BEGIN(ctx, "fp_stencil_mask");
    ctx->frag.stencil_wmask = mask;
}

void fp_clear_stencil(fp_context *ctx, int s)
{
    OUTSIDE_BEGIN(ctx, "fp_clear_stencil");
    ctx->frag.clear_stencil = s;
}

void fp_stencil_buffer(fp_context *ctx, int bits)
{
    OUTSIDE_BEGIN(ctx, "fp_stencil_buffer");
    if (bits != 0 && bits != 8) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_stencil_buffer: %d bits (0 or 8)", bits);
        return;
    }
    if (bits && !ctx->stencil) {
        ctx->stencil = (uint8_t *)calloc((size_t)ctx->width * ctx->height, 1);
        if (!ctx->stencil) {
            fp_set_error(ctx, FP_OUT_OF_MEMORY, "fp_stencil_buffer: %dx%d", ctx->width, ctx->height);
            return;
        }
    } else if (!bits) {
        free(ctx->stencil);
        ctx->stencil = NULL;
    }
    ctx->fb.stencil = ctx->stencil;
    fp_fragment_update(ctx);
}

int fp_stencil_bits(fp_context *ctx)
{
    return ctx && ctx->stencil ? 8 : 0;
}

const uint8_t *fp_stencil_data(fp_context *ctx)
{
    if (!ctx) return NULL;
    fp_raster_flush(ctx);
    return ctx->stencil;
}

/* Mesa's fog parameters (STATE_FOG_PARAMS_OPTIMIZED). */
static void fog_derive(fp_fragment *f)
{
    f->fog_k[0] = f->fog_end == f->fog_start ? 1.0f : -1.0f / (f->fog_end - f->fog_start);
    f->fog_k[1] = f->fog_end * -f->fog_k[0];
    f->fog_k[2] = (float)(f->fog_density * 1.44269504088896340736);   /* log2(e) */
    f->fog_k[3] = (float)(f->fog_density * 1.20112240878645137);      /* 1/sqrt(ln 2) */
}

void fp_fogfv(fp_context *ctx, fp_enum pname, const float *params)
{
    fp_fragment *f;
    int k, n;
    OUTSIDE_BEGIN(ctx, "fp_fogfv");
    f = &ctx->frag;
    n = pname == FP_FOG_COLOR ? 4 : 1;
    if (pname != FP_FOG_COLOR && pname != FP_FOG_MODE && pname != FP_FOG_DENSITY &&
        pname != FP_FOG_START && pname != FP_FOG_END) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_fogfv: unknown parameter 0x%04x", pname);
        return;
    }
    if (!params) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_fogfv: NULL parameters");
        return;
    }
    for (k = 0; k < n; k++)
        if (!isfinite(params[k])) {
            fp_set_error(ctx, FP_INVALID_VALUE, "fp_fogfv: non-finite value");
            return;
        }
    switch (pname) {
    case FP_FOG_MODE: {
        /* compared as floats: converting a value outside fp_enum's range
         * first would be undefined */
        const float v = params[0];
        const fp_enum m = v == (float)FP_LINEAR ? FP_LINEAR :
                          v == (float)FP_EXP ? FP_EXP : v == (float)FP_EXP2 ? FP_EXP2 : 0;
        if (!m) {
            fp_set_error(ctx, FP_INVALID_ENUM, "fp_fogfv: bad fog mode %g", params[0]);
            return;
        }
        f->fog_mode = m;
        break;
    }
    case FP_FOG_DENSITY:
        if (params[0] < 0.0f) {
            fp_set_error(ctx, FP_INVALID_VALUE, "fp_fogfv: negative density %g", params[0]);
            return;
        }
        f->fog_density = params[0];
        break;
    case FP_FOG_START: f->fog_start = params[0]; break;
    case FP_FOG_END: f->fog_end = params[0]; break;
    default:
        for (k = 0; k < 4; k++)
            f->fog_color[k] = params[k] > 1.0f ? 1.0f : (params[k] > 0.0f ? params[k] : 0.0f);
        break;
    }
    fog_derive(f);
}

void fp_fogf(fp_context *ctx, fp_enum pname, float param)
{
    if (ctx && pname == FP_FOG_COLOR) {
        OUTSIDE_BEGIN(ctx, "fp_fogf");
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_fogf: FP_FOG_COLOR needs fp_fogfv");
        return;
    }
    fp_fogfv(ctx, pname, &param);
}

void fp_get_fogfv(fp_context *ctx, fp_enum pname, float *params)
{
    const fp_fragment *f;
    if (!ctx) return;
    f = &ctx->frag;
    if (!params) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_get_fogfv: NULL parameters");
        return;
    }
    switch (pname) {
    case FP_FOG_MODE: params[0] = (float)f->fog_mode; break;
    case FP_FOG_DENSITY: params[0] = f->fog_density; break;
    case FP_FOG_START: params[0] = f->fog_start; break;
    case FP_FOG_END: params[0] = f->fog_end; break;
    case FP_FOG_COLOR: memcpy(params, f->fog_color, sizeof f->fog_color); break;
    default:
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_get_fogfv: unknown parameter 0x%04x", pname);
        break;
    }
}

void fp_fragment_defaults(fp_fragment *f)
{
    memset(f, 0, sizeof *f);
    f->sfactor = FP_FACTOR_ONE;
    f->dfactor = FP_FACTOR_ZERO;
    f->logic_op = FP_LOGIC_COPY;
    memset(f->stipple, 0xff, sizeof f->stipple);
    f->alpha_func = FP_ALWAYS;
    f->stencil_func = FP_ALWAYS;
    f->stencil_op[0] = f->stencil_op[1] = f->stencil_op[2] = FP_KEEP;
    f->stencil_vmask = f->stencil_wmask = ~0u;
    f->mask[0] = f->mask[1] = f->mask[2] = f->mask[3] = 1;
    f->fog_mode = FP_EXP;
    f->fog_density = 1.0f;
    f->fog_end = 1.0f;
    fog_derive(f);
}

void fp_fragment_update(fp_context *ctx)
{
    fp_fragment *f = &ctx->frag;
    f->logic = (ctx->enables & FP_EN_COLOR_LOGIC_OP) != 0;
    f->blend = (ctx->enables & FP_EN_BLEND) != 0 && !f->logic;   /* GL 1.1 sec. 4.1.7 */
    f->alpha = (ctx->enables & FP_EN_ALPHA_TEST) != 0;
    f->masked = !(f->mask[0] && f->mask[1] && f->mask[2] && f->mask[3]);
    f->fog = (ctx->enables & FP_EN_FOG) != 0;
    f->stencil = (ctx->enables & FP_EN_STENCIL_TEST) && ctx->stencil;
    f->stippled = (ctx->enables & FP_EN_POLYGON_STIPPLE) != 0;
    ctx->fb.frag = (f->blend || f->logic || f->alpha || f->masked || f->fog || f->stencil ||
                    f->stippled) ? f : NULL;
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

/* Fog factor of fog coordinate c (Mesa's formulas, header). */
static float fog_factor(const fp_fragment *f, float c)
{
    float v, t;
    switch (f->fog_mode) {
    case FP_LINEAR: v = c * f->fog_k[0] + f->fog_k[1]; break;
    case FP_EXP: v = exp2f(-(c * f->fog_k[2])); break;
    default: t = c * f->fog_k[3]; v = exp2f(-(t * t)); break;
    }
    return v > 1.0f ? 1.0f : (v > 0.0f ? v : 0.0f);
}

/* Fog a written colour px (8-bit) with fog coordinate fogc when fog is
 * on, then the alpha test: returns 0 when it rejects the fragment. */
static int pre_stencil(const fp_fragment *f, uint8_t px[4], float fogc)
{
    int k;
    if (f->fog) {
        float ff = fog_factor(f, fogc);
        for (k = 0; k < 3; k++)
            px[k] = fp_fb_unorm8(ff * (px[k] / 255.0f) + (1.0f - ff) * f->fog_color[k]);
    }
    if (f->alpha) {
        /* the reference in the buffer's precision, as an 8-bit target does */
        uint8_t ref = fp_fb_unorm8(f->alpha_ref);
        if (!fp_fb_depth_pass(f->alpha_func, px[3], ref)) return 0;
    }
    return 1;
}

/* The logic operation of channel bytes s and d. */
static uint8_t logic(fp_enum op, unsigned s, unsigned d)
{
    unsigned v;
    switch (op) {
    case FP_LOGIC_CLEAR:         v = 0; break;
    case FP_LOGIC_AND:           v = s & d; break;
    case FP_LOGIC_AND_REVERSE:   v = s & ~d; break;
    case FP_LOGIC_AND_INVERTED:  v = ~s & d; break;
    case FP_LOGIC_NOOP:          v = d; break;
    case FP_LOGIC_XOR:           v = s ^ d; break;
    case FP_LOGIC_OR:            v = s | d; break;
    case FP_LOGIC_NOR:           v = ~(s | d); break;
    case FP_LOGIC_EQUIV:         v = ~(s ^ d); break;
    case FP_LOGIC_INVERT:        v = ~d; break;
    case FP_LOGIC_OR_REVERSE:    v = s | ~d; break;
    case FP_LOGIC_COPY_INVERTED: v = ~s; break;
    case FP_LOGIC_OR_INVERTED:   v = ~s | d; break;
    case FP_LOGIC_NAND:          v = ~(s & d); break;
    case FP_LOGIC_SET:           v = 0xff; break;
    default:                     v = s; break;   /* FP_LOGIC_COPY */
    }
    return (uint8_t)v;
}

/* Blend px with the saved destination dst (or the logic op), then the
 * colour mask. */
static void post_stencil(const fp_fragment *f, uint8_t px[4], const uint8_t dst[4])
{
    float s[4], d[4];
    int k;
    if (f->logic)
        for (k = 0; k < 4; k++) px[k] = logic(f->logic_op, px[k], dst[k]);
    if (f->blend) {
        for (k = 0; k < 4; k++) { s[k] = px[k] / 255.0f; d[k] = dst[k] / 255.0f; }
        for (k = 0; k < 4; k++)
            px[k] = fp_fb_unorm8(s[k] * factor(f->sfactor, s, d, k) +
                                 d[k] * factor(f->dfactor, s, d, k));
    }
    for (k = 0; k < 4; k++)
        if (!f->mask[k]) px[k] = dst[k];
}

/* Combine a written colour px (8-bit) with the saved destination dst,
 * fogging it first with fog coordinate fogc when fog is on.
 * Returns 0 when the alpha test rejects the fragment. */
static int combine(const fp_fragment *f, uint8_t px[4], const uint8_t dst[4], float fogc)
{
    float s[4], d[4];
    int k;
    for (k = 0; k < 4; k++) { s[k] = px[k] / 255.0f; d[k] = dst[k] / 255.0f; }
    if (f->fog) {
        float ff = fog_factor(f, fogc);
        for (k = 0; k < 3; k++) {
            s[k] = ff * s[k] + (1.0f - ff) * f->fog_color[k];
            px[k] = fp_fb_unorm8(s[k]);
        }
    }
    if (f->alpha) {
        /* the reference in the buffer's precision, as an 8-bit target does */
        uint8_t ref = fp_fb_unorm8(f->alpha_ref);
        if (!fp_fb_depth_pass(f->alpha_func, px[3], ref)) return 0;
    }
    if (f->logic)
        for (k = 0; k < 4; k++) px[k] = logic(f->logic_op, px[k], dst[k]);
    if (f->blend)
        for (k = 0; k < 4; k++)
            px[k] = fp_fb_unorm8(s[k] * factor(f->sfactor, s, d, k) +
                                 d[k] * factor(f->dfactor, s, d, k));
    for (k = 0; k < 4; k++)
        if (!f->mask[k]) px[k] = dst[k];
    return 1;
}

static unsigned stencil_ref(const fp_fragment *f)
{
    return f->stencil_ref < 0 ? 0u : f->stencil_ref > 255 ? 255u : (unsigned)f->stencil_ref;
}

static int stencil_pass(const fp_fragment *f, uint8_t s)
{
    return fp_fb_depth_pass(f->stencil_func, stencil_ref(f) & f->stencil_vmask,
                            s & f->stencil_vmask);
}

/* Stencil operation k (0 fail, 1 zfail, 2 zpass) on the value at sp. */
static void stencil_apply(const fp_fragment *f, uint8_t *sp, int k)
{
    unsigned s = *sp, v;
    switch (f->stencil_op[k]) {
    case FP_KEEP: return;
    case FP_REPLACE: v = stencil_ref(f); break;
    case FP_INCR: v = s < 255 ? s + 1 : 255; break;
    case FP_DECR: v = s ? s - 1 : 0; break;
    case FP_INVERT: v = ~s; break;
    default: v = 0; break;   /* FP_FACTOR_ZERO */
    }
    *sp = (uint8_t)((s & ~f->stencil_wmask) | (v & f->stencil_wmask));
}

int fp_fragment_pixel_stencil(const fp_fb *fb, size_t idx, uint8_t *px, const float c[4],
                              float fogc, uint32_t d, int depth_on)
{
    const fp_fragment *f = fb->frag;
    uint8_t src[4];
    src[0] = fp_fb_unorm8(c[0]); src[1] = fp_fb_unorm8(c[1]);
    src[2] = fp_fb_unorm8(c[2]); src[3] = fp_fb_unorm8(c[3]);
    if (!pre_stencil(f, src, fogc)) return 0;
    if (!stencil_pass(f, fb->stencil[idx])) { stencil_apply(f, fb->stencil + idx, 0); return 3; }
    if (depth_on && !fp_fb_depth_pass(fb->depth_func, d, fb->depth[idx])) {
        stencil_apply(f, fb->stencil + idx, 1);
        return 2;
    }
    stencil_apply(f, fb->stencil + idx, 2);
    post_stencil(f, src, px);
    memcpy(px, src, 4);
    return 1;
}

int fp_fragment_pixel(const fp_fragment *f, uint8_t *px, const float c[4], float fogc)
{
    uint8_t dst[4], src[4];
    memcpy(dst, px, 4);
    src[0] = fp_fb_unorm8(c[0]); src[1] = fp_fb_unorm8(c[1]);
    src[2] = fp_fb_unorm8(c[2]); src[3] = fp_fb_unorm8(c[3]);
    if (!combine(f, src, dst, fogc)) return 0;
    memcpy(px, src, 4);
    return 1;
}

#define FP_FRAG_SPAN_MAX 256   /* spans are done in pieces of this many */

/* The fog registers of a triangle (fp_fragment_setup's layout): c*q is
 * appended, then q unless the function unit has one (lin_q). */
static void fog_regs(const fp_tri *t, int *kc, int *kq)
{
    int own_q = t->sh.persp && t->sh.lin_q < 0;
    *kc = t->nlin - 1 - own_q;
    *kq = !t->sh.persp ? -1 : own_q ? t->nlin - 1 : t->sh.lin_q;
}

void fp_fragment_setup(const fp_context *ctx, fp_tri *t, const fp_wvert *w[3])
{
    double q[3], qmax = w[0]->invw, c[3];
    int k;
    if (!ctx->frag.fog || t->nlin + 2 > FP_MAX_LIN) return;   /* cannot happen: below */
    if (w[1]->invw > qmax) qmax = w[1]->invw;
    if (w[2]->invw > qmax) qmax = w[2]->invw;
    for (k = 0; k < 3; k++) {
        q[k] = t->sh.persp ? w[k]->invw / qmax : 1.0;
        c[k] = fabs((double)w[k]->v->a[FP_VA_EYE + 2]);
    }
    /* at most 11 registers before (exact Phong: normal, eye position,
     * colour and q; then only c*q is added), 5 otherwise */
    t->lin[t->nlin++] = fp_setup_plane(t, c[0] * q[0], c[1] * q[1], c[2] * q[2], FP_LFRAC);
    if (t->sh.persp && t->sh.lin_q < 0)
        t->lin[t->nlin++] = fp_setup_plane(t, q[0], q[1], q[2], FP_LFRAC);
}

/* Fog coordinate at pixel i of the span piece p (registers at its start). */
static float fog_coord(const fp_span *p, int kc, int kq, int i)
{
    fp_reg a = p->lin[kc] + (fp_reg)i * p->dlin[kc];
    if (kq >= 0) {
        fp_reg b = p->lin[kq] + (fp_reg)i * p->dlin[kq];
        return (float)(int64_t)a / (float)(int64_t)b;
    }
    return (float)(int64_t)a * (1.0f / 4294967296.0f);   /* 2^-FP_LFRAC */
}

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

/* The destination colour and depth of the next n pixels of span s. */
static void save_piece(const fp_fb *fb, const fp_span *s, int n,
                       uint8_t col[][4], uint32_t *dep)
{
    size_t row = (size_t)s->y * fb->dstride;
    int i;
    for (i = 0; i < n; i++) {
        size_t x = (size_t)(s->x + i * s->dir);
        memcpy(col[i], fb->color + (size_t)s->y * fb->stride + 4 * x, 4);
        dep[i] = fb->depth[row + x];
    }
}

/* fp_fragment_span with the stencil test on (header). */
static void stencil_span(const fp_fb *fb, fp_tri *t, fp_span *s, fp_span_fn inner)
{
    const fp_fragment *f = fb->frag;
    const int dm = t->sh.dm;
    fp_fb tmp;
    fp_span cur;
    int done = 0, kc = 0, kq = -1;
    if (f->fog) fog_regs(t, &kc, &kq);
    tmp = *fb;
    tmp.counter = f->scratch;
    tmp.depth_func = FP_ALWAYS;
    tmp.depth_mask = 1;
    cur = *s;
    while (done < s->n) {
        uint8_t col[FP_FRAG_SPAN_MAX][4];
        uint32_t dep[FP_FRAG_SPAN_MAX];
        int n = s->n - done > FP_FRAG_SPAN_MAX ? FP_FRAG_SPAN_MAX : s->n - done, i;
        size_t row = (size_t)cur.y * fb->dstride;
        uint32_t dropped = 0, zfailed = 0, afailed = 0, sfailed = 0, pfailed = 0;
        fp_span piece = cur;
        save_piece(fb, &cur, n, col, dep);
        piece.n = n;
        t->sh.dm = FP_DM_GENERIC;   /* every covered pixel written */
        inner(&tmp, t, &piece);
        t->sh.dm = dm;
        for (i = 0; i < n; i++) {
            size_t x = (size_t)(cur.x + i * cur.dir);
            uint8_t *px = fb->color + (size_t)cur.y * fb->stride + 4 * x;
            uint8_t *sp = fb->stencil + row + x;
            if (!f->scratch[row + x]) continue;
            f->scratch[row + x] = 0;
            if (f->stippled && !stipple_bit(f, (int)x, cur.y)) {
                pfailed++;   /* no fragment: stencil untouched */
            } else if (!pre_stencil(f, px, f->fog ? fog_coord(&cur, kc, kq, i) : 0.0f)) {
                afailed++;   /* alpha test: dropped, stencil untouched */
            } else if (!stencil_pass(f, *sp)) {
                stencil_apply(f, sp, 0);
                sfailed++;
            } else if (dm != FP_DM_OFF &&
                       !fp_fb_depth_pass(fb->depth_func, fb->depth[row + x], dep[i])) {
                stencil_apply(f, sp, 1);
                zfailed++;
            } else {
                stencil_apply(f, sp, 2);
                if (dm == FP_DM_OFF || !fb->depth_mask) fb->depth[row + x] = dep[i];
                post_stencil(f, px, col[i]);
                if (fb->counter) fb->counter[row + x]++;
                continue;
            }
            memcpy(px, col[i], 4);
            fb->depth[row + x] = dep[i];
            dropped++;
        }
        t->st.written -= dropped;
        t->st.depth_rejected += zfailed;
        t->st.alpha_rejected += afailed;
        t->st.stencil_rejected += sfailed;
        t->st.stipple_rejected += pfailed;
        advance(t, &cur, n);
        done += n;
    }
}

void fp_fragment_span(const fp_fb *fb, fp_tri *t, fp_span *s)
{
    const fp_span_fn inner = fp_choose_span(FP_SK_FLAT, 0, FP_DM_GENERIC, 0, 0)->fn;
    const fp_fragment *f = fb->frag;
    fp_fb tmp;
    fp_span cur;
    int done = 0, kc = 0, kq = -1;
    if (!f) { inner(fb, t, s); return; }
    if (f->stencil && fb->stencil) { stencil_span(fb, t, s, inner); return; }
    if (f->fog) fog_regs(t, &kc, &kq);
    tmp = *fb;
    tmp.counter = f->scratch;
    cur = *s;
    while (done < s->n) {
        uint8_t col[FP_FRAG_SPAN_MAX][4];
        uint32_t dep[FP_FRAG_SPAN_MAX];
        int n = s->n - done > FP_FRAG_SPAN_MAX ? FP_FRAG_SPAN_MAX : s->n - done, i;
        size_t row = (size_t)cur.y * fb->dstride;
        uint32_t rejected = 0, pfailed = 0;
        fp_span piece = cur;
        save_piece(fb, &cur, n, col, dep);
        piece.n = n;
        inner(&tmp, t, &piece);
        for (i = 0; i < n; i++) {
            size_t x = (size_t)(cur.x + i * cur.dir);
            uint8_t *px = fb->color + (size_t)cur.y * fb->stride + 4 * x;
            if (!f->scratch[row + x]) continue;
            f->scratch[row + x] = 0;
            if (f->stippled && !stipple_bit(f, (int)x, cur.y)) {
                memcpy(px, col[i], 4);
                fb->depth[row + x] = dep[i];
                pfailed++;
                continue;
            }
            if (!combine(f, px, col[i], f->fog ? fog_coord(&cur, kc, kq, i) : 0.0f)) {
                memcpy(px, col[i], 4);
                fb->depth[row + x] = dep[i];
                rejected++;
                continue;
            }
            if (fb->counter) fb->counter[row + x]++;
        }
        t->st.written -= rejected + pfailed;
        t->st.alpha_rejected += rejected;
        t->st.stipple_rejected += pfailed;
        advance(t, &cur, n);
        done += n;
    }
}

/* One fragment through the accessor (context.h): stencil, depth test, fog,
 * alpha test, blending, colour mask, colour and depth write. */
void fp_fragment_write(fp_context *ctx, int x, int y, double z, const float c[4], float fogc)
{
    fp_fb *fb = &ctx->fb;
    uint32_t *zb = fb->depth + (size_t)y * fb->dstride + (size_t)x;
    double zc;
    uint32_t d;
    if (!(z == z)) return;   /* no depth: a clipped vertex at w = 0 (a point or line of a polygon) */
    zc = z < 0.0 ? 0.0 : (z > 1.0 ? 1.0 : z);
    d = (uint32_t)(zc * 4294967295.0);
    ctx->stats.covered++;
    if (fb->frag && fb->frag->stencil) {   /* stencil before depth (fragment.c) */
        size_t idx = (size_t)y * fb->dstride + (size_t)x;
        int r = fp_fragment_pixel_stencil(fb, idx, fb->color + (size_t)y * fb->stride + 4 * (size_t)x,
                                          c, fogc, d, (ctx->enables & FP_EN_DEPTH_TEST) != 0);
        if (r == 2) ctx->stats.depth_rejected++;
        if (r == 0) ctx->stats.alpha_rejected++;
        if (r == 3) ctx->stats.stencil_rejected++;
        if (r != 1) return;
    } else if ((ctx->enables & FP_EN_DEPTH_TEST) && !fp_fb_depth_pass(fb->depth_func, d, *zb)) {
        ctx->stats.depth_rejected++;
        return;
    }
    if (fb->frag && fb->frag->stencil) {
        /* written above */
    } else if (fb->frag) {
        if (!fp_fragment_pixel(fb->frag, fb->color + (size_t)y * fb->stride + 4 * (size_t)x, c, fogc)) {
            ctx->stats.alpha_rejected++;   /* alpha test: no colour, no depth */
            return;
        }
    } else {
        fp_fb_write(fb->color + (size_t)y * fb->stride + 4 * (size_t)x, c[0], c[1], c[2], c[3]);
    }
    if ((ctx->enables & FP_EN_DEPTH_TEST) && fb->depth_mask) *zb = d;
    if (fb->counter) fb->counter[(size_t)y * fb->dstride + (size_t)x]++;
    ctx->stats.pixels_written++;
}

/* fastphong.h: a rectangle of fragments at window pixels. */
static float clamp01(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;   /* NaN: 0 */
}

void fp_draw_fragments(fp_context *ctx, const fp_fragment_rect *r)
{
    long x0, y0, x1, y1, i, j;
    float col[4];
    int k;
    OUTSIDE_BEGIN(ctx, "fp_draw_fragments");
    if (!r) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_draw_fragments: NULL rectangle");
        return;
    }
    if (r->width < 0 || r->height < 0 || r->width > FP_MAX_SIZE || r->height > FP_MAX_SIZE) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_draw_fragments: size %dx%d outside 0..%d",
                     r->width, r->height, FP_MAX_SIZE);
        return;
    }
    /* the pixels of the buffer and the scissor box the rectangle covers,
     * in long: x + width may exceed INT_MAX */
    {
        int bx0 = 0, by0 = 0, bx1 = ctx->width, by1 = ctx->height;
        if (ctx->enables & FP_EN_SCISSOR) fp_scissor_clamp(ctx, &bx0, &by0, &bx1, &by1);
        x0 = (long)r->x > bx0 ? (long)r->x : bx0;
        y0 = (long)r->y > by0 ? (long)r->y : by0;
        x1 = (long)r->x + r->width < bx1 ? (long)r->x + r->width : bx1;
        y1 = (long)r->y + r->height < by1 ? (long)r->y + r->height : by1;
    }
    if (x0 >= x1 || y0 >= y1) return;
    fp_validate(ctx);
    for (k = 0; k < 4; k++) col[k] = clamp01(r->color[k]);
    for (j = y0 - r->y; j < y1 - r->y; j++)
        for (i = x0 - r->x; i < x1 - r->x; i++) {
            size_t idx = (size_t)j * (size_t)r->width + (size_t)i;
            const float *c = col;
            float px[4];
            double z = r->depth ? (double)r->depth[idx] : r->z;
            if (r->coverage && !r->coverage[idx]) continue;
            if (r->rgba) {
                for (k = 0; k < 4; k++) px[k] = clamp01(r->rgba[4 * idx + (size_t)k]);
                c = px;
            }
            if (!(z > 0.0)) z = 0.0;   /* NaN: 0 */
            fp_fragment_write(ctx, (int)(r->x + i), (int)(r->y + j), z, c, r->fog);
        }
}
