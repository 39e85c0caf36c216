/*
 * glaccum.c - the accumulation buffer (GL 1.1 sec. 4.2.4): glClearAccum,
 * glClear(GL_ACCUM_BUFFER_BIT) and glAccum.
 *
 * A context asked for accumulation bits (OSMesaCreateContextExt) has, as
 * Mesa's, 16 signed bits per channel whatever the request: a value v in
 * [-1,1] is kept as the short v * 32767.  The buffer lives here, beside
 * the core's RGBA8 colour buffer, which glAccum reads and writes through
 * fp_color_buffer (the rendering in flight finished first).  Every
 * operation covers the buffer or, with the scissor test on, the scissor
 * box; the arithmetic is Mesa's (main/accum.c, measured by
 * tests/gl/gl_accum), in float with C's conversions to short:
 *   clear   a = ((int)(65535 c) - 1) / 2, c the clear value in [-1,1]
 *   LOAD    a = (short)(C * (v * 32767))        C = byte * (1/255)
 *   ACCUM   a += (short)(C * (v * 32767))
 *   ADD     a += (short)(v * 32767)
 *   MULT    a = (short)(a * v)
 *   RETURN  C = a * (v / 32767) clamped to [0,1], to bytes rounding to
 *           nearest even, written under the colour mask; no other
 *           per-fragment operation applies (GL).
 * Sums wrap modulo 2^16 as Mesa's shorts do (GL leaves overflow
 * undefined); a float beyond the 32-bit range converts to 0, as on x86.
 * LOAD and ACCUM read no colour with the read buffer GL_NONE, RETURN
 * writes none with the draw buffer GL_NONE.
 */
#include "glcontext.h"
#include <math.h>
#include <stdlib.h>

/* C's (short)(float) on x86-64: to a 32-bit integer (out of range:
 * INT_MIN, whose low 16 bits are 0), then the low 16 bits. */
static int16_t to_short(float f)
{
    if (!(f > -2147483648.0f && f < 2147483648.0f)) return 0;
    return (int16_t)(uint16_t)(uint32_t)(int32_t)f;
}

static int16_t wrap_add(int16_t a, int16_t b)
{
    return (int16_t)(uint16_t)((uint32_t)(uint16_t)a + (uint32_t)(uint16_t)b);
}

/* The accumulation buffer of the current size (allocated, zero, at the
 * first use and at a new size); NULL without one. */
static int16_t *accum_buffer(fpgl_ctx *c)
{
    size_t n = (size_t)c->width * (size_t)c->height * 4;
    if (!c->accum_bits || n == 0) return NULL;
    if (!c->accum || c->accum_w != c->width || c->accum_h != c->height) {
        free(c->accum);
        c->accum = (int16_t *)calloc(n, sizeof *c->accum);
        if (!c->accum) {
            c->accum_w = c->accum_h = 0;
            fpgl_error(GL_OUT_OF_MEMORY, "accumulation buffer %dx%d", c->width, c->height);
            return NULL;
        }
        c->accum_w = c->width;
        c->accum_h = c->height;
    }
    return c->accum;
}

/* The pixels the operations cover: the buffer, within the scissor box
 * when the test is on. */
static int box(fpgl_ctx *c, int *x0, int *y0, int *x1, int *y1)
{
    *x0 = 0; *y0 = 0; *x1 = c->width; *y1 = c->height;
    if (fp_is_enabled(c->fp, FP_SCISSOR_TEST)) {
        long sx1 = (long)c->scissor[0] + c->scissor[2], sy1 = (long)c->scissor[1] + c->scissor[3];
        if (c->scissor[0] > *x0) *x0 = c->scissor[0];
        if (c->scissor[1] > *y0) *y0 = c->scissor[1];
        if (sx1 < *x1) *x1 = (int)sx1;
        if (sy1 < *y1) *y1 = (int)sy1;
    }
    return *x0 < *x1 && *y0 < *y1;
}

void fpgl_accum_free(fpgl_ctx *c)
{
    free(c->accum);
    c->accum = NULL;
    c->accum_w = c->accum_h = 0;
}

void fpgl_glClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a)
{
    fpgl_ctx *c = fpgl_cur;
    const float v[4] = { r, g, b, a };
    int k;
    if (!c) return;
    for (k = 0; k < 4; k++)   /* clamped to [-1,1] (NaN: 0) */
        c->clear_accum[k] = v[k] > -1.0f ? (v[k] < 1.0f ? v[k] : 1.0f) : (v[k] <= -1.0f ? -1.0f : 0.0f);
}

/* glClear's part (glstate.c): the accumulation buffer to the clear value. */
void fpgl_accum_clear(fpgl_ctx *c)
{
    int16_t *acc = accum_buffer(c), v[4];
    int x0, y0, x1, y1, x, y, k;
    if (!acc || !box(c, &x0, &y0, &x1, &y1)) return;
    for (k = 0; k < 4; k++) v[k] = (int16_t)(((int)(65535.0f * c->clear_accum[k]) - 1) / 2);
    for (y = y0; y < y1; y++)
        for (x = x0; x < x1; x++)
            for (k = 0; k < 4; k++) acc[((size_t)y * (size_t)c->width + (size_t)x) * 4 + (size_t)k] = v[k];
}

void fpgl_glAccum(GLenum op, GLfloat value)
{
    fpgl_ctx *c = fpgl_cur;
    int16_t *acc;
    uint8_t *col;
    int x0, y0, x1, y1, x, y, k, stride, w, h;
    if (!c || !c->fp) return;
    if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD) {
        fpgl_error(GL_INVALID_ENUM, "glAccum: bad operation %s", fpgl_enum_str(op));
        return;
    }
    if (!c->accum_bits) {
        fpgl_error(GL_INVALID_OPERATION, "glAccum: the context has no accumulation buffer");
        return;
    }
    if (c->render_mode == GL_SELECT || c->render_mode == GL_FEEDBACK) return;   /* as Mesa */
    acc = accum_buffer(c);
    if (!acc || !box(c, &x0, &y0, &x1, &y1)) return;
    if (op == GL_ADD || op == GL_MULT) {
        int16_t incr = to_short(value * 32767.0f);
        for (y = y0; y < y1; y++)
            for (x = x0; x < x1; x++) {
                int16_t *a = acc + ((size_t)y * (size_t)c->width + (size_t)x) * 4;
                for (k = 0; k < 4; k++) a[k] = op == GL_ADD ? wrap_add(a[k], incr) : to_short(a[k] * value);
            }
        return;
    }
    if ((op == GL_RETURN ? c->draw_buffer : c->read_buffer) == GL_NONE) return;
    col = fp_color_buffer(c->fp, &w, &h, &stride);
    if (!col || w != c->width || h != c->height) return;
    if (op == GL_RETURN) {
        const float scale = value / 32767.0f;
        for (y = y0; y < y1; y++)
            for (x = x0; x < x1; x++) {
                const int16_t *a = acc + ((size_t)y * (size_t)c->width + (size_t)x) * 4;
                uint8_t *p = col + (size_t)y * (size_t)stride + 4 * (size_t)x;
                for (k = 0; k < 4; k++) {
                    float f = a[k] * scale;
                    if (!c->color_mask[k]) continue;
                    p[k] = f > 0.0f ? (f < 1.0f ? (uint8_t)lrintf(f * 255.0f) : 255) : 0;
                }
            }
        return;
    }
    {
        const float scale = value * 32767.0f;
        for (y = y0; y < y1; y++)
            for (x = x0; x < x1; x++) {
                int16_t *a = acc + ((size_t)y * (size_t)c->width + (size_t)x) * 4;
                const uint8_t *p = col + (size_t)y * (size_t)stride + 4 * (size_t)x;
                for (k = 0; k < 4; k++) {
                    int16_t s = to_short((float)p[k] * (1.0f / 255.0f) * scale);
                    a[k] = op == GL_LOAD ? s : wrap_add(a[k], s);
                }
            }
    }
}
