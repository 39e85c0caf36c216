/* gl_buffers: glDrawBuffer and glReadBuffer on an OSMesa context (one
 * colour buffer, single-buffered): every buffer name, accepted or refused
 * with its error, and the GL_DRAW_BUFFER / GL_READ_BUFFER it leaves;
 * drawing and clearing through GL_BACK, GL_FRONT_AND_BACK and GL_NONE
 * (no colour, the depth still written); glReadPixels and glCopyPixels
 * with GL_READ_BUFFER GL_NONE; glPushAttrib / glPopAttrib of both; a
 * display list holding glDrawBuffer; both inside glBegin/glEnd. */
#include "gltest.h"

#define W 64
#define H 64

static const GLenum names[] = { GL_FRONT, GL_BACK, GL_FRONT_LEFT, GL_FRONT_RIGHT, GL_BACK_LEFT,
                                GL_BACK_RIGHT, GL_LEFT, GL_RIGHT, GL_FRONT_AND_BACK, GL_NONE,
                                GL_AUX0, GL_AUX3, 0x8CE0 /* GL_COLOR_ATTACHMENT0 */, 0x1234,
                                GL_RGBA };

static void buffers(const char *tag)
{
    GLboolean dbl = 2;
    gt_err(tag);
    gt_geti("  draw buffer", GL_DRAW_BUFFER, 1);
    gt_geti("  read buffer", GL_READ_BUFFER, 1);
    glGetBooleanv(GL_DOUBLEBUFFER, &dbl);
    printf("  double buffer: %d\n", dbl);
}

static void tri(float r, float g, float b, float z)
{
    glBegin(GL_TRIANGLES);
    glColor3f(r, g, b);
    glVertex3f(-0.8f, -0.8f, z);
    glVertex3f(0.8f, -0.6f, z);
    glVertex3f(0.0f, 0.8f, z);
    glEnd();
}

int main(int argc, char **argv)
{
    unsigned char *buf, px[4] = { 9, 9, 9, 9 };
    OSMesaContext ctx;
    GLuint list;
    size_t i;
    char tag[64];
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    buffers("initial");
    for (i = 0; i < sizeof names / sizeof names[0]; i++) {
        snprintf(tag, sizeof tag, "glDrawBuffer(0x%04x)", names[i]);
        glDrawBuffer(names[i]);
        buffers(tag);
    }
    glDrawBuffer(GL_FRONT);
    for (i = 0; i < sizeof names / sizeof names[0]; i++) {
        snprintf(tag, sizeof tag, "glReadBuffer(0x%04x)", names[i]);
        glReadBuffer(names[i]);
        buffers(tag);
    }
    glReadBuffer(GL_FRONT);

    /* drawing through the names of the one buffer */
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawBuffer(GL_BACK);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(1, 0, 0, 0.0f);
    glReadBuffer(GL_BACK);
    gt_err("back");
    gt_save_read("back", W, H);
    glDrawBuffer(GL_NONE);              /* no colour; depth is written */
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(1, 1, 0, -0.5f);
    glDrawBuffer(GL_FRONT_AND_BACK);
    tri(0, 1, 1, -0.2f);                /* behind the invisible one: hidden */
    glReadBuffer(GL_FRONT);
    gt_err("none");
    gt_save_read("none", W, H);

    /* reading with GL_READ_BUFFER GL_NONE: colour refused, depth read */
    glReadBuffer(GL_NONE);
    glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("read none: error 0x%04x, %d %d %d %d\n", glGetError(), px[0], px[1], px[2], px[3]);
    {
        GLfloat z = -1.0f;
        glReadPixels(W / 2, H / 2, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
        printf("read none, depth: error 0x%04x, %.3f\n", glGetError(), z);
    }
    glRasterPos2f(-1, -1);
    glCopyPixels(0, 0, 8, 8, GL_COLOR);
    gt_err("copy colour from none");
    glReadBuffer(GL_FRONT);

    /* the attribute stack: GL_COLOR_BUFFER_BIT has the draw buffer,
     * GL_PIXEL_MODE_BIT the read buffer */
    glDrawBuffer(GL_BACK_LEFT);
    glReadBuffer(GL_LEFT);
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_PIXEL_MODE_BIT);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    buffers("pushed, changed");
    glPopAttrib();
    buffers("popped");
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_NONE);
    glPopAttrib();
    glClearColor(0.5f, 0.5f, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT);       /* drawn: the pop reopened the buffer */
    glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("after the pop: %d %d %d %d\n", px[0], px[1], px[2], px[3]);

    /* a display list: compiled, not executed; executed when called */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_BACK);
    glEndList();
    buffers("compiled");
    glCallList(list);
    buffers("called");
    glDrawBuffer(GL_FRONT);

    /* inside glBegin/glEnd */
    glBegin(GL_TRIANGLES);
    glDrawBuffer(GL_BACK);
    glReadBuffer(GL_BACK);
    glEnd();
    buffers("inside begin/end");

    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
