/*
 * test_depth_ties.c - coincident triangles: a triangle drawn again at
 * exactly the same depths (same vertices, same order) fails LESS and
 * GREATER and passes LEQUAL and GEQUAL (GL: the depth test compares with
 * the stored value; equal is not less).
 *
 * For every shading kind (flat, Gouraud, Phong, fast Phong; lit), both
 * projections (so both the affine and the perspective span entries), with
 * fast paths on and off (fp_set_fast_paths: the span table's shortcuts and
 * the generic span function), triangle A (red material) then triangle B
 * (green material) are drawn over each other on a tilted plane (depth
 * varies across it).  Asserted, byte for byte:
 *   - LESS, GREATER and NOTEQUAL: colour and depth buffers equal those of
 *     A drawn alone; B's covered pixels are all depth-rejected;
 *   - LEQUAL and GEQUAL: colour equals B drawn alone, depth equals A alone;
 *     B writes every covered pixel;
 *   - the same with the depth mask off for the second draw (the generic
 *     path): LESS keeps A, LEQUAL takes B;
 *   - the fast context selects a non-generic span for LESS with depth
 *     writes (so the shortcut is what is tested) and the fast and generic
 *     contexts give identical buffers.
 */
#include "fastphong.h"
#include "fptest.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 80

typedef struct {
    fp_enum shade;
    int persp;
    int fast;
    fp_enum func;
    int mask_second;   /* depth writes while drawing B */
} cfg;

static const float red[4] = { 0.9f, 0.1f, 0.1f, 1.0f };
static const float green[4] = { 0.1f, 0.8f, 0.2f, 1.0f };

static fp_context *make(const cfg *c)
{
    fp_context *ctx = fp_context_create(NULL, W, H, 0, NULL);
    float lpos[4] = { 0.3f, 0.4f, 1.0f, 0.0f }, white[4] = { 1, 1, 1, 1 };
    if (!ctx) return NULL;
    fp_set_fast_paths(ctx, c->fast);
    fp_matrix_mode(ctx, FP_PROJECTION);
    if (c->persp) fp_perspective(ctx, 50.0, (double)W / H, 1.0, 10.0);
    else fp_ortho(ctx, -1.6, 1.6, -1.2, 1.2, 1.0, 10.0);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_clear_color(ctx, 0.0f, 0.0f, 0.3f, 1.0f);
    fp_clear_depth(ctx, (c->func == FP_GREATER || c->func == FP_GEQUAL) ? 0.0 : 1.0);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_enable(ctx, FP_DEPTH_TEST);
    fp_depth_func(ctx, c->func);
    fp_shade_model(ctx, c->shade);
    fp_enable(ctx, FP_LIGHTING);
    fp_enable(ctx, FP_LIGHT0);
    fp_lightfv(ctx, FP_LIGHT0, FP_POSITION, lpos);
    fp_lightfv(ctx, FP_LIGHT0, FP_DIFFUSE, white);
    fp_lightfv(ctx, FP_LIGHT0, FP_SPECULAR, white);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_SPECULAR, white);
    fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, 12.0f);
    return ctx;
}

/* A triangle on a tilted plane, curved normals (so Phong and fast Phong
 * vary across it). */
static void tri(fp_context *ctx, const float *diffuse)
{
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_AMBIENT_AND_DIFFUSE, diffuse);
    fp_begin(ctx, FP_TRIANGLES);
    fp_normal3f(ctx, -0.3f, -0.2f, 0.93f); fp_vertex3f(ctx, -1.1f, -0.9f, -3.0f);
    fp_normal3f(ctx, 0.35f, -0.1f, 0.93f); fp_vertex3f(ctx, 1.2f, -0.6f, -4.5f);
    fp_normal3f(ctx, 0.0f, 0.4f, 0.92f);   fp_vertex3f(ctx, -0.2f, 1.0f, -3.6f);
    fp_end(ctx);
}

typedef struct {
    uint8_t c[W * H * 4];
    uint32_t z[W * H];
    fp_frame_stats st;     /* of the last draw only */
    const char *span;      /* span name while drawing the last triangle */
} image;

static void grab(fp_context *ctx, image *im)
{
    memcpy(im->c, fp_color_buffer(ctx, NULL, NULL, NULL), sizeof im->c);
    memcpy(im->z, fp_depth_buffer(ctx), sizeof im->z);
}

/* which: 1 A alone, 2 B alone, 3 A then B */
static int render(const cfg *c, int which, image *im)
{
    fp_context *ctx = make(c);
    if (!ctx) return 0;
    if (which & 1) tri(ctx, red);
    fp_reset_stats(ctx);
    if (which & 2) {
        if (which == 3 && !c->mask_second) fp_depth_mask(ctx, 0);
        tri(ctx, green);
    }
    fp_get_stats(ctx, &im->st);
    im->span = fp_current_span_name(ctx);
    grab(ctx, im);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "GL error");
    fp_context_destroy(ctx);
    return 1;
}

static const char *func_name(fp_enum f)
{
    switch (f) {
    case FP_LESS: return "LESS";
    case FP_LEQUAL: return "LEQUAL";
    case FP_GREATER: return "GREATER";
    case FP_GEQUAL: return "GEQUAL";
    case FP_NOTEQUAL: return "NOTEQUAL";
    default: return "?";
    }
}

static const char *shade_name(fp_enum s)
{
    switch (s) {
    case FP_FLAT: return "flat";
    case FP_SMOOTH: return "gouraud";
    case FP_PHONG: return "phong";
    default: return "fastphong";
    }
}

int main(void)
{
    static const fp_enum shades[4] = { FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG };
    static const fp_enum funcs[5] = { FP_LESS, FP_LEQUAL, FP_GREATER, FP_GEQUAL, FP_NOTEQUAL };
    static image A, B, AB, ABfast;
    int si, persp, fi, fast, mask, cases = 0, shortcut_seen = 0;

    for (si = 0; si < 4; si++)
        for (persp = 0; persp < 2; persp++)
            for (fi = 0; fi < 5; fi++)
                for (mask = 1; mask >= 0; mask--)
                    for (fast = 1; fast >= 0; fast--) {
        cfg c;
        int keep_first, i, bad_c = 0, bad_z = 0;
        long covered;
        char what[128];
        if (!mask && funcs[fi] != FP_LESS && funcs[fi] != FP_LEQUAL) continue;
        c.shade = shades[si]; c.persp = persp; c.fast = fast; c.func = funcs[fi];
        c.mask_second = mask;
        snprintf(what, sizeof what, "%s %s %s, depth mask %s for the second, fast paths %s",
                 shade_name(c.shade), persp ? "perspective" : "ortho", func_name(c.func),
                 mask ? "on" : "off", fast ? "on" : "off");
        if (!render(&c, 1, &A) || !render(&c, 2, &B) || !render(&c, 3, &AB)) {
            FPT_CHECK(0, "%s: fp_context_create failed", what);
            continue;
        }
        cases++;
        keep_first = c.func == FP_LESS || c.func == FP_GREATER || c.func == FP_NOTEQUAL;
        covered = (long)AB.st.covered;
        FPT_CHECK(covered > 1000, "%s: only %ld pixels covered", what, covered);
        for (i = 0; i < W * H; i++) {
            const uint8_t *want = keep_first ? &A.c[4 * i] : &B.c[4 * i];
            if (memcmp(&AB.c[4 * i], want, 4)) bad_c++;
            if (AB.z[i] != A.z[i]) bad_z++;
        }
        FPT_CHECK(bad_c == 0, "%s: %d pixels are not %s's colour (second triangle %s)", what,
                  bad_c, keep_first ? "the first triangle" : "the second triangle",
                  keep_first ? "overwrote the first at equal depth"
                             : "rejected at equal depth");
        FPT_CHECK(bad_z == 0, "%s: %d depths differ from the first triangle's", what, bad_z);
        if (keep_first)
            FPT_CHECK(AB.st.depth_rejected == AB.st.covered && AB.st.pixels_written == 0,
                      "%s: second triangle: covered %llu, depth-rejected %llu, written %llu",
                      what, (unsigned long long)AB.st.covered,
                      (unsigned long long)AB.st.depth_rejected,
                      (unsigned long long)AB.st.pixels_written);
        else
            FPT_CHECK(AB.st.depth_rejected == 0 && AB.st.pixels_written == AB.st.covered,
                      "%s: second triangle: covered %llu, depth-rejected %llu, written %llu",
                      what, (unsigned long long)AB.st.covered,
                      (unsigned long long)AB.st.depth_rejected,
                      (unsigned long long)AB.st.pixels_written);
        /* the two triangles must look different, or the test sees nothing */
        FPT_CHECK(memcmp(A.c, B.c, sizeof A.c) != 0, "%s: A and B render alike", what);
        if (fast) {
            ABfast = AB;
            if (mask && c.func == FP_LESS) {
                FPT_CHECK(strcmp(AB.span, "generic") != 0,
                          "%s: fast context uses the generic span", what);
                shortcut_seen += strcmp(AB.span, "generic") != 0;
            }
        } else {
            FPT_CHECK(strcmp(AB.span, "generic") == 0, "%s: span %s", what, AB.span);
            FPT_CHECK(memcmp(AB.c, ABfast.c, sizeof AB.c) == 0 &&
                      memcmp(AB.z, ABfast.z, sizeof AB.z) == 0,
                      "%s: fast and generic paths differ", what);
        }
    }
    printf("%d cases (4 shadings x 2 projections x 5 depth funcs, LESS/LEQUAL also without "
           "depth writes, fast paths on and off); LESS fast span checked in %d\n", cases,
           shortcut_seen);
    FPT_CHECK(cases == 4 * 2 * (5 + 2) * 2, "%d cases run", cases);
    FPT_CHECK(shortcut_seen == 8, "LESS shortcut span in %d of 8 cases", shortcut_seen);
    return fpt_finish("test_depth_ties");
}
