/* gl_scissor: the scissor test on glClear, triangles, lines and points,
 * with boxes partly outside the buffer and an empty box; its queries. */
#include "gltest.h"

#define W 128
#define H 128

static void draw(void)
{
    int i;
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 0); glVertex2f(0.9f, -0.8f);
    glColor3f(0, 0, 1); glVertex2f(0.0f, 0.95f);
    glEnd();
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        glColor3f(1, 1, 1);
        glVertex2f(-1.0f, -0.95f + 0.16f * i);
        glVertex2f(1.0f, -0.9f + 0.16f * i);
    }
    glEnd();
    glBegin(GL_POINTS);
    for (i = 0; i < 30; i++) { glColor3f(1, 1, 0); glVertex2f(-0.9f + 0.06f * i, 0.5f); }
    glEnd();
}

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    gt_geti("initial box", GL_SCISSOR_BOX, 4);
    gt_geti("initial test", GL_SCISSOR_TEST, 1);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 30, 70, 50);
    glClearColor(0.4f, 0.2f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    draw();
    glScissor(-10, 100, 50, 100);
    draw();
    glScissor(100, 5, 0, 40);   /* empty */
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    draw();
    gt_geti("box", GL_SCISSOR_BOX, 4);
    gt_geti("test", GL_SCISSOR_TEST, 1);
    glScissor(0, 0, -1, 4);
    gt_err("negative");
    glDisable(GL_SCISSOR_TEST);
    glViewport(96, 0, 32, 32);
    draw();
    gt_err("scissor");
    gt_save_read("scissor", W, H);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
