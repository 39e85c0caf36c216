/* gl_stipple: the polygon stipple (GL 1.1 sec. 3.5.2): a 32 x 32 mask
 * aligned to the window (not to the viewport) on filled polygons, front
 * and back, flat and smooth, with depth and stencil; polygons drawn as
 * lines or points, lines, points, bitmaps and pixel rectangles are not
 * stippled.  glPolygonStipple unpacks and glGetPolygonStipple packs with
 * the pixel store (alignment, row length, skips, LSB first); display lists
 * keep the mask unpacked when compiled; the attribute stack
 * (GL_POLYGON_STIPPLE_BIT, the enable in GL_ENABLE_BIT and GL_POLYGON_BIT)
 * and the errors.  Printed values must equal Mesa's; the pictures are
 * flat polygons (bit-exact) and one smooth triangle. */
#include "gltest.h"

#define W 96
#define H 80

static void print_mask(const char *tag, const GLubyte *m, int n)
{
    int i;
    printf("%s:", tag);
    for (i = 0; i < n; i++) printf("%s%02x", i % 32 ? "" : "\n  ", m[i]);
    printf("\n");
}

static void get_mask(const char *tag)
{
    GLubyte m[128];
    memset(m, 0xcc, sizeof m);
    glGetPolygonStipple(m);
    print_mask(tag, m, 128);
}

static void scene(void)
{
    static const GLubyte bits[8] = { 0xff, 0x81, 0xbd, 0xa5, 0xa5, 0xbd, 0x81, 0xff };
    static const GLubyte img[4 * 6 * 5] = { 0 };
    GLubyte rgba[6 * 5 * 4];
    int i;
    for (i = 0; i < 6 * 5 * 4; i++) rgba[i] = (GLubyte)(i % 4 == 3 ? 255 : 40 * (i % 4) + 60);
    (void)img;
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    /* flat quads, overlapping, depth tested */
    glEnable(GL_DEPTH_TEST);
    glColor3ub(200, 40, 40);
    glRectf(-0.95f, -0.95f, 0.2f, 0.1f);
    glColor3ub(40, 200, 40);
    glBegin(GL_QUADS);
    glVertex3f(-0.5f, -0.6f, -0.5f); glVertex3f(0.7f, -0.6f, -0.5f);
    glVertex3f(0.7f, 0.5f, -0.5f); glVertex3f(-0.5f, 0.5f, -0.5f);
    glEnd();
    /* a back-facing triangle and a smooth one */
    glColor3ub(250, 250, 60);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.9f, 0.95f); glVertex2f(0.2f, 0.3f); glVertex2f(0.95f, 0.2f);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3ub(255, 0, 0); glVertex2f(-0.95f, 0.2f);
    glColor3ub(0, 255, 0); glVertex2f(-0.2f, 0.3f);
    glColor3ub(0, 0, 255); glVertex2f(-0.6f, 0.95f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    /* not stippled: a polygon as lines, lines, points, a bitmap, pixels */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3ub(255, 255, 255);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.1f, -0.9f); glVertex2f(0.9f, -0.9f); glVertex2f(0.5f, -0.2f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glBegin(GL_QUADS);
    glVertex2f(0.15f, 0.6f); glVertex2f(0.35f, 0.6f); glVertex2f(0.35f, 0.8f); glVertex2f(0.15f, 0.8f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColor3ub(255, 128, 0);
    glBegin(GL_LINES);
    glVertex2f(-0.9f, -0.3f); glVertex2f(0.9f, -0.1f);
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    glVertex2f(-0.1f, 0.8f);
    glEnd();
    glPointSize(1);
    glColor3ub(0, 255, 255);
    glRasterPos2f(-0.3f, 0.6f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBitmap(8, 8, 0, 0, 0, 0, bits);
    glRasterPos2f(0.5f, -0.9f);
    glDrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

int main(int argc, char **argv)
{
    GLubyte mask[128], big[8 * 48 + 64], pack[4 * 64 + 64];
    unsigned char *buf;
    OSMesaContext ctx;
    GLuint list;
    int i, x;
    gt_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    buf = (unsigned char *)calloc((size_t)W * H, 4);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) { printf("no context\n"); return 1; }
    gt_geti("initial enabled", GL_POLYGON_STIPPLE, 1);
    printf("is enabled: %d\n", glIsEnabled(GL_POLYGON_STIPPLE));
    get_mask("initial mask");

    /* a mask whose rows and bytes all differ */
    for (i = 0; i < 128; i++) mask[i] = (GLubyte)(0x3c ^ (i * 53 + (i >> 2) * 7));
    mask[0] = 0xf0;
    glPolygonStipple(mask);
    gt_err("stipple");
    get_mask("set mask");

    /* the pictures: stipple off, on, on with a viewport not at the origin
     * (the pattern stays on the window), with the stencil counting */
    scene();
    gt_save_read("off", W, H);
    glEnable(GL_POLYGON_STIPPLE);
    gt_geti("enabled", GL_POLYGON_STIPPLE, 1);
    scene();
    gt_save_read("on", W, H);
    glViewport(13, 7, W - 20, H - 10);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
    scene();
    glDisable(GL_STENCIL_TEST);
    glViewport(0, 0, W, H);
    gt_save_read("viewport", W, H);
    {
        GLubyte s[W * H];
        int n[4] = { 0, 0, 0, 0 };
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        for (i = 0; i < W * H; i++) n[s[i] < 3 ? s[i] : 3]++;
        printf("stencil histogram: %d %d %d %d\n", n[0], n[1], n[2], n[3]);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
    }
    gt_err("pictures");

    /* unpacking: LSB first, alignment 8, row length 45, skips */
    memset(big, 0, sizeof big);
    for (i = 0; i < (int)sizeof big; i++) big[i] = (GLubyte)(i * 29 + 11);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 45);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
    glPolygonStipple(big);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    gt_err("unpack");
    get_mask("unpacked with skips");
    scene();
    gt_save_read("unpacked", W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPolygonStipple(big);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    get_mask("unpacked, alignment 1, skip pixels 3");

    /* packing: LSB first, alignment 2, row length 37, skips */
    glPolygonStipple(mask);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glPixelStorei(GL_PACK_ROW_LENGTH, 37);
    glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 6);
    memset(pack, 0xcc, sizeof pack);
    glGetPolygonStipple(pack);
    print_mask("packed", pack, (int)sizeof pack);
    gt_geti("pack row length", GL_PACK_ROW_LENGTH, 1);
    gt_geti("pack skip rows", GL_PACK_SKIP_ROWS, 1);
    gt_geti("pack skip pixels", GL_PACK_SKIP_PIXELS, 1);
    gt_geti("pack lsb first", GL_PACK_LSB_FIRST, 1);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPopClientAttrib();
    gt_geti("popped pack row length", GL_PACK_ROW_LENGTH, 1);
    gt_geti("popped pack lsb first", GL_PACK_LSB_FIRST, 1);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    gt_err("pack");

    /* display lists: unpacked when compiled */
    list = glGenLists(1);
    for (i = 0; i < 128; i++) big[i] = (GLubyte)(i & 1 ? 0x0f : 0x33);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glNewList(list, GL_COMPILE);
    glPolygonStipple(big);
    glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    for (i = 0; i < 128; i++) big[i] = 0;
    get_mask("compiled, not run");
    glCallList(list);
    get_mask("list run");
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glPolygonStipple(mask);
    glGetPolygonStipple(pack);   /* not compiled: executed at once */
    glEndList();
    print_mask("got in the list", pack, 16);
    glPolygonStipple(big);
    glCallList(list);
    get_mask("list 2 run");
    gt_err("lists");

    /* the attribute stack */
    glPushAttrib(GL_POLYGON_STIPPLE_BIT);
    glPolygonStipple(big);
    glDisable(GL_POLYGON_STIPPLE);
    glPopAttrib();
    get_mask("popped POLYGON_STIPPLE");
    gt_geti("popped POLYGON_STIPPLE: enabled", GL_POLYGON_STIPPLE, 1);
    glEnable(GL_POLYGON_STIPPLE);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_POLYGON_STIPPLE);
    glPolygonStipple(big);
    glPopAttrib();
    gt_geti("popped ENABLE: enabled", GL_POLYGON_STIPPLE, 1);
    get_mask("popped ENABLE");
    glPushAttrib(GL_POLYGON_BIT);
    glDisable(GL_POLYGON_STIPPLE);
    glPopAttrib();
    gt_geti("popped POLYGON: enabled", GL_POLYGON_STIPPLE, 1);
    glPolygonStipple(mask);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPolygonStipple(big);
    glPopAttrib();
    get_mask("popped ALL");
    gt_err("attrib");

    /* errors */
    glBegin(GL_TRIANGLES);
    glPolygonStipple(big);
    glEnd();
    gt_err("stipple in begin");
    glBegin(GL_TRIANGLES);
    glGetPolygonStipple(pack);
    glEnd();
    gt_err("get stipple in begin");
    get_mask("after the errors");

    /* a last picture: every other column, the rows shifted (a 1-pixel
     * check at x and x + 32 of the window) */
    for (i = 0; i < 32; i++)
        for (x = 0; x < 4; x++) mask[4 * i + x] = (GLubyte)(i & 1 ? 0xaa : 0x55);
    glPolygonStipple(mask);
    scene();
    gt_save_read("check", W, H);
    gt_err("end");
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
