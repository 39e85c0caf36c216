/* gl_select: selection and feedback (GL 1.1 sec. 5.2, 5.3;
 * lib/gl/glselect.c) against Mesa, value by value.
 *
 * Selection: hit records (names, min and max depth as unsigned integers)
 * of points, lines, triangles, quads, polygons, clipped and culled
 * primitives, user clip planes, depth range, raster positions inside and
 * outside the view, name stack operations in display lists, stack
 * overflow and underflow, a buffer too small (glRenderMode -1), the
 * errors of bad calls, and the glGet state.  Feedback: the token stream of
 * each buffer type for points, lines, strips and loops, triangles, quads,
 * a clipped triangle, polygon mode GL_LINE and GL_POINT, culling, flat
 * shading, lighting, two-sided lighting, glPassThrough, glBitmap,
 * glDrawPixels and glCopyPixels, and an overflow.  Coordinates are printed
 * to 1/1000 pixel, colours to 1/1000 (Mesa's float arithmetic and ours
 * differ in the last bits).  GL_LINE_RESET_TOKEN prints as a line token:
 * fastphong gives it where GL says the stipple count restarts, Mesa only
 * for polygons drawn as lines (gl_fastphong_only checks ours).  Nothing
 * is drawn in either mode: the image (cleared before) must stay as it was. */
#include "gltest.h"

#define W 64
#define H 64

static unsigned char buf[W * H * 4], before[W * H * 4];

static void sel_dump(const char *tag, GLint hits, const GLuint *sel, GLsizei size)
{
    GLint h, i = 0, k;
    printf("%s: %d hits", tag, hits);
    for (h = 0; h < hits && i < size; h++) {
        GLuint n = sel[i];
        printf(" [%u names, z %u..%u:", n, sel[i + 1], sel[i + 2]);
        for (k = 0; k < (GLint)n; k++) printf(" %u", sel[i + 3 + k]);
        printf("]");
        i += 3 + (GLint)n;
    }
    printf("\n");
}

static void fb_dump(const char *tag, GLint n, const GLfloat *fb, GLenum type)
{
    int per = type == GL_2D ? 2 : type == GL_3D ? 3 : type == GL_3D_COLOR ? 7
            : type == GL_3D_COLOR_TEXTURE ? 11 : 12;
    int i = 0;
    printf("%s: %d values\n", tag, n);
    while (i < n) {
        int tok = (int)fb[i++], nv = 1, k, j;
        switch (tok) {
        case GL_POINT_TOKEN: printf("  point"); break;
        case GL_LINE_TOKEN: case GL_LINE_RESET_TOKEN: printf("  line"); nv = 2; break;
        case GL_POLYGON_TOKEN: nv = (int)fb[i++]; printf("  polygon %d", nv); break;
        case GL_BITMAP_TOKEN: printf("  bitmap"); break;
        case GL_DRAW_PIXEL_TOKEN: printf("  draw pixel"); break;
        case GL_COPY_PIXEL_TOKEN: printf("  copy pixel"); break;
        case GL_PASS_THROUGH_TOKEN: printf("  pass through %.3f\n", fb[i++]); continue;
        default: printf("  token %d?\n", tok); return;
        }
        for (k = 0; k < nv; k++) {
            printf(" (");
            for (j = 0; j < per && i < n; j++) printf(j ? " %.3f" : "%.3f", fb[i++]);
            printf(")");
        }
        printf("\n");
    }
}

static void tri(float x0, float y0, float x1, float y1, float x2, float y2, float z)
{
    glBegin(GL_TRIANGLES);
    glVertex3f(x0, y0, z); glVertex3f(x1, y1, z); glVertex3f(x2, y2, z);
    glEnd();
}

static void selection(void)
{
    GLuint sel[512], small[6];
    GLint n, v[4];
    GLuint list = glGenLists(1);
    static const GLdouble plane[4] = { 1, 0, 0, 0.25 };   /* x >= -0.25 */

    glSelectBuffer(512, sel);
    n = glRenderMode(GL_SELECT);
    printf("enter select: %d\n", n);
    gt_err("enter select");
    glGetIntegerv(GL_RENDER_MODE, v); printf("render mode 0x%04x\n", v[0]);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);        /* nothing in GL_SELECT */
    glLoadName(1);                       /* empty stack */
    gt_err("glLoadName, empty stack");
    glPopName();
    gt_err("glPopName, empty stack");
    glInitNames();
    glPushName(10);
    tri(-0.5f, -0.5f, 0.5f, -0.5f, 0, 0.5f, 0.25f);            /* hit */
    glLoadName(11);
    tri(2, 2, 3, 2, 2, 3, 0);                                   /* outside */
    glLoadName(12);
    glBegin(GL_LINES); glVertex3f(-2, 0, 0.5f); glVertex3f(2, 0, -0.5f); glEnd();  /* clipped */
    glPushName(13);
    glBegin(GL_POINTS); glVertex3f(0.1f, 0.1f, 0.75f); glVertex3f(0.2f, 0.1f, -0.3f); glEnd();
    glGetIntegerv(GL_NAME_STACK_DEPTH, v); printf("name stack depth %d\n", v[0]);
    glPopName();
    glLoadName(14);
    glEnable(GL_CULL_FACE);
    tri(-0.5f, -0.5f, 0, 0.5f, 0.5f, -0.5f, 0);                 /* clockwise: culled */
    glLoadName(15);
    tri(-0.5f, -0.5f, 0.5f, -0.5f, 0, 0.5f, -0.9f);             /* front: hit */
    glDisable(GL_CULL_FACE);
    glLoadName(16);
    glBegin(GL_QUADS);
    glVertex3f(-0.9f, -0.9f, 0.1f); glVertex3f(0.9f, -0.9f, 0.2f);
    glVertex3f(0.9f, 0.9f, 0.3f); glVertex3f(-0.9f, 0.9f, 0.4f);
    glEnd();
    glLoadName(17);
    glBegin(GL_POLYGON);
    glVertex3f(-1.5f, -0.2f, 0.6f); glVertex3f(1.5f, -0.2f, -0.6f); glVertex3f(1.5f, 0.2f, 0);
    glVertex3f(0, 1.5f, 0.9f); glVertex3f(-1.5f, 0.2f, 0);
    glEnd();
    glLoadName(18);
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    tri(-0.9f, -0.5f, -0.5f, -0.5f, -0.7f, 0.5f, 0);            /* clipped away */
    glLoadName(19);
    tri(-0.9f, -0.5f, 0.5f, -0.5f, -0.2f, 0.5f, 0.5f);          /* partly */
    glDisable(GL_CLIP_PLANE0);
    glLoadName(20);
    glDepthRange(0.25, 0.75);
    tri(-0.5f, -0.5f, 0.5f, -0.5f, 0, 0.5f, -1);
    glDepthRange(0, 1);
    glLoadName(21);
    glRasterPos3f(0.5f, 0.5f, 0.5f);                             /* hit */
    glLoadName(22);
    glRasterPos3f(5, 5, 0.5f);                                   /* not valid */
    /* name stack commands compiled into a list */
    glNewList(list, GL_COMPILE);
    glLoadName(30);
    glPushName(31);
    glBegin(GL_POINTS); glVertex3f(0, 0, 0); glEnd();
    glPopName();
    glEndList();
    glCallList(list);
    glLoadName(23);
    glBegin(GL_LINE_LOOP); glVertex3f(-0.5f, 0, -0.25f); glVertex3f(0.5f, 0, 0.25f);
    glVertex3f(0, 0.5f, 0.1f); glEnd();
    glSelectBuffer(16, sel);             /* in GL_SELECT: an error */
    gt_err("glSelectBuffer in GL_SELECT");
    n = glRenderMode(GL_RENDER);
    sel_dump("selection", n, sel, 512);
    glGetIntegerv(GL_NAME_STACK_DEPTH, v); printf("name stack depth after %d\n", v[0]);
    glPushName(3);                       /* ignored in GL_RENDER */
    gt_err("glPushName in GL_RENDER");
    glGetIntegerv(GL_NAME_STACK_DEPTH, v); printf("name stack depth in render %d\n", v[0]);

    /* overflow: the stack and the buffer */
    glSelectBuffer(6, small);
    glRenderMode(GL_SELECT);
    glInitNames();
    for (n = 0; n < 70; n++) glPushName((GLuint)n);
    gt_err("70 names pushed");
    glGetIntegerv(GL_NAME_STACK_DEPTH, v); printf("name stack depth %d\n", v[0]);
    glBegin(GL_POINTS); glVertex3f(0, 0, 0.5f); glEnd();
    n = glRenderMode(GL_RENDER);
    printf("small buffer: glRenderMode %d, first values %u %u %u\n", n, small[0], small[1], small[2]);
    /* z at the far plane: Mesa writes 0 for 1.0 (z * 2^32 wraps) */
    glSelectBuffer(512, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(40);
    glBegin(GL_POINTS); glVertex3f(0, 0, 1); glVertex3f(0, 0, -1); glEnd();
    n = glRenderMode(GL_RENDER);
    sel_dump("near and far", n, sel, 512);
    glGetIntegerv(GL_SELECTION_BUFFER_SIZE, v); printf("selection buffer size %d\n", v[0]);
    glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, v); printf("max name stack depth %d\n", v[0]);
    glDeleteLists(list, 1);
}

static void feedback_scene(void)
{
    GLubyte px[4 * 4 * 4];
    memset(px, 200, sizeof px);
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, 0.25f); glColor3f(0, 1, 0); glVertex3f(0.5f, -0.5f, -0.5f);
    glColor3f(0, 0, 1); glVertex3f(0, 0.5f, 0);
    glEnd();
    glBegin(GL_QUADS);
    glVertex2f(-0.5f, -0.5f); glVertex2f(0.5f, -0.5f); glVertex2f(0.5f, 0.5f); glVertex2f(-0.5f, 0.5f);
    glEnd();
    tri(-2, -0.5f, 0.5f, -0.5f, 0, 0.5f, 0);              /* clipped: a fan */
    glPassThrough(7);
    glBegin(GL_LINES); glVertex2f(-0.5f, 0); glVertex2f(0.5f, 0); glVertex2f(0, -0.5f); glVertex2f(0, 0.5f); glEnd();
    glBegin(GL_LINE_STRIP); glVertex2f(-0.5f, 0); glVertex2f(0.5f, 0); glVertex2f(0.5f, 0.5f); glEnd();
    glBegin(GL_LINE_LOOP); glVertex2f(-0.5f, 0); glVertex2f(0.5f, 0); glVertex2f(0.5f, 0.5f); glEnd();
    glBegin(GL_LINES); glVertex2f(-3, 0.25f); glVertex2f(0.5f, 0.25f); glEnd();   /* clipped */
    glBegin(GL_POINTS); glVertex2f(0.25f, 0.25f); glVertex2f(3, 3); glEnd();
    glColor3f(0.5f, 0.25f, 1);
    glRasterPos2f(0, 0);
    glBitmap(0, 0, 0, 0, 2, 3, NULL);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
    glRasterPos2f(9, 9);                                   /* not valid: no tokens */
    glBitmap(0, 0, 0, 0, 0, 0, NULL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    tri(-0.5f, -0.5f, 0.5f, -0.5f, 0, 0.5f, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    tri(-0.5f, -0.5f, 0.5f, -0.5f, 0, 0.5f, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_CULL_FACE);
    tri(-0.5f, -0.5f, 0, 0.5f, 0.5f, -0.5f, 0);            /* culled */
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.5f, -0.5f); glColor3f(0, 1, 0); glVertex2f(0.5f, -0.5f);
    glColor3f(0, 0, 1); glVertex2f(0, 0.5f);
    glEnd();
    glShadeModel(GL_SMOOTH);
}

static void lit_scene(void)
{
    static const GLfloat pos[4] = { 0.3f, 0.4f, 1, 0 }, back[4] = { 0.2f, 0.6f, 0.9f, 1 };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1); glVertex2f(-0.5f, -0.5f);
    glNormal3f(0.6f, 0, 0.8f); glVertex2f(0.5f, -0.5f);
    glNormal3f(0, 0.6f, 0.8f); glVertex2f(0, 0.5f);
    glEnd();
    tri(-0.5f, -0.5f, 0, 0.5f, 0.5f, -0.5f, 0);            /* the back face */
    glDisable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
}

static void feedback(void)
{
    static const GLenum types[5] = { GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE,
                                     GL_4D_COLOR_TEXTURE };
    static const char *const names[5] = { "GL_2D", "GL_3D", "GL_3D_COLOR",
                                          "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE" };
    static GLfloat fb[4096];
    GLint n, v[4], k;
    for (k = 0; k < 5; k++) {
        char tag[64];
        glFeedbackBuffer(4096, types[k], fb);
        glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, v); printf("feedback type 0x%04x\n", v[0]);
        n = glRenderMode(GL_FEEDBACK);
        printf("enter feedback: %d\n", n);
        feedback_scene();
        glFeedbackBuffer(16, GL_2D, fb);   /* in GL_FEEDBACK: an error */
        gt_err("glFeedbackBuffer in GL_FEEDBACK");
        n = glRenderMode(GL_RENDER);
        snprintf(tag, sizeof tag, "feedback %s", names[k]);
        fb_dump(tag, n, fb, types[k]);
    }
    glFeedbackBuffer(4096, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    lit_scene();
    n = glRenderMode(GL_RENDER);
    fb_dump("feedback, lit, two-sided", n, fb, GL_3D_COLOR);
    /* overflow */
    glFeedbackBuffer(5, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glPassThrough(1); glPassThrough(2); glPassThrough(3);
    n = glRenderMode(GL_RENDER);
    printf("small feedback buffer: glRenderMode %d, values %.0f %.0f %.0f %.0f %.0f\n", n,
           fb[0], fb[1], fb[2], fb[3], fb[4]);
    glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, v); printf("feedback buffer size %d\n", v[0]);
}

static void bad_calls(void)
{
    GLuint sel[8];
    GLfloat fb[8];
    GLint n;
    n = glRenderMode(0x1234);
    printf("glRenderMode(0x1234) = %d\n", n);
    gt_err("glRenderMode(0x1234)");
    glSelectBuffer(-1, sel);
    gt_err("glSelectBuffer(-1)");
    glFeedbackBuffer(8, 0x1234, fb);
    gt_err("glFeedbackBuffer(bad type)");
    glFeedbackBuffer(-1, GL_2D, fb);
    gt_err("glFeedbackBuffer(-1)");
    glFeedbackBuffer(8, GL_2D, NULL);
    gt_err("glFeedbackBuffer(NULL)");
    glBegin(GL_TRIANGLES);
    n = glRenderMode(GL_SELECT);
    glEnd();
    printf("glRenderMode inside glBegin/glEnd = %d\n", n);
    gt_err("glRenderMode inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glPushName(1);
    glEnd();
    gt_err("glPushName inside glBegin/glEnd");
}

int main(int argc, char **argv)
{
    OSMesaContext ctx;
    GLint v[4];
    int k, changed = 0;
    gt_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 1;
    glGetIntegerv(GL_RENDER_MODE, v); printf("initial render mode 0x%04x\n", v[0]);
    glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, v); printf("initial feedback type 0x%04x\n", v[0]);
    glGetIntegerv(GL_NAME_STACK_DEPTH, v); printf("initial name stack depth %d\n", v[0]);
    glClearColor(0.2f, 0.3f, 0.4f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    memcpy(before, buf, sizeof buf);
    selection();
    feedback();
    bad_calls();
    glFinish();
    for (k = 0; k < W * H * 4; k++) changed += buf[k] != before[k];
    printf("bytes changed while selecting: %d\n", changed);
    gt_err("end");
    OSMesaDestroyContext(ctx);
    return 0;
}
