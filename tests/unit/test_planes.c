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
 * returns those of the registers.
 */
#include "context.h"
#include "setup.h"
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

int main(void)
{
    long n = fpt_scaled(200000L, 2000L), i, planes = 0, bad = 0, badrange = 0;
    for (i = 0; i < n; i++) {
        fp_tri t;
        int32_t vx[3], vy[3];
        int k, np = 1 + pick(FP_MAX_LIN), frac = pick(4) ? FP_LFRAC : FP_ZFRAC, kind;
        double a0[FP_MAX_LIN], a1[FP_MAX_LIN], a2[FP_MAX_LIN];
        fp_linreg bulk[FP_MAX_LIN];
        uint64_t range, expect;
        int32_t cx = 256 * (int32_t)pick(2048), cy = 256 * (int32_t)pick(2048);
        int32_t span = pick(4) == 0 ? 200 : pick(3) == 0 ? 256 * 8 : pick(2) ? 256 * 200 : 256 * 2000;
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
        if (!fp_setup_edges(&t, vx, vy, pick(3) ? 0 : cx / 256, 0, 1 << 20, 1 << 20)) continue;
        kind = pick(10) < 6 ? 0 : pick(6);
        for (k = 0; k < np; k++) {
            int kk = pick(8) == 0 ? pick(6) : kind;
            double b = value(0, 0);
            a0[k] = kk == 1 || kk == 2 ? b : value(kk, b);
            a1[k] = value(kk, a0[k]);
            a2[k] = value(kk, a0[k]);
        }
        range = fp_setup_planes(&t, np, a0, a1, a2, frac, bulk);
        expect = 0;
        for (k = 0; k < np; k++) {
            fp_linreg r = fp_setup_plane(&t, a0[k], a1[k], a2[k], frac);
            const uint64_t h = (uint64_t)1 << 35;
            expect |= (r.v + h) | (r.dx + h) | (r.dy + h);
            planes++;
            if (r.v != bulk[k].v || r.dx != bulk[k].dx || r.dy != bulk[k].dy) {
                if (bad++ < 5)
                    FPT_CHECK(0, "triangle %ld plane %d of %d (frac %d, values %.17g %.17g %.17g): "
                              "bulk v %llx dx %llx dy %llx, one plane v %llx dx %llx dy %llx",
                              i, k, np, frac, a0[k], a1[k], a2[k],
                              (unsigned long long)bulk[k].v, (unsigned long long)bulk[k].dx,
                              (unsigned long long)bulk[k].dy, (unsigned long long)r.v,
                              (unsigned long long)r.dx, (unsigned long long)r.dy);
            }
        }
        if (range != expect && badrange++ < 5)
            FPT_CHECK(0, "triangle %ld (%d planes): range bits %llx, expected %llx", i, np,
                      (unsigned long long)range, (unsigned long long)expect);
    }
    FPT_CHECK(badrange == 0, "%ld triangles' range bits differ", badrange);
    FPT_CHECK(bad == 0, "%ld of %ld planes differ", bad, planes);
    FPT_CHECK(planes > n, "only %ld planes compared", planes);
    fprintf(stderr, "test_planes: %ld planes compared\n", planes);
    return fpt_finish("planes");
}
