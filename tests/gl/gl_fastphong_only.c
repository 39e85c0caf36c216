/* gl_fastphong_only: what only fastphong's libOSMesa is checked for
 * (Mesa differs or crashes): calls without a current context, refused
 * context requests, sizes, OSMesaGetProcAddress of unknown names,
 * unimplemented entry points, the strings, GL_WIN_phong_shading, formats
 * RGB and BGR against RGBA byte for byte, a context rebound to an image of
 * another size, strips and fans in line mode with the edge flag off (GL
 * ignores it there; llvmpipe hides the edges), glClearIndex in a display
 * list and glIndexPointer with a negative stride (Mesa 22.3 differs:
 * gl_index), NULL polygon stipple masks.  Exits 1 at the first
 * failed check. */
#include "gltest.h"

#define W 40
#define H 30

static int failures;
#define CHECK(cond) do { if (!(cond)) { printf("FAIL line %d: %s\n", __LINE__, #cond); failures++; } } while (0)

static void draw(void)
{
    glClearColor(0.2f, 0.3f, 0.4f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 0); glVertex2f(0.9f, -0.7f);
    glColor3f(0, 0, 1); glVertex2f(-0.2f, 0.9f);
    glEnd();
    glColor3f(1, 1, 0);
    glRectf(-1, 0.7f, -0.7f, 1);
    glFinish();
}

/* a strip, a fan and a quad strip as lines, with the edge flag given */
static void strips(GLboolean flag)
{
    int i;
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEdgeFlag(flag);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 6; i++) glVertex2f(-0.9f + 0.2f * (i >> 1), (i & 1) ? -0.1f : -0.9f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(0.5f, -0.5f);
    for (i = 0; i < 5; i++) glVertex2f(0.5f + 0.4f * (i & 1 ? 1 : 0.7f) * (i - 2) / 2, -0.1f - 0.05f * i);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 4; i++) { glVertex2f(-0.8f + 0.4f * i, 0.2f); glVertex2f(-0.8f + 0.4f * i, 0.9f); }
    glEnd();
    glEdgeFlag(GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glFinish();
}

int main(int argc, char **argv)
{
    static const int core[] = { OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0 };
    static const int v2[] = { OSMESA_CONTEXT_MAJOR_VERSION, 2, 0 };
    static const int compat13[] = { OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 3,
                                    OSMESA_DEPTH_BITS, 32, 0 };
    unsigned char rgba[W * H * 4], rgb[(W + 3) * H * 3], bgr[W * H * 3];
    unsigned char *big = (unsigned char *)calloc(4 * W * H, 4), *ref = (unsigned char *)calloc(4 * W * H, 4);
    OSMesaContext c, d;
    GLint v;
    int i, x, y;
    const char *ext;
    gt_init(argc, argv);

    /* no current context: nothing happens, nothing crashes */
    CHECK(OSMesaGetCurrentContext() == NULL);
    glBegin(GL_TRIANGLES); glVertex3f(0, 0, 0); glEnd();
    glEnable(GL_LIGHTING); glClear(GL_COLOR_BUFFER_BIT); glFinish();
    glNewList(1, GL_COMPILE); glEndList(); glCallList(1);
    glBindTexture(GL_TEXTURE_2D, 1);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(glGetString(GL_RENDERER) == NULL);
    v = 7; glGetIntegerv(GL_VIEWPORT, &v); CHECK(v == 7);
    OSMesaPixelStore(OSMESA_Y_UP, 0);

    /* refused requests */
    CHECK(OSMesaCreateContextExt(OSMESA_RGBA, 24, 16, 0, NULL) == NULL);
    CHECK(OSMesaCreateContext(OSMESA_COLOR_INDEX, NULL) == NULL);
    CHECK(OSMesaCreateContextAttribs(core, NULL) == NULL);
    CHECK(OSMesaCreateContextAttribs(v2, NULL) == NULL);
    c = OSMesaCreateContextAttribs(compat13, NULL);
    CHECK(c != NULL);
    CHECK(!OSMesaMakeCurrent(c, rgba, GL_UNSIGNED_BYTE, 1 << 20, 1 << 20));
    CHECK(!OSMesaMakeCurrent(c, rgba, GL_UNSIGNED_BYTE, -3, 5));
    CHECK(!OSMesaMakeCurrent(c, rgba, GL_INT, W, H));
    CHECK(OSMesaGetCurrentContext() == NULL);
    d = OSMesaCreateContext(OSMESA_BGRA, NULL);   /* 16-bit/float: RGBA only */
    CHECK(!OSMesaMakeCurrent(d, rgba, GL_UNSIGNED_SHORT, W / 2, H / 2));
    CHECK(!OSMesaMakeCurrent(d, rgba, GL_FLOAT, W / 4, H / 4));
    OSMesaDestroyContext(d);
    CHECK(OSMesaMakeCurrent(c, rgba, GL_UNSIGNED_BYTE, W, H));
    gt_geti("depth bits", GL_DEPTH_BITS, 1);

    /* names and strings */
    CHECK(OSMesaGetProcAddress("glNoSuchFunction") == NULL);
    CHECK(OSMesaGetProcAddress("OSMesaNoSuchFunction") == NULL);
    CHECK(OSMesaGetProcAddress("glBegin") == (OSMESAproc)glBegin);
    CHECK(OSMesaGetProcAddress("glBindTexture") != NULL);
    ext = (const char *)glGetString(GL_EXTENSIONS);
    CHECK(ext && strstr(ext, "GL_WIN_phong_shading"));
    CHECK(gt_is_fastphong());

    /* an unimplemented entry point: GL_INVALID_OPERATION each time, one
     * line on stderr (difftest counts it) */
    glBindTexture(GL_TEXTURE_2D, 1);
    CHECK(glGetError() == GL_INVALID_OPERATION);
    glBindTexture(GL_TEXTURE_2D, 1);
    CHECK(glGetError() == GL_INVALID_OPERATION);
    CHECK(glGetError() == GL_NO_ERROR);

    /* feedback: GL_LINE_RESET_TOKEN wherever the stipple count restarts
     * (GL 1.1 sec. 5.3): each line of GL_LINES, a strip's first; Mesa 22.3
     * gives GL_LINE_TOKEN for all of them (tests/gl/gl_select) */
    {
        GLfloat fb[64];
        GLint n;
        glFeedbackBuffer(64, GL_2D, fb);
        glRenderMode(GL_FEEDBACK);
        glBegin(GL_LINES);
        glVertex2f(-0.5f, 0); glVertex2f(0.5f, 0); glVertex2f(0, -0.5f); glVertex2f(0, 0.5f);
        glEnd();
        glBegin(GL_LINE_STRIP);
        glVertex2f(-0.5f, 0); glVertex2f(0.5f, 0); glVertex2f(0.5f, 0.5f);
        glEnd();
        n = glRenderMode(GL_RENDER);
        CHECK(n == 4 * 5);
        CHECK(fb[0] == GL_LINE_RESET_TOKEN && fb[5] == GL_LINE_RESET_TOKEN);
        CHECK(fb[10] == GL_LINE_RESET_TOKEN && fb[15] == GL_LINE_TOKEN);
        CHECK(glGetError() == GL_NO_ERROR);
    }

    /* glClearIndex compiled into a list replays its value (Mesa 22.3
     * replays the bits of the float as an integer: 9.5 as 1092091904) */
    glNewList(1, GL_COMPILE);
    glClearIndex(9.5f);
    glEndList();
    glGetIntegerv(GL_INDEX_CLEAR_VALUE, &v); CHECK(v == 0);
    glCallList(1);
    glGetIntegerv(GL_INDEX_CLEAR_VALUE, &v); CHECK(v == 9);
    glDeleteLists(1, 1);
    /* and a negative stride leaves the index array as it was (Mesa 22.3
     * takes it) */
    glIndexPointer(GL_SHORT, 4, rgba);
    glIndexPointer(GL_FLOAT, -4, bgr);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glGetIntegerv(GL_INDEX_ARRAY_STRIDE, &v); CHECK(v == 4);
    glGetIntegerv(GL_INDEX_ARRAY_TYPE, &v); CHECK(v == GL_SHORT);
    CHECK(glGetError() == GL_NO_ERROR);
    /* NULL masks (Mesa does nothing or crashes) */
    glPolygonStipple(NULL);
    CHECK(glGetError() == GL_INVALID_VALUE);
    glGetPolygonStipple(NULL);
    CHECK(glGetError() == GL_INVALID_VALUE);

    /* GL_WIN_phong_shading */
    glShadeModel(GL_PHONG_WIN);
    CHECK(glGetError() == GL_NO_ERROR);
    glGetIntegerv(GL_SHADE_MODEL, &v); CHECK(v == GL_PHONG_WIN);
    glHint(GL_PHONG_HINT_WIN, GL_FASTEST);
    glGetIntegerv(GL_PHONG_HINT_WIN, &v); CHECK(v == GL_FASTEST);
    CHECK(glGetError() == GL_NO_ERROR);
    glShadeModel(GL_SMOOTH);

    /* RGB and BGR equal RGBA, also with Y_UP = 0 and a row length */
    draw();
    d = OSMesaCreateContextExt(OSMESA_RGB, 0, 0, 0, NULL);
    CHECK(OSMesaMakeCurrent(d, rgb, GL_UNSIGNED_BYTE, W, H));
    OSMesaPixelStore(OSMESA_ROW_LENGTH, W + 3);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    draw();
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++)
            for (i = 0; i < 3; i++)
                if (rgb[((size_t)(H - 1 - y) * (W + 3) + x) * 3 + i] != rgba[((size_t)y * W + x) * 4 + i]) {
                    CHECK(!"RGB row-length y-down pixel equals RGBA");
                    y = H; x = W; break;
                }
    OSMesaDestroyContext(d);
    d = OSMesaCreateContextExt(OSMESA_BGR, 16, 0, 0, NULL);
    CHECK(OSMesaMakeCurrent(d, bgr, GL_UNSIGNED_BYTE, W, H));
    draw();
    for (i = 0; i < W * H; i++)
        if (bgr[3 * i] != rgba[4 * i + 2] || bgr[3 * i + 1] != rgba[4 * i + 1] ||
            bgr[3 * i + 2] != rgba[4 * i]) {
            CHECK(!"BGR pixel equals RGBA");
            break;
        }
    OSMesaDestroyContext(d);

    /* edge flags: strips and fans draw every edge whatever the flag */
    CHECK(OSMesaMakeCurrent(c, rgba, GL_UNSIGNED_BYTE, W, H));
    strips(GL_TRUE);
    memcpy(ref, rgba, 4 * W * H);
    for (i = 0, v = 0; i < W * H; i++) v += rgba[4 * i] != 0;
    CHECK(v > 50);   /* the edges are there */
    strips(GL_FALSE);
    CHECK(memcmp(ref, rgba, 4 * W * H) == 0);

    /* rebinding to a bigger image keeps the state and renders like a new
     * context of that size */
    CHECK(OSMesaMakeCurrent(c, rgba, GL_UNSIGNED_BYTE, W, H));
    glShadeModel(GL_FLAT);
    CHECK(OSMesaMakeCurrent(c, big, GL_UNSIGNED_BYTE, 2 * W, 2 * H));
    glGetIntegerv(GL_SHADE_MODEL, &v); CHECK(v == GL_FLAT);
    OSMesaGetIntegerv(OSMESA_WIDTH, &v); CHECK(v == 2 * W);
    glViewport(0, 0, 2 * W, 2 * H);
    draw();
    d = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    CHECK(OSMesaMakeCurrent(d, ref, GL_UNSIGNED_BYTE, 2 * W, 2 * H));
    glShadeModel(GL_FLAT);
    draw();
    CHECK(memcmp(big, ref, (size_t)4 * W * H * 4) == 0);
    OSMesaDestroyContext(d);
    OSMesaDestroyContext(c);
    CHECK(OSMesaGetCurrentContext() == NULL);
    glBegin(GL_TRIANGLES); glEnd();   /* destroyed current context: ignored */
    free(big);
    free(ref);
    printf("%d failures\n", failures);
    return failures ? 1 : 0;
}
