/* gl_edgeflag: edge flags (GL 1.1 sec. 2.6.2) with glPolygonMode GL_LINE
 * and GL_POINT: glEdgeFlag per vertex of triangles, quads and a polygon
 * (smooth and flat), strips and fans, the
 * edge flag array (glEdgeFlagPointer with and without a stride, through
 * glDrawArrays, glDrawElements and glArrayElement), a display list, a GLU
 * tessellation with an edge flag callback (the outline only), polygons
 * crossing the near plane and a user clip plane, and GL_FILL (flags change
 * nothing); the edge flag state read back with glGet, glIsEnabled,
 * glGetPointerv and the attribute stacks. */
#include "gltest.h"
#include <GL/glu.h>
#include <math.h>

#define W 128
#define H 128

/* independent primitives with some edges hidden */
static void flagged(void)
{
    int i;
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glEdgeFlag(GL_TRUE); glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 0); glEdgeFlag(GL_FALSE); glVertex2f(-0.5f, -0.9f);
    glColor3f(0, 0, 1); glEdgeFlag(GL_TRUE); glVertex2f(-0.7f, -0.5f);
    glColor3f(1, 1, 0); glEdgeFlag(GL_FALSE); glVertex2f(-0.4f, -0.9f);
    glColor3f(0, 1, 1); glVertex2f(0.0f, -0.9f);
    glColor3f(1, 0, 1); glEdgeFlag(GL_TRUE); glVertex2f(-0.2f, -0.5f);
    glEnd();
    glBegin(GL_QUADS);   /* front, then back facing */
    glColor3f(1, 0.5f, 0); glEdgeFlag(GL_TRUE); glVertex2f(0.1f, -0.9f);
    glColor3f(0, 1, 0.5f); glEdgeFlag(GL_FALSE); glVertex2f(0.5f, -0.9f);
    glColor3f(0.5f, 0, 1); glEdgeFlag(GL_TRUE); glVertex2f(0.5f, -0.5f);
    glColor3f(1, 1, 1); glVertex2f(0.1f, -0.5f);
    glColor3f(1, 0, 0); glEdgeFlag(GL_FALSE); glVertex2f(0.55f, -0.9f);
    glColor3f(0, 1, 0); glVertex2f(0.55f, -0.5f);
    glColor3f(0, 0, 1); glEdgeFlag(GL_TRUE); glVertex2f(0.9f, -0.5f);
    glColor3f(1, 1, 0); glEdgeFlag(GL_FALSE); glVertex2f(0.9f, -0.9f);
    glEnd();
    glEdgeFlag(GL_TRUE);
    glBegin(GL_POLYGON);   /* a heptagon, every other edge hidden */
    for (i = 0; i < 7; i++) {
        double a = i * 2 * 3.14159265 / 7.0;
        glEdgeFlag(i & 1 ? GL_FALSE : GL_TRUE);
        glColor3f(0.5f + 0.5f * (float)cos(a), 0.5f + 0.5f * (float)sin(a), 0.4f);
        glVertex2f(-0.5f + 0.35f * (float)cos(a), -0.05f + 0.35f * (float)sin(a));
    }
    glEnd();
    /* a polygon begun with the flag off, its last edge (closing) shown */
    glEdgeFlag(GL_FALSE);
    glBegin(GL_POLYGON);
    glColor3f(1, 1, 0); glVertex2f(0.1f, -0.35f);
    glColor3f(0, 1, 1); glVertex2f(0.5f, -0.35f);
    glColor3f(1, 0, 1); glVertex2f(0.6f, -0.05f);
    glColor3f(1, 1, 1); glEdgeFlag(GL_TRUE); glVertex2f(0.3f, 0.2f);
    glEnd();
    /* a rectangle with the flag off: nothing of it in line mode */
    glEdgeFlag(GL_FALSE);
    glColor3f(1, 1, 1);
    glRectf(0.65f, -0.35f, 0.9f, -0.1f);
    /* strips and fans: GL ignores the flag, llvmpipe does not (its
     * decomposition keeps every vertex's flag); drawn with the flag on
     * here, gl_fastphong_only checks that the flag off changes nothing */
    glEdgeFlag(GL_TRUE);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 6; i++) {
        glColor3f(0.15f * i, 1 - 0.15f * i, 0.6f);
        glVertex2f(-0.9f + 0.15f * (i >> 1), (i & 1) ? 0.8f : 0.4f);
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1); glVertex2f(-0.1f, 0.6f);
    for (i = 0; i < 5; i++) {
        double a = i * 0.6;
        glColor3f(0.2f * i, 0.3f, 1 - 0.15f * i);
        glVertex2f(-0.1f + 0.3f * (float)cos(a), 0.6f + 0.3f * (float)sin(a));
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 4; i++) {
        glColor3f(1, 0.2f * i, 0.2f);
        glVertex2f(0.35f + 0.18f * i, 0.4f);
        glVertex2f(0.35f + 0.18f * i, 0.85f);
    }
    glEnd();
    glEdgeFlag(GL_TRUE);
}

static const GLfloat avtx[] = {
    -0.9f, -0.9f, -0.4f, -0.9f, -0.65f, -0.4f,      /* triangle: DrawArrays */
    0.0f, -0.9f, 0.5f, -0.9f, 0.5f, -0.4f, 0.0f, -0.4f,   /* quad: DrawElements */
    -0.5f, 0.1f, 0.0f, 0.0f, 0.1f, 0.4f, -0.3f, 0.7f, -0.7f, 0.5f,   /* polygon: ArrayElement */
};
static const GLfloat acol[] = {
    1, 0, 0, 0, 1, 0, 0, 0, 1,
    1, 1, 0, 0, 1, 1, 1, 0, 1, 1, 1, 1,
    1, 0.5f, 0, 0, 1, 0.5f, 0.5f, 0, 1, 1, 1, 1, 0.5f, 0.5f, 0.5f,
};
static const GLboolean aedge[] = { 1, 0, 1, 0, 1, 1, 0, 1, 0, 1, 1, 0 };
/* the same flags two bytes apart */
static const GLboolean aedge2[] = { 1, 9, 0, 9, 1, 9, 0, 9, 1, 9, 1, 9, 0, 9, 1, 9,
                                    0, 9, 1, 9, 1, 9, 0, 9 };

static void arrays(int stride)
{
    static const GLubyte quad[] = { 3, 4, 5, 6 };
    int i;
    glVertexPointer(2, GL_FLOAT, 0, avtx);
    glColorPointer(3, GL_FLOAT, 0, acol);
    glEdgeFlagPointer(stride, stride ? aedge2 : aedge);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, quad);
    glBegin(GL_POLYGON);
    for (i = 7; i < 12; i++) glArrayElement(i);
    glEnd();
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glTranslatef(0.0f, 0.0f, 0.0f);
    /* without the array: the current flag (still GL_TRUE) */
    glPushMatrix();
    glTranslatef(1.0f, 1.0f, 0);
    glScalef(0.5f, 0.5f, 1);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glPopMatrix();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
}

static void GLAPIENTRY tess_vertex(void *data)
{
    const GLdouble *v = (const GLdouble *)data;
    glColor3d(0.5 + 0.5 * v[0], 0.5 + 0.5 * v[1], 0.8);
    glVertex3dv(v);
}

/* a concave star tessellated by GLU, its edge flags from the tessellator */
static void star(void)
{
    static GLdouble p[10][3];
    GLUtesselator *t = gluNewTess();
    int i;
    for (i = 0; i < 10; i++) {
        double a = i * 3.14159265 / 5.0, r = (i & 1) ? 0.3 : 0.8;
        p[i][0] = r * cos(a); p[i][1] = r * sin(a); p[i][2] = 0;
    }
    gluTessCallback(t, GLU_TESS_BEGIN, (void (GLAPIENTRY *)(void))glBegin);
    gluTessCallback(t, GLU_TESS_END, (void (GLAPIENTRY *)(void))glEnd);
    gluTessCallback(t, GLU_TESS_VERTEX, (void (GLAPIENTRY *)(void))tess_vertex);
    gluTessCallback(t, GLU_TESS_EDGE_FLAG, (void (GLAPIENTRY *)(void))glEdgeFlag);
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    for (i = 0; i < 10; i++) gluTessVertex(t, p[i], p[i]);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    gluDeleteTess(t);
    glEdgeFlag(GL_TRUE);
}

/* polygons crossing the near plane and a user clip plane: the edge
 * clipping creates along the near plane is not drawn, the one along the
 * user plane is; as points, the vertices where a polygon comes back in
 * (lib/polymode.c, as llvmpipe) */
static void clipped(void)
{
    static const GLdouble plane[4] = { -1, -0.3, 0, 0.35 };
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glBegin(GL_TRIANGLES);   /* a vertex in front of the near plane */
    glColor3f(1, 0, 0); glVertex3f(-1.5f, -1.5f, -4);
    glColor3f(0, 1, 0); glEdgeFlag(GL_FALSE); glVertex3f(-0.2f, -1.5f, -4);
    glColor3f(0, 0, 1); glEdgeFlag(GL_TRUE); glVertex3f(-0.6f, -0.2f, -0.5f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1, 1, 0); glVertex3f(0.2f, -1.5f, -4);
    glColor3f(0, 1, 1); glVertex3f(1.5f, -1.5f, -4);
    glColor3f(1, 0, 1); glEdgeFlag(GL_FALSE); glVertex3f(1.5f, 1.0f, -0.5f);
    glColor3f(1, 1, 1); glEdgeFlag(GL_TRUE); glVertex3f(0.2f, 1.0f, -0.5f);
    glEnd();
    glLoadIdentity();
    glTranslatef(0, 0, -3);
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glBegin(GL_POLYGON);
    glColor3f(1, 0.5f, 0); glVertex2f(-1.2f, 0.1f);
    glColor3f(0, 1, 0.5f); glVertex2f(0.8f, 0.1f);
    glColor3f(0.5f, 0, 1); glEdgeFlag(GL_FALSE); glVertex2f(0.8f, 1.2f);
    glColor3f(1, 1, 1); glEdgeFlag(GL_TRUE); glVertex2f(-1.2f, 1.2f);
    glEnd();
    glBegin(GL_TRIANGLES);   /* with a hidden edge crossing the plane */
    glColor3f(0, 1, 1); glEdgeFlag(GL_FALSE); glVertex2f(-0.4f, -1.3f);
    glColor3f(1, 1, 0); glEdgeFlag(GL_TRUE); glVertex2f(1.3f, -1.0f);
    glColor3f(1, 0, 1); glVertex2f(-0.2f, -0.3f);
    glEnd();
    glDisable(GL_CLIP_PLANE0);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    GLuint list;
    GLboolean b = 7;
    void *ptr = NULL;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    gt_geti("edge flag default", GL_EDGE_FLAG, 1);
    gt_geti("edge flag array default", GL_EDGE_FLAG_ARRAY, 1);

    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    flagged();
    gt_err("line");
    gt_save_read("line", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_BACK, GL_POINT);
    flagged();
    glShadeModel(GL_SMOOTH);
    gt_err("flat line/point");
    gt_save_read("flat_line_point", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    flagged();
    gt_err("point");
    gt_save_read("point", W, H);

    /* GL_FILL: the flags draw nothing different */
    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    flagged();
    gt_err("fill");
    gt_save_read("fill", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    arrays(0);
    gt_geti("edge flag array stride", GL_EDGE_FLAG_ARRAY_STRIDE, 1);
    glGetPointerv(GL_EDGE_FLAG_ARRAY_POINTER, &ptr);
    printf("edge flag array pointer set: %d\n", ptr == (void *)aedge);
    glTranslatef(0.02f, 0.02f, 0);
    arrays(2);
    glLoadIdentity();
    gt_geti("edge flag array stride 2", GL_EDGE_FLAG_ARRAY_STRIDE, 1);
    gt_err("arrays");
    gt_save_read("arrays", W, H);

    /* array state: enables, the client attribute stack, InterleavedArrays */
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    printf("edge flag array enabled: %d\n", glIsEnabled(GL_EDGE_FLAG_ARRAY));
    glGetBooleanv(GL_EDGE_FLAG_ARRAY, &b);
    printf("edge flag array boolean: %d\n", b);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glEdgeFlagPointer(4, aedge2);
    glPopClientAttrib();
    gt_geti("edge flag array after pop", GL_EDGE_FLAG_ARRAY, 1);
    gt_geti("edge flag array stride after pop", GL_EDGE_FLAG_ARRAY_STRIDE, 1);
    glInterleavedArrays(GL_C3F_V3F, 0, acol);
    gt_geti("edge flag array after interleaved", GL_EDGE_FLAG_ARRAY, 1);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glEdgeFlagPointer(-1, aedge);
    gt_err("negative stride");

    /* current flag: glGet, glEdgeFlagv, the attribute stack */
    glEdgeFlag(GL_FALSE);
    gt_geti("edge flag off", GL_EDGE_FLAG, 1);
    glGetBooleanv(GL_EDGE_FLAG, &b);
    printf("edge flag boolean: %d\n", b);
    glPushAttrib(GL_CURRENT_BIT);
    b = GL_TRUE;
    glEdgeFlagv(&b);
    gt_geti("edge flag v", GL_EDGE_FLAG, 1);
    glPopAttrib();
    gt_geti("edge flag popped", GL_EDGE_FLAG, 1);
    glEdgeFlag(GL_TRUE);
    gt_err("state");

    /* a display list: compiled flags, the current flag kept by GL_COMPILE */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    flagged();
    glEdgeFlag(GL_FALSE);
    glEndList();
    gt_geti("edge flag after compile", GL_EDGE_FLAG, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPushMatrix();
    glTranslatef(0.03f, 0.02f, 0);
    glCallList(list);
    glPopMatrix();
    gt_geti("edge flag after call", GL_EDGE_FLAG, 1);
    glEdgeFlag(GL_TRUE);
    glDeleteLists(list, 1);
    gt_err("list");
    gt_save_read("list", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    star();
    gt_err("tess");
    gt_save_read("tess", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    clipped();
    gt_err("clip line");
    gt_save_read("clip_line", W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    clipped();
    gt_err("clip point");
    gt_save_read("clip_point", W, H);

    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
