/*
 * simd.h - SIMD span functions: which instruction set the span functions
 * use, detected at run time, and the SIMD twins of the scalar spans.
 *
 * Levels: FP_SIMD_SCALAR (funit.c, every build), FP_SIMD_SSE2 (x86-64
 * baseline, span_sse2.c, 4 pixels per step) and FP_SIMD_AVX2 (span_avx2.c,
 * compiled with -mavx2 and no FMA contraction, 8 pixels per step, used when
 * the CPU and OS support AVX2).  Every level gives identical bytes: the
 * per-pixel arithmetic is one sequence of IEEE operations (fpmath.h) that
 * each vector lane repeats, and the registers each lane starts from are the
 * integers the scalar span would reach at that pixel.
 *
 * The SIMD spans cover flat (depth LESS, no depth), linear (Gouraud or
 * unlit smooth, affine and perspective, LESS and no depth), exact Phong
 * (LESS) and fast Phong (folded and per-pixel lights, LESS); the linear
 * ones also have a batch form (fp_span_entry.runs, tri.h's fp_runs_fn),
 * handed the row runs of several rows of a triangle at once.  They hand a
 * span to the scalar generic function (same pixels) when the state needs
 * what they leave out: the statistics write counter, colour material,
 * spot lights (exact Phong).  Per-fragment operations
 * (fragment.c) and other depth functions stay scalar.
 */
#ifndef FP_SIMD_H
#define FP_SIMD_H

#include "funit.h"
#include "geometry.h"
#include "setup.h"

/* Best level this CPU supports. */
int fp_simd_best(void);
/* Level for a new context: FASTPHONG_SIMD=scalar|sse2|avx2 when set (an
 * unsupported or unknown value falls back to the best supported level
 * below it, with a message on stderr), else fp_simd_best(). */
int fp_simd_default(void);
/* The SIMD twin of a scalar span entry at level (or e itself). */
const fp_span_entry *fp_simd_span(const fp_span_entry *e, int level);

/* The vertex function of fp_draw_elements for the context's state and
 * SIMD level (validate): a SIMD twin of fp_geom_vertices (vertex_simd.h)
 * when the level is not scalar, fast paths are on, no user clip plane is
 * enabled and, with per-vertex lighting, no light is a spot; else
 * fp_geom_vertices. */
struct fp_context;
fp_vertices_fn fp_simd_vertices(const struct fp_context *ctx);

/* The plane function of the function unit's set-up (validate,
 * derived.planes): setup_simd.h's AVX2 twin of fp_setup_planes when the
 * level is AVX2 and fast paths are on, else fp_setup_planes (SSE2 pairs
 * on x86-64).  The same registers either way. */
fp_planes_fn fp_simd_planes(const struct fp_context *ctx);

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define FP_HAVE_SIMD 1
extern const fp_span_entry fp_span_table_sse2[];
extern const fp_span_entry fp_span_table_avx2[];
extern const int fp_span_table_sse2_n, fp_span_table_avx2_n;
/* NULL in a build without AVX2 */
extern const fp_vertices_fn fp_vertices_sse2, fp_vertices_avx2;
extern const fp_planes_fn fp_planes_avx2;
#endif

#endif
