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
 * For fast-Phong modes it also reports quads/px, the covered-pixel-weighted
 * mean of fp_triangle_stats.quadratics (quadratics stepped per pixel:
 * 3 folded per-channel F plus each unfolded light's D and S or G).  Scene
 * variants of "default" (written as scene files, so fastphong-ref reads the
 * same scene) isolate what each skip saves:
 *   default-nospec        material specular 0: no specular quadratic at all
 *   default-front4        4 directional lights near the view direction: the
 *                         diffuse terms fold; power-table S stays per light
 *   default-front4-nospec the same without specular: 3 quadratics per pixel
 * With --ref-tool (fastphong-ref), each scene also gets an
 * "osmesa-llvmpipe-phong" row: the GLSL Phong of real Mesa llvmpipe run as a
 * subprocess at the same size and frames, its ms_per_frame from the JSON
 * line and its error from its --out image against the same reference, over
 * the pixels both cover; every row then has its time over llvmpipe's.
 *
 *   accuracy [--size N] [--frames N] [--csv FILE] [--md FILE] [--data DIR]
 *            [--scenes a,b,...] [--ref-tool PATH] [--png FILE]
 *
 * The reference, FP_PHONG, evaluates the GL lighting equation in float per
 * pixel; tests/unit/test_lighting.c bounds its own error against a double
 * implementation at 0.503/255.  With OpenImageIO, --png draws time against
 * max error per scene with each scene's Pareto front (accuracy_chart.cpp).
 * Progress goes to stderr.
 */

#include "fastphong.h"
#include "opts.h"
#include "scene.h"
#include "scenefile.h"
#ifdef FASTPHONG_HAVE_OIIO
#include "accuracy_chart.h"
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <sys/wait.h>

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
#define OSMESA_NAME "osmesa-llvmpipe-phong"
/* chart labels: modes[] then the llvmpipe row */
static const char *const short_names[NMODES + 1] = {
    "flat", "gour", "phong", "tv", "tc", "f6", "tc-sq", "f6-sq",
    "t0.5", "t1", "t2", "t4", "gl" };

/* Variants of the built-in default scene, as scene files (data/scenes/README.md). */
typedef struct variant { const char *name, *text; } variant;
#define FRONT4 \
    "light directional 0.35 0.45 1\ndiffuse 0.22 0.22 0.22 1\nspecular 0.3 0.3 0.3 1\n" \
    "light directional -0.35 0.45 1\ndiffuse 0.22 0.2 0.18 1\nspecular 0.3 0.3 0.3 1\n" \
    "light directional 0.35 -0.05 1\ndiffuse 0.18 0.2 0.22 1\nspecular 0.3 0.3 0.3 1\n" \
    "light directional -0.35 -0.05 1\ndiffuse 0.2 0.22 0.2 1\nspecular 0.3 0.3 0.3 1\n"
static const variant variants[] = {
    { "default-nospec", "scene 1\nmesh builtin default\nframe\nmaterial\nspecular 0 0 0 1\n" },
    { "default-front4", "scene 1\nmesh builtin default\nframe\n" FRONT4 },
    { "default-front4-nospec", "scene 1\nmesh builtin default\nframe\nmaterial\nspecular 0 0 0 1\n" FRONT4 },
};
#define NVARIANTS (int)(sizeof variants / sizeof variants[0])

static int cmp_u8(const void *a, const void *b);

typedef struct quad_sum { double q, c; } quad_sum;
static void on_triangle(void *user, const fp_triangle_stats *t)
{
    quad_sum *s = user;
    s->q += (double)t->quadratics * t->covered;
    s->c += t->covered;
}

/* Runs fastphong-ref on the scene source; returns its ms_per_frame, or -1
 * (message on stderr).  The image goes to out_png. */
static double run_ref(const char *tool, const char *src_opt, const char *src, int size,
                      int frames, const char *out_png)
{
    char cmd[16384], line[4096];
    double ms = -1.0;
    FILE *p;
    int st;
    snprintf(cmd, sizeof cmd,
             "'%s' %s '%s' --shading phong --size %dx%d --frames %d --clear-alpha 0 --out '%s'",
             tool, src_opt, src, size, size, frames, out_png);
    p = popen(cmd, "r");
    if (!p) { fprintf(stderr, "accuracy: cannot run %s\n", tool); return -1.0; }
    while (fgets(line, sizeof line, p)) {
        const char *k = strstr(line, "\"ms_per_frame\":");
        if (k) ms = atof(k + strlen("\"ms_per_frame\":"));
    }
    st = pclose(p);
    if (st != 0) {
        fprintf(stderr, "accuracy: fastphong-ref exited with status %d\n",
                WIFEXITED(st) ? WEXITSTATUS(st) : -1);
        return -1.0;
    }
    return ms;
}

typedef struct errstat { int max, p999, p9999; double mean; size_t n, mismatch; } errstat;

/* Error of img against ref over the pixels ref covers (and img too when
 * both_covered; the pixels only one covers are counted in mismatch). */
static errstat error_of(const unsigned char *ref, const unsigned char *img, size_t npx,
                        int both_covered, unsigned char *err)
{
    errstat r;
    size_t p, n = 0;
    double sum = 0.0;
    memset(&r, 0, sizeof r);
    for (p = 0; p < npx; p++) {
        int k, e = 0;
        if (both_covered && (!ref[4 * p + 3]) != (!img[4 * p + 3])) { r.mismatch++; continue; }
        if (!ref[4 * p + 3]) continue;   /* not covered */
        for (k = 0; k < 3; k++) {
            int d = abs((int)img[4 * p + k] - (int)ref[4 * p + k]);
            if (d > e) e = d;
        }
        err[n++] = (unsigned char)e;
        sum += e;
        if (e > r.max) r.max = e;
    }
    qsort(err, n, 1, cmp_u8);
    r.n = n;
    r.p999 = n ? err[(size_t)(0.999 * (double)(n - 1))] : 0;
    r.p9999 = n ? err[(size_t)(0.9999 * (double)(n - 1))] : 0;
    r.mean = n ? sum / (double)n : 0.0;
    return r;
}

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
                     unsigned char *img, fp_frame_stats *st, double *quads_per_px)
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
    if (quads_per_px) {
        /* one more, untimed frame with the per-triangle callback on */
        quad_sum qs = { 0.0, 0.0 };
        fp_set_triangle_stats_callback(ctx, on_triangle, &qs);
        fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        fp_scene_draw(ctx, sc);
        fp_set_triangle_stats_callback(ctx, NULL, NULL);
        *quads_per_px = qs.c > 0 ? qs.q / qs.c : 0.0;
    }
    memcpy(img, fp_color_buffer(ctx, NULL, NULL, NULL), (size_t)size * size * 4);
    qsort(ms, (size_t)frames, sizeof *ms, cmp_double);
    med = frames % 2 ? ms[frames / 2] : 0.5 * (ms[frames / 2 - 1] + ms[frames / 2]);
    if (fp_get_error(ctx) != FP_NO_ERROR)
        fprintf(stderr, "accuracy: %s: %s\n", m->name, fp_get_error_message(ctx));
    free(ms);
    fp_context_destroy(ctx);
    return med;
}

#define MAX_SCENES 16
#ifdef FASTPHONG_HAVE_OIIO
typedef fp_acc_point fp_acc_point_c;
#else
typedef struct fp_acc_point_c { int scene, mode; double err, ms; } fp_acc_point_c;
#endif

int main(int argc, char **argv)
{
    int size = 1024, frames = 3, i, si;
    const char *csv_path = "accuracy.csv", *md_path = "accuracy.md", *png_path = NULL;
    const char *data = getenv("FASTPHONG_SHARED_DATA");
    const char *only = NULL, *ref_tool = NULL;
    static const char *meshes[] = { "stanford-bunny", "teapot", "spot", "cow", "fandisk", "suzanne" };
    const char *scenes[MAX_SCENES];
    char tmpdir[] = "/tmp/fp-accuracy-XXXXXX", src[4096], ref_png[4200];
    int nscenes = 0, have_tmp, npts = 0, nplotted = 0;
    const char *plotted[MAX_SCENES];
    static fp_acc_point_c pts[MAX_SCENES * (NMODES + 1)];
    FILE *csv, *md;
    unsigned char *ref, *img, *err, *gl;
    char notes[MAX_SCENES][256];
    int nnotes = 0;

    {
        const fp_opt opts[] = {
            { "--size", FP_OPT_INT, &size, "N", "image size N x N (default 1024)", 16, 4096, NULL, NULL },
            { "--frames", FP_OPT_INT, &frames, "N", "frames per median (default 3)", 1, 1000000, NULL, NULL },
            { "--csv", FP_OPT_PATH, &csv_path, "F", "CSV output (default accuracy.csv)", 0, 0, NULL, NULL },
            { "--md", FP_OPT_PATH, &md_path, "F", "Markdown output (default accuracy.md)", 0, 0, NULL, NULL },
            { "--png", FP_OPT_PATH, &png_path, "F", "chart (needs OpenImageIO)", 0, 0, NULL, NULL },
            { "--data", FP_OPT_PATH, &data, "DIR", "the shared meshes (default $FASTPHONG_SHARED_DATA)", 0, 0, NULL, NULL },
            { "--scenes", FP_OPT_PATH, &only, "a,b", "only these scenes", 0, 0, NULL, NULL },
            { "--ref-tool", FP_OPT_PATH, &ref_tool, "PATH", "fastphong-ref, for the OSMesa row", 0, 0, NULL, NULL },
            { NULL, FP_OPT_FLAG, NULL, NULL, NULL, 0, 0, NULL, NULL },
        };
        const fp_opt *tables[] = { opts, NULL };
        fp_cli cli;
        int rc;
        memset(&cli, 0, sizeof cli);
        cli.tool = "accuracy";
        cli.about = "Run time against error for every shading mode (bench/).";
        cli.tables = tables;
        if ((rc = fp_cli_parse(&cli, argc, argv)) >= 0)
            return rc;
    }
    if (ref_tool && access(ref_tool, X_OK) != 0) {
        fprintf(stderr, "accuracy: %s not executable: no %s rows\n", ref_tool, OSMESA_NAME);
        ref_tool = NULL;
    } else if (!ref_tool)
        fprintf(stderr, "accuracy: no --ref-tool: no %s rows\n", OSMESA_NAME);
    scenes[nscenes++] = "default";
    scenes[nscenes++] = "sphere";
    scenes[nscenes++] = "torus";
    for (i = 0; i < NVARIANTS; i++) scenes[nscenes++] = variants[i].name;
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
    have_tmp = mkdtemp(tmpdir) != NULL;
    if (!have_tmp) { fprintf(stderr, "accuracy: cannot make a temporary directory\n"); return 1; }
    snprintf(ref_png, sizeof ref_png, "%s/llvmpipe.png", tmpdir);
    csv = fopen(csv_path, "w");
    md = fopen(md_path, "w");
    if (!csv || !md) { fprintf(stderr, "accuracy: cannot write outputs\n"); return 1; }
    fprintf(csv, "scene,mode,ms_per_frame,mpix_per_s,covered,err_max,err_mean,err_p999,err_p9999,exact_triangles,quads_per_px,time_over_llvmpipe\n");
    fprintf(md,
        "Run time against error at %dx%d, median of %d frames.  Error: largest channel "
        "difference per covered pixel, in 1/255, against fastphong's own FP_PHONG (float "
        "per-pixel GL lighting; tests/unit/test_lighting.c bounds its error against a double "
        "implementation at 0.503/255).  quads/px: covered-pixel-weighted mean of "
        "fp_triangle_stats.quadratics (fast Phong only; 3 = everything folded into the "
        "per-channel F).  vs gl: ms/frame over the %s row's.  %s: real Mesa llvmpipe, GLSL "
        "per-fragment Phong (fastphong-ref, a subprocess, same scene, size and frames), error "
        "over the pixels both cover.\n\n"
        "Scene variants: default-nospec = default with material specular 0 (no specular "
        "quadratic at all); default-front4 = default lit by 4 directional lights near the "
        "view direction (diffuse folds, power-table S stays one quadratic per light, "
        "QUADRATIC specular folds too); default-front4-nospec = the same without specular "
        "(3 quadratics per pixel for every mode).\n\n",
        size, size, frames, OSMESA_NAME, OSMESA_NAME);
    fprintf(md, "| scene | mode | ms/frame | vs gl | Mpix/s | max | mean | p99.9 | p99.99 | exact tris | quads/px |\n"
                "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    ref = malloc((size_t)size * size * 4);
    img = malloc((size_t)size * size * 4);
    gl = malloc((size_t)size * size * 4);
    err = malloc((size_t)size * size);
    for (si = 0; si < nscenes; si++) {
        fp_scene sc;
        fp_frame_stats st;
        fp_scene_file_info info;
        int mi, rc, vi = -1;
        const char *src_opt = "--scene", *name = scenes[si];
        double gl_ms = -1.0, gl_sec = 0.0;
        size_t npx = (size_t)size * size;
        if (only && !strstr(only, name)) continue;
        memset(&sc, 0, sizeof sc);
        for (i = 0; i < NVARIANTS; i++) if (!strcmp(variants[i].name, name)) vi = i;
        if (si < 3) {
            snprintf(src, sizeof src, "%s", name);
            rc = fp_scene_load_source("accuracy", src, NULL, NULL, size, size, &sc, &info);
        } else if (vi >= 0) {
            FILE *f;
            snprintf(src, sizeof src, "%s/%s.scene", tmpdir, name);
            f = fopen(src, "w");
            if (!f) { fprintf(stderr, "accuracy: cannot write %s\n", src); continue; }
            fputs(variants[vi].text, f);
            fclose(f);
            src_opt = "--scene-file";
            rc = fp_scene_load_source("accuracy", NULL, src, NULL, size, size, &sc, &info);
        } else {
            snprintf(src, sizeof src, "%s/%s.obj", data, name);
            src_opt = "--mesh";
            rc = fp_scene_load_source("accuracy", NULL, NULL, src, size, size, &sc, &info);
        }
        if (rc == 0 && !sc.normals && fp_mesh_compute_normals(&sc) != 0) { fp_scene_free(&sc); rc = -1; }
        if (rc != 0) { fprintf(stderr, "accuracy: %s: not loaded, skipped\n", name); continue; }
        render(&sc, &modes[2], size, 1, ref, &st, NULL);
        if (ref_tool) {
            double t0 = now_ms();
            fprintf(stderr, "accuracy: [%d/%d] %s %s (subprocess)\n", si + 1, nscenes, name, OSMESA_NAME);
            remove(ref_png);
            gl_ms = run_ref(ref_tool, src_opt, src, size, frames, ref_png);
            gl_sec = (now_ms() - t0) * 1e-3;
        }
        (void)gl_sec;   /* reported with the image comparison (OIIO builds) */
        plotted[nplotted] = name;
        for (mi = 0; mi < NMODES; mi++) {
            double ms, qpp = -1.0;
            errstat e;
            int fast = modes[mi].shade == FP_FASTPHONG;
            char ratio[32], quads[32];
            fprintf(stderr, "accuracy: [%d/%d] %s %s\n", si + 1, nscenes, name, modes[mi].name);
            ms = render(&sc, &modes[mi], size, frames, img, &st, fast ? &qpp : NULL);
            e = error_of(ref, img, npx, 0, err);
            {
                double mpix = ms > 0 ? (double)st.covered / (ms * 1e3) : 0.0;
                unsigned long long exact = st.fastphong_fallbacks + st.fastphong_small;
                if (gl_ms > 0) snprintf(ratio, sizeof ratio, "%.3f", ms / gl_ms);
                else snprintf(ratio, sizeof ratio, "-");
                if (fast) snprintf(quads, sizeof quads, "%.3f", qpp);
                else snprintf(quads, sizeof quads, "-");
                fprintf(csv, "%s,%s,%.3f,%.2f,%llu,%d,%.4f,%d,%d,%llu,%s,%s\n", name, modes[mi].name,
                        ms, mpix, (unsigned long long)st.covered, e.max, e.mean, e.p999, e.p9999, exact,
                        fast ? quads : "", gl_ms > 0 ? ratio : "");
                fprintf(md, "| %s | %s | %.2f | %s | %.1f | %d | %.3f | %d | %d | %llu | %s |\n", name,
                        modes[mi].name, ms, ratio, mpix, e.max, e.mean, e.p999, e.p9999, exact, quads);
                fflush(csv);
                fflush(md);
                pts[npts].scene = nplotted; pts[npts].mode = mi;
                pts[npts].err = e.max; pts[npts].ms = ms; npts++;
            }
        }
        if (ref_tool && gl_ms > 0) {
#ifdef FASTPHONG_HAVE_OIIO
            if (fp_acc_read_image(ref_png, size, gl) == 0) {
                errstat e = error_of(ref, gl, npx, 1, err);
                fprintf(csv, "%s,%s,%.3f,%.2f,%llu,%d,%.4f,%d,%d,,,1.000\n", name, OSMESA_NAME, gl_ms,
                        gl_ms > 0 ? (double)e.n / (gl_ms * 1e3) : 0.0, (unsigned long long)e.n,
                        e.max, e.mean, e.p999, e.p9999);
                fprintf(md, "| %s | %s | %.2f | 1.000 | %.1f | %d | %.3f | %d | %d | - | - |\n", name,
                        OSMESA_NAME, gl_ms, (double)e.n / (gl_ms * 1e3), e.max, e.mean, e.p999, e.p9999);
                if (nnotes < MAX_SCENES)
                    snprintf(notes[nnotes++], sizeof notes[0],
                             "%s: llvmpipe and FP_PHONG coverage differ on %zu pixels (left out of its error; its Mpix/s counts the %zu both cover); subprocess %.1f s",
                             name, e.mismatch, e.n, gl_sec);
                pts[npts].scene = nplotted; pts[npts].mode = NMODES;
                pts[npts].err = e.max; pts[npts].ms = gl_ms; npts++;
            } else
#endif
            {
                fprintf(csv, "%s,%s,%.3f,,,,,,,,,1.000\n", name, OSMESA_NAME, gl_ms);
                fprintf(md, "| %s | %s | %.2f | 1.000 | - | - | - | - | - | - | - |\n", name, OSMESA_NAME, gl_ms);
            }
            fflush(csv);
            fflush(md);
        } else if (ref_tool)
            fprintf(stderr, "accuracy: %s: fastphong-ref failed: no %s row\n", name, OSMESA_NAME);
        nplotted++;
        fp_scene_free(&sc);
    }
    if (nnotes) {
        fprintf(md, "\n");
        for (i = 0; i < nnotes; i++) fprintf(md, "- %s\n", notes[i]);
    }
    fclose(csv);
    fclose(md);
    fprintf(stderr, "accuracy: wrote %s and %s\n", csv_path, md_path);
#ifdef FASTPHONG_HAVE_OIIO
    if (png_path) {
        char legend[4200];
        const char *names[NMODES + 1];
        int text_ok = 1;
        for (i = 0; i < NMODES; i++) names[i] = modes[i].name;
        names[NMODES] = OSMESA_NAME;
        snprintf(legend, sizeof legend, "%s.legend.txt", png_path);
        if (fp_acc_chart_write(png_path, legend, "fastphong: ms/frame against max error (1/255) per scene; black line: Pareto front",
                               "x: max error, 1/255, log2 (0 at left)", nplotted, plotted,
                               NMODES + 1, names, short_names, npts, pts, &text_ok) == 0) {
            if (text_ok) fprintf(stderr, "accuracy: wrote %s\n", png_path);
            else fprintf(stderr, "accuracy: wrote %s without text (no font); labels in %s\n", png_path, legend);
        }
    }
#else
    (void)pts; (void)npts; (void)plotted; (void)short_names;
    if (png_path) fprintf(stderr, "accuracy: built without OpenImageIO: no chart\n");
#endif
    remove(ref_png);
    for (i = 0; i < NVARIANTS; i++) {
        snprintf(src, sizeof src, "%s/%s.scene", tmpdir, variants[i].name);
        remove(src);
    }
    rmdir(tmpdir);
    free(ref); free(img); free(gl); free(err);
    return 0;
}
