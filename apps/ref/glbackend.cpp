/*
 * glbackend.cpp - OSMesa and EGL surfaceless contexts (glbackend.h).
 */
#include "glbackend.h"

#ifdef FP_REF_HAVE_OSMESA
#include <GL/osmesa.h>
#endif
#ifdef FP_REF_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace fpref {

gl_api G;

namespace {

typedef void (*any_proc)(void);
typedef any_proc (*getproc_fn)(const char *);

bool load_gl(getproc_fn getproc)
{
    std::string missing;
#define FP_GL_LOAD(name) \
    G.name = reinterpret_cast<decltype(G.name)>(getproc(#name)); \
    if (!G.name) missing += " " #name;
    FP_GL_FUNCS(FP_GL_LOAD)
#undef FP_GL_LOAD
    if (!missing.empty())
        std::fprintf(stderr, "fastphong-ref: missing GL entry points:%s\n",
                     missing.c_str());
    return missing.empty();
}

#ifdef FP_REF_HAVE_OSMESA
any_proc osmesa_getproc(const char *name)
{
    return reinterpret_cast<any_proc>(OSMesaGetProcAddress(name));
}

struct osmesa_backend : backend {
    OSMesaContext ctx = nullptr;
    std::vector<unsigned char> buffer;
    ~osmesa_backend() override
    {
        if (ctx)
            OSMesaDestroyContext(ctx);
    }
    bool init(int w, int h)
    {
        /* OSMesaCreateContextAttribs crashes (Mesa 22) when GALLIUM_DRIVER
         * names a driver it was not built with; its software drivers are
         * llvmpipe and softpipe. */
        const char *drv = std::getenv("GALLIUM_DRIVER");
        if (drv && *drv && std::strcmp(drv, "llvmpipe") != 0 &&
            std::strcmp(drv, "softpipe") != 0) {
            std::fprintf(stderr, "fastphong-ref: OSMesa has no gallium driver '%s' "
                                 "(GALLIUM_DRIVER: llvmpipe or softpipe)\n", drv);
            return false;
        }
        /* The gallium OSMesa frontend maps every depth request >= 24 bits
         * to Z24X8 (Mesa 22: osmesa.c), so ask for what it gives. */
        const int attribs[] = {
            OSMESA_FORMAT, OSMESA_RGBA,
            OSMESA_DEPTH_BITS, 24,
            OSMESA_STENCIL_BITS, 0,
            OSMESA_ACCUM_BITS, 0,
            OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
            0,
        };
        ctx = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!ctx) {
            std::fprintf(stderr, "fastphong-ref: OSMesaCreateContextAttribs failed\n");
            return false;
        }
        buffer.assign(static_cast<size_t>(w) * h * 4, 0);
        if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
            std::fprintf(stderr, "fastphong-ref: OSMesaMakeCurrent failed\n");
            return false;
        }
        OSMesaPixelStore(OSMESA_Y_UP, 1);   /* row 0 = bottom, as GL */
        if (!load_gl(osmesa_getproc))
            return false;
        G.glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
        return true;
    }
};
#endif

#ifdef FP_REF_HAVE_EGL
any_proc egl_getproc(const char *name)
{
    return reinterpret_cast<any_proc>(eglGetProcAddress(name));
}

bool has_ext(const char *list, const char *ext)
{
    size_t n = std::strlen(ext);
    for (const char *p = list; p && (p = std::strstr(p, ext)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return true;
    return false;
}

struct egl_backend : backend {
    EGLDisplay dpy = EGL_NO_DISPLAY;
    EGLContext ctx = EGL_NO_CONTEXT;
    GLuint fbo = 0, rb[2] = { 0, 0 };
    ~egl_backend() override
    {
        if (fbo && G.glDeleteFramebuffers) {
            G.glDeleteFramebuffers(1, &fbo);
            G.glDeleteRenderbuffers(2, rb);
        }
        if (dpy != EGL_NO_DISPLAY) {
            eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (ctx != EGL_NO_CONTEXT)
                eglDestroyContext(dpy, ctx);
            eglTerminate(dpy);
        }
    }
    bool init(int w, int h)
    {
        setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
        const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!has_ext(client, "EGL_MESA_platform_surfaceless")) {
            std::fprintf(stderr, "fastphong-ref: EGL_MESA_platform_surfaceless "
                                 "is not supported\n");
            return false;
        }
        auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (!get_display) {
            std::fprintf(stderr, "fastphong-ref: no eglGetPlatformDisplayEXT\n");
            return false;
        }
        dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                          nullptr);
        EGLint major = 0, minor = 0;
        if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) {
            std::fprintf(stderr, "fastphong-ref: eglInitialize failed (0x%x)\n",
                         eglGetError());
            dpy = EGL_NO_DISPLAY;
            return false;
        }
        const char *ext = eglQueryString(dpy, EGL_EXTENSIONS);
        if (!has_ext(ext, "EGL_KHR_surfaceless_context") ||
            !has_ext(ext, "EGL_KHR_no_config_context")) {
            std::fprintf(stderr, "fastphong-ref: EGL needs "
                         "EGL_KHR_surfaceless_context and EGL_KHR_no_config_context\n");
            return false;
        }
        if (!eglBindAPI(EGL_OPENGL_API)) {
            std::fprintf(stderr, "fastphong-ref: eglBindAPI(EGL_OPENGL_API) failed\n");
            return false;
        }
        const EGLint attribs[] = {
            EGL_CONTEXT_OPENGL_PROFILE_MASK,
            EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
            EGL_NONE,
        };
        ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
        if (ctx == EGL_NO_CONTEXT ||
            !eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
            std::fprintf(stderr, "fastphong-ref: EGL context failed (0x%x)\n",
                         eglGetError());
            return false;
        }
        if (!load_gl(egl_getproc))
            return false;
        G.glGenFramebuffers(1, &fbo);
        G.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        G.glGenRenderbuffers(2, rb);
        G.glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
        G.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        G.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                    GL_RENDERBUFFER, rb[0]);
        G.glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
        G.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32, w, h);
        G.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                    GL_RENDERBUFFER, rb[1]);
        GLenum st = G.glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (st != GL_FRAMEBUFFER_COMPLETE) {
            std::fprintf(stderr, "fastphong-ref: FBO incomplete (0x%x)\n", st);
            return false;
        }
        G.glGetFramebufferAttachmentParameteriv(
            GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
            GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depth_bits);
        return true;
    }
};
#endif

} // namespace

const char *backends_built()
{
    return ""
#ifdef FP_REF_HAVE_OSMESA
        " osmesa"
#endif
#ifdef FP_REF_HAVE_EGL
        " egl"
#endif
        ;
}

std::unique_ptr<backend> open_backend(const std::string &name, int w, int h,
                                      int *status)
{
    *status = 4;
#ifdef FP_REF_HAVE_OSMESA
    if (name == "osmesa") {
        std::unique_ptr<osmesa_backend> b(new osmesa_backend);
        b->name = name;
        if (!b->init(w, h))
            return nullptr;
        *status = 0;
        return std::unique_ptr<backend>(b.release());
    }
#endif
#ifdef FP_REF_HAVE_EGL
    if (name == "egl") {
        std::unique_ptr<egl_backend> b(new egl_backend);
        b->name = name;
        if (!b->init(w, h))
            return nullptr;
        *status = 0;
        return std::unique_ptr<backend>(b.release());
    }
#endif
    std::fprintf(stderr, "fastphong-ref: backend '%s' is not built here "
                         "(built:%s; meson options osmesa, egl)\n",
                 name.c_str(), backends_built());
    return nullptr;
}

} // namespace fpref
