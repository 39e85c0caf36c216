/* gl_attrib: glPushAttrib/glPopAttrib of the groups fastphong keeps
 * (enable, current, polygon, lighting, fog, depth, viewport, transform,
 * colour buffer, hint, scissor, list), by all bits and by single bits; the
 * glGet* values after each pop, a picture drawn with the restored state,
 * glPushClientAttrib, and stack overflow and underflow. */
#include "gltest.h"

#define W 96
#define H 96

static void dump(const char *tag)
{
    printf("-- %s\n", tag);
    gt_geti("lighting fog depth blend cull scissor", GL_LIGHTING, 1);
    gt_geti("fog", GL_FOG, 1);
    gt_geti("depth test", GL_DEPTH_TEST, 1);
    gt_geti("blend", GL_BLEND, 1);
    gt_geti("cull", GL_CULL_FACE, 1);
    gt_geti("scissor test", GL_SCISSOR_TEST, 1);
    gt_geti("clip plane 0", GL_CLIP_PLANE0, 1);
    gt_geti("light 1", GL_LIGHT1, 1);
    gt_geti("depth func", GL_DEPTH_FUNC, 1);
    gt_geti("depth mask", GL_DEPTH_WRITEMASK, 1);
    gt_geti("viewport", GL_VIEWPORT, 4);
    gt_geti("scissor box", GL_SCISSOR_BOX, 4);
    gt_geti("blend func", GL_BLEND_SRC, 1);
    gt_geti("polygon mode", GL_POLYGON_MODE, 2);
    gt_geti("cull face", GL_CULL_FACE_MODE, 1);
    gt_geti("shade model", GL_SHADE_MODEL, 1);
    gt_geti("matrix mode", GL_MATRIX_MODE, 1);
    gt_geti("fog mode", GL_FOG_MODE, 1);
    gt_getf("fog end", GL_FOG_END, 1);
    gt_getf("current color", GL_CURRENT_COLOR, 4);
    gt_getf("clear color", GL_COLOR_CLEAR_VALUE, 4);
    gt_getf("light model ambient", GL_LIGHT_MODEL_AMBIENT, 4);
    gt_geti("attrib depth", GL_ATTRIB_STACK_DEPTH, 1);
    gt_geti("list base", GL_LIST_BASE, 1);
    {
        GLfloat v[4];
        GLdouble e[4];
        glGetLightfv(GL_LIGHT0, GL_POSITION, v);
        printf("light 0 position: %g %g %g %g\n", v[0], v[1], v[2], v[3]);
        glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
        printf("front diffuse: %g %g %g %g\n", v[0], v[1], v[2], v[3]);
        glGetClipPlane(GL_CLIP_PLANE0, e);
        printf("clip plane 0: %g %g %g %g\n", e[0], e[1], e[2], e[3]);
    }
    gt_err(tag);
}

static void draw(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex3f(-0.8f, -0.8f, -0.5f); glVertex3f(0.8f, -0.7f, 0.2f); glVertex3f(0.1f, 0.9f, 0);
    glColor3f(0.2f, 0.9f, 0.3f);
    glVertex3f(-0.9f, 0.5f, 0.3f); glVertex3f(-0.2f, -0.9f, 0.3f); glVertex3f(0.9f, 0.6f, -0.2f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const float lpos[4] = { 0, 0, 1, 0 }, red[4] = { 1, 0.2f, 0.1f, 1 };
    static const float amb[4] = { 0.5f, 0.1f, 0.1f, 1 }, fogc[4] = { 1, 1, 1, 1 };
    static const GLdouble plane[4] = { 1, 0, 0, 0.3 };
    unsigned char *buf;
    OSMesaContext ctx;
    GLint align;
    int i;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    gt_geti("max attrib depth", GL_MAX_ATTRIB_STACK_DEPTH, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glColor3f(0.8f, 0.8f, 0.2f);
    dump("initial");

    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glRotatef(40, 0, 1, 0);
    glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_END, 3); glFogfv(GL_FOG_COLOR, fogc);
    glDisable(GL_DEPTH_TEST); glDepthFunc(GL_GREATER); glDepthMask(GL_FALSE);
    glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE);
    glEnable(GL_CULL_FACE); glCullFace(GL_FRONT);
    glEnable(GL_SCISSOR_TEST); glScissor(10, 10, 20, 30);
    glViewport(5, 5, 40, 40);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glShadeModel(GL_FLAT);
    glClipPlane(GL_CLIP_PLANE0, plane); glEnable(GL_CLIP_PLANE0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glClearColor(0.3f, 0.3f, 0.3f, 1);
    glColor3f(0, 0, 1);
    glListBase(7);
    glMatrixMode(GL_PROJECTION);
    dump("changed");
    glPopAttrib();
    dump("popped all");
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    draw();
    gt_save_read("popped_all", W, H);

    /* single groups: only theirs come back */
    glPushAttrib(GL_FOG_BIT | GL_SCISSOR_BIT);
    glEnable(GL_FOG); glFogf(GL_FOG_END, 2);
    glEnable(GL_SCISSOR_TEST); glScissor(20, 20, 40, 40);
    glDisable(GL_LIGHTING);
    glPopAttrib();
    dump("popped fog|scissor");
    draw();
    gt_save_read("popped_some", W, H);
    glEnable(GL_LIGHTING);

    /* (the depth test is changed outside the inner push: Mesa 22.3 loses
     * an enable changed while an inner GL_POLYGON_BIT push is open) */
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_DEPTH_TEST);
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonMode(GL_FRONT, GL_POINT);
    glPopAttrib();
    dump("popped polygon (nested)");
    glPopAttrib();
    dump("popped enable (nested)");

    /* client state */
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPopClientAttrib();
    glGetIntegerv(GL_PACK_ALIGNMENT, &align);
    printf("pack alignment after pop: %d\n", align);
    gt_err("client");

    /* stack errors */
    glPopAttrib();
    gt_err("underflow");
    for (i = 0; i < 17; i++) glPushAttrib(GL_CURRENT_BIT);
    gt_err("overflow");
    gt_geti("attrib depth full", GL_ATTRIB_STACK_DEPTH, 1);
    for (i = 0; i < 16; i++) glPopAttrib();
    glPopClientAttrib();
    gt_err("client underflow");
    glBegin(GL_TRIANGLES);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glEnd();
    gt_err("inside begin");
    gt_geti("attrib depth end", GL_ATTRIB_STACK_DEPTH, 1);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
