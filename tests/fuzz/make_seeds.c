/*
 * make_seeds.c - writes the seed corpus for fuzz_api.c.
 *
 *   make_seeds OUTDIR        (OUTDIR must exist; files are overwritten)
 *
 * Every seed is a command stream in the encoding of fuzz_ops.h.  Together
 * they touch each command family once and draw some meaningful scenes: a
 * lit triangle in each shading mode, clipping across w = 0, huge and NaN
 * triangles, every primitive mode, meshes through fp_draw_elements, ...
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fuzz_ops.h"

static uint8_t buf[1 << 16];
static size_t len;

static void u8(unsigned v) { if (len < sizeof buf) buf[len++] = (uint8_t)v; }
static void u32(uint32_t v) { u8(v & 255); u8((v >> 8) & 255); u8((v >> 16) & 255); u8(v >> 24); }

static void f32(float f)
{
    uint32_t bits, nb;
    int i;
    memcpy(&bits, &f, sizeof bits);
    for (i = 0; i < 64; i++) {
        memcpy(&nb, &fz_nice_float[i], sizeof nb);
        if (nb == bits) { u8((unsigned)i); return; }
    }
    if (f == f && f * 8.0f == (float)(int)(f * 8.0f) && f >= -4.0f && f < 4.0f) {
        u8((unsigned)(96 + (int)(f * 8.0f)));
        return;
    }
    if (f == f && f >= -32.0f && f < 32.0f && f * 1024.0f == (float)(int)(f * 1024.0f)) {
        int v = (int)(f * 1024.0f);
        unsigned u = (unsigned)(v < 0 ? v + 65536 : v);
        u8(128); u8(u & 255); u8(u >> 8);
        return;
    }
    u8(192); u32(bits);
}

static void f64(double d)
{
    if ((double)(float)d == d || d != d) { f32((float)d); return; }
    {
        uint64_t bits;
        memcpy(&bits, &d, sizeof bits);
        u8(0xFF); u32((uint32_t)bits); u32((uint32_t)(bits >> 32));
    }
}

static void i32(int v)
{
    int i;
    if (v >= -32 && v < 96) { u8((unsigned)(v + 32)); return; }
    for (i = 0; i < FZ_NICE_INT_N; i++)
        if (fz_nice_int[i] == v) { u8((unsigned)(128 + i)); return; }
    u8(240); u32((uint32_t)v);
}

static void en_tab(const fp_enum *tab, int n, fp_enum v)
{
    int i;
    for (i = 0; i < n; i++) if (tab[i] == v) { u8((unsigned)i); return; }
    u8(255); u32(v);
}
#define EN(tab, v) en_tab((tab), FZ_N(tab), (v))

/* ---- commands ---------------------------------------------------------- */

static void begin_seed(unsigned flags, int w, int h, unsigned cflags)
{
    len = 0;
    u8(flags); u8((unsigned)(w - 1)); u8((unsigned)(h - 1)); u8(cflags);
}

static void op(enum fz_op o) { u8((unsigned)o); }
static void create(int w, int h, unsigned cf) { op(OP_CREATE); u8((unsigned)(w - 1)); u8((unsigned)(h - 1)); u8(cf); }
static void clear(unsigned sel) { op(OP_CLEAR); u8(sel); }
static void clear_color(float r, float g, float b, float a) { op(OP_CLEAR_COLOR); f32(r); f32(g); f32(b); f32(a); }
static void clear_depth(double d) { op(OP_CLEAR_DEPTH); f64(d); }
static void viewport(int x, int y, int w, int h) { op(OP_VIEWPORT); i32(x); i32(y); i32(w); i32(h); }
static void depth_range(double n, double f) { op(OP_DEPTH_RANGE); f64(n); f64(f); }
static void enable(fp_enum c) { op(OP_ENABLE); EN(fz_caps, c); }
static void disable(fp_enum c) { op(OP_DISABLE); EN(fz_caps, c); }
static void is_enabled(fp_enum c) { op(OP_IS_ENABLED); EN(fz_caps, c); }
static void depth_func(fp_enum f) { op(OP_DEPTH_FUNC); EN(fz_depth_funcs, f); }
static void depth_mask(int m) { op(OP_DEPTH_MASK); u8((unsigned)m); }
static void cull_face(fp_enum f) { op(OP_CULL_FACE); EN(fz_faces, f); }
static void front_face(fp_enum f) { op(OP_FRONT_FACE); EN(fz_windings, f); }
static void shade(fp_enum m) { op(OP_SHADE_MODEL); EN(fz_shades, m); }
static void traversal(fp_enum t) { op(OP_TRAVERSAL); EN(fz_traversals, t); }
static void quadratic(fp_enum q) { op(OP_QUADRATIC); EN(fz_quadratics, q); }
static void matrix_mode(fp_enum m) { op(OP_MATRIX_MODE); EN(fz_matrix_modes, m); }
static void load_identity(void) { op(OP_LOAD_IDENTITY); }
static void translate(float x, float y, float z) { op(OP_TRANSLATE); f32(x); f32(y); f32(z); }
static void rotate(float a, float x, float y, float z) { op(OP_ROTATE); f32(a); f32(x); f32(y); f32(z); }
static void scale(float x, float y, float z) { op(OP_SCALE); f32(x); f32(y); f32(z); }
static void frustum(double l, double r, double b, double t, double n, double f)
{ op(OP_FRUSTUM); f64(l); f64(r); f64(b); f64(t); f64(n); f64(f); }
static void ortho(double l, double r, double b, double t, double n, double f)
{ op(OP_ORTHO); f64(l); f64(r); f64(b); f64(t); f64(n); f64(f); }
static void perspective(double fovy, double a, double n, double f)
{ op(OP_PERSPECTIVE); f64(fovy); f64(a); f64(n); f64(f); }
static void begin(fp_enum m) { op(OP_BEGIN); EN(fz_prims, m); }
static void end(void) { op(OP_END); }
static void v3(float x, float y, float z) { op(OP_VERTEX3); f32(x); f32(y); f32(z); }
static void v4(float x, float y, float z, float w) { op(OP_VERTEX4); f32(x); f32(y); f32(z); f32(w); }
static void n3(float x, float y, float z) { op(OP_NORMAL3); f32(x); f32(y); f32(z); }
static void c3(float r, float g, float b) { op(OP_COLOR3); f32(r); f32(g); f32(b); }
static void c4(float r, float g, float b, float a) { op(OP_COLOR4); f32(r); f32(g); f32(b); f32(a); }
static void lightfv(fp_enum l, fp_enum p, const float *v, int n)
{ int i; op(OP_LIGHTFV); EN(fz_lights, l); EN(fz_light_pnames, p); u8(0); for (i = 0; i < n; i++) f32(v[i]); }
static void lightf(fp_enum l, fp_enum p, float v) { op(OP_LIGHTF); EN(fz_lights, l); EN(fz_light_pnames, p); f32(v); }
static void light_modelfv(fp_enum p, const float *v, int n)
{ int i; op(OP_LIGHT_MODELFV); EN(fz_lm_pnames, p); u8(0); for (i = 0; i < n; i++) f32(v[i]); }
static void light_modeli(fp_enum p, int v) { op(OP_LIGHT_MODELI); EN(fz_lm_pnames, p); i32(v); }
static void materialfv(fp_enum f, fp_enum p, const float *v, int n)
{ int i; op(OP_MATERIALFV); EN(fz_faces, f); EN(fz_mat_pnames, p); u8(0); for (i = 0; i < n; i++) f32(v[i]); }
static void materialf(fp_enum f, fp_enum p, float v) { op(OP_MATERIALF); EN(fz_faces, f); EN(fz_mat_pnames, p); f32(v); }
static void color_material(fp_enum f, fp_enum m) { op(OP_COLOR_MATERIAL); EN(fz_faces, f); EN(fz_cm_modes, m); }
static void get_stats(void) { op(OP_GET_STATS); u8(0); }
static void tri_callback(int on) { op(OP_TRI_CALLBACK); u8((unsigned)on); }
static void write_counter(int on) { op(OP_WRITE_COUNTER); u8((unsigned)on); }
static void fast_paths(int on) { op(OP_FAST_PATHS); u8((unsigned)on); }
static void get_error(int code) { op(OP_GET_ERROR); i32(code); }
static void specular_mode(fp_enum m) { op(OP_SPECULAR_MODE); EN(fz_specular_modes, m); }
static void tolerance(float t) { op(OP_TOLERANCE); f32(t); }
static void quick_tri(unsigned seed, fp_enum m) { op(OP_QUICK_TRI); u8(seed); EN(fz_prims, m); }
static void draw_gen(fp_enum mode, int nv, int count, unsigned fl, unsigned gen, unsigned extra)
{
    op(OP_DRAW_ELEMENTS); EN(fz_prims, mode); u8((unsigned)nv); u8((unsigned)count);
    u8(fl | DE_GENERATE); u8(gen);
    if ((fl & DE_INDICES) && count > 0) u8(extra);
}

static void enable2(fp_enum c) { op(OP_ENABLE2); EN(fz_caps2, c); }
static void disable2(fp_enum c) { op(OP_DISABLE2); EN(fz_caps2, c); }
static void polygon_mode(fp_enum f, fp_enum m) { op(OP_POLYGON_MODE); EN(fz_faces, f); EN(fz_poly_modes, m); }
static void polygon_offset(float f, float u) { op(OP_POLYGON_OFFSET); f32(f); f32(u); }
static void line_width(float w) { op(OP_LINE_WIDTH); f32(w); }
static void point_size(float w) { op(OP_POINT_SIZE); f32(w); }
static void edge_flag(int f) { op(OP_EDGE_FLAG); u8((unsigned)f & 255u); }
static void draw_edges(unsigned pattern, fp_enum mode, int nv, int count, unsigned fl, unsigned gen)
{
    op(OP_DRAW_EDGES); u8(pattern); EN(fz_prims, mode); u8((unsigned)nv); u8((unsigned)count);
    u8(fl | DE_GENERATE); u8(gen);
    if ((fl & DE_INDICES) && count > 0) u8(0);
}
static void clip_plane(fp_enum pl, unsigned nulls, double a, double b, double c, double d)
{ op(OP_CLIP_PLANE); EN(fz_clip_planes, pl); u8(nulls); f64(a); f64(b); f64(c); f64(d); }
static void scissor(int x, int y, int w, int h) { op(OP_SCISSOR); i32(x); i32(y); i32(w); i32(h); }
static void color_mask(unsigned bits) { op(OP_COLOR_MASK); u8(bits); }
static void blend_func(fp_enum sf, fp_enum df) { op(OP_BLEND_FUNC); EN(fz_blend_factors, sf); EN(fz_blend_factors, df); }
static void alpha_func(fp_enum f, float ref) { op(OP_ALPHA_FUNC); EN(fz_depth_funcs, f); f32(ref); }
static void fog_mode(fp_enum m) { op(OP_FOG); u8(0); EN(fz_fog_pnames, FP_FOG_MODE); EN(fz_fog_modes, m); }
static void fogf(fp_enum pn, float v) { op(OP_FOG); u8(0); EN(fz_fog_pnames, pn); f32(v); }
static void fog_color(float r, float g, float b, float a)
{ op(OP_FOG); u8(1); EN(fz_fog_pnames, FP_FOG_COLOR); f32(r); f32(g); f32(b); f32(a); }
static void get_fog(fp_enum pn) { op(OP_FOG); u8(2); EN(fz_fog_pnames, pn); }
static void resize(int w, int h) { op(OP_RESIZE); u8((unsigned)(w - 1)); u8((unsigned)(h - 1)); }
static void threads(int n) { op(OP_THREADS); u8((unsigned)n); }
static void simd(fp_enum l) { op(OP_SIMD); EN(fz_simd_levels, l); }

static void tri(float x0, float y0, float z0, float x1, float y1, float z1,
                float x2, float y2, float z2)
{
    begin(FP_TRIANGLES); v3(x0, y0, z0); v3(x1, y1, z1); v3(x2, y2, z2); end();
}

/* A lit, smoothly curved triangle (normals diverge) under a perspective. */
static void lit_scene(fp_enum model)
{
    static const float pos0[4] = { 1, 1, 2, 0 }, pos1[4] = { -1, 0.5f, 1, 1 };
    static const float spec[4] = { 1, 1, 1, 1 }, red[4] = { 1, 0.2f, 0.1f, 1 };
    static const float sdir[3] = { 1, -0.5f, -1 };
    matrix_mode(FP_PROJECTION); load_identity();
    perspective(60.0, 1.0, 0.5, 10.0);
    matrix_mode(FP_MODELVIEW); load_identity();
    translate(0, 0, -3);
    enable(FP_LIGHTING); enable(FP_LIGHT0); enable(FP_LIGHT0 + 1);
    lightfv(FP_LIGHT0, FP_POSITION, pos0, 4);
    lightfv(FP_LIGHT0 + 1, FP_POSITION, pos1, 4);
    lightfv(FP_LIGHT0 + 1, FP_DIFFUSE, red, 4);
    lightfv(FP_LIGHT0 + 1, FP_SPOT_DIRECTION, sdir, 3);
    lightf(FP_LIGHT0 + 1, FP_SPOT_CUTOFF, 45.0f);
    lightf(FP_LIGHT0 + 1, FP_SPOT_EXPONENT, 8.0f);
    lightf(FP_LIGHT0 + 1, FP_LINEAR_ATTENUATION, 0.25f);
    materialfv(FP_FRONT_AND_BACK, FP_SPECULAR, spec, 4);
    materialf(FP_FRONT_AND_BACK, FP_SHININESS, 30.0f);
    enable(FP_DEPTH_TEST); enable(FP_NORMALIZE); is_enabled(FP_NORMALIZE);
    shade(model);
    tri_callback(1);
    clear(0);
    begin(FP_TRIANGLES);
    n3(-0.6f, -0.5f, 1); c3(1, 0, 0); v3(-1.5f, -1.25f, 0);
    n3(0.7f, -0.4f, 1); c3(0, 1, 0); v3(1.5f, -1.0f, -0.5f);
    n3(0, 0.8f, 0.6f); c3(0, 0, 1); v3(0.125f, 1.5f, 0.25f);
    end();
    get_stats();
}

/* ---- the seeds --------------------------------------------------------- */

/* Polygon modes with edge flags, offsets, wide lines and points, clip
 * planes, in differential mode. */
static void seed_polygon_modes(void)
{
    begin_seed(1, 48, 40, 0);
    tri_callback(1);
    enable(FP_DEPTH_TEST); shade(FP_SMOOTH);
    polygon_mode(FP_FRONT_AND_BACK, FP_LINE);
    quick_tri(3, FP_POLYGON); quick_tri(4, FP_QUADS);
    line_width(3.0f); point_size(4.0f);
    begin(FP_POLYGON);
    edge_flag(1); c3(1, 0, 0); v3(-0.9f, -0.8f, 0.1f);
    edge_flag(0); c3(0, 1, 0); v3(0.8f, -0.9f, -0.2f);
    edge_flag(1); c3(0, 0, 1); v3(0.7f, 0.8f, 0.3f);
    edge_flag(-3); v3(-0.6f, 0.9f, 0);
    end();
    polygon_mode(FP_BACK, FP_POINT); polygon_mode(FP_FRONT, FP_POINT);
    draw_edges(0x5a, FP_TRIANGLES, 12, 24, DE_COLORS | DE_INDICES, 4);
    draw_edges(0, FP_QUADS, 16, 16, DE_NORMALS, 5);
    polygon_mode(FP_FRONT_AND_BACK, FP_FILL);
    enable2(FP_POLYGON_OFFSET_FILL); enable2(FP_POLYGON_OFFSET_LINE);
    polygon_offset(2.0f, 4.0f);
    draw_edges(0xff, FP_TRIANGLE_STRIP, 10, 10, DE_COLORS, 6);
    polygon_offset(-1e20f, NAN);
    clip_plane(FP_CLIP_PLANE0, 0, 1, 0.25, 0, 0.1);
    clip_plane(FP_CLIP_PLANE0 + 1, 0, -0.5, 1, 0.25, 0.3);
    enable2(FP_CLIP_PLANE0); enable2(FP_CLIP_PLANE0 + 1);
    polygon_mode(FP_FRONT_AND_BACK, FP_LINE);
    quick_tri(7, FP_TRIANGLE_FAN);
    draw_edges(0x33, FP_POLYGON, 9, 9, 0, 7);
    polygon_mode(FP_FRONT_AND_BACK, FP_POINT); point_size(255.0f);
    quick_tri(8, FP_TRIANGLES);
    line_width(0.0f); point_size(INFINITY); line_width(300.0f);
    clip_plane(FP_CLIP_PLANE0 + FP_MAX_CLIP_PLANES, 0, 1, 0, 0, 0);
    clip_plane(FP_CLIP_PLANE0, 1, 0, 0, 0, 0);
    clip_plane(FP_CLIP_PLANE0 + 2, 2, 0, 1, 0, 0);
    polygon_mode(0x0406, FP_LINE); polygon_mode(FP_FRONT, 0x1B03);
    get_stats(); get_error(0);
}

/* Per-fragment state: scissor (and a scissored depth clear), colour mask,
 * blending, alpha test and fog, in differential mode. */
static void seed_fragment_ops(void)
{
    begin_seed(1, 40, 32, CF_CALLER_BUFFER | (4 << CF_STRIDE_SHIFT));
    tri_callback(1); write_counter(1);
    enable(FP_DEPTH_TEST); shade(FP_SMOOTH);
    quick_tri(11, FP_TRIANGLES);
    scissor(5, 4, 20, 17); enable2(FP_SCISSOR_TEST);
    clear_depth(0.25); clear(2); clear(1);
    quick_tri(12, FP_QUADS);
    color_mask(0); quick_tri(13, FP_TRIANGLES);
    color_mask(5); quick_tri(14, FP_TRIANGLE_STRIP);
    color_mask(15);
    enable2(FP_BLEND); blend_func(FP_SRC_ALPHA, FP_ONE_MINUS_SRC_ALPHA);
    c4(0.9f, 0.2f, 0.4f, 0.5f); quick_tri(15, FP_POLYGON);
    blend_func(FP_SRC_ALPHA_SATURATE, FP_DST_COLOR);
    blend_func(FP_ONE_MINUS_DST_ALPHA, FP_SRC_COLOR);
    quick_tri(16, FP_TRIANGLES);
    enable2(FP_ALPHA_TEST); alpha_func(FP_GREATER, 0.5f); quick_tri(17, FP_TRIANGLES);
    alpha_func(FP_NEVER, 0.0f); quick_tri(18, FP_TRIANGLES);
    alpha_func(FP_EQUAL, NAN);
    enable2(FP_FOG); fog_mode(FP_LINEAR); fogf(FP_FOG_START, 0.5f); fogf(FP_FOG_END, 0.5f);
    fog_color(0.2f, 0.3f, 0.9f, 1.0f); quick_tri(19, FP_TRIANGLES);
    fog_mode(FP_EXP2); fogf(FP_FOG_DENSITY, -1.0f); fogf(FP_FOG_DENSITY, 2.5f);
    shade(FP_PHONG); quick_tri(20, FP_TRIANGLES);
    get_fog(FP_FOG_COLOR); get_fog(FP_FOG_MODE); get_fog(0x0B61);
    op(OP_FOG); u8(3); EN(fz_fog_pnames, FP_FOG_COLOR);
    fog_mode(0x2600); scissor(0, 0, -1, 5); disable2(FP_SCISSOR_TEST);
    enable2(0x0BF2);
    get_stats(); get_error(0);
}

/* The logic op, both stipples, raster positions, rectangles of fragments
 * and the fast-Phong minimum area, in differential mode. */
static void seed_stipples(void)
{
    begin_seed(1, 48, 40, 0);
    tri_callback(1); write_counter(1);
    enable(FP_DEPTH_TEST); shade(FP_SMOOTH);
    op(OP_POLYGON_STIPPLE); u8(77); u8(3);
    op(OP_POLYGON_STIPPLE); u8(1);
    quick_tri(31, FP_TRIANGLES); quick_tri(32, FP_QUADS);
    op(OP_STENCIL); u8(0); u8(0);
    op(OP_ENABLE2); EN(fz_caps2, 0x0B90);
    quick_tri(33, FP_TRIANGLE_STRIP);
    op(OP_POLYGON_STIPPLE); u8(0);
    op(OP_POLYGON_STIPPLE); u8(2);
    op(OP_LINE_STIPPLE); i32(3); u8(0x3c); u8(0x0f); u8(1);
    quick_tri(34, FP_TRIANGLES);
    op(OP_POLYGON_MODE); EN(fz_faces, FP_FRONT_AND_BACK); EN(fz_poly_modes, FP_LINE);
    quick_tri(35, FP_POLYGON);
    op(OP_LINE_WIDTH); f32(3.0f);
    quick_tri(36, FP_TRIANGLES);
    op(OP_LINE_STIPPLE); i32(1000); u8(1); u8(0); u8(2);
    quick_tri(37, FP_QUADS);
    op(OP_LINE_STIPPLE); i32(-5); u8(0); u8(0); u8(0);
    op(OP_POLYGON_MODE); EN(fz_faces, FP_FRONT_AND_BACK); EN(fz_poly_modes, FP_FILL);
    enable2(0x0BF2);
    op(OP_LOGIC_OP); EN(fz_logic_ops, FP_LOGIC_XOR);
    quick_tri(38, FP_TRIANGLES);
    op(OP_LOGIC_OP); EN(fz_logic_ops, FP_LOGIC_SET + 1);
    op(OP_RASTER_POS); f32(0.25f); f32(-0.5f); f32(0.0f); f32(1.0f); u8(0);
    op(OP_RASTER_POS); f32(NAN); f32(0.0f); f32(0.0f); f32(1.0f); u8(0);
    op(OP_RASTER_POS); f32(0.0f); f32(0.0f); f32(0.0f); f32(1.0f); u8(3);
    op(OP_DRAW_FRAGMENTS); i32(5); i32(7); u8(12); u8(9); u8(128);
    f32(0.9f); f32(0.1f); f32(0.4f); f32(1.0f); u8(3); u8(0x5a);
    op(OP_DRAW_FRAGMENTS); i32(-4); i32(30); u8(16); u8(16); u8(0);
    f32(NAN); f32(2.0f); f32(-1.0f); f32(0.5f); u8(0);
    op(OP_DRAW_FRAGMENTS); i32(0); i32(0); u8(1); u8(1); u8(0);
    f32(0.0f); f32(0.0f); f32(0.0f); f32(0.0f); u8(4);
    disable2(0x0BF2);
    op(OP_FAST_MIN_AREA); f32(0.0f);
    shade(FP_FASTPHONG); enable(FP_LIGHTING); enable(FP_LIGHT0); tolerance(2.0f);
    quick_tri(39, FP_TRIANGLES);
    op(OP_FAST_MIN_AREA); f32(-1.0f);
    op(OP_FAST_MIN_AREA); f32(INFINITY);
    op(OP_FAST_MIN_AREA); f32(500.0f);
    quick_tri(40, FP_QUADS);
    op(OP_FEEDBACK); u8(1);
    quick_tri(41, FP_TRIANGLES); quick_tri(42, FP_LINE_STRIP); quick_tri(43, FP_POINTS);
    quick_tri(44, FP_QUADS);
    op(OP_FEEDBACK); u8(2);
    quick_tri(45, FP_TRIANGLES);
    op(OP_FEEDBACK); u8(0);
    get_stats(); get_error(0);
}

/* Resizing, thread counts, SIMD levels and the cycle model on one
 * context, in differential mode. */
static void seed_context_state(void)
{
    begin_seed(1, 24, 24, 0);
    tri_callback(1);
    enable(FP_DEPTH_TEST); shade(FP_FASTPHONG); enable(FP_LIGHTING); enable(FP_LIGHT0);
    quick_tri(21, FP_TRIANGLES);
    resize(40, 17); clear(0); quick_tri(22, FP_QUADS);
    threads(1); quick_tri(23, FP_TRIANGLES);
    threads(3); draw_gen(FP_TRIANGLES, 36, 96, DE_NORMALS | DE_INDICES, 1, 0);
    op(OP_THREADS); u8(255); i32(FP_MAX_THREADS + 1);
    simd(FP_SIMD_SSE2); quick_tri(24, FP_TRIANGLES);
    simd(FP_SIMD_AVX2); quick_tri(25, FP_TRIANGLES);
    simd(0x8F54); simd(FP_SIMD_AUTO);
    op(OP_PIPELINE); u8(1); quick_tri(26, FP_TRIANGLES);
    resize(8, 8);                                   /* refused: model on */
    op(OP_PIPELINE); u8(2); u8(1); u8(3); u8(3); u8(1); u8(1); u8(2); u8(9); u8(3);
    quick_tri(27, FP_TRIANGLE_STRIP);
    op(OP_PIPELINE); u8(0);
    op(OP_FINISH);
    write_counter(1); resize(64, 64);               /* refused: counter */
    write_counter(0); resize(64, 64); quick_tri(28, FP_TRIANGLES);
    op(OP_RESIZE); u8(255); i32(0); u8(0);          /* 0 x 1: invalid */
    op(OP_RESIZE); u8(255); i32(FP_MAX_SIZE + 1); u8(255); i32(-5);
    /* stencil: a buffer, a mask drawn, geometry through it, a resize */
    op(OP_STENCIL); u8(0); u8(0);
    op(OP_STENCIL); u8(4); i32(3); clear(4);
    op(OP_ENABLE2); EN(fz_caps2, 0x0B90);
    op(OP_STENCIL); u8(1); EN(fz_depth_funcs, FP_ALWAYS); i32(1); u32(0xffu);
    op(OP_STENCIL); u8(2); EN(fz_stencil_ops, FP_KEEP); EN(fz_stencil_ops, FP_INCR);
    EN(fz_stencil_ops, FP_REPLACE);
    quick_tri(30, FP_TRIANGLES);
    op(OP_STENCIL); u8(1); EN(fz_depth_funcs, FP_EQUAL); i32(1); u32(0xffu);
    op(OP_STENCIL); u8(2); EN(fz_stencil_ops, FP_INVERT); EN(fz_stencil_ops, FP_DECR);
    EN(fz_stencil_ops, FP_INCR);
    op(OP_STENCIL); u8(3); u32(0x0fu);
    enable2(FP_ALPHA_TEST); alpha_func(FP_GREATER, 0.25f);
    quick_tri(31, FP_QUADS); quick_tri(32, FP_TRIANGLE_FAN);
    polygon_mode(FP_FRONT_AND_BACK, FP_LINE); quick_tri(33, FP_POLYGON);
    polygon_mode(FP_FRONT_AND_BACK, FP_FILL); disable2(FP_ALPHA_TEST);
    resize(33, 21); clear(4); quick_tri(34, FP_TRIANGLES);
    op(OP_STENCIL); u8(0); u8(4);                   /* 16 bits: invalid */
    op(OP_STENCIL); u8(2); EN(fz_stencil_ops, 0x8507); EN(fz_stencil_ops, FP_KEEP);
    EN(fz_stencil_ops, FP_KEEP);
    op(OP_STENCIL); u8(0); u8(1); quick_tri(35, FP_TRIANGLES);
    create(20, 12, CF_CALLER_BUFFER); resize(30, 30); /* refused: caller's */
    quick_tri(29, FP_TRIANGLES);
    get_stats(); get_error(0);
}

static void seed_empty(void) { begin_seed(0, 16, 16, 0); }

static void seed_clear(void)
{
    begin_seed(0, 8, 5, CF_CALLER_BUFFER | (5 << CF_STRIDE_SHIFT));
    clear_color(0.25f, 0.5f, 0.75f, 1); clear(0);
    clear_color(NAN, INFINITY, -1, 2); clear(1);
    clear_depth(0.5); clear(2); clear_depth(NAN); clear(2); clear_depth(-INFINITY); clear(2);
    clear(3); clear(4); op(OP_CLEAR); u8(5); u32(0xffffffffu); get_error(0);
    op(OP_BUFFERS);
}

static void seed_viewport(void)
{
    static const int vps[][4] = {
        { 0, 0, 32, 32 }, { -16, -16, 32, 32 }, { 16, 16, 100000, 100000 },
        { -2147483647 - 1, 0, 2147483647, 1 }, { 0, 0, -1, 5 }, { 0, 0, 0, 0 },
        { 31, 31, 1, 1 }, { 32769, -32769, 16385, 16385 }, { 5, 3, 7, 20 }
    };
    size_t i;
    begin_seed(1, 32, 32, 0);
    shade(FP_SMOOTH);
    for (i = 0; i < sizeof vps / sizeof vps[0]; i++) {
        viewport(vps[i][0], vps[i][1], vps[i][2], vps[i][3]);
        c3(1, 0.5f, 0); tri(-1, -1, 0, 1, -1, 0, 0, 1, 0);
        c3(0, 0.5f, 1); tri(-2, -0.5f, 0, 2, -0.25f, 0, -0.5f, 3, 0);
        get_error(0);
    }
}

static void seed_depth(void)
{
    static const fp_enum funcs[] = { FP_NEVER, FP_LESS, FP_EQUAL, FP_LEQUAL, FP_GREATER,
                                     FP_NOTEQUAL, FP_GEQUAL, FP_ALWAYS, 0x0208 };
    size_t i;
    begin_seed(1, 24, 24, 0);
    enable(FP_DEPTH_TEST);
    depth_range(0.25, 0.75); depth_range(1.0, 0.0); depth_range(NAN, 2.0);
    depth_range(0.0, 1.0);
    clear(0);
    for (i = 0; i < sizeof funcs / sizeof funcs[0]; i++) {
        depth_func(funcs[i]);
        depth_mask((int)(i & 1));
        c3((float)i / 8.0f, 0.5f, 0.25f);
        tri(-1, -1, -0.5f, 1, -1, 0.5f, 0, 1, 0);
        tri(-1, 1, 0.5f, 1, 1, -0.5f, 0, -1, 0);
    }
    get_stats();
}

static void seed_enables(void)
{
    size_t i;
    begin_seed(0, 4, 4, 0);
    for (i = 0; i < (size_t)FZ_N(fz_caps); i++) {
        op(OP_ENABLE); u8((unsigned)i);
        op(OP_IS_ENABLED); u8((unsigned)i);
        op(OP_DISABLE); u8((unsigned)i);
        get_error(0);
    }
    op(OP_ENABLE); u8(255); u32(0x12345678u); get_error(0x0500);
}

static void seed_cull(void)
{
    static const fp_enum faces[] = { FP_FRONT, FP_BACK, FP_FRONT_AND_BACK, 0 };
    static const fp_enum winds[] = { FP_CW, FP_CCW, 0 };
    size_t f, w;
    begin_seed(1, 16, 16, 0);
    enable(FP_CULL_FACE);
    for (f = 0; f < 4; f++)
        for (w = 0; w < 3; w++) {
            cull_face(faces[f]); front_face(winds[w]);
            tri(-1, -1, 0, 1, -1, 0, 0, 1, 0);      /* CCW */
            tri(-1, -1, 0, 0, 1, 0, 1, -1, 0);      /* CW */
        }
    get_stats();
}

static void seed_lit(fp_enum model)
{
    begin_seed(1, 48, 48, 0);
    lit_scene(model);
}

static void seed_fastphong_many_lights(void)
{
    int i;
    static const float spec[4] = { 1, 1, 1, 1 };
    begin_seed(1, 40, 32, 0);
    quadratic(FP_QUADRATIC_TAYLOR_VERTEX);
    light_modeli(FP_LIGHT_MODEL_TWO_SIDE, 1);
    light_modeli(FP_LIGHT_MODEL_LOCAL_VIEWER, 1);
    for (i = 0; i < 8; i++) {
        float p[4];
        p[0] = (float)(i % 3) - 1.0f; p[1] = (float)(i / 3) - 1.0f; p[2] = 1.0f; p[3] = (float)(i & 1);
        enable(FP_LIGHT0 + (fp_enum)i);
        lightfv(FP_LIGHT0 + (fp_enum)i, FP_POSITION, p, 4);
        lightfv(FP_LIGHT0 + (fp_enum)i, FP_SPECULAR, spec, 4);
    }
    materialfv(FP_BACK, FP_SPECULAR, spec, 4);
    materialf(FP_FRONT, FP_SHININESS, 128.0f);
    materialf(FP_BACK, FP_SHININESS, 0.0f);
    enable(FP_LIGHTING);
    shade(FP_FASTPHONG);
    tri_callback(1);
    begin(FP_TRIANGLES);
    n3(-1, -1, 1); v3(-1, -1, 0); n3(1, -1, 1); v3(1, -1, 0); n3(0, 1, 0.25f); v3(0, 1, 0);
    n3(0, 0, 1); v3(-1, 1, 0); n3(0, 0, -1); v3(1, 1, 0); n3(1, 0, 0); v3(0, -1, 0);  /* CW: back */
    end();
    quadratic(FP_QUADRATIC_TAYLOR_CENTROID);
    color_material(FP_FRONT_AND_BACK, FP_SPECULAR); enable(FP_COLOR_MATERIAL);
    quick_tri(7, FP_TRIANGLE_FAN);
    get_stats();
}

static void seed_clip_w0(void)
{
    begin_seed(1, 32, 32, 0);
    matrix_mode(FP_PROJECTION); perspective(90.0, 1.0, 0.1, 100.0);
    matrix_mode(FP_MODELVIEW);
    shade(FP_SMOOTH); enable(FP_DEPTH_TEST);
    tri_callback(1);
    /* one vertex behind the eye: the triangle crosses w = 0 */
    begin(FP_TRIANGLES);
    c3(1, 0, 0); v3(-1, -1, -2);
    c3(0, 1, 0); v3(1, -1, -2);
    c3(0, 0, 1); v3(0, 0.5f, 3);
    end();
    /* straddling the eye plane exactly */
    tri(-1, -1, 0, 1, -1, -1, 0, 1, 1);
    /* w = 0 and negative w through vertex4 with identity projection */
    matrix_mode(FP_PROJECTION); load_identity(); matrix_mode(FP_MODELVIEW);
    begin(FP_TRIANGLES); v4(0, 0, 0, 0); v4(1, 0, 0, -1); v4(0, 1, 0, 1);
    v4(-1, -1, 0, -1); v4(1, -1, 0, -1); v4(0, 1, 0, -1); end();
    get_stats();
}

static void seed_huge(void)
{
    begin_seed(1, 64, 64, 0);
    shade(FP_PHONG); enable(FP_LIGHTING); enable(FP_LIGHT0);
    tri_callback(1); write_counter(1);
    tri(-1e6f, -1e6f, 0, 1e6f, -1e6f, 0, 0, 1e6f, 0);
    tri(-1e20f, -3e20f, 0.5f, 3e20f, -1e20f, 0.5f, 0, 1e30f, -0.5f);
    tri(-FLT_MAX, -FLT_MAX, 0, FLT_MAX, -FLT_MAX, 0, 0, FLT_MAX, 0);
    matrix_mode(FP_PROJECTION); ortho(-1e-30, 1e-30, -1e-30, 1e-30, -1, 1);
    matrix_mode(FP_MODELVIEW);
    tri(-1, -1, 0, 1, -1, 0, 0, 1, 0);
    get_stats();
}

static void seed_nan(void)
{
    begin_seed(0, 16, 16, 0);
    shade(FP_FASTPHONG); enable(FP_LIGHTING); enable(FP_LIGHT0);
    tri(NAN, 0, 0, 1, 0, 0, 0, 1, 0);
    tri(0, 0, 0, INFINITY, 0, 0, 0, 1, 0);
    tri(0, 0, 0, 1, 0, 0, 0, -INFINITY, 0);
    n3(NAN, 0, 1); tri(-1, -1, 0, 1, -1, 0, 0, 1, 0);
    n3(0, 0, 1); c4(NAN, INFINITY, -INFINITY, NAN); tri(-1, -1, 0, 1, -1, 0, 0, 1, 0);
    n3(0, 0, 0); c3(1, 1, 1); tri(-1, -1, 0, 1, -1, 0, 0, 1, 0);
    n3(1e-45f, 0, 0); tri(-1, -1, 0, 1, -1, 0, 0, 1, 0);
    begin(FP_TRIANGLES); v4(0, 0, 0, NAN); v4(1, 0, 0, 1); v4(0, 1, 0, 1e-45f); end();
    get_error(0); get_stats();
}

static void seed_matrix(void)
{
    int i;
    begin_seed(0, 8, 8, 0);
    for (i = 0; i < FP_MAX_MODELVIEW_DEPTH + 2; i++) { op(OP_PUSH_MATRIX); translate(0.01f, 0, 0); }
    get_error(0);
    for (i = 0; i < FP_MAX_MODELVIEW_DEPTH + 2; i++) op(OP_POP_MATRIX);
    get_error(0);
    matrix_mode(FP_PROJECTION);
    for (i = 0; i < FP_MAX_PROJECTION_DEPTH + 2; i++) { op(OP_PUSH_MATRIX); scale(1, 1, 1); }
    get_error(0);
    for (i = 0; i < FP_MAX_PROJECTION_DEPTH + 2; i++) op(OP_POP_MATRIX);
    matrix_mode(0x1702); get_error(0);
    op(OP_LOAD_MATRIX); u8(0); for (i = 0; i < 16; i++) f32((float)(i % 5) - 2.0f);
    op(OP_MULT_MATRIX); u8(5); f32(2); f32(3); f32(4); f32(0.5f); f32(-0.5f); f32(0);
    op(OP_MULT_MATRIX); u8(6);
    op(OP_LOAD_MATRIX); u8(7); f32(1); f32(1); f32(-1); f32(-1); f32(-0.2f); f32(0);
    op(OP_LOAD_MATRIX); u8(0); f32(NAN); for (i = 1; i < 16; i++) f32(1);
    op(OP_MULT_MATRIX); u8(4);
    op(OP_LOAD_MATRIX); u8(0xFF); op(OP_MULT_MATRIX); u8(0xFF);   /* NULL */
    op(OP_GET_MATRIX); EN(fz_matrix_modes, FP_PROJECTION); u8(0);
    op(OP_GET_MATRIX); EN(fz_matrix_modes, FP_MODELVIEW); u8(1);
    op(OP_GET_MATRIX); EN(fz_matrix_modes, 0x1702); u8(0);
    matrix_mode(FP_MODELVIEW);
    rotate(30, 0, 0, 1); rotate(45, 0, 0, 0); rotate(INFINITY, 1, 0, 0); rotate(1e30f, 1, 1, 1);
    rotate(90, FLT_MAX, FLT_MAX, FLT_MAX);
    translate(NAN, 0, 0); scale(0, 0, 0); scale(INFINITY, 1, 1);
    load_identity(); get_error(0);
}

static void seed_projections(void)
{
    begin_seed(1, 16, 16, 0);
    matrix_mode(FP_PROJECTION);
    frustum(-1, 1, -1, 1, 0, 10); frustum(-1, 1, -1, 1, 1, 1); frustum(1, 1, -1, 1, 1, 2);
    frustum(-1, 1, -1, 1, -1, 2); frustum(-1, 1, -1, 1, NAN, 2); frustum(-1, 1, -1, 1, 1e-300, 1e300);
    ortho(0, 0, 0, 1, 0, 1); ortho(-1, 1, -1, 1, 1, 1); ortho(-INFINITY, 1, -1, 1, -1, 1);
    ortho(-1e-40, 1e-40, -1, 1, -1, 1);
    perspective(0, 1, 1, 2); perspective(180, 1, 1, 2); perspective(60, 0, 1, 2);
    perspective(60, 1, 0, 2); perspective(60, 1, 2, 2); perspective(179.999, 1e-10, 1e-10, 1e10);
    get_error(0);
    load_identity(); frustum(-1, 1, -1, 1, 1, 3); matrix_mode(FP_MODELVIEW);
    tri(-1, -1, -2, 1, -1, -2, 0, 1, -2);
    load_identity();
    matrix_mode(FP_PROJECTION); load_identity(); ortho(-2, 2, -2, 2, 2, -2);
    matrix_mode(FP_MODELVIEW);
    tri(-1, -1, 1, 1, -1, 1, 0, 1, 1);
}

static void seed_begin_end(void)
{
    static const float d[4] = { 0.5f, 0.25f, 1, 1 };
    begin_seed(0, 16, 16, 0);
    end(); get_error(0);
    begin(FP_TRIANGLES); begin(FP_TRIANGLES); get_error(0);
    enable(FP_LIGHTING); viewport(0, 0, 4, 4); clear(0); matrix_mode(FP_PROJECTION);
    op(OP_PUSH_MATRIX); load_identity(); lightf(FP_LIGHT0, FP_SPOT_CUTOFF, 30);
    shade(FP_PHONG); traversal(FP_TRAVERSAL_BBOX); fast_paths(0);
    op(OP_DRAW_ELEMENTS); EN(fz_prims, FP_TRIANGLES); u8(3); u8(3); u8(DE_GENERATE); u8(0);
    materialfv(FP_FRONT, FP_DIFFUSE, d, 4);   /* allowed inside */
    v3(-1, -1, 0); v3(1, -1, 0);
    materialf(FP_FRONT, FP_SHININESS, 20);
    v3(0, 1, 0);
    get_error(0);
    end(); end();
    v3(0, 0, 0);
    begin(0x0001); begin(0x000A); get_error(0);
    begin(FP_POLYGON); v3(0, 0, 0); end();
    begin(FP_POLYGON); end();
}

static void seed_prims(void)
{
    static const fp_enum modes[] = { FP_TRIANGLES, FP_TRIANGLE_STRIP, FP_TRIANGLE_FAN,
                                     FP_QUADS, FP_QUAD_STRIP, FP_POLYGON };
    size_t m;
    int i;
    begin_seed(1, 32, 32, 0);
    shade(FP_FLAT);
    tri_callback(1);
    for (m = 0; m < 6; m++) {
        begin(modes[m]);
        for (i = 0; i < 9; i++) {
            float a = (float)i * 0.7f;
            c3((float)(i & 1), (float)((i >> 1) & 1), (float)((i >> 2) & 1));
            v3((i & 1 ? 0.75f : -0.75f) + 0.125f * (float)m, -1.0f + 0.25f * (float)i, a * 0.1f);
        }
        end();
    }
    get_stats();
}

static void seed_draw_generated(void)
{
    static const fp_enum modes[] = { FP_TRIANGLES, FP_TRIANGLE_STRIP, FP_TRIANGLE_FAN,
                                     FP_QUADS, FP_QUAD_STRIP, FP_POLYGON };
    size_t m;
    begin_seed(1, 32, 32, 0);
    enable(FP_LIGHTING); enable(FP_LIGHT0); enable(FP_DEPTH_TEST);
    tri_callback(1);
    for (m = 0; m < 6; m++) {
        shade(m & 1 ? FP_PHONG : FP_FASTPHONG);
        draw_gen(modes[m], 16, 54, DE_NORMALS | DE_COLORS | DE_INDICES, (unsigned)m, 0);
        draw_gen(modes[m], 25, 25, DE_NORMALS, (unsigned)(m + 4), 0);
    }
    get_stats();
}

static void seed_draw_errors(void)
{
    begin_seed(0, 16, 16, 0);
    draw_gen(FP_TRIANGLES, 9, 12, DE_INDICES, 1, 1 | 2 | (3 << 2));   /* index nv+3 */
    draw_gen(FP_TRIANGLES, 9, 12, DE_INDICES, 1, 1);                   /* raw index */
    u32(0xffffffffu);
    draw_gen(FP_TRIANGLES, 9, 9, DE_NULL_POS, 0, 0);
    draw_gen(FP_TRIANGLES, 9, 9, DE_NEG_NV, 0, 0);
    draw_gen(FP_TRIANGLES, 9, 9, DE_NEG_COUNT, 0, 0);
    draw_gen(FP_TRIANGLES, 0, 9, DE_INDICES, 0, 0);
    draw_gen(FP_TRIANGLES, 9, 0, 0, 0, 0);
    draw_gen(0x0001, 9, 9, 0, 0, 0);
    op(OP_DRAW_ELEMENTS); EN(fz_prims, FP_TRIANGLES); u8(3); u8(6); u8(0x40); /* count > nv, no indices */
    f32(0); f32(0); f32(0); f32(1); f32(0); f32(0); f32(0); f32(1); f32(0);
    get_error(0);
}

static void seed_draw_stream(void)
{
    int i;
    begin_seed(0, 16, 16, 0);
    op(OP_DRAW_ELEMENTS); EN(fz_prims, FP_TRIANGLE_STRIP); u8(4); u8(6);
    u8(DE_NORMALS | DE_COLORS | DE_INDICES);
    f32(-1); f32(-1); f32(0); f32(1); f32(-1); f32(0); f32(-1); f32(1); f32(0); f32(1); f32(1); f32(0);
    for (i = 0; i < 4; i++) { f32(0); f32(0); f32(1); }
    for (i = 0; i < 4; i++) { f32(i & 1 ? 1.0f : 0.0f); f32(0.5f); f32(i & 2 ? 1.0f : 0.0f); f32(1); }
    u8(0); u8(1); u8(2); u8(3); u8(2); u8(1);
}

static void seed_lights(void)
{
    static const float v[4] = { 0.5f, 0.5f, 0.5f, 1 }, bad[4] = { NAN, 0, 0, 1 };
    static const fp_enum pn[] = { FP_AMBIENT, FP_DIFFUSE, FP_SPECULAR, FP_POSITION,
                                  FP_SPOT_DIRECTION, FP_SPOT_EXPONENT, FP_SPOT_CUTOFF,
                                  FP_CONSTANT_ATTENUATION, FP_LINEAR_ATTENUATION,
                                  FP_QUADRATIC_ATTENUATION, FP_EMISSION, FP_SHININESS };
    size_t i;
    begin_seed(0, 16, 16, 0);
    for (i = 0; i < sizeof pn / sizeof pn[0]; i++) {
        int n = pn[i] == FP_SPOT_DIRECTION ? 3 : (pn[i] <= FP_POSITION ? 4 : 1);
        lightfv(FP_LIGHT0 + (fp_enum)(i % 8), pn[i], v, n);
        lightfv(FP_LIGHT0 + (fp_enum)(i % 8), pn[i], bad, n);
        lightf(FP_LIGHT0, pn[i], 1.0f);
    }
    lightf(FP_LIGHT0, FP_SPOT_EXPONENT, 200); lightf(FP_LIGHT0, FP_SPOT_EXPONENT, -1);
    lightf(FP_LIGHT0, FP_SPOT_CUTOFF, 100); lightf(FP_LIGHT0, FP_SPOT_CUTOFF, 180);
    lightf(FP_LIGHT0, FP_SPOT_CUTOFF, 0); lightf(FP_LIGHT0, FP_CONSTANT_ATTENUATION, -1);
    lightf(FP_LIGHT0, FP_CONSTANT_ATTENUATION, 0);
    lightf(FP_LIGHT0 + 8, FP_SPOT_CUTOFF, 10);
    op(OP_LIGHTFV); EN(fz_lights, FP_LIGHT0); EN(fz_light_pnames, FP_POSITION); u8(1);  /* NULL */
    f32(0); f32(0); f32(0); f32(0);
    get_error(0);
    enable(FP_LIGHTING); enable(FP_LIGHT0); shade(FP_SMOOTH);
    tri(-1, -1, 0, 1, -1, 0, 0, 1, 0);
    shade(FP_FASTPHONG);
    tri(-1, -1, 0, 1, -1, 0, 0, 1, 0);
}

static void seed_light_model(void)
{
    static const float amb[4] = { 0.1f, 0.2f, 0.3f, 1 }, nanv[4] = { NAN, NAN, NAN, NAN };
    static const float one = 1.0f;
    begin_seed(1, 16, 16, 0);
    light_modelfv(FP_LIGHT_MODEL_AMBIENT, amb, 4);
    light_modelfv(FP_LIGHT_MODEL_AMBIENT, nanv, 4);
    light_modelfv(FP_LIGHT_MODEL_LOCAL_VIEWER, &one, 1);
    light_modelfv(FP_LIGHT_MODEL_TWO_SIDE, &one, 1);
    light_modelfv(0x81F8, &one, 1);
    light_modeli(FP_LIGHT_MODEL_AMBIENT, 1); light_modeli(FP_LIGHT_MODEL_TWO_SIDE, -2147483647 - 1);
    op(OP_LIGHT_MODELFV); EN(fz_lm_pnames, FP_LIGHT_MODEL_TWO_SIDE); u8(1); f32(0);
    get_error(0);
    enable(FP_LIGHTING); enable(FP_LIGHT0); shade(FP_PHONG);
    tri(-1, -1, 0, 0, 1, 0, 1, -1, 0);   /* back face, two-sided */
    shade(FP_FASTPHONG);
    tri(-1, -1, 0, 0, 1, 0, 1, -1, 0);
}

static void seed_materials(void)
{
    static const fp_enum pn[] = { FP_AMBIENT, FP_DIFFUSE, FP_SPECULAR, FP_EMISSION,
                                  FP_AMBIENT_AND_DIFFUSE, FP_POSITION };
    static const fp_enum cm[] = { FP_AMBIENT, FP_DIFFUSE, FP_SPECULAR, FP_EMISSION,
                                  FP_AMBIENT_AND_DIFFUSE, FP_SHININESS };
    static const float v[4] = { 0.3f, 0.6f, 0.9f, 0.5f };
    size_t i;
    begin_seed(1, 24, 24, 0);
    enable(FP_LIGHTING); enable(FP_LIGHT0);
    for (i = 0; i < 6; i++) {
        materialfv(i & 1 ? FP_BACK : FP_FRONT_AND_BACK, pn[i], v, 4);
        color_material(i & 1 ? FP_FRONT : FP_FRONT_AND_BACK, cm[i]);
        enable(FP_COLOR_MATERIAL);
        shade(i & 1 ? FP_FASTPHONG : (i & 2 ? FP_SMOOTH : FP_PHONG));
        c4(0.9f, 0.1f, 0.4f, 0.75f);
        quick_tri((unsigned)i * 17u, FP_TRIANGLES);
        disable(FP_COLOR_MATERIAL);
    }
    materialf(FP_FRONT, FP_SHININESS, 129); materialf(FP_FRONT, FP_SHININESS, -0.001f);
    materialf(FP_FRONT, FP_SHININESS, NAN); materialf(FP_FRONT, FP_DIFFUSE, 1);
    materialf(0x0406, FP_SHININESS, 1); color_material(0, FP_AMBIENT);
    get_error(0);
}

static void seed_stats(void)
{
    begin_seed(0, 20, 20, 0);
    tri_callback(1); write_counter(1);
    quick_tri(1, FP_TRIANGLES); quick_tri(2, FP_TRIANGLE_STRIP);
    get_stats(); op(OP_GET_STATS); u8(1);
    op(OP_RESET_STATS);
    quick_tri(3, FP_POLYGON);
    tri_callback(2); quick_tri(4, FP_QUADS);
    tri_callback(0); quick_tri(5, FP_QUADS);
    write_counter(0); quick_tri(6, FP_QUAD_STRIP);
    write_counter(1); tri_callback(1); quick_tri(7, FP_TRIANGLE_FAN);
    get_stats();
}

static void seed_fast_paths(void)
{
    static const fp_enum models[] = { FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG };
    size_t i;
    begin_seed(1, 16, 16, 0);
    enable(FP_LIGHTING); enable(FP_LIGHT0);
    for (i = 0; i < 8; i++) {
        shade(models[i % 4]);
        if (i >= 4) enable(FP_DEPTH_TEST);
        fast_paths((int)(i & 1));
        op(OP_SPAN_NAME);
        quick_tri((unsigned)i, FP_TRIANGLES);
    }
    shade(0x1D02); shade(0x8F02); traversal(0x8F13); quadratic(0x8F22);
    get_error(0);
}

static void seed_buffers(void)
{
    static const fp_enum models[] = { FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG };
    int p;
    begin_seed(1, 13, 7, CF_CALLER_BUFFER | (2 << CF_STRIDE_SHIFT));
    for (p = 0; p < 8; p++) {
        create(1 + 7 * p, 1 + 5 * p, CF_CALLER_BUFFER | ((unsigned)p << CF_STRIDE_SHIFT));
        enable(FP_LIGHTING); enable(FP_LIGHT0); shade(models[p % 4]);
        write_counter(1);
        begin(FP_QUADS); v3(-1.5f, -1.5f, 0); v3(1.5f, -1.5f, 0); v3(1.5f, 1.5f, 0); v3(-1.5f, 1.5f, 0); end();
        op(OP_BUFFERS);
    }
}

static void seed_create(void)
{
    int b;
    begin_seed(0, 1, 1, 1u << CF_BAD_SHIFT);
    quick_tri(9, FP_TRIANGLES);
    for (b = 1; b < 8; b++) {
        create(b * 9, 65 - b * 9, ((unsigned)b << CF_BAD_SHIFT) | (b & 1 ? CF_NULL_ERR : 0) | (b & 2 ? CF_CALLER_BUFFER : 0));
        quick_tri((unsigned)b, FP_TRIANGLES);
    }
    create(64, 64, 0);
    quick_tri(99, FP_QUADS);
}

static void seed_null(void)
{
    int i;
    begin_seed(0, 2, 2, 0);
    for (i = 0; i < 12; i++) { op(OP_NULL_CTX); u8((unsigned)i); }
    op(OP_VERTEX3FV); u8(1); f32(0); f32(0); f32(0);
    op(OP_NORMAL3FV); u8(1); f32(0); f32(0); f32(0);
    op(OP_COLOR4FV); u8(1); f32(0); f32(0); f32(0); f32(0);
    begin(FP_TRIANGLES);
    op(OP_VERTEX3FV); u8(0); f32(-1); f32(-1); f32(0);
    op(OP_NORMAL3FV); u8(0); f32(0); f32(1); f32(0);
    op(OP_COLOR4FV); u8(0); f32(1); f32(0); f32(1); f32(1);
    op(OP_VERTEX3FV); u8(0); f32(1); f32(-1); f32(0);
    op(OP_VERTEX3FV); u8(0); f32(0); f32(1); f32(0);
    end();
    get_error(0);
}

static void seed_traversals(void)
{
    static const fp_enum tr[] = { FP_TRAVERSAL_CWH, FP_TRAVERSAL_BBOX, FP_TRAVERSAL_PINEDA };
    int i;
    begin_seed(0, 40, 40, 0);
    tri_callback(1);
    for (i = 0; i < 3; i++) {
        traversal(tr[i]);
        /* thin slivers, a vertex at the bottom with middle x, vertical and horizontal edges */
        tri(-1, 0.9f, 0, 1, 1, 0, 0.99f, -1, 0);
        tri(-0.5f, -1, 0, 0.9f, 0.8f, 0, -0.9f, 0.2f, 0);
        tri(-1, -1, 0, -1, 1, 0, 1, 1, 0);
        tri(-1, -1, 0, 1, -1, 0, 1, 1, 0);
        tri(0, -1, 0, 0.02f, 1, 0, 0.01f, 1, 0);
        quick_tri((unsigned)(i + 40), FP_TRIANGLE_FAN);
    }
    get_stats();
}

static void seed_diff_scene(void)
{
    begin_seed(1, 48, 40, CF_CALLER_BUFFER | (3 << CF_STRIDE_SHIFT));
    tri_callback(1); write_counter(1);
    enable(FP_DEPTH_TEST); enable(FP_LIGHTING); enable(FP_LIGHT0);
    matrix_mode(FP_PROJECTION); frustum(-1, 1, -1, 1, 1, 20); matrix_mode(FP_MODELVIEW);
    translate(0, 0, -3); rotate(30, 1, 1, 0);
    shade(FP_FASTPHONG);
    draw_gen(FP_TRIANGLES, 36, 96, DE_NORMALS | DE_INDICES, 1, 0);
    rotate(60, 0, 1, 0); shade(FP_PHONG); depth_func(FP_LEQUAL);
    draw_gen(FP_TRIANGLE_STRIP, 25, 40, DE_NORMALS | DE_COLORS | DE_INDICES, 2, 0);
    shade(FP_SMOOTH); viewport(-10, 5, 50, 30);
    draw_gen(FP_QUAD_STRIP, 16, 16, DE_COLORS, 3, 0);
    get_stats();
}

static void seed_degenerate(void)
{
    begin_seed(1, 16, 16, 0);
    tri_callback(1);
    tri(0, 0, 0, 0, 0, 0, 0, 0, 0);
    tri(-1, -1, 0, 0, 0, 0, 1, 1, 0);
    tri(0.01f, 0.01f, 0, 0.02f, 0.01f, 0, 0.01f, 0.02f, 0);
    tri(0.0625f, 0.0625f, 0, 0.1875f, 0.0625f, 0, 0.0625f, 0.1875f, 0);
    tri(-1, -1, 0, 1, -1, 0, -1, 1, 0); tri(1, -1, 0, 1, 1, 0, -1, 1, 0);  /* shared edge */
    get_stats();
}

static void seed_quick(void)
{
    unsigned i;
    begin_seed(1, 32, 24, 0);
    enable(FP_DEPTH_TEST); tri_callback(1);
    for (i = 0; i < 24; i++) {
        if (i % 6 == 0) shade(i / 6 == 0 ? FP_FLAT : i / 6 == 1 ? FP_SMOOTH : i / 6 == 2 ? FP_PHONG : FP_FASTPHONG);
        if (i == 12) { enable(FP_LIGHTING); enable(FP_LIGHT0); }
        quick_tri(i * 37u, fz_prims[i % 6]);
    }
    get_stats();
}

static void seed_raw_floats(void)
{
    begin_seed(0, 16, 16, 0);
    /* raw-bit floats: denormals, signalling NaN, huge */
    v3(0, 0, 0);   /* outside begin/end */
    begin(FP_TRIANGLES);
    op(OP_VERTEX3); u8(192); u32(0x00000001u); u8(192); u32(0x7f800001u); u8(192); u32(0x80000001u);
    op(OP_VERTEX3); u8(192); u32(0x3f800000u); u8(192); u32(0x00800000u); u8(192); u32(0x7f7fffffu);
    op(OP_VERTEX3); u8(192); u32(0xbf800000u); u8(192); u32(0x3f000000u); u8(192); u32(0x00000000u);
    end();
    clear_depth(1e-310);
    op(OP_CLEAR_DEPTH); u8(0xFF); u32(0); u32(0x7ff80000u);
    depth_range(1e-310, 0.9999999999999999);
}

static void seed_w_variants(void)
{
    begin_seed(1, 32, 32, 0);
    shade(FP_PHONG); enable(FP_LIGHTING); enable(FP_LIGHT0);
    light_modeli(FP_LIGHT_MODEL_LOCAL_VIEWER, 1);
    tri_callback(1);
    begin(FP_TRIANGLES);
    n3(0, 0, 1); v4(-1, -1, 0, 1); n3(1, 0, 1); v4(2, -2, 0, 2); n3(0, 1, 1); v4(0, 4, 0, 4);
    n3(0, 0, 1); v4(-1, -1, 0, 0.5f); v4(1, -1, 0, 1e-20f); v4(0, 1, 0, 1);
    v4(-1, -1, 0, -1); v4(1, -1, 0, 1); v4(0, 1, 0, 1);
    end();
    shade(FP_FASTPHONG);
    begin(FP_TRIANGLES);
    v4(-1, -1, 0, 1); v4(2, -2, 0, 2); v4(0, 4, 0, 4);
    v4(-1, -1, 0, -1); v4(1, -1, 0, 1); v4(0, 1, 0, 1);
    end();
    get_stats();
}

static void seed_two_side(void)
{
    static const fp_enum models[] = { FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG };
    static const float back[4] = { 0.1f, 0.9f, 0.2f, 1 }, spec[4] = { 1, 1, 1, 1 };
    int i;
    begin_seed(1, 24, 24, 0);
    enable(FP_LIGHTING); enable(FP_LIGHT0);
    light_modeli(FP_LIGHT_MODEL_TWO_SIDE, 1);
    materialfv(FP_BACK, FP_DIFFUSE, back, 4);
    materialfv(FP_FRONT_AND_BACK, FP_SPECULAR, spec, 4);
    materialf(FP_FRONT_AND_BACK, FP_SHININESS, 10);
    tri_callback(1);
    for (i = 0; i < 8; i++) {
        shade(models[i % 4]);
        if (i == 4) { color_material(FP_FRONT_AND_BACK, FP_AMBIENT_AND_DIFFUSE); enable(FP_COLOR_MATERIAL); }
        c3(1, 0.5f, 0.25f);
        n3(0.25f, 0.25f, 1); v3(0, 0, 0);
        begin(FP_TRIANGLES);
        n3(0.5f, 0, 1); v3(-1, -1, 0); n3(0, 0.5f, 1); v3(-0.25f, 1, 0); n3(0, 0, 1); v3(1, -1, 0);  /* CW: back */
        end();
    }
    get_stats();
}

/* A vertex at the clip-space origin (w = 0) is inside every clip plane. */
static void seed_w0_origin(void)
{
    begin_seed(0, 16, 16, 0);
    tri_callback(1);
    enable(FP_DEPTH_TEST);
    depth_range(0.25, 0.75);
    clear(2);
    begin(FP_TRIANGLES);
    c3(1, 0, 0); v4(0, 0, 0, 0);
    c3(0, 1, 0); v4(1, 0, 0, 1);
    c3(0, 0, 1); v4(0, 1, 0, 1);
    end();
    get_stats();
}

static void seed_depth_oracles(void)
{
    begin_seed(1, 16, 16, 0);
    enable(FP_DEPTH_TEST); depth_range(0.5, 0.5); clear(0);
    quick_tri(3, FP_TRIANGLES);
    depth_mask(0); quick_tri(4, FP_TRIANGLES);
    depth_mask(1); depth_func(FP_NEVER); quick_tri(5, FP_TRIANGLES);
    depth_func(FP_ALWAYS); depth_range(1, 0); quick_tri(6, FP_QUADS);
    disable(FP_DEPTH_TEST); quick_tri(7, FP_QUADS);
    enable(FP_CULL_FACE); cull_face(FP_FRONT_AND_BACK); quick_tri(8, FP_POLYGON);
    get_stats();
}

/* Fast Phong variants: quadratic constructions, specular modes, tolerance. */
static void seed_fastphong_modes(void)
{
    static const fp_enum quads[] = { 0x8F20, 0x8F21, 0x8F22, 0x8F23 };
    static const fp_enum specs[] = { 0x8F30, 0x8F31, 0x8F32 };
    static const float tols[] = { 0.0f, 0.5f, 4.0f, -1.0f, NAN, INFINITY };
    static const float spec[4] = { 1, 1, 1, 1 };
    int i;
    begin_seed(1, 40, 40, 0);
    enable(FP_LIGHTING); enable(FP_LIGHT0); enable(FP_LIGHT0 + 1);
    materialfv(FP_FRONT_AND_BACK, FP_SPECULAR, spec, 4);
    materialf(FP_FRONT_AND_BACK, FP_SHININESS, 40);
    shade(FP_FASTPHONG); tri_callback(1);
    for (i = 0; i < 12; i++) {
        quadratic(quads[i % 4]); specular_mode(specs[i % 3]); tolerance(tols[i % 6]);
        draw_gen(i & 1 ? FP_TRIANGLES : FP_TRIANGLE_STRIP, 16, 24,
                 DE_NORMALS | DE_INDICES, (unsigned)(1 + (i & 2)), 0);
    }
    get_error(0); get_stats();
}

/* Eight specular lights with the specular colour tracked by colour
 * material: 3 + 2 * 8 fast-Phong quadratics, more than FP_MAX_QUAD. */
static void seed_quad_overflow(void)
{
    static const float white[4] = { 1, 1, 1, 1 };
    int i;
    begin_seed(0, 16, 16, 0);
    enable(FP_LIGHTING);
    for (i = 0; i < 8; i++) {
        enable(FP_LIGHT0 + (fp_enum)i);
        lightfv(FP_LIGHT0 + (fp_enum)i, FP_SPECULAR, white, 4);
    }
    color_material(FP_FRONT_AND_BACK, FP_SPECULAR);
    enable(FP_COLOR_MATERIAL);
    shade(FP_FASTPHONG);
    begin(FP_TRIANGLES);
    n3(-0.5f, -0.5f, 1); v3(-1, -1, 0);
    n3(0.5f, -0.5f, 1); v3(1, -1, 0);
    n3(0, 0.5f, 1); v3(0, 1, 0);
    end();
}

struct seed { const char *name; void (*fn)(void); };

static void s_flat(void) { seed_lit(FP_FLAT); }
static void s_smooth(void) { seed_lit(FP_SMOOTH); }
static void s_phong(void) { seed_lit(FP_PHONG); }
static void s_fast(void) { seed_lit(FP_FASTPHONG); }

static const struct seed seeds[] = {
    { "seed-empty", seed_empty },
    { "seed-clear", seed_clear },
    { "seed-viewport", seed_viewport },
    { "seed-depth", seed_depth },
    { "seed-enables", seed_enables },
    { "seed-cull", seed_cull },
    { "seed-lit-flat", s_flat },
    { "seed-lit-smooth", s_smooth },
    { "seed-lit-phong", s_phong },
    { "seed-lit-fastphong", s_fast },
    { "seed-fastphong-8-lights", seed_fastphong_many_lights },
    { "seed-clip-w0", seed_clip_w0 },
    { "seed-huge-triangle", seed_huge },
    { "seed-nan-vertices", seed_nan },
    { "seed-matrix-stack", seed_matrix },
    { "seed-projections", seed_projections },
    { "seed-begin-end-misuse", seed_begin_end },
    { "seed-primitive-modes", seed_prims },
    { "seed-draw-generated", seed_draw_generated },
    { "seed-draw-errors", seed_draw_errors },
    { "seed-draw-stream", seed_draw_stream },
    { "seed-lights", seed_lights },
    { "seed-light-model", seed_light_model },
    { "seed-materials", seed_materials },
    { "seed-stats", seed_stats },
    { "seed-fast-paths", seed_fast_paths },
    { "seed-caller-buffers", seed_buffers },
    { "seed-create", seed_create },
    { "seed-null", seed_null },
    { "seed-traversals", seed_traversals },
    { "seed-diff-scene", seed_diff_scene },
    { "seed-degenerate", seed_degenerate },
    { "seed-quick-tris", seed_quick },
    { "seed-raw-floats", seed_raw_floats },
    { "seed-w-variants", seed_w_variants },
    { "seed-two-side", seed_two_side },
    { "seed-depth-oracles", seed_depth_oracles },
    { "seed-fastphong-modes", seed_fastphong_modes },
    { "seed-polygon-modes", seed_polygon_modes },
    { "seed-fragment-ops", seed_fragment_ops },
    { "seed-context-state", seed_context_state },
    { "seed-stipples", seed_stipples },
    { "bug-w0-origin-vertex-trivially-accepted", seed_w0_origin },
    { "bug-fastphong-8-tracked-specular-lights-quadratic-overflow", seed_quad_overflow },
};

int main(int argc, char **argv)
{
    size_t i;
    if (argc != 2) { fprintf(stderr, "usage: %s OUTDIR\n", argv[0]); return 1; }
    for (i = 0; i < sizeof seeds / sizeof seeds[0]; i++) {
        char path[4096];
        FILE *f;
        seeds[i].fn();
        snprintf(path, sizeof path, "%s/%s", argv[1], seeds[i].name);
        f = fopen(path, "wb");
        if (!f || fwrite(buf, 1, len, f) != len || fclose(f) != 0) { perror(path); return 1; }
        printf("%s: %zu bytes\n", path, len);
    }
    return 0;
}
