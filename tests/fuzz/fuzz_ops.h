/*
 * fuzz_ops.h - the byte encoding of the command streams that fuzz_api.c
 * decodes and make_seeds.c writes.  Keep the two in step through this file.
 *
 * An input is
 *
 *     header:   flags  w  h  cflags        (4 bytes; missing bytes read as 0)
 *     commands: op operands... op operands...
 *
 * flags bit 0: differential mode: the whole stream is run five times, with
 *   the traversal forced to CWH, BBOX and PINEDA (a valid fp_traversal in the
 *   stream is replaced by the forced one, an invalid one is passed through so
 *   errors stay the same), once with fast paths forced off, and once with
 *   the SIMD level forced to scalar (a valid fp_set_simd level in the stream
 *   becomes FP_SIMD_SCALAR).  Images, depth, frame and per-triangle
 *   statistics (except the traversal-dependent visit and cycle counts),
 *   errors and query results must be identical in all five.
 * w, h, cflags: the first context, decoded as the operands of OP_CREATE.
 *
 * op = byte % OP_COUNT.  Operand encodings (a reader past the end of the
 * input returns 0 bytes, and the stream stops at the next op):
 *
 *   float:  selector byte s
 *             s <  64   fz_nice_float[s]       (0, +-1, NaN, Inf, denormals...)
 *             s < 128   (s - 96) / 8            (-4 .. 3.875)
 *             s < 192   int16 (2 bytes LE) / 1024  (-32 .. 32)
 *             else      raw IEEE bits (4 bytes LE)
 *   double: selector 0xFF: raw IEEE bits (8 bytes LE); else as float.
 *   int:    selector s: s < 128: s - 32;  s < 240: fz_nice_int[(s-128) % n];
 *           else raw int32 (4 bytes LE).
 *   enum:   byte b: b == 255: raw uint32 (4 bytes LE); else table[b % n]
 *           (each table mixes valid and invalid values).
 *   byte:   one byte.
 */
#ifndef FUZZ_OPS_H
#define FUZZ_OPS_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include "fastphong.h"

enum fz_op {
    OP_CREATE,          /* byte w, byte h, byte cflags (see fuzz_api.c)   */
    OP_CLEAR,           /* byte mask selector                              */
    OP_CLEAR_COLOR,     /* 4 floats                                        */
    OP_CLEAR_DEPTH,     /* double                                          */
    OP_VIEWPORT,        /* 4 ints                                          */
    OP_DEPTH_RANGE,     /* 2 doubles                                       */
    OP_ENABLE,          /* enum cap                                        */
    OP_DISABLE,         /* enum cap                                        */
    OP_IS_ENABLED,      /* enum cap                                        */
    OP_DEPTH_FUNC,      /* enum                                            */
    OP_DEPTH_MASK,      /* byte                                            */
    OP_CULL_FACE,       /* enum                                            */
    OP_FRONT_FACE,      /* enum                                            */
    OP_SHADE_MODEL,     /* enum                                            */
    OP_TRAVERSAL,       /* enum                                            */
    OP_QUADRATIC,       /* enum                                            */
    OP_MATRIX_MODE,     /* enum                                            */
    OP_PUSH_MATRIX,
    OP_POP_MATRIX,
    OP_LOAD_IDENTITY,
    OP_LOAD_MATRIX,     /* matrix (byte kind + floats, see fuzz_api.c)     */
    OP_MULT_MATRIX,     /* matrix                                          */
    OP_TRANSLATE,       /* 3 floats                                        */
    OP_ROTATE,          /* 4 floats                                        */
    OP_SCALE,           /* 3 floats                                        */
    OP_FRUSTUM,         /* 6 doubles                                       */
    OP_ORTHO,           /* 6 doubles                                       */
    OP_PERSPECTIVE,     /* 4 doubles                                       */
    OP_GET_MATRIX,      /* enum mode, byte (1: NULL output)                */
    OP_BEGIN,           /* enum primitive                                  */
    OP_END,
    OP_VERTEX3,         /* 3 floats                                        */
    OP_VERTEX4,         /* 4 floats                                        */
    OP_VERTEX3FV,       /* byte (1: NULL), 3 floats                        */
    OP_NORMAL3,         /* 3 floats                                        */
    OP_NORMAL3FV,       /* byte (1: NULL), 3 floats                        */
    OP_COLOR3,          /* 3 floats                                        */
    OP_COLOR4,          /* 4 floats                                        */
    OP_COLOR4FV,        /* byte (1: NULL), 4 floats                        */
    OP_DRAW_ELEMENTS,   /* enum mode, byte nv, byte count, byte flags, data */
    OP_LIGHTFV,         /* enum light, enum pname, byte (1: NULL), floats   */
    OP_LIGHTF,          /* enum light, enum pname, float                   */
    OP_LIGHT_MODELFV,   /* enum pname, byte (1: NULL), floats              */
    OP_LIGHT_MODELI,    /* enum pname, int                                 */
    OP_MATERIALFV,      /* enum face, enum pname, byte (1: NULL), floats   */
    OP_MATERIALF,       /* enum face, enum pname, float                    */
    OP_COLOR_MATERIAL,  /* enum face, enum mode                            */
    OP_GET_STATS,       /* byte (1: NULL output)                           */
    OP_RESET_STATS,
    OP_TRI_CALLBACK,    /* byte: 0 off, 1 on, 2 NULL fn with user          */
    OP_WRITE_COUNTER,   /* byte: 0 off, else on (fresh zeroed array)       */
    OP_FAST_PATHS,      /* byte                                            */
    OP_GET_ERROR,       /* int (fed to fp_error_string)                    */
    OP_SPAN_NAME,
    OP_BUFFERS,         /* fp_color_buffer / fp_depth_buffer checks        */
    OP_NULL_CTX,        /* byte: which call to make with a NULL context    */
    OP_QUICK_TRI,       /* byte seed, byte prim: a begin/end of generated
                           vertices (3..8) with normals and colours       */
    OP_SPECULAR_MODE,   /* enum (fp_specular_mode; no-op where the header
                           lacks it)                                       */
    OP_TOLERANCE,       /* float (fp_tolerance; likewise)                  */
    OP_POLYGON_MODE,    /* enum face, enum mode                            */
    OP_POLYGON_OFFSET,  /* 2 floats                                        */
    OP_LINE_WIDTH,      /* float                                           */
    OP_POINT_SIZE,      /* float                                           */
    OP_EDGE_FLAG,       /* byte (its int8 value)                           */
    OP_DRAW_EDGES,      /* byte edge pattern, then as OP_DRAW_ELEMENTS
                           (fp_draw_elements_edges; pattern 0: NULL)       */
    OP_CLIP_PLANE,      /* enum plane, byte (1: NULL), 4 doubles           */
    OP_SCISSOR,         /* 4 ints                                          */
    OP_COLOR_MASK,      /* byte: bits 0..3 r g b a                         */
    OP_BLEND_FUNC,      /* enum sfactor, enum dfactor                      */
    OP_ALPHA_FUNC,      /* enum func, float ref                            */
    OP_FOG,             /* byte (0 fogf, 1 fogfv, 2 get, 3 fogfv NULL),
                           enum pname, float(s)                            */
    OP_ENABLE2,         /* enum cap of fz_caps2 (per-fragment, offset, clip
                           planes)                                         */
    OP_DISABLE2,        /* enum cap of fz_caps2                            */
    OP_RESIZE,          /* 2 ints (1 + byte % FZ_MAX_DIM, or raw)          */
    OP_THREADS,         /* int                                             */
    OP_SIMD,            /* enum level (a variant may force scalar)         */
    OP_PIPELINE,        /* byte: 0 off, 1 defaults, 2 + 8 bytes of costs   */
    OP_FINISH,
    OP_STENCIL,         /* byte: 0 buffer (byte bits selector), 1 func
                           (enum, int ref, raw u32 mask), 2 op (3 enums),
                           3 mask (raw u32), 4 clear value (int)           */
    OP_LOGIC_OP,        /* enum of fz_logic_ops                            */
    OP_POLYGON_STIPPLE, /* byte: 0 NULL mask, 1 enable, 2 disable, else a
                           mask made from that byte and the next          */
    OP_LINE_STIPPLE,    /* int factor, byte pattern low, byte high, byte:
                           0 disable, 1 enable, else neither               */
    OP_RASTER_POS,      /* 4 floats, byte (bit 0: NULL out, bit 1: NULL
                           obj)                                            */
    OP_DRAW_FRAGMENTS,  /* int x, int y, byte w, byte h (each % 17), byte
                           z (in the depth ranges in use), 4 floats colour,
                           byte: bit 0 coverage from the next byte, bit 1
                           per-fragment colours, bit 2 NULL rectangle      */
    OP_FAST_MIN_AREA,   /* float                                           */
    OP_FEEDBACK,        /* byte: 0 off, 1 a checking sink, 2 NULL fn with
                           user                                            */
    OP_COUNT
};

/* draw_elements flags */
enum {
    DE_NORMALS   = 1 << 0,
    DE_COLORS    = 1 << 1,
    DE_INDICES   = 1 << 2,
    DE_NULL_POS  = 1 << 3,
    DE_NEG_NV    = 1 << 4,   /* pass -nv                                 */
    DE_NEG_COUNT = 1 << 5,   /* pass -count                              */
    DE_GENERATE  = 1 << 7    /* positions/normals/colours/indices from a
                                generator byte instead of the stream     */
};

/* OP_CREATE cflags */
enum {
    CF_CALLER_BUFFER = 1 << 0,   /* caller-owned colour buffer with canary */
    CF_STRIDE_SHIFT  = 1,        /* bits 1..3: stride padding selector     */
    CF_BAD_SHIFT     = 4,        /* bits 4..6: an invalid create first     */
    CF_NULL_ERR      = 1 << 7    /* pass err = NULL                        */
};

#define FZ_MAX_DIM 64

static const float fz_nice_float[64] = {
    0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 2.0f, -2.0f,
    0.25f, 0.75f, 0.1f, -0.1f, 0.9f, 3.0f, -3.0f, 5.0f,
    10.0f, -10.0f, 100.0f, -100.0f, 1000.0f, 1e6f, -1e6f, 1e20f,
    -1e20f, 1e38f, -1e38f, FLT_MAX, -FLT_MAX, FLT_MIN, -FLT_MIN, 1e-45f,
    -1e-45f, 1e-40f, 1e-10f, INFINITY, -INFINITY, NAN, -NAN, 90.0f,
    180.0f, 45.0f, 30.0f, 60.0f, 128.0f, 127.9f, 0.001f, -0.001f,
    0.99999994f, 1.0000001f, 16384.0f, 32768.0f, 65536.0f, 0.33333334f,
    0.6666667f, 4.0f, 8.0f, 16.0f, 0.00390625f, 1.5f, -1.5f, 7.0f,
    1e-5f, 255.0f
};

static const int32_t fz_nice_int[] = {
    0, 1, -1, 2, 7, 8, 10, 16, 31, 32, 33, 48, 63, 64, 65, -64, -100, 100,
    1000, 16383, 16384, 16385, -16384, 32767, 32768, 32769, -32768, -32769,
    65536, 100000, 2147483647, -2147483647 - 1, -2, 1 << 24, -(1 << 24)
};
#define FZ_NICE_INT_N ((int)(sizeof fz_nice_int / sizeof fz_nice_int[0]))

/* Enum tables: valid values first, then invalid ones. */
static const fp_enum fz_prims[] = {
    FP_TRIANGLES, FP_TRIANGLE_STRIP, FP_TRIANGLE_FAN, FP_QUADS, FP_QUAD_STRIP,
    FP_POLYGON, FP_TRIANGLES, FP_TRIANGLE_STRIP, FP_TRIANGLE_FAN, FP_POLYGON,
    0x0000, 0x0001, 0x0002, 0x0003, 0x000A, 0x1B00
};
static const fp_enum fz_caps[] = {
    FP_LIGHTING, FP_DEPTH_TEST, FP_CULL_FACE, FP_NORMALIZE, FP_COLOR_MATERIAL,
    FP_LIGHT0, FP_LIGHT0 + 1, FP_LIGHT0 + 2, FP_LIGHT0 + 3, FP_LIGHT0 + 4,
    FP_LIGHT0 + 5, FP_LIGHT0 + 6, FP_LIGHT0 + 7, FP_LIGHTING, FP_DEPTH_TEST,
    FP_LIGHT0,
    0, 0x0BE2 /* GL_BLEND */, FP_LIGHT0 + FP_MAX_LIGHTS, FP_LIGHT0 - 1,
    0x0B54, 0xFFFFFFFFu
};
static const fp_enum fz_depth_funcs[] = {
    FP_NEVER, FP_LESS, FP_EQUAL, FP_LEQUAL, FP_GREATER, FP_NOTEQUAL, FP_GEQUAL,
    FP_ALWAYS, FP_LESS, FP_LEQUAL, 0x01FF, 0x0208, 0
};
static const fp_enum fz_faces[] = {
    FP_FRONT, FP_BACK, FP_FRONT_AND_BACK, FP_BACK, 0x0406, 0
};
static const fp_enum fz_windings[] = { FP_CW, FP_CCW, FP_CCW, 0x0902, 0 };
static const fp_enum fz_shades[] = {
    FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG, FP_FLAT, FP_SMOOTH, FP_PHONG,
    FP_FASTPHONG, 0x1D02, 0x8F02, 0
};
static const fp_enum fz_traversals[] = {
    FP_TRAVERSAL_CWH, FP_TRAVERSAL_BBOX, FP_TRAVERSAL_PINEDA, 0x8F13, 0x8F0F, 0
};
static const fp_enum fz_quadratics[] = {
    FP_QUADRATIC_TAYLOR_CENTROID, FP_QUADRATIC_TAYLOR_VERTEX,
    0x8F22 /* FP_QUADRATIC_FIT6 where it exists */, 0x8F23, 0
};
static const fp_enum fz_specular_modes[] = {
    0x8F30 /* FP_SPECULAR_POWER_TABLE */, 0x8F31 /* FP_SPECULAR_QUADRATIC */,
    0x8F32, 0
};
static const fp_enum fz_matrix_modes[] = {
    FP_MODELVIEW, FP_PROJECTION, FP_MODELVIEW, FP_PROJECTION, 0x1702, 0
};
static const fp_enum fz_lights[] = {
    FP_LIGHT0, FP_LIGHT0 + 1, FP_LIGHT0 + 2, FP_LIGHT0 + 3, FP_LIGHT0 + 4,
    FP_LIGHT0 + 5, FP_LIGHT0 + 6, FP_LIGHT0 + 7, FP_LIGHT0, FP_LIGHT0,
    FP_LIGHT0 + 8, FP_LIGHT0 - 1, 0
};
static const fp_enum fz_light_pnames[] = {
    FP_AMBIENT, FP_DIFFUSE, FP_SPECULAR, FP_POSITION, FP_SPOT_DIRECTION,
    FP_SPOT_EXPONENT, FP_SPOT_CUTOFF, FP_CONSTANT_ATTENUATION,
    FP_LINEAR_ATTENUATION, FP_QUADRATIC_ATTENUATION, FP_POSITION, FP_DIFFUSE,
    FP_EMISSION, FP_SHININESS, 0
};
static const fp_enum fz_lm_pnames[] = {
    FP_LIGHT_MODEL_LOCAL_VIEWER, FP_LIGHT_MODEL_TWO_SIDE,
    FP_LIGHT_MODEL_AMBIENT, 0x81F8, 0
};
static const fp_enum fz_mat_pnames[] = {
    FP_AMBIENT, FP_DIFFUSE, FP_SPECULAR, FP_EMISSION, FP_SHININESS,
    FP_AMBIENT_AND_DIFFUSE, FP_SPECULAR, FP_SHININESS, FP_POSITION, 0x1603, 0
};
static const fp_enum fz_cm_modes[] = {
    FP_AMBIENT, FP_DIFFUSE, FP_SPECULAR, FP_EMISSION, FP_AMBIENT_AND_DIFFUSE,
    FP_AMBIENT_AND_DIFFUSE, FP_SHININESS, 0
};

/* Tables of the commands added after OP_TOLERANCE. */
static const fp_enum fz_caps2[] = {
    FP_BLEND, FP_FOG, FP_SCISSOR_TEST, FP_ALPHA_TEST, FP_POLYGON_OFFSET_FILL,
    FP_POLYGON_OFFSET_LINE, FP_POLYGON_OFFSET_POINT, FP_CLIP_PLANE0,
    FP_CLIP_PLANE0 + 1, FP_CLIP_PLANE0 + 5, FP_CLIP_PLANE0 + FP_MAX_CLIP_PLANES - 1,
    FP_CLIP_PLANE0 + FP_MAX_CLIP_PLANES, FP_CLIP_PLANE0 - 1, 0x0B90 /* stencil */,
    0x0BF2 /* logic op */, 0
};
static const fp_enum fz_poly_modes[] = {
    FP_FILL, FP_LINE, FP_POINT, FP_LINE, FP_POINT, 0x1B03, 0
};
static const fp_enum fz_clip_planes[] = {
    FP_CLIP_PLANE0, FP_CLIP_PLANE0 + 1, FP_CLIP_PLANE0 + 2, FP_CLIP_PLANE0 + 5,
    FP_CLIP_PLANE0 + FP_MAX_CLIP_PLANES - 1, FP_CLIP_PLANE0 + FP_MAX_CLIP_PLANES,
    FP_CLIP_PLANE0 - 1, 0
};
static const fp_enum fz_blend_factors[] = {
    FP_FACTOR_ZERO, FP_FACTOR_ONE, FP_SRC_COLOR, FP_ONE_MINUS_SRC_COLOR,
    FP_SRC_ALPHA, FP_ONE_MINUS_SRC_ALPHA, FP_DST_ALPHA, FP_ONE_MINUS_DST_ALPHA,
    FP_DST_COLOR, FP_ONE_MINUS_DST_COLOR, FP_SRC_ALPHA_SATURATE, FP_SRC_ALPHA,
    FP_ONE_MINUS_SRC_ALPHA, 0x0309, 0x8001 /* GL_CONSTANT_COLOR */
};
static const fp_enum fz_fog_pnames[] = {
    FP_FOG_MODE, FP_FOG_DENSITY, FP_FOG_START, FP_FOG_END, FP_FOG_COLOR,
    FP_FOG_MODE, 0x0B61 /* GL_FOG_INDEX */, 0
};
static const fp_enum fz_fog_modes[] = { FP_LINEAR, FP_EXP, FP_EXP2, 0x2600 };
static const fp_enum fz_stencil_ops[] = {
    FP_KEEP, FP_FACTOR_ZERO, FP_REPLACE, FP_INCR, FP_DECR, FP_INVERT, FP_KEEP,
    FP_INCR, 0x8507 /* GL_INCR_WRAP */, 0x1E04
};
static const int fz_stencil_bits[] = { 8, 0, 8, 4, 16, -1 };
static const fp_enum fz_logic_ops[] = {
    FP_LOGIC_CLEAR, FP_LOGIC_AND, FP_LOGIC_COPY, FP_LOGIC_XOR, FP_LOGIC_NOR,
    FP_LOGIC_EQUIV, FP_LOGIC_INVERT, FP_LOGIC_NAND, FP_LOGIC_SET, FP_LOGIC_OR_REVERSE,
    FP_LOGIC_SET + 1, FP_LOGIC_CLEAR - 1, 0
};
static const fp_enum fz_simd_levels[] = {
    FP_SIMD_AUTO, FP_SIMD_SCALAR, FP_SIMD_SSE2, FP_SIMD_AVX2, FP_SIMD_SCALAR,
    0x8F54, 0
};

#define FZ_N(a) ((int)(sizeof(a) / sizeof((a)[0])))

#endif
