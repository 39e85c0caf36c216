/*
 * fastphong-stats - per-triangle visit and cycle statistics of libfastphong
 * next to per-triangle figures measured on real Mesa, written onto the
 * mesh (a .vtp for ParaView), as a CSV, as one JSON line and as pictures.
 *
 * fastphong side: the scene is drawn once per traversal (cwh, pineda,
 * bbox) through the cycle model of the paper's pipeline (lib/PIPELINE.md),
 * one fp_draw_elements call per mesh triangle so that each per-triangle
 * record (fp_set_triangle_stats_callback) is known to belong to that mesh
 * triangle.  Vertices are lit from the same floats as in one call, so the
 * image is the same.  A triangle that clipping splits gives several
 * records: they are added up (bbox: their union).  Culled, degenerate and
 * clipped-away triangles give none (rasterized = 0).
 *
 * Mesa side, through the code of fastphong-ref (apps/ref/glscene.h,
 * OSMesa or EGL on llvmpipe): a shaded pass in the chosen mode (fixed-
 * function flat/Gouraud or GLSL per-fragment Phong) and an ID pass, unlit,
 * flat, not dithered, each triangle's index + 1 in its colour.  The same ID
 * pass on libfastphong gives our visible pixels.
 *
 * Colour error: over the pixels where both ID passes show the triangle,
 * the largest channel difference of the shaded images, in 1/255.
 *
 * Outputs (PREFIX from --out): PREFIX.vtp, PREFIX.csv, PREFIX-visits.png,
 * PREFIX-cycles.png, PREFIX-error.png, PREFIX-mismatch.png,
 * PREFIX-chart.png; one JSON line on stdout.  Everything is computed
 * first, then written to temporary names and renamed: on any error no
 * output is left behind.
 */
#include "glscene.h"
#include "scene.h"
#include "scenefile.h"
#include "cli.h"
#include "stats_images.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

using fpref::G;

struct named_enum {
    const char *name;
    fp_enum value;
};

const named_enum traversals[] = {
    { "cwh", FP_TRAVERSAL_CWH },
    { "pineda", FP_TRAVERSAL_PINEDA },
    { "bbox", FP_TRAVERSAL_BBOX },
};
const int ntrav = 3;

const named_enum quadratics[] = {
    { "taylor-centroid", FP_QUADRATIC_TAYLOR_CENTROID },
    { "taylor-vertex", FP_QUADRATIC_TAYLOR_VERTEX },
    { "fit6", FP_QUADRATIC_FIT6 },
};

const named_enum speculars[] = {
    { "table", FP_SPECULAR_POWER_TABLE },
    { "quadratic", FP_SPECULAR_QUADRATIC },
};

/* The --help names of the tables above, in the same order. */
const char *const traversal_names[] = { "cwh", "pineda", "bbox", nullptr };
const char *const quadratic_names[] = { "taylor-centroid", "taylor-vertex", "fit6", nullptr };
const char *const specular_names[] = { "table", "quadratic", nullptr };
const char *const shading_names[] = { "flat", "gouraud", "phong", "fastphong", nullptr };
const fp_enum shading_values[] = { FP_FLAT, FP_GOURAUD, FP_PHONG, FP_FASTPHONG };
const char *const backend_names[] = { "osmesa", "egl", nullptr };

struct options {
    fp_scene_args src{};
    std::string scene = "default";   /* the source's name, for the JSON line */
    std::string out = "fastphong-stats";
    std::string backend = "osmesa";
    fp_enum shading = FP_FASTPHONG;
    bool shading_given = false;
    int traversal = 0;   /* index into traversals */
    const named_enum *quadratic = &quadratics[0];
    const named_enum *specular = &speculars[0];
    double tolerance = 0.0;
    bool overlap = false;
    int width = 1024;
    int height = 1024;
};

/* Returns -1 to go on, else the exit status. */
int parse_args(int argc, char **argv, options *o)
{
    const char *out = "fastphong-stats";
    int backend = 0, shading = 3, shading_given = 0, quadratic = 0, specular = 0;
    int overlap = 0;
    int size[2] = { 1024, 1024 };
    static char backend_help[160];
    std::snprintf(backend_help, sizeof backend_help,
                  "Mesa through osmesa (default) or egl; built here:%s",
                  fpref::backends_built());
    const fp_opt tool_opts[] = {
        { "--shading", FP_OPT_CHOICE, &shading, "MODE",
          "flat, gouraud: Mesa draws with fixed function;\n"
          "phong, fastphong: Mesa draws with GLSL per-fragment\n"
          "Phong (default: the scene file's, else fastphong)",
          0, 0, shading_names, &shading_given },
        { "--size", FP_OPT_SIZE, size, "WxH", "image size (default 1024x1024)",
          1, FP_MAX_SIZE, nullptr, nullptr },
        { "--traversal", FP_OPT_CHOICE, &o->traversal, "T",
          "traversal of the main columns (default cwh; all\n"
          "three are run for the visits)", 0, 0, traversal_names, nullptr },
        { "--quadratic", FP_OPT_CHOICE, &quadratic, "Q",
          "fast Phong quadratics (default taylor-centroid)", 0, 0, quadratic_names, nullptr },
        { "--specular", FP_OPT_CHOICE, &specular, "S",
          "fast Phong specular (default table)", 0, 0, specular_names, nullptr },
        { "--tolerance", FP_OPT_NUMBER, &o->tolerance, "T",
          "fast Phong error bound in 1/255 units (0: off)", 0, 1e6, nullptr, nullptr },
        { "--overlap", FP_OPT_FLAG, &overlap, nullptr,
          "also count cycles with consecutive triangles sharing\n"
          "the pipeline (columns cycles_overlapped*)", 0, 0, nullptr, nullptr },
        { "--backend", FP_OPT_CHOICE, &backend, "B", backend_help, 0, 0, backend_names,
          nullptr },
        { "--out", FP_OPT_PATH, &out, "PREFIX",
          "output prefix (default fastphong-stats): PREFIX.vtp,\n"
          "PREFIX.csv, PREFIX-{visits,cycles,error,mismatch,chart}.png",
          0, 0, nullptr, nullptr },
        { nullptr, FP_OPT_FLAG, nullptr, nullptr, nullptr, 0, 0, nullptr, nullptr },
    };
    const fp_opt *tables[] = { fp_scene_options(&o->src), tool_opts, nullptr };
    fp_cli cli{};
    cli.tool = "fastphong-stats";
    cli.synopsis = "[options]";
    cli.about = "Per-triangle statistics of libfastphong (visits and cycles of each\n"
                "traversal, through the cycle model of the paper's pipeline) beside\n"
                "per-triangle figures measured on real Mesa (visible pixels, colour\n"
                "error), written onto the mesh.";
    cli.epilog = "Prints one JSON line with the totals and the coverage agreement with\n"
                 "Mesa.  Columns: README.md, section fastphong-stats.  Exit status 4:\n"
                 "Mesa (the back end) is not available.";
    cli.tables = tables;
    int rc = fp_cli_parse(&cli, argc, argv);
    if (rc >= 0)
        return rc;
    const fp_scene_args &a = o->src;
    o->scene = a.mesh ? a.mesh : a.scene_file ? a.scene_file : a.scene ? a.scene : "default";
    o->out = out;
    o->backend = backend_names[backend];
    o->shading = shading_values[shading];
    o->shading_given = shading_given != 0;
    o->quadratic = &quadratics[quadratic];
    o->specular = &speculars[specular];
    o->overlap = overlap != 0;
    o->width = size[0];
    o->height = size[1];
    return -1;
}

/* ---- fastphong side ----------------------------------------------------------- */

/* Per mesh triangle: the records of one traversal, added up. */
struct tri_rec {
    uint32_t records = 0;
    int64_t stats_index = -1;   /* the first record's `triangle` */
    uint64_t covered = 0, visited = 0, visited_outside = 0, rows = 0, vertical_moves = 0,
             horizontal_moves = 0, ref_outside = 0, depth_rejected = 0, written = 0,
             cycles = 0, cycles_unpipelined = 0, cycles_overlapped = 0;
    uint32_t quadratics = 0, exact = 0;
    int32_t bbox[4] = { 1, 1, 0, 0 };
};

struct collector {
    std::vector<tri_rec> *recs;
    int current = 0;
};

extern "C" void collect(void *user, const fp_triangle_stats *s)
{
    collector *c = static_cast<collector *>(user);
    tri_rec &r = (*c->recs)[c->current];
    if (r.records == 0) {
        r.stats_index = static_cast<int64_t>(s->triangle);
        for (int k = 0; k < 4; k++)
            r.bbox[k] = s->bbox[k];
    } else if (s->bbox[0] <= s->bbox[2] && s->bbox[1] <= s->bbox[3]) {
        if (r.bbox[0] > r.bbox[2] || r.bbox[1] > r.bbox[3]) {
            for (int k = 0; k < 4; k++)
                r.bbox[k] = s->bbox[k];
        } else {
            r.bbox[0] = std::min(r.bbox[0], s->bbox[0]);
            r.bbox[1] = std::min(r.bbox[1], s->bbox[1]);
            r.bbox[2] = std::max(r.bbox[2], s->bbox[2]);
            r.bbox[3] = std::max(r.bbox[3], s->bbox[3]);
        }
    }
    r.records++;
    r.covered += s->covered;
    r.visited += s->visited;
    r.visited_outside += s->visited_outside;
    r.rows += s->rows;
    r.vertical_moves += s->vertical_moves;
    r.horizontal_moves += s->horizontal_moves;
    r.ref_outside += s->ref_outside;
    r.depth_rejected += s->depth_rejected;
    r.written += s->written;
    r.cycles += s->cycles;
    r.cycles_unpipelined += s->cycles_unpipelined;
    r.cycles_overlapped += s->cycles_overlapped;
    r.quadratics = std::max(r.quadratics, s->quadratics);
    r.exact = std::max(r.exact, s->exact);
}

bool fp_failed(fp_context *ctx, const char *when)
{
    fp_enum err = fp_get_error(ctx);
    if (err == FP_NO_ERROR)
        return false;
    std::fprintf(stderr, "fastphong-stats: fastphong error %s %s: %s\n",
                 fp_error_string(err), when, fp_get_error_message(ctx));
    return true;
}

fp_context *make_context(const options &o, const fp_scene &scene, fp_enum shading)
{
    fp_enum err = FP_NO_ERROR;
    fp_context *ctx = fp_context_create(nullptr, o.width, o.height, 0, &err);
    if (!ctx) {
        std::fprintf(stderr, "fastphong-stats: cannot create a %dx%d context: %s\n",
                     o.width, o.height, fp_error_string(err));
        return nullptr;
    }
    fp_scene_apply(ctx, &scene, o.width, o.height, shading);
    fp_quadratic(ctx, o.quadratic->value);
    fp_specular_mode(ctx, o.specular->value);
    fp_tolerance(ctx, static_cast<float>(o.tolerance));
    return ctx;
}

void progress(const fp_scene &s, const char *pass, int t)
{
    if (s.ntriangles > 100000 && (t % (s.ntriangles / 10) == 0 || t == s.ntriangles))
        std::fprintf(stderr, "fastphong-stats: %s %d%%\n", pass,
                     static_cast<int>(100.0 * t / s.ntriangles));
}

/* One frame with traversal trav through the cycle model, one draw call per
 * mesh triangle; the colour buffer into *rgba when non-NULL. */
bool run_traversal(const options &o, const fp_scene &scene, int trav,
                   std::vector<tri_rec> *recs, std::vector<uint8_t> *rgba)
{
    fp_context *ctx = make_context(o, scene, o.shading);
    if (!ctx)
        return false;
    fp_traversal(ctx, traversals[trav].value);
    fp_pipeline_config cfg;
    fp_pipeline_defaults(&cfg);
    cfg.overlap = o.overlap ? 1 : 0;
    fp_pipeline_model(ctx, &cfg);
    recs->assign(static_cast<size_t>(scene.ntriangles), tri_rec());
    collector c{ recs, 0 };
    fp_set_triangle_stats_callback(ctx, collect, &c);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_reset_stats(ctx);
    bool ok = !fp_failed(ctx, "setting up the scene");
    std::string pass = std::string("fastphong, ") + traversals[trav].name;
    for (int t = 0; ok && t < scene.ntriangles; t++) {
        float p[9], n[9];
        for (int k = 0; k < 3; k++) {
            size_t v = scene.indices[3 * static_cast<size_t>(t) + k];
            for (int j = 0; j < 3; j++) {
                p[3 * k + j] = scene.positions[3 * v + j];
                n[3 * k + j] = scene.normals[3 * v + j];
            }
        }
        c.current = t;
        fp_draw_elements(ctx, FP_TRIANGLES, 3, p, n, nullptr, 3, nullptr);
        progress(scene, pass.c_str(), t + 1);
    }
    ok = ok && !fp_failed(ctx, "drawing");
    if (ok && rgba) {
        int w, h, stride;
        const uint8_t *px = fp_color_buffer(ctx, &w, &h, &stride);
        rgba->resize(static_cast<size_t>(w) * h * 4);
        for (int y = 0; y < h; y++)
            std::memcpy(&(*rgba)[static_cast<size_t>(y) * w * 4], px + static_cast<size_t>(y) * stride,
                        static_cast<size_t>(w) * 4);
    }
    fp_context_destroy(ctx);
    return ok;
}

/* The ID pass on libfastphong: unlit, flat, each triangle in id_colour(). */
bool fp_id_pass(const options &o, const fp_scene &scene, std::vector<uint32_t> *ids,
                double proj[16], double view[16])
{
    fp_context *ctx = make_context(o, scene, FP_FLAT);
    if (!ctx)
        return false;
    fp_disable(ctx, FP_LIGHTING);
    float m[16];
    fp_get_matrixf(ctx, FP_PROJECTION, m);
    for (int i = 0; i < 16; i++)
        proj[i] = m[i];
    fp_get_matrixf(ctx, FP_MODELVIEW, m);
    for (int i = 0; i < 16; i++)
        view[i] = m[i];
    size_t n = static_cast<size_t>(scene.ntriangles);
    std::vector<float> pos(9 * n), col(12 * n);
    for (size_t t = 0; t < n; t++) {
        float c[3];
        fpref::id_colour(static_cast<uint32_t>(t), c);
        for (int k = 0; k < 3; k++) {
            size_t v = scene.indices[3 * t + k];
            for (int j = 0; j < 3; j++)
                pos[9 * t + 3 * k + j] = scene.positions[3 * v + j];
            col[12 * t + 4 * k + 0] = c[0];
            col[12 * t + 4 * k + 1] = c[1];
            col[12 * t + 4 * k + 2] = c[2];
            col[12 * t + 4 * k + 3] = 1.0f;
        }
    }
    fp_clear_color(ctx, 0, 0, 0, 1);
    fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
    fp_draw_elements(ctx, FP_TRIANGLES, static_cast<int>(3 * n), pos.data(), nullptr,
                     col.data(), static_cast<int>(3 * n), nullptr);
    bool ok = !fp_failed(ctx, "in the ID pass");
    if (ok) {
        int w, h, stride;
        const uint8_t *px = fp_color_buffer(ctx, &w, &h, &stride);
        ids->resize(static_cast<size_t>(w) * h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                (*ids)[static_cast<size_t>(y) * w + x] =
                    fpref::id_decode(px + static_cast<size_t>(y) * stride + 4 * x);
    }
    fp_context_destroy(ctx);
    return ok;
}

/* ---- Mesa side ------------------------------------------------------------------ */

bool gl_failed(const char *when)
{
    GLenum e = G.glGetError();
    if (e == GL_NO_ERROR)
        return false;
    std::fprintf(stderr, "fastphong-stats: GL error 0x%04x %s\n", e, when);
    while (G.glGetError() != GL_NO_ERROR) {
    }
    return true;
}

/* Returns 0, 1 on an error, 4 when the backend is not available. */
int mesa_passes(const options &o, const fp_scene &scene, std::vector<uint8_t> *rgba,
                std::vector<uint32_t> *ids)
{
    int status = 0;
    std::unique_ptr<fpref::backend> be =
        fpref::open_backend(o.backend, o.width, o.height, &status);
    if (!be) {
        std::fprintf(stderr, "fastphong-stats: Mesa is not available through %s\n",
                     o.backend.c_str());
        return status ? status : 4;
    }
    const bool glsl = o.shading == FP_PHONG || o.shading == FP_FASTPHONG;
    GLuint prog = glsl ? fpref::phong_program(scene) : 0;
    if (glsl && !prog)
        return 1;
    fpref::apply_scene(scene, o.width, o.height, o.shading);
    G.glUseProgram(prog);
    G.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    G.glDrawElements(GL_TRIANGLES, 3 * scene.ntriangles, GL_UNSIGNED_INT, scene.indices);
    G.glFinish();
    rgba->resize(static_cast<size_t>(o.width) * o.height * 4);
    G.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    G.glReadPixels(0, 0, o.width, o.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba->data());
    int rc = gl_failed("in the shaded pass") ? 1 : 0;
    G.glUseProgram(0);
    if (prog)
        G.glDeleteProgram(prog);
    if (rc == 0 && !fpref::draw_id_pass(scene, o.width, o.height, ids))
        rc = 1;
    return rc;
}

/* ---- per-triangle table --------------------------------------------------------- */

const char *exact_reason(fp_enum shading, const tri_rec &r)
{
    if (shading != FP_FASTPHONG || r.records == 0)
        return "";
    switch (r.exact) {
    case 0: return "fast";
    case 1: return "quadratic-range";
    case 2: return "over-tolerance";
    default: return "small";
    }
}

/* A column: integer or real values, one per triangle. */
struct column {
    std::string name;
    bool real = false;
    std::vector<int64_t> i;
    std::vector<double> d;
};

struct table {
    std::vector<column> cols;
    std::vector<std::string> reason;
    column &add(const std::string &name, bool real)
    {
        cols.push_back(column());
        cols.back().name = name;
        cols.back().real = real;
        return cols.back();
    }
    const column *find(const std::string &name) const
    {
        for (const column &c : cols)
            if (c.name == name)
                return &c;
        return nullptr;
    }
};

std::string fmt_real(double v)
{
    if (std::isnan(v))
        return "nan";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

double ratio(double a, double b)
{
    return b > 0 ? a / b : std::nan("");
}

/* Window coordinates of a mesh triangle's vertices from the context's
 * matrices; false when a vertex is behind the eye. */
bool window_coords(const fp_scene &s, size_t t, const double proj[16], const double view[16],
                   int w, int h, double X[3], double Y[3])
{
    for (int k = 0; k < 3; k++) {
        const float *p = s.positions + 3 * static_cast<size_t>(s.indices[3 * t + k]);
        double e[4], c[4];
        for (int r = 0; r < 4; r++)
            e[r] = view[r] * p[0] + view[4 + r] * p[1] + view[8 + r] * p[2] + view[12 + r];
        for (int r = 0; r < 4; r++)
            c[r] = proj[r] * e[0] + proj[4 + r] * e[1] + proj[8 + r] * e[2] + proj[12 + r] * e[3];
        if (!(c[3] > 0))
            return false;
        X[k] = (c[0] / c[3] + 1.0) * 0.5 * w;
        Y[k] = (c[1] / c[3] + 1.0) * 0.5 * h;
    }
    return true;
}

/* Window-space area of a mesh triangle (NaN when a vertex is behind the
 * eye). */
double screen_area(const fp_scene &s, size_t t, const double proj[16], const double view[16],
                   int w, int h)
{
    double X[3], Y[3];
    if (!window_coords(s, t, proj, view, w, h, X, Y))
        return std::nan("");
    return 0.5 * std::fabs((X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]));
}

/* Distance in pixels from (px, py) to the nearest edge of triangle t. */
double edge_distance(const fp_scene &s, size_t t, const double proj[16], const double view[16],
                     int w, int h, double px, double py)
{
    double X[3], Y[3], best = std::nan("");
    if (!window_coords(s, t, proj, view, w, h, X, Y))
        return best;
    for (int k = 0; k < 3; k++) {
        double ax = X[k], ay = Y[k], bx = X[(k + 1) % 3], by = Y[(k + 1) % 3];
        double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
        double u = l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0.0;
        u = std::min(1.0, std::max(0.0, u));
        double d = std::hypot(px - ax - u * dx, py - ay - u * dy);
        if (!(d >= best)) best = d;
    }
    return best;
}

/* Whether triangles a and b share an edge (two vertex positions). */
bool share_edge(const fp_scene &s, size_t a, size_t b)
{
    int same = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            const float *p = s.positions + 3 * static_cast<size_t>(s.indices[3 * a + i]);
            const float *q = s.positions + 3 * static_cast<size_t>(s.indices[3 * b + j]);
            same += p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
        }
    return same >= 2;
}

/* ---- writing ---------------------------------------------------------------------- */

bool write_csv(const table &tb, size_t n, const std::string &path)
{
    std::FILE *f = std::fopen(path.c_str(), "w");
    if (!f) {
        std::fprintf(stderr, "fastphong-stats: cannot write %s: %s\n", path.c_str(),
                     std::strerror(errno));
        return false;
    }
    std::string line;
    for (const column &c : tb.cols)
        line += c.name + ",";
    line += "exact_reason\n";
    std::fputs(line.c_str(), f);
    for (size_t r = 0; r < n; r++) {
        line.clear();
        for (const column &c : tb.cols) {
            if (c.real)
                line += fmt_real(c.d[r]);
            else
                line += std::to_string(c.i[r]);
            line += ',';
        }
        line += tb.reason[r] + "\n";
        std::fputs(line.c_str(), f);
    }
    if (std::fclose(f) != 0) {
        std::fprintf(stderr, "fastphong-stats: error writing %s\n", path.c_str());
        return false;
    }
    return true;
}

bool write_vtp(const fp_scene &s, const table &tb, const std::string &path)
{
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToFloat();
    pts->SetNumberOfPoints(s.nvertices);
    for (int v = 0; v < s.nvertices; v++)
        pts->SetPoint(v, s.positions[3 * v], s.positions[3 * v + 1], s.positions[3 * v + 2]);
    vtkNew<vtkCellArray> polys;
    for (int t = 0; t < s.ntriangles; t++) {
        vtkIdType ids[3] = { s.indices[3 * t], s.indices[3 * t + 1], s.indices[3 * t + 2] };
        polys->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    pd->SetPolys(polys);
    size_t n = static_cast<size_t>(s.ntriangles);
    for (const column &c : tb.cols) {
        if (c.real) {
            vtkNew<vtkDoubleArray> a;
            a->SetName(c.name.c_str());
            a->SetNumberOfValues(static_cast<vtkIdType>(n));
            for (size_t r = 0; r < n; r++)
                a->SetValue(static_cast<vtkIdType>(r), c.d[r]);
            pd->GetCellData()->AddArray(a);
        } else {
            vtkNew<vtkTypeInt64Array> a;
            a->SetName(c.name.c_str());
            a->SetNumberOfValues(static_cast<vtkIdType>(n));
            for (size_t r = 0; r < n; r++)
                a->SetValue(static_cast<vtkIdType>(r), c.i[r]);
            pd->GetCellData()->AddArray(a);
        }
    }
    vtkNew<vtkStringArray> reason;
    reason->SetName("exact_reason");
    reason->SetNumberOfValues(static_cast<vtkIdType>(n));
    for (size_t r = 0; r < n; r++)
        reason->SetValue(static_cast<vtkIdType>(r), tb.reason[r]);
    pd->GetCellData()->AddArray(reason);
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName(path.c_str());
    w->SetInputData(pd);
    w->SetDataModeToAppended();
    w->SetCompressorTypeToZLib();
    if (w->Write() != 1) {
        std::fprintf(stderr, "fastphong-stats: cannot write %s\n", path.c_str());
        return false;
    }
    return true;
}

/* The value below which p of the values lie (v sorted in place). */
double percentile(std::vector<double> v, double p)
{
    if (v.empty())
        return 0.0;
    size_t k = std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1)));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
}

} // namespace

int main(int argc, char **argv)
{
    options o;
    int rc = parse_args(argc, argv, &o);
    if (rc >= 0)
        return rc;
    rc = fp_scene_args_check(&o.src);
    if (rc >= 0)
        return rc;

    /* Can the outputs be written?  Asked before the long part. */
    {
        std::string probe = o.out + ".csv.part";
        std::FILE *f = std::fopen(probe.c_str(), "w");
        if (!f) {
            std::fprintf(stderr, "fastphong-stats: cannot write %s.*: %s\n", o.out.c_str(),
                         std::strerror(errno));
            return 1;
        }
        std::fclose(f);
        std::remove(probe.c_str());
    }

    fp_scene scene;
    fp_scene_file_info info;
    rc = fp_scene_args_load(&o.src, o.width, o.height, &scene, &info);
    if (rc != 0)
        return rc;
    if (!o.shading_given && info.has_shading)
        o.shading = info.shading;
    if (scene.ntriangles <= 0) {
        std::fprintf(stderr, "fastphong-stats: the scene has no triangles\n");
        fp_scene_free(&scene);
        return 1;
    }
    if (scene.ntriangles > fpref::id_max_triangles) {
        std::fprintf(stderr, "fastphong-stats: %d triangles, more than the ID pass "
                             "encodes (%d)\n", scene.ntriangles, fpref::id_max_triangles);
        fp_scene_free(&scene);
        return 1;
    }
    if (!scene.normals && fp_mesh_compute_normals(&scene) != 0) {
        std::fprintf(stderr, "fastphong-stats: cannot compute normals\n");
        fp_scene_free(&scene);
        return 1;
    }
    const size_t n = static_cast<size_t>(scene.ntriangles);
    const size_t npix = static_cast<size_t>(o.width) * o.height;

    /* Mesa first: without it there is nothing to compare against. */
    const bool big = scene.ntriangles > 100000;
    if (big)
        std::fprintf(stderr, "fastphong-stats: %d triangles: Mesa, shaded and ID passes\n",
                     scene.ntriangles);
    std::vector<uint8_t> mesa_rgba, fp_rgba;
    std::vector<uint32_t> mesa_ids, fp_ids;
    rc = mesa_passes(o, scene, &mesa_rgba, &mesa_ids);
    if (rc != 0) {
        fp_scene_free(&scene);
        return rc;
    }
    std::vector<tri_rec> recs[ntrav];
    double proj[16], view[16];
    if (big)
        std::fprintf(stderr, "fastphong-stats: fastphong, ID pass\n");
    bool ok = fp_id_pass(o, scene, &fp_ids, proj, view);
    for (int k = 0; ok && k < ntrav; k++)
        ok = run_traversal(o, scene, k, &recs[k], k == o.traversal ? &fp_rgba : nullptr);
    if (!ok) {
        fp_scene_free(&scene);
        return 1;
    }

    /* per-pixel comparison */
    std::vector<int64_t> mesa_vis(n, 0), fp_vis(n, 0), both(n, 0);
    std::vector<double> err_max(n, 0.0), err_sum(n, 0.0);
    std::vector<float> pix_err(npix, 0.0f);
    uint64_t pix_agree = 0, pix_differ = 0, pix_fg = 0;
    std::vector<size_t> mismatches;   /* the first pixels whose triangle differs */
    const size_t max_mismatches = 64;
    for (size_t i = 0; i < npix; i++) {
        uint32_t a = mesa_ids[i], b = fp_ids[i];
        if (a > n || b > n) {
            std::fprintf(stderr, "fastphong-stats: ID pass gave an unknown triangle id\n");
            fp_scene_free(&scene);
            return 1;
        }
        if (a) mesa_vis[a - 1]++;
        if (b) fp_vis[b - 1]++;
        if (a || b) {
            pix_fg++;
            if (a == b) pix_agree++; else pix_differ++;
            if (a != b && mismatches.size() < max_mismatches)
                mismatches.push_back(i);
        }
        int e = 0;
        for (int c = 0; c < 3; c++)
            e = std::max(e, std::abs(static_cast<int>(fp_rgba[4 * i + c]) -
                                     static_cast<int>(mesa_rgba[4 * i + c])));
        pix_err[i] = static_cast<float>(e);
        if (a && a == b) {
            both[a - 1]++;
            err_max[a - 1] = std::max(err_max[a - 1], static_cast<double>(e));
            err_sum[a - 1] += e;
        }
    }

    /* the table */
    table tb;
    const std::vector<tri_rec> &R = recs[o.traversal];
    {
        column &c = tb.add("triangle", false);
        for (size_t t = 0; t < n; t++) c.i.push_back(static_cast<int64_t>(t));
    }
    auto intcol = [&](const char *name, auto get) {
        column &c = tb.add(name, false);
        c.i.reserve(n);
        for (size_t t = 0; t < n; t++) c.i.push_back(static_cast<int64_t>(get(R[t])));
    };
    intcol("rasterized", [](const tri_rec &r) { return r.records; });
    intcol("stats_index", [](const tri_rec &r) { return r.stats_index; });
    intcol("covered", [](const tri_rec &r) { return r.covered; });
    intcol("visited", [](const tri_rec &r) { return r.visited; });
    intcol("visited_outside", [](const tri_rec &r) { return r.visited_outside; });
    intcol("rows", [](const tri_rec &r) { return r.rows; });
    intcol("vertical_moves", [](const tri_rec &r) { return r.vertical_moves; });
    intcol("horizontal_moves", [](const tri_rec &r) { return r.horizontal_moves; });
    intcol("ref_outside", [](const tri_rec &r) { return r.ref_outside; });
    intcol("depth_rejected", [](const tri_rec &r) { return r.depth_rejected; });
    intcol("written", [](const tri_rec &r) { return r.written; });
    intcol("cycles", [](const tri_rec &r) { return r.cycles; });
    intcol("cycles_unpipelined", [](const tri_rec &r) { return r.cycles_unpipelined; });
    if (o.overlap)
        intcol("cycles_overlapped", [](const tri_rec &r) { return r.cycles_overlapped; });
    intcol("quadratics", [](const tri_rec &r) { return r.quadratics; });
    intcol("exact", [](const tri_rec &r) { return r.exact; });
    intcol("x0", [](const tri_rec &r) { return r.bbox[0]; });
    intcol("y0", [](const tri_rec &r) { return r.bbox[1]; });
    intcol("x1", [](const tri_rec &r) { return r.bbox[2]; });
    intcol("y1", [](const tri_rec &r) { return r.bbox[3]; });
    for (int k = 0; k < ntrav; k++) {
        column &c = tb.add(std::string("visited_") + traversals[k].name, false);
        for (size_t t = 0; t < n; t++) c.i.push_back(static_cast<int64_t>(recs[k][t].visited));
    }
    for (int k = 0; k < ntrav; k++) {
        column &c = tb.add(std::string("cycles_") + traversals[k].name, false);
        for (size_t t = 0; t < n; t++) c.i.push_back(static_cast<int64_t>(recs[k][t].cycles));
    }
    if (o.overlap)
        for (int k = 0; k < ntrav; k++) {
            column &c = tb.add(std::string("cycles_overlapped_") + traversals[k].name, false);
            for (size_t t = 0; t < n; t++)
                c.i.push_back(static_cast<int64_t>(recs[k][t].cycles_overlapped));
        }
    {
        column &c = tb.add("cycles_per_pixel", true);
        for (size_t t = 0; t < n; t++)
            c.d.push_back(ratio(static_cast<double>(R[t].cycles), static_cast<double>(R[t].covered)));
    }
    if (o.overlap) {
        column &c = tb.add("cycles_per_pixel_overlapped", true);
        for (size_t t = 0; t < n; t++)
            c.d.push_back(ratio(static_cast<double>(R[t].cycles_overlapped),
                                static_cast<double>(R[t].covered)));
    }
    std::vector<double> area(n);
    {
        column &c = tb.add("area_px", true);
        for (size_t t = 0; t < n; t++) {
            area[t] = screen_area(scene, t, proj, view, o.width, o.height);
            c.d.push_back(area[t]);
        }
    }
    {
        column &a = tb.add("mesa_visible", false);
        a.i = mesa_vis;
        column &b = tb.add("fp_visible", false);
        b.i = fp_vis;
        column &d = tb.add("visible_diff", false);
        for (size_t t = 0; t < n; t++) d.i.push_back(fp_vis[t] - mesa_vis[t]);
        column &e = tb.add("error_max", true);
        for (size_t t = 0; t < n; t++) e.d.push_back(both[t] ? err_max[t] : std::nan(""));
        column &f = tb.add("error_mean", true);
        for (size_t t = 0; t < n; t++)
            f.d.push_back(ratio(err_sum[t], static_cast<double>(both[t])));
    }
    for (size_t t = 0; t < n; t++)
        tb.reason.push_back(exact_reason(o.shading, R[t]));

    /* totals */
    uint64_t tri_equal = 0, tri_visible = 0, mesa_total = 0, fp_total = 0;
    int64_t worst_diff = 0;
    for (size_t t = 0; t < n; t++) {
        tri_equal += fp_vis[t] == mesa_vis[t];
        tri_visible += fp_vis[t] > 0 || mesa_vis[t] > 0;
        mesa_total += static_cast<uint64_t>(mesa_vis[t]);
        fp_total += static_cast<uint64_t>(fp_vis[t]);
        worst_diff = std::max<int64_t>(worst_diff, std::llabs(fp_vis[t] - mesa_vis[t]));
    }
    double emax = 0, esum = 0;
    uint64_t ecount = 0;
    for (size_t t = 0; t < n; t++) {
        emax = std::max(emax, err_max[t]);
        esum += err_sum[t];
        ecount += static_cast<uint64_t>(both[t]);
    }

    /* chart bins: areas in powers of two from 1/4 px */
    fpstats::chart ch;
    ch.title = "cycles per covered pixel against triangle area, " + std::to_string(o.width) +
               "x" + std::to_string(o.height) + " (bins of area: sum of cycles / sum of pixels)";
    double amax = 1.0;
    for (size_t t = 0; t < n; t++)
        if (area[t] > amax && R[t].covered) amax = area[t];
    for (double lo = 0.25; lo < amax; lo *= 2)
        ch.bin_lo.push_back(lo);
    auto bin_of = [&](double a) {
        if (!(a >= 0.25)) return -1;
        int b = static_cast<int>(std::floor(std::log2(a / 0.25)));
        return b < static_cast<int>(ch.bin_lo.size()) ? b : -1;
    };
    std::string reach_json;
    auto add_series = [&](const std::string &name, int k, bool ovl) {
        std::vector<double> cyc(ch.bin_lo.size(), 0), cov(ch.bin_lo.size(), 0);
        for (size_t t = 0; t < n; t++) {
            int b = bin_of(area[t]);
            if (b < 0 || recs[k][t].covered == 0) continue;
            cyc[b] += static_cast<double>(ovl ? recs[k][t].cycles_overlapped : recs[k][t].cycles);
            cov[b] += static_cast<double>(recs[k][t].covered);
        }
        fpstats::series s;
        s.name = name;
        s.dashed = ovl;
        for (size_t b = 0; b < cyc.size(); b++)
            s.y.push_back(cov[b] > 0 ? cyc[b] / cov[b] : -1.0);
        /* the smallest bin from which every bin with triangles stays within
         * 10% (5%) of 3 cycles per pixel */
        double w10 = -1, w5 = -1;
        bool ok10 = true, ok5 = true;
        for (int b = static_cast<int>(s.y.size()) - 1; b >= 0; b--) {
            if (s.y[b] < 0) continue;
            ok10 = ok10 && s.y[b] <= 3.3;
            ok5 = ok5 && s.y[b] <= 3.15;
            if (ok10) w10 = ch.bin_lo[b];
            if (ok5) w5 = ch.bin_lo[b];
        }
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s\"%s\":{\"within_10pct_from_px\":%s, \"within_5pct_from_px\":%s}",
                      reach_json.empty() ? "" : ", ", name.c_str(),
                      w10 < 0 ? "null" : fmt_real(w10).c_str(), w5 < 0 ? "null" : fmt_real(w5).c_str());
        reach_json += buf;
        ch.lines.push_back(s);
    };
    add_series(traversals[o.traversal].name, o.traversal, false);
    for (int k = 0; k < ntrav; k++)
        if (k != o.traversal)
            add_series(traversals[k].name, k, false);
    if (o.overlap)
        add_series(std::string(traversals[o.traversal].name) + " overlapped", o.traversal, true);
    for (size_t t = 0; t < n; t++)
        if (R[t].covered) {
            ch.px.push_back(area[t]);
            ch.py.push_back(static_cast<double>(R[t].cycles) / static_cast<double>(R[t].covered));
        }

    /* heatmaps over our visible pixels (fp ID pass) */
    auto surface_map = [&](const char *title, auto value) {
        fpstats::heatmap m;
        m.width = o.width;
        m.height = o.height;
        m.title = title;
        m.value.assign(npix, 0.0f);
        m.mask.assign(npix, 0);
        std::vector<double> vals;
        for (size_t i = 0; i < npix; i++) {
            uint32_t id = fp_ids[i];
            if (!id) continue;
            double v = value(id - 1);
            if (std::isnan(v)) continue;
            m.value[i] = static_cast<float>(v);
            m.mask[i] = 1;
            vals.push_back(v);
        }
        m.lo = vals.empty() ? 0.0 : *std::min_element(vals.begin(), vals.end());
        m.hi = std::max(m.lo + 0.5, percentile(vals, 0.99));
        return m;
    };
    std::string tname = traversals[o.traversal].name;
    std::vector<fpstats::heatmap> maps;
    maps.push_back(surface_map(("visits per covered pixel of each triangle (" + tname + ")").c_str(),
        [&](size_t t) { return ratio(static_cast<double>(R[t].visited), static_cast<double>(R[t].covered)); }));
    maps.push_back(surface_map((std::string(o.overlap ? "cycles per pixel, overlapped (" : "cycles per pixel of each triangle (") + tname + ")").c_str(),
        [&](size_t t) {
            return ratio(static_cast<double>(o.overlap ? R[t].cycles_overlapped : R[t].cycles),
                         static_cast<double>(R[t].covered));
        }));
    {
        fpstats::heatmap m;
        m.width = o.width;
        m.height = o.height;
        m.title = "colour error against Mesa, 1/255 (max channel)";
        m.value = pix_err;
        m.mask.assign(npix, 0);
        std::vector<double> errs;
        for (size_t i = 0; i < npix; i++)
            if (fp_ids[i] || mesa_ids[i]) {
                m.mask[i] = 1;
                errs.push_back(pix_err[i]);
            }
        m.lo = 0;
        m.hi = std::max(4.0, percentile(errs, 0.999));   /* a few outliers saturate */
        maps.push_back(m);
    }
    {
        fpstats::heatmap m;
        m.width = o.width;
        m.height = o.height;
        m.title = "visible-pixel mismatch against Mesa (ID passes; boxed)";
        m.value.assign(npix, 0.0f);
        m.mask.assign(npix, 0);
        m.categories = 2;
        m.labels = { "same triangle", "differs" };
        for (size_t i = 0; i < npix; i++)
            if (fp_ids[i] || mesa_ids[i]) {
                m.mask[i] = 1;
                m.value[i] = fp_ids[i] == mesa_ids[i] ? 0.0f : 1.0f;
                if (fp_ids[i] != mesa_ids[i] && m.marks.size() < 2000) {
                    m.marks.push_back(static_cast<int>(i % static_cast<size_t>(o.width)));
                    m.marks.push_back(static_cast<int>(i / static_cast<size_t>(o.width)));
                }
            }
        maps.push_back(m);
    }

    /* write everything under temporary names, then rename */
    if (big)
        std::fprintf(stderr, "fastphong-stats: writing %s.*\n", o.out.c_str());
    const std::string names[] = { o.out + ".vtp", o.out + ".csv", o.out + "-visits.png",
                                  o.out + "-cycles.png", o.out + "-error.png",
                                  o.out + "-mismatch.png", o.out + "-chart.png" };
    const int nout = 7;
    std::vector<std::string> tmp;
    for (const std::string &s : names)
        tmp.push_back(s + ".part");
    /* OpenImageIO picks the format from the extension */
    for (int i = 2; i < nout; i++)
        tmp[i] = names[i].substr(0, names[i].size() - 4) + ".part.png";
    ok = write_vtp(scene, tb, tmp[0]) && write_csv(tb, n, tmp[1]);
    for (int i = 0; ok && i < 4; i++)
        ok = fpstats::write_heatmap(maps[i], tmp[2 + i]);
    ok = ok && fpstats::write_chart(ch, tmp[6]);
    for (int i = 0; ok && i < nout; i++)
        if (std::rename(tmp[i].c_str(), names[i].c_str()) != 0) {
            std::fprintf(stderr, "fastphong-stats: cannot rename %s: %s\n", tmp[i].c_str(),
                         std::strerror(errno));
            ok = false;
            for (int j = 0; j < i; j++)
                std::remove(names[j].c_str());
        }
    if (!ok) {
        for (const std::string &s : tmp)
            std::remove(s.c_str());
        fp_scene_free(&scene);
        return 1;
    }

    /* the JSON line */
    auto total = [&](const std::string &name) {
        const column *c = tb.find(name);
        int64_t s = 0;
        for (int64_t v : c->i) s += v;
        return s;
    };
    std::string js = "{";
    char buf[256];
    const std::string &sname = o.scene;
    js += "\"scene\":" + fpcli::json_string(sname) + ", ";
    std::snprintf(buf, sizeof buf, "\"triangles\":%zu, \"width\":%d, \"height\":%d, "
                  "\"shading\":\"%s\", \"traversal\":\"%s\", \"overlap\":%s, ",
                  n, o.width, o.height, fp_scene_shading_name(o.shading), tname.c_str(),
                  o.overlap ? "true" : "false");
    js += buf;
    for (const column &c : tb.cols) {
        if (c.real || c.name == "triangle" || c.name == "stats_index" || c.name == "exact" ||
            c.name == "quadratics" || c.name[0] == 'x' || c.name[0] == 'y')
            continue;
        js += "\"" + c.name + "\":" + std::to_string(total(c.name)) + ", ";
    }
    for (int k = 0; k < ntrav; k++) {
        double cyc = static_cast<double>(total(std::string("cycles_") + traversals[k].name));
        double cov = 0;
        for (size_t t = 0; t < n; t++) cov += static_cast<double>(recs[k][t].covered);
        js += "\"cycles_per_pixel_" + std::string(traversals[k].name) + "\":" +
              fmt_real(ratio(cyc, cov)) + ", ";
        if (o.overlap)
            js += "\"cycles_per_pixel_overlapped_" + std::string(traversals[k].name) + "\":" +
                  fmt_real(ratio(static_cast<double>(total(std::string("cycles_overlapped_") +
                                                           traversals[k].name)), cov)) + ", ";
    }
    std::snprintf(buf, sizeof buf,
                  "\"coverage\":{\"triangles_equal\":%" PRIu64 ", \"triangles_differ\":%" PRIu64
                  ", \"triangles_visible\":%" PRIu64 ", \"worst_triangle_diff\":%" PRId64
                  ", \"pixels_same_triangle\":%" PRIu64 ", \"pixels_differ\":%" PRIu64
                  ", \"agreement_triangles\":%s, \"agreement_pixels\":%s}, ",
                  tri_equal, static_cast<uint64_t>(n) - tri_equal, tri_visible, worst_diff,
                  pix_agree, pix_differ, fmt_real(ratio(static_cast<double>(tri_equal), static_cast<double>(n))).c_str(),
                  fmt_real(ratio(static_cast<double>(pix_agree), static_cast<double>(pix_fg))).c_str());
    js += buf;
    (void)mesa_total;
    (void)fp_total;
    std::snprintf(buf, sizeof buf, "\"error_max\":%s, \"error_mean\":%s, ",
                  fmt_real(emax).c_str(), fmt_real(ratio(esum, static_cast<double>(ecount))).c_str());
    js += buf;
    js += "\"three_cycles_per_pixel\":{" + reach_json + "}, ";
    /* pixels whose triangle differs: where, which triangles (-1: none),
     * whether they share an edge, and how far the pixel centre lies from
     * the nearest edge of either (a snapping tie lies within 1/256 px) */
    js += "\"mismatches\":[";
    for (size_t k = 0; k < mismatches.size(); k++) {
        size_t i = mismatches[k];
        int x = static_cast<int>(i % static_cast<size_t>(o.width));
        int y = static_cast<int>(i / static_cast<size_t>(o.width));
        long tf = static_cast<long>(fp_ids[i]) - 1, tm = static_cast<long>(mesa_ids[i]) - 1;
        double d = std::nan("");
        for (long t : { tf, tm })
            if (t >= 0) {
                double e = edge_distance(scene, static_cast<size_t>(t), proj, view, o.width,
                                         o.height, x + 0.5, y + 0.5);
                if (!(e >= d)) d = e;
            }
        bool shared = tf >= 0 && tm >= 0 &&
                      share_edge(scene, static_cast<size_t>(tf), static_cast<size_t>(tm));
        std::snprintf(buf, sizeof buf, "%s{\"x\":%d, \"y\":%d, \"fp\":%ld, \"mesa\":%ld, "
                      "\"shared_edge\":%s, \"edge_distance_px\":%s}", k ? ", " : "", x, y, tf,
                      tm, shared ? "true" : "false", std::isnan(d) ? "null" : fmt_real(d).c_str());
        js += buf;
    }
    js += "], ";
    js += "\"outputs\":" + fpcli::json_string(o.out) + "}";
    std::printf("%s\n", js.c_str());
    fp_scene_free(&scene);
    return 0;
}
