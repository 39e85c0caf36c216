/*
 * test_span_runs.c - white-box: the batch form of the linear span
 * functions (fp_span_entry.runs, tri.h's fp_runs_fn) against the span
 * function itself, run by run, as the traversal would hand it the runs.
 *
 * Each case is a triangle's register block with random planes (depth,
 * four colour channels, q when perspective; sometimes values that leave
 * +-2^50 somewhere, then with fp_tri.wide as set-up sets it, and wide
 * marked at random otherwise), a random local origin and 1 to 40 runs on
 * distinct rows (in random order, or row after row up or down as the
 * traversal hands them) of 1 to 72 pixels, most under 21 (the short
 * pixel-at-a-time path and the vector path), depth partly passing, with
 * and without the write counter.
 * The reference builds each run's fp_span as the traversal's emit_span
 * does (registers at the first pixel by fp_lin_at, increments dX_x, +x)
 * and calls the span function; the batch call gets the runs at once.  For
 * the four linear keys (affine and perspective, depth LESS and off) at
 * every SIMD level the CPU supports, the test asserts identical colour,
 * depth and counter bytes and identical written / depth-rejected counts,
 * and that the scalar table has no batch form (the traversal then hands
 * rows one by one).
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

#define BW 72
#define BH 48

/* fptest.h's generator under this file's short names */
static fpt_rng rng = { 0x2545f4914f6cdd1dull };
static uint64_t rnd(void) { return fpt_next(&rng); }
static double unif(double a, double b) { return a + (b - a) * fpt_uniform(&rng); }
static int pick(int n) { return (int)(fpt_next(&rng) % (uint64_t)n); }
static fp_reg fix(double v, int frac) { return (fp_reg)(int64_t)(v * ldexp(1.0, frac)); }

/* A plane of frac fractional bits: value v at the origin, gradients. */
static void plane(fp_linreg *r, double v, double gx, double gy, int frac)
{
    r->v = fix(v, frac);
    r->dx = fix(gx, frac);
    r->dy = fix(gy, frac);
}

static int run_case(int persp, int dm, fp_enum level, int iter)
{
    static uint8_t col0[BW * BH * 4], colA[BW * BH * 4], colB[BW * BH * 4];
    static uint32_t z0[BW * BH], zA[BW * BH], zB[BW * BH];
    static uint32_t c0[BW * BH], cA[BW * BH], cB[BW * BH];
    static fp_tri t;
    fp_run runs[40];
    int rows[BH];
    fp_fb fb;
    const fp_span_entry *e = fp_choose_span(FP_SK_LINEAR, persp, dm, 0, 1);
    const fp_span_entry *v = fp_simd_span(e, (int)level);
    fp_triangle_stats sta, stb;
    int i, k, nr, counter = pick(4) == 0, wild = pick(8) == 0;

    FPT_CHECK(e->runs == NULL, "%s: the scalar span has a batch form", e->name);
    FPT_CHECK(v != e && v->runs != NULL, "%s: no SIMD batch form at level 0x%X", e->name, level);
    if (v == e || !v->runs) return 0;
    memset(&t, 0, sizeof t);
    for (i = 0; i < BW * BH * 4; i++) col0[i] = (uint8_t)rnd();
    for (i = 0; i < BW * BH; i++) { z0[i] = (uint32_t)rnd(); c0[i] = (uint32_t)pick(3); }
    t.zlo = (uint32_t)rnd() >> pick(8);
    t.zhi = t.zlo + (uint32_t)((uint64_t)(0xffffffffu - t.zlo) * (rnd() & 0xffff) >> 16);
    t.sh.kind = FP_SK_LINEAR;
    t.sh.persp = persp;
    t.sh.dm = dm;
    t.sh.lin_c = t.sh.lin_n = t.sh.lin_p = t.sh.lin_q = -1;
    t.ox = pick(8);
    t.oy = pick(8);

    /* depth: a plane over the buffer, sometimes negative or past 2^48 */
    k = pick(6);
    if (k == 0) { t.z.v = rnd(); t.z.dx = rnd() >> pick(64); t.z.dy = rnd() >> pick(64); }
    else if (k == 1) plane(&t.z, unif(-2e5, 2e5), unif(-3e4, 3e4), unif(-3e4, 3e4), 0);
    else plane(&t.z, unif(0, 4294967295.0), unif(-4e7, 4e7), unif(-4e7, 4e7), FP_ZFRAC);
    /* colours (times q when perspective) and q */
    {
        double q = persp ? unif(0.05, 1) : 1.0;
        t.sh.lin_c = 0;
        for (k = 0; k < 4; k++)
            plane(&t.lin[k], unif(-0.3, 1.3) * q, unif(-0.05, 0.05), unif(-0.05, 0.05), FP_LFRAC);
        if (persp) { t.sh.lin_q = 4; plane(&t.lin[4], q, unif(-0.01, 0.01), unif(-0.01, 0.01), FP_LFRAC); }
        t.nlin = persp ? 5 : 4;
        if (wild) {   /* a register that leaves +-2^50: wide, as set-up would mark it */
            k = pick(t.nlin);
            t.lin[k].v = rnd();
            t.lin[k].dx = rnd() >> pick(40);
            t.lin[k].dy = rnd() >> pick(40);
        }
    }
    t.wide = wild || pick(4) == 0 ? FP_WIDE_LIN : 0;

    /* runs on distinct rows below and right of the origin */
    for (i = 0; i < BH; i++) rows[i] = i;
    switch (pick(3)) {   /* in random order, or row after row (the traversal's order) */
    case 0:
        for (i = BH - 1; i > 0; i--) {
            int j = pick(i + 1), r = rows[i];
            rows[i] = rows[j]; rows[j] = r;
        }
        break;
    case 1:
        for (i = 0; i < BH; i++) rows[i] = BH - 1 - i;
        break;
    default:
        break;
    }
    nr = 1 + pick(40);
    for (i = k = 0; i < BH && k < nr; i++) {
        int n = 1 + (pick(8) == 0 ? pick(BW) : pick(4) == 0 ? pick(20) : pick(4));
        if (rows[i] < t.oy || n > BW - t.ox) continue;
        runs[k].y = rows[i];
        runs[k].n = n;
        runs[k].x = t.ox + pick(BW - t.ox - n + 1);
        k++;
    }
    nr = k;

    memset(&fb, 0, sizeof fb);
    fb.stride = BW * 4;
    fb.dstride = BW;
    fb.depth_func = FP_LESS;
    fb.depth_mask = 1;

    memcpy(colA, col0, sizeof col0); memcpy(zA, z0, sizeof z0); memcpy(cA, c0, sizeof c0);
    memcpy(colB, col0, sizeof col0); memcpy(zB, z0, sizeof z0); memcpy(cB, c0, sizeof c0);
    /* the runs one span each, as emit_span hands them */
    fb.color = colA; fb.depth = zA; fb.counter = counter ? cA : NULL;
    for (i = 0; i < nr; i++) {
        fp_span s;
        const int64_t u = runs[i].x - t.ox, w = runs[i].y - t.oy;
        memset(&s, 0, sizeof s);
        s.x = runs[i].x; s.y = runs[i].y; s.n = runs[i].n; s.dir = 1;
        s.z = fp_lin_at(&t.z, u, w);
        s.dz = t.z.dx;
        for (k = 0; k < t.nlin; k++) { s.lin[k] = fp_lin_at(&t.lin[k], u, w); s.dlin[k] = t.lin[k].dx; }
        v->fn(&fb, &t, &s);
    }
    sta = t.st;
    memset(&t.st, 0, sizeof t.st);
    /* the batch */
    fb.color = colB; fb.depth = zB; fb.counter = counter ? cB : NULL;
    v->runs(&fb, &t, runs, nr);
    stb = t.st;
    FPT_CHECK(memcmp(colA, colB, sizeof colA) == 0 && memcmp(zA, zB, sizeof zA) == 0 &&
              memcmp(cA, cB, sizeof cA) == 0 &&
              sta.written == stb.written && sta.depth_rejected == stb.depth_rejected,
              "case %d: %s at 0x%X (%d runs, wide %u, counter %d): bytes or counts differ "
              "(written %u/%u, rejected %u/%u)", iter, v->name, level, nr, t.wide, counter,
              sta.written, stb.written, sta.depth_rejected, stb.depth_rejected);
    return 1;
}

int main(void)
{
    static const struct { int persp, dm; } keys[] = {
        { 0, FP_DM_LESS }, { 1, FP_DM_LESS }, { 0, FP_DM_OFF }, { 1, FP_DM_OFF },
    };
    fp_enum levels[2];
    int nl = 0, l, k, i, cases = 0;
    int best = fp_simd_best();
    if (best >= FP_SIMD_SSE2) levels[nl++] = FP_SIMD_SSE2;
    if (best >= FP_SIMD_AVX2) levels[nl++] = FP_SIMD_AVX2;
    if (!nl) {
        fprintf(stderr, "test_span_runs: no SIMD level on this CPU or build: nothing to compare\n");
        return fpt_finish("span_runs");
    }
    for (l = 0; l < nl; l++)
        for (k = 0; k < (int)(sizeof keys / sizeof keys[0]); k++)
            for (i = 0; i < 2000; i++)
                cases += run_case(keys[k].persp, keys[k].dm, levels[l], i);
    fprintf(stderr, "test_span_runs: %d random batches, %d SIMD level(s)\n", cases, nl);
    return fpt_finish("span_runs");
}
