/*
 * clipplane.c - user clip planes (GL 1.1 sec. 2.11): the state the
 * geometry stage's clipper reads (geometry.c clips against the enabled
 * planes with the view volume).
 *
 * A plane is given in object coordinates and stored in eye coordinates:
 * p_eye = p_obj M^-1, M the modelview matrix at the time of the call, in
 * double (a general 4x4 inverse by cofactors).  When M is singular the
 * plane is stored as given, as Mesa does (it uses the identity then).
 */
#include "context.h"
#include <math.h>
#include <string.h>

/* Inverse of a column-major 4x4 matrix; 0 when singular or not finite. */
static int invert4(const float mf[16], double inv[16])
{
    double m[16], det;
    int k;
    for (k = 0; k < 16; k++) m[k] = mf[k];
    inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] +
             m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
    inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] -
             m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
    inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] +
             m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
    inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] -
              m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
    inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] -
             m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
    inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] +
             m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
    inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] -
             m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
    inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] +
              m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
    inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] +
             m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
    inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] -
             m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
    inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] +
              m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
    inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] -
              m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
    inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] -
             m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
    inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] +
             m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
    inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] -
              m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
    inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] +
              m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
    det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if (det == 0.0 || !isfinite(det)) return 0;
    for (k = 0; k < 16; k++) inv[k] /= det;
    return 1;
}

void fp_clip_plane(fp_context *ctx, fp_enum plane, const double eq[4])
{
    double inv[16], *p;
    int i, k;
    OUTSIDE_BEGIN(ctx, "fp_clip_plane");
    if (plane < FP_CLIP_PLANE0 || plane >= FP_CLIP_PLANE0 + FP_MAX_CLIP_PLANES) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_clip_plane: bad plane 0x%04x", plane);
        return;
    }
    if (!eq || !isfinite(eq[0]) || !isfinite(eq[1]) || !isfinite(eq[2]) || !isfinite(eq[3])) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_clip_plane: NULL or non-finite equation");
        return;
    }
    p = ctx->clip_plane[plane - FP_CLIP_PLANE0];
    if (!invert4(ctx->modelview[ctx->mv_top], inv)) {
        memcpy(p, eq, 4 * sizeof(double));
        return;
    }
    /* row vector times the inverse: p_j = sum_i eq_i inv(i, j), inv(i,j)
     * at [j*4 + i] (column-major) */
    for (k = 0; k < 4; k++) {
        double s = 0.0;
        for (i = 0; i < 4; i++) s += eq[i] * inv[k * 4 + i];
        p[k] = s;
    }
}

void fp_get_clip_plane(fp_context *ctx, fp_enum plane, double eq[4])
{
    if (!ctx) return;
    if (plane < FP_CLIP_PLANE0 || plane >= FP_CLIP_PLANE0 + FP_MAX_CLIP_PLANES) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_get_clip_plane: bad plane 0x%04x", plane);
        return;
    }
    if (!eq) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_get_clip_plane: NULL equation");
        return;
    }
    memcpy(eq, ctx->clip_plane[plane - FP_CLIP_PLANE0], 4 * sizeof(double));
}
