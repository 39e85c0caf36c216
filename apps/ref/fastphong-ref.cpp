/*
 * fastphong-ref - renders the scenes fastphong-render renders, on real
 * Mesa, to make the reference images the regression tests compare against.
 *
 * Backends (--backend):
 *   osmesa  OSMesa, compatibility profile, RGBA8 colour buffer and a 24-bit
 *           depth buffer (Z24X8: the gallium OSMesa frontend gives 24 bits
 *           to any request of 24 or more, so 32 is not available).  Gallium
 *           driver llvmpipe by default; GALLIUM_DRIVER=softpipe selects
 *           softpipe.
 *   egl     EGL on EGL_PLATFORM_SURFACELESS_MESA, no surface and no config
 *           (EGL_KHR_surfaceless_context, EGL_KHR_no_config_context), a
 *           desktop-GL compatibility context rendering into an FBO with
 *           GL_RGBA8 colour and GL_DEPTH_COMPONENT32 depth renderbuffers.
 *           LIBGL_ALWAYS_SOFTWARE=1 is set unless the environment sets it,
 *           so this is llvmpipe even on machines with a GPU.
 *
 * Pipelines:
 *   flat, gouraud   fixed function: glShadeModel(GL_FLAT / GL_SMOOTH),
 *                   glLight*, glMaterial*, GL_NORMALIZE, vertex arrays.
 *   phong,          a GLSL 1.20 per-fragment implementation of the same
 *   fastphong       GL 1.5 section 2.14.1 equation read from the fixed-
 *                   function state (gl_LightSource[], gl_FrontMaterial,
 *                   gl_BackMaterial, gl_LightModel): varyings are the eye-
 *                   space normal (normalized per vertex, as GL_NORMALIZE)
 *                   and the eye-space position; the normal is normalized
 *                   per fragment; attenuation and spot for positional
 *                   lights, local viewer, two-sided lighting, specular only
 *                   where N.L > 0, clamp to [0,1].  gl_Position =
 *                   ftransform(), so coverage equals the fixed-function
 *                   path's.  fastphong is drawn exactly like phong: it is
 *                   the image fast Phong approximates.
 *
 * Conventions copied from libfastphong and fp_scene_apply(): viewport 0 0 W
 * H; the projection matrix is built exactly as fp_perspective() builds it
 * (double arithmetic, rounded to float) and loaded with glLoadMatrixf; the
 * modelview is the scene's view matrix; light positions and spot
 * directions are set with that matrix current; depth test LESS, clear
 * depth 1, back faces culled (CCW front) unless the scene says cull 0.
 * Pixels are read back bottom-up (glReadPixels) and written top-down, as
 * fastphong-render writes them.
 *
 * stdout gets one JSON line (timing, GL_RENDERER, GL_VERSION, ...).
 * GL entry points are all fetched with the backend's GetProcAddress
 * (glbackend.h), so the program links libOSMesa and libEGL, never libGL.
 */
#include "glbackend.h"
#include "glscene.h"
#include "scene.h"
#include "scenefile.h"
#include "cli.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

using fpref::G;
using fpref::apply_scene;
using fpref::phong_program;

/* ---- options --------------------------------------------------------------- */

const char *const backend_names[] = { "osmesa", "egl", nullptr };
const char *const shading_names[] = { "flat", "gouraud", "phong", "fastphong", nullptr };
const fp_enum shading_values[] = { FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG };

struct options {
    fp_scene_args src{};
    const char *out = nullptr;
    int backend = 0;
    int shading = 3;
    int shading_given = 0;
    int size[2] = { 1024, 1024 };
    int frames = 1;
    double clear_alpha = -1.0;
};

/* Returns -1 to go on, else the exit status. */
int parse_args(int argc, char **argv, options *o)
{
    static char backend_help[128];
    std::snprintf(backend_help, sizeof backend_help,
                  "GL back end (default osmesa); built here:%s", fpref::backends_built());
    const fp_opt tool_opts[] = {
        { "--backend", FP_OPT_CHOICE, &o->backend, "B", backend_help, 0, 0,
          backend_names, nullptr },
        { "--shading", FP_OPT_CHOICE, &o->shading, "MODE",
          "flat, gouraud: fixed function; phong, fastphong:\n"
          "GLSL per-fragment Phong (default: the scene file's,\n"
          "else fastphong)", 0, 0, shading_names, &o->shading_given },
        { "--size", FP_OPT_SIZE, o->size, "WxH", "image size (default 1024x1024)",
          1, FP_MAX_SIZE, nullptr, nullptr },
        { "--frames", FP_OPT_INT, &o->frames, "N",
          "render N times, report the median (default 1)", 1, 1000000, nullptr, nullptr },
        { "--clear-alpha", FP_OPT_NUMBER, &o->clear_alpha, "A",
          "clear alpha instead of the scene's (0 gives a\n"
          "coverage mask in the alpha channel)", 0, 1, nullptr, nullptr },
        { "--out", FP_OPT_PATH, &o->out, "FILE", "write the image through OpenImageIO",
          0, 0, nullptr, nullptr },
        { nullptr, FP_OPT_FLAG, nullptr, nullptr, nullptr, 0, 0, nullptr, nullptr },
    };
    const fp_opt *tables[] = { fp_scene_options(&o->src), tool_opts, nullptr };
    fp_cli cli{};
    cli.tool = "fastphong-ref";
    cli.about = "Renders the scenes fastphong-render renders, on real Mesa.";
    cli.epilog = "Prints one JSON line: ms_per_frame (median of clear + draw +\n"
                 "glFinish), GL_RENDERER, GL_VERSION, depth bits, ...  Exit status 4:\n"
                 "the back end is not available (not built, or no context).\n"
                 "fastphong-ref --batch FILE: one run per line of FILE (arguments\n"
                 "separated by tabs), one JSON line each ({\"batch_line\":N, \"exit\":S}\n"
                 "for a run that failed).";
    cli.tables = tables;
    return fp_cli_parse(&cli, argc, argv);
}

/* ---- output ------------------------------------------------------------------- */

bool gl_error(const char *when)
{
    GLenum e = G.glGetError();
    if (e == GL_NO_ERROR)
        return false;
    std::fprintf(stderr, "fastphong-ref: GL error 0x%04x %s\n", e, when);
    while (G.glGetError() != GL_NO_ERROR) {
    }
    return true;
}

} // namespace

static int ref_main(int argc, char **argv)
{
    options o;
    int rc = parse_args(argc, argv, &o);
    if (rc >= 0)
        return rc;
    rc = fp_scene_args_check(&o.src);
    if (rc >= 0)
        return rc;
    /* the output directory now, the image format (which loads
     * OpenImageIO, cli.h) once the scene has loaded, before any rendering */
    if (o.out && !fpcli::check_output_dir("fastphong-ref", o.out))
        return FP_EXIT_USAGE;
    const std::string backend = backend_names[o.backend];
    fp_enum shading = shading_values[o.shading];

    fp_scene scene;
    fp_scene_file_info info;
    rc = fp_scene_args_load(&o.src, o.size[0], o.size[1], &scene, &info);
    if (rc != 0)
        return rc;
    if (!o.shading_given && info.has_shading)
        shading = info.shading;
    if (o.clear_alpha >= 0.0)
        scene.clear_color[3] = static_cast<float>(o.clear_alpha);
    if (!scene.normals && fp_mesh_compute_normals(&scene) != 0) {
        fp_cli_error("cannot compute normals");
        fp_scene_free(&scene);
        return 1;
    }
    if (o.out && (rc = fpcli::check_image_format("fastphong-ref", o.out)) != 0) {
        fp_scene_free(&scene);
        return rc;
    }

    int status = 0;
    std::unique_ptr<fpref::backend> be =
        fpref::open_backend(backend, o.size[0], o.size[1], &status);
    if (!be) {
        fp_scene_free(&scene);
        return status;
    }

    const bool glsl = shading == FP_PHONG || shading == FP_FASTPHONG;
    GLuint prog = 0;
    if (glsl) {
        prog = phong_program(scene);
        if (!prog) {
            fp_scene_free(&scene);
            return 1;
        }
    }
    apply_scene(scene, o.size[0], o.size[1], shading);
    G.glUseProgram(prog);
    if (gl_error("setting up the scene"))
        rc = 1;

    std::vector<double> ms;
    for (int f = 0; rc == 0 && f < o.frames; f++) {
        auto t0 = std::chrono::steady_clock::now();
        G.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        G.glDrawElements(GL_TRIANGLES, 3 * scene.ntriangles, GL_UNSIGNED_INT,
                         scene.indices);
        G.glFinish();
        auto t1 = std::chrono::steady_clock::now();
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        if (gl_error("drawing"))
            rc = 1;
    }

    const int W = o.size[0], H = o.size[1];
    std::vector<uint8_t> pixels(static_cast<size_t>(W) * H * 4);
    if (rc == 0) {
        G.glPixelStorei(GL_PACK_ALIGNMENT, 1);
        G.glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE,
                       pixels.data());
        if (gl_error("reading pixels"))
            rc = 1;
    }
    if (rc == 0 && o.out &&
        !fpcli::write_image("fastphong-ref", o.out, pixels.data(), W, H, 4 * W))
        rc = 1;

    if (rc == 0) {
        int depth_bits = be->depth_bits;
        std::sort(ms.begin(), ms.end());
        size_t n = ms.size();
        double median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
        std::string name = o.src.mesh ? o.src.mesh
                         : o.src.scene_file ? o.src.scene_file
                         : o.src.scene ? o.src.scene : "default";
        const char *drv = std::getenv("GALLIUM_DRIVER");
        std::printf("{\"ms_per_frame\":%.4f, \"triangles\":%d, "
                    "\"shading\":\"%s\", \"pipeline\":\"%s\", "
                    "\"backend\":\"%s\", \"width\":%d, \"height\":%d, "
                    "\"scene\":%s, \"depth_bits\":%d, \"gallium_driver\":%s, "
                    "\"gl_renderer\":%s, \"gl_version\":%s, \"gl_vendor\":%s}\n",
                    median, scene.ntriangles, fp_scene_shading_name(shading),
                    glsl ? "glsl-phong" : "fixed-function", backend.c_str(), W, H, fpcli::json_string(name.c_str()).c_str(),
                    depth_bits, fpcli::json_string(drv ? drv : "").c_str(),
                    fpcli::json_string(reinterpret_cast<const char *>(
                        G.glGetString(GL_RENDERER))).c_str(),
                    fpcli::json_string(reinterpret_cast<const char *>(
                        G.glGetString(GL_VERSION))).c_str(),
                    fpcli::json_string(reinterpret_cast<const char *>(
                        G.glGetString(GL_VENDOR))).c_str());
    }
    if (prog)
        G.glDeleteProgram(prog);
    G.glUseProgram(0);
    be.reset();
    fp_scene_free(&scene);
    return rc;
}

/* `fastphong-ref --batch FILE`: one render per line (cli.h), e.g. the
 * references of the regression suite in one process. */
int main(int argc, char **argv)
{
    fp_cli_set_tool("fastphong-ref");
    int rc = fpcli::run_batch(argc, argv, ref_main);
    return rc >= 0 ? rc : ref_main(argc, argv);
}
