/*
 * matrix.c - the MODELVIEW and PROJECTION stacks (column-major, as GL).
 */
#include "context.h"
#include <math.h>
#include <string.h>


static float *top(fp_context *ctx)
{
    return ctx->matrix_mode == FP_MODELVIEW ? ctx->modelview[ctx->mv_top]
                                            : ctx->projection[ctx->proj_top];
}

/* out = a * b (column-major); out may alias neither. */
static void mat_mul(const float a[16], const float b[16], float out[16])
{
    int r, c;
    for (c = 0; c < 4; c++)
        for (r = 0; r < 4; r++)
            out[c * 4 + r] = a[r] * b[c * 4] + a[4 + r] * b[c * 4 + 1] +
                             a[8 + r] * b[c * 4 + 2] + a[12 + r] * b[c * 4 + 3];
}

static int all_finite(const float *m, int n)
{
    int i;
    for (i = 0; i < n; i++) if (!isfinite(m[i])) return 0;
    return 1;
}

static void mult(fp_context *ctx, const float m[16])
{
    float r[16], *t = top(ctx);
    mat_mul(t, m, r);
    memcpy(t, r, sizeof r);
    ctx->dirty |= FP_DIRTY_MATRIX;
}

void fp_matrix_mode(fp_context *ctx, fp_enum mode)
{
    OUTSIDE_BEGIN_KEEP(ctx, "fp_matrix_mode");
    if (mode != FP_MODELVIEW && mode != FP_PROJECTION) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_matrix_mode: bad mode 0x%04x", mode);
        return;
    }
    ctx->matrix_mode = mode;
}

void fp_push_matrix(fp_context *ctx)
{
    OUTSIDE_BEGIN_KEEP(ctx, "fp_push_matrix");
    if (ctx->matrix_mode == FP_MODELVIEW) {
        if (ctx->mv_top + 1 >= FP_MAX_MODELVIEW_DEPTH) {
            fp_set_error(ctx, FP_STACK_OVERFLOW, "fp_push_matrix: modelview stack full (%d)",
                         FP_MAX_MODELVIEW_DEPTH);
            return;
        }
        memcpy(ctx->modelview[ctx->mv_top + 1], ctx->modelview[ctx->mv_top], 16 * sizeof(float));
        ctx->mv_top++;
    } else {
        if (ctx->proj_top + 1 >= FP_MAX_PROJECTION_DEPTH) {
            fp_set_error(ctx, FP_STACK_OVERFLOW, "fp_push_matrix: projection stack full (%d)",
                         FP_MAX_PROJECTION_DEPTH);
            return;
        }
        memcpy(ctx->projection[ctx->proj_top + 1], ctx->projection[ctx->proj_top], 16 * sizeof(float));
        ctx->proj_top++;
    }
}

void fp_pop_matrix(fp_context *ctx)
{
    int *t;
    OUTSIDE_BEGIN_KEEP(ctx, "fp_pop_matrix");
    t = ctx->matrix_mode == FP_MODELVIEW ? &ctx->mv_top : &ctx->proj_top;
    if (*t == 0) {
        fp_set_error(ctx, FP_STACK_UNDERFLOW, "fp_pop_matrix: stack has one matrix");
        return;
    }
    (*t)--;
    ctx->dirty |= FP_DIRTY_MATRIX;
}

void fp_load_identity(fp_context *ctx)
{
    static const float id[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    OUTSIDE_BEGIN_KEEP(ctx, "fp_load_identity");
    memcpy(top(ctx), id, sizeof id);
    ctx->dirty |= FP_DIRTY_MATRIX;
}

void fp_load_matrixf(fp_context *ctx, const float m[16])
{
    OUTSIDE_BEGIN_KEEP(ctx, "fp_load_matrixf");
    if (!m) { fp_set_error(ctx, FP_INVALID_VALUE, "fp_load_matrixf: NULL matrix"); return; }
    if (!all_finite(m, 16)) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_load_matrixf: non-finite element");
        return;
    }
    memcpy(top(ctx), m, 16 * sizeof(float));
    ctx->dirty |= FP_DIRTY_MATRIX;
}

void fp_mult_matrixf(fp_context *ctx, const float m[16])
{
    OUTSIDE_BEGIN_KEEP(ctx, "fp_mult_matrixf");
    if (!m) { fp_set_error(ctx, FP_INVALID_VALUE, "fp_mult_matrixf: NULL matrix"); return; }
    if (!all_finite(m, 16)) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_mult_matrixf: non-finite element");
        return;
    }
    mult(ctx, m);
}

void fp_translatef(fp_context *ctx, float x, float y, float z)
{
    float m[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    OUTSIDE_BEGIN_KEEP(ctx, "fp_translatef");
    m[12] = x; m[13] = y; m[14] = z;
    if (!all_finite(m, 16)) { fp_set_error(ctx, FP_INVALID_VALUE, "fp_translatef: non-finite"); return; }
    mult(ctx, m);
}

void fp_scalef(fp_context *ctx, float x, float y, float z)
{
    float m[16] = { 0 };
    OUTSIDE_BEGIN_KEEP(ctx, "fp_scalef");
    m[0] = x; m[5] = y; m[10] = z; m[15] = 1;
    if (!all_finite(m, 16)) { fp_set_error(ctx, FP_INVALID_VALUE, "fp_scalef: non-finite"); return; }
    mult(ctx, m);
}

void fp_rotatef(fp_context *ctx, float angle, float x, float y, float z)
{
    float m[16] = { 0 };
    double len = sqrt((double)x * x + (double)y * y + (double)z * z);
    double a = angle * (3.14159265358979323846 / 180.0), c = cos(a), s = sin(a);
    OUTSIDE_BEGIN_KEEP(ctx, "fp_rotatef");
    if (!isfinite(len) || !isfinite(a)) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_rotatef: non-finite argument");
        return;
    }
    if (len == 0.0) return;   /* GL: rotation about a zero axis is identity */
    {
        double ux = x / len, uy = y / len, uz = z / len, t = 1.0 - c;
        m[0] = (float)(ux * ux * t + c);
        m[1] = (float)(uy * ux * t + uz * s);
        m[2] = (float)(ux * uz * t - uy * s);
        m[4] = (float)(ux * uy * t - uz * s);
        m[5] = (float)(uy * uy * t + c);
        m[6] = (float)(uy * uz * t + ux * s);
        m[8] = (float)(ux * uz * t + uy * s);
        m[9] = (float)(uy * uz * t - ux * s);
        m[10] = (float)(uz * uz * t + c);
        m[15] = 1.0f;
    }
    mult(ctx, m);
}

void fp_frustum(fp_context *ctx, double l, double r, double b, double t,
                double n, double f)
{
    float m[16] = { 0 };
    OUTSIDE_BEGIN_KEEP(ctx, "fp_frustum");
    if (!(n > 0.0) || !(f > 0.0) || l == r || b == t || n == f ||
        !isfinite(l + r + b + t + n + f)) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_frustum: invalid planes");
        return;
    }
    m[0] = (float)(2 * n / (r - l));
    m[5] = (float)(2 * n / (t - b));
    m[8] = (float)((r + l) / (r - l));
    m[9] = (float)((t + b) / (t - b));
    m[10] = (float)(-(f + n) / (f - n));
    m[11] = -1.0f;
    m[14] = (float)(-2 * f * n / (f - n));
    mult(ctx, m);
}

void fp_ortho(fp_context *ctx, double l, double r, double b, double t,
              double n, double f)
{
    float m[16] = { 0 };
    OUTSIDE_BEGIN_KEEP(ctx, "fp_ortho");
    if (l == r || b == t || n == f || !isfinite(l + r + b + t + n + f)) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_ortho: invalid planes");
        return;
    }
    m[0] = (float)(2 / (r - l));
    m[5] = (float)(2 / (t - b));
    m[10] = (float)(-2 / (f - n));
    m[12] = (float)(-(r + l) / (r - l));
    m[13] = (float)(-(t + b) / (t - b));
    m[14] = (float)(-(f + n) / (f - n));
    m[15] = 1.0f;
    mult(ctx, m);
}

void fp_perspective(fp_context *ctx, double fovy, double aspect, double zn, double zf)
{
    double h;
    OUTSIDE_BEGIN_KEEP(ctx, "fp_perspective");
    if (!(fovy > 0.0 && fovy < 180.0) || !(aspect > 0.0) || !(zn > 0.0) ||
        !(zf > 0.0) || zn == zf || !isfinite(aspect + zn + zf)) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_perspective: invalid arguments");
        return;
    }
    h = zn * tan(fovy * 3.14159265358979323846 / 360.0);
    fp_frustum(ctx, -h * aspect, h * aspect, -h, h, zn, zf);
}

void fp_get_matrixf(fp_context *ctx, fp_enum mode, float m[16])
{
    OUTSIDE_BEGIN_KEEP(ctx, "fp_get_matrixf");
    if (!m) { fp_set_error(ctx, FP_INVALID_VALUE, "fp_get_matrixf: NULL output"); return; }
    if (mode == FP_MODELVIEW) memcpy(m, ctx->modelview[ctx->mv_top], 16 * sizeof(float));
    else if (mode == FP_PROJECTION) memcpy(m, ctx->projection[ctx->proj_top], 16 * sizeof(float));
    else fp_set_error(ctx, FP_INVALID_ENUM, "fp_get_matrixf: bad mode 0x%04x", mode);
}

/* Used by validate.c. */
void fp_mat_mul(const float a[16], const float b[16], float out[16]);
void fp_mat_mul(const float a[16], const float b[16], float out[16])
{
    mat_mul(a, b, out);
}
