/* test_fragments: fp_raster_position and fp_draw_fragments through the
 * public API (fastphong.h): the raster position's window coordinates,
 * clip w, distance, validity against the view volume and a user clip
 * plane, its colour unlit and lit (the lighting equation worked out by
 * hand); fragments at window pixels with coverage, per-fragment colours
 * and depths, clipped by the buffer and the scissor box but not the
 * viewport, through the depth test, alpha test, blending and the colour
 * mask, with the statistics; and the error contract: NULL arguments,
 * negative and huge sizes, positions far outside the buffer (never a
 * write outside it: the colour buffer is the caller's, with guard rows). */
#include "fastphong.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

static int fails;
#define CHECK(c) do { if (!(c)) { printf("FAIL line %d: %s\n", __LINE__, #c); fails++; } } while (0)

#define W 16
#define H 12
#define GUARD 2   /* rows of the caller's buffer below and above the image */
static uint8_t mem[(H + 2 * GUARD) * W * 4];
#define IMG (mem + GUARD * W * 4)

static const uint8_t *px(int x, int y) { return IMG + ((size_t)y * W + (size_t)x) * 4; }

static int count_lit(void)
{
    int i, n = 0;
    for (i = 0; i < W * H; i++) n += IMG[4 * i] != 0;
    return n;
}

static int guards_clean(void)
{
    size_t i;
    for (i = 0; i < (size_t)GUARD * W * 4; i++)
        if (mem[i] != 0xee || mem[sizeof mem - 1 - i] != 0xee) return 0;
    return 1;
}

static int near(double a, double b, double tol) { return fabs(a - b) <= tol; }

static void ortho(fp_context *c)
{
    fp_matrix_mode(c, FP_PROJECTION);
    fp_load_identity(c);
    fp_ortho(c, 0, W, 0, H, -1, 1);
    fp_matrix_mode(c, FP_MODELVIEW);
    fp_load_identity(c);
}

static void raster_positions(fp_context *c)
{
    static const float n[3] = { 0, 0, 1 }, white[4] = { 1, 1, 1, 1 };
    static const float col[4] = { 0.25f, 1.5f, -0.5f, 0.75f };
    fp_raster_pos rp;
    float o[4] = { 3.5f, 7.25f, 0.5f, 1 };
    double plane[4] = { -1, 0, 0, 5 };   /* x <= 5 */
    ortho(c);
    fp_raster_position(c, o, n, col, &rp);
    CHECK(rp.valid);
    CHECK(rp.window[0] == 3.5 && near(rp.window[1], 7.25, 1e-5) && near(rp.window[2], 0.25, 1e-7));
    CHECK(rp.window[3] == 1.0);
    CHECK(near(rp.distance, sqrt(3.5 * 3.5 + 7.25 * 7.25 + 0.25), 1e-5));
    /* unlit: the colour clamped to [0,1] */
    CHECK(rp.color[0] == 0.25f && rp.color[1] == 1.0f && rp.color[2] == 0.0f && rp.color[3] == 0.75f);
    /* w = 2: window of (x/w, y/w); distance of the undivided eye point */
    o[0] = 8; o[1] = 6; o[2] = 0; o[3] = 2;
    fp_raster_position(c, o, n, white, &rp);
    CHECK(rp.valid && rp.window[0] == 4.0 && near(rp.window[1], 3.0, 1e-5) && rp.window[3] == 2.0);
    CHECK(near(rp.distance, 10.0, 1e-5));
    /* the viewport and depth range */
    fp_viewport(c, 4, 2, 8, 6);
    fp_depth_range(c, 0.5, 1.0);
    o[0] = 8; o[1] = 6; o[2] = 0; o[3] = 1;   /* ndc (0, 0, 0) */
    fp_raster_position(c, o, n, white, &rp);
    CHECK(rp.valid && rp.window[0] == 8.0 && near(rp.window[1], 5.0, 1e-5) && rp.window[2] == 0.75);
    fp_viewport(c, 0, 0, W, H);
    fp_depth_range(c, 0.0, 1.0);
    /* clipped: outside the view volume, on its edge (inside), w <= 0 */
    o[0] = -0.5f; o[1] = 6; o[2] = 0; o[3] = 1;
    rp.valid = 7;
    fp_raster_position(c, o, n, white, &rp);
    CHECK(rp.valid == 0);
    o[0] = W; o[1] = H;
    fp_raster_position(c, o, n, white, &rp);
    CHECK(rp.valid == 1);
    o[2] = 2;   /* eye z 2: beyond near = -1 */
    fp_raster_position(c, o, n, white, &rp);
    CHECK(rp.valid == 0);
    o[0] = 1; o[1] = 1; o[2] = 0; o[3] = -1;
    fp_raster_position(c, o, n, white, &rp);
    CHECK(rp.valid == 0);
    /* a user clip plane */
    fp_clip_plane(c, FP_CLIP_PLANE0, plane);
    fp_enable(c, FP_CLIP_PLANE0);
    o[0] = 6; o[1] = 1; o[2] = 0; o[3] = 1;
    fp_raster_position(c, o, n, white, &rp);
    CHECK(rp.valid == 0);
    o[0] = 4;
    fp_raster_position(c, o, n, white, &rp);
    CHECK(rp.valid == 1);
    fp_disable(c, FP_CLIP_PLANE0);
    /* not finite: invalid, no error */
    o[0] = NAN;
    fp_raster_position(c, o, n, white, &rp);
    CHECK(rp.valid == 0 && fp_get_error(c) == FP_NO_ERROR);
    /* lit: a directional light along +z, material diffuse 0.5 0.25 1 a 0.6,
     * ambient 0.2 (defaults: global ambient 0.2, light diffuse 1): with a
     * normal at 60 degrees to the light, 0.2*0.2 + 0.5 * cos 60 ... */
    {
        static const float dir[4] = { 0, 0, 1, 0 }, dif[4] = { 0.5f, 0.25f, 1, 0.6f };
        static const float amb[4] = { 0.2f, 0.2f, 0.2f, 1 };
        const float n60[3] = { 0, (float)(sqrt(3.0) / 2), 0.5f };
        fp_lightfv(c, FP_LIGHT0, FP_POSITION, dir);
        fp_materialfv(c, FP_FRONT_AND_BACK, FP_DIFFUSE, dif);
        fp_materialfv(c, FP_FRONT_AND_BACK, FP_AMBIENT, amb);
        fp_enable(c, FP_LIGHTING);
        fp_enable(c, FP_LIGHT0);
        o[0] = 2; o[1] = 2; o[2] = 0; o[3] = 1;
        /* in every shade model, also per-pixel ones */
        fp_shade_model(c, FP_PHONG);
        fp_raster_position(c, o, n60, white, &rp);
        CHECK(rp.valid);
        CHECK(near(rp.color[0], 0.04 + 0.25, 1e-6) && near(rp.color[1], 0.04 + 0.125, 1e-6));
        CHECK(near(rp.color[2], 0.04 + 0.5, 1e-6) && near(rp.color[3], 0.6, 1e-6));
        fp_shade_model(c, FP_SMOOTH);
        fp_disable(c, FP_LIGHTING);
    }
    /* errors: NULL arguments; between fp_begin and fp_end */
    fp_raster_position(c, NULL, n, white, &rp);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);
    fp_raster_position(c, o, n, white, NULL);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);
    fp_begin(c, FP_POINTS);
    fp_raster_position(c, o, n, white, &rp);
    fp_end(c);
    CHECK(fp_get_error(c) == FP_INVALID_OPERATION);
    fp_raster_position(NULL, o, n, white, &rp);   /* ignored */
}

static void fragments(fp_context *c)
{
    static const unsigned char cov[6] = { 1, 0, 1, 0, 1, 1 };
    float rgba[6 * 4], dep[6];
    fp_fragment_rect r;
    fp_frame_stats st;
    int i;
    ortho(c);
    fp_clear_color(c, 0, 0, 0, 0);
    fp_clear_depth(c, 1.0);
    fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    /* coverage, one colour, outside the viewport */
    fp_viewport(c, 0, 0, 4, 4);
    memset(&r, 0, sizeof r);
    r.x = 10; r.y = 8; r.width = 3; r.height = 2;
    r.coverage = cov;
    r.color[0] = 1; r.color[1] = 0.5f; r.color[2] = 2; r.color[3] = 1;
    r.z = 0.5;
    fp_reset_stats(c);
    fp_draw_fragments(c, &r);
    CHECK(fp_get_error(c) == FP_NO_ERROR);
    CHECK(count_lit() == 4);
    CHECK(px(10, 8)[0] == 255 && px(10, 8)[1] == 128 && px(10, 8)[2] == 255);
    CHECK(px(11, 8)[0] == 0 && px(12, 8)[0] == 255 && px(10, 9)[0] == 0);
    CHECK(px(11, 9)[0] == 255 && px(12, 9)[0] == 255);
    fp_get_stats(c, &st);
    CHECK(st.covered == 4 && st.pixels_written == 4);
    fp_viewport(c, 0, 0, W, H);
    /* per-fragment colours and depths, depth tested */
    fp_clear(c, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_enable(c, FP_DEPTH_TEST);
    for (i = 0; i < 6; i++) {
        rgba[4 * i] = (float)i / 5.0f; rgba[4 * i + 1] = 1; rgba[4 * i + 2] = 0; rgba[4 * i + 3] = 1;
        dep[i] = 0.1f * (float)i;
    }
    memset(&r, 0, sizeof r);
    r.x = 0; r.y = 0; r.width = 6; r.height = 1;
    r.rgba = rgba;
    r.depth = dep;
    fp_draw_fragments(c, &r);
    CHECK(px(0, 0)[0] == 0 && px(5, 0)[0] == 255 && px(2, 0)[0] == 102 && px(2, 0)[1] == 255);
    CHECK(fp_depth_buffer(c)[3] == (uint32_t)(0.3f * 4294967295.0));
    /* one colour at depth 0.25: passes where the stored depth is larger */
    memset(&r, 0, sizeof r);
    r.x = 0; r.y = 0; r.width = 6; r.height = 1;
    r.color[2] = 1; r.color[3] = 1;
    r.z = 0.25;
    fp_reset_stats(c);
    fp_draw_fragments(c, &r);
    for (i = 0; i < 6; i++) CHECK((px(i, 0)[2] == 255) == (i >= 3));
    fp_get_stats(c, &st);
    CHECK(st.depth_rejected == 3 && st.pixels_written == 3);
    fp_disable(c, FP_DEPTH_TEST);
    /* alpha test, blending, colour mask */
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    memset(&r, 0, sizeof r);
    r.x = 1; r.y = 1; r.width = 2; r.height = 2;
    r.color[0] = 1; r.color[3] = 0.25f;
    fp_enable(c, FP_ALPHA_TEST);
    fp_alpha_func(c, FP_GREATER, 0.5f);
    fp_draw_fragments(c, &r);
    CHECK(count_lit() == 0);
    fp_disable(c, FP_ALPHA_TEST);
    fp_enable(c, FP_BLEND);
    fp_blend_func(c, FP_SRC_ALPHA, FP_ONE_MINUS_SRC_ALPHA);
    fp_draw_fragments(c, &r);
    CHECK(px(1, 1)[0] == 64 && px(2, 2)[0] == 64);
    fp_disable(c, FP_BLEND);
    fp_color_mask(c, 0, 1, 1, 1);
    r.color[1] = 1;
    fp_draw_fragments(c, &r);
    CHECK(px(1, 1)[0] == 64 && px(1, 1)[1] == 255);
    fp_color_mask(c, 1, 1, 1, 1);
    /* clipped by the buffer and the scissor box; NaN colour and depth */
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    memset(&r, 0, sizeof r);
    r.x = -3; r.y = H - 2; r.width = 6; r.height = 5;
    r.color[0] = 1; r.color[3] = 1;
    fp_draw_fragments(c, &r);
    CHECK(count_lit() == 3 * 2 && px(0, H - 1)[0] == 255 && px(2, H - 2)[0] == 255);
    CHECK(guards_clean());
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    fp_scissor(c, 5, 5, 2, 3);
    fp_enable(c, FP_SCISSOR_TEST);
    r.x = 0; r.y = 0; r.width = W; r.height = H;
    r.color[0] = NAN; r.color[1] = 1; r.z = NAN;
    fp_draw_fragments(c, &r);
    CHECK(count_lit() == 0);
    r.color[0] = 1;
    fp_draw_fragments(c, &r);
    CHECK(count_lit() == 6 && px(5, 5)[0] == 255 && px(6, 7)[0] == 255 && px(4, 5)[0] == 0);
    fp_disable(c, FP_SCISSOR_TEST);
    /* far outside: nothing, no error, in bounds */
    fp_clear(c, FP_COLOR_BUFFER_BIT);
    r.x = 2147483647 - 5; r.y = 0; r.width = 100; r.height = 2;
    fp_draw_fragments(c, &r);
    r.x = -2147483647 - 1; r.y = -2147483647 - 1; r.width = FP_MAX_SIZE; r.height = FP_MAX_SIZE;
    r.coverage = NULL;
    fp_draw_fragments(c, &r);
    CHECK(count_lit() == 0 && fp_get_error(c) == FP_NO_ERROR && guards_clean());
    /* errors: nothing drawn */
    r.x = 0; r.y = 0; r.width = -1; r.height = 2;
    fp_draw_fragments(c, &r);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);
    r.width = FP_MAX_SIZE + 1;
    fp_draw_fragments(c, &r);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);
    r.width = 2; r.height = -5;
    fp_draw_fragments(c, &r);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);
    fp_draw_fragments(c, NULL);
    CHECK(fp_get_error(c) == FP_INVALID_VALUE);
    CHECK(fp_get_error_message(c) != NULL);
    r.width = 0; r.height = 0;
    fp_draw_fragments(c, &r);
    CHECK(fp_get_error(c) == FP_NO_ERROR);
    r.width = 2; r.height = 2;
    fp_begin(c, FP_POINTS);
    fp_draw_fragments(c, &r);
    fp_end(c);
    CHECK(fp_get_error(c) == FP_INVALID_OPERATION);
    CHECK(count_lit() == 0 && guards_clean());
    fp_draw_fragments(NULL, &r);   /* ignored */
}

int main(void)
{
    fp_context *c;
    memset(mem, 0xee, sizeof mem);
    c = fp_context_create(IMG, W, H, W * 4, NULL);
    if (!c) { printf("FAIL: no context\n"); return 1; }
    raster_positions(c);
    fragments(c);
    fp_context_destroy(c);
    printf("%s\n", fails ? "FAILED" : "ok: raster position and fragments at window pixels");
    return fails != 0;
}
