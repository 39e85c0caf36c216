/*
 * glselect.c - selection and feedback (GL 1.1 sec. 5.2 and 5.3) on the
 * core's feedback sink (fp_feedback, lib/feedback.c).
 *
 * In GL_SELECT and GL_FEEDBACK the core rasterizes nothing: every point,
 * line and triangle that survives clipping and culling reaches sink()
 * below with its window coordinates and colours.
 *   Selection: each such primitive, and each valid glRasterPos, is a hit;
 *   the hit's depth range is the min and max of its vertices' window z.
 *   A hit record (the name stack's depth, min z, max z as unsigned
 *   integers z * 2^32 as Mesa writes them, the names) is written when the
 *   name stack changes and when the mode is left.  Values past the
 *   buffer's end are counted, not written: glRenderMode then returns -1.
 *   Feedback: each primitive as its token and vertices in the buffer's
 *   type (GL_2D .. GL_4D_COLOR_TEXTURE), glPassThrough's token, and the
 *   raster position of glBitmap, glDrawPixels and glCopyPixels.  Polygons
 *   are the triangles the rasterizer would get (a quad is two, a clipped
 *   triangle a fan); lines carry GL_LINE_RESET_TOKEN where the stipple
 *   count restarts (every line of GL_LINES, the first of a strip, loop or
 *   polygon drawn as lines), as GL says.  Texture coordinates are the
 *   current ones (the core has no per-vertex texture coordinates).
 * Measured against Mesa 22.3 (tests/gl/gl_select): hit records and
 * feedback values equal for points, lines, triangles and raster
 * positions; Mesa differs from GL in giving GL_LINE_TOKEN for GL_LINES and
 * a strip's first line, and in splitting quads along the other diagonal.
 * glClear draws nothing outside GL_RENDER (as Mesa).
 */
#include "glcontext.h"
#include <string.h>

/* z in [0, 1] as a hit record's unsigned integer: z * 2^32 in float,
 * truncated, the top value wrapping to 0 (Mesa's conversion on x86-64). */
static GLuint zvalue(float z)
{
    return (GLuint)(uint64_t)(int64_t)(z * 4294967296.0f);
}

static void sel_put(fpgl_ctx *c, GLuint v)
{
    if (c->sel_count < c->sel_size) c->sel_buf[c->sel_count] = v;
    if (c->sel_count < 0x7fffffff) c->sel_count++;
}

static void write_hit(fpgl_ctx *c)
{
    int k;
    if (!c->hit) return;
    sel_put(c, (GLuint)c->name_depth);
    sel_put(c, zvalue(c->hit_min));
    sel_put(c, zvalue(c->hit_max));
    for (k = 0; k < c->name_depth; k++) sel_put(c, c->names[k]);
    c->sel_hits++;
    c->hit = 0;
}

static void hit_at(fpgl_ctx *c, float z)
{
    if (!c->hit) c->hit_min = c->hit_max = z;
    if (z < c->hit_min) c->hit_min = z;
    if (z > c->hit_max) c->hit_max = z;
    c->hit = 1;
}

static void fb_put(fpgl_ctx *c, GLfloat v)
{
    if (c->fb_count < c->fb_size) c->fb_buf[c->fb_count] = v;
    if (c->fb_count < 0x7fffffff) c->fb_count++;
}

static void fb_vertex(fpgl_ctx *c, const float win[4], const float col[4], const float tex[4])
{
    int k;
    fb_put(c, win[0]);
    fb_put(c, win[1]);
    if (c->fb_type != GL_2D) fb_put(c, win[2]);
    if (c->fb_type == GL_4D_COLOR_TEXTURE) fb_put(c, win[3]);
    if (c->fb_type == GL_2D || c->fb_type == GL_3D) return;
    for (k = 0; k < 4; k++) fb_put(c, col[k]);
    if (c->fb_type == GL_3D_COLOR) return;
    for (k = 0; k < 4; k++) fb_put(c, tex[k]);
}

static void sink(void *user, fp_enum kind, int reset, int n, const fp_feedback_vertex *v)
{
    fpgl_ctx *c = (fpgl_ctx *)user;
    int k;
    if (c->render_mode == GL_SELECT) {
        for (k = 0; k < n; k++) hit_at(c, v[k].window[2]);
        return;
    }
    if (kind == FP_POINTS) fb_put(c, (GLfloat)GL_POINT_TOKEN);
    else if (kind == FP_LINES) fb_put(c, (GLfloat)(reset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
    else {
        fb_put(c, (GLfloat)GL_POLYGON_TOKEN);
        fb_put(c, (GLfloat)n);
    }
    for (k = 0; k < n; k++) fb_vertex(c, v[k].window, v[k].color, c->cur_tex);
}

int fpgl_select_raster(fpgl_ctx *c, GLenum token)
{
    if (c->render_mode == GL_SELECT) {
        if (!token && c->raster_valid) hit_at(c, c->raster_pos[2]);
        return 1;
    }
    if (c->render_mode == GL_FEEDBACK) {
        if (token && c->raster_valid) {
            fb_put(c, (GLfloat)token);
            fb_vertex(c, c->raster_pos, c->raster_color, c->raster_tex);
        }
        return 1;
    }
    return 0;
}

GLint fpgl_glRenderMode(GLenum mode)
{
    fpgl_ctx *c = fpgl_cur;
    GLint result = 0;
    if (!c || !c->fp) return 0;
    if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
        fpgl_error(GL_INVALID_ENUM, "glRenderMode: bad mode %s", fpgl_enum_str(mode));
        return 0;
    }
    switch (c->render_mode) {
    case GL_SELECT:
        write_hit(c);
        result = c->sel_count > c->sel_size ? -1 : c->sel_hits;
        c->sel_count = 0;
        c->sel_hits = 0;
        c->name_depth = 0;
        break;
    case GL_FEEDBACK:
        result = c->fb_count > c->fb_size ? -1 : c->fb_count;
        c->fb_count = 0;
        break;
    default:
        break;
    }
    /* as Mesa: the mode is entered even without a buffer (an error) */
    if (mode == GL_SELECT && c->sel_size == 0)
        fpgl_error(GL_INVALID_OPERATION, "glRenderMode(GL_SELECT) without glSelectBuffer");
    if (mode == GL_FEEDBACK && c->fb_size == 0)
        fpgl_error(GL_INVALID_OPERATION, "glRenderMode(GL_FEEDBACK) without glFeedbackBuffer");
    c->render_mode = mode;
    fp_feedback(c->fp, mode == GL_RENDER ? NULL : sink, c);
    return result;
}

void fpgl_glSelectBuffer(GLsizei size, GLuint *buffer)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || !c->fp) return;
    if (size < 0) { fpgl_error(GL_INVALID_VALUE, "glSelectBuffer: negative size"); return; }
    if (c->render_mode == GL_SELECT) {
        fpgl_error(GL_INVALID_OPERATION, "glSelectBuffer in GL_SELECT mode");
        return;
    }
    c->sel_buf = buffer;
    c->sel_size = buffer ? size : 0;
    c->sel_count = 0;
    c->hit = 0;
}

void fpgl_glFeedbackBuffer(GLsizei size, GLenum type, GLfloat *buffer)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || !c->fp) return;
    if (c->render_mode == GL_FEEDBACK) {
        fpgl_error(GL_INVALID_OPERATION, "glFeedbackBuffer in GL_FEEDBACK mode");
        return;
    }
    if (size < 0) { fpgl_error(GL_INVALID_VALUE, "glFeedbackBuffer: negative size"); return; }
    if (!buffer && size > 0) { fpgl_error(GL_INVALID_VALUE, "glFeedbackBuffer: NULL buffer"); return; }
    if (type != GL_2D && type != GL_3D && type != GL_3D_COLOR && type != GL_3D_COLOR_TEXTURE &&
        type != GL_4D_COLOR_TEXTURE) {
        fpgl_error(GL_INVALID_ENUM, "glFeedbackBuffer: bad type %s", fpgl_enum_str(type));
        return;
    }
    c->fb_buf = buffer;
    c->fb_size = size;
    c->fb_type = type;
    c->fb_count = 0;
}

void fpgl_glPassThrough(GLfloat token)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || c->render_mode != GL_FEEDBACK) return;
    fb_put(c, (GLfloat)GL_PASS_THROUGH_TOKEN);
    fb_put(c, token);
}

/* The name stack: ignored outside GL_SELECT (GL 1.1 sec. 5.2). */
void fpgl_glInitNames(void)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || c->render_mode != GL_SELECT) return;
    write_hit(c);
    c->name_depth = 0;
}

void fpgl_glLoadName(GLuint name)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || c->render_mode != GL_SELECT) return;
    if (c->name_depth == 0) {
        fpgl_error(GL_INVALID_OPERATION, "glLoadName with an empty name stack");
        return;
    }
    write_hit(c);
    c->names[c->name_depth - 1] = name;
}

void fpgl_glPushName(GLuint name)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || c->render_mode != GL_SELECT) return;
    write_hit(c);
    if (c->name_depth >= FPGL_MAX_NAME_STACK) {
        fpgl_error(GL_STACK_OVERFLOW, "glPushName: name stack full (%d)", FPGL_MAX_NAME_STACK);
        return;
    }
    c->names[c->name_depth++] = name;
}

void fpgl_glPopName(void)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || c->render_mode != GL_SELECT) return;
    write_hit(c);
    if (c->name_depth == 0) {
        fpgl_error(GL_STACK_UNDERFLOW, "glPopName: name stack empty");
        return;
    }
    c->name_depth--;
}

int fpgl_select_values(fpgl_ctx *c, GLenum p, double *v)
{
    switch (p) {
    case GL_RENDER_MODE: v[0] = c->render_mode ? c->render_mode : GL_RENDER; return 1;
    case GL_NAME_STACK_DEPTH: v[0] = c->name_depth; return 1;
    case GL_MAX_NAME_STACK_DEPTH: v[0] = FPGL_MAX_NAME_STACK; return 1;
    case GL_SELECTION_BUFFER_SIZE: v[0] = c->sel_size; return 1;
    case GL_FEEDBACK_BUFFER_SIZE: v[0] = c->fb_size; return 1;
    case GL_FEEDBACK_BUFFER_TYPE: v[0] = c->fb_type ? c->fb_type : GL_2D; return 1;
    default: return 0;
    }
}
