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
 * every triangle is drawn as it arrives.
 *
 * n threads: triangles are queued with copies of their vertices, up to
 * FP_BATCH.  A flush (fp_finish, reading a buffer, fp_clear, statistics,
 * a state change the queued triangles depend on, or a full queue) runs
 * two parallel phases on the pool (the calling thread is worker 0):
 *   1. set-up: worker k sets up the k-th contiguous slice of the queue
 *      and bins each triangle into the FP_TILE x FP_TILE tiles its box
 *      overlaps, in its own per-tile lists (so the lists of workers
 *      0..n-1 concatenated are in submission order);
 *   2. tiles: workers take tiles from a shared counter and traverse every
 *      triangle of the tile in order on its box clipped to the tile.  A
 *      triangle inside one tile is traversed in place; others on a copy
 *      whose counts go to the worker's row of per-triangle counters.
 * Then the calling thread delivers the statistics in submission order:
 * one record per triangle, its counts summed over its tiles.
 *
 * Why the images are byte-identical for every thread count: registers are
 * exact integers at each position whatever the path (interp.h), so a
 * pixel's value does not depend on where a traversal starts; tiles do not
 * share pixels; within a tile triangles are drawn in submission order.
 * Visit counts of a triangle split over tiles differ from one traversal
 * of the whole box (each tile's traversal starts afresh); pixel counts
 * (covered, written, depth_rejected) are the same.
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

#define FP_BATCH 2048   /* triangles queued before a flush */
#define FP_TILE  64     /* tile size in pixels */

/* ---- statistics ----------------------------------------------------------- */

static void finish_stats(fp_context *ctx, fp_triangle_stats *st)
{
    fp_frame_stats *fs = &ctx->stats;
    st->triangle = fs->triangles_rasterized++;
    fs->visited += st->visited;
    fs->covered += st->covered;
    fs->depth_rejected += st->depth_rejected;
    fs->pixels_written += st->written;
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
}

static void clear_counts(fp_triangle_stats *s)
{
    s->covered = s->visited = s->visited_outside = s->rows = 0;
    s->vertical_moves = s->horizontal_moves = s->ref_outside = 0;
    s->depth_rejected = s->written = 0;
}

static void add_setup_counts(fp_frame_stats *d, const fp_frame_stats *s)
{
    d->triangles_degenerate += s->triangles_degenerate;
    d->triangles_culled += s->triangles_culled;
    d->fastphong_fallbacks += s->fastphong_fallbacks;
    d->fastphong_small += s->fastphong_small;
}

/* ---- one triangle now ------------------------------------------------------ */

void fp_raster_now(fp_context *ctx, const fp_wvert *a, const fp_wvert *b,
                   const fp_wvert *c, const fp_vertex *provoking)
{
    fp_tri t;
    const fp_wvert *w[3];
    int front, r = fp_setup_triangle(ctx, &t, a, b, c, w, &front, &ctx->stats);
    if (r == FP_SETUP_REJECT) return;
    if (r == FP_SETUP_DRAW) {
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

/* ---- the queue and the pool ----------------------------------------------- */

typedef struct fp_qtri {
    fp_wvert w[3];
    fp_vertex v[4];         /* the three vertices and the provoking one */
} fp_qtri;

typedef struct fp_bin { uint32_t *idx; int n, cap; } fp_bin;

struct fp_raster {
    int nthreads;
    fp_context *ctx;
    fp_qtri *q;
    fp_tri *tri;
    unsigned char *status, *multi;
    int nq;
    int tiles_x, tiles_y, ntiles, width, height;
    fp_bin *bins;                   /* [worker][tile] */
    fp_triangle_stats *ws;          /* [worker][FP_BATCH] split triangles */
    fp_frame_stats fs[FP_MAX_THREADS];
    int oom;
    int flushing;                   /* a statistics callback may call back */
#ifdef FP_HAVE_THREADS
    pthread_t th[FP_MAX_THREADS];
    int started;
    pthread_mutex_t mu;
    pthread_cond_t go, done;
    unsigned gen;
    int pending, quit, job, next_tile;
#endif
    void (*pfn)(void *arg, int k, int n);   /* job 2: fp_raster_parallel */
    void *parg;
};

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

/* Phase 1 for worker k: set up and bin its slice of the queue. */
static void job_setup(struct fp_raster *r, int k)
{
    fp_context *ctx = r->ctx;
    int lo = (int)((long)r->nq * k / r->nthreads), hi = (int)((long)r->nq * (k + 1) / r->nthreads);
    fp_bin *bins = r->bins + (size_t)k * r->ntiles;
    int i, w;
    memset(&r->fs[k], 0, sizeof r->fs[k]);
    for (i = lo; i < hi; i++) {
        fp_qtri *q = &r->q[i];
        fp_tri *t = &r->tri[i];
        const fp_wvert *wv[3];
        int front, tx0, ty0, tx1, ty1, tx, ty;
        int s = fp_setup_triangle(ctx, t, &q->w[0], &q->w[1], &q->w[2], wv, &front, &r->fs[k]);
        r->status[i] = (unsigned char)s;
        if (s != FP_SETUP_DRAW) continue;
        fp_funit_setup(ctx, t, wv, front, &q->v[3], &r->fs[k]);
        tx0 = t->x0 / FP_TILE; tx1 = t->x1 / FP_TILE;
        ty0 = t->y0 / FP_TILE; ty1 = t->y1 / FP_TILE;
        r->multi[i] = tx0 != tx1 || ty0 != ty1;
        if (r->multi[i])
            for (w = 0; w < r->nthreads; w++) clear_counts(&r->ws[(size_t)w * FP_BATCH + i]);
        for (ty = ty0; ty <= ty1; ty++)
            for (tx = tx0; tx <= tx1; tx++)
                if (bin_push(&bins[ty * r->tiles_x + tx], (uint32_t)i) != 0) r->oom = 1;
    }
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

static void draw_tile(struct fp_raster *r, int k, int tile, fp_tri *tmp)
{
    fp_context *ctx = r->ctx;
    int x0 = (tile % r->tiles_x) * FP_TILE, y0 = (tile / r->tiles_x) * FP_TILE;
    int x1 = x0 + FP_TILE - 1, y1 = y0 + FP_TILE - 1, src, j;
    for (src = 0; src < r->nthreads; src++) {
        const fp_bin *b = &r->bins[(size_t)src * r->ntiles + tile];
        for (j = 0; j < b->n; j++) {
            uint32_t i = b->idx[j];
            fp_tri *t = &r->tri[i];
            if (!r->multi[i]) {
                ctx->derived.traverse(ctx, t);   /* only this worker touches it */
            } else {
                copy_clipped(tmp, t, x0, y0, x1, y1);
                ctx->derived.traverse(ctx, tmp);
                add_counts(&r->ws[(size_t)k * FP_BATCH + i], &tmp->st);
            }
        }
    }
}

#ifdef FP_HAVE_THREADS
static int take_tile(struct fp_raster *r)
{
    int t;
    pthread_mutex_lock(&r->mu);
    t = r->next_tile < r->ntiles ? r->next_tile++ : -1;
    pthread_mutex_unlock(&r->mu);
    return t;
}
#endif

static void job_tiles(struct fp_raster *r, int k)
{
    fp_tri *tmp = (fp_tri *)malloc(sizeof *tmp);
    int tile;
    if (!tmp) { r->oom = 1; return; }
#ifdef FP_HAVE_THREADS
    while ((tile = take_tile(r)) >= 0) draw_tile(r, k, tile, tmp);
#else
    for (tile = 0; tile < r->ntiles; tile++) draw_tile(r, k, tile, tmp);
#endif
    free(tmp);
}

static void run_job(struct fp_raster *r, int job, int k)
{
    if (job == 0) job_setup(r, k);
    else if (job == 1) job_tiles(r, k);
    else r->pfn(r->parg, k, r->nthreads);
}

#ifdef FP_HAVE_THREADS
typedef struct worker_arg { struct fp_raster *r; int k; } worker_arg;

static void *worker(void *arg)
{
    struct fp_raster *r = ((worker_arg *)arg)->r;
    int k = ((worker_arg *)arg)->k;
    unsigned seen = 0;   /* the pool starts at generation 0, before any job */
    free(arg);
    pthread_mutex_lock(&r->mu);
    for (;;) {
        int job;
        while (r->gen == seen && !r->quit) pthread_cond_wait(&r->go, &r->mu);
        if (r->quit) break;
        seen = r->gen;
        job = r->job;
        pthread_mutex_unlock(&r->mu);
        run_job(r, job, k);
        pthread_mutex_lock(&r->mu);
        if (--r->pending == 0) pthread_cond_signal(&r->done);
    }
    pthread_mutex_unlock(&r->mu);
    return NULL;
}
#endif

/* Runs the job on every worker, the calling thread being worker 0. */
static void run_parallel(struct fp_raster *r, int job)
{
#ifdef FP_HAVE_THREADS
    if (r->started) {
        pthread_mutex_lock(&r->mu);
        r->job = job;
        r->next_tile = 0;
        r->pending = r->nthreads - 1;
        r->gen++;
        pthread_cond_broadcast(&r->go);
        pthread_mutex_unlock(&r->mu);
        run_job(r, job, 0);
        pthread_mutex_lock(&r->mu);
        while (r->pending > 0) pthread_cond_wait(&r->done, &r->mu);
        pthread_mutex_unlock(&r->mu);
        return;
    }
#endif
    {
        int k;
#ifdef FP_HAVE_THREADS
        r->next_tile = 0;
#endif
        for (k = 0; k < r->nthreads; k++) run_job(r, job, k);
    }
}

void fp_raster_destroy(struct fp_raster *r)
{
    int i;
    if (!r) return;
#ifdef FP_HAVE_THREADS
    if (r->started) {
        pthread_mutex_lock(&r->mu);
        r->quit = 1;
        pthread_cond_broadcast(&r->go);
        pthread_mutex_unlock(&r->mu);
        for (i = 1; i < r->nthreads; i++) pthread_join(r->th[i], NULL);
    }
    pthread_mutex_destroy(&r->mu);
    pthread_cond_destroy(&r->go);
    pthread_cond_destroy(&r->done);
#endif
    if (r->bins)
        for (i = 0; i < r->nthreads * r->ntiles; i++) free(r->bins[i].idx);
    free(r->bins);
    free(r->ws);
    free(r->q);
    free(r->tri);
    free(r->status);
    free(r->multi);
    free(r);
}

static struct fp_raster *raster_create(fp_context *ctx)
{
    struct fp_raster *r = (struct fp_raster *)calloc(1, sizeof *r);
    int n = ctx->nthreads, i;
    if (!r) return NULL;
    r->nthreads = n;
    r->ctx = ctx;
    r->width = ctx->width;
    r->height = ctx->height;
    r->tiles_x = (ctx->width + FP_TILE - 1) / FP_TILE;
    r->tiles_y = (ctx->height + FP_TILE - 1) / FP_TILE;
    r->ntiles = r->tiles_x * r->tiles_y;
    r->q = (fp_qtri *)malloc(FP_BATCH * sizeof *r->q);
    r->tri = (fp_tri *)malloc(FP_BATCH * sizeof *r->tri);
    r->status = (unsigned char *)malloc(FP_BATCH);
    r->multi = (unsigned char *)malloc(FP_BATCH);
    r->bins = (fp_bin *)calloc((size_t)n * r->ntiles, sizeof *r->bins);
    r->ws = (fp_triangle_stats *)malloc((size_t)n * FP_BATCH * sizeof *r->ws);
#ifdef FP_HAVE_THREADS
    pthread_mutex_init(&r->mu, NULL);
    pthread_cond_init(&r->go, NULL);
    pthread_cond_init(&r->done, NULL);
#endif
    if (!r->q || !r->tri || !r->status || !r->multi || !r->bins || !r->ws) {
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
            r->quit = 1;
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
    if (ctx->nthreads < 2 || ctx->derived.raster != fp_raster_queue) return 0;
    if (ctx->raster && ctx->raster->flushing) return 0;
    if (!(r = pool(ctx)) || r->nq != 0) return 0;
    r->pfn = fn;
    r->parg = arg;
    run_parallel(r, 2);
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

void fp_raster_flush(fp_context *ctx)
{
    struct fp_raster *r = ctx ? ctx->raster : NULL;
    int i, k;
    if (!r || r->nq == 0 || r->flushing) return;
    r->flushing = 1;
    r->oom = 0;
    run_parallel(r, 0);
    run_parallel(r, 1);
    for (k = 0; k < r->nthreads; k++) add_setup_counts(&ctx->stats, &r->fs[k]);
    for (i = 0; i < r->nq; i++) {
        fp_tri *t = &r->tri[i];
        if (r->status[i] == FP_SETUP_REJECT) continue;
        if (r->status[i] == FP_SETUP_DRAW && r->multi[i])
            for (k = 0; k < r->nthreads; k++) add_counts(&t->st, &r->ws[(size_t)k * FP_BATCH + i]);
        finish_stats(ctx, &t->st);
    }
    for (i = 0; i < r->nthreads * r->ntiles; i++) r->bins[i].n = 0;
    r->nq = 0;
    r->flushing = 0;
    if (r->oom)
        fp_set_error(ctx, FP_OUT_OF_MEMORY, "rasterizer: no memory for a tile list: triangles lost");
}
