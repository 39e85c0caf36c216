/*
 * osmesa.c - the OSMesa API of Mesa 22.3's GL/osmesa.h on fastphong.
 *
 * Each OSMesa context owns an fp_context with its own RGBA8 colour buffer
 * (created at the first OSMesaMakeCurrent, resized by later ones).  As in
 * Mesa's Gallium OSMesa, rendering reaches the user's image when the
 * program calls glFinish or glFlush (and when another context or buffer is
 * made current): fpgl_flush_to_user converts to the image's format, row
 * length and row order.  glReadPixels reads the rendering directly.
 *
 * Supported: formats OSMESA_RGBA, BGRA, ARGB, RGB, BGR with
 * GL_UNSIGNED_BYTE, OSMESA_RGBA also with GL_UNSIGNED_SHORT and GL_FLOAT
 * (Mesa's 16-bit and float images; fastphong renders 8 bits per channel
 * and widens them exactly as glReadPixels does, c * 257 and c * (1/255);
 * GL_RED_BITS etc. report 16 and 32 as Mesa's do, which programs check),
 * and OSMESA_RGB_565 with
 * GL_UNSIGNED_SHORT_5_6_5; depth bits as Mesa 22.3 gives them (measured):
 * a request of 1..15 has no depth buffer (GL_DEPTH_BITS 0, the depth test
 * passes every fragment), 16..23 reports 16, 24 and more 24, and with
 * stencil bits any request reports 24 (Mesa's Z24S8).  The core's buffer
 * is 32-bit in every case (OSMesaGetDepthBuffer gives 4-byte values where
 * Mesa's Z16 gives 2); the reported bits set the step of polygon offset's
 * units (glPolygonOffset), as a buffer of that depth; stencil bits 1..8
 * give an 8-bit stencil buffer (as Mesa's, which has 8 for any request);
 * accumulation bits give a buffer of 16 signed bits per channel (Mesa's,
 * for any request; glaccum.c); compat profile 1.x.
 * Refused with a message (NULL or GL_FALSE): colour index, other types,
 * more than 8 stencil bits, core profiles and versions >= 2, sizes outside 1..16384.
 * Display lists are not shared: a sharelist is accepted and noted.
 */
#include "osmesa_api.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FPGL_MAX_SIZE 16384

static void refuse(const char *what, const char *why)
{
    if (!getenv("FASTPHONG_QUIET") || strcmp(getenv("FASTPHONG_QUIET"), "1") != 0)
        fprintf(stderr, "fastphong: %s: %s\n", what, why);
}

void fpgl_init_state(fpgl_ctx *c);   /* glstate.c */

static int valid_format(GLenum f)
{
    return f == OSMESA_RGBA || f == OSMESA_BGRA || f == OSMESA_ARGB ||
           f == OSMESA_RGB || f == OSMESA_BGR || f == OSMESA_RGB_565;
}

static OSMesaContext create(GLenum format, GLint depth, GLint stencil, GLint accum,
                            OSMesaContext share, const char *who)
{
    fpgl_ctx *c;
    if (!valid_format(format)) {
        refuse(who, format == OSMESA_COLOR_INDEX ? "colour-index contexts are not supported"
                                                 : "unknown format");
        return NULL;
    }
    if (stencil > 8) { refuse(who, "at most 8 stencil bits"); return NULL; }
    if (share) fpgl_note_once("sharelist", "%s: display lists are not shared between contexts", who);
    c = (fpgl_ctx *)calloc(1, sizeof *c);
    if (!c) { refuse(who, "out of memory"); return NULL; }
    c->format = format;
    /* the depth buffers Mesa 22.3's OSMesa gives (measured,
     * tests/gl/gl_depthbits): none below 16 bits, 16 below 24, else 24;
     * with stencil bits always 24 (its Z24S8) */
    c->depth_bits = depth <= 0 ? 0 : stencil > 0 ? 24 : depth < 16 ? 0 : depth < 24 ? 16 : 24;
    c->stencil_bits = stencil > 0 ? 8 : 0;
    c->accum_bits = accum > 0 ? 16 : 0;   /* Mesa's: 16 signed bits for any request */
    c->y_up = 1;
    c->color_clamp = GL_TRUE;
    fpgl_init_state(c);
    return c;
}

FPGL_API OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist)
{
    return create(format, 24, 0, 0, sharelist, "OSMesaCreateContext");
}

FPGL_API OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits,
    GLint stencilBits, GLint accumBits, OSMesaContext sharelist)
{
    return create(format, depthBits, stencilBits, accumBits, sharelist, "OSMesaCreateContextExt");
}

FPGL_API OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int *attribList,
                                                            OSMesaContext sharelist)
{
    GLenum format = OSMESA_RGBA;
    int depth = 0, stencil = 0, accum = 0, profile = OSMESA_COMPAT_PROFILE, major = 1, i;
    const char *who = "OSMesaCreateContextAttribs";
    if (attribList) {
        for (i = 0; attribList[i]; i += 2) {
            int v = attribList[i + 1];
            switch (attribList[i]) {
            case OSMESA_FORMAT: format = (GLenum)v; break;
            case OSMESA_DEPTH_BITS: depth = v; break;
            case OSMESA_STENCIL_BITS: stencil = v; break;
            case OSMESA_ACCUM_BITS: accum = v; break;
            case OSMESA_PROFILE: profile = v; break;
            case OSMESA_CONTEXT_MAJOR_VERSION: major = v; break;
            case OSMESA_CONTEXT_MINOR_VERSION: break;
            default:
                refuse(who, "unknown attribute");
                return NULL;
            }
        }
    }
    if (profile == OSMESA_CORE_PROFILE) { refuse(who, "core profiles are not supported (OpenGL 1.x compat only)"); return NULL; }
    if (profile != OSMESA_COMPAT_PROFILE) { refuse(who, "unknown profile"); return NULL; }
    if (major >= 2) { refuse(who, "OpenGL 2 and later are not supported (1.x only)"); return NULL; }
    return create(format, depth, stencil, accum, sharelist, who);
}

FPGL_API void GLAPIENTRY OSMesaDestroyContext(OSMesaContext c)
{
    if (!c) return;
    if (fpgl_cur == c) fpgl_cur = NULL;
    fpgl_batch_free(c);
    fpgl_eval_free(c);
    fpgl_lists_free(c);
    fpgl_attrib_free(c);
    fpgl_accum_free(c);
    fp_context_destroy(c->fp);
    free(c);
}

static size_t bytes_per_pixel(GLenum format, GLenum type)
{
    switch (format) {
    case OSMESA_RGB: case OSMESA_BGR: return 3;
    case OSMESA_RGB_565: return 2;
    default: return type == GL_FLOAT ? 16 : type == GL_UNSIGNED_SHORT ? 8 : 4;
    }
}

FPGL_API GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext c, void *buffer, GLenum type,
                                               GLsizei width, GLsizei height)
{
    const char *who = "OSMesaMakeCurrent";
    GLenum want;
    if (!c && !buffer) {   /* release the current context */
        if (fpgl_cur) fpgl_flush_to_user(fpgl_cur);
        fpgl_cur = NULL;
        return GL_TRUE;
    }
    if (!c || !buffer) { refuse(who, "NULL context or buffer"); return GL_FALSE; }
    if (width < 1 || height < 1 || width > FPGL_MAX_SIZE || height > FPGL_MAX_SIZE) {
        refuse(who, "width and height must be 1..16384");
        return GL_FALSE;
    }
    want = c->format == OSMESA_RGB_565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE;
    if (type != want &&
        !(c->format == OSMESA_RGBA && (type == GL_UNSIGNED_SHORT || type == GL_FLOAT))) {
        refuse(who, c->format == OSMESA_RGB_565
                        ? "OSMESA_RGB_565 needs GL_UNSIGNED_SHORT_5_6_5"
                        : c->format == OSMESA_RGBA
                        ? "OSMESA_RGBA images are GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_FLOAT"
                        : "only GL_UNSIGNED_BYTE images are supported in this format");
        return GL_FALSE;
    }
    if (fpgl_cur && (fpgl_cur != c || fpgl_cur->buffer != buffer)) fpgl_flush_to_user(fpgl_cur);
    FPGL_SYNC(c);   /* its batch is drawn at the size it was given for */
    if (!c->fp) {
        fp_enum err;
        c->fp = fp_context_create(NULL, width, height, 0, &err);
        if (!c->fp) { refuse(who, fp_error_string(err)); return GL_FALSE; }
        fpgl_cur = c;
        c->width = width;
        c->height = height;
        c->viewport[2] = width;   /* GL: the first binding sets the viewport */
        c->viewport[3] = height;
        c->scissor[2] = width;
        c->scissor[3] = height;
        fpgl_apply_shading(c);
        if (c->stencil_bits) fp_stencil_buffer(c->fp, 8);
        if (fp_get_error(c->fp) != FP_NO_ERROR) {
            refuse(who, "out of memory (stencil buffer)");
            fp_context_destroy(c->fp);
            c->fp = NULL;
            return GL_FALSE;
        }
        if (c->tolerance > 0.0f) fp_tolerance(c->fp, c->tolerance);
    } else if (width != c->width || height != c->height) {
        fp_resize(c->fp, width, height);
        if (fp_get_error(c->fp) != FP_NO_ERROR) { refuse(who, "cannot resize"); return GL_FALSE; }
        c->width = width;
        c->height = height;
    }
    c->buffer = buffer;
    c->type = type;
    c->row_length = c->user_row_length ? c->user_row_length : width;
    fpgl_cur = c;
    return GL_TRUE;
}

FPGL_API OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void)
{
    return fpgl_cur;
}

FPGL_API void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c) return;
    switch (pname) {
    case OSMESA_ROW_LENGTH:
        if (value < 0) { fpgl_error(GL_INVALID_VALUE, "OSMesaPixelStore: negative row length"); return; }
        c->user_row_length = value;
        c->row_length = value ? value : c->width;
        break;
    case OSMESA_Y_UP:
        c->y_up = value ? 1 : 0;
        break;
    default:
        fpgl_error(GL_INVALID_ENUM, "OSMesaPixelStore: bad pname 0x%x", (unsigned)pname);
        break;
    }
}

FPGL_API void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint *value)
{
    fpgl_ctx *c = fpgl_cur;
    if (!value) return;
    switch (pname) {
    case OSMESA_WIDTH: *value = c ? c->width : 0; break;
    case OSMESA_HEIGHT: *value = c ? c->height : 0; break;
    case OSMESA_FORMAT: *value = c ? (GLint)c->format : 0; break;
    case OSMESA_TYPE: *value = c ? (GLint)c->type : 0; break;
    case OSMESA_ROW_LENGTH: *value = c ? c->user_row_length : 0; break;
    case OSMESA_Y_UP: *value = c ? c->y_up : 0; break;
    case OSMESA_MAX_WIDTH: *value = FPGL_MAX_SIZE; break;
    case OSMESA_MAX_HEIGHT: *value = FPGL_MAX_SIZE; break;
    default:
        fpgl_error(GL_INVALID_ENUM, "OSMesaGetIntegerv: bad pname 0x%x", (unsigned)pname);
        break;
    }
}

FPGL_API GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                  GLint *bytesPerValue, void **buffer)
{
    if (!c || !c->fp || c->depth_bits == 0) {
        if (width) *width = 0;
        if (height) *height = 0;
        if (bytesPerValue) *bytesPerValue = 0;
        if (buffer) *buffer = NULL;
        return GL_FALSE;
    }
    if (width) *width = c->width;
    if (height) *height = c->height;
    FPGL_SYNC(c);
    if (bytesPerValue) *bytesPerValue = 4;   /* window z * (2^32-1), rows bottom-up */
    if (buffer) *buffer = (void *)(uintptr_t)fp_depth_buffer(c->fp);
    return GL_TRUE;
}

FPGL_API GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                  GLint *format, void **buffer)
{
    if (!c || !c->buffer) {
        if (width) *width = 0;
        if (height) *height = 0;
        if (format) *format = 0;
        if (buffer) *buffer = NULL;
        return GL_FALSE;
    }
    if (width) *width = c->width;
    if (height) *height = c->height;
    if (format) *format = (GLint)c->format;
    if (buffer) *buffer = c->buffer;
    return GL_TRUE;
}

static const struct { const char *name; OSMESAproc fn; } osmesa_procs[] = {
    { "OSMesaCreateContext", (OSMESAproc)OSMesaCreateContext },
    { "OSMesaCreateContextExt", (OSMESAproc)OSMesaCreateContextExt },
    { "OSMesaCreateContextAttribs", (OSMESAproc)OSMesaCreateContextAttribs },
    { "OSMesaDestroyContext", (OSMESAproc)OSMesaDestroyContext },
    { "OSMesaMakeCurrent", (OSMESAproc)OSMesaMakeCurrent },
    { "OSMesaGetCurrentContext", (OSMESAproc)OSMesaGetCurrentContext },
    { "OSMesaPixelStore", (OSMESAproc)OSMesaPixelStore },
    { "OSMesaGetIntegerv", (OSMESAproc)OSMesaGetIntegerv },
    { "OSMesaGetDepthBuffer", (OSMESAproc)OSMesaGetDepthBuffer },
    { "OSMesaGetColorBuffer", (OSMESAproc)OSMesaGetColorBuffer },
    { "OSMesaGetProcAddress", (OSMESAproc)OSMesaGetProcAddress },
    { "OSMesaColorClamp", (OSMESAproc)OSMesaColorClamp },
    { "OSMesaPostprocess", (OSMESAproc)OSMesaPostprocess },
};

FPGL_API OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *funcName)
{
    const fpgl_proc_entry *e;
    size_t i;
    if (!funcName) return NULL;
    for (i = 0; i < sizeof osmesa_procs / sizeof osmesa_procs[0]; i++)
        if (strcmp(osmesa_procs[i].name, funcName) == 0) return osmesa_procs[i].fn;
    for (e = fpgl_procs; e->name; e++)
        if (strcmp(e->name, funcName) == 0) return (OSMESAproc)e->fn;
    return NULL;
}

FPGL_API void GLAPIENTRY OSMesaColorClamp(GLboolean enable)
{
    /* The colour buffer is 8-bit unsigned normalized: colours clamp to
     * [0,1] whatever this says.  Stored for completeness. */
    if (fpgl_cur) fpgl_cur->color_clamp = enable ? GL_TRUE : GL_FALSE;
}

FPGL_API void GLAPIENTRY OSMesaPostprocess(OSMesaContext osmesa, const char *filter,
                                          unsigned enable_value)
{
    (void)enable_value;
    if (!osmesa || !filter) return;
    fpgl_note_once("OSMesaPostprocess", "OSMesaPostprocess(%s): no post-processing filters; ignored",
                   filter);
}

/* ---- the user's image ------------------------------------------------------ */

void fpgl_flush_to_user(fpgl_ctx *c)
{
    int w, h, stride, x, y;
    const uint8_t *src;
    size_t bpp, ustride;
    if (!c || !c->fp || !c->buffer) return;
    FPGL_SYNC(c);
    src = fp_color_buffer(c->fp, &w, &h, &stride);
    if (!src) return;
    bpp = bytes_per_pixel(c->format, c->type);
    ustride = (size_t)c->row_length * bpp;
    for (y = 0; y < h; y++) {
        const uint8_t *s = src + (size_t)y * (size_t)stride;
        uint8_t *d = (uint8_t *)c->buffer + (size_t)(c->y_up ? y : h - 1 - y) * ustride;
        switch (c->format) {
        case OSMESA_RGBA:
            if (c->type == GL_FLOAT) {
                for (x = 0; x < 4 * w; x++) {
                    float f = s[x] * (1.0f / 255.0f);
                    memcpy(d + 4 * (size_t)x, &f, 4);
                }
            } else if (c->type == GL_UNSIGNED_SHORT) {
                for (x = 0; x < 4 * w; x++) {
                    uint16_t u = (uint16_t)(s[x] * 257u);
                    memcpy(d + 2 * (size_t)x, &u, 2);
                }
            } else {
                memcpy(d, s, 4 * (size_t)w);
            }
            break;
        case OSMESA_BGRA:
            for (x = 0; x < w; x++, s += 4, d += 4) { d[0] = s[2]; d[1] = s[1]; d[2] = s[0]; d[3] = s[3]; }
            break;
        case OSMESA_ARGB:
            for (x = 0; x < w; x++, s += 4, d += 4) { d[0] = s[3]; d[1] = s[0]; d[2] = s[1]; d[3] = s[2]; }
            break;
        case OSMESA_RGB:
            for (x = 0; x < w; x++, s += 4, d += 3) { d[0] = s[0]; d[1] = s[1]; d[2] = s[2]; }
            break;
        case OSMESA_BGR:
            for (x = 0; x < w; x++, s += 4, d += 3) { d[0] = s[2]; d[1] = s[1]; d[2] = s[0]; }
            break;
        default: {   /* RGB_565: 8-bit channels rounded to 5/6/5 bits */
            uint16_t *p = (uint16_t *)(void *)d;
            for (x = 0; x < w; x++, s += 4) {
                unsigned r = (s[0] * 31u + 127u) / 255u, g = (s[1] * 63u + 127u) / 255u,
                         b = (s[2] * 31u + 127u) / 255u;
                p[x] = (uint16_t)((r << 11) | (g << 5) | b);
            }
            break;
        }
        }
    }
}
