/*
 * traversal.c - the three traversals compared on the paper's terms (bench,
 * not a test): positions visited per covered pixel and machine cycles per
 * covered pixel on the cycle model of the paper's pipeline (lib/PIPELINE.md).
 *
 * Inputs
 *  - the shared meshes (stanford-bunny, teapot, spot, cow, fandisk, suzanne)
 *    from --data / FASTPHONG_SHARED_DATA, each framed by fp_scene_frame_mesh
 *    at every --sizes (default 512, 1024, 2048), drawn with the scene's rig
 *    (fast Phong, depth test, back-face culling);
 *  - random triangle sets by size: --count (2000) triangles whose three
 *    vertices are uniform (sub-pixel) in a random S x S pixel square, for S
 *    in 4, 16, 64, 256, on a --random-size (1024) square buffer, orthographic,
 *    flat, depth test and culling off; xorshift64* from a fixed seed (one
 *    stream per S), so every run draws the same triangles.
 * For each input and traversal (cwh, pineda, bbox) the frame is drawn once
 * with fp_pipeline_model(defaults: 1/3/3 cycles); covered, visited and the
 * cycle totals come from fp_frame_stats, visited_outside, ref_outside, rows
 * and moves from the per-triangle callback.
 *
 *   traversal [--sizes 512,1024,2048] [--count N] [--random-size N]
 *             [--data DIR] [--inputs a,b,...] [--csv F] [--md F] [--png F]
 *
 * --inputs keeps inputs whose name contains one of the words (e.g.
 * "bunny,random").  Outputs: a CSV (one row per input and traversal), a
 * Markdown file (a summary table and the full table) and, when built with
 * OpenImageIO, a PNG bar chart (visited/covered and cycles per covered
 * pixel per input and traversal; traversal_chart.cpp).  Progress on stderr.
 */

#include "fastphong.h"
#include "opts.h"
#include "scene.h"
#ifdef FASTPHONG_HAVE_VTK
#include "mesh_vtk.h"
#endif
#ifdef FASTPHONG_HAVE_OIIO
#include "traversal_chart.h"
#endif
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAXIN 64
#define NTRAV 3

static const fp_enum travs[NTRAV] = { FP_TRAVERSAL_CWH, FP_TRAVERSAL_PINEDA, FP_TRAVERSAL_BBOX };
static const char *const trav_names[NTRAV] = { "cwh", "pineda", "bbox" };
static const char *const meshes[] = { "stanford-bunny", "teapot", "spot", "cow", "fandisk",
                                      "suzanne" };
#define NMESH (int)(sizeof meshes / sizeof meshes[0])
static const int rand_sizes[] = { 4, 16, 64, 256 };
#define NRAND (int)(sizeof rand_sizes / sizeof rand_sizes[0])

typedef struct acc {
    uint64_t tris, outside, ref_outside, rows, hmoves, vmoves;
} acc;

typedef struct result {
    char input[64];    /* mesh name or "random-S" */
    int size;          /* image side */
    fp_frame_stats fs;
    acc a;
    double ms;
} result;

static result res[MAXIN][NTRAV];
static int nres;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static void on_tri(void *user, const fp_triangle_stats *s)
{
    acc *a = (acc *)user;
    a->tris++;
    a->outside += s->visited_outside;
    a->ref_outside += s->ref_outside;
    a->rows += s->rows;
    a->hmoves += s->horizontal_moves;
    a->vmoves += s->vertical_moves;
}

/* deterministic PRNG (xorshift64*) */
static uint64_t rng_next(uint64_t *s)
{
    *s ^= *s >> 12; *s ^= *s << 25; *s ^= *s >> 27;
    return *s * 2685821657736338717ULL;
}
static double rng_uniform(uint64_t *s) { return (double)(rng_next(s) >> 11) * (1.0 / 9007199254740992.0); }

static fp_context *make_context(int size, fp_enum trav, acc *a)
{
    fp_pipeline_config cfg;
    fp_context *ctx = fp_context_create(NULL, size, size, 0, NULL);
    if (!ctx) return NULL;
    fp_pipeline_defaults(&cfg);
    fp_pipeline_model(ctx, &cfg);
    fp_traversal(ctx, trav);
    memset(a, 0, sizeof *a);
    fp_set_triangle_stats_callback(ctx, on_tri, a);
    return ctx;
}

static int finish(fp_context *ctx, result *r, double t0, const char *what)
{
    int ok = 1;
    fp_get_stats(ctx, &r->fs);
    r->ms = now_ms() - t0;
    if (fp_get_error(ctx) != FP_NO_ERROR) {
        fprintf(stderr, "traversal: %s: %s\n", what, fp_get_error_message(ctx));
        ok = 0;
    }
    fp_context_destroy(ctx);
    return ok;
}

static int run_scene(const fp_scene *sc, int size, int ti, result *r)
{
    acc *a = &r->a;
    fp_context *ctx = make_context(size, travs[ti], a);
    double t0 = now_ms();
    if (!ctx) return 0;
    fp_scene_apply(ctx, sc, size, size, FP_FASTPHONG);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_reset_stats(ctx);
    fp_scene_draw(ctx, sc);
    return finish(ctx, r, t0, r->input);
}

static int run_random(int S, int count, int size, int ti, result *r)
{
    acc *a = &r->a;
    fp_context *ctx = make_context(size, travs[ti], a);
    uint64_t seed = 0x2545F4914F6CDD1DULL ^ (uint64_t)S * 0x9E3779B97F4A7C15ULL;
    double t0 = now_ms();
    int n;
    if (!ctx) return 0;
    fp_viewport(ctx, 0, 0, size, size);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_load_identity(ctx);
    fp_ortho(ctx, 0, size, 0, size, -1, 1);
    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_load_identity(ctx);
    fp_disable(ctx, FP_DEPTH_TEST);
    fp_disable(ctx, FP_CULL_FACE);
    fp_disable(ctx, FP_LIGHTING);
    fp_shade_model(ctx, FP_FLAT);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_reset_stats(ctx);
    fp_begin(ctx, FP_TRIANGLES);
    for (n = 0; n < count; n++) {
        double ox = rng_uniform(&seed) * (size - S), oy = rng_uniform(&seed) * (size - S);
        int k;
        fp_color3f(ctx, (float)rng_uniform(&seed), (float)rng_uniform(&seed),
                   (float)rng_uniform(&seed));
        for (k = 0; k < 3; k++) {
            double x = ox + S * rng_uniform(&seed), y = oy + S * rng_uniform(&seed);
            fp_vertex3f(ctx, (float)x, (float)y, 0.0f);
        }
    }
    fp_end(ctx);
    return finish(ctx, r, t0, r->input);
}

static double ratio(uint64_t a, uint64_t b) { return b ? (double)a / (double)b : 0.0; }

static int wanted(const char *only, const char *name)
{
    char buf[256], *tok, *save = NULL;
    if (!only) return 1;
    snprintf(buf, sizeof buf, "%s", only);
    for (tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save))
        if (strstr(name, tok)) return 1;
    return 0;
}

static const char *short_name(const char *in)
{
    return strcmp(in, "stanford-bunny") == 0 ? "bunny" : in;
}

int main(int argc, char **argv)
{
    int sizes[8], nsizes = 0, count = 2000, rsize = 1024, i, si, ti, total, done = 0;
    const char *csv_path = "traversal.csv", *md_path = "traversal.md", *png_path = "traversal.png";
    const char *data = getenv("FASTPHONG_SHARED_DATA"), *only = NULL;
    FILE *csv, *md;
    double t_start = now_ms();
    int loaded[NMESH];

    {
        const char *sizes_arg = NULL;
        const fp_opt opts[] = {
            { "--sizes", FP_OPT_STRING, &sizes_arg, "A,B,..", "image sizes (default 512,1024,2048; 16..8192, at most 8)", 0, 0, NULL, NULL },
            { "--count", FP_OPT_INT, &count, "N", "random triangles per size (default 2000)", 1, 100000000, NULL, NULL },
            { "--random-size", FP_OPT_INT, &rsize, "N", "image size of the random inputs (default 1024)", 300, 8192, NULL, NULL },
            { "--data", FP_OPT_PATH, &data, "DIR", "the shared meshes (default $FASTPHONG_SHARED_DATA)", 0, 0, NULL, NULL },
            { "--inputs", FP_OPT_PATH, &only, "a,b", "only these inputs", 0, 0, NULL, NULL },
            { "--csv", FP_OPT_PATH, &csv_path, "F", "CSV output (default traversal.csv)", 0, 0, NULL, NULL },
            { "--md", FP_OPT_PATH, &md_path, "F", "Markdown output (default traversal.md)", 0, 0, NULL, NULL },
            { "--png", FP_OPT_PATH, &png_path, "F", "chart (default traversal.png)", 0, 0, NULL, NULL },
            { NULL, FP_OPT_FLAG, NULL, NULL, NULL, 0, 0, NULL, NULL },
        };
        const fp_opt *tables[] = { opts, NULL };
        fp_cli cli;
        int rc;
        memset(&cli, 0, sizeof cli);
        cli.tool = "traversal";
        cli.about = "Traversal efficiency on the cycle model (bench/).";
        cli.tables = tables;
        if ((rc = fp_cli_parse(&cli, argc, argv)) >= 0)
            return rc;
        if (sizes_arg && fp_cli_parse_int_list(sizes_arg, 16, 8192, sizes, 8, &nsizes) != 0) {
            fp_cli_error("bad value '%s' for --sizes: want up to 8 integers in 16..8192, comma-separated", sizes_arg);
            return FP_EXIT_USAGE;
        }
    }
    if (nsizes == 0) { sizes[0] = 512; sizes[1] = 1024; sizes[2] = 2048; nsizes = 3; }

    /* which inputs */
    total = 0;
    for (i = 0; i < NMESH; i++) {
        loaded[i] = 0;
#ifdef FASTPHONG_HAVE_VTK
        if (data && wanted(only, meshes[i])) { loaded[i] = 1; total += nsizes; }
#endif
    }
#ifdef FASTPHONG_HAVE_VTK
    if (!data) fprintf(stderr, "traversal: no --data / FASTPHONG_SHARED_DATA: meshes skipped\n");
#else
    (void)data;
    fprintf(stderr, "traversal: built without VTK: meshes skipped\n");
#endif
    for (i = 0; i < NRAND; i++) {
        char nm[32];
        snprintf(nm, sizeof nm, "random-%d", rand_sizes[i]);
        if (wanted(only, nm)) total++;
    }
    total *= NTRAV;
    if (total / NTRAV > MAXIN) { fprintf(stderr, "traversal: too many inputs\n"); return 2; }

    /* meshes */
    for (i = 0; i < NMESH; i++) {
        fp_scene sc;
        if (!loaded[i]) continue;
        memset(&sc, 0, sizeof sc);
#ifdef FASTPHONG_HAVE_VTK
        {
            char path[4096];
            snprintf(path, sizeof path, "%s/%s.obj", data, meshes[i]);
            if (fp_scene_load_obj(path, &sc) != 0) {
                fprintf(stderr, "traversal: %s: not loaded, skipped\n", meshes[i]);
                done += nsizes * NTRAV;
                continue;
            }
        }
#endif
        for (si = 0; si < nsizes; si++) {
            fp_scene_frame_mesh(&sc, sizes[si], sizes[si]);
            for (ti = 0; ti < NTRAV; ti++) {
                result *r = &res[nres][ti];
                snprintf(r->input, sizeof r->input, "%s", meshes[i]);
                r->size = sizes[si];
                if (!run_scene(&sc, sizes[si], ti, r)) return 1;
                done++;
                fprintf(stderr, "traversal: [%d/%d] %s %d %s: %llu triangles, %llu covered, "
                        "%.2f visited/covered, %.2f cycles/px (%.0f ms)\n", done, total,
                        meshes[i], sizes[si], trav_names[ti],
                        (unsigned long long)r->fs.triangles_rasterized,
                        (unsigned long long)r->fs.covered, ratio(r->fs.visited, r->fs.covered),
                        ratio(r->fs.cycles, r->fs.covered), r->ms);
            }
            nres++;
        }
        fp_scene_free(&sc);
    }
    /* random triangle sets */
    for (i = 0; i < NRAND; i++) {
        char nm[32];
        snprintf(nm, sizeof nm, "random-%d", rand_sizes[i]);
        if (!wanted(only, nm)) continue;
        for (ti = 0; ti < NTRAV; ti++) {
            result *r = &res[nres][ti];
            snprintf(r->input, sizeof r->input, "%s", nm);
            r->size = rsize;
            if (!run_random(rand_sizes[i], count, rsize, ti, r)) return 1;
            done++;
            fprintf(stderr, "traversal: [%d/%d] %s %s: %llu triangles, %llu covered, "
                    "%.2f visited/covered, %.2f cycles/px (%.0f ms)\n", done, total, nm,
                    trav_names[ti], (unsigned long long)r->fs.triangles_rasterized,
                    (unsigned long long)r->fs.covered, ratio(r->fs.visited, r->fs.covered),
                    ratio(r->fs.cycles, r->fs.covered), r->ms);
        }
        nres++;
    }
    if (nres == 0) { fprintf(stderr, "traversal: no inputs\n"); return 1; }

    /* CSV */
    csv = fopen(csv_path, "w");
    md = fopen(md_path, "w");
    if (!csv || !md) { fprintf(stderr, "traversal: cannot write outputs\n"); return 1; }
    fprintf(csv, "input,size,traversal,triangles,covered,visited,visited_per_covered,"
                 "visited_outside,ref_outside,rows,horizontal_moves,vertical_moves,"
                 "depth_rejected,written,cycles,cycles_per_covered,cycles_unpipelined,"
                 "unpipelined_per_covered,ms\n");
    for (i = 0; i < nres; i++)
        for (ti = 0; ti < NTRAV; ti++) {
            const result *r = &res[i][ti];
            fprintf(csv, "%s,%d,%s,%llu,%llu,%llu,%.4f,%llu,%llu,%llu,%llu,%llu,%llu,%llu,"
                         "%llu,%.4f,%llu,%.4f,%.1f\n",
                    r->input, r->size, trav_names[ti],
                    (unsigned long long)r->fs.triangles_rasterized,
                    (unsigned long long)r->fs.covered, (unsigned long long)r->fs.visited,
                    ratio(r->fs.visited, r->fs.covered), (unsigned long long)r->a.outside,
                    (unsigned long long)r->a.ref_outside, (unsigned long long)r->a.rows,
                    (unsigned long long)r->a.hmoves, (unsigned long long)r->a.vmoves,
                    (unsigned long long)r->fs.depth_rejected,
                    (unsigned long long)r->fs.pixels_written, (unsigned long long)r->fs.cycles,
                    ratio(r->fs.cycles, r->fs.covered),
                    (unsigned long long)r->fs.cycles_unpipelined,
                    ratio(r->fs.cycles_unpipelined, r->fs.covered), r->ms);
        }
    fclose(csv);

    /* Markdown: summary, then the full table */
    fprintf(md, "Traversals on the cycle model (defaults 1/3/3 cycles; lib/PIPELINE.md). "
                "Random sets: %d triangles of S px on %d^2, orthographic, no depth test.\n\n",
            count, rsize);
    fprintf(md, "| input | size | tris | px/tri | visited/covered cwh | pineda | bbox "
                "| cycles/px cwh | pineda | bbox |\n"
                "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (i = 0; i < nres; i++) {
        const result *r = res[i];
        fprintf(md, "| %s | %d | %llu | %.1f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n",
                r[0].input, r[0].size, (unsigned long long)r[0].fs.triangles_rasterized,
                ratio(r[0].fs.covered, r[0].fs.triangles_rasterized),
                ratio(r[0].fs.visited, r[0].fs.covered), ratio(r[1].fs.visited, r[1].fs.covered),
                ratio(r[2].fs.visited, r[2].fs.covered), ratio(r[0].fs.cycles, r[0].fs.covered),
                ratio(r[1].fs.cycles, r[1].fs.covered), ratio(r[2].fs.cycles, r[2].fs.covered));
    }
    fprintf(md, "\n| input | size | traversal | covered | visited/covered | outside/covered "
                "| ref_outside/row | h moves | v moves | cycles/px | unpipelined/px |\n"
                "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (i = 0; i < nres; i++)
        for (ti = 0; ti < NTRAV; ti++) {
            const result *r = &res[i][ti];
            fprintf(md, "| %s | %d | %s | %llu | %.3f | %.3f | %.3f | %llu | %llu | %.3f | %.3f |\n",
                    r->input, r->size, trav_names[ti], (unsigned long long)r->fs.covered,
                    ratio(r->fs.visited, r->fs.covered), ratio(r->a.outside, r->fs.covered),
                    ratio(r->a.ref_outside, r->a.rows), (unsigned long long)r->a.hmoves,
                    (unsigned long long)r->a.vmoves, ratio(r->fs.cycles, r->fs.covered),
                    ratio(r->fs.cycles_unpipelined, r->fs.covered));
        }
    fclose(md);

#ifdef FASTPHONG_HAVE_OIIO
    {
        static char labels[MAXIN][48];
        const char *lp[MAXIN];
        static double vis[MAXIN * NTRAV], cyc[MAXIN * NTRAV];
        fp_chart_panel panels[2];
        char legend[4096];
        int text_ok = 1;
        for (i = 0; i < nres; i++) {
            const result *r = res[i];
            if (!strncmp(r[0].input, "random-", 7))
                snprintf(labels[i], sizeof labels[i], "random\n%.20s px", r[0].input + 7);
            else
                snprintf(labels[i], sizeof labels[i], "%.30s\n%d", short_name(r[0].input), r[0].size);
            lp[i] = labels[i];
            for (ti = 0; ti < NTRAV; ti++) {
                vis[i * NTRAV + ti] = ratio(r[ti].fs.visited, r[ti].fs.covered);
                cyc[i * NTRAV + ti] = ratio(r[ti].fs.cycles, r[ti].fs.covered);
            }
        }
        panels[0].title = "positions visited per covered pixel";
        panels[0].values = vis;
        panels[0].ref = 1.0;
        panels[0].ref_label = "1 (no waste)";
        panels[1].title = "machine cycles per covered pixel (pipelined, 1/3/3)";
        panels[1].values = cyc;
        panels[1].ref = 3.0;
        panels[1].ref_label = "3 (paper)";
        snprintf(legend, sizeof legend, "%s.legend.txt", png_path);
        if (fp_chart_write(png_path, legend, "fastphong traversals: CWH (paper), Pineda, bounding box",
                           nres, lp, NTRAV, trav_names, 2, panels, &text_ok) != 0)
            return 1;
        if (text_ok) fprintf(stderr, "traversal: wrote %s\n", png_path);
        else fprintf(stderr, "traversal: wrote %s without text (no font); labels in %s\n",
                     png_path, legend);
    }
#else
    (void)png_path;
    (void)short_name;
    fprintf(stderr, "traversal: built without OpenImageIO: no chart\n");
#endif
    fprintf(stderr, "traversal: wrote %s and %s (%.1f s)\n", csv_path, md_path,
            (now_ms() - t_start) / 1e3);
    return 0;
}
