/* gl_linestipple: the line stipple (GL 1.1 sec. 3.4.2): glLineStipple and
 * GL_LINE_STIPPLE on GL_LINES (the count restarts at each line), strips
 * and loops (it runs on along them), x- and y-major lines both ways,
 * factors 1..256 (clamped), wide lines, glBegin/glEnd pairs, polygons as
 * lines; points and filled polygons are not stippled; glGet, display
 * lists, the attribute stack.  Printed values must equal Mesa's.  The
 * "centred" picture's lines run from pixel centre to pixel centre, where
 * GL's count (one per fragment) and llvmpipe's (the pattern cut along the
 * line's length) give the same fragments; the "general" one's end points
 * are anywhere. */
#include "gltest.h"
#include <math.h>

#define W 128
#define H 128

/* window coordinates: an orthographic projection onto the pixels */
static void window_coords(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void clear(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
}

/* lines from pixel centre to pixel centre */
static void centred(void)
{
    int i;
    clear();
    glColor3ub(255, 255, 255);
    glLineStipple(1, 0x0f0f);
    glBegin(GL_LINES);   /* each restarts: the same dashes on each */
    for (i = 0; i < 4; i++) {
        glVertex2f(4.5f, 4.5f + 3 * i);
        glVertex2f(60.5f, 4.5f + 3 * i);
    }
    glVertex2f(120.5f, 18.5f); glVertex2f(64.5f, 18.5f);   /* right to left */
    glEnd();
    glColor3ub(255, 80, 80);
    glLineStipple(3, 0x1c47);
    glBegin(GL_LINE_STRIP);   /* runs on around the corners */
    glVertex2f(4.5f, 30.5f); glVertex2f(50.5f, 30.5f); glVertex2f(50.5f, 70.5f);
    glVertex2f(10.5f, 70.5f); glVertex2f(10.5f, 40.5f);
    glEnd();
    glColor3ub(80, 255, 80);
    glLineStipple(2, 0x3333);
    glBegin(GL_LINE_LOOP);
    glVertex2f(70.5f, 30.5f); glVertex2f(120.5f, 30.5f); glVertex2f(120.5f, 60.5f);
    glVertex2f(70.5f, 60.5f);
    glEnd();
    /* diagonals (45 degrees, both majors), y-major down */
    glColor3ub(80, 80, 255);
    glLineStipple(1, 0xaaaa);
    glBegin(GL_LINES);
    glVertex2f(60.5f, 80.5f); glVertex2f(100.5f, 120.5f);
    glVertex2f(110.5f, 124.5f); glVertex2f(110.5f, 70.5f);
    glVertex2f(115.5f, 70.5f); glVertex2f(118.5f, 124.5f);
    glEnd();
    /* each glBegin/glEnd pair restarts a strip */
    glColor3ub(255, 255, 0);
    glLineStipple(4, 0x00ff);
    for (i = 0; i < 3; i++) {
        glBegin(GL_LINE_STRIP);
        glVertex2f(4.5f, 80.5f + 6 * i); glVertex2f(30.5f + 4 * i, 80.5f + 6 * i);
        glVertex2f(30.5f + 4 * i, 83.5f + 6 * i);
        glEnd();
    }
    /* wide lines share the count across their width */
    glColor3ub(0, 255, 255);
    glLineWidth(3);
    glLineStipple(2, 0x0ff0);
    glBegin(GL_LINES);
    glVertex2f(4.5f, 110.5f); glVertex2f(54.5f, 110.5f);
    glVertex2f(56.5f, 100.5f); glVertex2f(56.5f, 124.5f);
    glEnd();
    glLineWidth(1);
    /* factor clamped: 0 draws as 1, 300 as 256 (all on for 256 here) */
    glColor3ub(255, 0, 255);
    glLineStipple(0, 0x5555);
    glBegin(GL_LINES);
    glVertex2f(4.5f, 124.5f); glVertex2f(40.5f, 124.5f);
    glEnd();
    glLineStipple(300, 0x0001);
    glBegin(GL_LINES);
    glVertex2f(4.5f, 126.5f); glVertex2f(40.5f, 126.5f);
    glEnd();
    /* points and filled polygons are not stippled */
    glLineStipple(1, 0x0001);
    glColor3ub(200, 120, 40);
    glRectf(80, 90, 96, 100);
    glPointSize(2);
    glBegin(GL_POINTS);
    glVertex2f(70.5f, 100.5f); glVertex2f(72.5f, 100.5f); glVertex2f(74.5f, 100.5f);
    glEnd();
    glPointSize(1);
}

/* end points anywhere: a fan of lines, a strip and a polygon as lines */
static void general(void)
{
    int i;
    clear();
    glLineStipple(2, 0x3c3c);
    glBegin(GL_LINES);
    for (i = 0; i < 16; i++) {
        float a = 0.3927f * i + 0.1f;
        glColor3ub((GLubyte)(100 + 9 * i), (GLubyte)(250 - 11 * i), 90);
        glVertex2f(40.3f, 40.7f);
        glVertex2f(40.3f + 37.1f * (float)cos(a), 40.7f + 35.3f * (float)sin(a));
    }
    glEnd();
    glColor3ub(255, 200, 0);
    glLineStipple(1, 0x7777);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 9; i++) glVertex2f(84.2f + 4.1f * (i % 3) + 3.3f * i, 8.6f + 13.9f * (i & 1) + 2.1f * i);
    glEnd();
    glColor3ub(120, 160, 255);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineStipple(1, 0x0f0f);
    glBegin(GL_POLYGON);
    glVertex2f(70.2f, 80.3f); glVertex2f(120.7f, 84.1f); glVertex2f(110.4f, 122.6f);
    glVertex2f(78.9f, 118.2f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    GLuint list;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    window_coords();
    gt_geti("initial enabled", GL_LINE_STIPPLE, 1);
    gt_geti("initial pattern", GL_LINE_STIPPLE_PATTERN, 1);
    gt_geti("initial repeat", GL_LINE_STIPPLE_REPEAT, 1);
    glLineStipple(0, 0x1234);
    gt_geti("factor 0: repeat", GL_LINE_STIPPLE_REPEAT, 1);
    glLineStipple(-7, 0xfedc);
    gt_geti("factor -7: repeat", GL_LINE_STIPPLE_REPEAT, 1);
    gt_geti("pattern 0xfedc", GL_LINE_STIPPLE_PATTERN, 1);
    gt_getf("pattern 0xfedc (float)", GL_LINE_STIPPLE_PATTERN, 1);
    glLineStipple(1000, 0x00f0);
    gt_geti("factor 1000: repeat", GL_LINE_STIPPLE_REPEAT, 1);
    glLineStipple(256, 0xffff);
    gt_geti("factor 256: repeat", GL_LINE_STIPPLE_REPEAT, 1);
    gt_err("queries");

    /* off: the stipple changes nothing */
    centred();
    gt_save_read("off", W, H);
    general();
    gt_save_read("general_off", W, H);
    glEnable(GL_LINE_STIPPLE);
    printf("is enabled: %d\n", glIsEnabled(GL_LINE_STIPPLE));
    centred();
    gt_save_read("centred", W, H);
    general();
    gt_save_read("general", W, H);
    gt_err("pictures");

    /* display lists, the attribute stack, between glBegin and glEnd */
    list = glGenLists(1);
    glLineStipple(1, 0xffff);
    glNewList(list, GL_COMPILE);
    glLineStipple(5, 0x0707);
    glEndList();
    gt_geti("compiled, not run: repeat", GL_LINE_STIPPLE_REPEAT, 1);
    glCallList(list);
    gt_geti("list run: repeat", GL_LINE_STIPPLE_REPEAT, 1);
    gt_geti("list run: pattern", GL_LINE_STIPPLE_PATTERN, 1);
    glPushAttrib(GL_LINE_BIT);
    glLineStipple(9, 0x9999);
    glDisable(GL_LINE_STIPPLE);
    glPopAttrib();
    gt_geti("popped LINE: repeat", GL_LINE_STIPPLE_REPEAT, 1);
    gt_geti("popped LINE: pattern", GL_LINE_STIPPLE_PATTERN, 1);
    gt_geti("popped LINE: enabled", GL_LINE_STIPPLE, 1);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_LINE_STIPPLE);
    glLineStipple(9, 0x9999);
    glPopAttrib();
    gt_geti("popped ENABLE: enabled", GL_LINE_STIPPLE, 1);
    gt_geti("popped ENABLE: repeat", GL_LINE_STIPPLE_REPEAT, 1);
    glBegin(GL_LINES);
    glLineStipple(2, 0x1111);
    glEnd();
    gt_err("glLineStipple in begin");
    gt_geti("after the error: repeat", GL_LINE_STIPPLE_REPEAT, 1);
    gt_err("end");
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
