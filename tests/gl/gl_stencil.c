/* gl_stencil: the stencil buffer of a context asked for 8 stencil bits
 * (GL 1.1 sec. 4.1.4): a mask drawn with REPLACE and the colour and depth
 * writes off, geometry drawn through it with EQUAL, NOTEQUAL, LESS and
 * GEQUAL and value masks; INCR and DECR saturating at 255 and 0, INVERT,
 * ZERO; the depth-fail and depth-pass operations with the depth mask on and
 * off and the depth test off; the stencil writemask (glStencilMask) in
 * operations and in glClear, a scissored clear; lines and points through
 * the mask; the state compiled into a display list; the attribute stacks
 * (GL_STENCIL_BUFFER_BIT, GL_ENABLE_BIT); glGet of every stencil value;
 * bad enums.  The stencil buffer is read back with
 * glReadPixels(GL_STENCIL_INDEX) and printed as a histogram (exact), and
 * shown in colour. */
#include "gltest.h"

#define W 96
#define H 96

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

static void tri(float cx, float cy, float r, float z)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(cx - r, cy - r, z);
    glColor3f(0, 1, 0); glVertex3f(cx + r, cy - 0.6f * r, z);
    glColor3f(0, 0, 1); glVertex3f(cx - 0.2f * r, cy + r, z);
    glEnd();
}

/* The stencil buffer: a histogram of its values and a checksum of their
 * positions (exact: rasterization is exact in both libraries). */
static void print_stencil(const char *tag)
{
    static unsigned char s[W * H];
    unsigned hist[256], sum = 0;
    int i, n = 0;
    memset(s, 0x5a, sizeof s);
    memset(hist, 0, sizeof hist);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    for (i = 0; i < W * H; i++) { hist[s[i]]++; sum = sum * 31u + s[i] * (unsigned)(i + 1); }
    printf("%s stencil:", tag);
    for (i = 0; i < 256; i++)
        if (hist[i]) { printf(" %d:%u", i, hist[i]); n++; }
    printf(" (%d values) sum %08x\n", n, sum);
    gt_err(tag);
}

/* The stencil values v0..v1 shown as colours over the image. */
static void show_stencil(int v0, int v1)
{
    int v;
    glPushAttrib(GL_ENABLE_BIT | GL_STENCIL_BUFFER_BIT | GL_CURRENT_BIT);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (v = v0; v <= v1; v++) {
        glStencilFunc(GL_EQUAL, v, 0xff);
        glColor3f((v * 37 % 256) / 255.0f, (v * 91 % 256) / 255.0f, (v * 53 % 256) / 255.0f);
        quad(-1, -1, 1, 1, 0);
    }
    glPopAttrib();
}

static void state(const char *tag)
{
    char t[64];
    snprintf(t, sizeof t, "%s func", tag); gt_geti(t, GL_STENCIL_FUNC, 1);
    snprintf(t, sizeof t, "%s ref", tag); gt_geti(t, GL_STENCIL_REF, 1);
    snprintf(t, sizeof t, "%s vmask", tag); gt_geti(t, GL_STENCIL_VALUE_MASK, 1);
    snprintf(t, sizeof t, "%s wmask", tag); gt_geti(t, GL_STENCIL_WRITEMASK, 1);
    snprintf(t, sizeof t, "%s ops", tag);
    printf("%s:", t);
    { GLint a, b, c; glGetIntegerv(GL_STENCIL_FAIL, &a); glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &b);
      glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &c); printf(" 0x%x 0x%x 0x%x\n", a, b, c); }
    snprintf(t, sizeof t, "%s clear", tag); gt_geti(t, GL_STENCIL_CLEAR_VALUE, 1);
    printf("%s enabled: %d\n", tag, glIsEnabled(GL_STENCIL_TEST));
    gt_err(tag);
}

int main(int argc, char **argv)
{
    OSMesaContext ctx;
    unsigned char *buf;
    GLuint list;
    gt_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx) { printf("no context\n"); return 1; }
    buf = (unsigned char *)calloc((size_t)W * H, 4);
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) { printf("no make current\n"); return 1; }
    gt_geti("stencil bits", GL_STENCIL_BITS, 1);
    gt_geti("depth bits", GL_DEPTH_BITS, 1);
    state("initial");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.2f, 1);

    /* 1. a mask (colour and depth writes off), geometry through it */
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    tri(0, 0, 0.7f, 0);
    glStencilFunc(GL_ALWAYS, 2, 0xff);
    quad(-0.9f, -0.9f, -0.3f, 0.2f, 0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    print_stencil("mask");
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glColor3f(1, 1, 0);
    quad(-1, 0, 1, 1, 0.5f);
    glStencilFunc(GL_NOTEQUAL, 1, 0xff);
    tri(0.3f, -0.3f, 0.6f, 0.2f);
    glStencilFunc(GL_LESS, 1, 0xff);         /* 1 < s: where 2 */
    glColor3f(0, 1, 1);
    quad(-1, -1, 0, -0.5f, -0.5f);
    glStencilFunc(GL_GEQUAL, 3, 0x01);       /* (3&1) >= (s&1): everywhere */
    glColor3f(1, 0, 1);
    quad(0.6f, -1, 1, 1, -0.8f);
    glStencilFunc(GL_EQUAL, 0, 0x02);        /* s&2 == 0: not where 2 */
    glColor3f(1, 1, 1);
    quad(-1, -0.2f, -0.6f, 0.4f, -0.9f);
    /* lines and points through the mask */
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glBegin(GL_LINES);
    glColor3f(0, 0, 0); glVertex3f(-1, -0.95f, -0.95f); glColor3f(1, 1, 1); glVertex3f(1, 0.9f, -0.95f);
    glColor3f(0, 1, 0); glVertex3f(-1, 0.7f, -0.95f); glVertex3f(1, -0.7f, -0.95f);
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    { int i; for (i = 0; i < 20; i++) { glColor3f(1, 0.5f, 0); glVertex3f(-0.95f + 0.1f * i, 0.1f, -0.95f); } }
    glEnd();
    glPointSize(1);
    gt_err("through mask");
    gt_save_read("mask", W, H);

    /* 2. saturation: INCR from 254, DECR from 1, INVERT, ZERO */
    glDisable(GL_DEPTH_TEST);
    glClearStencil(254);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    quad(-1, -1, 0, 0, 0);
    quad(-0.5f, -1, 0.5f, 0, 0);
    quad(-0.75f, -1, 0.25f, 0, 0);    /* up to 3 increments: 255 at most */
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    quad(-1, 0, 1, 1, 0);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
    quad(-1, 0.2f, 0, 1, 0);
    quad(-0.5f, 0.4f, 0.5f, 1, 0);    /* 1 -> 0 -> 0 */
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    tri(0.5f, 0.5f, 0.4f, 0);         /* 1 -> 254, 0 -> 255 */
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    quad(0.6f, -1, 1, -0.6f, 0);
    glStencilOp(GL_INCR, GL_KEEP, GL_DECR);   /* fail op: LESS 200 < s */
    glStencilFunc(GL_LESS, 200, 0xff);
    quad(0.55f, -0.55f, 0.95f, -0.05f, 0);
    print_stencil("saturate");
    show_stencil(0, 255);
    gt_save_read("saturate", W, H);

    /* 3. depth fail / depth pass, depth mask, writemask */
    glClearStencil(0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glStencilFunc(GL_ALWAYS, 5, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.5f, 0.5f, 0.5f);
    quad(-0.6f, -0.6f, 0.6f, 0.6f, 0.0f);         /* the occluder */
    glStencilOp(GL_KEEP, GL_INCR, GL_REPLACE);    /* behind: 1, in front: 5 */
    glColor3f(0, 0.8f, 0);
    tri(-0.2f, -0.2f, 0.8f, 0.5f);
    glDepthMask(GL_FALSE);
    glStencilOp(GL_KEEP, GL_INVERT, GL_INCR);      /* depth not written */
    glColor3f(0.8f, 0, 0);
    quad(0.0f, -0.9f, 0.9f, 0.9f, -0.5f);
    glDepthMask(GL_TRUE);
    glStencilMask(0x0f);                           /* writemask: low bits only */
    glStencilOp(GL_KEEP, GL_INVERT, GL_INVERT);
    glColor3f(0, 0, 0.8f);
    quad(-0.9f, 0.3f, 0.9f, 0.9f, 0.2f);
    glStencilMask(0xff);
    glDisable(GL_DEPTH_TEST);                      /* no depth test: zpass */
    glStencilOp(GL_ZERO, GL_ZERO, GL_INCR);
    glColor3f(0.8f, 0.8f, 0);
    quad(-0.9f, -0.9f, -0.5f, -0.5f, 0.9f);
    print_stencil("depth ops");
    gt_save_read("depth_ops", W, H);
    show_stencil(0, 255);
    gt_save_read("depth_ops_stencil", W, H);
    state("after depth ops");

    /* 4. glClear with a writemask and a scissor; a display list */
    glStencilMask(0xf0);
    glClearStencil(0xab);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 20, 40, 30);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xff);
    print_stencil("masked clear");
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glStencilFunc(GL_EQUAL, 0xa5, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glStencilMask(0x3f);
    glClearStencil(7);
    glEndList();
    state("after compile");
    glCallList(list);
    state("after call");
    glColor3f(1, 1, 1);
    quad(-1, -1, 1, 1, 0);
    print_stencil("list draw");
    gt_save_read("list", W, H);

    /* 5. attribute stacks */
    glPushAttrib(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_NEVER, 300, 0x12345678);
    glStencilOp(GL_ZERO, GL_INVERT, GL_DECR);
    glStencilMask(0x80000001u);
    glClearStencil(-3);
    glDisable(GL_STENCIL_TEST);
    state("changed");
    glPopAttrib();
    state("popped stencil");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_STENCIL_TEST);
    glPopAttrib();
    state("popped enable");
    glStencilFunc(GL_ALWAYS, -5, 0xff);
    gt_geti("negative ref", GL_STENCIL_REF, 1);

    /* 6. bad enums: nothing changes */
    glStencilFunc(GL_KEEP, 1, 1);
    gt_err("bad func");
    glStencilOp(GL_KEEP, GL_LESS, GL_KEEP);
    gt_err("bad op");
    glStencilOp(GL_KEEP, GL_KEEP, GL_ALWAYS);
    gt_err("bad op 2");
    glStencilFunc(GL_INCR, 1, 1);
    gt_err("bad func 2");
    state("after bad");
    OSMesaDestroyContext(ctx);
    free(buf);

    /* contexts: stencil bits 1 and 4 give 8; 0 gives none */
    {
        static const int req[3] = { 0, 1, 4 };
        int k;
        for (k = 0; k < 3; k++) {
            OSMesaContext c2 = OSMesaCreateContextExt(OSMESA_RGBA, 16, req[k], 0, NULL);
            unsigned char px[16 * 16 * 4];
            char t[32];
            if (!c2 || !OSMesaMakeCurrent(c2, px, GL_UNSIGNED_BYTE, 16, 16)) { printf("no context %d\n", req[k]); continue; }
            snprintf(t, sizeof t, "bits for %d", req[k]);
            gt_geti(t, GL_STENCIL_BITS, 1);
            OSMesaDestroyContext(c2);
        }
    }
    return 0;
}
