/*
 * test_fastpath.c - the span table's fast paths (funit.c) against the
 * generic span function: the same scenes rendered with fast paths (default)
 * and with fp_set_fast_paths(ctx, 0) give byte-identical colour and depth
 * buffers and identical frame statistics.
 *
 * Scenes: a lit sphere drawn as FP_QUAD_STRIPs plus overlapping triangles
 * that cut into it; every combination of shading (flat, Gouraud lit and
 * unlit, Phong, fast Phong with and without specular, fast Phong about the
 * vertex), depth (LESS, LEQUAL, off, GREATER, LESS without depth writes),
 * projection (perspective, orthographic), colour material, two-sided
 * lighting with culling off, one light, three (directional, positional
 * with attenuation, a local viewer: the SIMD exact-Phong span's) or four
 * (and a spot, which the scalar span takes).  The sphere's lower half goes
 * through fp_draw_elements, whose vertex phase is the SIMD one
 * (vertex_simd.h) with fast paths and the scalar one without (asserted
 * per state), so the comparison covers the SIMD vertices in every
 * lighting variant they take.
 *
 * So that the comparison cannot pass trivially, the test asserts that the
 * fast context selects a non-generic span function for the common states
 * (LESS for every kind, depth off for flat and Gouraud), both through
 * fp_current_span_name() and the derived table entries for affine and
 * perspective triangles, that the generic context selects "generic" for all,
 * and that every image has many written pixels and many distinct colours.
 * With the polygon stipple on (check_stipple) both contexts take the
 * per-fragment path; their images must still be identical and equal the
 * unstippled image under the mask.
 */
#include "context.h"
#include "fptest.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI_ 3.14159265358979323846
#define IW 160
#define IH 160

typedef struct {
    fp_enum shade;
    int lit;
    int depth;     /* 0 off, 1 LESS, 2 LEQUAL, 3 GREATER, 4 LESS no write */
    int persp, cm, two, lights, spec, vertex_quad;
} config;

static const char *const depth_names[] = { "off", "LESS", "LEQUAL", "GREATER", "LESS-nowrite" };

static const char *shade_name(fp_enum s, int lit)
{
    switch (s) {
    case FP_FLAT: return lit ? "flat" : "flat-unlit";
    case FP_SMOOTH: return lit ? "gouraud" : "smooth-unlit";
    case FP_PHONG: return "phong";
    default: return "fastphong";
    }
}

static void set_state(fp_context *ctx, const config *c)
{
    static const float white[4] = { 1, 1, 1, 1 };
    float v4[4];
    int i;
    fp_viewport(ctx, 0, 0, IW, IH);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_load_identity(ctx);
    if (c->persp) fp_frustum(ctx, -0.45, 0.45, -0.45, 0.45, 1.0, 10.0);
    else fp_ortho(ctx, -1.6, 1.6, -1.6, 1.6, 1.0, 10.0);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_load_identity(ctx);

    for (i = 0; i < FP_MAX_LIGHTS; i++) fp_disable(ctx, FP_LIGHT0 + i);
    fp_enable(ctx, FP_LIGHT0);
    v4[0] = -0.4f; v4[1] = 0.7f; v4[2] = 0.6f; v4[3] = 0.0f;
    fp_lightfv(ctx, FP_LIGHT0, FP_POSITION, v4);
    fp_lightfv(ctx, FP_LIGHT0, FP_DIFFUSE, white);
    fp_lightfv(ctx, FP_LIGHT0, FP_SPECULAR, white);
    if (c->lights > 1) {
        fp_enable(ctx, (FP_LIGHT0 + 1));
        v4[0] = 1.5f; v4[1] = -0.5f; v4[2] = -2.0f; v4[3] = 1.0f;
        fp_lightfv(ctx, (FP_LIGHT0 + 1), FP_POSITION, v4);
        v4[0] = 0.9f; v4[1] = 0.5f; v4[2] = 0.2f; v4[3] = 1.0f;
        fp_lightfv(ctx, (FP_LIGHT0 + 1), FP_DIFFUSE, v4);
        fp_lightfv(ctx, (FP_LIGHT0 + 1), FP_SPECULAR, v4);
        fp_lightf(ctx, (FP_LIGHT0 + 1), FP_LINEAR_ATTENUATION, 0.2f);
        fp_lightf(ctx, (FP_LIGHT0 + 1), FP_QUADRATIC_ATTENUATION, 0.05f);

        if (c->lights > 2) fp_enable(ctx, (FP_LIGHT0 + 2));   /* the spot */
        v4[0] = -1.0f; v4[1] = -1.0f; v4[2] = -1.5f; v4[3] = 1.0f;
        fp_lightfv(ctx, (FP_LIGHT0 + 2), FP_POSITION, v4);
        v4[0] = 0.8f; v4[1] = 1.6f; v4[2] = -2.5f; v4[3] = 0.0f;
        fp_lightfv(ctx, (FP_LIGHT0 + 2), FP_SPOT_DIRECTION, v4);
        fp_lightf(ctx, (FP_LIGHT0 + 2), FP_SPOT_CUTOFF, 35.0f);
        fp_lightf(ctx, (FP_LIGHT0 + 2), FP_SPOT_EXPONENT, 8.0f);
        v4[0] = 0.2f; v4[1] = 0.4f; v4[2] = 1.0f; v4[3] = 1.0f;
        fp_lightfv(ctx, (FP_LIGHT0 + 2), FP_DIFFUSE, v4);
        fp_lightfv(ctx, (FP_LIGHT0 + 2), FP_SPECULAR, v4);

        fp_enable(ctx, (FP_LIGHT0 + 3));
        v4[0] = 0.0f; v4[1] = -0.3f; v4[2] = 1.0f; v4[3] = 0.0f;
        fp_lightfv(ctx, (FP_LIGHT0 + 3), FP_POSITION, v4);
        v4[0] = 0.3f; v4[1] = 0.3f; v4[2] = 0.3f; v4[3] = 1.0f;
        fp_lightfv(ctx, (FP_LIGHT0 + 3), FP_DIFFUSE, v4);
        fp_lightfv(ctx, (FP_LIGHT0 + 3), FP_AMBIENT, v4);
        v4[0] = v4[1] = v4[2] = 0.0f;
        fp_lightfv(ctx, (FP_LIGHT0 + 3), FP_SPECULAR, v4);
    }
    fp_light_modeli(ctx, FP_LIGHT_MODEL_LOCAL_VIEWER, c->lights > 1);
    fp_light_modeli(ctx, FP_LIGHT_MODEL_TWO_SIDE, c->two);

    v4[0] = 0.25f; v4[1] = 0.2f; v4[2] = 0.15f; v4[3] = 1.0f;
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_AMBIENT, v4);
    v4[0] = 0.6f; v4[1] = 0.55f; v4[2] = 0.8f; v4[3] = 0.9f;
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_DIFFUSE, v4);
    v4[0] = v4[1] = v4[2] = c->spec ? 0.8f : 0.0f; v4[3] = 1.0f;
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_SPECULAR, v4);
    fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, 30.0f);
    if (c->two) {
        v4[0] = 0.9f; v4[1] = 0.3f; v4[2] = 0.2f; v4[3] = 1.0f;
        fp_materialfv(ctx, FP_BACK, FP_DIFFUSE, v4);
        fp_materialf(ctx, FP_BACK, FP_SHININESS, 8.0f);
    }
    if (c->cm) {
        fp_color_material(ctx, FP_FRONT, c->spec && c->lights > 1 ? FP_SPECULAR
                                          : FP_AMBIENT_AND_DIFFUSE);
        fp_enable(ctx, FP_COLOR_MATERIAL);
    } else {
        fp_disable(ctx, FP_COLOR_MATERIAL);
    }
    if (c->lit) fp_enable(ctx, FP_LIGHTING); else fp_disable(ctx, FP_LIGHTING);
    fp_enable(ctx, FP_NORMALIZE);
    fp_shade_model(ctx, c->shade);
    fp_quadratic(ctx, c->vertex_quad ? FP_QUADRATIC_TAYLOR_VERTEX : FP_QUADRATIC_TAYLOR_CENTROID);
    if (c->two) fp_disable(ctx, FP_CULL_FACE); else fp_enable(ctx, FP_CULL_FACE);
    fp_clear_color(ctx, 0.05f, 0.1f, 0.15f, 1.0f);
    fp_depth_mask(ctx, 1);
    switch (c->depth) {
    case 0: fp_disable(ctx, FP_DEPTH_TEST); fp_clear_depth(ctx, 1.0); break;
    case 1: fp_enable(ctx, FP_DEPTH_TEST); fp_depth_func(ctx, FP_LESS); fp_clear_depth(ctx, 1.0); break;
    case 2: fp_enable(ctx, FP_DEPTH_TEST); fp_depth_func(ctx, FP_LEQUAL); fp_clear_depth(ctx, 1.0); break;
    case 3: fp_enable(ctx, FP_DEPTH_TEST); fp_depth_func(ctx, FP_GREATER); fp_clear_depth(ctx, 0.0); break;
    default: fp_enable(ctx, FP_DEPTH_TEST); fp_depth_func(ctx, FP_LESS); fp_clear_depth(ctx, 1.0); break;
    }
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    if (c->depth == 4) {
        /* a depth image to test against, then no writes */
        fp_begin(ctx, FP_TRIANGLES);
        fp_normal3f(ctx, 0, 0, 1);
        fp_color3f(ctx, 0.5f, 0.5f, 0.5f);
        fp_vertex3f(ctx, -3, -3, -4.8f);
        fp_vertex3f(ctx, 3, -3, -4.1f);
        fp_vertex3f(ctx, 0, 3, -4.5f);
        fp_end(ctx);
        fp_depth_mask(ctx, 0);
    }
}

static void draw_scene(fp_context *ctx)
{
    enum { stacks = 14, slices = 22, rows = stacks / 2 + 2 };
    static float pos[rows * (slices + 1) * 3], nrm[rows * (slices + 1) * 3];
    static float col[rows * (slices + 1) * 4];
    static unsigned idx[(rows - 2) * slices * 6];
    int i, j, n = 0;
    /* sphere of radius 1 at (0,0,-4): the upper half in immediate mode,
     * the lower half through fp_draw_elements' vertex phase (the SIMD one
     * with fast paths), from an array of 9 rows of 23 vertices (207: not a
     * multiple of 4 or 8, and the first row unused) */
    for (i = 0; i < rows; i++)
        for (j = 0; j <= slices; j++) {
            double t = PI_ / 2 - PI_ * (stacks / 2 - 1 + i) / stacks, p = 2 * PI_ * j / slices;
            int v = i * (slices + 1) + j;
            float nx = (float)(cos(t) * cos(p)), ny = (float)sin(t), nz = (float)(cos(t) * sin(p));
            nrm[3 * v] = nx; nrm[3 * v + 1] = ny; nrm[3 * v + 2] = nz;
            pos[3 * v] = nx; pos[3 * v + 1] = ny; pos[3 * v + 2] = nz - 4.0f;
            col[4 * v] = 0.5f + 0.5f * nx; col[4 * v + 1] = 0.5f + 0.5f * ny;
            col[4 * v + 2] = 0.5f + 0.5f * nz; col[4 * v + 3] = 0.8f;
            if (i >= 1 && i + 1 < rows && j < slices) {
                unsigned a = (unsigned)v, b = a + 1, c = a + slices + 1, d = c + 1;
                idx[n++] = a; idx[n++] = c; idx[n++] = b;
                idx[n++] = b; idx[n++] = c; idx[n++] = d;
            }
        }
    fp_draw_elements(ctx, FP_TRIANGLES, rows * (slices + 1), pos, nrm, col, n, idx);
    for (i = 0; i < stacks / 2; i++) {
        double t0 = PI_ / 2 - PI_ * i / stacks, t1 = PI_ / 2 - PI_ * (i + 1) / stacks;
        fp_begin(ctx, FP_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            double p = 2 * PI_ * j / slices;
            int k;
            for (k = 0; k < 2; k++) {
                double t = k ? t1 : t0;
                float nx = (float)(cos(t) * cos(p)), ny = (float)sin(t), nz = (float)(cos(t) * sin(p));
                fp_normal3f(ctx, nx, ny, nz);
                fp_color4f(ctx, 0.5f + 0.5f * nx, 0.5f + 0.5f * ny, 0.5f + 0.5f * nz, 0.8f);
                fp_vertex3f(ctx, nx, ny, nz - 4.0f);
            }
        }
        fp_end(ctx);
    }
    /* overlapping triangles cutting through the sphere and each other */
    fp_begin(ctx, FP_TRIANGLES);
    for (i = 0; i < 6; i++) {
        double a = i * 1.0471975511965976;
        float cx = (float)(0.8 * cos(a)), cy = (float)(0.8 * sin(a));
        fp_color3f(ctx, 1.0f, 0.2f + 0.13f * i, 0.1f);
        fp_normal3f(ctx, (float)cos(a), (float)sin(a), 1.0f);
        fp_vertex3f(ctx, cx - 0.45f, cy - 0.3f, -3.0f - 0.3f * i);
        fp_color3f(ctx, 0.1f, 1.0f, 0.2f + 0.1f * i);
        fp_normal3f(ctx, -(float)sin(a), (float)cos(a), 0.7f);
        fp_vertex3f(ctx, cx + 0.45f, cy - 0.2f, -4.5f + 0.2f * i);
        fp_color3f(ctx, 0.2f, 0.3f, 1.0f);
        fp_normal3f(ctx, 0.2f, -0.3f, 1.0f);
        fp_vertex3f(ctx, cx + 0.05f, cy + 0.45f, -3.8f);
        /* and the same one wound the other way, slightly behind */
        fp_vertex3f(ctx, cx + 0.05f, cy + 0.45f, -3.85f);
        fp_vertex3f(ctx, cx + 0.45f, cy - 0.2f, -4.55f + 0.2f * i);
        fp_vertex3f(ctx, cx - 0.45f, cy - 0.3f, -3.05f - 0.3f * i);
    }
    fp_end(ctx);
}

static int distinct_colours(fp_context *ctx)
{
    static uint8_t bits[1 << 21];
    static uint32_t set[IW * IH];
    int n = 0, i, w, h, stride;
    const uint8_t *b = fp_color_buffer(ctx, &w, &h, &stride);
    for (i = 0; i < w * h; i++) {
        uint32_t c = (uint32_t)b[4 * i] | (uint32_t)b[4 * i + 1] << 8 | (uint32_t)b[4 * i + 2] << 16;
        if (!(bits[c >> 3] & (1u << (c & 7)))) {
            bits[c >> 3] |= (uint8_t)(1u << (c & 7));
            set[n++] = c;
        }
    }
    for (i = 0; i < n; i++) bits[set[i] >> 3] = 0;
    return n;
}

/* Totals over the renders, for the final assertions. */
static struct {
    long renders, identical, fast_named, total_written, vertex_simd_lit;
    int min_colours;
} T = { 0, 0, 0, 0, 0, 1 << 30 };

/* Render the scene in state c with and without fast paths and compare. */
static void check_config(fp_context *fast, fp_context *gen, const config *cf)
{
    const config c = *cf;
    fp_frame_stats sf, sg;
    const char *nf, *ng;
    int common;
    size_t bytes = (size_t)IW * IH * 4;

    set_state(fast, &c);
    set_state(gen, &c);
    fp_reset_stats(fast);
    fp_reset_stats(gen);
    draw_scene(fast);
    draw_scene(gen);
    T.renders++;
    FPT_CHECK(fp_get_error(fast) == FP_NO_ERROR && fp_get_error(gen) == FP_NO_ERROR,
              "GL error in %s", shade_name(c.shade, c.lit));

    nf = fp_current_span_name(fast);
    ng = fp_current_span_name(gen);
    common = c.depth == 1 || (c.depth == 0 && (c.shade == FP_FLAT || c.shade == FP_SMOOTH ||
                                               !c.lit));
    if (common) {
        /* white box: both the affine and the perspective entry */
        const fp_derived *d = &fast->derived;
        int s = d->spec[0];
        FPT_CHECK(strcmp(nf, "generic") != 0 && strcmp(d->span[0][s]->name, "generic") != 0 &&
                  strcmp(d->span[1][s]->name, "generic") != 0,
                  "%s depth %s: fast context uses %s / %s / %s", shade_name(c.shade, c.lit),
                  depth_names[c.depth], nf, d->span[0][s]->name, d->span[1][s]->name);
        T.fast_named++;
    }
    {
        /* the vertex phase: SIMD with fast paths (simd.c's
         * fp_simd_vertices) unless a spot light (lights 4) meets per-vertex
         * lighting, scalar without */
        int vlit = c.lit && (c.shade == FP_FLAT || c.shade == FP_SMOOTH);
        int simd = fp_get_simd(fast) != FP_SIMD_SCALAR && !(vlit && c.lights > 2);
        FPT_CHECK((fast->derived.vertices != fp_geom_vertices) == simd,
                  "%s cm %d lights %d: vertex function %s, expected %s",
                  shade_name(c.shade, c.lit), c.cm, c.lights,
                  fast->derived.vertices == fp_geom_vertices ? "scalar" : "SIMD",
                  simd ? "SIMD" : "scalar");
        FPT_CHECK(gen->derived.vertices == fp_geom_vertices,
                  "fast paths disabled but a SIMD vertex function");
        if (simd && vlit) T.vertex_simd_lit++;
    }
    FPT_CHECK(strcmp(ng, "generic") == 0 && strcmp(gen->derived.span[0][0]->name, "generic") == 0 &&
              strcmp(gen->derived.span[1][1]->name, "generic") == 0,
              "fast paths disabled but span %s", ng);

    fp_get_stats(fast, &sf);
    fp_get_stats(gen, &sg);
    {
        int same_c = memcmp(fp_color_buffer(fast, NULL, NULL, NULL),
                            fp_color_buffer(gen, NULL, NULL, NULL), bytes) == 0;
        int same_z = memcmp(fp_depth_buffer(fast), fp_depth_buffer(gen),
                            (size_t)IW * IH * sizeof(uint32_t)) == 0;
        int same_s = sf.pixels_written == sg.pixels_written &&
                     sf.depth_rejected == sg.depth_rejected && sf.covered == sg.covered &&
                     sf.visited == sg.visited &&
                     sf.fastphong_fallbacks == sg.fastphong_fallbacks;
        int ncol = distinct_colours(fast);
        if (!(same_c && same_z && same_s)) {
            int i, diff = 0;
            const uint8_t *a = fp_color_buffer(fast, NULL, NULL, NULL);
            const uint8_t *b = fp_color_buffer(gen, NULL, NULL, NULL);
            for (i = 0; i < IW * IH * 4; i++) diff += a[i] != b[i];
            fprintf(stderr, "%s depth %s persp %d cm %d two %d lights %d spec %d vq %d "
                    "(span %s): colour %s (%d bytes differ), depth %s, stats %s\n",
                    shade_name(c.shade, c.lit), depth_names[c.depth], c.persp, c.cm, c.two,
                    c.lights, c.spec, c.vertex_quad, nf, same_c ? "same" : "DIFFERENT", diff,
                    same_z ? "same" : "DIFFERENT", same_s ? "same" : "DIFFERENT");
        } else {
            T.identical++;
        }
        FPT_CHECK(same_c && same_z && same_s, "fast and generic images differ");
        FPT_CHECK(sf.pixels_written > 4000, "%s depth %s: only %llu pixels written",
                  shade_name(c.shade, c.lit), depth_names[c.depth],
                  (unsigned long long)sf.pixels_written);
        if (ncol < T.min_colours) T.min_colours = ncol;
        if (ncol < 16)
            fprintf(stderr, "few colours (%d): %s depth %s persp %d cm %d two %d lights %d "
                    "spec %d\n", ncol, shade_name(c.shade, c.lit), depth_names[c.depth],
                    c.persp, c.cm, c.two, c.lights, c.spec);
        T.total_written += (long)sf.pixels_written;
    }
}

/* The polygon stipple (fp_polygon_stipple) in state cf: with it on, both
 * contexts draw through fragment.c's per-fragment path, and their images,
 * depth and statistics must still be identical; each stippled image must
 * equal, pixel by pixel, the unstippled one (drawn on the fast paths)
 * where the mask's bit is set and the image of an all-zero mask (the
 * clears) where it is not, colour and depth.  Returns 1 when all hold. */
static int check_stipple(fp_context *fast, fp_context *gen, const config *cf)
{
    static uint8_t col[3][IW * IH * 4];
    static uint32_t dep[3][IW * IH];
    uint8_t mask[128], zero[128];
    fp_frame_stats sf, sg;
    int k, x, y, ok = 1;
    for (k = 0; k < 128; k++) mask[k] = (uint8_t)(0x5a ^ (k * 29 + (k >> 3)));
    memset(zero, 0, sizeof zero);
    for (k = 0; k < 3; k++) {   /* unstippled, all-zero mask, mask */
        set_state(fast, cf);
        if (k) {
            fp_polygon_stipple(fast, k == 1 ? zero : mask);
            fp_enable(fast, FP_POLYGON_STIPPLE);
        }
        draw_scene(fast);
        memcpy(col[k], fp_color_buffer(fast, NULL, NULL, NULL), sizeof col[k]);
        memcpy(dep[k], fp_depth_buffer(fast), sizeof dep[k]);
        fp_disable(fast, FP_POLYGON_STIPPLE);
    }
    set_state(fast, cf);
    set_state(gen, cf);
    fp_polygon_stipple(fast, mask);
    fp_polygon_stipple(gen, mask);
    fp_enable(fast, FP_POLYGON_STIPPLE);
    fp_enable(gen, FP_POLYGON_STIPPLE);
    fp_reset_stats(fast);
    fp_reset_stats(gen);
    draw_scene(fast);
    draw_scene(gen);
    fp_get_stats(fast, &sf);
    fp_get_stats(gen, &sg);
    ok &= fp_get_error(fast) == FP_NO_ERROR && fp_get_error(gen) == FP_NO_ERROR;
    ok &= memcmp(fp_color_buffer(fast, NULL, NULL, NULL), fp_color_buffer(gen, NULL, NULL, NULL),
                 sizeof col[0]) == 0;
    ok &= memcmp(fp_depth_buffer(fast), fp_depth_buffer(gen), sizeof dep[0]) == 0;
    ok &= sf.pixels_written == sg.pixels_written && sf.stipple_rejected == sg.stipple_rejected &&
          sf.covered == sg.covered && sf.depth_rejected == sg.depth_rejected;
    ok &= sf.stipple_rejected > 1000 && sf.pixels_written > 1000;
    ok &= memcmp(fp_color_buffer(fast, NULL, NULL, NULL), col[2], sizeof col[2]) == 0;
    for (y = 0; y < IH; y++)
        for (x = 0; x < IW; x++) {
            int on = (mask[4 * (y % 32) + (x % 32) / 8] >> (7 - x % 8)) & 1, i = y * IW + x;
            ok &= memcmp(col[2] + 4 * i, col[on ? 0 : 1] + 4 * i, 4) == 0 &&
                  dep[2][i] == dep[on ? 0 : 1][i];
        }
    fp_disable(fast, FP_POLYGON_STIPPLE);
    fp_disable(gen, FP_POLYGON_STIPPLE);
    if (!ok)
        fprintf(stderr, "stipple: %s depth %s lights %d spec %d: stippled images differ\n",
                shade_name(cf->shade, cf->lit), depth_names[cf->depth], cf->lights, cf->spec);
    return ok;
}

/* The states: the product of shading, depth, projection, specular and
 * fast Phong about the vertex (what fp_choose_span is keyed on) with the
 * lighting variants (colour material, two-sided, one light or four) that
 * apply.  Below FASTPHONG_TEST_SCALE 1 each state of the span key runs
 * with one of its lighting variants, in rotation per shading, so that
 * every span function still runs and every shading meets every variant. */
int main(void)
{
    static const fp_enum shades[] = { FP_FLAT, FP_FLAT, FP_SMOOTH, FP_SMOOTH, FP_PHONG,
                                      FP_FASTPHONG };
    static const int shade_lit[] = { 1, 0, 1, 0, 1, 1 };
    fp_context *fast = fp_context_create(NULL, IW, IH, 0, NULL);
    fp_context *gen = fp_context_create(NULL, IW, IH, 0, NULL);
    int si, depth, persp, cm, two, lights, spec, vq, reduced = fpt_scale() < 1.0;
    long rotation[6] = { 0 };
    long keys = 0;

    fp_set_fast_paths(gen, 0);
    for (si = 0; si < 6; si++)
        for (depth = 0; depth < 5; depth++)
            for (persp = 0; persp < 2; persp++)
                for (spec = 0; spec < 2; spec++)
                    for (vq = 0; vq < 2; vq++) {
        config v[12];   /* cm x two x lights */
        int nv = 0, i;
        /* prune: variations that do not apply */
        if (vq && shades[si] != FP_FASTPHONG) continue;
        if (!shade_lit[si] && spec) continue;
        if (spec && shades[si] == FP_FLAT) continue;
        for (cm = 0; cm < 2; cm++)
            for (two = 0; two < 2; two++)
                for (lights = 1; lights <= 4; lights = lights == 1 ? 2 : lights + 2) {
                    config c;
                    if (!shade_lit[si] && (lights > 1 || two)) continue;
                    c.shade = shades[si]; c.lit = shade_lit[si]; c.depth = depth;
                    c.persp = persp; c.cm = cm; c.two = two; c.lights = lights;
                    c.spec = spec; c.vertex_quad = vq;
                    v[nv++] = c;
                }
        keys++;
        if (reduced)
            check_config(fast, gen, &v[rotation[si]++ % nv]);
        else
            for (i = 0; i < nv; i++) check_config(fast, gen, &v[i]);
    }
    /* the polygon stipple: every shading, depth off and LESS, one light
     * and three (the SIMD exact-Phong span's local viewer) */
    {
        long stippled = 0, good = 0;
        for (si = 0; si < 6; si++)
            for (depth = 0; depth < 2; depth++) {
                config c;
                memset(&c, 0, sizeof c);
                c.shade = shades[si]; c.lit = shade_lit[si]; c.depth = depth;
                c.persp = 1; c.lights = shade_lit[si] ? 1 + 2 * depth : 1;
                c.spec = shade_lit[si] && shades[si] != FP_FLAT;
                stippled++;
                good += check_stipple(fast, gen, &c);
            }
        printf("stippled states: %ld, identical and masked as the unstippled: %ld\n", stippled,
               good);
        FPT_CHECK(good == stippled && stippled == 12, "stipple: %ld of %ld states", good, stippled);
    }
    printf("renders: %ld of %ld span-key states, identical (colour, depth, stats): %ld, "
           "fast span asserted: %ld, lit SIMD vertices: %ld, pixels written %ld, min distinct "
           "colours %d\n", T.renders, keys, T.identical, T.fast_named, T.vertex_simd_lit,
           T.total_written, T.min_colours);
    FPT_CHECK(T.renders >= keys, "%ld renders for %ld states", T.renders, keys);
    FPT_CHECK(T.fast_named >= (reduced ? 20 : 40), "only %ld states checked for a fast span",
              T.fast_named);
    FPT_CHECK(T.min_colours >= 8, "an image had only %d colours", T.min_colours);
    if (fp_get_simd(fast) != FP_SIMD_SCALAR)
        FPT_CHECK(T.vertex_simd_lit >= (reduced ? 8 : 40),
                  "only %ld renders with lit SIMD vertices", T.vertex_simd_lit);
    fp_context_destroy(fast);
    fp_context_destroy(gen);
    return fpt_finish("test_fastpath");
}
