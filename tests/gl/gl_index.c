/* gl_index: colour-index state in an RGBA context (GL 1.1 secs. 2.7,
 * 4.2.2, 4.2.3, 2.8): glIndex* in every form, glIndexMask, glClearIndex
 * and glIndexPointer with GL_INDEX_ARRAY are kept and read back by glGet*
 * and glIsEnabled, compiled into display lists, saved by the attribute
 * stacks; they draw nothing (the picture with them equals the one
 * without); bad types and strides are refused.  Every printed value and
 * error must equal Mesa's. */
#include "gltest.h"

#define W 64
#define H 64

static void current(const char *tag)
{
    GLfloat f = -7.0f;
    GLint i = -7;
    GLdouble d = -7.0;
    GLboolean b = 7;
    glGetFloatv(GL_CURRENT_INDEX, &f);
    glGetIntegerv(GL_CURRENT_INDEX, &i);
    glGetDoublev(GL_CURRENT_INDEX, &d);
    glGetBooleanv(GL_CURRENT_INDEX, &b);
    printf("%s: index f %.6g i %d d %.6g b %d\n", tag, f, i, d, b);
}

static void masks(const char *tag)
{
    GLint m = -7;
    GLfloat cf = -7.0f;
    GLint ci = -7;
    GLdouble dm = -7.0;
    GLboolean bm = 7;
    glGetIntegerv(GL_INDEX_WRITEMASK, &m);
    glGetDoublev(GL_INDEX_WRITEMASK, &dm);
    glGetBooleanv(GL_INDEX_WRITEMASK, &bm);
    glGetFloatv(GL_INDEX_CLEAR_VALUE, &cf);
    glGetIntegerv(GL_INDEX_CLEAR_VALUE, &ci);
    printf("%s: writemask %d (0x%08x) d %.10g b %d clear f %.6g i %d\n", tag, m, (unsigned)m, dm,
           bm, cf, ci);
}

static void array(const char *tag, const void *base)
{
    GLint t = -7, s = -7;
    void *p = (void *)&t;
    glGetIntegerv(GL_INDEX_ARRAY_TYPE, &t);
    glGetIntegerv(GL_INDEX_ARRAY_STRIDE, &s);
    glGetPointerv(GL_INDEX_ARRAY_POINTER, &p);
    printf("%s: array enabled %d type 0x%04x stride %d pointer %s\n", tag,
           glIsEnabled(GL_INDEX_ARRAY), t, s,
           p == NULL ? "null" : p == base ? "base" : "other");
    gt_geti("  get enabled", GL_INDEX_ARRAY, 1);
}

static void scene(void)
{
    glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3ub(255, 0, 0);
    glVertex2f(-0.9f, -0.9f);
    glColor3ub(0, 255, 0);
    glVertex2f(0.9f, -0.8f);
    glColor3ub(0, 0, 255);
    glVertex2f(0.0f, 0.9f);
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    glColor3ub(255, 255, 0);
    glVertex2f(-0.5f, 0.5f);
    glEnd();
    glPointSize(1);
}

int main(int argc, char **argv)
{
    static const GLdouble dv = 5.25;
    static const GLfloat fv = 6.5f;
    static const GLint iv = -3;
    static const GLshort sv = 300;
    static const GLubyte ubv = 200;
    static const GLubyte ub_arr[4] = { 1, 2, 3, 4 };
    static const GLfloat verts[8] = { -0.5f, -0.5f, 0.5f, -0.5f, 0.5f, 0.5f, -0.5f, 0.5f };
    static const GLfloat f_arr[4] = { 10.5f, 11.5f, 12.5f, 13.75f };
    unsigned char *buf;
    OSMesaContext ctx;
    GLuint list;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    printf("index mode %d\n", (int)glIsEnabled(GL_INDEX_MODE));
    gt_err("index mode enum");
    gt_geti("GL_INDEX_MODE", GL_INDEX_MODE, 1);
    gt_geti("GL_INDEX_BITS", GL_INDEX_BITS, 1);
    gt_geti("GL_RGBA_MODE", GL_RGBA_MODE, 1);
    current("initial");
    masks("initial");
    array("initial", NULL);

    /* every form of glIndex: integers convert to float as they are (no
     * normalisation), GLubyte unsigned */
    glIndexd(2.5);      current("glIndexd 2.5");
    glIndexdv(&dv);     current("glIndexdv 5.25");
    glIndexf(-1.75f);   current("glIndexf -1.75");
    glIndexfv(&fv);     current("glIndexfv 6.5");
    glIndexi(70000);    current("glIndexi 70000");
    glIndexiv(&iv);     current("glIndexiv -3");
    glIndexs(-32768);   current("glIndexs -32768");
    glIndexsv(&sv);     current("glIndexsv 300");
    glIndexub(255);     current("glIndexub 255");
    glIndexubv(&ubv);   current("glIndexubv 200");
    glIndexf(3.5f);     current("glIndexf 3.5 (rounding)");
    glIndexf(4.5f);     current("glIndexf 4.5 (rounding)");
    glIndexf(-2.5f);    current("glIndexf -2.5 (rounding)");
    glIndexf(0.0f);     current("glIndexf 0");
    glIndexf(1e10f);    current("glIndexf 1e10");
    gt_err("glIndex");
    /* inside glBegin/glEnd: allowed */
    glBegin(GL_POINTS);
    glIndexi(9);
    glVertex2f(0.0f, 0.0f);
    glIndexi(10);
    glEnd();
    gt_err("glIndex in begin");
    current("after begin/end");

    /* masks and the clear index */
    glIndexMask(0x0f0fu);
    glClearIndex(7.75f);
    masks("set");
    glIndexMask(0xffffffffu);
    glClearIndex(-3.25f);
    masks("set 2");
    glIndexMask(0x80000000u);
    glClearIndex(1e10f);
    masks("set 3");
    glIndexMask(0);
    glClearIndex(0.5f);
    masks("set 4");
    gt_err("masks");
    glBegin(GL_POINTS);
    glIndexMask(3);
    glEnd();
    gt_err("glIndexMask in begin");
    glBegin(GL_POINTS);
    glClearIndex(3);
    glEnd();
    gt_err("glClearIndex in begin");
    masks("after begin errors");

    /* the array: types, strides, errors */
    glIndexPointer(GL_UNSIGNED_BYTE, 0, ub_arr);
    array("ubyte", ub_arr);
    glIndexPointer(GL_SHORT, 6, ub_arr);
    array("short 6", ub_arr);
    glIndexPointer(GL_INT, 0, ub_arr);
    array("int", ub_arr);
    glIndexPointer(GL_DOUBLE, 16, ub_arr);
    array("double 16", ub_arr);
    glIndexPointer(GL_FLOAT, 0, f_arr);
    array("float", f_arr);
    gt_err("pointer types");
    glIndexPointer(GL_BYTE, 0, ub_arr);
    gt_err("pointer GL_BYTE");
    glIndexPointer(GL_UNSIGNED_SHORT, 0, ub_arr);
    gt_err("pointer GL_UNSIGNED_SHORT");
    glIndexPointer(GL_UNSIGNED_INT, 0, ub_arr);
    gt_err("pointer GL_UNSIGNED_INT");
    glIndexPointer(GL_RGBA, 0, ub_arr);
    gt_err("pointer GL_RGBA");
    array("after bad types", f_arr);
    /* a negative stride: GL_INVALID_VALUE (Mesa 22.3 takes the array all
     * the same, fastphong leaves it as GL says: set again for the rest) */
    glIndexPointer(GL_FLOAT, -4, ub_arr);
    gt_err("pointer stride -4");
    glIndexPointer(GL_FLOAT, 0, f_arr);
    glEnableClientState(GL_INDEX_ARRAY);
    gt_err("enable array");
    array("enabled", f_arr);

    /* the array drawn: glArrayElement and glDrawArrays with the index
     * array on draw as without it */
    glVertexPointer(2, GL_FLOAT, 0, verts);
    glEnableClientState(GL_VERTEX_ARRAY);
    scene();
    glColor3ub(200, 100, 50);
    glDrawArrays(GL_QUADS, 0, 4);
    gt_err("draw arrays");
    glBegin(GL_POINTS);
    glArrayElement(2);
    glEnd();
    gt_err("array element");
    current("after glArrayElement(2)");
    glDisableClientState(GL_VERTEX_ARRAY);
    glFinish();
    gt_save_buffer("arrays", buf, W, H, 4, (size_t)W * 4, 1);
    glDisableClientState(GL_INDEX_ARRAY);
    array("disabled", f_arr);

    /* display lists: glIndex and glIndexMask are compiled (glClearIndex
     * too, but Mesa 22.3 replays the bits of its float as an integer:
     * gl_fastphong_only checks fastphong's) */
    list = glGenLists(1);
    glIndexf(1.0f);
    glIndexMask(0xffu);
    glClearIndex(0.0f);
    glNewList(list, GL_COMPILE);
    glIndexf(42.25f);
    glIndexMask(0x1234u);
    glIndexs(-5);
    glEndList();
    current("compiled, not run");
    masks("compiled, not run");
    glCallList(list);
    current("list run");
    masks("list run");
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glIndexi(77);
    glEndList();
    current("compile and execute");
    glIndexi(0);
    glCallList(list);
    current("list 2 run");
    gt_err("lists");

    /* attribute stacks */
    glIndexf(11.0f);
    glIndexMask(0xabu);
    glClearIndex(2.0f);
    glPushAttrib(GL_CURRENT_BIT);
    glIndexf(12.0f);
    glIndexMask(0xcdu);
    glClearIndex(3.0f);
    glPopAttrib();
    current("popped CURRENT");
    masks("popped CURRENT");
    glIndexMask(0xabu);
    glClearIndex(2.0f);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glIndexf(13.0f);
    glIndexMask(0xefu);
    glClearIndex(4.0f);
    glPopAttrib();
    current("popped COLOR_BUFFER");
    masks("popped COLOR_BUFFER");
    glIndexf(14.0f);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glIndexf(15.0f);
    glIndexMask(0x11u);
    glClearIndex(5.0f);
    glPopAttrib();
    current("popped ALL");
    masks("popped ALL");
    glIndexPointer(GL_SHORT, 2, ub_arr);
    glEnableClientState(GL_INDEX_ARRAY);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glIndexPointer(GL_FLOAT, 8, f_arr);
    glDisableClientState(GL_INDEX_ARRAY);
    array("pushed client", f_arr);
    glPopClientAttrib();
    array("popped client", ub_arr);
    glDisableClientState(GL_INDEX_ARRAY);
    gt_err("attrib");

    /* the picture: the same whatever the index state, clears included */
    glIndexMask(0);
    glClearIndex(5.0f);
    glIndexf(3.0f);
    scene();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glIndexMask(0x5u);
    scene();
    gt_err("scene");
    glFinish();
    gt_save_buffer("scene", buf, W, H, 4, (size_t)W * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
