/*
 * vertex.c - lit vertices per second (issue goal: at least twice
 * llvmpipe's rate through the same kind of calls, same run).
 *
 *   vertex [--frames N] [--gl-tool PATH] [--md F] [--csv F]
 *          [--mode immediate|elements --threads N]   (one of ours, no ref)
 *
 * The workload (vertex_common.h): a lit sphere of 12,288 triangles, four
 * copies per frame into a 256^2 window (few pixels per triangle), through
 *   immediate  fp_begin / fp_normal3f / fp_vertex3f / fp_end
 *   elements   fp_draw_elements (each vertex lit once per call)
 * at 1 and 2 threads, against vertex_gl (--gl-tool: real Mesa llvmpipe,
 * glBegin/glNormal3f/glVertex3f and glDrawElements) as a subprocess with
 * LP_NUM_THREADS=0 (one thread) and 2.  Rates are indices (3 per
 * triangle) per second; ratio = our rate over llvmpipe's.
 */
#include "fastphong.h"
#include "vertex_common.h"
#include <stdio.h>
#include <string.h>
#include <unistd.h>

static vx_mesh mesh;

static void draw_frame(fp_context *ctx, int elements)
{
    int k, t;
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    for (k = 0; k < VX_COPIES; k++) {
        float x, y;
        vx_offset(k, &x, &y);
        fp_load_identity(ctx);
        fp_translatef(ctx, x, y, 0.0f);
        if (elements) {
            fp_draw_elements(ctx, FP_TRIANGLES, VX_NV, mesh.pos, mesh.nrm, NULL, VX_NT * 3,
                             mesh.idx);
        } else {
            fp_begin(ctx, FP_TRIANGLES);
            for (t = 0; t < VX_NT * 3; t++) {
                const float *n = &mesh.nrm[3 * mesh.idx[t]], *p = &mesh.pos[3 * mesh.idx[t]];
                fp_normal3f(ctx, n[0], n[1], n[2]);
                fp_vertex3f(ctx, p[0], p[1], p[2]);
            }
            fp_end(ctx);
        }
    }
    fp_finish(ctx);
}

/* Our median ms per frame, or -1. */
static double ours(int elements, int threads, int frames)
{
    fp_context *ctx = fp_context_create(NULL, VX_SIZE, VX_SIZE, 0, NULL);
    double *ms = malloc(sizeof(double) * (size_t)frames), med;
    int i;
    if (!ctx || !ms) { free(ms); fp_context_destroy(ctx); return -1.0; }
    fp_threads(ctx, threads);
    fp_viewport(ctx, 0, 0, VX_SIZE, VX_SIZE);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_load_identity(ctx);
    fp_ortho(ctx, -1, 1, -1, 1, -2, 2);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_load_identity(ctx);
    fp_enable(ctx, FP_DEPTH_TEST);
    fp_shade_model(ctx, FP_SMOOTH);
    fp_enable(ctx, FP_LIGHTING);
    fp_enable(ctx, FP_LIGHT0);
    fp_enable(ctx, FP_LIGHT0 + 1);
    fp_lightfv(ctx, FP_LIGHT0, FP_POSITION, vx_key_pos);
    fp_lightfv(ctx, FP_LIGHT0, FP_DIFFUSE, vx_key_dif);
    fp_lightfv(ctx, FP_LIGHT0, FP_SPECULAR, vx_black);
    fp_lightfv(ctx, FP_LIGHT0 + 1, FP_POSITION, vx_fill_pos);
    fp_lightfv(ctx, FP_LIGHT0 + 1, FP_DIFFUSE, vx_fill_dif);
    fp_lightfv(ctx, FP_LIGHT0 + 1, FP_SPECULAR, vx_fill_spec);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_AMBIENT, vx_mat_dif);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_DIFFUSE, vx_mat_dif);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_SPECULAR, vx_mat_spec);
    fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, vx_shininess);
    draw_frame(ctx, elements);   /* warm-up, as on the Mesa side */
    for (i = 0; i < frames; i++) {
        double t0 = vx_now_ms();
        draw_frame(ctx, elements);
        ms[i] = vx_now_ms() - t0;
    }
    if (fp_get_error(ctx) != FP_NO_ERROR)
        fprintf(stderr, "vertex: %s\n", fp_get_error_message(ctx));
    med = vx_median(ms, frames);
    free(ms);
    fp_context_destroy(ctx);
    return med;
}

/* llvmpipe's median ms per frame through vertex_gl, or -1. */
static double theirs(const char *tool, int elements, int threads, int frames)
{
    char cmd[4096], line[256];
    double ms = -1.0;
    FILE *p;
    snprintf(cmd, sizeof cmd, "LP_NUM_THREADS=%d '%s' --mode %s --frames %d", threads == 1 ? 0 : threads,
             tool, elements ? "elements" : "immediate", frames);
    p = popen(cmd, "r");
    if (!p) return -1.0;
    while (fgets(line, sizeof line, p))
        if (sscanf(line, "ms_per_frame: %lf", &ms) == 1) break;
    if (pclose(p) != 0) return -1.0;
    return ms;
}

int main(int argc, char **argv)
{
    const char *gl_tool = NULL, *md_path = NULL, *csv_path = NULL, *one_mode = NULL;
    int frames = 15, one_threads = 0, i, m, th;
    FILE *md = stdout, *csv = NULL;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--frames") && i + 1 < argc) frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--gl-tool") && i + 1 < argc) gl_tool = argv[++i];
        else if (!strcmp(argv[i], "--md") && i + 1 < argc) md_path = argv[++i];
        else if (!strcmp(argv[i], "--csv") && i + 1 < argc) csv_path = argv[++i];
        else if (!strcmp(argv[i], "--mode") && i + 1 < argc) one_mode = argv[++i];
        else if (!strcmp(argv[i], "--threads") && i + 1 < argc) one_threads = atoi(argv[++i]);
        else {
            fprintf(stderr, "usage: vertex [--frames N] [--gl-tool PATH] [--md F] [--csv F]\n"
                            "              [--mode immediate|elements --threads N]\n");
            return 2;
        }
    }
    if (frames < 1 || frames > 100000) { fprintf(stderr, "vertex: --frames 1..100000\n"); return 2; }
    vx_mesh_build(&mesh);
    if (one_mode) {   /* one of ours, e.g. under callgrind */
        int el = !strcmp(one_mode, "elements");
        double ms;
        if (!el && strcmp(one_mode, "immediate")) { fprintf(stderr, "vertex: bad --mode\n"); return 2; }
        ms = ours(el, one_threads > 0 ? one_threads : 1, frames);
        printf("{\"mode\":\"%s\", \"threads\":%d, \"ms_per_frame\":%.4f, \"mvert_per_s\":%.2f}\n",
               one_mode, one_threads > 0 ? one_threads : 1, ms, vx_rate(ms));
        return ms < 0.0;
    }
    if (gl_tool && access(gl_tool, X_OK) != 0) {
        fprintf(stderr, "vertex: %s not executable: no llvmpipe rows\n", gl_tool);
        gl_tool = NULL;
    }
    if (md_path && !(md = fopen(md_path, "w"))) { fprintf(stderr, "vertex: cannot write %s\n", md_path); return 1; }
    if (csv_path && !(csv = fopen(csv_path, "w"))) { fprintf(stderr, "vertex: cannot write %s\n", csv_path); return 1; }
    fprintf(md, "Vertex rate, one run: million lit vertices (indices, 3 per triangle) per second; a "
                "lit sphere of %d triangles (%d vertices), %d copies per frame into %dx%d, two lights "
                "(one positional with specular), Gouraud; median of %d frames.  llvmpipe: real Mesa "
                "through the same kind of calls (vertex_gl), LP_NUM_THREADS=0 for 1 thread, 2 for 2.  "
                "Goal: ours / llvmpipe >= 2.\n\n", VX_NT, VX_NV, VX_COPIES, VX_SIZE, VX_SIZE, frames);
    fprintf(md, "| calls | threads | ms/frame | Mvert/s | llvmpipe ms | llvmpipe Mvert/s | ratio | pass |\n");
    fprintf(md, "|---|---:|---:|---:|---:|---:|---:|---|\n");
    if (csv) fprintf(csv, "calls,threads,ms,mvert_s,ref_ms,ref_mvert_s,ratio,pass\n");
    for (m = 0; m < 2; m++)
        for (th = 1; th <= 2; th++) {
            const char *name = m ? "fp_draw_elements / glDrawElements" : "fp_begin..fp_end / glBegin..glEnd";
            double a, b, ratio;
            fprintf(stderr, "vertex: %s, %d thread%s\n", m ? "elements" : "immediate", th, th > 1 ? "s" : "");
            a = ours(m, th, frames);
            b = gl_tool ? theirs(gl_tool, m, th, frames) : -1.0;
            ratio = a > 0.0 && b > 0.0 ? b / a : 0.0;
            if (b > 0.0)
                fprintf(md, "| %s | %d | %.2f | %.1f | %.2f | %.1f | %.2f | %s |\n", name, th, a,
                        vx_rate(a), b, vx_rate(b), ratio, ratio >= 2.0 ? "pass" : "**fail**");
            else
                fprintf(md, "| %s | %d | %.2f | %.1f | - | - | - | - |\n", name, th, a, vx_rate(a));
            if (csv)
                fprintf(csv, "%s,%d,%.4f,%.3f,%.4f,%.3f,%.4f,%d\n", m ? "elements" : "immediate", th,
                        a, vx_rate(a), b, b > 0.0 ? vx_rate(b) : 0.0, ratio, ratio >= 2.0);
        }
    if (md != stdout) fclose(md);
    if (csv) fclose(csv);
    return 0;
}
