/*
 * test_taylor.c - fp_bw_taylor (funit.c): Bishop & Weimer's second-order
 * Taylor coefficients of f(du,dv) = (L.N)/|N|, N = A du + B dv + C, about
 * (0,0), against
 *   1. numerical derivatives of f (central differences in long double with
 *      Richardson extrapolation): T0 = f, T1 = f_u, T2 = f_v, T3 = f_uv,
 *      T4 = f_uu / 2, T5 = f_vv / 2;
 *   2. the order of the approximation: max |f - Q| over the square
 *      |du|,|dv| <= r falls like r^3 (halving r divides it by ~8).  A wrong
 *      second-order coefficient would leave an O(r^2) error (ratio ~4), a
 *      wrong first-order one O(r) (ratio ~2).
 * Also: C = 0 is refused.
 */
#include "geometry.h"   /* struct fp_vertex, before funit.h */
#include "funit.h"
#include "fptest.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef long double ld;

static double g_A[3], g_B[3], g_C[3];
static float g_L[3];

static ld f_at(ld u, ld v)
{
    ld n[3], dot = 0, len2 = 0;
    int k;
    for (k = 0; k < 3; k++) {
        n[k] = (ld)g_A[k] * u + (ld)g_B[k] * v + (ld)g_C[k];
        dot += (ld)g_L[k] * n[k];
        len2 += n[k] * n[k];
    }
    return dot / sqrtl(len2);
}

/* Derivatives by central differences with step h, then one Richardson step
 * (h, h/2): error O(h^4). */
static void fd(ld h, ld d[6])
{
    ld a[6], b[6];
    int pass;
    for (pass = 0; pass < 2; pass++) {
        ld s = pass ? h / 2 : h;
        ld *o = pass ? b : a;
        ld f0 = f_at(0, 0);
        ld fpu = f_at(s, 0), fmu = f_at(-s, 0), fpv = f_at(0, s), fmv = f_at(0, -s);
        o[0] = f0;
        o[1] = (fpu - fmu) / (2 * s);
        o[2] = (fpv - fmv) / (2 * s);
        o[3] = (f_at(s, s) - f_at(s, -s) - f_at(-s, s) + f_at(-s, -s)) / (4 * s * s);
        o[4] = (fpu - 2 * f0 + fmu) / (s * s) / 2;
        o[5] = (fpv - 2 * f0 + fmv) / (s * s) / 2;
    }
    d[0] = a[0];
    for (pass = 1; pass < 6; pass++) d[pass] = (4 * b[pass] - a[pass]) / 3;
}

static double urange(fpt_rng *r, double lo, double hi)
{
    return lo + (hi - lo) * fpt_uniform(r);
}

static void rand_vec(fpt_rng *r, double s, double v[3])
{
    int k;
    for (k = 0; k < 3; k++) v[k] = s * urange(r, -1, 1);
}

/* max |f - Q| over a (2m+1)^2 grid of the square of half-width rad */
static double max_err(const double T[6], double rad)
{
    const int m = 12;
    int i, j;
    double e = 0;
    for (i = -m; i <= m; i++)
        for (j = -m; j <= m; j++) {
            ld u = rad * i / (ld)m, v = rad * j / (ld)m;
            ld q = T[0] + T[1] * u + T[2] * v + T[3] * u * v + T[4] * u * u + T[5] * v * v;
            double d = (double)fabsl(f_at(u, v) - q);
            if (d > e) e = d;
        }
    return e;
}

int main(void)
{
    fpt_rng rng = { 0x7a11a5eedULL };
    const int ncfg = 2000;
    int c, k, deriv_bad = 0, order_bad = 0, order_n = 0;
    double worst_rel[6] = { 0, 0, 0, 0, 0, 0 };
    double ratio_min = 1e30, ratio_max = 0, ratio_sum = 0;

    for (c = 0; c < ncfg; c++) {
        double T[6], scale, rate, nC;
        ld d[6];
        /* C: the normal at the expansion point, of any length; A, B its
         * change per pixel, from 1e-4 to 0.5 of |C| */
        rand_vec(&rng, pow(10.0, urange(&rng, -2, 2)), g_C);
        nC = sqrt(g_C[0] * g_C[0] + g_C[1] * g_C[1] + g_C[2] * g_C[2]);
        if (nC < 1e-6) { c--; continue; }
        rate = nC * pow(10.0, urange(&rng, -4, -0.3));
        rand_vec(&rng, rate, g_A);
        rand_vec(&rng, rate, g_B);
        {
            double l[3];
            rand_vec(&rng, 1.0, l);
            if (c % 3 == 0) {   /* unit light vector, as the library uses */
                double n = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
                for (k = 0; k < 3; k++) l[k] /= n;
            }
            for (k = 0; k < 3; k++) g_L[k] = (float)l[k];
        }
        if (!fp_bw_taylor(g_A, g_B, g_C, g_L, T)) {
            FPT_CHECK(0, "config %d: fp_bw_taylor refused |C| = %g", c, nC);
            continue;
        }
        /* distance over which N turns noticeably: |C| / rate */
        scale = nC / (rate * sqrt(3.0));
        fd((ld)(scale * 1e-3), d);
        {
            double lmag = sqrt((double)g_L[0] * g_L[0] + (double)g_L[1] * g_L[1] +
                               (double)g_L[2] * g_L[2]);
            for (k = 0; k < 6; k++) {
                int order = k == 0 ? 0 : (k < 3 ? 1 : 2);
                /* coefficients in units of the natural scale */
                double ref = (double)d[k] * pow(scale, order) / lmag;
                double got = T[k] * pow(scale, order) / lmag;
                double e = fabs(got - ref);
                if (e > worst_rel[k]) worst_rel[k] = e;
                if (e > 1e-7) {
                    if (deriv_bad < 10)
                        fprintf(stderr, "config %d: T%d = %.12g, numerical %.12g "
                                "(scaled difference %.3g)\n", c, k, T[k], (double)d[k], e);
                    deriv_bad++;
                }
            }
        }
        /* order of the remainder: radius from 0.01 to 0.005 of the scale */
        if (c % 4 == 0) {
            double r0 = 0.01 * scale, e0 = max_err(T, r0), e1 = max_err(T, r0 / 2);
            double f0 = fabs((double)f_at(0, 0));
            if (e0 > 1e-12 * (1.0 + f0)) {   /* measurable, not rounding noise */
                double ratio = e0 / e1;
                order_n++;
                ratio_sum += ratio;
                if (ratio < ratio_min) ratio_min = ratio;
                if (ratio > ratio_max) ratio_max = ratio;
                if (ratio < 7.0 || ratio > 9.2) {
                    if (order_bad < 10)
                        fprintf(stderr, "config %d: error %.3g at r=%.3g, %.3g at r/2: "
                                "ratio %.3f, not ~8\n", c, e0, r0, e1, ratio);
                    order_bad++;
                }
            }
        }
    }

    /* a concrete B&W case against the printed closed form: N = (u, 0, 1) and
     * L = (1,0,0): f = u / sqrt(1+u^2) = u - u^3/2 + ...: T = (0,1,0,0,0,0) */
    {
        double A[3] = { 1, 0, 0 }, B[3] = { 0, 0, 0 }, C[3] = { 0, 0, 1 }, T[6];
        float L[3] = { 1, 0, 0 };
        FPT_CHECK(fp_bw_taylor(A, B, C, L, T) == 1, "simple case refused");
        FPT_CHECK(fabs(T[0]) < 1e-15 && fabs(T[1] - 1) < 1e-15 && fabs(T[2]) < 1e-15 &&
                  fabs(T[3]) < 1e-15 && fabs(T[4]) < 1e-15 && fabs(T[5]) < 1e-15,
                  "u/sqrt(1+u^2): T = %g %g %g %g %g %g", T[0], T[1], T[2], T[3], T[4], T[5]);
        /* L = (0,0,1): f = 1/sqrt(1+u^2) = 1 - u^2/2: T4 = -1/2 */
        L[0] = 0; L[2] = 1;
        fp_bw_taylor(A, B, C, L, T);
        FPT_CHECK(fabs(T[0] - 1) < 1e-15 && fabs(T[1]) < 1e-15 && fabs(T[4] + 0.5) < 1e-15 &&
                  fabs(T[3]) < 1e-15 && fabs(T[5]) < 1e-15,
                  "1/sqrt(1+u^2): T = %g %g %g %g %g %g", T[0], T[1], T[2], T[3], T[4], T[5]);
        /* N = (u, v, 1), L = (0,0,1): f = 1/sqrt(1+u^2+v^2): T3 = 0, T4 = T5 = -1/2;
         * L = (1,1,0)/.. : f = (u+v)/sqrt(..) : T1 = T2 = 1, rest 0 */
        B[1] = 1;
        fp_bw_taylor(A, B, C, L, T);
        FPT_CHECK(fabs(T[4] + 0.5) < 1e-15 && fabs(T[5] + 0.5) < 1e-15 && fabs(T[3]) < 1e-15,
                  "1/sqrt(1+u^2+v^2): T3..T5 = %g %g %g", T[3], T[4], T[5]);
        /* N = (u+v, 0, 1), L = z: f = 1/sqrt(1+(u+v)^2): T3 = -1, T4 = T5 = -1/2 */
        B[0] = 1; B[1] = 0;
        fp_bw_taylor(A, B, C, L, T);
        FPT_CHECK(fabs(T[3] + 1) < 1e-15 && fabs(T[4] + 0.5) < 1e-15 && fabs(T[5] + 0.5) < 1e-15,
                  "1/sqrt(1+(u+v)^2): T3..T5 = %g %g %g", T[3], T[4], T[5]);
    }
    /* C = 0: no expansion possible */
    {
        double A[3] = { 1, 0, 0 }, B[3] = { 0, 1, 0 }, C[3] = { 0, 0, 0 }, T[6];
        float L[3] = { 0, 0, 1 };
        FPT_CHECK(fp_bw_taylor(A, B, C, L, T) == 0, "C = 0 accepted");
    }

    printf("configurations: %d; max scaled |T - numerical|: T0 %.2g T1 %.2g T2 %.2g "
           "T3 %.2g T4 %.2g T5 %.2g\n", ncfg, worst_rel[0], worst_rel[1], worst_rel[2],
           worst_rel[3], worst_rel[4], worst_rel[5]);
    printf("remainder order: %d configs, err(r)/err(r/2) min %.3f mean %.3f max %.3f "
           "(O(h^3) -> 8)\n", order_n, ratio_min, order_n ? ratio_sum / order_n : 0.0,
           ratio_max);
    FPT_CHECK(deriv_bad == 0, "%d coefficients differ from the numerical derivatives",
              deriv_bad);
    FPT_CHECK(order_n > ncfg / 8, "only %d configurations had a measurable remainder",
              order_n);
    FPT_CHECK(order_bad == 0, "%d configurations whose remainder is not O(h^3)", order_bad);
    return fpt_finish("test_taylor");
}
