/*
 * frame.c - one scene, one mode of bench/speed, N frames, one JSON line;
 * links no image library, so it runs under valgrind (callgrind) and
 * perf stat for instruction counts.
 *
 *   frame [--scene NAME] [--mode fastphong-tol1|phong|gouraud|flat-large]
 *         [--size N] [--frames N] [--threads N] [--data DIR]
 */
#include "speed_common.h"

int main(int argc, char **argv)
{
    const char *name = "stanford-bunny", *mode = "fastphong-tol1";
    const char *data = getenv("FASTPHONG_SHARED_DATA");
    int size = 1024, frames = 1, threads = 1, i;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--scene") && i + 1 < argc) name = argv[++i];
        else if (!strcmp(argv[i], "--mode") && i + 1 < argc) mode = argv[++i];
        else if (!strcmp(argv[i], "--size") && i + 1 < argc) size = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--frames") && i + 1 < argc) frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--threads") && i + 1 < argc) threads = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
        else {
            fprintf(stderr, "usage: frame [--scene NAME] [--mode M] [--size N] [--frames N] "
                            "[--threads N] [--data DIR]\n");
            return 2;
        }
    }
    if (size < 16 || size > 4096 || frames < 1) { fprintf(stderr, "frame: bad size/frames\n"); return 2; }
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
