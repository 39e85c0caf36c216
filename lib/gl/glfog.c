/*
 * glfog.c - fog (glFog*) and user clip planes (glClipPlane,
 * glGetClipPlane) on the core's fp_fogfv and fp_clip_plane.  Their
 * glGet* values are read back from the core (fpgl_fog_values); only
 * GL_FOG_INDEX, which RGBA rendering ignores, is kept here.
 */
#include "glcontext.h"
#include <string.h>

void fpgl_glFogfv(GLenum pname, const GLfloat *p)
{
    FPGL_FP(fp);
    if (!p) { fpgl_error(GL_INVALID_VALUE, "glFogfv: NULL"); return; }
    if (pname == GL_FOG_INDEX) { c->fog_index = p[0]; return; }
    fp_fogfv(fp, pname, p);   /* GL's codes for bad pnames, modes, densities */
    fpgl_take(fp);
}

void fpgl_glFogf(GLenum pname, GLfloat v)
{
    if (pname == GL_FOG_COLOR) { fpgl_error(GL_INVALID_ENUM, "glFogf: GL_FOG_COLOR is a vector"); return; }
    fpgl_glFogfv(pname, &v);
}

void fpgl_glFogi(GLenum pname, GLint v)
{
    fpgl_glFogf(pname, (float)v);
}

void fpgl_glFogiv(GLenum pname, const GLint *p)
{
    float f[4];
    int k;
    if (!p) { fpgl_error(GL_INVALID_VALUE, "glFogiv: NULL"); return; }
    if (pname == GL_FOG_COLOR)   /* GL: integer colours map linearly to [-1,1] */
        for (k = 0; k < 4; k++) f[k] = (float)((2.0 * p[k] + 1.0) / 4294967295.0);
    else
        f[0] = (float)p[0];
    fpgl_glFogfv(pname, f);
}

/* glGet* of the fog state: the count of values, 0 if p is not fog's. */
int fpgl_fog_values(fpgl_ctx *c, GLenum p, double *v)
{
    float f[4];
    int k, n;
    switch (p) {
    case GL_FOG_INDEX: v[0] = c->fog_index; return 1;
    case GL_FOG_COLOR: n = 4; break;
    case GL_FOG_MODE: case GL_FOG_DENSITY: case GL_FOG_START: case GL_FOG_END: n = 1; break;
    default: return 0;
    }
    fp_get_fogfv(c->fp, p, f);
    for (k = 0; k < n; k++) v[k] = f[k];
    return n;
}

void fpgl_glClipPlane(GLenum plane, const GLdouble *eq)
{
    FPGL_FP(fp);
    if (!eq) { fpgl_error(GL_INVALID_VALUE, "glClipPlane: NULL"); return; }
    fp_clip_plane(fp, plane, eq);   /* GL_INVALID_ENUM for a bad plane */
    fpgl_take(fp);
}

void fpgl_glGetClipPlane(GLenum plane, GLdouble *eq)
{
    FPGL_FP(fp);
    if (!eq) { fpgl_error(GL_INVALID_VALUE, "glGetClipPlane: NULL"); return; }
    fp_get_clip_plane(fp, plane, eq);
    fpgl_take(fp);
}
