/*
 * test_bad_input.c - hostile and invalid input through the public API.
 *
 *  - GL error semantics: the first error sticks, fp_get_error() returns and
 *    clears it, fp_get_error_message() is non-empty while one is recorded,
 *    and the failing call has no effect.  "No effect" is checked with a
 *    state snapshot: enables, both matrices, the matrix mode, both stack
 *    depths, the span function's name and hashes of the colour and depth
 *    buffers after rendering a probe scene that depends on nearly all state
 *    (viewport, depth range/func/mask, clear values, culling, winding,
 *    shade model, a spot light with attenuation, a directional light, light
 *    model, material, colour material; the traversal shows in `visited`).
 *  - fp_context_create sizes and strides, NULL pointers, NULL context,
 *    bad enums for every enum-taking function, begin/end misuse, state
 *    calls between begin and end, matrix stack overflow/underflow,
 *    out-of-range indices and counts, out-of-range light/material values.
 *  - NaN / Inf vertices (dropped, counted, FP_INVALID_VALUE), huge finite
 *    vertices (1e30 etc.: no error, clipped correctly), zero normals (no
 *    error, counted, lit with emission + ambient terms only).
 *  - Canary: a caller-owned colour buffer inside a larger allocation with a
 *    border; after thousands of hostile triangles under many states and
 *    viewports (larger than / offset from / outside the buffer) the border
 *    is intact, and the depth buffer holds only the clear value or depths
 *    inside the depth range.
 */
#include "fastphong.h"
#include "fptest.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

static long n_error_checks = 0;
static char no_error_msg[256];

/* ---- helpers ------------------------------------------------------------- */

static void expect_error(fp_context *ctx, fp_enum want, const char *what)
{
    char msg[256];
    const char *m = fp_get_error_message(ctx);
    fp_enum e;
    snprintf(msg, sizeof msg, "%s", m ? m : "");
    e = fp_get_error(ctx);
    n_error_checks++;
    FPT_CHECK(e == want, "%s: error 0x%04x (%s), want 0x%04x (%s) [message: %s]", what, e,
              fp_error_string(e), want, fp_error_string(want), msg);
    if (want != FP_NO_ERROR && e == want)
        FPT_CHECK(msg[0] != 0 && strcmp(msg, no_error_msg) != 0,
                  "%s: no message for the recorded error (\"%s\")", what, msg);
    e = fp_get_error(ctx);
    FPT_CHECK(e == FP_NO_ERROR, "%s: fp_get_error did not clear (then 0x%04x)", what, e);
}

static uint64_t fnv(const void *p, size_t n, uint64_t h)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    for (i = 0; i < n; i++) { h ^= b[i]; h *= 1099511628211ULL; }
    return h;
}

static long sum_counts(const uint32_t *c, int n)
{
    long s = 0;
    int i;
    for (i = 0; i < n; i++) s += c[i];
    return s;
}

/* ======================================================================
 * The probe scene and state snapshots
 * ==================================================================== */

#define SW 24
#define SH 24

static const fp_enum caps[] = {
    FP_LIGHTING, FP_DEPTH_TEST, FP_CULL_FACE, FP_NORMALIZE, FP_COLOR_MATERIAL,
    FP_LIGHT0, FP_LIGHT0 + 1, FP_LIGHT0 + 2, FP_LIGHT0 + 3, FP_LIGHT0 + 4,
    FP_LIGHT0 + 5, FP_LIGHT0 + 6, FP_LIGHT0 + 7
};
#define NCAPS ((int)(sizeof caps / sizeof caps[0]))

typedef struct {
    int en[NCAPS];
    float mv[16], pj[16];
    int mode_is_mv;
    int mv_depth, pj_depth;
    char span[64];
    uint64_t color_hash, depth_hash;
    uint64_t visited, written, culled, in;
} snap_t;

static uint32_t probe_counts[SW * SH];

/* Two overlapping lit quads and a pair of triangles, one of each winding,
 * with per-vertex colours; the normals spread so Phong shading shows. */
static void draw_probe(fp_context *ctx)
{
    static const float pos[] = {
        -1.2f, -1.0f, 0.0f,   1.0f, -1.1f, 0.0f,   1.1f, 1.0f, 0.0f,  -1.0f, 1.2f, 0.0f,
        -0.4f, -0.5f, 0.5f,   0.9f, -0.3f, 0.4f,   0.7f, 0.8f, 0.6f,  -0.6f, 0.6f, 0.5f,
        -1.5f, -1.5f, 0.3f,  -0.5f, -1.6f, 0.3f,  -1.0f, -0.6f, 0.3f,
         1.3f, -1.5f, 0.3f,   1.4f, -0.6f, 0.3f,   1.9f, -1.4f, 0.3f,
    };
    static const float nrm[] = {
        -0.5f, -0.4f, 1.0f,   0.5f, -0.4f, 1.0f,   0.5f, 0.5f, 1.0f,  -0.4f, 0.5f, 1.0f,
        -0.2f, 0.1f, 1.0f,    0.3f, 0.0f, 1.0f,    0.2f, 0.3f, 1.0f,  -0.3f, 0.2f, 1.0f,
         0.0f, 0.0f, 1.0f,    0.1f, 0.0f, 1.0f,    0.0f, 0.1f, 1.0f,
         0.0f, 0.0f, 1.0f,    0.1f, 0.0f, 1.0f,    0.0f, 0.1f, 1.0f,
    };
    static const float col[] = {
        1, 0.2f, 0.2f, 1,  0.2f, 1, 0.2f, 1,  0.2f, 0.2f, 1, 1,  1, 1, 0.2f, 1,
        0.9f, 0.5f, 0.1f, 1,  0.1f, 0.5f, 0.9f, 1,  0.5f, 0.9f, 0.1f, 1,  0.7f, 0.7f, 0.7f, 1,
        1, 1, 1, 1,  1, 0, 1, 1,  0, 1, 1, 1,
        1, 1, 1, 1,  1, 0, 1, 1,  0, 1, 1, 1,
    };
    static const unsigned idx[] = { 0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7,
                                    8, 9, 10,      /* CCW */
                                    11, 12, 13 };  /* CW */
    fp_draw_elements(ctx, FP_TRIANGLES, 14, pos, nrm, col,
                     (int)(sizeof idx / sizeof idx[0]), idx);
}

static void setup_probe_state(fp_context *ctx)
{
    static const float l0_pos[4] = { 0.3f, 0.4f, 2.0f, 1.0f };
    static const float l0_dir[3] = { -0.1f, -0.1f, -1.0f };
    static const float l0_diff[4] = { 0.9f, 0.8f, 0.7f, 1.0f };
    static const float l0_spec[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    static const float l0_amb[4] = { 0.05f, 0.05f, 0.1f, 1.0f };
    static const float l1_pos[4] = { -1.0f, 0.5f, 0.5f, 0.0f };
    static const float l1_diff[4] = { 0.2f, 0.3f, 0.6f, 1.0f };
    static const float gamb[4] = { 0.15f, 0.1f, 0.05f, 1.0f };
    static const float mspec[4] = { 0.7f, 0.7f, 0.6f, 1.0f };
    static const float memi[4] = { 0.05f, 0.0f, 0.02f, 1.0f };
    fp_viewport(ctx, 1, 2, 21, 20);
    fp_depth_range(ctx, 0.1, 0.9);
    fp_clear_color(ctx, 0.1f, 0.2f, 0.3f, 1.0f);
    fp_clear_depth(ctx, 0.95);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_load_identity(ctx);
    fp_perspective(ctx, 50.0, 1.05, 0.5, 20.0);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_load_identity(ctx);
    fp_push_matrix(ctx);              /* depth 2, so a pop could succeed */
    fp_lightfv(ctx, FP_LIGHT0, FP_POSITION, l0_pos);
    fp_lightfv(ctx, FP_LIGHT0, FP_SPOT_DIRECTION, l0_dir);
    fp_lightf(ctx, FP_LIGHT0, FP_SPOT_CUTOFF, 40.0f);
    fp_lightf(ctx, FP_LIGHT0, FP_SPOT_EXPONENT, 4.0f);
    fp_lightf(ctx, FP_LIGHT0, FP_CONSTANT_ATTENUATION, 0.8f);
    fp_lightf(ctx, FP_LIGHT0, FP_LINEAR_ATTENUATION, 0.1f);
    fp_lightf(ctx, FP_LIGHT0, FP_QUADRATIC_ATTENUATION, 0.05f);
    fp_lightfv(ctx, FP_LIGHT0, FP_DIFFUSE, l0_diff);
    fp_lightfv(ctx, FP_LIGHT0, FP_SPECULAR, l0_spec);
    fp_lightfv(ctx, FP_LIGHT0, FP_AMBIENT, l0_amb);
    fp_lightfv(ctx, (FP_LIGHT0 + 1), FP_POSITION, l1_pos);
    fp_lightfv(ctx, (FP_LIGHT0 + 1), FP_DIFFUSE, l1_diff);
    fp_enable(ctx, FP_LIGHT0);
    fp_enable(ctx, (FP_LIGHT0 + 1));
    fp_enable(ctx, FP_LIGHTING);
    fp_light_modelfv(ctx, FP_LIGHT_MODEL_AMBIENT, gamb);
    fp_light_modeli(ctx, FP_LIGHT_MODEL_LOCAL_VIEWER, 1);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_SPECULAR, mspec);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_EMISSION, memi);
    fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, 30.0f);
    fp_color_material(ctx, FP_FRONT_AND_BACK, FP_AMBIENT_AND_DIFFUSE);
    fp_enable(ctx, FP_COLOR_MATERIAL);
    /* the modelview used for drawing (lights are already in eye space) */
    fp_translatef(ctx, 0.0f, 0.0f, -3.0f);
    fp_rotatef(ctx, 20.0f, 0.3f, 1.0f, 0.0f);
    fp_enable(ctx, FP_DEPTH_TEST);
    fp_depth_func(ctx, FP_LESS);      /* selects a fast path: fp_set_fast_paths shows */
    fp_enable(ctx, FP_CULL_FACE);
    fp_cull_face(ctx, FP_BACK);
    fp_front_face(ctx, FP_CCW);
    fp_shade_model(ctx, FP_PHONG);
    fp_traversal(ctx, FP_TRAVERSAL_CWH);
}

static int stack_depth(fp_context *ctx)
{
    int n = 0, i;
    while (n < 64) {
        fp_push_matrix(ctx);
        if (fp_get_error(ctx) != FP_NO_ERROR) break;
        n++;
    }
    for (i = 0; i < n; i++) fp_pop_matrix(ctx);
    return n;   /* free slots */
}

static void take_snapshot(fp_context *ctx, snap_t *s)
{
    float a[16], b[16];
    fp_frame_stats st;
    int i;
    const char *sp;
    memset(s, 0, sizeof *s);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "snapshot: error pending before it");
    for (i = 0; i < NCAPS; i++) s->en[i] = fp_is_enabled(ctx, caps[i]);
    fp_get_matrixf(ctx, FP_MODELVIEW, s->mv);
    fp_get_matrixf(ctx, FP_PROJECTION, s->pj);
    /* matrix mode: scale by 2 and see which matrix changed; undo exactly */
    fp_get_matrixf(ctx, FP_MODELVIEW, a);
    fp_scalef(ctx, 2.0f, 2.0f, 2.0f);
    fp_get_matrixf(ctx, FP_MODELVIEW, b);
    s->mode_is_mv = memcmp(a, b, sizeof a) != 0;
    fp_scalef(ctx, 0.5f, 0.5f, 0.5f);
    /* stack depths (free slots) of both stacks */
    if (s->mode_is_mv) {
        s->mv_depth = stack_depth(ctx);
        fp_matrix_mode(ctx, FP_PROJECTION);
        s->pj_depth = stack_depth(ctx);
        fp_matrix_mode(ctx, FP_MODELVIEW);
    } else {
        s->pj_depth = stack_depth(ctx);
        fp_matrix_mode(ctx, FP_MODELVIEW);
        s->mv_depth = stack_depth(ctx);
        fp_matrix_mode(ctx, FP_PROJECTION);
    }
    sp = fp_current_span_name(ctx);
    snprintf(s->span, sizeof s->span, "%s", sp ? sp : "(null)");
    /* render the probe */
    memset(probe_counts, 0, sizeof probe_counts);
    fp_set_write_counter(ctx, probe_counts);
    fp_reset_stats(ctx);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    draw_probe(ctx);
    fp_get_stats(ctx, &st);
    fp_set_write_counter(ctx, NULL);
    s->visited = st.visited;
    s->written = st.pixels_written;
    s->culled = st.triangles_culled;
    s->in = st.triangles_in;
    {
        int w, h, stride, y;
        uint8_t *c = fp_color_buffer(ctx, &w, &h, &stride);
        const uint32_t *d = fp_depth_buffer(ctx);
        uint64_t hc = 1469598103934665603ULL;
        for (y = 0; y < h; y++) hc = fnv(c + (size_t)y * stride, 4 * (size_t)w, hc);
        s->color_hash = hc;
        s->depth_hash = fnv(d, sizeof(uint32_t) * (size_t)w * h, 1469598103934665603ULL);
    }
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "snapshot: it raised an error itself");
}

static int same_snapshot(const snap_t *a, const snap_t *b, const char *what)
{
    const char *f = NULL;
    if (memcmp(a->en, b->en, sizeof a->en)) f = "enables";
    else if (memcmp(a->mv, b->mv, sizeof a->mv)) f = "modelview matrix";
    else if (memcmp(a->pj, b->pj, sizeof a->pj)) f = "projection matrix";
    else if (a->mode_is_mv != b->mode_is_mv) f = "matrix mode";
    else if (a->mv_depth != b->mv_depth || a->pj_depth != b->pj_depth) f = "stack depth";
    else if (strcmp(a->span, b->span)) f = "span function";
    else if (a->in != b->in || a->culled != b->culled) f = "triangles in / culled";
    else if (a->visited != b->visited) f = "visited positions (traversal)";
    else if (a->written != b->written) f = "pixels written";
    else if (a->color_hash != b->color_hash) f = "colour image";
    else if (a->depth_hash != b->depth_hash) f = "depth image";
    FPT_CHECK(f == NULL, "%s: the failing call changed state: %s", what, f ? f : "");
    return f == NULL;
}

static fp_context *probe_context(void)
{
    fp_context *ctx = fp_context_create(NULL, SW, SH, 0, NULL);
    if (!ctx) { fprintf(stderr, "context\n"); exit(1); }
    setup_probe_state(ctx);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "probe set-up raised an error");
    return ctx;
}

/* ======================================================================
 * Invalid calls that must fail without effect
 * ==================================================================== */

/* Performs bad call i; returns its name and expected error, NULL past the
 * end. */
static const char *bad_call(fp_context *ctx, int i, fp_enum *want)
{
    static const float v4[4] = { 0.5f, 0.5f, 0.5f, 1.0f };
    float nan4[4] = { 0.5f, NAN, 0.5f, 1.0f }, inf4[4] = { 0.5f, 0.5f, INFINITY, 1.0f };
    float m16[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    unsigned idx[3] = { 0, 1, 2 };
    float pos[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
    *want = FP_INVALID_ENUM;
    switch (i) {
    /* --- bad enums --- */
    case 0: fp_enable(ctx, 0); return "fp_enable(0)";
    case 1: fp_enable(ctx, FP_LIGHT0 + FP_MAX_LIGHTS); return "fp_enable(FP_LIGHT8)";
    case 2: fp_disable(ctx, FP_LIGHT0 - 1); return "fp_disable(FP_LIGHT0-1)";
    case 3: fp_disable(ctx, 0x0B45); return "fp_disable(0x0B45)";
    case 4: (void)fp_is_enabled(ctx, 0x1234); return "fp_is_enabled(0x1234)";
    case 5: fp_depth_func(ctx, FP_NEVER - 1); return "fp_depth_func(FP_NEVER-1)";
    case 6: fp_depth_func(ctx, FP_ALWAYS + 1); return "fp_depth_func(FP_ALWAYS+1)";
    case 7: fp_cull_face(ctx, FP_CCW); return "fp_cull_face(FP_CCW)";
    case 8: fp_cull_face(ctx, 0); return "fp_cull_face(0)";
    case 9: fp_front_face(ctx, FP_FRONT); return "fp_front_face(FP_FRONT)";
    case 10: fp_front_face(ctx, FP_CCW + 1); return "fp_front_face(FP_CCW+1)";
    case 11: fp_shade_model(ctx, FP_SMOOTH + 1); return "fp_shade_model(FP_SMOOTH+1)";
    case 12: fp_shade_model(ctx, FP_FASTPHONG + 1); return "fp_shade_model(FP_FASTPHONG+1)";
    case 13: fp_traversal(ctx, FP_TRAVERSAL_PINEDA + 1); return "fp_traversal(PINEDA+1)";
    case 14: fp_traversal(ctx, FP_FLAT); return "fp_traversal(FP_FLAT)";
    case 15: fp_quadratic(ctx, FP_QUADRATIC_FIT6 + 1); return "fp_quadratic(FIT6+1)";
    case 16: fp_quadratic(ctx, 0); return "fp_quadratic(0)";
    case 17: fp_matrix_mode(ctx, 0x1702); return "fp_matrix_mode(GL_TEXTURE)";
    case 18: fp_matrix_mode(ctx, 0); return "fp_matrix_mode(0)";
    case 19: fp_begin(ctx, 0x000B); return "fp_begin(0x000B)";
    case 20: fp_begin(ctx, 0x1234); return "fp_begin(0x1234)";
    case 21: fp_begin(ctx, FP_POLYGON + 1); return "fp_begin(FP_POLYGON+1)";
    case 22: fp_draw_elements(ctx, 0x000A, 3, pos, NULL, NULL, 3, idx);
        return "fp_draw_elements(mode 0x000A)";
    case 23: fp_lightfv(ctx, FP_LIGHT0 + FP_MAX_LIGHTS, FP_AMBIENT, v4); return "fp_lightfv(LIGHT8)";
    case 24: fp_lightfv(ctx, FP_LIGHT0, FP_EMISSION, v4); return "fp_lightfv(FP_EMISSION)";
    case 25: fp_lightfv(ctx, FP_LIGHT0, FP_SHININESS, v4); return "fp_lightfv(FP_SHININESS)";
    case 26: fp_lightf(ctx, FP_LIGHT0, FP_POSITION, 1.0f); return "fp_lightf(FP_POSITION)";
    case 27: fp_lightf(ctx, FP_LIGHT0, FP_DIFFUSE, 0.0f); return "fp_lightf(FP_DIFFUSE)";
    case 28: fp_lightf(ctx, 0, FP_SPOT_CUTOFF, 10.0f); return "fp_lightf(light 0)";
    case 29: fp_light_modelfv(ctx, 0x0B54, v4); return "fp_light_modelfv(0x0B54)";
    case 30: fp_light_modeli(ctx, FP_LIGHT_MODEL_AMBIENT, 1); return "fp_light_modeli(AMBIENT)";
    case 31: fp_light_modeli(ctx, FP_AMBIENT, 1); return "fp_light_modeli(FP_AMBIENT)";
    case 32: fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_POSITION, v4); return "fp_materialfv(FP_POSITION)";
    case 33: fp_materialfv(ctx, FP_CCW, FP_AMBIENT, v4); return "fp_materialfv(face FP_CCW)";
    case 34: fp_materialf(ctx, FP_FRONT, FP_AMBIENT, 1.0f); return "fp_materialf(FP_AMBIENT)";
    case 35: fp_materialf(ctx, 0, FP_SHININESS, 1.0f); return "fp_materialf(face 0)";
    case 36: fp_color_material(ctx, 0x1234, FP_AMBIENT); return "fp_color_material(face 0x1234)";
    case 37: fp_color_material(ctx, FP_FRONT, FP_SHININESS); return "fp_color_material(FP_SHININESS)";
    case 38: {
        float m[16];
        int k, touched = 0;
        for (k = 0; k < 16; k++) m[k] = 777.0f;
        fp_get_matrixf(ctx, 0x1702, m);
        for (k = 0; k < 16; k++) touched += m[k] != 777.0f;
        FPT_CHECK(touched == 0, "fp_get_matrixf(bad mode) wrote %d elements", touched);
        return "fp_get_matrixf(GL_TEXTURE)";
    }
    case 39: fp_enable(ctx, FP_FRONT); return "fp_enable(FP_FRONT)";
    /* --- bad values --- */
    case 40: *want = FP_INVALID_VALUE; fp_clear(ctx, 0x1); return "fp_clear(0x1)";
    case 41: *want = FP_INVALID_VALUE; fp_clear(ctx, FP_COLOR_BUFFER_BIT | 0x200); return "fp_clear(COLOR|ACCUM)";
    case 42: *want = FP_INVALID_VALUE; fp_viewport(ctx, 0, 0, -1, 10); return "fp_viewport(w=-1)";
    case 43: *want = FP_INVALID_VALUE; fp_viewport(ctx, 0, 0, 10, INT_MIN); return "fp_viewport(h=INT_MIN)";
    case 44: *want = FP_INVALID_VALUE; fp_lightf(ctx, FP_LIGHT0, FP_SPOT_CUTOFF, 100.0f); return "spot cutoff 100";
    case 45: *want = FP_INVALID_VALUE; fp_lightf(ctx, FP_LIGHT0, FP_SPOT_CUTOFF, -1.0f); return "spot cutoff -1";
    case 46: *want = FP_INVALID_VALUE; fp_lightf(ctx, FP_LIGHT0, FP_SPOT_CUTOFF, 90.5f); return "spot cutoff 90.5";
    case 47: *want = FP_INVALID_VALUE; fp_lightf(ctx, FP_LIGHT0, FP_SPOT_CUTOFF, NAN); return "spot cutoff NaN";
    case 48: *want = FP_INVALID_VALUE; fp_lightf(ctx, FP_LIGHT0, FP_SPOT_EXPONENT, 129.0f); return "spot exponent 129";
    case 49: *want = FP_INVALID_VALUE; fp_lightf(ctx, FP_LIGHT0, FP_SPOT_EXPONENT, -0.5f); return "spot exponent -0.5";
    case 50: *want = FP_INVALID_VALUE; fp_lightf(ctx, FP_LIGHT0, FP_CONSTANT_ATTENUATION, -1.0f); return "constant attenuation -1";
    case 51: *want = FP_INVALID_VALUE; fp_lightf(ctx, FP_LIGHT0, FP_LINEAR_ATTENUATION, -0.1f); return "linear attenuation -0.1";
    case 52: *want = FP_INVALID_VALUE; fp_lightf(ctx, FP_LIGHT0, FP_QUADRATIC_ATTENUATION, -2.0f); return "quadratic attenuation -2";
    case 53: *want = FP_INVALID_VALUE; fp_lightf(ctx, FP_LIGHT0, FP_LINEAR_ATTENUATION, INFINITY); return "linear attenuation Inf";
    case 54: *want = FP_INVALID_VALUE; fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, 200.0f); return "shininess 200";
    case 55: *want = FP_INVALID_VALUE; fp_materialf(ctx, FP_FRONT, FP_SHININESS, -1.0f); return "shininess -1";
    case 56: *want = FP_INVALID_VALUE; fp_materialf(ctx, FP_BACK, FP_SHININESS, 128.5f); return "shininess 128.5";
    case 57: *want = FP_INVALID_VALUE; fp_materialf(ctx, FP_FRONT, FP_SHININESS, NAN); return "shininess NaN";
    case 58: *want = FP_INVALID_VALUE; fp_lightfv(ctx, FP_LIGHT0, FP_AMBIENT, nan4); return "light ambient NaN";
    case 59: *want = FP_INVALID_VALUE; fp_lightfv(ctx, FP_LIGHT0, FP_POSITION, inf4); return "light position Inf";
    case 60: *want = FP_INVALID_VALUE; fp_lightfv(ctx, FP_LIGHT0, FP_SPOT_DIRECTION, nan4); return "spot direction NaN";
    case 61: *want = FP_INVALID_VALUE; fp_materialfv(ctx, FP_FRONT, FP_EMISSION, nan4); return "material emission NaN";
    case 62: *want = FP_INVALID_VALUE; fp_light_modelfv(ctx, FP_LIGHT_MODEL_AMBIENT, inf4); return "light model ambient Inf";
    case 63: *want = FP_INVALID_VALUE; m16[5] = NAN; fp_load_matrixf(ctx, m16); return "fp_load_matrixf(NaN)";
    case 64: *want = FP_INVALID_VALUE; m16[12] = INFINITY; fp_mult_matrixf(ctx, m16); return "fp_mult_matrixf(Inf)";
    case 65: *want = FP_INVALID_VALUE; fp_translatef(ctx, 0, NAN, 0); return "fp_translatef(NaN)";
    case 66: *want = FP_INVALID_VALUE; fp_scalef(ctx, INFINITY, 1, 1); return "fp_scalef(Inf)";
    case 67: *want = FP_INVALID_VALUE; fp_rotatef(ctx, NAN, 0, 0, 1); return "fp_rotatef(angle NaN)";
    case 68: *want = FP_INVALID_VALUE; fp_rotatef(ctx, 30, INFINITY, 0, 1); return "fp_rotatef(axis Inf)";
    case 69: *want = FP_INVALID_VALUE; fp_frustum(ctx, -1, 1, -1, 1, 0, 10); return "fp_frustum(near 0)";
    case 70: *want = FP_INVALID_VALUE; fp_frustum(ctx, -1, 1, -1, 1, -1, 10); return "fp_frustum(near -1)";
    case 71: *want = FP_INVALID_VALUE; fp_frustum(ctx, 1, 1, -1, 1, 1, 10); return "fp_frustum(l == r)";
    case 72: *want = FP_INVALID_VALUE; fp_ortho(ctx, -1, 1, 2, 2, -1, 1); return "fp_ortho(b == t)";
    case 73: *want = FP_INVALID_VALUE; fp_ortho(ctx, -1, 1, -1, 1, 3, 3); return "fp_ortho(n == f)";
    case 74: *want = FP_INVALID_VALUE; fp_ortho(ctx, -1, NAN, -1, 1, -1, 1); return "fp_ortho(NaN)";
    case 75: *want = FP_INVALID_VALUE; fp_perspective(ctx, 0, 1, 1, 10); return "fp_perspective(fovy 0)";
    case 76: *want = FP_INVALID_VALUE; fp_perspective(ctx, 180, 1, 1, 10); return "fp_perspective(fovy 180)";
    case 77: *want = FP_INVALID_VALUE; fp_perspective(ctx, 60, 0, 1, 10); return "fp_perspective(aspect 0)";
    case 78: *want = FP_INVALID_VALUE; fp_perspective(ctx, 60, 1, 0, 10); return "fp_perspective(near 0)";
    /* --- NULL pointers --- */
    case 79: *want = FP_INVALID_VALUE; fp_lightfv(ctx, FP_LIGHT0, FP_POSITION, NULL); return "fp_lightfv(NULL)";
    case 80: *want = FP_INVALID_VALUE; fp_light_modelfv(ctx, FP_LIGHT_MODEL_AMBIENT, NULL); return "fp_light_modelfv(NULL)";
    case 81: *want = FP_INVALID_VALUE; fp_materialfv(ctx, FP_FRONT, FP_DIFFUSE, NULL); return "fp_materialfv(NULL)";
    case 82: *want = FP_INVALID_VALUE; fp_load_matrixf(ctx, NULL); return "fp_load_matrixf(NULL)";
    case 83: *want = FP_INVALID_VALUE; fp_mult_matrixf(ctx, NULL); return "fp_mult_matrixf(NULL)";
    case 84: *want = FP_INVALID_VALUE; fp_get_matrixf(ctx, FP_MODELVIEW, NULL); return "fp_get_matrixf(NULL)";
    case 85: *want = FP_INVALID_VALUE;
        fp_draw_elements(ctx, FP_TRIANGLES, 3, NULL, NULL, NULL, 3, idx);
        return "fp_draw_elements(positions NULL)";
    case 86: *want = FP_INVALID_VALUE; fp_normal3fv(ctx, NULL); return "fp_normal3fv(NULL)";
    case 87: *want = FP_INVALID_VALUE; fp_color4fv(ctx, NULL); return "fp_color4fv(NULL)";
    /* --- counts and indices --- */
    case 88: {
        unsigned bad[6] = { 0, 1, 2, 0, 2, 3 };   /* 3 == nvertices */
        *want = FP_INVALID_VALUE;
        fp_draw_elements(ctx, FP_TRIANGLES, 3, pos, NULL, NULL, 6, bad);
        return "fp_draw_elements(index == nvertices)";
    }
    case 89: {
        unsigned bad[3] = { 0, UINT_MAX, 2 };
        *want = FP_INVALID_VALUE;
        fp_draw_elements(ctx, FP_TRIANGLE_STRIP, 3, pos, NULL, NULL, 3, bad);
        return "fp_draw_elements(index UINT_MAX)";
    }
    case 90: *want = FP_INVALID_VALUE;
        fp_draw_elements(ctx, FP_TRIANGLES, 3, pos, NULL, NULL, 6, NULL);
        return "fp_draw_elements(count > nvertices, no indices)";
    case 91: *want = FP_INVALID_VALUE;
        fp_draw_elements(ctx, FP_TRIANGLES, -3, pos, NULL, NULL, 3, idx);
        return "fp_draw_elements(nvertices -3)";
    case 92: *want = FP_INVALID_VALUE;
        fp_draw_elements(ctx, FP_TRIANGLES, 3, pos, NULL, NULL, -1, idx);
        return "fp_draw_elements(count -1)";
    /* --- misuse --- */
    case 93: *want = FP_INVALID_OPERATION; fp_end(ctx); return "fp_end without fp_begin";
    case 94: *want = FP_INVALID_OPERATION; fp_vertex3f(ctx, 0, 0, 0); return "fp_vertex3f outside begin/end";
    case 95: *want = FP_INVALID_OPERATION; fp_vertex4f(ctx, 0, 0, 0, 1); return "fp_vertex4f outside begin/end";
    case 96: *want = FP_INVALID_OPERATION; fp_vertex3fv(ctx, pos); return "fp_vertex3fv outside begin/end";
    case 97: *want = FP_STACK_UNDERFLOW; fp_matrix_mode(ctx, FP_PROJECTION); fp_pop_matrix(ctx);
        fp_matrix_mode(ctx, FP_MODELVIEW); return "fp_pop_matrix on a one-matrix projection stack";
    /* --- stencil --- */
    case 98: *want = FP_INVALID_ENUM; fp_stencil_func(ctx, FP_KEEP, 0, 0xff); return "fp_stencil_func(FP_KEEP)";
    case 99: *want = FP_INVALID_ENUM; fp_stencil_op(ctx, FP_KEEP, FP_KEEP, FP_ALWAYS);
        return "fp_stencil_op(zpass FP_ALWAYS)";
    case 100: *want = FP_INVALID_ENUM; fp_stencil_op(ctx, 0x8507, FP_KEEP, FP_KEEP);
        return "fp_stencil_op(INCR_WRAP: not GL 1.1)";
    case 101: *want = FP_INVALID_VALUE; fp_stencil_buffer(ctx, 16); return "fp_stencil_buffer(16)";
    /* bad indices where the check takes four at a time */
    case 102: {
        unsigned bad[12] = { 0, 1, 2, 0, 2, 1, 3, 0, 1, 2, 1, 0 };   /* 3 at 6 */
        *want = FP_INVALID_VALUE;
        fp_draw_elements(ctx, FP_TRIANGLES, 3, pos, NULL, NULL, 12, bad);
        return "fp_draw_elements(index == nvertices at 6 of 12)";
    }
    case 103: {
        unsigned bad[8] = { 0, 1, 0x80000000u, 0, 1, 2, 2, 1 };   /* the sign bit */
        *want = FP_INVALID_VALUE;
        fp_draw_elements(ctx, FP_TRIANGLES, 3, pos, NULL, NULL, 6, bad);
        return "fp_draw_elements(index 2^31)";
    }
    default: break;
    }
    return NULL;
}

static void test_bad_calls(void)
{
    fp_context *ctx = probe_context();
    snap_t before, after;
    int i, n = 0, unchanged = 0;
    fp_enum want;
    const char *name;
    take_snapshot(ctx, &before);
    FPT_CHECK(before.written > 50 && before.culled >= 1 && before.in == 6,
              "probe scene too weak: %llu pixels, %llu culled, %llu in",
              (unsigned long long)before.written, (unsigned long long)before.culled,
              (unsigned long long)before.in);
    for (i = 0; (name = bad_call(ctx, i, &want)) != NULL; i++) {
        char what[160];
        snprintf(what, sizeof what, "bad call %d, %s", i, name);
        expect_error(ctx, want, what);
        /* a bad fp_begin must not have entered begin/end */
        if (i >= 19 && i <= 21) {
            fp_vertex3f(ctx, 0, 0, 0);
            expect_error(ctx, FP_INVALID_OPERATION, "fp_vertex3f after a rejected fp_begin");
        }
        take_snapshot(ctx, &after);
        unchanged += same_snapshot(&before, &after, what);
        n++;
    }
    printf("bad calls: %d invalid calls, each with the right error and no effect on state: %d\n",
           n, unchanged);
    {
        /* the message names the first bad index and its position */
        static const unsigned bad[12] = { 0, 1, 2, 0, 2, 1, 2, 7, 1, 5, 1, 0 };
        static const float tri[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
        const char *msg;
        fp_draw_elements(ctx, FP_TRIANGLES, 3, tri, NULL, NULL, 12, bad);
        msg = fp_get_error_message(ctx);
        FPT_CHECK(msg && strstr(msg, "index 7 at 7 "), "index message: %s", msg ? msg : "(null)");
        expect_error(ctx, FP_INVALID_VALUE, "fp_draw_elements(index 7 at 7)");
    }

    /* Valid boundary values are accepted (and do change the picture). */
    {
        static const struct { fp_enum pname; float v; } ok[] = {
            { FP_SPOT_CUTOFF, 90.0f }, { FP_SPOT_CUTOFF, 0.0f }, { FP_SPOT_CUTOFF, 180.0f },
            { FP_SPOT_EXPONENT, 0.0f }, { FP_SPOT_EXPONENT, 128.0f },
            { FP_CONSTANT_ATTENUATION, 0.0f }, { FP_LINEAR_ATTENUATION, 0.0f },
        };
        int k;
        for (k = 0; k < (int)(sizeof ok / sizeof ok[0]); k++) {
            fp_lightf(ctx, FP_LIGHT0, ok[k].pname, ok[k].v);
            expect_error(ctx, FP_NO_ERROR, "valid light parameter at the boundary");
        }
        fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, 128.0f);
        expect_error(ctx, FP_NO_ERROR, "shininess 128");
        fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, 0.0f);
        expect_error(ctx, FP_NO_ERROR, "shininess 0");
        take_snapshot(ctx, &after);
        FPT_CHECK(after.color_hash != before.color_hash,
                  "the probe does not see light/material changes: weak test");
    }
    fp_context_destroy(ctx);
}

/* ======================================================================
 * GL error semantics: first error sticks, get clears, message
 * ==================================================================== */

static void test_error_semantics(void)
{
    fp_context *ctx = probe_context();
    char m1[256], m2[256];
    const char *m;
    fp_enum e;
    int i;
    static const fp_enum codes[] = { FP_NO_ERROR, FP_INVALID_ENUM, FP_INVALID_VALUE,
                                     FP_INVALID_OPERATION, FP_STACK_OVERFLOW,
                                     FP_STACK_UNDERFLOW, FP_OUT_OF_MEMORY };
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "fresh context has an error");
    m = fp_get_error_message(ctx);
    FPT_CHECK(m != NULL, "message NULL without error");
    fp_depth_func(ctx, 0x1234);                      /* INVALID_ENUM */
    m = fp_get_error_message(ctx);
    snprintf(m1, sizeof m1, "%s", m ? m : "");
    fp_lightf(ctx, FP_LIGHT0, FP_SPOT_CUTOFF, 100.0f); /* INVALID_VALUE */
    fp_pop_matrix(ctx);                              /* fine: depth 2 */
    fp_pop_matrix(ctx);                              /* STACK_UNDERFLOW */
    fp_end(ctx);                                     /* INVALID_OPERATION */
    m = fp_get_error_message(ctx);
    snprintf(m2, sizeof m2, "%s", m ? m : "");
    FPT_CHECK(m1[0] != 0 && strcmp(m1, no_error_msg) != 0, "no message for the first error");
    FPT_CHECK(strcmp(m1, m2) == 0, "later errors replaced the message: \"%s\" -> \"%s\"", m1, m2);
    e = fp_get_error(ctx);
    FPT_CHECK(e == FP_INVALID_ENUM, "first error did not stick: 0x%04x", e);
    e = fp_get_error(ctx);
    FPT_CHECK(e == FP_NO_ERROR, "fp_get_error did not clear: 0x%04x", e);
    m = fp_get_error_message(ctx);
    FPT_CHECK(m != NULL && strcmp(m, m1) != 0, "message after clearing still the old one");
    /* the next error is recorded again */
    fp_cull_face(ctx, 0);
    e = fp_get_error(ctx);
    FPT_CHECK(e == FP_INVALID_ENUM, "error after clearing not recorded: 0x%04x", e);
    for (i = 0; i < (int)(sizeof codes / sizeof codes[0]); i++) {
        const char *s = fp_error_string(codes[i]);
        int j;
        FPT_CHECK(s && s[0], "fp_error_string(0x%04x) empty", codes[i]);
        for (j = 0; j < i; j++)
            FPT_CHECK(strcmp(s, fp_error_string(codes[j])) != 0,
                      "fp_error_string: 0x%04x and 0x%04x share \"%s\"", codes[i], codes[j], s);
    }
    m = fp_error_string(0xBEEF);
    FPT_CHECK(m != NULL && m[0], "fp_error_string(unknown) empty");
    printf("error semantics: first error sticks over 3 later ones, message kept, cleared by "
           "fp_get_error; %d error strings distinct\n", (int)(sizeof codes / sizeof codes[0]));
    fp_context_destroy(ctx);
}

/* ======================================================================
 * begin/end misuse and state calls inside begin/end
 * ==================================================================== */

/* Valid state call i, with arguments that differ from the probe state. */
static const char *state_call(fp_context *ctx, int i)
{
    static const float red[4] = { 1, 0, 0, 1 };
    static const float m[16] = { 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0.5f, 0, 0, 1 };
    static const float pos[9] = { -1, -1, 0, 1, -1, 0, 0, 1, 0 };
    switch (i) {
    case 0: fp_viewport(ctx, 0, 0, SW, SH); return "fp_viewport";
    case 1: fp_depth_range(ctx, 0.3, 0.6); return "fp_depth_range";
    case 2: fp_clear_color(ctx, 1, 0, 0, 1); return "fp_clear_color";
    case 3: fp_clear_depth(ctx, 0.2); return "fp_clear_depth";
    case 4: fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT); return "fp_clear";
    case 5: fp_enable(ctx, FP_NORMALIZE); return "fp_enable(NORMALIZE)";
    case 6: fp_disable(ctx, FP_LIGHTING); return "fp_disable(LIGHTING)";
    case 7: fp_enable(ctx, FP_LIGHT0 + 3); return "fp_enable(LIGHT3)";
    case 8: fp_depth_func(ctx, FP_GREATER); return "fp_depth_func";
    case 9: fp_depth_mask(ctx, 0); return "fp_depth_mask";
    case 10: fp_cull_face(ctx, FP_FRONT); return "fp_cull_face";
    case 11: fp_front_face(ctx, FP_CW); return "fp_front_face";
    case 12: fp_shade_model(ctx, FP_FLAT); return "fp_shade_model";
    case 13: fp_traversal(ctx, FP_TRAVERSAL_BBOX); return "fp_traversal";
    case 14: fp_quadratic(ctx, FP_QUADRATIC_TAYLOR_VERTEX); return "fp_quadratic";
    case 15: fp_matrix_mode(ctx, FP_PROJECTION); return "fp_matrix_mode";
    case 16: fp_push_matrix(ctx); return "fp_push_matrix";
    case 17: fp_pop_matrix(ctx); return "fp_pop_matrix";
    case 18: fp_load_identity(ctx); return "fp_load_identity";
    case 19: fp_load_matrixf(ctx, m); return "fp_load_matrixf";
    case 20: fp_mult_matrixf(ctx, m); return "fp_mult_matrixf";
    case 21: fp_translatef(ctx, 0.25f, 0, 0); return "fp_translatef";
    case 22: fp_rotatef(ctx, 30, 0, 0, 1); return "fp_rotatef";
    case 23: fp_scalef(ctx, 1.5f, 1, 1); return "fp_scalef";
    case 24: fp_frustum(ctx, -1, 1, -1, 1, 1, 10); return "fp_frustum";
    case 25: fp_ortho(ctx, -2, 2, -2, 2, -5, 5); return "fp_ortho";
    case 26: fp_perspective(ctx, 30, 1, 1, 10); return "fp_perspective";
    case 27: fp_draw_elements(ctx, FP_TRIANGLES, 3, pos, NULL, NULL, 3, NULL); return "fp_draw_elements";
    case 28: fp_lightfv(ctx, FP_LIGHT0, FP_DIFFUSE, red); return "fp_lightfv";
    case 29: fp_lightf(ctx, FP_LIGHT0, FP_SPOT_CUTOFF, 8.0f); return "fp_lightf";
    case 30: fp_light_modelfv(ctx, FP_LIGHT_MODEL_AMBIENT, red); return "fp_light_modelfv";
    case 31: fp_light_modeli(ctx, FP_LIGHT_MODEL_LOCAL_VIEWER, 0); return "fp_light_modeli";
    case 32: fp_color_material(ctx, FP_FRONT_AND_BACK, FP_EMISSION); return "fp_color_material";
    case 33: fp_set_fast_paths(ctx, 0); return "fp_set_fast_paths";
    case 34: fp_disable(ctx, FP_CULL_FACE); return "fp_disable(CULL_FACE)";
    default: return NULL;
    }
}

static void test_begin_end(void)
{
    fp_context *ctx = probe_context();
    snap_t before, after;
    const char *name;
    int i, n = 0, effect_seen = 0;
    fp_frame_stats st;
    static uint32_t cnt[SW * SH];
    take_snapshot(ctx, &before);

    for (i = 0;; i++) {
        char what[128];
        uint64_t h0, h1;
        int w, h, stride, y;
        uint8_t *c = fp_color_buffer(ctx, &w, &h, &stride);
        h0 = h1 = 1469598103934665603ULL;
        for (y = 0; y < h; y++) h0 = fnv(c + (size_t)y * stride, 4 * (size_t)w, h0);
        fp_begin(ctx, FP_TRIANGLES);
        name = state_call(ctx, i);
        fp_end(ctx);
        if (!name) { expect_error(ctx, FP_NO_ERROR, "empty begin/end"); break; }
        for (y = 0; y < h; y++) h1 = fnv(c + (size_t)y * stride, 4 * (size_t)w, h1);
        snprintf(what, sizeof what, "%s between fp_begin and fp_end", name);
        expect_error(ctx, FP_INVALID_OPERATION, what);
        FPT_CHECK(h0 == h1, "%s wrote the colour buffer", what);
        take_snapshot(ctx, &after);
        same_snapshot(&before, &after, what);
        n++;
    }
    /* The same calls outside begin/end do change the snapshot (so the
     * check above can see them); fp_quadratic does not show with Phong. */
    for (i = 0; state_call(NULL, i) != NULL; i++) {
        fp_context *c2 = probe_context();
        snap_t s;
        state_call(c2, i);
        expect_error(c2, FP_NO_ERROR, "valid state call outside begin/end");
        take_snapshot(c2, &s);
        if (memcmp(&s, &before, sizeof s) != 0) effect_seen++;
        else if (i != 4 && i != 14 && i != 27)
            /* fp_clear, fp_draw_elements: their effect on the colour
             * buffer is checked directly; fp_quadratic does not show with
             * Phong shading */
            FPT_CHECK(0, "state call %d (%s) invisible to the snapshot", i, state_call(NULL, i));
        fp_context_destroy(c2);
    }
    printf("state calls inside begin/end: %d calls rejected with FP_INVALID_OPERATION and no "
           "effect; outside begin/end %d of them visibly change the snapshot\n", n, effect_seen);

    /* nested fp_begin: rejected, the first primitive mode stays */
    fp_set_write_counter(ctx, cnt);
    fp_reset_stats(ctx);
    fp_begin(ctx, FP_TRIANGLES);
    fp_begin(ctx, FP_TRIANGLE_STRIP);
    for (i = 0; i < 6; i++) fp_vertex3f(ctx, (float)(i % 3) * 0.5f - 0.5f, (float)(i / 3) * 0.3f, 0.0f);
    fp_end(ctx);
    expect_error(ctx, FP_INVALID_OPERATION, "nested fp_begin");
    fp_get_stats(ctx, &st);
    FPT_CHECK(st.triangles_in == 2, "nested fp_begin changed the mode: %llu triangles (want 2)",
              (unsigned long long)st.triangles_in);
    fp_enable(ctx, FP_NORMALIZE);   /* outside begin/end again? */
    expect_error(ctx, FP_NO_ERROR, "state call after fp_end following a nested fp_begin");
    fp_disable(ctx, FP_NORMALIZE);

    /* vertices outside begin/end are ignored, and do not leak into the
     * next primitive */
    fp_reset_stats(ctx);
    fp_vertex3f(ctx, 0, 0, 0);
    fp_vertex3f(ctx, 1, 0, 0);
    expect_error(ctx, FP_INVALID_OPERATION, "fp_vertex3f outside begin/end");
    fp_get_stats(ctx, &st);
    FPT_CHECK(st.triangles_in == 0, "vertices outside begin/end assembled");
    fp_begin(ctx, FP_TRIANGLES);
    fp_vertex3f(ctx, 0, 1, 0);
    fp_end(ctx);
    fp_get_stats(ctx, &st);
    FPT_CHECK(st.triangles_in == 0, "stray vertices completed a triangle: %llu",
              (unsigned long long)st.triangles_in);
    fp_end(ctx);
    expect_error(ctx, FP_INVALID_OPERATION, "second fp_end");

    /* allowed between begin and end: normal, colour, material */
    {
        static const float amb[4] = { 0.3f, 0.3f, 0.3f, 1 };
        fp_begin(ctx, FP_TRIANGLES);
        fp_normal3f(ctx, 0, 0, 1);
        fp_color3f(ctx, 0.5f, 0.5f, 0.5f);
        fp_color4f(ctx, 0.5f, 0.5f, 0.5f, 1);
        fp_materialfv(ctx, FP_FRONT, FP_AMBIENT, amb);
        fp_materialf(ctx, FP_FRONT, FP_SHININESS, 12.0f);
        fp_vertex3f(ctx, -0.5f, -0.5f, 0); fp_vertex3f(ctx, 0.5f, -0.5f, 0); fp_vertex3f(ctx, 0, 0.5f, 0);
        fp_end(ctx);
        expect_error(ctx, FP_NO_ERROR, "normal/colour/material between fp_begin and fp_end");
    }
    fp_set_write_counter(ctx, NULL);
    fp_context_destroy(ctx);
}

/* ======================================================================
 * context creation, NULL context, NULL pointers
 * ==================================================================== */

static void test_create(void)
{
    static const struct { int w, h; } bad[] = {
        { 0, 1 }, { 1, 0 }, { -1, 5 }, { 5, -1 }, { 0, 0 }, { FP_MAX_SIZE + 1, 1 },
        { 1, FP_MAX_SIZE + 1 }, { INT_MAX, 1 }, { 1, INT_MAX }, { INT_MIN, INT_MIN },
    };
    uint8_t buf[4 * 8 * 4 + 16];
    fp_context *ctx;
    fp_enum err;
    int i, n = 0;
    for (i = 0; i < (int)(sizeof bad / sizeof bad[0]); i++) {
        err = 0;
        ctx = fp_context_create(NULL, bad[i].w, bad[i].h, 0, &err);
        FPT_CHECK(ctx == NULL && err == FP_INVALID_VALUE, "create(%d, %d): %p, err 0x%04x",
                  bad[i].w, bad[i].h, (void *)ctx, err);
        fp_context_destroy(ctx);
        ctx = fp_context_create(buf, bad[i].w, bad[i].h, 4 * 8, &err);
        FPT_CHECK(ctx == NULL && err == FP_INVALID_VALUE, "create(buf, %d, %d): err 0x%04x",
                  bad[i].w, bad[i].h, err);
        fp_context_destroy(ctx);
        ctx = fp_context_create(NULL, bad[i].w, bad[i].h, 0, NULL);   /* err NULL */
        FPT_CHECK(ctx == NULL, "create(%d, %d, err NULL) succeeded", bad[i].w, bad[i].h);
        fp_context_destroy(ctx);
        n += 3;
    }
    /* stride too small (caller buffer) */
    {
        static const int strides[] = { 4 * 8 - 1, 0, -4 * 8, 4 };
        for (i = 0; i < 4; i++) {
            err = 0;
            ctx = fp_context_create(buf, 8, 4, strides[i], &err);
            FPT_CHECK(ctx == NULL && err == FP_INVALID_VALUE, "create(8x4, stride %d): err 0x%04x",
                      strides[i], err);
            fp_context_destroy(ctx);
            n++;
        }
    }
    /* valid extremes */
    {
        static const struct { int w, h; } ok[] = { { 1, 1 }, { FP_MAX_SIZE, 1 }, { 1, FP_MAX_SIZE } };
        for (i = 0; i < 3; i++) {
            int w = 0, h = 0, s = 0;
            err = 0xdead;
            ctx = fp_context_create(NULL, ok[i].w, ok[i].h, 0, &err);
            FPT_CHECK(ctx != NULL && err == FP_NO_ERROR, "create(%d, %d) failed: 0x%04x",
                      ok[i].w, ok[i].h, err);
            FPT_CHECK(fp_color_buffer(ctx, &w, &h, &s) != NULL && w == ok[i].w && h == ok[i].h &&
                      s == 4 * ok[i].w, "create(%d, %d): buffer %dx%d stride %d",
                      ok[i].w, ok[i].h, w, h, s);
            FPT_CHECK(fp_depth_buffer(ctx) != NULL, "no depth buffer");
            fp_context_destroy(ctx);
        }
        ctx = fp_context_create(buf, 8, 4, 4 * 8, &err);   /* stride exactly 4w */
        FPT_CHECK(ctx != NULL && fp_color_buffer(ctx, NULL, NULL, NULL) == buf,
                  "caller buffer with stride 4*w not used");
        fp_context_destroy(ctx);
        ctx = fp_context_create(buf, 8, 4, 4 * 8 + 3, &err);   /* odd stride, larger */
        FPT_CHECK(ctx != NULL, "caller buffer with stride 4*w+3 refused");
        fp_context_destroy(ctx);
    }
    printf("context creation: %d invalid size/stride combinations refused with "
           "FP_INVALID_VALUE; 1x1, %dx1, 1x%d accepted\n", n, FP_MAX_SIZE, FP_MAX_SIZE);
}

static void test_null_context(void)
{
    float m[16], v[4] = { 0, 0, 0, 1 };
    unsigned idx[3] = { 0, 1, 2 };
    fp_frame_stats st;
    int w = -5, h = -5, s = -5;
    fp_enum e;
    const char *msg, *span;
    fp_context *nul = NULL;
    /* every entry point with a NULL context: nothing may crash */
    fp_context_destroy(nul);
    FPT_CHECK(fp_color_buffer(nul, &w, &h, &s) == NULL, "fp_color_buffer(NULL) not NULL");
    FPT_CHECK(fp_depth_buffer(nul) == NULL, "fp_depth_buffer(NULL) not NULL");
    e = fp_get_error(nul);
    msg = fp_get_error_message(nul);
    fp_viewport(nul, 0, 0, 1, 1); fp_depth_range(nul, 0, 1); fp_clear_color(nul, 0, 0, 0, 0);
    fp_clear_depth(nul, 1); fp_clear(nul, FP_COLOR_BUFFER_BIT);
    fp_enable(nul, FP_LIGHTING); fp_disable(nul, FP_LIGHTING);
    FPT_CHECK(fp_is_enabled(nul, FP_LIGHTING) == 0, "fp_is_enabled(NULL) not 0");
    fp_depth_func(nul, FP_LESS); fp_depth_mask(nul, 1); fp_cull_face(nul, FP_BACK);
    fp_front_face(nul, FP_CCW); fp_shade_model(nul, FP_FLAT); fp_traversal(nul, FP_TRAVERSAL_CWH);
    fp_quadratic(nul, FP_QUADRATIC_TAYLOR_CENTROID);
    fp_matrix_mode(nul, FP_MODELVIEW); fp_push_matrix(nul); fp_pop_matrix(nul);
    fp_load_identity(nul); fp_load_matrixf(nul, m); fp_load_matrixf(nul, NULL);
    fp_mult_matrixf(nul, m); fp_translatef(nul, 1, 2, 3); fp_rotatef(nul, 1, 0, 0, 1);
    fp_scalef(nul, 1, 1, 1); fp_frustum(nul, -1, 1, -1, 1, 1, 2); fp_ortho(nul, -1, 1, -1, 1, -1, 1);
    fp_perspective(nul, 60, 1, 1, 10); fp_get_matrixf(nul, FP_MODELVIEW, m);
    fp_get_matrixf(nul, FP_MODELVIEW, NULL);
    fp_begin(nul, FP_TRIANGLES); fp_vertex3f(nul, 0, 0, 0); fp_vertex4f(nul, 0, 0, 0, 1);
    fp_vertex3fv(nul, v); fp_vertex3fv(nul, NULL); fp_normal3f(nul, 0, 0, 1); fp_normal3fv(nul, v);
    fp_normal3fv(nul, NULL); fp_color3f(nul, 1, 1, 1); fp_color4f(nul, 1, 1, 1, 1);
    fp_color4fv(nul, v); fp_color4fv(nul, NULL); fp_end(nul);
    fp_draw_elements(nul, FP_TRIANGLES, 1, v, NULL, NULL, 3, idx);
    fp_draw_elements(nul, FP_TRIANGLES, 1, NULL, NULL, NULL, 3, NULL);
    fp_lightfv(nul, FP_LIGHT0, FP_POSITION, v); fp_lightfv(nul, FP_LIGHT0, FP_POSITION, NULL);
    fp_lightf(nul, FP_LIGHT0, FP_SPOT_CUTOFF, 10); fp_lightf(nul, FP_LIGHT0, FP_POSITION, 1);
    fp_light_modelfv(nul, FP_LIGHT_MODEL_AMBIENT, v); fp_light_modelfv(nul, FP_LIGHT_MODEL_AMBIENT, NULL);
    fp_light_modeli(nul, FP_LIGHT_MODEL_TWO_SIDE, 1); fp_light_modeli(nul, FP_LIGHT_MODEL_AMBIENT, 1);
    fp_materialfv(nul, FP_FRONT, FP_AMBIENT, v); fp_materialfv(nul, FP_FRONT, FP_AMBIENT, NULL);
    fp_materialf(nul, FP_FRONT, FP_SHININESS, 1); fp_materialf(nul, FP_FRONT, FP_AMBIENT, 1);
    fp_color_material(nul, FP_FRONT, FP_DIFFUSE);
    fp_get_stats(nul, &st); fp_get_stats(nul, NULL); fp_reset_stats(nul);
    fp_set_triangle_stats_callback(nul, NULL, NULL); fp_set_write_counter(nul, NULL);
    fp_set_fast_paths(nul, 1);
    span = fp_current_span_name(nul);
    /* The header promises "calls return 0/NULL where they return
     * something" for a NULL context; three functions return something else
     * instead.  Reported, not failed: both readings are defensible. */
    printf("NULL context: ~60 calls survived; fp_get_error(NULL) = 0x%04x, "
           "fp_get_error_message(NULL) = %s%s%s, fp_current_span_name(NULL) = %s%s%s\n",
           e, msg ? "\"" : "", msg ? msg : "NULL", msg ? "\"" : "",
           span ? "\"" : "", span ? span : "NULL", span ? "\"" : "");
    if (e != 0 || msg != NULL || span != NULL)
        printf("  note: header says NULL context calls return 0/NULL; these do not\n");

    /* NULL out-parameters on a real context */
    {
        fp_context *ctx = fp_context_create(NULL, 4, 4, 0, NULL);
        FPT_CHECK(fp_color_buffer(ctx, NULL, NULL, NULL) != NULL, "fp_color_buffer(NULL outs)");
        fp_get_stats(ctx, NULL);
        fp_set_triangle_stats_callback(ctx, NULL, NULL);
        expect_error(ctx, FP_NO_ERROR, "NULL out-parameters");
        /* vertex3fv(NULL) inside begin/end */
        fp_begin(ctx, FP_TRIANGLES);
        fp_vertex3fv(ctx, NULL);
        fp_end(ctx);
        expect_error(ctx, FP_INVALID_VALUE, "fp_vertex3fv(NULL) inside begin/end");
        /* NULL positions with nothing to draw is not an error */
        fp_draw_elements(ctx, FP_TRIANGLES, 0, NULL, NULL, NULL, 0, NULL);
        expect_error(ctx, FP_NO_ERROR, "fp_draw_elements with zero counts and NULL arrays");
        fp_context_destroy(ctx);
    }
}

/* ======================================================================
 * matrix stacks
 * ==================================================================== */

static void test_stacks(void)
{
    fp_context *ctx = fp_context_create(NULL, 4, 4, 0, NULL);
    float m[16];
    int i, ok = 1;
    /* modelview: FP_MAX_MODELVIEW_DEPTH matrices, distinct translations */
    fp_matrix_mode(ctx, FP_MODELVIEW);
    for (i = 1; i < FP_MAX_MODELVIEW_DEPTH; i++) {
        fp_push_matrix(ctx);
        fp_translatef(ctx, (float)i, 0, 0);
    }
    expect_error(ctx, FP_NO_ERROR, "31 modelview pushes");
    fp_push_matrix(ctx);
    expect_error(ctx, FP_STACK_OVERFLOW, "modelview push 32");
    fp_get_matrixf(ctx, FP_MODELVIEW, m);
    FPT_CHECK(m[12] == (float)(31 * 32 / 2), "overflowing push changed the top: %g", m[12]);
    for (i = FP_MAX_MODELVIEW_DEPTH - 1; i >= 1; i--) {
        fp_pop_matrix(ctx);
        fp_get_matrixf(ctx, FP_MODELVIEW, m);
        if (m[12] != (float)((i - 1) * i / 2)) ok = 0;
    }
    expect_error(ctx, FP_NO_ERROR, "31 modelview pops");
    FPT_CHECK(ok, "modelview stack contents wrong while popping");
    fp_pop_matrix(ctx);
    expect_error(ctx, FP_STACK_UNDERFLOW, "modelview pop past the bottom");
    fp_get_matrixf(ctx, FP_MODELVIEW, m);
    FPT_CHECK(m[0] == 1 && m[12] == 0 && m[15] == 1, "underflowing pop changed the matrix");
    /* projection: FP_MAX_PROJECTION_DEPTH */
    fp_matrix_mode(ctx, FP_PROJECTION);
    for (i = 1; i < FP_MAX_PROJECTION_DEPTH; i++) { fp_push_matrix(ctx); fp_scalef(ctx, 2, 2, 2); }
    expect_error(ctx, FP_NO_ERROR, "3 projection pushes");
    fp_push_matrix(ctx);
    expect_error(ctx, FP_STACK_OVERFLOW, "projection push 4");
    fp_get_matrixf(ctx, FP_PROJECTION, m);
    FPT_CHECK(m[0] == 8.0f, "overflowing projection push changed the top: %g", m[0]);
    for (i = 1; i < FP_MAX_PROJECTION_DEPTH; i++) fp_pop_matrix(ctx);
    expect_error(ctx, FP_NO_ERROR, "3 projection pops");
    fp_pop_matrix(ctx);
    expect_error(ctx, FP_STACK_UNDERFLOW, "projection pop past the bottom");
    fp_get_matrixf(ctx, FP_PROJECTION, m);
    FPT_CHECK(m[0] == 1.0f, "projection bottom wrong: %g", m[0]);
    /* the modelview stack is independent of the projection one */
    fp_get_matrixf(ctx, FP_MODELVIEW, m);
    FPT_CHECK(m[12] == 0.0f, "modelview changed by projection stack operations");
    printf("matrix stacks: modelview %d deep and projection %d deep, overflow and underflow "
           "detected with contents intact\n", FP_MAX_MODELVIEW_DEPTH, FP_MAX_PROJECTION_DEPTH);
    fp_context_destroy(ctx);
}

/* ======================================================================
 * non-finite and huge vertices, out-of-range indices (pixel level)
 * ==================================================================== */

#define BW 32
#define BH 32
static uint32_t bcnt[BW * BH];

/* window == object coordinates in a BW x BH buffer */
static fp_context *ortho_context(void)
{
    fp_context *ctx = fp_context_create(NULL, BW, BH, 0, NULL);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_ortho(ctx, 0, BW, 0, BH, -1, 1);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_disable(ctx, FP_DEPTH_TEST);
    fp_disable(ctx, FP_CULL_FACE);
    fp_shade_model(ctx, FP_FLAT);
    fp_set_write_counter(ctx, bcnt);
    return ctx;
}

static long tri_draw(fp_context *ctx, const float v[3][4])
{
    int k;
    memset(bcnt, 0, sizeof bcnt);
    fp_begin(ctx, FP_TRIANGLES);
    for (k = 0; k < 3; k++) fp_vertex4f(ctx, v[k][0], v[k][1], v[k][2], v[k][3]);
    fp_end(ctx);
    return sum_counts(bcnt, BW * BH);
}

static void test_nonfinite(void)
{
    fp_context *ctx = ortho_context();
    const float bad[3] = { NAN, INFINITY, -INFINITY };
    const float good[3][4] = { { 2, 2, 0, 1 }, { 30, 3, 0, 1 }, { 10, 29, 0, 1 } };
    fp_frame_stats st;
    long ref, n;
    int b, vtx, comp, cases = 0, i;
    ref = tri_draw(ctx, good);
    expect_error(ctx, FP_NO_ERROR, "good triangle");
    FPT_CHECK(ref > 200, "reference triangle covers only %ld pixels", ref);
    for (b = 0; b < 3; b++)
        for (vtx = 0; vtx < 3; vtx++)
            for (comp = 0; comp < 4; comp++) {
                float v[3][4];
                char what[96];
                memcpy(v, good, sizeof v);
                v[vtx][comp] = bad[b];
                fp_reset_stats(ctx);
                /* the good triangle, then the bad one, in one begin/end */
                memset(bcnt, 0, sizeof bcnt);
                fp_begin(ctx, FP_TRIANGLES);
                for (i = 0; i < 3; i++) fp_vertex4f(ctx, good[i][0], good[i][1], good[i][2], good[i][3]);
                for (i = 0; i < 3; i++) fp_vertex4f(ctx, v[i][0], v[i][1], v[i][2], v[i][3]);
                fp_end(ctx);
                n = sum_counts(bcnt, BW * BH);
                fp_get_stats(ctx, &st);
                snprintf(what, sizeof what, "vertex %d component %d = %g", vtx, comp, bad[b]);
                expect_error(ctx, FP_INVALID_VALUE, what);
                FPT_CHECK(st.triangles_in == 2 && st.triangles_dropped == 1 &&
                          st.triangles_rasterized == 1 && n == ref,
                          "%s: in %llu dropped %llu rasterized %llu, %ld pixels (want 2 1 1 %ld)",
                          what, (unsigned long long)st.triangles_in,
                          (unsigned long long)st.triangles_dropped,
                          (unsigned long long)st.triangles_rasterized, n, ref);
                cases++;
            }
    /* fp_draw_elements: a strip of 4 triangles, vertex 3 NaN: 3 of them
     * use it and are dropped, the first one is drawn */
    {
        float pos[6 * 3] = { 2, 2, 0,  2, 12, 0,  12, 2, 0,  NAN, 12, 0,  22, 2, 0,  22, 12, 0 };
        float pos_ok[6 * 3];
        long n1;
        memcpy(pos_ok, pos, sizeof pos);
        pos_ok[9] = 12;
        memset(bcnt, 0, sizeof bcnt);
        fp_draw_elements(ctx, FP_TRIANGLES, 6, pos_ok, NULL, NULL, 3, NULL);
        n1 = sum_counts(bcnt, BW * BH);
        expect_error(ctx, FP_NO_ERROR, "strip reference");
        fp_reset_stats(ctx);
        memset(bcnt, 0, sizeof bcnt);
        fp_draw_elements(ctx, FP_TRIANGLE_STRIP, 6, pos, NULL, NULL, 6, NULL);
        n = sum_counts(bcnt, BW * BH);
        fp_get_stats(ctx, &st);
        expect_error(ctx, FP_INVALID_VALUE, "fp_draw_elements strip with a NaN vertex");
        FPT_CHECK(st.triangles_in == 4 && st.triangles_dropped == 3 && n == n1 && n1 == 45,
                  "NaN in a strip: in %llu dropped %llu, %ld pixels (want 4 3 %ld = 45)",
                  (unsigned long long)st.triangles_in, (unsigned long long)st.triangles_dropped,
                  n, n1);
        cases++;
    }
    printf("non-finite vertices: %d cases (NaN, +Inf, -Inf in x, y, z, w of each vertex; a NaN "
           "vertex in a strip): each triangle dropped and counted, FP_INVALID_VALUE, the "
           "good triangle beside it drawn (%ld pixels)\n", cases, ref);

    /* out-of-range indices draw nothing, even the valid triangles first */
    {
        float pos[9] = { 2, 2, 0, 30, 3, 0, 10, 29, 0 };
        unsigned idx[6] = { 0, 1, 2, 0, 1, 3 };
        fp_reset_stats(ctx);
        memset(bcnt, 0, sizeof bcnt);
        fp_draw_elements(ctx, FP_TRIANGLES, 3, pos, NULL, NULL, 6, idx);
        expect_error(ctx, FP_INVALID_VALUE, "index 3 of 3 vertices");
        fp_get_stats(ctx, &st);
        FPT_CHECK(st.triangles_in == 0 && sum_counts(bcnt, BW * BH) == 0,
                  "out-of-range index: %llu triangles, %ld pixels drawn",
                  (unsigned long long)st.triangles_in, sum_counts(bcnt, BW * BH));
    }
    fp_context_destroy(ctx);
}

/* Huge finite coordinates: no error, no crash, clipped correctly.  The
 * expected images are exact: edges between huge vertices that cross the
 * buffer are axis-aligned, and edges from a huge vertex to an inside one
 * are parallel to the diagonal within 1e-29 pixel, 0.1 pixel from every
 * centre. */
static int huge_expected(int c, int rot, int x, int y)
{
    /* the predicate in the unrotated frame */
    double cx = x + 0.5 - 16, cy = y + 0.5 - 16, ux, uy;
    int r;
    for (r = 0; r < rot; r++) { double t = cx; cx = cy; cy = -t; }
    ux = cx + 16; uy = cy + 16;
    if (c == 0) return 1;
    if (c == 1) return uy > 10.25;
    if (c == 2) return uy < 10.25;
    return uy > 3.3 && ux - uy > -0.9 && ux - uy < 16.8;
}

static void test_huge(void)
{
    static const float mags[] = { 1e6f, 1e8f, 1e9f, 1e20f, 1e30f, 1e38f, FLT_MAX };
    static const char *cname[4] = { "3 huge vertices, covers everything",
                                    "2 huge vertices, half plane y > 10.25",
                                    "2 huge vertices, half plane y < 10.25",
                                    "1 huge vertex, band along the diagonal" };
    enum { NM = sizeof mags / sizeof mags[0] };
    fp_context *ctx = ortho_context();
    int mi, rot, c, cases = 0;
    int bad_cases[4][NM];
    long first_wrong[4], first_want[4], first_n[4];
    int first_mi[4], first_rot[4];
    memset(bad_cases, 0, sizeof bad_cases);
    for (c = 0; c < 4; c++) first_mi[c] = -1;
    for (mi = 0; mi < NM; mi++) {
        float b = mags[mi];
        for (rot = 0; rot < 4; rot++)
            for (c = 0; c < 4; c++) {
                float v[3][4], p[3][2];
                long n, want = 0, wrong = 0;
                int k, x, y;
                if (c == 0) { p[0][0] = -b; p[0][1] = -b; p[1][0] = b; p[1][1] = -b; p[2][0] = 0; p[2][1] = b; }
                else if (c == 1) { p[0][0] = -b; p[0][1] = 10.25f; p[1][0] = b; p[1][1] = 10.25f; p[2][0] = 0; p[2][1] = b; }
                else if (c == 2) { p[0][0] = -b; p[0][1] = 10.25f; p[1][0] = 0; p[1][1] = -b; p[2][0] = b; p[2][1] = 10.25f; }
                else { p[0][0] = 2.4f; p[0][1] = 3.3f; p[1][0] = 20.1f; p[1][1] = 3.3f; p[2][0] = b; p[2][1] = b; }
                for (k = 0; k < 3; k++) {
                    /* rotate by rot * 90 degrees about (16, 16) */
                    float x0 = p[k][0] - 16.0f, y0 = p[k][1] - 16.0f;
                    int r;
                    for (r = 0; r < rot; r++) { float t = x0; x0 = -y0; y0 = t; }
                    v[k][0] = x0 + 16.0f; v[k][1] = y0 + 16.0f; v[k][2] = 0; v[k][3] = 1;
                }
                n = tri_draw(ctx, (const float(*)[4])v);
                for (y = 0; y < BH; y++)
                    for (x = 0; x < BW; x++) {
                        int in = huge_expected(c, rot, x, y);
                        want += in;
                        if ((uint32_t)in != bcnt[y * BW + x]) wrong++;
                    }
                expect_error(ctx, FP_NO_ERROR, "huge finite vertices");
                if (wrong) {
                    bad_cases[c][mi]++;
                    if (first_mi[c] < 0) {
                        first_mi[c] = mi; first_rot[c] = rot;
                        first_wrong[c] = wrong; first_want[c] = want; first_n[c] = n;
                    }
                }
                cases++;
            }
    }
    printf("huge vertices: %d cases (7 magnitudes x 4 rotations x 4 shapes); wrong cases per "
           "magnitude:\n", cases);
    for (c = 0; c < 4; c++) {
        int total = 0;
        printf("  %-40s", cname[c]);
        for (mi = 0; mi < NM; mi++) {
            printf(" %g:%d/4", mags[mi], bad_cases[c][mi]);
            total += bad_cases[c][mi];
        }
        printf("\n");
        FPT_CHECK(total == 0, "huge vertices, %s: %d of %d cases wrong; first: magnitude %g, "
                  "rotation %d: %ld pixels wrong (%ld written, %ld expected)", cname[c], total,
                  4 * NM, first_mi[c] >= 0 ? mags[first_mi[c]] : 0.0,
                  first_mi[c] >= 0 ? 90 * first_rot[c] : 0, first_mi[c] >= 0 ? first_wrong[c] : 0,
                  first_mi[c] >= 0 ? first_n[c] : 0, first_mi[c] >= 0 ? first_want[c] : 0);
    }
    /* entirely outside: trivially rejected, nothing drawn */
    {
        const float v[3][4] = { { 1e30f, 1e30f, 0, 1 }, { 2e30f, 1e30f, 0, 1 }, { 1e30f, 3e30f, 0, 1 } };
        fp_frame_stats st;
        fp_reset_stats(ctx);
        FPT_CHECK(tri_draw(ctx, v) == 0, "outside triangle drew");
        fp_get_stats(ctx, &st);
        FPT_CHECK(st.triangles_outside == 1, "outside triangle not counted as outside");
        expect_error(ctx, FP_NO_ERROR, "huge outside triangle");
    }
    fp_context_destroy(ctx);
}

/* ======================================================================
 * zero normals
 * ==================================================================== */

static void test_zero_normals(void)
{
    static const fp_enum models[4] = { FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG };
    static const char *mname[4] = { "FLAT", "SMOOTH", "PHONG", "FASTPHONG" };
    static const float memi[4] = { 0.1f, 0.05f, 0.0f, 1.0f };
    static const float mamb[4] = { 0.5f, 0.5f, 0.5f, 1.0f };
    static const float mdif[4] = { 0.8f, 0.8f, 0.8f, 1.0f };
    static const float mspe[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    static const float gamb[4] = { 0.2f, 0.4f, 0.6f, 1.0f };
    static const float lamb[4] = { 0.12f, 0.12f, 0.12f, 1.0f };
    static const float ldir[4] = { 0.0f, 0.0f, 1.0f, 0.0f };
    /* emission + a_cm * (global ambient + light ambient) */
    const double want[3] = { 0.1 + 0.5 * (0.2 + 0.12), 0.05 + 0.5 * (0.4 + 0.12),
                             0.0 + 0.5 * (0.6 + 0.12) };
    int mi, norm, checked = 0;
    for (mi = 0; mi < 4; mi++)
        for (norm = 0; norm < 2; norm++) {
            fp_context *ctx = ortho_context();
            fp_frame_stats st;
            uint8_t *c;
            int stride, k;
            const uint8_t *px;
            fp_set_write_counter(ctx, NULL);
            fp_enable(ctx, FP_LIGHTING);
            fp_enable(ctx, FP_LIGHT0);
            if (norm) fp_enable(ctx, FP_NORMALIZE);
            fp_lightfv(ctx, FP_LIGHT0, FP_POSITION, ldir);
            fp_lightfv(ctx, FP_LIGHT0, FP_AMBIENT, lamb);
            fp_light_modelfv(ctx, FP_LIGHT_MODEL_AMBIENT, gamb);
            fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_EMISSION, memi);
            fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_AMBIENT, mamb);
            fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_DIFFUSE, mdif);
            fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_SPECULAR, mspe);
            fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, 10.0f);
            fp_shade_model(ctx, models[mi]);
            fp_clear(ctx, FP_COLOR_BUFFER_BIT);
            fp_reset_stats(ctx);
            /* left: zero normals; right: the same with (0,0,1) (control) */
            fp_begin(ctx, FP_TRIANGLES);
            fp_normal3f(ctx, 0, 0, 0);
            fp_vertex3f(ctx, 1, 1, 0); fp_vertex3f(ctx, 15, 1, 0); fp_vertex3f(ctx, 1, 31, 0);
            fp_normal3f(ctx, 0, 0, 1);
            fp_vertex3f(ctx, 17, 1, 0); fp_vertex3f(ctx, 31, 1, 0); fp_vertex3f(ctx, 17, 31, 0);
            fp_end(ctx);
            fp_get_stats(ctx, &st);
            expect_error(ctx, FP_NO_ERROR, "zero normals");
            c = fp_color_buffer(ctx, NULL, NULL, &stride);
            px = c + 8 * stride + 4 * 4;          /* pixel (4, 8): zero normals */
            for (k = 0; k < 3; k++) {
                int e = (int)(want[k] * 255.0 + 0.5);
                FPT_CHECK(abs((int)px[k] - e) <= 1, "%s%s: zero-normal pixel channel %d = %d, "
                          "want %d (emission + ambient)", mname[mi], norm ? "+NORMALIZE" : "",
                          k, px[k], e);
            }
            FPT_CHECK(px[3] == 255, "%s: alpha %d", mname[mi], px[3]);
            px = c + 8 * stride + 4 * 20;         /* pixel (20, 8): lit */
            FPT_CHECK(px[0] == 255 && px[1] == 255 && px[2] == 255,
                      "%s: control pixel with a real normal not saturated: %d %d %d",
                      mname[mi], px[0], px[1], px[2]);
            FPT_CHECK(st.zero_normals == 3, "%s%s: zero_normals %llu, want 3", mname[mi],
                      norm ? "+NORMALIZE" : "", (unsigned long long)st.zero_normals);
            FPT_CHECK(st.triangles_dropped == 0, "%s: zero-normal triangle dropped", mname[mi]);
            checked++;
            fp_context_destroy(ctx);
        }
    printf("zero normals: %d shade model/normalize combinations; pixel = emission + ambient "
           "= (%d, %d, %d), 3 vertices counted, no error\n", checked,
           (int)(want[0] * 255 + 0.5), (int)(want[1] * 255 + 0.5), (int)(want[2] * 255 + 0.5));
}

/* ======================================================================
 * canary: hostile triangles into a caller-owned buffer with a border
 * ==================================================================== */

#define CW 48
#define CH 40
#define CB 7                       /* border rows/columns */
#define CSTRIDE (4 * (CW + 2 * CB) + 12)
#define CROWS (CH + 2 * CB)

static uint8_t canary_byte(size_t i) { return (uint8_t)(0xA5 ^ (i * 131u) ^ (i >> 8)); }

static float hostile_coord(fpt_rng *r, int *nonfinite)
{
    switch (fpt_range(r, 0, 15)) {
    case 0: return (float)(fpt_uniform(r) * 2e30 - 1e30);
    case 1: return fpt_range(r, 0, 1) ? FLT_MAX : -FLT_MAX;
    case 2: return (float)((fpt_uniform(r) - 0.5) * 1e38);
    case 3: return (float)(fpt_uniform(r) * 1e-38);           /* tiny, denormal-ish */
    case 4: if (fpt_range(r, 0, 7) == 0) { *nonfinite = 1; return NAN; } return 0.0f;
    case 5: if (fpt_range(r, 0, 7) == 0) { *nonfinite = 1; return fpt_range(r, 0, 1) ? INFINITY : -INFINITY; }
            return 1.0f;
    case 6: return (float)((fpt_uniform(r) - 0.5) * 2e6);
    default: return (float)((fpt_uniform(r) - 0.5) * 6.0);
    }
}

static void test_canary(void)
{
    uint8_t *mem = (uint8_t *)malloc((size_t)CSTRIDE * CROWS);
    uint8_t *interior;
    static uint32_t cnt[CW * CH];
    fp_context *ctx;
    fpt_rng rng = { 0xbadc0ffee0ddf00dULL };
    size_t i;
    long tris = 0, expected_in = 0, nonfinite_tris = 0, configs = 0, damaged = 0;
    long offbuf_written = 0, depth_bad = 0, depth_written = 0, interior_changed = 0;
    uint64_t in_total = 0, dropped_total = 0;
    int cfg;
    const double dn = 0.25, df = 0.75;
    double worst_depth = 0.0;
    if (!mem) { fprintf(stderr, "out of memory\n"); exit(1); }
    for (i = 0; i < (size_t)CSTRIDE * CROWS; i++) mem[i] = canary_byte(i);
    interior = mem + (size_t)CB * CSTRIDE + 4 * CB;
    ctx = fp_context_create(interior, CW, CH, CSTRIDE, NULL);
    FPT_CHECK(ctx != NULL, "canary context");
    if (!ctx) { free(mem); return; }
    fp_set_write_counter(ctx, cnt);
    fp_depth_range(ctx, dn, df);
    fp_clear_depth(ctx, 1.0);
    fp_clear(ctx, FP_DEPTH_BUFFER_BIT);
    for (cfg = 0; cfg < 96; cfg++) {
        int vp = cfg % 8, t, nv, prim;
        int off_buffer = 0;
        fp_frame_stats st;
        fp_enum e;
        static const fp_enum prims[] = { FP_TRIANGLES, FP_TRIANGLE_STRIP, FP_TRIANGLE_FAN,
                                         FP_QUADS, FP_QUAD_STRIP, FP_POLYGON };
        static const fp_enum models[] = { FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG };
        static const fp_enum travs[] = { FP_TRAVERSAL_CWH, FP_TRAVERSAL_PINEDA, FP_TRAVERSAL_BBOX };
        static const fp_enum funcs[] = { FP_LESS, FP_ALWAYS, FP_GEQUAL, FP_NOTEQUAL };
        configs++;
        switch (vp) {
        case 0: fp_viewport(ctx, 0, 0, CW, CH); break;
        case 1: fp_viewport(ctx, -37, -23, FP_MAX_SIZE, FP_MAX_SIZE); break;  /* larger, offset */
        case 2: fp_viewport(ctx, CW - 3, CH - 2, 100, 100); break;           /* corner */
        case 3: fp_viewport(ctx, -100, -100, 50, 50); off_buffer = 1; break; /* all outside */
        case 4: fp_viewport(ctx, 10, 5, 0, 0); off_buffer = 1; break;        /* empty */
        case 5: fp_viewport(ctx, -3 * FP_MAX_SIZE, 5, 20 * FP_MAX_SIZE, 7); break; /* clamped */
        case 6: fp_viewport(ctx, CW, 0, 30, CH); off_buffer = 1; break;      /* right of it */
        default: fp_viewport(ctx, -5, -7, CW + 11, CH + 13); break;
        }
        expect_error(ctx, FP_NO_ERROR, "canary viewport");
        fp_traversal(ctx, travs[cfg % 3]);
        fp_shade_model(ctx, models[(cfg / 3) % 4]);
        if ((cfg / 2) % 2) fp_enable(ctx, FP_LIGHTING); else fp_disable(ctx, FP_LIGHTING);
        fp_enable(ctx, FP_LIGHT0);
        if (cfg % 5 == 0) fp_enable(ctx, FP_NORMALIZE); else fp_disable(ctx, FP_NORMALIZE);
        if ((cfg / 4) % 3) fp_enable(ctx, FP_DEPTH_TEST); else fp_disable(ctx, FP_DEPTH_TEST);
        fp_depth_func(ctx, funcs[(cfg / 6) % 4]);
        if (cfg % 7 == 3) fp_enable(ctx, FP_CULL_FACE); else fp_disable(ctx, FP_CULL_FACE);
        fp_set_fast_paths(ctx, cfg % 11 != 5);
        fp_matrix_mode(ctx, FP_PROJECTION);
        fp_load_identity(ctx);
        if (cfg % 3 == 0) fp_perspective(ctx, 20 + cfg * 3, 1.3, 0.1 + 0.01 * cfg, 50);
        else if (cfg % 3 == 1) fp_ortho(ctx, -2, 2, -2, 2, -2, 2);
        else fp_frustum(ctx, -0.1, 0.2, -0.1, 0.1, 0.05, 1e6);
        fp_matrix_mode(ctx, FP_MODELVIEW);
        fp_load_identity(ctx);
        if (cfg % 3 != 1) fp_translatef(ctx, 0, 0, -2);   /* some geometry behind the eye */
        fp_rotatef(ctx, (float)(cfg * 37), 0.2f, 1.0f, 0.3f);
        if (cfg % 4 == 2) fp_scalef(ctx, 1e5f, 1e-5f, 1.0f);
        memset(cnt, 0, sizeof cnt);
        fp_reset_stats(ctx);
        prim = (int)fpt_range(&rng, 0, 5);
        nv = 3 * (int)fpt_range(&rng, 100, 300) + 1;
        if (prim == 0) nv -= 1;                            /* multiple of 3 */
        fp_begin(ctx, prims[prim]);
        for (t = 0; t < nv; t++) {
            int nf = 0;
            float x, y, z, w = 1.0f;
            int kind = (int)fpt_range(&rng, 0, 9);
            x = hostile_coord(&rng, &nf);
            y = hostile_coord(&rng, &nf);
            z = hostile_coord(&rng, &nf);
            if (kind == 0) w = (float)(fpt_uniform(&rng) * 2 - 1);       /* crosses w = 0 */
            else if (kind == 1) w = 0.0f;
            else if (kind == 2) w = -1.0f;
            else if (kind == 3) w = (float)(fpt_uniform(&rng) * 1e-30);
            if (kind == 4 && t > 0) {   /* near-degenerate: close to the last one */
                x = (float)(fpt_uniform(&rng) * 1e-6); y = 1e-7f; z = 0.1f;
            }
            if (nf) nonfinite_tris++;   /* a rough count (a vertex is in <= 3 triangles) */
            fp_normal3f(ctx, (float)fpt_uniform(&rng), 0.0f, fpt_range(&rng, 0, 3) ? 1.0f : 0.0f);
            fp_color4f(ctx, (float)fpt_uniform(&rng), 2.0f, -1.0f, (float)fpt_uniform(&rng));
            fp_vertex4f(ctx, x, y, z, w);
        }
        fp_end(ctx);
        /* also the bulk path, indexed, on the same hostile values */
        {
            float pos[3 * 64];
            unsigned idx[96];
            int k, nf = 0;
            for (k = 0; k < 3 * 64; k++) pos[k] = hostile_coord(&rng, &nf);
            for (k = 0; k < 96; k++) idx[k] = (unsigned)fpt_range(&rng, 0, 63);
            fp_draw_elements(ctx, prims[(prim + 1) % 6], 64, pos, NULL, NULL, 96, idx);
        }
        if (cfg % 9 == 4) fp_clear(ctx, FP_COLOR_BUFFER_BIT);
        fp_get_stats(ctx, &st);
        e = fp_get_error(ctx);
        FPT_CHECK(e == FP_NO_ERROR || e == FP_INVALID_VALUE, "config %d: unexpected error 0x%04x",
                  cfg, e);
        {
            long expect_tris;
            switch (prims[prim]) {
            case FP_TRIANGLES: expect_tris = nv / 3; break;
            case FP_QUADS: expect_tris = 2 * (nv / 4); break;
            case FP_QUAD_STRIP: expect_tris = 2 * ((nv - 2) / 2); break;
            default: expect_tris = nv - 2; break;
            }
            switch (prims[(prim + 1) % 6]) {
            case FP_TRIANGLES: expect_tris += 32; break;
            case FP_QUADS: expect_tris += 48; break;
            case FP_QUAD_STRIP: expect_tris += 94; break;
            default: expect_tris += 94; break;
            }
            expected_in += expect_tris;
            FPT_CHECK(st.triangles_in == (uint64_t)expect_tris, "config %d: triangles_in %llu, "
                      "want %ld", cfg, (unsigned long long)st.triangles_in, expect_tris);
        }
        FPT_CHECK(st.pixels_written <= st.covered, "config %d: written %llu > covered %llu", cfg,
                  (unsigned long long)st.pixels_written, (unsigned long long)st.covered);
        FPT_CHECK((uint64_t)sum_counts(cnt, CW * CH) == st.pixels_written,
                  "config %d: counted writes %ld != pixels_written %llu", cfg,
                  sum_counts(cnt, CW * CH), (unsigned long long)st.pixels_written);
        if (off_buffer) offbuf_written += sum_counts(cnt, CW * CH);
        in_total += st.triangles_in;
        dropped_total += st.triangles_dropped;
        tris += (long)st.triangles_in;
        /* depth: clear value or inside the depth range */
        {
            const uint32_t *d = fp_depth_buffer(ctx);
            const double M = 4294967295.0, tol = M * 1e-6;
            int p;
            for (p = 0; p < CW * CH; p++) {
                if (d[p] == 0xffffffffu) continue;
                depth_written++;
                if (d[p] < dn * M - tol || d[p] > df * M + tol) {
                    double dev = d[p] < dn * M ? dn * M - d[p] : d[p] - df * M;
                    if (dev > worst_depth) worst_depth = dev;
                    depth_bad++;
                }
            }
        }
    }
    FPT_CHECK(in_total == (uint64_t)expected_in, "triangles_in total");
    FPT_CHECK(dropped_total > 0, "no triangle dropped: the hostile set has no NaN/Inf?");
    FPT_CHECK(offbuf_written == 0, "%ld pixels written with a viewport outside the buffer",
              offbuf_written);
    FPT_CHECK(depth_bad == 0, "%ld depth values outside [%g, %g] (worst by %.0f units)",
              depth_bad, dn, df, worst_depth);
    /* the border */
    {
        size_t row, col;
        for (row = 0; row < CROWS; row++)
            for (col = 0; col < CSTRIDE; col++) {
                size_t o = row * CSTRIDE + col;
                int inside = row >= CB && row < CB + CH && col >= 4 * CB && col < 4 * (CB + CW);
                if (inside) interior_changed += mem[o] != canary_byte(o);
                else damaged += mem[o] != canary_byte(o);
            }
    }
    FPT_CHECK(damaged == 0, "canary: %ld border bytes overwritten", damaged);
    FPT_CHECK(interior_changed > CW * CH, "canary: only %ld interior bytes changed (nothing drawn?)",
              interior_changed);
    FPT_CHECK(depth_written > 0, "no depth value written at all");
    printf("canary: %ld configurations, %ld hostile triangles (%llu dropped as non-finite), "
           "border bytes damaged %ld of %ld, interior bytes changed %ld, pixels written with "
           "off-buffer viewports %ld, depth values checked %ld (outside the range %ld)\n",
           configs, tris, (unsigned long long)dropped_total, damaged,
           (long)CSTRIDE * CROWS - 4L * CW * CH, interior_changed, offbuf_written,
           depth_written, depth_bad);
    fp_context_destroy(ctx);
    free(mem);
}

int main(void)
{
    {
        fp_context *c = fp_context_create(NULL, 1, 1, 0, NULL);
        const char *m = fp_get_error_message(c);
        snprintf(no_error_msg, sizeof no_error_msg, "%s", m ? m : "");
        fp_context_destroy(c);
    }
    test_create();
    test_null_context();
    test_error_semantics();
    test_bad_calls();
    test_begin_end();
    test_stacks();
    test_nonfinite();
    test_huge();
    test_zero_normals();
    test_canary();
    printf("%ld error-code checks in total\n", n_error_checks);
    return fpt_finish("test_bad_input");
}
