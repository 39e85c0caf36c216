/* gl_clip: user clip planes: two planes (one set under a rotated and
 * translated modelview, so its eye-space equation is transformed) cutting
 * a lit GLU sphere, smooth quads, a triangle strip, lines and points;
 * planes 6 and 7 beyond GL/gl.h's names; glGetClipPlane's eye-space
 * values, glIsEnabled, GL_MAX_CLIP_PLANES and the error codes. */
#include "gltest.h"
#include <GL/glu.h>

#define W 128
#define H 128

static void print_plane(const char *tag, GLenum p)
{
    GLdouble e[4];
    glGetClipPlane(p, e);
    printf("%s: %.5f %.5f %.5f %.5f\n", tag, e[0] + 0.0, e[1] + 0.0, e[2] + 0.0, e[3] + 0.0);
}

static void objects(void)
{
    static const float lpos[4] = { 1, 1, 2, 0 };
    GLUquadric *q = gluNewQuadric();
    int i;
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex3f(-1.8f, -1.8f, -1);
    glColor3f(0, 1, 0); glVertex3f(-0.2f, -1.8f, -1);
    glColor3f(0, 0, 1); glVertex3f(-0.2f, -0.2f, -1);
    glColor3f(1, 1, 0); glVertex3f(-1.8f, -0.2f, -1);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 8; i++) {
        glColor3f(0.1f * i, 1 - 0.1f * i, 0.5f);
        glVertex3f(0.2f + 0.22f * (i >> 1), (i & 1) ? -0.2f : -1.8f, -1);
    }
    glEnd();
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        glColor3f(1, 1, 1); glVertex3f(-1.9f, 0.2f + 0.08f * i, -0.5f);
        glColor3f(1, 0, 1); glVertex3f(1.9f, 1.6f - 0.15f * i, -0.5f);
    }
    glEnd();
    glBegin(GL_POINTS);
    for (i = 0; i < 30; i++) { glColor3f(0, 1, 1); glVertex3f(-1.9f + 0.13f * i, 1.6f, -0.5f); }
    glEnd();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glPushMatrix();
    glTranslatef(1.0f, 1.0f, -1.0f);
    gluSphere(q, 0.75, 24, 16);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    gluDeleteQuadric(q);
}

int main(int argc, char **argv)
{
    static const GLdouble p0[4] = { 1, 0.3, 0, 0.1 };
    static const GLdouble p1[4] = { 0, -1, 0.2, 0.9 };
    static const GLdouble p6[4] = { -1, -1, 0, 1.6 };
    static const GLdouble p7[4] = { 1, -1, 0, 1.4 };
    unsigned char *buf;
    OSMesaContext ctx;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3);

    gt_geti("max clip planes", GL_MAX_CLIP_PLANES, 1);
    print_plane("plane 0 default", GL_CLIP_PLANE0);
    gt_geti("plane 0 enabled", GL_CLIP_PLANE0, 1);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClipPlane(GL_CLIP_PLANE0, p0);
    glPushMatrix();
    glRotatef(30, 0, 0, 1);
    glTranslatef(0.2f, 0.1f, 0.5f);
    glClipPlane(GL_CLIP_PLANE1, p1);   /* transformed by this modelview */
    glPopMatrix();
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    objects();
    print_plane("plane 0", GL_CLIP_PLANE0);
    print_plane("plane 1", GL_CLIP_PLANE1);
    gt_geti("plane 1 enabled", GL_CLIP_PLANE1, 1);
    printf("plane 1 is enabled: %d\n", glIsEnabled(GL_CLIP_PLANE1));
    gt_err("two planes");
    gt_save_read("two", W, H);

    /* planes 6 and 7 only: a wedge */
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClipPlane(GL_CLIP_PLANE0 + 6, p6);
    glClipPlane(GL_CLIP_PLANE0 + 7, p7);
    glEnable(GL_CLIP_PLANE0 + 6);
    glEnable(GL_CLIP_PLANE0 + 7);
    objects();
    print_plane("plane 7", GL_CLIP_PLANE0 + 7);
    gt_err("planes 6 7");
    gt_save_read("wedge", W, H);
    glDisable(GL_CLIP_PLANE0 + 6);
    glDisable(GL_CLIP_PLANE0 + 7);

    /* errors */
    glClipPlane(GL_CLIP_PLANE0 + 8, p0);
    gt_err("bad plane");
    glGetClipPlane(GL_CLIP_PLANE0 - 1, (GLdouble *)buf);
    gt_err("bad get plane");
    glEnable(GL_CLIP_PLANE0 + 8);
    gt_err("bad enable");
    glBegin(GL_TRIANGLES);
    glClipPlane(GL_CLIP_PLANE2, p0);
    glEnd();
    gt_err("inside begin");
    print_plane("plane 2 untouched", GL_CLIP_PLANE2);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
