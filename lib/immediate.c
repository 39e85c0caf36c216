/*
 * immediate.c - begin/end, vertex attributes and the bulk indexed draw.
 * Each vertex is transformed and lit as it arrives and handed to primitive
 * assembly (geometry.c).
 */
#include "context.h"
#include "raster.h"
#include <string.h>
#include <math.h>
#include <stdlib.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

static int valid_mode(fp_enum mode)
{
    return mode <= FP_POLYGON;   /* FP_POINTS (0) .. FP_POLYGON (9) */
}

void fp_begin(fp_context *ctx, fp_enum mode)
{
    if (!ctx) return;
    if (ctx->in_begin) {
        fp_set_error(ctx, FP_INVALID_OPERATION, "fp_begin: already between fp_begin and fp_end");
        return;
    }
    if (!valid_mode(mode)) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_begin: bad primitive mode 0x%04x", mode);
        return;
    }
    fp_validate(ctx);
    ctx->in_begin = 1;
    ctx->prim_mode = mode;
    fp_assembler_reset(&ctx->asm_state);
}

void fp_end(fp_context *ctx)
{
    if (!ctx) return;
    if (!ctx->in_begin) {
        fp_set_error(ctx, FP_INVALID_OPERATION, "fp_end without fp_begin");
        return;
    }
    ctx->in_begin = 0;
    if (ctx->prim_mode == FP_LINE_LOOP) fp_assemble_close(ctx);
    if (ctx->poly_unfilled) fp_assemble_unfilled_close(ctx, ctx->prim_mode);
    fp_raster_flush(ctx);   /* the call returns with its pixels drawn */
}

void fp_vertex4f(fp_context *ctx, float x, float y, float z, float w)
{
    fp_assembler *as;
    fp_vertex *v;
    float obj[4];
    if (!ctx) return;
    if (!ctx->in_begin) {
        fp_set_error(ctx, FP_INVALID_OPERATION, "fp_vertex outside fp_begin/fp_end: ignored");
        return;
    }
    if (ctx->dirty) fp_validate(ctx);   /* a material changed inside begin/end */
    obj[0] = x; obj[1] = y; obj[2] = z; obj[3] = w;
    as = &ctx->asm_state;
    v = as->count == 0 ? &as->first_store : &as->store[as->count & 3];
    fp_geom_vertex(ctx, obj, ctx->cur_normal, ctx->cur_color, v);
    v->edge = ctx->edge_flag;
    fp_assemble(ctx, ctx->prim_mode, v);
}

void fp_vertex3f(fp_context *ctx, float x, float y, float z)
{
    fp_vertex4f(ctx, x, y, z, 1.0f);
}

void fp_vertex3fv(fp_context *ctx, const float v[3])
{
    if (!ctx) return;
    if (!v) { fp_set_error(ctx, FP_INVALID_VALUE, "fp_vertex3fv: NULL pointer"); return; }
    fp_vertex4f(ctx, v[0], v[1], v[2], 1.0f);
}

void fp_normal3f(fp_context *ctx, float x, float y, float z)
{
    if (!ctx) return;
    ctx->cur_normal[0] = x; ctx->cur_normal[1] = y; ctx->cur_normal[2] = z;
}

void fp_normal3fv(fp_context *ctx, const float n[3])
{
    if (!ctx) return;
    if (!n) { fp_set_error(ctx, FP_INVALID_VALUE, "fp_normal3fv: NULL pointer"); return; }
    fp_normal3f(ctx, n[0], n[1], n[2]);
}

void fp_color4f(fp_context *ctx, float r, float g, float b, float a)
{
    if (!ctx) return;
    ctx->cur_color[0] = r; ctx->cur_color[1] = g;
    ctx->cur_color[2] = b; ctx->cur_color[3] = a;
    if (ctx->enables & FP_EN_COLOR_MATERIAL) {
        /* GL: the tracked material follows the current colour. */
        if (ctx->cm_face != FP_BACK) fp_material_track(&ctx->material[0], ctx->cm_mode, ctx->cur_color);
        if (ctx->cm_face != FP_FRONT) fp_material_track(&ctx->material[1], ctx->cm_mode, ctx->cur_color);
        ctx->dirty |= FP_DIRTY_MATERIAL;
    }
}

void fp_color3f(fp_context *ctx, float r, float g, float b)
{
    fp_color4f(ctx, r, g, b, 1.0f);
}

void fp_color4fv(fp_context *ctx, const float c[4])
{
    if (!ctx) return;
    if (!c) { fp_set_error(ctx, FP_INVALID_VALUE, "fp_color4fv: NULL pointer"); return; }
    fp_color4f(ctx, c[0], c[1], c[2], c[3]);
}

void fp_edge_flag(fp_context *ctx, int flag)
{
    if (!ctx) return;
    ctx->edge_flag = flag != 0;
}

int fp_edge_flag_value(fp_context *ctx)
{
    return ctx ? ctx->edge_flag : 1;
}

typedef struct vertex_job {
    const fp_context *ctx;
    fp_vertex_arrays va;
    fp_vertex *vb;
    int nvertices;
    uint64_t zero[FP_MAX_THREADS];   /* zero normals, per slice */
} vertex_job;

/* Worker k of n: the k-th contiguous slice of the vertices, by the vertex
 * function validate chose (the scalar one or its SIMD twin: same bits). */
static void vertex_range(void *arg, int k, int n)
{
    vertex_job *j = (vertex_job *)arg;
    int lo = (int)((long)j->nvertices * k / n), hi = (int)((long)j->nvertices * (k + 1) / n);
    j->ctx->derived.vertices(j->ctx, &j->va, lo, hi, j->vb, &j->zero[k]);
}

/* The position of the first index >= n, or -1: a branch-free pass (four
 * at a time with SSE2: unsigned compares as signed ones of the values
 * minus 2^31), and the position looked for only when there is one. */
static int first_bad_index(const unsigned *idx, int count, unsigned n)
{
    int i = 0;
    unsigned bad = 0;
#if defined(__SSE2__)
    {
        const __m128i bias = _mm_set1_epi32((int)0x80000000u);
        const __m128i lim = _mm_set1_epi32((int)((n - 1u) ^ 0x80000000u));
        __m128i acc = _mm_setzero_si128();
        for (; i + 4 <= count; i += 4) {
            __m128i v = _mm_xor_si128(_mm_loadu_si128((const __m128i *)(const void *)(idx + i)), bias);
            acc = _mm_or_si128(acc, _mm_cmpgt_epi32(v, lim));   /* idx > n - 1 */
        }
        bad = (unsigned)_mm_movemask_epi8(acc);
    }
#endif
    for (; i < count; i++) bad |= (unsigned)(idx[i] >= n);
    if (!bad) return -1;
    for (i = 0; i < count; i++)
        if (idx[i] >= n) return i;
    return -1;
}

void fp_draw_elements(fp_context *ctx, fp_enum mode, int nvertices,
                      const float *positions, const float *normals,
                      const float *colors, int count, const unsigned *indices)
{
    fp_draw_elements_edges(ctx, mode, nvertices, positions, normals, colors, NULL, count,
                           indices);
}

void fp_draw_elements_edges(fp_context *ctx, fp_enum mode, int nvertices,
                            const float *positions, const float *normals,
                            const float *colors, const unsigned char *edge_flags,
                            int count, const unsigned *indices)
{
    fp_vertex *vb;
    int i;
    OUTSIDE_BEGIN_KEEP(ctx, "fp_draw_elements");
    if (!valid_mode(mode)) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_draw_elements: bad primitive mode 0x%04x", mode);
        return;
    }
    if (nvertices < 0 || count < 0) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_draw_elements: negative count");
        return;
    }
    if (nvertices == 0 || count == 0) return;
    if (!positions) {
        fp_set_error(ctx, FP_INVALID_VALUE, "fp_draw_elements: NULL positions");
        return;
    }
    if (!indices && count > nvertices) {
        fp_set_error(ctx, FP_INVALID_VALUE,
                     "fp_draw_elements: %d vertices requested, %d given", count, nvertices);
        return;
    }
    if (indices && (i = first_bad_index(indices, count, (unsigned)nvertices)) >= 0) {
        fp_set_error(ctx, FP_INVALID_VALUE,
                     "fp_draw_elements: index %u at %d out of range (%d vertices)",
                     indices[i], i, nvertices);
        return;
    }
    vb = (fp_vertex *)malloc((size_t)nvertices * sizeof *vb);
    if (!vb) {
        fp_set_error(ctx, FP_OUT_OF_MEMORY, "fp_draw_elements: %d vertices", nvertices);
        return;
    }
    fp_validate(ctx);
    {
        /* each vertex transformed and lit once, in parallel on the pool
         * when there is one (the vertices are independent) */
        vertex_job j;
        int k;
        j.ctx = ctx;
        j.va.positions = positions; j.va.normals = normals; j.va.colors = colors;
        j.va.edges = edge_flags;
        j.vb = vb; j.nvertices = nvertices;
        memset(j.zero, 0, sizeof j.zero);
        if (nvertices < 256 || !fp_raster_parallel(ctx, vertex_range, &j))
            vertex_range(&j, 0, 1);
        for (k = 0; k < FP_MAX_THREADS; k++) ctx->stats.zero_normals += j.zero[k];
    }
    fp_assembler_reset(&ctx->asm_state);
    /* triangles assembled, clipped and set up on the pool when there is
     * one; else one by one through primitive assembly */
    if (!fp_raster_draw_indexed(ctx, mode, vb, nvertices, count, indices)) {
        if (mode == FP_TRIANGLES && !ctx->poly_unfilled) {
            /* fp_assemble's triangles, without its per-vertex state */
            for (i = 0; i + 2 < count; i += 3) {
                const fp_vertex *c = &vb[indices ? indices[i + 2] : (unsigned)i + 2];
                fp_geom_triangle(ctx, &vb[indices ? indices[i] : (unsigned)i],
                                 &vb[indices ? indices[i + 1] : (unsigned)i + 1], c, c);
            }
        } else {
            for (i = 0; i < count; i++)
                fp_assemble(ctx, mode, &vb[indices ? indices[i] : (unsigned)i]);
            if (mode == FP_LINE_LOOP) fp_assemble_close(ctx);
            if (ctx->poly_unfilled) fp_assemble_unfilled_close(ctx, mode);
        }
    }
    free(vb);
    fp_raster_flush(ctx);   /* the call returns with its pixels drawn */
}
