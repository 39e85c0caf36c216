/* test_raster_ops: the core stages GL needs beyond triangles, through the
 * public API: points and lines (pixel positions by GL's rules, colours,
 * depth test, clipping, the strip's shared end drawn once), the scissor
 * test (draws and clears), alpha test, blending, the logic op and colour
 * mask (values), the polygon stipple (pixels, stencil, depth, counts),
 * the line stipple (the count along lines, strips, primitives),
 * clears under the colour and depth masks,
 * polygon offset (depth moves by units * 2^-32 steps), fog, user clip
 * planes, polygon modes, the stencil test and its operations, fp_resize,
 * and their bad arguments.  Reference values are worked out by hand from the GL
 * rules stated in lib/lines.c, fragment.c, scissor.c, offset.c,
 * clipplane.c and polymode.c. */
#include "fastphong.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

static int fails;
#define CHECK(c) do { if (!(c)) { printf("FAIL line %d: %s\n", __LINE__, #c); fails++; } } while (0)

/* fp_feedback's sink: what it was given, in order */
typedef struct fbrec { fp_enum kind; int reset, n; fp_feedback_vertex v[3]; } fbrec;
static fbrec fbr[64];
static int nfb;
static void fb_sink(void *user, fp_enum kind, int reset, int n, const fp_feedback_vertex *v)
{
    int k;
    (*(int *)user)++;
    if (nfb == 64) return;
    fbr[nfb].kind = kind; fbr[nfb].reset = reset; fbr[nfb].n = n;
    for (k = 0; k < n && k < 3; k++) fbr[nfb].v[k] = v[k];
    nfb++;
}
static int near(float a, float b) { return fabsf(a - b) < 1e-4f; }

static const uint8_t *px(fp_context *c, int x, int y)
{
    int w, h, s;
    uint8_t *b = fp_color_buffer(c, &w, &h, &s);
    return b + (size_t)y * (size_t)s + 4 * (size_t)x;
}

static int count_lit(fp_context *c, int w, int h)
{
    int x, y, n = 0;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) n += px(c, x, y)[0] != 0;
    return n;
}

static void ortho(fp_context *c, int w, int h)
{
    fp_matrix_mode(c, FP_PROJECTION);
    fp_load_identity(c);
    fp_ortho(c, 0, w, 0, h, -1, 1);
    fp_matrix_mode(c, FP_MODELVIEW);
    fp_load_identity(c);
}

int main(void)
{
    fp_context *c = fp_context_create(NULL, 32, 32, 0, NULL);
    int x;
    ortho(c, 32, 32);
    fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);

    /* a point lands on the pixel holding it */
    fp_begin(c, FP_POINTS);
    fp_color3f(c, 1, 0, 0);
    fp_vertex3f(c, 10.9f, 5.1f, 0);
    fp_vertex3f(c, -3, 5, 0);          /* outside: clipped */
    fp_end(c);
    CHECK(px(c, 10, 5)[0] == 255 && count_lit(c, 32, 32) == 1);

    /* a horizontal line from x = 2.2 to 9.7 at y = 20.3: the columns
     * whose centre it passes, 2 .. 9, except 9, whose diamond
     * |x - 9.5| + |y - 20.5| < 1/2 holds the end point (diamond exit) */
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    fp_begin(c, FP_LINES);
    fp_vertex3f(c, 2.2f, 20.3f, 0);
    fp_vertex3f(c, 9.7f, 20.3f, 0);
    fp_end(c);
    CHECK(count_lit(c, 32, 32) == 7);   /* x = 2 .. 8 */
    for (x = 2; x <= 8; x++) CHECK(px(c, x, 20)[0] == 255);

    /* a loop of a square: its 4 corners drawn once each (strip rule) */
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    fp_begin(c, FP_LINE_LOOP);
    fp_vertex3f(c, 4.5f, 4.5f, 0); fp_vertex3f(c, 12.5f, 4.5f, 0);
    fp_vertex3f(c, 12.5f, 12.5f, 0); fp_vertex3f(c, 4.5f, 12.5f, 0);
    fp_end(c);
    CHECK(count_lit(c, 32, 32) == 32);   /* 4 sides of 8 pixels */
    CHECK(fp_get_error(c) == FP_NO_ERROR);

    /* scissor: clear and draw only inside the box */
    fp_clear_color(c, 0, 0, 0, 0);
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    fp_scissor(c, 8, 8, 4, 3);
    fp_enable(c, FP_SCISSOR_TEST);
    fp_clear_color(c, 1, 1, 1, 1);
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    CHECK(count_lit(c, 32, 32) == 12);
    fp_clear_color(c, 0, 0, 0, 0);
    fp_disable(c, FP_SCISSOR_TEST);
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    fp_enable(c, FP_SCISSOR_TEST);
    fp_begin(c, FP_TRIANGLES);
    fp_vertex3f(c, 0, 0, 0); fp_vertex3f(c, 32, 0, 0); fp_vertex3f(c, 0, 32, 0);
    fp_end(c);
    CHECK(count_lit(c, 32, 32) == 12);
    fp_disable(c, FP_SCISSOR_TEST);
    fp_scissor(c, 0, 0, -1, 1);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);

    /* blending: half white over a (0.2, 0.4, 0.6) background */
    fp_clear_color(c, 0.2f, 0.4f, 0.6f, 1);
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    fp_enable(c, FP_BLEND);
    fp_blend_func(c, FP_SRC_ALPHA, FP_ONE_MINUS_SRC_ALPHA);
    fp_begin(c, FP_QUADS);
    fp_color4f(c, 1, 1, 1, 0.5f);
    fp_vertex3f(c, 0, 0, 0); fp_vertex3f(c, 16, 0, 0); fp_vertex3f(c, 16, 16, 0); fp_vertex3f(c, 0, 16, 0);
    fp_end(c);
    /* Cs = 1, alpha 128/255; Cd = 51, 102, 153 */
    {
        float a = 128 / 255.0f;
        int r = (int)(255 * (a + (1 - a) * 51 / 255.0f) + 0.5f);
        CHECK(px(c, 5, 5)[0] == r || px(c, 5, 5)[0] == r - 1);
        CHECK(px(c, 20, 20)[0] == 51);
    }
    fp_blend_func(c, FP_SRC_COLOR, FP_FACTOR_ZERO);   /* SRC_COLOR: a dst factor only */
    CHECK(fp_get_error(c) == FP_INVALID_ENUM);
    fp_disable(c, FP_BLEND);

    /* alpha test: GREATER 0.5 drops alpha 0.25, also from the depth buffer */
    fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_enable(c, FP_DEPTH_TEST);
    fp_enable(c, FP_ALPHA_TEST);
    fp_alpha_func(c, FP_GREATER, 0.5f);
    fp_begin(c, FP_TRIANGLES);
    fp_color4f(c, 1, 0, 0, 0.25f);
    fp_vertex3f(c, 0, 0, 0); fp_vertex3f(c, 32, 0, 0); fp_vertex3f(c, 0, 32, 0);
    fp_end(c);
    CHECK(px(c, 3, 3)[0] == 51);
    CHECK(fp_depth_buffer(c)[3 * 32 + 3] == 0xffffffffu);
    {
        /* every covered pixel accounted for: covered == written +
         * depth_rejected + alpha_rejected, for triangles and for lines */
        fp_frame_stats st;
        fp_reset_stats(c);
        fp_begin(c, FP_TRIANGLES);
        fp_color4f(c, 1, 0, 0, 0.25f);
        fp_vertex3f(c, 0, 0, 0); fp_vertex3f(c, 32, 0, 0); fp_vertex3f(c, 0, 32, 0);
        fp_color4f(c, 0, 1, 0, 0.75f);   /* passes: half the square again */
        fp_vertex3f(c, 0, 0, 0.5f); fp_vertex3f(c, 16, 0, 0.5f); fp_vertex3f(c, 0, 16, 0.5f);
        fp_end(c);
        fp_get_stats(c, &st);
        CHECK(st.covered == 496 + 120);
        CHECK(st.alpha_rejected == 496 && st.pixels_written == 120 && st.depth_rejected == 0);
        fp_reset_stats(c);
        fp_begin(c, FP_LINES);
        fp_color4f(c, 1, 0, 0, 0.25f);
        fp_vertex3f(c, 2.2f, 20.3f, 0); fp_vertex3f(c, 9.7f, 20.3f, 0);
        fp_end(c);
        fp_get_stats(c, &st);
        CHECK(st.covered == 7 && st.alpha_rejected == 7 && st.pixels_written == 0);
        fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    }
    fp_disable(c, FP_ALPHA_TEST);
    fp_alpha_func(c, 0x1234, 0);
    CHECK(fp_get_error(c) == FP_INVALID_ENUM);

    /* colour mask: only green written */
    fp_color_mask(c, 0, 1, 0, 0);
    fp_begin(c, FP_TRIANGLES);
    fp_color4f(c, 1, 1, 1, 1);
    fp_vertex3f(c, 0, 0, -0.5f); fp_vertex3f(c, 32, 0, -0.5f); fp_vertex3f(c, 0, 32, -0.5f);
    fp_end(c);
    CHECK(px(c, 3, 3)[0] == 51 && px(c, 3, 3)[1] == 255 && px(c, 3, 3)[2] == 153);
    fp_color_mask(c, 1, 1, 1, 1);

    /* stencil (fragment.c): order stencil test, depth test; ops with
     * saturation and the writemask; clears through the writemask */
    {
        fp_context *s = fp_context_create(NULL, 32, 32, 0, NULL);
        const uint8_t *st;
        ortho(s, 32, 32);
        fp_clear_color(s, 0.2f, 0.4f, 0.6f, 1);
        fp_clear(s, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT | FP_STENCIL_BUFFER_BIT);
        CHECK(fp_get_error(s) == FP_NO_ERROR);            /* no buffer: bit ignored */
        CHECK(fp_stencil_bits(s) == 0 && fp_stencil_data(s) == NULL);
        fp_enable(s, FP_STENCIL_TEST);
        fp_stencil_func(s, FP_NEVER, 0, 0xff);             /* no buffer: passes */
        CHECK(strcmp(fp_current_span_name(s), "fragment") != 0);
        fp_begin(s, FP_TRIANGLES);
        fp_color3f(s, 1, 1, 1);
        fp_vertex3f(s, 0, 0, 0); fp_vertex3f(s, 32, 0, 0); fp_vertex3f(s, 0, 32, 0);
        fp_end(s);
        CHECK(px(s, 3, 3)[0] == 255);
        fp_stencil_buffer(s, 4);
        CHECK(fp_get_error(s) == FP_INVALID_VALUE && fp_stencil_bits(s) == 0);
        fp_stencil_buffer(s, 8);
        CHECK(fp_stencil_bits(s) == 8 && (st = fp_stencil_data(s)) != NULL);
        CHECK(strcmp(fp_current_span_name(s), "fragment") == 0);
        fp_disable(s, FP_STENCIL_TEST);
        CHECK(strcmp(fp_current_span_name(s), "fragment") != 0);   /* fast paths back */
        fp_enable(s, FP_STENCIL_TEST);
        fp_clear_stencil(s, 3);
        fp_clear(s, FP_COLOR_BUFFER_BIT | FP_STENCIL_BUFFER_BIT);
        st = fp_stencil_data(s);
        CHECK(st[0] == 3 && st[31 * 32 + 31] == 3);
        fp_stencil_mask(s, 0x0c);
        fp_clear_stencil(s, 0xff);
        fp_clear(s, FP_STENCIL_BUFFER_BIT);
        CHECK(st[5 * 32 + 5] == 15);                       /* 3 | (0xff & 0x0c) */
        fp_stencil_mask(s, 0xff);
        /* EQUAL 15 passes: zpass INCR; (30,30) is outside */
        fp_stencil_func(s, FP_EQUAL, 15, 0xff);
        fp_stencil_op(s, FP_KEEP, FP_KEEP, FP_INCR);
        fp_begin(s, FP_TRIANGLES);
        fp_color3f(s, 1, 0, 0);
        fp_vertex3f(s, 0, 0, 0); fp_vertex3f(s, 32, 0, 0); fp_vertex3f(s, 0, 32, 0);
        fp_end(s);
        CHECK(st[3 * 32 + 3] == 16 && st[30 * 32 + 30] == 15);
        CHECK(px(s, 3, 3)[0] == 255 && px(s, 30, 30)[0] == 51);
        /* NEVER: the fail op, no colour */
        fp_stencil_func(s, FP_NEVER, 0, 0xff);
        fp_stencil_op(s, FP_DECR, FP_KEEP, FP_KEEP);
        fp_begin(s, FP_TRIANGLES);
        fp_color3f(s, 0, 1, 0);
        fp_vertex3f(s, 0, 0, 0); fp_vertex3f(s, 32, 0, 0); fp_vertex3f(s, 0, 32, 0);
        fp_end(s);
        CHECK(st[3 * 32 + 3] == 15 && px(s, 3, 3)[1] == 0);
        /* a value mask: (0x13 & 0x0f) == (15 & 0x0f) passes */
        fp_stencil_func(s, FP_EQUAL, 0x13, 0x03);
        fp_stencil_op(s, FP_KEEP, FP_KEEP, FP_REPLACE);
        fp_begin(s, FP_POINTS);
        fp_vertex3f(s, 3.5f, 3.5f, 0);
        fp_end(s);
        CHECK(st[3 * 32 + 3] == 0x13 && px(s, 3, 3)[1] == 255);   /* a point: lines.c */
        /* depth fail: the zfail op (INVERT), colour and depth kept */
        fp_enable(s, FP_DEPTH_TEST);
        fp_clear(s, FP_DEPTH_BUFFER_BIT);
        fp_stencil_func(s, FP_ALWAYS, 0, 0xff);
        fp_stencil_op(s, FP_KEEP, FP_KEEP, FP_KEEP);
        fp_begin(s, FP_TRIANGLES);
        fp_color3f(s, 0, 0, 1);
        fp_vertex3f(s, 0, 0, 0); fp_vertex3f(s, 32, 0, 0); fp_vertex3f(s, 0, 32, 0);
        fp_end(s);
        {
            uint32_t z0 = fp_depth_buffer(s)[3 * 32 + 3];
            fp_stencil_op(s, FP_KEEP, FP_INVERT, FP_FACTOR_ZERO);
            fp_begin(s, FP_TRIANGLES);
            fp_color3f(s, 1, 1, 0);
            fp_vertex3f(s, 0, 0, -0.5f); fp_vertex3f(s, 32, 0, -0.5f); fp_vertex3f(s, 0, 32, -0.5f);
            fp_end(s);
            CHECK(st[3 * 32 + 3] == (uint8_t)~0x13 && px(s, 3, 3)[0] == 0 && px(s, 3, 3)[2] == 255);
            CHECK(fp_depth_buffer(s)[3 * 32 + 3] == z0);
            /* depth pass with the depth mask off: zpass op, depth kept */
            fp_depth_mask(s, 0);
            fp_stencil_op(s, FP_KEEP, FP_KEEP, FP_FACTOR_ZERO);
            fp_begin(s, FP_TRIANGLES);
            fp_vertex3f(s, 0, 0, 0.5f); fp_vertex3f(s, 32, 0, 0.5f); fp_vertex3f(s, 0, 32, 0.5f);
            fp_end(s);
            CHECK(st[3 * 32 + 3] == 0 && px(s, 3, 3)[0] == 255);
            CHECK(fp_depth_buffer(s)[3 * 32 + 3] == z0);
            fp_depth_mask(s, 1);
        }
        fp_disable(s, FP_DEPTH_TEST);
        /* saturation: DECR at 0, INCR at 255; INVERT through the writemask */
        fp_stencil_op(s, FP_KEEP, FP_KEEP, FP_DECR);
        fp_begin(s, FP_POINTS); fp_vertex3f(s, 3.5f, 3.5f, 0); fp_end(s);
        CHECK(st[3 * 32 + 3] == 0);
        fp_clear_stencil(s, 255);
        fp_clear(s, FP_STENCIL_BUFFER_BIT);
        fp_stencil_op(s, FP_KEEP, FP_KEEP, FP_INCR);
        fp_begin(s, FP_POINTS); fp_vertex3f(s, 3.5f, 3.5f, 0); fp_end(s);
        CHECK(st[3 * 32 + 3] == 255);
        fp_clear_stencil(s, 0xa0);
        fp_clear(s, FP_STENCIL_BUFFER_BIT);
        fp_stencil_mask(s, 0x0f);
        fp_stencil_op(s, FP_KEEP, FP_KEEP, FP_INVERT);
        fp_begin(s, FP_TRIANGLES);
        fp_vertex3f(s, 0, 0, 0); fp_vertex3f(s, 32, 0, 0); fp_vertex3f(s, 0, 32, 0);
        fp_end(s);
        CHECK(st[3 * 32 + 3] == 0xaf && st[30 * 32 + 30] == 0xa0);
        /* bad enums: no change */
        fp_stencil_func(s, 0x1234, 1, 1);
        CHECK(fp_get_error(s) == FP_INVALID_ENUM);
        fp_stencil_op(s, FP_KEEP, FP_LESS, FP_KEEP);
        CHECK(fp_get_error(s) == FP_INVALID_ENUM);
        fp_begin(s, FP_TRIANGLES);
        fp_vertex3f(s, 0, 0, 0); fp_vertex3f(s, 32, 0, 0); fp_vertex3f(s, 0, 32, 0);
        fp_end(s);
        CHECK(st[3 * 32 + 3] == 0xa0);                     /* INVERT again */
        fp_begin(s, FP_TRIANGLES);
        fp_stencil_mask(s, 0);                             /* inside begin/end */
        fp_end(s);
        CHECK(fp_get_error(s) == FP_INVALID_OPERATION);
        /* fp_resize keeps a (cleared) stencil buffer */
        fp_resize(s, 8, 8);
        CHECK(fp_stencil_bits(s) == 8 && fp_stencil_data(s)[63] == 0);
        fp_stencil_buffer(s, 0);
        CHECK(fp_stencil_bits(s) == 0 && fp_stencil_data(s) == NULL);
        fp_context_destroy(s);
    }

    /* polygon offset: a flat triangle's depth moves by units steps */
    fp_clear(c, FP_DEPTH_BUFFER_BIT);
    fp_depth_func(c, FP_ALWAYS);
    fp_begin(c, FP_TRIANGLES);
    fp_vertex3f(c, 0, 0, 0); fp_vertex3f(c, 32, 0, 0); fp_vertex3f(c, 0, 32, 0);
    fp_end(c);
    {
        uint32_t z0 = fp_depth_buffer(c)[3 * 32 + 3];
        fp_enable(c, FP_POLYGON_OFFSET_FILL);
        fp_polygon_offset(c, 0, -256);
        fp_begin(c, FP_TRIANGLES);
        fp_vertex3f(c, 0, 0, 0); fp_vertex3f(c, 32, 0, 0); fp_vertex3f(c, 0, 32, 0);
        fp_end(c);
        CHECK(fp_depth_buffer(c)[3 * 32 + 3] == z0 - 256);
        fp_disable(c, FP_POLYGON_OFFSET_FILL);
    }
    fp_polygon_offset(c, 0.0f / 0.0f, 1);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);

    /* fog: the coordinate is |z_eye| (identity modelview: -z of the
     * vertex); linear start 0, end 2 at z = -1: f = 1/2, white over black
     * fog 0.5 -> 127.5 -> 128 (ties to even); EXP density 1 at z = -0.5:
     * e^-0.5 = 0.6065 -> 154.7 -> 155 */
    fp_clear_color(c, 0, 0, 0, 0);
    fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_enable(c, FP_FOG);
    fp_fogf(c, FP_FOG_MODE, (float)FP_LINEAR);
    fp_fogf(c, FP_FOG_START, 0);
    fp_fogf(c, FP_FOG_END, 2);
    fp_begin(c, FP_TRIANGLES);
    fp_color4f(c, 1, 1, 1, 1);
    fp_vertex3f(c, 0, 0, -1); fp_vertex3f(c, 32, 0, -1); fp_vertex3f(c, 0, 32, -1);
    fp_end(c);
    CHECK(px(c, 3, 3)[0] == 128 && px(c, 3, 3)[2] == 128 && px(c, 3, 3)[3] == 255);
    fp_fogf(c, FP_FOG_MODE, (float)FP_EXP);
    fp_begin(c, FP_POINTS);
    fp_vertex3f(c, 20.5f, 20.5f, -0.5f);
    fp_end(c);
    CHECK(px(c, 20, 20)[1] == 155);
    {
        float v[4];
        fp_get_fogfv(c, FP_FOG_END, v);
        CHECK(v[0] == 2.0f);
        fp_get_fogfv(c, FP_FOG_MODE, v);
        CHECK(v[0] == (float)FP_EXP);
    }
    fp_fogf(c, FP_FOG_MODE, 5);
    CHECK(fp_get_error(c) == FP_INVALID_ENUM);
    fp_fogf(c, FP_FOG_MODE, -26.6f);          /* outside fp_enum's range */
    CHECK(fp_get_error(c) == FP_INVALID_ENUM);
    fp_fogf(c, FP_FOG_MODE, 1e30f);
    CHECK(fp_get_error(c) == FP_INVALID_ENUM);
    fp_fogf(c, FP_FOG_MODE, (float)FP_LINEAR + 0.5f);
    CHECK(fp_get_error(c) == FP_INVALID_ENUM);
    {
        float v[4];
        fp_get_fogfv(c, FP_FOG_MODE, v);
        CHECK(v[0] == (float)FP_EXP);         /* unchanged */
    }
    fp_fogf(c, FP_FOG_DENSITY, -1);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);
    fp_fogf(c, FP_FOG_COLOR, 1);
    CHECK(fp_get_error(c) == FP_INVALID_ENUM);
    fp_fogfv(c, FP_FOG_COLOR, NULL);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);
    fp_fogf(c, FP_FOG_START, 1.0f / 0.0f);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);
    fp_disable(c, FP_FOG);

    /* user clip plane x >= 16: columns 16..31 of a full-view triangle pair */
    {
        static const double half[4] = { 1, 0, 0, -16 };
        double e[4];
        fp_clear(c, FP_COLOR_BUFFER_BIT);
        fp_clip_plane(c, FP_CLIP_PLANE0, half);
        fp_enable(c, FP_CLIP_PLANE0);
        fp_begin(c, FP_QUADS);
        fp_vertex3f(c, 0, 0, 0); fp_vertex3f(c, 32, 0, 0);
        fp_vertex3f(c, 32, 32, 0); fp_vertex3f(c, 0, 32, 0);
        fp_end(c);
        CHECK(count_lit(c, 32, 32) == 16 * 32 && px(c, 16, 7)[0] && !px(c, 15, 7)[0]);
        /* stored in eye space: under a translation by 8 the plane moves */
        fp_translatef(c, 8, 0, 0);
        fp_clip_plane(c, FP_CLIP_PLANE0, half);
        fp_load_identity(c);
        fp_get_clip_plane(c, FP_CLIP_PLANE0, e);
        CHECK(e[0] == 1 && e[1] == 0 && e[2] == 0 && e[3] == -24);
        fp_disable(c, FP_CLIP_PLANE0);
        fp_clip_plane(c, FP_CLIP_PLANE0 + FP_MAX_CLIP_PLANES, half);
        CHECK(fp_get_error(c) == FP_INVALID_ENUM);
        e[0] = 0.0 / 0.0;
        fp_clip_plane(c, FP_CLIP_PLANE0, e);
        CHECK(fp_get_error(c) == FP_INVALID_VALUE);
        fp_clip_plane(c, FP_CLIP_PLANE0, NULL);
        CHECK(fp_get_error(c) == FP_INVALID_VALUE);
    }

    /* polygon modes: a quad from 4.3 to 12.3 as lines (the bottom edge on
     * row 4, columns 4..11, the top on row 12, the left in column 4; the
     * inside empty) and as points (its four
     * vertices once each); culled as a back face */
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    fp_polygon_mode(c, FP_FRONT_AND_BACK, FP_LINE);
    fp_begin(c, FP_QUADS);
    fp_vertex3f(c, 4.3f, 4.3f, 0); fp_vertex3f(c, 12.3f, 4.3f, 0);
    fp_vertex3f(c, 12.3f, 12.3f, 0); fp_vertex3f(c, 4.3f, 12.3f, 0);
    fp_end(c);
    CHECK(px(c, 4, 4)[0] && px(c, 11, 4)[0] && px(c, 8, 12)[0] && px(c, 4, 8)[0] &&
          !px(c, 8, 8)[0] && !px(c, 8, 5)[0]);
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    fp_polygon_mode(c, FP_FRONT_AND_BACK, FP_POINT);
    fp_begin(c, FP_QUADS);
    fp_vertex3f(c, 4.3f, 4.3f, 0); fp_vertex3f(c, 12.3f, 4.3f, 0);
    fp_vertex3f(c, 12.3f, 12.3f, 0); fp_vertex3f(c, 4.3f, 12.3f, 0);
    fp_end(c);
    CHECK(count_lit(c, 32, 32) == 4 && px(c, 12, 12)[0]);
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    fp_enable(c, FP_CULL_FACE);
    fp_begin(c, FP_QUADS);   /* clockwise: back */
    fp_vertex3f(c, 4.3f, 4.3f, 0); fp_vertex3f(c, 4.3f, 12.3f, 0);
    fp_vertex3f(c, 12.3f, 12.3f, 0); fp_vertex3f(c, 12.3f, 4.3f, 0);
    fp_end(c);
    CHECK(count_lit(c, 32, 32) == 0);
    fp_disable(c, FP_CULL_FACE);
    /* edge flags: the quad's bottom edge (from vertex 0) hidden as a line,
     * vertex 0 hidden as a point; through fp_draw_elements_edges the same;
     * a strip ignores them */
    CHECK(fp_edge_flag_value(c) == 1);
    {
        static const float q[12] = { 4.3f, 4.3f, 0, 12.3f, 4.3f, 0, 12.3f, 12.3f, 0, 4.3f, 12.3f, 0 };
        static const unsigned char ef[4] = { 0, 1, 1, 1 };
        int k, mode, lit[2];
        for (mode = 0; mode < 2; mode++) {
            fp_polygon_mode(c, FP_FRONT_AND_BACK, mode ? FP_POINT : FP_LINE);
            fp_clear(c, FP_COLOR_BUFFER_BIT);
            fp_begin(c, FP_QUADS);
            for (k = 0; k < 4; k++) { fp_edge_flag(c, ef[k]); fp_vertex3fv(c, q + 3 * k); }
            fp_end(c);
            CHECK(fp_edge_flag_value(c) == 1);
            if (mode) CHECK(count_lit(c, 32, 32) == 3 && !px(c, 4, 4)[0] && px(c, 12, 12)[0]);
            else CHECK(!px(c, 8, 4)[0] && px(c, 8, 12)[0] && px(c, 4, 8)[0] && px(c, 12, 8)[0]);
            lit[mode] = count_lit(c, 32, 32);
            fp_clear(c, FP_COLOR_BUFFER_BIT);
            fp_draw_elements_edges(c, FP_QUADS, 4, q, NULL, NULL, ef, 4, NULL);
            CHECK(count_lit(c, 32, 32) == lit[mode] && !px(c, 8, 4)[0] && !px(c, 4, 4)[0]);
        }
        fp_polygon_mode(c, FP_FRONT_AND_BACK, FP_LINE);
        for (k = 0; k < 2; k++) {
            fp_clear(c, FP_COLOR_BUFFER_BIT);
            fp_edge_flag(c, k);
            fp_begin(c, FP_TRIANGLE_STRIP);
            fp_vertex3fv(c, q); fp_vertex3fv(c, q + 3); fp_vertex3fv(c, q + 9);
            fp_vertex3fv(c, q + 6);
            fp_end(c);
            lit[k] = count_lit(c, 32, 32);
        }
        CHECK(lit[0] == lit[1] && px(c, 8, 4)[0] && px(c, 8, 12)[0]);
        CHECK(fp_edge_flag_value(c) == 1);
    }
    /* line width: a horizontal line on row 10 covers rows 9..11 at width 3
     * (2.6 rounds to 3), row 10 only at width 1; bad widths refused */
    fp_polygon_mode(c, FP_FRONT_AND_BACK, FP_FILL);
    {
        int k;
        for (k = 0; k < 2; k++) {
            fp_clear(c, FP_COLOR_BUFFER_BIT);
            fp_line_width(c, k ? 2.6f : 1.0f);
            fp_begin(c, FP_LINES);
            fp_vertex3f(c, 2.5f, 10.5f, 0); fp_vertex3f(c, 12.5f, 10.5f, 0);
            fp_end(c);
            CHECK(px(c, 5, 10)[0] && (px(c, 5, 9)[0] != 0) == k && (px(c, 5, 11)[0] != 0) == k &&
                  !px(c, 5, 8)[0] && !px(c, 5, 12)[0]);
            CHECK(count_lit(c, 32, 32) == (k ? 30 : 10));
        }
        fp_line_width(c, 0.0f);
        CHECK(fp_get_error(c) == FP_INVALID_VALUE);
        fp_line_width(c, (float)NAN);
        CHECK(fp_get_error(c) == FP_INVALID_VALUE);
        fp_line_width(c, 1.0f);
        /* point sizes: 3 is a 3x3 square on the point's pixel, 2.5 rounds
         * down to a 2x2 one on the nearest pixel corner */
        fp_clear(c, FP_COLOR_BUFFER_BIT);
        fp_point_size(c, 3.0f);
        fp_begin(c, FP_POINTS);
        fp_vertex3f(c, 5.3f, 5.6f, 0);
        fp_end(c);
        CHECK(count_lit(c, 32, 32) == 9 && px(c, 4, 4)[0] && px(c, 6, 6)[0] && !px(c, 7, 5)[0]);
        fp_clear(c, FP_COLOR_BUFFER_BIT);
        fp_point_size(c, 2.5f);
        fp_begin(c, FP_POINTS);
        fp_vertex3f(c, 20.3f, 20.6f, 0);
        fp_end(c);
        CHECK(count_lit(c, 32, 32) == 4 && px(c, 19, 20)[0] && px(c, 20, 21)[0] && !px(c, 21, 21)[0]);
        fp_point_size(c, -1.0f);
        CHECK(fp_get_error(c) == FP_INVALID_VALUE);
        fp_point_size(c, 1.0f);
    }
    fp_polygon_mode(c, FP_FRONT, 0x1234);
    CHECK(fp_get_error(c) == FP_INVALID_ENUM);
    fp_polygon_mode(c, 0x1234, FP_LINE);
    CHECK(fp_get_error(c) == FP_INVALID_ENUM);
    fp_polygon_mode(c, FP_FRONT_AND_BACK, FP_FILL);

    /* fp_resize keeps state, gives cleared buffers, rejects bad sizes */
    fp_resize(c, 64, 48);
    CHECK(fp_get_error(c) == FP_NO_ERROR);
    {
        int w, h, s;
        fp_color_buffer(c, &w, &h, &s);
        CHECK(w == 64 && h == 48 && s == 256);
        CHECK(fp_is_enabled(c, FP_DEPTH_TEST));
    }
    fp_resize(c, 0, 10);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);
    fp_resize(c, FP_MAX_SIZE + 1, 10);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);
    {
        /* not while a write counter (an array of the old size) is set */
        static uint32_t counts[64 * 48];
        int w, h;
        fp_set_write_counter(c, counts);
        fp_resize(c, 96, 96);
        CHECK(fp_get_error(c) == FP_INVALID_OPERATION);
        fp_color_buffer(c, &w, &h, NULL);
        CHECK(w == 64 && h == 48);
        fp_set_write_counter(c, NULL);
    }
    fp_enable(c, FP_BLEND);            /* scratch follows the new size */
    ortho(c, 64, 48);
    fp_begin(c, FP_TRIANGLES);
    fp_vertex3f(c, 0, 0, 0); fp_vertex3f(c, 64, 0, 0); fp_vertex3f(c, 0, 48, 0);
    fp_end(c);
    CHECK(fp_get_error(c) == FP_NO_ERROR);
    fp_context_destroy(c);
    {
        uint8_t own[16 * 16 * 4];
        c = fp_context_create(own, 16, 16, 64, NULL);
        fp_resize(c, 8, 8);
        CHECK(fp_get_error(c) == FP_INVALID_OPERATION);
        fp_context_destroy(c);
    }
    /* clears under the writemasks (GL 1.1 sec. 4.2.3), whole and in the
     * scissor box: the colour channels masked keep their bytes, none open
     * leaves the colour, the depth mask off leaves the depth (a 256 x 256
     * buffer, so that the clear runs on the thread pool too) */
    {
        int t;
        for (t = 1; t <= 2; t++) {
            const uint32_t *z;
            c = fp_context_create(NULL, 256, 256, 0, NULL);
            fp_threads(c, t);
            fp_clear_color(c, 0.2f, 0.4f, 0.6f, 0.8f);   /* 51 102 153 204 */
            fp_clear_depth(c, 0.25);
            fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
            fp_color_mask(c, 1, 0, 0, 1);
            fp_clear_color(c, 1, 1, 1, 1);
            fp_depth_mask(c, 0);
            fp_clear_depth(c, 1.0);
            fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
            CHECK(px(c, 200, 100)[0] == 255 && px(c, 200, 100)[1] == 102 &&
                  px(c, 200, 100)[2] == 153 && px(c, 200, 100)[3] == 255);
            z = fp_depth_buffer(c);
            CHECK(z[100 * 256 + 200] == (uint32_t)(0.25 * 4294967295.0));
            fp_depth_mask(c, 1);
            fp_color_mask(c, 0, 1, 0, 0);
            fp_enable(c, FP_SCISSOR_TEST);
            fp_scissor(c, 10, 10, 20, 20);
            fp_clear_color(c, 0, 0, 0, 0);
            fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
            CHECK(px(c, 15, 15)[0] == 255 && px(c, 15, 15)[1] == 0 && px(c, 15, 15)[2] == 153);
            CHECK(px(c, 5, 5)[1] == 102);
            z = fp_depth_buffer(c);
            CHECK(z[15 * 256 + 15] == 0xffffffffu && z[5 * 256 + 5] == (uint32_t)(0.25 * 4294967295.0));
            fp_disable(c, FP_SCISSOR_TEST);
            fp_color_mask(c, 0, 0, 0, 0);
            fp_clear_color(c, 0, 1, 0, 1);
            fp_clear(c, FP_COLOR_BUFFER_BIT);
            CHECK(px(c, 200, 100)[0] == 255 && px(c, 200, 100)[1] == 102 && px(c, 15, 15)[1] == 0);
            CHECK(fp_get_error(c) == FP_NO_ERROR);
            fp_context_destroy(c);
        }
    }
    /* the logic op: XOR of a point's bytes into the cleared buffer, drawn
     * twice gives the clear back; with blending on it is used instead;
     * bad operations refused */
    c = fp_context_create(NULL, 16, 16, 0, NULL);
    ortho(c, 16, 16);
    fp_clear_color(c, 0.2f, 0.4f, 0.6f, 0.8f);   /* 51 102 153 204 */
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    fp_enable(c, FP_COLOR_LOGIC_OP);
    fp_enable(c, FP_BLEND);
    fp_blend_func(c, FP_FACTOR_ZERO, FP_FACTOR_ZERO);
    CHECK(fp_is_enabled(c, FP_COLOR_LOGIC_OP));
    fp_logic_op(c, FP_LOGIC_XOR);
    for (x = 0; x < 2; x++) {
        fp_begin(c, FP_POINTS);
        fp_color4f(c, 1, 0, 1, 0);   /* 255 0 255 0 */
        fp_vertex3f(c, 4.5f, 4.5f, 0);
        fp_end(c);
        if (x == 0)
            CHECK(px(c, 4, 4)[0] == (51 ^ 255) && px(c, 4, 4)[1] == 102 &&
                  px(c, 4, 4)[2] == (153 ^ 255) && px(c, 4, 4)[3] == 204);
    }
    CHECK(px(c, 4, 4)[0] == 51 && px(c, 4, 4)[2] == 153);
    fp_logic_op(c, FP_LOGIC_NOR);
    fp_begin(c, FP_POINTS);
    fp_color4f(c, 0, 0, 1, 1);
    fp_vertex3f(c, 6.5f, 6.5f, 0);
    fp_end(c);
    CHECK(px(c, 6, 6)[0] == (uint8_t)~51 && px(c, 6, 6)[2] == 0 && px(c, 6, 6)[3] == 0);
    CHECK(fp_get_error(c) == FP_NO_ERROR);
    fp_logic_op(c, FP_LOGIC_SET + 1);
    CHECK(fp_get_error(c) == FP_INVALID_ENUM);
    fp_logic_op(c, FP_BLEND);
    CHECK(fp_get_error(c) == FP_INVALID_ENUM);
    fp_context_destroy(c);
    fp_logic_op(NULL, FP_LOGIC_XOR);
    /* the polygon stipple: a 40 x 40 quad of two triangles covers every
     * pixel; a pixel is drawn exactly where the mask's bit at (x mod 32,
     * y mod 32) is set (the pattern repeats past 32), the others keep the
     * clear colour, depth and stencil and are counted; lines, points and
     * fp_draw_fragments are not stippled; bad calls refused */
    {
        uint8_t mask[128];
        const uint8_t *st;
        fp_frame_stats fs;
        int y, k, bits = 0, wrong = 0, wrong_s = 0;
        fp_fragment_rect r;
        for (k = 0; k < 128; k++) mask[k] = (uint8_t)(0xa5 ^ (k * 37 + (k >> 2)));
        mask[0] = 0x80;   /* pixel (0, 0) drawn, (1..7, 0) not */
        c = fp_context_create(NULL, 40, 40, 0, NULL);
        ortho(c, 40, 40);
        fp_stencil_buffer(c, 8);
        fp_clear_color(c, 0, 0, 0, 0);
        fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT | FP_STENCIL_BUFFER_BIT);
        CHECK(!fp_is_enabled(c, FP_POLYGON_STIPPLE));
        fp_polygon_stipple(c, mask);
        fp_enable(c, FP_POLYGON_STIPPLE);
        CHECK(fp_is_enabled(c, FP_POLYGON_STIPPLE));
        fp_enable(c, FP_STENCIL_TEST);
        fp_stencil_func(c, FP_ALWAYS, 7, 0xff);
        fp_stencil_op(c, FP_REPLACE, FP_REPLACE, FP_REPLACE);
        fp_enable(c, FP_DEPTH_TEST);
        fp_reset_stats(c);
        for (k = 0; k < 2; k++) {   /* the stencil path, then the plain one */
            if (k) {
                fp_disable(c, FP_STENCIL_TEST);
                fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
            }
            fp_begin(c, FP_QUADS);
            fp_color3f(c, 1, 1, 1);
            fp_vertex3f(c, 0, 0, 0.5f); fp_vertex3f(c, 40, 0, 0.5f);
            fp_vertex3f(c, 40, 40, 0.5f); fp_vertex3f(c, 0, 40, 0.5f);
            fp_end(c);
            st = fp_stencil_data(c);
            for (y = 0; y < 40; y++)
                for (x = 0; x < 40; x++) {
                    int on = (mask[4 * (y % 32) + (x % 32) / 8] >> (7 - x % 8)) & 1;
                    bits += on;
                    wrong += px(c, x, y)[0] != (on ? 255 : 0) || px(c, x, y)[3] != (on ? 255 : 0) ||
                             (fp_depth_buffer(c)[y * 40 + x] == 0xffffffffu) == on;
                    if (!k) wrong_s += st[y * 40 + x] != (on ? 7 : 0);
                }
        }
        CHECK(wrong == 0 && wrong_s == 0);
        CHECK(px(c, 0, 0)[0] == 255 && px(c, 1, 0)[0] == 0 && px(c, 32, 0)[0] == 255 &&
              px(c, 33, 32)[0] == 0);
        CHECK(bits > 800 && bits < 2400);   /* the pattern is mixed */
        fp_get_stats(c, &fs);
        CHECK(fs.covered == 2 * 1600 && fs.pixels_written == (uint64_t)bits &&
              fs.stipple_rejected == (uint64_t)(2 * 1600 - bits));
        /* not stippled: a line along row 1, a point, a rectangle of fragments */
        fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        fp_begin(c, FP_LINES);
        fp_vertex3f(c, 0, 1.5f, 0); fp_vertex3f(c, 40, 1.5f, 0);
        fp_end(c);
        fp_begin(c, FP_POINTS);
        fp_vertex3f(c, 1.5f, 0.5f, 0);
        fp_end(c);
        memset(&r, 0, sizeof r);
        r.x = 0; r.y = 4; r.width = 40; r.height = 2; r.z = 0.25;
        r.color[0] = r.color[1] = r.color[2] = r.color[3] = 1;
        fp_draw_fragments(c, &r);
        CHECK(count_lit(c, 40, 40) == 40 + 1 + 80);
        /* polygons as lines are lines */
        fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        fp_polygon_mode(c, FP_FRONT_AND_BACK, FP_LINE);
        fp_begin(c, FP_TRIANGLES);
        fp_vertex3f(c, 2.5f, 2.5f, 0); fp_vertex3f(c, 30.5f, 2.5f, 0); fp_vertex3f(c, 2.5f, 30.5f, 0);
        fp_end(c);
        CHECK(px(c, 3, 2)[0] == 255 && px(c, 4, 2)[0] == 255 && px(c, 5, 2)[0] == 255);
        fp_polygon_mode(c, FP_FRONT_AND_BACK, FP_FILL);
        /* off again: every pixel */
        fp_disable(c, FP_POLYGON_STIPPLE);
        fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        fp_begin(c, FP_QUADS);
        fp_vertex3f(c, 0, 0, 0); fp_vertex3f(c, 40, 0, 0);
        fp_vertex3f(c, 40, 40, 0); fp_vertex3f(c, 0, 40, 0);
        fp_end(c);
        CHECK(count_lit(c, 40, 40) == 1600);
        CHECK(fp_get_error(c) == FP_NO_ERROR);
        fp_polygon_stipple(c, NULL);
        CHECK(fp_get_error(c) == FP_INVALID_VALUE);
        fp_begin(c, FP_TRIANGLES);
        fp_polygon_stipple(c, mask);
        fp_end(c);
        CHECK(fp_get_error(c) == FP_INVALID_OPERATION);
        fp_context_destroy(c);
        fp_polygon_stipple(NULL, mask);
    }
    /* the line stipple: a row from pixel centre 0.5 to 39.5 has the
     * fragments x = 0 .. 38 (diamond exit), counted s = x from its first
     * vertex; drawn where bit (s / factor) % 16 of the pattern is set.
     * Right to left the count starts at x = 39.  FP_LINES restart it per
     * line, a strip runs it on, a new primitive restarts it. */
    {
        static const float strip2[6] = { 0.5f, 5.5f, 0, 10.5f, 5.5f, 0 };
        static const float strip3[9] = { 0.5f, 6.5f, 0, 10.5f, 6.5f, 0, 20.5f, 6.5f, 0 };
        fp_frame_stats fs;
        int y, wrong = 0, k;
        const unsigned pat = 0x00f3;
        c = fp_context_create(NULL, 40, 8, 0, NULL);
        ortho(c, 40, 8);
        fp_clear(c, FP_COLOR_BUFFER_BIT);
        CHECK(!fp_is_enabled(c, FP_LINE_STIPPLE));
        fp_enable(c, FP_LINE_STIPPLE);
        CHECK(fp_is_enabled(c, FP_LINE_STIPPLE));
        fp_line_stipple(c, 2, pat | 0xabcd0000u);   /* the high bits are ignored */
        fp_reset_stats(c);
        fp_begin(c, FP_LINES);
        fp_color3f(c, 1, 1, 1);
        fp_vertex3f(c, 0.5f, 0.5f, 0); fp_vertex3f(c, 39.5f, 0.5f, 0);   /* y 0 */
        fp_vertex3f(c, 39.5f, 1.5f, 0); fp_vertex3f(c, 0.5f, 1.5f, 0);   /* y 1, leftwards */
        fp_end(c);
        fp_begin(c, FP_LINE_STRIP);   /* y 2: two lines, one count */
        fp_vertex3f(c, 0.5f, 2.5f, 0); fp_vertex3f(c, 17.5f, 2.5f, 0); fp_vertex3f(c, 39.5f, 2.5f, 0);
        fp_end(c);
        fp_line_stipple(c, 0, pat);   /* factor 1 */
        fp_draw_elements(c, FP_LINE_STRIP, 2, strip2, NULL, NULL, 2, NULL);   /* y 5 */
        fp_draw_elements(c, FP_LINE_STRIP, 3, strip3, NULL, NULL, 3, NULL);   /* y 6 */
        fp_line_stipple(c, 1000, 0x0001);   /* factor 256: s < 256 all on */
        fp_begin(c, FP_LINES);
        fp_vertex3f(c, 0.5f, 7.5f, 0); fp_vertex3f(c, 39.5f, 7.5f, 0);
        fp_end(c);
        for (x = 0; x < 40; x++) {
            int on0 = x < 39 && (pat >> ((x / 2) % 16) & 1);
            int on1 = x > 0 && (pat >> (((39 - x) / 2) % 16) & 1);
            int on5 = x < 10 && (pat >> (x % 16) & 1);
            int on6 = x < 20 && (pat >> (x % 16) & 1);
            wrong += (px(c, x, 0)[0] == 255) != on0;
            wrong += (px(c, x, 1)[0] == 255) != on1;
            wrong += (px(c, x, 2)[0] == 255) != on0;
            wrong += (px(c, x, 5)[0] == 255) != on5;
            wrong += (px(c, x, 6)[0] == 255) != on6;
            wrong += (px(c, x, 7)[0] == 255) != (x < 39);
        }
        CHECK(wrong == 0);
        CHECK(px(c, 0, 0)[0] == 255 && px(c, 3, 0)[0] == 255 && px(c, 4, 0)[0] == 0 &&
              px(c, 8, 0)[0] == 255 && px(c, 38, 1)[0] == 255 && px(c, 34, 1)[0] == 0 &&
              px(c, 10, 6)[0] == 0 && px(c, 16, 6)[0] == 255);
        fp_get_stats(c, &fs);
        for (y = 0, k = 0; y < 8; y++)
            for (x = 0; x < 40; x++) k += px(c, x, y)[0] == 255;
        CHECK(fs.pixels_written == (uint64_t)k && fs.covered == 4 * 39 + 10 + 20 &&
              fs.stipple_rejected == 4 * 39 + 10 + 20 - (uint64_t)k);
        /* off again, and points are never stippled */
        fp_line_stipple(c, 1, 0);
        fp_begin(c, FP_POINTS);
        fp_vertex3f(c, 3.5f, 3.5f, 0);
        fp_end(c);
        fp_begin(c, FP_LINES);
        fp_vertex3f(c, 0.5f, 4.5f, 0); fp_vertex3f(c, 39.5f, 4.5f, 0);
        fp_end(c);
        CHECK(px(c, 3, 3)[0] == 255 && count_lit(c, 40, 8) == k + 1);
        fp_disable(c, FP_LINE_STIPPLE);
        fp_begin(c, FP_LINES);
        fp_vertex3f(c, 0.5f, 4.5f, 0); fp_vertex3f(c, 39.5f, 4.5f, 0);
        fp_end(c);
        CHECK(count_lit(c, 40, 8) == k + 1 + 39);
        CHECK(fp_get_error(c) == FP_NO_ERROR);
        fp_begin(c, FP_LINES);
        fp_line_stipple(c, 1, 0xffff);
        fp_end(c);
        CHECK(fp_get_error(c) == FP_INVALID_OPERATION);
        fp_context_destroy(c);
        fp_line_stipple(NULL, 1, 1);
    }
    {
        /* feedback: primitives after clipping and culling go to the sink,
         * nothing is drawn; window coordinates unsnapped, lit colours */
        fp_context *c = fp_context_create(NULL, 40, 20, 0, NULL);
        fp_frame_stats st;
        int calls = 0, threads, i;
        for (threads = 1; threads <= 2; threads++) {
            fp_threads(c, threads);
            ortho(c, 40, 20);
            fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
            fp_reset_stats(c);
            nfb = 0;
            calls = 0;
            fp_feedback(c, fb_sink, &calls);
            fp_begin(c, FP_TRIANGLES);
            fp_color3f(c, 1, 0, 0); fp_vertex3f(c, 2.3f, 2.1f, 0.5f);
            fp_color3f(c, 0, 1, 0); fp_vertex3f(c, 12.7f, 2.1f, 0);
            fp_color3f(c, 0, 0, 1); fp_vertex3f(c, 5.2f, 9.9f, -0.5f);
            fp_vertex3f(c, 2, 2, 0); fp_vertex3f(c, 2, 12, 0); fp_vertex3f(c, 12, 2, 0);   /* clockwise */
            fp_vertex3f(c, 30, 5, 0); fp_vertex3f(c, 50, 5, 0); fp_vertex3f(c, 30, 15, 0); /* clipped */
            fp_end(c);
            fp_enable(c, FP_CULL_FACE);
            fp_begin(c, FP_TRIANGLES);
            fp_vertex3f(c, 2, 2, 0); fp_vertex3f(c, 2, 12, 0); fp_vertex3f(c, 12, 2, 0);   /* culled */
            fp_end(c);
            fp_disable(c, FP_CULL_FACE);
            fp_begin(c, FP_LINES);
            fp_vertex3f(c, 1.25f, 15.5f, 0); fp_vertex3f(c, 60, 15.5f, 0);   /* clipped at x = 40 */
            fp_end(c);
            fp_begin(c, FP_LINE_STRIP);
            fp_vertex3f(c, 1, 1, 0); fp_vertex3f(c, 5, 1, 0); fp_vertex3f(c, 5, 5, 0);
            fp_end(c);
            fp_begin(c, FP_POINTS);
            fp_vertex3f(c, 7.5f, 3.25f, 0); fp_vertex3f(c, -7.5f, 3.25f, 0);   /* second outside */
            fp_end(c);
            fp_finish(c);
            CHECK(calls == nfb && nfb == 8);
            /* the first triangle as given, colours per vertex, z in [0, 1] */
            CHECK(fbr[0].kind == FP_TRIANGLES && fbr[0].n == 3);
            CHECK(near(fbr[0].v[0].window[0], 2.3f) && near(fbr[0].v[0].window[1], 2.1f));
            CHECK(near(fbr[0].v[0].window[2], 0.25f) && near(fbr[0].v[2].window[2], 0.75f));
            CHECK(near(fbr[0].v[0].window[3], 1) && fbr[0].v[0].color[0] == 1 && fbr[0].v[1].color[1] == 1);
            CHECK(near(fbr[0].v[2].window[0], 5.2f) && fbr[0].v[2].color[2] == 1);
            /* the clockwise one (no culling) in its own order */
            CHECK(fbr[1].kind == FP_TRIANGLES && near(fbr[1].v[1].window[1], 12));
            /* the clipped one: the part x <= 40, a quadrilateral as two triangles */
            CHECK(fbr[2].kind == FP_TRIANGLES && fbr[3].kind == FP_TRIANGLES);
            for (i = 0; i < 3; i++) CHECK(fbr[2].v[i].window[0] <= 40.0001f && fbr[3].v[i].window[0] <= 40.0001f);
            /* the clipped line ends at the view's edge; GL_LINES restarts the stipple */
            CHECK(fbr[4].kind == FP_LINES && fbr[4].n == 2 && fbr[4].reset == 1);
            CHECK(near(fbr[4].v[0].window[0], 1.25f) && near(fbr[4].v[1].window[0], 40));
            CHECK(fbr[5].kind == FP_LINES && fbr[5].reset == 1 && fbr[6].reset == 0);   /* the strip */
            CHECK(near(fbr[6].v[1].window[1], 5));
            CHECK(fbr[7].kind == FP_POINTS && near(fbr[7].v[0].window[1], 3.25f));
            CHECK(count_lit(c, 40, 20) == 0);   /* nothing drawn */
            fp_get_stats(c, &st);
            CHECK(st.triangles_culled == 1 && st.triangles_clipped == 1 && st.pixels_written == 0);
            CHECK(st.triangles_rasterized == 0);
            /* NULL draws again */
            fp_feedback(c, NULL, NULL);
            fp_begin(c, FP_TRIANGLES);
            fp_color3f(c, 1, 0, 0);
            fp_vertex3f(c, 2, 2, 0); fp_vertex3f(c, 12, 2, 0); fp_vertex3f(c, 2, 12, 0);
            fp_end(c);
            fp_finish(c);
            CHECK(count_lit(c, 40, 20) > 40 && calls == 8);
        }
        /* fp_draw_elements and quads reach it as well; inside begin/end it is refused */
        {
            static const float pos[12] = { 1, 1, 0, 9, 1, 0, 9, 9, 0, 1, 9, 0 };
            static const unsigned idx[6] = { 0, 1, 2, 0, 2, 3 };
            nfb = 0; calls = 0;
            fp_feedback(c, fb_sink, &calls);
            fp_draw_elements(c, FP_TRIANGLES, 4, pos, NULL, NULL, 6, idx);
            fp_draw_elements(c, FP_QUADS, 4, pos, NULL, NULL, 4, NULL);
            CHECK(calls == 4 && fbr[0].kind == FP_TRIANGLES && near(fbr[1].v[2].window[1], 9));
            fp_begin(c, FP_TRIANGLES);
            fp_feedback(c, NULL, NULL);
            CHECK(fp_get_error(c) == FP_INVALID_OPERATION);
            fp_end(c);
            fp_feedback(c, NULL, NULL);
        }
        fp_context_destroy(c);
        fp_feedback(NULL, fb_sink, NULL);
    }
    /* clears fill every pixel of every row and nothing beyond: a caller's
     * buffer with padded rows (sentinel bytes in the padding), a width
     * that is no multiple of any block, colours whose four bytes differ
     * (a pattern) and agree (a byte fill), on 1 and 3 threads (bands of
     * rows above 65536 pixels) */
    {
        enum { CW = 301, CH = 233, CS = 4 * CW + 12 };
        static uint8_t buf[CS * CH];
        const float cols[2][4] = { { 0.2f, 0.4f, 0.6f, 0.8f }, { 1, 1, 1, 1 } };
        const double depths[2] = { 0.25, 1.0 };
        int th, k, y, bad = 0, badz = 0, badpad = 0;
        for (th = 1; th <= 3; th += 2)
            for (k = 0; k < 2; k++) {
                fp_context *cc;
                const uint32_t *z;
                uint8_t want[4];
                uint32_t wz = (uint32_t)(depths[k] * 4294967295.0);
                int i;
                memset(buf, 0xA5, sizeof buf);
                cc = fp_context_create(buf, CW, CH, CS, NULL);
                fp_threads(cc, th);
                fp_clear_color(cc, cols[k][0], cols[k][1], cols[k][2], cols[k][3]);
                fp_clear_depth(cc, depths[k]);
                fp_clear(cc, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
                fp_finish(cc);
                for (i = 0; i < 4; i++) want[i] = (uint8_t)(cols[k][i] * 255.0f + 0.5f);
                z = fp_depth_buffer(cc);
                for (y = 0; y < CH; y++) {
                    for (x = 0; x < CW; x++) {
                        bad += memcmp(buf + (size_t)y * CS + 4 * (size_t)x, want, 4) != 0;
                        badz += z[(size_t)y * CW + (size_t)x] != wz;
                    }
                    for (i = 4 * CW; i < CS; i++) badpad += buf[(size_t)y * CS + (size_t)i] != 0xA5;
                }
                CHECK(fp_get_error(cc) == FP_NO_ERROR);
                fp_context_destroy(cc);
            }
        CHECK(bad == 0 && badz == 0 && badpad == 0);
    }
    fp_resize(NULL, 8, 8);
    fp_scissor(NULL, 0, 0, 1, 1);
    fp_blend_func(NULL, FP_FACTOR_ONE, FP_FACTOR_ZERO);
    fp_fogf(NULL, FP_FOG_END, 1);
    fp_clip_plane(NULL, FP_CLIP_PLANE0, NULL);
    fp_get_clip_plane(NULL, FP_CLIP_PLANE0, NULL);
    fp_polygon_mode(NULL, FP_FRONT, FP_LINE);
    printf("%d failures\n", fails);
    return fails ? 1 : 0;
}
