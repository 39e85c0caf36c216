/*
 * raster.c - the rasterizer's driver, on top of the stages:
 *
 *   geometry -> [fp_raster_now | fp_raster_queue] -> setup (setup.c)
 *            -> function-unit set-up (funit.c) -> traversal (traverse.c)
 *            -> span function (funit.c) -> frame-buffer accessor
 *
 * Validate chooses once which entry geometry calls (ctx->derived.raster),
 * the traversal (derived.traverse) and the span functions (derived.span);
 * nothing here decides per triangle by state.
 *
 * One thread (or the cycle model on, which runs on the calling thread):
 * every triangle is drawn as it arrives, except (one thread, no cycle
 * model, no per-triangle callback) a large one, whose box covers
 * FP_LARGE_AREA pixels or more: it,
 * and every triangle after it until the next flush, go into the queue of
 * b. below, and the flush draws them tile by tile on the calling thread.
 * Large triangles over one another (full-screen layers, a floor under a
 * wall) are then drawn while a tile's colour and depth are in the cache,
 * instead of each streaming the whole buffer through memory.  One thread's
 * tiles are bands of whole rows (FP_BAND_BYTES of colour and depth), so a
 * row of a triangle stays one span: four flat layers of 2048x2048 (32 MB
 * of colour and depth) take 6.9-7.0 ms instead of 22-24 drawn as they
 * come, and 16.5 with 64 x 64 tiles (bench/frame --mode flat-large).
 * Small triangles, the usual mesh, are not queued: their set-up stays in
 * the cache as they are drawn.
 *
 * n threads, two ways in, the same two parallel steps after (the calling
 * thread is worker 0 of the pool):
 *   a. fp_draw_elements (fp_raster_draw_indexed): its vertices are
 *      already transformed and lit on the pool (immediate.c); triangles
 *      go in batches of FP_IBATCH, each cut into nchunks contiguous
 *      chunks (4 per thread).  A worker takes a chunk and does assembly
 *      (the mode's vertex numbers), clipping and the window transform
 *      (fp_geom_triangle_emit), then binning (below).  Batches are
 *      pipelined: one parallel phase bins batch i into one of two batch
 *      buffers and then takes tiles of batch i-1 from the other, so a call
 *      of B batches costs B + 1 hand-offs.
 *   b. every other triangle (fp_begin/fp_end, fp_draw_elements with
 *      quads or quad strips): the geometry stage calls
 *      fp_raster_queue, which copies the vertices into a queue of up to
 *      FP_BATCH.  A flush (fp_finish, reading a buffer, fp_clear,
 *      statistics, a state change the queued triangles depend on, or a
 *      full queue) sets up the queue's chunks, then draws the tiles.
 * The two steps:
 *   1. binning: each triangle goes into the per-tile lists of the FP_TILE
 *      x FP_TILE tiles its box overlaps, in its chunk's own output (so the
 *      lists of chunks 0..nchunks-1 concatenated are in submission order).
 *      The queue's triangles, and an indexed call's when a per-triangle
 *      callback wants a record of each, are set up here.  Otherwise
 *      (late set-up, bin_one) a triangle inside one tile is binned as
 *      geometry emitted it, and set up in step 2 by the worker that draws
 *      it, into a triangle that stays in its cache; one over several tiles
 *      is set up here, once.
 *   2. tiles: workers take tiles that hold triangles and traverse every
 *      triangle of the tile in order on its box clipped to the tile.  A
 *      triangle inside one tile is traversed in place; others on a copy,
 *      whose counts (with a callback) go to the worker's row of
 *      per-triangle counters.  Each worker also sums what it drew.
 * Then the calling thread delivers the statistics: with a per-triangle
 * callback, one record per triangle in submission order, its counts
 * summed over its tiles; without one, the workers' sums (the same frame
 * statistics, without a pass over the triangles).
 *
 * Phases (run_jobs): every work item (chunk, tile, slice of
 * fp_raster_parallel) is taken from a counter by whichever worker is free,
 * and the calling thread waits only for the workers that joined the
 * phase, so a worker the system has not scheduled (the machine is shared)
 * holds nothing up: the others do its share.  A worker waits awake for
 * about FP_SPIN pauses for the next phase before it sleeps on a condition
 * variable, since the next phase usually comes within microseconds and a
 * sleep and wake-up cost far more (with GCC or Clang atomics; elsewhere
 * the counters are under a mutex and nobody spins).  A flush of fewer
 * than FP_SERIAL_TRIS triangles is set up on the calling thread, and a
 * tile phase with one busy tile is drawn there: the same work items,
 * without a hand-off.
 *
 * Why the images are byte-identical for every thread count: registers are
 * exact integers at each position whatever the path (interp.h), so a
 * pixel's value does not depend on where a traversal starts; tiles do not
 * share pixels; within a tile triangles are drawn in submission order.
 * Visit counts of a triangle split over tiles differ from one traversal
 * of the whole box (each tile's traversal starts afresh); pixel counts
 * (covered, written and the rejection counts) are the same.
 */
#define _POSIX_C_SOURCE 200809L
#include "context.h"
#include "raster.h"
#include "setup.h"
#include "funit.h"
#include "pipeline.h"
#include <stdlib.h>
#include <string.h>
#include <stddef.h>
#ifndef _WIN32
#include <pthread.h>
#include <unistd.h>
#define FP_HAVE_THREADS 1
#endif
/* GCC and Clang: the phase's counters are atomics (a worker spins a little
 * before it sleeps); elsewhere they are under a mutex and nobody spins. */
#if defined(FP_HAVE_THREADS) && defined(__GNUC__)
#define FP_ATOMICS 1
#define fp_load(p) __atomic_load_n((p), __ATOMIC_ACQUIRE)
#define fp_store(p, v) __atomic_store_n((p), (v), __ATOMIC_RELEASE)
#if defined(__x86_64__) || defined(__i386__)
#define fp_pause() __builtin_ia32_pause()
#else
#define fp_pause() ((void)0)
#endif
#endif

#define FP_BATCH 2048   /* triangles queued before a flush */
#define FP_SPIN 1000    /* pauses (about 60 us) a worker waits awake for the
                           next hand-off before it sleeps */
#define FP_IBATCH 4096  /* triangles of an indexed call per batch */
#define FP_TILE_LOG2 6  /* tiles of 2^6 = 64 x 64 pixels (n threads) */
#define FP_TILE  (1 << FP_TILE_LOG2)
#define FP_BAND_BYTES (512 * 1024)   /* one thread: colour and depth of a band */
#define FP_MAX_CHUNKS 64 /* chunks of a batch, slices of fp_raster_parallel: 4
                           per thread, at most this (<= FP_MAX_THREADS) */
#define FP_SERIAL_TRIS 32  /* a flush of fewer triangles sets them up on the
                              calling thread alone */
#define FP_LARGE_AREA (4 * FP_TILE * FP_TILE)   /* one thread: a triangle whose
                              box covers this many pixels goes by tiles */

/* ---- statistics ----------------------------------------------------------- */

static void finish_stats(fp_context *ctx, fp_triangle_stats *st)
{
    fp_frame_stats *fs = &ctx->stats;
    st->triangle = fs->triangles_rasterized++;
    fs->visited += st->visited;
    fs->covered += st->covered;
    fs->depth_rejected += st->depth_rejected;
    fs->pixels_written += st->written;
    fs->alpha_rejected += st->alpha_rejected;
    fs->stencil_rejected += st->stencil_rejected;
    fs->stipple_rejected += st->stipple_rejected;
    fs->cycles += st->cycles;
    fs->cycles_unpipelined += st->cycles_unpipelined;
    if (ctx->tri_cb) ctx->tri_cb(ctx->tri_user, st);
}

/* The counts a traversal accumulates (the rest is set-up's). */
static void add_counts(fp_triangle_stats *d, const fp_triangle_stats *s)
{
    d->covered += s->covered;
    d->visited += s->visited;
    d->visited_outside += s->visited_outside;
    d->rows += s->rows;
    d->vertical_moves += s->vertical_moves;
    d->horizontal_moves += s->horizontal_moves;
    d->ref_outside += s->ref_outside;
    d->depth_rejected += s->depth_rejected;
    d->written += s->written;
    d->alpha_rejected += s->alpha_rejected;
    d->stencil_rejected += s->stencil_rejected;
    d->stipple_rejected += s->stipple_rejected;
}

static void clear_counts(fp_triangle_stats *s)
{
    s->covered = s->visited = s->visited_outside = s->rows = 0;
    s->vertical_moves = s->horizontal_moves = s->ref_outside = 0;
    s->depth_rejected = s->written = s->alpha_rejected = s->stencil_rejected = 0;
    s->stipple_rejected = 0;
}

static void add_setup_counts(fp_frame_stats *d, const fp_frame_stats *s)
{
    d->triangles_degenerate += s->triangles_degenerate;
    d->triangles_culled += s->triangles_culled;
    d->fastphong_fallbacks += s->fastphong_fallbacks;
    d->fastphong_small += s->fastphong_small;
}

/* ---- one triangle now ------------------------------------------------------ */

#if defined(__GNUC__)
#define FP_RASTER_INLINE inline __attribute__((always_inline))
#define FP_RASTER_NOINLINE __attribute__((noinline))
#else
#define FP_RASTER_INLINE inline
#define FP_RASTER_NOINLINE
#endif

/* fp_raster_now past the face test, with w counter-clockwise (inlined
 * into raster_ccw and raster_ccw_one).  may_queue (fp_raster_one): a
 * large triangle goes to the queue instead, as given (a, b, c), once
 * set-up has found its box (its set-up is done again there: a large
 * triangle's pixels cost far more). */
static FP_RASTER_INLINE void raster_ccw_body(fp_context *ctx, const fp_wvert *w0,
                                             const fp_wvert *w1, const fp_wvert *w2,
                                             int front, const fp_vertex *provoking,
                                             const fp_wvert *a, const fp_wvert *b,
                                             const fp_wvert *c, const int may_queue)
{
    fp_tri t;
    const fp_wvert *w[3];
    w[0] = w0; w[1] = w1; w[2] = w2;
    if (fp_setup_triangle_ccw(ctx, &t, w, ctx->derived.clip) == FP_SETUP_DRAW) {
        if (may_queue && (int64_t)(t.x1 - t.x0 + 1) * (t.y1 - t.y0 + 1) >= FP_LARGE_AREA) {
            fp_raster_queue(ctx, a, b, c, provoking);   /* set-up counted nothing */
            return;
        }
        fp_funit_setup(ctx, &t, w, front, provoking, &ctx->stats);
        if (ctx->fb.frag) fp_fragment_setup(ctx, &t, w);   /* fog coordinate */
        if (ctx->pm) {   /* the model's accessor follows the context's state */
            ctx->pm->fb.depth_func = ctx->fb.depth_func;
            ctx->pm->fb.depth_mask = ctx->fb.depth_mask;
        }
        ctx->derived.traverse(ctx, &t);
    }
    finish_stats(ctx, &t.st);
}

/* The body in its own function (a tail call), so that a culled triangle,
 * about half of a closed mesh's, costs neither its frame nor a call. */
static FP_RASTER_NOINLINE void raster_ccw(fp_context *ctx, const fp_wvert *w0,
                                          const fp_wvert *w1, const fp_wvert *w2, int front,
                                          const fp_vertex *provoking)
{
    raster_ccw_body(ctx, w0, w1, w2, front, provoking, NULL, NULL, NULL, 0);
}

static FP_RASTER_NOINLINE void raster_ccw_one(fp_context *ctx, const fp_wvert *w0,
                                              const fp_wvert *w1, const fp_wvert *w2,
                                              int front, const fp_vertex *provoking,
                                              const fp_wvert *a, const fp_wvert *b,
                                              const fp_wvert *c)
{
    raster_ccw_body(ctx, w0, w1, w2, front, provoking, a, b, c, 1);
}

void fp_raster_now(fp_context *ctx, const fp_wvert *a, const fp_wvert *b,
                   const fp_wvert *c, const fp_vertex *provoking)
{
    const fp_derived *d = &ctx->derived;
    int front;
    const int o = fp_setup_orient(d->cull, d->front_ccw, a, b, c, &front, &ctx->stats);
    if (o < 0) return;
    if (o) raster_ccw(ctx, a, b, c, front, provoking);
    else raster_ccw(ctx, a, c, b, front, provoking);
}

/* ---- the queue and the pool ----------------------------------------------- */

typedef struct fp_qtri {
    fp_wvert w[3];
    fp_vertex v[4];         /* the three vertices and the provoking one */
} fp_qtri;

typedef struct fp_bin { uint32_t *idx; int n, cap; } fp_bin;

/* Late set-up: a triangle as geometry emitted it, binned by its box; each
 * tile it overlaps sets it up and draws it (draw_tile_late). */
typedef struct fp_btri {
    fp_wvert w[3];              /* counter-clockwise; .v: in the call's vertices */
    const fp_vertex *prov;      /* the provoking vertex, likewise */
    int front;                  /* its face (fp_setup_bin) */
} fp_btri;

/* One chunk's set-up triangles of a batch, in submission order (so the
 * outputs of chunks 0..nchunks-1 concatenated are in submission order),
 * and what was counted on them.  Chunks are taken by whichever worker is
 * free; one worker writes a chunk; the tile phase reads all of them.
 * Aligned apart: no false sharing. */
typedef struct fp_wout {
    fp_tri *tri;
    unsigned char *status;          /* FP_SETUP_DRAW or FP_SETUP_EMPTY */
    int *slot;                      /* split over tiles: its row in ws, else -1 */
    int n, cap, nmulti, moff;
    int bad, oom;
    fp_frame_stats fs;              /* geometry and set-up counts */
    /* late set-up: n counts the triangles drawn or empty, nb of them binned
     * for set-up in their tile, nt set up already (over several tiles) */
    fp_btri *btri;
    int nb, bcap, nt;
    char pad[64];
} fp_wout;

/* What worker k counted in a batch's tile phase. */
typedef struct fp_wsum {
    fp_triangle_stats tot;          /* its traversals */
    fp_frame_stats tfs;             /* late set-up: function-unit counts */
    char pad[64];
} fp_wsum;

/* An indexed drawing call's triangles (fp_raster_draw_indexed). */
typedef struct fp_isrc {
    const fp_vertex *vb;
    long nvertices;
    const unsigned *idx;
    fp_enum mode;
    int late;                       /* late set-up (bin_one, draw_tile_late) */
    int clip[4];                    /* late: the clip box (inclusive), as set-up's */
} fp_isrc;

/* One batch between set-up and the tiles: the workers' outputs and their
 * per-tile lists.  Two of them, so that the set-up of an indexed call's
 * next batch runs in the same parallel phase as the tiles of this one. */
typedef struct fp_batch {
    fp_wout out[FP_MAX_CHUNKS];
    fp_wsum sum[FP_MAX_THREADS];
    fp_bin *bins;                   /* [chunk][tile]: indices into out[chunk] */
    long lo, hi;                    /* an indexed call's triangles lo..hi-1 */
    int nmulti;                     /* triangles split over tiles */
    int *tiles, ntl;                /* the tiles with triangles, in order */
} fp_batch;

struct fp_raster {
    int nthreads, nchunks;
    fp_context *ctx;
    fp_qtri *q;
    int nq;
    fp_isrc src;
    int tiles_x, tiles_y, ntiles, width, height;
    int tws, ths;                   /* tiles of 2^tws x 2^ths pixels */
    fp_batch batch[2];
    int set_up, tiled;              /* JOB_PIPE: the batches to set up and to
                                       draw, -1 for none */
    fp_triangle_stats *ws;          /* [worker][wscap] split triangles' counts
                                       (rows numbered over the chunks) */
    int wscap;
    int flushing;                   /* a statistics callback may call back */
    /* the phase: its job and the work items workers take (run_jobs) */
    int job, next_chunk, next_tile, next_slice;
#ifdef FP_HAVE_THREADS
    pthread_t th[FP_MAX_THREADS];
    int started;
    pthread_mutex_t mu;             /* with go and done: sleeping and waking */
    pthread_cond_t go, done;
#ifndef FP_ATOMICS
    pthread_mutex_t amu;            /* the atomic operations, without atomics */
#endif
    unsigned state;                 /* 2 * phase number + 1 when closed */
    int active, quit;               /* workers in the open phase */
#endif
    void (*pfn)(void *arg, int k, int n);   /* JOB_CALL: fp_raster_parallel */
    void *parg;
};

enum { JOB_QUEUE, JOB_PIPE, JOB_CALL };

/* The phase's shared counters.  With GCC or Clang atomics (sequentially
 * consistent: a worker's join and the phase's close are ordered, see
 * run_jobs); elsewhere under a mutex. */
#ifdef FP_HAVE_THREADS
static int at_add(struct fp_raster *r, int *p, int v)   /* returns the old value */
{
#ifdef FP_ATOMICS
    (void)r;
    return __atomic_fetch_add(p, v, __ATOMIC_SEQ_CST);
#else
    int o;
    pthread_mutex_lock(&r->amu);
    o = *p;
    *p += v;
    pthread_mutex_unlock(&r->amu);
    return o;
#endif
}

static unsigned at_load(struct fp_raster *r, unsigned *p)
{
#ifdef FP_ATOMICS
    (void)r;
    return __atomic_load_n(p, __ATOMIC_SEQ_CST);
#else
    unsigned v;
    pthread_mutex_lock(&r->amu);
    v = *p;
    pthread_mutex_unlock(&r->amu);
    return v;
#endif
}

static void at_store(struct fp_raster *r, unsigned *p, unsigned v)
{
#ifdef FP_ATOMICS
    (void)r;
    __atomic_store_n(p, v, __ATOMIC_SEQ_CST);
#else
    pthread_mutex_lock(&r->amu);
    *p = v;
    pthread_mutex_unlock(&r->amu);
#endif
}

static int at_get(struct fp_raster *r, int *p)
{
    return at_add(r, p, 0);
}
#endif

/* The next work item of a phase's counter (chunk, tile, slice): items are
 * taken by whichever worker is free, so a worker that is late (not yet
 * scheduled) leaves its share to the others. */
static int take(struct fp_raster *r, int *next)
{
#ifdef FP_HAVE_THREADS
    if (r->started) return at_add(r, next, 1);
#endif
    (void)r;
    return (*next)++;
}

int fp_raster_cores(void)
{
    long n = 1;
#if defined(FP_HAVE_THREADS) && defined(_SC_NPROCESSORS_ONLN)
    n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n < 1) n = 1;
#endif
    return n > FP_MAX_THREADS ? FP_MAX_THREADS : (int)n;
}

int fp_raster_default_threads(void)
{
    const char *env = getenv("FASTPHONG_THREADS");
    if (env && env[0]) {
        long n = strtol(env, NULL, 10);
        if (n < 1) n = 1;
        return n > FP_MAX_THREADS ? FP_MAX_THREADS : (int)n;
    }
    return fp_raster_cores();
}

static int bin_push(fp_bin *b, uint32_t i)
{
    if (b->n == b->cap) {
        int cap = b->cap ? 2 * b->cap : 64;
        uint32_t *p = (uint32_t *)realloc(b->idx, (size_t)cap * sizeof *p);
        if (!p) return -1;
        b->idx = p;
        b->cap = cap;
    }
    b->idx[b->n++] = i;
    return 0;
}

static int wout_grow(fp_wout *o)
{
    int cap = o->cap ? 2 * o->cap : 256;
    fp_tri *t = (fp_tri *)realloc(o->tri, (size_t)cap * sizeof *t);
    unsigned char *st;
    int *sl;
    if (!t) return -1;
    o->tri = t;
    if (!(st = (unsigned char *)realloc(o->status, (size_t)cap))) return -1;
    o->status = st;
    if (!(sl = (int *)realloc(o->slot, (size_t)cap * sizeof *sl))) return -1;
    o->slot = sl;
    o->cap = cap;
    return 0;
}

/* Chunk k: one window-space triangle set up and binned into the tiles its
 * box overlaps. */
static void setup_one(struct fp_raster *r, fp_batch *bt, int k, const fp_wvert *a,
                      const fp_wvert *b, const fp_wvert *c, const fp_vertex *prov)
{
    fp_context *ctx = r->ctx;
    fp_wout *o = &bt->out[k];
    fp_bin *bins = bt->bins + (size_t)k * r->ntiles;
    const fp_wvert *wv[3];
    fp_tri *t;
    int front, s, tx0, ty0, tx1, ty1, tx, ty, multi;
    if (o->n == o->cap && wout_grow(o) != 0) { o->oom = 1; return; }
    t = &o->tri[o->n];
    s = fp_setup_triangle(ctx, t, a, b, c, wv, &front, &o->fs);
    if (s == FP_SETUP_REJECT) return;
    o->status[o->n] = (unsigned char)s;
    o->slot[o->n] = -1;
    if (s == FP_SETUP_DRAW) {
        fp_funit_setup(ctx, t, wv, front, prov, &o->fs);
        tx0 = t->x0 >> r->tws; tx1 = t->x1 >> r->tws;
        ty0 = t->y0 >> r->ths; ty1 = t->y1 >> r->ths;
        multi = tx0 != tx1 || ty0 != ty1;
        if (multi) o->slot[o->n] = o->nmulti++;
        for (ty = ty0; ty <= ty1; ty++)
            for (tx = tx0; tx <= tx1; tx++)
                if (bin_push(&bins[ty * r->tiles_x + tx], (uint32_t)o->n) != 0) o->oom = 1;
    }
    o->n++;
}

/* Phase 1 of a flush of the queue: chunks (contiguous slices) set up. */
static void job_queue(struct fp_raster *r)
{
    int k, i;
    while ((k = take(r, &r->next_chunk)) < r->nchunks) {
        int lo = (int)((long)r->nq * k / r->nchunks), hi = (int)((long)r->nq * (k + 1) / r->nchunks);
        for (i = lo; i < hi; i++) {
            fp_qtri *q = &r->q[i];
            setup_one(r, &r->batch[0], k, &q->w[0], &q->w[1], &q->w[2], &q->v[3]);
        }
    }
}

typedef struct emit_arg { struct fp_raster *r; fp_batch *bt; int k; } emit_arg;

static void emit_setup(void *arg, const fp_wvert *a, const fp_wvert *b, const fp_wvert *c,
                       const fp_vertex *prov)
{
    emit_arg *e = (emit_arg *)arg;
    setup_one(e->r, e->bt, e->k, a, b, c, prov);
}

/* Late set-up, chunk k: set-up's own first steps (setup.c) decide whether
 * a triangle is drawn at all and give its box (fp_setup_bin: zero area and
 * culling counted here, once; the box clamped to fp_setup_clip_box).  A triangle whose box lies in one tile is stored as
 * emitted and binned: set-up runs in the tile phase, on the thread that
 * draws it, into a triangle that stays in that thread's cache (most
 * triangles of a fine mesh; a set-up triangle is about 1 KB that would
 * otherwise be written here and read back on another core).  A triangle
 * over several tiles is set up here, once, and binned as such (BIN_SET):
 * setting it up again in each tile would cost more than the copy; so is
 * one with a vertex made by clipping (not in the call's vertices, which
 * are the only ones that outlive this phase). */
#define BIN_SET 0x80000000u
static void bin_one(struct fp_raster *r, fp_batch *bt, int k, const fp_wvert *a,
                    const fp_wvert *b, const fp_wvert *c, const fp_vertex *prov)
{
    fp_context *ctx = r->ctx;
    const fp_isrc *src = &r->src;
    fp_wout *o = &bt->out[k];
    fp_bin *bins = bt->bins + (size_t)k * r->ntiles;
    int box[4], x0, y0, x1, y1, tx, ty, front, i, inside = 1, how;
    const fp_wvert *w[3];
    const fp_vertex *v[4];
    fp_btri *e;
    uintptr_t vlo = (uintptr_t)src->vb, vhi = (uintptr_t)(src->vb + src->nvertices);
    how = fp_setup_bin(ctx->derived.cull, ctx->derived.front_ccw, a, b, c, src->clip, w, &front,
                       box, &o->fs);
    if (how == FP_SETUP_REJECT) return;        /* counted */
    o->n++;                                    /* drawn or empty, as set-up's */
    if (how == FP_SETUP_EMPTY) return;         /* no pixel centre */
    x0 = box[0]; y0 = box[1]; x1 = box[2]; y1 = box[3];
    v[0] = a->v; v[1] = b->v; v[2] = c->v; v[3] = prov;
    for (i = 0; i < 4; i++)
        if ((uintptr_t)v[i] < vlo || (uintptr_t)v[i] >= vhi) inside = 0;
    if (!inside || x0 >> r->tws != x1 >> r->tws || y0 >> r->ths != y1 >> r->ths) {
        fp_tri *t;
        if (o->nt == o->cap && wout_grow(o) != 0) { o->oom = 1; return; }
        t = &o->tri[o->nt];
        if (fp_setup_triangle_ccw(ctx, t, w, src->clip) != FP_SETUP_DRAW)
            return;   /* not reached: the box holds a centre */
        fp_funit_setup(ctx, t, w, front, prov, &o->fs);
        for (ty = y0 >> r->ths; ty <= y1 >> r->ths; ty++)
            for (tx = x0 >> r->tws; tx <= x1 >> r->tws; tx++)
                if (bin_push(&bins[ty * r->tiles_x + tx], (uint32_t)o->nt | BIN_SET) != 0)
                    o->oom = 1;
        o->nt++;
        return;
    }
    if (o->nb == o->bcap) {
        int cap = o->bcap ? 2 * o->bcap : 256;
        fp_btri *p = (fp_btri *)realloc(o->btri, (size_t)cap * sizeof *p);
        if (!p) { o->oom = 1; return; }
        o->btri = p;
        o->bcap = cap;
    }
    e = &o->btri[o->nb];
    e->w[0] = *w[0]; e->w[1] = *w[1]; e->w[2] = *w[2];   /* counter-clockwise */
    e->prov = prov;
    e->front = front;
    if (bin_push(&bins[(y0 >> r->ths) * r->tiles_x + (x0 >> r->tws)], (uint32_t)o->nb) != 0)
        o->oom = 1;
    o->nb++;
}

static void emit_bin(void *arg, const fp_wvert *a, const fp_wvert *b, const fp_wvert *c,
                     const fp_vertex *prov)
{
    emit_arg *e = (emit_arg *)arg;
    bin_one(e->r, e->bt, e->k, a, b, c, prov);
}

/* Triangle j of an indexed call: its vertex numbers and the provoking
 * one, as primitive assembly (geometry.c) makes them. */
static void tri_of(fp_enum mode, long j, long v[4])
{
    long k = j + 2;
    switch (mode) {
    case FP_TRIANGLES:
        v[0] = 3 * j; v[1] = 3 * j + 1; v[2] = v[3] = 3 * j + 2;
        break;
    case FP_TRIANGLE_STRIP:
        if ((k & 1) == 0) { v[0] = k - 2; v[1] = k - 1; }
        else              { v[0] = k - 1; v[1] = k - 2; }
        v[2] = v[3] = k;
        break;
    case FP_TRIANGLE_FAN:
        v[0] = 0; v[1] = k - 1; v[2] = v[3] = k;
        break;
    default:   /* FP_POLYGON: the first vertex provokes */
        v[0] = v[3] = 0; v[1] = k - 1; v[2] = k;
        break;
    }
}

/* Phase 1 of a batch of an indexed call: chunk k's contiguous slice
 * assembled, clipped, in window space and set up (or binned for late
 * set-up). */
static void job_indexed_chunk(struct fp_raster *r, fp_batch *bt, int k)
{
    const fp_isrc *src = &r->src;
    long n = bt->hi - bt->lo;
    long lo = bt->lo + n * k / r->nchunks, hi = bt->lo + n * (k + 1) / r->nchunks, j;
    emit_arg e;
    fp_wout *o = &bt->out[k];
    e.r = r;
    e.bt = bt;
    e.k = k;
    if (src->mode == FP_TRIANGLES && src->idx) {
        /* the common case without tri_of's switch per triangle */
        const unsigned *ix = src->idx;
        const fp_geom_emit_fn emit = src->late ? emit_bin : emit_setup;
        for (j = lo; j < hi; j++) {
            const fp_vertex *c = &src->vb[ix[3 * j + 2]];
            if (fp_geom_triangle_emit(r->ctx, &src->vb[ix[3 * j]], &src->vb[ix[3 * j + 1]], c, c,
                                      &o->fs, emit, &e) != 0)
                o->bad = 1;
        }
        return;
    }
    for (j = lo; j < hi; j++) {
        long v[4], i;
        const fp_vertex *p[4];
        tri_of(src->mode, j, v);
        for (i = 0; i < 4; i++) p[i] = &src->vb[src->idx ? src->idx[v[i]] : (unsigned)v[i]];
        if (fp_geom_triangle_emit(r->ctx, p[0], p[1], p[2], p[3], &o->fs,
                                  src->late ? emit_bin : emit_setup, &e) != 0)
            o->bad = 1;
    }
}

static void job_indexed(struct fp_raster *r, fp_batch *bt)
{
    int k;
    while ((k = take(r, &r->next_chunk)) < r->nchunks) job_indexed_chunk(r, bt, k);
}

/* A copy of t clipped to a box: the header and the registers in use. */
static void copy_clipped(fp_tri *d, const fp_tri *t, int x0, int y0, int x1, int y1)
{
    memcpy(d, t, offsetof(fp_tri, lin));
    memcpy(d->lin, t->lin, (size_t)t->nlin * sizeof t->lin[0]);
    memcpy(d->quad, t->quad, (size_t)t->nquad * sizeof t->quad[0]);
    if (d->x0 < x0) d->x0 = x0;
    if (d->y0 < y0) d->y0 = y0;
    if (d->x1 > x1) d->x1 = x1;
    if (d->y1 > y1) d->y1 = y1;
    clear_counts(&d->st);
}

/* Worker k's row of split-triangle counts; NULL while none is allocated
 * (no batch has had a triangle split over tiles yet, and wscap is 0). */
static fp_triangle_stats *worker_row(struct fp_raster *r, int k)
{
    return r->ws ? r->ws + (size_t)k * r->wscap : NULL;
}

static void draw_tile(struct fp_raster *r, fp_batch *bt, int k, int tile, fp_tri *tmp)
{
    fp_context *ctx = r->ctx;
    fp_triangle_stats *tot = &bt->sum[k].tot;
    fp_triangle_stats *row = worker_row(r, k);
    int x0 = (tile % r->tiles_x) << r->tws, y0 = (tile / r->tiles_x) << r->ths;
    int x1 = x0 + (1 << r->tws) - 1, y1 = y0 + (1 << r->ths) - 1, src, j;
    for (src = 0; src < r->nchunks; src++) {
        const fp_bin *b = &bt->bins[(size_t)src * r->ntiles + tile];
        const fp_wout *o = &bt->out[src];
        for (j = 0; j < b->n; j++) {
            uint32_t i = b->idx[j];
            fp_tri *t = &o->tri[i];
            if (o->slot[i] < 0) {
                ctx->derived.traverse(ctx, t);   /* only this worker touches it */
                add_counts(tot, &t->st);
            } else {
                copy_clipped(tmp, t, x0, y0, x1, y1);
                ctx->derived.traverse(ctx, tmp);
                add_counts(&row[o->moff + o->slot[i]], &tmp->st);
                add_counts(tot, &tmp->st);
            }
        }
    }
}

/* Late set-up: the tile's triangles, in submission order: those binned as
 * emitted set up (fp_setup_triangle, the function unit) into tmp, which
 * stays in this worker's cache, and drawn; those set up already drawn on a
 * copy clipped to the tile. */
static void draw_tile_late(struct fp_raster *r, fp_batch *bt, int k, int tile, fp_tri *tmp)
{
    fp_context *ctx = r->ctx;
    fp_triangle_stats *tot = &bt->sum[k].tot;
    int x0 = (tile % r->tiles_x) << r->tws, y0 = (tile / r->tiles_x) << r->ths;
    int x1 = x0 + (1 << r->tws) - 1, y1 = y0 + (1 << r->ths) - 1, src, j;
    for (src = 0; src < r->nchunks; src++) {
        const fp_bin *b = &bt->bins[(size_t)src * r->ntiles + tile];
        const fp_wout *o = &bt->out[src];
        for (j = 0; j < b->n; j++) {
            const fp_btri *e;
            const fp_wvert *wv[3];
            if (b->idx[j] & BIN_SET) {
                copy_clipped(tmp, &o->tri[b->idx[j] & ~BIN_SET], x0, y0, x1, y1);
                ctx->derived.traverse(ctx, tmp);
                add_counts(tot, &tmp->st);
                continue;
            }
            e = &o->btri[b->idx[j]];
            wv[0] = &e->w[0]; wv[1] = &e->w[1]; wv[2] = &e->w[2];
            /* set-up after bin_one's fp_setup_bin: its face and order */
            if (fp_setup_triangle_ccw(ctx, tmp, wv, r->src.clip) != FP_SETUP_DRAW)
                continue;   /* not reached: the box holds a centre */
            fp_funit_setup(ctx, tmp, wv, e->front, e->prov, &bt->sum[k].tfs);
            ctx->derived.traverse(ctx, tmp);
            add_counts(tot, &tmp->st);
        }
    }
}

static int take_tile(struct fp_raster *r, const fp_batch *bt)
{
    int t = take(r, &r->next_tile);
    return t < bt->ntl ? bt->tiles[t] : -1;
}

static void run_tile(struct fp_raster *r, fp_batch *bt, int k, int t, fp_tri *tmp)
{
    if (r->src.late) draw_tile_late(r, bt, k, t, tmp);
    else draw_tile(r, bt, k, t, tmp);
}

/* Tiles of a batch, worker k (its counts were cleared by batch_ready). */
static void job_tiles(struct fp_raster *r, fp_batch *bt, int k)
{
    fp_tri *tmp = (fp_tri *)malloc(sizeof *tmp);
    int tile;
    if (!tmp) { bt->out[0].oom = 1; return; }   /* tiles left to the others */
    while ((tile = take_tile(r, bt)) >= 0) run_tile(r, bt, k, tile, tmp);
    free(tmp);
}

/* One phase: set up a batch (chunks), then take tiles of the other.  The
 * two batches share nothing, so no barrier between. */
static void job_pipe(struct fp_raster *r, int k)
{
    if (r->set_up >= 0) job_indexed(r, &r->batch[r->set_up]);
    if (r->tiled >= 0) job_tiles(r, &r->batch[r->tiled], k);
}

/* Worker k's share of the phase's job: whatever work items are left. */
static void run_job(struct fp_raster *r, int job, int k)
{
    int sl;
    switch (job) {
    case JOB_QUEUE: job_queue(r); break;
    case JOB_PIPE: job_pipe(r, k); break;
    default:
        while ((sl = take(r, &r->next_slice)) < r->nchunks) r->pfn(r->parg, sl, r->nchunks);
        break;
    }
}

#ifdef FP_HAVE_THREADS
typedef struct worker_arg { struct fp_raster *r; int k; } worker_arg;

/* Waits for an open phase it has not been in (state even and new), joins
 * it (active + 1) unless it has closed meanwhile, takes work items, leaves
 * (active - 1, waking the calling thread when it was the last). */
static void *worker(void *arg)
{
    struct fp_raster *r = ((worker_arg *)arg)->r;
    int k = ((worker_arg *)arg)->k;
    unsigned seen = 0, st;   /* the pool starts at state 0: no phase yet */
    free(arg);
    for (;;) {
#ifdef FP_ATOMICS
        int i;   /* the next phase often comes within microseconds */
        for (i = 0; i < FP_SPIN && ((st = at_load(r, &r->state)) & 1u || st == seen) &&
                    !fp_load(&r->quit); i++)
            fp_pause();
#endif
        pthread_mutex_lock(&r->mu);
        while (((st = at_load(r, &r->state)) & 1u || st == seen) && !r->quit)
            pthread_cond_wait(&r->go, &r->mu);
        if (r->quit) break;
        pthread_mutex_unlock(&r->mu);
        at_add(r, &r->active, 1);
        if (at_load(r, &r->state) == st) run_job(r, r->job, k);
        seen = st;
        if (at_add(r, &r->active, -1) == 1) {
            pthread_mutex_lock(&r->mu);
            pthread_cond_signal(&r->done);
            pthread_mutex_unlock(&r->mu);
        }
    }
    pthread_mutex_unlock(&r->mu);
    return NULL;
}
#endif

/* One phase: the job's work items done by the calling thread (worker 0)
 * and whichever workers join while items are left.  The calling thread
 * closes the phase when it finds no item left and waits only for the
 * workers in it: a worker that is not running (the machine is shared, or
 * it is still asleep) does not hold the phase up.  A worker joins
 * (active + 1) and then checks the phase is still open; the calling thread
 * closes and then reads active; with sequentially consistent operations
 * either it sees the worker, or the worker sees the close and leaves
 * without touching the phase's data. */
static void run_jobs(struct fp_raster *r, int job, int serial)
{
    r->job = job;
    r->next_chunk = r->next_tile = r->next_slice = 0;
#ifdef FP_HAVE_THREADS
    if (r->started && !serial && r->nthreads > 1) {
        unsigned st;
#ifdef FP_ATOMICS
        int i;
#endif
        pthread_mutex_lock(&r->mu);
        st = (at_load(r, &r->state) | 1u) + 1u;   /* the next phase, open */
        at_store(r, &r->state, st);
        pthread_cond_broadcast(&r->go);
        pthread_mutex_unlock(&r->mu);
        run_job(r, job, 0);
        at_store(r, &r->state, st | 1u);
#ifdef FP_ATOMICS
        for (i = 0; i < FP_SPIN && at_get(r, &r->active) > 0; i++) fp_pause();
#endif
        pthread_mutex_lock(&r->mu);
        while (at_get(r, &r->active) > 0) pthread_cond_wait(&r->done, &r->mu);
        pthread_mutex_unlock(&r->mu);
        return;
    }
#endif
    run_job(r, job, 0);   /* takes every item: serial, or no pool */
}


void fp_raster_destroy(struct fp_raster *r)
{
    int i, b;
    if (!r) return;
#ifdef FP_HAVE_THREADS
    if (r->started) {
        pthread_mutex_lock(&r->mu);
#ifdef FP_ATOMICS
        fp_store(&r->quit, 1);
#else
        r->quit = 1;
#endif
        pthread_cond_broadcast(&r->go);
        pthread_mutex_unlock(&r->mu);
        for (i = 1; i < r->nthreads; i++) pthread_join(r->th[i], NULL);
    }
    pthread_mutex_destroy(&r->mu);
    pthread_cond_destroy(&r->go);
    pthread_cond_destroy(&r->done);
#ifndef FP_ATOMICS
    pthread_mutex_destroy(&r->amu);
#endif
#endif
    for (b = 0; b < 2; b++) {
        fp_batch *bt = &r->batch[b];
        if (bt->bins)
            for (i = 0; i < r->nchunks * r->ntiles; i++) free(bt->bins[i].idx);
        for (i = 0; i < FP_MAX_CHUNKS; i++) {
            free(bt->out[i].tri);
            free(bt->out[i].status);
            free(bt->out[i].slot);
            free(bt->out[i].btri);
        }
        free(bt->bins);
        free(bt->tiles);
    }
    free(r->ws);
    free(r->q);
    free(r);
}

static struct fp_raster *raster_create(fp_context *ctx)
{
    struct fp_raster *r = (struct fp_raster *)calloc(1, sizeof *r);
    int n = ctx->nthreads, i;
    if (!r) return NULL;
    r->nthreads = n;
    r->nchunks = 4 * n < FP_MAX_CHUNKS ? 4 * n : FP_MAX_CHUNKS;
    r->ctx = ctx;
    r->width = ctx->width;
    r->height = ctx->height;
    if (n == 1) {
        /* one thread: bands of whole rows (the width rounded up to a power
         * of two) of 2^ths rows, ths the largest with a band's colour and
         * depth within FP_BAND_BYTES (a level-2 cache), 8..64 rows: a
         * row of a triangle stays one span */
        r->tws = 0;
        while ((1 << r->tws) < ctx->width) r->tws++;
        r->ths = 6;
        while (r->ths > 3 && ((size_t)8 * ctx->width << r->ths) > FP_BAND_BYTES) r->ths--;
    } else {
        r->tws = r->ths = FP_TILE_LOG2;
    }
    r->tiles_x = (int)(((long)ctx->width + (1L << r->tws) - 1) >> r->tws);
    r->tiles_y = (int)(((long)ctx->height + (1L << r->ths) - 1) >> r->ths);
    r->ntiles = r->tiles_x * r->tiles_y;
    r->q = (fp_qtri *)malloc(FP_BATCH * sizeof *r->q);
    r->batch[0].bins = (fp_bin *)calloc((size_t)r->nchunks * r->ntiles, sizeof(fp_bin));
    r->batch[1].bins = (fp_bin *)calloc((size_t)r->nchunks * r->ntiles, sizeof(fp_bin));
    r->batch[0].tiles = (int *)malloc((size_t)r->ntiles * sizeof(int));
    r->batch[1].tiles = (int *)malloc((size_t)r->ntiles * sizeof(int));
#ifdef FP_HAVE_THREADS
    pthread_mutex_init(&r->mu, NULL);
    pthread_cond_init(&r->go, NULL);
    pthread_cond_init(&r->done, NULL);
#ifndef FP_ATOMICS
    pthread_mutex_init(&r->amu, NULL);
#endif
#endif
    if (!r->q || !r->batch[0].bins || !r->batch[1].bins || !r->batch[0].tiles ||
        !r->batch[1].tiles) {
        fp_raster_destroy(r);
        return NULL;
    }
#ifdef FP_HAVE_THREADS
    r->started = 1;
    for (i = 1; i < n; i++) {
        worker_arg *a = (worker_arg *)malloc(sizeof *a);
        if (!a || (a->r = r, a->k = i, pthread_create(&r->th[i], NULL, worker, a) != 0)) {
            free(a);
            /* no more threads: the ones started exit, the calling thread
             * does every worker's share */
            pthread_mutex_lock(&r->mu);
#ifdef FP_ATOMICS
            fp_store(&r->quit, 1);
#else
            r->quit = 1;
#endif
            pthread_cond_broadcast(&r->go);
            pthread_mutex_unlock(&r->mu);
            while (--i >= 1) pthread_join(r->th[i], NULL);
            r->started = 0;
            r->quit = 0;
            break;
        }
    }
#else
    (void)i;
#endif
    return r;
}

/* The context's pool, made or remade for its thread count and size; NULL
 * when there is no memory for it. */
static struct fp_raster *pool(fp_context *ctx)
{
    struct fp_raster *r = ctx->raster;
    if (r && (r->nthreads != ctx->nthreads || r->width != ctx->width ||
              r->height != ctx->height)) {
        fp_raster_flush(ctx);
        fp_raster_destroy(r);
        ctx->raster = r = NULL;
    }
    if (!r) r = ctx->raster = raster_create(ctx);
    return r;
}

int fp_raster_parallel(fp_context *ctx, void (*fn)(void *arg, int k, int n), void *arg)
{
    struct fp_raster *r;
    if (ctx->nthreads < 2 || ctx->pm) return 0;   /* not derived.raster: may be stale */
    if (ctx->raster && ctx->raster->flushing) return 0;
    if (!(r = pool(ctx)) || r->nq != 0) return 0;
    r->pfn = fn;
    r->parg = arg;
    run_jobs(r, JOB_CALL, 0);
    return 1;
}

void fp_raster_queue(fp_context *ctx, const fp_wvert *a, const fp_wvert *b,
                     const fp_wvert *c, const fp_vertex *provoking)
{
    struct fp_raster *r = ctx->raster;
    fp_qtri *q;
    int k;
    if (r && r->flushing) {   /* drawn from a statistics callback */
        fp_raster_now(ctx, a, b, c, provoking);
        return;
    }
    if (!(r = pool(ctx))) {   /* no memory for the queue: draw it now */
        fp_raster_now(ctx, a, b, c, provoking);
        return;
    }
    q = &r->q[r->nq++];
    q->w[0] = *a; q->w[1] = *b; q->w[2] = *c;
    q->v[0] = *a->v; q->v[1] = *b->v; q->v[2] = *c->v; q->v[3] = *provoking;
    for (k = 0; k < 3; k++) q->w[k].v = &q->v[k];
    if (r->nq == FP_BATCH) fp_raster_flush(ctx);
}

/* One thread: fp_raster_now, or the queue for a large triangle (its box,
 * clipped as set-up makes it, of FP_LARGE_AREA pixels or more) and for
 * any triangle after one, until the flush; submission order is kept,
 * since nothing is drawn now while the queue holds triangles.  Validate
 * picks fp_raster_now instead when polygon modes draw lines or points
 * (they are not queued) or a per-triangle statistics callback wants
 * records of one traversal each, as with the cycle model. */
void fp_raster_one(fp_context *ctx, const fp_wvert *a, const fp_wvert *b, const fp_wvert *c,
                   const fp_vertex *provoking)
{
    const fp_derived *d = &ctx->derived;
    int front, o;
    if (ctx->raster && ctx->raster->nq) {
        fp_raster_queue(ctx, a, b, c, provoking);
        return;
    }
    o = fp_setup_orient(d->cull, d->front_ccw, a, b, c, &front, &ctx->stats);
    if (o < 0) return;
    if (o) raster_ccw_one(ctx, a, b, c, front, provoking, a, b, c);
    else raster_ccw_one(ctx, a, c, b, front, provoking, a, b, c);
}

static void add_geom_counts(fp_frame_stats *d, const fp_frame_stats *s)
{
    d->triangles_in += s->triangles_in;
    d->triangles_dropped += s->triangles_dropped;
    d->triangles_outside += s->triangles_outside;
    d->triangles_clipped += s->triangles_clipped;
    add_setup_counts(d, s);
}

static void batch_reset(struct fp_raster *r, fp_batch *bt)
{
    int k, i;
    for (k = 0; k < r->nchunks; k++) {
        fp_wout *o = &bt->out[k];
        o->n = o->nmulti = o->nb = o->nt = 0;
        o->bad = o->oom = 0;
        memset(&o->fs, 0, sizeof o->fs);
    }
    for (k = 0; k < r->nthreads; k++) memset(&bt->sum[k], 0, sizeof bt->sum[k]);
    for (i = 0; i < r->nchunks * r->ntiles; i++) bt->bins[i].n = 0;
}

/* A batch is set up: its split triangles numbered, rows for their counts
 * (cleared here: a worker may not take part in the tile phase), the
 * workers' sums cleared.  Returns 0, or -1 when there is no memory for the
 * rows (the batch is then dropped: nothing drawn, nothing counted as
 * drawn). */
static int batch_ready(struct fp_raster *r, fp_batch *bt)
{
    int k, i;
    for (k = 0, bt->nmulti = 0; k < r->nchunks; k++) {
        bt->out[k].moff = bt->nmulti;
        bt->nmulti += bt->out[k].nmulti;
    }
    for (k = 0; k < r->nthreads; k++) memset(&bt->sum[k], 0, sizeof bt->sum[k]);
    if (bt->nmulti > r->wscap) {
        int cap = bt->nmulti > 2 * r->wscap ? bt->nmulti : 2 * r->wscap;
        fp_triangle_stats *ws = (fp_triangle_stats *)malloc((size_t)r->nthreads * cap * sizeof *ws);
        if (ws) {
            free(r->ws);
            r->ws = ws;
            r->wscap = cap;
        }
    }
    bt->ntl = 0;
    if (bt->nmulti <= r->wscap) {
        int tile;
        if (bt->nmulti > 0)
            for (k = 0; k < r->nthreads; k++)
                memset(r->ws + (size_t)k * r->wscap, 0, (size_t)bt->nmulti * sizeof *r->ws);
        for (tile = 0; tile < r->ntiles; tile++)
            for (k = 0; k < r->nchunks; k++)
                if (bt->bins[(size_t)k * r->ntiles + tile].n) {
                    bt->tiles[bt->ntl++] = tile;
                    break;
                }
        return 0;
    }
    for (k = 0; k < r->nchunks; k++) bt->out[k].n = 0;
    for (i = 0; i < r->nchunks * r->ntiles; i++) bt->bins[i].n = 0;
    bt->nmulti = 0;
    bt->out[0].oom = 1;
    return -1;
}

/* A batch is drawn: its counts and errors to the context, the statistics
 * in submission order, and the batch ready for the next. */
static void batch_deliver(fp_context *ctx, struct fp_raster *r, fp_batch *bt)
{
    int i, k, oom = 0, bad = 0;
    for (k = 0; k < r->nchunks; k++) {
        add_geom_counts(&ctx->stats, &bt->out[k].fs);
        oom |= bt->out[k].oom;
        bad |= bt->out[k].bad;
    }
    for (k = 0; k < r->nthreads; k++) add_setup_counts(&ctx->stats, &bt->sum[k].tfs);
    if (bad)
        fp_set_error(ctx, FP_INVALID_VALUE,
                     "non-finite vertex coordinate or attribute: triangle dropped");
    if (ctx->tri_cb) {   /* one record per triangle, its counts summed over its tiles */
        for (k = 0; k < r->nchunks; k++) {
            const fp_wout *o = &bt->out[k];
            for (i = 0; i < o->n; i++) {
                fp_tri *t = &o->tri[i];
                if (o->slot[i] >= 0) {
                    int w;
                    for (w = 0; w < r->nthreads; w++)
                        add_counts(&t->st, &r->ws[(size_t)w * r->wscap + o->moff + o->slot[i]]);
                }
                finish_stats(ctx, &t->st);
            }
        }
    } else {   /* the same sums without the records: the workers' totals */
        fp_frame_stats *fs = &ctx->stats;
        for (k = 0; k < r->nchunks; k++) fs->triangles_rasterized += (uint64_t)bt->out[k].n;
        for (k = 0; k < r->nthreads; k++) {
            const fp_triangle_stats *s = &bt->sum[k].tot;
            fs->visited += s->visited;
            fs->covered += s->covered;
            fs->depth_rejected += s->depth_rejected;
            fs->pixels_written += s->written;
            fs->alpha_rejected += s->alpha_rejected;
            fs->stencil_rejected += s->stencil_rejected;
            fs->stipple_rejected += s->stipple_rejected;
        }
    }
    batch_reset(r, bt);
    if (oom)
        fp_set_error(ctx, FP_OUT_OF_MEMORY, "rasterizer: no memory for a tile list: triangles lost");
}

void fp_raster_flush(fp_context *ctx)
{
    struct fp_raster *r = ctx ? ctx->raster : NULL;
    fp_batch *bt;
    if (!r || r->nq == 0 || r->flushing) return;
    r->flushing = 1;
    r->src.late = 0;   /* queued triangles: set up in phase 1 */
    bt = &r->batch[0];
    batch_reset(r, bt);
    /* A small flush (one triangle drawn and read back, a short strip) is
     * done on the calling thread: waking the workers costs more than
     * setting up a few triangles, and a tile phase with one busy tile
     * keeps one worker busy whatever the count. */
    run_jobs(r, JOB_QUEUE, r->nq < FP_SERIAL_TRIS);
    if (batch_ready(r, bt) == 0) {
        r->set_up = -1;
        r->tiled = 0;
        run_jobs(r, JOB_PIPE, bt->ntl < 2);
    }
    batch_deliver(ctx, r, bt);
    r->nq = 0;
    r->flushing = 0;
}

int fp_raster_draw_indexed(fp_context *ctx, fp_enum mode, const fp_vertex *vb, long nvertices,
                           long count, const unsigned *indices)
{
    struct fp_raster *r;
    long ntri, lo;
    int cur;
    if (ctx->nthreads < 2 || ctx->derived.raster != fp_raster_queue || ctx->poly_unfilled) return 0;
    if (mode != FP_TRIANGLES && mode != FP_TRIANGLE_STRIP && mode != FP_TRIANGLE_FAN &&
        mode != FP_POLYGON)
        return 0;
    if (ctx->raster && ctx->raster->flushing) return 0;
    fp_raster_flush(ctx);
    if (!(r = pool(ctx))) return 0;
    ntri = mode == FP_TRIANGLES ? count / 3 : (count >= 3 ? count - 2 : 0);
    if (ntri == 0) return 1;
    r->src.vb = vb;
    r->src.nvertices = nvertices;
    r->src.idx = indices;
    r->src.mode = mode;
    /* late set-up unless every triangle needs its own record (a statistics
     * callback) or the fast paths are off (FASTPHONG_NO_FASTPATH) */
    r->src.late = !ctx->tri_cb && ctx->fast_paths;
    if (r->src.late) fp_setup_clip_box(ctx, r->src.clip);   /* set-up's */
    r->flushing = 1;
    batch_reset(r, &r->batch[0]);
    batch_reset(r, &r->batch[1]);
    /* phase i sets up batch i and draws the tiles of batch i - 1 */
    for (lo = 0, cur = 0; ; lo += FP_IBATCH, cur ^= 1) {
        fp_batch *next = lo < ntri ? &r->batch[cur] : NULL;
        fp_batch *prev = lo > 0 ? &r->batch[cur ^ 1] : NULL;
        if (next) {
            next->lo = lo;
            next->hi = lo + FP_IBATCH < ntri ? lo + FP_IBATCH : ntri;
        }
        r->set_up = next ? cur : -1;
        r->tiled = prev && prev->nmulti >= 0 ? cur ^ 1 : -1;
        run_jobs(r, JOB_PIPE, 0);
        if (prev) batch_deliver(ctx, r, prev);
        if (!next) break;
        if (batch_ready(r, next) != 0) next->nmulti = -1;   /* dropped, not drawn */
    }
    r->flushing = 0;
    return 1;
}
