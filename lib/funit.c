/*
 * funit.c - the function processing unit: shading set-up per triangle and
 * the span functions (Z, shading quantities, colour) that feed the
 * frame-buffer accessor.
 *
 * What is interpolated how:
 *   Z                 linearly in screen space: window z is an affine
 *                     function of window x, y, so this is exact.
 *   Gouraud colours,  perspective-correctly, as GL and Mesa do: the planes
 *   Phong normals,    hold a*q and q, q = (1/w) / max_vertex(1/w) in (0,1],
 *   eye positions     and each pixel divides (normals need no division:
 *   and colours       normalizing cancels q).  A triangle whose vertices
 *                     share one w (orthographic, or parallel to the image)
 *                     is affine and skips the division.  Set-up makes q
 *                     with the depth plane (t->qv, t->persp, the plane
 *                     t->q, which becomes register lin_q).
 *   fast Phong        quadratics in screen x, y (eq. 3), as Bishop & Weimer
 *                     and the paper define them: the normal is modelled as
 *                     linear in screen space, N = A x + B y + C, from the
 *                     three vertex normals.  Perspective curvature of the
 *                     normal across one triangle is second order in its
 *                     depth range and is part of the approximation error.
 *
 * Fast Phong, per light i (at most FP_MAX_LIGHTS):
 *   D_i(x,y) ~ N.L_i/|N|, S_i(x,y) ~ N.H_i/|N|   Taylor quadratics
 *   colour = emission + ambient terms
 *          + sum_i dcol_i max(D_i, 0) + [D_i > 0] scol_i pow(S_i)
 *   with L_i, H_i and att_i*spot_i constant over the triangle: exact for
 *   directional lights and an infinite viewer (Bishop & Weimer's case);
 *   for positional lights, spots or a local viewer they are taken at the
 *   expansion point.  pow(S) comes from a table of FP_POW_TABLE_SIZE
 *   intervals with linear interpolation: error <= p(p-1)/(8 n^2) <= 1.2e-4
 *   for shininess p <= 128 (n = 4096).
 * Error bound of fast Phong against exact per-pixel Phong: the Taylor
 *   remainder, third order in the distance from the expansion point times
 *   the normal's angular rate (so it grows with the spread of the vertex
 *   normals and, for the specular term, with p), plus the quadratics'
 *   fixed-point rounding (< 2^-15, interp.h), plus the power table (above),
 *   plus 8-bit rounding (1/2 unit).  The coefficients are range-checked:
 *   a triangle whose quadratics could exceed +-2^21 anywhere in its
 *   bounding box (or whose centre normal is zero) is shaded exactly
 *   instead and counted in fastphong_fallbacks.
 */
#include "context.h"
#include "setup.h"
#include "fbaccess.h"
#include "fpmath.h"
#include "simd.h"
#include <math.h>
#include <string.h>
#if defined(__SSE2__) && defined(__x86_64__)
#define FP_FUNIT_SSE2 1
#include <emmintrin.h>
#endif

#if defined(__GNUC__)
#define FP_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define FP_ALWAYS_INLINE inline
#endif

void fp_build_pow_table(float *tab, float shininess)
{
    int i;
    for (i = 0; i <= FP_POW_TABLE_SIZE; i++)
        tab[i] = (float)pow((double)i / FP_POW_TABLE_SIZE, (double)shininess);
    if (shininess == 0.0f) tab[0] = 0.0f;   /* n.h <= 0 contributes nothing */
}

/* ---- set-up --------------------------------------------------------------- */

/* A triangle's attribute planes are gathered (their vertex values) and
 * then set up together (fp_setup_planes: two at a time with SSE2), and
 * the q plane, which set-up made (t->q), last.  add_* return the register
 * each plane will have; planes_done sets them up. */
typedef struct planes {
    int n;
    int q;   /* 1: register n is q (nothing is added after it) */
    double a0[FP_MAX_LIN], a1[FP_MAX_LIN], a2[FP_MAX_LIN];
} planes;

static int add_q(const fp_tri *t, planes *P)
{
    P->q = 1;
    return t->nlin + P->n;
}

/* n attributes of one vertex, each times s, into d: two at a time in
 * SSE2 doubles (the conversion to double and the product as the scalar
 * code's, per element). */
static FP_ALWAYS_INLINE void attr_times(double *d, const float *a, double s, int n)
{
    int k = 0;
#ifdef FP_FUNIT_SSE2
    const __m128d S = _mm_set1_pd(s);
    for (; k + 1 < n; k += 2) {
        const __m128 f = _mm_castsi128_ps(_mm_loadl_epi64((const __m128i *)(a + k)));
        _mm_storeu_pd(d + k, _mm_mul_pd(_mm_cvtps_pd(f), S));
    }
#endif
    for (; k < n; k++) d[k] = a[k] * s;
}

/* Planes of n consecutive attributes (times q when perspective). */
static FP_ALWAYS_INLINE int add_attr(const fp_tri *t, planes *P, const fp_wvert *w[3],
                                     const double q[3], int offset, int n, int face_neg)
{
    const int k = P->n, first = t->nlin + k;
    /* (+-1) a q: the factor 1 left out, -1 a negation (both exact; a
     * negated q gives the negated product, -a q, bit for bit) */
    const double s = face_neg ? -1.0 : 1.0;
    attr_times(P->a0 + k, w[0]->v->a + offset, s * q[0], n);
    attr_times(P->a1 + k, w[1]->v->a + offset, s * q[1], n);
    attr_times(P->a2 + k, w[2]->v->a + offset, s * q[2], n);
    P->n = k + n;
    return first;
}

/* Sets up the gathered planes with fn, validate's plane function
 * (derived.planes); returns their range bits (fp_setup_planes). */
static FP_ALWAYS_INLINE uint64_t planes_done(fp_planes_fn fn, fp_tri *t, planes *P)
{
    uint64_t m = fn(t, P->n, P->a0, P->a1, P->a2, FP_LFRAC, &t->lin[t->nlin]);
    t->nlin += P->n;
    if (P->q) {
        t->lin[t->nlin++] = t->q;
        m |= fp_setup_range_bits(&t->q);
    }
    P->n = P->q = 0;
    return m;
}

static void setup_material(const fp_context *ctx, fp_shade *sh, int face)
{
    sh->mat = ctx->material[face];
    sh->cm = (ctx->enables & FP_EN_COLOR_MATERIAL) &&
             (ctx->cm_face == FP_FRONT_AND_BACK ||
              ctx->cm_face == (face ? FP_BACK : FP_FRONT));
    sh->cm_mode = ctx->cm_mode;
    sh->trk = !sh->cm ? 0
            : sh->cm_mode == FP_AMBIENT ? FP_TRK_AMBIENT
            : sh->cm_mode == FP_DIFFUSE ? FP_TRK_DIFFUSE
            : sh->cm_mode == FP_SPECULAR ? FP_TRK_SPECULAR
            : sh->cm_mode == FP_EMISSION ? FP_TRK_EMISSION
            : FP_TRK_AMBIENT | FP_TRK_DIFFUSE;
}

/* material_done: setup_material(ctx, sh, face) has been called already
 * (a fast-Phong triangle shaded exactly).  Returns the planes' range bits
 * (planes_done). */
static uint64_t setup_phong(const fp_context *ctx, fp_tri *t, const fp_wvert *w[3],
                       const double q[3], int face, int material_done)
{
    fp_shade *sh = &t->sh;
    planes P;
    P.n = P.q = 0;
    if (!material_done) setup_material(ctx, sh, face);
    sh->kind = FP_SK_PHONG;
    sh->ls = &ctx->derived.lights;
    sh->back = face;
    sh->lin_n = add_attr(t, &P, w, q, FP_VA_NORMAL, 3, face);
    sh->lin_p = sh->ls->needs_eye_pos ? add_attr(t, &P, w, q, FP_VA_EYE, 3, 0) : -1;
    sh->lin_c = sh->cm ? add_attr(t, &P, w, q, FP_VA_COLOR, 4, 0) : -1;
    sh->lin_q = (sh->persp && (sh->lin_p >= 0 || sh->lin_c >= 0))
                ? add_q(t, &P) : -1;
    return planes_done(ctx->derived.planes, t, &P);
}

/* Re-express a quadratic about (ue, ve) in the local frame (u, v), check
 * its range over the bounding box and load the interpolator registers. */
int fp_funit_load_quadratic(fp_tri *t, const double T[6], double ue, double ve)
{
    double c0 = T[0] - T[1] * ue - T[2] * ve + T[3] * ue * ve + T[4] * ue * ue + T[5] * ve * ve;
    double cu = T[1] - T[3] * ve - 2.0 * T[4] * ue;
    double cv = T[2] - T[3] * ue - 2.0 * T[5] * ve;
    double U = t->x1 - t->x0 + 1, V = t->y1 - t->y0 + 1;
    double bound = fabs(c0) + fabs(cu) * U + fabs(cv) * V + fabs(T[3]) * U * V +
                   fabs(T[4]) * U * U + fabs(T[5]) * V * V;
    fp_quadreg *q;
    fp_reg t0, t1, t2, t3, t4, t5;
    if (!(bound < 2097152.0)) return -1;   /* 2^21, also catches NaN */
    if (t->nquad >= FP_MAX_QUAD) return -1;
    /* |F| < 2^10 over the box: the register (2^40 F, plus the coefficients'
     * rounding, far below 2^49 on any box) stays within +-2^50 */
    if (!(bound < 1024.0)) t->wide |= FP_WIDE_QUAD;
    t0 = fp_fix(c0, FP_QFRAC);  t1 = fp_fix(cu, FP_QFRAC);
    t2 = fp_fix(cv, FP_QFRAC);  t3 = fp_fix(T[3], FP_QFRAC);
    t4 = fp_fix(T[4], FP_QFRAC); t5 = fp_fix(T[5], FP_QFRAC);
    q = &t->quad[t->nquad];
    q->f = t0;
    q->fx = t1 + t4;
    q->fy = t2 + t5;
    q->fxx = 2 * t4;
    q->fxy = t3;
    q->fyy = 2 * t5;
    return t->nquad++;
}

void fp_funit_setup(const fp_context *ctx, fp_tri *t, const fp_wvert *w[3], int front,
                    const fp_vertex *prov, fp_frame_stats *fs)
{
    const fp_derived *d = &ctx->derived;
    fp_shade *sh = &t->sh;
    int face = (!front && d->two_side) ? 1 : 0;
    const double *q = t->qv;
    uint64_t range = 0;   /* range bits of t->lin (fp_setup_planes) */
    int k;

    sh->kind = d->kind;
    sh->dm = d->dm;
    sh->cm = 0;
    sh->back = 0;
    sh->lin_c = sh->lin_n = sh->lin_p = sh->lin_q = -1;
    sh->persp = t->persp;

    switch (sh->kind) {
    case FP_SK_FLAT: {
        const float *c = &prov->a[face ? FP_VA_LIT1 : FP_VA_LIT0];
        for (k = 0; k < 4; k++) sh->flat_rgba[k] = fp_fb_unorm8(c[k]);
        break;
    }
    case FP_SK_LINEAR: {
        planes P;
        P.n = P.q = 0;
        sh->lin_c = add_attr(t, &P, w, q, face ? FP_VA_LIT1 : FP_VA_LIT0, 4, 0);
        if (sh->persp) sh->lin_q = add_q(t, &P);
        range = planes_done(ctx->derived.planes, t, &P);
        break;
    }
    case FP_SK_PHONG:
        range = setup_phong(ctx, t, w, q, face, 0);
        break;
    default: {
        fp_fallback why = FP_FALLBACK_NONE;
        setup_material(ctx, sh, face);
        sh->kind = FP_SK_FASTPHONG;
        sh->ls = &d->lights;
        sh->powtab = d->powtab[face];
        sh->any_spec = d->spec[face];
        if (fp_quadratic_setup(ctx, t, w, q, face, &why)) {
            t->st.quadratics = (uint32_t)t->nquad;
            if (sh->cm) {
                planes P;
                P.n = P.q = 0;
                sh->lin_c = add_attr(t, &P, w, q, FP_VA_COLOR, 4, 0);
                sh->lin_q = sh->persp ? add_q(t, &P) : -1;
                range = planes_done(ctx->derived.planes, t, &P);
            }
        } else {
            /* shade this one exactly (out of range, over the tolerance, or
             * too small to be worth it) */
            t->nlin = t->nquad = 0;
            sh->lin_c = sh->lin_n = sh->lin_p = sh->lin_q = -1;
            range = setup_phong(ctx, t, w, q, face, 1);
            t->st.exact = (uint32_t)why;
            if (why == FP_FALLBACK_SMALL) fs->fastphong_small++;
            else fs->fastphong_fallbacks++;
        }
        break;
    }
    }
    /* a linear register is within +-2^50 over the box when its signed
     * origin value and increments bound it there: then that integer
     * polynomial, congruent to the register modulo 2^64 and below 2^63,
     * is the register's value at every pixel of the box */
    {
        /* First in integers: when the box is under 2^13 pixels a side and
         * every origin value and increment lies in [-2^35, 2^35) (each
         * plus 2^35 is below 2^36: fp_setup_planes' range bits of
         * every plane set up here), the bound below is under
         * 2^35 (1 + 2 (2^13 - 1)) < 2^50, in double as well: nothing to
         * compute.  Otherwise the bound in double, register by register. */
        const uint64_t m = range |
            (uint64_t)((t->x1 - t->x0) | (t->y1 - t->y0)) << 23;   /* 2^13 -> bit 36 */
        if (m >> 36) {
            double U = t->x1 - t->x0, V = t->y1 - t->y0;
            for (k = 0; k < t->nlin; k++) {
                const fp_linreg *r = &t->lin[k];
                double b = fabs((double)(int64_t)r->v) + fabs((double)(int64_t)r->dx) * U +
                           fabs((double)(int64_t)r->dy) * V;
                if (!(b < 1125899906842624.0)) t->wide |= FP_WIDE_LIN;   /* 2^50 */
            }
        }
    }
    /* chosen at validate: the state's span, or the exact-Phong span for a
     * fast-Phong triangle that falls back; and its batch form */
    {
        const fp_span_entry *e = sh->kind == d->kind
            ? d->span[sh->persp][sh->kind == FP_SK_FASTPHONG ? (sh->nl > 0) : 0]
            : d->span_fallback[sh->persp];
        t->span = e->fn;
        t->runs = t->nquad ? NULL : e->runs;   /* the traversal's batch form has none */
    }
}

/* ---- span functions -------------------------------------------------------
 * One body, instantiated with constant keys for the fast paths and with
 * run-time keys (-1) for the generic function.  The arithmetic is the same
 * in all, so they give identical pixels.                                    */

#define KEY(c, rt) ((c) < 0 ? (rt) : (c))

/* Registers to float through double (fpmath.h), as the SIMD spans do. */
static FP_ALWAYS_INLINE float lin_f(fp_reg r)
{
    return fp_reg_fs(r, 1.0 / 4294967296.0);      /* 2^-FP_LFRAC */
}

static FP_ALWAYS_INLINE float quad_f(fp_reg r)
{
    return fp_reg_fs(r, 1.0 / 1099511627776.0);   /* 2^-FP_QFRAC */
}

/* Attribute k of n at the pixel: a*q / q, or a. */
static FP_ALWAYS_INLINE void attr(const fp_reg *lin, int first, int n, int qreg,
                                  int persp, float *out)
{
    int k;
    if (persp && qreg >= 0) {
        float inv = 1.0f / fp_reg_f(lin[qreg]);
        for (k = 0; k < n; k++) out[k] = fp_reg_f(lin[first + k]) * inv;
    } else {
        for (k = 0; k < n; k++) out[k] = lin_f(lin[first + k]);
    }
}

/* The pixel's unit normal and eye position from its registers. */
static FP_ALWAYS_INLINE void pixel_normal_pos(const fp_shade *sh, const fp_reg *lin,
                                              int persp, float n[3], float p[3])
{
    float l2;
    n[0] = fp_reg_f(lin[sh->lin_n]);
    n[1] = fp_reg_f(lin[sh->lin_n + 1]);
    n[2] = fp_reg_f(lin[sh->lin_n + 2]);
    l2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (l2 > 0.0f) {
        float s = 1.0f / sqrtf(l2);
        n[0] *= s; n[1] *= s; n[2] *= s;
    }
    if (sh->lin_p >= 0) attr(lin, sh->lin_p, 3, sh->lin_q, persp, p);
}

static FP_ALWAYS_INLINE void shade_phong(const fp_shade *sh, const fp_reg *lin,
                                         int persp, float rgba[4])
{
    float n[3], p[3] = { 0, 0, 0 };
    pixel_normal_pos(sh, lin, persp, n, p);
    if (sh->cm) {
        fp_material m = sh->mat;
        float c[4];
        attr(lin, sh->lin_c, 4, sh->lin_q, persp, c);
        fp_material_track(&m, sh->cm_mode, c);
        fp_light_eval_inline(sh->ls, &m, n, p, rgba, 0);
    } else {
        fp_light_eval_inline(sh->ls, &sh->mat, n, p, rgba, 0);
    }
}

/* Exact Phong at a pixel of the exact-Phong span (span_body, phong_pixel)
 * when no colour material, local viewer or spot light is in play (what the
 * SIMD spans take too): lighting.h's equation with those branches folded. */
static FP_ALWAYS_INLINE void shade_phong_plain(const fp_shade *sh, const fp_reg *lin,
                                               int persp, float rgba[4])
{
    float n[3], p[3] = { 0, 0, 0 };
    pixel_normal_pos(sh, lin, persp, n, p);
    fp_light_eval_inline(sh->ls, &sh->mat, n, p, rgba, 1);
}

/* A one-pixel exact-Phong span under LESS without a write counter and
 * with shade_phong_plain's conditions: the depth test and, when it passes,
 * the pixel, without span_body's set-up and stepping. */
static FP_ALWAYS_INLINE void phong_pixel(const fp_fb *fb, fp_tri *t, const fp_span *s)
{
    uint32_t *zb = fb->depth + (size_t)s->y * fb->dstride + (size_t)s->x;
    const uint32_t d = fp_fb_depth(s->z, t->zlo, t->zhi);
    if (d < *zb) {
        float c[4];
        shade_phong_plain(&t->sh, s->lin, t->sh.persp, c);
        fp_fb_write(fb->color + (size_t)s->y * fb->stride + 4 * (size_t)s->x,
                    c[0], c[1], c[2], c[3]);
        *zb = d;
        t->st.written++;
    } else {
        t->st.depth_rejected++;
    }
}

static FP_ALWAYS_INLINE void shade_fast(const fp_shade *sh, const fp_reg *lin,
                                        const fp_reg *qf, int nquad, int persp,
                                        float rgba[4])
{
    float qv[FP_MAX_QUAD], c[4];
    int k;
    for (k = 0; k < nquad; k++) qv[k] = quad_f(qf[k]);
    if (sh->cm) attr(lin, sh->lin_c, 4, sh->lin_q, persp, c);
    fp_fast_colour(sh, qv, sh->cm ? c : NULL, rgba);
}

/* The linear kind with constant keys: span_body's loop on the five
 * registers it reads (colour at lin_c, q at lin_q), held in locals so that
 * the compiler keeps them in registers across the colour stores; the same
 * operations per pixel as span_body's. */
static FP_ALWAYS_INLINE void span_linear(const fp_fb *fb, fp_tri *t, fp_span *s,
                                         const int persp, const int dm)
{
    const fp_shade *sh = &t->sh;
    const int lc = sh->lin_c, lq = persp ? sh->lin_q : -1;
    const ptrdiff_t step = s->dir;
    uint8_t *px = fb->color + (size_t)s->y * fb->stride + 4 * (size_t)s->x;
    uint32_t *zb = fb->depth + (size_t)s->y * fb->dstride + (size_t)s->x;
    uint32_t *wc = fb->counter ? fb->counter + (size_t)s->y * fb->dstride + (size_t)s->x
                               : NULL;
    const uint32_t zlo = t->zlo, zhi = t->zhi;
    fp_reg z = s->z, c0 = s->lin[lc], c1 = s->lin[lc + 1], c2 = s->lin[lc + 2],
           c3 = s->lin[lc + 3], q = lq >= 0 ? s->lin[lq] : 0;
    const fp_reg dz = s->dz, d0 = s->dlin[lc], d1 = s->dlin[lc + 1], d2 = s->dlin[lc + 2],
                 d3 = s->dlin[lc + 3], dq = lq >= 0 ? s->dlin[lq] : 0;
    uint32_t written = 0;
    int i;

    for (i = 0; i < s->n; i++) {
        const uint32_t d = fp_fb_depth(z, zlo, zhi);
        if (dm == FP_DM_OFF || d < *zb) {
            float r, g, b, a;
            if (lq >= 0) {
                float inv = 1.0f / fp_reg_f(q);
                r = fp_reg_f(c0) * inv; g = fp_reg_f(c1) * inv;
                b = fp_reg_f(c2) * inv; a = fp_reg_f(c3) * inv;
            } else {
                r = lin_f(c0); g = lin_f(c1); b = lin_f(c2); a = lin_f(c3);
            }
            fp_fb_write(px, r, g, b, a);
            if (dm == FP_DM_LESS) *zb = d;
            if (wc) (*wc)++;
            written++;
        }
        z += dz; c0 += d0; c1 += d1; c2 += d2; c3 += d3; q += dq;
        px += 4 * step;
        zb += step;
        if (wc) wc += step;
    }
    t->st.depth_rejected += (uint32_t)s->n - written;
    t->st.written += written;
}

static FP_ALWAYS_INLINE void span_body(const fp_fb *fb, fp_tri *t, fp_span *s,
                                       const int kind_c, const int persp_c,
                                       const int dm_c, const int nquad_c)
{
    const fp_shade *sh = &t->sh;
    const int kind = KEY(kind_c, sh->kind);
    const int persp = KEY(persp_c, sh->persp);
    const int dm = KEY(dm_c, sh->dm);
    const fp_enum func = fb->depth_func;
    const int zwrite = dm == FP_DM_LESS || (dm == FP_DM_GENERIC && fb->depth_mask);
    const ptrdiff_t step = s->dir;
    uint8_t *px = fb->color + (size_t)s->y * fb->stride + 4 * (size_t)s->x;
    uint32_t *zb = fb->depth + (size_t)s->y * fb->dstride + (size_t)s->x;
    uint32_t *wc = fb->counter ? fb->counter + (size_t)s->y * fb->dstride + (size_t)s->x
                               : NULL;
    const int nlin = t->nlin, nquad = KEY(nquad_c, t->nquad);
    const int plain = kind_c == FP_SK_PHONG && !sh->cm && !sh->ls->local_viewer &&
                      !sh->ls->any_spot;
    fp_reg z = s->z;
    uint32_t rejected = 0, written = 0;
    int i, k;

    if (kind_c == FP_SK_LINEAR && persp_c >= 0 && (dm_c == FP_DM_LESS || dm_c == FP_DM_OFF)) {
        span_linear(fb, t, s, persp_c, dm_c);
        return;
    }
    if (kind_c == FP_SK_PHONG && dm_c == FP_DM_LESS && s->n == 1 && !wc && plain) {
        phong_pixel(fb, t, s);
        return;
    }
    for (i = 0; i < s->n; i++) {
        const uint32_t d = fp_fb_depth(z, t->zlo, t->zhi);
        int pass;
        if (dm == FP_DM_OFF) pass = 1;
        else if (dm == FP_DM_LESS) pass = d < *zb;
        else pass = fp_fb_depth_pass(func, d, *zb);
        if (pass) {
            if (kind == FP_SK_FLAT) {
                memcpy(px, sh->flat_rgba, 4);
            } else {
                float c[4];
                if (kind == FP_SK_LINEAR) attr(s->lin, sh->lin_c, 4, sh->lin_q, persp, c);
                else if (kind == FP_SK_PHONG && kind_c == FP_SK_PHONG && plain)
                    shade_phong_plain(sh, s->lin, persp, c);
                else if (kind == FP_SK_PHONG) shade_phong(sh, s->lin, persp, c);
                else shade_fast(sh, s->lin, s->qf, nquad, persp, c);
                fp_fb_write(px, c[0], c[1], c[2], c[3]);
            }
            if (zwrite) *zb = d;
            if (wc) (*wc)++;
            written++;
        } else {
            rejected++;
        }
        /* step the interpolators one pixel in dir */
        z += s->dz;
        if (kind != FP_SK_FLAT)
            for (k = 0; k < nlin; k++) s->lin[k] += s->dlin[k];
        if (kind == FP_SK_FASTPHONG)
            for (k = 0; k < nquad; k++) { s->qf[k] += s->qd[k]; s->qd[k] += s->qdd[k]; }
        px += 4 * step;
        zb += step;
        if (wc) wc += step;
    }
    t->st.depth_rejected += rejected;
    t->st.written += written;
}

#define SPAN(name, kind, persp, dm, nquad)                                    \
    void fp_##name(const fp_fb *fb, fp_tri *t, fp_span *s)                    \
    {                                                                         \
        span_body(fb, t, s, kind, persp, dm, nquad);                          \
    }

SPAN(span_flat_zless,          FP_SK_FLAT,      0, FP_DM_LESS, 0)
SPAN(span_flat_noz,            FP_SK_FLAT,      0, FP_DM_OFF,  0)
SPAN(span_linear_affine_zless, FP_SK_LINEAR,    0, FP_DM_LESS, 0)
SPAN(span_linear_persp_zless,  FP_SK_LINEAR,    1, FP_DM_LESS, 0)
SPAN(span_linear_affine_noz,   FP_SK_LINEAR,    0, FP_DM_OFF,  0)
SPAN(span_linear_persp_noz,    FP_SK_LINEAR,    1, FP_DM_OFF,  0)
SPAN(span_phong_zless,         FP_SK_PHONG,    -1, FP_DM_LESS, 0)
SPAN(span_fast_folded_zless,   FP_SK_FASTPHONG,-1, FP_DM_LESS, 3)
SPAN(span_fast_lights_zless,   FP_SK_FASTPHONG,-1, FP_DM_LESS, -1)
SPAN(span_generic,             -1,             -1, -1,        -1)


static const fp_span_entry span_table[] = {
    { FP_SK_FLAT,      -1, FP_DM_LESS, -1, fp_span_flat_zless,          "flat_zless", NULL },
    { FP_SK_FLAT,      -1, FP_DM_OFF,  -1, fp_span_flat_noz,            "flat_noz", NULL },
    { FP_SK_LINEAR,     0, FP_DM_LESS, -1, fp_span_linear_affine_zless, "linear_affine_zless", NULL },
    { FP_SK_LINEAR,     1, FP_DM_LESS, -1, fp_span_linear_persp_zless,  "linear_persp_zless", NULL },
    { FP_SK_LINEAR,     0, FP_DM_OFF,  -1, fp_span_linear_affine_noz,   "linear_affine_noz", NULL },
    { FP_SK_LINEAR,     1, FP_DM_OFF,  -1, fp_span_linear_persp_noz,    "linear_persp_noz", NULL },
    { FP_SK_PHONG,     -1, FP_DM_LESS, -1, fp_span_phong_zless,         "phong_zless", NULL },
    { FP_SK_FASTPHONG, -1, FP_DM_LESS,  0, fp_span_fast_folded_zless,   "fastphong_folded_zless", NULL },
    { FP_SK_FASTPHONG, -1, FP_DM_LESS,  1, fp_span_fast_lights_zless,   "fastphong_lights_zless", NULL },
    { -1,              -1, -1,         -1, fp_span_generic,             "generic", NULL }
};

const fp_span_entry *fp_choose_span(int kind, int persp, int dm, int lights,
                                    int fast_paths)
{
    size_t i, n = sizeof span_table / sizeof span_table[0];
    if (fast_paths) {
        for (i = 0; i + 1 < n; i++) {
            const fp_span_entry *e = &span_table[i];
            if ((e->kind < 0 || e->kind == kind) && (e->persp < 0 || e->persp == persp) &&
                (e->dm < 0 || e->dm == dm) && (e->lights < 0 || e->lights == lights))
                return e;
        }
    }
    return &span_table[n - 1];
}
