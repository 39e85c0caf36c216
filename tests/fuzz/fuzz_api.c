/*
 * fuzz_api.c - libFuzzer harness for the public API of libfastphong.
 *
 * The input is decoded as a command stream (encoding: fuzz_ops.h) and each
 * command becomes one or a few public calls with operands read from the
 * stream.  Besides the sanitizers, the harness checks:
 *
 *  - a caller-owned colour buffer is surrounded by canaries and has padding
 *    at the end of each row (stride > 4*width): neither may ever change;
 *  - per-triangle statistics: covered == written + the depth, alpha and
 *    stencil rejections,
 *    visited_outside <= visited, a non-empty triangle's bbox lies in the
 *    buffer, indices increase;
 *  - frame statistics: the same sum;
 *  - the write counter: the sum of its counts equals the pixels written
 *    while it was installed;
 *  - invalid fp_context_create arguments return NULL with FP_INVALID_VALUE;
 *  - fp_get_error_message / fp_error_string return NUL-terminated strings;
 *  - with fast paths forced off, fp_current_span_name() is "generic";
 *  - around drawing: depth unchanged with depth test or mask off, colour
 *    unchanged when nothing can pass or the colour mask is all off; depth
 *    values stay clear values or inside the depth ranges in use;
 *  - fp_resize never resizes a caller's buffer or one a write counter
 *    covers;
 *  - differential mode (header flag bit 0): all traversals, the generic
 *    span function and the scalar spans (SIMD level forced to scalar) give
 *    identical results (see fuzz_ops.h).
 * A failed check prints a message and calls abort().
 *
 * Work is capped per input: FZ_MAX_COMMANDS commands, FZ_MAX_DRAW_VERTICES
 * per fp_draw_elements, FZ_MAX_VERTICES vertices in all, and a budget of
 * covered pixels (the library's own counter).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fastphong.h"
#include "fuzz_ops.h"

#define FZ_MAX_COMMANDS      256
#define FZ_MAX_DRAW_VERTICES 64
#define FZ_MAX_DRAW_COUNT    96
#define FZ_MAX_VERTICES      1024
#define FZ_MAX_COVERED       400000u
#define FZ_CANARY            64
#define FZ_FILL              0xA5

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int fz_trace = -1;   /* FUZZ_TRACE set: print every command and triangle */

static const char *const op_names[OP_COUNT] = {
    "create", "clear", "clear_color", "clear_depth", "viewport", "depth_range",
    "enable", "disable", "is_enabled", "depth_func", "depth_mask", "cull_face",
    "front_face", "shade_model", "traversal", "quadratic", "matrix_mode",
    "push_matrix", "pop_matrix", "load_identity", "load_matrix", "mult_matrix",
    "translate", "rotate", "scale", "frustum", "ortho", "perspective",
    "get_matrix", "begin", "end", "vertex3", "vertex4", "vertex3fv", "normal3",
    "normal3fv", "color3", "color4", "color4fv", "draw_elements", "lightfv",
    "lightf", "light_modelfv", "light_modeli", "materialfv", "materialf",
    "color_material", "get_stats", "reset_stats", "tri_callback",
    "write_counter", "fast_paths", "get_error", "span_name", "buffers",
    "null_ctx", "quick_tri", "specular_mode", "tolerance", "polygon_mode",
    "polygon_offset", "line_width", "point_size", "edge_flag", "draw_edges",
    "clip_plane", "scissor", "color_mask", "blend_func", "alpha_func", "fog",
    "enable2", "disable2", "resize", "threads", "simd", "pipeline", "finish",
    "stencil", "logic_op", "polygon_stipple", "line_stipple", "raster_pos",
    "draw_fragments", "fast_min_area"
};

/* ---- failures ------------------------------------------------------------ */

static void fz_fail(const char *what, unsigned long long a, unsigned long long b)
{
    fprintf(stderr, "fuzz_api: check failed: %s (%llu, %llu)\n", what, a, b);
    abort();
}

#define FZ_CHECK(cond, what, a, b)                                            \
    do {                                                                      \
        if (!(cond)) fz_fail(what, (unsigned long long)(a),                   \
                             (unsigned long long)(b));                        \
    } while (0)

/* ---- the byte reader ------------------------------------------------------ */

typedef struct fz_reader {
    const uint8_t *p;
    size_t n, i;
    int eof;
} fz_reader;

static uint8_t rd_u8(fz_reader *r)
{
    if (r->i >= r->n) { r->eof = 1; return 0; }
    return r->p[r->i++];
}

static uint32_t rd_u32(fz_reader *r)
{
    uint32_t v = 0;
    int k;
    for (k = 0; k < 4; k++) v |= (uint32_t)rd_u8(r) << (8 * k);
    return v;
}

static uint64_t rd_u64(fz_reader *r)
{
    uint64_t lo = rd_u32(r);
    return lo | (uint64_t)rd_u32(r) << 32;
}

static float rd_float_sel(fz_reader *r, uint8_t s)
{
    if (s < 64) return fz_nice_float[s];
    if (s < 128) return (float)((int)s - 96) / 8.0f;
    if (s < 192) {
        unsigned lo = rd_u8(r), hi = rd_u8(r);
        int v = (int)(lo | hi << 8);
        if (v >= 32768) v -= 65536;
        return (float)v / 1024.0f;
    }
    {
        uint32_t bits = rd_u32(r);
        float f;
        memcpy(&f, &bits, sizeof f);
        return f;
    }
}

static float rd_float(fz_reader *r) { return rd_float_sel(r, rd_u8(r)); }

static double rd_double(fz_reader *r)
{
    uint8_t s = rd_u8(r);
    if (s == 0xFF) {
        uint64_t bits = rd_u64(r);
        double d;
        memcpy(&d, &bits, sizeof d);
        return d;
    }
    return (double)rd_float_sel(r, s);
}

static int rd_int(fz_reader *r)
{
    uint8_t s = rd_u8(r);
    if (s < 128) return (int)s - 32;
    if (s < 240) return fz_nice_int[(s - 128) % FZ_NICE_INT_N];
    return (int)(int32_t)rd_u32(r);
}

static fp_enum rd_enum_tab(fz_reader *r, const fp_enum *tab, int n)
{
    uint8_t b = rd_u8(r);
    if (b == 255) return (fp_enum)rd_u32(r);
    return tab[b % n];
}
#define rd_enum(r, tab) rd_enum_tab((r), (tab), FZ_N(tab))

/* ---- hashing (differential mode) ----------------------------------------- */

static void hash_bytes(uint64_t *h, const void *p, size_t n)
{
    const uint8_t *b = (const uint8_t *)p;
    uint64_t x = *h;
    size_t i;
    for (i = 0; i < n; i++) { x ^= b[i]; x *= 0x100000001b3ull; }
    *h = x;
}

static void hash_u64(uint64_t *h, uint64_t v) { hash_bytes(h, &v, sizeof v); }

static void hash_str(uint64_t *h, const char *s) { hash_bytes(h, s, strlen(s) + 1); }

/* ---- harness state ------------------------------------------------------- */

typedef struct fz_variant {
    fp_enum traversal;     /* 0: as the stream says; else forced */
    int no_fast;           /* fast paths forced off */
    int scalar;            /* SIMD level forced to FP_SIMD_SCALAR */
} fz_variant;

typedef struct fz_state {
    fz_reader r;
    fz_variant var;
    fp_context *ctx;
    int w, h, stride;
    uint8_t *alloc;        /* caller-owned colour buffer incl. canaries, or NULL */
    uint8_t *color;        /* what the context should report */
    uint32_t *counts;      /* write counter array, or NULL */
    uint64_t wc_acc, wc_base;
    int cb_on;
    int fb_on;                   /* OP_FEEDBACK's sink installed */
    uint64_t fb_calls;
    int cb_have_last;
    uint64_t cb_last;
    uint64_t covered_acc;  /* covered pixels over resets and contexts */
    int vertices;          /* vertices submitted, all contexts */
    int in_begin;          /* the harness's view: begin succeeded, no end yet */
    int lines_mode;        /* the last primitive mode read is points or lines:
                            * culling does not apply to them (GL) */
    uint64_t hash;
    /* Mirror of the state the oracles need.  Every setter involved fails
     * only between begin and end (or on an invalid enum), so it is exact. */
    int m_depth_test, m_depth_mask, m_cull;
    int m_scissor;                  /* scissor test on: clears are partial */
    int m_offset;                   /* a polygon offset was enabled: depth
                                     * may leave the depth range (GL clamps
                                     * it to [0,1] only) */
    int m_cmask_zero;               /* colour mask all off */
    fp_enum m_depth_func, m_cull_mode;
    double m_near, m_far, m_clear_depth;
    double m_zlo, m_zhi;            /* depth ranges used since the last clear */
    uint32_t m_zexact[8];           /* clear values that may be in the buffer */
    int m_nzexact;                  /* > 8: too many, range check off */
    uint32_t *m_depth_before;       /* depth copy around a draw */
    uint8_t *m_color_before;        /* colour copy around a draw */
} fz_state;

static void check_depth_range(const fz_state *s);

static int is_valid_traversal(fp_enum t)
{
    return t == FP_TRAVERSAL_CWH || t == FP_TRAVERSAL_BBOX || t == FP_TRAVERSAL_PINEDA;
}

/* every GL 1.x primitive mode, FP_POINTS (0) to FP_POLYGON (9) */
static int prim_valid(fp_enum m) { return m <= FP_POLYGON; }

static void check_canary(const fz_state *s)
{
    int y, k;
    if (!s->alloc) return;
    for (k = 0; k < FZ_CANARY; k++) {
        FZ_CHECK(s->alloc[k] == FZ_FILL, "canary before colour buffer overwritten", k, s->alloc[k]);
        FZ_CHECK(s->alloc[FZ_CANARY + (size_t)s->stride * s->h + k] == FZ_FILL,
                 "canary after colour buffer overwritten", k, 0);
    }
    for (y = 0; y < s->h; y++) {
        const uint8_t *row = s->color + (size_t)y * s->stride;
        for (k = 4 * s->w; k < s->stride; k++)
            FZ_CHECK(row[k] == FZ_FILL, "row padding of colour buffer overwritten", y, k);
    }
}

static void get_stats(fz_state *s, fp_frame_stats *st)
{
    memset(st, 0, sizeof *st);
    fp_get_stats(s->ctx, st);
    FZ_CHECK(st->covered == st->pixels_written + st->depth_rejected + st->alpha_rejected +
                            st->stencil_rejected + st->stipple_rejected,
             "frame stats: covered != written + depth, alpha, stencil and stipple rejected",
             st->covered, st->pixels_written + st->depth_rejected + st->alpha_rejected +
                              st->stencil_rejected + st->stipple_rejected);
}

static void hash_stats(fz_state *s, const fp_frame_stats *st)
{
    /* everything but 'visited', which depends on the traversal (a copy of
     * the whole struct, so fields added later are compared too) */
    fp_frame_stats c;
    memcpy(&c, st, sizeof c);
    c.visited = 0;
    c.cycles = c.cycles_unpipelined = 0;
    hash_bytes(&s->hash, &c, sizeof c);
}

/* Sum of the write counter equals the pixels written since it was set. */
static void check_counter(fz_state *s)
{
    fp_frame_stats st;
    uint64_t sum = 0;
    size_t i, n;
    if (!s->counts) return;
    get_stats(s, &st);
    n = (size_t)s->w * s->h;
    for (i = 0; i < n; i++) sum += s->counts[i];
    FZ_CHECK(sum == s->wc_acc + st.pixels_written - s->wc_base,
             "write counter sum != pixels written", sum,
             s->wc_acc + st.pixels_written - s->wc_base);
    hash_bytes(&s->hash, s->counts, n * sizeof *s->counts);
}

/* Snapshot of everything observable, for differential mode. */
static void snapshot(fz_state *s)
{
    fp_frame_stats st;
    const uint32_t *depth;
    int y;
    if (!s->ctx) return;
    get_stats(s, &st);
    hash_stats(s, &st);
    for (y = 0; y < s->h; y++)
        hash_bytes(&s->hash, s->color + (size_t)y * s->stride, 4 * (size_t)s->w);
    depth = fp_depth_buffer(s->ctx);
    FZ_CHECK(depth != NULL, "fp_depth_buffer returned NULL", 0, 0);
    check_depth_range(s);
    hash_bytes(&s->hash, depth, (size_t)s->w * s->h * sizeof *depth);
    if (fp_stencil_data(s->ctx))
        hash_bytes(&s->hash, fp_stencil_data(s->ctx), (size_t)s->w * s->h);
    check_counter(s);
}

/* fp_feedback's sink: each primitive well formed (kind and count, a
 * clipped vertex's w > 0, a reset flag of 0 or 1). */
static void fb_cb(void *user, fp_enum kind, int reset, int n, const fp_feedback_vertex *v)
{
    fz_state *s = (fz_state *)user;
    int k;
    FZ_CHECK(s && s->ctx, "feedback sink with a bad user pointer", 0, 0);
    FZ_CHECK(s->fb_on, "feedback sink called while uninstalled", 0, 0);
    FZ_CHECK(v != NULL, "feedback sink with NULL vertices", 0, 0);
    FZ_CHECK((kind == FP_POINTS && n == 1) || (kind == FP_LINES && n == 2) ||
             (kind == FP_TRIANGLES && n == 3), "feedback: bad kind or count", kind, (uint64_t)n);
    FZ_CHECK(reset == 0 || (reset == 1 && kind == FP_LINES), "feedback: bad reset flag",
             (uint64_t)reset, kind);
    for (k = 0; k < n && v; k++)
        FZ_CHECK(v[k].window[3] > 0.0f, "feedback: a vertex with w <= 0", (uint64_t)k, 0);
    s->fb_calls++;
}

static void tri_cb(void *user, const fp_triangle_stats *t)
{
    fz_state *s = (fz_state *)user;
    fp_frame_stats st;
    FZ_CHECK(s && s->ctx, "triangle callback with a bad user pointer", 0, 0);
    FZ_CHECK(s->cb_on, "triangle callback while uninstalled", 0, 0);
    FZ_CHECK(t != NULL, "triangle callback with NULL record", 0, 0);
    FZ_CHECK(t->covered == t->written + t->depth_rejected + t->alpha_rejected +
                           t->stencil_rejected + t->stipple_rejected,
             "triangle stats: covered != written + depth, alpha, stencil and stipple rejected",
             t->covered, (uint64_t)t->written + t->depth_rejected + t->alpha_rejected +
                             t->stencil_rejected + t->stipple_rejected);
    FZ_CHECK(t->visited_outside <= t->visited, "triangle stats: visited_outside > visited",
             t->visited_outside, t->visited);
    if (t->covered) {
        FZ_CHECK(t->bbox[0] >= 0 && t->bbox[1] >= 0 && t->bbox[2] < s->w &&
                 t->bbox[3] < s->h && t->bbox[0] <= t->bbox[2] && t->bbox[1] <= t->bbox[3],
                 "triangle stats: bbox of a covered triangle outside the buffer",
                 ((uint64_t)(uint32_t)t->bbox[0] << 32) | (uint32_t)t->bbox[1],
                 ((uint64_t)(uint32_t)t->bbox[2] << 32) | (uint32_t)t->bbox[3]);
        FZ_CHECK((uint64_t)t->covered <= (uint64_t)(t->bbox[2] - t->bbox[0] + 1) *
                                         (uint64_t)(t->bbox[3] - t->bbox[1] + 1),
                 "triangle stats: covered exceeds bbox area", t->covered, 0);
    }
    if (s->cb_have_last)
        FZ_CHECK(t->triangle > s->cb_last, "triangle stats: index not increasing",
                 t->triangle, s->cb_last);
    s->cb_have_last = 1;
    s->cb_last = t->triangle;
    memset(&st, 0, sizeof st);
    fp_get_stats(s->ctx, &st);
    FZ_CHECK(t->triangle < st.triangles_rasterized,
             "triangle stats: index >= triangles_rasterized", t->triangle,
             st.triangles_rasterized);
    if (fz_trace)
        fprintf(stderr, "    triangle %llu: covered %u written %u rejected %u visited %u "
                "bbox %d %d %d %d\n", (unsigned long long)t->triangle, t->covered,
                t->written, t->depth_rejected, t->visited, t->bbox[0], t->bbox[1],
                t->bbox[2], t->bbox[3]);
    {
        /* all but the traversal-dependent counts */
        fp_triangle_stats c;
        memcpy(&c, t, sizeof c);
        c.visited = c.visited_outside = c.rows = c.vertical_moves = 0;
        c.horizontal_moves = c.ref_outside = 0;
        c.cycles = c.cycles_unpipelined = c.cycles_overlapped = 0;
        hash_bytes(&s->hash, &c, sizeof c);
    }
}

/* ---- the state mirror and its oracles ----------------------------------------- */

static double clamp01d(double v) { return v > 1.0 ? 1.0 : (v > 0.0 ? v : 0.0); }

static void mirror_reset(fz_state *s)
{
    s->m_depth_test = 0; s->m_depth_mask = 1; s->m_cull = 0;
    s->m_depth_func = FP_LESS; s->m_cull_mode = FP_BACK;
    s->m_near = 0.0; s->m_far = 1.0; s->m_clear_depth = 1.0;
    s->m_zlo = 0.0; s->m_zhi = 1.0;
    s->m_zexact[0] = 0xffffffffu;
    s->m_nzexact = 1;
    s->m_scissor = 0; s->m_offset = 0; s->m_cmask_zero = 0;
}

static void mirror_widen(fz_state *s)
{
    double lo = s->m_near < s->m_far ? s->m_near : s->m_far;
    double hi = s->m_near < s->m_far ? s->m_far : s->m_near;
    if (s->m_offset) { lo = 0.0; hi = 1.0; }
    if (lo < s->m_zlo) s->m_zlo = lo;
    if (hi > s->m_zhi) s->m_zhi = hi;
}

/* A depth clear that certainly happened. */
static void mirror_depth_cleared(fz_state *s)
{
    s->m_zexact[0] = (uint32_t)(s->m_clear_depth * 4294967295.0);
    s->m_nzexact = 1;
    s->m_zlo = 2.0; s->m_zhi = -1.0;
    mirror_widen(s);
}

/* A depth clear inside the scissor box: the clear value joins what may be
 * in the buffer, the rest stays. */
static void mirror_depth_partly_cleared(fz_state *s)
{
    uint32_t v = (uint32_t)(s->m_clear_depth * 4294967295.0);
    int k;
    for (k = 0; k < s->m_nzexact && k < 8; k++)
        if (s->m_zexact[k] == v) return;
    if (s->m_nzexact < 8) s->m_zexact[s->m_nzexact] = v;
    s->m_nzexact++;
}

/* Every depth value is a clear value or lies in a depth range in use:
 * window z of clipped geometry is inside [near, far]. */
static void check_depth_range(const fz_state *s)
{
    const uint32_t *d = fp_depth_buffer(s->ctx);
    const double slack = 65536.0;
    double lo = s->m_zlo * 4294967295.0 - slack, hi = s->m_zhi * 4294967295.0 + slack;
    size_t i, n = (size_t)s->w * s->h;
    if (!d || s->m_nzexact > 8) return;
    for (i = 0; i < n; i++) {
        int k, ok = d[i] >= lo && d[i] <= hi;
        for (k = 0; !ok && k < s->m_nzexact; k++) ok = d[i] == s->m_zexact[k];
        FZ_CHECK(ok, "depth buffer value outside the depth ranges in use",
                 d[i], ((uint64_t)i << 32) | (uint64_t)(s->m_zlo * 65535.0) << 16 |
                       (uint64_t)(s->m_zhi * 65535.0));
    }
}

/* Around an op that may draw: depth must not change when depth writes are
 * off; colour must not change when nothing can pass (NEVER, or culling
 * both faces) or the colour mask is all off. */
static void draw_pre(fz_state *s)
{
    size_t nd = (size_t)s->w * s->h, nc = (size_t)s->stride * s->h;
    if (!s->m_depth_test || !s->m_depth_mask) {
        memcpy(s->m_depth_before, fp_depth_buffer(s->ctx), nd * sizeof(uint32_t));
    }
    if ((s->m_depth_test && s->m_depth_func == FP_NEVER) ||
        (s->m_cull && s->m_cull_mode == FP_FRONT_AND_BACK) || s->m_cmask_zero)
        memcpy(s->m_color_before, s->color, nc);
}

static void draw_post(fz_state *s)
{
    size_t nd = (size_t)s->w * s->h, nc = (size_t)s->stride * s->h;
    if (!s->m_depth_test || !s->m_depth_mask)
        FZ_CHECK(memcmp(s->m_depth_before, fp_depth_buffer(s->ctx), nd * sizeof(uint32_t)) == 0,
                 "depth buffer changed with depth test or depth mask off",
                 s->m_depth_test, s->m_depth_mask);
    if ((s->m_depth_test && s->m_depth_func == FP_NEVER) ||
        (s->m_cull && s->m_cull_mode == FP_FRONT_AND_BACK && !s->lines_mode))
        FZ_CHECK(memcmp(s->m_color_before, s->color, nc) == 0,
                 "colour buffer changed with depth func NEVER or culling FRONT_AND_BACK",
                 s->m_depth_func, s->m_cull_mode);
    if (s->m_cmask_zero)
        FZ_CHECK(memcmp(s->m_color_before, s->color, nc) == 0,
                 "colour buffer changed with the colour mask all off", 0, 0);
}

/* ---- context creation ------------------------------------------------------ */

static void destroy_ctx(fz_state *s)
{
    if (!s->ctx) return;
    if (s->in_begin) { fp_end(s->ctx); s->in_begin = 0; }
    check_canary(s);
    snapshot(s);
    {
        fp_frame_stats st;
        get_stats(s, &st);
        s->covered_acc += st.covered;
        if (getenv("FUZZ_VERBOSE"))
            fprintf(stderr, "  context %dx%d: triangles in %llu, rasterized %llu, "
                    "dropped %llu, covered %llu, written %llu, fallbacks %llu\n",
                    s->w, s->h, (unsigned long long)st.triangles_in,
                    (unsigned long long)st.triangles_rasterized,
                    (unsigned long long)st.triangles_dropped,
                    (unsigned long long)st.covered,
                    (unsigned long long)st.pixels_written,
                    (unsigned long long)st.fastphong_fallbacks);
    }
    if (getenv("FUZZ_DUMP")) {          /* debugging aid: the image as PPM */
        static int serial;
        char path[512];
        FILE *f;
        int x, y;
        snprintf(path, sizeof path, "%s-%03d.ppm", getenv("FUZZ_DUMP"), serial++);
        f = fopen(path, "wb");
        if (f) {
            fprintf(f, "P6\n%d %d\n255\n", s->w, s->h);
            for (y = s->h - 1; y >= 0; y--)
                for (x = 0; x < s->w; x++)
                    fwrite(s->color + (size_t)y * s->stride + 4 * (size_t)x, 1, 3, f);
            fclose(f);
        }
    }
    fp_context_destroy(s->ctx);
    s->ctx = NULL;
    free(s->alloc);
    s->alloc = NULL;
    free(s->counts);
    s->counts = NULL;
    free(s->m_depth_before);
    free(s->m_color_before);
    s->m_depth_before = NULL;
    s->m_color_before = NULL;
    s->cb_on = 0;
    s->cb_have_last = 0;
}

static const int stride_pad[8] = { 0, 0, 1, 3, 4, 7, 16, 64 };

/* Invalid arguments: must give NULL and FP_INVALID_VALUE. */
static void bad_create(int which, int w, int h)
{
    static uint8_t dummy[64];
    fp_context *c = NULL;
    fp_enum err = FP_NO_ERROR;
    switch (which) {
    case 1: c = fp_context_create(NULL, 0, h, 0, &err); break;
    case 2: c = fp_context_create(NULL, w, -h, 0, &err); break;
    case 3: c = fp_context_create(NULL, FP_MAX_SIZE + 1, 1, 0, &err); break;
    case 4: c = fp_context_create(NULL, 1, FP_MAX_SIZE + w, 0, &err); break;
    case 5: c = fp_context_create(dummy, w, h, 4 * w - 1, &err); break;
    case 6: c = fp_context_create(dummy, w, h, -4 * w, &err); break;
    default: c = fp_context_create(NULL, -2147483647 - 1, -2147483647 - 1, 0, &err); break;
    }
    if (c) {
        fp_context_destroy(c);
        fz_fail("fp_context_create accepted invalid arguments", (unsigned)which, 0);
    }
    FZ_CHECK(err == FP_INVALID_VALUE, "fp_context_create: invalid arguments not FP_INVALID_VALUE",
             which, err);
}

static void create_ctx(fz_state *s, uint8_t bw, uint8_t bh, uint8_t cf)
{
    fp_enum err = 0xdeadu;
    int w = 1 + bw % FZ_MAX_DIM, h = 1 + bh % FZ_MAX_DIM, bad = (cf >> CF_BAD_SHIFT) & 7;
    destroy_ctx(s);
    if (bad) bad_create(bad, w, h);
    s->w = w; s->h = h;
    if (cf & CF_CALLER_BUFFER) {
        size_t n;
        s->stride = 4 * w + stride_pad[(cf >> CF_STRIDE_SHIFT) & 7];
        n = 2 * FZ_CANARY + (size_t)s->stride * h;
        s->alloc = (uint8_t *)malloc(n);
        if (!s->alloc) abort();
        memset(s->alloc, FZ_FILL, n);
        s->color = s->alloc + FZ_CANARY;
        s->ctx = fp_context_create(s->color, w, h, s->stride,
                                   (cf & CF_NULL_ERR) ? NULL : &err);
    } else {
        s->ctx = fp_context_create(NULL, w, h, (int)(cf * 7) - 300,  /* ignored */
                                   (cf & CF_NULL_ERR) ? NULL : &err);
        s->stride = 4 * w;
    }
    FZ_CHECK(s->ctx != NULL, "fp_context_create failed on valid arguments", w, h);
    if (!(cf & CF_NULL_ERR)) FZ_CHECK(err == FP_NO_ERROR, "fp_context_create: err not cleared", err, 0);
    {
        int rw = -1, rh = -1, rs = -1;
        uint8_t *c = fp_color_buffer(s->ctx, &rw, &rh, &rs);
        FZ_CHECK(rw == w && rh == h, "fp_color_buffer: wrong size", rw, rh);
        if (s->alloc) FZ_CHECK(c == s->color && rs == s->stride, "fp_color_buffer: wrong buffer", rs, s->stride);
        else { FZ_CHECK(c != NULL && rs >= 4 * w, "fp_color_buffer: bad owned buffer", rs, 0); s->color = c; s->stride = rs; }
    }
    FZ_CHECK(fp_get_error(s->ctx) == FP_NO_ERROR, "new context has an error", 0, 0);
    s->m_depth_before = (uint32_t *)malloc((size_t)w * h * sizeof(uint32_t));
    s->m_color_before = (uint8_t *)malloc((size_t)s->stride * h);
    if (!s->m_depth_before || !s->m_color_before) abort();
    mirror_reset(s);
    if (s->var.traversal) fp_traversal(s->ctx, s->var.traversal);
    if (s->var.no_fast) fp_set_fast_paths(s->ctx, 0);
    if (s->var.scalar) fp_set_simd(s->ctx, FP_SIMD_SCALAR);
    s->in_begin = 0;
    s->cb_on = 0;
    s->cb_have_last = 0;
    s->fb_on = 0;
}

/* ---- operand helpers --------------------------------------------------------- */

/* Exactly-sized heap copies, so that over-reads by the library are seen. */
static float *rd_floats(fz_reader *r, int n)
{
    float *v = (float *)malloc((size_t)(n > 0 ? n : 1) * sizeof(float));
    int i;
    if (!v) abort();
    for (i = 0; i < n; i++) v[i] = rd_float(r);
    return v;
}

/* Returns 0 when the matrix pointer should be NULL (kind 0xFF). */
static int rd_matrix(fz_reader *r, float m[16])
{
    uint8_t kind = rd_u8(r);
    int i;
    memset(m, 0, 16 * sizeof(float));
    if (kind == 0xFF) return 0;
    switch (kind % 8) {
    case 4:                                   /* identity */
        m[0] = m[5] = m[10] = m[15] = 1.0f;
        break;
    case 5:                                   /* scale + translate */
        m[0] = rd_float(r); m[5] = rd_float(r); m[10] = rd_float(r); m[15] = 1.0f;
        m[12] = rd_float(r); m[13] = rd_float(r); m[14] = rd_float(r);
        break;
    case 6:                                   /* all zero: singular */
        break;
    case 7:                                   /* projective */
        m[0] = rd_float(r); m[5] = rd_float(r); m[10] = rd_float(r);
        m[11] = rd_float(r); m[14] = rd_float(r); m[15] = rd_float(r);
        break;
    default:
        for (i = 0; i < 16; i++) m[i] = rd_float(r);
        break;
    }
    return 1;
}

static int light_count(fp_enum p)
{
    switch (p) {
    case FP_AMBIENT: case FP_DIFFUSE: case FP_SPECULAR: case FP_POSITION: return 4;
    case FP_SPOT_DIRECTION: return 3;
    default: return 1;
    }
}

static int material_count(fp_enum p)
{
    return p == FP_AMBIENT || p == FP_DIFFUSE || p == FP_SPECULAR ||
           p == FP_EMISSION || p == FP_AMBIENT_AND_DIFFUSE ? 4 : 1;
}

static uint32_t lcg(uint32_t *x)
{
    *x = *x * 1664525u + 1013904223u;
    return *x >> 8;
}

static float lcg_f(uint32_t *x, float lo, float hi)
{
    return lo + (hi - lo) * (float)(lcg(x) & 0xffff) / 65535.0f;
}

/* A grid mesh (plane, sphere cap, bumpy or random) for fp_draw_elements. */
static void gen_mesh(uint8_t g, int nv, float *pos, float *nrm, float *col,
                     int count, unsigned *idx)
{
    int k = 1, i, shape = g & 3;
    uint32_t x = 0x9e3779b9u ^ g;
    while (k * k < nv) k++;
    for (i = 0; i < nv; i++) {
        float u = k > 1 ? (float)(i % k) / (float)(k - 1) * 2.0f - 1.0f : 0.0f;
        float v = k > 1 ? (float)(i / k) / (float)(k - 1) * 2.0f - 1.0f : 0.0f;
        float z = 0.0f, nx = 0.0f, ny = 0.0f, nz = 1.0f;
        if (shape == 1) {
            float d = 1.0f - 0.5f * (u * u + v * v);
            z = d > 0.0f ? d : 0.0f;
            nx = u * 0.7f; ny = v * 0.7f; nz = z + 0.1f;
        } else if (shape == 2) {
            z = 0.3f * (u * v);
            nx = -0.3f * v; ny = -0.3f * u; nz = 1.0f;
        } else if (shape == 3) {
            u = lcg_f(&x, -1.5f, 1.5f); v = lcg_f(&x, -1.5f, 1.5f);
            z = lcg_f(&x, -1.2f, 1.2f);
            nx = lcg_f(&x, -1, 1); ny = lcg_f(&x, -1, 1); nz = lcg_f(&x, -1, 1);
        }
        if (g & 4) { u *= 0.9f; v *= 0.9f; z -= 0.5f; }   /* inside */
        pos[3 * i] = u; pos[3 * i + 1] = v; pos[3 * i + 2] = z;
        if (nrm) { nrm[3 * i] = nx; nrm[3 * i + 1] = ny; nrm[3 * i + 2] = nz; }
        if (col) {
            col[4 * i] = lcg_f(&x, 0, 1); col[4 * i + 1] = lcg_f(&x, 0, 1);
            col[4 * i + 2] = lcg_f(&x, 0, 1); col[4 * i + 3] = lcg_f(&x, 0.5f, 1);
        }
    }
    if (idx) {
        /* two triangles per grid cell, then wrap around */
        int n = 0, c = 0, cells = (k - 1) * (k - 1);
        while (n < count) {
            unsigned a, b, d, e, cx, cy;
            if (cells <= 0) { idx[n] = nv > 0 ? (unsigned)(n % nv) : (unsigned)n; n++; continue; }
            cx = (unsigned)(c % (k - 1)); cy = (unsigned)((c / (k - 1)) % (k - 1));
            a = cy * k + cx; b = a + 1; d = a + k; e = d + 1;
            {
                unsigned q[6] = { a, b, e, a, e, d };
                int j;
                for (j = 0; j < 6 && n < count; j++)
                    idx[n++] = q[j] < (unsigned)nv ? q[j] : (unsigned)nv - 1u;
            }
            c++;
        }
    }
}

/* ---- commands -------------------------------------------------------------------- */

/* edges: read an edge-flag pattern byte first and draw through
 * fp_draw_elements_edges (vertex i's flag is bit i % 8; 0: NULL flags). */
static void op_draw_elements(fz_state *s, int edges)
{
    fz_reader *r = &s->r;
    unsigned pattern = edges ? rd_u8(r) : 0;
    unsigned char *ef = NULL;
    fp_enum mode = rd_enum(r, fz_prims);
    int nv = rd_u8(r) % (FZ_MAX_DRAW_VERTICES + 1);
    if (!s->in_begin) s->lines_mode = mode <= FP_LINE_STRIP;
    int count = rd_u8(r) % (FZ_MAX_DRAW_COUNT + 1);
    uint8_t fl = rd_u8(r);
    float *pos, *nrm = NULL, *col = NULL;
    unsigned *idx = NULL;
    int i;
    if (!(fl & DE_INDICES) && count > nv && (fl & 0x40) == 0) count = nv;
    if (s->vertices + nv + count > FZ_MAX_VERTICES) { nv = 0; count = 0; }
    s->vertices += nv + count;
    pos = (float *)malloc((size_t)(3 * nv + 1) * sizeof(float));
    if (fl & DE_NORMALS) nrm = (float *)malloc((size_t)(3 * nv + 1) * sizeof(float));
    if (fl & DE_COLORS) col = (float *)malloc((size_t)(4 * nv + 1) * sizeof(float));
    if (fl & DE_INDICES) idx = (unsigned *)malloc((size_t)(count + 1) * sizeof(unsigned));
    if (!pos || ((fl & DE_NORMALS) && !nrm) || ((fl & DE_COLORS) && !col) ||
        ((fl & DE_INDICES) && !idx))
        abort();
    if (fl & DE_GENERATE) {
        gen_mesh(rd_u8(r), nv, pos, nrm, col, count, idx);
        if (idx && count > 0) {
            /* optionally one stream-chosen index (maybe out of range) */
            uint8_t b = rd_u8(r);
            if (b & 1) idx[(b >> 1) % count] = (b & 2) ? (unsigned)nv + (b >> 2) : rd_u32(r);
        }
    } else {
        for (i = 0; i < 3 * nv; i++) pos[i] = rd_float(r);
        if (nrm) for (i = 0; i < 3 * nv; i++) nrm[i] = rd_float(r);
        if (col) for (i = 0; i < 4 * nv; i++) col[i] = rd_float(r);
        if (idx) for (i = 0; i < count; i++) {
            uint8_t b = rd_u8(r);
            idx[i] = b == 255 ? rd_u32(r) : (unsigned)(b % (nv + 2));
        }
    }
    if (edges && pattern) {
        ef = (unsigned char *)malloc((size_t)nv + 1);
        if (!ef) abort();
        for (i = 0; i < nv; i++) ef[i] = (unsigned char)((pattern >> (i % 8)) & 1);
    }
    if (edges)
        fp_draw_elements_edges(s->ctx, mode, (fl & DE_NEG_NV) ? -nv - 1 : nv,
                               (fl & DE_NULL_POS) ? NULL : pos, nrm, col, ef,
                               (fl & DE_NEG_COUNT) ? -count - 1 : count, idx);
    else
        fp_draw_elements(s->ctx, mode, (fl & DE_NEG_NV) ? -nv - 1 : nv,
                         (fl & DE_NULL_POS) ? NULL : pos, nrm, col,
                         (fl & DE_NEG_COUNT) ? -count - 1 : count, idx);
    free(pos); free(nrm); free(col); free(idx); free(ef);
}

static void op_quick_tri(fz_state *s)
{
    uint32_t x = 0x12345678u ^ ((uint32_t)rd_u8(&s->r) * 0x01000193u);
    fp_enum mode = rd_enum(&s->r, fz_prims);
    int n = 3 + (int)(lcg(&x) % 6), i;
    if (!s->in_begin && prim_valid(mode)) s->lines_mode = mode <= FP_LINE_STRIP;
    if (s->vertices + n > FZ_MAX_VERTICES) return;
    s->vertices += n;
    fp_begin(s->ctx, mode);
    if (!s->in_begin && prim_valid(mode)) s->in_begin = 1;
    for (i = 0; i < n; i++) {
        /* drawn in this order, as clang evaluates the arguments of a call
         * (C leaves the order unspecified; GCC goes right to left), so a
         * corpus input means the same with either compiler */
        float nx = lcg_f(&x, -1, 1), ny = lcg_f(&x, -1, 1), nz = lcg_f(&x, 0, 1);
        float cr = lcg_f(&x, 0, 1), cg = lcg_f(&x, 0, 1), cb = lcg_f(&x, 0, 1);
        float px = lcg_f(&x, -1.3f, 1.3f), py = lcg_f(&x, -1.3f, 1.3f);
        float pz = lcg_f(&x, -1.1f, 1.1f);
        fp_normal3f(s->ctx, nx, ny, nz);
        fp_color4f(s->ctx, cr, cg, cb, 1.0f);
        fp_vertex3f(s->ctx, px, py, pz);
    }
    fp_end(s->ctx);
    s->in_begin = 0;
}

static void check_string(const char *m, const char *what)
{
    size_t i;
    FZ_CHECK(m != NULL, what, 0, 0);
    for (i = 0; i < 4096 && m[i]; i++) {}
    FZ_CHECK(i < 4096, what, i, 0);
}

/* Every entry point with a NULL context: ignored, 0/NULL returned. */
static void op_null_ctx(fz_state *s)
{
    float m[16] = { 0 }, v4[4] = { 1, 1, 1, 1 };
    fp_frame_stats st;
    int w = 7;
    unsigned idx[3] = { 0, 0, 0 };
    uint8_t which = rd_u8(&s->r);
    fp_context_destroy(NULL);
    FZ_CHECK(fp_color_buffer(NULL, &w, &w, &w) == NULL && fp_depth_buffer(NULL) == NULL,
             "buffers of a NULL context", 0, 0);
    hash_u64(&s->hash, fp_get_error(NULL));
    check_string(fp_get_error_message(NULL), "fp_get_error_message(NULL)");
    fp_viewport(NULL, 0, 0, 1, 1); fp_depth_range(NULL, 0, 1);
    fp_clear_color(NULL, 0, 0, 0, 0); fp_clear_depth(NULL, 1); fp_clear(NULL, FP_COLOR_BUFFER_BIT);
    fp_enable(NULL, FP_LIGHTING); fp_disable(NULL, FP_LIGHTING);
    FZ_CHECK(fp_is_enabled(NULL, FP_LIGHTING) == 0, "fp_is_enabled(NULL)", 0, 0);
    fp_depth_func(NULL, FP_LESS); fp_depth_mask(NULL, 1); fp_cull_face(NULL, FP_BACK);
    fp_front_face(NULL, FP_CCW); fp_shade_model(NULL, FP_PHONG);
    fp_traversal(NULL, FP_TRAVERSAL_BBOX); fp_quadratic(NULL, FP_QUADRATIC_TAYLOR_VERTEX);
    fp_matrix_mode(NULL, FP_PROJECTION); fp_push_matrix(NULL); fp_pop_matrix(NULL);
    fp_load_identity(NULL); fp_load_matrixf(NULL, m); fp_mult_matrixf(NULL, m);
    fp_translatef(NULL, 1, 2, 3); fp_rotatef(NULL, 1, 0, 0, 1); fp_scalef(NULL, 1, 2, 3);
    fp_frustum(NULL, -1, 1, -1, 1, 1, 2); fp_ortho(NULL, -1, 1, -1, 1, 1, 2);
    fp_perspective(NULL, 60, 1, 1, 2); fp_get_matrixf(NULL, FP_MODELVIEW, m);
    fp_begin(NULL, FP_TRIANGLES); fp_vertex3f(NULL, 0, 0, 0); fp_vertex4f(NULL, 0, 0, 0, 1);
    fp_vertex3fv(NULL, v4); fp_normal3f(NULL, 0, 0, 1); fp_normal3fv(NULL, v4);
    fp_color3f(NULL, 1, 1, 1); fp_color4f(NULL, 1, 1, 1, 1); fp_color4fv(NULL, v4);
    fp_end(NULL);
    fp_draw_elements(NULL, FP_TRIANGLES, 1, m, NULL, NULL, 3, idx);
    fp_lightfv(NULL, FP_LIGHT0, FP_POSITION, v4); fp_lightf(NULL, FP_LIGHT0, FP_SPOT_CUTOFF, 10);
    fp_light_modelfv(NULL, FP_LIGHT_MODEL_AMBIENT, v4); fp_light_modeli(NULL, FP_LIGHT_MODEL_TWO_SIDE, 1);
    fp_materialfv(NULL, FP_FRONT, FP_DIFFUSE, v4); fp_materialf(NULL, FP_FRONT, FP_SHININESS, 1);
    fp_color_material(NULL, FP_FRONT, FP_DIFFUSE);
    fp_get_stats(NULL, &st); fp_reset_stats(NULL);
    fp_set_triangle_stats_callback(NULL, tri_cb, s); fp_set_write_counter(NULL, (uint32_t *)m);
    fp_set_fast_paths(NULL, 0);
#ifdef FP_SPECULAR_POWER_TABLE
    fp_specular_mode(NULL, FP_SPECULAR_QUADRATIC);
    fp_tolerance(NULL, 1.0f);
#endif
    check_string(fp_current_span_name(NULL), "fp_current_span_name(NULL)");
    /* and a few NULL data pointers on the real context */
    switch (which % 4) {
    case 0: fp_get_stats(s->ctx, NULL); break;
    case 1: fp_get_matrixf(s->ctx, FP_PROJECTION, NULL); break;
    case 2: fp_light_modelfv(s->ctx, FP_LIGHT_MODEL_LOCAL_VIEWER, NULL); break;
    default: fp_materialfv(s->ctx, FP_BACK, FP_SHININESS, NULL); break;
    }
}

/* fp_resize, and the harness's view of the buffers after it. */
static void op_resize(fz_state *s)
{
    fz_reader *r = &s->r;
    uint8_t bw = rd_u8(r), bh = rd_u8(r);
    int w = bw == 255 ? rd_int(r) : 1 + bw % FZ_MAX_DIM;
    int h = bh == 255 ? rd_int(r) : 1 + bh % FZ_MAX_DIM;
    int rw = -1, rh = -1, rs = -1;
    uint8_t *cb;
    fp_resize(s->ctx, w, h);
    cb = fp_color_buffer(s->ctx, &rw, &rh, &rs);
    if (rw == s->w && rh == s->h) return;        /* refused, or the same size */
    FZ_CHECK(!s->alloc, "fp_resize resized a caller's colour buffer", rw, rh);
    FZ_CHECK(!s->counts, "fp_resize with a write counter installed", rw, rh);
    FZ_CHECK(rw == w && rh == h && rs >= 4 * w && cb != NULL, "fp_resize: wrong size", rw, rh);
    s->w = w; s->h = h; s->stride = rs; s->color = cb;
    free(s->m_depth_before);
    free(s->m_color_before);
    s->m_depth_before = (uint32_t *)malloc((size_t)w * h * sizeof(uint32_t));
    s->m_color_before = (uint8_t *)malloc((size_t)rs * h);
    if (!s->m_depth_before || !s->m_color_before) abort();
    /* new buffers hold the far depth everywhere */
    s->m_zexact[0] = 0xffffffffu;
    s->m_nzexact = 1;
    s->m_zlo = 2.0; s->m_zhi = -1.0;
    mirror_widen(s);
}

static void op_pipeline(fz_state *s)
{
    fz_reader *r = &s->r;
    fp_pipeline_config cfg;
    uint8_t b = rd_u8(r) % 3;
    if (b == 0) { fp_pipeline_model(s->ctx, NULL); return; }
    fp_pipeline_defaults(&cfg);
    if (b == 2) {
        cfg.bc_cycles = rd_u8(r) % 5;
        cfg.fp_cycles = rd_u8(r) % 9;
        cfg.fb_cycles = rd_u8(r) % 9;
        cfg.vmove_cycles = rd_u8(r) % 4;
        cfg.hmove_cycles = rd_u8(r) % 4;
        cfg.row_cycles = rd_u8(r) % 4;
        cfg.triangle_cycles = rd_u8(r) % 64;
        {
            uint8_t f = rd_u8(r);
            cfg.ambient_adder = f & 1;
            cfg.overlap = (f >> 1) & 1;
        }
    }
    fp_pipeline_model(s->ctx, &cfg);
}

/* The commands added after OP_TOLERANCE: rasterization and per-fragment
 * state, clip planes, resizing, threads, SIMD level and the cycle model. */
static void step_raster_state(fz_state *s, int op)
{
    fz_reader *r = &s->r;
    fp_context *c = s->ctx;
    switch (op) {
    case OP_POLYGON_MODE: {
        fp_enum f = rd_enum(r, fz_faces), m = rd_enum(r, fz_poly_modes);
        fp_polygon_mode(c, f, m);
        break;
    }
    case OP_POLYGON_OFFSET: {
        float f = rd_float(r), u = rd_float(r);
        fp_polygon_offset(c, f, u);
        break;
    }
    case OP_LINE_WIDTH: fp_line_width(c, rd_float(r)); break;
    case OP_POINT_SIZE: fp_point_size(c, rd_float(r)); break;
    case OP_EDGE_FLAG:
        fp_edge_flag(c, (int)(int8_t)rd_u8(r));
        hash_u64(&s->hash, (uint64_t)fp_edge_flag_value(c));
        break;
    case OP_CLIP_PLANE: {
        fp_enum pl = rd_enum(r, fz_clip_planes);
        uint8_t b = rd_u8(r);
        double eq[4], got[4] = { 0, 0, 0, 0 };
        int i;
        for (i = 0; i < 4; i++) eq[i] = rd_double(r);
        fp_clip_plane(c, pl, (b & 1) ? NULL : eq);
        fp_get_clip_plane(c, pl, (b & 2) ? NULL : got);
        hash_bytes(&s->hash, got, sizeof got);
        break;
    }
    case OP_SCISSOR: {
        int x = rd_int(r), y = rd_int(r), w = rd_int(r), h = rd_int(r);
        fp_scissor(c, x, y, w, h);
        break;
    }
    case OP_COLOR_MASK: {
        uint8_t b = rd_u8(r);
        fp_color_mask(c, b & 1, (b >> 1) & 1, (b >> 2) & 1, (b >> 3) & 1);
        if (!s->in_begin) s->m_cmask_zero = (b & 15) == 0;
        break;
    }
    case OP_BLEND_FUNC: {
        fp_enum sf = rd_enum(r, fz_blend_factors), df = rd_enum(r, fz_blend_factors);
        fp_blend_func(c, sf, df);
        break;
    }
    case OP_ALPHA_FUNC: {
        fp_enum f = rd_enum(r, fz_depth_funcs);
        fp_alpha_func(c, f, rd_float(r));
        break;
    }
    case OP_FOG: {
        uint8_t how = rd_u8(r) % 4;
        fp_enum pn = rd_enum(r, fz_fog_pnames);
        if (how == 0) {
            float v = pn == FP_FOG_MODE ? (float)rd_enum(r, fz_fog_modes) : rd_float(r);
            fp_fogf(c, pn, v);
        } else if (how == 1) {
            float *v = rd_floats(r, pn == FP_FOG_COLOR ? 4 : 1);
            fp_fogfv(c, pn, v);
            free(v);
        } else if (how == 2) {
            float got[4] = { 0, 0, 0, 0 };
            fp_get_fogfv(c, pn, got);
            hash_bytes(&s->hash, got, sizeof got);
        } else {
            fp_fogfv(c, pn, NULL);
        }
        break;
    }
    case OP_ENABLE2: case OP_DISABLE2: {
        fp_enum cap = rd_enum(r, fz_caps2);
        int on = op == OP_ENABLE2;
        if (on) fp_enable(c, cap); else fp_disable(c, cap);
        hash_u64(&s->hash, (uint64_t)fp_is_enabled(c, cap));
        if (!s->in_begin && cap == FP_SCISSOR_TEST) s->m_scissor = on;
        if (!s->in_begin && on && (cap == FP_POLYGON_OFFSET_FILL ||
                                   cap == FP_POLYGON_OFFSET_LINE ||
                                   cap == FP_POLYGON_OFFSET_POINT)) {
            s->m_offset = 1;
            mirror_widen(s);
        }
        break;
    }
    case OP_RESIZE: op_resize(s); break;
    case OP_THREADS: {
        uint8_t b = rd_u8(r);
        fp_threads(c, b == 255 ? rd_int(r) : b % 5);
        FZ_CHECK(fp_get_threads(c) >= 1 && fp_get_threads(c) <= FP_MAX_THREADS,
                 "fp_get_threads out of range", fp_get_threads(c), 0);
        hash_u64(&s->hash, (uint64_t)fp_get_threads(c));
        break;
    }
    case OP_SIMD: {
        fp_enum l = rd_enum(r, fz_simd_levels);
        if (s->var.scalar && (l == FP_SIMD_AUTO || l == FP_SIMD_SSE2 || l == FP_SIMD_AVX2))
            l = FP_SIMD_SCALAR;
        fp_set_simd(c, l);
        check_string(fp_simd_name(c), "fp_simd_name");
        l = fp_get_simd(c);   /* the level in use differs by variant: not hashed */
        FZ_CHECK(l == FP_SIMD_SCALAR || l == FP_SIMD_SSE2 || l == FP_SIMD_AVX2,
                 "fp_get_simd: not a level", l, 0);
        break;
    }
    case OP_PIPELINE: op_pipeline(s); break;
    case OP_FINISH: fp_finish(c); break;
    case OP_LOGIC_OP: fp_logic_op(c, rd_enum(r, fz_logic_ops)); break;
    case OP_POLYGON_STIPPLE: {
        uint8_t how = rd_u8(r);
        if (how == 0) {
            fp_polygon_stipple(c, NULL);
        } else if (how <= 2) {
            if (how == 1) fp_enable(c, FP_POLYGON_STIPPLE); else fp_disable(c, FP_POLYGON_STIPPLE);
            hash_u64(&s->hash, (uint64_t)fp_is_enabled(c, FP_POLYGON_STIPPLE));
        } else {
            uint8_t m[128], b = rd_u8(r);
            int k;
            for (k = 0; k < 128; k++) m[k] = (uint8_t)(how * (k + 1) ^ (b << (k & 3)) ^ (k * b));
            fp_polygon_stipple(c, m);
        }
        break;
    }
    case OP_LINE_STIPPLE: {
        int factor = rd_int(r);
        unsigned lo = rd_u8(r), hi = rd_u8(r);
        uint8_t how = rd_u8(r);
        fp_line_stipple(c, factor, lo | hi << 8 | (unsigned)how << 16);
        if (how == 0) fp_disable(c, FP_LINE_STIPPLE);
        if (how == 1) fp_enable(c, FP_LINE_STIPPLE);
        break;
    }
    case OP_RASTER_POS: {
        float obj[4], nrm[3] = { 0, 0, 1 }, col[4] = { 1, 0.5f, 0.25f, 1 };
        fp_raster_pos rp;
        uint8_t b;
        int k;
        for (k = 0; k < 4; k++) obj[k] = rd_float(r);
        b = rd_u8(r);
        memset(&rp, 0, sizeof rp);
        fp_raster_position(c, (b & 2) ? NULL : obj, nrm, col, (b & 1) ? NULL : &rp);
        FZ_CHECK(rp.valid == 0 || rp.valid == 1, "fp_raster_position: valid not 0 or 1", rp.valid, 0);
        hash_bytes(&s->hash, &rp.valid, sizeof rp.valid);
        if (rp.valid) hash_bytes(&s->hash, rp.window, sizeof rp.window);
        break;
    }
    case OP_DRAW_FRAGMENTS: {
        fp_fragment_rect fr;
        uint8_t cov[16 * 16], bz, how;
        float rgba[16 * 16 * 4];
        int k, n;
        memset(&fr, 0, sizeof fr);
        fr.x = rd_int(r);
        fr.y = rd_int(r);
        fr.width = rd_u8(r) % 17;
        fr.height = rd_u8(r) % 17;
        bz = rd_u8(r);
        /* a depth within the ranges in use (the depth check below) */
        fr.z = s->m_zlo <= s->m_zhi ? s->m_zlo + (s->m_zhi - s->m_zlo) * (bz / 255.0) : 0.5;
        for (k = 0; k < 4; k++) fr.color[k] = rd_float(r);
        how = rd_u8(r);
        n = fr.width * fr.height;
        if (how & 1) {
            uint8_t g = rd_u8(r);
            for (k = 0; k < n; k++) cov[k] = (uint8_t)((g >> (k & 7)) & 1);
            fr.coverage = cov;
        }
        if (how & 2) {
            for (k = 0; k < 4 * n; k++) rgba[k] = (float)((k * 37 + how) % 300) / 255.0f - 0.1f;
            fr.rgba = rgba;
        }
        if (s->m_zlo > s->m_zhi) s->m_zlo = s->m_zhi = fr.z;
        fp_draw_fragments(c, (how & 4) ? NULL : &fr);
        break;
    }
    case OP_FAST_MIN_AREA: fp_fast_min_area(c, rd_float(r)); break;
    case OP_FEEDBACK: {
        uint8_t b = rd_u8(r) % 3;
        if (s->in_begin) { fp_feedback(c, NULL, NULL); break; }   /* refused: kept as it was */
        s->fb_on = b == 1;
        fp_feedback(c, b == 1 ? fb_cb : NULL, b ? (void *)s : NULL);
        break;
    }
    case OP_STENCIL: {
        uint8_t how = rd_u8(r) % 5;
        if (how == 0) {
            fp_stencil_buffer(c, fz_stencil_bits[rd_u8(r) % FZ_N(fz_stencil_bits)]);
            FZ_CHECK(fp_stencil_bits(c) == 0 || fp_stencil_bits(c) == 8,
                     "fp_stencil_bits: not 0 or 8", fp_stencil_bits(c), 0);
            FZ_CHECK((fp_stencil_bits(c) != 0) == (fp_stencil_data(c) != NULL),
                     "fp_stencil_data disagrees with fp_stencil_bits", fp_stencil_bits(c), 0);
        } else if (how == 1) {
            fp_enum f = rd_enum(r, fz_depth_funcs);
            int ref = rd_int(r);
            fp_stencil_func(c, f, ref, rd_u32(r));
        } else if (how == 2) {
            fp_enum a = rd_enum(r, fz_stencil_ops), b = rd_enum(r, fz_stencil_ops);
            fp_stencil_op(c, a, b, rd_enum(r, fz_stencil_ops));
        } else if (how == 3) {
            fp_stencil_mask(c, rd_u32(r));
        } else {
            fp_clear_stencil(c, rd_int(r));
        }
        break;
    }
    default: break;
    }
}

/* One command.  Returns 0 when the stream has ended. */
static int step(fz_state *s)
{
    fz_reader *r = &s->r;
    fp_context *c;
    int draws;
    uint8_t op = rd_u8(r);
    if (r->eof) return 0;
    c = s->ctx;
    if (fz_trace) fprintf(stderr, "  @%zu %s\n", r->i - 1, op_names[op % OP_COUNT]);
    draws = op % OP_COUNT == OP_VERTEX3 || op % OP_COUNT == OP_VERTEX4 ||
            op % OP_COUNT == OP_VERTEX3FV || op % OP_COUNT == OP_DRAW_ELEMENTS ||
            op % OP_COUNT == OP_QUICK_TRI || op % OP_COUNT == OP_DRAW_EDGES;
    if (draws) draw_pre(s);
    switch (op % OP_COUNT) {
    case OP_CREATE: {
        uint8_t w = rd_u8(r), h = rd_u8(r), cf = rd_u8(r);
        create_ctx(s, w, h, cf);
        break;
    }
    case OP_CLEAR: {
        static const unsigned masks[6] = {
            FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT, FP_COLOR_BUFFER_BIT,
            FP_DEPTH_BUFFER_BIT, 0, 0x400 /* stencil */, 0
        };
        uint8_t b = rd_u8(r);
        unsigned mask = b % 6 == 5 ? rd_u32(r) : masks[b % 6];
        fp_clear(c, mask);
        /* a depth clear under depth writes off clears nothing (fp_clear
         * honours the depth mask) */
        if (!s->in_begin && !(mask & ~(unsigned)(FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT | FP_STENCIL_BUFFER_BIT)) &&
            (mask & FP_DEPTH_BUFFER_BIT) && s->m_depth_mask) {
            if (s->m_scissor) mirror_depth_partly_cleared(s);
            else mirror_depth_cleared(s);
        }
        break;
    }
    case OP_CLEAR_COLOR: {
        float a = rd_float(r), b = rd_float(r), d = rd_float(r), e = rd_float(r);
        fp_clear_color(c, a, b, d, e);
        break;
    }
    case OP_CLEAR_DEPTH: {
        double d = rd_double(r);
        fp_clear_depth(c, d);
        if (!s->in_begin) s->m_clear_depth = clamp01d(d);
        break;
    }
    case OP_VIEWPORT: {
        int x = rd_int(r), y = rd_int(r), w = rd_int(r), h = rd_int(r);
        fp_viewport(c, x, y, w, h);
        break;
    }
    case OP_DEPTH_RANGE: {
        double n = rd_double(r), f = rd_double(r);
        fp_depth_range(c, n, f);
        if (!s->in_begin) { s->m_near = clamp01d(n); s->m_far = clamp01d(f); mirror_widen(s); }
        break;
    }
    case OP_ENABLE: case OP_DISABLE: {
        fp_enum cap = rd_enum(r, fz_caps);
        int on = op % OP_COUNT == OP_ENABLE;
        if (on) fp_enable(c, cap); else fp_disable(c, cap);
        if (!s->in_begin && cap == FP_DEPTH_TEST) s->m_depth_test = on;
        if (!s->in_begin && cap == FP_CULL_FACE) s->m_cull = on;
        break;
    }
    case OP_IS_ENABLED: hash_u64(&s->hash, (uint64_t)fp_is_enabled(c, rd_enum(r, fz_caps))); break;
    case OP_DEPTH_FUNC: {
        fp_enum f = rd_enum(r, fz_depth_funcs);
        fp_depth_func(c, f);
        if (!s->in_begin && f >= FP_NEVER && f <= FP_ALWAYS) s->m_depth_func = f;
        break;
    }
    case OP_DEPTH_MASK: {
        int m = (int)(int8_t)rd_u8(r);
        fp_depth_mask(c, m);
        if (!s->in_begin) s->m_depth_mask = m != 0;
        break;
    }
    case OP_CULL_FACE: {
        fp_enum f = rd_enum(r, fz_faces);
        fp_cull_face(c, f);
        if (!s->in_begin && (f == FP_FRONT || f == FP_BACK || f == FP_FRONT_AND_BACK))
            s->m_cull_mode = f;
        break;
    }
    case OP_FRONT_FACE: fp_front_face(c, rd_enum(r, fz_windings)); break;
    case OP_SHADE_MODEL: fp_shade_model(c, rd_enum(r, fz_shades)); break;
    case OP_TRAVERSAL: {
        fp_enum t = rd_enum(r, fz_traversals);
        if (s->var.traversal && is_valid_traversal(t)) t = s->var.traversal;
        fp_traversal(c, t);
        break;
    }
    case OP_QUADRATIC: fp_quadratic(c, rd_enum(r, fz_quadratics)); break;
    case OP_MATRIX_MODE: fp_matrix_mode(c, rd_enum(r, fz_matrix_modes)); break;
    case OP_PUSH_MATRIX: fp_push_matrix(c); break;
    case OP_POP_MATRIX: fp_pop_matrix(c); break;
    case OP_LOAD_IDENTITY: fp_load_identity(c); break;
    case OP_LOAD_MATRIX: case OP_MULT_MATRIX: {
        float *m = (float *)malloc(16 * sizeof(float));
        if (!m) abort();
        if (!rd_matrix(r, m)) { free(m); m = NULL; }
        if (op % OP_COUNT == OP_LOAD_MATRIX) fp_load_matrixf(c, m);
        else fp_mult_matrixf(c, m);
        free(m);
        break;
    }
    case OP_TRANSLATE: {
        float x = rd_float(r), y = rd_float(r), z = rd_float(r);
        fp_translatef(c, x, y, z);
        break;
    }
    case OP_ROTATE: {
        float a = rd_float(r), x = rd_float(r), y = rd_float(r), z = rd_float(r);
        fp_rotatef(c, a, x, y, z);
        break;
    }
    case OP_SCALE: {
        float x = rd_float(r), y = rd_float(r), z = rd_float(r);
        fp_scalef(c, x, y, z);
        break;
    }
    case OP_FRUSTUM: case OP_ORTHO: {
        double v[6];
        int i;
        for (i = 0; i < 6; i++) v[i] = rd_double(r);
        if (op % OP_COUNT == OP_FRUSTUM) fp_frustum(c, v[0], v[1], v[2], v[3], v[4], v[5]);
        else fp_ortho(c, v[0], v[1], v[2], v[3], v[4], v[5]);
        break;
    }
    case OP_PERSPECTIVE: {
        double v[4];
        int i;
        for (i = 0; i < 4; i++) v[i] = rd_double(r);
        fp_perspective(c, v[0], v[1], v[2], v[3]);
        break;
    }
    case OP_GET_MATRIX: {
        fp_enum mode = rd_enum(r, fz_matrix_modes);
        uint8_t b = rd_u8(r);
        float *m = (float *)malloc(16 * sizeof(float));
        if (!m) abort();
        memset(m, 0, 16 * sizeof(float));
        fp_get_matrixf(c, mode, (b & 1) ? NULL : m);
        hash_bytes(&s->hash, m, 16 * sizeof(float));
        free(m);
        break;
    }
    case OP_BEGIN: {
        fp_enum mode = rd_enum(r, fz_prims);
        fp_begin(c, mode);
        if (!s->in_begin && prim_valid(mode)) {
            s->in_begin = 1;
            s->lines_mode = mode <= FP_LINE_STRIP;
        }
        break;
    }
    case OP_END: fp_end(c); s->in_begin = 0; break;
    case OP_VERTEX3: case OP_VERTEX4: {
        float x = rd_float(r), y = rd_float(r), z = rd_float(r);
        float w = op % OP_COUNT == OP_VERTEX4 ? rd_float(r) : 1.0f;
        if (s->vertices >= FZ_MAX_VERTICES) break;
        s->vertices++;
        if (op % OP_COUNT == OP_VERTEX4) fp_vertex4f(c, x, y, z, w);
        else fp_vertex3f(c, x, y, z);
        break;
    }
    case OP_VERTEX3FV: case OP_NORMAL3FV: case OP_COLOR4FV: {
        int k = op % OP_COUNT;
        uint8_t b = rd_u8(r);
        float *v = rd_floats(r, k == OP_COLOR4FV ? 4 : 3);
        if (k == OP_VERTEX3FV) {
            if (s->vertices < FZ_MAX_VERTICES) {
                s->vertices++;
                fp_vertex3fv(c, (b & 1) ? NULL : v);
            }
        } else if (k == OP_NORMAL3FV) {
            fp_normal3fv(c, (b & 1) ? NULL : v);
        } else {
            fp_color4fv(c, (b & 1) ? NULL : v);
        }
        free(v);
        break;
    }
    case OP_NORMAL3: {
        float x = rd_float(r), y = rd_float(r), z = rd_float(r);
        fp_normal3f(c, x, y, z);
        break;
    }
    case OP_COLOR3: {
        float x = rd_float(r), y = rd_float(r), z = rd_float(r);
        fp_color3f(c, x, y, z);
        break;
    }
    case OP_COLOR4: {
        float x = rd_float(r), y = rd_float(r), z = rd_float(r), w = rd_float(r);
        fp_color4f(c, x, y, z, w);
        break;
    }
    case OP_DRAW_ELEMENTS: op_draw_elements(s, 0); break;
    case OP_DRAW_EDGES: op_draw_elements(s, 1); break;
    case OP_LIGHTFV: {
        fp_enum l = rd_enum(r, fz_lights), p = rd_enum(r, fz_light_pnames);
        uint8_t b = rd_u8(r);
        float *v = rd_floats(r, light_count(p));
        fp_lightfv(c, l, p, (b & 1) ? NULL : v);
        free(v);
        break;
    }
    case OP_LIGHTF: {
        fp_enum l = rd_enum(r, fz_lights), p = rd_enum(r, fz_light_pnames);
        fp_lightf(c, l, p, rd_float(r));
        break;
    }
    case OP_LIGHT_MODELFV: {
        fp_enum p = rd_enum(r, fz_lm_pnames);
        uint8_t b = rd_u8(r);
        float *v = rd_floats(r, p == FP_LIGHT_MODEL_AMBIENT ? 4 : 1);
        fp_light_modelfv(c, p, (b & 1) ? NULL : v);
        free(v);
        break;
    }
    case OP_LIGHT_MODELI: {
        fp_enum p = rd_enum(r, fz_lm_pnames);
        fp_light_modeli(c, p, rd_int(r));
        break;
    }
    case OP_MATERIALFV: {
        fp_enum f = rd_enum(r, fz_faces), p = rd_enum(r, fz_mat_pnames);
        uint8_t b = rd_u8(r);
        float *v = rd_floats(r, material_count(p));
        fp_materialfv(c, f, p, (b & 1) ? NULL : v);
        free(v);
        break;
    }
    case OP_MATERIALF: {
        fp_enum f = rd_enum(r, fz_faces), p = rd_enum(r, fz_mat_pnames);
        fp_materialf(c, f, p, rd_float(r));
        break;
    }
    case OP_COLOR_MATERIAL: {
        fp_enum f = rd_enum(r, fz_faces), m = rd_enum(r, fz_cm_modes);
        fp_color_material(c, f, m);
        break;
    }
    case OP_GET_STATS: {
        fp_frame_stats st;
        if (rd_u8(r) & 1) { fp_get_stats(c, NULL); break; }
        get_stats(s, &st);
        check_counter(s);
        hash_stats(s, &st);
        break;
    }
    case OP_RESET_STATS: {
        fp_frame_stats st;
        get_stats(s, &st);
        s->covered_acc += st.covered;
        if (s->counts) { s->wc_acc += st.pixels_written - s->wc_base; s->wc_base = 0; }
        fp_reset_stats(c);
        s->cb_have_last = 0;
        break;
    }
    case OP_TRI_CALLBACK: {
        uint8_t b = rd_u8(r) % 3;
        if (b == 1) { fp_set_triangle_stats_callback(c, tri_cb, s); s->cb_on = 1; }
        else { fp_set_triangle_stats_callback(c, NULL, b == 2 ? (void *)s : NULL); s->cb_on = 0; }
        s->cb_have_last = 0;
        break;
    }
    case OP_WRITE_COUNTER: {
        uint8_t b = rd_u8(r);
        check_counter(s);
        free(s->counts);
        s->counts = NULL;
        fp_set_write_counter(c, NULL);
        if (b) {
            fp_frame_stats st;
            s->counts = (uint32_t *)calloc((size_t)s->w * s->h, sizeof *s->counts);
            if (!s->counts) abort();
            fp_set_write_counter(c, s->counts);
            get_stats(s, &st);
            s->wc_acc = 0;
            s->wc_base = st.pixels_written;
        }
        break;
    }
    case OP_FAST_PATHS: {
        int on = (int)(int8_t)rd_u8(r);
        fp_set_fast_paths(c, s->var.no_fast ? 0 : on);
        break;
    }
    case OP_GET_ERROR: {
        fp_enum code = (fp_enum)rd_int(r);
        const char *m = fp_get_error_message(c);
        check_string(m, "fp_get_error_message");
        hash_str(&s->hash, m);
        {
            fp_enum e = fp_get_error(c);
            hash_u64(&s->hash, e);
            check_string(fp_error_string(e), "fp_error_string");
        }
        check_string(fp_get_error_message(c), "fp_get_error_message after clear");
        FZ_CHECK(fp_get_error(c) == FP_NO_ERROR, "fp_get_error did not clear", 0, 0);
        check_string(fp_error_string(code), "fp_error_string");
        break;
    }
    case OP_SPAN_NAME: {
        const char *n = fp_current_span_name(c);
        check_string(n, "fp_current_span_name");
        /* per-fragment operations (fog, blending, alpha test, colour
         * mask) have one span, fragment.c's, with or without fast paths */
        if (s->var.no_fast)
            FZ_CHECK(strcmp(n, "generic") == 0 || strcmp(n, "fragment") == 0,
                     "fast paths off but span is not generic", 0, 0);
        break;
    }
    case OP_BUFFERS: {
        int w = -1, h = -1, st = -1;
        uint8_t *cb = fp_color_buffer(c, &w, &h, &st);
        FZ_CHECK(cb == s->color && w == s->w && h == s->h && st == s->stride,
                 "fp_color_buffer changed", w, h);
        FZ_CHECK(fp_color_buffer(c, NULL, NULL, NULL) == s->color, "fp_color_buffer(NULL...)", 0, 0);
        FZ_CHECK(fp_depth_buffer(c) != NULL, "fp_depth_buffer", 0, 0);
        break;
    }
    case OP_NULL_CTX: op_null_ctx(s); break;
    case OP_QUICK_TRI: op_quick_tri(s); break;
    case OP_SPECULAR_MODE: {
        fp_enum m = rd_enum(r, fz_specular_modes);
#ifdef FP_SPECULAR_POWER_TABLE
        fp_specular_mode(c, m);
#else
        (void)m;
#endif
        break;
    }
    case OP_TOLERANCE: {
        float t = rd_float(r);
#ifdef FP_SPECULAR_POWER_TABLE
        fp_tolerance(c, t);
#else
        (void)t;
#endif
        break;
    }
    default: step_raster_state(s, op % OP_COUNT); break;
    }
    if (draws) draw_post(s);
    check_canary(s);
    if (fz_trace) {
        uint64_t h = s->hash;
        fp_frame_stats st;
        int y;
        memset(&st, 0, sizeof st);
        fp_get_stats(s->ctx, &st);
        hash_stats(s, &st);
        for (y = 0; y < s->h; y++)
            hash_bytes(&s->hash, s->color + (size_t)y * s->stride, 4 * (size_t)s->w);
        fprintf(stderr, "    -> state %016llx (covered %llu)\n",
                (unsigned long long)s->hash, (unsigned long long)st.covered);
        s->hash = h;
    }
    return 1;
}

static uint64_t run(const uint8_t *data, size_t size, fz_variant var)
{
    fz_state s;
    uint8_t w, h, cf;
    int n;
    memset(&s, 0, sizeof s);
    s.r.p = data; s.r.n = size;
    s.var = var;
    s.hash = 0xcbf29ce484222325ull;
    (void)rd_u8(&s.r);                       /* flags */
    w = rd_u8(&s.r); h = rd_u8(&s.r); cf = rd_u8(&s.r);
    s.r.eof = 0;
    create_ctx(&s, w, h, cf);
    for (n = 0; n < FZ_MAX_COMMANDS; n++) {
        fp_frame_stats st;
        if (!step(&s)) break;
        memset(&st, 0, sizeof st);
        fp_get_stats(s.ctx, &st);
        if (s.covered_acc + st.covered > FZ_MAX_COVERED) break;
    }
    destroy_ctx(&s);
    return s.hash;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const fz_variant plain = { 0, 0, 0 };
    if (fz_trace < 0) fz_trace = getenv("FUZZ_TRACE") != NULL;
    if (size > 0 && (data[0] & 1)) {
        static const fz_variant vars[5] = {
            { FP_TRAVERSAL_CWH, 0, 0 }, { FP_TRAVERSAL_BBOX, 0, 0 },
            { FP_TRAVERSAL_PINEDA, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }
        };
        static const char *names[5] = { "CWH", "BBOX", "PINEDA", "no fast paths",
                                         "scalar spans" };
        uint64_t h0;
        int v;
        if (fz_trace) fprintf(stderr, "variant %s\n", names[0]);
        h0 = run(data, size, vars[0]);
        for (v = 1; v < 5; v++) {
            uint64_t hv;
            if (fz_trace) fprintf(stderr, "variant %s\n", names[v]);
            hv = run(data, size, vars[v]);
            if (hv != h0) {
                fprintf(stderr, "fuzz_api: differential mismatch: %s vs %s\n",
                        names[0], names[v]);
                abort();
            }
        }
    } else {
        (void)run(data, size, plain);
    }
    return 0;
}
