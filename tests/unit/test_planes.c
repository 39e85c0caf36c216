/*
 * test_planes.c - set-up's planes in bulk (fp_setup_planes, two at a time
 * in SSE2 doubles on x86-64) must be fp_setup_plane's bit for bit.
 *
 * 200,000 random triangles (FASTPHONG_TEST_SCALE scales them): small ones
 * inside a pixel, mesh-sized, slivers, large, on a clamped box; each with
 * 1 to FP_MAX_LIN planes whose vertex values are ordinary attributes, tiny,
 * huge (increments and values beyond 2^51 and beyond fp_fix's 2^62 clamp,
 * where the bulk path must hand the pair to the scalar code), equal (a
 * constant plane), or NaN and infinite; with FP_LFRAC and FP_ZFRAC.  Every
 * register (value, dX_x, dX_y) must be equal, and the range bits it
 * returns those of the registers; the same for its AVX2 twin
 * (setup_simd.h) when the CPU has AVX2.  And set-up's depth and q planes
 * (fp_setup_triangle_ccw: one SSE2 pair, a scale per lane) must be
 * fp_setup_plane's.
 */
#include "context.h"
#include "setup.h"
#include "simd.h"
#include "fptest.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint64_t rng = 0x2545f4914f6cdd1dull;
static uint64_t rnd(void)
{
    rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17;
    return rng;
}
static double unif(double a, double b) { return a + (b - a) * (double)(rnd() >> 11) / 9007199254740992.0; }
static int pick(int n) { return (int)(rnd() % (uint64_t)n); }

static double value(int kind, double base)
{
    switch (kind) {
    case 0: return unif(-2, 2);                         /* an attribute */
    case 1: return base;                                /* constant plane */
    case 2: return base + unif(-1e-9, 1e-9);            /* nearly constant */
    case 3: return unif(-1, 1) * ldexp(1.0, pick(80));  /* up to 2^80: past 2^51 and 2^62 */
    case 4: return pick(2) ? NAN : (pick(2) ? INFINITY : -INFINITY);
    default: return unif(0, 4294967295.0);              /* a depth */
    }
}

/* The bulk functions under test: fp_setup_planes, and its AVX2 twin when
 * the build and the CPU have it. */
static int bulk_fns(fp_planes_fn fn[2], const char *name[2])
{
    int n = 0;
    fn[n] = fp_setup_planes; name[n++] = "fp_setup_planes";
#ifdef FP_HAVE_SIMD
    if (fp_planes_avx2 && fp_simd_best() == FP_SIMD_AVX2) {
        fn[n] = fp_planes_avx2; name[n++] = "avx2";
    }
#endif
    return n;
}

static int same(const fp_linreg *a, const fp_linreg *b)
{
    return a->v == b->v && a->dx == b->dx && a->dy == b->dy;
}

int main(void)
{
    long n = fpt_scaled(200000L, 2000L), i, planes = 0, bad = 0, badrange = 0, zq = 0, badzq = 0;
    fp_planes_fn fn[2];
    const char *name[2];
    const int nfn = bulk_fns(fn, name);
    fp_context *ctx = fp_context_create(NULL, 16, 16, 0, NULL);
    FPT_CHECK(ctx != NULL, "no context");
    if (!ctx) return fpt_finish("planes");
    for (i = 0; i < n; i++) {
        fp_tri t;
        int32_t vx[3], vy[3];
        int f, k, np = 1 + pick(FP_MAX_LIN), frac = pick(4) ? FP_LFRAC : FP_ZFRAC, kind;
        double a0[FP_MAX_LIN], a1[FP_MAX_LIN], a2[FP_MAX_LIN];
        fp_linreg one[FP_MAX_LIN];
        uint64_t expect = 0;
        int32_t cx = 256 * (int32_t)pick(2048), cy = 256 * (int32_t)pick(2048);
        int32_t span = pick(4) == 0 ? 200 : pick(3) == 0 ? 256 * 8 : pick(2) ? 256 * 200 : 256 * 2000;
        int clip[4];
        for (k = 0; k < 3; k++) {
            vx[k] = cx + (int32_t)pick(span) - span / 2;
            vy[k] = cy + (int32_t)pick(span) - span / 2;
        }
        if (pick(8) == 0) vy[2] = vy[1] + (int32_t)pick(3) - 1;   /* a sliver */
        {   /* counter-clockwise, non-degenerate */
            int64_t a2x = (int64_t)(vx[1] - vx[0]) * (vy[2] - vy[0]) -
                          (int64_t)(vx[2] - vx[0]) * (vy[1] - vy[0]);
            if (a2x == 0) continue;
            if (a2x < 0) { int32_t s = vx[1]; vx[1] = vx[2]; vx[2] = s; s = vy[1]; vy[1] = vy[2]; vy[2] = s; }
        }
        clip[0] = pick(3) ? 0 : cx / 256; clip[1] = 0; clip[2] = clip[3] = 1 << 20;
        if (!fp_setup_edges(&t, vx, vy, clip[0], clip[1], clip[2], clip[3])) continue;
        kind = pick(10) < 6 ? 0 : pick(6);
        for (k = 0; k < np; k++) {
            int kk = pick(8) == 0 ? pick(6) : kind;
            double b = value(0, 0);
            a0[k] = kk == 1 || kk == 2 ? b : value(kk, b);
            a1[k] = value(kk, a0[k]);
            a2[k] = value(kk, a0[k]);
        }
        for (k = 0; k < np; k++) {
            one[k] = fp_setup_plane(&t, a0[k], a1[k], a2[k], frac);
            expect |= fp_setup_range_bits(&one[k]);
        }
        for (f = 0; f < nfn; f++) {
            fp_linreg bulk[FP_MAX_LIN];
            const uint64_t range = fn[f](&t, np, a0, a1, a2, frac, bulk);
            for (k = 0; k < np; k++) {
                planes++;
                if (!same(&one[k], &bulk[k]) && bad++ < 5)
                    FPT_CHECK(0, "%s: triangle %ld plane %d of %d (frac %d, values %.17g %.17g "
                              "%.17g): bulk v %llx dx %llx dy %llx, one plane v %llx dx %llx dy %llx",
                              name[f], i, k, np, frac, a0[k], a1[k], a2[k],
                              (unsigned long long)bulk[k].v, (unsigned long long)bulk[k].dx,
                              (unsigned long long)bulk[k].dy, (unsigned long long)one[k].v,
                              (unsigned long long)one[k].dx, (unsigned long long)one[k].dy);
            }
            if (range != expect && badrange++ < 5)
                FPT_CHECK(0, "%s: triangle %ld (%d planes): range bits %llx, expected %llx",
                          name[f], i, np, (unsigned long long)range, (unsigned long long)expect);
        }
        {
            /* set-up's depth and q planes (one SSE2 pair with a scale per
             * lane) against fp_setup_plane's: depths in [0, 1], 1/w
             * positive, equal (affine) or not, now and then huge */
            fp_wvert wv[3];
            const fp_wvert *w[3];
            fp_linreg z, q;
            double zs[3], qs[3], qmax;
            int same_w = pick(3) == 0;
            for (k = 0; k < 3; k++) {
                wv[k].x = vx[k]; wv[k].y = vy[k]; wv[k].v = NULL;
                wv[k].z = pick(4) == 0 ? (double)pick(2) : unif(0, 1);
                wv[k].invw = same_w ? 0.5 : pick(16) == 0 ? ldexp(unif(0.5, 1), pick(60) - 30)
                                                          : unif(0.01, 2);
                w[k] = &wv[k];
            }
            if (fp_setup_triangle_ccw(ctx, &t, w, clip) != FP_SETUP_DRAW) continue;
            qmax = wv[0].invw;
            if (wv[1].invw > qmax) qmax = wv[1].invw;
            if (wv[2].invw > qmax) qmax = wv[2].invw;
            for (k = 0; k < 3; k++) {
                zs[k] = wv[k].z * 4294967295.0;
                qs[k] = same_w ? 1.0 : wv[k].invw / qmax;
            }
            z = fp_setup_plane(&t, zs[0], zs[1], zs[2], FP_ZFRAC);
            q = fp_setup_plane(&t, qs[0], qs[1], qs[2], FP_LFRAC);
            zq++;
            if ((!same(&z, &t.z) || !same(&q, &t.q) || t.persp != !same_w ||
                 t.qv[0] != qs[0] || t.qv[1] != qs[1] || t.qv[2] != qs[2]) && badzq++ < 5)
                FPT_CHECK(0, "triangle %ld: set-up's z (%llx %llx %llx) or q (%llx %llx %llx) "
                          "differs from fp_setup_plane's", i,
                          (unsigned long long)t.z.v, (unsigned long long)t.z.dx,
                          (unsigned long long)t.z.dy, (unsigned long long)t.q.v,
                          (unsigned long long)t.q.dx, (unsigned long long)t.q.dy);
        }
    }
    fp_context_destroy(ctx);
    FPT_CHECK(badrange == 0, "%ld triangles' range bits differ", badrange);
    FPT_CHECK(bad == 0, "%ld of %ld planes differ", bad, planes);
    FPT_CHECK(badzq == 0, "%ld of %ld triangles' z and q planes differ", badzq, zq);
    FPT_CHECK(planes > n, "only %ld planes compared", planes);
    FPT_CHECK(zq > n / 2, "only %ld z and q planes compared", zq);
    fprintf(stderr, "test_planes: %ld planes compared (%d bulk functions), %ld z and q planes\n",
            planes, nfn, zq);
    return fpt_finish("planes");
}
