/*
 * glstipple.c - glLineStipple (below) and the polygon stipple (GL 1.1
 * sec. 3.5.2): glPolygonStipple
 * unpacks the 32 x 32 mask from client memory by the unpack state (the
 * bitmap rules of glBitmap, fpgl_unpack_bits) and gives it to the core
 * (fp_polygon_stipple: GL's layout, rows bottom-up, the most significant
 * bit the leftmost pixel), which drops the fragments of filled polygons
 * where the window pixel's bit is 0 while GL_POLYGON_STIPPLE is on.  A
 * display list keeps the mask unpacked when it was compiled.
 * glGetPolygonStipple packs it by the pack state (alignment, row length,
 * skips, LSB first) as Mesa does: a byte only partly covered by the mask
 * (skip pixels not a multiple of 8) is written whole, its other bits 0.
 */
#include "glcontext.h"
#include <string.h>

/* The line stipple (GL 1.1 sec. 3.4.2): the core's fp_line_stipple (factor
 * clamped to 1..256 as GL says; the clamped value is what glGet reads, as
 * Mesa's). */
void fpgl_glLineStipple(GLint factor, GLushort pattern)
{
    FPGL_FP(fp);
    fp_line_stipple(fp, factor, pattern);
    fpgl_take(fp);
    c->stipple_factor = factor < 1 ? 1 : factor > 256 ? 256 : factor;
    c->stipple_pattern = pattern;
}

static void apply(fpgl_ctx *c, const GLubyte m[128])
{
    memcpy(c->stipple, m, 128);
    fp_polygon_stipple(c->fp, m);
    fpgl_take(c->fp);
}

static void replay_stipple(const fpgl_slot *a)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || !c->fp) return;
    if (c->in_begin) {
        fpgl_error(GL_INVALID_OPERATION, "glPolygonStipple between glBegin and glEnd");
        return;
    }
    FPGL_SYNC(c);
    apply(c, (const GLubyte *)(a + 1));   /* the mask follows the slot */
}

void fpgl_glPolygonStipple(const GLubyte *mask)
{
    fpgl_ctx *c = fpgl_cur;
    unsigned char bits[32 * 32];
    GLubyte m[128];
    int i;
    if (!c || !c->fp) return;
    if (!mask) { fpgl_error(GL_INVALID_VALUE, "glPolygonStipple: NULL mask"); return; }
    fpgl_unpack_bits(c, 32, 32, mask, bits);
    memset(m, 0, sizeof m);
    for (i = 0; i < 32 * 32; i++)
        if (bits[i]) m[i >> 3] |= (GLubyte)(0x80u >> (i & 7));
    if (c->compiling) {
        unsigned char *data;
        fpgl_slot *s = fpgl_list_add(replay_stipple, 1, sizeof m, &data);
        if (s) {
            s[0].i = 0;
            memcpy(data, m, sizeof m);
        }
        if (!c->compile_execute) return;
    }
    apply(c, m);
}

void fpgl_glGetPolygonStipple(GLubyte *mask)
{
    fpgl_ctx *c = fpgl_cur;
    size_t l, a, rowbytes;
    int j, i;
    if (!c || !c->fp) return;
    if (!mask) { fpgl_error(GL_INVALID_VALUE, "glGetPolygonStipple: NULL mask"); return; }
    l = (size_t)(c->pack_row_length > 0 ? c->pack_row_length : 32);
    a = (size_t)c->pack_alignment;
    rowbytes = ((l + 7) / 8 + a - 1) / a * a;
    for (j = 0; j < 32; j++) {
        GLubyte *d = mask + ((size_t)c->pack_skip_rows + (size_t)j) * rowbytes +
                     (size_t)c->pack_skip_pixels / 8;
        unsigned b = (unsigned)c->pack_skip_pixels & 7u;
        const GLubyte *s = c->stipple + 4 * j;
        *d = 0;
        for (i = 0; i < 32; i++, b++) {
            if (b == 8) { b = 0; *++d = 0; }
            if (s[i >> 3] & (0x80u >> (i & 7)))
                *d |= (GLubyte)(c->pack_lsb_first ? 1u << b : 0x80u >> b);
        }
    }
}
