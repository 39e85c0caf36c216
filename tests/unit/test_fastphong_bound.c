/*
 * test_fastphong_bound.c - the a-priori error bound of the error-bounded
 * fast Phong mode (lib/quadratic.h) is conservative.
 *
 *  1. The bound itself, on random triangles: random vertex normals M[i]
 *     (perspective weights folded in), a constant light direction or a
 *     positional light's affine direction field; the 6-point fit of the
 *     exact n.l (fp_quad_fit6 through the exact values at the vertices and
 *     edge midpoints) must stay within E = fp_fit6_dot_bound(kn, kl, R) at
 *     every point of a dense barycentric lattice.  The test also demands
 *     that the bound is not vacuous: it is finite and below 1/255 on a good
 *     share of the cases, and the error reaches a measurable part of it on
 *     some case (a bound that is 1000 times too large fails).
 *  2. End to end: random lit triangles (directional and positional lights,
 *     with and without specular, orthographic and perspective) drawn in
 *     FP_FASTPHONG with tolerance 1 and the sampled estimate turned off, so
 *     that only the bound admits a triangle to fast shading; every pixel
 *     must be within 1/255 (one 8-bit step) of the same triangle drawn in
 *     FP_PHONG, and enough triangles must have been admitted.
 */
#include "fastphong.h"
#include "quadratic.h"
#include "fptest.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static double dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* exact n.l at barycentric (b0, b1, b2) */
static double exact_nl(const double M[3][3], const double ML[3][3], const double L[3],
                       double b0, double b1, double b2)
{
    double m[3], l[3], mn, ln;
    int k;
    for (k = 0; k < 3; k++) {
        m[k] = b0 * M[0][k] + b1 * M[1][k] + b2 * M[2][k];
        l[k] = ML ? b0 * ML[0][k] + b1 * ML[1][k] + b2 * ML[2][k] : L[k];
    }
    mn = sqrt(dot(m, m));
    ln = sqrt(dot(l, l));
    return dot(m, l) / (mn * ln);
}

static void random_unit(fpt_rng *r, double v[3])
{
    double l;
    do {
        int k;
        for (k = 0; k < 3; k++) v[k] = 2.0 * fpt_uniform(r) - 1.0;
        l = dot(v, v);
    } while (l < 0.01 || l > 1.0);
    l = sqrt(l);
    v[0] /= l; v[1] /= l; v[2] /= l;
}

static void check_bound(void)
{
    fpt_rng r = { 0x9e3779b97f4a7c15ULL };
    int cases = (int)fpt_scaled(4000, 300), c, finite = 0, admitted = 0;
    double worst = 0.0;   /* largest error / bound */
    for (c = 0; c < cases; c++) {
        double U[3], V[3], M[3][3], MLs[3][3], L[3], base[3], cc[2];
        double kn, kl = 0.0, dn[3], dl[3], cosn, cosl, R, E, f[6], area;
        const double (*ML)[3] = NULL;
        static const double node[6][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
                                           { .5, .5, 0 }, { 0, .5, .5 }, { .5, 0, .5 } };
        double spread = 0.3 * pow(fpt_uniform(&r), 3.0), size = 2.0 + 40.0 * fpt_uniform(&r);
        fp_quad fit;
        int i, k, a, b;
        const int N = 40;
        for (i = 0; i < 3; i++) {
            U[i] = size * fpt_uniform(&r);
            V[i] = size * fpt_uniform(&r);
        }
        area = (U[1] - U[0]) * (V[2] - V[0]) - (U[2] - U[0]) * (V[1] - V[0]);
        if (fabs(area) < 1.0) { c--; continue; }
        random_unit(&r, base);
        for (i = 0; i < 3; i++) {
            /* every fourth case: far from unit normals and strong
             * perspective (weights 0.3..1), the others as meshes give them:
             * near-unit normals, weights 0.9..1 over one triangle */
            int wild = c % 4 == 3;
            double d[3], q = wild ? 0.3 + 0.7 * fpt_uniform(&r) : 0.9 + 0.1 * fpt_uniform(&r);
            double len = wild ? 0.5 + fpt_uniform(&r) : 0.98 + 0.04 * fpt_uniform(&r);
            random_unit(&r, d);
            for (k = 0; k < 3; k++) M[i][k] = q * len * (base[k] + spread * d[k]);
        }
        random_unit(&r, L);
        if (c % 2) {   /* positional light: q_i (P_light - P_i) */
            double P[3], dist = 3.0 + 30.0 * fpt_uniform(&r);
            for (k = 0; k < 3; k++) P[k] = dist * L[k];
            for (i = 0; i < 3; i++) {
                double q = c % 4 == 3 ? 0.3 + 0.7 * fpt_uniform(&r) : 0.9 + 0.1 * fpt_uniform(&r);
                for (k = 0; k < 3; k++)
                    MLs[i][k] = q * (P[k] - (2.0 * fpt_uniform(&r) - 1.0));
            }
            ML = (const double (*)[3])MLs;
            if (!fp_dir_bound(U, V, MLs, &kl, dl, &cosl)) continue;
        }
        if (!fp_dir_bound(U, V, M, &kn, dn, &cosn)) continue;
        R = fp_enclosing_radius(U, V, cc);
        /* the centre is in the triangle and the circle holds the vertices */
        for (i = 0; i < 3; i++)
            FPT_CHECK((U[i] - cc[0]) * (U[i] - cc[0]) + (V[i] - cc[1]) * (V[i] - cc[1]) <=
                      R * R * (1.0 + 1e-12), "case %d: vertex %d outside the circle", c, i);
        E = fp_fit6_dot_bound(kn, kl, R);
        if (!(E < INFINITY)) continue;
        finite++;
        if (E < 1.0 / 255.0) admitted++;
        for (i = 0; i < 6; i++)
            f[i] = exact_nl(M, ML, L, node[i][0], node[i][1], node[i][2]);
        fp_quad_fit6(f, U, V, &fit);
        for (a = 0; a <= N; a++)
            for (b = 0; a + b <= N; b++) {
                double b0 = (double)a / N, b1 = (double)b / N, b2 = 1.0 - b0 - b1;
                double u = b0 * U[0] + b1 * U[1] + b2 * U[2];
                double v = b0 * V[0] + b1 * V[1] + b2 * V[2];
                double e = fabs(fp_quad_eval(&fit, u, v) - exact_nl(M, ML, L, b0, b1, b2));
                if (E > 1e-9 && e / E > worst) worst = e / E;
                if (!(e <= E + 1e-12)) {
                    FPT_CHECK(0, "case %d: fit error %.3g above the bound %.3g at (%g, %g)",
                              c, e, E, u, v);
                    a = N + 1;
                    break;
                }
            }
    }
    printf("bound: %d cases, %d bounded, %d below 1/255, worst error/bound %.3f\n", cases,
           finite, admitted, worst);
    FPT_CHECK(finite > cases / 2, "the bound is finite on only %d of %d cases", finite, cases);
    FPT_CHECK(admitted > cases / 20, "the bound is below 1/255 on only %d of %d cases",
              admitted, cases);
    FPT_CHECK(worst > 0.01, "the largest error reaches only %.4f of the bound: vacuous", worst);
}

/* ---- end to end ------------------------------------------------------------ */

typedef struct tally { int fast, total; } tally;

static void on_tri(void *user, const fp_triangle_stats *s)
{
    tally *t = (tally *)user;
    t->total++;
    if (s->exact == 0) t->fast++;
}

#define SZ 96

typedef struct scene {
    float P[3][3], N[3][3];
    float light[4], spec, shin;
    int persp;
} scene;

static void draw(const scene *s, fp_enum shade, unsigned char *out, tally *t)
{
    fp_context *ctx = fp_context_create(NULL, SZ, SZ, 0, NULL);
    float white[4] = { 1, 1, 1, 1 }, dif[4] = { 0.7f, 0.6f, 0.5f, 1 };
    float spec[4] = { s->spec, s->spec, s->spec, 1 };
    int i;
    fp_threads(ctx, 1);
    fp_matrix_mode(ctx, FP_PROJECTION);
    if (s->persp) fp_frustum(ctx, -1, 1, -1, 1, 1, 10);
    else fp_ortho(ctx, -1, 1, -1, 1, -10, 10);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_shade_model(ctx, shade);
    fp_quadratic(ctx, FP_QUADRATIC_FIT6);
    fp_tolerance(ctx, shade == FP_FASTPHONG ? 1.0f : 0.0f);
    fp_fast_min_area(ctx, 24.0f);   /* the bound on small triangles too (by
                                       default they are shaded exactly) */
    fp_enable(ctx, FP_LIGHTING);
    fp_enable(ctx, FP_LIGHT0);
    fp_enable(ctx, FP_NORMALIZE);
    fp_lightfv(ctx, FP_LIGHT0, FP_POSITION, s->light);
    fp_lightfv(ctx, FP_LIGHT0, FP_DIFFUSE, white);
    fp_lightfv(ctx, FP_LIGHT0, FP_SPECULAR, white);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_DIFFUSE, dif);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_SPECULAR, spec);
    fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, s->shin);
    fp_light_modeli(ctx, FP_LIGHT_MODEL_TWO_SIDE, 1);
    if (t) fp_set_triangle_stats_callback(ctx, on_tri, t);
    fp_begin(ctx, FP_TRIANGLES);
    for (i = 0; i < 3; i++) {
        fp_normal3fv(ctx, s->N[i]);
        fp_vertex3fv(ctx, s->P[i]);
    }
    fp_end(ctx);
    fp_finish(ctx);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "error: %s", fp_get_error_message(ctx));
    memcpy(out, fp_color_buffer(ctx, NULL, NULL, NULL), SZ * SZ * 4);
    fp_context_destroy(ctx);
}

static void check_end_to_end(void)
{
    fpt_rng r = { 0x243f6a8885a308d3ULL };
    int cases = (int)fpt_scaled(1500, 150), c, worst = 0;
    tally t = { 0, 0 };
    unsigned char *a = malloc(SZ * SZ * 4), *b = malloc(SZ * SZ * 4);
    fp_quadratic_sampling(0);
    for (c = 0; c < cases; c++) {
        scene s;
        double base[3], spread = 0.5 * pow(fpt_uniform(&r), 2.0);
        int i, k, p, before = t.fast;
        memset(&s, 0, sizeof s);
        s.persp = c % 2;
        random_unit(&r, base);
        if (base[2] < 0) base[2] = -base[2];
        for (i = 0; i < 3; i++) {
            double d[3];
            random_unit(&r, d);
            for (k = 0; k < 2; k++) s.P[i][k] = (float)(1.6 * fpt_uniform(&r) - 0.8);
            s.P[i][2] = s.persp ? (float)(-1.5 - 2.0 * fpt_uniform(&r)) : 0.0f;
            if (s.persp) { s.P[i][0] *= -s.P[i][2]; s.P[i][1] *= -s.P[i][2]; }
            for (k = 0; k < 3; k++) s.N[i][k] = (float)(base[k] + spread * d[k]);
        }
        {
            double L[3];
            random_unit(&r, L);
            if (L[2] < 0) L[2] = -L[2];
            if (c % 3 == 2) {   /* positional, a few units away */
                double dist = 2.0 + 6.0 * fpt_uniform(&r);
                for (k = 0; k < 3; k++) s.light[k] = (float)(dist * L[k]);
                s.light[3] = 1.0f;
            } else {
                for (k = 0; k < 3; k++) s.light[k] = (float)L[k];
                s.light[3] = 0.0f;
            }
        }
        s.spec = (c / 3) % 2 ? 0.8f : 0.0f;
        s.shin = (float)(2.0 + 60.0 * fpt_uniform(&r));
        draw(&s, FP_FASTPHONG, a, &t);
        draw(&s, FP_PHONG, b, NULL);
        if (t.fast == before) continue;   /* shaded exactly: nothing to check */
        for (p = 0; p < SZ * SZ * 4; p++) {
            int d = abs((int)a[p] - (int)b[p]);
            if (d > worst) worst = d;
            if (d > 1) {
                FPT_CHECK(0, "case %d: admitted by the bound, pixel %d channel %d differs "
                             "by %d/255 from exact Phong", c, p / 4, p % 4, d);
                break;
            }
        }
    }
    fp_quadratic_sampling(1);
    printf("end to end: %d triangles, %d admitted by the bound, largest difference %d/255\n",
           t.total, t.fast, worst);
    FPT_CHECK(t.fast > cases / 10, "only %d of %d triangles admitted: the test checks too little",
              t.fast, t.total);
    free(a);
    free(b);
}

int main(void)
{
    check_bound();
    check_end_to_end();
    return fpt_finish("test_fastphong_bound");
}
