/*
 * test_tolerance.c - the error-bounded fast Phong mode (fp_tolerance): a
 * triangle is shaded exactly when its estimated error exceeds the
 * tolerance, and the estimate looks at the whole triangle, every vertex
 * included (lib/quadratic.c: the 45 points of the order-8 barycentric
 * lattice plus the quadratics' interior critical points).
 *
 *  1. A triangle whose fast-Phong error peaks at one vertex (two vertices
 *     share a normal, the third is tilted; Taylor about the centroid): for
 *     each of the three vertex rotations (so the peak vertex is first,
 *     second and third in submission order), with and without specular,
 *       - the tolerance at which the triangle stops falling back (found by
 *         bisection on fp_tolerance, per-triangle stats `exact`) is the
 *         same in every rotation: the estimate does not depend on which
 *         vertex comes first;
 *       - with a tolerance between the peak and the error elsewhere the
 *         triangle falls back (exact == 2) in all three rotations, and
 *         with a tolerance above the peak it does not.
 *  2. Every triangle left in fast Phong is within the tolerance at its
 *     lattice points: random triangles with vertices on pixel centres and
 *     edges of multiples of 8 pixels (so all 45 lattice points are pixel
 *     centres), random normals with N.L > 0, every quadratic construction,
 *     tolerances 1, 2 and 4; at every covered lattice pixel of a triangle
 *     not shaded exactly, |fast - exact Phong| <= floor(T) + 1 per channel
 *     (T plus the 8-bit rounding of both images).  FASTPHONG_TEST_SCALE
 *     scales the number of random triangles.
 *  Parts 1 and 2 send every triangle through the estimate
 *  (fp_fast_min_area 0).
 *  3. fp_fast_min_area: below the area a triangle is shaded exactly as too
 *     small, at or above it goes to the estimate; the default; bad values.
 */
#include "fastphong.h"
#include "fptest.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 96

typedef struct { uint32_t exact; int n; } rec;

static void on_tri(void *user, const fp_triangle_stats *s)
{
    rec *r = (rec *)user;
    r->exact = s->exact;
    r->n++;
}

typedef struct {
    float p[3][2];
    float nrm[3][3];
    fp_enum cons;
    int spec;
} tri_t;

static const float light_dir[4] = { 0.2f, 0.3f, 1.0f, 0.0f };

/* fp_fast_min_area of setup's contexts (< 0: the default): 0 sends every
 * triangle through the estimate (by default small ones are shaded exactly) */
static float setup_min_area = 0.0f;

static fp_context *setup(const tri_t *t, fp_enum shade, float tol, rec *r, uint32_t *counts)
{
    fp_context *ctx = fp_context_create(NULL, W, H, 0, NULL);
    float white[4] = { 1, 1, 1, 1 }, black[4] = { 0, 0, 0, 1 };
    float grey[4] = { 0.7f, 0.6f, 0.5f, 1 };
    if (!ctx) { fprintf(stderr, "fp_context_create failed\n"); exit(1); }
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_ortho(ctx, 0, W, 0, H, -1, 1);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_shade_model(ctx, shade);
    fp_quadratic(ctx, t->cons);
    fp_tolerance(ctx, tol);
    if (setup_min_area >= 0.0f) fp_fast_min_area(ctx, setup_min_area);
    fp_enable(ctx, FP_LIGHTING);
    fp_enable(ctx, FP_LIGHT0);
    fp_lightfv(ctx, FP_LIGHT0, FP_POSITION, light_dir);
    fp_lightfv(ctx, FP_LIGHT0, FP_DIFFUSE, white);
    fp_lightfv(ctx, FP_LIGHT0, FP_SPECULAR, t->spec ? white : black);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_AMBIENT_AND_DIFFUSE, grey);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_SPECULAR, t->spec ? white : black);
    fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, 10.0f);
    if (r) { memset(r, 0, sizeof *r); fp_set_triangle_stats_callback(ctx, on_tri, r); }
    if (counts) { memset(counts, 0, sizeof(uint32_t) * W * H); fp_set_write_counter(ctx, counts); }
    return ctx;
}

static void draw(fp_context *ctx, const tri_t *t, int rot)
{
    int i;
    fp_begin(ctx, FP_TRIANGLES);
    for (i = 0; i < 3; i++) {
        int k = (i + rot) % 3;
        fp_normal3fv(ctx, t->nrm[k]);
        fp_vertex3f(ctx, t->p[k][0], t->p[k][1], 0.0f);
    }
    fp_end(ctx);
}

/* per-triangle `exact` of fast Phong at tolerance tol */
static uint32_t exact_at(const tri_t *t, int rot, float tol)
{
    rec r;
    fp_context *ctx = setup(t, FP_FASTPHONG, tol, &r, NULL);
    draw(ctx, t, rot);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR && r.n == 1, "draw failed");
    fp_context_destroy(ctx);
    return r.exact;
}

/* the smallest tolerance (to 1e-4 relative) at which it does not fall back */
static double threshold(const tri_t *t, int rot)
{
    double lo = 1e-3, hi = 255.0;
    int i;
    if (exact_at(t, rot, (float)hi) == 2) return INFINITY;
    if (exact_at(t, rot, (float)lo) != 2) return lo;
    for (i = 0; i < 40 && hi - lo > 1e-4 * hi; i++) {
        double m = 0.5 * (lo + hi);
        if (exact_at(t, rot, (float)m) == 2) lo = m; else hi = m;
    }
    return hi;
}

static void check_peak_vertex(void)
{
    /* peak error at the third vertex (tilted normal); measured thresholds:
     * 6.16/255 without and 7.51/255 with specular, while the lattice
     * without that vertex would give 2.26 and 4.11 */
    tri_t t = { { { 8.5f, 8.5f }, { 72.5f, 8.5f }, { 8.5f, 72.5f } },
                { { 0, 0, 1 }, { 0, 0, 1 }, { 0.8f, 0.3f, 0.5f } },
                FP_QUADRATIC_TAYLOR_CENTROID, 0 };
    static const float between[2] = { 5.0f, 6.5f }, above[2] = { 9.0f, 10.5f };
    int spec, rot;
    for (spec = 0; spec < 2; spec++) {
        double th[3];
        t.spec = spec;
        for (rot = 0; rot < 3; rot++) {
            th[rot] = threshold(&t, rot);
            FPT_CHECK(exact_at(&t, rot, between[spec]) == 2,
                      "peak at one vertex, specular %d, rotation %d: tolerance %.1f (below the "
                      "peak, threshold %.4f) does not fall back: the estimate misses a vertex",
                      spec, rot, between[spec], th[rot]);
            FPT_CHECK(exact_at(&t, rot, above[spec]) == 0,
                      "peak at one vertex, specular %d, rotation %d: tolerance %.1f (above the "
                      "peak) falls back", spec, rot, above[spec]);
        }
        printf("peak at one vertex, specular %d: fallback threshold per rotation %.4f %.4f "
               "%.4f (tolerance %.1f must fall back, %.1f must not)\n", spec, th[0], th[1],
               th[2], between[spec], above[spec]);
        for (rot = 1; rot < 3; rot++)
            FPT_CHECK(fabs(th[rot] - th[0]) <= 1e-2 * th[0],
                      "specular %d: threshold %.4f in rotation %d, %.4f in rotation 0: the "
                      "estimate depends on the vertex order", spec, th[rot], rot, th[0]);
    }
}

static void unit3(float *v)
{
    float l = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= l; v[1] /= l; v[2] /= l;
}

static void check_lattice(void)
{
    static const fp_enum cons[3] = { FP_QUADRATIC_TAYLOR_CENTROID, FP_QUADRATIC_TAYLOR_VERTEX,
                                     FP_QUADRATIC_FIT6 };
    static const float tols[3] = { 1.0f, 2.0f, 4.0f };
    static uint32_t counts[W * H];
    static uint8_t fast[W * H * 4];
    long ntri = fpt_scaled(300, 30), n, left_fast = 0, fell_back = 0, points = 0, bad = 0;
    int worst = 0;
    fpt_rng rng = { 0x70e7a9ce5eedULL };
    for (n = 0; n < ntri; n++) {
        tri_t t;
        int x0, y0, ax, ay, bx, by, i, a, b;
        long cross;
        float tol = tols[n % 3];
        rec r;
        fp_context *ctx;
        const uint8_t *ex;
        /* edges (ax, ay) and (bx, by) in units of 8 pixels, counter-clockwise */
        do {
            ax = (int)fpt_range(&rng, -8, 8); ay = (int)fpt_range(&rng, -8, 8);
            bx = (int)fpt_range(&rng, -8, 8); by = (int)fpt_range(&rng, -8, 8);
            cross = (long)ax * by - (long)ay * bx;
        } while (cross < 6);
        {
            int ex8[3] = { 0, 8 * ax, 8 * bx }, ey8[3] = { 0, 8 * ay, 8 * by };
            int mnx = 0, mxx = 0, mny = 0, mxy = 0, j;
            for (j = 1; j < 3; j++) {
                if (ex8[j] < mnx) mnx = ex8[j];
                if (ex8[j] > mxx) mxx = ex8[j];
                if (ey8[j] < mny) mny = ey8[j];
                if (ey8[j] > mxy) mxy = ey8[j];
            }
            if (mxx - mnx > W - 2 || mxy - mny > H - 2) { n--; continue; }
            x0 = (int)fpt_range(&rng, -mnx, W - 1 - mxx);
            y0 = (int)fpt_range(&rng, -mny, H - 1 - mxy);
        }
        t.p[0][0] = x0 + 0.5f; t.p[0][1] = y0 + 0.5f;
        t.p[1][0] = x0 + 8 * ax + 0.5f; t.p[1][1] = y0 + 8 * ay + 0.5f;
        t.p[2][0] = x0 + 8 * bx + 0.5f; t.p[2][1] = y0 + 8 * by + 0.5f;
        for (i = 0; i < 3; i++) {
            /* normals within ~50 degrees of the light: N.L > 0 everywhere */
            t.nrm[i][0] = light_dir[0] + (float)(fpt_uniform(&rng) * 1.4 - 0.7);
            t.nrm[i][1] = light_dir[1] + (float)(fpt_uniform(&rng) * 1.4 - 0.7);
            t.nrm[i][2] = light_dir[2];
            unit3(t.nrm[i]);
        }
        t.cons = cons[(n / 3) % 3];
        t.spec = (int)(n / 9) % 2;

        ctx = setup(&t, FP_FASTPHONG, tol, &r, counts);
        draw(ctx, &t, 0);
        memcpy(fast, fp_color_buffer(ctx, NULL, NULL, NULL), sizeof fast);
        fp_context_destroy(ctx);
        FPT_CHECK(r.n == 1, "triangle %ld not rasterized", n);
        if (r.exact) { fell_back++; continue; }
        left_fast++;
        ctx = setup(&t, FP_PHONG, 0.0f, NULL, NULL);
        draw(ctx, &t, 0);
        ex = fp_color_buffer(ctx, NULL, NULL, NULL);
        for (a = 0; a <= 8; a++)
            for (b = 0; a + b <= 8; b++) {
                int px = x0 + a * ax + b * bx, py = y0 + a * ay + b * by, k, d = 0;
                size_t p = (size_t)py * W + (size_t)px;
                if (!counts[p]) continue;    /* a lattice point the fill rule leaves out */
                points++;
                for (k = 0; k < 3; k++) {
                    int e = abs((int)fast[4 * p + k] - (int)ex[4 * p + k]);
                    if (e > d) d = e;
                }
                if (d > worst) worst = d;
                if (d > (int)tol + 1) {
                    if (bad++ < 10)
                        fprintf(stderr, "triangle %ld (tolerance %g, construction 0x%x, "
                                "specular %d): lattice pixel (%d,%d) differs by %d/255\n", n,
                                tol, t.cons, t.spec, px, py, d);
                }
            }
        fp_context_destroy(ctx);
    }
    printf("%ld random triangles on the 8-pixel lattice: %ld left in fast Phong, %ld shaded "
           "exactly; %ld covered lattice pixels checked, worst |fast - exact| %d/255, %ld over "
           "floor(T) + 1\n", ntri, left_fast, fell_back, points, worst, bad);
    FPT_CHECK(bad == 0, "%ld lattice pixels of fast-Phong triangles beyond the tolerance", bad);
    FPT_CHECK(left_fast * 4 >= ntri && fell_back * 20 >= ntri,
              "%ld of %ld triangles left in fast Phong, %ld fell back: the set does not "
              "exercise both outcomes", left_fast, ntri, fell_back);
}

/* 3. fp_fast_min_area: with a tolerance, a triangle of less than that area
 * is shaded exactly as too small (exact == 3, counted in
 * fastphong_small) and one of at least that area goes to the estimate;
 * FP_FAST_MIN_AREA by default; bad values are refused. */
static void check_min_area(void)
{
    /* right triangles of legs L on pixel corners: area L^2 / 2 */
    static const int legs[] = { 6, 40, 62, 64, 90 };
    size_t k;
    setup_min_area = -1.0f;
    for (k = 0; k < sizeof legs / sizeof legs[0]; k++) {
        const float L = (float)legs[k], area = L * L / 2.0f;
        int m;
        for (m = 0; m < 3; m++) {
            const float min_area = m == 0 ? FP_FAST_MIN_AREA : m == 1 ? 0.0f : 1000.0f;
            tri_t t = { { { 2, 2 }, { 2 + L, 2 }, { 2, 2 + L } },
                        { { 0, 0, 1 }, { 0.3f, 0, 1 }, { 0, 0.3f, 1 } },
                        FP_QUADRATIC_TAYLOR_CENTROID, 1 };
            rec r;
            fp_frame_stats st;
            fp_context *ctx = setup(&t, FP_FASTPHONG, 1.0f, &r, NULL);
            const int small = area < min_area;
            int i;
            if (m == 0) fp_fast_min_area(ctx, -1.0f);   /* refused: the default stays */
            else fp_fast_min_area(ctx, min_area);
            FPT_CHECK(fp_get_error(ctx) == (m == 0 ? FP_INVALID_VALUE : FP_NO_ERROR),
                      "fp_fast_min_area(%g): error 0x%04x", m == 0 ? -1.0 : (double)min_area,
                      fp_get_error(ctx));
            fp_fast_min_area(ctx, NAN);
            FPT_CHECK(fp_get_error(ctx) == FP_INVALID_VALUE, "fp_fast_min_area(NaN) accepted");
            fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
            fp_begin(ctx, FP_TRIANGLES);
            for (i = 0; i < 3; i++) {
                fp_normal3fv(ctx, t.nrm[i]);
                fp_vertex3f(ctx, t.p[i][0], t.p[i][1], 0.0f);
            }
            fp_end(ctx);
            fp_finish(ctx);
            fp_get_stats(ctx, &st);
            FPT_CHECK(r.n == 1, "area %g: %d triangles", (double)area, r.n);
            FPT_CHECK(small ? r.exact == 3 : r.exact != 3,
                      "area %g, fp_fast_min_area %g: exact = %u", (double)area,
                      (double)min_area, r.exact);
            FPT_CHECK(st.fastphong_small == (uint64_t)small,
                      "area %g, fp_fast_min_area %g: fastphong_small = %llu", (double)area,
                      (double)min_area, (unsigned long long)st.fastphong_small);
            fp_context_destroy(ctx);
        }
    }
}

int main(void)
{
    check_peak_vertex();
    check_lattice();
    check_min_area();
    return fpt_finish("test_tolerance");
}
