/*
 * test_simd_vertex.c - the SIMD vertex phase of fp_draw_elements
 * (lib/vertex_simd.h) against the scalar one (geometry.c
 * fp_geom_vertices): every field of every vertex the same, bit for bit.
 *
 * For each SIMD level the CPU supports and each of a list of lighting
 * states (unlit; one directional light; directional, attenuated and plain
 * positional lights with a local viewer; two-sided lighting with a back
 * material of its own, with and without a local viewer; GL_NORMALIZE off;
 * a projective modelview, whose eye w is not 1; per-vertex colours,
 * constant normals, edge flags; shininess 0 and 128; flat shading; Phong,
 * where vertices are not lit; colour material of each mode, for both
 * faces or the front one, from per-vertex or the current colour), the
 * test runs derived.vertices over 1021
 * vertices in three slices of odd lengths (as the thread pool cuts them)
 * and fp_geom_vertices over all of them, and compares: the 22 attributes
 * (a NaN equal to any NaN: a vertex with one is flagged bad and dropped),
 * clip mask, bad flag, edge flag, window-cache flag and, where it is set,
 * the cached window x, y, z and 1/w; and the zero-normal counts.  The
 * vertices include points outside every clip plane and behind the eye,
 * the eye itself, a light's position, NaN and infinite coordinates,
 * normals that are zero, denormal, huge, signed zeros or NaN, and colours
 * outside [0,1] or NaN.  The test asserts that the SIMD function is the
 * one chosen in those states (so the comparison cannot pass by comparing
 * the scalar function with itself) and that the scalar one is chosen with
 * spot lights, a user clip plane or fast paths off, and at the scalar
 * level.
 */
#include "context.h"
#include "simd.h"
#include "fptest.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NV 1021

enum {
    S_LIGHTS3 = 1 << 0,    /* three more lights: positional, attenuated ... */
    S_LOCAL = 1 << 1,      /* local viewer */
    S_TWO = 1 << 2,        /* two-sided */
    S_NONORM = 1 << 3,     /* GL_NORMALIZE off */
    S_PROJ = 1 << 4,       /* projective modelview */
    S_COLORS = 1 << 5,     /* per-vertex colours */
    S_CONSTN = 1 << 6,     /* no normal array */
    S_EDGES = 1 << 7,      /* edge flags */
    S_SHIN0 = 1 << 8,      /* shininess 0 */
    S_SHIN128 = 1 << 9,    /* shininess 128 */
    S_UNLIT = 1 << 10,
    S_FLAT = 1 << 11,
    S_PHONG = 1 << 12,
    S_SPOT = 1 << 13,      /* scalar only */
    S_CM = 1 << 14,        /* colour material, ambient and diffuse, both faces */
    S_CLIP = 1 << 15,      /* scalar only */
    S_NOFAST = 1 << 16,    /* scalar only */
    S_CM_FRONT = 1 << 17,  /* ... front face only */
    S_CM_SPEC = 1 << 18,   /* ... specular */
    S_CM_EMIS = 1 << 19,   /* ... emission */
    S_CM_AMB = 1 << 20,    /* ... ambient */
    S_CM_DIF = 1 << 21     /* ... diffuse */
};

typedef struct state { const char *name; unsigned f; } state;

static const state states[] = {
    { "unlit", S_UNLIT },
    { "unlit colours edges", S_UNLIT | S_COLORS | S_EDGES },
    { "one directional", 0 },
    { "four lights", S_LIGHTS3 },
    { "four lights local viewer", S_LIGHTS3 | S_LOCAL },
    { "two-sided", S_TWO },
    { "two-sided four lights local viewer", S_TWO | S_LIGHTS3 | S_LOCAL },
    { "no normalize four lights", S_NONORM | S_LIGHTS3 },
    { "projective modelview local viewer", S_PROJ | S_LIGHTS3 | S_LOCAL },
    { "colours, constant normal, edges", S_COLORS | S_CONSTN | S_EDGES | S_LIGHTS3 },
    { "shininess 0 two-sided", S_SHIN0 | S_TWO | S_LIGHTS3 },
    { "shininess 128 local viewer", S_SHIN128 | S_LIGHTS3 | S_LOCAL },
    { "flat four lights", S_FLAT | S_LIGHTS3 },
    { "phong (unlit vertices)", S_PHONG | S_LIGHTS3 | S_COLORS },
    { "spot (scalar)", S_SPOT | S_LIGHTS3 },
    { "colour material", S_CM | S_COLORS | S_LIGHTS3 | S_LOCAL },
    { "colour material front, two-sided", S_CM | S_CM_FRONT | S_TWO | S_COLORS | S_LIGHTS3 },
    { "colour material specular", S_CM | S_CM_SPEC | S_COLORS | S_LIGHTS3 },
    { "colour material emission, two-sided", S_CM | S_CM_EMIS | S_TWO | S_COLORS },
    { "colour material ambient, constant colour", S_CM | S_CM_AMB | S_LIGHTS3 },
    { "colour material diffuse", S_CM | S_CM_DIF | S_COLORS | S_LIGHTS3 | S_LOCAL },
    { "user clip plane (scalar)", S_CLIP },
    { "fast paths off (scalar)", S_NOFAST | S_LIGHTS3 },
};

static float pos[3 * NV], nrm[3 * NV], col[4 * NV];
static unsigned char edges[NV];

static uint32_t rng = 12345u;
static float frand(float lo, float hi)
{
    rng = rng * 1664525u + 1013904223u;
    return lo + (hi - lo) * (float)(rng >> 8) / 16777216.0f;
}

static void make_vertices(void)
{
    int i, k;
    for (i = 0; i < NV; i++) {
        float s = frand(0.1f, 3.0f);
        pos[3 * i] = frand(-3.0f, 3.0f);
        pos[3 * i + 1] = frand(-3.0f, 3.0f);
        pos[3 * i + 2] = frand(-9.0f, 1.0f);     /* some behind the eye */
        for (k = 0; k < 3; k++) nrm[3 * i + k] = s * frand(-1.0f, 1.0f);
        for (k = 0; k < 4; k++) col[4 * i + k] = frand(-0.5f, 1.5f);
        edges[i] = (unsigned char)(i % 3 ? 1 : (i % 7 ? 0 : 2));
        if (i % 37 == 5) nrm[3 * i] = nrm[3 * i + 1] = nrm[3 * i + 2] = 0.0f;
        if (i % 41 == 7) { nrm[3 * i] = -0.0f; nrm[3 * i + 1] = 0.0f; }
    }
    /* the eye (p = 0); a positional light's position (d = 0); huge,
     * denormal and signed-zero normals; non-finite input */
    pos[3 * 10] = pos[3 * 10 + 1] = pos[3 * 10 + 2] = 0.0f;
    pos[3 * 11] = 1.0f; pos[3 * 11 + 1] = 2.0f; pos[3 * 11 + 2] = -3.0f;
    nrm[3 * 12] = 1e20f; nrm[3 * 12 + 1] = -3e19f; nrm[3 * 12 + 2] = 2e20f;
    nrm[3 * 13] = 1e-40f; nrm[3 * 13 + 1] = 0.0f; nrm[3 * 13 + 2] = -2e-41f;
    nrm[3 * 14] = -0.0f; nrm[3 * 14 + 1] = -0.0f; nrm[3 * 14 + 2] = -0.0f;
    pos[3 * 20] = NAN;
    pos[3 * 21 + 1] = INFINITY;
    pos[3 * 22 + 2] = -INFINITY;
    pos[3 * 23] = 1e30f;
    nrm[3 * 24 + 1] = NAN;
    nrm[3 * 25] = INFINITY;
    col[4 * 26 + 2] = NAN;
    pos[3 * 27 + 2] = -1.0f; pos[3 * 27] = pos[3 * 27 + 1] = 0.0f;   /* on the near plane */
}

static void set_state(fp_context *ctx, unsigned f)
{
    static const float white[4] = { 1, 1, 1, 1 };
    float v[4];
    int i;
    fp_set_fast_paths(ctx, !(f & S_NOFAST));
    fp_viewport(ctx, 3, -2, 64, 48);
    fp_depth_range(ctx, 0.1, 0.9);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_load_identity(ctx);
    fp_frustum(ctx, -0.6, 0.6, -0.45, 0.45, 1.0, 12.0);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_load_identity(ctx);
    fp_translatef(ctx, 0.2f, -0.1f, -0.5f);
    fp_rotatef(ctx, 20.0f, 0.3f, 1.0f, 0.2f);
    fp_scalef(ctx, 1.0f, 1.3f, 0.9f);   /* the normal matrix is not a rotation */
    if (f & S_PROJ) {
        static const float proj[16] = { 1, 0, 0, 0.05f, 0, 1, 0, -0.02f,
                                        0, 0, 1, 0.03f, 0, 0, 0, 1.1f };
        fp_mult_matrixf(ctx, proj);
    }
    for (i = 0; i < FP_MAX_LIGHTS; i++) fp_disable(ctx, FP_LIGHT0 + i);
    /* lights are given with an identity modelview: eye space */
    fp_push_matrix(ctx);
    fp_load_identity(ctx);
    fp_enable(ctx, FP_LIGHT0);
    v[0] = 0.3f; v[1] = 0.5f; v[2] = 0.8f; v[3] = 0.0f;
    fp_lightfv(ctx, FP_LIGHT0, FP_POSITION, v);
    v[0] = 0.8f; v[1] = 0.7f; v[2] = 0.6f; v[3] = 1.0f;
    fp_lightfv(ctx, FP_LIGHT0, FP_DIFFUSE, v);
    fp_lightfv(ctx, FP_LIGHT0, FP_SPECULAR, white);
    if (f & S_LIGHTS3) {
        fp_enable(ctx, FP_LIGHT0 + 1);   /* positional, attenuated */
        v[0] = 1.0f; v[1] = 2.0f; v[2] = -3.0f; v[3] = 1.0f;
        fp_lightfv(ctx, FP_LIGHT0 + 1, FP_POSITION, v);
        v[0] = 0.9f; v[1] = 0.4f; v[2] = 0.2f; v[3] = 1.0f;
        fp_lightfv(ctx, FP_LIGHT0 + 1, FP_DIFFUSE, v);
        fp_lightfv(ctx, FP_LIGHT0 + 1, FP_SPECULAR, v);
        fp_lightfv(ctx, FP_LIGHT0 + 1, FP_AMBIENT, v);
        fp_lightf(ctx, FP_LIGHT0 + 1, FP_LINEAR_ATTENUATION, 0.3f);
        fp_lightf(ctx, FP_LIGHT0 + 1, FP_QUADRATIC_ATTENUATION, 0.1f);
        fp_enable(ctx, FP_LIGHT0 + 2);   /* positional, w 2, not attenuated */
        v[0] = -4.0f; v[1] = 1.0f; v[2] = -2.0f; v[3] = 2.0f;
        fp_lightfv(ctx, FP_LIGHT0 + 2, FP_POSITION, v);
        v[0] = 0.2f; v[1] = 0.5f; v[2] = 0.9f; v[3] = 1.0f;
        fp_lightfv(ctx, FP_LIGHT0 + 2, FP_DIFFUSE, v);
        fp_lightfv(ctx, FP_LIGHT0 + 2, FP_SPECULAR, v);
        if (f & S_SPOT) {
            v[0] = 0.5f; v[1] = -0.2f; v[2] = -1.0f; v[3] = 0.0f;
            fp_lightfv(ctx, FP_LIGHT0 + 2, FP_SPOT_DIRECTION, v);
            fp_lightf(ctx, FP_LIGHT0 + 2, FP_SPOT_CUTOFF, 40.0f);
            fp_lightf(ctx, FP_LIGHT0 + 2, FP_SPOT_EXPONENT, 6.0f);
        } else {
            fp_lightf(ctx, FP_LIGHT0 + 2, FP_SPOT_CUTOFF, 180.0f);
        }
        fp_enable(ctx, FP_LIGHT0 + 5);   /* directional, ambient, no specular */
        v[0] = -0.2f; v[1] = -0.9f; v[2] = 0.3f; v[3] = 0.0f;
        fp_lightfv(ctx, FP_LIGHT0 + 5, FP_POSITION, v);
        v[0] = 0.3f; v[1] = 0.3f; v[2] = 0.25f; v[3] = 1.0f;
        fp_lightfv(ctx, FP_LIGHT0 + 5, FP_DIFFUSE, v);
        fp_lightfv(ctx, FP_LIGHT0 + 5, FP_AMBIENT, v);
        v[0] = v[1] = v[2] = 0.0f;
        fp_lightfv(ctx, FP_LIGHT0 + 5, FP_SPECULAR, v);
    }
    fp_pop_matrix(ctx);
    v[0] = 0.1f; v[1] = 0.05f; v[2] = 0.08f; v[3] = 1.0f;
    fp_light_modelfv(ctx, FP_LIGHT_MODEL_AMBIENT, v);
    fp_light_modeli(ctx, FP_LIGHT_MODEL_LOCAL_VIEWER, (f & S_LOCAL) != 0);
    fp_light_modeli(ctx, FP_LIGHT_MODEL_TWO_SIDE, (f & S_TWO) != 0);
    v[0] = 0.25f; v[1] = 0.2f; v[2] = 0.15f; v[3] = 1.0f;
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_AMBIENT, v);
    v[0] = 0.6f; v[1] = 0.55f; v[2] = 0.8f; v[3] = 0.7f;
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_DIFFUSE, v);
    v[0] = v[1] = v[2] = 0.7f; v[3] = 1.0f;
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_SPECULAR, v);
    v[0] = 0.02f; v[1] = 0.0f; v[2] = 0.04f; v[3] = 1.0f;
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_EMISSION, v);
    fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS,
                 f & S_SHIN0 ? 0.0f : f & S_SHIN128 ? 128.0f : 20.0f);
    v[0] = 0.9f; v[1] = 0.3f; v[2] = 0.2f; v[3] = 0.4f;
    fp_materialfv(ctx, FP_BACK, FP_DIFFUSE, v);
    fp_materialf(ctx, FP_BACK, FP_SHININESS, 5.0f);
    if (f & S_CM) {
        fp_color_material(ctx, f & S_CM_FRONT ? FP_FRONT : FP_FRONT_AND_BACK,
                          f & S_CM_SPEC ? FP_SPECULAR : f & S_CM_EMIS ? FP_EMISSION
                          : f & S_CM_AMB ? FP_AMBIENT : f & S_CM_DIF ? FP_DIFFUSE
                          : FP_AMBIENT_AND_DIFFUSE);
        fp_enable(ctx, FP_COLOR_MATERIAL);
    } else {
        fp_disable(ctx, FP_COLOR_MATERIAL);
    }
    if (f & S_CLIP) {
        const double plane[4] = { 0.3, -1.0, 0.2, 1.5 };
        fp_clip_plane(ctx, FP_CLIP_PLANE0, plane);
        fp_enable(ctx, FP_CLIP_PLANE0);
    } else {
        fp_disable(ctx, FP_CLIP_PLANE0);
    }
    if (f & S_UNLIT) fp_disable(ctx, FP_LIGHTING); else fp_enable(ctx, FP_LIGHTING);
    if (f & S_NONORM) fp_disable(ctx, FP_NORMALIZE); else fp_enable(ctx, FP_NORMALIZE);
    fp_shade_model(ctx, f & S_FLAT ? FP_FLAT : f & S_PHONG ? FP_PHONG : FP_SMOOTH);
    fp_normal3f(ctx, 0.2f, -0.4f, 0.9f);
    fp_color4f(ctx, 0.9f, 0.6f, 0.3f, 0.8f);
    fp_edge_flag(ctx, 0);
}

static int same_float(float a, float b)
{
    uint32_t x, y;
    if (a != a && b != b) return 1;
    memcpy(&x, &a, 4);
    memcpy(&y, &b, 4);
    return x == y;
}

/* First difference of two vertices, or NULL. */
static const char *vertex_diff(const fp_vertex *s, const fp_vertex *v, int *field)
{
    int k;
    for (k = 0; k < FP_VA_COUNT; k++)
        if (!same_float(s->a[k], v->a[k])) { *field = k; return "attribute"; }
    *field = -1;
    if (s->clipmask != v->clipmask) return "clipmask";
    if (s->bad != v->bad) return "bad";
    if (s->edge != v->edge) return "edge";
    if (s->win != v->win) return "win";
    if (s->win && (s->wx != v->wx || s->wy != v->wy)) return "window x, y";
    if (s->win && memcmp(&s->wz, &v->wz, sizeof s->wz) != 0) return "window z";
    if (s->win && memcmp(&s->wiw, &v->wiw, sizeof s->wiw) != 0) return "window 1/w";
    return NULL;
}

static fp_vertex vs[NV], vv[NV];

/* Totals for the final assertions. */
static long compared, simd_runs, bad_seen, clipped_seen, win_seen;

static void check_state(fp_context *ctx, const state *st, fp_enum level)
{
    const unsigned f = st->f;
    const int expect_simd = level != FP_SIMD_SCALAR &&
                            !(f & (S_SPOT | S_CLIP | S_NOFAST));
    fp_vertex_arrays va;
    uint64_t zs = 0, zv = 0;
    int cuts[4] = { 0, 3, 517, NV }, c, i, ndiff = 0;
    fp_set_simd(ctx, level);
    set_state(ctx, f);
    fp_validate(ctx);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "%s: error 0x%x", st->name, fp_get_error(ctx));
    va.positions = pos;
    va.normals = f & S_CONSTN ? NULL : nrm;
    va.colors = f & S_COLORS ? col : NULL;
    va.edges = f & S_EDGES ? edges : NULL;
    if (expect_simd)
        FPT_CHECK(ctx->derived.vertices != fp_geom_vertices,
                  "%s at level 0x%x: the scalar vertex function was chosen", st->name, level);
    else
        FPT_CHECK(ctx->derived.vertices == fp_geom_vertices,
                  "%s at level 0x%x: a SIMD vertex function was chosen", st->name, level);
    if (ctx->derived.vertices != fp_geom_vertices) simd_runs++;
    memset(vs, 0x5a, sizeof vs);
    memset(vv, 0xa5, sizeof vv);
    fp_geom_vertices(ctx, &va, 0, NV, vs, &zs);
    for (c = 0; c < 3; c++) ctx->derived.vertices(ctx, &va, cuts[c], cuts[c + 1], vv, &zv);
    for (i = 0; i < NV; i++) {
        int field;
        const char *d = vertex_diff(&vs[i], &vv[i], &field);
        compared++;
        bad_seen += vs[i].bad;
        clipped_seen += vs[i].clipmask != 0;
        win_seen += vs[i].win;
        if (d && ndiff++ < 3)
            fprintf(stderr, "%s, level 0x%x, vertex %d: %s %d differs (scalar %.9g, simd %.9g)\n",
                    st->name, level, i, d, field, field >= 0 ? vs[i].a[field] : 0.0,
                    field >= 0 ? vv[i].a[field] : 0.0);
    }
    FPT_CHECK(ndiff == 0, "%s, level 0x%x: %d of %d vertices differ", st->name, level, ndiff, NV);
    FPT_CHECK(zs == zv && (zs > 0) == (va.normals != NULL), "%s, level 0x%x: zero normals %llu scalar, %llu simd",
              st->name, level, (unsigned long long)zs, (unsigned long long)zv);
}

int main(void)
{
    static const fp_enum levels[] = { FP_SIMD_SCALAR, FP_SIMD_SSE2, FP_SIMD_AVX2 };
    fp_context *ctx = fp_context_create(NULL, 64, 48, 0, NULL);
    size_t s;
    int l, nlevels = 0;
    make_vertices();
    for (l = 0; l < 3; l++) {
        fp_set_simd(ctx, levels[l]);
        if (fp_get_simd(ctx) != levels[l]) continue;   /* not on this CPU */
        nlevels++;
        for (s = 0; s < sizeof states / sizeof states[0]; s++)
            check_state(ctx, &states[s], levels[l]);
    }
    printf("levels %d, vertices compared %ld (bad %ld, clipped %ld, window-cached %ld), "
           "SIMD runs %ld\n", nlevels, compared, bad_seen, clipped_seen, win_seen, simd_runs);
#ifdef FP_HAVE_SIMD
    FPT_CHECK(nlevels >= 2 && simd_runs >= 20 * (nlevels - 1),
              "only %ld runs of a SIMD vertex function", simd_runs);
#endif
    FPT_CHECK(bad_seen > 0 && clipped_seen > compared / 10 && win_seen > compared / 10,
              "the vertices miss a case: bad %ld, clipped %ld, cached %ld", bad_seen,
              clipped_seen, win_seen);
    fp_context_destroy(ctx);
    return fpt_finish("test_simd_vertex");
}
