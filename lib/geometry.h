/*
 * geometry.h - the geometry stage: vertex transform and lighting, primitive
 * assembly, homogeneous clipping, perspective divide and viewport.
 */
#ifndef FP_GEOMETRY_H
#define FP_GEOMETRY_H

#include "fastphong.h"
#include "lighting.h"

/* Vertex attributes as one float array, so clipping interpolates them all
 * with one loop.  All are interpolated linearly in clip space, which is
 * linear in object space and therefore correct for every attribute.      */
enum {
    FP_VA_CLIP   = 0,   /* x y z w clip coordinates                    */
    FP_VA_EYE    = 4,   /* x y z eye-space position                   */
    FP_VA_NORMAL = 7,   /* eye-space normal (unit if FP_NORMALIZE)    */
    FP_VA_COLOR  = 10,  /* current colour, clamped to [0,1]           */
    FP_VA_LIT0   = 14,  /* lit colour, front face (flat, Gouraud)      */
    FP_VA_LIT1   = 18,  /* lit colour, back face (two-sided lighting)  */
    FP_VA_COUNT  = 22
};

#define FP_CLIP_USER_BIT 7   /* clip mask bit of user clip plane 0 */

typedef struct fp_vertex {
    float a[FP_VA_COUNT];
    unsigned clipmask;     /* bit k: outside clip plane k (0..5 the view
                              volume, 6 w <= 0, 7 + i user plane i) */
    int bad;               /* a coordinate or attribute was not finite */
    int edge;              /* GL edge flag: the polygon edge that starts at
                              this vertex is a boundary edge (polymode.c) */
    int win;               /* wx..wiw hold the window transform (below) */
    int32_t wx, wy;        /* fp_geom_vertex_window: fp_wvert's x, y, z, */
    double wz, wiw;        /* invw, computed once per vertex             */
} fp_vertex;

/* Primitive assembly: vertex k of the current primitive arrives; triangles
 * are emitted as GL defines them for each mode. */
typedef struct fp_assembler {
    fp_vertex store[4], first_store;
    const fp_vertex *ring[4];
    const fp_vertex *first;
    long count;
} fp_assembler;


struct fp_context;

/* Transform and light one vertex (object coordinates, w). */
void fp_geom_vertex(struct fp_context *ctx, const float obj[4],
                    const float normal[3], const float color[4],
                    fp_vertex *out);
/* The same, counting zero normals into *zero_normals instead of the
 * context's statistics, and reading the context only: safe on several
 * threads at once (fp_draw_elements' parallel vertex phase). */
void fp_geom_vertex_counted(const struct fp_context *ctx, const float obj[4],
                            const float normal[3], const float color[4],
                            fp_vertex *out, uint64_t *zero_normals);

/* The vertex arrays of one fp_draw_elements call: positions (x y z, w 1),
 * normals (x y z) and colours (RGBA), or NULL for the current normal or
 * colour; edge flags, or NULL for the current flag. */
typedef struct fp_vertex_arrays {
    const float *positions, *normals, *colors;
    const unsigned char *edges;
} fp_vertex_arrays;

/* Vertices lo..hi-1 of the arrays into out[lo..hi-1]: each as
 * fp_geom_vertex_counted, then fp_geom_vertex_window, and its edge flag;
 * zero normals counted into *zero_normals.  Reads the context only (safe
 * on several threads).  fp_geom_vertices is the scalar form, every state;
 * validate picks it or a SIMD twin (simd.h's fp_simd_vertices) into
 * derived.vertices, which gives the same bits in the states it takes. */
typedef void (*fp_vertices_fn)(const struct fp_context *ctx, const fp_vertex_arrays *va,
                               int lo, int hi, fp_vertex *out, uint64_t *zero_normals);
void fp_geom_vertices(const struct fp_context *ctx, const fp_vertex_arrays *va, int lo,
                      int hi, fp_vertex *out, uint64_t *zero_normals);

/* Computes the window transform of an unclipped vertex (clipmask 0) once,
 * into v->wx..wiw (v->win = 1), so that every triangle using the vertex
 * takes it from there; a vertex with a clip bit keeps win = 0.  Reads the
 * context only (safe on several threads).  The cache is valid for the
 * viewport and depth range of one drawing call. */
void fp_geom_vertex_window(const struct fp_context *ctx, fp_vertex *v);

void fp_assembler_reset(fp_assembler *as);
/* Feed vertex number as->count of the primitive (pointer must stay valid
 * until the primitive ends; immediate mode copies it into as->store). */
void fp_assemble(struct fp_context *ctx, fp_enum mode, const fp_vertex *v);

/* One triangle into the geometry back end: clip, project, set up. */
void fp_geom_triangle(struct fp_context *ctx, const fp_vertex *a,
                      const fp_vertex *b, const fp_vertex *c,
                      const fp_vertex *provoking);

/* The same for any thread: clips and projects the triangle and hands each
 * window-space triangle to emit(arg, ...); counts into *st (triangles_in,
 * _dropped, _outside, _clipped); reads the context only.  Returns -1 when
 * a vertex is not finite (the triangle is dropped and counted; the caller
 * reports the error), else 0. */
struct fp_wvert;
typedef void (*fp_geom_emit_fn)(void *arg, const struct fp_wvert *a, const struct fp_wvert *b,
                                const struct fp_wvert *c, const fp_vertex *provoking);
int fp_geom_triangle_emit(const struct fp_context *ctx, const fp_vertex *a,
                          const fp_vertex *b, const fp_vertex *c, const fp_vertex *provoking,
                          fp_frame_stats *st, fp_geom_emit_fn emit, void *arg);

/* Signed distance of v to clip plane k of the clip mask (inside >= 0). */
double fp_geom_plane_dist(const struct fp_context *ctx, const fp_vertex *v, int plane);

/* The window transform of a vertex with w > 0 (lines, points, polygon
 * offset of unfilled polygons). */
void fp_geom_window(struct fp_context *ctx, const fp_vertex *v, struct fp_wvert *w);

/* The window position of v (w > 0) in double, neither snapped to the
 * 1/256 grid nor clamped: finite wherever v is (feedback.c, and the
 * polygon offset of a face drawn as lines or points with a vertex outside
 * the view, polymode.c, where the snapped transform could overflow). */
void fp_geom_window_exact(const struct fp_context *ctx, const fp_vertex *v, double out[3]);

/* v's lit colour of face (0 front, 1 back) as vertex lighting gives it,
 * lit here when the state lights per pixel. */
void fp_geom_lit_color(const struct fp_context *ctx, const fp_vertex *v, int face, float out[4]);

/* A clipped point or line (w > 0) to fp_feedback's sink (feedback.c). */
void fp_feedback_point(struct fp_context *ctx, const fp_vertex *v);
void fp_feedback_line(struct fp_context *ctx, const fp_vertex *a, const fp_vertex *b, int reset);

/* Points and lines (lines.c); GL_LINE_LOOP's closing line at fp_end. */
void fp_geom_point(struct fp_context *ctx, const fp_vertex *v);
void fp_geom_line(struct fp_context *ctx, const fp_vertex *a, const fp_vertex *b,
                  const fp_vertex *provoking);
/* The same with every fragment's window depth moved by zoff (before the
 * clamp to [0,1]): a polygon's edges and vertices under polygon offset
 * (polymode.c). */
void fp_geom_point_offset(struct fp_context *ctx, const fp_vertex *v, double zoff);
void fp_geom_line_offset(struct fp_context *ctx, const fp_vertex *a, const fp_vertex *b,
                         const fp_vertex *provoking, double zoff);
void fp_assemble_close(struct fp_context *ctx);

#endif
