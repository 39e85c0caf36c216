/*
 * test_fastphong_work.c - fast Phong does only the work a triangle needs
 * (lib/quadratic.c: "skip what the scene does not need"), and the
 * error-bounded mode keeps its bound.
 *
 *  1. Quadratics per pixel (fp_triangle_stats.quadratics): lights whose
 *     N.L is positive over the triangle fold into the three per-channel
 *     quadratics whatever their number; no specular anywhere means no
 *     specular quadratics; a light crossing the terminator keeps its own;
 *     unlit fast Phong runs no quadratics at all; a light whose N.L falls
 *     to exactly 0 at a vertex (tangent there, positive elsewhere: the
 *     minimum is 0, not positive) is not folded.
 *  2. With fp_tolerance(ctx, 1), fast Phong stays within 2/255 (1 + 8-bit
 *     rounding) of exact Phong on the built-in scenes and, when present,
 *     on the teapot, the bunny and spot at 1024^2.
 */
#include "fastphong.h"
#include "scene.h"
#ifdef FASTPHONG_HAVE_VTK
#include "mesh_vtk.h"
#endif
#include "fptest.h"
#include <stdlib.h>
#include <string.h>

typedef struct rec { uint32_t quads, exact; int n; } rec;

static void on_tri(void *user, const fp_triangle_stats *s)
{
    rec *r = (rec *)user;
    r->quads = s->quadratics;
    r->exact = s->exact;
    r->n++;
}

/* One triangle, 64x64 ortho, normals (0.1 spread) around n0. */
static rec draw(int nlights, int spec, fp_enum specmode, int lighting, float nz)
{
    fp_context *ctx = fp_context_create(NULL, 64, 64, 0, NULL);
    float white[4] = { 1, 1, 1, 1 }, black[4] = { 0, 0, 0, 1 };
    rec r;
    int i;
    memset(&r, 0, sizeof r);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_ortho(ctx, 0, 64, 0, 64, -1, 1);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_shade_model(ctx, FP_FASTPHONG);
    fp_specular_mode(ctx, specmode);
    if (lighting) fp_enable(ctx, FP_LIGHTING);
    for (i = 0; i < nlights; i++) {
        float pos[4] = { 0.1f * i, 0.05f * i, 1, 0 };
        fp_lightfv(ctx, FP_LIGHT0 + i, FP_POSITION, pos);
        fp_lightfv(ctx, FP_LIGHT0 + i, FP_DIFFUSE, white);
        fp_lightfv(ctx, FP_LIGHT0 + i, FP_SPECULAR, spec ? white : black);
        fp_enable(ctx, FP_LIGHT0 + i);
    }
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_SPECULAR, spec ? white : black);
    fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, 20);
    fp_set_triangle_stats_callback(ctx, on_tri, &r);
    fp_begin(ctx, FP_TRIANGLES);
    fp_normal3f(ctx, -0.1f, -0.1f, nz); fp_vertex3f(ctx, 4, 4, 0);
    fp_normal3f(ctx, 0.1f, -0.1f, nz);  fp_vertex3f(ctx, 60, 6, 0);
    fp_normal3f(ctx, 0.0f, 0.1f, nz);   fp_vertex3f(ctx, 30, 60, 0);
    fp_end(ctx);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "error");
    fp_context_destroy(ctx);
    return r;
}

/* One triangle whose vertex at the pixel centre (4.5, 4.5) has a normal
 * perpendicular to the light (0, 0, 1): N.L is exactly 0 there and
 * positive over the rest.  FIT6 interpolates the exact vertex values, so
 * the diffuse quadratic's minimum over the triangle is exactly 0.  Light
 * with table specular: folded it costs 3 + 1 quadratics, kept 3 + 2. */
static rec draw_tangent(int rot, int which)
{
    static const float tangent[3][3] = { { 1, 0, 0 }, { 0.6f, 0.8f, 0 }, { -1, 0, 0 } };
    const float P[3][2] = { { 4.5f, 4.5f }, { 60, 6 }, { 30, 60 } };
    float N[3][3] = { { 0, 0, 0 }, { 0.1f, -0.1f, 1 }, { 0, 0.1f, 1 } };
    fp_context *ctx = fp_context_create(NULL, 64, 64, 0, NULL);
    float white[4] = { 1, 1, 1, 1 }, L[4] = { 0, 0, 1, 0 };
    rec r;
    int i;
    memcpy(N[0], tangent[which], sizeof N[0]);
    memset(&r, 0, sizeof r);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_ortho(ctx, 0, 64, 0, 64, -1, 1);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_shade_model(ctx, FP_FASTPHONG);
    fp_quadratic(ctx, FP_QUADRATIC_FIT6);
    fp_enable(ctx, FP_LIGHTING);
    fp_enable(ctx, FP_LIGHT0);
    fp_lightfv(ctx, FP_LIGHT0, FP_POSITION, L);
    fp_lightfv(ctx, FP_LIGHT0, FP_DIFFUSE, white);
    fp_lightfv(ctx, FP_LIGHT0, FP_SPECULAR, white);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_SPECULAR, white);
    fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, 20);
    fp_set_triangle_stats_callback(ctx, on_tri, &r);
    fp_begin(ctx, FP_TRIANGLES);
    for (i = 0; i < 3; i++) {
        int k = (i + rot) % 3;
        fp_normal3fv(ctx, N[k]);
        fp_vertex3f(ctx, P[k][0], P[k][1], 0);
    }
    fp_end(ctx);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "error");
    fp_context_destroy(ctx);
    return r;
}

static void check_work(void)
{
    rec r;
    int n;
    for (n = 1; n <= 8; n *= 2) {
        r = draw(n, 0, FP_SPECULAR_POWER_TABLE, 1, 1.0f);
        FPT_CHECK(r.n == 1 && r.quads == 3, "%d lit lights, no specular: %u quadratics, want 3",
                  n, r.quads);
        r = draw(n, 1, FP_SPECULAR_QUADRATIC, 1, 1.0f);
        FPT_CHECK(r.quads == 3, "%d lit lights, whole-term specular: %u quadratics, want 3",
                  n, r.quads);
        r = draw(n, 1, FP_SPECULAR_POWER_TABLE, 1, 1.0f);
        FPT_CHECK(r.quads == 3 + (uint32_t)n, "%d lights, table specular: %u quadratics, want %d",
                  n, r.quads, 3 + n);
    }
    /* the terminator crosses the triangle (normals tilt through N.L = 0) */
    r = draw(1, 0, FP_SPECULAR_POWER_TABLE, 1, 0.02f);
    FPT_CHECK(r.quads == 4, "terminator, no specular: %u quadratics, want 4", r.quads);
    r = draw(1, 1, FP_SPECULAR_POWER_TABLE, 1, 0.02f);
    FPT_CHECK(r.quads == 5, "terminator, specular: %u quadratics, want 5", r.quads);
    {
        int rot, which;
        for (which = 0; which < 3; which++)
            for (rot = 0; rot < 3; rot++) {
                r = draw_tangent(rot, which);
                FPT_CHECK(r.n == 1 && r.exact == 0 && r.quads == 5,
                          "light tangent at a vertex (normal %d, rotation %d): %u quadratics, "
                          "exact %u; want 5 (N.L is not positive over the whole triangle: "
                          "the light must not fold)", which, rot, r.quads, r.exact);
            }
    }
    r = draw(2, 0, FP_SPECULAR_POWER_TABLE, 0, 1.0f);
    FPT_CHECK(r.n == 1 && r.quads == 0, "unlit fast Phong: %u quadratics, want 0", r.quads);
    printf("quadratics per pixel: lit lights fold into 3 for 1..8 lights; table specular adds "
           "1 per light; a terminator adds 1 (+1 specular), and so does a light tangent at a "
           "vertex; unlit: 0\n");
}

static void compare(const char *name, fp_scene *sc, int size)
{
    fp_context *ex = fp_context_create(NULL, size, size, 0, NULL);
    fp_context *fa = fp_context_create(NULL, size, size, 0, NULL);
    const uint8_t *a, *b;
    size_t i, n = (size_t)size * size;
    int mx = 0;
    fp_frame_stats st;
    fp_scene_frame_mesh(sc, size, size);
    fp_scene_apply(ex, sc, size, size, FP_PHONG);
    fp_scene_apply(fa, sc, size, size, FP_FASTPHONG);
    fp_tolerance(fa, 1.0f);
    fp_fast_min_area(fa, 24.0f);   /* the quadratics on small triangles too
                                      (by default they are shaded exactly) */
    fp_clear(ex, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_clear(fa, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_scene_draw(ex, sc);
    fp_scene_draw(fa, sc);
    fp_get_stats(fa, &st);
    a = fp_color_buffer(ex, NULL, NULL, NULL);
    b = fp_color_buffer(fa, NULL, NULL, NULL);
    for (i = 0; i < 4 * n; i++) {
        int d = abs((int)a[i] - (int)b[i]);
        if (d > mx) mx = d;
    }
    FPT_CHECK(mx <= 2, "%s: tolerance 1 gives max difference %d/255 from exact Phong", name, mx);
    FPT_CHECK(st.triangles_rasterized > st.fastphong_fallbacks + st.fastphong_small,
              "%s: every triangle shaded exactly: the test would not test fast Phong", name);
    printf("%s at %d^2, tolerance 1: max difference %d/255; %llu of %llu triangles shaded "
           "exactly (%llu over the tolerance, %llu small)\n", name, size, mx,
           (unsigned long long)(st.fastphong_fallbacks + st.fastphong_small),
           (unsigned long long)st.triangles_rasterized,
           (unsigned long long)st.fastphong_fallbacks, (unsigned long long)st.fastphong_small);
    fp_context_destroy(ex);
    fp_context_destroy(fa);
}

int main(void)
{
    const char *builtins[3] = { "default", "sphere", "torus" };
    int i;
    check_work();
    for (i = 0; i < 3; i++) {
        fp_scene sc;
        FPT_CHECK(fp_scene_builtin(builtins[i], &sc) == 0, "scene %s", builtins[i]);
        /* the sphere at 1024^2: at 512^2 its only triangles that pass the
         * tolerance are the two of about 50 pixels at the pole, which are
         * shaded exactly (below FP_ESTIMATE_MIN_AREA, lib/quadratic.c) */
        compare(builtins[i], &sc, i == 1 ? 1024 : 512);
        fp_scene_free(&sc);
    }
#ifdef FASTPHONG_HAVE_VTK
    {
        const char *data = fpt_shared_data(), *meshes[3] = { "teapot", "stanford-bunny", "spot" };
        if (!data) printf("shared meshes: FASTPHONG_SHARED_DATA unset, skipped\n");
        for (i = 0; data && i < 3; i++) {
            char path[4096];
            fp_scene sc;
            FILE *f;
            snprintf(path, sizeof path, "%s/%s.obj", data, meshes[i]);
            if (!(f = fopen(path, "rb"))) { printf("%s: absent, skipped\n", path); continue; }
            fclose(f);
            FPT_CHECK(fp_scene_load_obj(path, &sc) == 0, "%s", path);
            compare(meshes[i], &sc, 1024);
            fp_scene_free(&sc);
        }
    }
#else
    printf("shared meshes: built without VTK, skipped\n");
#endif
    return fpt_finish("test_fastphong_work");
}
