/*
 * tri.h - one triangle as the rasterizer's stages see it: the window-space
 * vertex (geometry -> setup), the register block (setup -> traversal ->
 * function unit), the function unit's per-triangle constants and the span
 * (traversal -> span function -> frame-buffer accessor).
 *
 * Flow (raster.c is the driver): geometry emits fp_wvert triples; setup
 * fills the edge functions, box, depth and q planes of an fp_tri; the
 * function unit adds the attribute registers and fp_shade; a traversal
 * walks the box and hands fp_span runs to the span function chosen at
 * validate.
 */
#ifndef FP_TRI_H
#define FP_TRI_H

#include "fastphong.h"
#include "interp.h"
#include "lighting.h"

struct fp_vertex;
struct fp_fb;
struct fp_tri;

#define FP_MAX_LIN  12
#define FP_MAX_QUAD 20   /* F_R, F_G, F_B + 2 per light, 8 lights */

/* Why a fast-Phong triangle is shaded exactly (fp_triangle_stats.exact). */
typedef enum fp_fallback {
    FP_FALLBACK_NONE = 0,
    FP_FALLBACK_RANGE = 1,      /* a quadratic out of range, or a zero normal */
    FP_FALLBACK_TOLERANCE = 2,  /* error estimate above the tolerance         */
    FP_FALLBACK_SMALL = 3       /* too small for a quadratic to pay off       */
} fp_fallback;

/* A vertex in window space. */
typedef struct fp_wvert {
    int32_t x, y;          /* window position, 1/256 pixel (8 sub-pixel bits) */
    double z;              /* window depth, [0,1]                             */
    double invw;           /* 1 / clip w                                      */
    const struct fp_vertex *v;
} fp_wvert;

/* A light the fast-Phong unit handles per pixel (not folded into F). */
typedef struct fp_fast_light {
    int qd;            /* register of N.L/|N|; -1: folded into F (N.L > 0) */
    int qs;            /* register of N.H/|N| or of the whole specular
                          term; -1: no specular                          */
    float dcol[3];     /* diffuse colour factor (material * light * att) */
    float scol[3];     /* specular colour factor                         */
} fp_fast_light;

/* Per-triangle constants of the function unit. */
typedef struct fp_shade {
    int kind;
    int persp;            /* 1/w differs between vertices                */
    int dm;               /* depth mode                                  */
    int cm;               /* colour material: per-pixel colour tracked   */
    int back;             /* back face lit (two-sided): negate normal    */
    uint8_t flat_rgba[4];
    /* register offsets in fp_tri.lin, -1 when absent */
    int lin_c, lin_n, lin_p, lin_q;
    /* exact Phong */
    const fp_lightset *ls;
    fp_material mat;      /* material of the face being drawn */
    unsigned cm_mode;
    unsigned trk;         /* fast Phong: FP_TRK_* fields tracking colour  */
    /* fast Phong: registers 0..2 are F_R, F_G, F_B (constant terms and
     * folded lights), then the per-pixel lights' registers */
    int nl;
    fp_fast_light fl[FP_MAX_LIGHTS];
    float amb[3];         /* ambient light sum, for tracked ambient      */
    float alpha;
    const float *powtab;  /* FP_POW_TABLE_SIZE+1 entries of s^shininess  */
    int any_spec;
    int spec_quadratic;   /* qs holds the whole term, not N.H/|N|        */
} fp_shade;

struct fp_gather;

/* A run of pixels in one row, with the interpolators' current registers
 * (value at the first pixel and increment towards the next, in dir). */
typedef struct fp_span {
    int x, y, dir, n;
    fp_reg z, dz;
    fp_reg lin[FP_MAX_LIN], dlin[FP_MAX_LIN];
    fp_reg qf[FP_MAX_QUAD], qd[FP_MAX_QUAD], qdd[FP_MAX_QUAD];
    struct fp_gather *gather;   /* NULL, or where a span function may queue
                                   the pixels of a short span (below) */
} fp_span;

typedef void (*fp_span_fn)(const struct fp_fb *fb, struct fp_tri *t,
                           fp_span *s);

/* Pixels of one triangle queued by the SIMD exact-Phong span function
 * (span_simd.h).  A small triangle's rows hold a few pixels each, and a
 * vector step on one row leaves most lanes idle; so a short span does its
 * depth test and depth write at once, pixel by pixel, and queues the
 * pixels that pass with their registers (the span's first pixel plus j
 * steps, modulo 2^64 as the scalar steps), and a full queue is shaded as
 * one vector step over pixels of several rows.  The traversal that offers
 * the queue (fp_span.gather) drains it before it ends, so every pixel of
 * the triangle is drawn, and counted, before the next triangle.  A
 * triangle's pixels are distinct, so only the colour waits, never a
 * depth test that a later pixel of the same triangle depends on. */
#define FP_GATHER_LANES 8
typedef struct fp_gather {
    int n;                        /* queued, < the span function's lanes */
    void (*flush)(struct fp_tri *t, struct fp_gather *g);
    uint8_t *cp[FP_GATHER_LANES];     /* the pixel's colour */
    int64_t px[FP_GATHER_LANES][8];   /* its registers' bits: those the kind
                                         reads, in the span function's order */
} fp_gather;

/* Draw what a traversal's span functions queued (fp_gather). */
static inline void fp_gather_drain(struct fp_tri *t, fp_gather *g)
{
    if (g->n) g->flush(t, g);
}

/* A row's run of covered pixels for a batch span function: the n pixels
 * from (x, y) on, in +x.  The batch function makes the registers at each
 * run's first pixel itself, in closed form from the triangle's planes
 * (fp_lin_at: the integers a span would be handed), and gives the pixels
 * of fp_tri.span on the same runs: it is that function's batch form. */
typedef struct fp_run { int x, y, n; } fp_run;

typedef void (*fp_runs_fn)(const struct fp_fb *fb, struct fp_tri *t,
                           const fp_run *r, int nr);

/* fp_tri.wide: a register of the kind may lie outside +-2^50 somewhere in
 * the box (the SIMD spans then convert registers to double in two exact
 * parts; inside the range one integer addition does, span_simd.h). */
#define FP_WIDE_LIN  1u   /* the linear attribute registers (funit.c) */
#define FP_WIDE_QUAD 2u   /* the quadratics' values (fp_funit_load_quadratic) */

/* The register block of one triangle.  The attribute registers come last
 * so that a copy (raster.c, a triangle clipped to a tile) takes only the
 * nlin and nquad registers in use. */
typedef struct fp_tri {
    int32_t vx[3], vy[3];  /* counter-clockwise, 1/256 pixel */
    int ox, oy;            /* local origin: pixel (u,v) = (x-ox, y-oy) */
    int x0, y0, x1, y1;    /* box the traversal covers, in pixels, inclusive:
                              the bounding box clamped to the buffer and
                              viewport (and to a tile, raster.c) */
    int64_t e[3];          /* edge functions at the origin's pixel centre,
                              biased by the top-left rule: inside <=> all >= 0 */
    int64_t ex[3], ey[3];  /* per-pixel increments (exact) */
    /* what every plane of the triangle shares (setup.c, fp_setup_edges):
     * vertex 0 relative to the origin pixel's centre, the edge vectors
     * from vertex 0 and their determinant, in pixels; the anchor pixel
     * (ua, va) and its offset from vertex 0 */
    double gx0, gy0, gd1x, gd1y, gd2x, gd2y, gdet;
    int64_t ua, va;
    double gua, gva;       /* ua - gx0, va - gy0 */
    fp_linreg z;           /* depth, FP_ZFRAC */
    /* the perspective weight q = (1/w) / max_vertex(1/w), in (0, 1]: at
     * the vertices (1 when they share w: persp 0) and its plane, FP_LFRAC
     * (the function unit's lin_q register) */
    double qv[3];
    int persp;
    fp_linreg q;
    uint32_t zlo, zhi;     /* depth range of the vertices: pixels clamp to it */
    int nlin, nquad;
    unsigned wide;         /* FP_WIDE_*: registers that may leave +-2^50 */
    fp_span_fn span;
    fp_runs_fn runs;       /* span's batch form (the traversal then hands it
                              the runs of several rows at once), or NULL;
                              only on a triangle without quadratics */
    fp_triangle_stats st;
    fp_shade sh;
    fp_linreg lin[FP_MAX_LIN];
    fp_quadreg quad[FP_MAX_QUAD];
} fp_tri;

#endif
