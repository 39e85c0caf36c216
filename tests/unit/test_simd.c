/*
 * test_simd.c - every SIMD level of the span functions gives the scalar
 * path's bytes.
 *
 * For each level the CPU supports (SSE2 and AVX2 on x86-64; elsewhere only
 * the scalar one, and the test checks that the API says so), the test
 * renders the scene library's built-in scenes at 300x200 and, when the
 * build has VTK and FASTPHONG_SHARED_DATA points at them, teapot and
 * stanford-bunny at 512x512, in every shading mode (flat, Gouraud, unlit
 * smooth, Phong, fast Phong with the power table and with the specular
 * quadratic, error-bounded fast Phong), with depth test LESS and off,
 * through the scene's perspective camera and an orthographic one (affine
 * spans), on 1 and 2 threads (below FASTPHONG_TEST_SCALE 1, each state
 * on one of them, in rotation); and asserts byte-identical colour and depth
 * buffers and identical frame statistics against the scalar level.  It
 * checks that the SIMD level is really in use (fp_simd_name names it
 * wherever the state has a SIMD span) and the API: fp_set_simd with a bad enum is FP_INVALID_ENUM, an
 * unsupported level falls back to a supported one, FP_SIMD_AUTO picks the
 * best, fp_simd_name names the level.
 */
#include "fastphong.h"
#include "scene.h"
#include "fptest.h"
#include "fptest_mesh.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

enum { M_FLAT, M_GOURAUD, M_UNLIT, M_PHONG, M_FAST, M_FAST_QUAD, M_FAST_TOL1, M_COUNT };
static const char *const mode_names[M_COUNT] = { "flat", "gouraud", "unlit-smooth", "phong",
                                                 "fastphong", "fastphong-specquad",
                                                 "fastphong-tol1" };

typedef struct image {
    unsigned char *color;
    uint32_t *depth;
    fp_frame_stats st;
    char span[64], simd[16];
} image;

typedef struct variant {
    int mode, depth, ortho, threads;
} variant;

static void render(const fp_scene *sc, int w, int h, const variant *v, fp_enum simd,
                   image *out)
{
    fp_context *ctx = fp_context_create(NULL, w, h, 0, NULL);
    fp_enum shade = v->mode == M_FLAT ? FP_FLAT
                  : v->mode == M_GOURAUD || v->mode == M_UNLIT ? FP_SMOOTH
                  : v->mode == M_PHONG ? FP_PHONG : FP_FASTPHONG;
    memset(out, 0, sizeof *out);
    fp_set_simd(ctx, simd);
    fp_threads(ctx, v->threads);
    fp_scene_apply(ctx, sc, w, h, shade);
    if (v->mode == M_UNLIT) fp_disable(ctx, FP_LIGHTING);
    if (v->mode == M_FAST_QUAD) fp_specular_mode(ctx, FP_SPECULAR_QUADRATIC);
    if (v->mode == M_FAST_TOL1) fp_tolerance(ctx, 1.0f);
    if (!v->depth) fp_disable(ctx, FP_DEPTH_TEST);
    if (v->ortho) {   /* the perspective view's extent at the centre's distance */
        const fp_scene_camera *c = &sc->camera;
        double dx = c->eye[0] - c->center[0], dy = c->eye[1] - c->center[1];
        double dz = c->eye[2] - c->center[2], a = (double)w / h;
        double half = sqrt(dx * dx + dy * dy + dz * dz) * tan(c->fovy_deg * 3.14159265 / 360.0);
        fp_matrix_mode(ctx, FP_PROJECTION);
        fp_load_identity(ctx);
        fp_ortho(ctx, -half * a, half * a, -half, half, c->znear, c->zfar);
        fp_matrix_mode(ctx, FP_MODELVIEW);
    }
    snprintf(out->span, sizeof out->span, "%s", fp_current_span_name(ctx));
    snprintf(out->simd, sizeof out->simd, "%s", fp_simd_name(ctx));
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_scene_draw(ctx, sc);
    fp_finish(ctx);
    out->color = (unsigned char *)malloc((size_t)w * h * 4);
    out->depth = (uint32_t *)malloc((size_t)w * h * 4);
    if (out->color && out->depth) {
        memcpy(out->color, fp_color_buffer(ctx, NULL, NULL, NULL), (size_t)w * h * 4);
        memcpy(out->depth, fp_depth_buffer(ctx), (size_t)w * h * 4);
    }
    fp_get_stats(ctx, &out->st);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "render: error %s", fp_get_error_message(ctx));
    fp_context_destroy(ctx);
}

static void image_free(image *im)
{
    free(im->color);
    free(im->depth);
}

/* Colour and depth equal byte for byte; on a difference, the first pixel. */
static void compare(const char *what, const image *a, const image *b, int w, int h)
{
    long i, n = (long)w * h, bad = -1, count = 0;
    for (i = 0; i < n; i++)
        if (memcmp(a->color + 4 * i, b->color + 4 * i, 4) != 0 || a->depth[i] != b->depth[i]) {
            if (bad < 0) bad = i;
            count++;
        }
    if (bad >= 0) {
        const unsigned char *p = a->color + 4 * bad, *q = b->color + 4 * bad;
        FPT_CHECK(0, "%s: %ld pixels differ; first (%ld,%ld): scalar %d,%d,%d,%d z %u, "
                  "simd %d,%d,%d,%d z %u", what, count, bad % w, bad / w, p[0], p[1], p[2],
                  p[3], a->depth[bad], q[0], q[1], q[2], q[3], b->depth[bad]);
    }
    FPT_CHECK(a->st.covered == b->st.covered && a->st.pixels_written == b->st.pixels_written &&
              a->st.depth_rejected == b->st.depth_rejected &&
              a->st.fastphong_fallbacks == b->st.fastphong_fallbacks,
              "%s: frame statistics differ (written %llu/%llu rejected %llu/%llu)", what,
              (unsigned long long)a->st.pixels_written, (unsigned long long)b->st.pixels_written,
              (unsigned long long)a->st.depth_rejected, (unsigned long long)b->st.depth_rejected);
}

static fp_enum levels[3];
static const char *level_names[3];
static int nlevels;

static void scene_case(const char *name, const fp_scene *sc, int w, int h)
{
    variant v;
    int l;
    for (v.mode = 0; v.mode < M_COUNT; v.mode++)
        for (v.depth = 0; v.depth < 2; v.depth++)
            for (v.ortho = 0; v.ortho < 2; v.ortho++)
                for (v.threads = 1; v.threads <= 2; v.threads++) {
                    image ref;
                    /* below FASTPHONG_TEST_SCALE 1: one thread count per
                     * state, in rotation (every mode, depth test and
                     * projection still at 1 and at 2 threads) */
                    if (fpt_scale() < 1.0 &&
                        v.threads - 1 != (v.mode + v.depth + v.ortho) % 2)
                        continue;
                    render(sc, w, h, &v, FP_SIMD_SCALAR, &ref);
                    FPT_CHECK(ref.st.pixels_written > 0, "%s %s: nothing drawn", name,
                              mode_names[v.mode]);
                    for (l = 1; l < nlevels; l++) {
                        image im;
                        char what[200];
                        snprintf(what, sizeof what, "%s %s depth %s %s, %d thread%s: %s",
                                 name, mode_names[v.mode], v.depth ? "less" : "off",
                                 v.ortho ? "orthographic" : "perspective", v.threads,
                                 v.threads > 1 ? "s" : "", level_names[l]);
                        render(sc, w, h, &v, levels[l], &im);
                        FPT_CHECK(strcmp(ref.span, "generic") == 0 ||
                                  strcmp(im.simd, level_names[l]) == 0,
                                  "%s: span %s is %s, not %s", what, im.span, im.simd,
                                  level_names[l]);
                        FPT_CHECK(strcmp(ref.span, im.span) == 0 &&
                                  strcmp(ref.simd, "scalar") == 0,
                                  "%s: span %s (%s) against scalar %s (%s)", what, im.span,
                                  im.simd, ref.span, ref.simd);
                        compare(what, &ref, &im, w, h);
                        image_free(&im);
                    }
                    image_free(&ref);
                }
}

static void api_checks(void)
{
    fp_context *ctx = fp_context_create(NULL, 16, 16, 0, NULL);
    fp_enum best;
    fp_set_simd(ctx, FP_SIMD_AUTO);
    best = fp_get_simd(ctx);
    FPT_CHECK(best == FP_SIMD_SCALAR || best == FP_SIMD_SSE2 || best == FP_SIMD_AVX2,
              "FP_SIMD_AUTO: 0x%X", best);
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    FPT_CHECK(best != FP_SIMD_SCALAR, "x86-64: FP_SIMD_AUTO chose scalar");
#endif
    fp_set_simd(ctx, 0x1234);
    FPT_CHECK(fp_get_error(ctx) == FP_INVALID_ENUM, "fp_set_simd(0x1234) not FP_INVALID_ENUM");
    FPT_CHECK(fp_get_simd(ctx) == best, "a bad enum changed the level");
    fp_set_simd(ctx, FP_SIMD_SCALAR);
    FPT_CHECK(fp_get_simd(ctx) == FP_SIMD_SCALAR && strcmp(fp_simd_name(ctx), "scalar") == 0,
              "scalar: %s", fp_simd_name(ctx));
    fp_set_simd(ctx, FP_SIMD_AVX2);   /* falls back where unsupported */
    FPT_CHECK(fp_get_simd(ctx) <= best && fp_get_simd(ctx) >= FP_SIMD_SCALAR,
              "avx2 request gave 0x%X (best 0x%X)", fp_get_simd(ctx), best);
    /* the default state (smooth, depth off) has a SIMD span */
    FPT_CHECK(strcmp(fp_simd_name(ctx), fp_get_simd(ctx) == FP_SIMD_AVX2 ? "avx2"
                     : fp_get_simd(ctx) == FP_SIMD_SSE2 ? "sse2" : "scalar") == 0,
              "fp_simd_name %s for 0x%X", fp_simd_name(ctx), fp_get_simd(ctx));
    fp_set_fast_paths(ctx, 0);
    FPT_CHECK(strcmp(fp_simd_name(ctx), "scalar") == 0 &&
              strcmp(fp_current_span_name(ctx), "generic") == 0,
              "fast paths off: %s %s", fp_simd_name(ctx), fp_current_span_name(ctx));
    fp_set_fast_paths(ctx, 1);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "fp_set_simd: %s", fp_get_error_message(ctx));
    fp_begin(ctx, FP_TRIANGLES);
    fp_set_simd(ctx, FP_SIMD_SCALAR);
    FPT_CHECK(fp_get_error(ctx) == FP_INVALID_OPERATION, "fp_set_simd inside begin/end");
    fp_end(ctx);
    fp_set_simd(NULL, FP_SIMD_SCALAR);
    FPT_CHECK(strcmp(fp_simd_name(NULL), "scalar") == 0, "fp_simd_name(NULL)");
    fp_context_destroy(ctx);

    /* the levels to compare: every one this CPU supports */
    ctx = fp_context_create(NULL, 16, 16, 0, NULL);
    levels[0] = FP_SIMD_SCALAR;
    level_names[0] = "scalar";
    nlevels = 1;
    fp_set_simd(ctx, FP_SIMD_SSE2);
    if (fp_get_simd(ctx) == FP_SIMD_SSE2) { levels[nlevels] = FP_SIMD_SSE2; level_names[nlevels++] = "sse2"; }
    fp_set_simd(ctx, FP_SIMD_AVX2);
    if (fp_get_simd(ctx) == FP_SIMD_AVX2) { levels[nlevels] = FP_SIMD_AVX2; level_names[nlevels++] = "avx2"; }
    fp_context_destroy(ctx);
    fprintf(stderr, "test_simd: comparing scalar with %d SIMD level(s)%s%s%s%s\n", nlevels - 1,
            nlevels > 1 ? ": " : "", nlevels > 1 ? level_names[1] : "",
            nlevels > 2 ? ", " : "", nlevels > 2 ? level_names[2] : "");
}

int main(void)
{
    const char *const *names = fp_scene_builtin_names();
    int i;
    api_checks();
    for (i = 0; names[i]; i++) {
        fp_scene sc;
        if (fp_scene_builtin(names[i], &sc) != 0) continue;
        scene_case(names[i], &sc, 300, 200);
        fp_scene_free(&sc);
    }
#ifdef FASTPHONG_HAVE_VTK
    {
        static const char *meshes[] = { "teapot", "stanford-bunny" };
        for (i = 0; i < 2; i++) {
            fp_scene sc;
            if (fpt_load_shared_mesh("test_simd", meshes[i], 512, &sc) != 0) continue;
            scene_case(meshes[i], &sc, 512, 512);
            fp_scene_free(&sc);
        }
    }
#else
    fprintf(stderr, "test_simd: built without VTK: meshes skipped\n");
#endif
    return fpt_finish("simd");
}
