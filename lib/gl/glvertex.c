/*
 * glvertex.c - glBegin/glEnd, current attributes, glRect and the client
 * vertex arrays.  The attribute variants (glVertex2s ... glColor4uiv) are
 * generated from gl.xml and convert to float before reaching the sinks
 * here.  Vertices between glBegin and glEnd are batched (glbatch.c).
 */
#include "glcontext.h"
#include <string.h>

void fpgl_glBegin(GLenum mode)
{
    FPGL_FP(fp);
    (void)fp;
    if (c->in_begin) { fpgl_error(GL_INVALID_OPERATION, "glBegin inside glBegin/glEnd"); return; }
    if (mode > GL_POLYGON) { fpgl_error(GL_INVALID_ENUM, "glBegin: bad mode %s", fpgl_enum_str(mode)); return; }
    fpgl_batch_begin(c, mode);   /* every mode reaches the core (lines: lib/lines.c) */
    c->in_begin = 1;
    c->prim = mode;
}

void fpgl_glEnd(void)
{
    FPGL_FP(fp);
    (void)fp;
    if (!c->in_begin) { fpgl_error(GL_INVALID_OPERATION, "glEnd without glBegin"); return; }
    fpgl_batch_end(c);
    c->in_begin = 0;
}

void fpgl_attr_vertex(float x, float y, float z, float w)
{
    FPGL_FP(fp);
    /* GL leaves a vertex outside glBegin/glEnd undefined: ignored, no error */
    if (!c->in_begin) return;
    if (!c->batch_direct && w != 1.0f) fpgl_batch_flush(c);   /* the pair goes direct */
    if (c->batch_direct) fp_vertex4f(fp, x, y, z, w);
    else fpgl_batch_vertex(c, x, y, z);
}

void fpgl_attr_normal(float x, float y, float z)
{
    FPGL_FP(fp);
    c->cur_normal[0] = x; c->cur_normal[1] = y; c->cur_normal[2] = z;
    if (c->batch_direct) fp_normal3f(fp, x, y, z);
    else c->batch_pending = 1;
}

void fpgl_attr_color(float r, float g, float b, float a)
{
    FPGL_FP(fp);
    c->cur_color[0] = r; c->cur_color[1] = g; c->cur_color[2] = b; c->cur_color[3] = a;
    if (c->batch_direct) fp_color4f(fp, r, g, b, a);
    else c->batch_pending = 1;
    if (c->enables_bits & 2u) {   /* GL_COLOR_MATERIAL */
        extern void fpgl_mat_shadow(fpgl_ctx *, GLenum, GLenum, const float *);
        fpgl_mat_shadow(c, c->cm_face, c->cm_mode, c->cur_color);
    }
}

void fpgl_attr_texcoord(GLenum unit, float s, float t, float r, float q)
{
    FPGL_FP(fp);
    (void)fp;
    if (unit < GL_TEXTURE0 || unit > GL_TEXTURE31) {
        fpgl_error(GL_INVALID_ENUM, "glMultiTexCoord: bad unit %s", fpgl_enum_str(unit));
        return;
    }
    if (unit != GL_TEXTURE0) return;   /* one unit (texturing is out of scope) */
    c->cur_tex[0] = s; c->cur_tex[1] = t; c->cur_tex[2] = r; c->cur_tex[3] = q;
}

void fpgl_rect(float x1, float y1, float x2, float y2)
{
    FPGL_FP(fp);
    (void)fp;
    if (c->in_begin) { fpgl_error(GL_INVALID_OPERATION, "glRect between glBegin and glEnd"); return; }
    fpgl_glBegin(GL_POLYGON);
    fpgl_attr_vertex(x1, y1, 0.0f, 1.0f);
    fpgl_attr_vertex(x2, y1, 0.0f, 1.0f);
    fpgl_attr_vertex(x2, y2, 0.0f, 1.0f);
    fpgl_attr_vertex(x1, y2, 0.0f, 1.0f);
    fpgl_glEnd();
}

/* ---- client arrays ---------------------------------------------------------- */

static size_t type_size(GLenum t)
{
    switch (t) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
    }
}

static void set_array(fpgl_array *a, GLint size, GLenum type, GLsizei stride, const void *p,
                      int size_lo, int size_hi, unsigned types, const char *who)
{
    /* types: bit per type, B UB S US I UI F D */
    static const GLenum all[8] = { GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT,
                                   GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE };
    int k, ok = 0;
    if (!fpgl_cur) return;
    for (k = 0; k < 8; k++) if ((types >> k & 1u) && all[k] == type) ok = 1;
    if (!ok) { fpgl_error(GL_INVALID_ENUM, "%s: bad type %s", who, fpgl_enum_str(type)); return; }
    if (size < size_lo || size > size_hi || stride < 0) {
        fpgl_error(GL_INVALID_VALUE, "%s: bad size %d or stride %d", who, size, stride);
        return;
    }
    a->size = size;
    a->type = type;
    a->stride = stride;
    a->ptr = p;
}

#define T_B 1u
#define T_UB 2u
#define T_S 4u
#define T_US 8u
#define T_I 16u
#define T_UI 32u
#define T_F 64u
#define T_D 128u

void fpgl_glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *p)
{
    if (fpgl_cur) set_array(&fpgl_cur->va, size, type, stride, p, 2, 4, T_S | T_I | T_F | T_D, "glVertexPointer");
}

void fpgl_glNormalPointer(GLenum type, GLsizei stride, const void *p)
{
    if (fpgl_cur) set_array(&fpgl_cur->na, 3, type, stride, p, 3, 3, T_B | T_S | T_I | T_F | T_D, "glNormalPointer");
}

void fpgl_glColorPointer(GLint size, GLenum type, GLsizei stride, const void *p)
{
    if (fpgl_cur) set_array(&fpgl_cur->ca, size, type, stride, p, 3, 4, 0xffu, "glColorPointer");
}

void fpgl_glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *p)
{
    if (fpgl_cur) set_array(&fpgl_cur->ta, size, type, stride, p, 1, 4, T_S | T_I | T_F | T_D, "glTexCoordPointer");
}

static fpgl_array *client_array(GLenum cap, const char *who)
{
    fpgl_ctx *c = fpgl_cur;
    switch (cap) {
    case GL_VERTEX_ARRAY: return &c->va;
    case GL_NORMAL_ARRAY: return &c->na;
    case GL_COLOR_ARRAY: return &c->ca;
    case GL_TEXTURE_COORD_ARRAY: return &c->ta;
    case GL_EDGE_FLAG_ARRAY: return &c->ea;
    case GL_INDEX_ARRAY: return &c->ia;   /* kept; indices draw nothing (glindex.c) */
    default:
        fpgl_error(GL_INVALID_ENUM, "%s: bad array %s", who, fpgl_enum_str(cap));
        return NULL;
    }
}

void fpgl_glEnableClientState(GLenum cap)
{
    fpgl_array *a;
    if (!fpgl_cur) return;
    if ((a = client_array(cap, "glEnableClientState")) != NULL) a->enabled = 1;
}

void fpgl_glDisableClientState(GLenum cap)
{
    fpgl_array *a;
    if (!fpgl_cur) return;
    if ((a = client_array(cap, "glDisableClientState")) != NULL) a->enabled = 0;
}

/* Element i of an array as floats; normalized: GL's integer mapping. */
static void fetch(const fpgl_array *a, GLint i, int normalized, float out[4])
{
    size_t es = type_size(a->type);
    const unsigned char *p = (const unsigned char *)a->ptr +
        (size_t)i * (a->stride ? (size_t)a->stride : es * (size_t)a->size);
    int k;
    for (k = 0; k < a->size; k++, p += es) {
        double v;
        switch (a->type) {
        case GL_BYTE: { signed char x; memcpy(&x, p, 1); v = normalized ? (2.0 * x + 1.0) / 255.0 : x; break; }
        case GL_UNSIGNED_BYTE: v = normalized ? *p / 255.0 : *p; break;
        case GL_SHORT: { short x; memcpy(&x, p, 2); v = normalized ? (2.0 * x + 1.0) / 65535.0 : x; break; }
        case GL_UNSIGNED_SHORT: { unsigned short x; memcpy(&x, p, 2); v = normalized ? x / 65535.0 : x; break; }
        case GL_INT: { int x; memcpy(&x, p, 4); v = normalized ? (2.0 * x + 1.0) / 4294967295.0 : x; break; }
        case GL_UNSIGNED_INT: { unsigned x; memcpy(&x, p, 4); v = normalized ? x / 4294967295.0 : x; break; }
        case GL_FLOAT: { float x; memcpy(&x, p, 4); v = x; break; }
        default: { double x; memcpy(&x, p, 8); v = x; break; }
        }
        out[k] = (float)v;
    }
}

/* One element through the exported entry points, so that a list being
 * compiled records it (GL 1.1 sec. 5.4: arrays are dereferenced). */
static void element(fpgl_ctx *c, GLint i)
{
    float v[4];
    if (c->ea.enabled && c->ea.ptr) {
        const GLboolean *e = (const GLboolean *)c->ea.ptr +
                             (size_t)i * (c->ea.stride ? (size_t)c->ea.stride : 1);
        glEdgeFlagv(e);
    }
    if (c->ia.enabled && c->ia.ptr) {
        fetch(&c->ia, i, 0, v);
        glIndexfv(v);
    }
    if (c->ta.enabled && c->ta.ptr) {
        v[1] = v[2] = 0.0f; v[3] = 1.0f;
        fetch(&c->ta, i, 0, v);
        glTexCoord4fv(v);
    }
    if (c->na.enabled && c->na.ptr) { fetch(&c->na, i, 1, v); glNormal3fv(v); }
    if (c->ca.enabled && c->ca.ptr) {
        v[3] = 1.0f;
        fetch(&c->ca, i, 1, v);
        glColor4fv(v);
    }
    if (c->va.enabled && c->va.ptr) {
        v[2] = 0.0f; v[3] = 1.0f;
        fetch(&c->va, i, 0, v);
        glVertex4fv(v);
    }
}

void fpgl_glArrayElement(GLint i)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || !c->fp) return;
    if (i < 0) return;   /* undefined in GL; ignored without an error, as Mesa */
    element(c, i);
}

void fpgl_glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    fpgl_ctx *c = fpgl_cur;
    GLint i;
    if (!c || !c->fp) return;
    if (mode > GL_POLYGON) { fpgl_error(GL_INVALID_ENUM, "glDrawArrays: bad mode %s", fpgl_enum_str(mode)); return; }
    if (count < 0 || first < 0) { fpgl_error(GL_INVALID_VALUE, "glDrawArrays: negative first or count"); return; }
    if (!c->va.enabled) return;
    glBegin(mode);
    for (i = 0; i < count; i++) element(c, first + i);
    glEnd();
}

void fpgl_glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    fpgl_ctx *c = fpgl_cur;
    GLsizei i;
    if (!c || !c->fp) return;
    if (mode > GL_POLYGON) { fpgl_error(GL_INVALID_ENUM, "glDrawElements: bad mode %s", fpgl_enum_str(mode)); return; }
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT) {
        fpgl_error(GL_INVALID_ENUM, "glDrawElements: bad type %s", fpgl_enum_str(type));
        return;
    }
    if (count < 0) { fpgl_error(GL_INVALID_VALUE, "glDrawElements: negative count"); return; }
    if (!c->va.enabled || !indices) return;
    glBegin(mode);
    for (i = 0; i < count; i++) {
        GLuint k;
        if (type == GL_UNSIGNED_BYTE) k = ((const GLubyte *)indices)[i];
        else if (type == GL_UNSIGNED_SHORT) k = ((const GLushort *)indices)[i];
        else k = ((const GLuint *)indices)[i];
        element(c, (GLint)k);
    }
    glEnd();
}

void fpgl_glInterleavedArrays(GLenum format, GLsizei stride, const void *pointer)
{
    /* GL 1.1 table 2.5: t c n v flags, sizes, colour type */
    static const struct { GLenum f; int t, c, v; GLenum ct; int n; } tab[] = {
        { GL_V2F, 0, 0, 2, 0, 0 }, { GL_V3F, 0, 0, 3, 0, 0 },
        { GL_C4UB_V2F, 0, 4, 2, GL_UNSIGNED_BYTE, 0 }, { GL_C4UB_V3F, 0, 4, 3, GL_UNSIGNED_BYTE, 0 },
        { GL_C3F_V3F, 0, 3, 3, GL_FLOAT, 0 }, { GL_N3F_V3F, 0, 0, 3, 0, 1 },
        { GL_C4F_N3F_V3F, 0, 4, 3, GL_FLOAT, 1 }, { GL_T2F_V3F, 2, 0, 3, 0, 0 },
        { GL_T4F_V4F, 4, 0, 4, 0, 0 }, { GL_T2F_C4UB_V3F, 2, 4, 3, GL_UNSIGNED_BYTE, 0 },
        { GL_T2F_C3F_V3F, 2, 3, 3, GL_FLOAT, 0 }, { GL_T2F_N3F_V3F, 2, 0, 3, 0, 1 },
        { GL_T2F_C4F_N3F_V3F, 2, 4, 3, GL_FLOAT, 1 }, { GL_T4F_C4F_N3F_V4F, 4, 4, 4, GL_FLOAT, 1 },
    };
    fpgl_ctx *c = fpgl_cur;
    const unsigned char *p = (const unsigned char *)pointer;
    size_t k, off = 0, csize;
    int s;
    if (!c) return;
    if (stride < 0) { fpgl_error(GL_INVALID_VALUE, "glInterleavedArrays: negative stride"); return; }
    for (k = 0; k < sizeof tab / sizeof tab[0]; k++) if (tab[k].f == format) break;
    if (k == sizeof tab / sizeof tab[0]) {
        fpgl_error(GL_INVALID_ENUM, "glInterleavedArrays: bad format %s", fpgl_enum_str(format));
        return;
    }
    csize = tab[k].ct == GL_UNSIGNED_BYTE ? 4 : (size_t)tab[k].c * 4;
    s = stride ? stride : (int)(4 * (size_t)tab[k].t + csize + (tab[k].n ? 12 : 0) + 4 * (size_t)tab[k].v);
    c->ta.enabled = tab[k].t != 0;
    c->ca.enabled = tab[k].c != 0;
    c->na.enabled = tab[k].n;
    c->va.enabled = 1;
    c->ea.enabled = 0;   /* GL 1.1 sec. 2.8: no format has edge flags or indices */
    c->ia.enabled = 0;
    if (tab[k].t) { set_array(&c->ta, tab[k].t, GL_FLOAT, s, p, 1, 4, T_F, "glInterleavedArrays"); off += 4 * (size_t)tab[k].t; }
    if (tab[k].c) { set_array(&c->ca, tab[k].c, tab[k].ct, s, p + off, 3, 4, 0xffu, "glInterleavedArrays"); off += csize; }
    if (tab[k].n) { set_array(&c->na, 3, GL_FLOAT, s, p + off, 3, 3, T_F, "glInterleavedArrays"); off += 12; }
    set_array(&c->va, tab[k].v, GL_FLOAT, s, p + off, 2, 4, T_F, "glInterleavedArrays");
}

/* ---- widths, edge flags, array pointers --------------------------------- */

void fpgl_glLineWidth(GLfloat w)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c) return;
    if (!(w > 0.0f)) { fpgl_error(GL_INVALID_VALUE, "glLineWidth: %g", w); return; }
    c->line_width = w;
    if (c->fp) fp_line_width(c->fp, w);   /* rounded to an integer width, as llvmpipe */
}

void fpgl_glPointSize(GLfloat s)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c) return;
    if (!(s > 0.0f)) { fpgl_error(GL_INVALID_VALUE, "glPointSize: %g", s); return; }
    c->point_size = s;
    if (c->fp) fp_point_size(c->fp, s);   /* rounded to an integer size, as llvmpipe */
}

/* The edge flag reaches the core per vertex (fp_edge_flag; lib/polymode.c
 * hides the edges it marks in GL_LINE/GL_POINT polygon mode). */
void fpgl_glEdgeFlag(GLboolean flag)
{
    if (fpgl_cur) fpgl_batch_edge_flag(fpgl_cur, flag ? GL_TRUE : GL_FALSE);
}

void fpgl_glEdgeFlagv(const GLboolean *flag)
{
    if (!flag) { fpgl_error(GL_INVALID_VALUE, "glEdgeFlagv: NULL"); return; }
    fpgl_glEdgeFlag(*flag);
}

void fpgl_glEdgeFlagPointer(GLsizei stride, const void *p)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c) return;
    if (stride < 0) { fpgl_error(GL_INVALID_VALUE, "glEdgeFlagPointer: negative stride %d", stride); return; }
    c->ea.size = 1;
    c->ea.type = GL_UNSIGNED_BYTE;   /* GLboolean */
    c->ea.stride = stride;
    c->ea.ptr = p;
}

void fpgl_glGetPointerv(GLenum pname, void **params)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || !params) return;
    switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: *params = (void *)(uintptr_t)c->va.ptr; break;
    case GL_NORMAL_ARRAY_POINTER: *params = (void *)(uintptr_t)c->na.ptr; break;
    case GL_COLOR_ARRAY_POINTER: *params = (void *)(uintptr_t)c->ca.ptr; break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: *params = (void *)(uintptr_t)c->ta.ptr; break;
    case GL_EDGE_FLAG_ARRAY_POINTER: *params = (void *)(uintptr_t)c->ea.ptr; break;
    case GL_INDEX_ARRAY_POINTER: *params = (void *)(uintptr_t)c->ia.ptr; break;
    case GL_FEEDBACK_BUFFER_POINTER: *params = (void *)c->fb_buf; break;
    case GL_SELECTION_BUFFER_POINTER: *params = (void *)c->sel_buf; break;
    default:
        fpgl_error(GL_INVALID_ENUM, "glGetPointerv: bad pname %s", fpgl_enum_str(pname));
    }
}
