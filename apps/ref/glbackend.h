/*
 * glbackend.h - real Mesa GL contexts for the reference tools: OSMesa and
 * EGL surfaceless (see fastphong-ref.cpp's header for what each gives).
 * Every GL entry point is fetched through the backend's GetProcAddress
 * into the table G, so the tools never link libGL.
 */
#ifndef FASTPHONG_APPS_GLBACKEND_H
#define FASTPHONG_APPS_GLBACKEND_H

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <memory>
#include <string>

namespace fpref {

#define FP_GL_FUNCS(X) \
    X(glGetString) X(glGetIntegerv) X(glGetError) X(glViewport) \
    X(glClearColor) X(glClearDepth) X(glClear) X(glFinish) X(glReadPixels) \
    X(glPixelStorei) X(glMatrixMode) X(glLoadMatrixf) X(glLoadIdentity) \
    X(glLightfv) X(glLightf) X(glLightModelfv) X(glLightModeli) \
    X(glMaterialfv) X(glMaterialf) X(glEnable) X(glDisable) X(glDepthFunc) \
    X(glDepthMask) X(glCullFace) X(glFrontFace) X(glShadeModel) \
    X(glEnableClientState) X(glDisableClientState) X(glVertexPointer) \
    X(glNormalPointer) X(glDrawElements) X(glDepthRange) \
    X(glCreateShader) X(glShaderSource) X(glCompileShader) X(glGetShaderiv) \
    X(glGetShaderInfoLog) X(glCreateProgram) X(glAttachShader) \
    X(glLinkProgram) X(glGetProgramiv) X(glGetProgramInfoLog) \
    X(glUseProgram) X(glDeleteShader) X(glDeleteProgram) \
    X(glGenFramebuffers) X(glBindFramebuffer) X(glGenRenderbuffers) \
    X(glBindRenderbuffer) X(glRenderbufferStorage) \
    X(glFramebufferRenderbuffer) X(glCheckFramebufferStatus) \
    X(glDeleteFramebuffers) X(glDeleteRenderbuffers) \
    X(glGetFramebufferAttachmentParameteriv) \
    X(glBegin) X(glEnd) X(glVertex2f) X(glVertex3f) X(glVertex4f) X(glColor4f) X(glOrtho)

struct gl_api {
#define FP_GL_DECL(name) decltype(&::name) name = nullptr;
    FP_GL_FUNCS(FP_GL_DECL)
#undef FP_GL_DECL
};

/* The entry points of the current context (filled by open_backend). */
extern gl_api G;

struct backend {
    virtual ~backend() {}
    std::string name;
    int depth_bits = 0;   /* depth buffer bits actually obtained */
};

/* Creates a current context of backend `name` ("osmesa" or "egl") with a
 * w x h RGBA8 colour target and a depth buffer (OSMesa: 24 bits, the most
 * its gallium frontend gives; EGL: an FBO with GL_DEPTH_COMPONENT32), and
 * loads G.  On failure prints why and returns NULL with *status = 4
 * (backend not built or not working).                                   */
std::unique_ptr<backend> open_backend(const std::string &name, int w, int h,
                                      int *status);

/* Space-separated names of the backends this build has. */
const char *backends_built();

} // namespace fpref

#endif
