/*
 * lights.c - light, light-model and material setters (GL semantics:
 * positions and spot directions are transformed by the modelview matrix
 * current at the call; ranges are checked as glLight/glMaterial do).
 */
#include "context.h"
#include <math.h>
#include <string.h>

static int finite_n(const float *p, int n)
{
    int i;
    for (i = 0; i < n; i++) if (!isfinite(p[i])) return 0;
    return 1;
}

static int light_param_count(fp_enum pname)
{
    switch (pname) {
    case FP_AMBIENT: case FP_DIFFUSE: case FP_SPECULAR: case FP_POSITION: return 4;
    case FP_SPOT_DIRECTION: return 3;
    case FP_SPOT_EXPONENT: case FP_SPOT_CUTOFF: case FP_CONSTANT_ATTENUATION:
    case FP_LINEAR_ATTENUATION: case FP_QUADRATIC_ATTENUATION: return 1;
    default: return 0;
    }
}

void fp_lightfv(fp_context *ctx, fp_enum light, fp_enum pname, const float *p)
{
    fp_light *l;
    const float *mv;
    int n;
    OUTSIDE_BEGIN(ctx, "fp_lightfv");
    if (light < FP_LIGHT0 || light >= FP_LIGHT0 + FP_MAX_LIGHTS) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_lightfv: bad light 0x%04x", light);
        return;
    }
    n = light_param_count(pname);
    if (!n) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_lightfv: bad parameter 0x%04x", pname);
        return;
    }
    if (!p) { fp_set_error(ctx, FP_INVALID_VALUE, "fp_lightfv: NULL params"); return; }
    if (!finite_n(p, n)) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_lightfv: non-finite parameter");
        return;
    }
    l = &ctx->light[light - FP_LIGHT0];
    mv = ctx->modelview[ctx->mv_top];
    switch (pname) {
    case FP_AMBIENT:  memcpy(l->ambient, p, 4 * sizeof(float)); break;
    case FP_DIFFUSE:  memcpy(l->diffuse, p, 4 * sizeof(float)); break;
    case FP_SPECULAR: memcpy(l->specular, p, 4 * sizeof(float)); break;
    case FP_POSITION: {
        int r;
        for (r = 0; r < 4; r++)
            l->position[r] = mv[r] * p[0] + mv[4 + r] * p[1] + mv[8 + r] * p[2] + mv[12 + r] * p[3];
        break;
    }
    case FP_SPOT_DIRECTION: {
        int r;
        for (r = 0; r < 3; r++)
            l->spot_dir[r] = mv[r] * p[0] + mv[4 + r] * p[1] + mv[8 + r] * p[2];
        break;
    }
    case FP_SPOT_EXPONENT:
        if (p[0] < 0.0f || p[0] > 128.0f) {
            fp_set_error(ctx, FP_INVALID_VALUE, "fp_lightfv: spot exponent %g outside [0,128]", p[0]);
            return;
        }
        l->spot_exponent = p[0];
        break;
    case FP_SPOT_CUTOFF:
        if ((p[0] < 0.0f || p[0] > 90.0f) && p[0] != 180.0f) {
            fp_set_error(ctx, FP_INVALID_VALUE, "fp_lightfv: spot cutoff %g not in [0,90] or 180", p[0]);
            return;
        }
        l->spot_cutoff = p[0];
        break;
    default: /* attenuation */
        if (p[0] < 0.0f) {
            fp_set_error(ctx, FP_INVALID_VALUE, "fp_lightfv: negative attenuation %g", p[0]);
            return;
        }
        if (pname == FP_CONSTANT_ATTENUATION) l->k0 = p[0];
        else if (pname == FP_LINEAR_ATTENUATION) l->k1 = p[0];
        else l->k2 = p[0];
        break;
    }
    ctx->dirty |= FP_DIRTY_LIGHT;
}

void fp_lightf(fp_context *ctx, fp_enum light, fp_enum pname, float v)
{
    if (ctx && light_param_count(pname) > 1) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_lightf: parameter 0x%04x needs a vector", pname);
        return;
    }
    fp_lightfv(ctx, light, pname, &v);
}

void fp_light_modelfv(fp_context *ctx, fp_enum pname, const float *p)
{
    OUTSIDE_BEGIN(ctx, "fp_light_modelfv");
    if (!p) { fp_set_error(ctx, FP_INVALID_VALUE, "fp_light_modelfv: NULL params"); return; }
    switch (pname) {
    case FP_LIGHT_MODEL_AMBIENT:
        if (!finite_n(p, 4)) {
            fp_set_error(ctx, FP_INVALID_VALUE, "fp_light_modelfv: non-finite ambient");
            return;
        }
        memcpy(ctx->global_ambient, p, 4 * sizeof(float));
        break;
    case FP_LIGHT_MODEL_LOCAL_VIEWER: ctx->local_viewer = p[0] != 0.0f; break;
    case FP_LIGHT_MODEL_TWO_SIDE:     ctx->two_side = p[0] != 0.0f; break;
    default:
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_light_modelfv: bad parameter 0x%04x", pname);
        return;
    }
    ctx->dirty |= FP_DIRTY_LIGHT | FP_DIRTY_RASTER;
}

void fp_light_modeli(fp_context *ctx, fp_enum pname, int v)
{
    float f = (float)v;
    if (ctx && pname == FP_LIGHT_MODEL_AMBIENT) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_light_modeli: ambient needs a vector");
        return;
    }
    fp_light_modelfv(ctx, pname, &f);
}

/* Allowed between begin and end, as glMaterial. */
void fp_materialfv(fp_context *ctx, fp_enum face, fp_enum pname, const float *p)
{
    int f, n = pname == FP_SHININESS ? 1 : 4;
    if (!ctx) return;
    fp_raster_flush(ctx);   /* allowed inside begin/end: queued set-up reads it */
    if (face != FP_FRONT && face != FP_BACK && face != FP_FRONT_AND_BACK) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_materialfv: bad face 0x%04x", face);
        return;
    }
    if (pname != FP_AMBIENT && pname != FP_DIFFUSE && pname != FP_SPECULAR &&
        pname != FP_EMISSION && pname != FP_SHININESS && pname != FP_AMBIENT_AND_DIFFUSE) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_materialfv: bad parameter 0x%04x", pname);
        return;
    }
    if (!p) { fp_set_error(ctx, FP_INVALID_VALUE, "fp_materialfv: NULL params"); return; }
    if (!finite_n(p, n)) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_materialfv: non-finite parameter");
        return;
    }
    if (pname == FP_SHININESS && (p[0] < 0.0f || p[0] > 128.0f)) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_materialfv: shininess %g outside [0,128]", p[0]);
        return;
    }
    for (f = 0; f < 2; f++) {
        fp_material *m = &ctx->material[f];
        if ((f == 0 && face == FP_BACK) || (f == 1 && face == FP_FRONT)) continue;
        if (pname == FP_SHININESS) m->shininess = p[0];
        else fp_material_track(m, pname, p);
    }
    ctx->dirty |= FP_DIRTY_MATERIAL;
}

void fp_materialf(fp_context *ctx, fp_enum face, fp_enum pname, float v)
{
    if (ctx && pname != FP_SHININESS) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_materialf: parameter 0x%04x needs a vector", pname);
        return;
    }
    fp_materialfv(ctx, face, pname, &v);
}

void fp_color_material(fp_context *ctx, fp_enum face, fp_enum mode)
{
    OUTSIDE_BEGIN(ctx, "fp_color_material");
    if (face != FP_FRONT && face != FP_BACK && face != FP_FRONT_AND_BACK) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_color_material: bad face 0x%04x", face);
        return;
    }
    if (mode != FP_AMBIENT && mode != FP_DIFFUSE && mode != FP_SPECULAR &&
        mode != FP_EMISSION && mode != FP_AMBIENT_AND_DIFFUSE) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_color_material: bad mode 0x%04x", mode);
        return;
    }
    ctx->cm_face = face;
    ctx->cm_mode = mode;
    ctx->dirty |= FP_DIRTY_MATERIAL | FP_DIRTY_RASTER;
}
