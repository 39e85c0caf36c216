/*
 * test_lighting.c - the GL 1.x lighting equation (lighting.c) against an
 * independent double-precision implementation of GL 1.5 section 2.14.1:
 *
 *   c = e_cm + a_cm a_cs
 *     + sum_i att_i spot_i [ a_cm a_cli + (n.VP_i)+ d_cm d_cli
 *                            + f_i (n.h_i)+^s_rm s_cm s_cli ]
 *
 * VP_i the unit vector to the light (directional: its normalized
 * direction), att_i = 1/(k0 + k1 d + k2 d^2) for positional lights,
 * spot_i = max(-VP_i.s_i, 0)^e_i inside the cone (cos >= cos cutoff), 0
 * outside, 1 for cutoff 180; h_i = VP_i + (0,0,1), or VP_i + unit(-P) with
 * a local viewer; f_i = 1 when n.VP_i > 0 (the choice lighting.c documents
 * and Mesa makes; the spec text says n.VP_i != 0); each channel clamped to
 * [0,1], alpha = d_cm alpha.
 *
 *  1. fp_light_eval() on random light sets (set through the public API with
 *     a random modelview, so the eye-space transform of positions and spot
 *     directions is covered too), random materials, normals and points:
 *     max |error| <= 1e-4 per channel.
 *  2. FP_FLAT end to end: small triangles with random normals at their
 *     provoking vertex (and other normals at the others), front- and
 *     back-facing with two-sided lighting, colour material, a random rigid
 *     modelview: the pixel at each centroid equals round(255 ref) +- 1.
 *  3. FP_PHONG end to end: one big triangle with distinct vertex normals;
 *     for every covered pixel the reference interpolates normal and eye
 *     position with barycentrics at the pixel centre (perspective: b_i ~
 *     lambda_i / w_i), normalizes and lights: max |pixel - 255 ref| <= 1,
 *     for directional, positional + attenuation, spot, local viewer, two
 *     lights of each kind, two-sided, in orthographic and perspective views.
 *     The same triangles Gouraud-shaded (FP_SMOOTH): per-vertex reference
 *     colours interpolated with the same barycentrics, max error <= 1.
 *  Samples within 1e-4 of a discontinuity of the equation (spot cone edge,
 *  n.VP = 0 with a specular term) are not compared; they are counted.
 */
#include "context.h"
#include "lighting.h"
#include "fptest.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the reference --------------------------------------------------------- */

typedef struct {
    double amb[4], dif[4], spe[4], pos[4];  /* pos in eye space */
    double sdir[3];                         /* eye space */
    double sexp, scut, k[3];
} rlight;

typedef struct {
    double amb[4], dif[4], spe[4], emi[4], shin;
} rmat;

typedef struct {
    int n;
    rlight l[8];
    double gamb[4];
    int local;
} rscene;

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void norm3(double v[3])
{
    double l = sqrt(dot3(v, v));
    if (l > 0) { v[0] /= l; v[1] /= l; v[2] /= l; }
}

static int g_unclamped;   /* last ref_light: no channel clamped */

/* Returns the distance of the sample to the nearest discontinuity. */
static double ref_light(const rscene *s, const rmat *m, const double n[3],
                        const double p[3], double out[4])
{
    double c[3];
    double margin = 1e30;
    int i, k;
    for (k = 0; k < 3; k++) c[k] = m->emi[k] + m->amb[k] * s->gamb[k];
    for (i = 0; i < s->n; i++) {
        const rlight *l = &s->l[i];
        double VP[3], att = 1.0, spot = 1.0, ndl;
        if (l->pos[3] != 0.0) {
            double d;
            for (k = 0; k < 3; k++) VP[k] = l->pos[k] / l->pos[3] - p[k];
            d = sqrt(dot3(VP, VP));
            norm3(VP);
            att = 1.0 / (l->k[0] + l->k[1] * d + l->k[2] * d * d);
        } else {
            for (k = 0; k < 3; k++) VP[k] = l->pos[k];
            norm3(VP);
        }
        if (l->scut != 180.0) {
            double sd[3] = { l->sdir[0], l->sdir[1], l->sdir[2] }, cs, cc;
            norm3(sd);
            cs = -dot3(VP, sd);
            cc = cos(l->scut * 3.14159265358979323846 / 180.0);
            if (fabs(cs - cc) < margin) margin = fabs(cs - cc);
            if (cs >= cc) spot = l->sexp == 0.0 ? 1.0 : pow(cs > 0 ? cs : 0.0, l->sexp);
            else spot = 0.0;
        }
        if (att * spot == 0.0) continue;
        ndl = dot3(n, VP);
        for (k = 0; k < 3; k++) c[k] += att * spot * m->amb[k] * l->amb[k];
        if (m->spe[0] * l->spe[0] + m->spe[1] * l->spe[1] + m->spe[2] * l->spe[2] > 0 &&
            fabs(ndl) < margin)
            margin = fabs(ndl);
        if (ndl > 0) {
            double h[3], ndh;
            if (s->local) {
                double v[3] = { -p[0], -p[1], -p[2] };
                norm3(v);
                for (k = 0; k < 3; k++) h[k] = VP[k] + v[k];
            } else {
                h[0] = VP[0]; h[1] = VP[1]; h[2] = VP[2] + 1.0;
            }
            norm3(h);
            ndh = dot3(n, h);
            if (m->shin == 0.0 && fabs(ndh) < margin) margin = fabs(ndh);
            for (k = 0; k < 3; k++) c[k] += att * spot * ndl * m->dif[k] * l->dif[k];
            if (ndh > 0) {
                double sp = pow(ndh, m->shin);
                for (k = 0; k < 3; k++) c[k] += att * spot * sp * m->spe[k] * l->spe[k];
            }
        }
    }
    g_unclamped = 1;
    for (k = 0; k < 3; k++) {
        if (c[k] <= 0.0 || c[k] >= 1.0) g_unclamped = 0;
        out[k] = c[k] < 0 ? 0 : (c[k] > 1 ? 1 : c[k]);
    }
    out[3] = m->dif[3] < 0 ? 0 : (m->dif[3] > 1 ? 1 : m->dif[3]);
    return margin;
}

/* ---- random state, set through the API and mirrored in the reference ----- */

static double urange(fpt_rng *r, double lo, double hi)
{
    return lo + (hi - lo) * fpt_uniform(r);
}

static void xform_point(const float m[16], const double v[4], double out[4])
{
    int r;
    for (r = 0; r < 4; r++)
        out[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3];
}

enum { CFG_DIR = 1, CFG_POS = 2, CFG_SPOT = 4, CFG_LOCAL = 8, CFG_ATT = 16 };

/* Sets nl lights on ctx with the current modelview mv (float, as GL would
 * transform them) and records their eye-space values in s. */
static void set_lights(fp_context *ctx, fpt_rng *r, rscene *s, int nl, unsigned kinds,
                       const float mv[16])
{
    int i, k;
    s->n = nl;
    for (i = 0; i < FP_MAX_LIGHTS; i++) fp_disable(ctx, FP_LIGHT0 + i);
    for (i = 0; i < nl; i++) {
        rlight *l = &s->l[i];
        float a[4], d[4], sp[4], pos[4], sd[3], f;
        double p4[4], sd4[4], o4[4];
        fp_enum id = FP_LIGHT0 + (fp_enum)i;
        int positional;
        for (k = 0; k < 3; k++) {
            a[k] = (float)urange(r, 0, 0.25);
            d[k] = (float)urange(r, 0.2, 1.0) / (float)(nl > 1 ? 1.5 : 1.0);
            sp[k] = (float)urange(r, 0.0, 1.0);
        }
        a[3] = d[3] = sp[3] = 1;
        if ((kinds & (CFG_POS | CFG_SPOT)) && !(kinds & CFG_DIR)) positional = 1;
        else if (!(kinds & (CFG_POS | CFG_SPOT))) positional = 0;
        else positional = (int)fpt_range(r, 0, 1);
        /* in object space before the modelview: the lit region is around
         * the eye-space box the tests use; choose there and map back */
        if (positional) {
            double e[4] = { urange(r, -3, 3), urange(r, -3, 3), urange(r, -4, 2), 1.0 };
            double w = fpt_range(r, 0, 2) == 0 ? urange(r, 0.5, 2.0) : 1.0;
            memcpy(p4, e, sizeof e);
            for (k = 0; k < 4; k++) p4[k] *= w;
        } else {
            double e[3] = { urange(r, -1, 1), urange(r, -1, 1), urange(r, 0.2, 1.5) };
            p4[0] = e[0]; p4[1] = e[1]; p4[2] = e[2]; p4[3] = 0;
        }
        for (k = 0; k < 4; k++) pos[k] = (float)p4[k];
        fp_enable(ctx, id);
        fp_lightfv(ctx, id, FP_AMBIENT, a);
        fp_lightfv(ctx, id, FP_DIFFUSE, d);
        fp_lightfv(ctx, id, FP_SPECULAR, sp);
        fp_lightfv(ctx, id, FP_POSITION, pos);
        for (k = 0; k < 4; k++) {
            l->amb[k] = a[k]; l->dif[k] = d[k]; l->spe[k] = sp[k];
            p4[k] = pos[k];
        }
        xform_point(mv, p4, l->pos);
        /* spot */
        l->scut = 180.0;
        l->sexp = 0.0;
        if ((kinds & CFG_SPOT) && (positional || fpt_range(r, 0, 3) == 0)) {
            /* aim roughly at the origin of the test region */
            double to[3] = { urange(r, -1, 1), urange(r, -1, 1), -3.0 };
            for (k = 0; k < 3; k++) to[k] -= positional ? l->pos[k] / l->pos[3] : 0.0;
            if (!positional) { to[0] = -l->pos[0]; to[1] = -l->pos[1]; to[2] = -l->pos[2]; }
            /* to[] is in eye space; hand GL the object-space direction:
             * direction transforms by the 3x3, invert it by transposition
             * of the (rigid) modelview */
            for (k = 0; k < 3; k++)
                sd[k] = (float)(mv[4 * k + 0] * to[0] + mv[4 * k + 1] * to[1] + mv[4 * k + 2] * to[2]);
            fp_lightfv(ctx, id, FP_SPOT_DIRECTION, sd);
            f = (float)urange(r, 15, 75);
            fp_lightf(ctx, id, FP_SPOT_CUTOFF, f);
            l->scut = f;
            f = fpt_range(r, 0, 3) == 0 ? 0.0f : (float)urange(r, 0, 40);
            fp_lightf(ctx, id, FP_SPOT_EXPONENT, f);
            l->sexp = f;
            sd4[0] = sd[0]; sd4[1] = sd[1]; sd4[2] = sd[2]; sd4[3] = 0;
            xform_point(mv, sd4, o4);
            for (k = 0; k < 3; k++) l->sdir[k] = o4[k];
        } else {
            float dflt[3] = { 0, 0, -1 };
            fp_lightfv(ctx, id, FP_SPOT_DIRECTION, dflt);
            fp_lightf(ctx, id, FP_SPOT_CUTOFF, 180.0f);
            fp_lightf(ctx, id, FP_SPOT_EXPONENT, 0.0f);
            l->sdir[0] = 0; l->sdir[1] = 0; l->sdir[2] = -1;
        }
        l->k[0] = 1; l->k[1] = 0; l->k[2] = 0;
        if ((kinds & CFG_ATT) || ((kinds & CFG_POS) && fpt_range(r, 0, 1))) {
            l->k[0] = (float)urange(r, 0.3, 1.5);
            l->k[1] = (float)urange(r, 0, 0.3);
            l->k[2] = (float)urange(r, 0, 0.1);
        }
        fp_lightf(ctx, id, FP_CONSTANT_ATTENUATION, (float)l->k[0]);
        fp_lightf(ctx, id, FP_LINEAR_ATTENUATION, (float)l->k[1]);
        fp_lightf(ctx, id, FP_QUADRATIC_ATTENUATION, (float)l->k[2]);
    }
    {
        float g[4] = { (float)urange(r, 0, 0.3), (float)urange(r, 0, 0.3),
                       (float)urange(r, 0, 0.3), 1 };
        fp_light_modelfv(ctx, FP_LIGHT_MODEL_AMBIENT, g);
        for (k = 0; k < 4; k++) s->gamb[k] = g[k];
    }
    s->local = (kinds & CFG_LOCAL) != 0;
    fp_light_modeli(ctx, FP_LIGHT_MODEL_LOCAL_VIEWER, s->local);
}

static void set_material(fp_context *ctx, fpt_rng *r, fp_enum face, rmat *m, double shin_max)
{
    float a[4], d[4], s[4], e[4], sh;
    int k;
    for (k = 0; k < 3; k++) {
        a[k] = (float)urange(r, 0, 1);
        d[k] = (float)urange(r, 0, 1);
        s[k] = (float)urange(r, 0, 1);
        e[k] = fpt_range(r, 0, 2) == 0 ? (float)urange(r, 0, 0.2) : 0.0f;
    }
    a[3] = 1; d[3] = (float)urange(r, 0.2, 1); s[3] = 1; e[3] = 1;
    sh = fpt_range(r, 0, 9) == 0 ? 0.0f : (float)urange(r, 1, shin_max);
    fp_materialfv(ctx, face, FP_AMBIENT, a);
    fp_materialfv(ctx, face, FP_DIFFUSE, d);
    fp_materialfv(ctx, face, FP_SPECULAR, s);
    fp_materialfv(ctx, face, FP_EMISSION, e);
    fp_materialf(ctx, face, FP_SHININESS, sh);
    for (k = 0; k < 4; k++) { m->amb[k] = a[k]; m->dif[k] = d[k]; m->spe[k] = s[k]; m->emi[k] = e[k]; }
    m->shin = sh;
}

static void rand_unit(fpt_rng *r, double v[3])
{
    do {
        v[0] = urange(r, -1, 1); v[1] = urange(r, -1, 1); v[2] = urange(r, -1, 1);
    } while (dot3(v, v) > 1.0 || dot3(v, v) < 1e-4);
    norm3(v);
}

static void random_modelview(fp_context *ctx, fpt_rng *r, float mv[16])
{
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_load_identity(ctx);
    fp_translatef(ctx, (float)urange(r, -2, 2), (float)urange(r, -2, 2), (float)urange(r, -2, 2));
    fp_rotatef(ctx, (float)urange(r, -180, 180), (float)urange(r, -1, 1),
               (float)urange(r, -1, 1), (float)urange(r, 0.1, 1));
    fp_get_matrixf(ctx, FP_MODELVIEW, mv);
}

/* eye = mv obj, so obj = R^T (eye - t) for the rigid mv; normals likewise */
static void eye_to_obj(const float mv[16], const double e[3], float o[3])
{
    int k;
    double d[3] = { e[0] - mv[12], e[1] - mv[13], e[2] - mv[14] };
    for (k = 0; k < 3; k++) o[k] = (float)(mv[4 * k] * d[0] + mv[4 * k + 1] * d[1] + mv[4 * k + 2] * d[2]);
}

static void dir_to_obj(const float mv[16], const double e[3], float o[3])
{
    int k;
    for (k = 0; k < 3; k++) o[k] = (float)(mv[4 * k] * e[0] + mv[4 * k + 1] * e[1] + mv[4 * k + 2] * e[2]);
}

/* The eye-space values the library will see for obj (float path mirrored in
 * double: eye = mv obj; normal = normalize(mv3 n), mv3 rigid). */
static void obj_to_eye(const float mv[16], const float o[3], double e[3])
{
    double p[4] = { o[0], o[1], o[2], 1 }, q[4];
    xform_point(mv, p, q);
    e[0] = q[0]; e[1] = q[1]; e[2] = q[2];
}

static void objn_to_eye(const float mv[16], const float o[3], double e[3])
{
    double p[4] = { o[0], o[1], o[2], 0 }, q[4];
    xform_point(mv, p, q);
    e[0] = q[0]; e[1] = q[1]; e[2] = q[2];
    norm3(e);
}

/* ---- 1. fp_light_eval, white box -------------------------------------------- */

static void test_eval(void)
{
    fpt_rng r = { 0x11647e57ULL };
    fp_context *ctx = fp_context_create(NULL, 8, 8, 0, NULL);
    const int ncfg = 400, nsamp = 250;
    static const unsigned kinds[] = { CFG_DIR, CFG_POS, CFG_POS | CFG_ATT, CFG_SPOT,
                                      CFG_DIR | CFG_LOCAL, CFG_POS | CFG_SPOT | CFG_LOCAL,
                                      CFG_DIR | CFG_POS | CFG_SPOT, CFG_DIR | CFG_POS | CFG_SPOT | CFG_LOCAL };
    int c, i, k;
    long samples = 0, skipped = 0, bad = 0, lit = 0;
    double maxerr = 0, sumerr = 0;

    for (c = 0; c < ncfg; c++) {
        rscene s;
        rmat m;
        float mv[16];
        unsigned kind = kinds[c % (sizeof kinds / sizeof kinds[0])];
        int nl = (int)fpt_range(&r, 1, c % 5 == 0 ? 8 : 3);
        random_modelview(ctx, &r, mv);
        set_lights(ctx, &r, &s, nl, kind, mv);
        set_material(ctx, &r, FP_FRONT_AND_BACK, &m, 128);
        fp_validate(ctx);
        FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "config %d: state error", c);
        FPT_CHECK(ctx->derived.lights.n == nl, "config %d: %d lights derived, %d enabled",
                  c, ctx->derived.lights.n, nl);
        for (i = 0; i < nsamp; i++) {
            double n[3], p[3], ref[4], margin;
            float nf[3], pf[3], got[4];
            if (i % 50 == 49) { n[0] = n[1] = n[2] = 0; }   /* zero normal */
            else rand_unit(&r, n);
            p[0] = urange(&r, -2, 2); p[1] = urange(&r, -2, 2); p[2] = urange(&r, -6, -1);
            for (k = 0; k < 3; k++) { nf[k] = (float)n[k]; pf[k] = (float)p[k]; n[k] = nf[k]; p[k] = pf[k]; }
            margin = ref_light(&s, &m, n, p, ref);
            if (margin < 1e-4) { skipped++; continue; }
            fp_light_eval(&ctx->derived.lights, &ctx->material[0], nf, pf, got);
            samples++;
            lit += g_unclamped;
            for (k = 0; k < 4; k++) {
                double e = fabs(got[k] - ref[k]);
                sumerr += e;
                if (e > maxerr) maxerr = e;
                if (e > 1e-4) {
                    if (bad < 10)
                        fprintf(stderr, "eval config %d (kind %u, %d lights) sample %d channel %d: "
                                "got %.6f ref %.6f\n", c, kind, nl, i, k, got[k], ref[k]);
                    bad++;
                }
            }
        }
    }
    printf("fp_light_eval: %ld samples (%ld with no channel clamped), %ld near a discontinuity skipped; "
           "max |err| %.3g, mean %.3g\n", samples, lit, skipped, maxerr, sumerr / (4.0 * samples));
    FPT_CHECK(bad == 0, "fp_light_eval: %ld channels off by more than 1e-4", bad);
    FPT_CHECK(lit > samples / 4, "too few samples in the unclamped range (%ld)", lit);
    fp_context_destroy(ctx);
}

/* ---- 2. FP_FLAT end to end ------------------------------------------------------- */

#define FW 256
#define FH 256

static const uint8_t *pixel(fp_context *ctx, int x, int y)
{
    int w, h, stride;
    uint8_t *b = fp_color_buffer(ctx, &w, &h, &stride);
    return b + (size_t)y * stride + 4 * (size_t)x;
}

static void test_flat(void)
{
    fpt_rng r = { 0xf1a7f1a7ULL };
    fp_context *ctx = fp_context_create(NULL, FW, FH, 0, NULL);
    const int ncfg = 24, cell = 16;
    int c, k;
    long tris = 0, bad = 0, skipped = 0, back = 0;
    int maxd = 0;

    for (c = 0; c < ncfg; c++) {
        rscene s;
        rmat mf, mb;
        float mv[16];
        static const unsigned kinds[] = { CFG_DIR, CFG_POS | CFG_ATT, CFG_SPOT | CFG_POS,
                                          CFG_DIR | CFG_POS | CFG_LOCAL,
                                          CFG_DIR | CFG_POS | CFG_SPOT | CFG_LOCAL };
        unsigned kind = kinds[c % 5];
        int two = c % 3 == 1, cm = c % 4 == 2;
        int cx, cy;

        /* eye x,y in [-4,4] fill the 256x256 window: pixel p <-> eye p/32 - 4 */
        fp_matrix_mode(ctx, FP_PROJECTION);
        fp_load_identity(ctx);
        fp_ortho(ctx, -4, 4, -4, 4, 1, 50);
        random_modelview(ctx, &r, mv);
        set_lights(ctx, &r, &s, (int)fpt_range(&r, 1, 4), kind, mv);
        set_material(ctx, &r, FP_FRONT_AND_BACK, &mf, 128);
        mb = mf;
        if (two) set_material(ctx, &r, FP_BACK, &mb, 128);
        fp_light_modeli(ctx, FP_LIGHT_MODEL_TWO_SIDE, two);
        if (cm) {
            fp_color_material(ctx, FP_FRONT_AND_BACK, FP_AMBIENT_AND_DIFFUSE);
            fp_enable(ctx, FP_COLOR_MATERIAL);
        } else {
            fp_disable(ctx, FP_COLOR_MATERIAL);
        }
        fp_enable(ctx, FP_LIGHTING);
        fp_enable(ctx, FP_NORMALIZE);
        fp_disable(ctx, FP_DEPTH_TEST);
        fp_disable(ctx, FP_CULL_FACE);
        fp_shade_model(ctx, FP_FLAT);
        fp_clear_color(ctx, 0, 0, 0, 0);
        fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        FPT_CHECK(strcmp(fp_current_span_name(ctx), "flat_noz") == 0,
                  "flat, no depth: span %s", fp_current_span_name(ctx));

        for (cy = 0; cy + cell <= FH; cy += cell)
            for (cx = 0; cx + cell <= FW; cx += cell) {
                double ec[3], e[3][3], nprov[3], nn[3], ref[4], margin, col[4];
                float o[3], no[3];
                int v, is_back = (two || c % 2) && fpt_range(&r, 0, 2) == 0;
                int pxx = cx + cell / 2, pxy = cy + cell / 2;
                const uint8_t *px;
                rmat mat;
                ec[0] = (pxx + 0.5) / 32.0 - 4.0;
                ec[1] = (pxy + 0.5) / 32.0 - 4.0;
                ec[2] = urange(&r, -8, -2);
                /* CCW around the centre (front), or CW (back), radius 6.5 px */
                for (v = 0; v < 3; v++) {
                    double a = 2.0943951023931957 * v + urange(&r, -0.3, 0.3);
                    e[v][0] = ec[0] + 6.5 / 32.0 * cos(is_back ? -a : a);
                    e[v][1] = ec[1] + 6.5 / 32.0 * sin(is_back ? -a : a);
                    e[v][2] = ec[2] + urange(&r, -0.05, 0.05);
                }
                for (k = 0; k < 3; k++) col[k] = urange(&r, 0, 1);
                col[3] = urange(&r, 0.3, 1);
                fp_begin(ctx, FP_TRIANGLES);
                for (v = 0; v < 3; v++) {
                    double nv[3];
                    rand_unit(&r, nv);
                    if (v == 2) memcpy(nprov, nv, sizeof nv);
                    dir_to_obj(mv, nv, no);
                    if (v == 2) objn_to_eye(mv, no, nprov);
                    fp_normal3fv(ctx, no);
                    fp_color4f(ctx, (float)col[0] * (v == 2), (float)col[1] * (v == 2),
                               (float)col[2], (float)col[3]);
                    eye_to_obj(mv, e[v], o);
                    if (v == 2) obj_to_eye(mv, o, e[2]);
                    fp_vertex3fv(ctx, o);
                }
                fp_end(ctx);
                /* the provoking (last) vertex supplies normal, position, colour */
                mat = is_back && two ? mb : mf;
                if (cm) {
                    double cc[4] = { (float)col[0], (float)col[1], (float)col[2], (float)col[3] };
                    memcpy(mat.amb, cc, sizeof cc);
                    memcpy(mat.dif, cc, sizeof cc);
                }
                for (k = 0; k < 3; k++) nn[k] = is_back && two ? -nprov[k] : nprov[k];
                margin = ref_light(&s, &mat, nn, e[2], ref);
                px = pixel(ctx, pxx, pxy);
                tris++;
                back += is_back;
                if (margin < 1e-4) { skipped++; continue; }
                for (k = 0; k < 4; k++) {
                    int want = (int)floor(ref[k] * 255.0 + 0.5), d = abs((int)px[k] - want);
                    if (d > maxd) maxd = d;
                    if (d > 1) {
                        if (bad < 10)
                            fprintf(stderr, "flat config %d (kind %u two %d cm %d) tri at (%d,%d)"
                                    " %s: channel %d pixel %d, reference %d (%.4f)\n", c, kind,
                                    two, cm, pxx, pxy, is_back ? "back" : "front",
                                    k, px[k], want, ref[k]);
                        bad++;
                    }
                }
            }
        FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "flat config %d: error %s", c,
                  fp_get_error_message(ctx));
    }
    printf("FP_FLAT: %ld triangles (%ld back-facing), %ld near a discontinuity skipped, "
           "max |pixel - round(255 ref)| = %d\n", tris, back, skipped, maxd);
    FPT_CHECK(bad == 0, "FP_FLAT: %ld channels off by more than 1", bad);
    fp_context_destroy(ctx);
}

/* ---- 3. FP_PHONG end to end ----------------------------------------------------- */

typedef struct {
    const char *name;
    unsigned kinds;
    int nl, persp, back;
} phong_case;

static void test_phong(void)
{
    static const phong_case cases[] = {
        { "directional",            CFG_DIR,                   1, 0, 0 },
        { "directional x3",         CFG_DIR,                   3, 0, 0 },
        { "positional+att",         CFG_POS | CFG_ATT,         1, 0, 0 },
        { "spot",                   CFG_SPOT,                  1, 0, 0 },
        { "local viewer",           CFG_DIR | CFG_LOCAL,       2, 0, 0 },
        { "mixed+local",            CFG_DIR | CFG_POS | CFG_SPOT | CFG_LOCAL, 4, 0, 0 },
        { "two-sided back",         CFG_DIR | CFG_POS,         2, 0, 1 },
        { "persp directional",      CFG_DIR,                   2, 1, 0 },
        { "persp positional+att",   CFG_POS | CFG_ATT,         2, 1, 0 },
        { "persp spot",             CFG_SPOT,                  2, 1, 0 },
        { "persp local viewer",     CFG_DIR | CFG_POS | CFG_LOCAL, 2, 1, 0 },
        { "persp two-sided back",   CFG_SPOT | CFG_LOCAL,      2, 1, 1 },
    };
    fpt_rng r = { 0x9807a1ULL };
    size_t ci;
    uint32_t *counts = (uint32_t *)malloc(sizeof(uint32_t) * FW * FH);
    fp_context *ctx = fp_context_create(NULL, FW, FH, 0, NULL);
    double all_max = 0;

    fp_set_write_counter(ctx, counts);
    for (ci = 0; ci < sizeof cases / sizeof cases[0]; ci++) {
        const phong_case *pc = &cases[ci];
        rscene s;
        rmat mf, mb, mat;
        float ident[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
        double e[3][3], n[3][3], win[3][2], invw[3];
        int v, k, x, y, rep;
        long npx = 0, skipped = 0, bad = 0, nonblack = 0, g_npx = 0, g_bad = 0;
        double maxe = 0, sume = 0, g_max = 0, g_sum = 0;

        for (rep = 0; rep < 2; rep++) {   /* two random configurations per case */
            fp_matrix_mode(ctx, FP_PROJECTION);
            fp_load_identity(ctx);
            if (pc->persp) fp_frustum(ctx, -1, 1, -1, 1, 1, 50);
            else fp_ortho(ctx, -4, 4, -4, 4, 1, 50);
            fp_matrix_mode(ctx, FP_MODELVIEW);
            fp_load_identity(ctx);
            set_lights(ctx, &r, &s, pc->nl, pc->kinds, ident);
            set_material(ctx, &r, FP_FRONT_AND_BACK, &mf, 60);
            mb = mf;
            if (pc->back) set_material(ctx, &r, FP_BACK, &mb, 60);
            fp_light_modeli(ctx, FP_LIGHT_MODEL_TWO_SIDE, pc->back);
            fp_disable(ctx, FP_COLOR_MATERIAL);
            fp_enable(ctx, FP_LIGHTING);
            fp_enable(ctx, FP_NORMALIZE);
            fp_enable(ctx, FP_DEPTH_TEST);
            fp_disable(ctx, FP_CULL_FACE);
            fp_shade_model(ctx, FP_PHONG);
            fp_clear_color(ctx, 0, 0, 0, 0);
            fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
            memset(counts, 0, sizeof(uint32_t) * FW * FH);

            /* eye-space triangle filling most of the view, depth varying */
            {
                double base[3][2] = { { -0.85, -0.8 }, { 0.9, -0.6 }, { -0.1, 0.9 } };
                for (v = 0; v < 3; v++) {
                    double z = pc->persp ? -urange(&r, 2.5, 8.0) : -urange(&r, 2.0, 8.0);
                    double sc = pc->persp ? -z : 4.0;
                    e[v][0] = (float)((base[v][0] + urange(&r, -0.05, 0.05)) * sc);
                    e[v][1] = (float)((base[v][1] + urange(&r, -0.05, 0.05)) * sc);
                    e[v][2] = (float)z;
                }
                if (pc->back) {   /* clockwise on screen */
                    double t[3];
                    memcpy(t, e[1], sizeof t); memcpy(e[1], e[2], sizeof t); memcpy(e[2], t, sizeof t);
                }
            }
            /* distinct normals, spread of up to ~70 degrees, towards the viewer */
            {
                double c0[3];
                rand_unit(&r, c0);
                c0[2] = fabs(c0[2]) + 1.0;
                norm3(c0);
                for (v = 0; v < 3; v++) {
                    double d[3];
                    rand_unit(&r, d);
                    for (k = 0; k < 3; k++) n[v][k] = c0[k] + 0.6 * d[k];
                    norm3(n[v]);
                    for (k = 0; k < 3; k++) n[v][k] = (float)n[v][k];
                    norm3(n[v]);
                }
            }
            fp_begin(ctx, FP_TRIANGLES);
            for (v = 0; v < 3; v++) {
                fp_normal3f(ctx, (float)n[v][0], (float)n[v][1], (float)n[v][2]);
                fp_vertex3f(ctx, (float)e[v][0], (float)e[v][1], (float)e[v][2]);
            }
            fp_end(ctx);
            FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "phong %s: error %s", pc->name,
                      fp_get_error_message(ctx));
            /* window positions */
            for (v = 0; v < 3; v++) {
                double xn, yn;
                if (pc->persp) { xn = e[v][0] / -e[v][2]; yn = e[v][1] / -e[v][2]; invw[v] = 1.0 / -e[v][2]; }
                else { xn = e[v][0] / 4.0; yn = e[v][1] / 4.0; invw[v] = 1.0; }
                win[v][0] = (xn + 1) * 0.5 * FW;
                win[v][1] = (yn + 1) * 0.5 * FH;
            }
            mat = pc->back ? mb : mf;
            {
                double D = (win[1][0] - win[0][0]) * (win[2][1] - win[0][1]) -
                           (win[2][0] - win[0][0]) * (win[1][1] - win[0][1]);
                long written = 0;
                for (y = 0; y < FH; y++)
                    for (x = 0; x < FW; x++) {
                        double px = x + 0.5, py = y + 0.5, lam[3], b[3], bs = 0;
                        double nn[3] = { 0, 0, 0 }, pp[3] = { 0, 0, 0 }, ref[4], margin;
                        const uint8_t *pix;
                        if (!counts[y * FW + x]) continue;
                        written++;
                        FPT_CHECK(counts[y * FW + x] == 1, "phong: pixel written %u times",
                                  counts[y * FW + x]);
                        for (v = 0; v < 3; v++) {
                            int j = (v + 1) % 3, l = (v + 2) % 3;
                            lam[v] = ((win[j][0] - px) * (win[l][1] - py) -
                                      (win[l][0] - px) * (win[j][1] - py)) / D;
                            b[v] = lam[v] * invw[v];
                            bs += b[v];
                        }
                        for (v = 0; v < 3; v++) {
                            b[v] /= bs;
                            for (k = 0; k < 3; k++) {
                                nn[k] += b[v] * n[v][k];
                                pp[k] += b[v] * e[v][k];
                            }
                        }
                        norm3(nn);
                        if (pc->back) for (k = 0; k < 3; k++) nn[k] = -nn[k];
                        margin = ref_light(&s, &mat, nn, pp, ref);
                        if (margin < 1e-4) { skipped++; continue; }
                        pix = pixel(ctx, x, y);
                        npx++;
                        if (pix[0] + pix[1] + pix[2] > 30) nonblack++;
                        for (k = 0; k < 4; k++) {
                            double err = fabs(pix[k] - ref[k] * 255.0);
                            sume += err;
                            if (err > maxe) maxe = err;
                            if (err > 1.0) {
                                if (bad < 5)
                                    fprintf(stderr, "phong %s: pixel (%d,%d) channel %d = %d, "
                                            "reference %.3f\n", pc->name, x, y, k, pix[k],
                                            ref[k] * 255.0);
                                bad++;
                            }
                        }
                    }
                FPT_CHECK(written > 10000, "phong %s: only %ld pixels written", pc->name, written);
            }
            /* the same triangle Gouraud-shaded (FP_SMOOTH): per-vertex GL
             * lighting, colours interpolated perspective-correctly */
            {
                double vc[3][4];
                for (v = 0; v < 3; v++) {
                    double nv[3];
                    for (k = 0; k < 3; k++) nv[k] = pc->back ? -n[v][k] : n[v][k];
                    ref_light(&s, &mat, nv, e[v], vc[v]);
                }
                fp_shade_model(ctx, FP_SMOOTH);
                fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
                memset(counts, 0, sizeof(uint32_t) * FW * FH);
                fp_begin(ctx, FP_TRIANGLES);
                for (v = 0; v < 3; v++) {
                    fp_normal3f(ctx, (float)n[v][0], (float)n[v][1], (float)n[v][2]);
                    fp_vertex3f(ctx, (float)e[v][0], (float)e[v][1], (float)e[v][2]);
                }
                fp_end(ctx);
                {
                    double D = (win[1][0] - win[0][0]) * (win[2][1] - win[0][1]) -
                               (win[2][0] - win[0][0]) * (win[1][1] - win[0][1]);
                    for (y = 0; y < FH; y++)
                        for (x = 0; x < FW; x++) {
                            double px = x + 0.5, py = y + 0.5, b[3], bs = 0;
                            const uint8_t *pix;
                            if (!counts[y * FW + x]) continue;
                            for (v = 0; v < 3; v++) {
                                int j = (v + 1) % 3, l = (v + 2) % 3;
                                b[v] = ((win[j][0] - px) * (win[l][1] - py) -
                                        (win[l][0] - px) * (win[j][1] - py)) / D * invw[v];
                                bs += b[v];
                            }
                            pix = pixel(ctx, x, y);
                            g_npx++;
                            for (k = 0; k < 4; k++) {
                                double ref = (b[0] * vc[0][k] + b[1] * vc[1][k] + b[2] * vc[2][k]) / bs;
                                double err = fabs(pix[k] - ref * 255.0);
                                g_sum += err;
                                if (err > g_max) g_max = err;
                                if (err > 1.0) {
                                    if (g_bad < 5)
                                        fprintf(stderr, "gouraud %s: pixel (%d,%d) channel %d = %d, "
                                                "reference %.3f\n", pc->name, x, y, k, pix[k],
                                                ref * 255.0);
                                    g_bad++;
                                }
                            }
                        }
                }
            }
        }
        printf("FP_SMOOTH %-21s %6ld px, max |err| %.3f, mean %.4f (8-bit units)\n", pc->name,
               g_npx, g_max, g_npx ? g_sum / (4.0 * g_npx) : 0.0);
        FPT_CHECK(g_bad == 0, "gouraud %s: %ld channels off by more than 1", pc->name, g_bad);
        FPT_CHECK(g_npx > 20000, "gouraud %s: only %ld pixels", pc->name, g_npx);
        printf("FP_PHONG %-22s %6ld px, %4ld skipped, max |err| %.3f, mean %.4f (8-bit units)\n",
               pc->name, npx, skipped, maxe, npx ? sume / (4.0 * npx) : 0.0);
        FPT_CHECK(bad == 0, "phong %s: %ld channels off by more than 1", pc->name, bad);
        FPT_CHECK(nonblack > npx / 10, "phong %s: image mostly black (%ld of %ld lit)",
                  pc->name, nonblack, npx);
        if (maxe > all_max) all_max = maxe;
    }
    printf("FP_PHONG overall max |err| %.3f\n", all_max);
    fp_set_write_counter(ctx, NULL);
    fp_context_destroy(ctx);
    free(counts);
}

int main(void)
{
    test_eval();
    test_flat();
    test_phong();
    return fpt_finish("test_lighting");
}
