/*
 * test_pipeline.c - the cycle model of the paper's pipeline (lib/pipeline.c).
 *
 *  1. Its pixels, computed through its own X_ref/X registers, equal the
 *     context's bit for bit (colour and depth), for every traversal and
 *     shading mode, on the built-in scenes.
 *  2. Its cycle counts follow the stated costs: on one large triangle the
 *     pipelined count is 3 cycles per covered pixel plus a bounded
 *     overhead (fill/drain, outside visits that are not hidden, moves), the
 *     unpipelined count is exactly 7 per covered pixel plus 1 per outside
 *     visit plus 2 per move (BC+FP of a move); per-triangle counts add up to
 *     the frame's; the ambient-adder variant keeps the throughput and adds
 *     latency; raising fp_cycles raises the count as predicted.
 *  3. Exact pipelined counts on hand-worked cases (the timing rules of
 *     lib/PIPELINE.md, worked out in the comments of check_hand_worked): a
 *     one-pixel triangle, a 2-pixel span and a triangle over three rows
 *     (2 + 1 pixels and an empty row), with the paper's 1/3/3 and with a
 *     frame-buffer accessor slower than the function unit (fp 2, fb 5).
 */
#include "fastphong.h"
#include "scene.h"
#include "fptest.h"
#include <string.h>

typedef struct acc { uint64_t n, cycles, unpip, visited, covered, outside, moves; } acc;

static void on_tri(void *user, const fp_triangle_stats *s)
{
    acc *a = (acc *)user;
    a->n++;
    a->cycles += s->cycles;
    a->unpip += s->cycles_unpipelined;
    a->visited += s->visited;
    a->covered += s->covered;
    a->outside += s->visited_outside;
    a->moves += s->vertical_moves + s->horizontal_moves;
}

static const fp_enum shades[4] = { FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG };
static const fp_enum travs[3] = { FP_TRAVERSAL_CWH, FP_TRAVERSAL_PINEDA, FP_TRAVERSAL_BBOX };

static void check_identical(void)
{
    const char *names[3] = { "default", "sphere", "torus" };
    int si, m, tr, W = 192, H = 160;
    long compared = 0;
    for (si = 0; si < 3; si++) {
        fp_scene sc;
        FPT_CHECK(fp_scene_builtin(names[si], &sc) == 0, "scene %s", names[si]);
        fp_scene_frame_mesh(&sc, W, H);
        for (m = 0; m < 4; m++)
            for (tr = 0; tr < 3; tr++) {
                fp_context *ctx = fp_context_create(NULL, W, H, 0, NULL);
                fp_pipeline_config cfg;
                fp_frame_stats st;
                acc a;
                memset(&a, 0, sizeof a);
                fp_pipeline_defaults(&cfg);
                fp_pipeline_model(ctx, &cfg);
                fp_scene_apply(ctx, &sc, W, H, shades[m]);
                fp_traversal(ctx, travs[tr]);
                fp_set_triangle_stats_callback(ctx, on_tri, &a);
                fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
                fp_reset_stats(ctx);
                fp_scene_draw(ctx, &sc);
                fp_get_stats(ctx, &st);
                FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "%s: error", names[si]);
                FPT_CHECK(memcmp(fp_pipeline_color(ctx), fp_color_buffer(ctx, NULL, NULL, NULL),
                                 (size_t)W * H * 4) == 0,
                          "%s shade %d trav %d: model colour differs", names[si], m, tr);
                FPT_CHECK(memcmp(fp_pipeline_depth(ctx), fp_depth_buffer(ctx),
                                 (size_t)W * H * 4) == 0,
                          "%s shade %d trav %d: model depth differs", names[si], m, tr);
                FPT_CHECK(st.pixels_written > 1000, "%s: only %llu pixels", names[si],
                          (unsigned long long)st.pixels_written);
                FPT_CHECK(a.cycles == st.cycles && a.unpip == st.cycles_unpipelined,
                          "%s: per-triangle cycles do not add up to the frame's", names[si]);
                FPT_CHECK(st.cycles >= 3 * st.covered && st.cycles_unpipelined >= 7 * st.covered,
                          "%s: %llu cycles for %llu covered pixels", names[si],
                          (unsigned long long)st.cycles, (unsigned long long)st.covered);
                compared++;
                fp_context_destroy(ctx);
            }
        fp_scene_free(&sc);
    }
    printf("model pixels == context pixels in %ld renders (3 scenes x 4 modes x 3 traversals)\n",
           compared);
}

/* One big triangle, flat, no depth test: exact cycle accounting. */
static void run_big(fp_enum trav, const fp_pipeline_config *cfg, acc *a)
{
    fp_context *ctx = fp_context_create(NULL, 256, 256, 0, NULL);
    memset(a, 0, sizeof *a);
    fp_pipeline_model(ctx, cfg);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_ortho(ctx, 0, 256, 0, 256, -1, 1);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_shade_model(ctx, FP_FLAT);
    fp_traversal(ctx, trav);
    fp_set_triangle_stats_callback(ctx, on_tri, a);
    fp_begin(ctx, FP_TRIANGLES);
    fp_vertex3f(ctx, 10.3f, 12.7f, 0);
    fp_vertex3f(ctx, 240.1f, 40.2f, 0);
    fp_vertex3f(ctx, 90.6f, 230.9f, 0);
    fp_end(ctx);
    fp_context_destroy(ctx);
}

static void check_cycles(void)
{
    fp_pipeline_config cfg, slow, amb;
    acc a, b, c;
    int tr;
    fp_pipeline_defaults(&cfg);
    FPT_CHECK(cfg.bc_cycles == 1 && cfg.fp_cycles == 3 && cfg.fb_cycles == 3,
              "defaults are the paper's 1/3/3");
    for (tr = 0; tr < 3; tr++) {
        run_big(travs[tr], &cfg, &a);
        FPT_CHECK(a.n == 1 && a.covered > 20000, "one big triangle: %llu covered",
                  (unsigned long long)a.covered);
        /* unpipelined: BC per visit, FP+FB per pixel, BC+FP per move */
        FPT_CHECK(a.unpip == a.visited + 6 * a.covered + 2 * a.moves,
                  "trav %d: unpipelined %llu != %llu", tr, (unsigned long long)a.unpip,
                  (unsigned long long)(a.visited + 6 * a.covered + 2 * a.moves));
        /* pipelined: at least 3 per pixel; at most that plus every non-pixel
         * operation and the fill/drain of 7 */
        FPT_CHECK(a.cycles >= 3 * a.covered &&
                  a.cycles <= 3 * a.covered + a.outside + 2 * a.moves + 7,
                  "trav %d: %llu cycles, %llu covered, %llu outside, %llu moves", tr,
                  (unsigned long long)a.cycles, (unsigned long long)a.covered,
                  (unsigned long long)a.outside, (unsigned long long)a.moves);
        printf("big triangle, traversal %d: covered %llu visited %llu cycles %llu "
               "(%.3f per pixel) unpipelined %llu (%.3f)\n", tr,
               (unsigned long long)a.covered, (unsigned long long)a.visited,
               (unsigned long long)a.cycles, (double)a.cycles / a.covered,
               (unsigned long long)a.unpip, (double)a.unpip / a.covered);
    }
    /* the ambient-adder variant: same throughput, one more cycle latency */
    amb = cfg; amb.ambient_adder = 1;
    run_big(FP_TRAVERSAL_CWH, &cfg, &a);
    run_big(FP_TRAVERSAL_CWH, &amb, &b);
    FPT_CHECK(b.cycles >= a.cycles && b.cycles <= a.cycles + 1 + a.moves,
              "ambient adder: %llu vs %llu cycles", (unsigned long long)b.cycles,
              (unsigned long long)a.cycles);
    FPT_CHECK(b.unpip == a.unpip + a.covered, "ambient adder adds one cycle per pixel unpipelined");
    /* a 5-cycle function unit bounds the throughput at 5 per pixel */
    slow = cfg; slow.fp_cycles = 5;
    run_big(FP_TRAVERSAL_CWH, &slow, &c);
    FPT_CHECK(c.cycles >= 5 * c.covered && c.cycles <= 5 * c.covered + 2 * c.moves * 5 + 9,
              "fp 5: %llu cycles for %llu pixels", (unsigned long long)c.cycles,
              (unsigned long long)c.covered);
    /* disabling */
    {
        fp_context *ctx = fp_context_create(NULL, 8, 8, 0, NULL);
        fp_pipeline_model(ctx, &cfg);
        FPT_CHECK(fp_pipeline_color(ctx) != NULL, "model buffers exist");
        fp_pipeline_model(ctx, NULL);
        FPT_CHECK(fp_pipeline_color(ctx) == NULL, "model off");
        cfg.fp_cycles = 5000;
        fp_pipeline_model(ctx, &cfg);
        FPT_CHECK(fp_get_error(ctx) == FP_INVALID_VALUE, "absurd cycle count refused");
        fp_context_destroy(ctx);
    }
}

/* ---- hand-worked cycle counts ---------------------------------------------
 * Rules (lib/PIPELINE.md): BC, FP, FB in order, no buffers; an item leaves
 * a stage only when the next takes it; outside positions cost BC only; a
 * pixel goes BC -> FP -> FB; moves occupy BC then FP.  [a,b) are cycles.
 * Pixel centres are at k + 0.5; fp_ortho(0,16,0,16) maps object to window
 * coordinates.
 *
 * one pixel, (5.2,5.2) (5.9,5.2) (5.2,5.9): covers centre (5.5,5.5) only.
 *   1/3/3: BC [0,1) FP [1,4) FB [4,7)                          = 7
 *   1/2/5: BC [0,1) FP [1,3) FB [3,8)                          = 8
 *   1/3/5: BC [0,1) FP [1,4) FB [4,9)                          = 9
 * 2-pixel span, (5,5) (8,5) (5,6.2): row 5 covers x = 5, 6; x = 7 is in
 * the box and outside.
 *   1/3/3: x5 BC [0,1) FP [1,4) FB [4,7); x6 BC [1,2) FP [4,7) FB [7,10);
 *          x7 BC [4,5) (hidden)                                 = 10
 *   1/2/5: x5 BC [0,1) FP [1,3) FB [3,8); x6 BC [1,2) FP [3,5), held in FP
 *          until FB is free, FB [8,13); x7 BC [3,4)             = 13
 * three rows, (5,5) (7.8,5) (5,7.8), bounding-box traversal: row 5 covers
 * x = 5, 6 (x7 outside), row 6 covers x = 5 (x6, x7 outside), row 7 none;
 * a vertical move before rows 6 and 7.
 *   1/3/3: row 5 as the span above (FB busy until 10, FP until 7, BC free
 *          at 5); vmove BC [5,6) FP [7,8); row 6: x5 BC [7,8) FP [8,11)
 *          FB [11,14), x6 x7 BC [8,10); vmove BC [10,11) FP [11,12);
 *          row 7: BC [11,14)                                    = 14
 *   1/2/5: row 5: FB until 13, FP held until 8, BC free at 4; vmove
 *          BC [4,5) FP [8,9); row 6: x5 BC [8,9) FP [9,11) FB [13,18),
 *          x6 x7 BC [9,11); vmove BC [11,12) FP [13,14); row 7:
 *          BC [14,17)                                           = 18
 * Unpipelined, every case: bc visited + (fp + fb) covered + 2 moves. */
typedef struct hand_case {
    const char *name;
    float v[6];
    int bbox_only;           /* the operation order is the bbox traversal's */
    unsigned covered, visited, moves;
    uint64_t c133, c125, c135;  /* pipelined cycles at 1/3/3, 1/2/5, 1/3/5 */
} hand_case;

static void check_hand_worked(void)
{
    static const hand_case cases[] = {
        { "one pixel", { 5.2f, 5.2f, 5.9f, 5.2f, 5.2f, 5.9f }, 0, 1, 1, 0, 7, 8, 9 },
        { "2-pixel span", { 5.0f, 5.0f, 8.0f, 5.0f, 5.0f, 6.2f }, 0, 2, 3, 0, 10, 13, 0 },
        { "three rows", { 5.0f, 5.0f, 7.8f, 5.0f, 5.0f, 7.8f }, 1, 3, 9, 2, 14, 18, 0 },
    };
    static const unsigned fpfb[3][2] = { { 3, 3 }, { 2, 5 }, { 3, 5 } };
    size_t ci;
    int tr, k, checked = 0;
    for (ci = 0; ci < sizeof cases / sizeof cases[0]; ci++) {
        const hand_case *hc = &cases[ci];
        for (tr = 0; tr < 3; tr++) {
            if (hc->bbox_only && travs[tr] != FP_TRAVERSAL_BBOX) continue;
            for (k = 0; k < 3; k++) {
                uint64_t want = k == 0 ? hc->c133 : k == 1 ? hc->c125 : hc->c135;
                fp_context *ctx;
                fp_pipeline_config cfg;
                acc a;
                int i;
                if (!want) continue;
                ctx = fp_context_create(NULL, 16, 16, 0, NULL);
                memset(&a, 0, sizeof a);
                fp_pipeline_defaults(&cfg);
                cfg.fp_cycles = fpfb[k][0];
                cfg.fb_cycles = fpfb[k][1];
                fp_pipeline_model(ctx, &cfg);
                fp_matrix_mode(ctx, FP_PROJECTION);
                fp_ortho(ctx, 0, 16, 0, 16, -1, 1);
                fp_matrix_mode(ctx, FP_MODELVIEW);
                fp_shade_model(ctx, FP_FLAT);
                fp_traversal(ctx, travs[tr]);
                fp_set_triangle_stats_callback(ctx, on_tri, &a);
                fp_begin(ctx, FP_TRIANGLES);
                for (i = 0; i < 3; i++) fp_vertex3f(ctx, hc->v[2 * i], hc->v[2 * i + 1], 0);
                fp_end(ctx);
                FPT_CHECK(a.n == 1 && a.covered == hc->covered, "%s trav %d: %llu triangles, "
                          "%llu covered (want %u)", hc->name, tr, (unsigned long long)a.n,
                          (unsigned long long)a.covered, hc->covered);
                if (hc->bbox_only)
                    FPT_CHECK(a.visited == hc->visited && a.moves == hc->moves,
                              "%s trav %d: visited %llu moves %llu (the worked order assumes "
                              "%u and %u)", hc->name, tr, (unsigned long long)a.visited,
                              (unsigned long long)a.moves, hc->visited, hc->moves);
                FPT_CHECK(a.cycles == want, "%s, traversal %d, bc/fp/fb 1/%u/%u: %llu cycles "
                          "pipelined, hand-worked %llu", hc->name, tr, cfg.fp_cycles,
                          cfg.fb_cycles, (unsigned long long)a.cycles, (unsigned long long)want);
                FPT_CHECK(a.unpip == a.visited + (uint64_t)(cfg.fp_cycles + cfg.fb_cycles) *
                          a.covered + 2 * a.moves, "%s trav %d: %llu cycles unpipelined",
                          hc->name, tr, (unsigned long long)a.unpip);
                checked++;
                fp_context_destroy(ctx);
            }
        }
    }
    printf("hand-worked pipelined cycle counts: %d cases\n", checked);
    FPT_CHECK(checked == 3 * 3 + 3 * 2 + 2, "%d hand-worked cases", checked);
}

int main(void)
{
    check_identical();
    check_cycles();
    check_hand_worked();
    return fpt_finish("test_pipeline");
}
