/*
 * vertex_simd.h - fp_draw_elements' vertex phase W vertices at a time:
 * the SIMD twins of geometry.c's fp_geom_vertices (simd.h's
 * fp_simd_vertices chooses one at validate).  Included by span_sse2.c
 * (W = 4) and span_avx2.c (W = 8) after span_simd.h, whose vector
 * vocabulary and lighting (vlight_rgb) it uses, plus the W doubles of VD
 * (vf2d vd2f vdlo vdhi vdclamp01, VDH for the rest, below).
 *
 * Lane j holds vertex i + j; each lane performs the operations of
 * fp_geom_vertex_counted and fp_geom_vertex_window in the same order, in
 * float where they are float and in double where they are double, so the
 * vertices are the scalar ones bit for bit:
 *   clip = MVP obj and eye = MV obj, each row ((m0 x + m4 y) + m8 z) + m12 w
 *   (w = 1, multiplied as the scalar code does); eye / w where w is
 *   neither 0 nor 1; the normal by the normal matrix; its squared length
 *   in double is 0 exactly where the three float components are (their
 *   double squares are exact and not negative), so the zero-normal count
 *   and the GL_NORMALIZE skip test that instead; normalization in double
 *   ((float)(n / sqrt(l2)), as 1 / sqrt then a product); colours clamped;
 *   "bad" where a coordinate is not finite (x * 0 != 0); the lit colours
 *   by vlight_rgb (lighting.h's equation without spots, which
 *   fp_simd_vertices leaves to the scalar function; colour material with
 *   the tracked colours per lane), the back face with the normal's sign
 *   flipped; clip codes by the same
 *   comparisons; the window transform in double, rounded per lane by
 *   fp_rint.  The last hi - lo mod W vertices of a slice go to
 *   fp_geom_vertices itself.
 */

#include <stddef.h>

#define VX_N(n) NAME(n, FP_SIMD_SFX)

/* fp_vertex as 32 words: the attributes, then clipmask, bad, edge, win,
 * wx, wy, wz and wiw (two words each), as vertex_step stores them. */
typedef char VX_N(vertex_words)[sizeof(fp_vertex) == 128 && FP_VA_COUNT == 22 &&
                                offsetof(fp_vertex, clipmask) == 88 &&
                                offsetof(fp_vertex, bad) == 92 &&
                                offsetof(fp_vertex, edge) == 96 &&
                                offsetof(fp_vertex, win) == 100 &&
                                offsetof(fp_vertex, wx) == 104 &&
                                offsetof(fp_vertex, wy) == 108 &&
                                offsetof(fp_vertex, wz) == 112 &&
                                offsetof(fp_vertex, wiw) == 120 ? 1 : -1];

static inline VF vnot(VF m) { return vasf(vixor(vasi(m), vi1(-1))); }

/* W doubles as two halves (VDH(op): the intrinsic of a half) */
static inline VD vd1(double x) { VD d; d.a = d.b = VDH(set1)(x); return d; }
static inline VD vdadd(VD x, VD y) { x.a = VDH(add)(x.a, y.a); x.b = VDH(add)(x.b, y.b); return x; }
static inline VD vdmul(VD x, VD y) { x.a = VDH(mul)(x.a, y.a); x.b = VDH(mul)(x.b, y.b); return x; }
static inline VD vddiv(VD x, VD y) { x.a = VDH(div)(x.a, y.a); x.b = VDH(div)(x.b, y.b); return x; }
static inline VD vdsqrt(VD x) { x.a = VDH(sqrt)(x.a); x.b = VDH(sqrt)(x.b); return x; }

/* geometry.c clip_mask of W vertices. */
static FP_SIMD_INLINE VI vclip_mask(VF c0, VF c1, VF c2, VF c3)
{
    VF nw = vneg(c3);
    VI m = viand(vasi(vgt(nw, c0)), vi1(1));
    m = vior(m, viand(vasi(vgt(c0, c3)), vi1(2)));
    m = vior(m, viand(vasi(vgt(nw, c1)), vi1(4)));
    m = vior(m, viand(vasi(vgt(c1, c3)), vi1(8)));
    m = vior(m, viand(vasi(vgt(nw, c2)), vi1(16)));
    m = vior(m, viand(vasi(vgt(c2, c3)), vi1(32)));
    return vior(m, viand(vasi(vnot(vgt(c3, vf1(0.0f)))), vi1(64)));
}

/* Not finite: x * 0 is NaN for infinities and NaN, else a zero. */
static inline VF vnonfinite(VF x)
{
    return vneq(vmul(x, vf1(0.0f)), vf1(0.0f));
}

/* The matrices of a call, each element in every lane (broadcast once). */
typedef struct VX_N(vx_mats) { VF mvp[16], mv[16], nm[9]; } VX_N(vx_mats);

/* One row of a column-major 4x4 matrix times (x, y, z, w). */
static FP_SIMD_INLINE VF vrow4(const VF *m, int r, VF x, VF y, VF z, VF w)
{
    return vadd(vadd(vadd(vmul(m[r], x), vmul(m[4 + r], y)), vmul(m[8 + r], z)),
                vmul(m[12 + r], w));
}

/* W consecutive records of n floats from p, component k into lane j. */
static FP_SIMD_INLINE VF vfield(const float *p, int n, int k)
{
    return vfload_stride(p + k, n);
}

/* The lit colour of one face (geometry.c light_face); with colour material
 * on for the face, the tracked colours are the vertices' clamped colours
 * col (lighting.c fp_material_track). */
static FP_SIMD_INLINE void vlit_face(const fp_context *ctx, int face, VF n0, VF n1, VF n2,
                                     VF p0, VF p1, VF p2, const VF col[4], VF out[4])
{
    const fp_material *m = &ctx->material[face];
    VF r, g, b;
    if ((ctx->enables & FP_EN_COLOR_MATERIAL) &&
        (ctx->cm_face == FP_FRONT_AND_BACK || ctx->cm_face == (face ? FP_BACK : FP_FRONT))) {
        vmaterial vm;
        int k;
        for (k = 0; k < 4; k++) {
            vm.ambient[k] = vf1(m->ambient[k]);
            vm.diffuse[k] = vf1(m->diffuse[k]);
            vm.specular[k] = vf1(m->specular[k]);
            vm.emission[k] = vf1(m->emission[k]);
            switch (ctx->cm_mode) {
            case FP_AMBIENT: vm.ambient[k] = col[k]; break;
            case FP_DIFFUSE: vm.diffuse[k] = col[k]; break;
            case FP_SPECULAR: vm.specular[k] = col[k]; break;
            case FP_EMISSION: vm.emission[k] = col[k]; break;
            default: vm.ambient[k] = vm.diffuse[k] = col[k]; break;
            }
        }
        vlight_rgb(&ctx->derived.lights, m, &vm, n0, n1, n2, p0, p1, p2, &r, &g, &b);
        out[3] = vclamp01(vm.diffuse[3]);
    } else {
        vlight_rgb(&ctx->derived.lights, m, NULL, n0, n1, n2, p0, p1, p2, &r, &g, &b);
        out[3] = vf1(fp_clamp01(m->diffuse[3]));
    }
    out[0] = vclamp01(r);
    out[1] = vclamp01(g);
    out[2] = vclamp01(b);
}

/* Vertices i..i+W-1; lit: per-vertex lighting, two: two-sided. */
static FP_SIMD_INLINE void VX_N(vertex_step)(const fp_context *ctx, const VX_N(vx_mats) *M,
                                             const fp_vertex_arrays *va, int i, fp_vertex *out,
                                             uint64_t *zero_normals, const int lit, const int two)
{
    const VF *mp = M->mvp, *mv = M->mv, *nm = M->nm;
    const float *pos = va->positions + 3 * (size_t)i;
    VF R[32];   /* the 32 words of W fp_vertex, in lanes */
    VF x = vfield(pos, 3, 0), y = vfield(pos, 3, 1), z = vfield(pos, 3, 2), one = vf1(1.0f);
    VF c[4], e[4], n[3], a[3], col[4], bad, zm;
    int j, k;

    for (k = 0; k < 4; k++) {
        c[k] = vrow4(mp, k, x, y, z, one);
        e[k] = vrow4(mv, k, x, y, z, one);
    }
    {
        VF div = vand(vneq(e[3], vf1(0.0f)), vneq(e[3], one));
        for (k = 0; k < 3; k++) e[k] = vsel(div, vdiv(e[k], e[3]), e[k]);
    }
    for (k = 0; k < 3; k++)
        a[k] = va->normals ? vfield(va->normals + 3 * (size_t)i, 3, k) : vf1(ctx->cur_normal[k]);
    for (k = 0; k < 3; k++)
        n[k] = vadd(vadd(vmul(nm[k], a[0]), vmul(nm[3 + k], a[1])), vmul(nm[6 + k], a[2]));
    zm = vnot(vor(vor(vneq(n[0], vf1(0.0f)), vneq(n[1], vf1(0.0f))), vneq(n[2], vf1(0.0f))));
    *zero_normals += (uint64_t)__builtin_popcount((unsigned)vmovemask(zm));
    if (ctx->enables & FP_EN_NORMALIZE) {
        VD dx = vf2d(n[0]), dy = vf2d(n[1]), dz = vf2d(n[2]), s;
        s = vddiv(vd1(1.0), vdsqrt(vdadd(vdadd(vdmul(dx, dx), vdmul(dy, dy)), vdmul(dz, dz))));
        n[0] = vsel(zm, n[0], vd2f(vdmul(dx, s)));
        n[1] = vsel(zm, n[1], vd2f(vdmul(dy, s)));
        n[2] = vsel(zm, n[2], vd2f(vdmul(dz, s)));
    }
    for (k = 0; k < 4; k++)
        col[k] = vclamp01(va->colors ? vfield(va->colors + 4 * (size_t)i, 4, k)
                                     : vf1(ctx->cur_color[k]));
    bad = vor(vor(vnonfinite(c[0]), vnonfinite(c[1])), vor(vnonfinite(c[2]), vnonfinite(c[3])));
    for (k = 0; k < 3; k++) bad = vor(bad, vor(vnonfinite(e[k]), vnonfinite(n[k])));

    for (k = 0; k < 4; k++) {
        R[FP_VA_CLIP + k] = c[k];
        R[FP_VA_COLOR + k] = col[k];
    }
    for (k = 0; k < 3; k++) {
        R[FP_VA_EYE + k] = e[k];
        R[FP_VA_NORMAL + k] = n[k];
    }
    if (lit) {
        VF f[4];
        vlit_face(ctx, 0, n[0], n[1], n[2], e[0], e[1], e[2], col, f);
        for (k = 0; k < 4; k++) R[FP_VA_LIT0 + k] = vsel(bad, col[k], f[k]);
        if (two)
            vlit_face(ctx, 1, vneg(n[0]), vneg(n[1]), vneg(n[2]), e[0], e[1], e[2], col,
                      f);
        for (k = 0; k < 4; k++) R[FP_VA_LIT1 + k] = two ? vsel(bad, col[k], f[k]) : R[FP_VA_LIT0 + k];
    } else {
        for (k = 0; k < 4; k++) R[FP_VA_LIT0 + k] = R[FP_VA_LIT1 + k] = col[k];
    }
    {
        /* geometry.c to_window, in double; for an unclipped vertex
         * |x * 256| < 2^40 (viewport coordinates are ints), where fp_rint
         * is (s + 1.5 * 2^52) - 1.5 * 2^52 and the low 32 bits of the sum's
         * bits are the int32 it gives */
        const VD half = vd1(0.5), one_d = vd1(1.0), rnd = vd1(6755399441055744.0);
        const VI cm = vclip_mask(c[0], c[1], c[2], c[3]);
        VD iw = vddiv(one_d, vf2d(c[3]));
        VD wx = vdadd(vd1((double)ctx->vp_x),
                      vdmul(vdmul(vdadd(vdmul(vf2d(c[0]), iw), one_d), half), vd1((double)ctx->vp_w)));
        VD wy = vdadd(vd1((double)ctx->vp_y),
                      vdmul(vdmul(vdadd(vdmul(vf2d(c[1]), iw), one_d), half), vd1((double)ctx->vp_h)));
        VD wz = vdadd(vd1(ctx->depth_near),
                      vdmul(vdmul(vdadd(vdmul(vf2d(c[2]), iw), one_d), half),
                            vd1(ctx->depth_far - ctx->depth_near)));
        VI edge;
        if (va->edges) {
            int32_t t[W];
            for (j = 0; j < W; j++) t[j] = va->edges[i + j] != 0;
            edge = viload(t);
        } else {
            edge = vi1(ctx->edge_flag);
        }
        wz = vdclamp01(wz);
        R[22] = vasf(cm);
        R[23] = vasf(viand(vasi(bad), vi1(1)));
        R[24] = vasf(edge);
        R[25] = vasf(viand(vixor(vior(vigt(cm, vi1(0)), vasi(bad)), vi1(-1)), vi1(1)));
        R[26] = vasf(vdlo(vdadd(vdmul(wx, vd1(256.0)), rnd)));
        R[27] = vasf(vdlo(vdadd(vdmul(wy, vd1(256.0)), rnd)));
        R[28] = vasf(vdlo(wz));
        R[29] = vasf(vdhi(wz));
        R[30] = vasf(vdlo(iw));
        R[31] = vasf(vdhi(iw));
    }
    for (k = 0; k < 32; k += W)
        vstore_columns((float *)(void *)&out[i] + k, sizeof out[0] / sizeof(float), &R[k]);
}

static FP_SIMD_INLINE void VX_N(vertex_run)(const fp_context *ctx, const fp_vertex_arrays *va,
                                            int lo, int hi, fp_vertex *out,
                                            uint64_t *zero_normals, const int lit, const int two)
{
    const float *mv = ctx->modelview[ctx->mv_top];
    VX_N(vx_mats) M;
    int i;
    for (i = 0; i < 16; i++) {
        M.mvp[i] = vf1(ctx->derived.mvp[i]);
        M.mv[i] = vf1(mv[i]);
    }
    for (i = 0; i < 9; i++) M.nm[i] = vf1(ctx->derived.normal_matrix[i]);
    for (i = lo; i + W <= hi; i += W)
        VX_N(vertex_step)(ctx, &M, va, i, out, zero_normals, lit, two);
    if (i < hi) fp_geom_vertices(ctx, va, i, hi, out, zero_normals);
}

static void VX_N(vertices)(const fp_context *ctx, const fp_vertex_arrays *va, int lo, int hi,
                           fp_vertex *out, uint64_t *zero_normals)
{
    const fp_derived *d = &ctx->derived;
    if (!d->vertex_lighting) VX_N(vertex_run)(ctx, va, lo, hi, out, zero_normals, 0, 0);
    else if (d->two_side) VX_N(vertex_run)(ctx, va, lo, hi, out, zero_normals, 1, 1);
    else VX_N(vertex_run)(ctx, va, lo, hi, out, zero_normals, 1, 0);
}

const fp_vertices_fn NAME(fp_vertices, FP_SIMD_SFX) = VX_N(vertices);
