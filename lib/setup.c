/*
 * setup.c - triangle setup (the geometry engine's loading of the register
 * block, paper Section V).
 *
 * Vertices arrive snapped to 1/256 pixel (8 sub-pixel bits).  The three
 * edge functions are exact 64-bit integers:
 *
 *     E(p) = A (px - xa) + B (py - ya),  A = ya - yb,  B = xb - xa
 *
 * for the directed edge a->b of the counter-clockwise triangle, positive on
 * its left, i.e. inside.  They are evaluated at pixel centres
 * (256 x + 128, 256 y + 128).  Fill rule: the top-left rule of a y-down
 * raster (Direct3D's, and the one Mesa's llvmpipe applies to GL, measured
 * with OSMesa and EGL: tests/regression).  In GL's y-up window coordinates
 * that owns centres on "left" edges, whose interior lies to their right
 * (A > 0), and on horizontal edges with the interior above them (A == 0,
 * B > 0: the top edge of the y-down image); a centre exactly on any other
 * edge is outside.  Setup folds this into a bias of -1 on the other edges,
 * so inside is all three >= 0.
 * Two triangles sharing an edge see it with opposite direction, so exactly
 * one of them owns each centre on it: meshes are watertight.
 *
 * Ranges: window coordinates are within the viewport (clipping), whose
 * origin and size are limited to +-2*FP_MAX_SIZE and FP_MAX_SIZE, so
 * |x|,|y| < 2^24 in 1/256 units, |A|,|B| < 2^25 and |E| < 2^51 over the
 * bounding box: no int64_t overflow is possible.
 */
#include "context.h"
#include "setup.h"
#include <math.h>
#include <string.h>
#if defined(__SSE2__) && defined(__x86_64__)
#define FP_SETUP_SSE2 1
#include <emmintrin.h>
#endif


void fp_setup_gradient(const fp_tri *t, double a0, double a1, double a2,
                       double *dadx, double *dady, double *a_origin)
{
    /* vertex positions in pixels relative to the origin pixel's centre:
     * shared by the planes, made once by fp_setup_edges */
    double gx = ((a1 - a0) * t->gd2y - (a2 - a0) * t->gd1y) / t->gdet;
    double gy = ((a2 - a0) * t->gd1x - (a1 - a0) * t->gd2x) / t->gdet;
    *dadx = gx;
    *dady = gy;
    *a_origin = a0 - gx * t->gx0 - gy * t->gy0;
}

/* fp_setup_range_bits' bias */
#define RANGE_BIAS ((uint64_t)1 << 35)

#ifdef FP_SETUP_SSE2
#if defined(__GNUC__)
#define FP_SETUP_INLINE inline __attribute__((always_inline))
#else
#define FP_SETUP_INLINE inline
#endif

/* The triangle's shared plane geometry in both lanes, made once for all
 * its pairs (t's fields are not reloaded per pair); sc = 2^frac, per lane. */
typedef struct geom2 {
    __m128d gd1x, gd1y, gd2x, gd2y, det, gua, gva, sc;
    fp_reg ua, va;
} geom2;

static FP_SETUP_INLINE void geom2_of(const fp_tri *t, __m128d sc, geom2 *G)
{
    G->gd1x = _mm_set1_pd(t->gd1x); G->gd1y = _mm_set1_pd(t->gd1y);
    G->gd2x = _mm_set1_pd(t->gd2x); G->gd2y = _mm_set1_pd(t->gd2y);
    G->det = _mm_set1_pd(t->gdet); G->sc = sc;
    G->gua = _mm_set1_pd(t->gua); G->gva = _mm_set1_pd(t->gva);
    G->ua = (fp_reg)t->ua; G->va = (fp_reg)t->va;
}

/* Two planes of fp_setup_plane in the two lanes of SSE2 doubles (vertex
 * values A0, A1, A2, scale G->sc) into *o0 and *o1 (lane 1 is only
 * computed when o1 is NULL): the same IEEE operations in the same order
 * per lane, and fp_fix's rounding as fp_rint's below 2^51:
 * s + 1.5 * 2^52 rounds s to an integer k, and that double's bits minus
 * those of 1.5 * 2^52 are k (the reverse of the SIMD spans' int64 ->
 * double).  Returns 0 without writing unless |s| < 2^51 for the three
 * values s of each lane, tested on their sum: the rounded sum of
 * non-negative terms is at least each term, and a NaN or an infinity
 * fails the test (then fp_fix's NaN rule, clamps and llrint decide, in
 * the scalar code).  *m accumulates the range bits of the registers
 * written (fp_setup_range_bits). */
static FP_SETUP_INLINE int plane2(const geom2 *G, __m128d A0, __m128d A1, __m128d A2,
                                  fp_linreg *o0, fp_linreg *o1, uint64_t *m)
{
    const __m128d d1 = _mm_sub_pd(A1, A0), d2 = _mm_sub_pd(A2, A0);
    const __m128d det = G->det, sc = G->sc;
    const __m128d magic = _mm_set1_pd(6755399441055744.0), lim = _mm_set1_pd(2251799813685248.0);
    const __m128d sign = _mm_set1_pd(-0.0);
    const __m128i bias = _mm_set1_epi64x((long long)RANGE_BIAS);
    __m128d gx = _mm_div_pd(_mm_sub_pd(_mm_mul_pd(d1, G->gd2y), _mm_mul_pd(d2, G->gd1y)), det);
    __m128d gy = _mm_div_pd(_mm_sub_pd(_mm_mul_pd(d2, G->gd1x), _mm_mul_pd(d1, G->gd2x)), det);
    __m128d val = _mm_add_pd(_mm_add_pd(A0, _mm_mul_pd(gx, G->gua)), _mm_mul_pd(gy, G->gva));
    const __m128d sx = _mm_mul_pd(gx, sc), sy = _mm_mul_pd(gy, sc), sv = _mm_mul_pd(val, sc);
    const __m128d sum = _mm_add_pd(_mm_add_pd(_mm_andnot_pd(sign, sx), _mm_andnot_pd(sign, sy)),
                                   _mm_andnot_pd(sign, sv));
    __m128i kx, ky, kv;
    fp_reg dx0, dy0, v0;
    if (_mm_movemask_pd(_mm_cmplt_pd(sum, lim)) != 3) return 0;
    kx = _mm_sub_epi64(_mm_castpd_si128(_mm_add_pd(sx, magic)), _mm_castpd_si128(magic));
    ky = _mm_sub_epi64(_mm_castpd_si128(_mm_add_pd(sy, magic)), _mm_castpd_si128(magic));
    kv = _mm_sub_epi64(_mm_castpd_si128(_mm_add_pd(sv, magic)), _mm_castpd_si128(magic));
    {
        /* the increments' range bits in both lanes (lane 1 repeats lane 0
         * when it is not written) */
        const __m128i r = _mm_or_si128(_mm_add_epi64(kx, bias), _mm_add_epi64(ky, bias));
        *m |= (uint64_t)_mm_cvtsi128_si64(_mm_or_si128(r, _mm_unpackhi_epi64(r, r)));
    }
    dx0 = (fp_reg)_mm_cvtsi128_si64(kx);
    dy0 = (fp_reg)_mm_cvtsi128_si64(ky);
    v0 = (fp_reg)_mm_cvtsi128_si64(kv) - dx0 * G->ua - dy0 * G->va;
    o0->dx = dx0; o0->dy = dy0; o0->v = v0;
    *m |= v0 + RANGE_BIAS;
    if (o1) {
        const fp_reg dx1 = (fp_reg)_mm_cvtsi128_si64(_mm_unpackhi_epi64(kx, kx));
        const fp_reg dy1 = (fp_reg)_mm_cvtsi128_si64(_mm_unpackhi_epi64(ky, ky));
        const fp_reg v1 = (fp_reg)_mm_cvtsi128_si64(_mm_unpackhi_epi64(kv, kv))
                          - dx1 * G->ua - dy1 * G->va;
        o1->dx = dx1; o1->dy = dy1; o1->v = v1;
        *m |= v1 + RANGE_BIAS;
    }
    return 1;
}
#endif

uint64_t fp_setup_planes(const fp_tri *t, int n, const double *a0, const double *a1,
                         const double *a2, int frac, fp_linreg *out)
{
    uint64_t m = 0;
    int k = 0;
#ifdef FP_SETUP_SSE2
    geom2 G;
    if (n <= 0) return 0;
    geom2_of(t, _mm_set1_pd(fp_pow2(frac)), &G);
    for (; k + 1 < n; k += 2)
        if (!plane2(&G, _mm_loadu_pd(a0 + k), _mm_loadu_pd(a1 + k), _mm_loadu_pd(a2 + k),
                    out + k, out + k + 1, &m)) {
            out[k] = fp_setup_plane(t, a0[k], a1[k], a2[k], frac);
            out[k + 1] = fp_setup_plane(t, a0[k + 1], a1[k + 1], a2[k + 1], frac);
            m |= fp_setup_range_bits(&out[k]) | fp_setup_range_bits(&out[k + 1]);
        }
    /* an odd one in both lanes */
    if (k < n &&
        plane2(&G, _mm_set1_pd(a0[k]), _mm_set1_pd(a1[k]), _mm_set1_pd(a2[k]), out + k, NULL, &m))
        k++;
#endif
    for (; k < n; k++) {
        out[k] = fp_setup_plane(t, a0[k], a1[k], a2[k], frac);
        m |= fp_setup_range_bits(&out[k]);
    }
    return m;
}

/* Edge i of t, from (xa, ya) to (xb, yb), at the origin pixel's centre
 * (px, py), 1/256 pixel: the top-left rule's bias folded in. */
static inline void edge(fp_tri *t, int i, int64_t xa, int64_t ya, int64_t xb, int64_t yb,
                        int64_t px, int64_t py)
{
    const int64_t A = ya - yb, B = xb - xa;
    const int top_left = A > 0 || (A == 0 && B > 0);
    t->e[i] = A * (px - xa) + B * (py - ya) - (top_left ? 0 : 1);
    t->ex[i] = 256 * A;
    t->ey[i] = 256 * B;
}


/* fp_setup_edges' body on the vertices' coordinates as values, inlined
 * into it and into setup_ccw: loaded once, where through pointers every
 * store into t would reload them (the build has -fno-strict-aliasing). */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline int edges(fp_tri *t, int32_t x0, int32_t y0, int32_t x1, int32_t y1,
                        int32_t x2, int32_t y2, int cx0, int cy0, int cx1, int cy1)
{
    int box[4], any;
    {
        const int32_t vx[3] = { x0, x1, x2 }, vy[3] = { y0, y1, y2 };
        any = fp_setup_box_of(vx, vy, cx0, cy0, cx1, cy1, box);
    }
#ifdef FP_SETUP_SSE2
    {
        /* t->st cleared in 16-byte stores, written out (GCC makes a memset
         * of its size, or a loop of them, a string instruction that costs
         * one step per 8 bytes), the box in its bbox */
        char *const st = (char *)&t->st;
        const __m128i z = _mm_setzero_si128();
        enum { N = sizeof t->st / 16, REST = sizeof t->st % 16 };
#define FP_ST_CLEAR(i) if ((i) < N) _mm_storeu_si128((__m128i *)(st + 16 * (i)), z)
        FP_ST_CLEAR(0); FP_ST_CLEAR(1); FP_ST_CLEAR(2); FP_ST_CLEAR(3);
        FP_ST_CLEAR(4); FP_ST_CLEAR(5); FP_ST_CLEAR(6); FP_ST_CLEAR(7);
        FP_ST_CLEAR(8); FP_ST_CLEAR(9);
#undef FP_ST_CLEAR
        if (N > 10) memset(st + 160, 0, sizeof t->st - 160);
        else if (REST) memset(st + 16 * N, 0, REST);
    }
#else
    memset(&t->st, 0, sizeof t->st);
#endif
    t->runs = NULL;   /* the function unit picks it with the span */
    t->vx[0] = x0; t->vx[1] = x1; t->vx[2] = x2;
    t->vy[0] = y0; t->vy[1] = y1; t->vy[2] = y2;
    t->x0 = box[0]; t->y0 = box[1]; t->x1 = box[2]; t->y1 = box[3];
    t->st.bbox[0] = box[0]; t->st.bbox[1] = box[1];
    t->st.bbox[2] = box[2]; t->st.bbox[3] = box[3];
    if (!any) return 0;
    t->ox = box[0];
    t->oy = box[1];
    {
        /* the three edges i -> i+1, written out (the loop's i % 3 and
         * per-edge origin are per-triangle instructions) */
        const int64_t px = 256 * (int64_t)box[0] + 128, py = 256 * (int64_t)box[1] + 128;
        edge(t, 0, x0, y0, x1, y1, px, py);
        edge(t, 1, x1, y1, x2, y2, px, py);
        edge(t, 2, x2, y2, x0, y0, px, py);
    }
    {
        /* the planes' shared geometry (fp_setup_plane, fp_setup_gradient):
         * floor(X0 + 0.5) in integers, X0 + 0.5 = (vx - 256 ox) / 256 */
        const double cx = box[0] + 0.5, cy = box[1] + 0.5;
        const double gx0 = x0 / 256.0 - cx, gy0 = y0 / 256.0 - cy;
        const double gd1x = (x1 - x0) / 256.0, gd1y = (y1 - y0) / 256.0;
        const double gd2x = (x2 - x0) / 256.0, gd2y = (y2 - y0) / 256.0;
        const int64_t ua = fp_floor_div256((int64_t)x0 - 256 * (int64_t)box[0]);
        const int64_t va = fp_floor_div256((int64_t)y0 - 256 * (int64_t)box[1]);
        t->gx0 = gx0; t->gy0 = gy0;
        t->gd1x = gd1x; t->gd1y = gd1y; t->gd2x = gd2x; t->gd2y = gd2y;
        t->gdet = gd1x * gd2y - gd2x * gd1y;
        t->ua = ua; t->va = va;
        t->gua = (double)ua - gx0;
        t->gva = (double)va - gy0;
    }
    t->nlin = t->nquad = 0;
    t->wide = 0;
    return 1;
}

int fp_setup_edges(fp_tri *t, const int32_t vx[3], const int32_t vy[3],
                   int cx0, int cy0, int cx1, int cy1)
{
    return edges(t, vx[0], vy[0], vx[1], vy[1], vx[2], vy[2], cx0, cy0, cx1, cy1);
}

/* Orientation and face culling (fp_setup_orient): 0 (counted in fs) for
 * zero area or a culled face. */
static inline int face(const fp_context *ctx, const fp_wvert *a, const fp_wvert *b,
                       const fp_wvert *c, int *ccw, int *front, fp_frame_stats *fs)
{
    const int o = fp_setup_orient(ctx->derived.cull, ctx->derived.front_ccw, a, b, c, front, fs);
    if (o < 0) return 0;
    *ccw = o;
    return 1;
}

/* The viewport within the buffer, and the scissor box when enabled:
 * inclusive pixel bounds. */
static inline void clip_box(const fp_context *ctx, int box[4])
{
    int bx0 = ctx->vp_x > 0 ? ctx->vp_x : 0;
    int by0 = ctx->vp_y > 0 ? ctx->vp_y : 0;
    int bx1 = ctx->vp_x + ctx->vp_w < ctx->width ? ctx->vp_x + ctx->vp_w : ctx->width;
    int by1 = ctx->vp_y + ctx->vp_h < ctx->height ? ctx->vp_y + ctx->vp_h : ctx->height;
    if (ctx->enables & FP_EN_SCISSOR) fp_scissor_clamp(ctx, &bx0, &by0, &bx1, &by1);
    box[0] = bx0; box[1] = by0; box[2] = bx1 - 1; box[3] = by1 - 1;
}

int fp_setup_face(const fp_context *ctx, const fp_wvert *a, const fp_wvert *b,
                  const fp_wvert *c, int *ccw, int *front, fp_frame_stats *fs)
{
    return face(ctx, a, b, c, ccw, front, fs);
}

/* face, and w the vertices counter-clockwise. */
static inline int face_ordered(const fp_context *ctx, const fp_wvert *a, const fp_wvert *b,
                               const fp_wvert *c, const fp_wvert *w[3], int *front,
                               fp_frame_stats *fs)
{
    int ccw;
    if (!face(ctx, a, b, c, &ccw, front, fs)) return 0;
    w[0] = a;
    w[1] = ccw ? b : c;
    w[2] = ccw ? c : b;
    return 1;
}

void fp_setup_clip_box(const fp_context *ctx, int box[4])
{
    clip_box(ctx, box);
}


/* fp_setup_triangle_ccw's body, inlined into it and into setup_draw. */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline int setup_ccw(const fp_context *ctx, fp_tri *t, const fp_wvert *const w[3],
                            const int clip[4])
{
    const fp_wvert *const a = w[0], *const b = w[1], *const c = w[2];
    const double z0 = a->z, z1 = b->z, z2 = c->z;
    const double i0 = a->invw, i1 = b->invw, i2 = c->invw;
    double q0 = 1.0, q1 = 1.0, q2 = 1.0;
    if (!edges(t, a->x, a->y, b->x, b->y, c->x, c->y, clip[0], clip[1], clip[2], clip[3]))
        return FP_SETUP_EMPTY;   /* no pixel centre: nothing to do */
    /* the perspective weight at the vertices, q = (1/w) / max(1/w) */
    t->persp = !(i0 == i1 && i1 == i2);
    if (t->persp) {
        double qmax = i0;
        if (i1 > qmax) qmax = i1;
        if (i2 > qmax) qmax = i2;
        q0 = i0 / qmax; q1 = i1 / qmax; q2 = i2 / qmax;
    }
    t->qv[0] = q0; t->qv[1] = q1; t->qv[2] = q2;
    /* the depth and q planes: one SSE2 pair, a scale per lane; the scalar
     * code when the pair declines (or without SSE2) */
#ifdef FP_SETUP_SSE2
    {
        geom2 G;
        uint64_t m = 0;
        geom2_of(t, _mm_set_pd(4294967296.0, 65536.0), &G);   /* 2^FP_LFRAC, 2^FP_ZFRAC */
        if (!plane2(&G, _mm_set_pd(q0, z0 * 4294967295.0), _mm_set_pd(q1, z1 * 4294967295.0),
                    _mm_set_pd(q2, z2 * 4294967295.0), &t->z, &t->q, &m))
#endif
        {
            t->z = fp_setup_plane(t, z0 * 4294967295.0, z1 * 4294967295.0,
                                  z2 * 4294967295.0, FP_ZFRAC);
            t->q = fp_setup_plane(t, q0, q1, q2, FP_LFRAC);
        }
#ifdef FP_SETUP_SSE2
    }
#endif
    {
        /* every covered pixel's depth lies within the vertices' */
        double zlo = z0, zhi = z0, lo, hi;
        if (z1 < zlo) zlo = z1;
        if (z1 > zhi) zhi = z1;
        if (z2 < zlo) zlo = z2;
        if (z2 > zhi) zhi = z2;
        /* floor and ceil of values in [0, 2^32 - 1]: truncation, then up
         * when a fraction was cut */
        lo = zlo * 4294967295.0;
        hi = zhi * 4294967295.0;
        t->zlo = (uint32_t)lo;
        t->zhi = (uint32_t)hi;
        if ((double)t->zhi < hi) t->zhi++;
    }
    if (ctx->enables & FP_EN_POLYGON_OFFSET_FILL) fp_offset_triangle(ctx, t);
    return FP_SETUP_DRAW;
}

int fp_setup_triangle_ccw(const fp_context *ctx, fp_tri *t, const fp_wvert *const w[3],
                          const int clip[4])
{
    return setup_ccw(ctx, t, w, clip);
}

/* fp_setup_triangle past the face test, on validate's clip box
 * (derived.clip): its own function, so that the test, which rejects
 * about half of a closed mesh's triangles, runs without this one's frame
 * and the call is a tail call. */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static int setup_draw(const fp_context *ctx, fp_tri *t, const fp_wvert *const w[3])
{
    return setup_ccw(ctx, t, w, ctx->derived.clip);
}

int fp_setup_triangle(const fp_context *ctx, fp_tri *t, const fp_wvert *a,
                      const fp_wvert *b, const fp_wvert *c, const fp_wvert *w[3],
                      int *front, fp_frame_stats *fs)
{
    if (!face_ordered(ctx, a, b, c, w, front, fs)) return FP_SETUP_REJECT;
    return setup_draw(ctx, t, w);
}
