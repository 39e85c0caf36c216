/*
 * test_normalize.c - FP_NORMALIZE (GL_NORMALIZE): with it enabled, lighting
 * sees unit normals whatever the lengths the program gives, so an image
 * drawn with scaled normals equals the image drawn with unit normals.
 *
 * A curved patch (16x16 quads, normals of a sphere cap, one directional and
 * one positional light with specular) is rendered in every shading mode
 * (flat, Gouraud, Phong, fast Phong) with
 *   A. unit normals (the reference),
 *   B. the same normals scaled per vertex by 0.25, 3, 0.001 or 1000
 *      (pattern over the grid, so lengths differ within every triangle:
 *      for Phong the interpolated direction changes too),
 *   C. unit normals and a modelview scaled by 0.5 (geometry drawn twice as
 *      large, so the image is the same; the inverse transpose makes the
 *      eye-space normals twice as long),
 * and asserted:
 *   - B and C with FP_NORMALIZE equal A within 1/255 per channel (the
 *     float rounding of the normalization), on every pixel, with the same
 *     coverage;
 *   - B and C without FP_NORMALIZE differ from A by more than 16/255 on
 *     many pixels (the check above is not vacuous), except C in Phong and
 *     fast Phong, which normalize per pixel: a uniform scale of every
 *     normal changes nothing there, and C equals A within 1/255;
 *   - fp_is_enabled reports the enable.
 */
#include "fastphong.h"
#include "fptest.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 128
#define H 128
#define G 16

static const float len_pattern[4] = { 0.25f, 3.0f, 0.001f, 1000.0f };

static void draw_patch(fp_context *ctx, int scaled_normals, float geom_scale)
{
    int i, j, k;
    fp_begin(ctx, FP_TRIANGLES);
    for (j = 0; j < G; j++)
        for (i = 0; i < G; i++) {
            static const int corner[6][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 },
                                              { 0, 0 }, { 1, 1 }, { 0, 1 } };
            for (k = 0; k < 6; k++) {
                int a = i + corner[k][0], b = j + corner[k][1];
                float x = -1.0f + 2.0f * a / G, y = -1.0f + 2.0f * b / G;
                float nx = 0.55f * x, ny = 0.55f * y, nz;
                float l = 1.0f;
                nz = sqrtf(1.0f - nx * nx - ny * ny);
                if (scaled_normals) l = len_pattern[(a + 2 * b) % 4];
                fp_normal3f(ctx, nx * l, ny * l, nz * l);
                fp_vertex3f(ctx, x * geom_scale, y * geom_scale, -0.3f * (x * x + y * y) * geom_scale);
            }
        }
    fp_end(ctx);
}

/* variant: 0 A (unit), 1 B (scaled normals), 2 C (scaled modelview) */
static void render(fp_enum shade, int variant, int normalize, uint8_t *out)
{
    fp_context *ctx = fp_context_create(NULL, W, H, 0, NULL);
    float dir[4] = { 0.3f, 0.5f, 1.0f, 0.0f }, pos[4] = { -2.0f, 1.0f, 3.0f, 1.0f };
    float white[4] = { 1, 1, 1, 1 }, warm[4] = { 0.6f, 0.4f, 0.3f, 1 };
    float mat[4] = { 0.5f, 0.55f, 0.6f, 1 }, spec[4] = { 0.6f, 0.6f, 0.6f, 1 };
    if (!ctx) { fprintf(stderr, "fp_context_create failed\n"); exit(1); }
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_ortho(ctx, -1.1, 1.1, -1.1, 1.1, -3, 3);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_load_identity(ctx);
    fp_enable(ctx, FP_LIGHTING);
    fp_enable(ctx, FP_LIGHT0);
    fp_enable(ctx, (FP_LIGHT0 + 1));
    fp_lightfv(ctx, FP_LIGHT0, FP_POSITION, dir);
    fp_lightfv(ctx, FP_LIGHT0, FP_DIFFUSE, white);
    fp_lightfv(ctx, FP_LIGHT0, FP_SPECULAR, white);
    fp_lightfv(ctx, (FP_LIGHT0 + 1), FP_POSITION, pos);
    fp_lightfv(ctx, (FP_LIGHT0 + 1), FP_DIFFUSE, warm);
    fp_lightfv(ctx, (FP_LIGHT0 + 1), FP_SPECULAR, warm);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_AMBIENT_AND_DIFFUSE, mat);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_SPECULAR, spec);
    fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, 16.0f);
    fp_enable(ctx, FP_DEPTH_TEST);
    fp_shade_model(ctx, shade);
    if (normalize) fp_enable(ctx, FP_NORMALIZE);
    FPT_CHECK(fp_is_enabled(ctx, FP_NORMALIZE) == (normalize != 0), "fp_is_enabled(FP_NORMALIZE)");
    fp_clear_color(ctx, 0, 0, 0, 0);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    if (variant == 2) fp_scalef(ctx, 0.5f, 0.5f, 0.5f);
    draw_patch(ctx, variant == 1, variant == 2 ? 2.0f : 1.0f);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "GL error");
    memcpy(out, fp_color_buffer(ctx, NULL, NULL, NULL), (size_t)W * H * 4);
    fp_context_destroy(ctx);
}

/* max channel difference; *big = pixels differing by more than 16;
 * *cov = pixels covered in one and not the other (alpha) */
static int compare(const uint8_t *a, const uint8_t *b, long *big, long *cov)
{
    int i, k, mx = 0;
    *big = 0; *cov = 0;
    for (i = 0; i < W * H; i++) {
        int m = 0;
        if ((a[4 * i + 3] != 0) != (b[4 * i + 3] != 0)) (*cov)++;
        for (k = 0; k < 3; k++) {
            int d = abs((int)a[4 * i + k] - (int)b[4 * i + k]);
            if (d > m) m = d;
        }
        if (m > 16) (*big)++;
        if (m > mx) mx = m;
    }
    return mx;
}

int main(void)
{
    static const fp_enum shades[4] = { FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG };
    static const char *names[4] = { "flat", "gouraud", "phong", "fastphong" };
    static const char *vnames[3] = { "", "normals scaled 0.25..1000", "modelview scaled 0.5" };
    static uint8_t ref[W * H * 4], img[W * H * 4];
    int si, v, n;
    long lit = 0;

    for (si = 0; si < 4; si++) {
        int i;
        render(shades[si], 0, 0, ref);
        for (i = 0, lit = 0; i < W * H; i++) lit += ref[4 * i + 3] != 0;
        FPT_CHECK(lit > W * H / 2, "%s: only %ld pixels drawn", names[si], lit);
        for (v = 1; v <= 2; v++)
            for (n = 1; n >= 0; n--) {
                long big, cov;
                int mx;
                render(shades[si], v, n, img);
                mx = compare(ref, img, &big, &cov);
                printf("%-9s %-26s FP_NORMALIZE %s: max |diff| %3d/255, %5ld pixels > 16/255, "
                       "coverage differs on %ld\n", names[si], vnames[v], n ? "on " : "off", mx,
                       big, cov);
                FPT_CHECK(cov == 0, "%s, %s: coverage differs on %ld pixels", names[si],
                          vnames[v], cov);
                if (n)
                    FPT_CHECK(mx <= 1, "%s, %s, FP_NORMALIZE on: differs from unit normals by "
                              "%d/255 (%ld pixels by more than 16/255)", names[si], vnames[v],
                              mx, big);
                else if (v == 2 && (shades[si] == FP_PHONG || shades[si] == FP_FASTPHONG))
                    /* per-pixel modes normalize the interpolated normal: a
                     * uniform scale changes nothing even without the enable */
                    FPT_CHECK(mx <= 1, "%s, %s, FP_NORMALIZE off: differs from unit normals "
                              "by %d/255", names[si], vnames[v], mx);
                else
                    FPT_CHECK(big > lit / 20, "%s, %s, FP_NORMALIZE off: only %ld pixels "
                              "differ from unit normals by more than 16/255: the scene does "
                              "not show normalization", names[si], vnames[v], big);
            }
    }
    return fpt_finish("test_normalize");
}
