/*
 * glerror.c - GL errors of the layer, one-line notes, enum names.
 *
 * GL keeps one error flag: the first error sticks until glGetError reads
 * it.  The layer records its own errors here; the core records those of
 * fp_* calls (with a message); glGetError returns the layer's first, then
 * the core's.  FASTPHONG_DEBUG=1 prints every recorded error's message.
 */
#include "glcontext.h"
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

fpgl_ctx *fpgl_cur;

static int env_flag(const char *name)
{
    const char *v = getenv(name);
    return v && v[0] && strcmp(v, "0") != 0;
}

void fpgl_error(GLenum code, const char *fmt, ...)
{
    fpgl_ctx *c = fpgl_cur;
    if (env_flag("FASTPHONG_DEBUG")) {
        va_list ap;
        fprintf(stderr, "fastphong: %s: ", fpgl_enum_str(code));
        va_start(ap, fmt);
        vfprintf(stderr, fmt, ap);
        va_end(ap);
        fputc('\n', stderr);
    }
    if (c && c->error == GL_NO_ERROR) c->error = code;
}

/* Keys already noted (pointers to string literals or interned names). */
static const char *noted[256];
static int nnoted;

void fpgl_note_once(const char *key, const char *fmt, ...)
{
    va_list ap;
    int i;
    for (i = 0; i < nnoted; i++)
        if (strcmp(noted[i], key) == 0) return;
    if (nnoted < (int)(sizeof noted / sizeof noted[0])) noted[nnoted++] = key;
    if (env_flag("FASTPHONG_QUIET")) return;
    fputs("fastphong: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

GLenum fpgl_take(fp_context *fp)
{
    GLenum e;
    char msg[200];
    if (!fp) return GL_NO_ERROR;
    snprintf(msg, sizeof msg, "%s", fp_get_error_message(fp));
    e = fp_get_error(fp);
    if (e != GL_NO_ERROR) fpgl_error(e, "%s", msg);
    return e;
}

void fpgl_unimplemented(const char *name)
{
    fpgl_note_once(name, "%s is not implemented (GL_INVALID_OPERATION)", name);
    if (fpgl_cur && fpgl_cur->error == GL_NO_ERROR) fpgl_cur->error = GL_INVALID_OPERATION;
}

const char *fpgl_enum_str(GLenum e)
{
    static char buf[4][16];
    static int k;
    const fpgl_enum_name *n;
    switch (e) {   /* values the table leaves out as ambiguous */
    case 0: return "GL_NONE/GL_NO_ERROR";
    case 1: return "GL_ONE";
    default: break;
    }
    for (n = fpgl_enum_names; n->name; n++)
        if (n->value == e) return n->name;
    k = (k + 1) & 3;
    snprintf(buf[k], sizeof buf[k], "0x%04x", e);
    return buf[k];
}

size_t fpgl_pname_count(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION:
    case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE: case GL_LIGHT_MODEL_AMBIENT:
    case GL_FOG_COLOR: case GL_TEXTURE_ENV_COLOR: case GL_TEXTURE_BORDER_COLOR:
    case GL_OBJECT_PLANE: case GL_EYE_PLANE:
        return 4;
    case GL_SPOT_DIRECTION: case GL_COLOR_INDEXES:
        return 3;
    default:
        return 1;
    }
}
