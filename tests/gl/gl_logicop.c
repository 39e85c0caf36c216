/* gl_logicop: the colour logic operation (GL 1.1 sec. 4.1.7): each of the
 * 16 operations on quads over a background of flat rectangles, with blending also on
 * (the logic op wins) and under a colour mask; XOR on lines, points and a
 * bitmap, twice to restore (a rubber band); its queries, the attribute
 * stack and a bad operation. */
#include "gltest.h"

#define W 128
#define H 128

/* Flat rectangles of exact byte colours: no interpolation, so that Mesa
 * and fastphong start from the same bytes (a smooth background's 1/255
 * rounding differences would come out of XOR as any bit pattern). */
static void background(void)
{
    int i, j;
    glDisable(GL_COLOR_LOGIC_OP);
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            glColor4ub((GLubyte)(30 * i + 7), (GLubyte)(200 - 25 * j), (GLubyte)(17 * (i + j)),
                       (GLubyte)(255 - 20 * i));
            glRectf(-1.0f + 0.25f * i, -1.0f + 0.25f * j, -0.75f + 0.25f * i, -0.75f + 0.25f * j);
        }
}

static void lines_points(void)
{
    int i;
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        glColor3ub((GLubyte)(20 * i), (GLubyte)(250 - 19 * i), 128);
        glVertex2f(-0.9f + 0.15f * i, -0.9f);
        glVertex2f(-0.7f + 0.12f * i, 0.9f);
    }
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++) {
        glColor3ub(255, (GLubyte)(18 * i), 77);
        glVertex2f(0.8f - 0.13f * i, 0.1f * (i % 5) - 0.3f);
    }
    glEnd();
    glPointSize(1);
}

int main(int argc, char **argv)
{
    static const GLubyte bits[8] = { 0xff, 0x81, 0xbd, 0xa5, 0xa5, 0xbd, 0x81, 0xff };
    unsigned char *buf;
    OSMesaContext ctx;
    int op;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    gt_geti("initial mode", GL_LOGIC_OP_MODE, 1);
    gt_geti("initial enabled", GL_COLOR_LOGIC_OP, 1);

    /* every operation, a quad each in a 4 x 4 grid */
    background();
    glEnable(GL_COLOR_LOGIC_OP);
    for (op = 0; op < 16; op++) {
        float x = -1.0f + 0.5f * (op % 4), y = -1.0f + 0.5f * (op / 4);
        glLogicOp(GL_CLEAR + (GLenum)op);
        glColor4ub((GLubyte)(64 + 10 * op), 153, (GLubyte)(216 - 8 * op), 179);
        glRectf(x + 0.05f, y + 0.05f, x + 0.45f, y + 0.45f);
    }
    gt_geti("mode after the grid", GL_LOGIC_OP_MODE, 1);
    gt_err("ops");
    gt_save_read("ops", W, H);

    /* blending on as well: the logic op is used instead; a colour mask */
    background();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor4ub(128, 128, 128, 128);
    glRectf(-0.8f, -0.8f, 0.2f, 0.2f);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glLogicOp(GL_INVERT);
    glRectf(-0.2f, -0.2f, 0.8f, 0.8f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_BLEND);
    gt_err("blend and mask");
    gt_save_read("blend_mask", W, H);

    /* XOR on lines, points and a bitmap; drawn twice they leave nothing */
    background();
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    lines_points();
    glColor3ub(153, 51, 255);
    glRasterPos2f(0.1f, 0.1f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBitmap(8, 8, 0, 0, 0, 0, bits);
    gt_save_read("xor_once", W, H);
    lines_points();
    glColor3ub(153, 51, 255);
    glRasterPos2f(0.1f, 0.1f);
    glBitmap(8, 8, 0, 0, 0, 0, bits);
    gt_err("xor");
    gt_save_read("xor_twice", W, H);

    /* the attribute stack (GL_COLOR_BUFFER_BIT), a bad operation */
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glLogicOp(GL_NAND);
    glDisable(GL_COLOR_LOGIC_OP);
    gt_geti("pushed mode", GL_LOGIC_OP_MODE, 1);
    glPopAttrib();
    gt_geti("popped mode", GL_LOGIC_OP_MODE, 1);
    gt_geti("popped enabled", GL_COLOR_LOGIC_OP, 1);
    printf("is enabled: %d\n", glIsEnabled(GL_COLOR_LOGIC_OP));
    glLogicOp(GL_BLEND);
    gt_err("bad op");
    gt_geti("mode after the bad op", GL_LOGIC_OP_MODE, 1);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
