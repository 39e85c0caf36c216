/*
 * speed_common.h - the modes and scenes of bench/speed and bench/frame:
 * scene loading, one timed frame loop, the flat large-triangle scene.
 */
#ifndef FP_BENCH_SPEED_COMMON_H
#define FP_BENCH_SPEED_COMMON_H

#include "fastphong.h"
#include "scene.h"
#include "scenefile.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* The modes of the goal table. */
typedef struct speed_mode {
    const char *name;
    fp_enum shade, quadratic;
    float tolerance;
    const char *gl_shading;   /* the llvmpipe row it is compared with */
} speed_mode;

static const speed_mode speed_modes[] = {
    { "fastphong-tol1", FP_FASTPHONG, FP_QUADRATIC_FIT6, 1.0f, "phong" },
    { "phong",          FP_PHONG,     FP_QUADRATIC_FIT6, 0.0f, "phong" },
    { "gouraud",        FP_SMOOTH,    FP_QUADRATIC_FIT6, 0.0f, "gouraud" },
};
#define SPEED_NMODES (int)(sizeof speed_modes / sizeof speed_modes[0])

static inline double speed_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static int speed_cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static inline double speed_median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, speed_cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Loads a built-in scene or a shared mesh (data/NAME.obj).  0 on success;
 * *src_opt and src receive the fastphong-ref arguments for it. */
static inline int speed_load(const char *name, const char *data, int size, fp_scene *sc,
                             const char **src_opt, char *src, size_t srclen)
{
    fp_scene_file_info info;
    int rc;
    memset(sc, 0, sizeof *sc);
    if (fp_scene_builtin(name, sc) == 0) {
        fp_scene_free(sc);
        snprintf(src, srclen, "%s", name);
        *src_opt = "--scene";
        rc = fp_scene_load_source("speed", src, NULL, NULL, size, size, sc, &info);
    } else {
        if (!data) return -1;
        snprintf(src, srclen, "%s/%s.obj", data, name);
        *src_opt = "--mesh";
        rc = fp_scene_load_source("speed", NULL, NULL, src, size, size, sc, &info);
    }
    if (rc == 0 && !sc->normals && fp_mesh_compute_normals(sc) != 0) {
        fp_scene_free(sc);
        rc = -1;
    }
    return rc;
}

/* Renders frames of the scene in mode m with n threads: clear, draw,
 * fp_finish, timed together; returns the median ms.  The last frame's
 * image goes to img (size*size*4) and its statistics to st. */
static inline double speed_render(const fp_scene *sc, const speed_mode *m, int size,
                                  int frames, int threads, unsigned char *img,
                                  fp_frame_stats *st)
{
    fp_context *ctx = fp_context_create(NULL, size, size, 0, NULL);
    double *ms = malloc(sizeof(double) * (size_t)frames), med;
    int f;
    if (!ctx || !ms) { free(ms); fp_context_destroy(ctx); return -1.0; }
    fp_threads(ctx, threads);
    fp_scene_apply(ctx, sc, size, size, m->shade);
    fp_quadratic(ctx, m->quadratic);
    fp_tolerance(ctx, m->tolerance);
    fp_clear_color(ctx, 0, 0, 0, 0);   /* alpha 0: not covered */
    for (f = 0; f < frames; f++) {
        double t0 = speed_now_ms();
        fp_reset_stats(ctx);
        fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        fp_scene_draw(ctx, sc);
        fp_finish(ctx);
        ms[f] = speed_now_ms() - t0;
    }
    if (st) fp_get_stats(ctx, st);
    if (img) memcpy(img, fp_color_buffer(ctx, NULL, NULL, NULL), (size_t)size * size * 4);
    if (fp_get_error(ctx) != FP_NO_ERROR)
        fprintf(stderr, "speed: %s: %s\n", m->name, fp_get_error_message(ctx));
    med = speed_median(ms, frames);
    free(ms);
    fp_context_destroy(ctx);
    return med;
}

/* The large-triangle scene: FLAT_LAYERS full-screen quads (two triangles
 * each), flat, unlit, depth-tested, drawn back to front so that every
 * layer writes every pixel.  Returns the median ms of the draws (after a
 * clear outside the timing) and, in *clear_ms, the median ms of
 * fp_clear(COLOR | DEPTH) of the same buffers. */
#define FLAT_LAYERS 4
static inline double speed_flat_large(int size, int frames, int threads, double *clear_ms,
                                      uint64_t *pixels)
{
    fp_context *ctx = fp_context_create(NULL, size, size, 0, NULL);
    double *ms = malloc(sizeof(double) * (size_t)frames), *cm = malloc(sizeof(double) * (size_t)frames);
    double med;
    int f, l;
    fp_frame_stats st;
    *clear_ms = -1.0;
    *pixels = 0;
    if (!ctx || !ms || !cm) { free(ms); free(cm); fp_context_destroy(ctx); return -1.0; }
    fp_threads(ctx, threads);
    fp_viewport(ctx, 0, 0, size, size);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_load_identity(ctx);
    fp_ortho(ctx, -1, 1, -1, 1, -1, 1);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_load_identity(ctx);
    fp_enable(ctx, FP_DEPTH_TEST);
    fp_shade_model(ctx, FP_FLAT);
    for (f = 0; f < frames; f++) {
        double t0 = speed_now_ms();
        fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        fp_finish(ctx);
        cm[f] = speed_now_ms() - t0;
        fp_reset_stats(ctx);
        t0 = speed_now_ms();
        fp_begin(ctx, FP_QUADS);
        for (l = 0; l < FLAT_LAYERS; l++) {
            /* ortho(-1..1 near/far) maps eye z to window depth 0.5 - z/2:
             * larger z is nearer */
            float z = -0.9f + 0.5f * (float)l;
            fp_color3f(ctx, 0.2f + 0.2f * (float)l, 0.5f, 0.8f - 0.2f * (float)l);
            fp_vertex3f(ctx, -1, -1, z);
            fp_vertex3f(ctx, 1, -1, z);
            fp_vertex3f(ctx, 1, 1, z);
            fp_vertex3f(ctx, -1, 1, z);
        }
        fp_end(ctx);
        fp_finish(ctx);
        ms[f] = speed_now_ms() - t0;
    }
    fp_get_stats(ctx, &st);
    *pixels = st.pixels_written;
    *clear_ms = speed_median(cm, frames);
    med = speed_median(ms, frames);
    free(ms);
    free(cm);
    fp_context_destroy(ctx);
    return med;
}

#endif
