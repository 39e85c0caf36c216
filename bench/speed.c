/*
 * speed.c - the speed goals as ratios against real Mesa llvmpipe, measured
 * in one run (bench, not a test).
 *
 * For every scene (default, teapot, stanford-bunny, spot at --size, the
 * bunny again at twice the size) and every thread count (1 and 2):
 *   fastphong-tol1  FP_FASTPHONG, 6-point fit, tolerance 1, over llvmpipe's
 *                   GLSL per-fragment Phong            goal <= 0.5, max err <= 1
 *   phong           FP_PHONG over llvmpipe's GLSL Phong             goal <= 0.75
 *   gouraud         FP_SMOOTH over llvmpipe's fixed-function Gouraud goal <= 0.5
 * then the scaling of each of ours from 1 to 2 threads (goal >= 1.8), and
 * the flat large-triangle row: FLAT_LAYERS full-screen quads at 2048^2,
 * flat, unlit, depth-tested, in pixels/s over the pixel rate of
 * fp_clear(COLOR | DEPTH), one thread (goal >= 0.4).
 *
 * llvmpipe runs as a subprocess (fastphong-ref, --ref-tool) on the same
 * scene, size and frames, with LP_NUM_THREADS=0 for one thread (Mesa
 * rasterizes in the calling thread) and LP_NUM_THREADS=2 for two.  Our
 * ms/frame is the median over the frames of clear + draw + fp_finish.  Max
 * error: largest channel difference in 1/255 against our own FP_PHONG
 * image, over the covered pixels.
 *
 *   speed [--quick] [--size N] [--frames N] [--data DIR] [--ref-tool PATH]
 *         [--csv F] [--md F] [--png F] [--scenes a,b]
 *
 * --quick: default and stanford-bunny at 512^2, one frame each, the flat
 * row at 1024^2 (under a minute here).  Progress on stderr.
 */
#include "opts.h"
#include "speed_common.h"
#ifdef FASTPHONG_HAVE_OIIO
#include "traversal_chart.h"
#endif
#include <unistd.h>
#include <sys/wait.h>
#include <math.h>

#define MAX_ROWS 256

typedef struct row {
    char scene[64];
    int size, threads;
    const char *mode;
    double ms, gl_ms, ratio, mpix, goal;
    int err, goal_le;   /* goal_le: pass when ratio <= goal (else >=) */
    int pass;
} row;

static row rows[MAX_ROWS];
static int nrows;

static double run_ref(const char *tool, const char *src_opt, const char *src, int size,
                      int frames, int threads, const char *shading)
{
    char cmd[8192], line[4096];
    double ms = -1.0;
    FILE *p;
    int st;
    snprintf(cmd, sizeof cmd,
             "LP_NUM_THREADS=%d '%s' %s '%s' --shading %s --size %dx%d --frames %d",
             threads > 1 ? threads : 0, tool, src_opt, src, shading, size, size, frames);
    p = popen(cmd, "r");
    if (!p) return -1.0;
    while (fgets(line, sizeof line, p)) {
        const char *k = strstr(line, "\"ms_per_frame\":");
        if (k) ms = atof(k + strlen("\"ms_per_frame\":"));
    }
    st = pclose(p);
    if (st != 0) {
        fprintf(stderr, "speed: fastphong-ref exited with status %d\n",
                WIFEXITED(st) ? WEXITSTATUS(st) : -1);
        return -1.0;
    }
    return ms;
}

static int max_err(const unsigned char *ref, const unsigned char *img, size_t npx)
{
    size_t p;
    int m = 0, k;
    for (p = 0; p < npx; p++) {
        if (!ref[4 * p + 3]) continue;
        for (k = 0; k < 3; k++) {
            int d = abs((int)img[4 * p + k] - (int)ref[4 * p + k]);
            if (d > m) m = d;
        }
    }
    return m;
}

static row *add_row(const char *scene, int size, int threads, const char *mode)
{
    row *r = &rows[nrows < MAX_ROWS - 1 ? nrows++ : nrows];
    memset(r, 0, sizeof *r);
    snprintf(r->scene, sizeof r->scene, "%s", scene);
    r->size = size;
    r->threads = threads;
    r->mode = mode;
    r->err = -1;
    r->gl_ms = -1.0;
    r->ratio = -1.0;
    return r;
}

static void judge(row *r)
{
    r->pass = r->ratio > 0 && (r->goal_le ? r->ratio <= r->goal : r->ratio >= r->goal);
    if (r->err > 1 && !strcmp(r->mode, "fastphong-tol1")) r->pass = 0;
}

int main(int argc, char **argv)
{
    int size = 1024, frames = 5, quick = 0, i, t, s, mi;
    const char *csv_path = "speed.csv", *md_path = "speed.md", *png_path = NULL;
    const char *data = getenv("FASTPHONG_SHARED_DATA"), *ref_tool = NULL, *only = NULL;
    const char *vertex_tool = NULL, *vertex_gl_tool = NULL;
    const char *names[8];
    int sizes[8], nscenes = 0;
    static const int thread_counts[2] = { 1, 2 };
    FILE *csv, *md;
    double t_start = speed_now_ms();

    {
        const fp_opt opts[] = {
            { "--quick", FP_OPT_FLAG, &quick, NULL, "512x512, one frame (under a minute)", 0, 0, NULL, NULL },
            { "--size", FP_OPT_INT, &size, "N", "image size N x N (default 1024)", 16, 4096, NULL, NULL },
            { "--frames", FP_OPT_INT, &frames, "N", "frames per median (default 5)", 1, 1000000, NULL, NULL },
            { "--csv", FP_OPT_PATH, &csv_path, "F", "CSV output (default speed.csv)", 0, 0, NULL, NULL },
            { "--md", FP_OPT_PATH, &md_path, "F", "Markdown output (default speed.md)", 0, 0, NULL, NULL },
            { "--png", FP_OPT_PATH, &png_path, "F", "chart (needs OpenImageIO)", 0, 0, NULL, NULL },
            { "--data", FP_OPT_PATH, &data, "DIR", "the shared meshes (default $FASTPHONG_SHARED_DATA)", 0, 0, NULL, NULL },
            { "--ref-tool", FP_OPT_PATH, &ref_tool, "PATH", "fastphong-ref, for the llvmpipe rows", 0, 0, NULL, NULL },
            { "--scenes", FP_OPT_PATH, &only, "a,b", "only these scenes", 0, 0, NULL, NULL },
            { "--vertex-tool", FP_OPT_PATH, &vertex_tool, "PATH", "bench/vertex: the vertex-rate table, appended to the Markdown", 0, 0, NULL, NULL },
            { "--vertex-gl-tool", FP_OPT_PATH, &vertex_gl_tool, "PATH", "bench/vertex_gl, its llvmpipe side", 0, 0, NULL, NULL },
            { NULL, FP_OPT_FLAG, NULL, NULL, NULL, 0, 0, NULL, NULL },
        };
        const fp_opt *tables[] = { opts, NULL };
        fp_cli cli;
        int rc;
        memset(&cli, 0, sizeof cli);
        cli.tool = "speed";
        cli.about = "The speed goals as ratios against llvmpipe in one run (bench/).";
        cli.tables = tables;
        if ((rc = fp_cli_parse(&cli, argc, argv)) >= 0)
            return rc;
    }
    if (quick) { size = 512; frames = 1; }
    if (ref_tool && access(ref_tool, X_OK) != 0) {
        fprintf(stderr, "speed: %s not executable: no ratios\n", ref_tool);
        ref_tool = NULL;
    } else if (!ref_tool)
        fprintf(stderr, "speed: no --ref-tool: no ratios against llvmpipe\n");
    names[nscenes] = "default"; sizes[nscenes++] = size;
    if (!quick) { names[nscenes] = "teapot"; sizes[nscenes++] = size; }
    names[nscenes] = "stanford-bunny"; sizes[nscenes++] = size;
    if (!quick) {
        names[nscenes] = "spot"; sizes[nscenes++] = size;
        names[nscenes] = "stanford-bunny"; sizes[nscenes++] = 2 * size <= 4096 ? 2 * size : size;
    }

    csv = fopen(csv_path, "w");
    md = fopen(md_path, "w");
    if (!csv || !md) { fprintf(stderr, "speed: cannot write outputs\n"); return 1; }

    for (s = 0; s < nscenes; s++) {
        fp_scene sc;
        const char *src_opt;
        char src[4096];
        int sz = sizes[s];
        size_t npx = (size_t)sz * sz;
        unsigned char *ref, *img;
        double ms1[SPEED_NMODES];
        if (only && !strstr(only, names[s])) continue;
        if (speed_load(names[s], data, sz, &sc, &src_opt, src, sizeof src) != 0) {
            fprintf(stderr, "speed: %s: not loaded (no shared data or VTK?), skipped\n", names[s]);
            continue;
        }
        ref = malloc(npx * 4);
        img = malloc(npx * 4);
        speed_render(&sc, &speed_modes[1], sz, 1, 1, ref, NULL);
        for (t = 0; t < 2; t++) {
            int th = thread_counts[t];
            double gl[2] = { -1.0, -1.0 };   /* phong, gouraud */
            if (ref_tool) {
                fprintf(stderr, "speed: [%.0f s] %s %d^2 llvmpipe phong, gouraud, %d thread(s)\n",
                        (speed_now_ms() - t_start) * 1e-3, names[s], sz, th);
                gl[0] = run_ref(ref_tool, src_opt, src, sz, frames, th, "phong");
                gl[1] = run_ref(ref_tool, src_opt, src, sz, frames, th, "gouraud");
            }
            for (mi = 0; mi < SPEED_NMODES; mi++) {
                const speed_mode *m = &speed_modes[mi];
                fp_frame_stats st;
                row *r = add_row(names[s], sz, th, m->name);
                fprintf(stderr, "speed: [%.0f s] %s %d^2 %s, %d thread(s)\n",
                        (speed_now_ms() - t_start) * 1e-3, names[s], sz, m->name, th);
                r->ms = speed_render(&sc, m, sz, frames, th, img, &st);
                r->mpix = r->ms > 0 ? (double)st.covered / (r->ms * 1e3) : 0.0;
                r->err = max_err(ref, img, npx);
                r->gl_ms = strcmp(m->gl_shading, "phong") ? gl[1] : gl[0];
                r->ratio = r->gl_ms > 0 ? r->ms / r->gl_ms : -1.0;
                r->goal = mi == 1 ? 0.75 : 0.5;
                r->goal_le = 1;
                judge(r);
                if (t == 0) ms1[mi] = r->ms;
                else {
                    row *q = add_row(names[s], sz, 2, m->name);
                    char *nm = malloc(64);
                    snprintf(nm, 64, "scaling-%s", m->name);
                    q->mode = nm;
                    q->ms = r->ms;
                    q->gl_ms = ms1[mi];
                    q->ratio = r->ms > 0 ? ms1[mi] / r->ms : -1.0;
                    q->goal = 1.8;
                    q->goal_le = 0;
                    judge(q);
                }
            }
        }
        free(ref);
        free(img);
        fp_scene_free(&sc);
    }
    if (!only || strstr(only, "flat")) {
        int fs = quick ? 1024 : 2048;
        double cms;
        uint64_t px;
        row *r = add_row("flat-large", fs, 1, "flat-vs-clear");
        fprintf(stderr, "speed: [%.0f s] flat-large %d^2\n", (speed_now_ms() - t_start) * 1e-3, fs);
        r->ms = speed_flat_large(fs, quick ? 3 : 2 * frames + 1, 1, &cms, &px);
        r->mpix = r->ms > 0 ? (double)px / (r->ms * 1e3) : 0.0;
        r->gl_ms = cms;
        /* rate of ours over the rate of the clear: (px/ms) / (npx/cms) */
        r->ratio = r->ms > 0 && cms > 0 ? ((double)px / r->ms) / ((double)fs * fs / cms) : -1.0;
        r->goal = 0.4;
        r->goal_le = 0;
        judge(r);
    }

    fprintf(csv, "scene,size,threads,mode,ms_per_frame,reference_ms,ratio,goal,mpix_per_s,err_max,pass\n");
    fprintf(md,
            "Speed goals, one run.  ratio: our ms/frame over llvmpipe's (fastphong-ref, "
            "LP_NUM_THREADS=0 for 1 thread, 2 for 2) for fastphong-tol1 and phong (GLSL "
            "per-fragment Phong) and gouraud (fixed function); scaling-*: our 1-thread "
            "ms over 2-thread ms; flat-vs-clear: pixel rate of flat depth-tested large "
            "triangles over the pixel rate of fp_clear(COLOR|DEPTH), 1 thread.  Median of "
            "%d frames; max err in 1/255 against our FP_PHONG.\n\n"
            "| scene | size | threads | mode | ms/frame | ref ms | ratio | goal | Mpix/s | max err | pass |\n"
            "|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---|\n", frames);
    for (i = 0; i < nrows; i++) {
        const row *r = &rows[i];
        char ratio[32], err[16];
        if (r->ratio > 0) snprintf(ratio, sizeof ratio, "%.3f", r->ratio);
        else snprintf(ratio, sizeof ratio, "-");
        if (r->err >= 0 && strncmp(r->mode, "scaling", 7)) snprintf(err, sizeof err, "%d", r->err);
        else snprintf(err, sizeof err, "-");
        fprintf(csv, "%s,%d,%d,%s,%.3f,%.3f,%s,%s%.2f,%.2f,%s,%s\n", r->scene, r->size, r->threads,
                r->mode, r->ms, r->gl_ms, r->ratio > 0 ? ratio : "", r->goal_le ? "<=" : ">=",
                r->goal, r->mpix, r->err >= 0 ? err : "", r->pass ? "pass" : "fail");
        fprintf(md, "| %s | %d | %d | %s | %.2f | %.2f | %s | %s %.2f | %.1f | %s | %s |\n", r->scene,
                r->size, r->threads, r->mode, r->ms, r->gl_ms, ratio, r->goal_le ? "<=" : ">=",
                r->goal, r->mpix, err, r->pass ? "pass" : "**fail**");
    }
    fclose(csv);
    if (vertex_tool && access(vertex_tool, X_OK) == 0) {
        /* deliverable 5: lit vertices per second, its own table */
        char cmd[8192], line[1024];
        FILE *p;
        fprintf(stderr, "speed: vertex rate\n");
        snprintf(cmd, sizeof cmd, "'%s' --frames %d%s%s%s", vertex_tool, quick ? 3 : 15,
                 vertex_gl_tool ? " --gl-tool '" : "", vertex_gl_tool ? vertex_gl_tool : "",
                 vertex_gl_tool ? "'" : "");
        fprintf(md, "\n");
        if ((p = popen(cmd, "r")) != NULL) {
            while (fgets(line, sizeof line, p)) fputs(line, md);
            if (pclose(p) != 0) fprintf(stderr, "speed: %s failed\n", vertex_tool);
        }
    }
    fclose(md);
    fprintf(stderr, "speed: wrote %s and %s (%.0f s)\n", csv_path, md_path,
            (speed_now_ms() - t_start) * 1e-3);
#ifdef FASTPHONG_HAVE_OIIO
    if (png_path) {
        /* one panel per goal row, groups = scenes, series = thread counts */
        static const char *panel_modes[] = { "fastphong-tol1", "phong", "gouraud",
                                             "scaling-fastphong-tol1", "scaling-phong",
                                             "scaling-gouraud" };
        static const double panel_goal[] = { 0.5, 0.75, 0.5, 1.8, 1.8, 1.8 };
        enum { NP = 6 };
        static char glabels[16][80];
        const char *gl_ptr[16];
        static double vals[NP][16 * 2];
        fp_chart_panel panels[NP];
        static char titles[NP][128];
        const char *series[2] = { "1 thread", "2 threads" };
        int ng = 0, p, g, text_ok = 1;
        for (i = 0; i < nrows && ng < 16; i++) {
            int found = 0;
            if (!strcmp(rows[i].scene, "flat-large")) continue;
            for (g = 0; g < ng; g++) {
                char lab[80];
                snprintf(lab, sizeof lab, "%.60s\n%d^2", rows[i].scene, rows[i].size);
                if (!strcmp(lab, glabels[g])) found = 1;
            }
            if (!found) {
                snprintf(glabels[ng], sizeof glabels[ng], "%.60s\n%d^2", rows[i].scene, rows[i].size);
                gl_ptr[ng] = glabels[ng];
                ng++;
            }
        }
        for (p = 0; p < NP; p++) {
            for (g = 0; g < ng * 2; g++) vals[p][g] = NAN;
            for (i = 0; i < nrows; i++) {
                char lab[80];
                if (strcmp(rows[i].mode, panel_modes[p])) continue;
                snprintf(lab, sizeof lab, "%.60s\n%d^2", rows[i].scene, rows[i].size);
                for (g = 0; g < ng; g++)
                    if (!strcmp(lab, glabels[g]))
                        vals[p][g * 2 + (p >= 3 ? 1 : rows[i].threads - 1)] = rows[i].ratio;
            }
            snprintf(titles[p], sizeof titles[p], "%s: %s", panel_modes[p],
                     p >= 3 ? "1-thread ms / 2-thread ms" : "our ms / llvmpipe ms");
            panels[p].title = titles[p];
            panels[p].values = vals[p];
            panels[p].ref = panel_goal[p];
            panels[p].ref_label = p >= 3 ? "goal (at least)" : "goal (at most)";
        }
        if (ng > 0) {
            char legend[4200];
            snprintf(legend, sizeof legend, "%s.legend.txt", png_path);
            if (fp_chart_write(png_path, legend, "fastphong speed goals: ratios in one run",
                               ng, gl_ptr, 2, series, NP, panels, &text_ok) == 0)
                fprintf(stderr, "speed: wrote %s%s\n", png_path, text_ok ? "" : " (no font: see legend)");
        }
    }
#else
    if (png_path) fprintf(stderr, "speed: built without OpenImageIO: no chart\n");
#endif
    return 0;
}
