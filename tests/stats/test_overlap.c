/*
 * test_overlap.c - the cycle model's overlap between triangles
 * (fp_pipeline_config.overlap, lib/PIPELINE.md "Overlap between
 * triangles"), through the public API:
 *  - the overlapped count never exceeds the per-triangle upper bound, and
 *    equals it for a single triangle (and for the first after a reset);
 *  - it saves cycles on small triangles (the frame's total is lower), never below the frame-buffer
 *    accessor's 3 cycles per covered pixel over the frame;
 *  - turning overlap on does not change the per-triangle counts or pixels;
 *  - the chain restarts after fp_reset_stats() and when the model is
 *    turned on again.
 */
#include "fastphong.h"
#include "fptest.h"

#include <string.h>

#define W 128
#define H 128
#define MAXT 4096

typedef struct {
    int n;
    fp_triangle_stats s[MAXT];
} records;

static void collect(void *user, const fp_triangle_stats *s)
{
    records *r = (records *)user;
    if (r->n < MAXT) r->s[r->n++] = *s;
}

static fp_context *make(fp_enum traversal, int overlap, unsigned tri_cycles, int adder,
                        records *rec)
{
    fp_context *ctx = fp_context_create(NULL, W, H, 0, NULL);
    fp_pipeline_config cfg;
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_load_identity(ctx);
    fp_ortho(ctx, 0, W, 0, H, -1, 1);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_load_identity(ctx);
    fp_enable(ctx, FP_DEPTH_TEST);
    fp_shade_model(ctx, FP_SMOOTH);
    fp_traversal(ctx, traversal);
    fp_pipeline_defaults(&cfg);
    FPT_CHECK(cfg.overlap == 0, "overlap is off by default");
    cfg.overlap = overlap;
    cfg.triangle_cycles = tri_cycles;
    cfg.ambient_adder = adder;
    fp_pipeline_model(ctx, &cfg);
    fp_set_triangle_stats_callback(ctx, collect, rec);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    return ctx;
}

static void tri(fp_context *ctx, const float v[6], float z)
{
    fp_begin(ctx, FP_TRIANGLES);
    fp_color3f(ctx, 1, 0, 0); fp_vertex3f(ctx, v[0], v[1], z);
    fp_color3f(ctx, 0, 1, 0); fp_vertex3f(ctx, v[2], v[3], z);
    fp_color3f(ctx, 0, 0, 1); fp_vertex3f(ctx, v[4], v[5], z);
    fp_end(ctx);
}

/* n random counter-clockwise triangles of about `size` pixels each */
static int random_tris(fp_context *ctx, fpt_rng *rng, int n, double size)
{
    int i;
    for (i = 0; i < n; i++) {
        float v[6];
        double cx = 4 + fpt_uniform(rng) * (W - 8), cy = 4 + fpt_uniform(rng) * (H - 8);
        double a = fpt_uniform(rng) * 6.283, s = size * (0.5 + fpt_uniform(rng));
        double x1 = cx + s * (fpt_uniform(rng) - 0.2), y1 = cy + s * (fpt_uniform(rng) - 0.5);
        (void)a;
        v[0] = (float)cx; v[1] = (float)cy;
        v[2] = (float)x1; v[3] = (float)(cy - s * fpt_uniform(rng));
        v[4] = (float)(cx + s * fpt_uniform(rng)); v[5] = (float)y1 + (float)s;
        if ((v[2] - v[0]) * (v[5] - v[1]) - (v[4] - v[0]) * (v[3] - v[1]) < 0) {
            float t0 = v[2], t1 = v[3];
            v[2] = v[4]; v[3] = v[5]; v[4] = t0; v[5] = t1;
        }
        tri(ctx, v, (float)(fpt_uniform(rng) * 1.8 - 0.9));
    }
    return n;
}

static const float big[6] = { 10.3f, 12.7f, 118.2f, 30.1f, 50.6f, 115.4f };
static const float small[6] = { 60.2f, 60.1f, 63.3f, 60.4f, 61.1f, 63.2f };

static records ra, rb;

int main(void)
{
    const fp_enum travs[3] = { FP_TRAVERSAL_CWH, FP_TRAVERSAL_PINEDA, FP_TRAVERSAL_BBOX };
    int t, variant;

    for (t = 0; t < 3; t++) {
        /* one triangle: the overlapped count equals the upper bound */
        fp_context *ctx;
        memset(&ra, 0, sizeof ra);
        ctx = make(travs[t], 1, 0, 0, &ra);
        tri(ctx, big, 0.0f);
        FPT_CHECK(ra.n == 1, "one record, got %d", ra.n);
        FPT_CHECK(ra.s[0].cycles > 3u * ra.s[0].covered && ra.s[0].covered > 1000,
                  "big triangle: %llu cycles for %u px", (unsigned long long)ra.s[0].cycles,
                  ra.s[0].covered);
        FPT_CHECK(ra.s[0].cycles_overlapped == ra.s[0].cycles,
                  "single triangle (traversal %d): overlapped %llu != %llu", t,
                  (unsigned long long)ra.s[0].cycles_overlapped,
                  (unsigned long long)ra.s[0].cycles);
        /* a small triangle right after: its checks start during the drain */
        tri(ctx, small, 0.5f);
        FPT_CHECK(ra.n == 2 && ra.s[1].cycles_overlapped <= ra.s[1].cycles,
                  "second triangle shares the pipeline: %llu vs %llu",
                  (unsigned long long)ra.s[1].cycles_overlapped,
                  (unsigned long long)ra.s[1].cycles);
        /* after a reset the chain starts empty again */
        fp_reset_stats(ctx);
        tri(ctx, small, -0.5f);
        FPT_CHECK(ra.n == 3 && ra.s[2].cycles_overlapped == ra.s[2].cycles,
                  "restart after fp_reset_stats: %llu vs %llu",
                  (unsigned long long)ra.s[2].cycles_overlapped,
                  (unsigned long long)ra.s[2].cycles);
        fp_context_destroy(ctx);

        for (variant = 0; variant < 3; variant++) {
            /* many small triangles: bound per triangle, saving overall, same
             * per-triangle counts and pixels as without overlap */
            unsigned tc = variant == 1 ? 5u : 0u;
            int adder = variant == 2;
            fp_context *a, *b;
            fpt_rng r1 = { 0x1234567ULL + (unsigned)t }, r2 = r1;
            unsigned long long sum_ovl = 0, sum_cyc = 0, sum_cov = 0;
            int i, n, nless = 0;
            memset(&ra, 0, sizeof ra);
            memset(&rb, 0, sizeof rb);
            a = make(travs[t], 1, tc, adder, &ra);
            b = make(travs[t], 0, tc, adder, &rb);
            n = random_tris(a, &r1, 1500, 4.0 + 3.0 * variant);
            random_tris(b, &r2, n, 4.0 + 3.0 * variant);
            FPT_CHECK(ra.n == rb.n && ra.n > 1000, "records %d / %d", ra.n, rb.n);
            for (i = 0; i < ra.n && i < rb.n; i++) {
                const fp_triangle_stats *s = &ra.s[i];
                FPT_CHECK(s->cycles_overlapped <= s->cycles,
                          "traversal %d variant %d triangle %d: overlapped %llu > %llu", t,
                          variant, i, (unsigned long long)s->cycles_overlapped,
                          (unsigned long long)s->cycles);
                FPT_CHECK(s->cycles == rb.s[i].cycles &&
                          s->cycles_unpipelined == rb.s[i].cycles_unpipelined,
                          "overlap changes the per-triangle count of triangle %d", i);
                FPT_CHECK(rb.s[i].cycles_overlapped == 0, "overlap off: 0");
                nless += s->cycles_overlapped < s->cycles;
                sum_ovl += s->cycles_overlapped;
                sum_cyc += s->cycles;
                sum_cov += s->covered;
            }
            FPT_CHECK(ra.s[0].cycles_overlapped == ra.s[0].cycles, "first triangle");
            FPT_CHECK(nless > ra.n / 5, "overlap saves on many small triangles: %d of %d",
                      nless, ra.n);
            printf("traversal %d variant %d: %d triangles, %d cheaper with overlap, "
                   "%.3f / %.3f cycles per pixel\n", t, variant, ra.n, nless,
                   (double)sum_ovl / (double)sum_cov, (double)sum_cyc / (double)sum_cov);
            FPT_CHECK(sum_ovl < sum_cyc, "overlap saves: %llu vs %llu", sum_ovl, sum_cyc);
            FPT_CHECK(sum_ovl >= 3 * sum_cov,
                      "the accessor's 3 cycles per pixel still bound the frame: %llu < 3 * %llu",
                      sum_ovl, sum_cov);
            FPT_CHECK(memcmp(fp_pipeline_color(a), fp_pipeline_color(b), 4u * W * H) == 0,
                      "overlap changes the model's pixels");
            /* turning the model on again restarts the chain */
            {
                fp_pipeline_config cfg;
                int before = ra.n;
                fp_pipeline_defaults(&cfg);
                cfg.overlap = 1;
                cfg.triangle_cycles = tc;
                cfg.ambient_adder = adder;
                fp_pipeline_model(a, &cfg);
                tri(a, small, 0.25f);
                FPT_CHECK(ra.n == before + 1 &&
                          ra.s[before].cycles_overlapped == ra.s[before].cycles,
                          "restart when the model is turned on");
            }
            fp_context_destroy(a);
            fp_context_destroy(b);
        }
    }
    return fpt_finish("test_overlap");
}
