/*
 * glpixels.c - glReadPixels, glPixelStore, glFlush, glFinish.
 *
 * glPixelStore keeps the alignments and the whole unpack state but the 3D
 * image parameters (glBitmap, glDrawPixels and glPolygonStipple read it,
 * glraster.c, glstipple.c), and the pack row length, skips and LSB first
 * (glGetPolygonStipple); the other pack parameters are accepted with a
 * note when not 0.  glReadPixels applies only GL_PACK_ALIGNMENT.
 *
 * glReadPixels reads the core's buffers through the public API
 * (fp_color_buffer, fp_depth_buffer), so rendering still in flight is
 * finished first.  Formats: GL_RGBA, GL_RGB, GL_BGRA, GL_DEPTH_COMPONENT,
 * GL_STENCIL_INDEX (GL_UNSIGNED_BYTE only; fp_stencil_data); types GL_UNSIGNED_BYTE (colour), GL_FLOAT, GL_UNSIGNED_INT,
 * GL_UNSIGNED_SHORT (colour and depth).  A colour component c of the 8-bit
 * buffer reads as GL's conversion of c/255 (GL 1.1 table 4.7): the float
 * c * (1/255) (Mesa's product, which differs from c/255 in the last bit
 * for some c), c * 257 as an unsigned short, c * 16843009 as an unsigned
 * int (both exact).  Rows are
 * GL_PACK_ALIGNMENT aligned.  With a pixel transfer set (glPixelTransfer:
 * scale, bias, GL_MAP_COLOR; glraster.c) colours and depths go through it
 * in float, are clamped to [0,1] (not colours read as GL_FLOAT, as Mesa)
 * and converted with rounding.
 */
#include "glcontext.h"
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
    /* kept for glGetPolygonStipple (glstipple.c); glReadPixels applies
     * only the alignment */
    case GL_PACK_LSB_FIRST: c->pack_lsb_first = v != 0; return;
    case GL_PACK_ROW_LENGTH: case GL_PACK_SKIP_ROWS: case GL_PACK_SKIP_PIXELS:
        if (v < 0) { fpgl_error(GL_INVALID_VALUE, "glPixelStorei: negative value"); return; }
        if (p == GL_PACK_ROW_LENGTH) c->pack_row_length = v;
        else if (p == GL_PACK_SKIP_ROWS) c->pack_skip_rows = v;
        else c->pack_skip_pixels = v;
        if (v != 0)
            fpgl_note_once(fpgl_enum_str(p), "glPixelStorei(%s): glReadPixels applies only 0",
                           fpgl_enum_str(p));
        return;
    case GL_PACK_SWAP_BYTES:
    case GL_PACK_IMAGE_HEIGHT: case GL_UNPACK_IMAGE_HEIGHT:
    case GL_PACK_SKIP_IMAGES: case GL_UNPACK_SKIP_IMAGES:
        if (v < 0 && p != GL_PACK_SWAP_BYTES && p != GL_PACK_LSB_FIRST) {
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

void fpgl_glReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type,
                       void *pixels)
{
    fpgl_ctx *c = fpgl_cur;
    int bw, bh, stride, i, j;
    size_t bpp, row;
    const uint8_t *col;
    const uint32_t *dep;
    const uint8_t *sten = NULL;
    int xfer;
    if (!c || !c->fp) return;
    if (w < 0 || h < 0) { fpgl_error(GL_INVALID_VALUE, "glReadPixels: negative size"); return; }
    if (format == GL_DEPTH_COMPONENT) {
        if (type != GL_FLOAT && type != GL_UNSIGNED_INT && type != GL_UNSIGNED_SHORT) {
            fpgl_error(GL_INVALID_ENUM, "glReadPixels: depth type %s not supported", fpgl_enum_str(type));
            return;
        }
        if (c->depth_bits == 0) { fpgl_error(GL_INVALID_OPERATION, "glReadPixels: no depth buffer"); return; }
        bpp = type == GL_UNSIGNED_SHORT ? 2 : 4;
    } else if (format == GL_STENCIL_INDEX) {
        if (type != GL_UNSIGNED_BYTE) {
            fpgl_error(GL_INVALID_ENUM, "glReadPixels: stencil type %s not supported", fpgl_enum_str(type));
            return;
        }
        sten = fp_stencil_data(c->fp);
        if (!sten) { fpgl_error(GL_INVALID_OPERATION, "glReadPixels: no stencil buffer"); return; }
        bpp = 1;
    } else if (format == GL_RGBA || format == GL_BGRA || format == GL_RGB) {
        size_t cs = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2
                  : (type == GL_FLOAT || type == GL_UNSIGNED_INT) ? 4 : 0;
        if (!cs) {
            fpgl_error(GL_INVALID_ENUM, "glReadPixels: colour type %s not supported", fpgl_enum_str(type));
            return;
        }
        if (c->read_buffer == GL_NONE) {
            fpgl_error(GL_INVALID_OPERATION, "glReadPixels: the read buffer is GL_NONE");
            return;
        }
        bpp = (format == GL_RGB ? 3 : 4) * cs;
    } else {
        fpgl_error(GL_INVALID_ENUM, "glReadPixels: format %s not supported", fpgl_enum_str(format));
        return;
    }
    if (!pixels || w == 0 || h == 0) return;
    xfer = !sten && fpgl_transfer_on(c, format == GL_DEPTH_COMPONENT);
    row = (size_t)w * bpp;
    row = (row + (size_t)c->pack_alignment - 1) / (size_t)c->pack_alignment * (size_t)c->pack_alignment;
    col = fp_color_buffer(c->fp, &bw, &bh, &stride);
    dep = fp_depth_buffer(c->fp);
    for (j = 0; j < h; j++) {
        uint8_t *d = (uint8_t *)pixels + (size_t)j * row;
        int yy = y + j;
        for (i = 0; i < w; i++, d += bpp) {
            int xx = x + i;
            if (xx < 0 || yy < 0 || xx >= bw || yy >= bh) continue;   /* GL: undefined */
            if (sten) {
                *d = sten[(size_t)yy * (size_t)bw + (size_t)xx];
            } else if (format == GL_DEPTH_COMPONENT) {
                uint32_t z = dep[(size_t)yy * (size_t)bw + (size_t)xx];
                if (xfer) {   /* scale and bias, clamped, then the type */
                    float f = fpgl_transfer_depth(c, (float)(z / 4294967295.0));
                    f = f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f;
                    if (type == GL_FLOAT) memcpy(d, &f, 4);
                    else if (type == GL_UNSIGNED_INT) { uint32_t u = (uint32_t)(f * 4294967295.0 + 0.5); memcpy(d, &u, 4); }
                    else { uint16_t u = (uint16_t)(f * 65535.0f + 0.5f); memcpy(d, &u, 2); }
                    continue;
                }
                if (type == GL_FLOAT) { float f = (float)(z / 4294967295.0); memcpy(d, &f, 4); }
                else if (type == GL_UNSIGNED_INT) memcpy(d, &z, 4);
                else { uint16_t s = (uint16_t)(z >> 16); memcpy(d, &s, 2); }
            } else {
                const uint8_t *s = col + (size_t)yy * (size_t)stride + 4 * (size_t)xx;
                uint8_t t[4];
                int k, n = format == GL_RGB ? 3 : 4;
                if (xfer) {   /* the pixel transfer in float, clamped, then the type */
                    float f[4];
                    static const int rgba[4] = { 0, 1, 2, 3 }, bgra[4] = { 2, 1, 0, 3 };
                    const int *ord = format == GL_BGRA ? bgra : rgba;
                    for (k = 0; k < 4; k++) f[k] = s[k] * (1.0f / 255.0f);
                    fpgl_transfer_color(c, f);
                    for (k = 0; k < n; k++) {
                        float v = f[ord[k]];
                        /* floats unclamped, as Mesa 22.3 (GL 3.0's
                         * GL_CLAMP_READ_COLOR; GL 1.1 clamps them too) */
                        if (type == GL_FLOAT) { memcpy(d + 4 * k, &v, 4); continue; }
                        v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
                        if (type == GL_UNSIGNED_BYTE) d[k] = (uint8_t)(v * 255.0f + 0.5f);
                        else if (type == GL_UNSIGNED_INT) { uint32_t u = (uint32_t)(v * 4294967295.0 + 0.5); memcpy(d + 4 * k, &u, 4); }
                        else { uint16_t u = (uint16_t)(v * 65535.0f + 0.5f); memcpy(d + 2 * k, &u, 2); }
                    }
                    continue;
                }
                if (format == GL_BGRA) { t[0] = s[2]; t[1] = s[1]; t[2] = s[0]; t[3] = s[3]; s = t; }
                if (type == GL_UNSIGNED_BYTE) { memcpy(d, s, bpp); continue; }
                for (k = 0; k < n; k++) {
                    if (type == GL_FLOAT) { float f = s[k] * (1.0f / 255.0f); memcpy(d + 4 * k, &f, 4); }
                    else if (type == GL_UNSIGNED_INT) { uint32_t u = s[k] * 16843009u; memcpy(d + 4 * k, &u, 4); }
                    else { uint16_t u = (uint16_t)(s[k] * 257u); memcpy(d + 2 * k, &u, 2); }
                }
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
