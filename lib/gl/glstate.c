/*
 * glstate.c - GL state commands: capabilities, depth, clear, viewport,
 * faces, shading, hints, matrices, lights and materials.  Each maps to the
 * fp_* call of the same meaning; the layer keeps a shadow of what it set
 * for glGet*.  Argument errors are left to the core (same GL codes) unless
 * the core lacks the state.
 */
#include "glcontext.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const float ident[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };

void fpgl_init_state(fpgl_ctx *c)
{
    static const float black[4] = { 0, 0, 0, 1 }, white[4] = { 1, 1, 1, 1 };
    int i;
    const char *s, *t;
    c->clear_depth = 1.0;
    c->depth_range[1] = 1.0;
    c->depth_func = GL_LESS;
    c->line_width = c->point_size = 1.0f;
    c->edge_flag = GL_TRUE;
    c->logic_op = GL_COPY;
    c->blend[0] = GL_ONE;
    c->blend[1] = GL_ZERO;
    c->alpha_func = GL_ALWAYS;
    c->stencil_func = GL_ALWAYS;
    c->stencil_op[0] = c->stencil_op[1] = c->stencil_op[2] = GL_KEEP;
    c->stencil_vmask = c->stencil_wmask = 0xffu;   /* Mesa's: the 8 bits */
    c->color_mask[0] = c->color_mask[1] = c->color_mask[2] = c->color_mask[3] = GL_TRUE;
    c->draw_buffer = c->read_buffer = GL_FRONT;
    c->depth_mask = GL_TRUE;
    c->cull_face = GL_BACK;
    c->front_face = GL_CCW;
    c->shade_model = GL_SMOOTH;
    c->poly_mode[0] = c->poly_mode[1] = GL_FILL;
    c->matrix_mode = GL_MODELVIEW;
    c->mv_depth = c->proj_depth = 1;
    c->cm_face = GL_FRONT_AND_BACK;
    c->cm_mode = GL_AMBIENT_AND_DIFFUSE;
    for (i = 0; i < 8; i++) {
        fpgl_light_shadow *l = &c->light[i];
        memcpy(l->ambient, black, sizeof black);
        memcpy(l->diffuse, i ? black : white, sizeof white);
        memcpy(l->specular, i ? black : white, sizeof white);
        l->position[2] = 1.0f;
        l->spot_dir[2] = -1.0f;
        l->spot_cutoff = 180.0f;
        l->k[0] = 1.0f;
    }
    for (i = 0; i < 2; i++) {
        static const float a[4] = { 0.2f, 0.2f, 0.2f, 1 }, d[4] = { 0.8f, 0.8f, 0.8f, 1 };
        memcpy(c->mat[i][0], a, sizeof a);
        memcpy(c->mat[i][1], d, sizeof d);
        memcpy(c->mat[i][2], black, sizeof black);
        memcpy(c->mat[i][3], black, sizeof black);
    }
    c->lm_ambient[0] = c->lm_ambient[1] = c->lm_ambient[2] = 0.2f;
    c->lm_ambient[3] = 1.0f;
    c->cur_color[0] = c->cur_color[1] = c->cur_color[2] = c->cur_color[3] = 1.0f;
    c->cur_normal[2] = 1.0f;
    c->cur_tex[3] = 1.0f;
    c->cur_index = 1.0f;
    memset(c->stipple, 0xff, sizeof c->stipple);
    c->stipple_factor = 1;
    c->stipple_pattern = 0xffff;
    c->index_mask = 0xffffffffu;
    c->ia.type = GL_FLOAT;
    c->pack_alignment = c->unpack_alignment = 4;
    c->zoom[0] = c->zoom[1] = 1.0f;
    for (i = 0; i < 5; i++) c->px_scale[i] = 1.0f;
    for (i = 0; i < 10; i++) c->pmap_size[i] = 1;   /* one entry, 0 */
    c->raster_valid = GL_TRUE;
    c->raster_pos[3] = 1.0f;
    c->raster_color[0] = c->raster_color[1] = c->raster_color[2] = c->raster_color[3] = 1.0f;
    c->raster_tex[3] = 1.0f;
    c->hint_phong = GL_DONT_CARE;
    for (i = 0; i < 5; i++) c->hint[i] = GL_DONT_CARE;
    /* FASTPHONG_SHADING upgrades GL_SMOOTH in programs that never asked */
    c->smooth_as = FP_SMOOTH;
    s = getenv("FASTPHONG_SHADING");
    if (s && strcmp(s, "phong") == 0) c->smooth_as = FP_PHONG;
    else if (s && strcmp(s, "fastphong") == 0) c->smooth_as = FP_FASTPHONG;
    else if (s && s[0] && strcmp(s, "gouraud") != 0)
        fpgl_note_once("FASTPHONG_SHADING", "FASTPHONG_SHADING=%s unknown (gouraud|phong|fastphong): Gouraud", s);
    t = getenv("FASTPHONG_TOLERANCE");
    if (t && t[0]) {
        char *end;
        double v = strtod(t, &end);
        if (*end || !(v >= 0.0) || !isfinite(v))
            fpgl_note_once("FASTPHONG_TOLERANCE", "FASTPHONG_TOLERANCE=%s is not a number >= 0: ignored", t);
        else c->tolerance = (float)v;
    }
    (void)ident;
}

/* GL_SMOOTH (or GL_PHONG_WIN with its hint) to the core's shade model. */
void fpgl_apply_shading(fpgl_ctx *c)
{
    fp_enum m;
    if (!c->fp) return;
    if (c->shade_model == GL_FLAT) m = FP_FLAT;
    else if (c->shade_model == GL_PHONG_WIN)
        m = c->hint_phong == GL_FASTEST ? FP_FASTPHONG : FP_PHONG;
    else m = c->smooth_as;
    fp_shade_model(c->fp, m);
}

/* ---- capabilities ------------------------------------------------------- */

/* Capabilities of GL 1.0-1.3 the layer accepts (glIsEnabled reports them)
 * without applying them; enabling one notes it once. */
static int accepted_cap(GLenum cap)
{
    switch (cap) {
    case GL_AUTO_NORMAL:
    case GL_DITHER: case GL_INDEX_LOGIC_OP:
    case GL_LINE_SMOOTH: case GL_POINT_SMOOTH:
    case GL_POLYGON_SMOOTH:
    case GL_TEXTURE_1D: case GL_TEXTURE_2D: case GL_TEXTURE_3D:
    case GL_TEXTURE_CUBE_MAP: case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T:
    case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q: case GL_MULTISAMPLE:
    case GL_SAMPLE_ALPHA_TO_COVERAGE: case GL_SAMPLE_ALPHA_TO_ONE: case GL_SAMPLE_COVERAGE:
    case GL_MAP1_COLOR_4: case GL_MAP1_INDEX: case GL_MAP1_NORMAL:
    case GL_MAP1_TEXTURE_COORD_1: case GL_MAP1_TEXTURE_COORD_2: case GL_MAP1_TEXTURE_COORD_3:
    case GL_MAP1_TEXTURE_COORD_4: case GL_MAP1_VERTEX_3: case GL_MAP1_VERTEX_4:
    case GL_MAP2_COLOR_4: case GL_MAP2_INDEX: case GL_MAP2_NORMAL:
    case GL_MAP2_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_3:
    case GL_MAP2_TEXTURE_COORD_4: case GL_MAP2_VERTEX_3: case GL_MAP2_VERTEX_4:
    case GL_RESCALE_NORMAL:
        return 1;
    default:
        return 0;
    }
}

/* Evaluator maps and GL_AUTO_NORMAL: kept here, applied by gleval.c. */
static int evaluator_cap(GLenum cap)
{
    return cap == GL_AUTO_NORMAL || (cap >= GL_MAP1_COLOR_4 && cap <= GL_MAP1_VERTEX_4) ||
           (cap >= GL_MAP2_COLOR_4 && cap <= GL_MAP2_VERTEX_4);
}

static int core_cap(GLenum cap)
{
    return cap == GL_CULL_FACE || cap == GL_LIGHTING || cap == GL_DEPTH_TEST ||
           cap == GL_NORMALIZE || cap == GL_COLOR_MATERIAL || cap == GL_SCISSOR_TEST ||
           cap == GL_BLEND || cap == GL_ALPHA_TEST || cap == GL_POLYGON_OFFSET_FILL ||
           cap == GL_POLYGON_OFFSET_LINE || cap == GL_POLYGON_OFFSET_POINT ||
           cap == GL_FOG || cap == GL_STENCIL_TEST || cap == GL_COLOR_LOGIC_OP ||
           cap == GL_POLYGON_STIPPLE || cap == GL_LINE_STIPPLE ||
           (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + 8) ||
           (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + FP_MAX_CLIP_PLANES);
}

static int extra_index(const fpgl_ctx *c, GLenum cap)
{
    int i;
    for (i = 0; i < c->n_extra; i++)
        if (c->cap_extra[i] == cap) return i;
    return -1;
}

static int extra_enabled(const fpgl_ctx *c, GLenum cap)
{
    if (cap == GL_DITHER || cap == GL_MULTISAMPLE)   /* on by default */
        return extra_index(c, cap) < 0;
    return extra_index(c, cap) >= 0;
}

static void set_extra(fpgl_ctx *c, GLenum cap, int on)
{
    int i = extra_index(c, cap), want = on;
    if (cap == GL_DITHER || cap == GL_MULTISAMPLE) want = !on;   /* list holds non-defaults */
    if (want && i < 0 && c->n_extra < 32) c->cap_extra[c->n_extra++] = cap;
    if (!want && i >= 0) c->cap_extra[i] = c->cap_extra[--c->n_extra];
}

static void normalize_state(fpgl_ctx *c)
{
    /* GL_RESCALE_NORMAL is applied as GL_NORMALIZE: equal for unit
     * normals under uniform scales, which is what RESCALE is for */
    if (extra_enabled(c, GL_RESCALE_NORMAL) || (c->enables_bits & 1u))
        fp_enable(c->fp, FP_NORMALIZE);
    else
        fp_disable(c->fp, FP_NORMALIZE);
}

void fpgl_mat_shadow(fpgl_ctx *c, GLenum face, GLenum pname, const float *p);

/* GL: enabling colour material, or changing its face or mode while it is
 * enabled, sets the tracked material to the current colour at once. */
static void track_now(fpgl_ctx *c)
{
    fp_materialfv(c->fp, c->cm_face, c->cm_mode, c->cur_color);
    fpgl_mat_shadow(c, c->cm_face, c->cm_mode, c->cur_color);
}

static void enable(GLenum cap, int on, const char *who)
{
    FPGL_FP(fp);
    if (cap == GL_NORMALIZE) {
        c->enables_bits = on ? (c->enables_bits | 1u) : (c->enables_bits & ~1u);
        normalize_state(c);
        return;
    }
    if (cap == GL_DEPTH_TEST && c->depth_bits == 0) {
        /* no depth buffer: the test is kept for glIsEnabled and passes
         * every fragment (GL 1.1 sec. 4.1.5), the core's stays off */
        c->enables_bits = on ? (c->enables_bits | 4u) : (c->enables_bits & ~4u);
        fp_disable(fp, FP_DEPTH_TEST);
        return;
    }
    if (core_cap(cap)) {
        if (on) fp_enable(fp, cap); else fp_disable(fp, cap);
        if (cap == GL_COLOR_MATERIAL) {   /* glColor needs it inside glBegin */
            c->enables_bits = on ? (c->enables_bits | 2u) : (c->enables_bits & ~2u);
            if (on) track_now(c);
        }
        return;
    }
    if (accepted_cap(cap)) {
        set_extra(c, cap, on);
        if (cap == GL_RESCALE_NORMAL) normalize_state(c);
        else if (on && cap != GL_DITHER && cap != GL_MULTISAMPLE && !evaluator_cap(cap))
            fpgl_note_once(fpgl_enum_str(cap), "%s(%s): accepted, not applied", who, fpgl_enum_str(cap));
        return;
    }
    fpgl_error(GL_INVALID_ENUM, "%s: bad capability %s", who, fpgl_enum_str(cap));
}

void fpgl_glEnable(GLenum cap) { enable(cap, 1, "glEnable"); }
void fpgl_glDisable(GLenum cap) { enable(cap, 0, "glDisable"); }

GLboolean fpgl_glIsEnabled(GLenum cap)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || !c->fp) return GL_FALSE;
    if (cap == GL_NORMALIZE) return (c->enables_bits & 1u) ? GL_TRUE : GL_FALSE;
    if (cap == GL_DEPTH_TEST && c->depth_bits == 0) return (c->enables_bits & 4u) ? GL_TRUE : GL_FALSE;
    if (core_cap(cap)) return fp_is_enabled(c->fp, cap) ? GL_TRUE : GL_FALSE;
    if (accepted_cap(cap)) return extra_enabled(c, cap) ? GL_TRUE : GL_FALSE;
    if (cap == GL_VERTEX_ARRAY) return (GLboolean)c->va.enabled;
    if (cap == GL_NORMAL_ARRAY) return (GLboolean)c->na.enabled;
    if (cap == GL_COLOR_ARRAY) return (GLboolean)c->ca.enabled;
    if (cap == GL_TEXTURE_COORD_ARRAY) return (GLboolean)c->ta.enabled;
    if (cap == GL_EDGE_FLAG_ARRAY) return (GLboolean)c->ea.enabled;
    if (cap == GL_INDEX_ARRAY) return (GLboolean)c->ia.enabled;
    fpgl_error(GL_INVALID_ENUM, "glIsEnabled: bad capability %s", fpgl_enum_str(cap));
    return GL_FALSE;
}

int fpgl_cap_enabled(fpgl_ctx *c, GLenum cap)   /* for glGet */
{
    if (cap == GL_NORMALIZE) return (c->enables_bits & 1u) != 0;
    if (cap == GL_DEPTH_TEST && c->depth_bits == 0) return (c->enables_bits & 4u) != 0;
    if (core_cap(cap)) return fp_is_enabled(c->fp, cap);
    return extra_enabled(c, cap);
}

/* ---- frame ---------------------------------------------------------------- */

void fpgl_glViewport(GLint x, GLint y, GLsizei w, GLsizei h)
{
    FPGL_FP(fp);
    fp_viewport(fp, x, y, w, h);
    if (w >= 0 && h >= 0) {
        c->viewport[0] = x; c->viewport[1] = y;
        c->viewport[2] = w > 16384 ? 16384 : w;
        c->viewport[3] = h > 16384 ? 16384 : h;
    }
}

void fpgl_glScissor(GLint x, GLint y, GLsizei w, GLsizei h)
{
    FPGL_FP(fp);
    fp_scissor(fp, x, y, w, h);
    if (w >= 0 && h >= 0) {
        c->scissor[0] = x; c->scissor[1] = y; c->scissor[2] = w; c->scissor[3] = h;
    }
}

void fpgl_glBlendFunc(GLenum s, GLenum d)
{
    FPGL_FP(fp);
    fpgl_take(fp);
    fp_blend_func(fp, s, d);
    if (fpgl_take(fp)) return;
    c->blend[0] = s; c->blend[1] = d;
}

/* The core's logic op (fp_logic_op: the GL values, its errors). */
void fpgl_glLogicOp(GLenum op)
{
    FPGL_FP(fp);
    fpgl_take(fp);
    fp_logic_op(fp, op);
    if (fpgl_take(fp)) return;
    c->logic_op = op;
}

void fpgl_glAlphaFunc(GLenum func, GLclampf ref)
{
    FPGL_FP(fp);
    fpgl_take(fp);
    fp_alpha_func(fp, func, ref);
    if (fpgl_take(fp)) return;
    c->alpha_func = func;
    c->alpha_ref = ref > 1.0f ? 1.0f : (ref > 0.0f ? ref : 0.0f);
}

/* units count steps of the depth buffer the context asked for (GL's r):
 * 2^(32 - depth bits) steps of the core's 32-bit buffer each. */
void fpgl_glPolygonOffset(GLfloat factor, GLfloat units)
{
    int bits;
    FPGL_FP(fp);
    bits = c->depth_bits ? c->depth_bits : 24;
    fp_polygon_offset(fp, factor, units * (float)ldexp(1.0, 32 - bits));
    c->offset[0] = factor;
    c->offset[1] = units;
}

void fpgl_glPolygonMode(GLenum face, GLenum mode)
{
    FPGL_FP(fp);
    fpgl_take(fp);
    fp_polygon_mode(fp, face, mode);
    if (fpgl_take(fp)) return;
    if (face != GL_BACK) c->poly_mode[0] = mode;
    if (face != GL_FRONT) c->poly_mode[1] = mode;
}

/* The core's colour mask: the program's, closed while glDrawBuffer is
 * GL_NONE. */
static void apply_color_mask(fpgl_ctx *c)
{
    const int on = c->draw_buffer != GL_NONE;
    fp_color_mask(c->fp, on && c->color_mask[0], on && c->color_mask[1],
                  on && c->color_mask[2], on && c->color_mask[3]);
}

void fpgl_glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a)
{
    FPGL_FP(fp);
    (void)fp;
    c->color_mask[0] = r != 0; c->color_mask[1] = g != 0;
    c->color_mask[2] = b != 0; c->color_mask[3] = a != 0;
    apply_color_mask(c);
}

/* The colour buffers glDrawBuffer and glReadBuffer may name.  An OSMesa
 * context has one, single-buffered (GL_DOUBLEBUFFER and GL_STEREO false),
 * and, as in Mesa, it answers to each name of a front or back left
 * buffer: GL_FRONT, GL_BACK, GL_LEFT, GL_FRONT_LEFT, GL_BACK_LEFT and
 * GL_FRONT_AND_BACK; GL_NONE names none.  Right and auxiliary buffers (and
 * a framebuffer object's attachments) do not exist: GL_INVALID_OPERATION;
 * any other value: GL_INVALID_ENUM (GL 1.1 sec. 4.2.1, 4.3.2). */
static int buffer_name(GLenum mode, const char *who)
{
    switch (mode) {
    case GL_NONE: case GL_FRONT: case GL_BACK: case GL_LEFT: case GL_FRONT_LEFT:
    case GL_BACK_LEFT: case GL_FRONT_AND_BACK:
        return 1;
    case GL_RIGHT: case GL_FRONT_RIGHT: case GL_BACK_RIGHT:
    case GL_AUX0: case GL_AUX1: case GL_AUX2: case GL_AUX3:
        fpgl_error(GL_INVALID_OPERATION, "%s: %s does not exist (one left buffer)", who,
                   fpgl_enum_str(mode));
        return 0;
    default:
        if (mode >= 0x8CE0 && mode <= 0x8CEF) {   /* GL_COLOR_ATTACHMENT0..15 */
            fpgl_error(GL_INVALID_OPERATION, "%s: %s without a framebuffer object", who,
                       fpgl_enum_str(mode));
            return 0;
        }
        fpgl_error(GL_INVALID_ENUM, "%s: bad buffer %s", who, fpgl_enum_str(mode));
        return 0;
    }
}

void fpgl_glDrawBuffer(GLenum mode)
{
    FPGL_FP(fp);
    (void)fp;
    if (!buffer_name(mode, "glDrawBuffer")) return;
    c->draw_buffer = mode;
    apply_color_mask(c);
}

void fpgl_glReadBuffer(GLenum mode)
{
    FPGL_FP(fp);
    (void)fp;
    if (!buffer_name(mode, "glReadBuffer")) return;
    c->read_buffer = mode;
}

static double clamp01(double v) { return v > 1.0 ? 1.0 : (v > 0.0 ? v : 0.0); }

void fpgl_glDepthRange(GLdouble n, GLdouble f)
{
    FPGL_FP(fp);
    fp_depth_range(fp, n, f);
    c->depth_range[0] = clamp01(n);
    c->depth_range[1] = clamp01(f);
}

void fpgl_glClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a)
{
    FPGL_FP(fp);
    c->clear_color[0] = (float)clamp01(r); c->clear_color[1] = (float)clamp01(g);
    c->clear_color[2] = (float)clamp01(b); c->clear_color[3] = (float)clamp01(a);
    fp_clear_color(fp, c->clear_color[0], c->clear_color[1], c->clear_color[2], c->clear_color[3]);
}

void fpgl_glClearDepth(GLdouble d)
{
    FPGL_FP(fp);
    c->clear_depth = clamp01(d);
    fp_clear_depth(fp, c->clear_depth);
}

void fpgl_glClear(GLbitfield mask)
{
    FPGL_FP(fp);
    if (mask & ~(GLbitfield)(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT |
                             GL_ACCUM_BUFFER_BIT)) {
        fpgl_error(GL_INVALID_VALUE, "glClear: bad mask 0x%x", mask);
        return;
    }
    if (c->depth_bits == 0) mask &= ~(GLbitfield)GL_DEPTH_BUFFER_BIT;
    if (c->render_mode == GL_SELECT || c->render_mode == GL_FEEDBACK) return;   /* as Mesa */
    fp_clear(fp, mask & (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT));
    if (mask & GL_ACCUM_BUFFER_BIT) fpgl_accum_clear(c);
}

void fpgl_glClearStencil(GLint s)
{
    FPGL_FP(fp);
    fp_clear_stencil(fp, s);
    c->clear_stencil = s;
}

/* Stencil (core: fragment.c); the core checks the enums. */
void fpgl_glStencilFunc(GLenum func, GLint ref, GLuint mask)
{
    FPGL_FP(fp);
    fpgl_take(fp);
    fp_stencil_func(fp, func, ref, mask);
    if (fpgl_take(fp)) return;
    c->stencil_func = func;
    c->stencil_ref = ref;
    c->stencil_vmask = mask;
}

void fpgl_glStencilOp(GLenum fail, GLenum zfail, GLenum zpass)
{
    FPGL_FP(fp);
    fpgl_take(fp);
    fp_stencil_op(fp, fail, zfail, zpass);
    if (fpgl_take(fp)) return;
    c->stencil_op[0] = fail;
    c->stencil_op[1] = zfail;
    c->stencil_op[2] = zpass;
}

void fpgl_glStencilMask(GLuint mask)
{
    FPGL_FP(fp);
    fp_stencil_mask(fp, mask);
    c->stencil_wmask = mask;
}

void fpgl_glDepthFunc(GLenum func)
{
    FPGL_FP(fp);
    fp_depth_func(fp, func);
    if (func >= GL_NEVER && func <= GL_ALWAYS) c->depth_func = func;
}

void fpgl_glDepthMask(GLboolean flag)
{
    FPGL_FP(fp);
    fp_depth_mask(fp, flag);
    c->depth_mask = flag ? GL_TRUE : GL_FALSE;
}

void fpgl_glCullFace(GLenum mode)
{
    FPGL_FP(fp);
    fp_cull_face(fp, mode);
    if (mode == GL_FRONT || mode == GL_BACK || mode == GL_FRONT_AND_BACK) c->cull_face = mode;
}

void fpgl_glFrontFace(GLenum mode)
{
    FPGL_FP(fp);
    fp_front_face(fp, mode);
    if (mode == GL_CW || mode == GL_CCW) c->front_face = mode;
}

void fpgl_glShadeModel(GLenum mode)
{
    FPGL_FP(fp);
    if (mode != GL_FLAT && mode != GL_SMOOTH && mode != GL_PHONG_WIN) {
        fpgl_error(GL_INVALID_ENUM, "glShadeModel: bad mode %s", fpgl_enum_str(mode));
        return;
    }
    (void)fp;
    c->shade_model = mode;
    fpgl_apply_shading(c);
}

void fpgl_glHint(GLenum target, GLenum mode)
{
    int k;
    FPGL_FP(fp);
    (void)fp;
    if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) {
        fpgl_error(GL_INVALID_ENUM, "glHint: bad mode %s", fpgl_enum_str(mode));
        return;
    }
    switch (target) {
    case GL_PHONG_HINT_WIN: c->hint_phong = mode; fpgl_apply_shading(c); return;
    case GL_PERSPECTIVE_CORRECTION_HINT: k = 0; break;
    case GL_POINT_SMOOTH_HINT: k = 1; break;
    case GL_LINE_SMOOTH_HINT: k = 2; break;
    case GL_POLYGON_SMOOTH_HINT: k = 3; break;
    case GL_FOG_HINT: k = 4; break;
    case GL_TEXTURE_COMPRESSION_HINT: return;
    default:
        fpgl_error(GL_INVALID_ENUM, "glHint: bad target %s", fpgl_enum_str(target));
        return;
    }
    c->hint[k] = mode;
}

/* ---- matrices ------------------------------------------------------------ */
/* GL_TEXTURE is accepted as a matrix mode (texturing is out of scope): its
 * operations only keep the stack depth. */
static int tex_mode(fpgl_ctx *c) { return c->matrix_mode == GL_TEXTURE; }
static int tex_depth = 1;

void fpgl_glMatrixMode(GLenum mode)
{
    FPGL_FP(fp);
    if (mode == GL_TEXTURE) { c->matrix_mode = mode; return; }
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION) {
        fpgl_error(GL_INVALID_ENUM, "glMatrixMode: bad mode %s", fpgl_enum_str(mode));
        return;
    }
    fp_matrix_mode(fp, mode);
    c->matrix_mode = mode;
}

void fpgl_glPushMatrix(void)
{
    int *d, max;
    FPGL_FP(fp);
    if (tex_mode(c)) { d = &tex_depth; max = 10; }
    else if (c->matrix_mode == GL_MODELVIEW) { d = &c->mv_depth; max = FP_MAX_MODELVIEW_DEPTH; }
    else { d = &c->proj_depth; max = FP_MAX_PROJECTION_DEPTH; }
    if (*d >= max) { fpgl_error(GL_STACK_OVERFLOW, "glPushMatrix: stack full"); return; }
    if (!tex_mode(c)) fp_push_matrix(fp);
    (*d)++;
}

void fpgl_glPopMatrix(void)
{
    int *d;
    FPGL_FP(fp);
    if (tex_mode(c)) d = &tex_depth;
    else d = c->matrix_mode == GL_MODELVIEW ? &c->mv_depth : &c->proj_depth;
    if (*d <= 1) { fpgl_error(GL_STACK_UNDERFLOW, "glPopMatrix: stack empty"); return; }
    if (!tex_mode(c)) fp_pop_matrix(fp);
    (*d)--;
}

#define MATRIX_OP(call)                                                      \
    FPGL_FP(fp);                                                             \
    if (tex_mode(c)) return;                                                 \
    call

void fpgl_glLoadIdentity(void) { MATRIX_OP(fp_load_identity(fp)); }

static int copy_matrix(const void *src, int dbl, float m[16])
{
    int i;
    if (!src) { fpgl_error(GL_INVALID_VALUE, "matrix: NULL pointer"); return 0; }
    for (i = 0; i < 16; i++) m[i] = dbl ? (float)((const double *)src)[i] : ((const float *)src)[i];
    return 1;
}

void fpgl_glLoadMatrixf(const GLfloat *m) { float f[16]; MATRIX_OP(if (copy_matrix(m, 0, f)) fp_load_matrixf(fp, f)); }
void fpgl_glLoadMatrixd(const GLdouble *m) { float f[16]; MATRIX_OP(if (copy_matrix(m, 1, f)) fp_load_matrixf(fp, f)); }
void fpgl_glMultMatrixf(const GLfloat *m) { float f[16]; MATRIX_OP(if (copy_matrix(m, 0, f)) fp_mult_matrixf(fp, f)); }
void fpgl_glMultMatrixd(const GLdouble *m) { float f[16]; MATRIX_OP(if (copy_matrix(m, 1, f)) fp_mult_matrixf(fp, f)); }

static void transpose(const float *in, float *out)
{
    int r, k;
    for (r = 0; r < 4; r++) for (k = 0; k < 4; k++) out[r * 4 + k] = in[k * 4 + r];
}

void fpgl_glLoadTransposeMatrixf(const GLfloat *m) { float f[16], t[16]; MATRIX_OP(if (copy_matrix(m, 0, f)) { transpose(f, t); fp_load_matrixf(fp, t); }); }
void fpgl_glLoadTransposeMatrixd(const GLdouble *m) { float f[16], t[16]; MATRIX_OP(if (copy_matrix(m, 1, f)) { transpose(f, t); fp_load_matrixf(fp, t); }); }
void fpgl_glMultTransposeMatrixf(const GLfloat *m) { float f[16], t[16]; MATRIX_OP(if (copy_matrix(m, 0, f)) { transpose(f, t); fp_mult_matrixf(fp, t); }); }
void fpgl_glMultTransposeMatrixd(const GLdouble *m) { float f[16], t[16]; MATRIX_OP(if (copy_matrix(m, 1, f)) { transpose(f, t); fp_mult_matrixf(fp, t); }); }

void fpgl_glTranslatef(GLfloat x, GLfloat y, GLfloat z) { MATRIX_OP(fp_translatef(fp, x, y, z)); }
void fpgl_glTranslated(GLdouble x, GLdouble y, GLdouble z) { MATRIX_OP(fp_translatef(fp, (float)x, (float)y, (float)z)); }
void fpgl_glScalef(GLfloat x, GLfloat y, GLfloat z) { MATRIX_OP(fp_scalef(fp, x, y, z)); }
void fpgl_glScaled(GLdouble x, GLdouble y, GLdouble z) { MATRIX_OP(fp_scalef(fp, (float)x, (float)y, (float)z)); }
void fpgl_glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) { MATRIX_OP(fp_rotatef(fp, a, x, y, z)); }
void fpgl_glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) { MATRIX_OP(fp_rotatef(fp, (float)a, (float)x, (float)y, (float)z)); }

void fpgl_glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    MATRIX_OP(fp_frustum(fp, l, r, b, t, n, f));
}

void fpgl_glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    MATRIX_OP(fp_ortho(fp, l, r, b, t, n, f));
}

/* ---- lights and materials ---------------------------------------------- */

static void eye_transform(fp_context *fp, const float *p, int n, float *out)
{
    float mv[16];
    int r;
    fp_get_matrixf(fp, FP_MODELVIEW, mv);
    for (r = 0; r < n; r++)
        out[r] = mv[r] * p[0] + mv[4 + r] * p[1] + mv[8 + r] * p[2] + (n == 4 ? mv[12 + r] * p[3] : 0.0f);
}

void fpgl_glLightfv(GLenum light, GLenum pname, const GLfloat *params)
{
    fpgl_light_shadow *l;
    FPGL_FP(fp);
    fpgl_take(fp);
    fp_lightfv(fp, light, pname, params);
    if (fpgl_take(fp)) return;
    l = &c->light[light - GL_LIGHT0];
    switch (pname) {
    case GL_AMBIENT: memcpy(l->ambient, params, 16); break;
    case GL_DIFFUSE: memcpy(l->diffuse, params, 16); break;
    case GL_SPECULAR: memcpy(l->specular, params, 16); break;
    case GL_POSITION: eye_transform(fp, params, 4, l->position); break;
    case GL_SPOT_DIRECTION: eye_transform(fp, params, 3, l->spot_dir); break;
    case GL_SPOT_EXPONENT: l->spot_exponent = params[0]; break;
    case GL_SPOT_CUTOFF: l->spot_cutoff = params[0]; break;
    case GL_CONSTANT_ATTENUATION: l->k[0] = params[0]; break;
    case GL_LINEAR_ATTENUATION: l->k[1] = params[0]; break;
    case GL_QUADRATIC_ATTENUATION: l->k[2] = params[0]; break;
    default: break;
    }
}

static int is_color_pname(GLenum p)
{
    return p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR || p == GL_EMISSION ||
           p == GL_AMBIENT_AND_DIFFUSE || p == GL_LIGHT_MODEL_AMBIENT;
}

/* GL: integer colours map linearly to [-1,1]; other values convert directly. */
static void ints_to_floats(GLenum pname, const GLint *p, float *out)
{
    size_t i, n = fpgl_pname_count(pname);
    for (i = 0; i < n; i++)
        out[i] = is_color_pname(pname) ? (float)((2.0 * p[i] + 1.0) / 4294967295.0) : (float)p[i];
}

void fpgl_glLightf(GLenum light, GLenum pname, GLfloat v)
{
    if (fpgl_pname_count(pname) > 1) { fpgl_error(GL_INVALID_ENUM, "glLightf: vector parameter"); return; }
    fpgl_glLightfv(light, pname, &v);
}

void fpgl_glLighti(GLenum light, GLenum pname, GLint v)
{
    fpgl_glLightf(light, pname, (float)v);
}

void fpgl_glLightiv(GLenum light, GLenum pname, const GLint *p)
{
    float f[4];
    if (!p) { fpgl_error(GL_INVALID_VALUE, "glLightiv: NULL"); return; }
    ints_to_floats(pname, p, f);
    fpgl_glLightfv(light, pname, f);
}

void fpgl_glLightModelfv(GLenum pname, const GLfloat *p)
{
    FPGL_FP(fp);
    fp_light_modelfv(fp, pname, p);
    if (!p) return;
    switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: memcpy(c->lm_ambient, p, 16); break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: c->lm_local = p[0] != 0.0f; break;
    case GL_LIGHT_MODEL_TWO_SIDE: c->lm_two_side = p[0] != 0.0f; break;
    default: break;
    }
}

void fpgl_glLightModelf(GLenum pname, GLfloat v)
{
    if (pname == GL_LIGHT_MODEL_AMBIENT) { fpgl_error(GL_INVALID_ENUM, "glLightModelf: vector parameter"); return; }
    fpgl_glLightModelfv(pname, &v);
}

void fpgl_glLightModeli(GLenum pname, GLint v) { fpgl_glLightModelf(pname, (float)v); }

void fpgl_glLightModeliv(GLenum pname, const GLint *p)
{
    float f[4];
    if (!p) { fpgl_error(GL_INVALID_VALUE, "glLightModeliv: NULL"); return; }
    ints_to_floats(pname, p, f);
    fpgl_glLightModelfv(pname, f);
}

static int mat_index(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: return 0;
    case GL_DIFFUSE: return 1;
    case GL_SPECULAR: return 2;
    case GL_EMISSION: return 3;
    case GL_SHININESS: return 4;
    default: return -1;
    }
}

void fpgl_mat_shadow(fpgl_ctx *c, GLenum face, GLenum pname, const float *p)
{
    int f;
    for (f = 0; f < 2; f++) {
        if (face == (f ? GL_FRONT : GL_BACK)) continue;
        if (pname == GL_AMBIENT_AND_DIFFUSE) {
            memcpy(c->mat[f][0], p, 16);
            memcpy(c->mat[f][1], p, 16);
        } else if (pname == GL_SHININESS) {
            c->mat[f][4][0] = p[0];
        } else if (mat_index(pname) >= 0) {
            memcpy(c->mat[f][mat_index(pname)], p, 16);
        }
    }
}

void fpgl_glMaterialfv(GLenum face, GLenum pname, const GLfloat *p)
{
    FPGL_FP(fp);
    fpgl_take(fp);
    fp_materialfv(fp, face, pname, p);
    if (fpgl_take(fp)) return;
    fpgl_mat_shadow(c, face, pname, p);
}

void fpgl_glMaterialf(GLenum face, GLenum pname, GLfloat v)
{
    if (pname != GL_SHININESS) { fpgl_error(GL_INVALID_ENUM, "glMaterialf: vector parameter"); return; }
    fpgl_glMaterialfv(face, pname, &v);
}

void fpgl_glMateriali(GLenum face, GLenum pname, GLint v) { fpgl_glMaterialf(face, pname, (float)v); }

void fpgl_glMaterialiv(GLenum face, GLenum pname, const GLint *p)
{
    float f[4];
    if (!p) { fpgl_error(GL_INVALID_VALUE, "glMaterialiv: NULL"); return; }
    ints_to_floats(pname, p, f);
    fpgl_glMaterialfv(face, pname, f);
}

void fpgl_glColorMaterial(GLenum face, GLenum mode)
{
    FPGL_FP(fp);
    fp_color_material(fp, face, mode);
    if ((face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK) &&
        (mode == GL_AMBIENT || mode == GL_DIFFUSE || mode == GL_SPECULAR ||
         mode == GL_EMISSION || mode == GL_AMBIENT_AND_DIFFUSE)) {
        c->cm_face = face;
        c->cm_mode = mode;
        if (c->enables_bits & 2u) track_now(c);
    }
}
