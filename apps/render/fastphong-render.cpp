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

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct named_enum {
    const char *name;
    fp_enum value;
};

const named_enum shadings[] = {
    { "flat", FP_FLAT },
    { "gouraud", FP_GOURAUD },
    { "phong", FP_PHONG },
    { "fastphong", FP_FASTPHONG },
};

const named_enum traversals[] = {
    { "cwh", FP_TRAVERSAL_CWH },
    { "bbox", FP_TRAVERSAL_BBOX },
    { "pineda", FP_TRAVERSAL_PINEDA },
};

const named_enum quadratics[] = {
    { "taylor-centroid", FP_QUADRATIC_TAYLOR_CENTROID },
    { "taylor-vertex", FP_QUADRATIC_TAYLOR_VERTEX },
    { "fit6", FP_QUADRATIC_FIT6 },
};

const named_enum speculars[] = {
    { "table", FP_SPECULAR_POWER_TABLE },
    { "quadratic", FP_SPECULAR_QUADRATIC },
};

struct options {
    std::string scene = "default";
    std::string scene_file;
    std::string mesh;
    std::string out;
    const named_enum *shading = &shadings[3];
    const named_enum *traversal = &traversals[0];
    const named_enum *quadratic = &quadratics[0];
    const named_enum *specular = &speculars[0];
    double tolerance = 0.0;
    std::string stats;
    int width = 1024;
    int height = 1024;
    int frames = 1;
    bool fast_paths = true;
    bool shading_given = false;
    float clear_alpha = -1.0f;   /* < 0: the scene's */
};

void usage(std::FILE *to)
{
    std::fprintf(to,
        "usage: fastphong-render [options]\n"
        "  --scene NAME        built-in scene (default \"default\"):");
    for (const char *const *n = fp_scene_builtin_names(); *n; n++)
        std::fprintf(to, " %s", *n);
    std::fprintf(to,
        "\n"
        "  --scene-file FILE   render a scene description file instead\n"
        "                      (format: data/scenes/README.md)\n"
        "  --mesh FILE         render a Wavefront OBJ mesh instead%s\n"
        "  --shading MODE      flat | gouraud | phong | fastphong (default:\n"
        "                      the scene file's, else fastphong)\n"
        "  --size WxH          image size (default 1024x1024)\n"
        "  --frames N          render N times, report the median (default 1)\n"
        "  --traversal T       cwh (default) | bbox | pineda\n"
        "  --no-fastpath       use the generic span functions only\n"
        "  --quadratic Q       fast Phong: taylor-centroid (default) | taylor-vertex | fit6\n"
        "  --specular S        fast Phong specular: table (default) | quadratic\n"
        "  --tolerance T       fast Phong error bound in 1/255 units (0: off)\n"
        "  --stats FILE.csv    per-triangle statistics of one more frame, rendered\n"
        "                      with the cycle model of the paper's pipeline\n"
        "  --clear-alpha A     clear alpha instead of the scene's (0 gives a\n"
        "                      coverage mask in the alpha channel)\n"
        "  --out FILE          write the image; format from the extension\n"
        "                      (png, exr, tif, ...) through OpenImageIO\n"
        "  --help              this text\n"
        "Prints one JSON line: ms_per_frame (median time of clear + draw) and\n"
        "the frame counters of the last frame.  Exit status: 0 success,\n"
        "1 error, 2 usage error, 3 the mesh file does not exist.\n",
#ifdef FASTPHONG_HAVE_VTK
        ""
#else
        " (not available: built without VTK)"
#endif
    );
}

const named_enum *find_enum(const named_enum *table, size_t n, const char *name)
{
    for (size_t i = 0; i < n; i++)
        if (std::strcmp(table[i].name, name) == 0)
            return &table[i];
    return nullptr;
}

/* Returns 0 to go on, 1 to exit successfully (--help), 2 on a usage error. */
int parse_args(int argc, char **argv, options *o)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (std::strcmp(a, "--help") == 0 || std::strcmp(a, "-h") == 0) {
            usage(stdout);
            return 1;
        }
        if (std::strcmp(a, "--no-fastpath") == 0) {
            o->fast_paths = false;
            continue;
        }
        static const char *const with_value[] = {
            "--scene", "--scene-file", "--mesh", "--shading", "--size",
            "--frames", "--out", "--traversal", "--clear-alpha", "--quadratic",
            "--specular", "--tolerance", "--stats",
        };
        bool known = false;
        for (const char *opt : with_value)
            known = known || std::strcmp(a, opt) == 0;
        if (!known) {
            std::fprintf(stderr, "fastphong-render: unknown option '%s'\n", a);
            return 2;
        }
        if (i + 1 >= argc) {
            std::fprintf(stderr, "fastphong-render: %s needs a value\n", a);
            return 2;
        }
        const char *v = argv[++i];
        bool ok = true;
        if (std::strcmp(a, "--scene") == 0) {
            o->scene = v;
        } else if (std::strcmp(a, "--scene-file") == 0) {
            o->scene_file = v;
        } else if (std::strcmp(a, "--clear-alpha") == 0) {
            char *end;
            double al = std::strtod(v, &end);
            ok = end != v && *end == '\0' && al >= 0.0 && al <= 1.0;
            o->clear_alpha = static_cast<float>(al);
        } else if (std::strcmp(a, "--mesh") == 0) {
            o->mesh = v;
        } else if (std::strcmp(a, "--out") == 0) {
            o->out = v;
        } else if (std::strcmp(a, "--shading") == 0) {
            o->shading = find_enum(shadings, sizeof shadings / sizeof *shadings, v);
            ok = o->shading != nullptr;
            o->shading_given = true;
        } else if (std::strcmp(a, "--traversal") == 0) {
            o->traversal = find_enum(traversals, sizeof traversals / sizeof *traversals, v);
            ok = o->traversal != nullptr;
        } else if (std::strcmp(a, "--stats") == 0) {
            o->stats = v;
        } else if (std::strcmp(a, "--quadratic") == 0) {
            o->quadratic = find_enum(quadratics, sizeof quadratics / sizeof *quadratics, v);
            ok = o->quadratic != nullptr;
        } else if (std::strcmp(a, "--specular") == 0) {
            o->specular = find_enum(speculars, sizeof speculars / sizeof *speculars, v);
            ok = o->specular != nullptr;
        } else if (std::strcmp(a, "--tolerance") == 0) {
            char *end = nullptr;
            o->tolerance = std::strtod(v, &end);
            ok = end != v && *end == '\0' && o->tolerance >= 0.0 && o->tolerance < 1e6;
        } else if (std::strcmp(a, "--size") == 0) {
            ok = fpcli::parse_size(v, &o->width, &o->height);
        } else { /* --frames */
            ok = fpcli::parse_int(v, 1, 1000000, &o->frames);
        }
        if (!ok) {
            std::fprintf(stderr, "fastphong-render: bad value '%s' for %s\n", v, a);
            return 2;
        }
    }
    return 0;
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
    fp_enum err = fp_get_error(ctx);
    if (err == FP_NO_ERROR)
        return false;
    std::fprintf(stderr, "fastphong-render: fastphong error %s %s: %s\n",
                 fp_error_string(err), when, fp_get_error_message(ctx));
    return true;
}

} // namespace

int main(int argc, char **argv)
{
    options o;
    int rc = parse_args(argc, argv, &o);
    if (rc != 0)
        return rc == 1 ? 0 : 2;

    int sources = !o.scene_file.empty() + !o.mesh.empty();
    if (sources > 1) {
        std::fprintf(stderr, "fastphong-render: give at most one of "
                             "--scene-file and --mesh\n");
        return 2;
    }
    fp_scene scene;
    fp_scene_file_info info;
    rc = fp_scene_load_source("fastphong-render", o.scene.c_str(),
                              o.scene_file.c_str(), o.mesh.c_str(), o.width,
                              o.height, &scene, &info);
    if (rc != 0)
        return rc == -2 ? 3 : 1;   /* 3: the mesh file does not exist */
    if (!o.shading_given && info.has_shading) {
        for (const named_enum &e : shadings)
            if (e.value == info.shading)
                o.shading = &e;
    }
    if (o.clear_alpha >= 0.0f)
        scene.clear_color[3] = o.clear_alpha;

    fp_enum err = FP_NO_ERROR;
    fp_context *ctx = fp_context_create(nullptr, o.width, o.height, 0, &err);
    if (!ctx) {
        std::fprintf(stderr, "fastphong-render: cannot create a %dx%d context: %s\n",
                     o.width, o.height, fp_error_string(err));
        fp_scene_free(&scene);
        return 1;
    }
    fp_scene_apply(ctx, &scene, o.width, o.height, o.shading->value);
    fp_traversal(ctx, o.traversal->value);
    fp_quadratic(ctx, o.quadratic->value);
    fp_specular_mode(ctx, o.specular->value);
    fp_tolerance(ctx, static_cast<float>(o.tolerance));
    if (!o.fast_paths)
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
    std::FILE *csv = nullptr;
    if (rc == 0 && !o.stats.empty()) {
        csv = std::fopen(o.stats.c_str(), "w");
        if (!csv) {
            std::fprintf(stderr, "fastphong-render: cannot write %s\n", o.stats.c_str());
            rc = 1;
        } else {
            std::fprintf(csv, "triangle,covered,visited,visited_outside,rows,vertical_moves,"
                              "horizontal_moves,ref_outside,depth_rejected,written,cycles,"
                              "cycles_unpipelined,quadratics,exact,x0,y0,x1,y1\n");
            fp_set_triangle_stats_callback(ctx, write_stats_row, csv);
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
    if (csv && std::fclose(csv) != 0) {
        std::fprintf(stderr, "fastphong-render: error writing %s\n", o.stats.c_str());
        rc = 1;
    }

    if (rc == 0 && !o.out.empty()) {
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
        std::string name = !o.mesh.empty() ? o.mesh
                         : !o.scene_file.empty() ? o.scene_file : o.scene;
        std::printf("{\"ms_per_frame\":%.4f, \"triangles\":%d, "
                    "\"pixels_written\":%" PRIu64 ", \"covered\":%" PRIu64 ", "
                    "\"visited\":%" PRIu64 ", \"shading\":\"%s\", "
                    "\"width\":%d, \"height\":%d, \"scene\":%s, "
                    "\"traversal\":\"%s\", \"quadratic\":\"%s\", "
                    "\"specular\":\"%s\", \"tolerance\":%g, "
                    "\"fastphong_fallbacks\":%" PRIu64 ", \"fastphong_small\":%" PRIu64 ", "
                    "\"cycles\":%" PRIu64 ", \"cycles_unpipelined\":%" PRIu64 "}\n",
                    median, scene.ntriangles, st.pixels_written, st.covered,
                    st.visited, o.shading->name, o.width, o.height,
                    fpcli::json_string(name).c_str(), o.traversal->name, o.quadratic->name,
                    o.specular->name, o.tolerance, st.fastphong_fallbacks,
                    st.fastphong_small, model.cycles, model.cycles_unpipelined);
    }

    fp_context_destroy(ctx);
    fp_scene_free(&scene);
    return rc;
}
