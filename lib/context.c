/*
 * context.c - context creation, buffers, frame operations and the state
 * setters, the cycle model's switch among them.  Setters validate their
 * arguments with GL semantics, store the state and mark dirty bits;
 * nothing is derived here.  Errors are recorded by error.c.
 */
#include "context.h"
#include "pipeline.h"
#include "simd.h"
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

static const float ident[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };

static void default_material(fp_material *m)
{
    static const float a[4] = { 0.2f, 0.2f, 0.2f, 1.0f };
    static const float d[4] = { 0.8f, 0.8f, 0.8f, 1.0f };
    static const float z[4] = { 0.0f, 0.0f, 0.0f, 1.0f };
    memcpy(m->ambient, a, sizeof a);
    memcpy(m->diffuse, d, sizeof d);
    memcpy(m->specular, z, sizeof z);
    memcpy(m->emission, z, sizeof z);
    m->shininess = 0.0f;
}

static void default_light(fp_light *l, int i)
{
    static const float black[4] = { 0, 0, 0, 1 }, white[4] = { 1, 1, 1, 1 };
    static const float pos[4] = { 0, 0, 1, 0 };
    memset(l, 0, sizeof *l);
    memcpy(l->ambient, black, sizeof black);
    memcpy(l->diffuse, i == 0 ? white : black, sizeof white);
    memcpy(l->specular, i == 0 ? white : black, sizeof white);
    memcpy(l->position, pos, sizeof pos);
    l->spot_dir[2] = -1.0f;
    l->spot_cutoff = 180.0f;
    l->k0 = 1.0f;
}

fp_context *fp_context_create(void *color, int width, int height, int stride,
                              fp_enum *err)
{
    fp_context *ctx;
    const char *env;
    int i;
    if (err) *err = FP_NO_ERROR;
    if (width < 1 || height < 1 || width > FP_MAX_SIZE || height > FP_MAX_SIZE ||
        (color && stride < 4 * width)) {
        if (err) *err = FP_INVALID_VALUE;
        return NULL;
    }
    ctx = (fp_context *)calloc(1, sizeof *ctx);
    if (!ctx) { if (err) *err = FP_OUT_OF_MEMORY; return NULL; }
    ctx->width = width;
    ctx->height = height;
    if (color) {
        ctx->color = (uint8_t *)color;
        ctx->stride = stride;
    } else {
        ctx->stride = 4 * width;
        ctx->color = (uint8_t *)calloc((size_t)width * (size_t)height, 4);
        ctx->owns_color = 1;
    }
    ctx->depth = (uint32_t *)malloc((size_t)width * (size_t)height * sizeof(uint32_t));
    if (!ctx->color || !ctx->depth) {
        fp_context_destroy(ctx);
        if (err) *err = FP_OUT_OF_MEMORY;
        return NULL;
    }
    for (i = 0; i < width * height; i++) ctx->depth[i] = 0xffffffffu;
    ctx->fb.color = ctx->color;
    ctx->fb.stride = (size_t)ctx->stride;
    ctx->fb.depth = ctx->depth;
    ctx->fb.dstride = (size_t)width;

    ctx->vp_w = width; ctx->vp_h = height;
    ctx->depth_near = 0.0; ctx->depth_far = 1.0;
    ctx->clear_depth = 1.0;
    ctx->depth_func = ctx->fb.depth_func = FP_LESS;
    ctx->depth_mask = ctx->fb.depth_mask = 1;
    ctx->cull_mode = FP_BACK;
    ctx->front_face = FP_CCW;
    ctx->shade_model = FP_SMOOTH;
    ctx->poly_mode[0] = ctx->poly_mode[1] = FP_FILL;
    ctx->traversal = FP_TRAVERSAL_CWH;
    ctx->quadratic = FP_QUADRATIC_TAYLOR_CENTROID;
    ctx->specular_mode = FP_SPECULAR_POWER_TABLE;
    ctx->fast_min_area = FP_FAST_MIN_AREA;
    env = getenv("FASTPHONG_NO_FASTPATH");
    ctx->fast_paths = !(env && env[0] && strcmp(env, "0") != 0);
    ctx->simd = fp_simd_default();
    ctx->nthreads = fp_raster_default_threads();
    ctx->matrix_mode = FP_MODELVIEW;
    memcpy(ctx->modelview[0], ident, sizeof ident);
    memcpy(ctx->projection[0], ident, sizeof ident);
    for (i = 0; i < FP_MAX_LIGHTS; i++) default_light(&ctx->light[i], i);
    ctx->global_ambient[0] = ctx->global_ambient[1] = ctx->global_ambient[2] = 0.2f;
    ctx->global_ambient[3] = 1.0f;
    default_material(&ctx->material[0]);
    default_material(&ctx->material[1]);
    ctx->cm_face = FP_FRONT_AND_BACK;
    ctx->cm_mode = FP_AMBIENT_AND_DIFFUSE;
    ctx->cur_normal[2] = 1.0f;
    ctx->cur_color[0] = ctx->cur_color[1] = ctx->cur_color[2] = ctx->cur_color[3] = 1.0f;
    ctx->edge_flag = 1;
    ctx->line_width = 1;
    ctx->stipple_factor = 1;
    ctx->stipple_pattern = 0xffffu;
    ctx->point_size = 1;
    ctx->dirty = FP_DIRTY_ALL;
    fp_fragment_defaults(&ctx->frag);
    return ctx;
}

void fp_context_destroy(fp_context *ctx)
{
    if (!ctx) return;
    fp_raster_flush(ctx);   /* the colour buffer may be the caller's */
    fp_raster_destroy(ctx->raster);
    if (ctx->owns_color) free(ctx->color);
    free(ctx->depth);
    free(ctx->stencil);
    fp_pm_destroy(ctx->pm);
    free(ctx->frag.scratch);
    free(ctx);
}

uint8_t *fp_color_buffer(fp_context *ctx, int *width, int *height, int *stride)
{
    if (!ctx) return NULL;
    fp_raster_flush(ctx);
    if (width) *width = ctx->width;
    if (height) *height = ctx->height;
    if (stride) *stride = ctx->stride;
    return ctx->color;
}

const uint32_t *fp_depth_buffer(fp_context *ctx)
{
    if (!ctx) return NULL;
    fp_raster_flush(ctx);
    return ctx->depth;
}


/* ---- frame ------------------------------------------------------------------ */

void fp_viewport(fp_context *ctx, int x, int y, int width, int height)
{
    OUTSIDE_BEGIN(ctx, "fp_viewport");
    if (width < 0 || height < 0) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_viewport: negative size %dx%d",
                     width, height);
        return;
    }
    /* GL clamps to the implementation's limits silently. */
    if (width > FP_MAX_SIZE) width = FP_MAX_SIZE;
    if (height > FP_MAX_SIZE) height = FP_MAX_SIZE;
    if (x < -2 * FP_MAX_SIZE) x = -2 * FP_MAX_SIZE;
    if (x > 2 * FP_MAX_SIZE) x = 2 * FP_MAX_SIZE;
    if (y < -2 * FP_MAX_SIZE) y = -2 * FP_MAX_SIZE;
    if (y > 2 * FP_MAX_SIZE) y = 2 * FP_MAX_SIZE;
    ctx->vp_x = x; ctx->vp_y = y; ctx->vp_w = width; ctx->vp_h = height;
    ctx->dirty |= FP_DIRTY_RASTER;   /* derived.clip */
}

static double clampd01(double v)
{
    return v > 1.0 ? 1.0 : (v > 0.0 ? v : 0.0);   /* NaN -> 0 */
}

void fp_depth_range(fp_context *ctx, double znear, double zfar)
{
    OUTSIDE_BEGIN(ctx, "fp_depth_range");
    ctx->depth_near = clampd01(znear);
    ctx->depth_far = clampd01(zfar);
}

void fp_clear_color(fp_context *ctx, float r, float g, float b, float a)
{
    OUTSIDE_BEGIN(ctx, "fp_clear_color");
    ctx->clear_color[0] = (float)clampd01(r);
    ctx->clear_color[1] = (float)clampd01(g);
    ctx->clear_color[2] = (float)clampd01(b);
    ctx->clear_color[3] = (float)clampd01(a);
}

void fp_clear_depth(fp_context *ctx, double depth)
{
    OUTSIDE_BEGIN(ctx, "fp_clear_depth");
    ctx->clear_depth = clampd01(depth);
}

typedef struct clear_job {
    fp_context *ctx;
    unsigned mask;          /* the buffers, less those the writemasks close */
    uint8_t px[4];
    uint8_t keep[4];        /* colour channels the colour mask keeps (0xff), or 0 */
    int partial;            /* some channel kept */
    uint32_t d;
    uint8_t s, smask;       /* stencil clear value and writemask */
} clear_job;

/* n copies of the 4 bytes at v from dst on: memset when the bytes are
 * equal (black, white, depth 0 or 1), else the first 64 bytes stored and
 * then doubled with memcpy, so that the C library's block copy does the
 * rest (the same bytes as n 4-byte stores). */
static void fill4(void *dst, const uint8_t v[4], size_t n)
{
    uint8_t *p = (uint8_t *)dst;
    size_t done, total = 4 * n, i;
    if (n == 0) return;
    if (v[0] == v[1] && v[1] == v[2] && v[2] == v[3]) { memset(p, v[0], total); return; }
    for (i = 0; i < n && i < 16; i++) memcpy(p + 4 * i, v, 4);
    for (done = 4 * i; done < total; done *= 2)
        memcpy(p + done, p, done < total - done ? done : total - done);
}

/* Worker k of n clears the k-th contiguous band of rows. */
static void clear_rows(void *arg, int k, int n)
{
    const clear_job *j = (const clear_job *)arg;
    fp_context *ctx = j->ctx;
    int y0 = (int)((long)ctx->height * k / n), y1 = (int)((long)ctx->height * (k + 1) / n);
    int x, y, w = ctx->width;
    size_t i, n0 = (size_t)y0 * w, n1 = (size_t)y1 * w;
    uint8_t px[4], d[4];
    memcpy(px, j->px, 4);
    memcpy(d, &j->d, 4);
    if ((j->mask & FP_COLOR_BUFFER_BIT) && !j->partial) {
        if ((size_t)ctx->stride == 4 * (size_t)w)   /* rows back to back: the band at once */
            fill4(ctx->color + (size_t)y0 * ctx->stride, px, n1 - n0);
        else
            for (y = y0; y < y1; y++) fill4(ctx->color + (size_t)y * ctx->stride, px, (size_t)w);
        if (ctx->pm) fill4(ctx->pm->color + 4 * n0, px, n1 - n0);
    } else if (j->mask & FP_COLOR_BUFFER_BIT) {   /* the colour mask keeps some channels */
        for (y = y0; y < y1; y++) {
            uint8_t *row = ctx->color + (size_t)y * ctx->stride;
            for (x = 0; x < w; x++) fp_fb_write_kept(row + 4 * x, px, j->keep);
        }
        if (ctx->pm)
            for (i = n0; i < n1; i++) fp_fb_write_kept(ctx->pm->color + 4 * i, px, j->keep);
    }
    if ((j->mask & FP_STENCIL_BUFFER_BIT) && ctx->stencil) {
        uint8_t s = j->s, m = j->smask;
        if (m == 0xff) memset(ctx->stencil + n0, s, n1 - n0);
        else for (i = n0; i < n1; i++) ctx->stencil[i] = (uint8_t)((ctx->stencil[i] & ~m) | (s & m));
    }
    if (j->mask & FP_DEPTH_BUFFER_BIT) {
        fill4(ctx->depth + n0, d, n1 - n0);
        if (ctx->pm) fill4(ctx->pm->depth + n0, d, n1 - n0);
    }
}

/* The buffers of mask a clear writes, as GL 1.1 sec. 4.2.3: not depth
 * with the depth mask off, not colour with every channel masked; keep[k]
 * is 0xff for a colour channel the colour mask keeps, and *partial says
 * whether there is one.  (The stencil writemask goes bit by bit.) */
unsigned fp_clear_writable(const fp_context *ctx, unsigned mask, uint8_t keep[4], int *partial)
{
    int k, open = 0;
    if (!ctx->depth_mask) mask &= ~(unsigned)FP_DEPTH_BUFFER_BIT;
    for (k = 0; k < 4; k++) {
        keep[k] = ctx->frag.mask[k] ? 0 : 0xff;
        open += ctx->frag.mask[k] != 0;
    }
    if (open == 0) mask &= ~(unsigned)FP_COLOR_BUFFER_BIT;
    *partial = open > 0 && open < 4;
    return mask;
}

void fp_clear(fp_context *ctx, unsigned mask)
{
    clear_job j;
    OUTSIDE_BEGIN(ctx, "fp_clear");
    if (mask & ~(unsigned)(FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT | FP_STENCIL_BUFFER_BIT)) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_clear: unknown bits in mask 0x%x", mask);
        return;
    }
    if (ctx->enables & FP_EN_SCISSOR) { fp_scissor_clear(ctx, mask); return; }
    j.ctx = ctx;
    j.mask = fp_clear_writable(ctx, mask, j.keep, &j.partial);
    j.px[0] = fp_fb_unorm8(ctx->clear_color[0]);
    j.px[1] = fp_fb_unorm8(ctx->clear_color[1]);
    j.px[2] = fp_fb_unorm8(ctx->clear_color[2]);
    j.px[3] = fp_fb_unorm8(ctx->clear_color[3]);
    j.d = (uint32_t)(ctx->clear_depth * 4294967295.0);
    j.s = (uint8_t)ctx->frag.clear_stencil;
    j.smask = (uint8_t)ctx->frag.stencil_wmask;
    /* bands of rows on the pool when there is one (and the buffer is
     * worth it) */
    if ((size_t)ctx->width * ctx->height < 65536 || !fp_raster_parallel(ctx, clear_rows, &j))
        clear_rows(&j, 0, 1);
}

/* ---- enables and raster state --------------------------------------------- */

static int cap_bit(fp_enum cap, unsigned *bit, int *light)
{
    *light = -1;
    switch (cap) {
    case FP_LIGHTING:   *bit = FP_EN_LIGHTING; return 1;
    case FP_DEPTH_TEST: *bit = FP_EN_DEPTH_TEST; return 1;
    case FP_CULL_FACE:  *bit = FP_EN_CULL; return 1;
    case FP_NORMALIZE:  *bit = FP_EN_NORMALIZE; return 1;
    case FP_COLOR_MATERIAL: *bit = FP_EN_COLOR_MATERIAL; return 1;
    case FP_SCISSOR_TEST: *bit = FP_EN_SCISSOR; return 1;
    case FP_BLEND:        *bit = FP_EN_BLEND; return 1;
    case FP_ALPHA_TEST:   *bit = FP_EN_ALPHA_TEST; return 1;
    case FP_POLYGON_OFFSET_FILL: *bit = FP_EN_POLYGON_OFFSET_FILL; return 1;
    case FP_POLYGON_OFFSET_LINE: *bit = FP_EN_POLYGON_OFFSET_LINE; return 1;
    case FP_POLYGON_OFFSET_POINT: *bit = FP_EN_POLYGON_OFFSET_POINT; return 1;
    case FP_FOG:          *bit = FP_EN_FOG; return 1;
    case FP_STENCIL_TEST: *bit = FP_EN_STENCIL_TEST; return 1;
    case FP_COLOR_LOGIC_OP: *bit = FP_EN_COLOR_LOGIC_OP; return 1;
    case FP_POLYGON_STIPPLE: *bit = FP_EN_POLYGON_STIPPLE; return 1;
    case FP_LINE_STIPPLE: *bit = FP_EN_LINE_STIPPLE; return 1;
    default:
        if (cap >= FP_CLIP_PLANE0 && cap < FP_CLIP_PLANE0 + FP_MAX_CLIP_PLANES) {
            *bit = FP_EN_CLIP_PLANE0 << (cap - FP_CLIP_PLANE0); return 1;
        }
        if (cap >= FP_LIGHT0 && cap < FP_LIGHT0 + FP_MAX_LIGHTS) {
            *bit = 0; *light = (int)(cap - FP_LIGHT0); return 1;
        }
        return 0;
    }
}

static void set_cap(fp_context *ctx, fp_enum cap, int on, const char *name)
{
    unsigned bit;
    int light;
    OUTSIDE_BEGIN(ctx, name);
    if (!cap_bit(cap, &bit, &light)) {
        fp_set_error(ctx, FP_INVALID_ENUM, "%s: unknown capability 0x%04x", name, cap);
        return;
    }
    if (light >= 0) {
        ctx->light[light].enabled = on;
    } else if (on) {
        ctx->enables |= bit;
        if (bit == FP_EN_COLOR_MATERIAL) {   /* GL: takes effect at once */
            if (ctx->cm_face != FP_BACK) fp_material_track(&ctx->material[0], ctx->cm_mode, ctx->cur_color);
            if (ctx->cm_face != FP_FRONT) fp_material_track(&ctx->material[1], ctx->cm_mode, ctx->cur_color);
        }
    } else {
        ctx->enables &= ~bit;
    }
    ctx->dirty |= FP_DIRTY_LIGHT | FP_DIRTY_MATERIAL | FP_DIRTY_RASTER;
    if (bit & (FP_EN_BLEND | FP_EN_ALPHA_TEST | FP_EN_FOG | FP_EN_STENCIL_TEST |
               FP_EN_COLOR_LOGIC_OP | FP_EN_POLYGON_STIPPLE))
        fp_fragment_update(ctx);
}

void fp_enable(fp_context *ctx, fp_enum cap)  { set_cap(ctx, cap, 1, "fp_enable"); }
void fp_disable(fp_context *ctx, fp_enum cap) { set_cap(ctx, cap, 0, "fp_disable"); }

int fp_is_enabled(fp_context *ctx, fp_enum cap)
{
    unsigned bit;
    int light;
    if (!ctx) return 0;
    if (ctx->in_begin) {
        fp_set_error(ctx, FP_INVALID_OPERATION, "fp_is_enabled called between fp_begin and fp_end");
        return 0;
    }
    if (!cap_bit(cap, &bit, &light)) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_is_enabled: unknown capability 0x%04x", cap);
        return 0;
    }
    return light >= 0 ? ctx->light[light].enabled : (ctx->enables & bit) != 0;
}

void fp_depth_func(fp_context *ctx, fp_enum func)
{
    OUTSIDE_BEGIN(ctx, "fp_depth_func");
    if (func < FP_NEVER || func > FP_ALWAYS) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_depth_func: bad function 0x%04x", func);
        return;
    }
    ctx->depth_func = func;
    ctx->fb.depth_func = func;
    ctx->dirty |= FP_DIRTY_RASTER;
}

void fp_depth_mask(fp_context *ctx, int write)
{
    OUTSIDE_BEGIN(ctx, "fp_depth_mask");
    ctx->depth_mask = write != 0;
    ctx->fb.depth_mask = write != 0;
    ctx->dirty |= FP_DIRTY_RASTER;
}

void fp_cull_face(fp_context *ctx, fp_enum face)
{
    OUTSIDE_BEGIN(ctx, "fp_cull_face");
    if (face != FP_FRONT && face != FP_BACK && face != FP_FRONT_AND_BACK) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_cull_face: bad face 0x%04x", face);
        return;
    }
    ctx->cull_mode = face;
    ctx->dirty |= FP_DIRTY_RASTER;   /* derived.cull */
}

void fp_front_face(fp_context *ctx, fp_enum winding)
{
    OUTSIDE_BEGIN(ctx, "fp_front_face");
    if (winding != FP_CW && winding != FP_CCW) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_front_face: bad winding 0x%04x", winding);
        return;
    }
    ctx->front_face = winding;
    ctx->dirty |= FP_DIRTY_RASTER;   /* derived.cull, front_ccw */
}

void fp_shade_model(fp_context *ctx, fp_enum model)
{
    OUTSIDE_BEGIN(ctx, "fp_shade_model");
    if (model != FP_FLAT && model != FP_SMOOTH && model != FP_PHONG &&
        model != FP_FASTPHONG) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_shade_model: bad model 0x%04x", model);
        return;
    }
    ctx->shade_model = model;
    ctx->dirty |= FP_DIRTY_LIGHT | FP_DIRTY_RASTER;
}

void fp_traversal(fp_context *ctx, fp_enum traversal)
{
    OUTSIDE_BEGIN(ctx, "fp_traversal");
    if (traversal != FP_TRAVERSAL_CWH && traversal != FP_TRAVERSAL_BBOX &&
        traversal != FP_TRAVERSAL_PINEDA) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_traversal: bad traversal 0x%04x", traversal);
        return;
    }
    ctx->traversal = traversal;
    ctx->dirty |= FP_DIRTY_RASTER;
}

void fp_quadratic(fp_context *ctx, fp_enum construction)
{
    OUTSIDE_BEGIN(ctx, "fp_quadratic");
    if (construction != FP_QUADRATIC_TAYLOR_CENTROID &&
        construction != FP_QUADRATIC_TAYLOR_VERTEX &&
        construction != FP_QUADRATIC_FIT6) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_quadratic: bad construction 0x%04x",
                     construction);
        return;
    }
    ctx->quadratic = construction;
}

void fp_specular_mode(fp_context *ctx, fp_enum mode)
{
    OUTSIDE_BEGIN(ctx, "fp_specular_mode");
    if (mode != FP_SPECULAR_POWER_TABLE && mode != FP_SPECULAR_QUADRATIC) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_specular_mode: bad mode 0x%04x", mode);
        return;
    }
    ctx->specular_mode = mode;
}

void fp_tolerance(fp_context *ctx, float tolerance)
{
    OUTSIDE_BEGIN(ctx, "fp_tolerance");
    if (!(tolerance >= 0.0f) || !isfinite(tolerance)) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_tolerance: %g is not a finite value >= 0",
                     tolerance);
        return;
    }
    ctx->tolerance = tolerance;
}

void fp_fast_min_area(fp_context *ctx, float pixels)
{
    OUTSIDE_BEGIN(ctx, "fp_fast_min_area");
    if (!(pixels >= 0.0f) || !isfinite(pixels)) {
        fp_set_error(ctx, FP_INVALID_VALUE,
                     "fp_fast_min_area: %g is not a finite value >= 0", pixels);
        return;
    }
    ctx->fast_min_area = pixels;
}

void fp_set_fast_paths(fp_context *ctx, int enable)
{
    OUTSIDE_BEGIN(ctx, "fp_set_fast_paths");
    ctx->fast_paths = enable != 0;
    ctx->dirty |= FP_DIRTY_RASTER;
}

/* ---- statistics ---------------------------------------------------------------- */

void fp_get_stats(fp_context *ctx, fp_frame_stats *out)
{
    if (!ctx || !out) return;
    fp_raster_flush(ctx);
    *out = ctx->stats;
}

void fp_reset_stats(fp_context *ctx)
{
    if (!ctx) return;
    fp_raster_flush(ctx);
    memset(&ctx->stats, 0, sizeof ctx->stats);
}

void fp_set_triangle_stats_callback(fp_context *ctx, fp_triangle_stats_fn fn,
                                    void *user)
{
    if (!ctx) return;
    fp_raster_flush(ctx);   /* records of queued triangles go to the old one */
    ctx->tri_cb = fn;
    ctx->tri_user = user;
    ctx->dirty |= FP_DIRTY_RASTER;   /* one thread: records of one traversal each */
}

void fp_set_write_counter(fp_context *ctx, uint32_t *counts)
{
    if (!ctx) return;
    fp_raster_flush(ctx);
    ctx->fb.counter = counts;
}

void fp_threads(fp_context *ctx, int n)
{
    OUTSIDE_BEGIN(ctx, "fp_threads");
    if (n < 0 || n > FP_MAX_THREADS) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_threads: %d outside 0..%d", n, FP_MAX_THREADS);
        return;
    }
    ctx->nthreads = n == 0 ? fp_raster_cores() : n;
    ctx->dirty |= FP_DIRTY_RASTER;
}

int fp_get_threads(fp_context *ctx)
{
    return ctx ? ctx->nthreads : 0;
}

void fp_finish(fp_context *ctx)
{
    OUTSIDE_BEGIN(ctx, "fp_finish");   /* which draws the queue */
}

/* Scissor box (scissor.c) and polygon offset (offset.c). */
void fp_scissor(fp_context *ctx, int x, int y, int width, int height)
{
    OUTSIDE_BEGIN(ctx, "fp_scissor");
    if (width < 0 || height < 0) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_scissor: negative size %dx%d", width, height);
        return;
    }
    ctx->sc_x = x; ctx->sc_y = y; ctx->sc_w = width; ctx->sc_h = height;
    ctx->sc_set = 1;
    ctx->dirty |= FP_DIRTY_RASTER;   /* derived.clip */
}

void fp_polygon_offset(fp_context *ctx, float factor, float units)
{
    OUTSIDE_BEGIN(ctx, "fp_polygon_offset");
    if (!isfinite(factor) || !isfinite(units)) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_polygon_offset: non-finite argument");
        return;
    }
    ctx->offset_factor = factor;
    ctx->offset_units = units;
}

/* ---- the cycle model (pipeline.c): on, off, its buffers ------------------------ */

void fp_pipeline_model(fp_context *ctx, const fp_pipeline_config *cfg)
{
    OUTSIDE_BEGIN(ctx, "fp_pipeline_model");
    ctx->dirty |= FP_DIRTY_RASTER;   /* the model draws on the calling thread */
    fp_pm_destroy(ctx->pm);
    ctx->pm = NULL;
    if (!cfg) return;
    if (cfg->bc_cycles > 1000 || cfg->fp_cycles > 1000 || cfg->fb_cycles > 1000 ||
        cfg->vmove_cycles > 1000 || cfg->hmove_cycles > 1000 || cfg->row_cycles > 1000 ||
        cfg->triangle_cycles > 1000000) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_pipeline_model: cycle count out of range");
        return;
    }
    ctx->pm = fp_pm_create(ctx->width, ctx->height, cfg);
    if (ctx->pm) ctx->pm->fs = &ctx->stats;
    if (!ctx->pm)
        fp_set_error(ctx, FP_OUT_OF_MEMORY, "fp_pipeline_model: no memory for its buffers");
}

const uint8_t *fp_pipeline_color(fp_context *ctx)
{
    return ctx && ctx->pm ? ctx->pm->color : NULL;
}

const uint32_t *fp_pipeline_depth(fp_context *ctx)
{
    return ctx && ctx->pm ? ctx->pm->depth : NULL;
}
