/* gl_badinput: GL error semantics on bad use, compared code for code with
 * Mesa: commands GL forbids between glBegin and glEnd, glEnd without
 * glBegin, nested glBegin, bad enums, bad values, matrix stack overflow and
 * underflow, list misuse, bad array and pixel-store arguments; afterwards
 * rendering still works. */
#include "gltest.h"

#define W 64
#define H 64
#define E(call) do { call; printf("%-48s 0x%04x\n", #call, glGetError()); } while (0)

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    int i;
    GLfloat f = 1;
    GLint iv[4];
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);

    /* between glBegin and glEnd */
    glBegin(GL_TRIANGLES);
    glEnable(GL_LIGHTING);
    glEnd();
    printf("enable inside begin: 0x%04x\n", glGetError());
    glBegin(GL_TRIANGLES);
    glMatrixMode(GL_PROJECTION);
    glEnd();
    printf("matrix mode inside begin: 0x%04x\n", glGetError());
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);
    glEnd();
    printf("begin inside begin: 0x%04x\n", glGetError());
    glBegin(GL_TRIANGLES);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnd();
    printf("clear inside begin: 0x%04x\n", glGetError());
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glNormal3f(0, 0, 1); glMaterialf(GL_FRONT, GL_SHININESS, 5);
    glTexCoord2f(0, 0);
    glEnd();
    printf("allowed inside begin: 0x%04x\n", glGetError());
    E(glEnd());
    E(glBegin(0x1234); glEnd());
    E(glPopMatrix());
    for (i = 0; i < 31; i++) glPushMatrix();
    printf("31 pushes: 0x%04x\n", glGetError());
    gt_geti("modelview depth", GL_MODELVIEW_STACK_DEPTH, 1);
    E(glPushMatrix());
    for (i = 0; i < 31; i++) glPopMatrix();
    E(glPopMatrix());
    glMatrixMode(GL_PROJECTION);
    E(glPushMatrix(); glPopMatrix(); glPopMatrix());
    glMatrixMode(GL_MODELVIEW);
    gt_geti("max modelview", GL_MAX_MODELVIEW_STACK_DEPTH, 1);

    /* enums */
    E(glEnable(0x1234));
    E(glDisable(0x1234));
    E(glIsEnabled(0x1234));
    E(glDepthFunc(0x1234));
    E(glShadeModel(0x1234));
    E(glCullFace(0x1234));
    E(glFrontFace(0x1234));
    E(glMatrixMode(0x1234));
    E(glLightfv(GL_LIGHT0 + 9, GL_DIFFUSE, &f));
    E(glLightfv(GL_LIGHT0, 0x1234, &f));
    E(glMaterialfv(0x1234, GL_DIFFUSE, &f));
    E(glColorMaterial(GL_FRONT, 0x1234));
    E(glLightModelf(0x1234, 1));
    E(glGetIntegerv(0x1234, iv));
    E(glHint(0x1234, GL_NICEST));
    E(glHint(GL_PERSPECTIVE_CORRECTION_HINT, 0x1234));
    E(glNewList(1, 0x1234));
    E(glDrawArrays(0x1234, 0, 3));
    E(glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, iv));
    E(glVertexPointer(3, GL_UNSIGNED_BYTE, 0, iv));
    E(glEnableClientState(0x1234));
    E(glPixelStorei(0x1234, 1));
    /* glReadPixels with a bad format: GL says INVALID_ENUM (fastphong),
     * Mesa 22.3 reports INVALID_OPERATION: not compared */
    E(glGetString(0x1234));
    E(glCallLists(1, 0x1234, iv));

    /* values */
    E(glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 200));
    E(glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 120));
    E(glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1));
    E(glMaterialf(GL_FRONT, GL_SHININESS, 200));
    E(glViewport(0, 0, -1, 10));
    E(glClear(0x12));
    E(glNewList(0, GL_COMPILE));
    E(glEndList());
    E(glGenLists(-1));
    E(glDeleteLists(1, -1));
    E(glDrawArrays(GL_TRIANGLES, 0, -1));
    E(glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_INT, iv));
    E(glVertexPointer(5, GL_FLOAT, 0, iv));
    E(glVertexPointer(3, GL_FLOAT, -4, iv));
    E(glColorPointer(2, GL_FLOAT, 0, iv));
    E(glPixelStorei(GL_PACK_ALIGNMENT, 3));
    E(glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, iv));
    E(glCallLists(-1, GL_UNSIGNED_BYTE, iv));
    E(glLineWidth(0));
    E(glPointSize(-1));

    /* lists: nested NewList, and state afterwards */
    glNewList(5, GL_COMPILE);
    E(glNewList(6, GL_COMPILE));
    glEndList();
    E(glCallList(5); glCallList(12345));

    /* still renders */
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glVertex2f(-0.5f, -0.5f); glVertex2f(0.5f, -0.5f); glVertex2f(0, 0.5f);
    glEnd();
    gt_err("render after errors");
    gt_save_read("after", W, H);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
