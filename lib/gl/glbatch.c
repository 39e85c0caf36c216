/*
 * glbatch.c - immediate-mode vertex batching (as Mesa's vbo module).
 *
 * glVertex between glBegin and glEnd does not transform or light its
 * vertex on the calling thread: it stores position, current normal and
 * current colour into the context's batch, and the batch reaches the core
 * as one fp_draw_elements call, whose vertex phase (transform, lighting,
 * clip codes, window transform) runs on the thread pool.  A vertex that
 * repeats one already in the batch (same position, normal and colour
 * bits; a mesh drawn as GL_TRIANGLES repeats each vertex about six times)
 * becomes an index of the first: the core lights it once.  Its result is
 * a function of those inputs and of the state, which is fixed during a
 * batch, so the pixels are those of drawing vertex by vertex.  When fewer
 * than a quarter of a batch's first 65536 vertices repeat (strips, fans),
 * the look-up stops for that batch.
 *
 * The look-up does not run in glVertex but when the batch is resolved,
 * before it is drawn (resolve): glVertex only appends.  A look-up reads a
 * hash slot and then the vertex it names, two dependent loads at places
 * no earlier vertex predicts (a mesh in an order of its own, such as the
 * bunny's, misses the cache on both for most vertices); over the whole
 * batch at once, the slots and vertices of the vertices PF ahead are
 * fetched (prefetched) while this one is compared, so the misses overlap.
 *
 * Consecutive glBegin/glEnd pairs of the same independent mode (points,
 * lines, triangles, quads) share a batch; each pair's incomplete last
 * primitive is dropped at glEnd, as GL does.  Every other GL command
 * draws the batch first (the generated entry points call
 * fpgl_batch_flush), so state changes, queries, glFlush/glFinish,
 * glReadPixels, glGetError and the OSMesa buffer calls see every vertex
 * drawn.  Commands allowed inside glBegin/glEnd that change state
 * (glMaterial, glCallList) and vertices with w != 1 switch the open pair
 * to the core's immediate mode: its stored vertices are replayed through
 * fp_begin/fp_vertex4f and the rest of the pair follows them there.
 *
 * Edge flags (glEdgeFlag, the edge flag array): in polygon mode GL_LINE
 * or GL_POINT, a vertex of GL_TRIANGLES, GL_QUADS or GL_POLYGON whose
 * edge flag is GL_FALSE switches its pair to the core's immediate mode
 * (fp_edge_flag before each vertex), as does a pair begun with the flag
 * GL_FALSE; so every stored vertex has the flag GL_TRUE, which is the
 * core's flag outside those pairs.  In GL_FILL the flag changes nothing
 * drawn and the pairs stay batched.
 *
 * The resolver: with two or more threads (fp_get_threads), a thread of
 * the batch's own resolves the vertices given so far while the calling
 * thread goes on storing the next ones.  Every RESOLVE_CHUNK vertices the
 * calling thread hands it the range given so far, when it holds none; it
 * looks the range up (the same resolve, in the same order, so the indices
 * and distinct vertices are the ones the calling thread would make) and
 * copies the range's distinct vertices into the core's arrays.  The
 * calling thread only appends past the range meanwhile; before anything
 * else touches the resolved part (a draw, a replay, growing the arrays,
 * freeing them), it waits for the range to be done (settle).  So a mesh's
 * look-ups overlap with the program's glNormal/glVertex calls, and a
 * draw resolves only the vertices given since the last hand-off.
 *
 * Current normal and colour: the layer keeps them (glGet reads them
 * there) and gives them to the core (fp_normal3f / fp_color4f, which
 * tracks the colour material) when a batch is drawn.  While colour
 * material is on, every glEnd draws its pair, so the tracked material
 * the core holds when a pair is drawn is the one it held before.
 */
#define _POSIX_C_SOURCE 200809L
#include "glcontext.h"
#include <stdlib.h>
#include <string.h>
#include <limits.h>
#include <stdio.h>
#ifndef _WIN32
#include <pthread.h>
#define FPGL_HAVE_THREADS 1
#endif

#define BATCH_MAX (1 << 18)    /* indices: a batch of independent primitives
                                * is drawn at a primitive boundary past this */
#define DEDUPE_PROBE 65536     /* vertices given before the repeat rate is judged:
                                * a mesh in an order of its own (the bunny)
                                * repeats few vertices in its first thousands */
#define VW 10                  /* floats of a stored vertex: x y z, nx ny nz, r g b a */
#define RESOLVE_CHUNK 8192     /* vertices given between hand-offs to the resolver */

/* Vertices per primitive of the modes whose pairs can share a batch, or 0. */
static int independent(GLenum mode)
{
    switch (mode) {
    case GL_POINTS: return 1;
    case GL_LINES: return 2;
    case GL_TRIANGLES: return 3;
    case GL_QUADS: return 4;
    default: return 0;
    }
}

static void resolver_stop(fpgl_batch *b);

void fpgl_batch_free(fpgl_ctx *c)
{
    fpgl_batch *b = &c->batch;
    resolver_stop(b);
    free(b->vtx);
    free(b->soa);
    free(b->idx);
    free(b->hash);
    free(b->tail_hash);
    memset(b, 0, sizeof *b);
}

/* The count below which fpgl_batch_vertex appends a vertex without its
 * slow path (slow_vertex): room for it and its index, and no hand-off due. */
static void set_limits(fpgl_batch *b)
{
    int lim = b->capi < b->capv ? b->capi : b->capv;
    b->ni_limit = b->post_at < lim ? b->post_at : lim;
}

static void settle(fpgl_batch *b);

static void reset(fpgl_batch *b)
{
    settle(b);
    b->nv = b->nres = b->ni = b->pair_start = 0;
    b->nsoa = 0;
    b->soa_failed = 0;   /* the next batch tries to allocate again */
    b->hits = 0;
    b->dedupe = 1;
    if (b->hash && b->hused) memset(b->hash, 0, ((size_t)b->hmask + 1) * sizeof *b->hash);
    b->hused = 0;
    b->post_at = b->no_resolver ? INT_MAX : RESOLVE_CHUNK;
    set_limits(b);
}

static void resolve(fpgl_batch *b);
static int soa_sync(fpgl_batch *b);

/* Give the current normal and colour to the core. */
static void sync_attribs(fpgl_ctx *c)
{
    fp_normal3f(c->fp, c->cur_normal[0], c->cur_normal[1], c->cur_normal[2]);
    fp_color4f(c->fp, c->cur_color[0], c->cur_color[1], c->cur_color[2], c->cur_color[3]);
}

/* The core's immediate mode for this pair: its stored vertices first. */
static void replay(fpgl_ctx *c, int from)
{
    fpgl_batch *b = &c->batch;
    fp_context *fp = c->fp;
    int k;
    resolve(b);
    fp_begin(fp, c->prim);
    for (k = from; k < b->ni; k++) {
        const float *v = b->vtx + (size_t)b->idx[k] * VW;
        fp_normal3fv(fp, v + 3);
        fp_color4fv(fp, v + 6);
        fp_vertex3fv(fp, v);
    }
}

/* Draw indices [0, n) of the batch; 0 when out of memory. */
static int draw(fpgl_ctx *c, int n)
{
    fpgl_batch *b = &c->batch;
    float *pos, *nrm, *col;
    if (n <= 0) return 1;
    resolve(b);
    if (!soa_sync(b)) return 0;
    pos = b->soa;
    nrm = pos + 3 * (size_t)b->capsoa;
    col = pos + 6 * (size_t)b->capsoa;
    fp_draw_elements(c->fp, b->mode, b->nv, pos, nrm, col, n, b->idx);
    return 1;
}

/* Draw everything stored (outside glBegin/glEnd, or at a primitive
 * boundary of a long pair of independent primitives). */
static void draw_all(fpgl_ctx *c)
{
    fpgl_batch *b = &c->batch;
    sync_attribs(c);
    if (!draw(c, b->ni)) {
        /* no memory for the core's arrays: the batch's vertices go through
         * the core's immediate mode as one pair of the batch's mode */
        GLenum prim = c->prim;
        c->prim = b->mode;
        replay(c, 0);
        fp_end(c->fp);
        c->prim = prim;
        sync_attribs(c);
    }
    reset(b);
    c->batch_pending = 0;
}

/* The open pair continues in the core's immediate mode. */
static void go_direct(fpgl_ctx *c)
{
    fpgl_batch *b = &c->batch;
    if (!draw(c, b->pair_start)) {   /* earlier pairs (colour material is off) */
        GLenum prim = c->prim;
        int ni = b->ni;
        c->prim = b->mode;
        b->ni = b->pair_start;
        replay(c, 0);
        fp_end(c->fp);
        b->ni = ni;
        c->prim = prim;
    }
    replay(c, b->pair_start);
    sync_attribs(c);
    reset(b);
    c->batch_pending = 0;
    c->batch_direct = 1;
}
void fpgl_batch_flush(fpgl_ctx *c)
{
    if (!c->fp) { c->batch_pending = 0; return; }
    if (c->in_begin) {
        if (!c->batch_direct) go_direct(c);
    } else {
        draw_all(c);
    }
}

/* The edge flag matters for the primitives of this mode. */
static int edge_flags_apply(const fpgl_ctx *c, GLenum mode)
{
    return (c->poly_mode[0] != GL_FILL || c->poly_mode[1] != GL_FILL) &&
           (mode == GL_TRIANGLES || mode == GL_QUADS || mode == GL_POLYGON);
}

void fpgl_batch_edge_flag(fpgl_ctx *c, GLboolean flag)
{
    c->edge_flag = flag;
    if (!c->fp) return;
    if (c->in_begin && !c->batch_direct && !flag && edge_flags_apply(c, c->prim))
        go_direct(c);
    if (c->batch_direct) fp_edge_flag(c->fp, flag);
}

void fpgl_batch_begin(fpgl_ctx *c, GLenum mode)
{
    fpgl_batch *b = &c->batch;
    if (!c->edge_flag && edge_flags_apply(c, mode)) {
        /* the pair runs in the core's immediate mode, flags per vertex */
        draw_all(c);
        b->mode = mode;
        fp_begin(c->fp, mode);
        fp_edge_flag(c->fp, 0);
        c->batch_direct = 1;
        return;
    }
    if (b->ni > 0 && !(mode == b->mode && independent(mode))) draw_all(c);
    b->mode = mode;
    b->pair_start = b->ni;
}

void fpgl_batch_end(fpgl_ctx *c)
{
    fpgl_batch *b = &c->batch;
    int per = independent(b->mode);
    if (c->batch_direct) {
        fp_end(c->fp);
        fp_edge_flag(c->fp, 1);   /* stored vertices have the flag GL_TRUE */
        c->batch_direct = 0;
        return;
    }
    if (per) b->ni -= (b->ni - b->pair_start) % per;   /* incomplete primitive */
    if (!per || (c->enables_bits & 2u)) draw_all(c);   /* 2u: GL_COLOR_MATERIAL */
}

static int grow(void **p, int *cap, int need, size_t elem)
{
    int n = *cap ? *cap : 1024;
    void *q;
    while (n < need) n *= 2;
    if (n == *cap) return 1;
    q = realloc(*p, (size_t)n * elem);
    if (!q) return 0;
    *p = q;
    *cap = n;
    return 1;
}

static uint64_t load64(const void *p) { uint64_t v; memcpy(&v, p, 8); return v; }

/* Slot of a vertex of VW words: a multiplicative hash of its position and
 * normal (vertices differing in colour only share a slot's probe
 * sequence; the comparison takes every word), its top bits. */
static inline uint32_t hash_bits(const float *v, int shift)
{
    uint64_t h = load64(v) * 0x9e3779b97f4a7c15ull;
    h = (h ^ (h >> 29) ^ load64(v + 2)) * 0xc2b2ae3d27d4eb4full;
    h = (h ^ (h >> 29) ^ load64(v + 4)) * 0x94d049bb133111ebull;
    return (uint32_t)(h >> shift);
}

static inline uint32_t hash_vertex(const fpgl_batch *b, const float *v)
{
    return hash_bits(v, b->hshift);
}

/* Two vertices with the same bits. */
static inline int same(const float *a, const float *v)
{
    return ((load64(a) ^ load64(v)) | (load64(a + 2) ^ load64(v + 2)) |
            (load64(a + 4) ^ load64(v + 4)) | (load64(a + 6) ^ load64(v + 6)) |
            (load64(a + 8) ^ load64(v + 8))) == 0;
}

/* A hash table of at least 2n slots holding the vertices stored so far. */
static int rehash(fpgl_batch *b, int n)
{
    int size = 1024, bits = 10, i;
    uint32_t *t;
    while (size < 2 * n) { size *= 2; bits++; }
    t = (uint32_t *)calloc((size_t)size, sizeof *t);
    if (!t) return 0;
    free(b->hash);
    b->hash = t;
    b->hmask = size - 1;
    b->hshift = 64 - bits;
    b->hused = 0;
    for (i = 0; i < b->nv; i++) {
        uint32_t h = hash_vertex(b, b->vtx + (size_t)i * VW);
        while (t[h]) h = (h + 1) & (uint32_t)b->hmask;
        t[h] = (uint32_t)i + 1;
        b->hused++;
    }
    return 1;
}

/* Out of memory: the pair goes on in immediate mode, this vertex first. */
static void direct_vertex(fpgl_ctx *c, float x, float y, float z)
{
    go_direct(c);
    fp_vertex4f(c->fp, x, y, z, 1.0f);
}

/* fpgl_batch_vertex's slow path, before the vertex is stored: the arrays
 * grown.  0 when the vertex went to the core's immediate mode instead
 * (out of memory). */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static int batch_room(fpgl_ctx *c, float x, float y, float z)
{
    fpgl_batch *b = &c->batch;
    settle(b);   /* the resolver reads the arrays */
    if ((b->ni == b->capi && !grow((void **)&b->idx, &b->capi, b->ni + 1, sizeof *b->idx)) ||
        (b->ni == b->capv && !grow((void **)&b->vtx, &b->capv, b->ni + 1, VW * sizeof(float)))) {
        direct_vertex(c, x, y, z);
        return 0;
    }
    set_limits(b);
    return 1;
}

/* A long pair: the complete primitives drawn, or a very long strip, fan
 * or polygon on in immediate mode. */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static void batch_full(fpgl_ctx *c)
{
    fpgl_batch *b = &c->batch;
    int per = independent(b->mode);
    if (per && (b->ni - b->pair_start) % per == 0) draw_all(c);
    else if (!per && b->ni - b->pair_start >= 4 * BATCH_MAX) go_direct(c);
}

#if defined(__GNUC__)
#define prefetch(p) __builtin_prefetch(p)
#else
#define prefetch(p) ((void)0)
#endif
#define PF 16   /* vertices ahead whose hash slot is fetched; the vertex a
                   slot names is fetched PF / 2 ahead, once the slot is in */

/* The vertices given since the last resolve, looked up while repeats are:
 * vertex i (at vtx + i * VW) becomes index idx[i] of the distinct
 * vertices, which are moved down to vtx + nv * VW (nv <= i: the move never
 * overwrites a vertex not yet resolved).  Slots and vertices are
 * prefetched; ring[j & (PF - 1)] holds the slot of vertex j for the PF vertices
 * from i on.  The table stays at most half full (rehash). */
static void resolve_to(fpgl_batch *b, int n)
{
    uint32_t ring[PF];
    int i = b->nres, j;
    float *const vtx = b->vtx;
    uint32_t *const idx = b->idx;
    if (i == n) return;
    while (i < n && b->dedupe) {
        /* a segment of vertices with no check inside: it ends at the
         * probe and where the table could reach half full */
        const uint32_t *hash;
        uint32_t mask, nv;
        int end = n, hits, hused;
        if (i == DEDUPE_PROBE && b->hits < DEDUPE_PROBE / 4) {
            b->dedupe = 0;   /* few repeats: not worth the look-ups */
            break;
        }
        if (2 * (b->hused + 1) > b->hmask + 1 && !rehash(b, b->hused + 1)) {
            b->dedupe = 0;
            break;
        }
        if (i < DEDUPE_PROBE && end > DEDUPE_PROBE) end = DEDUPE_PROBE;
        if (end - i > (b->hmask + 1) / 2 - b->hused) end = i + (b->hmask + 1) / 2 - b->hused;
        hash = b->hash;
        mask = (uint32_t)b->hmask;
        nv = (uint32_t)b->nv;
        hits = b->hits;
        hused = b->hused;
        for (j = i; j < n && j < i + PF; j++) {
            ring[j & (PF - 1)] = hash_vertex(b, vtx + (size_t)j * VW);
            prefetch(hash + ring[j & (PF - 1)]);
        }
        for (; i < end; i++) {
            const float *v = vtx + (size_t)i * VW;
            uint32_t h = ring[i & (PF - 1)], id;
            if (i + PF < n) {
                uint32_t hj = hash_vertex(b, v + PF * VW);
                ring[i & (PF - 1)] = hj;
                prefetch(hash + hj);
            }
            if (i + PF / 2 < n && (id = hash[ring[(i + PF / 2) & (PF - 1)]]) != 0)
                prefetch(vtx + (size_t)(id - 1) * VW);
            while ((id = hash[h]) != 0) {
                if (same(vtx + (size_t)(id - 1) * VW, v)) break;
                h = (h + 1) & mask;
            }
            if (id) {
                idx[i] = id - 1;
                hits++;
                continue;
            }
            b->hash[h] = nv + 1;
            hused++;
            if (nv != (uint32_t)i) memcpy(vtx + (size_t)nv * VW, v, VW * sizeof(float));
            idx[i] = nv++;
        }
        b->nv = (int)nv;
        b->hits = hits;
        b->hused = hused;
    }
    /* no look-up: each vertex is a distinct one */
    if (i < n && b->nv != i)
        memmove(vtx + (size_t)b->nv * VW, vtx + (size_t)i * VW, (size_t)(n - i) * VW * sizeof(float));
    for (; i < n; i++) idx[i] = (uint32_t)b->nv++;
    b->nres = n;
}

/* The distinct vertices not yet in the core's arrays copied there (the
 * arrays made for capv vertices first); 0 when out of memory. */
static int soa_sync(fpgl_batch *b)
{
    float *pos, *nrm, *col;
    int i;
    if (b->soa_failed) return 0;
    if (b->capsoa < b->nv) {
        float *p = (float *)realloc(b->soa, (size_t)b->capv * VW * sizeof(float));
        if (!p) { b->soa_failed = 1; return 0; }
        b->soa = p;
        b->capsoa = b->capv;
        b->nsoa = 0;   /* the arrays' offsets moved: copied again */
    }
    pos = b->soa;
    nrm = pos + 3 * (size_t)b->capsoa;
    col = pos + 6 * (size_t)b->capsoa;
    for (i = b->nsoa; i < b->nv; i++) {
        const float *v = b->vtx + (size_t)i * VW;
        memcpy(pos + 3 * (size_t)i, v, 12);
        memcpy(nrm + 3 * (size_t)i, v + 3, 12);
        memcpy(col + 4 * (size_t)i, v + 6, 16);
    }
    b->nsoa = b->nv;
    return 1;
}

/* ---- the resolver ------------------------------------------------------- */

#ifdef FPGL_HAVE_THREADS
struct fpgl_resolver {
    pthread_t th;
    pthread_mutex_t mu;
    pthread_cond_t go, done;     /* a range handed off / finished */
    fpgl_batch *b;
    int target;                  /* resolve up to here; under mu */
    int busy, quit;              /* under mu */
};

static void *resolver_main(void *arg)
{
    struct fpgl_resolver *r = (struct fpgl_resolver *)arg;
    pthread_mutex_lock(&r->mu);
    for (;;) {
        int target;
        while (!r->busy && !r->quit) pthread_cond_wait(&r->go, &r->mu);
        if (r->quit) break;
        target = r->target;
        pthread_mutex_unlock(&r->mu);
        resolve_to(r->b, target);
        soa_sync(r->b);
        pthread_mutex_lock(&r->mu);
        if (r->target > target) continue;   /* the range was extended (resolve) */
        r->busy = 0;
        pthread_cond_signal(&r->done);
    }
    pthread_mutex_unlock(&r->mu);
    return NULL;
}

/* Wait until the resolver holds no range: the batch is the calling
 * thread's again. */
static void settle(fpgl_batch *b)
{
    struct fpgl_resolver *r = b->rs;
    if (!r) return;
    pthread_mutex_lock(&r->mu);
    while (r->busy) pthread_cond_wait(&r->done, &r->mu);
    pthread_mutex_unlock(&r->mu);
}

static void resolver_stop(fpgl_batch *b)
{
    struct fpgl_resolver *r = b->rs;
    if (!r) return;
    pthread_mutex_lock(&r->mu);
    r->quit = 1;
    pthread_cond_signal(&r->go);
    pthread_mutex_unlock(&r->mu);
    pthread_join(r->th, NULL);
    pthread_cond_destroy(&r->go);
    pthread_cond_destroy(&r->done);
    pthread_mutex_destroy(&r->mu);
    free(r);
    b->rs = NULL;
}

static struct fpgl_resolver *resolver_start(fpgl_batch *b)
{
    struct fpgl_resolver *r = (struct fpgl_resolver *)calloc(1, sizeof *r);
    if (!r) return NULL;
    r->b = b;
    if (pthread_mutex_init(&r->mu, NULL) != 0) { free(r); return NULL; }
    if (pthread_cond_init(&r->go, NULL) != 0) goto fail_go;
    if (pthread_cond_init(&r->done, NULL) != 0) goto fail_done;
    if (pthread_create(&r->th, NULL, resolver_main, r) != 0) goto fail_thread;
    return r;
fail_thread:
    pthread_cond_destroy(&r->done);
fail_done:
    pthread_cond_destroy(&r->go);
fail_go:
    pthread_mutex_destroy(&r->mu);
    free(r);
    return NULL;
}

/* At b->post_at vertices given: the range given so far to the resolver
 * when it holds none (started at the first hand-off of a context with two
 * or more threads); the next hand-off due RESOLVE_CHUNK vertices on, or
 * sooner when it was busy. */
static void hand_off(fpgl_ctx *c, fpgl_batch *b)
{
    struct fpgl_resolver *r = b->rs;
    int busy;
    if (!r) {
        if (fp_get_threads(c->fp) < 2) {
            b->post_at = INT_MAX;   /* not in this batch */
            return;
        }
        if (!(r = b->rs = resolver_start(b))) {
            b->no_resolver = 1;
            b->post_at = INT_MAX;   /* never in this context */
            return;
        }
    }
    pthread_mutex_lock(&r->mu);
    busy = r->busy;
    if (!busy) {
        r->target = b->ni;
        r->busy = 1;
        pthread_cond_signal(&r->go);
    }
    pthread_mutex_unlock(&r->mu);
    b->post_at = b->ni + (busy ? RESOLVE_CHUNK / 8 : RESOLVE_CHUNK);
}
#else
static void settle(fpgl_batch *b) { (void)b; }
static void resolver_stop(fpgl_batch *b) { (void)b; }
static void hand_off(fpgl_ctx *c, fpgl_batch *b)
{
    (void)c;
    b->post_at = INT_MAX;
}
#endif

/* Vertices [lo, hi) resolved on their own, with the tail table (no
 * look-up in the batch's table): the distinct ones compacted in place to
 * lo, lo + 1, ..., and each vertex's index set to its distinct one's
 * position there.  Returns their number, or -1 (nothing done) when there
 * is no memory for the table. */
static int resolve_tail(fpgl_batch *b, int lo, int hi)
{
    float *const vtx = b->vtx;
    uint32_t *const idx = b->idx;
    uint32_t *t, mask;
    int size = 1024, bits = 10, shift, i, k = 0;
    while (size < 2 * (hi - lo)) { size *= 2; bits++; }
    if (b->tail_cap < size) {
        free(b->tail_hash);
        b->tail_cap = 0;
        if (!(b->tail_hash = (uint32_t *)malloc((size_t)size * sizeof *t))) return -1;
        b->tail_cap = size;
    }
    t = b->tail_hash;
    memset(t, 0, (size_t)size * sizeof *t);
    mask = (uint32_t)size - 1;
    shift = 64 - bits;
    for (i = lo; i < hi; i++) {
        const float *v = vtx + (size_t)i * VW;
        uint32_t h = hash_bits(v, shift), id;
        while ((id = t[h]) != 0) {
            if (same(vtx + (size_t)(lo + (int)id - 1) * VW, v)) break;
            h = (h + 1) & mask;
        }
        if (id) {
            idx[i] = (uint32_t)(lo + (int)id - 1);
            continue;
        }
        t[h] = (uint32_t)k + 1;
        if (lo + k != i) memcpy(vtx + (size_t)(lo + k) * VW, v, VW * sizeof(float));
        idx[i] = (uint32_t)(lo + k++);
    }
    return k;
}

/* Every vertex given resolved (the resolver's range finished first).
 * With the resolver behind (it holds a range and at least SPLIT_MIN
 * vertices lie past it), its range is extended by two fifths of the rest,
 * to lo, and the calling thread resolves the tail [lo, ni) itself
 * meanwhile, with a table of its own (resolve_tail), and then appends the
 * tail's distinct vertices to the resolver's: the two parts run at once
 * instead of one after the other (bunny, 208 k vertices: about 1.5 ms of
 * the calling thread's resolving alone at each draw before).  A vertex in both
 * parts is then kept twice; both copies give the core the same bits, so
 * the pixels are the same as with one look-up.  FASTPHONG_RESOLVE_SPLIT=1
 * (tests) splits every resolve of two vertices or more at its middle, on
 * the calling thread alone when the resolver holds nothing, so that the
 * merge runs whatever the timing. */
#define SPLIT_MIN 16384

static int split_forced(void)
{
    const char *e = getenv("FASTPHONG_RESOLVE_SPLIT");   /* once per resolve */
    return e && e[0] == '1';
}

static void resolve(fpgl_batch *b)
{
    const int min = split_forced() ? 2 : SPLIT_MIN;
    int lo = -1, k;
#ifdef FPGL_HAVE_THREADS
    struct fpgl_resolver *r = b->rs;
    if (r) {
        pthread_mutex_lock(&r->mu);
        if (r->busy && b->ni - r->target >= min) {
            /* the resolver goes on to lo, two fifths of the rest, after
             * the range it holds; the calling thread takes the tail */
            lo = r->target + (int)((long)(b->ni - r->target) * 2 / 5);
            r->target = lo;
        }
        pthread_mutex_unlock(&r->mu);
    }
#endif
    if (lo < 0 && split_forced() && b->ni - b->nres >= min) {
        settle(b);
        lo = b->nres + (b->ni - b->nres) / 2;
        resolve_to(b, lo);
    }
    if (lo < 0 || b->ni - lo < min || (k = resolve_tail(b, lo, b->ni)) < 0) {
        settle(b);
        resolve_to(b, b->ni);
        return;
    }
    settle(b);   /* the head [.., lo) resolved: its distinct vertices are [0, nv) */
    {
        const int nv = b->nv, n = b->ni;
        const uint32_t off = (uint32_t)(lo - nv);
        int i;
        if (off) {
            memmove(b->vtx + (size_t)nv * VW, b->vtx + (size_t)lo * VW, (size_t)k * VW * sizeof(float));
            for (i = lo; i < n; i++) b->idx[i] -= off;
        }
        b->nv = nv + k;
        b->nres = n;
    }
}

/* Append a vertex (room checked). */
static inline void store(fpgl_ctx *c, fpgl_batch *b, float x, float y, float z)
{
    float *v = b->vtx + (size_t)b->ni++ * VW;
    v[0] = x; v[1] = y; v[2] = z;
    memcpy(v + 3, c->cur_normal, 12);
    memcpy(v + 6, c->cur_color, 16);
    c->batch_pending = 1;
}

/* A vertex at the limit: room made first (batch_room). */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static void slow_vertex(fpgl_ctx *c, float x, float y, float z)
{
    fpgl_batch *b = &c->batch;
    if ((b->ni == b->capi || b->ni == b->capv) && !batch_room(c, x, y, z)) return;
    store(c, b, x, y, z);
    if (b->ni >= b->post_at) hand_off(c, b);
    set_limits(b);
    if (b->ni >= BATCH_MAX) batch_full(c);
}

/* The path of every vertex of a lit mesh.  Below the limit nothing but
 * the append is done, and the calls out are tail calls (no registers to
 * save on the way). */
void fpgl_batch_vertex(fpgl_ctx *c, float x, float y, float z)
{
    fpgl_batch *b = &c->batch;
    if (b->ni >= b->ni_limit) {
        slow_vertex(c, x, y, z);
        return;
    }
    store(c, b, x, y, z);
    if (b->ni >= BATCH_MAX) batch_full(c);
}
