/*
 * test_coverage.c - fill rule and coverage of the public API against an
 * independent brute-force reference.
 *
 * Set-up: a 64x64 buffer, viewport (-8192, -8192, 16384, 16384) and
 * fp_ortho(-8192, 8192, -8192, 8192, -1, 1), so the projection scales by
 * exactly 2^-13 and window coordinate == object coordinate, bit for bit,
 * for every object coordinate k/256 with |k| < 2^21 (checked below).  Every
 * triangle is then inside the view volume (no clipping) even when it is
 * ~256 times larger than the buffer, and its snapped vertices are known to
 * the test exactly.
 *
 * Reference: for each pixel centre (256x+128, 256y+128) an exact int64
 * point-in-triangle test, CCW orientation, top-left rule for y up (edge a->b
 * with A = ya-yb, B = xb-xa is top-left iff A > 0 || (A == 0 && B > 0); a
 * centre on an edge is inside only for top-left edges); zero-area
 * triangles cover nothing.  Every pixel write is counted with
 * fp_set_write_counter and compared with the reference per triangle; the
 * frame statistics (covered, pixels_written, degenerate) are checked per
 * triangle too.  The set runs for each traversal and for both submission
 * paths (fp_begin/fp_end and fp_draw_elements).
 */
#include "fastphong.h"
#include "fptest.h"
#include "exact2d.h"

#include <stdint.h>
#include <string.h>
#include <math.h>

#define W 64
#define H 64
#define KMAX FPX_KMAX
#define NTRI_PER_CAT 1300

typedef struct { long x[3], y[3]; int cat; } tri_k;

enum {
    CAT_SMALL, CAT_MEDIUM, CAT_HUGE_EDGE, CAT_HUGE_RANDOM, CAT_SLIVER,
    CAT_DEGENERATE, CAT_SUBPIXEL, CAT_CENTRES, CAT_AXIS, CAT_HALFGRID,
    CAT_NEAR_CENTRE, NCAT
};
static const char *cat_name[NCAT] = {
    "small", "medium", "huge-through-buffer", "huge-random", "sliver",
    "degenerate", "sub-pixel", "on-centres", "axis-aligned-at-centres",
    "half-pixel-grid", "near-centre(+-1/256)"
};

/* ---- independent reference (exact2d.h) -------------------------------- */

static int64_t cross(int64_t ax, int64_t ay, int64_t bx, int64_t by,
                     int64_t px, int64_t py)
{
    return fpx_cross(ax, ay, bx, by, px, py);
}

/* Fills mask[y*W+x] with 0/1 (every centre of the buffer tested, no
 * bounding-box shortcut) and returns the number of covered centres. */
static int reference(const tri_k *t, uint8_t *mask)
{
    fpx_tri r;
    int px, py, n = 0;
    fpx_prepare(&r, t->x, t->y);
    memset(mask, 0, W * H);
    for (py = 0; py < H; py++)
        for (px = 0; px < W; px++)
            if (fpx_covers(&r, 256 * (int64_t)px + 128, 256 * (int64_t)py + 128)) {
                mask[py * W + px] = 1;
                n++;
            }
    return n;
}

/* ---- triangle generators ------------------------------------------------- */

static long clampk(long k)
{
    return k > KMAX ? KMAX : (k < -KMAX ? -KMAX : k);
}

static long centre(long i) { return 256 * i + 128; }

static void gen(fpt_rng *r, int cat, tri_k *t)
{
    int i;
    t->cat = cat;
    switch (cat) {
    case CAT_SMALL:
        for (i = 0; i < 3; i++) {
            t->x[i] = fpt_range(r, -4 * 256, 68 * 256);
            t->y[i] = fpt_range(r, -4 * 256, 68 * 256);
        }
        break;
    case CAT_MEDIUM:
        for (i = 0; i < 3; i++) {
            t->x[i] = fpt_range(r, -300 * 256, 364 * 256);
            t->y[i] = fpt_range(r, -300 * 256, 364 * 256);
        }
        break;
    case CAT_HUGE_EDGE: {
        /* Edges through the buffer: p, q in (or near) the buffer, the far
         * vertices exactly on the line p + m (q - p), m integer; the
         * third vertex far away. */
        long px, py, qx, qy, dx, dy, m, adx, ady, lim;
        int onc = (int)fpt_range(r, 0, 1);
        do {
            px = onc ? centre(fpt_range(r, -2, 65)) : fpt_range(r, -512, 64 * 256 + 512);
            py = onc ? centre(fpt_range(r, -2, 65)) : fpt_range(r, -512, 64 * 256 + 512);
            qx = px + fpt_range(r, -1200, 1200);
            qy = py + fpt_range(r, -1200, 1200);
            if (fpt_range(r, 0, 3) == 0) qy = py;      /* horizontal */
            else if (fpt_range(r, 0, 3) == 0) qx = px; /* vertical */
            dx = qx - px; dy = qy - py;
        } while (dx == 0 && dy == 0);
        adx = dx < 0 ? -dx : dx; ady = dy < 0 ? -dy : dy;
        lim = (KMAX - 70 * 256) / (adx > ady ? adx : ady);
        m = lim > 1 ? fpt_range(r, lim / 2, lim) : 1;
        t->x[0] = clampk(px + m * dx); t->y[0] = clampk(py + m * dy);
        m = lim > 1 ? fpt_range(r, lim / 2, lim) : 1;
        t->x[1] = clampk(px - m * dx); t->y[1] = clampk(py - m * dy);
        t->x[2] = fpt_range(r, -KMAX, KMAX);
        t->y[2] = fpt_range(r, -KMAX, KMAX);
        if (fpt_range(r, 0, 1)) {   /* shuffle the winding */
            long tx = t->x[0], ty = t->y[0];
            t->x[0] = t->x[2]; t->y[0] = t->y[2]; t->x[2] = tx; t->y[2] = ty;
        }
        break;
    }
    case CAT_HUGE_RANDOM:
        for (i = 0; i < 3; i++) {
            t->x[i] = fpt_range(r, -KMAX, KMAX);
            t->y[i] = fpt_range(r, -KMAX, KMAX);
        }
        break;
    case CAT_SLIVER: {
        /* a, b far apart (possibly huge), c near the segment a-b */
        long big = fpt_range(r, 0, 2) == 0 ? KMAX : 200 * 256;
        double u;
        t->x[0] = fpt_range(r, -big, big);
        t->y[0] = fpt_range(r, -8 * 256, 72 * 256);
        t->x[1] = fpt_range(r, -big, big);
        t->y[1] = fpt_range(r, -8 * 256, 72 * 256);
        if (fpt_range(r, 0, 1)) {   /* mostly vertical instead */
            long tx = t->x[0]; t->x[0] = t->y[0]; t->y[0] = tx;
            tx = t->x[1]; t->x[1] = t->y[1]; t->y[1] = tx;
        }
        u = fpt_uniform(r);
        t->x[2] = clampk((long)floor(t->x[0] + u * (t->x[1] - t->x[0])) +
                         fpt_range(r, -3, 3));
        t->y[2] = clampk((long)floor(t->y[0] + u * (t->y[1] - t->y[0])) +
                         fpt_range(r, -3, 3));
        break;
    }
    case CAT_DEGENERATE: {
        long ax = fpt_range(r, -20 * 256, 84 * 256), ay = fpt_range(r, -20 * 256, 84 * 256);
        long dx = fpt_range(r, -300, 300), dy = fpt_range(r, -300, 300);
        long m = fpt_range(r, -40, 40), n = fpt_range(r, -40, 40);
        int kind = (int)fpt_range(r, 0, 3);
        if (kind == 1) dy = 0;          /* horizontal line */
        if (kind == 2) dx = 0;          /* vertical line */
        if (fpt_range(r, 0, 1)) { ay = centre(ay / 256); ax = centre(ax / 256); }
        t->x[0] = ax; t->y[0] = ay;
        t->x[1] = ax + m * dx; t->y[1] = ay + m * dy;
        t->x[2] = ax + n * dx; t->y[2] = ay + n * dy;
        if (kind == 3) {                /* repeated vertex */
            int a = (int)fpt_range(r, 0, 2), b = (a + 1) % 3;
            t->x[2] = fpt_range(r, -20 * 256, 84 * 256);
            t->y[2] = fpt_range(r, -20 * 256, 84 * 256);
            t->x[b] = t->x[a]; t->y[b] = t->y[a];
            if (fpt_range(r, 0, 3) == 0) {   /* all three equal */
                for (i = 0; i < 3; i++) { t->x[i] = t->x[a]; t->y[i] = t->y[a]; }
            }
        }
        break;
    }
    case CAT_SUBPIXEL: {
        long cx = fpt_range(r, -1 * 256, 65 * 256), cy = fpt_range(r, -1 * 256, 65 * 256);
        long s = fpt_range(r, 1, 400);
        if (fpt_range(r, 0, 1)) { cx = centre(cx / 256); cy = centre(cy / 256); }
        for (i = 0; i < 3; i++) {
            t->x[i] = cx + fpt_range(r, -s, s);
            t->y[i] = cy + fpt_range(r, -s, s);
        }
        break;
    }
    case CAT_CENTRES:
        for (i = 0; i < 3; i++) {
            t->x[i] = centre(fpt_range(r, -3, 67));
            t->y[i] = centre(fpt_range(r, -3, 67));
        }
        if (fpt_range(r, 0, 1)) {       /* share a horizontal / vertical line */
            int a = (int)fpt_range(r, 0, 2), b = (a + 1 + (int)fpt_range(r, 0, 1)) % 3;
            if (fpt_range(r, 0, 1)) t->y[b] = t->y[a]; else t->x[b] = t->x[a];
        }
        break;
    case CAT_AXIS: {
        /* right triangle with legs on a row and a column of centres */
        long x0 = centre(fpt_range(r, -3, 67)), y0 = centre(fpt_range(r, -3, 67));
        long x1 = centre(fpt_range(r, -3, 67)), y1 = centre(fpt_range(r, -3, 67));
        int rot = (int)fpt_range(r, 0, 2);
        long xs[3] = { x0, x1, x0 }, ys[3] = { y0, y0, y1 };
        if (fpt_range(r, 0, 3) == 0) {   /* huge legs */
            xs[1] = fpt_range(r, 0, 1) ? KMAX : -KMAX;
            ys[2] = fpt_range(r, 0, 1) ? KMAX : -KMAX;
        }
        for (i = 0; i < 3; i++) { t->x[i] = xs[(i + rot) % 3]; t->y[i] = ys[(i + rot) % 3]; }
        break;
    }
    case CAT_HALFGRID:
        /* pixel corners and centres: k multiple of 128 */
        for (i = 0; i < 3; i++) {
            t->x[i] = 128 * fpt_range(r, -8, 136);
            t->y[i] = 128 * fpt_range(r, -8, 136);
        }
        break;
    default: /* CAT_NEAR_CENTRE */
        for (i = 0; i < 3; i++) {
            t->x[i] = centre(fpt_range(r, -2, 66)) + fpt_range(r, -1, 1);
            t->y[i] = centre(fpt_range(r, -2, 66)) + fpt_range(r, -1, 1);
        }
        if (fpt_range(r, 0, 1)) {
            int a = (int)fpt_range(r, 0, 2), b = (a + 1) % 3;
            if (fpt_range(r, 0, 1)) t->y[b] = t->y[a]; else t->x[b] = t->x[a];
        }
        break;
    }
    for (i = 0; i < 3; i++) { t->x[i] = clampk(t->x[i]); t->y[i] = clampk(t->y[i]); }
}

/* ---- drawing through the public API ---------------------------------- */

static fp_context *make_context(uint32_t *counts)
{
    return fpx_context(W, H, counts);
}

static void draw(fp_context *ctx, const tri_k *t, int use_elements)
{
    int i;
    if (use_elements) {
        float pos[9];
        unsigned idx[3] = { 0, 1, 2 };
        for (i = 0; i < 3; i++) {
            pos[3 * i] = (float)t->x[i] / 256.0f;
            pos[3 * i + 1] = (float)t->y[i] / 256.0f;
            pos[3 * i + 2] = 0.0f;
        }
        fp_draw_elements(ctx, FP_TRIANGLES, 3, pos, NULL, NULL, 3, idx);
    } else {
        fp_begin(ctx, FP_TRIANGLES);
        for (i = 0; i < 3; i++)
            fp_vertex3f(ctx, (float)t->x[i] / 256.0f, (float)t->y[i] / 256.0f, 0.0f);
        fp_end(ctx);
    }
}

/* Two vertices share the smallest y, and it is a row of pixel centres. */
static int hbottom_on_centres(const tri_k *t)
{
    int i, n = 0;
    long ymin = t->y[0];
    for (i = 1; i < 3; i++) if (t->y[i] < ymin) ymin = t->y[i];
    for (i = 0; i < 3; i++) n += t->y[i] == ymin;
    return n == 2 && ((ymin % 256) + 256) % 256 == 128;
}

static void print_tri(const tri_k *t)
{
    fprintf(stderr, "    triangle [%s] (k/256): (%ld,%ld) (%ld,%ld) (%ld,%ld)\n",
            cat_name[t->cat], t->x[0], t->y[0], t->x[1], t->y[1], t->x[2], t->y[2]);
}

/* ---- exactness of the mapping ------------------------------------------ */

static void check_exact_mapping(uint32_t *counts)
{
    fp_context *ctx = make_context(counts);
    float pm[16];
    int i, bad = 0;
    static const long probes[] = { 0, 1, -1, 128, 255, 256 * 63 + 128, KMAX, -KMAX,
                                   KMAX - 1, 1234567, -1234567, 256 * 8191 + 255 };
    fp_get_matrixf(ctx, FP_PROJECTION, pm);
    for (i = 0; i < 16; i++) {
        float want = (i == 0 || i == 5) ? 0x1p-13f : i == 10 ? -1.0f : i == 15 ? 1.0f : 0.0f;
        if (pm[i] != want) bad++;
    }
    FPT_CHECK(bad == 0, "projection is not the exact power-of-two ortho (%d elements)", bad);
    /* The documented viewport transform (lib/geometry.c to_window) in
     * double, from the float clip coordinate the MVP yields. */
    for (i = 0; i < (int)(sizeof probes / sizeof probes[0]); i++) {
        float obj = (float)probes[i] / 256.0f;
        float clip = pm[0] * obj + pm[4] * 0.0f + pm[8] * 0.0f + pm[12] * 1.0f;
        double win = -8192 + ((double)clip / 1.0 + 1.0) * 0.5 * 16384;
        FPT_CHECK((double)obj * 256.0 == (double)probes[i] && win * 256.0 == (double)probes[i],
                  "k=%ld does not map exactly (window*256 = %.17g)", probes[i], win * 256.0);
    }
    /* Behavioural probes, 1/256 resolution: a huge triangle whose top edge
     * is horizontal at y = k/256.  Rows whose centre is strictly below it
     * are covered: with y up, a horizontal edge with the interior below
     * does not own its centres (llvmpipe's rule, lib/setup.c).  Far
     * vertices at +-KMAX. */
    {
        static const struct { long ytop; int rows; } yp[] = {
            { 256 * 10 + 128, 10 }, { 256 * 10 + 127, 10 }, { 256 * 10 + 129, 11 },
            { 256 * 0 + 128, 0 }, { 256 * 0 + 127, 0 }, { 256 * 0 + 129, 1 },
            { 256 * 63 + 128, 63 }, { 256 * 63 + 127, 63 }, { 256 * 63 + 129, 64 },
        };
        for (i = 0; i < (int)(sizeof yp / sizeof yp[0]); i++) {
            tri_k t;
            long n = 0;
            int p;
            t.cat = CAT_AXIS;
            t.x[0] = -KMAX; t.y[0] = yp[i].ytop;
            t.x[1] = -KMAX + 7; t.y[1] = -KMAX;       /* CCW with the next */
            t.x[2] = KMAX; t.y[2] = yp[i].ytop;
            memset(counts, 0, W * H * sizeof *counts);
            draw(ctx, &t, 0);
            for (p = 0; p < W * H; p++) n += counts[p];
            FPT_CHECK(n == (long)yp[i].rows * W, "top edge at k=%ld: %ld pixels, want %d",
                      yp[i].ytop, n, yp[i].rows * W);
        }
    }
    /* The same for a vertical left edge (owned) and right edge (not). */
    {
        static const struct { long xl, xr; int cols; } xp[] = {
            { 256 * 5 + 128, 256 * 20 + 128, 15 },   /* columns 5..19 */
            { 256 * 5 + 129, 256 * 20 + 129, 15 },   /* columns 6..20 */
            { 256 * 5 + 127, 256 * 20 + 127, 15 },   /* columns 5..19 */
            { 256 * 5 + 128, 256 * 5 + 129, 1 },     /* one column, 1/256 wide */
            { 256 * 5 + 127, 256 * 5 + 128, 0 },     /* touches from the left */
        };
        for (i = 0; i < (int)(sizeof xp / sizeof xp[0]); i++) {
            tri_k a, b;
            long n = 0;
            int p;
            /* a rectangle of two huge triangles, x in [xl, xr] */
            a.cat = b.cat = CAT_AXIS;
            a.x[0] = xp[i].xl; a.y[0] = -KMAX; a.x[1] = xp[i].xr; a.y[1] = -KMAX;
            a.x[2] = xp[i].xr; a.y[2] = KMAX;
            b.x[0] = xp[i].xl; b.y[0] = -KMAX; b.x[1] = xp[i].xr; b.y[1] = KMAX;
            b.x[2] = xp[i].xl; b.y[2] = KMAX;
            memset(counts, 0, W * H * sizeof *counts);
            draw(ctx, &a, 0);
            draw(ctx, &b, 1);
            for (p = 0; p < W * H; p++) {
                n += counts[p];
                if (counts[p] > 1) bad++;
            }
            FPT_CHECK(n == (long)xp[i].cols * H, "x in [%ld,%ld]/256: %ld pixels, want %d",
                      xp[i].xl, xp[i].xr, n, xp[i].cols * H);
        }
        FPT_CHECK(bad == 0, "pixels written twice along the shared diagonal: %d", bad);
    }
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "unexpected error");
    fp_context_destroy(ctx);
    printf("exact mapping: projection elements, %d mapped probes and 12 fill-rule probes\n",
           (int)(sizeof probes / sizeof probes[0]));
}

/* ---- hand-picked cases ---------------------------------------------------
 * Horizontal bottom edge exactly on a row of pixel centres (that row is
 * excluded by the fill rule), seen from each traversal; found by the random
 * set, kept here as named reproducers.  Pixel coordinates x 256. */
static void check_known_cases(uint32_t *counts)
{
    static const struct { long x[3], y[3]; int want; const char *what; } kc[] = {
        { { 384, 4224, 4992 }, { 16000, 2944, 2944 }, 78,
          "(1.5,62.5) (16.5,11.5) (19.5,11.5): bottom edge on row 11, owned" },
        { { 4224, 4992, 384 }, { 2944, 2944, 16000 }, 78, "same, other vertex order" },
        { { 4992, 4224, 384 }, { 2944, 2944, 16000 }, 78, "same, clockwise" },
        { { 384, 4224, 4992 }, { 16000, 2945, 2945 }, 75,
          "bottom edge 1/256 above row 11 (control)" },
        { { 384, 4224, 4992 }, { 16001, 2944, 16000 }, -1, "no horizontal edge (control)" },
    };
    static const fp_enum trav[3] = { FP_TRAVERSAL_CWH, FP_TRAVERSAL_PINEDA, FP_TRAVERSAL_BBOX };
    static const char *tname[3] = { "CWH", "PINEDA", "BBOX" };
    static uint8_t mask[W * H];
    int i, k, q;
    for (k = 0; k < 3; k++) {
        fp_context *ctx = make_context(counts);
        fp_traversal(ctx, trav[k]);
        for (i = 0; i < (int)(sizeof kc / sizeof kc[0]); i++) {
            tri_k t;
            long n = 0;
            int ref, bad = 0;
            memcpy(t.x, kc[i].x, sizeof t.x);
            memcpy(t.y, kc[i].y, sizeof t.y);
            t.cat = CAT_CENTRES;
            ref = reference(&t, mask);
            memset(counts, 0, W * H * sizeof *counts);
            draw(ctx, &t, 0);
            for (q = 0; q < W * H; q++) { n += counts[q]; bad += counts[q] != mask[q]; }
            if (kc[i].want >= 0)
                FPT_CHECK(ref == kc[i].want, "reference of %s: %d", kc[i].what, ref);
            FPT_CHECK(bad == 0, "%s traversal, %s: %ld pixels written, %d expected, "
                      "%d differ", tname[k], kc[i].what, n, ref, bad);
        }
        fp_context_destroy(ctx);
    }
    printf("hand-picked cases: %d triangles x 3 traversals\n", (int)(sizeof kc / sizeof kc[0]));
}

/* ---- main ------------------------------------------------------------------ */

int main(void)
{
    static uint32_t counts[W * H];
    static uint8_t mask[W * H];
    static const struct { fp_enum trav; int elements; const char *name; } passes[] = {
        { FP_TRAVERSAL_CWH, 0, "CWH/begin-end" },
        { FP_TRAVERSAL_PINEDA, 0, "PINEDA/begin-end" },
        { FP_TRAVERSAL_BBOX, 0, "BBOX/begin-end" },
        { FP_TRAVERSAL_CWH, 1, "CWH/draw_elements" },
    };
    /* NTRI_PER_CAT random triangles of each category at scale 1 (fptest.h) */
    const int ntri = (int)fpt_scaled(NTRI_PER_CAT, 1) * NCAT;
    tri_k *tris = (tri_k *)malloc((size_t)ntri * sizeof *tris);
    int *refn = (int *)malloc((size_t)ntri * sizeof *refn);
    long cat_tris[NCAT] = { 0 }, cat_cov[NCAT] = { 0 }, cat_degen[NCAT] = { 0 };
    long ref_total = 0, ndegen = 0, nempty = 0, nfull = 0;
    fpt_rng rng = { 0x5eed0fc0ffee1234ULL };
    int i, p;

    if (!tris || !refn) { fprintf(stderr, "out of memory\n"); return 1; }
    check_exact_mapping(counts);
    check_known_cases(counts);

    for (i = 0; i < ntri; i++) {
        int c = i % NCAT;
        gen(&rng, c, &tris[i]);
        refn[i] = reference(&tris[i], mask);
        ref_total += refn[i];
        cat_tris[c]++;
        cat_cov[c] += refn[i];
        if (cross(tris[i].x[0], tris[i].y[0], tris[i].x[1], tris[i].y[1],
                  tris[i].x[2], tris[i].y[2]) == 0) { ndegen++; cat_degen[c]++; }
        else if (refn[i] == 0) nempty++;
        if (refn[i] == W * H) nfull++;
    }
    printf("%d triangles: %ld degenerate, %ld non-degenerate covering no centre, "
           "%ld covering the whole buffer; reference covers %ld pixels\n",
           ntri, ndegen, nempty, nfull, ref_total);
    for (i = 0; i < NCAT; i++)
        printf("  %-24s %5ld triangles, %4ld degenerate, %8ld covered pixels\n",
               cat_name[i], cat_tris[i], cat_degen[i], cat_cov[i]);

    for (p = 0; p < (int)(sizeof passes / sizeof passes[0]); p++) {
        fp_context *ctx = make_context(counts);
        fp_frame_stats s0, s1;
        long mism_px = 0, mism_tri = 0, stat_bad = 0, written = 0, twice = 0;
        long mism_hbottom = 0;
        int shown = 0;
        fp_traversal(ctx, passes[p].trav);
        fp_reset_stats(ctx);
        for (i = 0; i < ntri; i++) {
            int q, bad = 0;
            long deg = cross(tris[i].x[0], tris[i].y[0], tris[i].x[1], tris[i].y[1],
                             tris[i].x[2], tris[i].y[2]) == 0;
            reference(&tris[i], mask);
            memset(counts, 0, sizeof counts);
            fp_get_stats(ctx, &s0);
            draw(ctx, &tris[i], passes[p].elements);
            fp_get_stats(ctx, &s1);
            for (q = 0; q < W * H; q++) {
                written += counts[q];
                if (counts[q] > 1) twice++;
                if (counts[q] != mask[q]) bad++;
            }
            if (bad) {
                mism_px += bad;
                mism_tri++;
                if (hbottom_on_centres(&tris[i])) mism_hbottom++;
                if (shown < 5) {
                    fprintf(stderr, "  [%s] triangle %d: %d pixels differ (ref %d)\n",
                            passes[p].name, i, bad, refn[i]);
                    print_tri(&tris[i]);
                    shown++;
                }
            }
            if (s1.covered - s0.covered != (uint64_t)refn[i] ||
                s1.pixels_written - s0.pixels_written != (uint64_t)refn[i] ||
                s1.triangles_degenerate - s0.triangles_degenerate != (uint64_t)deg ||
                s1.triangles_rasterized - s0.triangles_rasterized != (uint64_t)!deg) {
                if (stat_bad < 5) {
                    fprintf(stderr, "  [%s] triangle %d stats: covered %llu written %llu "
                            "degenerate %llu rasterized %llu; want %d %d %ld %ld\n",
                            passes[p].name, i,
                            (unsigned long long)(s1.covered - s0.covered),
                            (unsigned long long)(s1.pixels_written - s0.pixels_written),
                            (unsigned long long)(s1.triangles_degenerate - s0.triangles_degenerate),
                            (unsigned long long)(s1.triangles_rasterized - s0.triangles_rasterized),
                            refn[i], refn[i], deg, (long)!deg);
                    print_tri(&tris[i]);
                }
                stat_bad++;
            }
        }
        fp_get_stats(ctx, &s1);
        FPT_CHECK(mism_px == 0, "[%s] %ld pixel mismatches in %ld triangles",
                  passes[p].name, mism_px, mism_tri);
        FPT_CHECK(twice == 0, "[%s] %ld pixels written more than once by one triangle",
                  passes[p].name, twice);
        FPT_CHECK(stat_bad == 0, "[%s] %ld triangles with wrong statistics",
                  passes[p].name, stat_bad);
        FPT_CHECK(s1.covered == (uint64_t)ref_total, "[%s] frame covered %llu, reference %ld",
                  passes[p].name, (unsigned long long)s1.covered, ref_total);
        FPT_CHECK(written == ref_total, "[%s] counted writes %ld, reference %ld",
                  passes[p].name, written, ref_total);
        FPT_CHECK(s1.triangles_in == (uint64_t)ntri, "[%s] triangles_in %llu",
                  passes[p].name, (unsigned long long)s1.triangles_in);
        FPT_CHECK(s1.triangles_clipped == 0 && s1.triangles_outside == 0 &&
                  s1.triangles_culled == 0 && s1.triangles_dropped == 0,
                  "[%s] set-up broken: clipped %llu outside %llu culled %llu dropped %llu",
                  passes[p].name, (unsigned long long)s1.triangles_clipped,
                  (unsigned long long)s1.triangles_outside,
                  (unsigned long long)s1.triangles_culled,
                  (unsigned long long)s1.triangles_dropped);
        FPT_CHECK(s1.triangles_degenerate == (uint64_t)ndegen, "[%s] degenerate %llu, want %ld",
                  passes[p].name, (unsigned long long)s1.triangles_degenerate, ndegen);
        FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "[%s] unexpected error", passes[p].name);
        printf("%-18s mismatching pixels %ld (in %ld triangles, %ld of them with a horizontal "
               "bottom edge on a row of centres), covered %llu (reference %ld), "
               "visited %llu, degenerate %llu, rasterized %llu\n",
               passes[p].name, mism_px, mism_tri, mism_hbottom,
               (unsigned long long)s1.covered, ref_total,
               (unsigned long long)s1.visited, (unsigned long long)s1.triangles_degenerate,
               (unsigned long long)s1.triangles_rasterized);
        fp_context_destroy(ctx);
    }
    free(tris);
    free(refn);
    return fpt_finish("test_coverage");
}
