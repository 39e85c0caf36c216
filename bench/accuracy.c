/*
 * accuracy.c - run time against error (bench, not a test).
 *
 * For each scene (the built-in scenes and, when present, the shared meshes)
 * it renders exact per-pixel Phong as the reference and then every mode:
 * flat, Gouraud, fast Phong with each quadratic construction and specular
 * form, and the error-bounded mode at several tolerances.  Per scene x mode
 * it reports the median frame time, Mpix/s (covered pixels per second) and
 * the error against the reference over the covered pixels, in 1/255 units
 * (largest channel difference per pixel): max, mean, p99.9, p99.99.
 *
 *   accuracy [--size N] [--frames N] [--csv FILE] [--md FILE] [--data DIR]
 *            [--scenes a,b,...]
 *
 * The reference, FP_PHONG, evaluates the GL lighting equation in float per
 * pixel; tests/unit/test_lighting.c bounds its own error against a double
 * implementation at 0.503/255.  Progress goes to stderr.
 */

#include "fastphong.h"
#include "scene.h"
#ifdef FASTPHONG_HAVE_VTK
#include "mesh_vtk.h"
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct mode {
    const char *name;
    fp_enum shade, quadratic, specular;
    float tolerance;
} mode;

static const mode modes[] = {
    { "flat",               FP_FLAT,      FP_QUADRATIC_TAYLOR_CENTROID, FP_SPECULAR_POWER_TABLE, 0 },
    { "gouraud",            FP_SMOOTH,    FP_QUADRATIC_TAYLOR_CENTROID, FP_SPECULAR_POWER_TABLE, 0 },
    { "phong",              FP_PHONG,     FP_QUADRATIC_TAYLOR_CENTROID, FP_SPECULAR_POWER_TABLE, 0 },
    { "fast-taylor-vertex", FP_FASTPHONG, FP_QUADRATIC_TAYLOR_VERTEX,   FP_SPECULAR_POWER_TABLE, 0 },
    { "fast-taylor-centroid", FP_FASTPHONG, FP_QUADRATIC_TAYLOR_CENTROID, FP_SPECULAR_POWER_TABLE, 0 },
    { "fast-fit6",          FP_FASTPHONG, FP_QUADRATIC_FIT6,            FP_SPECULAR_POWER_TABLE, 0 },
    { "fast-taylor-centroid-specquad", FP_FASTPHONG, FP_QUADRATIC_TAYLOR_CENTROID, FP_SPECULAR_QUADRATIC, 0 },
    { "fast-fit6-specquad", FP_FASTPHONG, FP_QUADRATIC_FIT6,            FP_SPECULAR_QUADRATIC,   0 },
    { "fast-fit6-tol0.5",   FP_FASTPHONG, FP_QUADRATIC_FIT6,            FP_SPECULAR_POWER_TABLE, 0.5f },
    { "fast-fit6-tol1",     FP_FASTPHONG, FP_QUADRATIC_FIT6,            FP_SPECULAR_POWER_TABLE, 1.0f },
    { "fast-fit6-tol2",     FP_FASTPHONG, FP_QUADRATIC_FIT6,            FP_SPECULAR_POWER_TABLE, 2.0f },
    { "fast-fit6-tol4",     FP_FASTPHONG, FP_QUADRATIC_FIT6,            FP_SPECULAR_POWER_TABLE, 4.0f },
};
#define NMODES (int)(sizeof modes / sizeof modes[0])

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static int cmp_u8(const void *a, const void *b)
{
    return (int)*(const unsigned char *)a - (int)*(const unsigned char *)b;
}

/* Render one mode; returns the median ms and copies the image. */
static double render(const fp_scene *sc, const mode *m, int size, int frames,
                     unsigned char *img, fp_frame_stats *st)
{
    fp_context *ctx = fp_context_create(NULL, size, size, 0, NULL);
    double *ms = malloc(sizeof(double) * (size_t)frames), med;
    int f;
    fp_scene_apply(ctx, sc, size, size, m->shade);
    fp_quadratic(ctx, m->quadratic);
    fp_specular_mode(ctx, m->specular);
    fp_tolerance(ctx, m->tolerance);
    /* the coverage mask: clear alpha 0, geometry alpha 1 */
    fp_clear_color(ctx, 0, 0, 0, 0);
    for (f = 0; f < frames; f++) {
        double t0 = now_ms();
        fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        fp_reset_stats(ctx);
        fp_scene_draw(ctx, sc);
        ms[f] = now_ms() - t0;
    }
    fp_get_stats(ctx, st);
    memcpy(img, fp_color_buffer(ctx, NULL, NULL, NULL), (size_t)size * size * 4);
    qsort(ms, (size_t)frames, sizeof *ms, cmp_double);
    med = frames % 2 ? ms[frames / 2] : 0.5 * (ms[frames / 2 - 1] + ms[frames / 2]);
    if (fp_get_error(ctx) != FP_NO_ERROR)
        fprintf(stderr, "accuracy: %s: %s\n", m->name, fp_get_error_message(ctx));
    free(ms);
    fp_context_destroy(ctx);
    return med;
}

int main(int argc, char **argv)
{
    int size = 1024, frames = 3, i, si;
    const char *csv_path = "accuracy.csv", *md_path = "accuracy.md";
    const char *data = getenv("FASTPHONG_SHARED_DATA");
    const char *only = NULL;
    static const char *meshes[] = { "stanford-bunny", "teapot", "spot", "cow", "fandisk", "suzanne" };
    const char *scenes[16];
    int nscenes = 0;
    FILE *csv, *md;
    unsigned char *ref, *img, *err;

    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--size") && i + 1 < argc) size = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--frames") && i + 1 < argc) frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--csv") && i + 1 < argc) csv_path = argv[++i];
        else if (!strcmp(argv[i], "--md") && i + 1 < argc) md_path = argv[++i];
        else if (!strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
        else if (!strcmp(argv[i], "--scenes") && i + 1 < argc) only = argv[++i];
        else { fprintf(stderr, "usage: accuracy [--size N] [--frames N] [--csv F] [--md F] [--data DIR] [--scenes a,b]\n"); return 2; }
    }
    if (size < 16 || size > 4096 || frames < 1) { fprintf(stderr, "accuracy: bad size/frames\n"); return 2; }
    scenes[nscenes++] = "default";
    scenes[nscenes++] = "sphere";
    scenes[nscenes++] = "torus";
#ifdef FASTPHONG_HAVE_VTK
    if (data)
        for (i = 0; i < 6; i++) scenes[nscenes++] = meshes[i];
    else
        fprintf(stderr, "accuracy: no FASTPHONG_SHARED_DATA: shared meshes skipped\n");
#else
    (void)meshes;
    (void)data;
    fprintf(stderr, "accuracy: built without VTK: shared meshes skipped\n");
#endif
    csv = fopen(csv_path, "w");
    md = fopen(md_path, "w");
    if (!csv || !md) { fprintf(stderr, "accuracy: cannot write outputs\n"); return 1; }
    fprintf(csv, "scene,mode,ms_per_frame,mpix_per_s,covered,err_max,err_mean,err_p999,err_p9999,exact_triangles\n");
    fprintf(md, "| scene | mode | ms/frame | Mpix/s | max | mean | p99.9 | p99.99 | exact tris |\n"
                "|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
    ref = malloc((size_t)size * size * 4);
    img = malloc((size_t)size * size * 4);
    err = malloc((size_t)size * size);
    for (si = 0; si < nscenes; si++) {
        fp_scene sc;
        fp_frame_stats st;
        int mi, loaded;
        if (only && !strstr(only, scenes[si])) continue;
        memset(&sc, 0, sizeof sc);
        if (si < 3) {
            loaded = fp_scene_builtin(scenes[si], &sc) == 0;
        } else {
#ifdef FASTPHONG_HAVE_VTK
            char path[4096];
            snprintf(path, sizeof path, "%s/%s.obj", data, scenes[si]);
            loaded = fp_scene_load_obj(path, &sc) == 0;
#else
            loaded = 0;
#endif
        }
        if (!loaded) { fprintf(stderr, "accuracy: %s: not loaded, skipped\n", scenes[si]); continue; }
        fp_scene_frame_mesh(&sc, size, size);
        render(&sc, &modes[2], size, 1, ref, &st);
        for (mi = 0; mi < NMODES; mi++) {
            double ms, sum = 0.0;
            size_t n = 0, p, npx = (size_t)size * size;
            int mx = 0;
            fprintf(stderr, "accuracy: [%d/%d] %s %s\n", si + 1, nscenes, scenes[si], modes[mi].name);
            ms = render(&sc, &modes[mi], size, frames, img, &st);
            for (p = 0; p < npx; p++) {
                int k, e = 0;
                if (!ref[4 * p + 3]) continue;   /* not covered */
                for (k = 0; k < 3; k++) {
                    int d = abs((int)img[4 * p + k] - (int)ref[4 * p + k]);
                    if (d > e) e = d;
                }
                err[n++] = (unsigned char)e;
                sum += e;
                if (e > mx) mx = e;
            }
            qsort(err, n, 1, cmp_u8);
            {
                int p999 = n ? err[(size_t)(0.999 * (double)(n - 1))] : 0;
                int p9999 = n ? err[(size_t)(0.9999 * (double)(n - 1))] : 0;
                double mean = n ? sum / (double)n : 0.0;
                double mpix = ms > 0 ? (double)st.covered / (ms * 1e3) : 0.0;
                unsigned long long exact = st.fastphong_fallbacks + st.fastphong_small;
                fprintf(csv, "%s,%s,%.3f,%.2f,%llu,%d,%.4f,%d,%d,%llu\n", scenes[si], modes[mi].name,
                        ms, mpix, (unsigned long long)st.covered, mx, mean, p999, p9999, exact);
                fprintf(md, "| %s | %s | %.2f | %.1f | %d | %.3f | %d | %d | %llu |\n", scenes[si],
                        modes[mi].name, ms, mpix, mx, mean, p999, p9999, exact);
                fflush(csv);
                fflush(md);
            }
        }
        fp_scene_free(&sc);
    }
    free(ref); free(img); free(err);
    fclose(csv);
    fclose(md);
    fprintf(stderr, "accuracy: wrote %s and %s\n", csv_path, md_path);
    return 0;
}
