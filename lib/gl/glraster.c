/*
 * glraster.c - the raster position (GL 1.1 sec. 2.12), glBitmap (sec.
 * 3.6.4, 3.7), glDrawPixels (sec. 3.6) with glPixelZoom and glCopyPixels
 * (sec. 4.3.3: GL_COLOR and GL_DEPTH, at the end of this file).
 *
 * The layer only maps GL onto the core: fp_raster_position transforms,
 * clips and lights the point (the core's geometry and lighting), and
 * fp_draw_fragments sends the fragments of a bitmap or pixel rectangle
 * through the core's per-fragment operations (scissor, fog, alpha test,
 * stencil, depth test, blending, colour mask).  What is GL's alone is
 * here: the raster state, unpacking client memory (GL_UNPACK_ALIGNMENT,
 * _ROW_LENGTH, _SKIP_ROWS, _SKIP_PIXELS, _LSB_FIRST, _SWAP_BYTES), the
 * pixel formats and the zoom.
 *
 *   raster texture coordinates: the current ones (the layer keeps no
 *     texture matrix: texturing is out of scope).
 *   glBitmap: the fragments of the 1 bits at (floor(xr - xo + 1e-4) + i,
 *     floor(yr - yo + 1e-4) + j) (Mesa's epsilon; GL says floor(xr - xo)),
 *     in the raster colour, at the raster z, fog coordinate the raster
 *     distance; then the raster position moves by (xmove, ymove).  Nothing
 *     happens while the raster position is invalid.  Bitmaps are not
 *     zoomed (GL).
 *   glDrawPixels: formats GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED,
 *     GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
 *     GL_DEPTH_COMPONENT; types GL_UNSIGNED_BYTE, GL_BYTE,
 *     GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT, and
 *     GL_UNSIGNED_INT_8_8_8_8(_REV) with GL_RGBA and GL_BGRA.  Components
 *     convert as unsigned c / (2^b - 1) (GL 1.1 table 2.6) and signed
 *     max(c / (2^(b-1) - 1), -1) (Mesa's, GL 4.2's; GL 1.1 says
 *     (2c + 1) / (2^b - 1)), missing ones are 0 (alpha 1), luminance goes
 *     to R, G and B; colour fragments take the raster z, depth fragments
 *     the raster colour; both the raster distance as fog coordinate.  The
 *     pixel transfer (glPixelTransfer): scale and bias of each component
 *     and of depth, at execution (also of a display list's pixels);
 *     GL_MAP_COLOR through the maps R_TO_R .. A_TO_A of glPixelMap (all
 *     ten maps are kept and read back; the index and stencil maps,
 *     GL_MAP_STENCIL and the index shift and offset concern index and
 *     stencil pixels only, kept for glGet).  GL_COLOR_INDEX and GL_STENCIL_INDEX
 *     record GL_INVALID_OPERATION (not implemented), as do the other packed
 *     types of GL 1.2.
 *     The rectangle starts at the raster position rounded to the nearest
 *     pixel (Mesa's choice, SGI's; GL leaves xr, yr unrounded): pixel n of
 *     a row goes to the window columns X whose centres satisfy
 *     n <= (X + 0.5 - xr) / zoom_x < n + 1 (GL 1.1 sec. 3.6.4; any sign of
 *     zoom), rows likewise; zoom 0 draws nothing.
 * Both are compiled into display lists with the pixels unpacked at
 * compile time (GL 1.1 sec. 5.4): bitmaps as one byte per bit, pixel
 * rectangles as float RGBA or depth.
 */
#include "glcontext.h"
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* An error of a glBitmap or glDrawPixels call.  While a list is being
 * compiled the call is compiled as its error, which the list's execution
 * records (GL 1.1 sec. 5.4, as Mesa); under GL_COMPILE_AND_EXECUTE it is
 * recorded now too. */
static void replay_error(const fpgl_slot *a)
{
    fpgl_error((GLenum)a[0].i, "%s", (const char *)(a + 1));   /* the message follows */
}

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static void call_error(fpgl_ctx *c, GLenum e, const char *fmt, ...)
{
    char msg[200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (c->compiling) {
        unsigned char *data;
        size_t n = strlen(msg) + 1;
        fpgl_slot *s = fpgl_list_add(replay_error, 1, n, &data);
        if (s) { s[0].i = e; memcpy(data, msg, n); }
        if (!c->compile_execute) return;
    }
    fpgl_error(e, "%s", msg);
}

void fpgl_raster_pos(float x, float y, float z, float w)
{
    fp_raster_pos rp;
    const float obj[4] = { x, y, z, w };
    FPGL_FP(fp);
    fpgl_take(fp);   /* an earlier error of the core's, so that only this call's stops it */
    fp_raster_position(fp, obj, c->cur_normal, c->cur_color, &rp);
    if (fpgl_take(fp) != GL_NO_ERROR) return;
    c->raster_valid = rp.valid ? GL_TRUE : GL_FALSE;
    if (!rp.valid) return;   /* GL: the other raster state is kept */
    c->raster_pos[0] = (float)rp.window[0];
    c->raster_pos[1] = (float)rp.window[1];
    c->raster_pos[2] = (float)rp.window[2];
    c->raster_pos[3] = (float)rp.window[3];
    c->raster_dist = rp.distance;
    memcpy(c->raster_color, rp.color, sizeof c->raster_color);
    memcpy(c->raster_tex, c->cur_tex, sizeof c->raster_tex);
    fpgl_select_raster(c, 0);   /* a hit in GL_SELECT (glselect.c) */
}

void fpgl_glPixelZoom(GLfloat xf, GLfloat yf)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c) return;
    c->zoom[0] = xf;
    c->zoom[1] = yf;
}

/* ---- pixel transfer (GL 1.1 sec. 3.6.3) ------------------------------------ */

void fpgl_glPixelTransferf(GLenum p, GLfloat v)
{
    fpgl_ctx *c = fpgl_cur;
    int k;
    if (!c) return;
    switch (p) {
    case GL_MAP_COLOR: c->map_color = v != 0.0f; return;
    case GL_MAP_STENCIL: c->map_stencil = v != 0.0f; return;
    case GL_INDEX_SHIFT: c->index_shift = (GLint)v; return;
    case GL_INDEX_OFFSET: c->index_offset = (GLint)v; return;
    case GL_RED_SCALE: case GL_GREEN_SCALE: case GL_BLUE_SCALE: case GL_ALPHA_SCALE:
    case GL_DEPTH_SCALE:
        k = p == GL_RED_SCALE ? 0 : p == GL_GREEN_SCALE ? 1 : p == GL_BLUE_SCALE ? 2
          : p == GL_ALPHA_SCALE ? 3 : 4;
        c->px_scale[k] = v;
        return;
    case GL_RED_BIAS: case GL_GREEN_BIAS: case GL_BLUE_BIAS: case GL_ALPHA_BIAS:
    case GL_DEPTH_BIAS:
        k = p == GL_RED_BIAS ? 0 : p == GL_GREEN_BIAS ? 1 : p == GL_BLUE_BIAS ? 2
          : p == GL_ALPHA_BIAS ? 3 : 4;
        c->px_bias[k] = v;
        return;
    default:
        fpgl_error(GL_INVALID_ENUM, "glPixelTransfer: bad pname %s", fpgl_enum_str(p));
    }
}

void fpgl_glPixelTransferi(GLenum p, GLint v)
{
    fpgl_glPixelTransferf(p, (GLfloat)v);
}

int fpgl_transfer_on(const fpgl_ctx *c, int depth)
{
    int k;
    if (depth) return c->px_scale[4] != 1.0f || c->px_bias[4] != 0.0f;
    if (c->map_color) return 1;
    for (k = 0; k < 4; k++)
        if (c->px_scale[k] != 1.0f || c->px_bias[k] != 0.0f) return 1;
    return 0;
}

void fpgl_transfer_color(const fpgl_ctx *c, float rgba[4])
{
    int k;
    for (k = 0; k < 4; k++) {
        rgba[k] = rgba[k] * c->px_scale[k] + c->px_bias[k];
        if (c->map_color) {
            /* clamped, times the map's size - 1, rounded: the index into
             * GL_PIXEL_MAP_R_TO_R + k (GL 1.1 sec. 3.6.3) */
            const int n = c->pmap_size[6 + k];
            const float v = rgba[k] > 0.0f ? (rgba[k] < 1.0f ? rgba[k] : 1.0f) : 0.0f;
            rgba[k] = c->pmap[6 + k][(int)(v * (float)(n - 1) + 0.5f)];
        }
    }
}

/* ---- pixel maps ------------------------------------------------------------ */

static void set_map(fpgl_ctx *c, GLenum map, GLsizei n, const void *values, int kind,
                    const char *who);

static void replay_pixel_map(const fpgl_slot *a)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c) return;
    set_map(c, (GLenum)a[0].i, (GLsizei)a[1].i, (const void *)(a + 2), 0, "glPixelMap");
}

/* glPixelMap{fv,uiv,usv} (kind 0, 1, 2): colour maps take values in [0,1]
 * (floats clamped, unsigned integers as GL 1.1 table 2.6), the index maps
 * I_TO_I and S_TO_S any value; the maps indexed by indices (I_TO_I,
 * S_TO_S, I_TO_R .. I_TO_A) have sizes of a power of 2 (GL; Mesa does
 * not check I_TO_I's).  Compiled into a list as the converted floats. */
static void set_map(fpgl_ctx *c, GLenum map, GLsizei n, const void *values, int kind,
                    const char *who)
{
    float v[FPGL_MAX_PIXEL_MAP];
    int k, i;
    if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) {
        call_error(c, GL_INVALID_ENUM, "%s: bad map %s", who, fpgl_enum_str(map));
        return;
    }
    k = (int)(map - GL_PIXEL_MAP_I_TO_I);
    if (n < 1 || n > FPGL_MAX_PIXEL_MAP) {
        call_error(c, GL_INVALID_VALUE, "%s: size %d outside 1..%d", who, n, FPGL_MAX_PIXEL_MAP);
        return;
    }
    if (k < 6 && (n & (n - 1))) {   /* the maps indexed by colour or stencil indices */
        call_error(c, GL_INVALID_VALUE, "%s: size %d of %s is not a power of 2", who, n,
                   fpgl_enum_str(map));
        return;
    }
    if (!values) return;
    for (i = 0; i < n; i++) {
        float f;
        if (kind == 1) {
            GLuint u = ((const GLuint *)values)[i];
            f = k < 2 ? (float)u : (float)(u / 4294967295.0);
        } else if (kind == 2) {
            GLushort u = ((const GLushort *)values)[i];
            f = k < 2 ? (float)u : u * (1.0f / 65535.0f);
        } else {
            f = ((const GLfloat *)values)[i];
            if (k >= 2) f = f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f;   /* NaN: 0 */
        }
        v[i] = f;
    }
    if (c->compiling) {
        unsigned char *data;
        fpgl_slot *s = fpgl_list_add(replay_pixel_map, 2, (size_t)n * sizeof(float), &data);
        if (s) {
            s[0].i = (int64_t)map;
            s[1].i = n;
            memcpy(data, v, (size_t)n * sizeof(float));   /* after the 2 slots */
        }
        if (!c->compile_execute) return;
    }
    memcpy(c->pmap[k], v, (size_t)n * sizeof(float));
    c->pmap_size[k] = n;
}

void fpgl_glPixelMapfv(GLenum map, GLsizei n, const GLfloat *values)
{
    if (fpgl_cur) set_map(fpgl_cur, map, n, values, 0, "glPixelMapfv");
}

void fpgl_glPixelMapuiv(GLenum map, GLsizei n, const GLuint *values)
{
    if (fpgl_cur) set_map(fpgl_cur, map, n, values, 1, "glPixelMapuiv");
}

void fpgl_glPixelMapusv(GLenum map, GLsizei n, const GLushort *values)
{
    if (fpgl_cur) set_map(fpgl_cur, map, n, values, 2, "glPixelMapusv");
}

/* glGetPixelMap: colour maps as unsigned integers c * (2^n - 1), as Mesa
 * (truncated for GLuint, rounded for GLushort); index maps as they are. */
static int get_map(GLenum map, const float **v, const char *who)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || !c->fp) return -1;
    if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) {
        fpgl_error(GL_INVALID_ENUM, "%s: bad map %s", who, fpgl_enum_str(map));
        return -1;
    }
    *v = c->pmap[map - GL_PIXEL_MAP_I_TO_I];
    return c->pmap_size[map - GL_PIXEL_MAP_I_TO_I];
}

void fpgl_glGetPixelMapfv(GLenum map, GLfloat *values)
{
    const float *v;
    int n = get_map(map, &v, "glGetPixelMapfv"), i;
    if (values) for (i = 0; i < n; i++) values[i] = v[i];
}

void fpgl_glGetPixelMapuiv(GLenum map, GLuint *values)
{
    const float *v;
    int n = get_map(map, &v, "glGetPixelMapuiv"), i, index = map <= GL_PIXEL_MAP_S_TO_S;
    if (values)
        for (i = 0; i < n; i++)
            values[i] = index ? (v[i] > 0.0f ? (v[i] < 4294967295.0f ? (GLuint)v[i] : 4294967295u) : 0u)
                              : (GLuint)(v[i] * 4294967295.0);
}

void fpgl_glGetPixelMapusv(GLenum map, GLushort *values)
{
    const float *v;
    int n = get_map(map, &v, "glGetPixelMapusv"), i, index = map <= GL_PIXEL_MAP_S_TO_S;
    if (values)
        for (i = 0; i < n; i++)
            values[i] = index ? (GLushort)(v[i] > 0.0f ? (v[i] < 65535.0f ? v[i] : 65535.0f) : 0.0f)
                              : (GLushort)(v[i] * 65535.0f + 0.5f);
}

float fpgl_transfer_depth(const fpgl_ctx *c, float z)
{
    return z * c->px_scale[4] + c->px_bias[4];
}

/* ---- glBitmap -------------------------------------------------------------- */

/* Draw a bitmap given as one byte per bit (rows bottom-up, w bytes each),
 * then move the raster position. */
static void bitmap_draw(fpgl_ctx *c, GLsizei w, GLsizei h, float xo, float yo, float xm,
                        float ym, const unsigned char *bits)
{
    if (!c->raster_valid) return;
    if (!fpgl_select_raster(c, GL_BITMAP_TOKEN) && bits && w > 0 && h > 0) {   /* glselect.c */
        int bw, bh, stride;
        double fx = floor((double)c->raster_pos[0] + 1e-4 - xo);
        double fy = floor((double)c->raster_pos[1] + 1e-4 - yo);
        fp_color_buffer(c->fp, &bw, &bh, &stride);
        /* the rows and columns inside the buffer, one row per call (the
         * core takes at most FP_MAX_SIZE a side; a raster position far
         * away or not finite draws nothing) */
        if (fx < bw && fx + w > 0 && fy < bh && fy + h > 0) {
            fp_fragment_rect r;
            int x = (int)fx, y = (int)fy, i0, i1, j;
            i0 = x < 0 ? -x : 0;
            i1 = (long)x + w > bw ? bw - x : w;
            memset(&r, 0, sizeof r);
            r.x = x + i0;
            r.width = i1 - i0;
            r.height = 1;
            memcpy(r.color, c->raster_color, sizeof r.color);
            r.z = c->raster_pos[2];
            r.fog = c->raster_dist;
            for (j = y < 0 ? -y : 0; j < h && (long)y + j < bh; j++) {
                r.y = y + j;
                r.coverage = bits + (size_t)j * (size_t)w + (size_t)i0;
                fp_draw_fragments(c->fp, &r);
            }
            fpgl_take(c->fp);
        }
    }
    c->raster_pos[0] += xm;
    c->raster_pos[1] += ym;
}

static void replay_bitmap(const fpgl_slot *a)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || !c->fp) return;
    if (c->in_begin) { fpgl_error(GL_INVALID_OPERATION, "glBitmap between glBegin and glEnd"); return; }
    FPGL_SYNC(c);
    bitmap_draw(c, (GLsizei)a[0].i, (GLsizei)a[1].i, (float)a[2].d, (float)a[3].d,
                (float)a[4].d, (float)a[5].d, a[6].p ? (const unsigned char *)(a + 7) : NULL);
}

void fpgl_unpack_bits(const fpgl_ctx *c, GLsizei w, GLsizei h, const GLubyte *src,
                      unsigned char *out)
{
    /* rows of row_length (or w) bits, padded to the alignment (GL 1.1
     * sec. 3.6.3 with s = 1 bit) */
    size_t l = (size_t)(c->unpack_row_length > 0 ? c->unpack_row_length : w);
    size_t a = (size_t)c->unpack_alignment, rowbytes = ((l + 7) / 8 + a - 1) / a * a;
    GLsizei i, j;
    for (j = 0; j < h; j++) {
        const GLubyte *row = src + ((size_t)c->unpack_skip_rows + (size_t)j) * rowbytes;
        for (i = 0; i < w; i++) {
            size_t b = (size_t)c->unpack_skip_pixels + (size_t)i;
            unsigned bit = c->unpack_lsb_first ? 1u << (b & 7) : 0x80u >> (b & 7);
            out[(size_t)j * (size_t)w + (size_t)i] = (row[b >> 3] & bit) != 0;
        }
    }
}

void fpgl_glBitmap(GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xm, GLfloat ym,
                   const GLubyte *bitmap)
{
    fpgl_ctx *c = fpgl_cur;
    unsigned char *bits = NULL;
    if (!c || !c->fp) return;
    if (w < 0 || h < 0) { call_error(c, GL_INVALID_VALUE, "glBitmap: negative size"); return; }
    if ((double)w * (double)h > (double)0x7fffffff) {
        fpgl_error(GL_OUT_OF_MEMORY, "glBitmap: %dx%d", w, h);
        return;
    }
    if (bitmap && w > 0 && h > 0) {
        bits = (unsigned char *)malloc((size_t)w * (size_t)h);
        if (!bits) { fpgl_error(GL_OUT_OF_MEMORY, "glBitmap: %dx%d", w, h); return; }
        fpgl_unpack_bits(c, w, h, bitmap, bits);
    }
    if (c->compiling) {
        unsigned char *data;
        size_t n = bits ? (size_t)w * (size_t)h : 0;
        fpgl_slot *s = fpgl_list_add(replay_bitmap, 7, n, &data);
        if (s) {
            s[0].i = w; s[1].i = h; s[2].d = xo; s[3].d = yo; s[4].d = xm; s[5].d = ym;
            s[6].p = bits ? data : NULL;   /* the bits follow the 7 slots */
            if (n) memcpy(data, bits, n);
        }
        if (!c->compile_execute) { free(bits); return; }
    }
    bitmap_draw(c, w, h, xo, yo, xm, ym, bits);
    free(bits);
}

/* ---- glDrawPixels ---------------------------------------------------------- */

/* Components of a format: count, and where each goes (0 R, 1 G, 2 B, 3 A,
 * 4 luminance, 5 depth); 0 for a format that is not GL's, -1 for GL's
 * formats not implemented (glDrawPixels; glReadPixels, glpixels.c). */
int fpgl_format_layout(GLenum format, int dst[4])
{
    switch (format) {
    case GL_RGBA: dst[0] = 0; dst[1] = 1; dst[2] = 2; dst[3] = 3; return 4;
    case GL_BGRA: dst[0] = 2; dst[1] = 1; dst[2] = 0; dst[3] = 3; return 4;
    case GL_RGB: dst[0] = 0; dst[1] = 1; dst[2] = 2; return 3;
    case GL_BGR: dst[0] = 2; dst[1] = 1; dst[2] = 0; return 3;
    case GL_RED: dst[0] = 0; return 1;
    case GL_GREEN: dst[0] = 1; return 1;
    case GL_BLUE: dst[0] = 2; return 1;
    case GL_ALPHA: dst[0] = 3; return 1;
    case GL_LUMINANCE: dst[0] = 4; return 1;
    case GL_LUMINANCE_ALPHA: dst[0] = 4; dst[1] = 3; return 2;
    case GL_DEPTH_COMPONENT: dst[0] = 5; return 1;
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: return -1;
    default: return 0;
    }
}

/* Bytes of a component of a type; 0 not GL's; -1 GL's, not implemented;
 * 4 for the packed 8_8_8_8 types (the whole pixel). */
static int type_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: return 4;
    case GL_BITMAP:
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV:
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
        return -1;
    default: return 0;
    }
}

/* One component (s bytes at p, swapped when swap) as float. */
static float component(const unsigned char *p, GLenum type, int swap)
{
    unsigned char b[4];
    int s = type == GL_UNSIGNED_BYTE || type == GL_BYTE ? 1
          : type == GL_UNSIGNED_SHORT || type == GL_SHORT ? 2 : 4, k;
    for (k = 0; k < s; k++) b[k] = p[swap ? s - 1 - k : k];
    switch (type) {
    case GL_UNSIGNED_BYTE: return b[0] * (1.0f / 255.0f);
    /* signed: max(c / (2^(b-1) - 1), -1), as Mesa (GL 4.2's rule) */
    case GL_BYTE: { float v = (float)(signed char)b[0] / 127.0f; return v < -1.0f ? -1.0f : v; }
    case GL_UNSIGNED_SHORT: { uint16_t v; memcpy(&v, b, 2); return v * (1.0f / 65535.0f); }
    case GL_SHORT: { int16_t v; float f; memcpy(&v, b, 2); f = (float)v / 32767.0f; return f < -1.0f ? -1.0f : f; }
    case GL_UNSIGNED_INT: { uint32_t v; memcpy(&v, b, 4); return (float)(v / 4294967295.0); }
    case GL_INT: { int32_t v; double f; memcpy(&v, b, 4); f = v / 2147483647.0; return f < -1.0 ? -1.0f : (float)f; }
    default: { float v; memcpy(&v, b, 4); return v; }
    }
}

/* The unpacked pixels of a glDrawPixels call: a pointer to each row. */
typedef struct pixsrc {
    const unsigned char *base;
    size_t row;          /* bytes from one row to the next */
    size_t group;        /* bytes of one pixel */
    GLenum format, type;
    int n, dst[4], swap;
    int depth;           /* GL_DEPTH_COMPONENT */
    const float *packed; /* a display list's float pixels (then base NULL) */
    GLsizei w;
} pixsrc;

/* Row m of the source as float RGBA (depth: one float per pixel). */
static void source_row(const pixsrc *s, GLsizei m, float *out)
{
    GLsizei i;
    const int fl = s->depth ? 1 : 4;
    if (s->packed) {
        memcpy(out, s->packed + (size_t)m * (size_t)s->w * (size_t)fl,
               (size_t)s->w * (size_t)fl * sizeof(float));
        return;
    }
    for (i = 0; i < s->w; i++) {
        const unsigned char *p = s->base + (size_t)m * s->row + (size_t)i * s->group;
        float *o = out + (size_t)i * (size_t)fl;
        int k;
        if (s->type == GL_UNSIGNED_INT_8_8_8_8 || s->type == GL_UNSIGNED_INT_8_8_8_8_REV) {
            unsigned char b[4];
            uint32_t v;
            for (k = 0; k < 4; k++) b[k] = p[s->swap ? 3 - k : k];
            memcpy(&v, b, 4);
            /* component k of the format: 8_8_8_8 from the high byte down */
            for (k = 0; k < 4; k++) {
                int sh = s->type == GL_UNSIGNED_INT_8_8_8_8 ? 24 - 8 * k : 8 * k;
                o[s->dst[k]] = (float)((v >> sh) & 255u) * (1.0f / 255.0f);
            }
            continue;
        }
        if (s->depth) { o[0] = component(p, s->type, s->swap); continue; }
        o[0] = o[1] = o[2] = 0.0f;
        o[3] = 1.0f;
        for (k = 0; k < s->n; k++) {
            float v = component(p + (size_t)k * (s->group / (size_t)s->n), s->type, s->swap);
            if (s->dst[k] == 4) o[0] = o[1] = o[2] = v;
            else o[s->dst[k]] = v;
        }
    }
}

/* The window columns [*lo, *hi) that pixels 0..n-1 at origin o with zoom
 * z may reach, and the pixel of each (map), -1 for none. */
static int *zoom_map(double o, float z, GLsizei n, int lim, int *lo, int *hi)
{
    double a = o, b = o + (double)n * z, t;
    int x0, x1, x, *map;
    if (a > b) { t = a; a = b; b = t; }
    x0 = a < 0.0 ? 0 : a > lim ? lim : (int)floor(a);
    x1 = b < 0.0 ? 0 : b + 1.0 > lim ? lim : (int)ceil(b) + 1;
    if (x1 > lim) x1 = lim;
    *lo = x0; *hi = x1;
    if (x1 <= x0) return NULL;
    map = (int *)malloc((size_t)(x1 - x0) * sizeof(int));
    if (!map) return NULL;
    for (x = x0; x < x1; x++) {
        double k = floor(((double)x + 0.5 - o) / (double)z);
        map[x - x0] = k >= 0.0 && k < (double)n ? (int)k : -1;
    }
    return map;
}

static void pixels_draw(fpgl_ctx *c, const pixsrc *s, GLsizei w, GLsizei h)
{
    int bw, bh, stride, x0, x1, y0, y1, y, *cols = NULL, *rows = NULL, last = -1;
    const int fl = s->depth ? 1 : 4, xfer = fpgl_transfer_on(c, s->depth);
    double xr, yr;
    float *src = NULL, *dst = NULL;
    fp_fragment_rect r;
    if (!c->raster_valid || w == 0 || h == 0 || c->zoom[0] == 0.0f || c->zoom[1] == 0.0f)
        return;
    /* Mesa's IROUND of the raster position */
    xr = c->raster_pos[0] >= 0.0f ? floor(c->raster_pos[0] + 0.5f) : ceil(c->raster_pos[0] - 0.5f);
    yr = c->raster_pos[1] >= 0.0f ? floor(c->raster_pos[1] + 0.5f) : ceil(c->raster_pos[1] - 0.5f);
    if (!isfinite(xr) || !isfinite(yr) || !isfinite(c->zoom[0]) || !isfinite(c->zoom[1]))
        return;   /* nothing reaches the buffer */
    fp_color_buffer(c->fp, &bw, &bh, &stride);
    cols = zoom_map(xr, c->zoom[0], w, bw, &x0, &x1);
    rows = zoom_map(yr, c->zoom[1], h, bh, &y0, &y1);
    if (!cols || !rows) goto done;
    src = (float *)malloc((size_t)w * (size_t)fl * sizeof(float));
    dst = (float *)malloc((size_t)(x1 - x0) * (size_t)fl * sizeof(float));
    if (!src || !dst) { fpgl_error(GL_OUT_OF_MEMORY, "glDrawPixels"); goto done; }
    memset(&r, 0, sizeof r);
    memcpy(r.color, c->raster_color, sizeof r.color);
    r.z = c->raster_pos[2];
    r.fog = c->raster_dist;
    for (y = y0; y < y1; y++) {
        int m = rows[y - y0], i0 = -1, i1 = -1, x;
        if (m < 0) continue;
        if (m != last) {
            source_row(s, m, src);
            last = m;
            if (xfer) {
                int i;
                for (i = 0; i < w; i++) {
                    if (s->depth) src[i] = fpgl_transfer_depth(c, src[i]);
                    else fpgl_transfer_color(c, src + 4 * (size_t)i);
                }
            }
        }
        for (x = x0; x < x1; x++) {
            int n = cols[x - x0];
            if (n < 0) continue;
            if (i0 < 0) i0 = x;
            i1 = x + 1;
            memcpy(dst + (size_t)(x - x0) * (size_t)fl, src + (size_t)n * (size_t)fl,
                   (size_t)fl * sizeof(float));
        }
        if (i0 < 0) continue;
        r.x = i0;
        r.y = y;
        r.width = i1 - i0;
        r.height = 1;
        if (s->depth) r.depth = dst + (i0 - x0);
        else r.rgba = dst + (size_t)(i0 - x0) * 4;
        fp_draw_fragments(c->fp, &r);
    }
    fpgl_take(c->fp);
done:
    free(cols); free(rows); free(src); free(dst);
}

static void replay_pixels(const fpgl_slot *a)
{
    fpgl_ctx *c = fpgl_cur;
    pixsrc s;
    if (!c || !c->fp) return;
    if (c->in_begin) { fpgl_error(GL_INVALID_OPERATION, "glDrawPixels between glBegin and glEnd"); return; }
    FPGL_SYNC(c);
    memset(&s, 0, sizeof s);
    s.depth = (int)a[2].i;
    s.w = (GLsizei)a[0].i;
    s.packed = (const float *)(a + 3);
    if (s.depth && c->depth_bits == 0) {
        fpgl_error(GL_INVALID_OPERATION, "glDrawPixels: no depth buffer");
        return;
    }
    if (!fpgl_select_raster(c, GL_DRAW_PIXEL_TOKEN)) pixels_draw(c, &s, (GLsizei)a[0].i, (GLsizei)a[1].i);
}

void fpgl_glDrawPixels(GLsizei w, GLsizei h, GLenum format, GLenum type, const void *pixels)
{
    fpgl_ctx *c = fpgl_cur;
    pixsrc s;
    int cs, n;
    size_t l, k, a;
    if (!c || !c->fp) return;
    if (w < 0 || h < 0) { call_error(c, GL_INVALID_VALUE, "glDrawPixels: negative size"); return; }
    memset(&s, 0, sizeof s);
    n = fpgl_format_layout(format, s.dst);
    cs = type_size(type);
    if (n == 0 || cs == 0) {
        call_error(c, GL_INVALID_ENUM, "glDrawPixels: bad format %s or type %s",
                   fpgl_enum_str(format), fpgl_enum_str(type));
        return;
    }
    if (type == GL_BITMAP && format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX) {
        call_error(c, GL_INVALID_ENUM, "glDrawPixels: GL_BITMAP with %s", fpgl_enum_str(format));
        return;
    }
    if ((type == GL_UNSIGNED_INT_8_8_8_8 || type == GL_UNSIGNED_INT_8_8_8_8_REV) &&
        format != GL_RGBA && format != GL_BGRA) {
        call_error(c, GL_INVALID_OPERATION, "glDrawPixels: %s with %s", fpgl_enum_str(type),
                   fpgl_enum_str(format));
        return;
    }
    if (n < 0 || cs < 0) {
        fpgl_note_once("glDrawPixels", "glDrawPixels: format %s / type %s not implemented",
                       fpgl_enum_str(format), fpgl_enum_str(type));
        call_error(c, GL_INVALID_OPERATION, "glDrawPixels: format %s / type %s not implemented",
                   fpgl_enum_str(format), fpgl_enum_str(type));
        return;
    }
    if (format == GL_DEPTH_COMPONENT && c->depth_bits == 0) {
        call_error(c, GL_INVALID_OPERATION, "glDrawPixels: no depth buffer");
        return;
    }
    if ((double)w * (double)h > (double)0x7fffffff / 16) {
        fpgl_error(GL_OUT_OF_MEMORY, "glDrawPixels: %dx%d", w, h);
        return;
    }
    if (!pixels || w == 0 || h == 0) return;
    s.format = format;
    s.type = type;
    s.n = n;
    s.w = w;
    s.depth = format == GL_DEPTH_COMPONENT;
    s.swap = c->unpack_swap_bytes && cs > 1;
    /* GL 1.1 sec. 3.6.3: row length l groups, rows of k components padded
     * to the alignment, the start skipped by the skip parameters */
    a = (size_t)c->unpack_alignment;
    l = (size_t)(c->unpack_row_length > 0 ? c->unpack_row_length : w);
    if (type == GL_UNSIGNED_INT_8_8_8_8 || type == GL_UNSIGNED_INT_8_8_8_8_REV) {
        s.group = 4;
        s.n = 4;
    } else {
        s.group = (size_t)n * (size_t)cs;
    }
    k = l * s.group;                        /* bytes of a row */
    if ((size_t)cs < a) k = (k + a - 1) / a * a;
    s.row = k;
    s.base = (const unsigned char *)pixels + (size_t)c->unpack_skip_rows * k +
             (size_t)c->unpack_skip_pixels * s.group;
    if (c->compiling) {
        unsigned char *data;
        const size_t fl = s.depth ? 1 : 4;
        fpgl_slot *sl = fpgl_list_add(replay_pixels, 3, (size_t)w * (size_t)h * fl * sizeof(float),
                                      &data);
        if (sl) {
            GLsizei m;
            sl[0].i = w; sl[1].i = h; sl[2].i = s.depth;
            for (m = 0; m < h; m++)
                source_row(&s, m, (float *)data + (size_t)m * (size_t)w * fl);
        }
        if (!c->compile_execute) return;
    }
    if (fpgl_select_raster(c, GL_DRAW_PIXEL_TOKEN)) return;   /* glselect.c */
    pixels_draw(c, &s, w, h);
}

/* ---- glCopyPixels ---------------------------------------------------------- */

/* The colour (GL_COLOR) or depth (GL_DEPTH) of the rectangle is read
 * first, then drawn as glDrawPixels draws (zoom, per-fragment operations),
 * so overlapping rectangles copy as GL says; pixels outside the buffer
 * read as 0 (GL leaves them undefined).  GL_STENCIL records
 * GL_INVALID_OPERATION (not implemented). */
void fpgl_glCopyPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum type)
{
    fpgl_ctx *c = fpgl_cur;
    pixsrc s;
    float *px;
    const uint8_t *col;
    const uint32_t *dep;
    int bw, bh, stride, fl;
    GLsizei i, j;
    if (!c || !c->fp) return;
    if (w < 0 || h < 0) { fpgl_error(GL_INVALID_VALUE, "glCopyPixels: negative size"); return; }
    if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL) {
        fpgl_error(GL_INVALID_ENUM, "glCopyPixels: bad type %s", fpgl_enum_str(type));
        return;
    }
    if (type == GL_STENCIL) {
        fpgl_note_once("glCopyPixels", "glCopyPixels(GL_STENCIL) is not implemented");
        fpgl_error(GL_INVALID_OPERATION, "glCopyPixels: GL_STENCIL not implemented");
        return;
    }
    if (type == GL_DEPTH && c->depth_bits == 0) {
        fpgl_error(GL_INVALID_OPERATION, "glCopyPixels: no depth buffer");
        return;
    }
    if (type == GL_COLOR && c->read_buffer == GL_NONE) {
        fpgl_error(GL_INVALID_OPERATION, "glCopyPixels: the read buffer is GL_NONE");
        return;
    }
    if (fpgl_select_raster(c, GL_COPY_PIXEL_TOKEN)) return;   /* glselect.c */
    if (!c->raster_valid || w == 0 || h == 0) return;
    if ((double)w * (double)h > (double)0x7fffffff / 16) {
        fpgl_error(GL_OUT_OF_MEMORY, "glCopyPixels: %dx%d", w, h);
        return;
    }
    fl = type == GL_DEPTH ? 1 : 4;
    px = (float *)calloc((size_t)w * (size_t)h * (size_t)fl, sizeof(float));
    if (!px) { fpgl_error(GL_OUT_OF_MEMORY, "glCopyPixels: %dx%d", w, h); return; }
    col = fp_color_buffer(c->fp, &bw, &bh, &stride);
    dep = fp_depth_buffer(c->fp);
    for (j = 0; j < h; j++) {
        long yy = (long)y + j;
        if (yy < 0 || yy >= bh) continue;
        for (i = 0; i < w; i++) {
            long xx = (long)x + i;
            float *o = px + ((size_t)j * (size_t)w + (size_t)i) * (size_t)fl;
            int k;
            if (xx < 0 || xx >= bw) continue;
            if (fl == 1) {
                o[0] = (float)(dep[(size_t)yy * (size_t)bw + (size_t)xx] / 4294967295.0);
            } else {
                const uint8_t *p = col + (size_t)yy * (size_t)stride + 4 * (size_t)xx;
                for (k = 0; k < 4; k++) o[k] = p[k] * (1.0f / 255.0f);
            }
        }
    }
    memset(&s, 0, sizeof s);
    s.depth = fl == 1;
    s.w = w;
    s.packed = px;
    pixels_draw(c, &s, w, h);
    free(px);
}
