/* gl_sanitize: the GL layer exercised without Mesa or image files, so it
 * also runs in the ASan+UBSan build (.ci/run): linked straight to
 * fastphong's libOSMesa.so.8.  A representative walk through the layer
 * (formats, immediate mode and arrays, lists, lighting, fog, clip planes,
 * polygon modes, blending, the attribute stacks, queries, bad input and a
 * stack overflow; immediate-mode batches with repeats, a material change
 * and w != 1 inside a pair; evaluators; edge flags and clipped polygons in
 * line and point mode; wide lines and a large point over the edges; 16-bit and float images;
 * stencil through wide lines, points and a resize; selection and feedback
 * into buffers too small; bitmaps and pixel
 * rectangles over the edges, with huge zooms and moves, packed and
 * byte-swapped types, in lists; copies from outside the buffer; the
 * accumulation buffer across a resize; both stipples) with its pixels checked against
 * hand-worked values. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 32
#define H 32

static int failures;

#define CHECK(cond, ...)                                                      \
    do {                                                                      \
        if (!(cond)) { printf("FAIL %s:%d: ", __FILE__, __LINE__);            \
                       printf(__VA_ARGS__); printf("\n"); failures++; }       \
    } while (0)

static const unsigned char *px(const unsigned char *buf, int x, int y)
{
    return buf + 4 * ((size_t)y * W + x);
}

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

int main(void)
{
    static const GLfloat tri[9] = { -1, -1, 0, 1, -1, 0, 0, 1, 0 };
    static const GLfloat fogc[4] = { 0, 0, 1, 1 };
    static const GLdouble plane[4] = { 1, 0, 0, 0 };   /* keep x >= 0 */
    unsigned char *buf = (unsigned char *)calloc(W * H, 4), rgb[W * H * 3];
    const unsigned char *p;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL), c2;
    GLint iv[4];
    GLuint list;
    int i;
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL: no context\n");
        return 1;
    }
    /* a red quad over the whole view: every pixel red */
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 0, 0);
    quad(-1, -1, 1, 1, 0);
    glFinish();
    p = px(buf, 16, 16);
    CHECK(p[0] == 255 && p[1] == 0 && p[2] == 0 && p[3] == 255, "red quad %d %d %d %d", p[0], p[1], p[2], p[3]);

    /* clip plane x >= 0 (eye space): green only on the right half */
    glClear(GL_COLOR_BUFFER_BIT);
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glColor3f(0, 1, 0);
    quad(-1, -1, 1, 1, 0);
    glDisable(GL_CLIP_PLANE0);
    glFinish();
    CHECK(px(buf, 4, 16)[1] == 0 && px(buf, 28, 16)[1] == 255, "clip plane %d %d",
          px(buf, 4, 16)[1], px(buf, 28, 16)[1]);

    /* linear fog, start 0, end 2, eye z = -1 under an identity
     * modelview: f = 1/2, colour = (0.5 white + 0.5 blue) */
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 2);
    glFogfv(GL_FOG_COLOR, fogc);
    glColor3f(1, 1, 1);
    quad(-1, -1, 1, 1, -1);
    glDisable(GL_FOG);
    glFinish();
    p = px(buf, 16, 16);
    CHECK(p[0] >= 127 && p[0] <= 128 && p[2] == 255, "fog %d %d %d", p[0], p[1], p[2]);

    /* blending 50% black over it: halves red */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0, 0, 0, 0.5f);
    quad(-1, -1, 1, 1, 0);
    glDisable(GL_BLEND);
    glFinish();
    CHECK(px(buf, 16, 16)[0] >= 63 && px(buf, 16, 16)[0] <= 64, "blend %d", px(buf, 16, 16)[0]);

    /* polygon mode LINE: the quad's outline only, centre untouched */
    glClear(GL_COLOR_BUFFER_BIT);
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 1);
    quad(-0.45f, -0.45f, 0.45f, 0.45f, 0);   /* edges at 8.8 and 23.2 */
    glPopAttrib();
    glGetIntegerv(GL_POLYGON_MODE, iv);
    glFinish();
    CHECK(iv[0] == GL_FILL && iv[1] == GL_FILL, "polygon mode after pop %x %x", iv[0], iv[1]);
    CHECK(px(buf, 16, 16)[0] == 0 && px(buf, 16, 8)[0] == 255, "outline %d %d",
          px(buf, 16, 16)[0], px(buf, 16, 8)[0]);

    /* lists, arrays, lighting */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, tri);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(list);
    glDisable(GL_LIGHTING);
    glDeleteLists(list, 1);
    glDisableClientState(GL_VERTEX_ARRAY);
    glFinish();
    /* default light and material: 0.2*0.2 + 0.8 = 0.84 -> 214 */
    p = px(buf, 16, 8);
    CHECK(p[0] == 214 && p[1] == 214 && p[2] == 214, "lit triangle %d %d %d", p[0], p[1], p[2]);

    /* immediate-mode batching: 40 pairs of a 32 x 32 grid of cells (each
     * vertex given 6 times; the hash table grows), then a lit pair with a
     * material change and a w = 2 vertex inside it */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    {
        int k, a, b;
        for (k = 0; k < 40; k++) {
            glBegin(GL_TRIANGLES);
            glColor3f(1, 1, k == 39 ? 0.0f : 1.0f);
            for (b = 0; b < 32; b++)
                for (a = 0; a < 32; a++) {
                    float x0 = -1 + a / 16.0f, y0 = -1 + b / 16.0f, x1 = x0 + 1 / 16.0f, y1 = y0 + 1 / 16.0f;
                    glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1);
                    glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
                }
            glVertex2f(0, 0);   /* incomplete: dropped */
            glEnd();
        }
    }
    glReadPixels(16, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, iv);
    p = (const unsigned char *)iv;
    CHECK(p[0] == 255 && p[1] == 255 && p[2] == 0, "batched grid %d %d %d", p[0], p[1], p[2]);
    {
        static const GLfloat green[4] = { 0, 1, 0, 1 };
        GLint dw, dh, bpv;
        void *depth;
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_DEPTH_TEST);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        glNormal3f(0, 0, 1);
        glVertex3f(-1, -1, 0.5f); glVertex3f(0, -1, 0.5f); glVertex3f(-1, 1, 0.5f);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, green);
        glVertex4f(0, -2, 1, 2); glVertex3f(1, -1, 0.5f); glVertex3f(1, 1, 0.5f);
        glEnd();
        CHECK(OSMesaGetDepthBuffer(ctx, &dw, &dh, &bpv, &depth) && depth &&
              ((const GLuint *)depth)[16 * W + 28] != 0xffffffffu, "depth right after glEnd");
        glDisable(GL_LIGHTING);
        glDisable(GL_DEPTH_TEST);
        glFinish();
        /* default material: 0.2*0.2 + 0.8 = 0.84; green ambient and diffuse:
         * 0.2*1 + 1 on green (clamped), 0 on red and blue */
        p = px(buf, 4, 16);
        CHECK(p[0] == 214 && p[1] == 214, "lit before the material change %d %d", p[0], p[1]);
        p = px(buf, 28, 16);
        CHECK(p[0] == 0 && p[1] == 255 && p[2] == 0, "lit after the material change %d %d %d",
              p[0], p[1], p[2]);
    }

    /* evaluators: a bilinear patch over the view, evaluated on a grid */
    {
        static const GLfloat corners[12] = { -1, -1, 0, 1, -1, 0, -1, 1, 0, 1, 1, 0 };
        glClear(GL_COLOR_BUFFER_BIT);
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, corners);
        glEnable(GL_MAP2_VERTEX_3);
        glMapGrid2f(5, 0, 1, 7, 0, 1);
        glColor3f(0, 0, 1);
        glEvalMesh2(GL_FILL, 0, 5, 0, 7);
        glDisable(GL_MAP2_VERTEX_3);
        glFinish();
        CHECK(glGetError() == GL_NO_ERROR, "evaluators");
        CHECK(px(buf, 1, 1)[2] == 255 && px(buf, 30, 30)[2] == 255 && px(buf, 16, 16)[2] == 255,
              "evaluated patch %d %d %d", px(buf, 1, 1)[2], px(buf, 30, 30)[2], px(buf, 16, 16)[2]);
    }

    /* bad input: GL errors, no crash */
    glBegin(GL_TRIANGLES);
    glEnable(GL_LIGHTING);
    glEnd();
    CHECK(glGetError() == GL_INVALID_OPERATION, "enable inside begin");
    glFogf(GL_FOG_DENSITY, -1);
    CHECK(glGetError() == GL_INVALID_VALUE, "negative density");
    glClipPlane(GL_CLIP_PLANE0 + 8, plane);
    CHECK(glGetError() == GL_INVALID_ENUM, "bad plane");
    glPolygonMode(GL_FRONT, GL_TRIANGLES);
    CHECK(glGetError() == GL_INVALID_ENUM, "bad polygon mode");
    for (i = 0; i < 17; i++) glPushAttrib(GL_ALL_ATTRIB_BITS);
    CHECK(glGetError() == GL_STACK_OVERFLOW, "attrib overflow");
    for (i = 0; i < 17; i++) glPopAttrib();
    CHECK(glGetError() == GL_STACK_UNDERFLOW, "attrib underflow");
    glBegin(GL_TRIANGLES);
    glVertex3f(1e30f, 0, 0); glVertex3f(0, 1e30f, 0); glVertex3f(0, 0, 0);
    glEnd();
    glGetError();

    /* edge flags in line mode: a quad on pixel centres 8.5 .. 23.5 with
     * its bottom edge (from vertex 0) hidden, immediate and from arrays;
     * a user plane at window x 16.5 draws the edge it cuts along */
    {
        static const GLfloat q[8] = { -0.46875f, -0.46875f, 0.46875f, -0.46875f,
                                      0.46875f, 0.46875f, -0.46875f, 0.46875f };
        static const GLboolean ef[4] = { GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE };
        static const GLdouble cut[4] = { -1, 0, 0, 0.03125 };   /* keep x <= 1/32 */
        GLfloat fv[4];
        int pass;
        glMatrixMode(GL_PROJECTION); glLoadIdentity();
        glMatrixMode(GL_MODELVIEW); glLoadIdentity();
        glDisable(GL_FOG); glDisable(GL_LIGHTING); glDisable(GL_DEPTH_TEST);
        glDisable(GL_BLEND); glDisable(GL_CULL_FACE); glDisable(GL_CLIP_PLANE0);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glColor3f(1, 1, 1);
        for (pass = 0; pass < 3; pass++) {
            glClearColor(0, 0, 0, 1);
            glClear(GL_COLOR_BUFFER_BIT);
            if (pass == 2) { glClipPlane(GL_CLIP_PLANE0, cut); glEnable(GL_CLIP_PLANE0); }
            if (pass == 1) {
                glVertexPointer(2, GL_FLOAT, 0, q);
                glEdgeFlagPointer(0, ef);
                glEnableClientState(GL_VERTEX_ARRAY);
                glEnableClientState(GL_EDGE_FLAG_ARRAY);
                glDrawArrays(GL_QUADS, 0, 4);
                glDisableClientState(GL_EDGE_FLAG_ARRAY);
                glDisableClientState(GL_VERTEX_ARRAY);
            } else {
                glBegin(GL_QUADS);
                for (i = 0; i < 4; i++) { glEdgeFlag(ef[i]); glVertex2fv(q + 2 * i); }
                glEnd();
            }
            glDisable(GL_CLIP_PLANE0);
            glFinish();
            CHECK(!px(buf, 12, 8)[0] && px(buf, 12, 23)[0] && px(buf, 8, 16)[0],
                  "edge flags, pass %d: %d %d %d", pass, px(buf, 12, 8)[0], px(buf, 12, 23)[0],
                  px(buf, 8, 16)[0]);
            if (pass < 2) CHECK(px(buf, 23, 16)[0] && !px(buf, 16, 16)[0], "pass %d: right edge", pass);
            else CHECK(px(buf, 16, 16)[0] && !px(buf, 20, 23)[0] && !px(buf, 23, 16)[0],
                       "user plane edge %d %d %d", px(buf, 16, 16)[0], px(buf, 20, 23)[0],
                       px(buf, 23, 16)[0]);
        }
        glEdgeFlag(GL_TRUE);
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);   /* points of a clipped polygon */
        glClipPlane(GL_CLIP_PLANE0, cut);
        glEnable(GL_CLIP_PLANE0);
        glBegin(GL_POLYGON);
        for (i = 0; i < 4; i++) glVertex2fv(q + 2 * i);
        glEnd();
        glDisable(GL_CLIP_PLANE0);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        CHECK(glGetError() == GL_NO_ERROR, "edge flags: no error");
        glReadPixels(12, 23, 1, 1, GL_RGBA, GL_FLOAT, fv);
        CHECK(fv[0] == 1.0f && fv[3] == 1.0f, "float read %g %g", fv[0], fv[3]);
    }

    /* wide lines across the image's edges: every pixel written inside */
    glClear(GL_COLOR_BUFFER_BIT);
    glLineWidth(255);
    glBegin(GL_LINES);
    glVertex2f(-1.5f, -0.9f); glVertex2f(1.5f, 0.9f);
    glVertex2f(0.99f, -1.2f); glVertex2f(0.98f, 1.3f);
    glEnd();
    glLineWidth(1000);   /* clamped to 255 */
    glBegin(GL_LINE_STRIP);
    glVertex2f(-1, 1); glVertex2f(1, -1); glVertex2f(0, 0.5f);
    glEnd();
    glLineWidth(1);
    glPointSize(200.6f);   /* 201 pixels a side, centred near a corner */
    glBegin(GL_POINTS);
    glVertex2f(0.95f, 0.97f);
    glEnd();
    glPointSize(1);
    glFinish();
    CHECK(glGetError() == GL_NO_ERROR && px(buf, 0, 0)[0] == 255 && px(buf, W - 1, H - 1)[0] == 255,
          "wide lines cover the image");

    /* 16-bit and float RGBA images */
    {
        unsigned short *b16 = (unsigned short *)calloc(W * H, 8);
        float *bf = (float *)calloc(W * H, 16);
        OSMesaContext c3 = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
        CHECK(c3 && OSMesaMakeCurrent(c3, b16, GL_UNSIGNED_SHORT, W, H), "16-bit image");
        glGetIntegerv(GL_RED_BITS, iv);
        CHECK(iv[0] == 16, "16-bit red bits %d", iv[0]);
        glClearColor(1, 0.2f, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        CHECK(b16[0] == 65535 && b16[1] == 13107 && b16[2] == 0 && b16[4 * W * H - 1] == 65535,
              "16-bit clear %d %d %d", b16[0], b16[1], b16[2]);
        CHECK(OSMesaMakeCurrent(c3, bf, GL_FLOAT, W, H), "float image");
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        CHECK(bf[0] == 1.0f && bf[1] > 0.1999f && bf[1] < 0.2001f && bf[4 * W * H - 1] == 1.0f,
              "float clear %g %g", bf[0], bf[1]);
        OSMesaDestroyContext(c3);
        free(b16);
        free(bf);
        CHECK(OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "back to RGBA");
    }

    /* stencil: a context with 8 bits, a 255-wide line and a large point
     * over the edges through the test, a resize, reads off the edges */
    {
        unsigned char *sb = (unsigned char *)calloc(4 * W * H, 4), st[4 * W * H];
        OSMesaContext c4 = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
        int k, bad = 0;
        CHECK(c4 && OSMesaMakeCurrent(c4, sb, GL_UNSIGNED_BYTE, W, H), "stencil context");
        glGetIntegerv(GL_STENCIL_BITS, iv);
        CHECK(iv[0] == 8, "stencil bits %d", iv[0]);
        glClearStencil(0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 1 << 30, ~0u);
        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
        glRectf(-1, -1, 1, 1);
        glRectf(-1, -1, 1, 1);
        glStencilFunc(GL_EQUAL, 2, 0xff);
        glLineWidth(255);
        glBegin(GL_LINES); glVertex2f(-3, 0); glVertex2f(3, 0.1f); glEnd();
        glLineWidth(1);
        glPointSize(201);
        glStencilFunc(GL_EQUAL, 3, 0xff);
        glBegin(GL_POINTS); glVertex2f(0.99f, 0.99f); glEnd();
        glPointSize(1);
        memset(st, 0x77, sizeof st);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(-5, -5, W + 10, H + 10, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
        for (k = 0; k < (W + 10) * (H + 10); k++) {
            int x = k % (W + 10) - 5, y = k / (W + 10) - 5;
            int in = x >= 0 && y >= 0 && x < W && y < H;
            if (in ? st[k] != 4 : st[k] != 0x77) bad++;
        }
        CHECK(glGetError() == GL_NO_ERROR && bad == 0, "stencil 4 everywhere: %d bad", bad);
        CHECK(OSMesaMakeCurrent(c4, sb, GL_UNSIGNED_BYTE, 2 * W, 2 * H), "stencil resize");
        glStencilFunc(GL_EQUAL, 0, 0xff);   /* the resized buffer starts at 0 */
        glRectf(-1, -1, 1, 1);
        /* the viewport stays W x H (GL: set at the first binding only) */
        glReadPixels(W - 1, H - 1, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
        CHECK(glGetError() == GL_NO_ERROR && st[0] == 1 && st[1] == 0 && st[2] == 0 && st[3] == 0,
              "resized stencil %d %d %d %d", st[0], st[1], st[2], st[3]);
        glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_FLOAT, st);
        CHECK(glGetError() == GL_INVALID_ENUM, "stencil as float: not supported");
        OSMesaDestroyContext(c4);
        free(sb);
        CHECK(OSMesaCreateContextExt(OSMESA_RGBA, 24, 9, 0, NULL) == NULL, "9 stencil bits refused");
        CHECK(OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "back to RGBA");
    }

    /* raster position, bitmaps and pixel rectangles over the edges, with
     * huge zooms and moves, packed and byte-swapped types, in a list */
    {
        static unsigned char ones[64 * 8], img[4][4][4];
        static const float one[1] = { 0.25f };
        unsigned int pk = 0x11223344u;   /* GL_UNSIGNED_INT_8_8_8_8: R 0x11 */
        unsigned short us[3] = { 0x1234, 0xff00, 0x00ff };   /* swapped: 0x3412 ... */
        float fl = 0.5f;
        unsigned char *b = (unsigned char *)&fl, sf[4];
        GLuint l;
        int k, lit = 0;
        GLfloat rp[4];
        memset(ones, 0xff, sizeof ones);
        for (k = 0; k < 64; k++) img[k / 16][(k / 4) % 4][k % 4] = (unsigned char)(k * 4);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, W, 0, H, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glViewport(0, 0, W, H);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_STENCIL_TEST);
        glDisable(GL_BLEND);
        glDisable(GL_ALPHA_TEST);
        glDisable(GL_FOG);
        glDisable(GL_LIGHTING);
        glDisable(GL_SCISSOR_TEST);
        glColorMask(1, 1, 1, 1);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor3f(1, 0, 0);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glRasterPos2i(1, 1);
        glBitmap(64, 64, 20, 20, 0, 0, ones);   /* from (-19, -19): all of the buffer */
        glFinish();
        for (k = 0; k < W * H; k++) lit += buf[4 * k] == 255;
        CHECK(glGetError() == GL_NO_ERROR && lit == W * H, "big bitmap: %d lit", lit);
        glBitmap(64, 8, 40, 0, 1e30f, -1e30f, ones);
        glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
        CHECK(rp[0] > 1e29f && rp[1] < -1e29f, "moved far: %g %g", rp[0], rp[1]);
        glBitmap(64, 8, 0, 0, 1e38f, 1e38f, ones);
        glBitmap(64, 8, 0, 0, 1e38f, 1e38f, ones);   /* now infinite */
        glBitmap(64, 8, 0, 0, 0, 0, ones);
        glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
        CHECK(glGetError() == GL_NO_ERROR, "bitmaps far away");
        /* 64 x 8 from (-19, -3): rows 0..4 */
        glClear(GL_COLOR_BUFFER_BIT);
        glRasterPos2i(1, 1);
        glBitmap(64, 8, 20, 4, 0, 0, ones);
        glFinish();
        for (k = 0, lit = 0; k < W * H; k++) lit += buf[4 * k] == 255;
        CHECK(lit == W * 5, "bitmap over the left and bottom edges: %d lit", lit);
        /* zooms: huge, negative huge, NaN, infinite */
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glRasterPos2i(0, 0);
        glPixelZoom(1000, 1000);
        glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glFinish();
        CHECK(buf[4 * (W * H - 1)] == 0 && buf[4 * (W * H - 1) + 3] == 12 && buf[3] == 12,
              "zoom 1000: pixel 0 everywhere (%d %d)", buf[4 * (W * H - 1) + 3], buf[3]);
        glPixelZoom(-1e30f, 1e30f);
        glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelZoom(1.0f / 0.0f, 1);
        glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelZoom(0.0f / 0.0f, 1);
        glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelZoom(1, 1);
        CHECK(glGetError() == GL_NO_ERROR, "zooms");
        /* packed and swapped types */
        glRasterPos2i(2, 3);
        glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &pk);
        glRasterPos2i(3, 3);
        glDrawPixels(1, 1, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, &pk);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
        glRasterPos2i(4, 3);
        glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_SHORT, us);
        sf[0] = b[3]; sf[1] = b[2]; sf[2] = b[1]; sf[3] = b[0];
        glRasterPos2i(5, 3);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glDrawPixels(1, 1, GL_LUMINANCE, GL_FLOAT, sf);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
        glFinish();
        CHECK(glGetError() == GL_NO_ERROR, "packed and swapped types");
        CHECK(px(buf, 2, 3)[0] == 0x11 && px(buf, 2, 3)[1] == 0x22 && px(buf, 2, 3)[2] == 0x33 &&
              px(buf, 2, 3)[3] == 0x44, "8_8_8_8: %x %x", px(buf, 2, 3)[0], px(buf, 2, 3)[3]);
        /* BGRA, _REV: B from the low byte (0x44), G 0x33, R 0x22, A 0x11 */
        CHECK(px(buf, 3, 3)[0] == 0x22 && px(buf, 3, 3)[2] == 0x44 && px(buf, 3, 3)[3] == 0x11,
              "BGRA 8_8_8_8_REV: %x %x %x", px(buf, 3, 3)[0], px(buf, 3, 3)[2], px(buf, 3, 3)[3]);
        /* 0x3412 / 65535 * 255 = 52.2, 0x00ff -> 1, 0xff00 -> 254 */
        CHECK(px(buf, 4, 3)[0] == 52 && px(buf, 4, 3)[1] == 1 && px(buf, 4, 3)[2] == 254,
              "swapped shorts %d %d %d", px(buf, 4, 3)[0], px(buf, 4, 3)[1], px(buf, 4, 3)[2]);
        CHECK(px(buf, 5, 3)[0] == 128 && px(buf, 5, 3)[1] == 128, "swapped float %d", px(buf, 5, 3)[0]);
        /* depth as GL_UNSIGNED_INT; a list holding both, called twice */
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glRasterPos2i(W - 1, H - 1);
        glPixelZoom(5, 5);
        glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, one);
        glPixelZoom(1, 1);
        glDisable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glRasterPos2i(-5, 0);   /* invalid: the list's bitmap draws nothing */
        glBitmap(64, 8, 0, 0, 1, 1, ones);
        glRasterPos2i(6, 6);
        glBitmap(64, 8, 0, 0, 1, 1, ones);
        glBitmap(0, 0, 0, 0, 1, 1, NULL);
        glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glEndList();
        glCallList(l);
        glCallList(l);
        glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
        CHECK(glGetError() == GL_NO_ERROR && rp[0] == 8 && rp[1] == 8, "list: %g %g", rp[0], rp[1]);
        glDeleteLists(l, 1);
        /* glCopyPixels from outside the buffer, overlapping, zoomed */
        glRasterPos2i(3, 3);
        glCopyPixels(-10, -20, W + 30, H + 40, GL_COLOR);
        glPixelZoom(-7, 3);
        glCopyPixels(-10, -20, W + 30, H + 40, GL_DEPTH);
        glPixelZoom(1, 1);
        glRasterPos2i(0, 0);
        glCopyPixels(2147483647 - 4, -2147483647, 8, 8, GL_COLOR);
        CHECK(glGetError() == GL_NO_ERROR, "glCopyPixels over the edges");
        /* a pixel transfer of huge and non-finite scales, drawn and read */
        {
            float rf[4 * 4];
            unsigned short rs[4 * 3];
            glPixelTransferf(GL_RED_SCALE, 1e38f);
            glPixelTransferf(GL_GREEN_BIAS, -1e38f);
            glPixelTransferf(GL_BLUE_SCALE, 0.0f / 0.0f);
            glPixelTransferf(GL_DEPTH_SCALE, 1.0f / 0.0f);
            glPixelTransferi(GL_MAP_COLOR, 1);
            glRasterPos2i(1, 1);
            glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
            glPixelTransferi(GL_MAP_COLOR, 0);
            glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
            glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, one);
            glReadPixels(0, 0, 4, 1, GL_RGBA, GL_FLOAT, rf);
            glReadPixels(0, 0, 4, 1, GL_RGB, GL_UNSIGNED_SHORT, rs);
            glReadPixels(0, 0, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, rf);
            glReadPixels(0, 0, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, rs);
            glPixelTransferf(GL_RED_SCALE, 1);
            glPixelTransferf(GL_GREEN_BIAS, 0);
            glPixelTransferf(GL_BLUE_SCALE, 1);
            glPixelTransferf(GL_DEPTH_SCALE, 1);
            CHECK(glGetError() == GL_NO_ERROR, "pixel transfer of huge scales");
        }
        /* glReadPixels under a pack state (row length, skips, alignment 8,
         * swapped bytes) into a heap block of exactly the bytes GL 1.1's
         * formula reaches: ASan sees a byte past it; the last one written */
        {
            const int rw = 5, rh = 3, rl = 11, sr = 2, sp = 3;
            const size_t bpp = 2 * 4, row = 88;   /* LUMINANCE_ALPHA floats; 11*8 is 8-aligned */
            const size_t need = (size_t)(sr + rh - 1) * row + (size_t)(sp + rw) * bpp;
            unsigned char *pk = (unsigned char *)malloc(need);
            memset(pk, 0xcd, need);
            glPixelStorei(GL_PACK_ALIGNMENT, 8);
            glPixelStorei(GL_PACK_ROW_LENGTH, rl);
            glPixelStorei(GL_PACK_SKIP_ROWS, sr);
            glPixelStorei(GL_PACK_SKIP_PIXELS, sp);
            glPixelStorei(GL_PACK_SWAP_BYTES, 1);
            glReadPixels(W - rw, H - rh, rw, rh, GL_LUMINANCE_ALPHA, GL_FLOAT, pk);
            CHECK(glGetError() == GL_NO_ERROR && pk[need - 1] != 0xcd &&
                  pk[(size_t)sr * row + (size_t)sp * bpp - 1] == 0xcd &&
                  pk[(size_t)sr * row + (size_t)sp * bpp] != 0xcd,
                  "packed read: the last byte written, the skipped ones not");
            glReadPixels(W - rw, H - rh, rw, rh, GL_DEPTH_COMPONENT, GL_FLOAT, pk);
            glPixelStorei(GL_PACK_ALIGNMENT, 4);
            glPixelStorei(GL_PACK_ROW_LENGTH, 0);
            glPixelStorei(GL_PACK_SKIP_ROWS, 0);
            glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
            glPixelStorei(GL_PACK_SWAP_BYTES, 0);
            free(pk);
        }
        /* pixel maps: the largest, compiled into a list, read back */
        {
            static GLfloat big[256];
            GLfloat back[256];
            GLint n = 0;
            GLuint pl = glGenLists(1);
            for (k = 0; k < 256; k++) big[k] = (float)k / 255.0f;
            big[3] = 0.0f / 0.0f;
            glNewList(pl, GL_COMPILE);
            glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, big);
            glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 100000, big);   /* error at execution */
            glEndList();
            glGetIntegerv(GL_PIXEL_MAP_B_TO_B_SIZE, &n);
            CHECK(n == 1 && glGetError() == GL_NO_ERROR, "pixel map compiled only: %d", n);
            glCallList(pl);
            glGetIntegerv(GL_PIXEL_MAP_B_TO_B_SIZE, &n);
            CHECK(glGetError() == GL_INVALID_VALUE && n == 256, "pixel map from a list: %d", n);
            glGetPixelMapfv(GL_PIXEL_MAP_B_TO_B, back);
            CHECK(back[255] == 1.0f && back[3] == 0.0f, "pixel map back %g %g", back[255], back[3]);
            glGetPixelMapfv(GL_PIXEL_MAP_B_TO_B, NULL);
            glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, NULL);
            glPixelTransferi(GL_MAP_COLOR, 1);
            glRasterPos2i(0, 0);
            glDrawPixels(4, 4, GL_RGBA, GL_FLOAT, big);
            glPixelTransferi(GL_MAP_COLOR, 0);
            glDeleteLists(pl, 1);
            CHECK(glGetError() == GL_NO_ERROR, "pixel maps");
        }
        glCopyPixels(0, 0, 4, 4, GL_STENCIL);
        CHECK(glGetError() == GL_INVALID_OPERATION, "glCopyPixels(GL_STENCIL): not implemented");
        glDrawPixels(4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, img);
        CHECK(glGetError() == GL_INVALID_OPERATION, "GL_COLOR_INDEX: not implemented");
        glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        glBitmap(4, 4, 0, 0, 0, 0, NULL);
        CHECK(glGetError() == GL_NO_ERROR, "NULL pixels");
    }

    /* a second context in RGB, made current and destroyed */
    c2 = OSMesaCreateContextExt(OSMESA_RGB, 16, 0, 0, NULL);
    CHECK(c2 && OSMesaMakeCurrent(c2, rgb, GL_UNSIGNED_BYTE, W, H), "RGB context");
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(rgb[0] == 0 && rgb[1] == 255 && rgb[2] == 0, "RGB clear %d %d %d", rgb[0], rgb[1], rgb[2]);
    OSMesaDestroyContext(c2);

    /* the accumulation buffer across a rebinding to another size and a
     * scissor box over the edges; the stipples over the edges */
    {
        static unsigned char small[8 * 8 * 4], large[40 * 24 * 4];
        GLubyte mask[128];
        OSMesaContext c3 = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 16, NULL);
        CHECK(c3 && OSMesaMakeCurrent(c3, small, GL_UNSIGNED_BYTE, 8, 8), "accum context");
        glClearColor(1, 0.5f, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glAccum(GL_LOAD, 1.0f);
        glAccum(GL_MULT, 1e30f);
        glAccum(GL_ADD, -1e30f);
        CHECK(OSMesaMakeCurrent(c3, large, GL_UNSIGNED_BYTE, 40, 24), "accum rebound");
        glViewport(0, 0, 40, 24);
        glEnable(GL_SCISSOR_TEST);
        glScissor(-10, 20, 100, 100);
        glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
        glClear(GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
        glAccum(GL_ACCUM, 0.5f);
        glAccum(GL_RETURN, 1.0f);
        glDisable(GL_SCISSOR_TEST);
        glFinish();
        /* blue: 0.5 cleared (16383), 0 accumulated: 16383 / 32767 * 255 = 127.496 */
        CHECK(large[4 * (23 * 40 + 39) + 2] == 127 && large[4 * (23 * 40 + 39)] == 255 &&
              large[0] == 0, "accum return %d %d %d", large[4 * (23 * 40 + 39) + 2],
              large[4 * (23 * 40 + 39)], large[0]);
        memset(mask, 0x5a, sizeof mask);
        glPolygonStipple(mask);
        glEnable(GL_POLYGON_STIPPLE);
        glEnable(GL_LINE_STIPPLE);
        glLineStipple(3, 0xf0f0);
        quad(-2, -2, 2, 2, 0);
        glLineWidth(9);
        glBegin(GL_LINE_LOOP);
        glVertex2f(-1.5f, -1.2f); glVertex2f(1.3f, -0.9f); glVertex2f(0.2f, 1.7f);
        glEnd();
        glGetPolygonStipple(mask);
        CHECK(glGetError() == GL_NO_ERROR, "accum and stipples");
        OSMesaDestroyContext(c3);
    }
    {
        /* selection and feedback into buffers far too small (guarded on
         * both sides: nothing may be written past them), with every kind
         * of primitive, clipped ones, the raster-position tokens, polygon
         * modes, a list of name-stack commands and a stack overflow */
        GLuint selg[2 + 5 + 2];
        GLfloat fbg[2 + 7 + 2];
        GLint n;
        int k;
        GLuint list;
        static const GLubyte bits[2] = { 0xff, 0xff };
        CHECK(OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "back to RGBA");
        list = glGenLists(1);
        glMatrixMode(GL_PROJECTION); glLoadIdentity();
        glMatrixMode(GL_MODELVIEW); glLoadIdentity();
        glNewList(list, GL_COMPILE);
        glPushName(7); glLoadName(8); glPopName();
        glEndList();
        for (k = 0; k < 9; k++) selg[k] = 0xdeadbeefu;
        glSelectBuffer(5, selg + 2);
        glRenderMode(GL_SELECT);
        glInitNames();
        for (k = 0; k < 80; k++) {
            glPushName((GLuint)k);
            quad(-0.5f + 0.01f * k, -0.5f, 0.5f, 0.5f, 0.1f);
        }
        glCallList(list);
        glBegin(GL_LINES); glVertex2f(-3, 0); glVertex2f(3, 0.2f); glEnd();
        glBegin(GL_POINTS); glVertex2f(0, 0); glEnd();
        glRasterPos2f(0.1f, 0.1f);
        n = glRenderMode(GL_RENDER);
        CHECK(n == -1 && selg[0] == 0xdeadbeefu && selg[1] == 0xdeadbeefu &&
              selg[7] == 0xdeadbeefu && selg[8] == 0xdeadbeefu && selg[2] == 1,
              "selection overflow: %d, guards %x %x %x %x", n, selg[0], selg[1], selg[7], selg[8]);
        for (k = 0; k < 11; k++) fbg[k] = -7.0f;
        glGetError();
        glFeedbackBuffer(7, GL_4D_COLOR_TEXTURE, fbg + 2);
        glRenderMode(GL_FEEDBACK);
        quad(-3, -3, 3, 3, 0.5f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        quad(-0.5f, -0.5f, 0.5f, 0.5f, 0);
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        quad(-0.5f, -0.5f, 0.5f, 0.5f, 0);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glRasterPos2f(0, 0);
        glBitmap(2, 1, 0, 0, 1, 0, bits);
        glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bits);
        glCopyPixels(0, 0, 2, 2, GL_COLOR);
        glPassThrough(3);
        glAccum(GL_LOAD, 1);   /* no accumulation buffer: an error, nothing else */
        n = glRenderMode(GL_RENDER);
        CHECK(n == -1 && fbg[0] == -7.0f && fbg[1] == -7.0f && fbg[9] == -7.0f && fbg[10] == -7.0f &&
              fbg[2] == (GLfloat)GL_POLYGON_TOKEN,
              "feedback overflow: %d, guards %g %g %g %g", n, fbg[0], fbg[1], fbg[9], fbg[10]);
        glGetError();
        glDeleteLists(list, 1);
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    printf("%s\n", failures ? "FAILED" : "ok");
    return failures != 0;
}
