/* gl_polymode: glPolygonMode GL_LINE and GL_POINT per face: quads (no
 * diagonal), a polygon (no inner edges), triangles, a strip and a fan,
 * smooth and flat, with front LINE / back POINT and culling; a lit GLU
 * sphere in line mode with two-sided lighting; GL_POLYGON_MODE values and
 * the error codes. */
#include "gltest.h"
#include <GL/glu.h>
#include <math.h>

#define W 128
#define H 128

static void shapes(void)
{
    int i;
    glBegin(GL_QUADS);   /* front (CCW) and back (CW) */
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 0); glVertex2f(-0.5f, -0.9f);
    glColor3f(0, 0, 1); glVertex2f(-0.5f, -0.5f);
    glColor3f(1, 1, 0); glVertex2f(-0.9f, -0.5f);
    glColor3f(1, 0, 1); glVertex2f(-0.4f, -0.9f);
    glColor3f(0, 1, 1); glVertex2f(-0.4f, -0.5f);
    glColor3f(1, 1, 1); glVertex2f(0.0f, -0.5f);
    glColor3f(1, 0.5f, 0); glVertex2f(0.0f, -0.9f);
    glEnd();
    glBegin(GL_POLYGON);   /* a hexagon */
    for (i = 0; i < 6; i++) {
        double a = i * 3.14159265 / 3.0;
        glColor3f(0.5f + 0.5f * (float)cos(a), 0.5f + 0.5f * (float)sin(a), 0.5f);
        glVertex2f(0.5f + 0.35f * (float)cos(a), -0.6f + 0.3f * (float)sin(a));
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex2f(-0.9f, -0.3f);
    glColor3f(0, 1, 1); glVertex2f(-0.5f, -0.3f);
    glColor3f(1, 0, 1); glVertex2f(-0.7f, 0.1f);
    glColor3f(1, 1, 0); glVertex2f(-0.4f, -0.3f);   /* back facing */
    glColor3f(0, 1, 1); glVertex2f(-0.2f, 0.1f);
    glColor3f(1, 0, 1); glVertex2f(0.0f, -0.3f);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 8; i++) {
        glColor3f(0.12f * i, 1 - 0.12f * i, 0.6f);
        glVertex2f(0.1f + 0.11f * (i >> 1), (i & 1) ? 0.1f : -0.3f);
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1); glVertex2f(-0.6f, 0.55f);
    for (i = 0; i < 6; i++) {
        double a = i * 0.5;
        glColor3f(0.2f * i, 0.3f, 1 - 0.15f * i);
        glVertex2f(-0.6f + 0.35f * (float)cos(a), 0.55f + 0.35f * (float)sin(a));
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 6; i++) {
        glColor3f(1, 0.15f * i, 0.2f);
        glVertex2f(0.1f + 0.15f * i, 0.3f);
        glVertex2f(0.1f + 0.15f * i, 0.8f - 0.04f * i);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const float lpos[4] = { 1, 1, 2, 0 };
    static const float back[4] = { 0.9f, 0.3f, 0.2f, 1 };
    unsigned char *buf;
    OSMesaContext ctx;
    GLUquadric *q;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    gt_geti("polygon mode default", GL_POLYGON_MODE, 2);

    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    shapes();
    gt_geti("polygon mode line", GL_POLYGON_MODE, 2);
    gt_err("line");
    gt_save_read("line", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_BACK, GL_POINT);
    shapes();
    gt_geti("polygon mode line/point", GL_POLYGON_MODE, 2);
    gt_err("flat line/point");
    gt_save_read("flat_line_point", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    shapes();
    glEnable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glTranslatef(0.05f, 0.03f, 0);
    shapes();
    glLoadIdentity();
    glDisable(GL_CULL_FACE);
    gt_err("fill/line, culled points");
    gt_save_read("mixed", W, H);

    /* a lit sphere as lines; its back half (two-sided) in the back colour */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    q = gluNewQuadric();
    glPushMatrix();
    glRotatef(60, 1, 0.3f, 0);
    gluSphere(q, 0.8, 16, 10);
    glPopMatrix();
    gluDeleteQuadric(q);
    glDisable(GL_LIGHTING);
    gt_err("sphere");
    gt_save_read("sphere", W, H);

    glPolygonMode(GL_FRONT, GL_TRIANGLES);
    gt_err("bad mode");
    glPolygonMode(GL_LEFT, GL_LINE);
    gt_err("bad face");
    glBegin(GL_TRIANGLES);
    glPolygonMode(GL_FRONT, GL_FILL);
    glEnd();
    gt_err("inside begin");
    gt_geti("polygon mode after errors", GL_POLYGON_MODE, 2);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
