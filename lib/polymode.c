/*
 * polymode.c - polygon modes (GL 1.1 sec. 3.5.4): polygons drawn as their
 * edges (FP_LINE) or their vertices (FP_POINT), per face.
 *
 * While a face's mode is not FP_FILL, primitive assembly (geometry.c)
 * hands polygon vertices here instead of emitting filled triangles.  The
 * triangles are those of fp_assemble with GL's edge flags: a quad's
 * diagonal and a polygon's inner fan edges are not edges.  Per triangle:
 *   facing  the sign of the homogeneous determinant of the clip (x, y, w)
 *           of its vertices, which equals the window-space orientation's
 *           when every w > 0 and stays defined when the triangle crosses
 *           w = 0; fp_front_face flips it.  Zero area: dropped.
 *   culling as for filled triangles (fp_cull_face), before the mode.
 *   edges   a triangle's edges are those of its primitive (above); of
 *           FP_TRIANGLES, FP_QUADS and FP_POLYGON only those whose first
 *           vertex (in the order given) carries the edge flag
 *           (fp_edge_flag; GL 1.1 sec. 2.6.2; strips and fans ignore it).
 *   clipping as Mesa's (llvmpipe's draw module, which follows NVIDIA):
 *           against the view volume each edge is clipped as a line, so
 *           no edge along its planes is drawn.  A triangle crossing an
 *           enabled user clip plane (FP_LINE and FP_POINT), or the near
 *           or far plane (FP_POINT; then also the x and y planes it
 *           crosses), is clipped as a polygon first
 *           (Sutherland-Hodgman, planes in clip mask order), each vertex
 *           carrying the flag of the edge that starts at it: the vertex
 *           where the polygon leaves a user plane starts an edge along
 *           the plane, drawn (GL 1.1 sec. 2.11: edges introduced by
 *           clipping are boundary edges); where it leaves the near or far
 *           plane, an edge that is not; where it comes back in, the rest
 *           of the cut edge, with that edge's flag.  The polygon's edges
 *           (FP_LINE, in polygon order) or flagged vertices (FP_POINT)
 *           are then drawn as above.
 *   drawing FP_FILL: the filled triangle (geometry, setup as usual);
 *           FP_LINE: each edge as a line (lines.c: clipped, width 1), in
 *           Mesa's order (c-a, a-b, b-c) and direction; FP_POINT: the
 *           first vertex of each edge as a point.  Flat shading gives
 *           every line and point the polygon's provoking vertex's colour
 *           (GL, and Mesa), a back face with two-sided lighting its back
 *           colours.
 * Polygon offset: with FP_POLYGON_OFFSET_LINE (POINT) enabled, a face
 * drawn as lines (points) has every fragment's window depth moved by
 *   o = factor * max(|dz/dx|, |dz/dy|) + units * r
 * as offset.c moves a filled triangle's, dz/dx and dz/dy the gradient of
 * the triangle's plane in window space (window x, y in pixels, z in
 * [0,1]), r = 1/(2^32-1), each edge of a polygon taking the offset of the
 * triangle it is drawn for (Mesa: the same, before its unfilled stage).
 * The gradient is taken from the window positions of the three vertices
 * (snapped as set-up's when all are inside the view, in double when one is
 * outside, where the snapped transform's range ends), so it needs every
 * w > 0; a triangle with a vertex at or behind the eye, or one whose
 * gradient overflows, gets the units term only.  FP_POLYGON_OFFSET_FILL does not move them.
 */
#include "context.h"
#include <math.h>
#include <string.h>

/* The polygon offset of triangle a, b, c in window depth ([0,1]) units. */
static double unfilled_offset(fp_context *ctx, const fp_vertex *a, const fp_vertex *b,
                              const fp_vertex *c)
{
    const double r = 1.0 / 4294967295.0;
    double m = 0.0;
    if (a->a[FP_VA_CLIP + 3] > 0.0f && b->a[FP_VA_CLIP + 3] > 0.0f &&
        c->a[FP_VA_CLIP + 3] > 0.0f) {
        double x1, y1, z1, x2, y2, z2, det;
        if (!(a->clipmask | b->clipmask | c->clipmask)) {
            /* inside the view: the snapped positions, as set-up sees them */
            fp_wvert w0, w1, w2;
            fp_geom_window(ctx, a, &w0);
            fp_geom_window(ctx, b, &w1);
            fp_geom_window(ctx, c, &w2);
            x1 = (w1.x - w0.x) / 256.0; y1 = (w1.y - w0.y) / 256.0; z1 = w1.z - w0.z;
            x2 = (w2.x - w0.x) / 256.0; y2 = (w2.y - w0.y) / 256.0; z2 = w2.z - w0.z;
        } else {
            /* a vertex outside: its window position may be far beyond the
             * snapped grid's range (w near 0), so in double */
            double p0[3], p1[3], p2[3];
            fp_geom_window_exact(ctx, a, p0);
            fp_geom_window_exact(ctx, b, p1);
            fp_geom_window_exact(ctx, c, p2);
            x1 = p1[0] - p0[0]; y1 = p1[1] - p0[1]; z1 = p1[2] - p0[2];
            x2 = p2[0] - p0[0]; y2 = p2[1] - p0[1]; z2 = p2[2] - p0[2];
        }
        det = x1 * y2 - x2 * y1;
        if (det != 0.0) {
            double gx = fabs((z1 * y2 - z2 * y1) / det), gy = fabs((x1 * z2 - x2 * z1) / det);
            m = gx > gy ? gx : gy;
            if (!isfinite(m)) m = 0.0;   /* positions too far apart for doubles */
        }
    }
    return ctx->offset_factor * m + ctx->offset_units * r;
}

static int valid_mode(fp_enum m)
{
    return m == FP_POINT || m == FP_LINE || m == FP_FILL;
}

void fp_polygon_mode(fp_context *ctx, fp_enum face, fp_enum mode)
{
    OUTSIDE_BEGIN(ctx, "fp_polygon_mode");
    if (face != FP_FRONT && face != FP_BACK && face != FP_FRONT_AND_BACK) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_polygon_mode: bad face 0x%04x", face);
        return;
    }
    if (!valid_mode(mode)) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_polygon_mode: bad mode 0x%04x", mode);
        return;
    }
    if (face != FP_BACK) ctx->poly_mode[0] = mode;
    if (face != FP_FRONT) ctx->poly_mode[1] = mode;
    ctx->poly_unfilled = ctx->poly_mode[0] != FP_FILL || ctx->poly_mode[1] != FP_FILL;
    ctx->dirty |= FP_DIRTY_RASTER;   /* derived.raster (validate.c) */
}

/* The planes a triangle drawn in mode m is clipped against as a polygon:
 * the enabled user planes, and for points the near and far planes (bits
 * 4 and 5 of the clip mask). */
static unsigned poly_clip_planes(fp_enum m)
{
    unsigned user = ((1u << FP_MAX_CLIP_PLANES) - 1) << FP_CLIP_USER_BIT;
    return m == FP_POINT ? user | 0x30u : user;
}

#define POLY_MAX (3 + 2 * (2 + FP_MAX_CLIP_PLANES))

/* The clip mask of a vertex made by clipping, against the planes in
 * `planes` (those not yet clipped against) and the view volume's x and y
 * planes (bits 0-3: lines.c clips against them). */
static unsigned new_clipmask(const fp_context *ctx, const fp_vertex *v, unsigned planes)
{
    unsigned m = 0;
    int k;
    for (k = 0; k < FP_CLIP_USER_BIT + FP_MAX_CLIP_PLANES; k++) {
        if (k == 6 || (k > 3 && !(planes & (1u << k)))) continue;
        if (!(fp_geom_plane_dist(ctx, v, k) >= 0.0)) m |= 1u << k;
    }
    return m;
}

/* Draw triangle v[0..2] (flags: bit k the edge from v[k]) clipped as a
 * polygon against the planes in mask `planes`. */
static void clipped_unfilled(fp_context *ctx, const fp_vertex *const *v, unsigned flags,
                             unsigned planes, fp_enum mode, double zoff)
{
    fp_vertex store[2 * (2 + FP_MAX_CLIP_PLANES)];
    const fp_vertex *in[POLY_MAX + 1], *out[POLY_MAX + 1];
    int ein[POLY_MAX + 1], eout[POLY_MAX + 1];
    int n = 3, ns = 0, k, i;
    unsigned left = planes;
    for (k = 0; k < 3; k++) { in[k] = v[k]; ein[k] = (flags >> k) & 1; }
    for (k = 0; k < FP_CLIP_USER_BIT + FP_MAX_CLIP_PLANES && n >= 3; k++) {
        double dprev;
        int m = 0;
        if (!(planes & (1u << k))) continue;
        left &= ~(1u << k);
        in[n] = in[0];
        ein[n] = ein[0];
        dprev = fp_geom_plane_dist(ctx, in[0], k);
        for (i = 1; i <= n; i++) {
            double d = fp_geom_plane_dist(ctx, in[i], k);
            int cross = dprev >= 0.0 ? d < 0.0 : !(d < 0.0);
            if (dprev >= 0.0) { eout[m] = ein[i - 1]; out[m++] = in[i - 1]; }
            if (cross && ns < (int)(sizeof store / sizeof store[0])) {
                /* the new vertex from the inside end (as geometry.c) */
                const fp_vertex *pin = dprev >= 0.0 ? in[i - 1] : in[i];
                const fp_vertex *pout = dprev >= 0.0 ? in[i] : in[i - 1];
                double din = dprev >= 0.0 ? dprev : d, dout = dprev >= 0.0 ? d : dprev;
                double t = din / (din - dout);
                fp_vertex *r = &store[ns++];
                int j;
                for (j = 0; j < FP_VA_COUNT; j++)
                    r->a[j] = (float)(pin->a[j] + t * ((double)pout->a[j] - pin->a[j]));
                if (k < 6) r->a[FP_VA_CLIP + (k >> 1)] =
                               (k & 1) ? r->a[FP_VA_CLIP + 3] : -r->a[FP_VA_CLIP + 3];
                r->bad = 0;
                r->win = 0;
                r->edge = 1;
                r->clipmask = new_clipmask(ctx, r, left);
                /* leaving: an edge along the plane (drawn for a user
                 * plane); coming back in: the rest of the cut edge */
                eout[m] = d < 0.0 ? (k >= FP_CLIP_USER_BIT) : ein[i - 1];
                out[m++] = r;
            }
            dprev = d;
        }
        n = m;
        for (i = 0; i < n; i++) { in[i] = out[i]; ein[i] = eout[i]; }
    }
    if (n < 3) return;
    for (i = 0; i < n; i++) {
        if (!ein[i]) continue;
        if (mode == FP_LINE) fp_geom_line_offset(ctx, in[i], in[(i + 1) % n], in[0], zoff);
        else fp_geom_point_offset(ctx, in[i], zoff);
    }
}

/* Edge flags of a triangle a, b, c: bit 0 edge a-b, 1 b-c, 2 c-a;
 * E_ONLY: edges only, never the filled triangle (a polygon's closing
 * edge, whose triangle was drawn already). */
enum { E_AB = 1, E_BC = 2, E_CA = 4, E_ALL = 7, E_ONLY = 8 };

static void unfilled_triangle(fp_context *ctx, const fp_vertex *a, const fp_vertex *b,
                              const fp_vertex *c, const fp_vertex *prov, unsigned edges)
{
    const float *pa = &a->a[FP_VA_CLIP], *pb = &b->a[FP_VA_CLIP], *pc = &c->a[FP_VA_CLIP];
    double det, zoff;
    int front, face;
    fp_enum mode;
    fp_vertex back[3];
    const fp_vertex *v[3], *pv;
    ctx->stats.triangles_in += !(edges & E_ONLY);
    if (a->bad || b->bad || c->bad) {
        ctx->stats.triangles_dropped++;
        fp_set_error(ctx, FP_INVALID_VALUE,
                     "non-finite vertex coordinate or attribute: triangle dropped");
        return;
    }
    /* det [x y w] of the three clip vertices (rows a, b, c) */
    det = (double)pa[0] * ((double)pb[1] * pc[3] - (double)pc[1] * pb[3]) -
          (double)pa[1] * ((double)pb[0] * pc[3] - (double)pc[0] * pb[3]) +
          (double)pa[3] * ((double)pb[0] * pc[1] - (double)pc[0] * pb[1]);
    if (det == 0.0 || det != det) { ctx->stats.triangles_degenerate++; return; }
    front = (det > 0.0) == (ctx->front_face == FP_CCW);
    if ((ctx->enables & FP_EN_CULL) &&
        (ctx->cull_mode == FP_FRONT_AND_BACK || (ctx->cull_mode == FP_FRONT) == front)) {
        ctx->stats.triangles_culled++;
        return;
    }
    face = !front;
    mode = ctx->poly_mode[face];
    if (mode == FP_FILL) {
        ctx->stats.triangles_in--;   /* counted again there */
        if (edges & E_ONLY) return;
        fp_geom_triangle(ctx, a, b, c, prov);
        return;
    }
    v[0] = a; v[1] = b; v[2] = c;
    pv = prov;
    if ((face && ctx->derived.two_side) || ctx->shade_model == FP_FLAT) {
        /* lines and points draw LIT0: give them the back colours, and
         * in flat shading every point the provoking vertex's */
        int li = face && ctx->derived.two_side ? FP_VA_LIT1 : FP_VA_LIT0, k;
        for (k = 0; k < 3; k++) {
            back[k] = *v[k];
            memcpy(&back[k].a[FP_VA_LIT0],
                   &(ctx->shade_model == FP_FLAT ? prov : v[k])->a[li], 4 * sizeof(float));
            v[k] = &back[k];
        }
        pv = v[0];   /* flat: all three carry the provoking colour */
    }
    zoff = (ctx->enables & (mode == FP_LINE ? FP_EN_POLYGON_OFFSET_LINE
                                            : FP_EN_POLYGON_OFFSET_POINT))
               ? unfilled_offset(ctx, a, b, c) : 0.0;
    {
        unsigned any = a->clipmask | b->clipmask | c->clipmask;
        unsigned planes = any & poly_clip_planes(mode);
        /* a polygon clipped for those is clipped against its x and y
         * planes too (Mesa: inside its guard band only such a polygon is):
         * points where it comes back in */
        if (planes && mode == FP_POINT) planes |= any & 0x0fu;
        if (planes) {
            clipped_unfilled(ctx, v, edges & E_ALL, planes, mode, zoff);
            return;
        }
    }
    if (mode == FP_LINE) {
        if (edges & E_CA) fp_geom_line_offset(ctx, v[2], v[0], pv, zoff);
        if (edges & E_AB) fp_geom_line_offset(ctx, v[0], v[1], pv, zoff);
        if (edges & E_BC) fp_geom_line_offset(ctx, v[1], v[2], pv, zoff);
    } else {
        if (edges & E_AB) fp_geom_point_offset(ctx, v[0], zoff);
        if (edges & E_BC) fp_geom_point_offset(ctx, v[1], zoff);
        if (edges & E_CA) fp_geom_point_offset(ctx, v[2], zoff);
    }
}

static const fp_vertex *vtx(const fp_assembler *as, long k)
{
    return k == 0 ? as->first : as->ring[k & 3];
}

/* The edges of triangle a, b, c whose first vertex carries the edge flag
 * (independent triangles, quads and polygons). */
static unsigned flagged(const fp_vertex *a, const fp_vertex *b, const fp_vertex *c)
{
    return (a->edge ? E_AB : 0u) | (b->edge ? E_BC : 0u) | (c->edge ? E_CA : 0u) | E_ONLY;
}

void fp_assemble_unfilled(fp_context *ctx, fp_enum mode, long k)
{
    const fp_assembler *as = &ctx->asm_state;
    const fp_vertex *v = vtx(as, k);
    switch (mode) {
    case FP_TRIANGLES:
        if (k % 3 == 2) {
            const fp_vertex *a = vtx(as, k - 2), *b = vtx(as, k - 1);
            unfilled_triangle(ctx, a, b, v, v, E_ALL & flagged(a, b, v));
        }
        break;
    case FP_TRIANGLE_STRIP:
        if (k >= 2) {
            if ((k & 1) == 0) unfilled_triangle(ctx, vtx(as, k - 2), vtx(as, k - 1), v, v, E_ALL);
            else unfilled_triangle(ctx, vtx(as, k - 1), vtx(as, k - 2), v, v, E_ALL);
        }
        break;
    case FP_TRIANGLE_FAN:
        if (k >= 2) unfilled_triangle(ctx, as->first, vtx(as, k - 1), v, v, E_ALL);
        break;
    case FP_POLYGON:
        /* edges first-second, then each new one; the closing edge at the
         * end (fp_assemble_unfilled_close) */
        if (k >= 2) {
            const fp_vertex *b = vtx(as, k - 1);
            unfilled_triangle(ctx, as->first, b, v, as->first,
                              (E_BC | (k == 2 ? E_AB : 0)) & flagged(as->first, b, v));
        }
        break;
    case FP_QUADS:
        if (k % 4 == 3) {   /* the triangles of geometry.c, without the diagonal */
            const fp_vertex *q0 = vtx(as, k - 3), *q1 = vtx(as, k - 2), *q2 = vtx(as, k - 1);
            unfilled_triangle(ctx, q0, q1, v, v, (E_AB | E_CA) & flagged(q0, q1, v));
            unfilled_triangle(ctx, q1, q2, v, v, (E_AB | E_BC) & flagged(q1, q2, v));
        }
        break;
    case FP_QUAD_STRIP:
        if (k >= 3 && (k & 1)) {   /* q0 q1 v q3: edges q0-q1, q1-v, v-q3, q3-q0 */
            const fp_vertex *q0 = vtx(as, k - 3), *q1 = vtx(as, k - 2), *q3 = vtx(as, k - 1);
            unfilled_triangle(ctx, q0, q1, v, v, E_AB | E_BC);
            unfilled_triangle(ctx, q0, v, q3, v, E_BC | E_CA);
        }
        break;
    default:
        break;
    }
}

void fp_assemble_unfilled_close(fp_context *ctx, fp_enum mode)
{
    const fp_assembler *as = &ctx->asm_state;
    if (mode == FP_POLYGON && as->count >= 3) {
        const fp_vertex *b = vtx(as, as->count - 2), *c = vtx(as, as->count - 1);
        unfilled_triangle(ctx, as->first, b, c, as->first,
                          (E_CA | E_ONLY) & flagged(as->first, b, c));
    }
}
