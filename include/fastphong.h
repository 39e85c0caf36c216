/*
 * fastphong.h - the one public header of libfastphong.
 *
 * A portable C99 software rasterizer that implements the machine of
 * "Design of a Rasterizer Architecture for Fast Phong Shading" (Choi, Wee,
 * Hwang): the paper's triangle traversal, its reference/current interpolator
 * registers and Bishop & Weimer's quadratic ("fast Phong") shading, behind an
 * immediate-mode API shaped like OpenGL 1.x.
 *
 * Conventions
 *  - Every call takes the context first.  A NULL context is ignored: the
 *    call does nothing; queries return 0, NULL or "" and fp_get_error(NULL)
 *    returns FP_INVALID_OPERATION.
 *  - Enum values equal OpenGL's where OpenGL has the same name, so a GL layer
 *    maps calls one-to-one.  FP_PHONG and FP_FASTPHONG are ours.
 *  - Errors follow GL semantics: the first error is recorded and kept until
 *    fp_get_error() reads and clears it; the offending call has no effect.
 *    fp_get_error_message() describes the recorded error in words.
 *  - Matrices are column-major float[16], as in GL.
 *  - The colour buffer is RGBA8 (bytes R,G,B,A), origin bottom-left as in GL:
 *    row 0 is the bottom row; pixel (x,y) lives at base + y*stride + 4*x.
 *  - The depth buffer holds 32-bit unsigned depth (window z * (2^32-1)).
 */
#ifndef FASTPHONG_H
#define FASTPHONG_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32) && defined(FP_BUILDING_LIBRARY)
#define FP_API __declspec(dllexport)
#elif defined(_WIN32)
#define FP_API
#elif defined(__GNUC__) && defined(FP_BUILDING_LIBRARY)
#define FP_API __attribute__((visibility("default")))
#else
#define FP_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define FP_VERSION_MAJOR 0
#define FP_VERSION_MINOR 1

typedef struct fp_context fp_context;
typedef unsigned int fp_enum;

/* ---- errors (GL values) ------------------------------------------------ */
#define FP_NO_ERROR          0
#define FP_INVALID_ENUM      0x0500
#define FP_INVALID_VALUE     0x0501
#define FP_INVALID_OPERATION 0x0502
#define FP_STACK_OVERFLOW    0x0503
#define FP_STACK_UNDERFLOW   0x0504
#define FP_OUT_OF_MEMORY     0x0505

/* ---- primitives (GL values) --------------------------------------------
 * Points and lines are drawn at width 1, aliased, with the per-vertex
 * colours in every shading mode (lib/lines.c).                            */
#define FP_POINTS         0x0000
#define FP_LINES          0x0001
#define FP_LINE_LOOP      0x0002
#define FP_LINE_STRIP     0x0003
#define FP_TRIANGLES      0x0004
#define FP_TRIANGLE_STRIP 0x0005
#define FP_TRIANGLE_FAN   0x0006
#define FP_QUADS          0x0007
#define FP_QUAD_STRIP     0x0008
#define FP_POLYGON        0x0009

/* ---- matrices ----------------------------------------------------------- */
#define FP_MODELVIEW  0x1700
#define FP_PROJECTION 0x1701

/* ---- enables ------------------------------------------------------------ */
#define FP_CULL_FACE  0x0B44
#define FP_LIGHTING   0x0B50
#define FP_DEPTH_TEST 0x0B71
#define FP_NORMALIZE  0x0BA1
#define FP_COLOR_MATERIAL 0x0B57
#define FP_SCISSOR_TEST   0x0C11
#define FP_BLEND          0x0BE2
#define FP_ALPHA_TEST     0x0BC0
#define FP_POLYGON_OFFSET_FILL 0x8037
#define FP_POLYGON_OFFSET_POINT 0x2A01   /* polygons drawn as points (fp_polygon_mode) */
#define FP_POLYGON_OFFSET_LINE  0x2A02   /* polygons drawn as lines */
#define FP_FOG            0x0B60
#define FP_STENCIL_TEST   0x0B90   /* needs a stencil buffer (fp_stencil_buffer) */
#define FP_COLOR_LOGIC_OP 0x0BF2   /* fp_logic_op instead of blending */
#define FP_POLYGON_STIPPLE 0x0B42  /* fp_polygon_stipple on filled triangles */
#define FP_LINE_STIPPLE   0x0B24   /* fp_line_stipple on lines */
#define FP_CLIP_PLANE0    0x3000   /* FP_CLIP_PLANE0 + i, i < FP_MAX_CLIP_PLANES */
#define FP_MAX_CLIP_PLANES 8

/* ---- fog (GL values) ----------------------------------------------------- */
#define FP_FOG_DENSITY 0x0B62
#define FP_FOG_START   0x0B63
#define FP_FOG_END     0x0B64
#define FP_FOG_MODE    0x0B65
#define FP_FOG_COLOR   0x0B66
#define FP_LINEAR      0x2601
#define FP_EXP         0x0800
#define FP_EXP2        0x0801

/* ---- blend factors (GL values) ------------------------------------------ */
#define FP_FACTOR_ZERO         0   /* GL_ZERO (FP_ZERO belongs to math.h) */
#define FP_FACTOR_ONE          1   /* GL_ONE */
#define FP_SRC_COLOR           0x0300
#define FP_ONE_MINUS_SRC_COLOR 0x0301
#define FP_SRC_ALPHA           0x0302
#define FP_ONE_MINUS_SRC_ALPHA 0x0303
#define FP_DST_ALPHA           0x0304
#define FP_ONE_MINUS_DST_ALPHA 0x0305
#define FP_DST_COLOR           0x0306
#define FP_ONE_MINUS_DST_COLOR 0x0307
#define FP_SRC_ALPHA_SATURATE  0x0308
#define FP_LIGHT0     0x4000   /* FP_LIGHT0 + i, i < FP_MAX_LIGHTS */
#define FP_MAX_LIGHTS 8

/* ---- polygon modes (GL values) ----------------------------------------- */
#define FP_POINT 0x1B00
#define FP_LINE  0x1B01
#define FP_FILL  0x1B02

/* ---- faces, winding, depth funcs --------------------------------------- */
#define FP_FRONT          0x0404
#define FP_BACK           0x0405
#define FP_FRONT_AND_BACK 0x0408
#define FP_CW  0x0900
#define FP_CCW 0x0901
#define FP_NEVER    0x0200
#define FP_LESS     0x0201
#define FP_EQUAL    0x0202
#define FP_LEQUAL   0x0203
#define FP_GREATER  0x0204
#define FP_NOTEQUAL 0x0205
#define FP_GEQUAL   0x0206
#define FP_ALWAYS   0x0207

/* ---- clear bits ---------------------------------------------------------- */
#define FP_DEPTH_BUFFER_BIT 0x00000100
#define FP_COLOR_BUFFER_BIT 0x00004000
#define FP_STENCIL_BUFFER_BIT 0x00000400   /* ignored without a stencil buffer */

/* ---- stencil operations (GL values; FP_FACTOR_ZERO is GL_ZERO) ---------- */
#define FP_KEEP    0x1E00
#define FP_REPLACE 0x1E01
#define FP_INCR    0x1E02
#define FP_DECR    0x1E03
#define FP_INVERT  0x150A

/* ---- lights and materials (GL values) ----------------------------------- */
#define FP_AMBIENT               0x1200
#define FP_DIFFUSE               0x1201
#define FP_SPECULAR              0x1202
#define FP_POSITION              0x1203
#define FP_SPOT_DIRECTION        0x1204
#define FP_SPOT_EXPONENT         0x1205
#define FP_SPOT_CUTOFF           0x1206
#define FP_CONSTANT_ATTENUATION  0x1207
#define FP_LINEAR_ATTENUATION    0x1208
#define FP_QUADRATIC_ATTENUATION 0x1209
#define FP_EMISSION              0x1600
#define FP_SHININESS             0x1601
#define FP_AMBIENT_AND_DIFFUSE   0x1602
#define FP_LIGHT_MODEL_LOCAL_VIEWER 0x0B51
#define FP_LIGHT_MODEL_TWO_SIDE     0x0B52
#define FP_LIGHT_MODEL_AMBIENT      0x0B53

/* ---- shade models ---------------------------------------------------------
 * FP_FLAT      one colour per triangle: lighting at the provoking vertex (GL).
 * FP_SMOOTH    Gouraud: lighting per vertex, colours interpolated
 *              perspective-correctly.  FP_GOURAUD is the same value.
 * FP_PHONG     exact per-pixel Phong: the normal (and, where lights are
 *              positional, spots are used or the viewer is local, the eye
 *              position) is interpolated perspective-correctly, normalized
 *              and lit with the full GL 1.x equation at every pixel.
 * FP_FASTPHONG the paper's fast Phong: per light, quadratics in screen x,y
 *              of N.L/|N| and N.H/|N| (Bishop & Weimer), stepped by exact
 *              integer forward differences; the specular power comes from a
 *              table.  Error bound: see docs in lib/funit.c and README.    */
#define FP_FLAT      0x1D00
#define FP_SMOOTH    0x1D01
#define FP_GOURAUD   FP_SMOOTH
#define FP_PHONG     0x8F00
#define FP_FASTPHONG 0x8F01

/* ---- triangle traversals (per context) ----------------------------------
 * All give bit-identical images; they differ in the positions they visit. */
#define FP_TRAVERSAL_CWH    0x8F10  /* the paper's (Choi, Wee, Hwang) default */
#define FP_TRAVERSAL_BBOX   0x8F11  /* every pixel of the bounding box        */
#define FP_TRAVERSAL_PINEDA 0x8F12  /* Pineda's, as the paper describes it    */

/* ---- fast Phong quadratic construction (fp_quadratic) -------------------
 * TAYLOR_*: Bishop & Weimer's second-order Taylor series of N.L/|N| with a
 * screen-linear normal, about the centroid (default) or the top vertex.
 * FIT6: the quadratic through the exact values at the vertices and edge
 * midpoints; neighbours agree along shared edges (no seams).             */
#define FP_QUADRATIC_TAYLOR_CENTROID 0x8F20 /* default */
#define FP_QUADRATIC_TAYLOR_VERTEX   0x8F21
#define FP_QUADRATIC_FIT6            0x8F22

/* ---- fast Phong specular (fp_specular_mode) ----------------------------
 * POWER_TABLE: a quadratic of N.H/|N|, the power from a table (B&W).
 * QUADRATIC: one quadratic of the whole term (N.H/|N|)^p, as the paper.  */
#define FP_SPECULAR_POWER_TABLE 0x8F30 /* default */
#define FP_SPECULAR_QUADRATIC   0x8F31

/* ---- limits --------------------------------------------------------------- */
#define FP_MAX_SIZE              16384 /* buffer and viewport width/height */
#define FP_MAX_MODELVIEW_DEPTH   32
#define FP_MAX_PROJECTION_DEPTH  4
#define FP_SUBPIXEL_BITS         8

/* ---- context --------------------------------------------------------------
 * fp_context_create: colour may be NULL, then the context allocates (and
 * owns) the colour buffer and stride is ignored.  Otherwise stride is the
 * row pitch in bytes, >= 4*width.  Sizes are 1..FP_MAX_SIZE.  The depth
 * buffer is always owned by the context.  On failure returns NULL and, if
 * err is non-NULL, stores an FP_* error code there.                        */
FP_API fp_context *fp_context_create(void *color, int width, int height,
                                     int stride, fp_enum *err);
FP_API void fp_context_destroy(fp_context *ctx);
FP_API uint8_t *fp_color_buffer(fp_context *ctx, int *width, int *height,
                                int *stride);
FP_API const uint32_t *fp_depth_buffer(fp_context *ctx);
/* fp_resize: new colour and depth buffers of width x height (1..
 * FP_MAX_SIZE), cleared to 0 and to the far depth; all state is kept.
 * Only for contexts that own their colour buffer (FP_INVALID_OPERATION
 * otherwise, while the pipeline model is on, and while a write counter is
 * installed: its array has the old size; see fp_set_write_counter).     */
FP_API void fp_resize(fp_context *ctx, int width, int height);

FP_API fp_enum fp_get_error(fp_context *ctx);
FP_API const char *fp_get_error_message(const fp_context *ctx);
FP_API const char *fp_error_string(fp_enum code);

/* ---- frame ----------------------------------------------------------------- */
FP_API void fp_viewport(fp_context *ctx, int x, int y, int width, int height);
FP_API void fp_depth_range(fp_context *ctx, double znear, double zfar);
FP_API void fp_clear_color(fp_context *ctx, float r, float g, float b, float a);
FP_API void fp_clear_depth(fp_context *ctx, double depth);
/* Clears the buffers of mask (FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT |
 * FP_STENCIL_BUFFER_BIT) as GL 1.1 does: inside the scissor box when the
 * test is on, and under the writemasks (fp_color_mask's channels,
 * fp_depth_mask, fp_stencil_mask's bits).  Other bits: FP_INVALID_VALUE. */
FP_API void fp_clear(fp_context *ctx, unsigned mask);
/* Scissor box in window pixels (GL): with FP_SCISSOR_TEST enabled only
 * pixels inside it are drawn or cleared.  Initially the whole buffer.
 * Negative width or height: FP_INVALID_VALUE.                             */
FP_API void fp_scissor(fp_context *ctx, int x, int y, int width, int height);
/* Per-fragment operations (GL 1.1 sec. 4.1; lib/fragment.c).  With
 * FP_ALPHA_TEST enabled a fragment whose 8-bit alpha fails func against
 * ref (clamped to [0,1]) is dropped before depth and colour are written;
 * with FP_BLEND enabled C = Cs*sfactor + Cd*dfactor (GL 1.1 factors;
 * SRC_COLOR/ONE_MINUS_SRC_COLOR for dfactor, DST_COLOR/ONE_MINUS_DST_COLOR/
 * SRC_ALPHA_SATURATE for sfactor only, else FP_INVALID_ENUM); the colour
 * mask keeps channels that are off.  Defaults: ONE, ZERO; ALWAYS, 0; all
 * channels on.  While any is on, spans go through the generic span
 * function and fragment.c.                                              */
/* Polygon offset (GL): with FP_POLYGON_OFFSET_FILL enabled each
 * triangle's depth moves by factor * max|dz/dx|,|dz/dy| + units * r, r the
 * depth buffer's step 1/(2^32-1) (lib/offset.c).  FP_POLYGON_OFFSET_LINE
 * and FP_POLYGON_OFFSET_POINT do the same for the edges and vertices of
 * polygons drawn in FP_LINE and FP_POINT mode, with the slope of the
 * polygon's plane (lib/polymode.c); lines and points drawn as such are
 * never offset.  Non-finite: FP_INVALID_VALUE.                            */
FP_API void fp_polygon_offset(fp_context *ctx, float factor, float units);
/* Fog (GL 1.1 sec. 3.9; lib/fragment.c).  With FP_FOG enabled every
 * fragment's colour (not its alpha) becomes f*C + (1-f)*Cfog, f clamped
 * to [0,1] from the fog coordinate c = |z_eye| of the vertices,
 * interpolated perspective-correctly across triangles (linearly along
 * lines) as Mesa does:
 *   FP_LINEAR  f = (end - c) / (end - start)   (end == start: f = c - end,
 *              clamped, as Mesa)
 *   FP_EXP     f = exp(-density * c)
 *   FP_EXP2    f = exp(-(density * c)^2)
 * fp_fogf takes FP_FOG_MODE (the mode's value as a float), FP_FOG_DENSITY,
 * FP_FOG_START and FP_FOG_END; fp_fogfv also FP_FOG_COLOR (RGBA, clamped
 * to [0,1]).  Defaults: FP_EXP, density 1, start 0, end 1, colour 0.
 * Unknown pname or mode: FP_INVALID_ENUM; negative density or a
 * non-finite value: FP_INVALID_VALUE.  fp_get_fogfv reads them back (4
 * values for the colour, else 1).  Fogged spans go through the generic
 * span function and fragment.c, on the calling thread.                 */
FP_API void fp_fogf(fp_context *ctx, fp_enum pname, float param);
FP_API void fp_fogfv(fp_context *ctx, fp_enum pname, const float *params);
FP_API void fp_get_fogfv(fp_context *ctx, fp_enum pname, float *params);
FP_API void fp_blend_func(fp_context *ctx, fp_enum sfactor, fp_enum dfactor);
/* The colour logic operation (GL 1.1 sec. 4.1.7), applied while
 * FP_COLOR_LOGIC_OP is enabled, to the 8 bits of each channel of the
 * fragment (s) and of the buffer (d), in place of blending; then the
 * colour mask.  The 16 operations of GL, with GL's values: */
#define FP_LOGIC_CLEAR         0x1500   /* 0        */
#define FP_LOGIC_AND           0x1501   /* s & d    */
#define FP_LOGIC_AND_REVERSE   0x1502   /* s & ~d   */
#define FP_LOGIC_COPY          0x1503   /* s (initial) */
#define FP_LOGIC_AND_INVERTED  0x1504   /* ~s & d   */
#define FP_LOGIC_NOOP          0x1505   /* d        */
#define FP_LOGIC_XOR           0x1506   /* s ^ d    */
#define FP_LOGIC_OR            0x1507   /* s | d    */
#define FP_LOGIC_NOR           0x1508   /* ~(s | d) */
#define FP_LOGIC_EQUIV         0x1509   /* ~(s ^ d) */
#define FP_LOGIC_INVERT        0x150A   /* ~d       */
#define FP_LOGIC_OR_REVERSE    0x150B   /* s | ~d   */
#define FP_LOGIC_COPY_INVERTED 0x150C   /* ~s       */
#define FP_LOGIC_OR_INVERTED   0x150D   /* ~s | d   */
#define FP_LOGIC_NAND          0x150E   /* ~(s & d) */
#define FP_LOGIC_SET           0x150F   /* all ones */
/* Another value: FP_INVALID_ENUM.  Logic-op'd spans go through the generic
 * span function and fragment.c, as blended ones. */
FP_API void fp_logic_op(fp_context *ctx, fp_enum op);
/* The polygon stipple (GL 1.1 sec. 3.5.2): while FP_POLYGON_STIPPLE is
 * enabled, a filled triangle's fragment at window pixel (x, y) is
 * produced only where bit x mod 32 of row y mod 32 of the mask is set:
 *     mask[4 * (y % 32) + (x % 32) / 8] & (0x80 >> (x % 8)),
 * rows bottom-up, the first byte's most significant bit the leftmost pixel
 * (GL's layout after glPolygonStipple's unpacking with the default pixel
 * store).  A dropped fragment changes nothing (no stencil operation);
 * fp_frame_stats counts it in stipple_rejected.  Points, lines (polygons
 * drawn as lines or points among them) and fp_draw_fragments are not
 * stippled.  The mask is copied; initially all ones.  NULL:
 * FP_INVALID_VALUE.  Stippled triangles go through fragment.c's
 * per-fragment path (the generic span function), as blended ones. */
FP_API void fp_polygon_stipple(fp_context *ctx, const uint8_t mask[128]);
/* The line stipple (GL 1.1 sec. 3.4.2): while FP_LINE_STIPPLE is enabled,
 * a line's fragments are counted along it from its first vertex, s = 0,
 * 1, 2, ... (one per column of an x-major line, one per row of a y-major
 * one, every pixel of that column of a wide line sharing it), and a
 * fragment is produced only where bit (s / factor) mod 16 of pattern is
 * set.  s starts at 0 for each line of FP_LINES and at the first line of a
 * strip or loop, and runs on along the strip and the loop's closing line;
 * the edges of one polygon drawn as lines (fp_polygon_mode) share one
 * count.  factor is clamped to 1..256, pattern's low 16 bits are used
 * (initially 1 and 0xffff).  Dropped fragments count as covered and
 * stipple_rejected (fp_frame_stats).  Points and polygons are not
 * stippled by it. */
FP_API void fp_line_stipple(fp_context *ctx, int factor, unsigned pattern);
/* Feedback (the geometry stage's output instead of pixels; GL 1.1 sec.
 * 5.2 and 5.3 build selection and feedback on it).  While fn is set,
 * nothing is rasterized: each point, line and triangle that survives
 * clipping (view volume and user planes) and, for triangles, face culling
 * goes to fn instead, in submission order, as it would reach the
 * rasterizer:
 *   kind FP_POINTS, n = 1; FP_LINES, n = 2 (a strip's or loop's lines one
 *   by one; reset = 1 where the line stipple count restarts, as
 *   fp_line_stipple describes, else 0); FP_TRIANGLES, n = 3 (a polygon,
 *   quad or clipped triangle as the triangles the rasterizer would get;
 *   in fp_polygon_mode FP_LINE or FP_POINT its edges or vertices as lines
 *   or points instead).
 * Each vertex: window x, y (pixels, not snapped to the sub-pixel grid), z
 * (the depth range applied, polygon offset not), clip w; and the colour
 * the rasterizer would use at it (lit, of the face drawn; the vertex's
 * own in flat shading too).  The frame statistics count triangles in,
 * clipped, outside, culled and degenerate as when drawing; none is
 * rasterized and no pixel is touched.  NULL fn draws again.  Wide points
 * and lines are reported by their vertices. */
typedef struct fp_feedback_vertex {
    float window[4];   /* x, y, z, w */
    float color[4];
} fp_feedback_vertex;
typedef void (*fp_feedback_fn)(void *user, fp_enum kind, int reset, int n,
                               const fp_feedback_vertex *v);
FP_API void fp_feedback(fp_context *ctx, fp_feedback_fn fn, void *user);
FP_API void fp_alpha_func(fp_context *ctx, fp_enum func, float ref);
FP_API void fp_color_mask(fp_context *ctx, int r, int g, int b, int a);
/* Stencil (GL 1.1 sec. 4.1.4; lib/fragment.c).  fp_stencil_buffer(ctx, 8)
 * gives the context an 8-bit stencil buffer (owned by it, one byte per
 * pixel, row y at y*width, cleared to 0, resized with fp_resize); 0 frees
 * it; other bits: FP_INVALID_VALUE.  fp_stencil_bits returns 8 or 0, and
 * fp_stencil_data the buffer (NULL without one).  Without a buffer the
 * stencil test passes and nothing is written, as GL says.
 * With FP_STENCIL_TEST enabled a fragment that passed the alpha test (and
 * the scissor) is tested: (ref & mask) func (s & mask), s the stored
 * value, ref clamped to 0..255; then
 *   fails the stencil test:        op fail,  fragment dropped;
 *   passes it, fails the depth test: op zfail, fragment dropped;
 *   passes both (or no depth test): op zpass, fragment goes on to blending.
 * Ops: FP_KEEP, FP_FACTOR_ZERO, FP_REPLACE (ref), FP_INCR, FP_DECR
 * (saturating at 255 and 0), FP_INVERT; the result is written only in the
 * bits of the stencil writemask (fp_stencil_mask), which fp_clear of
 * FP_STENCIL_BUFFER_BIT (to fp_clear_stencil's value, masked to 8 bits)
 * honours too.  Defaults: FP_ALWAYS, 0, ~0; KEEP x3; writemask ~0;
 * clear value 0.  Bad func or op: FP_INVALID_ENUM.  Stencilled spans go
 * through the generic span function and fragment.c, on the calling
 * thread; the cycle model's buffers ignore the stencil.                */
FP_API void fp_stencil_buffer(fp_context *ctx, int bits);
FP_API int  fp_stencil_bits(fp_context *ctx);
FP_API const uint8_t *fp_stencil_data(fp_context *ctx);
FP_API void fp_stencil_func(fp_context *ctx, fp_enum func, int ref, unsigned mask);
FP_API void fp_stencil_op(fp_context *ctx, fp_enum fail, fp_enum zfail, fp_enum zpass);
FP_API void fp_stencil_mask(fp_context *ctx, unsigned mask);
FP_API void fp_clear_stencil(fp_context *ctx, int s);

/* ---- state ------------------------------------------------------------------ */
FP_API void fp_enable(fp_context *ctx, fp_enum cap);
FP_API void fp_disable(fp_context *ctx, fp_enum cap);
FP_API int  fp_is_enabled(fp_context *ctx, fp_enum cap);
FP_API void fp_depth_func(fp_context *ctx, fp_enum func);
FP_API void fp_depth_mask(fp_context *ctx, int write);
FP_API void fp_cull_face(fp_context *ctx, fp_enum face);
/* Polygon mode per face (GL): FP_FILL (default), FP_LINE (the polygon's
 * edges as lines, a quad's diagonal and a polygon's inner edges left out)
 * or FP_POINT (its vertices as points); points and lines as in fp_begin,
 * after face culling; edges hidden by fp_edge_flag; a polygon cut by a
 * user clip plane shows the edge along it (lib/polymode.c).  face FP_FRONT, FP_BACK or
 * FP_FRONT_AND_BACK; anything else, or another mode: FP_INVALID_ENUM.   */
FP_API void fp_polygon_mode(fp_context *ctx, fp_enum face, fp_enum mode);
/* Line width in pixels (GL's aliased lines): rounded to the nearest
 * integer, at least 1, at most FP_MAX_LINE_WIDTH; each pixel column
 * (x-major line) or row (y-major) the line covers gets that many pixels,
 * centred on the line, all with the line's attributes at the column
 * (lib/lines.c; llvmpipe's wide lines).  Lines of polygons drawn as lines
 * too.  Not finite or <= 0: FP_INVALID_VALUE.  Initially 1.               */
#define FP_MAX_LINE_WIDTH 255
FP_API void fp_line_width(fp_context *ctx, float width);
/* Point size in pixels (GL's aliased points): rounded to an integer
 * (ties down), 1 .. FP_MAX_LINE_WIDTH; a square of that many pixels a
 * side, centred on the pixel holding the point (odd sizes) or on the
 * pixel corner nearest to it (even sizes), in the point's colour and
 * depth (lib/lines.c; llvmpipe's legacy points).  Vertices of polygons
 * drawn as points too.  Not finite or <= 0: FP_INVALID_VALUE.           */
FP_API void fp_point_size(fp_context *ctx, float size);
FP_API void fp_front_face(fp_context *ctx, fp_enum winding);
FP_API void fp_shade_model(fp_context *ctx, fp_enum model);
FP_API void fp_traversal(fp_context *ctx, fp_enum traversal);
FP_API void fp_quadratic(fp_context *ctx, fp_enum construction);
FP_API void fp_specular_mode(fp_context *ctx, fp_enum mode);
/* Error-bounded fast Phong: tolerance in 1/255 units against exact
 * per-pixel Phong; 0 (default) turns it off.  With a tolerance, each
 * triangle's error is estimated from samples and the triangle is shaded
 * exactly when the estimate exceeds it (or when it is smaller than
 * fp_fast_min_area).  Negative or non-finite: FP_INVALID_VALUE.          */
FP_API void fp_tolerance(fp_context *ctx, float tolerance);
/* Error-bounded mode: a triangle of less than this area in pixels is
 * shaded exactly without a quadratic's set-up and error check, which cost
 * more than exact shading saves on it.  Default FP_FAST_MIN_AREA, the
 * threshold measured best on the shared meshes and built-in scenes
 * (lib/quadratic.c); 0 sends every triangle to the set-up and the check.
 * Negative or non-finite: FP_INVALID_VALUE.                              */
#define FP_FAST_MIN_AREA 2000.0f
FP_API void fp_fast_min_area(fp_context *ctx, float pixels);

/* ---- matrices -------------------------------------------------------------- */
FP_API void fp_matrix_mode(fp_context *ctx, fp_enum mode);
FP_API void fp_push_matrix(fp_context *ctx);
FP_API void fp_pop_matrix(fp_context *ctx);
FP_API void fp_load_identity(fp_context *ctx);
FP_API void fp_load_matrixf(fp_context *ctx, const float m[16]);
FP_API void fp_mult_matrixf(fp_context *ctx, const float m[16]);
FP_API void fp_translatef(fp_context *ctx, float x, float y, float z);
FP_API void fp_rotatef(fp_context *ctx, float angle_deg, float x, float y, float z);
FP_API void fp_scalef(fp_context *ctx, float x, float y, float z);
FP_API void fp_frustum(fp_context *ctx, double l, double r, double b, double t,
                       double n, double f);
FP_API void fp_ortho(fp_context *ctx, double l, double r, double b, double t,
                     double n, double f);
FP_API void fp_perspective(fp_context *ctx, double fovy_deg, double aspect,
                           double znear, double zfar);
FP_API void fp_get_matrixf(fp_context *ctx, fp_enum mode, float m[16]);

/* User clip planes (GL 1.1 sec. 2.11): fp_clip_plane stores eq (a plane
 * in object coordinates) transformed to eye space by the inverse of the
 * current modelview matrix, as GL does; with FP_CLIP_PLANE0+i enabled only
 * points whose eye coordinates p satisfy eq_eye . p >= 0 are drawn
 * (triangles and lines are clipped against it in the geometry stage, with
 * the view volume).  Initially every plane is 0,0,0,0 and disabled.  A
 * plane outside 0..FP_MAX_CLIP_PLANES-1: FP_INVALID_ENUM; eq NULL or not
 * finite: FP_INVALID_VALUE.  With a singular modelview the plane is
 * stored as given (Mesa's choice; GL leaves it undefined).
 * fp_get_clip_plane returns the eye-space equation.                      */
FP_API void fp_clip_plane(fp_context *ctx, fp_enum plane, const double eq[4]);
FP_API void fp_get_clip_plane(fp_context *ctx, fp_enum plane, double eq[4]);

/* ---- immediate mode ---------------------------------------------------------
 * fp_begin/fp_end bracket vertices as glBegin/glEnd.  Between them only
 * vertex, normal, color and fp_materialfv are allowed (others record
 * FP_INVALID_OPERATION).  A vertex outside begin/end records
 * FP_INVALID_OPERATION and is ignored.  Triangles with a non-finite
 * coordinate record FP_INVALID_VALUE and are dropped and counted.          */
FP_API void fp_begin(fp_context *ctx, fp_enum mode);
FP_API void fp_end(fp_context *ctx);
FP_API void fp_vertex3f(fp_context *ctx, float x, float y, float z);
FP_API void fp_vertex4f(fp_context *ctx, float x, float y, float z, float w);
FP_API void fp_vertex3fv(fp_context *ctx, const float v[3]);
FP_API void fp_normal3f(fp_context *ctx, float x, float y, float z);
FP_API void fp_normal3fv(fp_context *ctx, const float n[3]);
FP_API void fp_color3f(fp_context *ctx, float r, float g, float b);
FP_API void fp_color4f(fp_context *ctx, float r, float g, float b, float a);
FP_API void fp_color4fv(fp_context *ctx, const float c[4]);
/* The current edge flag (GL 1.1 sec. 2.6.2): nonzero (initial) marks the
 * polygon edge that starts at each following vertex as a boundary edge,
 * zero as an inner one.  Only polygons drawn as lines or points
 * (fp_polygon_mode) use it: an edge (FP_LINE) or its first vertex
 * (FP_POINT) is drawn only when its flag is set.  It applies to
 * FP_TRIANGLES, FP_QUADS and FP_POLYGON; strips and fans ignore it, as
 * GL says.  Allowed inside fp_begin/fp_end; fp_edge_flag_value reads it. */
FP_API void fp_edge_flag(fp_context *ctx, int flag);
FP_API int  fp_edge_flag_value(fp_context *ctx);

/* Bulk draw of an indexed mesh: mode is any primitive mode; positions are
 * xyz triples, normals xyz triples or NULL (current normal), colors rgba
 * quadruples or NULL (current colour).  indices may be NULL: then the
 * vertices are taken in order, count of them.  Each vertex is transformed
 * and lit once.  Out-of-range indices record FP_INVALID_VALUE and draw
 * nothing.                                                                  */
FP_API void fp_draw_elements(fp_context *ctx, fp_enum mode, int nvertices,
                             const float *positions, const float *normals,
                             const float *colors, int count,
                             const unsigned *indices);
/* The same with a per-vertex edge flag (fp_edge_flag): edge_flags holds
 * nvertices bytes, nonzero for a boundary edge starting at that vertex,
 * or is NULL (every vertex takes the current edge flag, as
 * fp_draw_elements does).                                                  */
FP_API void fp_draw_elements_edges(fp_context *ctx, fp_enum mode, int nvertices,
                                   const float *positions, const float *normals,
                                   const float *colors, const unsigned char *edge_flags,
                                   int count, const unsigned *indices);

/* ---- raster position and fragments at window positions -----------------
 * fp_raster_position: the raster position of GL 1.1 sec. 2.12 of the
 * point obj (object coordinates x, y, z, w) with the given normal and
 * colour (the GL layer's current ones): transformed by the modelview and
 * projection matrices as a vertex (lib/geometry.c), valid when its clip
 * coordinates lie inside the view volume (-w <= x, y, z <= w, w > 0) and
 * on the inside of every enabled user clip plane; then window x, y, z
 * through the viewport and depth range (z not clamped), w the clip w,
 * distance the length of the eye coordinates' x, y, z (not divided by
 * their w, as Mesa),
 * and colour the current colour clamped to [0,1] or, with FP_LIGHTING
 * enabled, the front face lit by the lighting of the current state (the
 * per-vertex lighting of lib/lighting.c, colour material applied) in
 * every shade model.  When not valid only valid is set (0); GL keeps the
 * other values.  obj, normal, color or out NULL: FP_INVALID_VALUE.  A
 * non-finite coordinate gives an invalid position.  Not between fp_begin
 * and fp_end (FP_INVALID_OPERATION).                                     */
typedef struct fp_raster_pos {
    int valid;
    double window[4];      /* x, y (pixels), z (depth range), clip w */
    float distance;        /* |eye position| */
    float color[4];
} fp_raster_pos;
FP_API void fp_raster_position(fp_context *ctx, const float obj[4], const float normal[3],
                               const float color[4], fp_raster_pos *out);

/* fp_draw_fragments: a rectangle of fragments at window pixels (GL's
 * bitmaps and pixel rectangles; lib/fragment.c).  Fragment (i, j),
 * 0 <= i < width, 0 <= j < height, lies at pixel (x + i, y + j) and exists
 * when coverage is NULL or coverage[j*width + i] is nonzero; its colour is
 * rgba[4*(j*width + i)] .. +3 (RGBA floats) or, when rgba is NULL, color;
 * its window depth depth[j*width + i] or, when depth is NULL, z; its fog
 * coordinate fog.  Colours and depths are clamped to [0,1] (NaN to 0).
 * Every fragment goes through the operations a point's fragment takes
 * (lib/lines.c): the scissor test, fog, the alpha test, stencil, depth
 * test (depth written when the test is on with writes on), blending and
 * the colour mask.  The viewport does not clip them (GL); fragments
 * outside the buffer or the scissor box are dropped, never written.
 * They count in the frame statistics as covered / written / rejected
 * pixels; the cycle model's buffers do not receive them.
 * rect NULL, width or height outside 0..FP_MAX_SIZE: FP_INVALID_VALUE,
 * nothing drawn; width or height 0 draws nothing.  Not between fp_begin
 * and fp_end (FP_INVALID_OPERATION).                                     */
typedef struct fp_fragment_rect {
    int x, y, width, height;          /* window pixels of fragment (0, 0); size */
    const unsigned char *coverage;    /* width*height bytes, or NULL: all */
    const float *rgba;                /* 4*width*height floats, or NULL */
    float color[4];                   /* colour when rgba is NULL */
    const float *depth;               /* width*height floats, or NULL */
    double z;                         /* depth when depth is NULL */
    float fog;                        /* fog coordinate of every fragment */
} fp_fragment_rect;
FP_API void fp_draw_fragments(fp_context *ctx, const fp_fragment_rect *rect);

/* ---- lights and materials ---------------------------------------------- */
FP_API void fp_lightfv(fp_context *ctx, fp_enum light, fp_enum pname,
                       const float *params);
FP_API void fp_lightf(fp_context *ctx, fp_enum light, fp_enum pname, float v);
FP_API void fp_light_modelfv(fp_context *ctx, fp_enum pname, const float *params);
FP_API void fp_light_modeli(fp_context *ctx, fp_enum pname, int v);
FP_API void fp_materialfv(fp_context *ctx, fp_enum face, fp_enum pname,
                          const float *params);
FP_API void fp_materialf(fp_context *ctx, fp_enum face, fp_enum pname, float v);
FP_API void fp_color_material(fp_context *ctx, fp_enum face, fp_enum mode);

/* ---- statistics -------------------------------------------------------------
 * Frame counters accumulate until fp_reset_stats().  Per-triangle records
 * are delivered to a callback, one per triangle that reached the
 * rasterizer, in submission order.                                          */
typedef struct fp_frame_stats {
    uint64_t triangles_in;        /* triangles assembled from primitives   */
    uint64_t triangles_culled;    /* back/front-face culled                 */
    uint64_t triangles_clipped;   /* needed clipping (not trivially inside) */
    uint64_t triangles_outside;   /* trivially rejected or clipped away     */
    uint64_t triangles_degenerate;/* zero area after snapping               */
    uint64_t triangles_dropped;   /* bad input (non-finite), see errors     */
    uint64_t triangles_rasterized;/* reached traversal                      */
    uint64_t zero_normals;        /* vertices lit with a zero normal        */
    uint64_t visited;             /* positions whose edge functions were evaluated */
    uint64_t covered;             /* pixels inside by the fill rule         */
    uint64_t depth_rejected;      /* covered pixels that failed the depth test */
    uint64_t pixels_written;      /* pixels whose colour was written        */
    uint64_t fastphong_fallbacks; /* fast-Phong triangles shaded exactly:
                                     quadratic out of range or over the
                                     tolerance                              */
    uint64_t fastphong_small;     /* fast-Phong triangles shaded exactly
                                     because they are small (tolerance on)  */
    uint64_t cycles;              /* pipeline model: machine cycles         */
    uint64_t cycles_unpipelined;  /* pipeline model: without overlap        */
    uint64_t alpha_rejected;      /* covered pixels the alpha test dropped
                                     (FP_ALPHA_TEST).  One that fails the
                                     depth test too counts as
                                     depth_rejected, unless the stencil
                                     test is on: then the tests run in
                                     GL's order, alpha, stencil, depth,
                                     and the first to fail counts it       */
    uint64_t stencil_rejected;    /* covered pixels the stencil test
                                     dropped: covered == pixels_written +
                                     depth_rejected + alpha_rejected +
                                     stencil_rejected + stipple_rejected   */
    uint64_t stipple_rejected;    /* covered pixels the polygon stipple
                                     (triangles, fp_polygon_stipple) or the
                                     line stipple dropped.  One that fails
                                     the depth test too counts as
                                     depth_rejected unless the stencil
                                     test is on, as for alpha_rejected     */
} fp_frame_stats;

typedef struct fp_triangle_stats {
    uint64_t triangle;        /* index since the last fp_reset_stats()     */
    uint32_t covered;         /* pixels inside by the fill rule            */
    uint32_t visited;         /* boundary checks made (positions evaluated)*/
    uint32_t visited_outside; /* of those, outside the triangle            */
    uint32_t rows;            /* rows processed                            */
    uint32_t vertical_moves;  /* reference moves to the next row           */
    uint32_t horizontal_moves;/* reference moves along the current row     */
    uint32_t ref_outside;     /* rows whose reference point was outside    */
    uint32_t depth_rejected;  /* covered pixels that failed the depth test */
    uint32_t written;         /* pixels written                            */
    uint32_t exact;           /* fast Phong shaded exactly: 0 no, 1 range,
                                 2 over the tolerance, 3 small             */
    uint32_t quadratics;      /* fast Phong: quadratics stepped per pixel
                                 (3 per-channel F plus unfolded lights')   */
    int32_t  bbox[4];         /* x0, y0, x1, y1 inclusive, in pixels       */
    uint64_t cycles;          /* pipeline model (0 when off): machine cycles
                                 from the first boundary check to the last
                                 frame-buffer write, pipelined as Fig. 4  */
    uint64_t cycles_unpipelined; /* the same operations one after another */
    uint64_t cycles_overlapped;  /* pipeline model with overlap on (else 0):
                                    how much later the pipeline finishes
                                    because of this triangle, when it
                                    shares the pipeline with the one
                                    before; <= cycles (lib/PIPELINE.md)   */
    uint32_t alpha_rejected;  /* covered pixels the alpha test dropped     */
    uint32_t stencil_rejected;/* covered pixels the stencil test dropped:
                                 covered == written + depth_rejected +
                                 alpha_rejected + stencil_rejected +
                                 stipple_rejected                          */
    uint32_t stipple_rejected;/* covered pixels the polygon stipple dropped */
} fp_triangle_stats;

typedef void (*fp_triangle_stats_fn)(void *user, const fp_triangle_stats *s);

FP_API void fp_get_stats(fp_context *ctx, fp_frame_stats *out);
FP_API void fp_reset_stats(fp_context *ctx);
FP_API void fp_set_triangle_stats_callback(fp_context *ctx,
                                           fp_triangle_stats_fn fn, void *user);
/* When counts is non-NULL, the frame-buffer accessor adds one to
 * counts[y*width + x] for every pixel it writes (tests of coverage and
 * watertightness use it).  The array must hold width*height entries.       */
FP_API void fp_set_write_counter(fp_context *ctx, uint32_t *counts);

/* ---- cycle model of the paper's pipeline (Section V) ---------------------
 * When enabled, every triangle's traversal is repeated on a register-level
 * model of the rasterizer (X_ref/X/dX_x/dX_y interpolators, F blocks fed by
 * the dF blocks) that shades into its own buffers and counts machine
 * cycles through the three stages: boundary check, function processing,
 * frame-buffer access.  Its pixels equal the context's bit for bit.
 * Defaults are the paper's: 1, 3 and 3 cycles per pixel; see
 * lib/pipeline.c for what the other costs mean.                          */
typedef struct fp_pipeline_config {
    unsigned bc_cycles;        /* boundary check of one position       (1) */
    unsigned fp_cycles;        /* function processing of one pixel     (3) */
    unsigned fb_cycles;        /* frame-buffer access of one pixel     (3) */
    unsigned vmove_cycles;     /* vertical move of the reference       (1) */
    unsigned hmove_cycles;     /* horizontal move of the reference     (1) */
    unsigned row_cycles;       /* extra cost of starting a row         (0) */
    unsigned triangle_cycles;  /* loading the register block           (0) */
    int ambient_adder;         /* the variant with one more adder      (0) */
    int overlap;               /* nonzero: consecutive triangles share the
                                  pipeline, counted in cycles_overlapped
                                  beside the per-triangle cycles        (0) */
} fp_pipeline_config;

FP_API void fp_pipeline_defaults(fp_pipeline_config *cfg);
/* cfg NULL disables the model.  FP_OUT_OF_MEMORY if its buffers cannot be
 * allocated. */
FP_API void fp_pipeline_model(fp_context *ctx, const fp_pipeline_config *cfg);
/* The model's own buffers (same size and layout as the context's, stride
 * 4*width), or NULL when the model is off.  fp_clear clears them too. */
FP_API const uint8_t *fp_pipeline_color(fp_context *ctx);
FP_API const uint32_t *fp_pipeline_depth(fp_context *ctx);

/* Fast paths: span functions are chosen from a table keyed on state.  This
 * forces the generic span function for every state (identical pixels,
 * slower).  The environment variable FASTPHONG_NO_FASTPATH=1 does the same
 * for every context created while it is set.                               */
FP_API void fp_set_fast_paths(fp_context *ctx, int enable);
/* Threads that rasterize: 1 draws every triangle as it arrives, on the
 * calling thread, except a large one (its box 16384 pixels or more): that
 * one and the rest of the drawing call are queued and drawn at its end in
 * bands of rows, so that overlapping large triangles share the cache
 * (without a per-triangle statistics callback only: with one, each
 * triangle is one traversal, as the records promise).  n > 1 queues the triangles of a drawing call, sets them
 * up and bins them into screen tiles in parallel, and rasterizes the tiles
 * on n threads; fp_end and fp_draw_elements return with their pixels drawn
 * (so a caller's own colour buffer is complete after each call, as with one
 * thread), and a queue that fills up is drawn early.  Images are
 * byte-identical for every n.
 * n = 0 picks the number of online cores; the default is the value of
 * FASTPHONG_THREADS when set, else the number of cores.  n outside
 * 0..FP_MAX_THREADS: FP_INVALID_VALUE.  The cycle model runs on the
 * calling thread (with it enabled, triangles are drawn as they arrive).
 * A triangle drawn in tiles or bands is traversed once per tile: its
 * pixel counts are the same, its visit counts (visited, rows, moves) are
 * the sums of the tiles' traversals. */
#define FP_MAX_THREADS 64
FP_API void fp_threads(fp_context *ctx, int n);
FP_API int  fp_get_threads(fp_context *ctx);
/* Complete every queued triangle (glFinish; a no-op outside a drawing
 * call today, since drawing calls complete their own). */
FP_API void fp_finish(fp_context *ctx);
/* Name of the span function the current state selects (for tests/tools). */
FP_API const char *fp_current_span_name(fp_context *ctx);

/* ---- SIMD span functions --------------------------------------------------
 * The span functions (the per-pixel loop: depth test, shading, colour and
 * depth writes) exist in scalar C and, on x86-64, with SSE2 (4 pixels per
 * step) and AVX2 (8 pixels per step).  Every level gives identical bytes.
 * The default is the best level the CPU supports (AVX2 where the CPU and
 * the OS support it), or the value of FASTPHONG_SIMD=scalar|sse2|avx2 when
 * set at context creation; a level the CPU or the build does not support
 * falls back to the best supported one below it (FASTPHONG_SIMD says so on
 * stderr).  fp_set_simd(ctx, FP_SIMD_AUTO) picks the best level; other
 * values than these four: FP_INVALID_ENUM.  SIMD applies to the fast-path
 * spans only (fp_set_fast_paths(ctx, 0) uses the scalar generic span).   */
#define FP_SIMD_AUTO   0x8F50
#define FP_SIMD_SCALAR 0x8F51
#define FP_SIMD_SSE2   0x8F52
#define FP_SIMD_AVX2   0x8F53
FP_API void fp_set_simd(fp_context *ctx, fp_enum level);
/* The level set (FP_SIMD_SCALAR, _SSE2 or _AVX2, after any fall-back). */
FP_API fp_enum fp_get_simd(fp_context *ctx);
/* The level of the span function the current state selects ("scalar",
 * "sse2", "avx2"): "scalar" where the state has no SIMD span (fast paths
 * off, per-fragment operations, depth functions other than LESS) or the
 * level is scalar.  fp_current_span_name names the function (SIMD spans
 * carry their scalar twin's name). */
FP_API const char *fp_simd_name(fp_context *ctx);

#ifdef __cplusplus
}
#endif
#endif
