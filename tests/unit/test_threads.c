/*
 * test_threads.c - threads change nothing but the time.
 *
 * Scenes: the scene library's built-in scenes at 300x200 (tiles cut
 * through the image's edges), the shared meshes at 512x512 when the build
 * has VTK and FASTPHONG_SHARED_DATA points at them, and a frame that
 * changes state between draws (material, depth function, viewport) without
 * fp_finish.  Modes: flat, Gouraud, Phong, fast Phong, error-bounded fast
 * Phong; traversals CWH, Pineda and bounding box.  For 2, 3 and 8 threads
 * against 1 the test asserts byte-identical colour and depth buffers,
 * identical frame statistics apart from visits, and one per-triangle
 * record per triangle in the same order with the same covered, written,
 * depth-rejected, exact and quadratics counts and bounding box.  It also
 * checks the API: fp_threads(ctx, -1) is FP_INVALID_VALUE,
 * fp_threads(ctx, 0) picks at least one, and queued triangles are drawn by
 * fp_color_buffer, fp_depth_buffer and fp_get_stats.
 * Indexed calls (fp_draw_elements, whose triangles are assembled,
 * clipped and set up on the pool): a triangle strip, a fan, a polygon
 * and indexed triangles with culling, each of several batches, crossing
 * every side of the view volume, with and without a NaN vertex: the same
 * images, frame statistics (geometry counts included), records and error
 * as on one thread, and without a per-triangle callback the same frame
 * statistics, visits included, as with one.
 * Without a per-triangle callback, the scenes again (images and frame
 * statistics).  Submission order: 6000 overlapping triangles at one depth
 * (several batches, many chunks), under LESS (the first drawn keeps a
 * pixel) and without a depth test (the last), in one call and in three
 * (fp_draw_elements, fp_begin/fp_end, fp_draw_elements).
 * One thread, large triangles (queued and drawn in bands of rows) among
 * small ones, with state and polygon-mode changes between calls, at
 * three widths: the same images and frame statistics as drawn one
 * traversal each (with a per-triangle callback), and more visits (the
 * bands ran).
 * Polygon modes: filled front faces among back faces drawn as lines or
 * as points, overlapping without a depth test, in one call: the same
 * image on 2 and 3 threads as on one (the lines and points in order with
 * the filled faces).
 * Small flushes (fp_finish after every 1, 5, 31 or 33 triangles of
 * fp_begin/fp_end, the first three set up and drawn on the calling thread
 * alone): the same images, statistics and records at 2, 3 and 8 threads.
 * FPT_QUICK=1 (the ThreadSanitizer build in .ci/run) keeps two modes,
 * Gouraud and error-bounded fast Phong (without a callback at 3 threads
 * only), of the indexed calls the ones with a NaN vertex at 2 and 3
 * threads, and of the order cases LESS at 3 threads.
 * FASTPHONG_TEST_SCALE below 1 (the ASan+UBSan build in .ci/run) compares
 * each scene, mode, traversal and state-change variant with one of the
 * three thread counts instead of all three, in rotation, so that every
 * mode and every traversal still runs at 2, 3 and 8 threads.
 */
#include "fastphong.h"
#include "scene.h"
#include "fptest.h"
#include "fptest_mesh.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

typedef struct rec {
    uint32_t covered, written, rejected, exact, quads;
    int32_t bbox[4];
} rec;

typedef struct log_t { rec *r; long n, cap; } log_t;

static void on_tri(void *user, const fp_triangle_stats *s)
{
    log_t *l = (log_t *)user;
    if (l->n == l->cap) {
        long cap = l->cap ? 2 * l->cap : 1024;
        rec *p = (rec *)realloc(l->r, (size_t)cap * sizeof *p);
        if (!p) return;
        l->r = p;
        l->cap = cap;
    }
    l->r[l->n].covered = s->covered;
    l->r[l->n].written = s->written;
    l->r[l->n].rejected = s->depth_rejected;
    l->r[l->n].exact = s->exact;
    l->r[l->n].quads = s->quadratics;
    memcpy(l->r[l->n].bbox, s->bbox, sizeof s->bbox);
    l->n++;
}

typedef struct image {
    unsigned char *color;
    uint32_t *depth;
    fp_frame_stats st;
    log_t log;
} image;

static const fp_enum shades[5] = { FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG, FP_FASTPHONG };
static const char *const shade_names[5] = { "flat", "gouraud", "phong", "fastphong",
                                            "fastphong-tol1" };
static const fp_enum travs[3] = { FP_TRAVERSAL_CWH, FP_TRAVERSAL_PINEDA, FP_TRAVERSAL_BBOX };
static const char *const trav_names[3] = { "cwh", "pineda", "bbox" };

/* A frame with state changes between draws and no fp_finish until the
 * buffers are read. */
static void draw_changing(fp_context *ctx, const fp_scene *sc, int w, int h)
{
    static const float red[4] = { 0.9f, 0.1f, 0.1f, 1.0f };
    fp_scene_draw(ctx, sc);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_DIFFUSE, red);
    fp_depth_func(ctx, FP_LEQUAL);
    fp_viewport(ctx, w / 4, h / 4, w / 2, h / 2);
    fp_scene_draw(ctx, sc);
    fp_depth_mask(ctx, 0);
    fp_viewport(ctx, -w / 3, 0, w, h);
    fp_scene_draw(ctx, sc);
}

static void render(const fp_scene *sc, int w, int h, int si, int ti, int threads,
                   int changing, int with_log, image *out)
{
    fp_context *ctx = fp_context_create(NULL, w, h, 0, NULL);
    memset(out, 0, sizeof *out);
    fp_threads(ctx, threads);
    fp_scene_apply(ctx, sc, w, h, shades[si]);
    if (si == 4) fp_tolerance(ctx, 1.0f);
    fp_traversal(ctx, travs[ti]);
    if (with_log) fp_set_triangle_stats_callback(ctx, on_tri, &out->log);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    if (changing) draw_changing(ctx, sc, w, h);
    else fp_scene_draw(ctx, sc);
    /* no fp_finish: reading the buffers draws the queue */
    out->color = (unsigned char *)malloc((size_t)w * h * 4);
    out->depth = (uint32_t *)malloc((size_t)w * h * 4);
    memcpy(out->color, fp_color_buffer(ctx, NULL, NULL, NULL), (size_t)w * h * 4);
    memcpy(out->depth, fp_depth_buffer(ctx), (size_t)w * h * 4);
    fp_get_stats(ctx, &out->st);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "render: error %s", fp_get_error_message(ctx));
    fp_context_destroy(ctx);
}

static void image_free(image *im)
{
    free(im->color);
    free(im->depth);
    free(im->log.r);
}

/* The images and the frame statistics apart from visits. */
static void compare_frame(const char *what, const image *a, const image *b, int w, int h)
{
    FPT_CHECK(memcmp(a->color, b->color, (size_t)w * h * 4) == 0, "%s: colour differs", what);
    FPT_CHECK(memcmp(a->depth, b->depth, (size_t)w * h * 4) == 0, "%s: depth differs", what);
    FPT_CHECK(a->st.covered == b->st.covered && a->st.pixels_written == b->st.pixels_written &&
              a->st.depth_rejected == b->st.depth_rejected &&
              a->st.triangles_rasterized == b->st.triangles_rasterized &&
              a->st.triangles_culled == b->st.triangles_culled &&
              a->st.triangles_degenerate == b->st.triangles_degenerate &&
              a->st.fastphong_fallbacks == b->st.fastphong_fallbacks &&
              a->st.fastphong_small == b->st.fastphong_small,
              "%s: frame statistics differ (covered %llu/%llu written %llu/%llu)", what,
              (unsigned long long)a->st.covered, (unsigned long long)b->st.covered,
              (unsigned long long)a->st.pixels_written, (unsigned long long)b->st.pixels_written);
}

/* compare_frame, and the same per-triangle records. */
static void compare(const char *what, const image *a, const image *b, int w, int h)
{
    long i;
    int same_log = a->log.n == b->log.n;
    compare_frame(what, a, b, w, h);
    FPT_CHECK(same_log && (uint64_t)a->log.n == a->st.triangles_rasterized,
              "%s: %ld and %ld triangle records (%llu rasterized)", what, a->log.n, b->log.n,
              (unsigned long long)a->st.triangles_rasterized);
    if (!same_log) return;
    for (i = 0; i < a->log.n; i++) {
        const rec *p = &a->log.r[i], *q = &b->log.r[i];
        if (memcmp(p, q, sizeof *p) != 0) {
            FPT_CHECK(0, "%s: triangle %ld: covered %u/%u written %u/%u rejected %u/%u exact %u/%u",
                      what, i, p->covered, q->covered, p->written, q->written, p->rejected,
                      q->rejected, p->exact, q->exact);
            return;
        }
    }
}

static void scene_case(const char *name, const fp_scene *sc, int w, int h, int all_travs)
{
    static const int counts[3] = { 2, 3, 8 };
    const char *q = getenv("FPT_QUICK");
    int quick = q && q[0] && strcmp(q, "0") != 0;
    int si, ti, k, c;
    for (c = 0; c < 2; c++)
        for (si = 0; si < 5; si++)
            for (ti = 0; ti < (all_travs ? 3 : 1); ti++) {
                if (quick && si != 1 && si != 4) continue;
                image one;
                render(sc, w, h, si, ti, 1, c, 1, &one);
                FPT_CHECK(one.st.covered > 0, "%s: nothing drawn", name);
                for (k = 0; k < 3; k++) {
                    image many;
                    char what[160];
                    if (fpt_scale() < 1.0 && k != (si + ti + c) % 3) continue;
                    snprintf(what, sizeof what, "%s %s %s%s, %d threads", name, shade_names[si],
                             trav_names[ti], c ? " with state changes" : "", counts[k]);
                    render(sc, w, h, si, ti, counts[k], c, 1, &many);
                    compare(what, &one, &many, w, h);
                    image_free(&many);
                    /* without a per-triangle callback (set-up in the tile
                     * that draws a triangle inside one tile) */
                    if (quick && counts[k] != 3) continue;
                    strncat(what, ", no callback", sizeof what - strlen(what) - 1);
                    render(sc, w, h, si, ti, counts[k], c, 0, &many);
                    compare_frame(what, &one, &many, w, h);
                    image_free(&many);
                }
                image_free(&one);
            }
}

/* ---- indexed calls: strips, fans, polygons, clipping, a bad vertex ---- */

/* Many triangles (several batches), overlapping in depth, crossing the
 * view volume's sides and its near and far planes, with per-vertex
 * colours; bad: one position is NaN (its triangles are dropped). */
typedef struct ix_mesh {
    fp_enum mode;
    int nv, count, cull;
    float *pos, *col;
    unsigned *idx;
} ix_mesh;

static unsigned ix_rand(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return (*s >> 8) & 0xffffu;
}

static void ix_make(ix_mesh *m, fp_enum mode, int bad)
{
    unsigned seed = 7u + (unsigned)mode;
    int i;
    m->mode = mode;
    m->cull = mode == FP_TRIANGLES;
    m->nv = mode == FP_POLYGON ? 2000 : (mode == FP_TRIANGLES ? 2000 : 9000);
    m->count = mode == FP_TRIANGLES ? 3 * 3000 : m->nv;
    m->pos = (float *)malloc(sizeof(float) * 3 * (size_t)m->nv);
    m->col = (float *)malloc(sizeof(float) * 4 * (size_t)m->nv);
    m->idx = mode == FP_TRIANGLES ? (unsigned *)malloc(sizeof(unsigned) * (size_t)m->count) : NULL;
    for (i = 0; i < m->nv; i++) {
        float *p = m->pos + 3 * i, *c = m->col + 4 * i;
        double a, r;
        switch (mode) {
        case FP_TRIANGLE_STRIP:   /* a spiral band, 14 turns */
            a = i * 0.01; r = (i & 1) ? 1.3 : 0.3;
            p[0] = (float)(r * cos(a)); p[1] = (float)(r * sin(a));
            p[2] = (float)(1.2 * sin(i * 0.013));
            break;
        case FP_TRIANGLE_FAN:     /* 7 turns around an off-centre point */
            if (i == 0) { p[0] = 0.1f; p[1] = 0.05f; p[2] = 0.0f; break; }
            a = i * 0.005; r = 1.2 + 0.3 * sin(i * 0.05);
            p[0] = (float)(r * cos(a)); p[1] = (float)(r * sin(a));
            p[2] = (float)(1.1 * sin(i * 0.02));
            break;
        case FP_POLYGON:          /* a convex ring, tilted in depth */
            a = i * 6.283185307179586 / m->nv;
            p[0] = (float)(1.1 * cos(a)); p[1] = (float)(1.1 * sin(a));
            p[2] = (float)(1.3 * cos(a));
            break;
        default:                  /* random triangles, many over several tiles */
            p[0] = (float)(ix_rand(&seed) / 65535.0 * 2.6 - 1.3);
            p[1] = (float)(ix_rand(&seed) / 65535.0 * 2.6 - 1.3);
            p[2] = (float)(ix_rand(&seed) / 65535.0 * 2.4 - 1.2);
            break;
        }
        c[0] = (float)(ix_rand(&seed) / 65535.0); c[1] = (float)(ix_rand(&seed) / 65535.0);
        c[2] = (float)(ix_rand(&seed) / 65535.0); c[3] = 1.0f;
    }
    if (m->idx) {
        for (i = 0; i < m->count; i++) {
            /* mostly near neighbours (small triangles), some far apart */
            unsigned base = (unsigned)(i / 3) % (unsigned)m->nv;
            unsigned off = ix_rand(&seed) % 16u == 0 ? ix_rand(&seed) : ix_rand(&seed) % 5u;
            m->idx[i] = (base + off) % (unsigned)m->nv;
        }
    }
    if (bad) m->pos[3 * (m->nv / 2) + 1] = NAN;
}

static void ix_free(ix_mesh *m)
{
    free(m->pos);
    free(m->col);
    free(m->idx);
}

/* A w x h context on the given threads, orthographic [-1,1]^3, Gouraud,
 * cleared, statistics reset; depth: depth test LESS; cull: back faces
 * culled; with_log: per-triangle records into out. */
static fp_context *ix_context(int threads, int depth, int cull, int with_log, int w, int h,
                              image *out)
{
    fp_context *ctx = fp_context_create(NULL, w, h, 0, NULL);
    memset(out, 0, sizeof *out);
    fp_threads(ctx, threads);
    fp_viewport(ctx, 0, 0, w, h);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_load_identity(ctx);
    fp_ortho(ctx, -1, 1, -1, 1, -1, 1);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_load_identity(ctx);
    if (depth) {
        fp_enable(ctx, FP_DEPTH_TEST);
        fp_depth_func(ctx, FP_LESS);
    }
    if (cull) fp_enable(ctx, FP_CULL_FACE);
    fp_shade_model(ctx, FP_SMOOTH);
    if (with_log) fp_set_triangle_stats_callback(ctx, on_tri, &out->log);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_reset_stats(ctx);
    return ctx;
}

/* The buffers and statistics into out; the context destroyed. */
static void ix_read_back(fp_context *ctx, int w, int h, image *out)
{
    out->color = (unsigned char *)malloc((size_t)w * h * 4);
    out->depth = (uint32_t *)malloc((size_t)w * h * 4);
    memcpy(out->color, fp_color_buffer(ctx, NULL, NULL, NULL), (size_t)w * h * 4);
    memcpy(out->depth, fp_depth_buffer(ctx), (size_t)w * h * 4);
    fp_get_stats(ctx, &out->st);
    fp_context_destroy(ctx);
}

static void ix_render(const ix_mesh *m, int threads, int with_log, int w, int h, image *out,
                      fp_enum *err)
{
    fp_context *ctx = ix_context(threads, 1, m->cull, with_log, w, h, out);
    fp_draw_elements(ctx, m->mode, m->nv, m->pos, NULL, m->col, m->count, m->idx);
    *err = fp_get_error(ctx);
    ix_read_back(ctx, w, h, out);
}

/* Small flushes: the random triangles of the indexed mesh drawn through
 * fp_begin/fp_end in groups of g, each group flushed by fp_finish.  A
 * flush of fewer than 32 triangles is set up on the calling thread alone,
 * and a tile phase with one busy tile drawn there (raster.c); groups of 1,
 * 5 and 31 take that path, 33 the pool's. */
static void small_render(const ix_mesh *m, int group, int threads, int w, int h, image *out)
{
    fp_context *ctx = ix_context(threads, 1, 0, 1, w, h, out);
    int i, n = 600 * 3;   /* 600 of the mesh's triangles */
    for (i = 0; i < n; i += 3 * group) {
        int j;
        fp_begin(ctx, FP_TRIANGLES);
        for (j = i; j < i + 3 * group && j < n; j++) {
            unsigned v = m->idx[j];
            fp_color4fv(ctx, m->col + 4 * v);
            fp_vertex3fv(ctx, m->pos + 3 * v);
        }
        fp_end(ctx);
        fp_finish(ctx);
    }
    ix_read_back(ctx, w, h, out);
}

static void small_flush_cases(void)
{
    static const int groups[4] = { 1, 5, 31, 33 };
    static const int counts[3] = { 2, 3, 8 };
    const int w = 300, h = 200;
    ix_mesh m;
    int g, k;
    ix_make(&m, FP_TRIANGLES, 0);
    for (g = 0; g < 4; g++) {
        image one;
        small_render(&m, groups[g], 1, w, h, &one);
        FPT_CHECK(one.st.covered > 1000 && one.log.n > 100, "small flushes of %d: covered %llu, "
                  "%ld records", groups[g], (unsigned long long)one.st.covered, one.log.n);
        for (k = 0; k < 3; k++) {
            image many;
            char what[96];
            snprintf(what, sizeof what, "flushes of %d triangles, %d threads", groups[g],
                     counts[k]);
            small_render(&m, groups[g], counts[k], w, h, &many);
            compare(what, &one, &many, w, h);
            image_free(&many);
        }
        image_free(&one);
    }
    ix_free(&m);
}

static void indexed_cases(void)
{
    static const fp_enum modes[4] = { FP_TRIANGLE_STRIP, FP_TRIANGLE_FAN, FP_POLYGON,
                                      FP_TRIANGLES };
    static const char *const mode_names[4] = { "strip", "fan", "polygon", "triangles" };
    static const int counts[3] = { 2, 3, 8 };
    const int w = 300, h = 200;
    const char *q = getenv("FPT_QUICK");
    int quick = q && q[0] && strcmp(q, "0") != 0;
    int mi, bad, k;
    for (mi = 0; mi < 4; mi++)
        for (bad = quick; bad < 2; bad++) {
            ix_mesh m;
            image one, many, nolog;
            fp_enum e1, en, e0;
            ix_make(&m, modes[mi], bad);
            ix_render(&m, 1, 1, w, h, &one, &e1);
            FPT_CHECK(one.st.covered > 1000 && one.st.triangles_clipped > 0 &&
                      (modes[mi] == FP_TRIANGLE_FAN || one.st.triangles_outside > 0),
                      "indexed %s: covered %llu, clipped %llu, outside %llu", mode_names[mi],
                      (unsigned long long)one.st.covered,
                      (unsigned long long)one.st.triangles_clipped,
                      (unsigned long long)one.st.triangles_outside);
            FPT_CHECK(e1 == (bad ? FP_INVALID_VALUE : FP_NO_ERROR), "indexed %s%s: error 0x%x",
                      mode_names[mi], bad ? " with a NaN" : "", e1);
            FPT_CHECK(!bad || one.st.triangles_dropped > 0, "indexed %s: nothing dropped",
                      mode_names[mi]);
            for (k = 0; k < (quick ? 2 : 3); k++) {
                char what[160];
                snprintf(what, sizeof what, "indexed %s%s, %d threads", mode_names[mi],
                         bad ? " with a NaN" : "", counts[k]);
                ix_render(&m, counts[k], 1, w, h, &many, &en);
                compare(what, &one, &many, w, h);
                FPT_CHECK(en == e1, "%s: error 0x%x, 1 thread 0x%x", what, en, e1);
                FPT_CHECK(many.st.triangles_in == one.st.triangles_in &&
                          many.st.triangles_clipped == one.st.triangles_clipped &&
                          many.st.triangles_outside == one.st.triangles_outside &&
                          many.st.triangles_dropped == one.st.triangles_dropped,
                          "%s: geometry counts differ (in %llu/%llu clipped %llu/%llu "
                          "outside %llu/%llu dropped %llu/%llu)", what,
                          (unsigned long long)many.st.triangles_in,
                          (unsigned long long)one.st.triangles_in,
                          (unsigned long long)many.st.triangles_clipped,
                          (unsigned long long)one.st.triangles_clipped,
                          (unsigned long long)many.st.triangles_outside,
                          (unsigned long long)one.st.triangles_outside,
                          (unsigned long long)many.st.triangles_dropped,
                          (unsigned long long)one.st.triangles_dropped);
                /* without a per-triangle callback the frame statistics are
                 * the workers' totals: the same figures, visits included */
                ix_render(&m, counts[k], 0, w, h, &nolog, &e0);
                FPT_CHECK(memcmp(&nolog.st, &many.st, sizeof nolog.st) == 0 && e0 == en,
                          "%s: frame statistics without a callback differ (visited %llu/%llu, "
                          "written %llu/%llu)", what, (unsigned long long)nolog.st.visited,
                          (unsigned long long)many.st.visited,
                          (unsigned long long)nolog.st.pixels_written,
                          (unsigned long long)many.st.pixels_written);
                FPT_CHECK(memcmp(nolog.color, many.color, (size_t)w * h * 4) == 0,
                          "%s: colour differs without a callback", what);
                image_free(&many);
                image_free(&nolog);
            }
            image_free(&one);
            ix_free(&m);
        }
}

/* ---- submission order: equal depths, chunks and batches ---- */

/* n triangles with their own flat colour at one depth, overlapping: small
 * ones (inside one tile mostly) and, one in eight, large ones over many
 * tiles.  Under LESS the first triangle drawn at a pixel keeps it, without
 * a depth test the last: both images depend on the order of every pair. */
#define ORD_N 6000
static void ord_make(float *pos, float *col, unsigned seed)
{
    int i, v;
    for (i = 0; i < ORD_N; i++) {
        double cx = ix_rand(&seed) / 65535.0 * 2.2 - 1.1, cy = ix_rand(&seed) / 65535.0 * 2.2 - 1.1;
        double r = i % 8 == 0 ? 0.5 : 0.03;
        for (v = 0; v < 3; v++) {
            double a = (ix_rand(&seed) / 65535.0 + v) * 2.0943951023931953;
            float *p = pos + 9 * i + 3 * v, *c = col + 12 * i + 4 * v;
            p[0] = (float)(cx + r * cos(a));
            p[1] = (float)(cy + r * sin(a));
            p[2] = 0.25f;
            c[0] = (float)((i & 31) / 31.0);
            c[1] = (float)(((i >> 5) & 31) / 31.0);
            c[2] = (float)(((i >> 10) & 7) / 7.0);
            c[3] = 1.0f;
        }
    }
}

/* depth: LESS, else no depth test; mixed: the triangles in three calls,
 * fp_draw_elements, fp_begin/fp_end (queued), fp_draw_elements */
static void ord_render(const float *pos, const float *col, int threads, int depth, int mixed,
                       int w, int h, image *out)
{
    fp_context *ctx = ix_context(threads, depth, 0, 0, w, h, out);
    int i, third = ORD_N / 3;
    if (!mixed) {
        fp_draw_elements(ctx, FP_TRIANGLES, 3 * ORD_N, pos, NULL, col, 3 * ORD_N, NULL);
    } else {
        fp_draw_elements(ctx, FP_TRIANGLES, 3 * third, pos, NULL, col, 3 * third, NULL);
        fp_begin(ctx, FP_TRIANGLES);
        for (i = 3 * third; i < 6 * third; i++) {
            fp_color4f(ctx, col[4 * i], col[4 * i + 1], col[4 * i + 2], col[4 * i + 3]);
            fp_vertex3f(ctx, pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
        }
        fp_end(ctx);
        fp_draw_elements(ctx, FP_TRIANGLES, 3 * (ORD_N - 2 * third), pos + 9 * 2 * third, NULL,
                         col + 12 * 2 * third, 3 * (ORD_N - 2 * third), NULL);
    }
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "order: error %s", fp_get_error_message(ctx));
    ix_read_back(ctx, w, h, out);
}

static void order_cases(void)
{
    static const int counts[3] = { 2, 3, 8 };
    const int w = 300, h = 200;
    const char *q = getenv("FPT_QUICK");
    int quick = q && q[0] && strcmp(q, "0") != 0;
    float *pos = (float *)malloc(sizeof(float) * 9 * ORD_N);
    float *col = (float *)malloc(sizeof(float) * 12 * ORD_N);
    int depth, mixed, k;
    image first, last;
    ord_make(pos, col, 99u);
    ord_render(pos, col, 1, 1, 0, w, h, &first);
    ord_render(pos, col, 1, 0, 0, w, h, &last);
    FPT_CHECK(first.st.depth_rejected > 10000 &&
              memcmp(first.color, last.color, (size_t)w * h * 4) != 0,
              "order: no overlap (%llu depth-rejected)", (unsigned long long)first.st.depth_rejected);
    image_free(&first);
    image_free(&last);
    for (depth = quick; depth < 2; depth++)
        for (mixed = 0; mixed < 2; mixed++) {
            image one;
            ord_render(pos, col, 1, depth, mixed, w, h, &one);
            for (k = quick; k < (quick ? 2 : 3); k++) {
                image many;
                char what[160];
                snprintf(what, sizeof what, "order, %s%s, %d threads",
                         depth ? "equal depths under LESS" : "no depth test",
                         mixed ? ", three calls (indexed, begin/end, indexed)" : "", counts[k]);
                ord_render(pos, col, counts[k], depth, mixed, w, h, &many);
                compare_frame(what, &one, &many, w, h);
                image_free(&many);
            }
            image_free(&one);
        }
    free(pos);
    free(col);
}

/* ---- one thread, large triangles in bands ---- */

/* Large triangles over one another (a box of 16384 pixels or more: one
 * thread queues them and draws the call in bands of rows), small ones
 * between them, a depth-function change and a polygon mode of lines
 * between calls, Gouraud and flat, under LESS; drawn with a per-triangle
 * callback (each triangle one traversal, as it comes) and without. */
static void large_render(int with_log, int w, int h, image *out)
{
    fp_context *ctx = fp_context_create(NULL, w, h, 0, NULL);
    unsigned seed = 7;
    int l, i, k;
    memset(out, 0, sizeof *out);
    fp_threads(ctx, 1);
    if (with_log) fp_set_triangle_stats_callback(ctx, on_tri, &out->log);
    fp_enable(ctx, FP_DEPTH_TEST);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    for (l = 0; l < 4; l++) {
        fp_shade_model(ctx, l & 1 ? FP_FLAT : FP_SMOOTH);
        fp_depth_func(ctx, l == 2 ? FP_LEQUAL : FP_LESS);
        fp_polygon_mode(ctx, FP_FRONT_AND_BACK, l == 3 ? FP_LINE : FP_FILL);
        fp_begin(ctx, FP_TRIANGLES);
        /* a tall sliver leaning across the image (its top vertex's column
         * lies outside its lower rows) and a layer over most of it */
        fp_color3f(ctx, 1, 0.2f * (float)l, 0); fp_vertex3f(ctx, -0.95f, 0.95f, 0.1f * (float)l - 0.5f);
        fp_color3f(ctx, 0, 1, 0.3f); fp_vertex3f(ctx, 0.9f, -0.95f, 0.2f);
        fp_color3f(ctx, 0, 0, 1); fp_vertex3f(ctx, 0.6f, -0.95f, -0.3f);
        for (i = 0; i < 40; i++) {   /* small ones between the large */
            float cx = (float)(ix_rand(&seed) % 1000) / 500.0f - 1.0f;
            float cy = (float)(ix_rand(&seed) % 1000) / 500.0f - 1.0f;
            for (k = 0; k < 3; k++) {
                fp_color3f(ctx, (float)k / 2.0f, 0.5f, (float)(i % 5) / 4.0f);
                fp_vertex3f(ctx, cx + 0.05f * (float)(k == 1), cy + 0.05f * (float)(k == 2),
                            (float)(ix_rand(&seed) % 1000) / 1000.0f - 0.5f);
            }
        }
        fp_color3f(ctx, 0.5f, 0.5f, 0.5f);
        fp_vertex3f(ctx, -0.9f, -0.9f, 0.3f - 0.2f * (float)l);
        fp_vertex3f(ctx, 0.9f, -0.8f, 0.3f - 0.2f * (float)l);
        fp_color3f(ctx, 0.9f, 0.1f, 0.4f);
        fp_vertex3f(ctx, 0.1f, 0.9f, -0.2f * (float)l);
        fp_end(ctx);
    }
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "large_render: %s", fp_get_error_message(ctx));
    ix_read_back(ctx, w, h, out);
}

static void large_cases(void)
{
    static const int sizes[3][2] = { { 300, 200 }, { 1000, 130 }, { 2100, 40 } };
    int i;
    for (i = 0; i < 3; i++) {
        const int w = sizes[i][0], h = sizes[i][1];
        image now, bands;
        char what[96];
        snprintf(what, sizeof what, "one thread, large triangles in bands, %dx%d", w, h);
        large_render(1, w, h, &now);
        large_render(0, w, h, &bands);
        compare_frame(what, &now, &bands, w, h);
        /* the bands did run: the sliver's lower bands start in its top
         * vertex's column, outside it, and walk to it */
        FPT_CHECK(bands.st.visited > now.st.visited, "%s: visits %llu, one traversal each %llu",
                  what, (unsigned long long)bands.st.visited, (unsigned long long)now.st.visited);
        FPT_CHECK(now.st.pixels_written > (uint64_t)w * h / 2, "%s: %llu pixels written", what,
                  (unsigned long long)now.st.pixels_written);
        image_free(&now);
        image_free(&bands);
    }
}

/* ---- polygon modes: filled faces among lines and points, in order ---- */

/* Front faces filled, back faces as lines (or points), overlapping without
 * a depth test, so that the image holds the drawing order: the same
 * bytes on n threads as on one. */
static void polymode_render(int threads, fp_enum back, image *out)
{
    fp_context *ctx = fp_context_create(NULL, 96, 64, 0, NULL);
    int i;
    memset(out, 0, sizeof *out);
    fp_threads(ctx, threads);
    fp_polygon_mode(ctx, FP_BACK, back);
    fp_point_size(ctx, 3);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_begin(ctx, FP_TRIANGLES);
    for (i = 0; i < 300; i++) {
        float o = (float)(i % 11) * 0.1f - 0.5f;
        fp_color3f(ctx, (float)(i & 1), (float)((i >> 1) & 1), (float)(i % 3) / 2.0f);
        fp_vertex3f(ctx, -0.8f + o, -0.8f, 0);
        if (i & 1) {   /* counter-clockwise: front, filled */
            fp_vertex3f(ctx, 0.8f + o, -0.7f, 0);
            fp_vertex3f(ctx, o, 0.8f, 0);
        } else {       /* clockwise: back, lines or points */
            fp_vertex3f(ctx, o, 0.8f, 0);
            fp_vertex3f(ctx, 0.8f + o, -0.7f, 0);
        }
    }
    fp_end(ctx);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "polymode_render: %s", fp_get_error_message(ctx));
    ix_read_back(ctx, 96, 64, out);
}

static void polymode_cases(void)
{
    static const fp_enum backs[2] = { FP_LINE, FP_POINT };
    int b, n;
    for (b = 0; b < 2; b++) {
        image one;
        polymode_render(1, backs[b], &one);
        for (n = 2; n <= 3; n++) {
            image many;
            char what[80];
            snprintf(what, sizeof what, "filled fronts, %s backs, %d threads",
                     b ? "point" : "line", n);
            polymode_render(n, backs[b], &many);
            FPT_CHECK(memcmp(one.color, many.color, (size_t)96 * 64 * 4) == 0,
                      "%s: colour differs", what);
            image_free(&many);
        }
        image_free(&one);
    }
}

static void api_checks(void)
{
    fp_context *ctx = fp_context_create(NULL, 64, 64, 0, NULL);
    fp_frame_stats st;
    const unsigned char *px;
    fp_threads(ctx, -1);
    FPT_CHECK(fp_get_error(ctx) == FP_INVALID_VALUE, "fp_threads(-1) not FP_INVALID_VALUE");
    fp_threads(ctx, FP_MAX_THREADS + 1);
    FPT_CHECK(fp_get_error(ctx) == FP_INVALID_VALUE, "fp_threads(max+1) not FP_INVALID_VALUE");
    fp_threads(ctx, 0);
    FPT_CHECK(fp_get_threads(ctx) >= 1, "fp_threads(0): %d threads", fp_get_threads(ctx));
    fp_threads(ctx, 4);
    FPT_CHECK(fp_get_threads(ctx) == 4, "fp_threads(4): %d threads", fp_get_threads(ctx));
    fp_begin(ctx, FP_TRIANGLES);
    fp_threads(ctx, 2);
    FPT_CHECK(fp_get_error(ctx) == FP_INVALID_OPERATION, "fp_threads inside begin/end accepted");
    fp_color3f(ctx, 1, 0, 0);
    fp_vertex3f(ctx, -1, -1, 0);
    fp_vertex3f(ctx, 1, -1, 0);
    fp_vertex3f(ctx, 0, 1, 0);
    fp_end(ctx);
    fp_get_stats(ctx, &st);
    FPT_CHECK(st.triangles_rasterized == 1 && st.pixels_written > 1000,
              "fp_get_stats before fp_finish: %llu triangles, %llu pixels",
              (unsigned long long)st.triangles_rasterized, (unsigned long long)st.pixels_written);
    px = fp_color_buffer(ctx, NULL, NULL, NULL);
    FPT_CHECK(px[4 * (32 * 64 + 32)] == 255, "centre pixel not drawn: %d", px[4 * (32 * 64 + 32)]);
    fp_finish(ctx);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "fp_finish: %s", fp_get_error_message(ctx));
    fp_finish(NULL);
    fp_threads(NULL, 2);
    FPT_CHECK(fp_get_threads(NULL) == 0, "fp_get_threads(NULL)");
    fp_context_destroy(ctx);
}

int main(void)
{
    const char *const *names = fp_scene_builtin_names();
    int i;
    api_checks();
    indexed_cases();
    small_flush_cases();
    order_cases();
    large_cases();
    polymode_cases();
    for (i = 0; names[i]; i++) {
        fp_scene sc;
        if (fp_scene_builtin(names[i], &sc) != 0) continue;
        scene_case(names[i], &sc, 300, 200, 1);
        fp_scene_free(&sc);
    }
#ifdef FASTPHONG_HAVE_VTK
    {
        static const char *meshes[] = { "teapot", "stanford-bunny" };
        for (i = 0; i < 2; i++) {
            fp_scene sc;
            if (fpt_load_shared_mesh("test_threads", meshes[i], 512, &sc) != 0) continue;
            scene_case(meshes[i], &sc, 512, 512, 0);
            fp_scene_free(&sc);
        }
    }
#else
    fprintf(stderr, "test_threads: built without VTK: meshes skipped\n");
#endif
    return fpt_finish("threads");
}
