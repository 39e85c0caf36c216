/*
 * simd.c - choice of the span functions' instruction set (simd.h): CPU
 * detection, FASTPHONG_SIMD, fp_set_simd / fp_simd_name.
 */
#include "context.h"
#include "simd.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int fp_simd_best(void)
{
#ifdef FP_HAVE_SIMD
    __builtin_cpu_init();
    if (fp_span_table_avx2_n > 0 && __builtin_cpu_supports("avx2")) return FP_SIMD_AVX2;
    return FP_SIMD_SSE2;
#else
    return FP_SIMD_SCALAR;
#endif
}

static const char *level_name(int level)
{
    return level == FP_SIMD_AVX2 ? "avx2" : level == FP_SIMD_SSE2 ? "sse2" : "scalar";
}

/* The requested level, or the best supported one below it. */
static int supported(int level)
{
    int best = fp_simd_best();
    return level > best ? best : level;
}

int fp_simd_default(void)
{
    const char *env = getenv("FASTPHONG_SIMD");
    int want, got;
    if (!env || !env[0]) return fp_simd_best();
    if (strcmp(env, "scalar") == 0) want = FP_SIMD_SCALAR;
    else if (strcmp(env, "sse2") == 0) want = FP_SIMD_SSE2;
    else if (strcmp(env, "avx2") == 0) want = FP_SIMD_AVX2;
    else {
        got = fp_simd_best();
        fprintf(stderr, "fastphong: FASTPHONG_SIMD=%s is not one of scalar, sse2, avx2; "
                "using %s\n", env, level_name(got));
        return got;
    }
    got = supported(want);
    if (got != want)
        fprintf(stderr, "fastphong: FASTPHONG_SIMD=%s is not supported by this CPU or "
                "build; using %s\n", env, level_name(got));
    return got;
}

const fp_span_entry *fp_simd_span(const fp_span_entry *e, int level)
{
#ifdef FP_HAVE_SIMD
    const fp_span_entry *tab = level == FP_SIMD_AVX2 ? fp_span_table_avx2
                             : level == FP_SIMD_SSE2 ? fp_span_table_sse2 : NULL;
    int i, n = level == FP_SIMD_AVX2 ? fp_span_table_avx2_n : fp_span_table_sse2_n;
    if (!tab || e->kind < 0) return e;
    for (i = 0; i < n; i++)
        if (tab[i].kind == e->kind && tab[i].persp == e->persp && tab[i].dm == e->dm &&
            tab[i].lights == e->lights)
            return &tab[i];
#else
    (void)level;
#endif
    return e;
}

fp_vertices_fn fp_simd_vertices(const fp_context *ctx)
{
#ifdef FP_HAVE_SIMD
    const fp_derived *d = &ctx->derived;
    fp_vertices_fn f = ctx->simd == FP_SIMD_AVX2 ? fp_vertices_avx2
                     : ctx->simd == FP_SIMD_SSE2 ? fp_vertices_sse2 : NULL;
    if (f && ctx->fast_paths && !(ctx->enables & FP_EN_CLIP_USER) &&
        !(d->vertex_lighting && d->lights.any_spot))
        return f;
#else
    (void)ctx;
#endif
    return fp_geom_vertices;
}

fp_planes_fn fp_simd_planes(const fp_context *ctx)
{
#ifdef FP_HAVE_SIMD
    if (ctx->simd == FP_SIMD_AVX2 && ctx->fast_paths && fp_planes_avx2) return fp_planes_avx2;
#else
    (void)ctx;
#endif
    return fp_setup_planes;
}

void fp_set_simd(fp_context *ctx, fp_enum level)
{
    OUTSIDE_BEGIN(ctx, "fp_set_simd");
    if (level == FP_SIMD_AUTO) level = fp_simd_best();
    else if (level != FP_SIMD_SCALAR && level != FP_SIMD_SSE2 && level != FP_SIMD_AVX2) {
        fp_set_error(ctx, FP_INVALID_ENUM, "fp_set_simd: 0x%X is not a SIMD level", level);
        return;
    }
    ctx->simd = supported((int)level);
    ctx->dirty |= FP_DIRTY_RASTER;
}

fp_enum fp_get_simd(fp_context *ctx)
{
    return ctx ? (fp_enum)ctx->simd : FP_SIMD_SCALAR;
}

/* The level of a span entry: a SIMD table's, or scalar. */
static int entry_level(const fp_span_entry *e)
{
#ifdef FP_HAVE_SIMD
    int i;
    for (i = 0; i < fp_span_table_avx2_n; i++)
        if (e == &fp_span_table_avx2[i]) return FP_SIMD_AVX2;
    for (i = 0; i < fp_span_table_sse2_n; i++)
        if (e == &fp_span_table_sse2[i]) return FP_SIMD_SSE2;
#else
    (void)e;
#endif
    return FP_SIMD_SCALAR;
}

const char *fp_simd_name(fp_context *ctx)
{
    if (!ctx) return level_name(FP_SIMD_SCALAR);
    fp_validate(ctx);
    return level_name(entry_level(ctx->derived.span[1][ctx->derived.kind == FP_SK_FASTPHONG]));
}
