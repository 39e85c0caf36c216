/*
 * glget.c - glGet{Integer,Float,Double,Boolean}v, glGetLight*,
 * glGetMaterial*, glGetError, glGetString.
 *
 * Every query fills doubles first (get_values), then converts as GL 1.1
 * sec. 6.1.2 says: to integer by rounding, colours and depth values to
 * integer by mapping [0,1] (or [-1,1]) linearly onto the integer range;
 * to boolean by != 0.
 */
#include "glcontext.h"
#include <math.h>
#include <string.h>

int fpgl_cap_enabled(fpgl_ctx *c, GLenum cap);   /* glstate.c */

enum { PLAIN = 0, COLOR = 1, INDEX = 2, SNORM = 3 };   /* integer conversion kinds */

/* Returns the count of values, 0 for an unknown pname. */
static int get_values(fpgl_ctx *c, GLenum p, double *v, int *kind)
{
    int i;
    float m[16];
    *kind = PLAIN;
    switch (p) {
    case GL_VIEWPORT: for (i = 0; i < 4; i++) v[i] = c->viewport[i]; return 4;
    case GL_SCISSOR_BOX: for (i = 0; i < 4; i++) v[i] = c->scissor[i]; return 4;
    case GL_BLEND_SRC: v[0] = c->blend[0]; return 1;
    case GL_LINE_WIDTH: v[0] = c->line_width; return 1;
    case GL_LINE_STIPPLE_PATTERN: v[0] = c->stipple_pattern; return 1;
    case GL_LINE_STIPPLE_REPEAT: v[0] = c->stipple_factor; return 1;
    /* aliased lines and points at integer widths and sizes
     * 1..FP_MAX_LINE_WIDTH (Mesa's range) */
    case GL_LINE_WIDTH_RANGE: case GL_ALIASED_LINE_WIDTH_RANGE:
        v[0] = 1; v[1] = FP_MAX_LINE_WIDTH; return 2;
    case GL_LINE_WIDTH_GRANULARITY: v[0] = 1; return 1;
    case GL_POINT_SIZE_RANGE: case GL_ALIASED_POINT_SIZE_RANGE:
        v[0] = 1; v[1] = FP_MAX_LINE_WIDTH; return 2;
    case GL_POINT_SIZE_GRANULARITY: v[0] = 1; return 1;
    case GL_POLYGON_OFFSET_FACTOR: v[0] = c->offset[0]; return 1;
    case GL_POLYGON_OFFSET_UNITS: v[0] = c->offset[1]; return 1;
    case GL_POINT_SIZE: v[0] = c->point_size; return 1;
    case GL_EDGE_FLAG: v[0] = c->edge_flag; return 1;
    case GL_BLEND_DST: v[0] = c->blend[1]; return 1;
    case GL_LOGIC_OP_MODE: v[0] = c->logic_op; return 1;
    case GL_ALPHA_TEST_FUNC: v[0] = c->alpha_func; return 1;
    case GL_ALPHA_TEST_REF: *kind = COLOR; v[0] = c->alpha_ref; return 1;
    case GL_COLOR_WRITEMASK: for (i = 0; i < 4; i++) v[i] = c->color_mask[i]; return 4;
    case GL_DRAW_BUFFER: v[0] = (double)c->draw_buffer; return 1;
    case GL_READ_BUFFER: v[0] = (double)c->read_buffer; return 1;
    case GL_DEPTH_RANGE: *kind = COLOR; v[0] = c->depth_range[0]; v[1] = c->depth_range[1]; return 2;
    case GL_COLOR_CLEAR_VALUE: *kind = COLOR; for (i = 0; i < 4; i++) v[i] = c->clear_color[i]; return 4;
    case GL_DEPTH_CLEAR_VALUE: *kind = COLOR; v[0] = c->clear_depth; return 1;
    case GL_DEPTH_FUNC: v[0] = c->depth_func; return 1;
    case GL_DEPTH_WRITEMASK: v[0] = c->depth_mask; return 1;
    case GL_CULL_FACE_MODE: v[0] = c->cull_face; return 1;
    case GL_FRONT_FACE: v[0] = c->front_face; return 1;
    case GL_SHADE_MODEL: v[0] = c->shade_model; return 1;
    case GL_MATRIX_MODE: v[0] = c->matrix_mode; return 1;
    case GL_MODELVIEW_STACK_DEPTH: v[0] = c->mv_depth; return 1;
    case GL_PROJECTION_STACK_DEPTH: v[0] = c->proj_depth; return 1;
    case GL_MAX_MODELVIEW_STACK_DEPTH: v[0] = FP_MAX_MODELVIEW_DEPTH; return 1;
    case GL_MAX_PROJECTION_STACK_DEPTH: v[0] = FP_MAX_PROJECTION_DEPTH; return 1;
    case GL_MAX_LIGHTS: v[0] = 8; return 1;
    case GL_MAX_CLIP_PLANES: v[0] = FP_MAX_CLIP_PLANES; return 1;
    case GL_POLYGON_MODE: v[0] = c->poly_mode[0]; v[1] = c->poly_mode[1]; return 2;
    case GL_ATTRIB_STACK_DEPTH: v[0] = c->attrib_depth; return 1;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: v[0] = c->client_depth; return 1;
    case GL_MAX_ATTRIB_STACK_DEPTH: case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH:
        v[0] = FPGL_MAX_ATTRIB_DEPTH; return 1;
    case GL_RENDER_MODE: case GL_NAME_STACK_DEPTH: case GL_MAX_NAME_STACK_DEPTH:
    case GL_SELECTION_BUFFER_SIZE: case GL_FEEDBACK_BUFFER_SIZE: case GL_FEEDBACK_BUFFER_TYPE:
        return fpgl_select_values(c, p, v);
    case GL_FOG_COLOR: *kind = COLOR; return fpgl_fog_values(c, p, v);
    case GL_FOG_MODE: case GL_FOG_DENSITY: case GL_FOG_START: case GL_FOG_END:
    case GL_FOG_INDEX:
        return fpgl_fog_values(c, p, v);
    case GL_MAP1_GRID_DOMAIN: case GL_MAP1_GRID_SEGMENTS: case GL_MAP2_GRID_DOMAIN:
    case GL_MAP2_GRID_SEGMENTS: case GL_MAX_EVAL_ORDER:
        return fpgl_eval_values(c, p, v);
    case GL_MAX_LIST_NESTING: v[0] = FPGL_MAX_LIST_NESTING; return 1;
    case GL_MAX_VIEWPORT_DIMS: v[0] = v[1] = 16384; return 2;
    case GL_MODELVIEW_MATRIX: case GL_PROJECTION_MATRIX:
        fp_get_matrixf(c->fp, p == GL_MODELVIEW_MATRIX ? FP_MODELVIEW : FP_PROJECTION, m);
        for (i = 0; i < 16; i++) v[i] = m[i];
        return 16;
    case GL_CURRENT_COLOR: *kind = COLOR; for (i = 0; i < 4; i++) v[i] = c->cur_color[i]; return 4;
    case GL_CURRENT_NORMAL: *kind = COLOR; for (i = 0; i < 3; i++) v[i] = c->cur_normal[i]; return 3;
    case GL_CURRENT_TEXTURE_COORDS: for (i = 0; i < 4; i++) v[i] = c->cur_tex[i]; return 4;
    case GL_CURRENT_RASTER_POSITION: for (i = 0; i < 4; i++) v[i] = c->raster_pos[i]; return 4;
    case GL_CURRENT_RASTER_POSITION_VALID: v[0] = c->raster_valid; return 1;
    case GL_CURRENT_RASTER_DISTANCE: v[0] = c->raster_dist; return 1;
    case GL_CURRENT_RASTER_COLOR: *kind = COLOR; for (i = 0; i < 4; i++) v[i] = c->raster_color[i]; return 4;
    case GL_CURRENT_RASTER_TEXTURE_COORDS: for (i = 0; i < 4; i++) v[i] = c->raster_tex[i]; return 4;
    case GL_CURRENT_RASTER_INDEX: v[0] = 1; return 1;   /* colour index mode only */
    case GL_ZOOM_X: v[0] = c->zoom[0]; return 1;
    case GL_RED_SCALE: v[0] = c->px_scale[0]; return 1;
    case GL_GREEN_SCALE: v[0] = c->px_scale[1]; return 1;
    case GL_BLUE_SCALE: v[0] = c->px_scale[2]; return 1;
    case GL_ALPHA_SCALE: v[0] = c->px_scale[3]; return 1;
    case GL_DEPTH_SCALE: v[0] = c->px_scale[4]; return 1;
    case GL_RED_BIAS: v[0] = c->px_bias[0]; return 1;
    case GL_GREEN_BIAS: v[0] = c->px_bias[1]; return 1;
    case GL_BLUE_BIAS: v[0] = c->px_bias[2]; return 1;
    case GL_ALPHA_BIAS: v[0] = c->px_bias[3]; return 1;
    case GL_DEPTH_BIAS: v[0] = c->px_bias[4]; return 1;
    case GL_MAP_COLOR: v[0] = c->map_color; return 1;
    case GL_MAP_STENCIL: v[0] = c->map_stencil; return 1;
    case GL_INDEX_SHIFT: v[0] = c->index_shift; return 1;
    case GL_INDEX_OFFSET: v[0] = c->index_offset; return 1;
    case GL_MAX_PIXEL_MAP_TABLE: v[0] = FPGL_MAX_PIXEL_MAP; return 1;
    case GL_PIXEL_MAP_I_TO_I_SIZE: case GL_PIXEL_MAP_S_TO_S_SIZE:
    case GL_PIXEL_MAP_I_TO_R_SIZE: case GL_PIXEL_MAP_I_TO_G_SIZE:
    case GL_PIXEL_MAP_I_TO_B_SIZE: case GL_PIXEL_MAP_I_TO_A_SIZE:
    case GL_PIXEL_MAP_R_TO_R_SIZE: case GL_PIXEL_MAP_G_TO_G_SIZE:
    case GL_PIXEL_MAP_B_TO_B_SIZE: case GL_PIXEL_MAP_A_TO_A_SIZE:
        v[0] = c->pmap_size[p - GL_PIXEL_MAP_I_TO_I_SIZE];
        return 1;
    case GL_ZOOM_Y: v[0] = c->zoom[1]; return 1;
    case GL_UNPACK_ROW_LENGTH: v[0] = c->unpack_row_length; return 1;
    case GL_UNPACK_SKIP_ROWS: v[0] = c->unpack_skip_rows; return 1;
    case GL_UNPACK_SKIP_PIXELS: v[0] = c->unpack_skip_pixels; return 1;
    case GL_UNPACK_LSB_FIRST: v[0] = c->unpack_lsb_first; return 1;
    case GL_UNPACK_SWAP_BYTES: v[0] = c->unpack_swap_bytes; return 1;
    case GL_PACK_ROW_LENGTH: v[0] = c->pack_row_length; return 1;
    case GL_PACK_SKIP_ROWS: v[0] = c->pack_skip_rows; return 1;
    case GL_PACK_SKIP_PIXELS: v[0] = c->pack_skip_pixels; return 1;
    case GL_PACK_LSB_FIRST: v[0] = c->pack_lsb_first; return 1;
    case GL_PACK_SWAP_BYTES: v[0] = c->pack_swap_bytes; return 1;
    case GL_LIGHT_MODEL_AMBIENT: *kind = COLOR; for (i = 0; i < 4; i++) v[i] = c->lm_ambient[i]; return 4;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: v[0] = c->lm_local; return 1;
    case GL_LIGHT_MODEL_TWO_SIDE: v[0] = c->lm_two_side; return 1;
    case GL_COLOR_MATERIAL_FACE: v[0] = c->cm_face; return 1;
    case GL_COLOR_MATERIAL_PARAMETER: v[0] = c->cm_mode; return 1;
    case GL_PACK_ALIGNMENT: v[0] = c->pack_alignment; return 1;
    case GL_UNPACK_ALIGNMENT: v[0] = c->unpack_alignment; return 1;
    /* the image's channel sizes, as Mesa reports them (16 and 32 for
     * GL_UNSIGNED_SHORT and GL_FLOAT images, whose values fastphong
     * widens from 8 bits: osmesa.c) */
    case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS:
        v[0] = c->format == 0x5 ? (p == GL_GREEN_BITS ? 6 : 5)
             : c->type == GL_FLOAT ? 32 : c->type == GL_UNSIGNED_SHORT ? 16 : 8;
        return 1;
    case GL_ALPHA_BITS:
        v[0] = (c->format == GL_RGB || c->format == 0x4 || c->format == 0x5) ? 0
             : c->type == GL_FLOAT ? 32 : c->type == GL_UNSIGNED_SHORT ? 16 : 8;
        return 1;
    case GL_DEPTH_BITS: v[0] = c->depth_bits; return 1;
    case GL_STENCIL_BITS: v[0] = c->stencil_bits; return 1;
    /* the reference clamped to the buffer's range, masks above INT_MAX
     * as INT_MAX, as Mesa 22.3 (measured: tests/gl/gl_stencil) */
    case GL_STENCIL_FUNC: v[0] = c->stencil_func; return 1;
    case GL_STENCIL_REF:
        v[0] = c->stencil_ref < 0 ? 0 : c->stencil_ref > (1 << c->stencil_bits) - 1
             ? (1 << c->stencil_bits) - 1 : c->stencil_ref;
        return 1;
    case GL_STENCIL_VALUE_MASK: v[0] = c->stencil_vmask > 0x7fffffffu ? 0x7fffffff : c->stencil_vmask; return 1;
    case GL_STENCIL_WRITEMASK: v[0] = c->stencil_wmask > 0x7fffffffu ? 0x7fffffff : c->stencil_wmask; return 1;
    case GL_STENCIL_FAIL: v[0] = c->stencil_op[0]; return 1;
    case GL_STENCIL_PASS_DEPTH_FAIL: v[0] = c->stencil_op[1]; return 1;
    case GL_STENCIL_PASS_DEPTH_PASS: v[0] = c->stencil_op[2]; return 1;
    case GL_STENCIL_CLEAR_VALUE: v[0] = c->clear_stencil; return 1;
    case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS:
    case GL_ACCUM_BLUE_BITS: case GL_ACCUM_ALPHA_BITS: v[0] = c->accum_bits; return 1;
    case GL_ACCUM_CLEAR_VALUE: *kind = SNORM; for (i = 0; i < 4; i++) v[i] = c->clear_accum[i]; return 4;
    case GL_INDEX_BITS: v[0] = 0; return 1;
    case GL_SUBPIXEL_BITS: v[0] = FP_SUBPIXEL_BITS; return 1;
    case GL_RGBA_MODE: v[0] = 1; return 1;
    case GL_INDEX_MODE: v[0] = 0; return 1;
    case GL_DOUBLEBUFFER: case GL_STEREO: v[0] = 0; return 1;
    case GL_LIST_BASE: v[0] = c->list_base; return 1;
    case GL_LIST_INDEX: v[0] = c->compiling ? c->compile_name : 0; return 1;
    case GL_LIST_MODE: v[0] = c->compiling ? (c->compile_execute ? GL_COMPILE_AND_EXECUTE : GL_COMPILE) : 0; return 1;
    case GL_PERSPECTIVE_CORRECTION_HINT: v[0] = c->hint[0]; return 1;
    case GL_POINT_SMOOTH_HINT: v[0] = c->hint[1]; return 1;
    case GL_LINE_SMOOTH_HINT: v[0] = c->hint[2]; return 1;
    case GL_POLYGON_SMOOTH_HINT: v[0] = c->hint[3]; return 1;
    case GL_FOG_HINT: v[0] = c->hint[4]; return 1;
    case GL_PHONG_HINT_WIN: v[0] = c->hint_phong; return 1;
    case GL_VERTEX_ARRAY_SIZE: v[0] = c->va.size ? c->va.size : 4; return 1;
    case GL_VERTEX_ARRAY_TYPE: v[0] = c->va.type ? c->va.type : GL_FLOAT; return 1;
    case GL_VERTEX_ARRAY_STRIDE: v[0] = c->va.stride; return 1;
    case GL_NORMAL_ARRAY_TYPE: v[0] = c->na.type ? c->na.type : GL_FLOAT; return 1;
    case GL_NORMAL_ARRAY_STRIDE: v[0] = c->na.stride; return 1;
    case GL_COLOR_ARRAY_SIZE: v[0] = c->ca.size ? c->ca.size : 4; return 1;
    case GL_COLOR_ARRAY_TYPE: v[0] = c->ca.type ? c->ca.type : GL_FLOAT; return 1;
    case GL_COLOR_ARRAY_STRIDE: v[0] = c->ca.stride; return 1;
    case GL_VERTEX_ARRAY: v[0] = c->va.enabled; return 1;
    case GL_NORMAL_ARRAY: v[0] = c->na.enabled; return 1;
    case GL_COLOR_ARRAY: v[0] = c->ca.enabled; return 1;
    case GL_TEXTURE_COORD_ARRAY: v[0] = c->ta.enabled; return 1;
    case GL_EDGE_FLAG_ARRAY: v[0] = c->ea.enabled; return 1;
    case GL_EDGE_FLAG_ARRAY_STRIDE: v[0] = c->ea.stride; return 1;
    /* colour-index state (glindex.c) */
    case GL_CURRENT_INDEX: *kind = INDEX; v[0] = c->cur_index; return 1;
    case GL_INDEX_WRITEMASK: v[0] = (GLint)c->index_mask; return 1;
    case GL_INDEX_CLEAR_VALUE: v[0] = c->clear_index; return 1;
    case GL_INDEX_ARRAY: v[0] = c->ia.enabled; return 1;
    case GL_INDEX_ARRAY_TYPE: v[0] = c->ia.type; return 1;
    case GL_INDEX_ARRAY_STRIDE: v[0] = c->ia.stride; return 1;
    default: break;
    }
    /* capabilities */
    switch (p) {
    case GL_CULL_FACE: case GL_LIGHTING: case GL_DEPTH_TEST: case GL_NORMALIZE:
    case GL_COLOR_MATERIAL: case GL_RESCALE_NORMAL: case GL_BLEND: case GL_FOG:
    case GL_ALPHA_TEST: case GL_SCISSOR_TEST: case GL_STENCIL_TEST: case GL_DITHER:
    case GL_TEXTURE_2D: case GL_TEXTURE_1D: case GL_POLYGON_OFFSET_FILL:
    case GL_POLYGON_OFFSET_LINE: case GL_POLYGON_OFFSET_POINT:
    case GL_CLIP_PLANE0: case GL_CLIP_PLANE1: case GL_CLIP_PLANE2: case GL_CLIP_PLANE3:
    case GL_CLIP_PLANE4: case GL_CLIP_PLANE5: case GL_LINE_SMOOTH: case GL_POINT_SMOOTH:
    case GL_POLYGON_SMOOTH: case GL_MULTISAMPLE: case GL_COLOR_LOGIC_OP: case GL_INDEX_LOGIC_OP:
    case GL_POLYGON_STIPPLE: case GL_LINE_STIPPLE:
        v[0] = fpgl_cap_enabled(c, p);
        return 1;
    default:
        if ((p >= GL_LIGHT0 && p < GL_LIGHT0 + 8) ||
            (p >= GL_CLIP_PLANE0 && p < GL_CLIP_PLANE0 + FP_MAX_CLIP_PLANES) ||
            p == GL_AUTO_NORMAL || (p >= GL_MAP1_COLOR_4 && p <= GL_MAP1_VERTEX_4) ||
            (p >= GL_MAP2_COLOR_4 && p <= GL_MAP2_VERTEX_4)) {
            v[0] = fpgl_cap_enabled(c, p);
            return 1;
        }
        return 0;
    }
}

static int query(GLenum p, double *v, int *kind, const char *who)
{
    fpgl_ctx *c = fpgl_cur;
    int n;
    if (!c || !c->fp) return 0;
    n = get_values(c, p, v, kind);
    if (!n) fpgl_error(GL_INVALID_ENUM, "%s: unknown pname %s", who, fpgl_enum_str(p));
    return n;
}

static GLint color_to_int(double x)
{
    /* GL: [-1,1] -> [-2^31, 2^31-1] linearly */
    double r = ((x + 1.0) * 4294967295.0 - 1.0) / 2.0 - 2147483648.0 + 0.5;
    if (x >= 1.0) return 2147483647;
    if (x <= -1.0) return (GLint)(-2147483647 - 1);
    return (GLint)floor(r + 0.5);
}

static GLint round_int(double x)
{
    if (x >= 2147483647.0) return 2147483647;
    if (x <= -2147483648.0) return (GLint)(-2147483647 - 1);
    return (GLint)floor(x + 0.5);
}

/* The current index as Mesa gives it: the float rounded half away from
 * zero to a 64-bit integer (lroundf), the low 32 bits kept; NaN and values
 * beyond the 64-bit range give 0 (x86-64's conversion, 2^63 then its low bits). */
static GLint index_int(double x)
{
    float f = (float)x;
    if (!(fabsf(f) < 9.2233715e18f)) return 0;
    return (GLint)(uint32_t)(uint64_t)(int64_t)roundf(f);
}

/* GL_ACCUM_CLEAR_VALUE as Mesa gives it: x in [-1,1] times 2^31 - 1,
 * truncated (Mesa's FLOAT_TO_INT). */
static GLint snorm_int(double x)
{
    return (GLint)(x * 2147483647.0);
}

void fpgl_glGetIntegerv(GLenum p, GLint *out)
{
    double v[16];
    int kind, n = query(p, v, &kind, "glGetIntegerv"), i;
    if (!out) return;
    for (i = 0; i < n; i++)
        out[i] = kind == COLOR ? color_to_int(v[i]) : kind == INDEX ? index_int(v[i])
               : kind == SNORM ? snorm_int(v[i]) : round_int(v[i]);
}

void fpgl_glGetFloatv(GLenum p, GLfloat *out)
{
    double v[16];
    int kind, n = query(p, v, &kind, "glGetFloatv"), i;
    if (!out) return;
    for (i = 0; i < n; i++) out[i] = (float)v[i];
}

void fpgl_glGetDoublev(GLenum p, GLdouble *out)
{
    double v[16];
    int kind, n = query(p, v, &kind, "glGetDoublev"), i;
    if (!out) return;
    for (i = 0; i < n; i++) out[i] = v[i];
}

void fpgl_glGetBooleanv(GLenum p, GLboolean *out)
{
    double v[16];
    int kind, n = query(p, v, &kind, "glGetBooleanv"), i;
    if (!out) return;
    for (i = 0; i < n; i++) out[i] = v[i] != 0.0 ? GL_TRUE : GL_FALSE;
}

static int light_values(GLenum light, GLenum p, float *v, const char *who)
{
    fpgl_ctx *c = fpgl_cur;
    const fpgl_light_shadow *l;
    if (!c || !c->fp) return 0;
    if (light < GL_LIGHT0 || light >= GL_LIGHT0 + 8) {
        fpgl_error(GL_INVALID_ENUM, "%s: bad light %s", who, fpgl_enum_str(light));
        return 0;
    }
    l = &c->light[light - GL_LIGHT0];
    switch (p) {
    case GL_AMBIENT: memcpy(v, l->ambient, 16); return 4;
    case GL_DIFFUSE: memcpy(v, l->diffuse, 16); return 4;
    case GL_SPECULAR: memcpy(v, l->specular, 16); return 4;
    case GL_POSITION: memcpy(v, l->position, 16); return 4;
    case GL_SPOT_DIRECTION: memcpy(v, l->spot_dir, 12); return 3;
    case GL_SPOT_EXPONENT: v[0] = l->spot_exponent; return 1;
    case GL_SPOT_CUTOFF: v[0] = l->spot_cutoff; return 1;
    case GL_CONSTANT_ATTENUATION: v[0] = l->k[0]; return 1;
    case GL_LINEAR_ATTENUATION: v[0] = l->k[1]; return 1;
    case GL_QUADRATIC_ATTENUATION: v[0] = l->k[2]; return 1;
    default:
        fpgl_error(GL_INVALID_ENUM, "%s: bad pname %s", who, fpgl_enum_str(p));
        return 0;
    }
}

void fpgl_glGetLightfv(GLenum light, GLenum p, GLfloat *out)
{
    float v[4];
    int n = light_values(light, p, v, "glGetLightfv"), i;
    if (out) for (i = 0; i < n; i++) out[i] = v[i];
}

void fpgl_glGetLightiv(GLenum light, GLenum p, GLint *out)
{
    float v[4];
    int n = light_values(light, p, v, "glGetLightiv"), i;
    int col = p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR;
    if (out) for (i = 0; i < n; i++) out[i] = col ? color_to_int(v[i]) : round_int(v[i]);
}

static int material_values(GLenum face, GLenum p, float *v, const char *who)
{
    fpgl_ctx *c = fpgl_cur;
    int f, k;
    if (!c || !c->fp) return 0;
    if (face != GL_FRONT && face != GL_BACK) {
        fpgl_error(GL_INVALID_ENUM, "%s: bad face %s", who, fpgl_enum_str(face));
        return 0;
    }
    f = face == GL_BACK;
    switch (p) {
    case GL_AMBIENT: k = 0; break;
    case GL_DIFFUSE: k = 1; break;
    case GL_SPECULAR: k = 2; break;
    case GL_EMISSION: k = 3; break;
    case GL_SHININESS: v[0] = c->mat[f][4][0]; return 1;
    default:
        fpgl_error(GL_INVALID_ENUM, "%s: bad pname %s", who, fpgl_enum_str(p));
        return 0;
    }
    memcpy(v, c->mat[f][k], 16);
    return 4;
}

void fpgl_glGetMaterialfv(GLenum face, GLenum p, GLfloat *out)
{
    float v[4];
    int n = material_values(face, p, v, "glGetMaterialfv"), i;
    if (out) for (i = 0; i < n; i++) out[i] = v[i];
}

void fpgl_glGetMaterialiv(GLenum face, GLenum p, GLint *out)
{
    float v[4];
    int n = material_values(face, p, v, "glGetMaterialiv"), i;
    if (out) for (i = 0; i < n; i++) out[i] = p == GL_SHININESS ? round_int(v[i]) : color_to_int(v[i]);
}

GLenum fpgl_glGetError(void)
{
    fpgl_ctx *c = fpgl_cur;
    GLenum e;
    if (!c) return GL_NO_ERROR;   /* no context: nothing can be recorded */
    fpgl_take(c->fp);
    e = c->error;
    c->error = GL_NO_ERROR;
    return e;
}

const GLubyte *fpgl_glGetString(GLenum name)
{
    fpgl_ctx *c = fpgl_cur;
    if (!c || !c->fp) return NULL;
    switch (name) {
    case GL_VENDOR: return (const GLubyte *)"fastphong";
    case GL_RENDERER: return (const GLubyte *)"fastphong (software rasterizer, fast Phong shading)";
    case GL_VERSION: return (const GLubyte *)"1.3 fastphong 0.1";
    case GL_EXTENSIONS: return (const GLubyte *)"GL_ARB_multitexture GL_WIN_phong_shading";
    default:
        fpgl_error(GL_INVALID_ENUM, "glGetString: bad name %s", fpgl_enum_str(name));
        return NULL;
    }
}
