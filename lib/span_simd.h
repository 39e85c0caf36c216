/*
 * span_simd.h - the SIMD span functions, written once against a small
 * vector vocabulary that span_sse2.c (W = 4) and span_avx2.c (W = 8)
 * define before including this file:
 *
 *   VF   W floats        vf1 vfload_stride vadd vsub vmul vdiv vsqrt vmin
 *                        vgt (a > b) vneq (a != b, true for NaN) vand vor
 *                        vsel(m, a, b) = m ? a : b, vmovemask
 *   VI   W int32 lanes   vi1 viload vistore viadd visub viand vior vislli
 *                        visrai vixor vigt (signed a > b) vcvtt vtof
 *                        vasf vasi
 *   VQ   W int64 lanes   vqload vqstore vqadd (+ a constant) vqaddv vqshl;
 *                        vq2f (int64 -> double -> float,
 *                        times an exact power of two), vq2f_near (the same
 *                        for lanes in [-2^51, 2^51), fewer instructions),
 *                        vqdepth (bits 16..47 of lanes in [0, 2^48))
 *   vgather(tab, VI)     tab[i] per lane
 *   vneg (sign flip), and for vertex_simd.h: VD (W doubles,
 *   two halves, VDH(op) a half's intrinsic) vf2d vd2f vdlo vdhi vdclamp01,
 *   vstore_columns
 *   vqtranspose8(src, dst)  W rows of 8 int64 into 8 rows of W
 *
 * Each lane performs exactly the operations of the scalar span (funit.c,
 * fpmath.h, lighting.h, funit.h's fp_fast_colour) in the same order;
 * conditionals become selects that pick what the scalar branch would have
 * kept, so the bytes are the same.  Pixel j of a span sits in lane j
 * (dir > 0) or W-1-j (dir < 0), so that lane k of a step always covers the
 * k-th lowest address; its registers start at the integers j scalar steps
 * would reach, and a step adds W increments (quadratics: F += W dF +
 * W(W-1)/2 dF2, dF += W dF2, modulo 2^64 as the scalar registers).
 *
 * Exact Phong spans shorter than W queue their pixels (fp_gather, tri.h)
 * instead: lane k of a step is then the k-th queued pixel of the
 * triangle, from any of its rows, with that pixel's registers.
 */

#define NAME_(a, b) a##_##b
#define NAME(a, b) NAME_(a, b)
#define SPAN_NAME(n) NAME(n, FP_SIMD_SFX)

#define LIN_SCALE 2.3283064365386963e-10   /* 2^-FP_LFRAC */
#define QUAD_SCALE 9.094947017729282e-13   /* 2^-FP_QFRAC */

#include "span_short.h"

/* Unsigned 32-bit a < b. */
static inline VI vult(VI a, VI b)
{
    const VI s = vi1((int32_t)0x80000000);
    return vigt(vixor(b, s), vixor(a, s));
}

static inline VI viselect(VI m, VI a, VI b)
{
    return vasi(vsel(vasf(m), vasf(a), vasf(b)));
}

/* fp_fb_unorm8 per lane, as an int32 in 0..255. */
static inline VI vunorm8(VF c)
{
    VF big = vsub(vadd(vmul(c, vf1(255.0f)), vf1(8388608.0f)), vf1(8388608.0f));
    big = vsel(vgt(c, vf1(0.0f)), vmin(big, vf1(255.0f)), vf1(0.0f));
    return vcvtt(big);
}

static inline VI vpack(VF r, VF g, VF b, VF a)
{
    return vior(vior(vunorm8(r), vislli(vunorm8(g), 8)),
                vior(vislli(vunorm8(b), 16), vislli(vunorm8(a), 24)));
}

static inline VF vclamp01(VF x)
{
    return vsel(vgt(x, vf1(1.0f)), vf1(1.0f), vsel(vgt(x, vf1(0.0f)), x, vf1(0.0f)));
}

/* fp_powf per lane (fpmath.h), for lanes with x > 0. */
static inline VF vpowf(VF x, VF p)
{
    VI bits = vasi(x), e, k, mk;
    VF m, t, t2, l, y, f, q;
    e = visub(visrai(bits, 23), vi1(127));
    m = vasf(vior(viand(bits, vi1(0x007fffff)), vi1(0x3f800000)));
    mk = vasi(vgt(m, vf1(1.41421356f)));
    m = vsel(vasf(mk), vmul(m, vf1(0.5f)), m);
    e = visub(e, mk);                                  /* mk = -1: e + 1 */
    t = vdiv(vsub(m, vf1(1.0f)), vadd(m, vf1(1.0f)));
    t2 = vmul(t, t);
    l = vadd(vf1(FP_LOG2_C5), vmul(t2, vf1(FP_LOG2_C7)));
    l = vadd(vf1(FP_LOG2_C3), vmul(t2, l));
    l = vadd(vf1(FP_LOG2_C1), vmul(t2, l));
    l = vadd(vtof(e), vmul(t, l));
    y = vmul(p, l);
    y = vsel(vgt(vf1(-125.0f), y), vf1(-125.0f), y);
    y = vsel(vgt(y, vf1(125.0f)), vf1(125.0f), y);
    f = vadd(y, vf1(0.5f));
    k = vcvtt(f);
    k = viadd(k, vasi(vgt(vtof(k), f)));               /* -1 where trunc > f */
    f = vsub(y, vtof(k));
    q = vadd(vf1(FP_EXP2_C6), vmul(f, vf1(FP_EXP2_C7)));
    q = vadd(vf1(FP_EXP2_C5), vmul(f, q));
    q = vadd(vf1(FP_EXP2_C4), vmul(f, q));
    q = vadd(vf1(FP_EXP2_C3), vmul(f, q));
    q = vadd(vf1(FP_EXP2_C2), vmul(f, q));
    q = vadd(vf1(FP_EXP2_C1), vmul(f, q));
    q = vadd(vf1(1.0f), vmul(f, q));
    return vmul(q, vasf(vislli(viadd(k, vi1(127)), 23)));
}

/* fp_pow_lookup per lane (funit.h). */
static inline VF vpow_lookup(const float *tab, VF s)
{
    VI pos = vasi(vgt(s, vf1(0.0f)));
    VI inner = viand(pos, vasi(vgt(vf1(1.0f), s)));
    VF f = vmul(vsel(vasf(inner), s, vf1(0.0f)), vf1((float)FP_POW_TABLE_SIZE));
    VI i = vcvtt(f), i1;
    VF a, b, v;
    i = viselect(vigt(i, vi1(FP_POW_TABLE_SIZE - 1)), vi1(FP_POW_TABLE_SIZE - 1), i);
    f = vsub(f, vtof(i));
    i1 = viadd(i, vi1(1));
    a = vgather(tab, i);
    b = vgather(tab, i1);
    v = vadd(a, vmul(f, vsub(b, a)));
    return vsel(vasf(inner), v,
                vsel(vasf(pos), vf1(tab[FP_POW_TABLE_SIZE]), vf1(0.0f)));
}

/* Lane registers of one span: value at the lane's pixel, and for
 * quadratics the difference towards the next pixel. */
typedef struct lanes {
    int64_t z[W];
    int64_t lin[FP_MAX_LIN][W];
    int64_t qf[FP_MAX_QUAD][W], qd[FP_MAX_QUAD][W];
    uint64_t zstep, qfstep[FP_MAX_QUAD], qdstep[FP_MAX_QUAD];
    int lin_near, quad_near;   /* registers within +-2^51: vq2f_near (tri.h) */
} lanes;

static FP_SIMD_INLINE VF vlin2f(const lanes *L, VQ r, double scale)
{
    return L->lin_near ? vq2f_near(r, scale) : vq2f(r, scale);
}

/* Attribute k of the linear registers: a*q/q or a (funit.c attr()). */
static FP_SIMD_INLINE VF vattr(const lanes *L, int reg, int qreg, int persp, VF inv)
{
    VQ r = vqload(L->lin[reg]);
    if (persp && qreg >= 0) return vmul(vlin2f(L, r, 0), inv);
    return vlin2f(L, r, LIN_SCALE);
}

static FP_SIMD_INLINE VF vinv_q(const lanes *L, int qreg, int persp)
{
    if (persp && qreg >= 0) return vdiv(vf1(1.0f), vlin2f(L, vqload(L->lin[qreg]), 0));
    return vf1(0.0f);
}

/* (x, y, z) made unit as fp_normalize3 (lighting.h): times 1/sqrt of its
 * squared length, unchanged where that is 0. */
static FP_SIMD_INLINE void vnormalize3(VF *x, VF *y, VF *z)
{
    VF l2 = vadd(vadd(vmul(*x, *x), vmul(*y, *y)), vmul(*z, *z));
    VF nz = vgt(l2, vf1(0.0f)), s = vdiv(vf1(1.0f), vsqrt(l2));
    *x = vsel(nz, vmul(*x, s), *x);
    *y = vsel(nz, vmul(*y, s), *y);
    *z = vsel(nz, vmul(*z, s), *z);
}

/* H = normalize(a + b). */
static FP_SIMD_INLINE void vhalf(VF a0, VF a1, VF a2, VF b0, VF b1, VF b2, VF *H0, VF *H1,
                                 VF *H2)
{
    *H0 = vadd(a0, b0);
    *H1 = vadd(a1, b1);
    *H2 = vadd(a2, b2);
    vnormalize3(H0, H1, H2);
}

/* A material's colours with one value per lane: colour material, where
 * each vertex tracks its own colour (vertex_simd.h).  The lighting below
 * takes m and vm; a NULL vm (a constant in the span functions' calls)
 * means m's colours in every lane. */
typedef struct vmaterial { VF ambient[4], diffuse[4], specular[4], emission[4]; } vmaterial;
#define VMAT(m, vm, f, k) ((vm) ? (vm)->f[k] : vf1((m)->f[k]))

/* One light's terms of vshade_phong, added to r, g, b.  Instantiated for
 * a positional and a directional light: for the latter att is 1, and
 * since 1 * x == x exactly, the terms below are the ones with att, on
 * every lane (all lanes on), without the multiplications by it.  local:
 * a local viewer, whose unit direction from the pixel is (v0, v1, v2);
 * then H = normalize(L + v) (lighting.h's fp_light_vectors_inline). */
static FP_SIMD_INLINE void vphong_light(const fp_light_eye *l, const fp_material *m,
                                        const vmaterial *vm, VF n0, VF n1, VF n2, VF p0, VF p1, VF p2, VF shin,
                                        VF *r, VF *g, VF *b, const int positional,
                                        const int local, VF v0, VF v1, VF v2)
{
    VF L0, L1, L2, H0, H1, H2, att = vf1(1.0f), on, nl, nh, dif, sp, spon, an, as;
    if (positional) {
        VF d2, d, dpos;
        L0 = vsub(vf1(l->pos[0]), p0);
        L1 = vsub(vf1(l->pos[1]), p1);
        L2 = vsub(vf1(l->pos[2]), p2);
        d2 = vadd(vadd(vmul(L0, L0), vmul(L1, L1)), vmul(L2, L2));
        d = vsqrt(d2);
        dpos = vgt(d, vf1(0.0f));
        L0 = vsel(dpos, vdiv(L0, d), L0);
        L1 = vsel(dpos, vdiv(L1, d), L1);
        L2 = vsel(dpos, vdiv(L2, d), L2);
        if (l->attenuated) {
            VF den = vadd(vadd(vf1(l->k0), vmul(vf1(l->k1), d)), vmul(vf1(l->k2), d2));
            att = vsel(vgt(den, vf1(0.0f)), vdiv(vf1(1.0f), den), vf1(0.0f));
        }
        if (local) vhalf(L0, L1, L2, v0, v1, v2, &H0, &H1, &H2);
        else vhalf(L0, L1, L2, vf1(0.0f), vf1(0.0f), vf1(1.0f), &H0, &H1, &H2);
        on = vneq(att, vf1(0.0f));
        if (!vmovemask(on)) return;
    } else {
        L0 = vf1(l->pos[0]); L1 = vf1(l->pos[1]); L2 = vf1(l->pos[2]);
        if (local) {
            vhalf(L0, L1, L2, v0, v1, v2, &H0, &H1, &H2);
        } else {
            H0 = vf1(l->halfway[0]); H1 = vf1(l->halfway[1]); H2 = vf1(l->halfway[2]);
        }
        on = vgt(vf1(1.0f), vf1(0.0f));   /* all lanes */
    }
    nl = vadd(vadd(vmul(n0, L0), vmul(n1, L1)), vmul(n2, L2));
    if (positional) {
        *r = vsel(on, vadd(*r, vmul(vmul(att, VMAT(m, vm, ambient, 0)), vf1(l->ambient[0]))), *r);
        *g = vsel(on, vadd(*g, vmul(vmul(att, VMAT(m, vm, ambient, 1)), vf1(l->ambient[1]))), *g);
        *b = vsel(on, vadd(*b, vmul(vmul(att, VMAT(m, vm, ambient, 2)), vf1(l->ambient[2]))), *b);
        dif = vand(on, vgt(nl, vf1(0.0f)));
    } else {
        *r = vadd(*r, vmul(VMAT(m, vm, ambient, 0), vf1(l->ambient[0])));
        *g = vadd(*g, vmul(VMAT(m, vm, ambient, 1), vf1(l->ambient[1])));
        *b = vadd(*b, vmul(VMAT(m, vm, ambient, 2), vf1(l->ambient[2])));
        dif = vgt(nl, vf1(0.0f));
    }
    if (!vmovemask(dif)) return;
    nh = vadd(vadd(vmul(n0, H0), vmul(n1, H1)), vmul(n2, H2));
    an = positional ? vmul(att, nl) : nl;
    *r = vsel(dif, vadd(*r, vmul(vmul(an, VMAT(m, vm, diffuse, 0)), vf1(l->diffuse[0]))), *r);
    *g = vsel(dif, vadd(*g, vmul(vmul(an, VMAT(m, vm, diffuse, 1)), vf1(l->diffuse[1]))), *g);
    *b = vsel(dif, vadd(*b, vmul(vmul(an, VMAT(m, vm, diffuse, 2)), vf1(l->diffuse[2]))), *b);
    spon = vand(dif, vgt(nh, vf1(0.0f)));
    if (!vmovemask(spon)) return;
    sp = vsel(spon, vpowf(nh, shin), vf1(0.0f));
    spon = vand(spon, vgt(sp, vf1(0.0f)));
    as = positional ? vmul(att, sp) : sp;
    *r = vsel(spon, vadd(*r, vmul(vmul(as, VMAT(m, vm, specular, 0)), vf1(l->specular[0]))), *r);
    *g = vsel(spon, vadd(*g, vmul(vmul(as, VMAT(m, vm, specular, 1)), vf1(l->specular[1]))), *g);
    *b = vsel(spon, vadd(*b, vmul(vmul(as, VMAT(m, vm, specular, 2)), vf1(l->specular[2]))), *b);
}

/* Every light's terms (vphong_light, each light's kind and the viewer's a
 * constant in the call). */
static FP_SIMD_INLINE void vphong_lights(const fp_lightset *ls, const fp_material *m,
                                         const vmaterial *vm, VF n0, VF n1, VF n2, VF p0, VF p1, VF p2, VF shin,
                                         VF *r, VF *g, VF *b, const int local, VF v0, VF v1,
                                         VF v2)
{
    int i;
    for (i = 0; i < ls->n; i++) {
        const fp_light_eye *l = &ls->l[i];
        if (l->positional)
            vphong_light(l, m, vm, n0, n1, n2, p0, p1, p2, shin, r, g, b, 1, local, v0, v1, v2);
        else
            vphong_light(l, m, vm, n0, n1, n2, p0, p1, p2, shin, r, g, b, 0, local, v0, v1, v2);
    }
}

/* The lit colour before the clamp: lighting.h's fp_light_eval_inline
 * without spots (the callers check those), the material's colours vm's
 * (colour material) or m's (vm NULL), the normal (n0, n1, n2) used as given, the eye position (p0, p1, p2). */
static FP_SIMD_INLINE void vlight_rgb(const fp_lightset *ls, const fp_material *m,
                                      const vmaterial *vm, VF n0, VF n1, VF n2, VF p0, VF p1,
                                      VF p2, VF *r, VF *g, VF *b)
{
    VF shin = vf1(m->shininess);
    if (vm) {
        *r = vadd(vm->emission[0], vmul(vm->ambient[0], vf1(ls->global_ambient[0])));
        *g = vadd(vm->emission[1], vmul(vm->ambient[1], vf1(ls->global_ambient[1])));
        *b = vadd(vm->emission[2], vmul(vm->ambient[2], vf1(ls->global_ambient[2])));
    } else {
        *r = vf1(m->emission[0] + m->ambient[0] * ls->global_ambient[0]);
        *g = vf1(m->emission[1] + m->ambient[1] * ls->global_ambient[1]);
        *b = vf1(m->emission[2] + m->ambient[2] * ls->global_ambient[2]);
    }
    if (ls->local_viewer) {
        /* the unit direction to the viewer, v = normalize(-p), once per
         * pixel (the scalar code makes the same one for each light; -1 * x
         * is -x exactly, zeros signed as the scalar negation) */
        VF v0 = vmul(vf1(-1.0f), p0), v1 = vmul(vf1(-1.0f), p1), v2 = vmul(vf1(-1.0f), p2);
        vnormalize3(&v0, &v1, &v2);
        vphong_lights(ls, m, vm, n0, n1, n2, p0, p1, p2, shin, r, g, b, 1, v0, v1, v2);
    } else {
        vphong_lights(ls, m, vm, n0, n1, n2, p0, p1, p2, shin, r, g, b, 0, p0, p1, p2);
    }
}

/* Exact Phong (vlight_rgb of the normalized normal), the normal in
 * registers ln.., the eye position in lp.. (or lp < 0), q in lq (or
 * lq < 0). */
static FP_SIMD_INLINE VI vshade_phong_at(const fp_shade *sh, const lanes *L, int persp,
                                         int ln, int lp, int lq)
{
    const fp_material *m = &sh->mat;
    VF n0 = vlin2f(L, vqload(L->lin[ln]), 0);
    VF n1 = vlin2f(L, vqload(L->lin[ln + 1]), 0);
    VF n2 = vlin2f(L, vqload(L->lin[ln + 2]), 0);
    VF p0 = vf1(0.0f), p1 = vf1(0.0f), p2 = vf1(0.0f);
    VF r, g, b;
    vnormalize3(&n0, &n1, &n2);
    if (lp >= 0) {
        VF inv = vinv_q(L, lq, persp);
        p0 = vattr(L, lp, lq, persp, inv);
        p1 = vattr(L, lp + 1, lq, persp, inv);
        p2 = vattr(L, lp + 2, lq, persp, inv);
    }
    vlight_rgb(sh->ls, m, NULL, n0, n1, n2, p0, p1, p2, &r, &g, &b);
    return vpack(vclamp01(r), vclamp01(g), vclamp01(b), vf1(fp_clamp01(m->diffuse[3])));
}

static FP_SIMD_INLINE VI vshade_phong(const fp_shade *sh, const lanes *L, int persp)
{
    return vshade_phong_at(sh, L, persp, sh->lin_n, sh->lin_p, sh->lin_q);
}

/* Fast Phong (funit.h's fp_fast_colour without colour material). */
static inline VI vshade_fast(const fp_shade *sh, const lanes *L, int nquad)
{
    VF qv[FP_MAX_QUAD];
    VF dr = vf1(0.0f), dg = dr, db = dr, sr = dr, sg = dr, sb = dr;
    int i;
    if (L->quad_near)
        for (i = 0; i < nquad; i++) qv[i] = vq2f_near(vqload(L->qf[i]), QUAD_SCALE);
    else
        for (i = 0; i < nquad; i++) qv[i] = vq2f(vqload(L->qf[i]), QUAD_SCALE);
    for (i = 0; i < sh->nl; i++) {
        const fp_fast_light *l = &sh->fl[i];
        VF dv = l->qd >= 0 ? qv[l->qd] : vf1(1.0f);
        VF on = vgt(dv, vf1(0.0f));
        if (!vmovemask(on)) continue;
        if (l->qd >= 0) {
            dr = vsel(on, vadd(dr, vmul(vf1(l->dcol[0]), dv)), dr);
            dg = vsel(on, vadd(dg, vmul(vf1(l->dcol[1]), dv)), dg);
            db = vsel(on, vadd(db, vmul(vf1(l->dcol[2]), dv)), db);
        }
        if (l->qs >= 0) {
            VF sv = qv[l->qs], sp;
            if (sh->spec_quadratic)
                sp = vsel(vgt(sv, vf1(0.0f)), vsel(vgt(vf1(1.0f), sv), sv, vf1(1.0f)),
                          vf1(0.0f));
            else
                sp = vpow_lookup(sh->powtab, sv);
            sr = vsel(on, vadd(sr, vmul(vf1(l->scol[0]), sp)), sr);
            sg = vsel(on, vadd(sg, vmul(vf1(l->scol[1]), sp)), sg);
            sb = vsel(on, vadd(sb, vmul(vf1(l->scol[2]), sp)), sb);
        }
    }
    return vpack(vadd(qv[0], vadd(dr, sr)), vadd(qv[1], vadd(dg, sg)),
                 vadd(qv[2], vadd(db, sb)), vf1(sh->alpha));
}

/* What the SIMD spans leave to the scalar generic one. */
static inline int simd_can(const fp_fb *fb, const fp_shade *sh, int kind)
{
    if (fb->counter) return 0;
    if (kind == FP_SK_PHONG && (sh->cm || sh->ls->any_spot)) return 0;
    if (kind == FP_SK_FASTPHONG && sh->cm) return 0;
    return 1;
}

/* The linear registers kind reads (colour and q; normal, eye position and
 * q), at each lane's first pixel (init) or stepped W pixels: written out
 * per kind, so that a short span keeps no list of them. */
static FP_SIMD_INLINE void lanes_reg(lanes *L, const fp_span *s, int k, VQ iota, const int init)
{
    if (init) vqstore(L->lin[k], vqiota(s->lin[k], s->dlin[k], iota));
    else vqstore(L->lin[k], vqadd(vqload(L->lin[k]), s->dlin[k] * (uint64_t)W));
}

static FP_SIMD_INLINE void lanes_lin(lanes *L, const fp_span *s, const fp_shade *sh,
                                     const int kind, int persp, VQ iota, const int init)
{
    int k;
    if (kind == FP_SK_LINEAR) {
        for (k = 0; k < 4; k++) lanes_reg(L, s, sh->lin_c + k, iota, init);
        if (persp && sh->lin_q >= 0) lanes_reg(L, s, sh->lin_q, iota, init);
    } else if (kind == FP_SK_PHONG) {
        for (k = 0; k < 3; k++) lanes_reg(L, s, sh->lin_n + k, iota, init);
        if (sh->lin_p >= 0) {
            for (k = 0; k < 3; k++) lanes_reg(L, s, sh->lin_p + k, iota, init);
            if (persp && sh->lin_q >= 0) lanes_reg(L, s, sh->lin_q, iota, init);
        }
    }
}

/* The colour and depth stores of one step: the lanes in pass (movemask
 * bits), of the valid ones when partial. */
static FP_SIMD_INLINE void simd_store(uint8_t *cp, uint32_t *zp, VI col, VI d, VI pass,
                                      VI zcur, VI valid, int bits, const int partial,
                                      int klo, int m, const int dm)
{
    if (!partial) {
        if (bits == (1 << W) - 1) {
            vistore((int32_t *)(void *)cp, col);
            if (dm == FP_DM_LESS) vistore((int32_t *)zp, d);
        } else {
            vistore((int32_t *)(void *)cp,
                    viselect(pass, col, viload((const int32_t *)(void *)cp)));
            if (dm == FP_DM_LESS) vistore((int32_t *)zp, viselect(pass, d, zcur));
        }
    } else {
        VI cur = viload_part((const int32_t *)(void *)cp, valid, klo, m);
        vistore_part((int32_t *)(void *)cp, viselect(pass, col, cur), valid, klo, m);
        if (dm == FP_DM_LESS)
            vistore_part((int32_t *)zp, viselect(pass, d, zcur), valid, klo, m);
    }
}

/* One step: the W pixels from address lo (lanes klo..klo+m-1 of them
 * when partial).  Returns the lanes written, as movemask bits. */
static FP_SIMD_INLINE int simd_group(const fp_tri *t, const lanes *L, uint8_t *row,
                                     uint32_t *zrow, int lo, const int partial, int klo,
                                     int m, int zfast, uint32_t flat, const int kind,
                                     const int persp, const int dm, const int nquad)
{
    const fp_shade *sh = &t->sh;
    uint8_t *cp = row + 4 * (ptrdiff_t)lo;
    uint32_t *zp = zrow + lo;
    VI d, pass, valid, zcur;
    int bits, k;
    if (!partial) {
        valid = vi1(-1);
        zcur = viload((const int32_t *)zp);
    } else {
        valid = vivalid(klo, m);
        zcur = viload_part((const int32_t *)zp, valid, klo, m);
    }
    if (zfast) {
        d = vuclamp(vqdepth(vqload(L->z)), vi1((int32_t)t->zlo), vi1((int32_t)t->zhi));
    } else {
        int32_t dv[W];
        for (k = 0; k < W; k++) dv[k] = (int32_t)fp_fb_depth((fp_reg)L->z[k], t->zlo, t->zhi);
        d = viload(dv);
    }
    if (dm == FP_DM_OFF) pass = valid;
    else pass = viand(valid, vult(d, zcur));
    bits = vmovemask(vasf(pass));
    if (bits) {
        VI col;
        if (kind == FP_SK_FLAT) {
            col = vi1((int32_t)flat);
        } else if (kind == FP_SK_LINEAR) {
            VF inv = vinv_q(L, sh->lin_q, persp);
            col = vpack(vattr(L, sh->lin_c, sh->lin_q, persp, inv),
                        vattr(L, sh->lin_c + 1, sh->lin_q, persp, inv),
                        vattr(L, sh->lin_c + 2, sh->lin_q, persp, inv),
                        vattr(L, sh->lin_c + 3, sh->lin_q, persp, inv));
        } else if (kind == FP_SK_PHONG) {
            col = vshade_phong(sh, L, persp);
        } else {
            col = vshade_fast(sh, L, nquad);
        }
        simd_store(cp, zp, col, d, pass, zcur, valid, bits, partial, klo, m, dm);
    }
    return bits;
}

static FP_SIMD_INLINE void simd_body(const fp_fb *fb, fp_tri *t, fp_span *s,
                                     const int kind, const int persp_c, const int dm,
                                     const int nquad_c)
{
    const fp_shade *sh = &t->sh;
    const int persp = persp_c < 0 ? sh->persp : persp_c;
    const int nquad = nquad_c < 0 ? t->nquad : nquad_c;
    const int n = s->n, dir = s->dir;
    const int full = n / W, m = n - full * W;
    const int gstep = dir > 0 ? W : -W;
    int g, k, zfast, lo;
    uint64_t zlast;
    uint32_t written = 0, flat = 0;
    uint8_t *row = fb->color + (size_t)s->y * fb->stride;
    uint32_t *zrow = fb->depth + (size_t)s->y * fb->dstride;
    lanes L;
    VQ iota;

    /* the registers this kind reads, at each lane's first pixel */
    L.lin_near = !(t->wide & FP_WIDE_LIN);
    L.quad_near = !(t->wide & FP_WIDE_QUAD);
    iota = vqlanes(dir);
    vqstore(L.z, vqiota(s->z, s->dz, iota));
    L.zstep = s->dz * (uint64_t)W;
    if (kind == FP_SK_FLAT) {
        memcpy(&flat, sh->flat_rgba, 4);
    } else if (kind == FP_SK_FASTPHONG) {
        VQ tri = vqtri(dir);
        for (k = 0; k < nquad; k++) {
            uint64_t dd = s->qdd[k];
            /* pixel j: F + j dF + j(j-1)/2 dF2, dF + j dF2 */
            vqstore(L.qf[k], vqaddv(vqiota(s->qf[k], s->qd[k], iota), vqiota(0, dd, tri)));
            vqstore(L.qd[k], vqiota(s->qd[k], dd, iota));
            L.qfstep[k] = dd * (uint64_t)(W * (W - 1) / 2);
            L.qdstep[k] = dd * (uint64_t)W;
        }
    }
    lanes_lin(&L, s, sh, kind, persp, iota, 1);

    /* depth in vector form when every pixel's register lies in [0, 2^48):
     * then bits 16..47 are the scalar s >> FP_ZFRAC before clamping */
    zlast = s->z + s->dz * (uint64_t)(n - 1);
    zfast = (int64_t)s->z >= 0 && (int64_t)s->z < ((int64_t)1 << 48) &&
            (int64_t)zlast >= 0 && (int64_t)zlast < ((int64_t)1 << 48) &&
            (int64_t)s->dz > -((int64_t)1 << 47) && (int64_t)s->dz < ((int64_t)1 << 47) &&
            n < (1 << 15) && t->zlo <= t->zhi;

    lo = dir > 0 ? s->x : s->x - (W - 1);
    for (g = 0; g < full; g++, lo += gstep) {
        int bits = simd_group(t, &L, row, zrow, lo, 0, 0, W, zfast, flat, kind, persp,
                              dm, nquad);
        written += (uint32_t)__builtin_popcount((unsigned)bits);
        /* step every lane W pixels */
        vqstore(L.z, vqadd(vqload(L.z), L.zstep));
        lanes_lin(&L, s, sh, kind, persp, iota, 0);
        if (kind == FP_SK_FASTPHONG)
            for (k = 0; k < nquad; k++) {
                VQ qd = vqload(L.qd[k]);
                VQ qw = vqshl(qd, FP_SIMD_LOG2W);           /* W dF */
                vqstore(L.qf[k], vqadd(vqaddv(vqload(L.qf[k]), qw), L.qfstep[k]));
                vqstore(L.qd[k], vqadd(qd, L.qdstep[k]));
            }
    }
    if (m) {
        int bits = simd_group(t, &L, row, zrow, lo, 1, dir > 0 ? 0 : W - m, m, zfast, flat,
                              kind, persp, dm, nquad);
        written += (uint32_t)__builtin_popcount((unsigned)bits);
    }
    t->st.depth_rejected += (uint32_t)n - written;
    t->st.written += written;
}

/* The linear kind when its registers lie within +-2^50 (fp_tri.wide) and
 * depth takes the vector form: simd_body's operations on the five
 * registers held in vector locals rather than in the lanes block. */
static FP_SIMD_INLINE int simd_linear(const fp_fb *fb, fp_tri *t, fp_span *s,
                                      const int persp, const int dm)
{
    const fp_shade *sh = &t->sh;
    const int n = s->n, dir = s->dir, full = n / W, m = n - full * W;
    const int lc = sh->lin_c, lq = persp ? sh->lin_q : -1;
    const uint64_t zlast = s->z + s->dz * (uint64_t)(n - 1);
    const VQ iota = vqlanes(dir);
    const VI zlo = vi1((int32_t)t->zlo), zhi = vi1((int32_t)t->zhi);
    uint8_t *row = fb->color + (size_t)s->y * fb->stride;
    uint32_t *zrow = fb->depth + (size_t)s->y * fb->dstride;
    uint32_t written = 0;
    uint64_t zs, s0, s1, s2, s3, sq;
    VQ z, c0, c1, c2, c3, q;
    int g, lo;
    if ((t->wide & FP_WIDE_LIN) || !((int64_t)s->z >= 0 && (int64_t)s->z < ((int64_t)1 << 48) &&
          (int64_t)zlast >= 0 && (int64_t)zlast < ((int64_t)1 << 48) &&
          (int64_t)s->dz > -((int64_t)1 << 47) && (int64_t)s->dz < ((int64_t)1 << 47) &&
          n < (1 << 15) && t->zlo <= t->zhi))
        return 0;
    z = vqiota(s->z, s->dz, iota);        zs = s->dz * (uint64_t)W;
    c0 = vqiota(s->lin[lc], s->dlin[lc], iota);         s0 = s->dlin[lc] * (uint64_t)W;
    c1 = vqiota(s->lin[lc + 1], s->dlin[lc + 1], iota); s1 = s->dlin[lc + 1] * (uint64_t)W;
    c2 = vqiota(s->lin[lc + 2], s->dlin[lc + 2], iota); s2 = s->dlin[lc + 2] * (uint64_t)W;
    c3 = vqiota(s->lin[lc + 3], s->dlin[lc + 3], iota); s3 = s->dlin[lc + 3] * (uint64_t)W;
    if (lq >= 0) { q = vqiota(s->lin[lq], s->dlin[lq], iota); sq = s->dlin[lq] * (uint64_t)W; }
    else { q = c0; sq = 0; }
    lo = dir > 0 ? s->x : s->x - (W - 1);
    for (g = 0; g <= full; g++, lo += dir > 0 ? W : -W) {
        const int partial = g == full, klo = !partial || dir > 0 ? 0 : W - m;
        const int cnt = partial ? m : W;
        uint8_t *cp = row + 4 * (ptrdiff_t)lo;
        uint32_t *zp = zrow + lo;
        VI valid, zcur, d, pass;
        int bits;
        if (partial && !m) break;
        if (!partial) {
            valid = vi1(-1);
            zcur = viload((const int32_t *)zp);
        } else {
            valid = vivalid(klo, cnt);
            zcur = viload_part((const int32_t *)zp, valid, klo, cnt);
        }
        d = vuclamp(vqdepth(z), zlo, zhi);
        pass = dm == FP_DM_OFF ? valid : viand(valid, vult(d, zcur));
        bits = vmovemask(vasf(pass));
        if (bits) {
            VI col;
            if (lq >= 0) {
                VF inv = vdiv(vf1(1.0f), vq2f_near(q, 0));
                col = vpack(vmul(vq2f_near(c0, 0), inv), vmul(vq2f_near(c1, 0), inv),
                            vmul(vq2f_near(c2, 0), inv), vmul(vq2f_near(c3, 0), inv));
            } else {
                col = vpack(vq2f_near(c0, LIN_SCALE), vq2f_near(c1, LIN_SCALE),
                            vq2f_near(c2, LIN_SCALE), vq2f_near(c3, LIN_SCALE));
            }
            if (partial) simd_store(cp, zp, col, d, pass, zcur, valid, bits, 1, klo, cnt, dm);
            else simd_store(cp, zp, col, d, pass, zcur, valid, bits, 0, 0, W, dm);
            written += (uint32_t)__builtin_popcount((unsigned)bits);
        }
        z = vqadd(z, zs);
        c0 = vqadd(c0, s0); c1 = vqadd(c1, s1); c2 = vqadd(c2, s2); c3 = vqadd(c3, s3);
        if (lq >= 0) q = vqadd(q, sq);
    }
    t->st.depth_rejected += (uint32_t)n - written;
    t->st.written += written;
    return 1;
}

/* The flat kind's vector steps (simd_flat), depth clamped to the
 * triangle's range or not (clamp: a constant in each instantiation). */
static FP_SIMD_INLINE uint32_t flat_steps(uint8_t *row, uint32_t *zrow, const fp_tri *t,
                                          const fp_span *s, VQ z, uint64_t zs, VI col,
                                          const int clamp, const int dm)
{
    const int n = s->n, dir = s->dir, full = n / W, m = n - full * W;
    const VI zlo = vi1((int32_t)t->zlo), zhi = vi1((int32_t)t->zhi);
    uint32_t written = 0;
    int g, lo = dir > 0 ? s->x : s->x - (W - 1);
    for (g = 0; g < full; g++, lo += dir > 0 ? W : -W) {
        uint32_t *zp = zrow + lo;
        const VI zcur = viload((const int32_t *)zp);
        const VI d = clamp ? vuclamp(vqdepth_il(z), zlo, zhi) : vqdepth_il(z);
        const VI pass = dm == FP_DM_OFF ? vi1(-1) : vult(d, zcur);
        const int bits = vmovemask(vasf(pass));
        if (bits) {
            simd_store(row + 4 * (ptrdiff_t)lo, zp, col, d, pass, zcur, pass, bits, 0, 0, W, dm);
            written += (uint32_t)__builtin_popcount((unsigned)bits);
        }
        z = vqadd(z, zs);
    }
    if (m) {
        const int klo = dir > 0 ? 0 : W - m;
        uint32_t *zp = zrow + lo;
        const VI valid = vivalid(klo, m);
        const VI zcur = viload_part((const int32_t *)zp, valid, klo, m);
        const VI d = vuclamp(vqdepth_il(z), zlo, zhi);
        const VI pass = dm == FP_DM_OFF ? valid : viand(valid, vult(d, zcur));
        const int bits = vmovemask(vasf(pass));
        if (bits) {
            simd_store(row + 4 * (ptrdiff_t)lo, zp, col, d, pass, zcur, valid, bits, 1, klo, m, dm);
            written += (uint32_t)__builtin_popcount((unsigned)bits);
        }
    }
    return written;
}

/* The flat kind when depth takes the vector form (as simd_linear's): the
 * depth test and stores of simd_body with the depth register in a vector
 * local (in vqlanes_il's interleaved lanes, whose depths vqdepth_il
 * makes in fewer steps) and the colour one constant vector.  The clamp to [zlo, zhi] is
 * left out when the span's first and last depths lie inside: the register
 * is linear along the span, so every pixel's does, and the clamp would
 * keep each value. */
static FP_SIMD_INLINE int simd_flat(const fp_fb *fb, fp_tri *t, const fp_span *s,
                                    const int dm)
{
    const int n = s->n;
    const uint64_t zlast = s->z + s->dz * (uint64_t)(n - 1);
    uint8_t *row = fb->color + (size_t)s->y * fb->stride;
    uint32_t *zrow = fb->depth + (size_t)s->y * fb->dstride;
    uint32_t written, flat;
    uint64_t zs;
    VQ z;
    VI col;
    if (!((int64_t)s->z >= 0 && (int64_t)s->z < ((int64_t)1 << 48) &&
          (int64_t)zlast >= 0 && (int64_t)zlast < ((int64_t)1 << 48) &&
          (int64_t)s->dz > -((int64_t)1 << 47) && (int64_t)s->dz < ((int64_t)1 << 47) &&
          n < (1 << 15) && t->zlo <= t->zhi))
        return 0;
    memcpy(&flat, t->sh.flat_rgba, 4);
    col = vi1((int32_t)flat);
    z = vqiota(s->z, s->dz, vqlanes_il(s->dir));   /* vqdepth_il's order */
    zs = s->dz * (uint64_t)W;
    {
        const uint32_t d0 = (uint32_t)(s->z >> FP_ZFRAC), d1 = (uint32_t)(zlast >> FP_ZFRAC);
        if (d0 >= t->zlo && d0 <= t->zhi && d1 >= t->zlo && d1 <= t->zhi)
            written = flat_steps(row, zrow, t, s, z, zs, col, 0, dm);
        else
            written = flat_steps(row, zrow, t, s, z, zs, col, 1, dm);
    }
    t->st.depth_rejected += (uint32_t)n - written;
    t->st.written += written;
    return 1;
}

#if defined(__GNUC__)
#define FP_SIMD_NOINLINE __attribute__((noinline))
#else
#define FP_SIMD_NOINLINE
#endif

/* ---- exact Phong over the queued pixels of several rows (fp_gather) ---- */

typedef char NAME(gather_fits, FP_SIMD_SFX)[W <= FP_GATHER_LANES && FP_MAX_LIN >= 8 ? 1 : -1];

/* The queue holds the linear registers vshade_phong reads, in this
 * order (lanes_lin's for the kind): the normal (lin_n..); with an eye
 * position (lin_p >= 0) it (lin_p..), and in perspective with q
 * (lin_q >= 0) q.  Their number: */
static FP_SIMD_INLINE int gather_nr(const fp_shade *sh)
{
    return sh->lin_p < 0 ? 3 : !sh->persp || sh->lin_q < 0 ? 6 : 7;
}

/* The first m (<= W) queued pixels, every one of them past its depth
 * test, shaded as one vector step and stored, an address per lane (lanes
 * past m are shaded with pixel 0's registers, not stored).  The lanes'
 * registers are the queue's transposed, in the queue's order (nr of
 * them, a constant in each instantiation). */
static FP_SIMD_INLINE void NAME(gather_shade, FP_SIMD_SFX)(fp_tri *t, fp_gather *g, int m,
                                                         const int nr)
{
    const fp_shade *sh = &t->sh;
    int32_t cv[W];
    int k, j;
    lanes L;
    L.lin_near = !(t->wide & FP_WIDE_LIN);
    L.quad_near = 1;
    for (j = m; j < W; j++) memcpy(g->px[j], g->px[0], sizeof g->px[0]);
    vqtranspose8(g->px[0], L.lin[0]);   /* L.lin[k][j] = g->px[j][k], k < 8 */
    vistore(cv, vshade_phong_at(sh, &L, sh->persp, 0, nr > 3 ? 3 : -1, nr > 6 ? 6 : -1));
    for (k = 0; k < m; k++) memcpy(g->cp[k], &cv[k], 4);
}

static FP_SIMD_NOINLINE void NAME(gather_step, FP_SIMD_SFX)(fp_tri *t, fp_gather *g, int m)
{
    const int nr = gather_nr(&t->sh);
    if (nr == 3) NAME(gather_shade, FP_SIMD_SFX)(t, g, m, 3);
    else if (nr == 6) NAME(gather_shade, FP_SIMD_SFX)(t, g, m, 6);
    else NAME(gather_shade, FP_SIMD_SFX)(t, g, m, 7);
}

static void NAME(gather_flush, FP_SIMD_SFX)(fp_tri *t, fp_gather *g)
{
    NAME(gather_step, FP_SIMD_SFX)(t, g, g->n);
    g->n = 0;
}

/* A span shorter than W (exact Phong): depth test and write pixel by
 * pixel, the pixels that pass queued with their registers (in vectors of
 * W, stepped by vector additions), a vector step each time W are; nr
 * registers in the queue's order, a constant in each instantiation. */
/* The pixel loop of a short exact-Phong run: n pixels from px / zb on,
 * step apart; depth test and write pixel by pixel, the pixels that pass
 * queued in g with their registers r (stepped by d, modulo 2^64 as the
 * scalar steps), a vector step each time W are.  Returns the pixels
 * written. */
static FP_SIMD_INLINE uint32_t NAME(gather_pixels, FP_SIMD_SFX)(fp_tri *t, fp_gather *g,
                                                             uint8_t *px, uint32_t *zb,
                                                             ptrdiff_t step, uint64_t z,
                                                             uint64_t dz, VQ *r, const VQ *d,
                                                             int n)
{
    enum { NV = 8 / W };
    uint32_t written = 0;
    int j, k;
    for (j = 0; j < n; j++) {
        const uint32_t zv = short_depth((fp_reg)z, t->zlo, t->zhi);   /* fp_fb_depth */
        if (zv < *zb) {
            const int i = g->n++;
            *zb = zv;
            g->cp[i] = px;
            for (k = 0; k < NV; k++) vqstore(g->px[i] + k * W, r[k]);
            written++;
            if (i == W - 1) {
                NAME(gather_step, FP_SIMD_SFX)(t, g, W);
                g->n = 0;
            }
        }
        z += dz;
        for (k = 0; k < NV; k++) r[k] = vqaddv(r[k], d[k]);
        px += 4 * step;
        zb += step;
    }
    return written;
}

static FP_SIMD_INLINE void NAME(gather_run, FP_SIMD_SFX)(const fp_fb *fb, fp_tri *t,
                                                       fp_span *s, const int nr)
{
    enum { NV = 8 / W };   /* vectors of registers per pixel */
    const fp_shade *sh = &t->sh;
    fp_gather *g = s->gather;
    const ptrdiff_t step = s->dir;
    uint8_t *px = fb->color + (size_t)s->y * fb->stride + 4 * (size_t)s->x;
    uint32_t *zb = fb->depth + (size_t)s->y * fb->dstride + (size_t)s->x;
    uint64_t z = (uint64_t)s->z;
    const fp_reg *ln = s->lin + sh->lin_n, *dn = s->dlin + sh->lin_n;
    int64_t r8[8], d8[8];
    int k;
    uint32_t written = 0;
    VQ r[NV], d[NV];
    /* written out (a loop here costs as much as the copies) */
    r8[0] = (int64_t)ln[0]; r8[1] = (int64_t)ln[1]; r8[2] = (int64_t)ln[2];
    d8[0] = (int64_t)dn[0]; d8[1] = (int64_t)dn[1]; d8[2] = (int64_t)dn[2];
    if (nr > 3) {
        const fp_reg *lp = s->lin + sh->lin_p, *dp = s->dlin + sh->lin_p;
        r8[3] = (int64_t)lp[0]; r8[4] = (int64_t)lp[1]; r8[5] = (int64_t)lp[2];
        d8[3] = (int64_t)dp[0]; d8[4] = (int64_t)dp[1]; d8[5] = (int64_t)dp[2];
    }
    if (nr > 6) {
        r8[6] = (int64_t)s->lin[sh->lin_q];
        d8[6] = (int64_t)s->dlin[sh->lin_q];
    }
    for (k = nr; k < 8; k++) r8[k] = d8[k] = 0;   /* the lanes no register fills */
    for (k = 0; k < NV; k++) { r[k] = vqload(r8 + k * W); d[k] = vqload(d8 + k * W); }
    g->flush = NAME(gather_flush, FP_SIMD_SFX);
    written = NAME(gather_pixels, FP_SIMD_SFX)(t, g, px, zb, step, z, (uint64_t)s->dz, r, d, s->n);
    t->st.written += written;
    t->st.depth_rejected += (uint32_t)s->n - written;
}

static FP_SIMD_INLINE void NAME(gather_span, FP_SIMD_SFX)(const fp_fb *fb, fp_tri *t,
                                                        fp_span *s)
{
    const int nr = gather_nr(&t->sh);
    if (nr == 3) NAME(gather_run, FP_SIMD_SFX)(fb, t, s, 3);
    else if (nr == 6) NAME(gather_run, FP_SIMD_SFX)(fb, t, s, 6);
    else NAME(gather_run, FP_SIMD_SFX)(fb, t, s, 7);
}

/* Linear spans shorter than a vector go one pixel at a time with the
 * channels in lanes (span_short.h), other short ones to the scalar twin.
 * The vector path is a function of its own (not inlined), so that a short
 * span does not pay for the registers the vector path saves and restores
 * (bunny 1024^2 Gouraud: 126 k short spans). */
#define SIMD_SPAN(name, kind, persp, dm, nquad)                               \
    static FP_SIMD_NOINLINE void NAME(SPAN_NAME(name), vec)(const fp_fb *fb,  \
                                                          fp_tri *t,          \
                                                          fp_span *s)         \
    {                                                                         \
        if (kind == FP_SK_FLAT ? !simd_flat(fb, t, s, dm)                     \
            : kind != FP_SK_LINEAR || !simd_linear(fb, t, s, persp, dm))      \
            simd_body(fb, t, s, kind, persp, dm, nquad);                      \
    }                                                                         \
    static void SPAN_NAME(name)(const fp_fb *fb, fp_tri *t, fp_span *s)       \
    {                                                                         \
        if (kind == FP_SK_PHONG && s->n < W && s->gather &&                   \
            simd_can(fb, &t->sh, kind)) {                                     \
            NAME(gather_span, FP_SIMD_SFX)(fb, t, s);                         \
            return;                                                           \
        }                                                                     \
        if (s->n < (kind == FP_SK_FLAT ? FP_SIMD_MIN_SPAN_FLAT                \
                    : kind == FP_SK_LINEAR ? FP_SIMD_MIN_SPAN_LINEAR          \
                    : FP_SIMD_MIN_SPAN) ||                                    \
            !simd_can(fb, &t->sh, kind)) {                                    \
            if (kind != FP_SK_LINEAR || fb->counter ||                        \
                !short_linear(fb, t, s, persp, dm))                           \
                fp_##name(fb, t, s);                                          \
        } else                                                                \
            NAME(SPAN_NAME(name), vec)(fb, t, s);                             \
    }

/* Two linear registers (value, increments in x and y as int64 lanes, and
 * the increments' high halves) at local (u, v), 0 <= u, v < 2^32, modulo
 * 2^64 as fp_lin_at: d u = lo(d) u + 2^32 (hi(d) u), of which pmuludq
 * gives both products exactly. */
typedef struct lin2 { __m128i v, dx, dy, dxh, dyh; } lin2;

static inline lin2 lin2_load(const fp_linreg *a, const fp_linreg *b)
{
    lin2 p;
    p.v = _mm_set_epi64x((long long)b->v, (long long)a->v);
    p.dx = _mm_set_epi64x((long long)b->dx, (long long)a->dx);
    p.dy = _mm_set_epi64x((long long)b->dy, (long long)a->dy);
    p.dxh = _mm_srli_epi64(p.dx, 32);
    p.dyh = _mm_srli_epi64(p.dy, 32);
    return p;
}

/* At (0, v) and, from there, at (u, v); fp_lin_at's sum in another order,
 * the same integers modulo 2^64. */
static inline __m128i lin2_row(const lin2 *p, __m128i v)
{
    return _mm_add_epi64(p->v, _mm_add_epi64(_mm_mul_epu32(p->dy, v),
                                             _mm_slli_epi64(_mm_mul_epu32(p->dyh, v), 32)));
}

static inline __m128i lin2_col(const lin2 *p, __m128i row, __m128i u)
{
    return _mm_add_epi64(row, _mm_add_epi64(_mm_mul_epu32(p->dx, u),
                                            _mm_slli_epi64(_mm_mul_epu32(p->dxh, u), 32)));
}

/* The batch form of a linear span (fp_runs_fn, tri.h): per run, the
 * registers at its first pixel in closed form (lin2_row, lin2_col: the
 * integers fp_lin_at gives the traversal's spans, u, v >= 0 as the local
 * origin is the box's corner; the row's part is stepped by dX_y from the
 * last run's when the run lies on the row next to it, as the traversal's
 * runs do), then the pixels as the span draws them: a run under
 * FP_SIMD_MIN_RUN_LINEAR pixels one at a time (span_short.h's
 * short_pixel, its increments loaded once per batch), a longer one
 * through the vector path.  With a write counter, or registers that may
 * leave +-2^50, each run goes to the span function itself. */
static FP_SIMD_INLINE void runs_body(const fp_fb *fb, fp_tri *t, const fp_run *r, int nr,
                                     const int useq, const int dm, fp_span_fn vec)
{
    const fp_linreg *L = t->lin;
    const int lc = t->sh.lin_c, lq = useq ? t->sh.lin_q : -1;
    const int ox = t->ox, oy = t->oy;
    /* colour channels 0, 1 and 2, 3; depth and q (q's lane unused when
     * affine) */
    const lin2 p01 = lin2_load(&L[lc], &L[lc + 1]), p23 = lin2_load(&L[lc + 2], &L[lc + 3]);
    const lin2 pzq = lin2_load(&t->z, useq ? &L[lq] : &t->z);
    const short_c dc = short_c_make(p01.dx, p23.dx);
    const fp_reg dz = t->z.dx, dq = useq ? L[lq].dx : 0;
    const uint32_t zlo = t->zlo, zhi = t->zhi;
    uint32_t written = 0, covered = 0;
    /* the registers at (0, vr): a run on the row next to the last one's
     * (the traversal's order) steps them by dX_y */
    __m128i w01 = p01.v, w23 = p23.v, wzq = pzq.v;
    int vr = -(1 << 30), i, k;
    for (i = 0; i < nr; i++) {
        const int n = r[i].n, v = r[i].y - oy;
        const __m128i u = _mm_set1_epi64x(r[i].x - ox);
        __m128i c01, c23, zq;
        fp_reg z, q;
        short_c c;
        uint8_t *px;
        uint32_t *zb;
        int j;
        if (v == vr - 1) {
            w01 = _mm_sub_epi64(w01, p01.dy);
            w23 = _mm_sub_epi64(w23, p23.dy);
            wzq = _mm_sub_epi64(wzq, pzq.dy);
        } else if (v == vr + 1) {
            w01 = _mm_add_epi64(w01, p01.dy);
            w23 = _mm_add_epi64(w23, p23.dy);
            wzq = _mm_add_epi64(wzq, pzq.dy);
        } else {
            const __m128i vv = _mm_set1_epi64x(v);
            w01 = lin2_row(&p01, vv);
            w23 = lin2_row(&p23, vv);
            wzq = lin2_row(&pzq, vv);
        }
        vr = v;
        c01 = lin2_col(&p01, w01, u);
        c23 = lin2_col(&p23, w23, u);
        zq = lin2_col(&pzq, wzq, u);
        z = (fp_reg)_mm_cvtsi128_si64(zq);
        q = useq ? (fp_reg)_mm_cvtsi128_si64(_mm_unpackhi_epi64(zq, zq)) : 0;
        if (n >= FP_SIMD_MIN_RUN_LINEAR) {
            fp_span s;
            s.x = r[i].x; s.y = r[i].y; s.n = n; s.dir = 1;
            s.z = z; s.dz = dz;
            for (k = 0; k < 4; k++) s.dlin[lc + k] = L[lc + k].dx;
            if (useq) s.dlin[lq] = dq;
            _mm_storeu_si128((__m128i *)(void *)&s.lin[lc], c01);
            _mm_storeu_si128((__m128i *)(void *)&s.lin[lc + 2], c23);
            if (useq) s.lin[lq] = q;
            s.gather = NULL;
            vec(fb, t, &s);
            continue;
        }
        px = fb->color + (size_t)r[i].y * fb->stride + 4 * (size_t)r[i].x;
        zb = fb->depth + (size_t)r[i].y * fb->dstride + (size_t)r[i].x;
        covered += (uint32_t)n;
        c = short_c_make(c01, c23);
        written += short_pixel(px, zb, z, q, c, zlo, zhi, useq, dm);
        for (j = 1; j < n; j++) {
            z += dz;
            q += dq;
            c = short_c_add(c, dc);
            px += 4;
            zb++;
            written += short_pixel(px, zb, z, q, c, zlo, zhi, useq, dm);
        }
    }
    t->st.depth_rejected += covered - written;
    t->st.written += written;
}

static FP_SIMD_INLINE void runs_linear(const fp_fb *fb, fp_tri *t, const fp_run *r, int nr,
                                       const int persp, const int dm, fp_span_fn span,
                                       fp_span_fn vec)
{
    if (fb->counter || (t->wide & FP_WIDE_LIN)) {
        const fp_linreg *L = t->lin;
        fp_span s;
        int i, k;
        s.dir = 1;
        s.dz = t->z.dx;
        s.gather = NULL;
        for (k = 0; k < t->nlin; k++) s.dlin[k] = L[k].dx;
        for (i = 0; i < nr; i++) {
            const int64_t u = r[i].x - t->ox, v = r[i].y - t->oy;
            s.x = r[i].x; s.y = r[i].y; s.n = r[i].n;
            s.z = fp_lin_at(&t->z, u, v);
            for (k = 0; k < t->nlin; k++) s.lin[k] = fp_lin_at(&L[k], u, v);
            span(fb, t, &s);
        }
        return;
    }
    /* perspective with q, or not: a constant in each loop */
    if (persp && t->sh.lin_q >= 0) runs_body(fb, t, r, nr, 1, dm, vec);
    else runs_body(fb, t, r, nr, 0, dm, vec);
}

#define SIMD_RUNS(name, persp, dm)                                            \
    static void NAME(SPAN_NAME(name), runs)(const fp_fb *fb, fp_tri *t,       \
                                            const fp_run *r, int nr)          \
    {                                                                         \
        runs_linear(fb, t, r, nr, persp, dm, SPAN_NAME(name),                 \
                    NAME(SPAN_NAME(name), vec));                              \
    }

SIMD_SPAN(span_flat_zless,          FP_SK_FLAT,      0, FP_DM_LESS, 0)
SIMD_SPAN(span_flat_noz,            FP_SK_FLAT,      0, FP_DM_OFF,  0)
SIMD_SPAN(span_linear_affine_zless, FP_SK_LINEAR,    0, FP_DM_LESS, 0)
SIMD_SPAN(span_linear_persp_zless,  FP_SK_LINEAR,    1, FP_DM_LESS, 0)
SIMD_SPAN(span_linear_affine_noz,   FP_SK_LINEAR,    0, FP_DM_OFF,  0)
SIMD_SPAN(span_linear_persp_noz,    FP_SK_LINEAR,    1, FP_DM_OFF,  0)
SIMD_SPAN(span_phong_zless,         FP_SK_PHONG,    -1, FP_DM_LESS, 0)
SIMD_SPAN(span_fast_folded_zless,   FP_SK_FASTPHONG,-1, FP_DM_LESS, 3)
SIMD_SPAN(span_fast_lights_zless,   FP_SK_FASTPHONG,-1, FP_DM_LESS, -1)
SIMD_RUNS(span_linear_affine_zless, 0, FP_DM_LESS)
SIMD_RUNS(span_linear_persp_zless,  1, FP_DM_LESS)
SIMD_RUNS(span_linear_affine_noz,   0, FP_DM_OFF)
SIMD_RUNS(span_linear_persp_noz,    1, FP_DM_OFF)

/* The batch form of the exact-Phong span (fp_runs_fn, tri.h), for nr
 * queue registers (gather_nr, a constant in each instantiation): per run,
 * the registers at its first pixel in closed form (fp_lin_at's integers,
 * the ones the traversal's span would be handed, in vector lanes:
 * u, v >= 0 from the box's corner and below 2^32), then gather_run's loop
 * (depth test and write pixel by pixel, the pixels that pass queued with
 * their registers, a vector step each time W are) into a queue of this
 * call's own, drawn at its end.  A run of W pixels or more goes to the
 * span function itself (its vector path), and so does every run when the
 * span would not queue (a write counter, colour material, spot lights). */
static FP_SIMD_INLINE void NAME(runs_phong_nr, FP_SIMD_SFX)(const fp_fb *fb, fp_tri *t,
                                                          const fp_run *r, int nruns,
                                                          fp_span_fn span, const int nr)
{
    enum { NV = 8 / W };   /* vectors of registers per pixel */
    const fp_shade *sh = &t->sh;
    const fp_linreg *L = t->lin;
    const int ox = t->ox, oy = t->oy;
    const int queue = !fb->counter && simd_can(fb, sh, FP_SK_PHONG);
    fp_gather g;
    fp_span s;
    const fp_linreg *reg[8];
    int64_t v8[8] = { 0 }, d8[8] = { 0 }, y8[8] = { 0 };
    uint32_t written = 0, covered = 0;
    VQ d[NV], rv[NV], ry[NV];
    int i, k;
    g.n = 0;
    g.flush = NAME(gather_flush, FP_SIMD_SFX);
    s.gather = &g;
    s.dir = 1;
    s.dz = t->z.dx;
    for (k = 0; k < t->nlin; k++) s.dlin[k] = L[k].dx;
    for (k = 0; k < 3; k++) {
        reg[k] = &L[sh->lin_n + k];
        if (nr > 3) reg[3 + k] = &L[sh->lin_p + k];
    }
    if (nr > 6) reg[6] = &L[sh->lin_q];
    for (k = 0; k < nr; k++) {
        v8[k] = (int64_t)reg[k]->v;
        d8[k] = (int64_t)reg[k]->dx;
        y8[k] = (int64_t)reg[k]->dy;
    }
    for (k = 0; k < NV; k++) {
        rv[k] = vqload(v8 + k * W);
        d[k] = vqload(d8 + k * W);
        ry[k] = vqload(y8 + k * W);
    }
    for (i = 0; i < nruns; i++) {
        const int64_t u = r[i].x - ox, v = r[i].y - oy;
        const int n = r[i].n;
        uint8_t *px;
        uint32_t *zb;
        uint64_t z;
        VQ q[NV];
        if (!queue || n >= W) {
            s.x = r[i].x; s.y = r[i].y; s.n = n;
            s.z = fp_lin_at(&t->z, u, v);
            for (k = 0; k < t->nlin; k++) s.lin[k] = fp_lin_at(&L[k], u, v);
            span(fb, t, &s);
            continue;
        }
        for (k = 0; k < NV; k++)   /* fp_lin_at of each lane's register */
            q[k] = vqaddv(vqaddv(rv[k], vqmul32(d[k], (uint64_t)u)), vqmul32(ry[k], (uint64_t)v));
        z = (uint64_t)fp_lin_at(&t->z, u, v);
        px = fb->color + (size_t)r[i].y * fb->stride + 4 * (size_t)r[i].x;
        zb = fb->depth + (size_t)r[i].y * fb->dstride + (size_t)r[i].x;
        covered += (uint32_t)n;
        written += NAME(gather_pixels, FP_SIMD_SFX)(t, &g, px, zb, 1, z, (uint64_t)t->z.dx, q, d, n);
    }
    if (g.n) NAME(gather_flush, FP_SIMD_SFX)(t, &g);
    t->st.written += written;
    t->st.depth_rejected += covered - written;
}

static void NAME(SPAN_NAME(span_phong_zless), runs)(const fp_fb *fb, fp_tri *t,
                                                  const fp_run *r, int nr)
{
    const int q = gather_nr(&t->sh);
    if (q == 3) NAME(runs_phong_nr, FP_SIMD_SFX)(fb, t, r, nr, SPAN_NAME(span_phong_zless), 3);
    else if (q == 6) NAME(runs_phong_nr, FP_SIMD_SFX)(fb, t, r, nr, SPAN_NAME(span_phong_zless), 6);
    else NAME(runs_phong_nr, FP_SIMD_SFX)(fb, t, r, nr, SPAN_NAME(span_phong_zless), 7);
}

#define ENTRY(kind, persp, dm, lights, fn, name) \
    { kind, persp, dm, lights, SPAN_NAME(fn), name, NULL }   /* the scalar twin's name */
#define ENTRY_RUNS(kind, persp, dm, lights, fn, name) \
    { kind, persp, dm, lights, SPAN_NAME(fn), name, NAME(SPAN_NAME(fn), runs) }

const fp_span_entry NAME(fp_span_table, FP_SIMD_SFX)[] = {
    ENTRY(FP_SK_FLAT,      -1, FP_DM_LESS, -1, span_flat_zless,          "flat_zless"),
    ENTRY(FP_SK_FLAT,      -1, FP_DM_OFF,  -1, span_flat_noz,            "flat_noz"),
    ENTRY_RUNS(FP_SK_LINEAR, 0, FP_DM_LESS, -1, span_linear_affine_zless, "linear_affine_zless"),
    ENTRY_RUNS(FP_SK_LINEAR, 1, FP_DM_LESS, -1, span_linear_persp_zless,  "linear_persp_zless"),
    ENTRY_RUNS(FP_SK_LINEAR, 0, FP_DM_OFF,  -1, span_linear_affine_noz,   "linear_affine_noz"),
    ENTRY_RUNS(FP_SK_LINEAR, 1, FP_DM_OFF,  -1, span_linear_persp_noz,    "linear_persp_noz"),
    ENTRY_RUNS(FP_SK_PHONG, -1, FP_DM_LESS, -1, span_phong_zless,        "phong_zless"),
    ENTRY(FP_SK_FASTPHONG, -1, FP_DM_LESS,  0, span_fast_folded_zless,   "fastphong_folded_zless"),
    ENTRY(FP_SK_FASTPHONG, -1, FP_DM_LESS,  1, span_fast_lights_zless,   "fastphong_lights_zless"),
};
const int NAME(NAME(fp_span_table, FP_SIMD_SFX), n) =
    (int)(sizeof NAME(fp_span_table, FP_SIMD_SFX) / sizeof NAME(fp_span_table, FP_SIMD_SFX)[0]);
