/* gl_primitives: every polygon primitive type, the glVertex/glColor
 * variants, glRect, flat and smooth shading, depth test and mask, culling
 * and front face, viewport and depth range; queries of that state. */
#include "gltest.h"

#define W 128
#define H 128

static void shapes(void)
{
    /* triangles: float, double, byte colours */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.95f, 0.55f);
    glColor3d(0, 1, 0); glVertex2d(-0.55, 0.55);
    glColor3ub(0, 0, 255); glVertex2i(-1, 1);
    glColor4f(1, 1, 0, 1); glVertex3f(-0.5f, 0.6f, 0.0f);
    glColor4ub(0, 255, 255, 255); glVertex3d(-0.1, 0.6, 0.0);
    glColor3s(32767, 0, 32767); glVertex4f(-0.3f, 0.95f, 0.0f, 1.0f);
    glEnd();
    /* strip and fan */
    glBegin(GL_TRIANGLE_STRIP);
    glColor3us(65535, 30000, 0); glVertex2f(0.0f, 0.55f);
    glColor3i(2147483647, 0, 1000000000); glVertex2f(0.0f, 0.95f);
    glColor3ui(0u, 4294967295u, 0u); glVertex2f(0.3f, 0.55f);
    glColor3b(127, 64, 0); glVertex2f(0.35f, 0.9f);
    glColor3f(0.2f, 0.4f, 0.8f); glVertex2f(0.6f, 0.6f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1); glVertex2f(0.8f, 0.75f);
    glColor3f(1, 0, 0); glVertex2f(0.95f, 0.75f);
    glColor3f(0, 1, 0); glVertex2f(0.8f, 0.95f);
    glColor3f(0, 0, 1); glVertex2f(0.65f, 0.75f);
    glColor3f(1, 0, 1); glVertex2f(0.8f, 0.55f);
    glEnd();
    /* quads, quad strip, polygon */
    glBegin(GL_QUADS);
    glColor3f(1, 0.5f, 0); glVertex2f(-0.95f, -0.1f);
    glColor3f(0, 0.5f, 1); glVertex2f(-0.55f, -0.1f);
    glColor3f(0.5f, 1, 0); glVertex2f(-0.55f, 0.4f);
    glColor3f(1, 1, 1); glVertex2f(-0.95f, 0.4f);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    glColor3f(1, 0, 0); glVertex2s(0, 0);
    glColor3f(0, 1, 0); glVertex2f(-0.4f, 0.4f);
    glColor3f(0, 0, 1); glVertex2f(-0.1f, 0.0f);
    glColor3f(1, 1, 0); glVertex2f(-0.1f, 0.4f);
    glColor3f(0, 1, 1); glVertex2f(0.2f, -0.05f);
    glColor3f(1, 0, 1); glVertex2f(0.25f, 0.45f);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(0.9f, 0.2f, 0.1f); glVertex2f(0.4f, 0.0f);
    glColor3f(0.1f, 0.9f, 0.2f); glVertex2f(0.8f, 0.05f);
    glColor3f(0.2f, 0.1f, 0.9f); glVertex2f(0.95f, 0.3f);
    glColor3f(0.9f, 0.9f, 0.1f); glVertex2f(0.7f, 0.45f);
    glColor3f(0.1f, 0.9f, 0.9f); glVertex2f(0.35f, 0.3f);
    glEnd();
    /* rectangles and vector forms */
    {
        const GLfloat c[4] = { 0.3f, 0.6f, 0.9f, 1 }, v1[2] = { -0.9f, -0.9f }, v2[2] = { -0.5f, -0.5f };
        const GLint i1[2] = { 0, 0 }, i2[2] = { 1, 1 };
        const GLdouble dv[3] = { 0.6, -0.2, 0.0 };
        glColor4fv(c);
        glRectfv(v1, v2);
        glColor3f(0.8f, 0.3f, 0.1f);
        glPushMatrix();
        glScalef(0.3f, 0.3f, 1);
        glTranslatef(-1, -3, 0);
        glRectiv(i1, i2);
        glPopMatrix();
        glColor3f(0.1f, 0.8f, 0.3f);
        glRectd(0.05, -0.9, 0.35, -0.6);
        glBegin(GL_TRIANGLES);
        glColor3f(1, 1, 1); glVertex3dv(dv);
        glColor3f(0, 0, 0); glVertex2f(0.95f, -0.2f);
        glColor3f(1, 0, 0); glVertex2f(0.8f, -0.5f);
        glEnd();
    }
}

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    gt_geti("viewport", GL_VIEWPORT, 4);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    shapes();
    gt_err("smooth");
    gt_save_read("smooth", W, H);

    glShadeModel(GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT);
    shapes();
    gt_err("flat");
    gt_geti("shade model", GL_SHADE_MODEL, 1);
    gt_save_read("flat", W, H);
    glShadeModel(GL_SMOOTH);

    /* depth: interpenetrating quads, LESS then GREATER, mask off */
    glEnable(GL_DEPTH_TEST);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex3f(-0.9f, -0.9f, -0.5f); glVertex3f(0.9f, -0.9f, -0.5f);
    glVertex3f(0.9f, 0.9f, 0.5f); glVertex3f(-0.9f, 0.9f, 0.5f);
    glColor3f(0, 1, 0);
    glVertex3f(-0.9f, -0.9f, 0.5f); glVertex3f(0.9f, -0.9f, 0.5f);
    glVertex3f(0.9f, 0.9f, -0.5f); glVertex3f(-0.9f, 0.9f, -0.5f);
    glEnd();
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    glBegin(GL_TRIANGLES);
    glColor3f(0, 0, 1);
    glVertex3f(-0.5f, -0.5f, 0.0f); glVertex3f(0.5f, -0.5f, 0.0f); glVertex3f(0.0f, 0.5f, 0.0f);
    glEnd();
    gt_geti("depth func", GL_DEPTH_FUNC, 1);
    gt_geti("depth mask", GL_DEPTH_WRITEMASK, 1);
    gt_geti("depth test", GL_DEPTH_TEST, 1);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    glDepthRange(0.2, 0.8);
    gt_getf("depth range", GL_DEPTH_RANGE, 2);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex3f(-0.9f, 0.6f, 0.9f); glVertex3f(-0.3f, 0.6f, 0.9f); glVertex3f(-0.6f, 0.95f, 0.9f);
    glEnd();
    gt_err("depth");
    gt_save_read("depth", W, H);
    glDepthRange(0, 1);
    glDisable(GL_DEPTH_TEST);

    /* culling and winding; a smaller viewport */
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(8, 16, 100, 90);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW);
    shapes();
    glCullFace(GL_FRONT);
    glFrontFace(GL_CCW);
    glPushMatrix();
    glRotatef(180, 0, 1, 0);
    shapes();
    glPopMatrix();
    gt_geti("cull", GL_CULL_FACE_MODE, 1);
    gt_geti("front", GL_FRONT_FACE, 1);
    gt_geti("viewport2", GL_VIEWPORT, 4);
    gt_err("cull");
    gt_save_read("cull", W, H);
    glFinish();
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
