/*
 * test_scan.c - the traversal's scanline (traverse.c scan) measures a run
 * by stepping its first fp_scan_steps pixels and dividing for the rest,
 * and counts the run's boundary checks at once; with the cycle model on it
 * steps and counts every position (scan_model).  Both must give the spans
 * and the per-triangle counts of one visit per position.
 *
 * 1. White box: 6,000 random triangles (FASTPHONG_TEST_SCALE scales them),
 *    from one pixel to runs of 600 pixels, slivers, vertices on half pixels
 *    (centres exactly on an edge, where a division has no remainder) and
 *    boxes clamped to a tile, through the paper's traversal and
 *    Pineda's, with fp_scan_steps = 2^30 (every position stepped, the
 *    reference) against 0 (every run divided), 1, 3 and 8 (the default):
 *    the same spans in the same order with the same registers' positions,
 *    and the same visited, visited_outside, covered, rows and moves; also
 *    with the runs handed to a batch span function (fp_tri.runs), and
 *    with the cycle model on (its own instantiation, every position
 *    stepped).
 * 2. Through the API: a scene of large random triangles with the cycle
 *    model on (every position stepped) and off: the same per-triangle
 *    visit counts, covered pixels and image.
 */
#include "context.h"
#include "setup.h"
#include "traverse.h"
#include "fptest.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SZ 640
#define MAXSP 4096

typedef struct { int x, y, n, dir; } span_rec;
static span_rec g_sp[MAXSP];
static int g_nsp;

static void rec_span(const fp_fb *fb, fp_tri *t, fp_span *s)
{
    (void)fb; (void)t;
    if (g_nsp < MAXSP) {
        g_sp[g_nsp].x = s->x; g_sp[g_nsp].y = s->y;
        g_sp[g_nsp].n = s->n; g_sp[g_nsp].dir = s->dir;
    }
    g_nsp++;
}

/* The batch form (fp_tri.runs): runs in +x. */
static void rec_runs(const fp_fb *fb, fp_tri *t, const fp_run *r, int nr)
{
    int i;
    (void)fb; (void)t;
    for (i = 0; i < nr; i++, g_nsp++)
        if (g_nsp < MAXSP) {
            g_sp[g_nsp].x = r[i].x; g_sp[g_nsp].y = r[i].y;
            g_sp[g_nsp].n = r[i].n; g_sp[g_nsp].dir = 1;
        }
}

static uint64_t rng = 0x2545f4914f6cdd1dull;
static uint64_t rnd(void)
{
    rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17;
    return rng;
}
static int pick(int n) { return (int)(rnd() % (uint64_t)n); }

typedef struct {
    fp_triangle_stats st;
    int nsp;
    span_rec sp[MAXSP];
} result;

static void traverse(fp_context *ctx, fp_traverse_fn fn, const fp_tri *base, int steps,
                     int batch, result *r)
{
    fp_tri t = *base;
    memset(&t.st, 0, sizeof t.st);
    t.span = rec_span;
    t.runs = batch ? rec_runs : NULL;
    fp_scan_steps = steps;
    g_nsp = 0;
    fn(ctx, &t);
    r->st = t.st;
    r->nsp = g_nsp < MAXSP ? g_nsp : MAXSP;
    memcpy(r->sp, g_sp, (size_t)r->nsp * sizeof g_sp[0]);
}

static int same_counts(const result *a, const result *b)
{
    const fp_triangle_stats *s = &a->st, *t = &b->st;
    return s->visited == t->visited && s->visited_outside == t->visited_outside &&
           s->covered == t->covered && s->rows == t->rows &&
           s->vertical_moves == t->vertical_moves &&
           s->horizontal_moves == t->horizontal_moves && s->ref_outside == t->ref_outside;
}

static int same(const result *a, const result *b)
{
    return same_counts(a, b) && a->nsp == b->nsp &&
           memcmp(a->sp, b->sp, (size_t)a->nsp * sizeof a->sp[0]) == 0;
}

static void white_box(fp_context *ctx, fp_context *mctx)
{
    static result ref, got;
    static const int steps[] = { 0, 1, 3, 8 };
    const fp_traverse_fn fn[2] = { fp_traverse_cwh, fp_traverse_pineda };
    const char *names[2] = { "cwh", "pineda" };
    const int cases = (int)fpt_scaled(6000, 600);
    int i, f, k, long_runs = 0, tris = 0;
    for (i = 0; i < cases; i++) {
        int32_t vx[3], vy[3];
        int scale = 1 << pick(10), cx0 = 0, cy0 = 0, cx1 = SZ - 1, cy1 = SZ - 1;
        int64_t a2;
        fp_tri t;
        for (k = 0; k < 3; k++) {
            vx[k] = (int32_t)(pick(SZ * 256));
            vy[k] = (int32_t)(pick(SZ * 256));
        }
        if (scale < 600) {   /* smaller triangles around vertex 0 */
            for (k = 1; k < 3; k++) {
                vx[k] = vx[0] + (int32_t)(pick(2 * scale * 256 + 1) - scale * 256);
                vy[k] = vy[0] + (int32_t)(pick(2 * scale * 256 + 1) - scale * 256);
            }
        }
        if (pick(6) == 0) {   /* a sliver */
            vx[2] = vx[1] + pick(512) - 256;
            vy[2] = vy[1] + pick(512) - 256;
        }
        if (pick(3) == 0)   /* on half pixels: centres exactly on edges */
            for (k = 0; k < 3; k++) { vx[k] &= ~127; vy[k] &= ~127; }
        if (pick(4) == 0) {   /* the box clamped to a 64-pixel tile */
            cx0 = 64 * pick(SZ / 64); cy0 = 64 * pick(SZ / 64);
            cx1 = cx0 + 63; cy1 = cy0 + 63;
        }
        a2 = (int64_t)(vx[1] - vx[0]) * (vy[2] - vy[0]) - (int64_t)(vx[2] - vx[0]) * (vy[1] - vy[0]);
        if (a2 == 0) continue;
        if (a2 < 0) {   /* counter-clockwise */
            int32_t tx = vx[1], ty = vy[1];
            vx[1] = vx[2]; vy[1] = vy[2]; vx[2] = tx; vy[2] = ty;
        }
        if (!fp_setup_edges(&t, vx, vy, cx0, cy0, cx1, cy1)) continue;
        tris++;
        for (f = 0; f < 2; f++) {
            int b;
            traverse(ctx, fn[f], &t, 1 << 30, 0, &ref);
            for (k = 0; k < ref.nsp; k++) long_runs += ref.sp[k].n > 16;
            /* the cycle model's instantiation steps every position (and
             * shades each pixel itself: its counts only) */
            traverse(mctx, fn[f], &t, 8, 0, &got);
            FPT_CHECK(same_counts(&ref, &got),
                      "triangle %d %s, cycle model: visited %u/%u outside %u/%u covered "
                      "%u/%u moves %u/%u %u/%u ref_outside %u/%u", i, names[f],
                      got.st.visited, ref.st.visited, got.st.visited_outside,
                      ref.st.visited_outside, got.st.covered, ref.st.covered,
                      got.st.vertical_moves, ref.st.vertical_moves, got.st.horizontal_moves,
                      ref.st.horizontal_moves, got.st.ref_outside, ref.st.ref_outside);
            for (b = 0; b < 2; b++)   /* each row to the span function, or batches of runs */
                for (k = 0; k < (int)(sizeof steps / sizeof steps[0]); k++) {
                    traverse(ctx, fn[f], &t, steps[k], b, &got);
                    FPT_CHECK(same(&ref, &got),
                              "triangle %d %s, %d steps%s: visited %u/%u outside %u/%u covered "
                              "%u/%u spans %d/%d", i, names[f], steps[k], b ? ", batch" : "",
                              got.st.visited, ref.st.visited, got.st.visited_outside,
                              ref.st.visited_outside, got.st.covered, ref.st.covered, got.nsp,
                              ref.nsp);
                }
        }
    }
    fp_scan_steps = 8;
    FPT_CHECK(tris > cases * 2 / 3 && long_runs > cases * 2, "only %d of %d triangles, %d runs "
              "over 16 pixels", tris, cases, long_runs);
    fprintf(stderr, "test_scan: %d triangles, %d runs over 16 pixels\n", tris, long_runs);
}

/* ---- 2: cycle model on and off through the API ---------------------------- */

#define NT 300
typedef struct { int n; fp_triangle_stats st[NT + 8]; } rec;

static void on_tri(void *user, const fp_triangle_stats *s)
{
    rec *r = (rec *)user;
    if (r->n < NT + 8) r->st[r->n] = *s;
    r->n++;
}

static void draw(int model, rec *r, uint8_t *img)
{
    fp_context *ctx = fp_context_create(NULL, 256, 256, 0, NULL);
    fp_pipeline_config cfg;
    int i, k;
    uint64_t save = rng;
    rng = 0x9e3779b97f4a7c15ull;
    fp_threads(ctx, 1);
    fp_viewport(ctx, 0, 0, 256, 256);
    fp_enable(ctx, FP_DEPTH_TEST);
    fp_shade_model(ctx, FP_SMOOTH);
    if (model) { fp_pipeline_defaults(&cfg); fp_pipeline_model(ctx, &cfg); }
    r->n = 0;
    fp_set_triangle_stats_callback(ctx, on_tri, r);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_begin(ctx, FP_TRIANGLES);
    for (i = 0; i < NT; i++) {
        for (k = 0; k < 3; k++) {
            fp_color3f(ctx, (float)pick(256) / 255.0f, (float)pick(256) / 255.0f, 0.5f);
            fp_vertex3f(ctx, (float)(pick(4001) - 2000) / 1000.0f,
                        (float)(pick(4001) - 2000) / 1000.0f, (float)(pick(2001) - 1000) / 1000.0f);
        }
    }
    fp_end(ctx);
    fp_finish(ctx);
    memcpy(img, fp_color_buffer(ctx, NULL, NULL, NULL), 256 * 256 * 4);
    fp_context_destroy(ctx);
    rng = save;
}

static void api(void)
{
    static rec a, b;
    static uint8_t ia[256 * 256 * 4], ib[256 * 256 * 4];
    int i, bad = 0;
    uint64_t cov = 0;
    draw(0, &a, ia);
    draw(1, &b, ib);
    FPT_CHECK(a.n == b.n && a.n > NT / 2, "triangles %d / %d", a.n, b.n);
    for (i = 0; i < a.n && i < b.n && i < NT + 8; i++) {
        const fp_triangle_stats *s = &a.st[i], *t = &b.st[i];
        cov += s->covered;
        if (s->visited != t->visited || s->visited_outside != t->visited_outside ||
            s->covered != t->covered || s->written != t->written || s->rows != t->rows) {
            if (bad++ < 5)
                fprintf(stderr, "triangle %d: visited %u/%u outside %u/%u covered %u/%u\n", i,
                        s->visited, t->visited, s->visited_outside, t->visited_outside,
                        s->covered, t->covered);
        }
    }
    FPT_CHECK(bad == 0, "%d triangles count differently with the cycle model on", bad);
    FPT_CHECK(memcmp(ia, ib, sizeof ia) == 0, "images differ with the cycle model on");
    FPT_CHECK(cov > 100000, "only %llu pixels covered", (unsigned long long)cov);
}

int main(void)
{
    fp_context *ctx = fp_context_create(NULL, SZ, SZ, 0, NULL);
    fp_context *mctx = fp_context_create(NULL, SZ, SZ, 0, NULL);
    fp_pipeline_config cfg;
    FPT_CHECK(ctx != NULL && mctx != NULL, "fp_context_create failed");
    if (!ctx || !mctx) return fpt_finish("test_scan");
    fp_pipeline_defaults(&cfg);
    fp_pipeline_model(mctx, &cfg);
    white_box(ctx, mctx);
    fp_context_destroy(ctx);
    fp_context_destroy(mctx);
    api();
    return fpt_finish("test_scan");
}
