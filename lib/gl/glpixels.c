/*
 * glpixels.c - glReadPixels, glPixelStore, glFlush, glFinish.
 *
 * glPixelStore keeps the alignments and the whole pack and unpack state
 * but the 3D image parameters (accepted, only 0 applied).  glBitmap,
 * glDrawPixels and glPolygonStipple read the unpack state (glraster.c,
 * glstipple.c); glReadPixels and glGetPolygonStipple the pack state.
 *
 * glReadPixels reads the core's buffers through the public API
 * (fp_color_buffer, fp_depth_buffer), so rendering still in flight is
 * finished first.  Formats: GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED,
 * GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
 * GL_DEPTH_COMPONENT, GL_STENCIL_INDEX (GL_UNSIGNED_BYTE only;
 * fp_stencil_data); types GL_UNSIGNED_BYTE (colour), GL_FLOAT,
 * GL_UNSIGNED_INT, GL_UNSIGNED_SHORT (colour and depth).  A colour
 * component c of the 8-bit buffer reads as GL's conversion of c/255
 * (GL 1.1 table 4.7): the float c * (1/255) (Mesa's product, which
 * differs from c/255 in the last bit for some c), c * 257 as an unsigned
 * short, c * 16843009 as an unsigned int (both exact).  Luminance is
 * R + G + B of those floats, clamped to [0,1] (GL 1.1 sec. 4.3.2), then
 * converted rounding to nearest (even on a tie, as Mesa).  The pack state
 * applies as GL 1.1 sec. 4.3.2 says: rows of GL_PACK_ROW_LENGTH pixels
 * (else the width), padded to GL_PACK_ALIGNMENT when a component is
 * smaller than it, GL_PACK_SKIP_ROWS and GL_PACK_SKIP_PIXELS skipped, the
 * bytes of each 2- and 4-byte component swapped with GL_PACK_SWAP_BYTES
 * (GL_PACK_LSB_FIRST concerns bitmaps only).  tests/gl/gl_readpix
 * compares every format, type and four pack states with Mesa.  With a
 * pixel transfer set (glPixelTransfer:
 * scale, bias, GL_MAP_COLOR; glraster.c) colours and depths go through it
 * in float, are clamped to [0,1] (not colours read as GL_FLOAT, as Mesa)
 * and converted with rounding.
 */
#include "glcontext.h"
#include <math.h>
#include <string.h>

void fpgl_glPixelStorei(GLenum p, GLint v)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c) return;
    switch (p) {
    case GL_PACK_ALIGNMENT: case GL_UNPACK_ALIGNMENT:
        if (v != 1 && v != 2 && v != 4 && v != 8) {
            fpgl_error(GL_INVALID_VALUE, "glPixelStorei: alignment %d", v);
            return;
        }
        if (p == GL_PACK_ALIGNMENT) c->pack_alignment = v; else c->unpack_alignment = v;
        return;
    /* the unpack state glBitmap and glDrawPixels read (glraster.c) */
    case GL_UNPACK_SWAP_BYTES: c->unpack_swap_bytes = v != 0; return;
    case GL_UNPACK_LSB_FIRST: c->unpack_lsb_first = v != 0; return;
    case GL_UNPACK_ROW_LENGTH: case GL_UNPACK_SKIP_ROWS: case GL_UNPACK_SKIP_PIXELS:
        if (v < 0) { fpgl_error(GL_INVALID_VALUE, "glPixelStorei: negative value"); return; }
        if (p == GL_UNPACK_ROW_LENGTH) c->unpack_row_length = v;
        else if (p == GL_UNPACK_SKIP_ROWS) c->unpack_skip_rows = v;
        else c->unpack_skip_pixels = v;
        return;
    /* glReadPixels (below) and glGetPolygonStipple (glstipple.c) */
    case GL_PACK_LSB_FIRST: c->pack_lsb_first = v != 0; return;
    case GL_PACK_SWAP_BYTES: c->pack_swap_bytes = v != 0; return;
    case GL_PACK_ROW_LENGTH: case GL_PACK_SKIP_ROWS: case GL_PACK_SKIP_PIXELS:
        if (v < 0) { fpgl_error(GL_INVALID_VALUE, "glPixelStorei: negative value"); return; }
        if (p == GL_PACK_ROW_LENGTH) c->pack_row_length = v;
        else if (p == GL_PACK_SKIP_ROWS) c->pack_skip_rows = v;
        else c->pack_skip_pixels = v;
        return;
    case GL_PACK_IMAGE_HEIGHT: case GL_UNPACK_IMAGE_HEIGHT:
    case GL_PACK_SKIP_IMAGES: case GL_UNPACK_SKIP_IMAGES:
        if (v < 0) {
            fpgl_error(GL_INVALID_VALUE, "glPixelStorei: negative value");
            return;
        }
        if (v != 0) fpgl_note_once(fpgl_enum_str(p), "glPixelStorei(%s): only 0 is applied", fpgl_enum_str(p));
        return;
    default:
        fpgl_error(GL_INVALID_ENUM, "glPixelStorei: bad pname %s", fpgl_enum_str(p));
    }
}

void fpgl_glPixelStoref(GLenum p, GLfloat v)
{
    fpgl_glPixelStorei(p, (GLint)(v + (v >= 0 ? 0.5f : -0.5f)));
}

/* n bytes of one component from src to d, reversed with
 * GL_PACK_SWAP_BYTES (swap). */
static void put_bytes(uint8_t *d, const void *src, size_t n, int swap)
{
    const uint8_t *t = (const uint8_t *)src;
    size_t k;
    if (!swap) { memcpy(d, t, n); return; }
    for (k = 0; k < n; k++) d[k] = t[n - 1 - k];
}

/* The transfer's result as 32 bits: round half up in double. */
static void put_u32_up(uint8_t *d, float v, int swap)
{
    const uint32_t u = (uint32_t)(v * 4294967295.0 + 0.5);
    put_bytes(d, &u, 4, swap);
}

/* One component of a packed pixel: a colour byte c (exact: c/255 in the
 * type, GL 1.1 table 4.7), or a float v in [0,1] (luminance, or a value
 * through the pixel transfer) rounded to nearest; floats as they are.
 * Bytes swapped within the component when GL_PACK_SWAP_BYTES is on. */
static void put_comp(uint8_t *d, GLenum type, int exact, uint8_t cb, float v, int swap)
{
    uint8_t t[4];
    size_t n;
    if (type == GL_UNSIGNED_BYTE) {
        *d = exact ? cb : (uint8_t)lrintf(v * 255.0f);
        return;
    }
    if (type == GL_FLOAT) {
        float f = exact ? cb * (1.0f / 255.0f) : v;
        memcpy(t, &f, 4);
        n = 4;
    } else if (type == GL_UNSIGNED_INT) {
        uint32_t u = exact ? cb * 16843009u : (uint32_t)llrint((double)v * 4294967295.0);
        memcpy(t, &u, 4);
        n = 4;
    } else {
        uint16_t u = exact ? (uint16_t)(cb * 257u) : (uint16_t)lrintf(v * 65535.0f);
        memcpy(t, &u, 2);
        n = 2;
    }
    put_bytes(d, t, n, swap);
}

static float clamp01f(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

void fpgl_glReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type,
                       void *pixels)
{
    fpgl_ctx *c = fpgl_cur;
    int bw, bh, stride, i, j, ncomp, comp[4] = { 0, 0, 0, 0 };
    size_t cs, bpp, row, len;
    uint8_t *base;
    const uint8_t *col;
    const uint32_t *dep;
    const uint8_t *sten = NULL;
    int xfer, swap;
    if (!c || !c->fp) return;
    if (w < 0 || h < 0) { fpgl_error(GL_INVALID_VALUE, "glReadPixels: negative size"); return; }
    ncomp = fpgl_format_layout(format, comp);   /* glraster.c's, as glDrawPixels */
    if (ncomp < 0 || (ncomp > 0 && comp[0] == 5)) ncomp = 0;   /* colour formats only */
    if (format == GL_DEPTH_COMPONENT) {
        if (type != GL_FLOAT && type != GL_UNSIGNED_INT && type != GL_UNSIGNED_SHORT) {
            fpgl_error(GL_INVALID_ENUM, "glReadPixels: depth type %s not supported", fpgl_enum_str(type));
            return;
        }
        if (c->depth_bits == 0) { fpgl_error(GL_INVALID_OPERATION, "glReadPixels: no depth buffer"); return; }
        cs = type == GL_UNSIGNED_SHORT ? 2 : 4;
        ncomp = 1;
    } else if (format == GL_STENCIL_INDEX) {
        if (type != GL_UNSIGNED_BYTE) {
            fpgl_error(GL_INVALID_ENUM, "glReadPixels: stencil type %s not supported", fpgl_enum_str(type));
            return;
        }
        sten = fp_stencil_data(c->fp);
        if (!sten) { fpgl_error(GL_INVALID_OPERATION, "glReadPixels: no stencil buffer"); return; }
        cs = 1;
        ncomp = 1;
    } else if (ncomp) {
        cs = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2
           : (type == GL_FLOAT || type == GL_UNSIGNED_INT) ? 4 : 0;
        if (!cs) {
            fpgl_error(GL_INVALID_ENUM, "glReadPixels: colour type %s not supported", fpgl_enum_str(type));
            return;
        }
        if (c->read_buffer == GL_NONE) {
            fpgl_error(GL_INVALID_OPERATION, "glReadPixels: the read buffer is GL_NONE");
            return;
        }
    } else {
        fpgl_error(GL_INVALID_ENUM, "glReadPixels: format %s not supported", fpgl_enum_str(format));
        return;
    }
    if (!pixels || w == 0 || h == 0) return;
    xfer = !sten && fpgl_transfer_on(c, format == GL_DEPTH_COMPONENT);
    swap = c->pack_swap_bytes && cs > 1;
    /* GL 1.1 sec. 4.3.2 with 3.6.3's unpacking in reverse: rows of
     * GL_PACK_ROW_LENGTH pixels (else w), padded to GL_PACK_ALIGNMENT when
     * a component is smaller than it; GL_PACK_SKIP_ROWS rows and
     * GL_PACK_SKIP_PIXELS pixels skipped first */
    bpp = (size_t)ncomp * cs;
    len = (size_t)(c->pack_row_length > 0 ? c->pack_row_length : w) * bpp;
    row = cs >= (size_t)c->pack_alignment
        ? len : (len + (size_t)c->pack_alignment - 1) / (size_t)c->pack_alignment * (size_t)c->pack_alignment;
    base = (uint8_t *)pixels + (size_t)c->pack_skip_rows * row + (size_t)c->pack_skip_pixels * bpp;
    col = fp_color_buffer(c->fp, &bw, &bh, &stride);
    dep = fp_depth_buffer(c->fp);
    for (j = 0; j < h; j++) {
        uint8_t *d = base + (size_t)j * row;
        int yy = y + j;
        for (i = 0; i < w; i++, d += bpp) {
            int xx = x + i, k;
            if (xx < 0 || yy < 0 || xx >= bw || yy >= bh) continue;   /* GL: undefined */
            if (sten) {
                *d = sten[(size_t)yy * (size_t)bw + (size_t)xx];
            } else if (format == GL_DEPTH_COMPONENT) {
                uint32_t z = dep[(size_t)yy * (size_t)bw + (size_t)xx];
                float f;
                if (xfer) {   /* scale and bias, clamped, then the type */
                    f = clamp01f(fpgl_transfer_depth(c, (float)(z / 4294967295.0)));
                    if (type == GL_UNSIGNED_INT) put_u32_up(d, f, swap);
                    else put_comp(d, type, 0, 0, f, swap);
                    continue;
                }
                if (type == GL_FLOAT) {
                    put_comp(d, type, 0, 0, (float)(z / 4294967295.0), swap);
                } else if (type == GL_UNSIGNED_INT) {
                    put_bytes(d, &z, 4, swap);
                } else {
                    const uint16_t s16 = (uint16_t)(z >> 16);
                    put_bytes(d, &s16, 2, swap);
                }
            } else {
                const uint8_t *s = col + (size_t)yy * (size_t)stride + 4 * (size_t)xx;
                float f[5];
                if (xfer) {   /* the pixel transfer in float, then the type */
                    for (k = 0; k < 4; k++) f[k] = s[k] * (1.0f / 255.0f);
                    fpgl_transfer_color(c, f);
                    /* floats unclamped, as Mesa 22.3 (GL 3.0's
                     * GL_CLAMP_READ_COLOR; GL 1.1 clamps them too) */
                    if (type != GL_FLOAT)
                        for (k = 0; k < 4; k++) f[k] = clamp01f(f[k]);
                    f[4] = clamp01f((f[0] + f[1]) + f[2]);
                    for (k = 0; k < ncomp; k++) {
                        if (type == GL_UNSIGNED_INT && comp[k] < 4) {
                            put_u32_up(d + 4 * k, f[comp[k]], swap);
                        } else {
                            put_comp(d + cs * (size_t)k, type, 0, 0, f[comp[k]], swap);
                        }
                    }
                    continue;
                }
                if (type == GL_UNSIGNED_BYTE && (format == GL_RGBA || format == GL_RGB)) {
                    memcpy(d, s, bpp);   /* the buffer's own order */
                    continue;
                }
                /* luminance: L = R + G + B clamped (GL 1.1 sec. 4.3.2), from
                 * the components as floats c * (1/255) */
                f[4] = clamp01f((s[0] * (1.0f / 255.0f) + s[1] * (1.0f / 255.0f)) +
                                s[2] * (1.0f / 255.0f));
                for (k = 0; k < ncomp; k++)
                    put_comp(d + cs * (size_t)k, type, comp[k] < 4, comp[k] < 4 ? s[comp[k]] : 0,
                             f[4], swap);
            }
        }
    }
}

void fpgl_glFlush(void)
{
    if (fpgl_cur) fpgl_flush_to_user(fpgl_cur);
}

void fpgl_glFinish(void)
{
    if (fpgl_cur) fpgl_flush_to_user(fpgl_cur);
}
