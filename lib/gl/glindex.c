/*
 * glindex.c - colour-index state in an RGBA context (GL 1.1 secs. 2.7,
 * 2.8, 4.2.2, 4.2.3): the current index (glIndex*), the index writemask
 * (glIndexMask), the clear index (glClearIndex) and the index array
 * (glIndexPointer, GL_INDEX_ARRAY).  An RGBA context keeps this state for
 * glGet*, display lists and the attribute stacks (the current index is
 * GL_CURRENT_BIT's, the mask and the clear index GL_COLOR_BUFFER_BIT's,
 * the array GL_CLIENT_VERTEX_ARRAY_BIT's), and nothing drawn depends on
 * it.  Representations are Mesa's (tests/gl/gl_index): the current index
 * is a float, the clear index an integer (the float truncated, as
 * (GLuint) of a float on x86-64: through a 64-bit integer, modulo 2^32),
 * the mask a 32-bit word, both read back as signed integers.
 */
#include "glcontext.h"
#include <math.h>

static void set_index(float v)
{
    if (fpgl_cur) fpgl_cur->cur_index = v;
}

void fpgl_glIndexd(GLdouble c) { set_index((float)c); }
void fpgl_glIndexf(GLfloat c) { set_index(c); }
void fpgl_glIndexi(GLint c) { set_index((float)c); }
void fpgl_glIndexs(GLshort c) { set_index((float)c); }
void fpgl_glIndexub(GLubyte c) { set_index((float)c); }

/* The vector forms: a NULL pointer records GL_INVALID_VALUE. */
static int null_v(const void *p, const char *who)
{
    if (p) return 0;
    fpgl_error(GL_INVALID_VALUE, "%s: NULL pointer", who);
    return 1;
}

void fpgl_glIndexdv(const GLdouble *c) { if (!null_v(c, "glIndexdv")) set_index((float)*c); }
void fpgl_glIndexfv(const GLfloat *c) { if (!null_v(c, "glIndexfv")) set_index(*c); }
void fpgl_glIndexiv(const GLint *c) { if (!null_v(c, "glIndexiv")) set_index((float)*c); }
void fpgl_glIndexsv(const GLshort *c) { if (!null_v(c, "glIndexsv")) set_index((float)*c); }
void fpgl_glIndexubv(const GLubyte *c) { if (!null_v(c, "glIndexubv")) set_index((float)*c); }

void fpgl_glIndexMask(GLuint mask)
{
    if (fpgl_cur) fpgl_cur->index_mask = mask;
}

/* A float truncated to an integer as x86-64 converts one to a 32-bit
 * unsigned (cvttss2si to 64 bits, the low 32 kept): NaN and values
 * outside the 64-bit range give 0. */
static GLint trunc_u32(float v)
{
    if (!(fabsf(v) < 9.2233715e18f)) return 0;
    return (GLint)(uint32_t)(uint64_t)(int64_t)v;
}

void fpgl_glClearIndex(GLfloat c)
{
    if (fpgl_cur) fpgl_cur->clear_index = trunc_u32(c);
}

void fpgl_glIndexPointer(GLenum type, GLsizei stride, const void *p)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c) return;
    if (type != GL_UNSIGNED_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT &&
        type != GL_DOUBLE) {
        fpgl_error(GL_INVALID_ENUM, "glIndexPointer: bad type %s", fpgl_enum_str(type));
        return;
    }
    /* GL: the array is left as it was (Mesa 22.3 records the error and
     * takes the array all the same) */
    if (stride < 0) { fpgl_error(GL_INVALID_VALUE, "glIndexPointer: negative stride %d", stride); return; }
    c->ia.size = 1;
    c->ia.type = type;
    c->ia.stride = stride;
    c->ia.ptr = p;
}
