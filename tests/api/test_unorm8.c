/*
 * test_unorm8.c - float colour to 8 bits, directly, through the public API.
 *
 * The rule (lib/fbaccess.h, measured against llvmpipe): a channel c in
 * [0, 1] becomes c*255 (the float product) rounded to the nearest integer,
 * ties to even; c <= 0 gives 0, c >= 1 gives 255.  Checked on the two
 * paths that write a float colour without interpolating it: fp_clear with
 * fp_clear_color, and an unlit FP_FLAT triangle coloured with fp_color4f.
 * Cases, all four channels (each channel gets a different value):
 *   - every tie: for k = 0..254 the floats c nearest (k + 0.5)/255 whose
 *     product c*255.0f is exactly k + 0.5 (round to even: k or k+1);
 *   - the neighbours of every tie (one and two float steps either side);
 *   - k/255 for every k, and 4096 random floats in [0, 1];
 *   - 0, 1, tiny and negative values, values above 1.
 * The reference is computed here in double from the float product; it
 * never calls the library's conversion.
 */
#include "fastphong.h"
#include "fptest.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* c*255 as a float product (what the rule rounds) */
static float prod255(float c)
{
    volatile float p = c * 255.0f;
    return p;
}

static int expect_u8(float c)
{
    double p, f;
    if (!(c > 0.0f)) return 0;
    if (c >= 1.0f) return 255;
    p = (double)prod255(c);
    f = floor(p);
    if (p - f > 0.5) return (int)f + 1;
    if (p - f < 0.5) return (int)f;
    return ((long)f % 2 == 0) ? (int)f : (int)f + 1;   /* tie: to even */
}

#define MAXV 20000
static float vals[MAXV];
static int nvals = 0, nties = 0;

static void add(float c)
{
    if (nvals < MAXV) vals[nvals++] = c;
}

int main(void)
{
    fp_context *ctx = fp_context_create(NULL, 8, 8, 0, NULL);
    fpt_rng rng = { 0x0123456789abcdefULL };
    long checked = 0, bad_clear = 0, bad_flat = 0, ties_even_down = 0, ties_up = 0;
    int k, i;

    FPT_CHECK(ctx != NULL, "fp_context_create failed");
    if (!ctx) return fpt_finish("test_unorm8");

    for (k = 0; k <= 254; k++) {
        float c = (float)((k + 0.5) / 255.0), d;
        int found = 0, s;
        /* the floats around (k+0.5)/255 whose product is exactly the tie */
        d = c;
        for (s = 0; s < 8; s++) d = nextafterf(d, 0.0f);
        for (s = 0; s < 17; s++, d = nextafterf(d, 1.0f))
            if (prod255(d) == (float)k + 0.5f) { add(d); found++; nties++; }
        FPT_CHECK(found > 0, "no float c with c*255 == %d.5 near %.9g", k, c);
        for (s = 1; s <= 2; s++) {
            float lo = c, hi = c;
            int m;
            for (m = 0; m < s; m++) { lo = nextafterf(lo, 0.0f); hi = nextafterf(hi, 1.0f); }
            add(lo);
            add(hi);
        }
        if (k % 2 == 0) ties_even_down++; else ties_up++;
    }
    for (k = 0; k <= 255; k++) add((float)k / 255.0f);
    for (i = 0; i < 4096; i++) add((float)fpt_uniform(&rng));
    add(0.0f); add(1.0f); add(1e-30f); add(-0.0f); add(-0.25f); add(-1e-30f);
    add(1.0f + 1e-7f); add(2.0f); add(0.5f / 255.0f); add(nextafterf(1.0f, 0.0f));

    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_ortho(ctx, 0, 8, 0, 8, -1, 1);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_shade_model(ctx, FP_FLAT);
    for (i = 0; i < nvals; i += 4) {
        float c[4];
        int e[4], ch;
        const uint8_t *px;
        for (ch = 0; ch < 4; ch++) {
            c[ch] = vals[(i + ch) % nvals];
            e[ch] = expect_u8(c[ch]);
        }
        /* clear colours are clamped to [0, 1] (GL), which the rule agrees with */
        fp_clear_color(ctx, c[0], c[1], c[2], c[3]);
        fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        px = fp_color_buffer(ctx, NULL, NULL, NULL) + 4 * (7 * 8 + 7);  /* pixel (7,7) */
        for (ch = 0; ch < 4; ch++)
            if (px[ch] != e[ch]) {
                if (bad_clear++ < 10)
                    fprintf(stderr, "fp_clear: c = %.9g (c*255 = %.9g): got %d, want %d\n",
                            c[ch], (double)prod255(c[ch]), px[ch], e[ch]);
            }
        /* an unlit flat triangle covering pixel (1,1) */
        fp_begin(ctx, FP_TRIANGLES);
        fp_color4f(ctx, c[0], c[1], c[2], c[3]);
        fp_vertex3f(ctx, 0.2f, 0.2f, 0);
        fp_vertex3f(ctx, 4.0f, 0.2f, 0);
        fp_vertex3f(ctx, 0.2f, 4.0f, 0);
        fp_end(ctx);
        px = fp_color_buffer(ctx, NULL, NULL, NULL) + 4 * (1 * 8 + 1);
        for (ch = 0; ch < 4; ch++)
            if (px[ch] != e[ch]) {
                if (bad_flat++ < 10)
                    fprintf(stderr, "flat triangle: c = %.9g (c*255 = %.9g): got %d, want %d\n",
                            c[ch], (double)prod255(c[ch]), px[ch], e[ch]);
            }
        checked += 4;
        FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "GL error at value %d", i);
    }
    printf("%ld channel values (%d exact ties k+0.5: %ld with k even round down, %ld with k "
           "odd round up) through fp_clear and a flat triangle: %ld and %ld wrong\n",
           checked, nties, ties_even_down, ties_up, bad_clear, bad_flat);
    FPT_CHECK(nties >= 255, "only %d ties found", nties);
    FPT_CHECK(bad_clear == 0, "fp_clear: %ld channels not rounded to nearest, ties to even",
              bad_clear);
    FPT_CHECK(bad_flat == 0, "flat triangle: %ld channels not rounded to nearest, ties to even",
              bad_flat);
    fp_context_destroy(ctx);
    return fpt_finish("test_unorm8");
}
