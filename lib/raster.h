/*
 * raster.h - the rasterizer's driver (raster.c): window-space triangles
 * from the geometry stage through set-up, the function unit's set-up, a
 * traversal and the span functions, drawn at once (one thread, or with the
 * cycle model) or binned into screen tiles and drawn by a thread pool when
 * the pixels are needed.
 */
#ifndef FP_RASTER_H
#define FP_RASTER_H

struct fp_context;
struct fp_wvert;
struct fp_vertex;
struct fp_raster;

typedef void (*fp_raster_fn)(struct fp_context *ctx, const struct fp_wvert *a,
                             const struct fp_wvert *b, const struct fp_wvert *c,
                             const struct fp_vertex *provoking);

/* Draws the triangle now, on the calling thread. */
void fp_raster_now(struct fp_context *ctx, const struct fp_wvert *a,
                   const struct fp_wvert *b, const struct fp_wvert *c,
                   const struct fp_vertex *provoking);
/* One thread: draws the triangle now (fp_raster_now), or queues it
 * (fp_raster_queue) when it is large or the queue already holds one, so
 * that large triangles are drawn tile by tile at the flush (raster.c). */
void fp_raster_one(struct fp_context *ctx, const struct fp_wvert *a,
                   const struct fp_wvert *b, const struct fp_wvert *c,
                   const struct fp_vertex *provoking);
/* The triangle to fp_feedback's sink, culled as set-up would (feedback.c). */
void fp_raster_feedback(struct fp_context *ctx, const struct fp_wvert *a,
                        const struct fp_wvert *b, const struct fp_wvert *c,
                        const struct fp_vertex *provoking);
/* Queues the triangle (its vertices are copied) for fp_raster_flush. */
void fp_raster_queue(struct fp_context *ctx, const struct fp_wvert *a,
                     const struct fp_wvert *b, const struct fp_wvert *c,
                     const struct fp_vertex *provoking);
/* Draws every queued triangle, in submission order per pixel; their
 * statistics are complete afterwards.  Cheap when nothing is queued. */
void fp_raster_flush(struct fp_context *ctx);
/* Runs fn(arg, k, n) once for each slice k = 0..n-1 (n: 4 per thread of
 * the pool, at most FP_MAX_THREADS), each on whichever worker is free (the
 * calling thread among them; a slice runs on one thread), and returns 1; returns 0, running
 * nothing, when there is no pool to use (one thread, the cycle model, a
 * flush in progress, no memory): the caller then does the work itself.
 * The queue must be empty (nothing is queued between drawing calls). */
int fp_raster_parallel(struct fp_context *ctx, void (*fn)(void *arg, int k, int n), void *arg);
/* Draws count vertices of an indexed call (vb: the call's nvertices vertices, each
 * transformed, lit and given its window position; indices: NULL for
 * 0..count-1) as mode's triangles on the pool: assembly, clipping, set-up
 * and binning in parallel per batch of triangles, then the tiles; counts
 * and errors as fp_assemble would give.  Returns 0, doing nothing, when
 * the pool is not used (one thread, the cycle model, fragment
 * operations, unfilled polygons, a mode other than triangles, strips,
 * fans and polygons, a flush in progress, no memory). */
int fp_raster_draw_indexed(struct fp_context *ctx, unsigned mode, const struct fp_vertex *vb,
                           long nvertices, long count, const unsigned *indices);
/* Default thread count: FASTPHONG_THREADS, else the online cores. */
int fp_raster_default_threads(void);
/* Online cores (at least 1, at most FP_MAX_THREADS). */
int fp_raster_cores(void);
void fp_raster_destroy(struct fp_raster *r);

#endif
