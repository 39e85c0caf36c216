/*
 * frame.c - one scene, one mode of bench/speed, N frames, one JSON line;
 * links no image library, so it runs under valgrind (callgrind) and
 * perf stat for instruction counts.
 *
 *   frame [--scene NAME] [--mode fastphong-tol1|phong|gouraud|flat-large]
 *         [--size N] [--frames N] [--threads N] [--data DIR] [--scaling]
 *
 * --scaling: two contexts, one thread and --threads N (default 2), frames
 * drawn alternately (1, N, 1, N, ...) so both see the same machine load;
 * prints both medians and their ratio (1-thread ms / N-thread ms), and the
 * median process CPU time per frame of each (all threads: with N threads,
 * what the work costs when it is split, whatever the machine's load).
 */
#include "speed_common.h"

static fp_context *scaling_context(const fp_scene *sc, const speed_mode *m, int size, int threads)
{
    fp_context *ctx = fp_context_create(NULL, size, size, 0, NULL);
    if (!ctx) return NULL;
    fp_threads(ctx, threads);
    fp_scene_apply(ctx, sc, size, size, m->shade);
    fp_quadratic(ctx, m->quadratic);
    fp_tolerance(ctx, m->tolerance);
    fp_clear_color(ctx, 0, 0, 0, 0);
    return ctx;
}

static double cpu_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/* Wall ms of one frame; its process CPU ms in *cpu. */
static double scaling_frame(fp_context *ctx, const fp_scene *sc, double *cpu)
{
    double t0 = speed_now_ms(), c0 = cpu_ms();
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_scene_draw(ctx, sc);
    fp_finish(ctx);
    *cpu = cpu_ms() - c0;
    return speed_now_ms() - t0;
}

/* 1 thread and n threads, frames alternately; 0 on success. */
static int scaling(const char *name, const fp_scene *sc, const speed_mode *m, int size,
                   int frames, int n)
{
    fp_context *c1 = scaling_context(sc, m, size, 1), *cn = scaling_context(sc, m, size, n);
    double *a = malloc(sizeof(double) * (size_t)frames), *b = malloc(sizeof(double) * (size_t)frames);
    double *ca = malloc(sizeof(double) * (size_t)frames), *cb = malloc(sizeof(double) * (size_t)frames);
    double ma, mb, w;
    int f, rc = 1;
    if (c1 && cn && a && b && ca && cb) {
        scaling_frame(c1, sc, &w);   /* warm-up: pools started, buffers touched */
        scaling_frame(cn, sc, &w);
        for (f = 0; f < frames; f++) {
            a[f] = scaling_frame(c1, sc, &ca[f]);
            b[f] = scaling_frame(cn, sc, &cb[f]);
        }
        ma = speed_median(a, frames);
        mb = speed_median(b, frames);
        printf("{\"scene\":\"%s\", \"mode\":\"%s\", \"size\":%d, \"ms_1\":%.4f, "
               "\"ms_%d\":%.4f, \"scaling\":%.3f, \"cpu_ms_1\":%.4f, \"cpu_ms_%d\":%.4f}\n",
               name, m->name, size, ma, n, mb, ma / mb, speed_median(ca, frames), n,
               speed_median(cb, frames));
        rc = 0;
    }
    free(a);
    free(b);
    free(ca);
    free(cb);
    fp_context_destroy(c1);
    fp_context_destroy(cn);
    return rc;
}

int main(int argc, char **argv)
{
    const char *name = "stanford-bunny", *mode = "fastphong-tol1";
    const char *data = getenv("FASTPHONG_SHARED_DATA");
    int size = 1024, frames = 1, threads = 0, scale = 0, i;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--scene") && i + 1 < argc) name = argv[++i];
        else if (!strcmp(argv[i], "--mode") && i + 1 < argc) mode = argv[++i];
        else if (!strcmp(argv[i], "--size") && i + 1 < argc) size = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--frames") && i + 1 < argc) frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--threads") && i + 1 < argc) threads = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
        else if (!strcmp(argv[i], "--scaling")) scale = 1;
        else {
            fprintf(stderr, "usage: frame [--scene NAME] [--mode M] [--size N] [--frames N] "
                            "[--threads N] [--data DIR] [--scaling]\n");
            return 2;
        }
    }
    if (size < 16 || size > 4096 || frames < 1) { fprintf(stderr, "frame: bad size/frames\n"); return 2; }
    if (threads < 1) threads = scale ? 2 : 1;
    if (!strcmp(mode, "flat-large")) {
        double cms;
        uint64_t px;
        double ms = speed_flat_large(size, frames, threads, &cms, &px);
        printf("{\"mode\":\"flat-large\", \"ms_per_frame\":%.4f, \"clear_ms\":%.4f, "
               "\"pixels_written\":%llu, \"threads\":%d}\n", ms, cms, (unsigned long long)px, threads);
        return 0;
    }
    for (i = 0; i < SPEED_NMODES; i++) {
        if (!strcmp(speed_modes[i].name, mode)) {
            fp_scene sc;
            fp_frame_stats st;
            const char *src_opt;
            char src[4096];
            double ms;
            if (speed_load(name, data, size, &sc, &src_opt, src, sizeof src) != 0) {
                fprintf(stderr, "frame: %s: not loaded\n", name);
                return 1;
            }
            if (scale) {
                int rc = scaling(name, &sc, &speed_modes[i], size, frames, threads);
                fp_scene_free(&sc);
                return rc;
            }
            ms = speed_render(&sc, &speed_modes[i], size, frames, threads, NULL, &st);
            printf("{\"scene\":\"%s\", \"mode\":\"%s\", \"ms_per_frame\":%.4f, \"covered\":%llu, "
                   "\"exact_small\":%llu, \"exact_fallback\":%llu, \"threads\":%d}\n",
                   name, mode, ms, (unsigned long long)st.covered,
                   (unsigned long long)st.fastphong_small,
                   (unsigned long long)st.fastphong_fallbacks, threads);
            fp_scene_free(&sc);
            return 0;
        }
    }
    fprintf(stderr, "frame: unknown mode %s\n", mode);
    return 2;
}
