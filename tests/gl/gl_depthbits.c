/* gl_depthbits: the depth buffer OSMesaCreateContextExt gives for each
 * request of depth bits, with and without stencil bits: GL_DEPTH_BITS and
 * GL_STENCIL_BITS, whether there is a depth buffer at all (glReadPixels of
 * depth, OSMesaGetDepthBuffer) and whether the depth test then works (a
 * far quad drawn over a near one: kept out with a depth buffer, drawn
 * without one, glIsEnabled true in both), and polygon offset's unit as a
 * step of that buffer (a decal one unit in front of a plane at the same
 * depth wins).  Every printed value must equal Mesa's. */
#include "gltest.h"

#define W 16
#define H 16

static void one(int depth, int stencil)
{
    static unsigned char buf[W * H * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, 0, NULL);
    GLint d = -1, s = -1, w = 0, h = 0, bpv = 0;
    GLubyte p[4];
    void *db = NULL;
    GLuint z = 0;
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("depth %d stencil %d: no context\n", depth, stencil);
        return;
    }
    glGetIntegerv(GL_DEPTH_BITS, &d);
    glGetIntegerv(GL_STENCIL_BITS, &s);
    printf("depth %d stencil %d: GL_DEPTH_BITS %d GL_STENCIL_BITS %d depth buffer %d\n", depth,
           stencil, d, s, OSMesaGetDepthBuffer(c, &w, &h, &bpv, &db) ? 1 : 0);
    glEnable(GL_DEPTH_TEST);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);   /* near, then far */
    glColor3ub(255, 0, 0);
    glVertex3f(-1, -1, -0.5f); glVertex3f(1, -1, -0.5f); glVertex3f(1, 1, -0.5f); glVertex3f(-1, 1, -0.5f);
    glColor3ub(0, 255, 0);
    glVertex3f(-1, -1, 0.5f); glVertex3f(1, -1, 0.5f); glVertex3f(1, 1, 0.5f); glVertex3f(-1, 1, 0.5f);
    glEnd();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("  depth test enabled %d, pixel %d %d %d\n", glIsEnabled(GL_DEPTH_TEST), p[0], p[1], p[2]);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    gt_err("  read depth");
    /* a decal: the same plane drawn again one unit in front (LESS: drawn
     * only if one unit moves it) */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3ub(0, 0, 255);
    glRectf(-1, -1, 1, 1);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, -1.0f);
    glColor3ub(255, 255, 0);
    glRectf(-1, -1, 1, 1);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("  decal: %d %d %d\n", p[0], p[1], p[2]);
    gt_err("  end");
    OSMesaDestroyContext(c);
}

int main(int argc, char **argv)
{
    static const int req[] = { 0, 1, 8, 15, 16, 17, 23, 24, 25, 31, 32, 33 };
    unsigned i;
    gt_init(argc, argv);
    for (i = 0; i < sizeof req / sizeof req[0]; i++) {
        one(req[i], 0);
        one(req[i], 8);
    }
    return 0;
}
