/* gl_accum: the accumulation buffer (GL 1.1 sec. 4.2.4): contexts with
 * and without one (OSMesaCreateContextExt's accum bits), glClearAccum and
 * glClear of it (the scissor applies), glAccum's five operations (ACCUM
 * and LOAD read the colour buffer, ADD and MULT change the buffer, RETURN
 * writes it back clamped, under the scissor and the colour mask, with no
 * other per-fragment operation), glGet of the bits and the clear value,
 * the attribute stack, display lists and the errors.  Printed values must
 * equal Mesa's; the pictures are flat colours, so both libraries
 * accumulate the same bytes. */
#include "gltest.h"

#define W 64
#define H 48

static void quad(float x0, float y0, float x1, float y1, GLubyte r, GLubyte g, GLubyte b, GLubyte a)
{
    glColor4ub(r, g, b, a);
    glRectf(x0, y0, x1, y1);
}

static void scene_a(void)
{
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(-0.9f, -0.9f, 0.3f, 0.5f, 250, 10, 100, 255);
    quad(-0.2f, -0.5f, 0.9f, 0.9f, 17, 200, 33, 128);
}

static void scene_b(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(-0.5f, -0.8f, 0.8f, 0.2f, 90, 255, 255, 60);
    quad(-1.0f, 0.3f, 0.0f, 1.0f, 255, 255, 255, 255);
}

static void probe(const char *tag, int x, int y)
{
    GLubyte p[4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("%s (%d, %d): %d %d %d %d\n", tag, x, y, p[0], p[1], p[2], p[3]);
}

static void context_bits(int accum)
{
    unsigned char *b = (unsigned char *)calloc(16 * 16, 4);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, accum, NULL);
    printf("context with %d accum bits: %s\n", accum, c ? "made" : "refused");
    if (c && OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, 16, 16)) {
        gt_geti("  accum bits r g b a", GL_ACCUM_RED_BITS, 1);
        gt_geti("  green", GL_ACCUM_GREEN_BITS, 1);
        gt_geti("  blue", GL_ACCUM_BLUE_BITS, 1);
        gt_geti("  alpha", GL_ACCUM_ALPHA_BITS, 1);
        glAccum(GL_LOAD, 1.0f);
        gt_err("  glAccum");
        glClear(GL_ACCUM_BUFFER_BIT);
        gt_err("  glClear(GL_ACCUM_BUFFER_BIT)");
    }
    if (c) OSMesaDestroyContext(c);
    free(b);
}

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    GLuint list;
    gt_init(argc, argv);
    context_bits(0);
    context_bits(8);
    context_bits(16);
    context_bits(32);

    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    buf = (unsigned char *)calloc((size_t)W * H, 4);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) { printf("no context\n"); return 1; }
    gt_getf("initial clear value", GL_ACCUM_CLEAR_VALUE, 4);
    glClearAccum(0.25f, -0.5f, 2.0f, -3.0f);
    gt_getf("clear value (clamped)", GL_ACCUM_CLEAR_VALUE, 4);
    gt_geti("clear value as integers", GL_ACCUM_CLEAR_VALUE, 4);

    /* clear, RETURN: the clear value back, clamped to [0,1] */
    glClearAccum(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    scene_a();
    glAccum(GL_RETURN, 1.0f);
    probe("return of the clear", 3, 3);
    glAccum(GL_RETURN, 0.5f);
    probe("return of the clear x 0.5", 3, 3);
    glClearAccum(-0.5f, 0.1f, 0.3333f, 0.9f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_RETURN, 2.0f);
    probe("return of a negative clear x 2", 3, 3);
    /* 32767 * (0.3 / 32767) * 255 is 76.5 in float: rounded to even */
    glClearAccum(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_RETURN, 0.3f);
    probe("return of 1 x 0.3 (a tie)", 3, 3);
    /* byte 199 loaded x 0.9: 199 * (1/255) * (0.9 * 32767) truncates to
     * 23014 (199 / 255 * ... to 23013), which returns x 0.617 as 111 */
    quad(-1.0f, -1.0f, 1.0f, 1.0f, 199, 199, 199, 199);
    glAccum(GL_LOAD, 0.9f);
    glAccum(GL_RETURN, 0.617f);
    probe("199 loaded x 0.9, returned x 0.617", 3, 3);
    gt_err("clears");

    /* the average of two pictures: LOAD, ACCUM, RETURN */
    scene_a();
    glAccum(GL_LOAD, 0.5f);
    scene_b();
    glAccum(GL_ACCUM, 0.5f);
    glAccum(GL_RETURN, 1.0f);
    gt_err("average");
    gt_save_read("average", W, H);
    probe("average", 10, 10);
    probe("average", 40, 30);

    /* ADD and MULT, RETURN scaled (clamped above 1) */
    scene_a();
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_MULT, 0.75f);
    glAccum(GL_ADD, -0.125f);
    glAccum(GL_RETURN, 1.5f);
    gt_err("add mult");
    gt_save_read("add_mult", W, H);
    probe("add mult", 10, 10);
    probe("add mult", 40, 30);
    probe("add mult", 60, 45);

    /* the scissor on every operation; RETURN under a colour mask, and
     * blending, depth and alpha tests that must not apply */
    scene_a();
    glAccum(GL_LOAD, 1.0f);
    scene_b();
    glEnable(GL_SCISSOR_TEST);
    glScissor(8, 6, 30, 20);
    glAccum(GL_ACCUM, -0.5f);
    glClearAccum(0.0f, 1.0f, 0.0f, 1.0f);
    glScissor(40, 30, 20, 12);
    glClear(GL_ACCUM_BUFFER_BIT);
    glScissor(4, 4, 56, 40);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_ONE);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_NEVER, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_BLEND);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    gt_err("scissor and mask");
    gt_save_read("scissor_mask", W, H);
    probe("scissor mask", 2, 2);
    probe("scissor mask", 10, 10);
    probe("scissor mask", 45, 35);

    /* the attribute stack, display lists */
    glClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glClearAccum(0.9f, 0.9f, 0.9f, 0.9f);
    glPopAttrib();
    gt_getf("popped clear value", GL_ACCUM_CLEAR_VALUE, 4);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_ADD, 0.25f);
    glAccum(GL_RETURN, 1.0f);
    glEndList();
    gt_getf("compiled, not run", GL_ACCUM_CLEAR_VALUE, 4);
    scene_b();
    probe("compiled, not run", 10, 10);
    glCallList(list);
    gt_getf("list run", GL_ACCUM_CLEAR_VALUE, 4);
    probe("list run", 10, 10);
    gt_err("lists");

    /* errors */
    glAccum(GL_ADD + 5, 1.0f);
    gt_err("bad operation");
    glAccum(GL_BLEND, 1.0f);
    gt_err("bad operation 2");
    glBegin(GL_TRIANGLES);
    glAccum(GL_ADD, 1.0f);
    glEnd();
    gt_err("glAccum in begin");
    glBegin(GL_TRIANGLES);
    glClearAccum(0, 0, 0, 0);
    glEnd();
    gt_err("glClearAccum in begin");
    gt_getf("clear value after the errors", GL_ACCUM_CLEAR_VALUE, 4);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
