/* gl_fog: fog with GL_LINEAR, GL_EXP and GL_EXP2 on a lit GLU sphere row,
 * a ground plane receding in perspective (the fog coordinate interpolated
 * perspective-correctly), flat and smooth triangles, lines and points; the
 * fog state's glGet* values and glFog's error codes. */
#include "gltest.h"
#include <GL/glu.h>

#define W 128
#define H 128

static void scene(void)
{
    static const float lpos[4] = { 1, 2, 3, 0 };
    GLUquadric *q = gluNewQuadric();
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 1.5, 4, 0, 0, -4, 0, 1, 0);
    glEnable(GL_DEPTH_TEST);
    /* ground: one big smooth quad from near to far */
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.9f, 0.2f); glVertex3f(-6, -1, 3);
    glColor3f(0.2f, 0.9f, 0.9f); glVertex3f(6, -1, 3);
    glColor3f(0.9f, 0.2f, 0.9f); glVertex3f(6, -1, -20);
    glColor3f(0.9f, 0.9f, 0.9f); glVertex3f(-6, -1, -20);
    glEnd();
    /* flat-shaded triangles at several depths */
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 4; i++) {
        float z = -2.0f - 4.0f * i;
        glColor3f(1, 0.3f * i, 0.2f); glVertex3f(-3.0f, 1.0f, z); glVertex3f(-2.0f, 1.0f, z);
        glVertex3f(-2.5f, 2.0f, z);
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
    /* lines and points receding */
    glBegin(GL_LINES);
    for (i = 0; i < 5; i++) {
        glColor3f(1, 1, 1); glVertex3f(2.0f + 0.3f * i, -0.9f, 2.0f);
        glColor3f(1, 0, 0); glVertex3f(2.0f + 0.3f * i, 1.5f, -15.0f);
    }
    glEnd();
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++) { glColor3f(0, 1, 0); glVertex3f(-1.5f + 0.1f * i, 2.2f, 1.0f - 1.5f * i); }
    glEnd();
    /* lit spheres in a row */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    for (i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(0.8f * i - 0.5f, 0, -1.0f - 3.5f * i);
        gluSphere(q, 0.7, 20, 14);
        glPopMatrix();
    }
    glDisable(GL_LIGHTING);
    gluDeleteQuadric(q);
}

int main(int argc, char **argv)
{
    static const float fogc[4] = { 0.5f, 0.6f, 0.7f, 1.0f };
    static const GLint fogci[4] = { 0x40000000, 0x20000000, 0x7fffffff, 0x7fffffff };
    unsigned char *buf;
    OSMesaContext ctx;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    glClearColor(0.1f, 0.1f, 0.1f, 1);

    /* defaults */
    gt_geti("fog", GL_FOG, 1);
    gt_geti("fog mode", GL_FOG_MODE, 1);
    gt_getf("fog density", GL_FOG_DENSITY, 1);
    gt_getf("fog start", GL_FOG_START, 1);
    gt_getf("fog end", GL_FOG_END, 1);
    gt_getf("fog color", GL_FOG_COLOR, 4);
    gt_err("defaults");

    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fogc);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 16.0f);
    scene();
    gt_geti("fog on", GL_FOG, 1);
    gt_geti("fog mode linear", GL_FOG_MODE, 1);
    gt_getf("fog start/end", GL_FOG_START, 1);
    gt_getf("fog end", GL_FOG_END, 1);
    gt_getf("fog color", GL_FOG_COLOR, 4);
    gt_geti("fog color int", GL_FOG_COLOR, 4);
    gt_err("linear");
    gt_save_read("linear", W, H);

    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.15f);
    glHint(GL_FOG_HINT, GL_NICEST);   /* accepted: fog is per pixel anyway */
    scene();
    gt_geti("fog hint nicest", GL_FOG_HINT, 1);
    gt_geti("fog mode exp", GL_FOG_MODE, 1);
    gt_getf("fog density", GL_FOG_DENSITY, 1);
    gt_err("exp");
    gt_save_read("exp", W, H);

    glFogf(GL_FOG_MODE, (float)GL_EXP2);
    glFogiv(GL_FOG_COLOR, fogci);
    glFogf(GL_FOG_DENSITY, 0.12f);
    glHint(GL_FOG_HINT, GL_FASTEST);
    scene();
    gt_geti("fog hint fastest", GL_FOG_HINT, 1);
    glHint(GL_FOG_HINT, GL_DONT_CARE);
    gt_geti("fog mode exp2", GL_FOG_MODE, 1);
    gt_getf("fog color from ints", GL_FOG_COLOR, 4);
    gt_err("exp2");
    gt_save_read("exp2", W, H);

    /* fog with blending: the fogged colour is blended */
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 1, 1, 0.5f);
    glBegin(GL_QUADS);
    glVertex3f(-2, -0.5f, 0); glVertex3f(2, -0.5f, 0); glVertex3f(2, 0.5f, -12); glVertex3f(-2, 0.5f, -12);
    glEnd();
    glDisable(GL_BLEND);
    gt_err("blend");
    gt_save_read("blend", W, H);

    /* errors: each call has no effect */
    glFogi(GL_FOG_MODE, GL_ZERO);
    gt_err("bad mode");
    glFogf(GL_FOG_DENSITY, -1.0f);
    gt_err("negative density");
    glFogf(GL_FOG_COLOR + 0x100, 1.0f);
    gt_err("bad pname");
    glBegin(GL_TRIANGLES);
    glFogf(GL_FOG_START, 5.0f);
    glEnd();
    gt_err("inside begin");
    gt_geti("fog mode after errors", GL_FOG_MODE, 1);
    gt_getf("fog density after errors", GL_FOG_DENSITY, 1);
    gt_getf("fog start after errors", GL_FOG_START, 1);
    glDisable(GL_FOG);
    gt_geti("fog off", GL_FOG, 1);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
