/*
 * glattrib.c - glPushAttrib/glPopAttrib (GL 1.1 sec. 6.1.14) and
 * glPushClientAttrib/glPopClientAttrib.
 *
 * A push saves the layer's shadow of the whole state (fpgl_ctx) and what
 * only the core holds (fog, clip planes) with the mask; a pop re-applies
 * the groups of the mask through the layer's own commands, so the core
 * and the shadow change together.  Groups restored: CURRENT (with the
 * raster position), POINT, LINE, POLYGON, LIGHTING, FOG, DEPTH_BUFFER,
 * STENCIL_BUFFER, VIEWPORT, TRANSFORM, ENABLE, COLOR_BUFFER, HINT,
 * SCISSOR, LIST, PIXEL_MODE (zoom, pixel transfer, pixel maps),
 * POLYGON_STIPPLE, ACCUM_BUFFER (the clear value).  The other bits
 * (TEXTURE, EVAL) belong to state the layer does not implement and are
 * accepted.  Client groups:
 * PIXEL_STORE (pack/unpack alignment, the unpack row length, skips,
 * LSB_FIRST and SWAP_BYTES, the pack row length, skips and LSB_FIRST) and VERTEX_ARRAY (the index array too).
 * Eye-space state (light positions and spot directions, clip planes) is
 * restored under an identity modelview, so it comes back unchanged.
 */
#include "glcontext.h"
#include <stdlib.h>
#include <string.h>

int fpgl_cap_enabled(fpgl_ctx *c, GLenum cap);   /* glstate.c */

static const GLenum caps[] = {
    GL_ALPHA_TEST, GL_AUTO_NORMAL, GL_BLEND, GL_COLOR_MATERIAL, GL_CULL_FACE,
    GL_DEPTH_TEST, GL_DITHER, GL_FOG, GL_LIGHTING, GL_LINE_SMOOTH, GL_LINE_STIPPLE,
    GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP, GL_NORMALIZE, GL_POINT_SMOOTH,
    GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_SCISSOR_TEST, GL_STENCIL_TEST,
    GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T,
    GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q, GL_RESCALE_NORMAL,
    GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7,
    GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4,
    GL_CLIP_PLANE5, GL_CLIP_PLANE0 + 6, GL_CLIP_PLANE0 + 7,
};
#define NCAPS (sizeof caps / sizeof caps[0])

struct fpgl_attrib {
    GLbitfield mask;
    fpgl_ctx s;                  /* the shadow at the push */
    float fog[5][4];             /* mode, density, start, end, colour */
    double plane[FP_MAX_CLIP_PLANES][4];
    unsigned char on[NCAPS];
};

struct fpgl_client_attrib {
    GLbitfield mask;
    GLint pack_alignment, unpack_alignment;
    GLint unpack_row_length, unpack_skip_rows, unpack_skip_pixels;
    GLboolean unpack_lsb_first, unpack_swap_bytes;
    GLint pack_row_length, pack_skip_rows, pack_skip_pixels;
    GLboolean pack_lsb_first, pack_swap_bytes;
    fpgl_array va, na, ca, ta, ea, ia;
};

static const GLenum fog_pnames[5] = { GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START,
                                      GL_FOG_END, GL_FOG_COLOR };

void fpgl_glPushAttrib(GLbitfield mask)
{
    struct fpgl_attrib *a;
    int k;
    FPGL_FP(fp);
    if (c->attrib_depth >= FPGL_MAX_ATTRIB_DEPTH) {
        fpgl_error(GL_STACK_OVERFLOW, "glPushAttrib: stack full (%d)", FPGL_MAX_ATTRIB_DEPTH);
        return;
    }
    if (!c->attrib) {
        c->attrib = (struct fpgl_attrib *)calloc(FPGL_MAX_ATTRIB_DEPTH, sizeof *c->attrib);
        if (!c->attrib) { fpgl_error(GL_OUT_OF_MEMORY, "glPushAttrib"); return; }
    }
    a = &c->attrib[c->attrib_depth++];
    a->mask = mask;
    a->s = *c;
    for (k = 0; k < 5; k++) fp_get_fogfv(fp, fog_pnames[k], a->fog[k]);
    for (k = 0; k < FP_MAX_CLIP_PLANES; k++) fp_get_clip_plane(fp, GL_CLIP_PLANE0 + k, a->plane[k]);
    for (k = 0; k < (int)NCAPS; k++) a->on[k] = (unsigned char)(fpgl_cap_enabled(c, caps[k]) != 0);
}

static void set_cap(const struct fpgl_attrib *a, GLenum cap)
{
    size_t k;
    for (k = 0; k < NCAPS; k++)
        if (caps[k] == cap) {
            if (a->on[k]) fpgl_glEnable(cap); else fpgl_glDisable(cap);
            return;
        }
}

static void set_caps_range(const struct fpgl_attrib *a, GLenum first, int n)
{
    int k;
    for (k = 0; k < n; k++) set_cap(a, first + (GLenum)k);
}

void fpgl_glPopAttrib(void)
{
    struct fpgl_attrib *a;
    const fpgl_ctx *s;
    GLbitfield m;
    float mv[16];
    int k, f;
    FPGL_FP(fp);
    if (c->attrib_depth == 0) {
        fpgl_error(GL_STACK_UNDERFLOW, "glPopAttrib: stack empty");
        return;
    }
    a = &c->attrib[--c->attrib_depth];
    s = &a->s;
    m = a->mask;
    /* eye-space state under an identity modelview */
    fp_matrix_mode(fp, FP_MODELVIEW);
    fp_get_matrixf(fp, FP_MODELVIEW, mv);
    fp_load_identity(fp);
    if (m & GL_ENABLE_BIT) {
        size_t i;
        for (i = 0; i < NCAPS; i++) set_cap(a, caps[i]);
    }
    if (m & GL_CURRENT_BIT) {
        fpgl_attr_color(s->cur_color[0], s->cur_color[1], s->cur_color[2], s->cur_color[3]);
        fpgl_attr_normal(s->cur_normal[0], s->cur_normal[1], s->cur_normal[2]);
        memcpy(c->cur_tex, s->cur_tex, sizeof c->cur_tex);
        c->cur_index = s->cur_index;
        fpgl_batch_edge_flag(c, s->edge_flag);
        c->raster_valid = s->raster_valid;
        memcpy(c->raster_pos, s->raster_pos, sizeof c->raster_pos);
        c->raster_dist = s->raster_dist;
        memcpy(c->raster_color, s->raster_color, sizeof c->raster_color);
        memcpy(c->raster_tex, s->raster_tex, sizeof c->raster_tex);
    }
    if (m & GL_PIXEL_MODE_BIT) {
        c->read_buffer = s->read_buffer;
        c->zoom[0] = s->zoom[0];
        c->zoom[1] = s->zoom[1];
        memcpy(c->px_scale, s->px_scale, sizeof c->px_scale);
        memcpy(c->px_bias, s->px_bias, sizeof c->px_bias);
        c->map_color = s->map_color;
        c->map_stencil = s->map_stencil;
        c->index_shift = s->index_shift;
        c->index_offset = s->index_offset;
        memcpy(c->pmap, s->pmap, sizeof c->pmap);
        memcpy(c->pmap_size, s->pmap_size, sizeof c->pmap_size);
    }
    if (m & GL_POINT_BIT) {
        fpgl_glPointSize(s->point_size);
        set_cap(a, GL_POINT_SMOOTH);
    }
    if (m & GL_LINE_BIT) {
        fpgl_glLineWidth(s->line_width);
        fpgl_glLineStipple(s->stipple_factor, s->stipple_pattern);
        set_cap(a, GL_LINE_SMOOTH);
        set_cap(a, GL_LINE_STIPPLE);
    }
    if (m & GL_POLYGON_BIT) {
        fpgl_glCullFace(s->cull_face);
        fpgl_glFrontFace(s->front_face);
        fpgl_glPolygonMode(GL_FRONT, s->poly_mode[0]);
        fpgl_glPolygonMode(GL_BACK, s->poly_mode[1]);
        fpgl_glPolygonOffset(s->offset[0], s->offset[1]);
        set_cap(a, GL_CULL_FACE);
        set_cap(a, GL_POLYGON_SMOOTH);
        set_cap(a, GL_POLYGON_STIPPLE);
        set_cap(a, GL_POLYGON_OFFSET_FILL);
        set_cap(a, GL_POLYGON_OFFSET_LINE);
        set_cap(a, GL_POLYGON_OFFSET_POINT);
    }
    if (m & GL_LIGHTING_BIT) {
        static const GLenum mp[4] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION };
        fpgl_glShadeModel(s->shade_model);
        set_cap(a, GL_LIGHTING);
        set_caps_range(a, GL_LIGHT0, 8);
        fpgl_glColorMaterial(s->cm_face, s->cm_mode);
        set_cap(a, GL_COLOR_MATERIAL);
        for (k = 0; k < 8; k++) {
            const fpgl_light_shadow *l = &s->light[k];
            GLenum L = GL_LIGHT0 + (GLenum)k;
            fpgl_glLightfv(L, GL_AMBIENT, l->ambient);
            fpgl_glLightfv(L, GL_DIFFUSE, l->diffuse);
            fpgl_glLightfv(L, GL_SPECULAR, l->specular);
            fpgl_glLightfv(L, GL_POSITION, l->position);
            fpgl_glLightfv(L, GL_SPOT_DIRECTION, l->spot_dir);
            fpgl_glLightf(L, GL_SPOT_EXPONENT, l->spot_exponent);
            fpgl_glLightf(L, GL_SPOT_CUTOFF, l->spot_cutoff);
            fpgl_glLightf(L, GL_CONSTANT_ATTENUATION, l->k[0]);
            fpgl_glLightf(L, GL_LINEAR_ATTENUATION, l->k[1]);
            fpgl_glLightf(L, GL_QUADRATIC_ATTENUATION, l->k[2]);
        }
        for (f = 0; f < 2; f++) {
            GLenum face = f ? GL_BACK : GL_FRONT;
            for (k = 0; k < 4; k++) fpgl_glMaterialfv(face, mp[k], s->mat[f][k]);
            fpgl_glMaterialf(face, GL_SHININESS, s->mat[f][4][0]);
        }
        fpgl_glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s->lm_ambient);
        fpgl_glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s->lm_local);
        fpgl_glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s->lm_two_side);
    }
    if (m & GL_FOG_BIT) {
        set_cap(a, GL_FOG);
        for (k = 0; k < 5; k++) fpgl_glFogfv(fog_pnames[k], a->fog[k]);
        c->fog_index = s->fog_index;
    }
    if (m & GL_DEPTH_BUFFER_BIT) {
        set_cap(a, GL_DEPTH_TEST);
        fpgl_glDepthFunc(s->depth_func);
        fpgl_glClearDepth(s->clear_depth);
        fpgl_glDepthMask(s->depth_mask);
    }
    if (m & GL_STENCIL_BUFFER_BIT) {
        set_cap(a, GL_STENCIL_TEST);
        fpgl_glStencilFunc(s->stencil_func, s->stencil_ref, s->stencil_vmask);
        fpgl_glStencilOp(s->stencil_op[0], s->stencil_op[1], s->stencil_op[2]);
        fpgl_glClearStencil(s->clear_stencil);
        fpgl_glStencilMask(s->stencil_wmask);
    }
    if (m & GL_VIEWPORT_BIT) {
        fpgl_glViewport(s->viewport[0], s->viewport[1], s->viewport[2], s->viewport[3]);
        fpgl_glDepthRange(s->depth_range[0], s->depth_range[1]);
    }
    if (m & GL_TRANSFORM_BIT) {
        for (k = 0; k < FP_MAX_CLIP_PLANES; k++) fpgl_glClipPlane(GL_CLIP_PLANE0 + (GLenum)k, a->plane[k]);
        set_caps_range(a, GL_CLIP_PLANE0, FP_MAX_CLIP_PLANES);
        set_cap(a, GL_NORMALIZE);
        set_cap(a, GL_RESCALE_NORMAL);
    }
    if (m & GL_COLOR_BUFFER_BIT) {
        set_cap(a, GL_ALPHA_TEST);
        fpgl_glAlphaFunc(s->alpha_func, s->alpha_ref);
        set_cap(a, GL_BLEND);
        fpgl_glBlendFunc(s->blend[0], s->blend[1]);
        set_cap(a, GL_DITHER);
        set_cap(a, GL_COLOR_LOGIC_OP);
        fpgl_glLogicOp(s->logic_op);
        set_cap(a, GL_INDEX_LOGIC_OP);
        fpgl_glClearColor(s->clear_color[0], s->clear_color[1], s->clear_color[2], s->clear_color[3]);
        c->index_mask = s->index_mask;
        c->clear_index = s->clear_index;
        c->draw_buffer = s->draw_buffer;   /* glColorMask applies it */
        fpgl_glColorMask(s->color_mask[0], s->color_mask[1], s->color_mask[2], s->color_mask[3]);
    }
    if (m & GL_HINT_BIT) {
        static const GLenum ht[5] = { GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT,
                                      GL_LINE_SMOOTH_HINT, GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT };
        for (k = 0; k < 5; k++) fpgl_glHint(ht[k], s->hint[k]);
        fpgl_glHint(GL_PHONG_HINT_WIN, s->hint_phong);
    }
    if (m & GL_SCISSOR_BIT) {
        set_cap(a, GL_SCISSOR_TEST);
        fpgl_glScissor(s->scissor[0], s->scissor[1], s->scissor[2], s->scissor[3]);
    }
    if (m & GL_LIST_BIT) c->list_base = s->list_base;
    if (m & GL_ACCUM_BUFFER_BIT) memcpy(c->clear_accum, s->clear_accum, sizeof c->clear_accum);
    if (m & GL_POLYGON_STIPPLE_BIT) {
        memcpy(c->stipple, s->stipple, sizeof c->stipple);
        fp_polygon_stipple(fp, c->stipple);
    }
    fp_load_matrixf(fp, mv);
    /* the matrix mode is TRANSFORM state */
    fpgl_glMatrixMode((m & GL_TRANSFORM_BIT) ? s->matrix_mode : c->matrix_mode);
}

void fpgl_glPushClientAttrib(GLbitfield mask)
{
    struct fpgl_client_attrib *a;
    FPGL_FP(fp);
    (void)fp;
    if (c->client_depth >= FPGL_MAX_ATTRIB_DEPTH) {
        fpgl_error(GL_STACK_OVERFLOW, "glPushClientAttrib: stack full (%d)", FPGL_MAX_ATTRIB_DEPTH);
        return;
    }
    if (!c->client_attrib) {
        c->client_attrib = (struct fpgl_client_attrib *)calloc(FPGL_MAX_ATTRIB_DEPTH,
                                                               sizeof *c->client_attrib);
        if (!c->client_attrib) { fpgl_error(GL_OUT_OF_MEMORY, "glPushClientAttrib"); return; }
    }
    a = &c->client_attrib[c->client_depth++];
    a->mask = mask;
    a->pack_alignment = c->pack_alignment;
    a->unpack_alignment = c->unpack_alignment;
    a->unpack_row_length = c->unpack_row_length;
    a->unpack_skip_rows = c->unpack_skip_rows;
    a->unpack_skip_pixels = c->unpack_skip_pixels;
    a->unpack_lsb_first = c->unpack_lsb_first;
    a->unpack_swap_bytes = c->unpack_swap_bytes;
    a->pack_row_length = c->pack_row_length;
    a->pack_skip_rows = c->pack_skip_rows;
    a->pack_skip_pixels = c->pack_skip_pixels;
    a->pack_lsb_first = c->pack_lsb_first;
    a->pack_swap_bytes = c->pack_swap_bytes;
    a->va = c->va; a->na = c->na; a->ca = c->ca; a->ta = c->ta; a->ea = c->ea;
    a->ia = c->ia;
}

void fpgl_glPopClientAttrib(void)
{
    const struct fpgl_client_attrib *a;
    FPGL_FP(fp);
    (void)fp;
    if (c->client_depth == 0) {
        fpgl_error(GL_STACK_UNDERFLOW, "glPopClientAttrib: stack empty");
        return;
    }
    a = &c->client_attrib[--c->client_depth];
    if (a->mask & GL_CLIENT_PIXEL_STORE_BIT) {
        c->pack_alignment = a->pack_alignment;
        c->unpack_alignment = a->unpack_alignment;
        c->unpack_row_length = a->unpack_row_length;
        c->unpack_skip_rows = a->unpack_skip_rows;
        c->unpack_skip_pixels = a->unpack_skip_pixels;
        c->unpack_lsb_first = a->unpack_lsb_first;
        c->unpack_swap_bytes = a->unpack_swap_bytes;
        c->pack_row_length = a->pack_row_length;
        c->pack_skip_rows = a->pack_skip_rows;
        c->pack_skip_pixels = a->pack_skip_pixels;
        c->pack_lsb_first = a->pack_lsb_first;
        c->pack_swap_bytes = a->pack_swap_bytes;
    }
    if (a->mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
        c->va = a->va; c->na = a->na; c->ca = a->ca; c->ta = a->ta; c->ea = a->ea;
        c->ia = a->ia;
    }
}

void fpgl_attrib_free(fpgl_ctx *c)
{
    free(c->attrib);
    free(c->client_attrib);
    c->attrib = NULL;
    c->client_attrib = NULL;
    c->attrib_depth = c->client_depth = 0;
}
