/* gl_arrays_lists: vertex arrays (glDrawArrays, glDrawElements,
 * glArrayElement, glInterleavedArrays, byte/short/double types), display
 * lists (GL_COMPILE, GL_COMPILE_AND_EXECUTE, nested, glCallLists with a
 * list base, glGenLists/glIsList/glDeleteLists, lists holding lighting and
 * matrix state) and a GLU-tessellated concave polygon with a hole. */
#include "gltest.h"
#include <GL/glu.h>

#define W 128
#define H 128

#ifndef CALLBACK
#define CALLBACK
#endif

static void CALLBACK tess_vertex(void *d) { glVertex3dv((const GLdouble *)d); }
static void CALLBACK tess_begin(GLenum m) { glBegin(m); }
static void CALLBACK tess_end(void) { glEnd(); }

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    GLuint base, l;
    static const GLfloat pos[] = { -0.9f, -0.9f, -0.1f, -0.9f, -0.5f, -0.2f, -0.9f, 0.1f };
    static const GLubyte col[] = { 255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255 };
    static const GLshort spos[] = { 10, 10, 60, 10, 60, 60, 10, 60 };
    static const GLdouble dcol[] = { 1, 0.5, 0, 0, 0.5, 1, 0.5, 1, 0, 1, 1, 1 };
    static const GLubyte idx[] = { 0, 1, 2, 0, 2, 3 };
    static const GLushort sidx[] = { 3, 2, 1 };
    static const GLfloat inter[] = {  /* GL_C3F_V3F */
        1, 0, 0, 0.1f, -0.9f, 0,   0, 1, 0, 0.9f, -0.9f, 0,   0, 0, 1, 0.5f, -0.1f, 0 };
    static const GLbyte nrm[] = { 0, 0, 127, 0, 0, 127, 0, 0, 127, 0, 0, 127 };
    static GLdouble contour[][3] = { { 0.1, 0.1, 0 }, { 0.9, 0.1, 0 }, { 0.9, 0.9, 0 },
                                     { 0.5, 0.4, 0 }, { 0.1, 0.9, 0 } };
    static GLdouble hole[][3] = { { 0.6, 0.2, 0 }, { 0.6, 0.35, 0 }, { 0.8, 0.35, 0 }, { 0.8, 0.2, 0 } };
    int i;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    /* arrays */
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    glDrawArrays(GL_QUADS, 0, 4);
    glPushMatrix();
    glTranslatef(0.9f, 0, 0);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx);
    glColorPointer(3, GL_DOUBLE, 0, dcol);
    glTranslatef(-0.45f, 0.45f, 0);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, sidx);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-1, 0, 0);
    glScalef(1.0f / 128, 1.0f / 128, 1);
    glVertexPointer(2, GL_SHORT, 0, spos);
    glBegin(GL_TRIANGLE_FAN);
    for (i = 0; i < 4; i++) glArrayElement(i);
    glEnd();
    glPopMatrix();
    gt_geti("vertex array", GL_VERTEX_ARRAY, 1);
    gt_geti("color array size type", GL_COLOR_ARRAY_SIZE, 1);
    gt_geti("color array type", GL_COLOR_ARRAY_TYPE, 1);
    glDisableClientState(GL_COLOR_ARRAY);
    glInterleavedArrays(GL_C3F_V3F, 0, inter);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    gt_geti("color array after interleaved", GL_COLOR_ARRAY, 1);
    gt_geti("vertex stride", GL_VERTEX_ARRAY_STRIDE, 1);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    gt_err("arrays");
    gt_save_read("arrays", W, H);

    /* lists */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    base = glGenLists(4);
    printf("genlists nonzero: %d\n", base != 0);
    printf("islist: %d %d\n", glIsList(base), glIsList(base + 1000));
    glNewList(base, GL_COMPILE);              /* a lit, coloured triangle */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0); glVertex2f(-0.2f, -0.2f);
    glColor3f(0, 0.5f, 1); glVertex2f(0.2f, -0.2f);
    glColor3f(0.5f, 1, 0); glVertex2f(0.0f, 0.2f);
    glEnd();
    glEndList();
    gt_geti("list index after", GL_LIST_INDEX, 1);
    glNewList(base + 1, GL_COMPILE_AND_EXECUTE);   /* nested, with a matrix */
    glPushMatrix();
    glTranslatef(-0.6f, 0.6f, 0);
    glCallList(base);
    glPopMatrix();
    glEndList();
    glNewList(base + 2, GL_COMPILE);          /* vertex arrays compiled by value */
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColor3f(0.7f, 0.7f, 0.2f);
    glPushMatrix();
    glTranslatef(1.2f, 1.2f, 0);
    glScalef(0.5f, 0.5f, 1);
    glDrawArrays(GL_QUADS, 0, 4);
    glPopMatrix();
    glEndList();
    glDisableClientState(GL_VERTEX_ARRAY);
    glNewList(base + 3, GL_COMPILE);          /* lighting state in a list */
    {
        const GLfloat lp[4] = { 0, 0, 1, 0 }, md[4] = { 0.9f, 0.2f, 0.6f, 1 };
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, lp);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, md);
        glNormal3f(0.3f, 0.3f, 0.9f);
        glRectf(0.3f, -0.9f, 0.9f, -0.3f);
        glDisable(GL_LIGHTING);
    }
    glEndList();
    {
        GLubyte names[3] = { 0, 2, 3 };
        glTranslatef(0.5f, 0, 0);
        glListBase(base);
        glCallLists(3, GL_UNSIGNED_BYTE, names);
        glLoadIdentity();
    }
    gt_geti("lighting after list", GL_LIGHTING, 1);
    gt_geti("list base", GL_LIST_BASE, 1);
    l = base + 1;
    glDeleteLists(l, 1);
    printf("deleted islist: %d\n", glIsList(l));
    glCallList(l);                           /* deleted: nothing */
    gt_err("lists");
    gt_save_read("lists", W, H);
    glDeleteLists(base, 4);

    /* GLU tessellator: concave contour with a hole */
    {
        GLUtesselator *t = gluNewTess();
        glClear(GL_COLOR_BUFFER_BIT);
        gluTessCallback(t, GLU_TESS_BEGIN, (void (CALLBACK *)(void))tess_begin);
        gluTessCallback(t, GLU_TESS_VERTEX, (void (CALLBACK *)(void))tess_vertex);
        gluTessCallback(t, GLU_TESS_END, (void (CALLBACK *)(void))tess_end);
        glColor3f(0.3f, 0.8f, 0.9f);
        glTranslatef(-0.5f, -0.5f, 0);
        gluTessBeginPolygon(t, NULL);
        gluTessBeginContour(t);
        for (i = 0; i < 5; i++) gluTessVertex(t, contour[i], contour[i]);
        gluTessEndContour(t);
        gluTessBeginContour(t);
        for (i = 0; i < 4; i++) gluTessVertex(t, hole[i], hole[i]);
        gluTessEndContour(t);
        gluTessEndPolygon(t);
        gluDeleteTess(t);
        glLoadIdentity();
        gt_err("tess");
        gt_save_read("tess", W, H);
    }
    (void)nrm;
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
