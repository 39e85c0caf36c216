/*
 * geometry.c - the geometry stage.
 *
 *   vertex:    object -> eye (modelview), eye -> clip (projection), the
 *              normal by the inverse transpose, optional GL_NORMALIZE, and
 *              per-vertex lighting when flat or Gouraud shading needs it.
 *   assembly:  GL's rules for each primitive mode and its provoking vertex.
 *   clipping:  Sutherland-Hodgman in homogeneous space against the six
 *              planes -w <= x,y,z <= w, then the enabled user clip planes
 *              (eye space: plane . (x_e, y_e, z_e, 1) >= 0, clip mask bit
 *              7 + i for plane i; the eye position is an attribute, so
 *              its distance is linear along an edge as the others).
 *              Every output vertex has w > 0, so nothing that crosses
 *              w <= 0 reaches the rasterizer.  The
 *              intersection on an edge is always computed from its inside
 *              end, so two triangles sharing a clipped edge get the same
 *              new vertex (watertight).
 *   viewport:  perspective divide, viewport and depth range in double, then
 *              a snap to 8 sub-pixel bits (round to nearest).
 */
#include "context.h"
#include "setup.h"
#include <math.h>
#include <string.h>

static void xform4(const float m[16], const float v[4], float out[4])
{
    int r;
    for (r = 0; r < 4; r++)
        out[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3];
}

static float clampf01(float x)
{
    return x > 1.0f ? 1.0f : (x > 0.0f ? x : 0.0f);
}

static unsigned clip_mask(const float c[4])
{
    unsigned m = 0;
    if (c[0] < -c[3]) m |= 1;
    if (c[0] >  c[3]) m |= 2;
    if (c[1] < -c[3]) m |= 4;
    if (c[1] >  c[3]) m |= 8;
    if (c[2] < -c[3]) m |= 16;
    if (c[2] >  c[3]) m |= 32;
    /* w <= 0 (also NaN-free zero vectors, which satisfy every plane): the
     * clipper's output check drops what remains of such a triangle */
    if (!(c[3] > 0.0f)) m |= 64;
    return m;
}

/* Signed distance of a vertex to user clip plane i (eye space). */
static double user_dist(const fp_context *ctx, const fp_vertex *v, int i)
{
    const double *p = ctx->clip_plane[i];
    return p[0] * v->a[FP_VA_EYE] + p[1] * v->a[FP_VA_EYE + 1] +
           p[2] * v->a[FP_VA_EYE + 2] + p[3];
}

/* Clip mask bits 7.. of the enabled user clip planes. */
static unsigned user_clip_mask(const fp_context *ctx, const fp_vertex *v)
{
    unsigned m = 0, en = (ctx->enables / FP_EN_CLIP_PLANE0) & ((1u << FP_MAX_CLIP_PLANES) - 1);
    int i;
    for (i = 0; en; i++, en >>= 1)
        if ((en & 1) && !(user_dist(ctx, v, i) >= 0.0)) m |= 1u << (FP_CLIP_USER_BIT + i);
    return m;
}

/* Lit colour for one face; colour material replaces the tracked fields. */
static void light_face(const fp_context *ctx, int face, fp_vertex *out)
{
    const fp_derived *d = &ctx->derived;
    fp_material m = ctx->material[face];
    float n[3];
    float *lit = &out->a[face ? FP_VA_LIT1 : FP_VA_LIT0];
    if ((ctx->enables & FP_EN_COLOR_MATERIAL) &&
        (ctx->cm_face == FP_FRONT_AND_BACK ||
         ctx->cm_face == (face ? FP_BACK : FP_FRONT)))
        fp_material_track(&m, ctx->cm_mode, &out->a[FP_VA_COLOR]);
    n[0] = out->a[FP_VA_NORMAL + 0];
    n[1] = out->a[FP_VA_NORMAL + 1];
    n[2] = out->a[FP_VA_NORMAL + 2];
    if (face) { n[0] = -n[0]; n[1] = -n[1]; n[2] = -n[2]; }
    fp_light_eval(&d->lights, &m, n, &out->a[FP_VA_EYE], lit);
}

void fp_geom_lit_color(const fp_context *ctx, const fp_vertex *v, int face, float out[4])
{
    if (ctx->derived.lighting && !ctx->derived.vertex_lighting) {
        fp_vertex t = *v;   /* lit per pixel: the vertex's own lighting here */
        light_face(ctx, face, &t);
        memcpy(out, &t.a[face ? FP_VA_LIT1 : FP_VA_LIT0], 4 * sizeof(float));
    } else {
        memcpy(out, &v->a[face ? FP_VA_LIT1 : FP_VA_LIT0], 4 * sizeof(float));
    }
}

void fp_geom_vertex(fp_context *ctx, const float obj[4], const float normal[3],
                    const float color[4], fp_vertex *out)
{
    fp_geom_vertex_counted(ctx, obj, normal, color, out, &ctx->stats.zero_normals);
}

void fp_geom_vertex_counted(const fp_context *ctx, const float obj[4], const float normal[3],
                            const float color[4], fp_vertex *out, uint64_t *zero_normals)
{
    const fp_derived *d = &ctx->derived;
    const float *mv = ctx->modelview[ctx->mv_top];
    float eye[4];
    int k;

    xform4(d->mvp, obj, &out->a[FP_VA_CLIP]);
    xform4(mv, obj, eye);
    /* eye position divided by w, used by positional lights / local viewer */
    if (eye[3] != 0.0f && eye[3] != 1.0f) {
        eye[0] /= eye[3]; eye[1] /= eye[3]; eye[2] /= eye[3];
    }
    out->a[FP_VA_EYE + 0] = eye[0];
    out->a[FP_VA_EYE + 1] = eye[1];
    out->a[FP_VA_EYE + 2] = eye[2];
    {
        const float *nm = d->normal_matrix;
        float nx = nm[0] * normal[0] + nm[3] * normal[1] + nm[6] * normal[2];
        float ny = nm[1] * normal[0] + nm[4] * normal[1] + nm[7] * normal[2];
        float nz = nm[2] * normal[0] + nm[5] * normal[1] + nm[8] * normal[2];
        /* length in double: the float square of a 1e20 normal overflows */
        double l2 = (double)nx * nx + (double)ny * ny + (double)nz * nz;
        if (l2 == 0.0) {
            (*zero_normals)++;
        } else if (ctx->enables & FP_EN_NORMALIZE) {
            double s = 1.0 / sqrt(l2);
            nx = (float)(nx * s); ny = (float)(ny * s); nz = (float)(nz * s);
        }
        out->a[FP_VA_NORMAL + 0] = nx;
        out->a[FP_VA_NORMAL + 1] = ny;
        out->a[FP_VA_NORMAL + 2] = nz;
    }
    for (k = 0; k < 4; k++)
        out->a[FP_VA_COLOR + k] = clampf01(color[k]);

    out->bad = 0;
    for (k = 0; k < FP_VA_LIT0; k++)
        if (!isfinite(out->a[k])) { out->bad = 1; break; }

    if (d->vertex_lighting && !out->bad) {
        light_face(ctx, 0, out);
        if (d->two_side) light_face(ctx, 1, out);
        else memcpy(&out->a[FP_VA_LIT1], &out->a[FP_VA_LIT0], 4 * sizeof(float));
    } else {
        memcpy(&out->a[FP_VA_LIT0], &out->a[FP_VA_COLOR], 4 * sizeof(float));
        memcpy(&out->a[FP_VA_LIT1], &out->a[FP_VA_COLOR], 4 * sizeof(float));
    }
    out->clipmask = clip_mask(&out->a[FP_VA_CLIP]);
    if (ctx->enables & FP_EN_CLIP_USER) out->clipmask |= user_clip_mask(ctx, out);
    out->win = 0;
}

void fp_geom_vertices(const fp_context *ctx, const fp_vertex_arrays *va, int lo, int hi,
                      fp_vertex *out, uint64_t *zero_normals)
{
    int i;
    for (i = lo; i < hi; i++) {
        float obj[4];
        obj[0] = va->positions[3 * i]; obj[1] = va->positions[3 * i + 1];
        obj[2] = va->positions[3 * i + 2]; obj[3] = 1.0f;
        fp_geom_vertex_counted(ctx, obj, va->normals ? va->normals + 3 * i : ctx->cur_normal,
                               va->colors ? va->colors + 4 * i : ctx->cur_color, &out[i],
                               zero_normals);
        fp_geom_vertex_window(ctx, &out[i]);
        out[i].edge = va->edges ? va->edges[i] != 0 : ctx->edge_flag;
    }
}

/* ---- primitive assembly -------------------------------------------------- */

void fp_assembler_reset(fp_assembler *as)
{
    as->count = 0;
    as->first = 0;
}

static const fp_vertex *vtx(const fp_assembler *as, long k)
{
    return k == 0 ? as->first : as->ring[k & 3];
}

void fp_assemble(fp_context *ctx, fp_enum mode, const fp_vertex *v)
{
    fp_assembler *as = &ctx->asm_state;
    long k = as->count++;
    as->ring[k & 3] = v;
    if (k == 0) as->first = v;
    if (ctx->poly_unfilled && mode >= FP_TRIANGLES) {   /* polymode.c */
        fp_assemble_unfilled(ctx, mode, k);
        return;
    }

    switch (mode) {
    case FP_TRIANGLES:
        if (k % 3 == 2)
            fp_geom_triangle(ctx, vtx(as, k - 2), vtx(as, k - 1), v, v);
        break;
    case FP_TRIANGLE_STRIP:
        if (k >= 2) {
            if ((k & 1) == 0)
                fp_geom_triangle(ctx, vtx(as, k - 2), vtx(as, k - 1), v, v);
            else
                fp_geom_triangle(ctx, vtx(as, k - 1), vtx(as, k - 2), v, v);
        }
        break;
    case FP_TRIANGLE_FAN:
        if (k >= 2) fp_geom_triangle(ctx, as->first, vtx(as, k - 1), v, v);
        break;
    case FP_POLYGON:
        if (k >= 2) fp_geom_triangle(ctx, as->first, vtx(as, k - 1), v, as->first);
        break;
    case FP_QUADS:
        if (k % 4 == 3) {
            const fp_vertex *q0 = vtx(as, k - 3), *q1 = vtx(as, k - 2),
                            *q2 = vtx(as, k - 1);
            /* the diagonal Mesa (llvmpipe's draw module) takes: 0-2 for
             * a quad inside the view volume, 1-3 for one that needs
             * clipping (its clipping path decomposes quads that way), and
             * in feedback (fp_feedback) for every quad; measured by
             * tests/gl (gl_primitives, gl_fog, gl_select) */
            if ((q0->clipmask | q1->clipmask | q2->clipmask | v->clipmask) || ctx->feedback_fn) {
                fp_geom_triangle(ctx, q0, q1, v, v);
                fp_geom_triangle(ctx, q1, q2, v, v);
            } else {
                fp_geom_triangle(ctx, q0, q1, q2, v);
                fp_geom_triangle(ctx, q0, q2, v, v);
            }
        }
        break;
    case FP_QUAD_STRIP:
        if (k >= 3 && (k & 1)) {
            const fp_vertex *q0 = vtx(as, k - 3), *q1 = vtx(as, k - 2),
                            *q3 = vtx(as, k - 1);
            fp_geom_triangle(ctx, q0, q1, v, v);
            fp_geom_triangle(ctx, q0, v, q3, v);
        }
        break;
    case FP_POINTS:
        fp_geom_point(ctx, v);
        break;
    case FP_LINES:
        if (k & 1) fp_geom_line(ctx, vtx(as, k - 1), v, v);
        break;
    case FP_LINE_STRIP:
    case FP_LINE_LOOP:
        if (k >= 1) fp_geom_line(ctx, vtx(as, k - 1), v, v);
        break;
    default:
        break;
    }
}

/* GL_LINE_LOOP: the closing line from the last vertex to the first. */
void fp_assemble_close(fp_context *ctx)
{
    fp_assembler *as = &ctx->asm_state;
    if (as->count >= 2)
        fp_geom_line(ctx, vtx(as, as->count - 1), as->first, as->first);
}

/* ---- clipping and viewport ------------------------------------------------ */

#define FP_CLIP_MAX 32   /* 3 vertices + at most 2 per plane (6 + 8 user) */

double fp_geom_plane_dist(const fp_context *ctx, const fp_vertex *v, int plane)
{
    const double c[4] = { v->a[FP_VA_CLIP], v->a[FP_VA_CLIP + 1],
                          v->a[FP_VA_CLIP + 2], v->a[FP_VA_CLIP + 3] };
    if (plane >= FP_CLIP_USER_BIT) return user_dist(ctx, v, plane - FP_CLIP_USER_BIT);
    switch (plane) {
    case 0:  return c[3] + c[0];
    case 1:  return c[3] - c[0];
    case 2:  return c[3] + c[1];
    case 3:  return c[3] - c[1];
    case 4:  return c[3] + c[2];
    default: return c[3] - c[2];
    }
}

/* New vertex on edge (in, out), computed from the inside end, in double:
 * with huge clip coordinates the float plane distances w +- x cancel.  The
 * clipped coordinate is then set exactly onto the plane. */
static void clip_lerp(const fp_vertex *in, const fp_vertex *out, double din,
                      double dout, int plane, fp_vertex *r)
{
    double t = din / (din - dout);
    float *c = &r->a[FP_VA_CLIP];
    int k;
    for (k = 0; k < FP_VA_COUNT; k++)
        r->a[k] = (float)(in->a[k] + t * ((double)out->a[k] - in->a[k]));
    if (plane < 6) c[plane >> 1] = (plane & 1) ? c[3] : -c[3];
    r->bad = 0;
    r->clipmask = 0;
    r->win = 0;
}

/* The viewport and depth-range transform of clip coordinates c in double:
 * window x, y (pixels) and z in out; returns 1 / w.  The one formula of
 * to_window, fp_geom_window_exact and fp_raster_position. */
static inline double window_d(const fp_context *ctx, const float c[4], double out[3])
{
    double iw = 1.0 / (double)c[3];
    out[0] = ctx->vp_x + ((double)c[0] * iw + 1.0) * 0.5 * ctx->vp_w;
    out[1] = ctx->vp_y + ((double)c[1] * iw + 1.0) * 0.5 * ctx->vp_h;
    out[2] = ctx->depth_near + ((double)c[2] * iw + 1.0) * 0.5 * (ctx->depth_far - ctx->depth_near);
    return iw;
}

static void to_window(const fp_context *ctx, const fp_vertex *v, fp_wvert *w)
{
    double p[3];
    double iw = window_d(ctx, &v->a[FP_VA_CLIP], p);
    w->x = (int32_t)fp_rint(p[0] * 256.0);   /* within +-2^24: clipped */
    w->y = (int32_t)fp_rint(p[1] * 256.0);
    w->z = p[2] < 0.0 ? 0.0 : (p[2] > 1.0 ? 1.0 : p[2]);
    w->invw = iw;
    w->v = v;
}

void fp_geom_vertex_window(const fp_context *ctx, fp_vertex *v)
{
    fp_wvert w;
    v->win = 0;
    if (v->clipmask || v->bad) return;
    to_window(ctx, v, &w);
    v->wx = w.x; v->wy = w.y; v->wz = w.z; v->wiw = w.invw;
    v->win = 1;
}

/* The window transform of an unclipped vertex: cached or computed. */
static void window_of(const fp_context *ctx, const fp_vertex *v, fp_wvert *w)
{
    if (v->win) {
        w->x = v->wx; w->y = v->wy; w->z = v->wz; w->invw = v->wiw;
        w->v = v;
    } else {
        to_window(ctx, v, w);
    }
}

static void clip_and_draw(const fp_context *ctx, const fp_vertex *a,
                          const fp_vertex *b, const fp_vertex *c,
                          const fp_vertex *prov, fp_frame_stats *st,
                          fp_geom_emit_fn emit, void *arg)
{
    fp_vertex tmp[FP_CLIP_MAX];
    const fp_vertex *buf0[FP_CLIP_MAX], *buf1[FP_CLIP_MAX];
    const fp_vertex **in = buf0, **out = buf1;
    int n = 3, ntmp = 0, plane, i;
    unsigned all = a->clipmask | b->clipmask | c->clipmask;

    in[0] = a; in[1] = b; in[2] = c;
    for (plane = 0; plane < FP_CLIP_USER_BIT + FP_MAX_CLIP_PLANES; plane++) {
        int m = 0;
        if (plane == 6 || !(all & (1u << plane))) continue;   /* 6: w <= 0 */
        for (i = 0; i < n; i++) {
            const fp_vertex *p = in[i], *q = in[(i + 1) % n];
            double dp = fp_geom_plane_dist(ctx, p, plane), dq = fp_geom_plane_dist(ctx, q, plane);
            int pin = dp >= 0.0, qin = dq >= 0.0;
            if (pin) out[m++] = p;
            if (pin != qin && ntmp < FP_CLIP_MAX && m < FP_CLIP_MAX) {
                if (pin) clip_lerp(p, q, dp, dq, plane, &tmp[ntmp]);
                else     clip_lerp(q, p, dq, dp, plane, &tmp[ntmp]);
                out[m++] = &tmp[ntmp++];
            }
        }
        { const fp_vertex **s = in; in = out; out = s; }
        n = m;
        if (n < 3) { st->triangles_outside++; return; }
    }
    {
        fp_wvert w[FP_CLIP_MAX];
        for (i = 0; i < n; i++) {
            if (!(in[i]->a[FP_VA_CLIP + 3] > 0.0f)) {   /* only degenerate */
                st->triangles_outside++;
                return;
            }
            to_window(ctx, in[i], &w[i]);
        }
        /* a fan around the first vertex; in feedback (fp_feedback) with
         * the first vertex last, as Mesa's clipper gives it (gl_select) */
        for (i = 1; i + 1 < n; i++)
            if (ctx->feedback_fn) emit(arg, &w[i], &w[i + 1], &w[0], prov);
            else emit(arg, &w[0], &w[i], &w[i + 1], prov);
    }
}

/* Inlined into both entries below, so that the one-thread path calls its
 * raster entry directly. */
static inline int triangle(const fp_context *ctx, const fp_vertex *a, const fp_vertex *b,
                           const fp_vertex *c, const fp_vertex *prov, fp_frame_stats *st,
                           fp_geom_emit_fn emit, void *arg)
{
    st->triangles_in++;
    if (a->bad || b->bad || c->bad) {
        st->triangles_dropped++;
        return -1;
    }
    if (a->clipmask & b->clipmask & c->clipmask) {
        st->triangles_outside++;
        return 0;
    }
    if ((a->clipmask | b->clipmask | c->clipmask) == 0) {
        fp_wvert w[3];
        window_of(ctx, a, &w[0]);
        window_of(ctx, b, &w[1]);
        window_of(ctx, c, &w[2]);
        emit(arg, &w[0], &w[1], &w[2], prov);
        return 0;
    }
    st->triangles_clipped++;
    clip_and_draw(ctx, a, b, c, prov, st, emit, arg);
    return 0;
}

int fp_geom_triangle_emit(const fp_context *ctx, const fp_vertex *a, const fp_vertex *b,
                          const fp_vertex *c, const fp_vertex *prov, fp_frame_stats *st,
                          fp_geom_emit_fn emit, void *arg)
{
    return triangle(ctx, a, b, c, prov, st, emit, arg);
}

/* fp_geom_triangle's emitter: the raster entry validate chose. */
static void emit_raster(void *arg, const fp_wvert *a, const fp_wvert *b,
                        const fp_wvert *c, const fp_vertex *prov)
{
    fp_context *ctx = (fp_context *)arg;
    ctx->derived.raster(ctx, a, b, c, prov);
}

void fp_geom_triangle(fp_context *ctx, const fp_vertex *a, const fp_vertex *b,
                      const fp_vertex *c, const fp_vertex *prov)
{
    if (triangle(ctx, a, b, c, prov, &ctx->stats, emit_raster, ctx) != 0)
        fp_set_error(ctx, FP_INVALID_VALUE,
                     "non-finite vertex coordinate or attribute: triangle dropped");
}

void fp_geom_window_exact(const fp_context *ctx, const fp_vertex *v, double out[3])
{
    window_d(ctx, &v->a[FP_VA_CLIP], out);
}

/* The window transform, for the point and line stage (lines.c). */
void fp_geom_window(fp_context *ctx, const fp_vertex *v, fp_wvert *w)
{
    to_window(ctx, v, w);
}

/* ---- raster position (GL 1.1 sec. 2.12; fastphong.h) ---------------------- */
void fp_raster_position(fp_context *ctx, const float obj[4], const float normal[3],
                        const float color[4], fp_raster_pos *out)
{
    fp_vertex v;
    const float *c = &v.a[FP_VA_CLIP];
    float eye[4];
    OUTSIDE_BEGIN(ctx, "fp_raster_position");
    if (!obj || !normal || !color || !out) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_raster_position: NULL argument");
        return;
    }
    fp_validate(ctx);
    /* the vertex transform of every vertex; lit below in any shade model */
    fp_geom_vertex_counted(ctx, obj, normal, color, &v, &ctx->stats.zero_normals);
    out->valid = 0;
    if (v.bad || v.clipmask) return;
    if (ctx->derived.lighting) light_face(ctx, 0, &v);
    else memcpy(&v.a[FP_VA_LIT0], &v.a[FP_VA_COLOR], 4 * sizeof(float));
    out->valid = 1;
    window_d(ctx, c, out->window);
    out->window[3] = c[3];
    /* of the eye coordinates as transformed, not divided by their w (Mesa) */
    xform4(ctx->modelview[ctx->mv_top], obj, eye);
    out->distance = (float)sqrt((double)eye[0] * eye[0] + (double)eye[1] * eye[1] +
                                (double)eye[2] * eye[2]);
    memcpy(out->color, &v.a[FP_VA_LIT0], sizeof out->color);
}
