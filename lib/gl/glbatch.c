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
 * batch, so the pixels are those of drawing vertex by vertex.  When few
 * vertices repeat (strips, fans), the look-up stops for that batch.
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
 * Current normal and colour: the layer keeps them (glGet reads them
 * there) and gives them to the core (fp_normal3f / fp_color4f, which
 * tracks the colour material) when a batch is drawn.  While colour
 * material is on, every glEnd draws its pair, so the tracked material
 * the core holds when a pair is drawn is the one it held before.
 */
#include "glcontext.h"
#include <stdlib.h>
#include <string.h>

#define BATCH_MAX (1 << 18)    /* indices: a batch of independent primitives
                                * is drawn at a primitive boundary past this */
#define DEDUPE_PROBE 4096      /* vertices before the repeat rate is judged */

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

void fpgl_batch_free(fpgl_ctx *c)
{
    fpgl_batch *b = &c->batch;
    free(b->pos);
    free(b->nrm);
    free(b->col);
    free(b->idx);
    free(b->hash);
    memset(b, 0, sizeof *b);
}

static void reset(fpgl_batch *b)
{
    b->nv = b->ni = b->pair_start = 0;
    b->hits = 0;
    b->dedupe = 1;
    if (b->hash && b->hused) memset(b->hash, 0, ((size_t)b->hmask + 1) * sizeof *b->hash);
    b->hused = 0;
}

/* Give the current normal and colour to the core. */
static void sync_attribs(fpgl_ctx *c)
{
    fp_normal3f(c->fp, c->cur_normal[0], c->cur_normal[1], c->cur_normal[2]);
    fp_color4f(c->fp, c->cur_color[0], c->cur_color[1], c->cur_color[2], c->cur_color[3]);
}

/* Draw indices [0, n) of the batch. */
static void draw(fpgl_ctx *c, int n)
{
    fpgl_batch *b = &c->batch;
    if (n <= 0) return;
    fp_draw_elements(c->fp, b->mode, b->nv, b->pos, b->nrm, b->col, n, b->idx);
}

/* Draw everything stored (outside glBegin/glEnd). */
static void draw_all(fpgl_ctx *c)
{
    fpgl_batch *b = &c->batch;
    sync_attribs(c);
    draw(c, b->ni);
    reset(b);
    c->batch_pending = 0;
}

/* The open pair continues in the core's immediate mode. */
static void go_direct(fpgl_ctx *c)
{
    fpgl_batch *b = &c->batch;
    fp_context *fp = c->fp;
    int k;
    draw(c, b->pair_start);   /* earlier pairs (colour material is off) */
    fp_begin(fp, c->prim);
    for (k = b->pair_start; k < b->ni; k++) {
        size_t i = b->idx[k];
        fp_normal3fv(fp, b->nrm + 3 * i);
        fp_color4fv(fp, b->col + 4 * i);
        fp_vertex3fv(fp, b->pos + 3 * i);
    }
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

void fpgl_batch_begin(fpgl_ctx *c, GLenum mode)
{
    fpgl_batch *b = &c->batch;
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

/* A vertex as the words of its position, normal and colour. */
typedef struct key { uint32_t w[10]; } key;

static void make_key(key *k, const float *p, const float *n, const float *col)
{
    memcpy(k->w, p, 12);
    memcpy(k->w + 3, n, 12);
    memcpy(k->w + 6, col, 16);
}

static uint64_t load64(const void *p) { uint64_t v; memcpy(&v, p, 8); return v; }
static uint64_t load32(const void *p) { uint32_t v; memcpy(&v, p, 4); return v; }

/* Slot of a key: a multiplicative hash, its top bits. */
static uint32_t hash_key(const fpgl_batch *b, const key *k)
{
    const uint32_t *w = k->w;
    uint64_t h = ((uint64_t)w[0] | (uint64_t)w[1] << 32) * 0x9e3779b97f4a7c15ull;
    h = (h ^ (h >> 29) ^ ((uint64_t)w[2] | (uint64_t)w[3] << 32)) * 0xc2b2ae3d27d4eb4full;
    h = (h ^ (h >> 29) ^ ((uint64_t)w[4] | (uint64_t)w[5] << 32)) * 0x165667b19e3779f9ull;
    h = (h ^ (h >> 29) ^ ((uint64_t)w[6] | (uint64_t)w[7] << 32)) * 0x27d4eb2f165667c5ull;
    h = (h ^ (h >> 29) ^ ((uint64_t)w[8] | (uint64_t)w[9] << 32)) * 0x94d049bb133111ebull;
    return (uint32_t)(h >> b->hshift);
}

/* Stored vertex i has the bits of key k. */
static int same(const fpgl_batch *b, uint32_t i, const key *k)
{
    const float *p = b->pos + 3 * (size_t)i, *n = b->nrm + 3 * (size_t)i,
                *c = b->col + 4 * (size_t)i;
    const uint32_t *w = k->w;
    uint64_t d = (load64(p) ^ ((uint64_t)w[0] | (uint64_t)w[1] << 32)) |
                 (load32(p + 2) ^ w[2]) |
                 (load64(n) ^ ((uint64_t)w[3] | (uint64_t)w[4] << 32)) |
                 (load32(n + 2) ^ w[5]) |
                 (load64(c) ^ ((uint64_t)w[6] | (uint64_t)w[7] << 32)) |
                 (load64(c + 2) ^ ((uint64_t)w[8] | (uint64_t)w[9] << 32));
    return d == 0;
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
        key k;
        uint32_t h;
        make_key(&k, b->pos + 3 * (size_t)i, b->nrm + 3 * (size_t)i, b->col + 4 * (size_t)i);
        h = hash_key(b, &k);
        while (t[h]) h = (h + 1) & (uint32_t)b->hmask;
        t[h] = (uint32_t)i + 1;
        b->hused++;
    }
    return 1;
}

/* Room for one more stored vertex. */
static int room(fpgl_batch *b)
{
    int cap = b->capv;
    if (b->nv < cap) return 1;
    if (!grow((void **)&b->pos, &cap, b->nv + 1, 3 * sizeof(float))) return 0;
    cap = b->capv;
    if (!grow((void **)&b->nrm, &cap, b->nv + 1, 3 * sizeof(float))) return 0;
    cap = b->capv;
    if (!grow((void **)&b->col, &cap, b->nv + 1, 4 * sizeof(float))) return 0;
    b->capv = cap;
    return 1;
}

/* Out of memory: the pair goes on in immediate mode, this vertex first. */
static void direct_vertex(fpgl_ctx *c, float x, float y, float z)
{
    go_direct(c);
    fp_vertex4f(c->fp, x, y, z, 1.0f);
}

void fpgl_batch_vertex(fpgl_ctx *c, float x, float y, float z)
{
    fpgl_batch *b = &c->batch;
    const float *n = c->cur_normal, *col = c->cur_color;
    float p[3];
    key k;
    uint32_t h = 0, id = 0;
    int found = 0;
    p[0] = x; p[1] = y; p[2] = z;
    if (b->ni == b->capi && !grow((void **)&b->idx, &b->capi, b->ni + 1, sizeof *b->idx)) {
        direct_vertex(c, x, y, z);
        return;
    }
    if (b->dedupe && b->nv == DEDUPE_PROBE && b->hits < DEDUPE_PROBE / 8) b->dedupe = 0;
    if (b->dedupe && 2 * (b->hused + 1) > b->hmask + 1 && !rehash(b, b->hused + 1))
        b->dedupe = 0;
    if (b->dedupe) {
        make_key(&k, p, n, col);
        h = hash_key(b, &k);
        while ((id = b->hash[h]) != 0) {
            if (same(b, id - 1, &k)) { found = 1; break; }
            h = (h + 1) & (uint32_t)b->hmask;
        }
    }
    if (found) {
        b->idx[b->ni++] = id - 1;
        b->hits++;
    } else {
        if (!room(b)) { direct_vertex(c, x, y, z); return; }
        if (b->dedupe) { b->hash[h] = (uint32_t)b->nv + 1; b->hused++; }
        memcpy(b->pos + 3 * (size_t)b->nv, p, 12);
        memcpy(b->nrm + 3 * (size_t)b->nv, n, 12);
        memcpy(b->col + 4 * (size_t)b->nv, col, 16);
        b->idx[b->ni++] = (uint32_t)b->nv++;
    }
    c->batch_pending = 1;
    if (b->ni >= BATCH_MAX) {
        int per = independent(b->mode);
        /* a long pair of independent primitives: draw the complete ones */
        if (per && (b->ni - b->pair_start) % per == 0) {
            sync_attribs(c);
            draw(c, b->ni);
            reset(b);
        }
    }
}
