/*
 * fastphong-render - renders a built-in scene or an OBJ mesh with
 * libfastphong, times it and optionally writes the image.
 *
 * stdout gets exactly one line, a JSON object with the timing and the
 * frame counters of the last frame; everything else goes to stderr.
 */
#include "scene.h"
#include "scenefile.h"
#include "cli.h"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

const char *const shading_names[] = { "flat", "gouraud", "phong", "fastphong", nullptr };
const fp_enum shading_values[] = { FP_FLAT, FP_GOURAUD, FP_PHONG, FP_FASTPHONG };
const char *const traversal_names[] = { "cwh", "bbox", "pineda", nullptr };
const fp_enum traversal_values[] = { FP_TRAVERSAL_CWH, FP_TRAVERSAL_BBOX, FP_TRAVERSAL_PINEDA };
const char *const quadratic_names[] = { "taylor-centroid", "taylor-vertex", "fit6", nullptr };
const fp_enum quadratic_values[] = { FP_QUADRATIC_TAYLOR_CENTROID, FP_QUADRATIC_TAYLOR_VERTEX,
                                     FP_QUADRATIC_FIT6 };
const char *const specular_names[] = { "table", "quadratic", nullptr };
const fp_enum specular_values[] = { FP_SPECULAR_POWER_TABLE, FP_SPECULAR_QUADRATIC };

struct options {
    fp_scene_args src{};
    const char *out = nullptr;
    const char *stats = nullptr;
    int shading = 3;
    int traversal = 0;
    int quadratic = 0;
    int specular = 0;
    double tolerance = 0.0;
    double fast_min_area = FP_FAST_MIN_AREA;
    int size[2] = { 1024, 1024 };
    int frames = 1;
    int no_fastpath = 0;
    int shading_given = 0;
    double clear_alpha = -1.0;   /* < 0: the scene's */
};

/* Returns -1 to go on, else the exit status. */
int parse_args(int argc, char **argv, options *o)
{
    const fp_opt tool_opts[] = {
        { "--shading", FP_OPT_CHOICE, &o->shading, "MODE",
          "shading mode (default: the scene file's, else fastphong)",
          0, 0, shading_names, &o->shading_given },
        { "--size", FP_OPT_SIZE, o->size, "WxH", "image size (default 1024x1024)",
          1, FP_MAX_SIZE, nullptr, nullptr },
        { "--frames", FP_OPT_INT, &o->frames, "N",
          "render N times, report the median (default 1)", 1, 1000000, nullptr, nullptr },
        { "--traversal", FP_OPT_CHOICE, &o->traversal, "T", "traversal (default cwh)",
          0, 0, traversal_names, nullptr },
        { "--no-fastpath", FP_OPT_FLAG, &o->no_fastpath, nullptr,
          "use the generic span functions only", 0, 0, nullptr, nullptr },
        { "--quadratic", FP_OPT_CHOICE, &o->quadratic, "Q",
          "fast Phong quadratics (default taylor-centroid)", 0, 0, quadratic_names, nullptr },
        { "--specular", FP_OPT_CHOICE, &o->specular, "S",
          "fast Phong specular (default table)", 0, 0, specular_names, nullptr },
        { "--tolerance", FP_OPT_NUMBER, &o->tolerance, "T",
          "fast Phong error bound in 1/255 units (0: off)", 0, 1e6, nullptr, nullptr },
        { "--fast-min-area", FP_OPT_NUMBER, &o->fast_min_area, "PX",
          "with --tolerance, triangles under PX pixels are\n"
          "shaded exactly (default 2000; 0: none)", 0, 1e9, nullptr, nullptr },
        { "--stats", FP_OPT_PATH, &o->stats, "FILE.csv",
          "per-triangle statistics of one more frame, rendered\n"
          "with the cycle model of the paper's pipeline", 0, 0, nullptr, nullptr },
        { "--clear-alpha", FP_OPT_NUMBER, &o->clear_alpha, "A",
          "clear alpha instead of the scene's (0 gives a\n"
          "coverage mask in the alpha channel)", 0, 1, nullptr, nullptr },
        { "--out", FP_OPT_PATH, &o->out, "FILE",
          "write the image; format from the extension\n"
          "(png, exr, tif, ...) through OpenImageIO", 0, 0, nullptr, nullptr },
        { nullptr, FP_OPT_FLAG, nullptr, nullptr, nullptr, 0, 0, nullptr, nullptr },
    };
    const fp_opt *tables[] = { fp_scene_options(&o->src), tool_opts, nullptr };
    fp_cli cli{};
    cli.tool = "fastphong-render";
    cli.synopsis = "[options]";
    cli.about = "Renders a built-in scene, a scene file or a mesh with libfastphong.";
    cli.epilog = "Prints one JSON line: ms_per_frame (median time of clear + draw) and\n"
                 "the frame counters of the last frame.\n"
                 "fastphong-render --batch FILE: one run per line of FILE (arguments\n"
                 "separated by tabs), one JSON line each ({\"batch_line\":N, \"exit\":S}\n"
                 "for a run that failed).";
    cli.tables = tables;
    return fp_cli_parse(&cli, argc, argv);
}

/* JSON string literal for s (quotes, backslashes and controls escaped). */
/* One --stats row per triangle (columns: lib/PIPELINE.md). */
extern "C" void write_stats_row(void *user, const fp_triangle_stats *t)
{
    std::fprintf(static_cast<std::FILE *>(user),
                 "%" PRIu64 ",%u,%u,%u,%u,%u,%u,%u,%u,%u,%" PRIu64 ",%" PRIu64 ",%u,%u,%d,%d,%d,%d\n",
                 t->triangle, t->covered, t->visited, t->visited_outside, t->rows,
                 t->vertical_moves, t->horizontal_moves, t->ref_outside, t->depth_rejected,
                 t->written, t->cycles, t->cycles_unpipelined, t->quadratics, t->exact,
                 t->bbox[0], t->bbox[1], t->bbox[2], t->bbox[3]);
}

bool report_error(fp_context *ctx, const char *when)
{
    /* the message first: fp_get_error() clears it with the error */
    std::string msg = fp_get_error_message(ctx) ? fp_get_error_message(ctx) : "";
    fp_enum err = fp_get_error(ctx);
    if (err == FP_NO_ERROR)
        return false;
    fp_cli_error("fastphong error %s %s: %s", fp_error_string(err), when, msg.c_str());
    return true;
}

} // namespace

static int render_main(int argc, char **argv)
{
    options o;
    int rc = parse_args(argc, argv, &o);
    if (rc >= 0)
        return rc;
    rc = fp_scene_args_check(&o.src);
    if (rc >= 0)
        return rc;
    /* everything the command line says is checked before any rendering:
     * the output directories now, the image format once the scene has
     * loaded (that check loads OpenImageIO, cli.h, which a run failing on
     * its scene or mesh never needs) */
    if ((o.out && !fpcli::check_output_dir("fastphong-render", o.out)) ||
        (o.stats && !fpcli::check_output_dir("fastphong-render", o.stats)))
        return FP_EXIT_USAGE;
    const int W = o.size[0], H = o.size[1];
    fp_scene scene;
    fp_scene_file_info info;
    rc = fp_scene_args_load(&o.src, W, H, &scene, &info);
    if (rc != 0)
        return rc;
    if (o.out && (rc = fpcli::check_image_format("fastphong-render", o.out)) != 0) {
        fp_scene_free(&scene);
        return rc;
    }
    if (!o.shading_given && info.has_shading) {
        for (int i = 0; i < 4; i++)
            if (shading_values[i] == info.shading)
                o.shading = i;
    }
    if (o.clear_alpha >= 0.0)
        scene.clear_color[3] = static_cast<float>(o.clear_alpha);

    fp_enum err = FP_NO_ERROR;
    fp_context *ctx = fp_context_create(nullptr, W, H, 0, &err);
    if (!ctx) {
        fp_cli_error("cannot create a %dx%d context: %s", W, H, fp_error_string(err));
        fp_scene_free(&scene);
        return FP_EXIT_FAILURE;
    }
    fp_scene_apply(ctx, &scene, W, H, shading_values[o.shading]);
    fp_traversal(ctx, traversal_values[o.traversal]);
    fp_quadratic(ctx, quadratic_values[o.quadratic]);
    fp_specular_mode(ctx, specular_values[o.specular]);
    fp_tolerance(ctx, static_cast<float>(o.tolerance));
    fp_fast_min_area(ctx, static_cast<float>(o.fast_min_area));
    if (o.no_fastpath)
        fp_set_fast_paths(ctx, 0);
    rc = 0;
    if (report_error(ctx, "setting up the scene"))
        rc = 1;

    std::vector<double> ms;
    for (int f = 0; rc == 0 && f < o.frames; f++) {
        auto t0 = std::chrono::steady_clock::now();
        fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        fp_reset_stats(ctx);
        fp_scene_draw(ctx, &scene);
        auto t1 = std::chrono::steady_clock::now();
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        if (report_error(ctx, "drawing"))
            rc = 1;
    }

    /* One more frame, not timed, through the cycle model of the paper's
     * pipeline: the totals of the JSON line (visited, covered, cycles) and
     * the per-triangle rows of --stats come from it. */
    fpcli::atomic_file csv;
    if (rc == 0 && o.stats) {
        if (!csv.open("fastphong-render", o.stats)) {
            rc = 1;
        } else {
            std::fprintf(csv.get(), "triangle,covered,visited,visited_outside,rows,vertical_moves,"
                                    "horizontal_moves,ref_outside,depth_rejected,written,cycles,"
                                    "cycles_unpipelined,quadratics,exact,x0,y0,x1,y1\n");
            fp_set_triangle_stats_callback(ctx, write_stats_row, csv.get());
        }
    }
    fp_frame_stats model{};
    if (rc == 0) {
        fp_pipeline_config cfg;
        fp_pipeline_defaults(&cfg);
        fp_pipeline_model(ctx, &cfg);
        fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        fp_reset_stats(ctx);
        fp_scene_draw(ctx, &scene);
        fp_get_stats(ctx, &model);
        fp_set_triangle_stats_callback(ctx, nullptr, nullptr);
        fp_pipeline_model(ctx, nullptr);
        if (report_error(ctx, "drawing with the cycle model"))
            rc = 1;
    }
    if (rc == 0 && o.stats && !csv.commit())
        rc = 1;

    if (rc == 0 && o.out) {
        int w, h, stride;
        const uint8_t *pixels = fp_color_buffer(ctx, &w, &h, &stride);
        if (!fpcli::write_image("fastphong-render", o.out, pixels, w, h, stride))
            rc = 1;
    }

    if (rc == 0) {
        fp_frame_stats st;
        fp_get_stats(ctx, &st);
        std::sort(ms.begin(), ms.end());
        size_t n = ms.size();
        double median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
        std::string name = o.src.mesh ? o.src.mesh
                         : o.src.scene_file ? o.src.scene_file
                         : o.src.scene ? o.src.scene : "default";
        std::printf("{\"ms_per_frame\":%.4f, \"triangles\":%d, "
                    "\"pixels_written\":%" PRIu64 ", \"covered\":%" PRIu64 ", "
                    "\"visited\":%" PRIu64 ", \"shading\":\"%s\", "
                    "\"width\":%d, \"height\":%d, \"scene\":%s, "
                    "\"traversal\":\"%s\", \"quadratic\":\"%s\", "
                    "\"specular\":\"%s\", \"tolerance\":%g, \"fast_min_area\":%g, "
                    "\"fastphong_fallbacks\":%" PRIu64 ", \"fastphong_small\":%" PRIu64 ", "
                    "\"cycles\":%" PRIu64 ", \"cycles_unpipelined\":%" PRIu64 ", "
                    "\"simd\":\"%s\", \"span\":\"%s\"}\n",
                    median, scene.ntriangles, st.pixels_written, st.covered,
                    st.visited, shading_names[o.shading], W, H,
                    fpcli::json_string(name).c_str(), traversal_names[o.traversal],
                    quadratic_names[o.quadratic], specular_names[o.specular], o.tolerance,
                    o.fast_min_area, st.fastphong_fallbacks,
                    st.fastphong_small, model.cycles, model.cycles_unpipelined,
                    fp_simd_name(ctx), fp_current_span_name(ctx));
    }

    fp_context_destroy(ctx);
    fp_scene_free(&scene);
    return rc;
}

/* `fastphong-render --batch FILE`: one render per line (cli.h), e.g. the
 * regression suite's cases in one process. */
int main(int argc, char **argv)
{
    fp_cli_set_tool("fastphong-render");
    int rc = fpcli::run_batch(argc, argv, render_main);
    return rc >= 0 ? rc : render_main(argc, argv);
}
