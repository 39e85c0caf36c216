/* gl_fragment: per-fragment operations: blending with the GL 1.1 factors
 * (transparency over a smooth background, additive, DST_COLOR modulate,
 * SRC_ALPHA_SATURATE), the alpha test with every function, the colour
 * mask, on triangles, lines and points with depth test on; their queries;
 * clears under the colour mask, the scissor box and the depth mask. */
#include "gltest.h"

#define W 128
#define H 128

static void background(void)
{
    glDisable(GL_BLEND);
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.1f, 0.1f, 0.2f); glVertex2f(-1, -1);
    glColor4f(0.1f, 0.9f, 0.1f, 0.6f); glVertex2f(1, -1);
    glColor4f(0.1f, 0.1f, 0.9f, 1.0f); glVertex2f(1, 1);
    glColor4f(0.9f, 0.9f, 0.1f, 0.4f); glVertex2f(-1, 1);
    glEnd();
}

static void quad(float x, float y, float s, float r, float g, float b, float a)
{
    glColor4f(r, g, b, a);
    glRectf(x, y, x + s, y + s);
}

int main(int argc, char **argv)
{
    static const GLenum funcs[8] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                     GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    unsigned char *buf;
    OSMesaContext ctx;
    int i;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    background();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    quad(-0.9f, -0.9f, 0.5f, 1, 1, 1, 0.5f);
    glBegin(GL_TRIANGLES);   /* smooth alpha */
    glColor4f(1, 1, 1, 0); glVertex2f(-0.3f, -0.9f);
    glColor4f(0, 0, 0, 1); glVertex2f(0.3f, -0.9f);
    glColor4f(1, 0, 1, 0.5f); glVertex2f(0, -0.3f);
    glEnd();
    glBlendFunc(GL_ONE, GL_ONE);
    quad(0.4f, -0.9f, 0.5f, 0.3f, 0.2f, 0.1f, 0.1f);
    glBlendFunc(GL_DST_COLOR, GL_ZERO);
    quad(-0.9f, -0.2f, 0.5f, 0.5f, 1.0f, 0.25f, 1);
    glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
    quad(-0.2f, -0.2f, 0.5f, 0.6f, 0.6f, 0.6f, 0.7f);
    glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_SRC_COLOR);
    quad(0.4f, -0.2f, 0.5f, 0.8f, 0.4f, 0.2f, 0.3f);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        glColor4f(1, 1, 1, 0.6f); glVertex2f(-0.95f, 0.35f + 0.03f * i);
        glColor4f(0, 1, 1, 0.3f); glVertex2f(0.95f, 0.4f + 0.03f * i);
    }
    glEnd();
    glBegin(GL_POINTS);
    for (i = 0; i < 20; i++) { glColor4f(1, 1, 0, 0.5f); glVertex2f(-0.9f + 0.09f * i, 0.7f); }
    glEnd();
    gt_geti("blend src", GL_BLEND_SRC, 1);
    gt_geti("blend dst", GL_BLEND_DST, 1);
    gt_geti("blend", GL_BLEND, 1);
    gt_err("blend");
    gt_save_read("blend", W, H);

    /* alpha test: every function against a smooth alpha ramp; depth on */
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_ALPHA_TEST);
    for (i = 0; i < 8; i++) {
        float y = -1.0f + 0.25f * i;
        glAlphaFunc(funcs[i], 0.5f);
        glBegin(GL_QUADS);
        glColor4f(1, 0.5f, 0.2f, 0); glVertex3f(-1, y, 0);
        glColor4f(0.2f, 0.5f, 1, 1); glVertex3f(1, y, 0);
        glVertex3f(1, y + 0.2f, 0);
        glColor4f(1, 0.5f, 0.2f, 0); glVertex3f(-1, y + 0.2f, 0);
        glEnd();
    }
    glAlphaFunc(GL_GREATER, 0.25f);
    gt_geti("alpha func", GL_ALPHA_TEST_FUNC, 1);
    gt_getf("alpha ref", GL_ALPHA_TEST_REF, 1);
    /* rejected fragments leave depth alone: a quad behind shows there */
    glDisable(GL_ALPHA_TEST);
    glColor4f(0.3f, 0.3f, 0.3f, 1);
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, 0.5f); glVertex3f(1, -1, 0.5f); glVertex3f(1, 1, 0.5f); glVertex3f(-1, 1, 0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    gt_err("alpha");
    gt_save_read("alpha", W, H);

    /* colour mask */
    glClearColor(0.5f, 0.5f, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    background();
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    quad(-0.5f, -0.5f, 1.0f, 0.1f, 0.9f, 0.1f, 0.3f);
    gt_geti("color mask", GL_COLOR_WRITEMASK, 4);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gt_err("mask");
    gt_save_read("mask", W, H);

    /* clears under the writemasks (GL 1.1 sec. 4.2.3): some colour
     * channels, some inside the scissor box, none; depth with the depth
     * mask off leaves the depth buffer, so a quad behind the first clear's
     * depth stays hidden */
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClearDepth(0.3);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(8, 8, W / 2, H / 2);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    quad(-0.9f, -0.9f, 1.0f, 0.1f, 0.2f, 0.9f, 1.0f);   /* depth 0.5: behind 0.3 */
    glDepthFunc(GL_GREATER);
    quad(0.0f, 0.0f, 0.8f, 0.9f, 0.8f, 0.1f, 1.0f);     /* drawn */
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    gt_err("masked clear");
    gt_save_read("masked_clear", W, H);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
