/*
 * validate.c - the one place where state is derived.  Setters mark dirty
 * bits; fp_validate() recomputes only what they touched:
 *   MATRIX    MVP product and normal matrix
 *   LIGHT     eye-space light list, which lighting work is needed
 *   MATERIAL  specular power tables, specular flags
 *   RASTER    shading kind, depth mode and the span functions of the table
 */
#include "context.h"
#include "simd.h"
#include <math.h>
#include <string.h>

void fp_mat_mul(const float a[16], const float b[16], float out[16]);

static void derive_matrices(fp_context *ctx)
{
    fp_derived *d = &ctx->derived;
    const float *m = ctx->modelview[ctx->mv_top];
    double a = m[0], b = m[4], c = m[8], e = m[1], f = m[5], g = m[9];
    double h = m[2], i = m[6], j = m[10];
    double det = a * (f * j - g * i) - b * (e * j - g * h) + c * (e * i - f * h);
    fp_mat_mul(ctx->projection[ctx->proj_top], m, d->mvp);
    /* normal matrix = inverse transpose of the upper 3x3 (column-major:
     * element (row r, col c) at [c*3 + r]) */
    if (det != 0.0 && isfinite(det)) {
        double s = 1.0 / det;
        /* inverse (row-major cofactors) transposed == cofactor matrix / det */
        d->normal_matrix[0] = (float)((f * j - g * i) * s);
        d->normal_matrix[3] = (float)(-(e * j - g * h) * s);
        d->normal_matrix[6] = (float)((e * i - f * h) * s);
        d->normal_matrix[1] = (float)(-(b * j - c * i) * s);
        d->normal_matrix[4] = (float)((a * j - c * h) * s);
        d->normal_matrix[7] = (float)(-(a * i - b * h) * s);
        d->normal_matrix[2] = (float)((b * g - c * f) * s);
        d->normal_matrix[5] = (float)(-(a * g - c * e) * s);
        d->normal_matrix[8] = (float)((a * f - b * e) * s);
        d->normal_matrix_ok = 1;
    } else {
        memset(d->normal_matrix, 0, sizeof d->normal_matrix);
        d->normal_matrix_ok = 0;
    }
}

static void derive_lights(fp_context *ctx)
{
    fp_lightset *ls = &ctx->derived.lights;
    int i;
    ls->n = 0;
    ls->local_viewer = ctx->local_viewer;
    ls->needs_eye_pos = ctx->local_viewer;
    ls->any_spot = 0;
    memcpy(ls->global_ambient, ctx->global_ambient, sizeof ls->global_ambient);
    for (i = 0; i < FP_MAX_LIGHTS; i++) {
        const fp_light *l = &ctx->light[i];
        fp_light_eye *e;
        if (!l->enabled) continue;
        e = &ls->l[ls->n++];
        memcpy(e->ambient, l->ambient, sizeof e->ambient);
        memcpy(e->diffuse, l->diffuse, sizeof e->diffuse);
        memcpy(e->specular, l->specular, sizeof e->specular);
        e->positional = l->position[3] != 0.0f;
        if (e->positional) {
            e->pos[0] = l->position[0] / l->position[3];
            e->pos[1] = l->position[1] / l->position[3];
            e->pos[2] = l->position[2] / l->position[3];
        } else {
            memcpy(e->pos, l->position, 3 * sizeof(float));
            fp_normalize3(e->pos);
        }
        e->halfway[0] = e->pos[0];
        e->halfway[1] = e->pos[1];
        e->halfway[2] = e->pos[2] + 1.0f;
        fp_normalize3(e->halfway);
        e->spot = l->spot_cutoff != 180.0f;
        memcpy(e->spot_dir, l->spot_dir, sizeof e->spot_dir);
        fp_normalize3(e->spot_dir);
        e->spot_cos_cutoff = cosf(l->spot_cutoff * 3.14159265f / 180.0f);
        e->spot_exponent = l->spot_exponent;
        e->k0 = l->k0; e->k1 = l->k1; e->k2 = l->k2;
        e->attenuated = e->positional && !(l->k0 == 1.0f && l->k1 == 0.0f && l->k2 == 0.0f);
        if (e->positional || e->spot) ls->needs_eye_pos = 1;
        if (e->spot) ls->any_spot = 1;
    }
}

/* Specular work is needed for a face when some light and the material both
 * have a non-zero specular colour (or the material's specular is tracked). */
static int face_needs_spec(const fp_context *ctx, int face)
{
    const fp_lightset *ls = &ctx->derived.lights;
    const fp_material *m = &ctx->material[face];
    int i, tracked = (ctx->enables & FP_EN_COLOR_MATERIAL) && ctx->cm_mode == FP_SPECULAR;
    int mat = tracked || m->specular[0] != 0.0f || m->specular[1] != 0.0f ||
              m->specular[2] != 0.0f;
    if (!mat) return 0;
    for (i = 0; i < ls->n; i++) {
        const float *s = ls->l[i].specular;
        if (s[0] != 0.0f || s[1] != 0.0f || s[2] != 0.0f) return 1;
    }
    return 0;
}

void fp_validate(fp_context *ctx)
{
    fp_derived *d = &ctx->derived;
    unsigned dirty = ctx->dirty;
    int f;
    /* fp_begin and fp_draw_elements validate at the start of every
     * primitive: the line stipple's count restarts there (lines.c) */
    if (!ctx->in_begin) ctx->stipple_restart = 1;
    if (!dirty) return;
    ctx->dirty = 0;
    if (dirty & FP_DIRTY_MATRIX) derive_matrices(ctx);
    if (dirty & (FP_DIRTY_LIGHT | FP_DIRTY_RASTER)) {
        derive_lights(ctx);
        d->lighting = (ctx->enables & FP_EN_LIGHTING) != 0;
        d->two_side = d->lighting && ctx->two_side;
        d->vertex_lighting = d->lighting &&
            (ctx->shade_model == FP_FLAT || ctx->shade_model == FP_SMOOTH);
    }
    if (dirty & (FP_DIRTY_LIGHT | FP_DIRTY_MATERIAL | FP_DIRTY_RASTER)) {
        for (f = 0; f < 2; f++) {
            d->spec[f] = d->lighting && face_needs_spec(ctx, f);
            if (ctx->shade_model == FP_FASTPHONG &&
                d->powtab_shin[f] != ctx->material[f].shininess + 1.0f) {
                fp_build_pow_table(d->powtab[f], ctx->material[f].shininess);
                d->powtab_shin[f] = ctx->material[f].shininess + 1.0f;  /* 0: never built */
            }
        }
    }
    if (dirty & (FP_DIRTY_LIGHT | FP_DIRTY_MATERIAL | FP_DIRTY_RASTER)) {
        int p, s;
        if (ctx->shade_model == FP_FLAT) d->kind = FP_SK_FLAT;
        else if (!d->lighting || ctx->shade_model == FP_SMOOTH) d->kind = FP_SK_LINEAR;
        else if (ctx->shade_model == FP_PHONG) d->kind = FP_SK_PHONG;
        else d->kind = FP_SK_FASTPHONG;
        if (!(ctx->enables & FP_EN_DEPTH_TEST)) d->dm = FP_DM_OFF;
        else if (ctx->depth_func == FP_LESS && ctx->depth_mask) d->dm = FP_DM_LESS;
        else d->dm = FP_DM_GENERIC;
        for (p = 0; p < 2; p++) {
            for (s = 0; s < 2; s++)
                d->span[p][s] = fp_simd_span(fp_choose_span(d->kind, p, d->dm, s,
                                                            ctx->fast_paths), ctx->simd);
            d->span_fallback[p] = fp_simd_span(fp_choose_span(FP_SK_PHONG, p, d->dm, 0,
                                                              ctx->fast_paths), ctx->simd);
        }
        if (ctx->fb.frag) {   /* blending, alpha test or colour mask: fragment.c's span */
            static const fp_span_entry fragment = { -1, -1, -1, -1, fp_fragment_span, "fragment", NULL };
            for (p = 0; p < 2; p++)
                d->span[p][0] = d->span[p][1] = d->span_fallback[p] = &fragment;
        }
        d->vertices = fp_simd_vertices(ctx);
        fp_setup_clip_box(ctx, d->clip);
        d->front_ccw = ctx->front_face == FP_CCW;
        d->cull = !(ctx->enables & FP_EN_CULL) ? 0u
                : ctx->cull_mode == FP_FRONT_AND_BACK ? 3u
                : ctx->cull_mode == FP_FRONT ? 1u << d->front_ccw
                : 1u << !d->front_ccw;
        d->planes = fp_simd_planes(ctx);
        d->traverse = ctx->traversal == FP_TRAVERSAL_BBOX ? fp_traverse_bbox
                    : ctx->traversal == FP_TRAVERSAL_PINEDA ? fp_traverse_pineda
                    : fp_traverse_cwh;
        /* threads rasterize binned tiles; one thread draws each triangle
         * as it comes, large ones in bands (raster.c), unless per-triangle
         * records are wanted (one traversal each); with polygon modes that
         * draw lines or points every triangle is drawn as it comes, in
         * order with the lines and points (which are never queued); the
         * cycle model follows one traversal on the calling thread;
         * per-fragment operations (fragment.c) draw serially */
        d->raster = ctx->feedback_fn ? fp_raster_feedback
                  : ctx->nthreads > 1 && !ctx->pm && !ctx->fb.frag && !ctx->poly_unfilled
                  ? fp_raster_queue
                  : !ctx->pm && !ctx->fb.frag && !ctx->poly_unfilled && !ctx->tri_cb
                  ? fp_raster_one
                  : fp_raster_now;
    }
}

/* The span function validate chose for the current state (tests, tools). */
const char *fp_current_span_name(fp_context *ctx)
{
    if (!ctx) return "";
    fp_validate(ctx);
    return ctx->derived.span[1][ctx->derived.kind == FP_SK_FASTPHONG]->name;
}
