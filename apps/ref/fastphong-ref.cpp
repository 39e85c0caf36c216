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

#include <OpenImageIO/imageio.h>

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

struct options {
    std::string scene = "default";
    std::string scene_file;
    std::string mesh;
    std::string out;
    std::string backend = "osmesa";
    fp_enum shading = FP_FASTPHONG;
    bool shading_given = false;
    int width = 1024;
    int height = 1024;
    int frames = 1;
    float clear_alpha = -1.0f;
};

void usage(std::FILE *to)
{
    std::fprintf(to,
        "usage: fastphong-ref [options]\n"
        "  --backend B         osmesa (default) | egl; built here:%s\n"
        "  --scene NAME        built-in scene (default \"default\"):",
        fpref::backends_built());
    for (const char *const *n = fp_scene_builtin_names(); *n; n++)
        std::fprintf(to, " %s", *n);
    std::fprintf(to,
        "\n"
        "  --scene-file FILE   render a scene description file instead\n"
        "  --mesh FILE         render a Wavefront OBJ mesh instead\n"
        "  --shading MODE      flat | gouraud (fixed function) | phong |\n"
        "                      fastphong (both GLSL per-fragment Phong);\n"
        "                      default: the scene file's, else fastphong\n"
        "  --size WxH          image size (default 1024x1024)\n"
        "  --frames N          render N times, report the median (default 1)\n"
        "  --clear-alpha A     clear alpha instead of the scene's (0 gives a\n"
        "                      coverage mask in the alpha channel)\n"
        "  --out FILE          write the image through OpenImageIO\n"
        "  --help              this text\n"
        "Prints one JSON line: ms_per_frame (median of clear + draw +\n"
        "glFinish), GL_RENDERER, GL_VERSION, depth bits, ...  Exit status:\n"
        "0 success, 1 error, 2 usage error, 3 the mesh file does not exist,\n"
        "4 the backend is not available (not built, or no context).\n");
}

int parse_args(int argc, char **argv, options *o)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (std::strcmp(a, "--help") == 0 || std::strcmp(a, "-h") == 0) {
            usage(stdout);
            return 1;
        }
        static const char *const with_value[] = {
            "--scene", "--scene-file", "--mesh", "--shading", "--size",
            "--frames", "--out", "--backend", "--clear-alpha",
        };
        bool known = false;
        for (const char *opt : with_value)
            known = known || std::strcmp(a, opt) == 0;
        if (!known) {
            std::fprintf(stderr, "fastphong-ref: unknown option '%s'\n", a);
            return 2;
        }
        if (i + 1 >= argc) {
            std::fprintf(stderr, "fastphong-ref: %s needs a value\n", a);
            return 2;
        }
        const char *v = argv[++i];
        bool ok = true;
        if (std::strcmp(a, "--scene") == 0) {
            o->scene = v;
        } else if (std::strcmp(a, "--scene-file") == 0) {
            o->scene_file = v;
        } else if (std::strcmp(a, "--mesh") == 0) {
            o->mesh = v;
        } else if (std::strcmp(a, "--out") == 0) {
            o->out = v;
        } else if (std::strcmp(a, "--backend") == 0) {
            o->backend = v;
            ok = o->backend == "osmesa" || o->backend == "egl";
        } else if (std::strcmp(a, "--shading") == 0) {
            ok = fp_scene_shading_from_name(v, &o->shading) == 0;
            o->shading_given = true;
        } else if (std::strcmp(a, "--size") == 0) {
            ok = fpcli::parse_size(v, &o->width, &o->height);
        } else if (std::strcmp(a, "--clear-alpha") == 0) {
            char *end;
            double al = std::strtod(v, &end);
            ok = end != v && *end == '\0' && al >= 0.0 && al <= 1.0;
            o->clear_alpha = static_cast<float>(al);
        } else { /* --frames */
            ok = fpcli::parse_int(v, 1, 1000000, &o->frames);
        }
        if (!ok) {
            std::fprintf(stderr, "fastphong-ref: bad value '%s' for %s\n", v, a);
            return 2;
        }
    }
    return 0;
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

int main(int argc, char **argv)
{
    options o;
    int rc = parse_args(argc, argv, &o);
    if (rc != 0)
        return rc == 1 ? 0 : 2;
    if (!o.scene_file.empty() && !o.mesh.empty()) {
        std::fprintf(stderr, "fastphong-ref: give at most one of --scene-file "
                             "and --mesh\n");
        return 2;
    }

    fp_scene scene;
    fp_scene_file_info info;
    rc = fp_scene_load_source("fastphong-ref", o.scene.c_str(),
                              o.scene_file.c_str(), o.mesh.c_str(), o.width,
                              o.height, &scene, &info);
    if (rc != 0)
        return rc == -2 ? 3 : 1;
    if (!o.shading_given && info.has_shading)
        o.shading = info.shading;
    if (o.clear_alpha >= 0.0f)
        scene.clear_color[3] = o.clear_alpha;
    if (!scene.normals && fp_mesh_compute_normals(&scene) != 0) {
        std::fprintf(stderr, "fastphong-ref: cannot compute normals\n");
        fp_scene_free(&scene);
        return 1;
    }

    int status = 0;
    std::unique_ptr<fpref::backend> be =
        fpref::open_backend(o.backend, o.width, o.height, &status);
    if (!be) {
        fp_scene_free(&scene);
        return status;
    }

    const bool glsl = o.shading == FP_PHONG || o.shading == FP_FASTPHONG;
    GLuint prog = 0;
    if (glsl) {
        prog = phong_program(scene);
        if (!prog) {
            fp_scene_free(&scene);
            return 1;
        }
    }
    apply_scene(scene, o.width, o.height, o.shading);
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

    std::vector<uint8_t> pixels(static_cast<size_t>(o.width) * o.height * 4);
    if (rc == 0) {
        G.glPixelStorei(GL_PACK_ALIGNMENT, 1);
        G.glReadPixels(0, 0, o.width, o.height, GL_RGBA, GL_UNSIGNED_BYTE,
                       pixels.data());
        if (gl_error("reading pixels"))
            rc = 1;
    }
    if (rc == 0 && !o.out.empty() &&
        !fpcli::write_image("fastphong-ref", o.out, pixels.data(), o.width, o.height,
                            4 * o.width))
        rc = 1;

    if (rc == 0) {
        int depth_bits = be->depth_bits;
        std::sort(ms.begin(), ms.end());
        size_t n = ms.size();
        double median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
        std::string name = !o.mesh.empty() ? o.mesh
                         : !o.scene_file.empty() ? o.scene_file : o.scene;
        const char *drv = std::getenv("GALLIUM_DRIVER");
        std::printf("{\"ms_per_frame\":%.4f, \"triangles\":%d, "
                    "\"shading\":\"%s\", \"pipeline\":\"%s\", "
                    "\"backend\":\"%s\", \"width\":%d, \"height\":%d, "
                    "\"scene\":%s, \"depth_bits\":%d, \"gallium_driver\":%s, "
                    "\"gl_renderer\":%s, \"gl_version\":%s, \"gl_vendor\":%s}\n",
                    median, scene.ntriangles, fp_scene_shading_name(o.shading),
                    glsl ? "glsl-phong" : "fixed-function", o.backend.c_str(),
                    o.width, o.height, fpcli::json_string(name.c_str()).c_str(),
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
