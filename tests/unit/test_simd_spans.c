/*
 * test_simd_spans.c - white-box companion of test_simd.c: the SIMD span
 * functions against their scalar twins on random spans.
 *
 * Each case builds a triangle's shading constants and a span with random
 * registers, including what scenes rarely produce: depth registers that
 * are negative or beyond 2^48 (the SIMD spans' per-lane scalar depth
 * path), registers near +-2^63 (int64 -> double rounding), a zero or
 * negative perspective q and zero normals (infinities and NaNs in the
 * float arithmetic), registers next to +-2^50 and +-2^51 with fp_tri.wide
 * set as set-up sets it (the one-addition conversion inside, the two-part
 * one outside), spans of 1 to 70 pixels in both directions that end
 * at the row's edges (vector tails), partly passing depth tests, and
 * exact-Phong lights that are directional or positional with attenuation.
 * For every kind of the span table (flat, linear affine and perspective,
 * exact Phong, fast Phong folded and with lights, with the power table and
 * the specular quadratic), depth LESS and off, and every SIMD level the
 * CPU supports, the test asserts identical colour and depth bytes and
 * identical written / depth-rejected counts.
 */
#include "context.h"
#include "funit.h"
#include "fbaccess.h"
#include "simd.h"
#include "fptest.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BW 80
#define BH 3

static uint64_t rng = 0x9e3779b97f4a7c15ull;
static uint64_t rnd(void)
{
    rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17;
    return rng;
}
static double unif(double a, double b) { return a + (b - a) * (double)(rnd() >> 11) / 9007199254740992.0; }
static int pick(int n) { return (int)(rnd() % (uint64_t)n); }
static fp_reg fix(double v, int frac) { return (fp_reg)(int64_t)(v * ldexp(1.0, frac)); }

/* A linear register pair: value and per-pixel increment, sometimes wild. */
static void lin(fp_span *s, int k, double v, double dv)
{
    if (pick(16) == 0) { s->lin[k] = rnd(); s->dlin[k] = rnd() >> pick(40); return; }
    if (pick(16) == 0) {   /* next to +-2^50 and +-2^51 (vq2f_near's range) */
        int64_t edge = (int64_t)1 << (50 + pick(2));
        s->lin[k] = (fp_reg)((pick(2) ? edge : -edge) + (int64_t)pick(1 << 12) - (1 << 11));
        s->dlin[k] = (fp_reg)(int64_t)(pick(1 << 8) - (1 << 7));
        return;
    }
    s->lin[k] = fix(v, FP_LFRAC);
    s->dlin[k] = fix(dv, FP_LFRAC);
}

static void make_lights(fp_lightset *ls, fp_material *m)
{
    int i, c;
    memset(ls, 0, sizeof *ls);
    ls->n = 1 + pick(3);
    for (c = 0; c < 4; c++) {
        ls->global_ambient[c] = (float)unif(0, 0.3);
        m->ambient[c] = (float)unif(0, 1);
        m->diffuse[c] = (float)unif(0, 1);
        m->specular[c] = (float)unif(0, 1);
        m->emission[c] = (float)unif(0, 0.2);
    }
    m->shininess = pick(4) == 0 ? 0.0f : (float)unif(1, 128);
    for (i = 0; i < ls->n; i++) {
        fp_light_eye *l = &ls->l[i];
        double d[3] = { unif(-1, 1), unif(-1, 1), unif(0.1, 1) }, len;
        len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        l->positional = pick(2);
        for (c = 0; c < 3; c++)
            l->pos[c] = l->positional ? (float)unif(-5, 5) : (float)(d[c] / len);
        d[2] += 1.0;
        len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (c = 0; c < 3; c++) l->halfway[c] = (float)(d[c] / len);
        for (c = 0; c < 4; c++) {
            l->ambient[c] = (float)unif(0, 0.3);
            l->diffuse[c] = (float)unif(0, 1);
            l->specular[c] = (float)unif(0, 1);
        }
        l->attenuated = l->positional && pick(2);
        l->k0 = 1.0f; l->k1 = (float)unif(0, 0.2); l->k2 = (float)unif(0, 0.05);
    }
}

static void run_case(int kind, int persp, int dm, int lights, fp_enum level, int iter)
{
    static uint8_t col0[BW * BH * 4], colA[BW * BH * 4], colB[BW * BH * 4];
    static uint32_t z0[BW * BH], zA[BW * BH], zB[BW * BH];
    static float powtab[FP_POW_TABLE_SIZE + 1];
    static fp_tri t;
    fp_lightset ls;
    fp_span s, sa, sb;
    fp_fb fb;
    const fp_span_entry *e = fp_choose_span(kind, persp, dm, lights, 1);
    const fp_span_entry *v = fp_simd_span(e, (int)level);
    fp_triangle_stats sta, stb;
    int i, k, maxn;

    FPT_CHECK(v != e, "%s: no SIMD twin at level 0x%X", e->name, level);
    if (v == e) return;
    memset(&t, 0, sizeof t);
    memset(&s, 0, sizeof s);
    for (i = 0; i < BW * BH * 4; i++) col0[i] = (uint8_t)rnd();
    for (i = 0; i < BW * BH; i++) z0[i] = (uint32_t)rnd();
    t.zlo = (uint32_t)rnd() >> pick(8);
    t.zhi = t.zlo + (uint32_t)((uint64_t)(0xffffffffu - t.zlo) * (rnd() & 0xffff) >> 16);
    t.sh.kind = kind;
    t.sh.persp = persp;
    t.sh.dm = dm;
    t.sh.lin_c = t.sh.lin_n = t.sh.lin_p = t.sh.lin_q = -1;

    s.y = pick(BH);
    s.dir = pick(2) ? 1 : -1;
    maxn = 1 + pick(70);
    s.x = s.dir > 0 ? pick(BW) : pick(BW);
    maxn = s.dir > 0 ? (BW - s.x < maxn ? BW - s.x : maxn) : (s.x + 1 < maxn ? s.x + 1 : maxn);
    s.n = 1 + pick(maxn);
    /* depth: in range, around 0, or wild */
    k = pick(8);
    if (k == 0) { s.z = rnd(); s.dz = rnd() >> pick(64); }
    else if (k == 1) { s.z = (fp_reg)(int64_t)(pick(1 << 20) - (1 << 19)); s.dz = (fp_reg)(int64_t)(pick(1 << 16) - (1 << 15)); }
    else if (k == 2) { s.z = ((fp_reg)1 << 48) - (fp_reg)pick(1 << 22); s.dz = (fp_reg)pick(1 << 18); }
    else {
        s.z = fix(unif(0, 4294967295.0), FP_ZFRAC);
        s.dz = fix(unif(-1e6, 1e6), FP_ZFRAC);
    }

    if (kind == FP_SK_FLAT) {
        for (k = 0; k < 4; k++) t.sh.flat_rgba[k] = (uint8_t)rnd();
    } else if (kind == FP_SK_LINEAR) {
        double q = persp ? (pick(16) == 0 ? unif(-0.1, 0.01) : unif(0.05, 1)) : 1.0;
        t.sh.lin_c = 0;
        for (k = 0; k < 4; k++) lin(&s, k, unif(-0.3, 1.3) * q, unif(-0.05, 0.05));
        if (persp) { t.sh.lin_q = 4; lin(&s, 4, q, unif(-0.01, 0.01)); }
        t.nlin = persp ? 5 : 4;
    } else if (kind == FP_SK_PHONG) {
        double q = persp ? unif(0.05, 1) : 1.0;
        make_lights(&ls, &t.sh.mat);
        t.sh.ls = &ls;
        t.sh.lin_n = 0;
        for (k = 0; k < 3; k++)
            if (pick(16) == 0) { s.lin[k] = 0; s.dlin[k] = 0; }
            else { s.lin[k] = fix(unif(-1, 1), 32); s.dlin[k] = fix(unif(-0.05, 0.05), 32); }
        t.sh.lin_p = 3;
        for (k = 0; k < 3; k++) lin(&s, 3 + k, unif(-3, 3) * q, unif(-0.05, 0.05));
        if (persp) { t.sh.lin_q = 6; lin(&s, 6, q, unif(-0.01, 0.01)); }
        t.nlin = persp ? 7 : 6;
    } else {
        t.nquad = lights ? 3 + 2 * (1 + pick(3)) : 3;
        for (k = 0; k < t.nquad; k++) {
            if (pick(16) == 0) { s.qf[k] = rnd(); s.qd[k] = rnd() >> 20; s.qdd[k] = rnd() >> 30; continue; }
            s.qf[k] = fix(unif(-0.3, 1.3), FP_QFRAC);
            s.qd[k] = fix(unif(-0.03, 0.03), FP_QFRAC);
            s.qdd[k] = fix(unif(-3e-4, 3e-4), FP_QFRAC);
        }
        t.sh.nl = lights ? (t.nquad - 3) / 2 : 0;
        for (k = 0; k < t.sh.nl; k++) {
            fp_fast_light *l = &t.sh.fl[k];
            int c;
            l->qd = pick(5) == 0 ? -1 : 3 + 2 * k;
            l->qs = pick(5) == 0 ? -1 : 4 + 2 * k;
            for (c = 0; c < 3; c++) { l->dcol[c] = (float)unif(0, 1); l->scol[c] = (float)unif(0, 1); }
        }
        fp_build_pow_table(powtab, (float)unif(0, 100));
        t.sh.powtab = powtab;
        t.sh.spec_quadratic = pick(2);
        t.sh.alpha = (float)unif(0, 1);
    }

    /* fp_tri.wide as set-up would set it: a register kind that leaves
     * +-2^50 at a pixel of the span is wide; one that stays inside is
     * marked wide at random, so that both conversions meet every kind of
     * value they are allowed to */
    {
        int j, wl = 0, wq = 0;
        const int64_t lim = (int64_t)1 << 50;
        for (k = 0; k < t.nlin; k++)
            for (j = 0; j < s.n; j++) {
                int64_t r = (int64_t)(s.lin[k] + (fp_reg)j * s.dlin[k]);
                if (r >= lim || r <= -lim) wl = 1;
            }
        for (k = 0; k < t.nquad; k++) {
            fp_reg f = s.qf[k], d = s.qd[k];
            for (j = 0; j < s.n; j++) {
                if ((int64_t)f >= lim || (int64_t)f <= -lim) wq = 1;
                fp_quad_span_step(&f, &d, s.qdd[k]);
            }
        }
        t.wide = (wl || pick(2) ? FP_WIDE_LIN : 0) | (wq || pick(2) ? FP_WIDE_QUAD : 0);
    }

    memset(&fb, 0, sizeof fb);
    fb.stride = BW * 4;
    fb.dstride = BW;
    fb.depth_func = FP_LESS;
    fb.depth_mask = 1;

    memcpy(colA, col0, sizeof col0); memcpy(zA, z0, sizeof z0);
    memcpy(colB, col0, sizeof col0); memcpy(zB, z0, sizeof z0);
    sa = s; sb = s;
    fb.color = colA; fb.depth = zA;
    e->fn(&fb, &t, &sa);
    sta = t.st;
    memset(&t.st, 0, sizeof t.st);
    fb.color = colB; fb.depth = zB;
    v->fn(&fb, &t, &sb);
    stb = t.st;
    FPT_CHECK(memcmp(colA, colB, sizeof colA) == 0 && memcmp(zA, zB, sizeof zA) == 0 &&
              sta.written == stb.written && sta.depth_rejected == stb.depth_rejected,
              "case %d: %s vs %s (n %d dir %d x %d): bytes or counts differ "
              "(written %u/%u, rejected %u/%u)", iter, e->name, v->name, s.n, s.dir, s.x,
              sta.written, stb.written, sta.depth_rejected, stb.depth_rejected);
}

int main(void)
{
    static const struct { int kind, persp, dm, lights; } keys[] = {
        { FP_SK_FLAT, 0, FP_DM_LESS, 0 }, { FP_SK_FLAT, 0, FP_DM_OFF, 0 },
        { FP_SK_LINEAR, 0, FP_DM_LESS, 0 }, { FP_SK_LINEAR, 1, FP_DM_LESS, 0 },
        { FP_SK_LINEAR, 0, FP_DM_OFF, 0 }, { FP_SK_LINEAR, 1, FP_DM_OFF, 0 },
        { FP_SK_PHONG, 0, FP_DM_LESS, 0 }, { FP_SK_PHONG, 1, FP_DM_LESS, 0 },
        { FP_SK_FASTPHONG, 0, FP_DM_LESS, 0 }, { FP_SK_FASTPHONG, 0, FP_DM_LESS, 1 },
    };
    fp_enum levels[2];
    int nl = 0, l, k, i, cases = 0;
    int best = fp_simd_best();
    if (best >= FP_SIMD_SSE2) levels[nl++] = FP_SIMD_SSE2;
    if (best >= FP_SIMD_AVX2) levels[nl++] = FP_SIMD_AVX2;
    if (!nl) {
        fprintf(stderr, "test_simd_spans: no SIMD level on this CPU or build: nothing to compare\n");
        return fpt_finish("simd_spans");
    }
    for (l = 0; l < nl; l++)
        for (k = 0; k < (int)(sizeof keys / sizeof keys[0]); k++)
            for (i = 0; i < 3000; i++, cases++)
                run_case(keys[k].kind, keys[k].persp, keys[k].dm, keys[k].lights, levels[l], i);
    fprintf(stderr, "test_simd_spans: %d random spans, %d SIMD level(s)\n", cases, nl);
    return fpt_finish("simd_spans");
}
