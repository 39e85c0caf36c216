/*
 * test_snap.c - vertex snapping to 8 sub-pixel bits rounds to NEAREST, on
 * coordinates that are not exact in 1/256 (test_coverage and
 * test_watertight use exact ones, which snap to themselves whatever the
 * rounding).
 *
 * exact2d.h's mapping carries any float object coordinate x (|x| < 8192,
 * |x| >= 2^-16) to the window coordinate x exactly, so the expected snapped
 * vertex is round(256 x) computed here in double, and the expected
 * coverage comes from exact2d.h's independent fill rule.  Per pixel the
 * write counts of fp_set_write_counter must equal it, for
 *   - hand cases: a vertical left edge and a vertical right edge at
 *     256 x = k + 0.7 and k + 0.3 next to a centre (one pixel in or out
 *     depending on the rounding), the same for horizontal edges;
 *   - 6000 random triangles (FASTPHONG_TEST_SCALE) in and around a 64x64
 *     buffer, every vertex with a random fraction of 1/256 (exact ties
 *     x*256 = k + 1/2 skipped: their rounding is not specified), through
 *     each traversal.
 * So that the test cannot pass with the snap truncating, it also computes
 * the coverage that floor(256 x), ceil(256 x) and truncation would give and
 * asserts that it differs from round-to-nearest on many of the cases.
 */
#include "fastphong.h"
#include "exact2d.h"
#include "fptest.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define W 64
#define H 64

static uint32_t counts[W * H], expect[W * H], other[W * H];

enum { SNAP_ROUND, SNAP_FLOOR, SNAP_CEIL, SNAP_TRUNC, NSNAP };
static const char *snap_name[NSNAP] = { "round", "floor", "ceil", "trunc" };

static long snap(float x, int how)
{
    double v = (double)x * 256.0;
    switch (how) {
    case SNAP_FLOOR: return (long)floor(v);
    case SNAP_CEIL: return (long)ceil(v);
    case SNAP_TRUNC: return (long)v;
    default: return (long)floor(v + 0.5);   /* callers avoid exact ties */
    }
}

static int is_tie(float x)
{
    double v = (double)x * 256.0;
    return v - floor(v) == 0.5;
}

/* A float with 256 x = k + f, f in (0, 1) not 0.5 (nearest float). */
static float coord(fpt_rng *r, long lo, long hi)
{
    for (;;) {
        long k = fpt_range(r, lo, hi);
        double f = fpt_uniform(r);
        float x = (float)((k + f) / 256.0);
        if (!is_tie(x) && (double)x * 256.0 != floor((double)x * 256.0)) return x;
    }
}

typedef struct { float x[3], y[3]; } ftri;

/* expected counts of t under a snap into acc (cleared first) */
static long expected(const ftri *t, int how, uint32_t *acc)
{
    long xs[3], ys[3];
    int i;
    for (i = 0; i < 3; i++) { xs[i] = snap(t->x[i], how); ys[i] = snap(t->y[i], how); }
    memset(acc, 0, sizeof(uint32_t) * W * H);
    return fpx_accumulate(xs, ys, W, H, acc);
}

static long draw_and_compare(fp_context *ctx, const ftri *t, const char *what, int verbose)
{
    int i, p;
    long bad = 0;
    memset(counts, 0, sizeof counts);
    fp_begin(ctx, FP_TRIANGLES);
    for (i = 0; i < 3; i++) fp_vertex3f(ctx, t->x[i], t->y[i], 0.0f);
    fp_end(ctx);
    expected(t, SNAP_ROUND, expect);
    for (p = 0; p < W * H; p++) bad += counts[p] != expect[p];
    if (bad && verbose)
        fprintf(stderr, "%s: (%.9g,%.9g) (%.9g,%.9g) (%.9g,%.9g): %ld pixels differ from "
                "round-to-nearest snapping\n", what, t->x[0], t->y[0], t->x[1], t->y[1],
                t->x[2], t->y[2], bad);
    return bad;
}

int main(void)
{
    static const fp_enum travs[3] = { FP_TRAVERSAL_CWH, FP_TRAVERSAL_PINEDA,
                                      FP_TRAVERSAL_BBOX };
    static const char *trav_name[3] = { "CWH", "PINEDA", "BBOX" };
    fp_context *ctx = fpx_context(W, H, counts);
    long ntri = fpt_scaled(6000, 200), n, sensitive[NSNAP] = { 0 }, covered = 0;
    long bad_hand = 0, bad_rand[3] = { 0, 0, 0 }, shown = 0;
    ftri *tris = (ftri *)malloc(sizeof(ftri) * (size_t)ntri);
    fpt_rng rng = { 0x5a9f00d5eedULL };
    int tv, how, i;

    if (!tris) { fprintf(stderr, "out of memory\n"); return 1; }

    /* hand cases: centre of pixel (10, 10) is (2688, 2688) in 1/256 */
    {
        /* edge coordinate e (in 1/256) for: a left edge (interior right),
         * a right edge (interior left), bottom edge, top edge, each at
         * 2688 +- 0.3 and 2688 +- 0.7 */
        static const double offs[4] = { -0.7, -0.3, 0.3, 0.7 };
        int side, o;
        for (side = 0; side < 4; side++)
            for (o = 0; o < 4; o++) {
                float e = (float)((2688.0 + offs[o]) / 256.0);
                float a = 4.0f, b = 20.0f;   /* the other extent, in pixels */
                ftri t;
                char what[64];
                switch (side) {
                case 0:   /* left edge x = e, going down (CCW), interior x > e */
                    t.x[0] = e; t.y[0] = b; t.x[1] = e; t.y[1] = a; t.x[2] = b; t.y[2] = 12.0f;
                    break;
                case 1:   /* right edge x = e, interior x < e */
                    t.x[0] = e; t.y[0] = a; t.x[1] = e; t.y[1] = b; t.x[2] = a; t.y[2] = 12.0f;
                    break;
                case 2:   /* bottom edge y = e, interior y > e */
                    t.x[0] = a; t.y[0] = e; t.x[1] = b; t.y[1] = e; t.x[2] = 12.0f; t.y[2] = b;
                    break;
                default:  /* top edge y = e, interior y < e */
                    t.x[0] = b; t.y[0] = e; t.x[1] = a; t.y[1] = e; t.x[2] = 12.0f; t.y[2] = a;
                    break;
                }
                snprintf(what, sizeof what, "hand case: %s edge at 2688%+.1f/256",
                         side == 0 ? "left" : side == 1 ? "right" : side == 2 ? "bottom" : "top",
                         offs[o]);
                for (tv = 0; tv < 3; tv++) {
                    fp_traversal(ctx, travs[tv]);
                    bad_hand += draw_and_compare(ctx, &t, what, 1);
                }
                /* at 2688.7 the centre lies on the edge after floor and off it
                 * after round; at 2688.3 likewise after ceil */
                expected(&t, SNAP_ROUND, expect);
                expected(&t, offs[o] > 0.5 ? SNAP_FLOOR : SNAP_CEIL, other);
                if (offs[o] > 0.0)
                    FPT_CHECK(memcmp(expect, other, sizeof expect) != 0,
                              "%s: %s snapping would not change the coverage", what,
                              offs[o] > 0.5 ? "floor" : "ceil");
            }
    }

    for (n = 0; n < ntri; n++) {
        ftri *t = &tris[n];
        int big = n % 4 == 0;
        for (i = 0; i < 3; i++) {
            t->x[i] = coord(&rng, big ? -40 * 256 : -2 * 256, big ? 104 * 256 : 66 * 256);
            t->y[i] = coord(&rng, big ? -40 * 256 : -2 * 256, big ? 104 * 256 : 66 * 256);
        }
        if (!big) {
            /* small triangles: vertices within 6 pixels of the first */
            for (i = 1; i < 3; i++) {
                t->x[i] = t->x[0] + (float)(fpt_uniform(&rng) * 12.0 - 6.0);
                t->y[i] = t->y[0] + (float)(fpt_uniform(&rng) * 12.0 - 6.0);
                if (is_tie(t->x[i])) t->x[i] = nextafterf(t->x[i], 0.0f);
                if (is_tie(t->y[i])) t->y[i] = nextafterf(t->y[i], 0.0f);
            }
        }
        covered += expected(t, SNAP_ROUND, expect);
        for (how = SNAP_FLOOR; how < NSNAP; how++) {
            expected(t, how, other);
            if (memcmp(expect, other, sizeof expect)) sensitive[how]++;
        }
    }
    for (tv = 0; tv < 3; tv++) {
        fp_traversal(ctx, travs[tv]);
        for (n = 0; n < ntri; n++) {
            long b = draw_and_compare(ctx, &tris[n], trav_name[tv], shown < 10);
            if (b) { bad_rand[tv]++; shown++; }
        }
    }
    printf("hand cases: 16 edges x 3 traversals, %ld pixels wrong\n", bad_hand);
    printf("%ld random triangles with inexact vertices (%ld covered centres); coverage under "
           "other roundings would differ on:", ntri, covered);
    for (how = SNAP_FLOOR; how < NSNAP; how++) printf(" %s %ld", snap_name[how], sensitive[how]);
    printf("\n");
    for (tv = 0; tv < 3; tv++)
        printf("  %-7s triangles whose coverage differs from round-to-nearest: %ld\n",
               trav_name[tv], bad_rand[tv]);
    FPT_CHECK(bad_hand == 0, "hand cases: %ld pixels differ from round-to-nearest snapping",
              bad_hand);
    for (tv = 0; tv < 3; tv++)
        FPT_CHECK(bad_rand[tv] == 0, "%s: %ld of %ld triangles differ from round-to-nearest "
                  "snapping", trav_name[tv], bad_rand[tv], ntri);
    for (how = SNAP_FLOOR; how < NSNAP; how++)
        FPT_CHECK(sensitive[how] * 50 >= ntri, "only %ld of %ld random triangles would show "
                  "%s snapping", sensitive[how], ntri, snap_name[how]);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "GL error");
    free(tris);
    fp_context_destroy(ctx);
    return fpt_finish("test_snap");
}
