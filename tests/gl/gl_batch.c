/* gl_batch: GL semantics of immediate mode where fastphong batches the
 * vertices of glBegin/glEnd pairs (lib/gl/glbatch.c): pairs of one mode
 * sharing a batch, each with an incomplete last primitive; glMaterial,
 * glCallList and w != 1 inside a pair; the current normal and colour read
 * back; glReadPixels and OSMesaGetDepthBuffer right after glEnd (no
 * glFinish); display lists of pairs; colour material with a colour per
 * vertex; repeated positions with other colours; a pair longer than one
 * batch; a strip long enough to stop looking its vertices up (few repeat)
 * and one longer than a batch keeps;
 * errors inside a pair. */
#include "gltest.h"
#include <math.h>

#define W 128
#define H 128

static void lit_state(void)
{
    static const GLfloat pos[4] = { 0.3f, 0.5f, 1.0f, 0.0f }, amb[4] = { 0.1f, 0.1f, 0.1f, 1 };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
}

static void frame(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* Pairs of one mode, each ending with an incomplete primitive. */
static void merged_pairs(void)
{
    frame();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, 0.1f);
    glColor3f(0, 1, 0); glVertex2f(-0.3f, 0.1f);
    glColor3f(0, 0, 1); glVertex2f(-0.6f, 0.8f);
    glColor3f(1, 1, 1); glVertex2f(0.9f, 0.9f);   /* incomplete: dropped */
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex2f(-0.2f, 0.1f);
    glColor3f(0, 1, 1); glVertex2f(0.4f, 0.1f);
    glColor3f(1, 0, 1); glVertex2f(0.1f, 0.8f);
    glColor3f(1, 1, 1); glVertex2f(0.9f, 0.1f);
    glVertex2f(0.9f, 0.9f);                          /* incomplete: dropped */
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(0.8f, 0.4f, 0.1f); glVertex2f(-0.9f, -0.9f);
    glVertex2f(-0.4f, -0.9f);
    glColor3f(0.1f, 0.4f, 0.8f); glVertex2f(-0.4f, -0.2f);
    glVertex2f(-0.9f, -0.2f);
    glVertex2f(0.9f, -0.9f);                        /* incomplete */
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.9f, 0.3f); glVertex2f(-0.3f, -0.9f);
    glVertex2f(0.2f, -0.9f);
    glVertex2f(0.2f, -0.2f);
    glColor3f(0.9f, 0.9f, 0.3f); glVertex2f(-0.3f, -0.2f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 1); glVertex2f(0.3f, -0.9f); glVertex2f(0.9f, -0.3f);
    glVertex2f(0.3f, -0.3f);                        /* incomplete */
    glEnd();
    glBegin(GL_POINTS);
    glVertex2f(0.5f, 0.5f); glVertex2f(0.55f, 0.5f);
    glEnd();
    gt_err("merged");
    gt_save_read("merged", W, H);
}

/* State changes inside a pair: glMaterial and a vertex with w != 1. */
static void inside_pair(void)
{
    static const GLfloat red[4] = { 0.9f, 0.1f, 0.1f, 1 }, blue[4] = { 0.1f, 0.2f, 0.9f, 1 },
                         green[4] = { 0.1f, 0.8f, 0.2f, 1 };
    int i;
    frame();
    lit_state();
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 8; i++) {
        float x = -0.9f + 0.2f * (float)i;
        if (i == 4) glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, blue);
        glNormal3f(0.3f * (float)(i % 3) - 0.3f, 0.2f, 1.0f);
        glVertex2f(x, (i & 1) ? 0.8f : 0.3f);
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex2f(-0.9f, -0.9f); glVertex2f(-0.5f, -0.9f); glVertex2f(-0.7f, -0.5f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
    glVertex2f(-0.4f, -0.9f); glVertex2f(0.0f, -0.9f); glVertex2f(-0.2f, -0.5f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glNormal3f(0.2f, -0.3f, 1);
    glVertex2f(0.5f, -0.5f);
    glVertex4f(0.9f * 2, -0.9f * 2, 0, 2);
    glVertex2f(0.9f, -0.1f);
    glVertex4f(0.1f * 0.5f, -0.1f * 0.5f, 0, 0.5f);
    glEnd();
    glDisable(GL_LIGHTING);
    gt_err("inside");
    gt_save_read("inside", W, H);
}

/* Current attributes and buffers read right after the pairs. */
static void readback(OSMesaContext ctx)
{
    GLint dw = 0, dh = 0, bpv = 0;
    void *depth = NULL;
    frame();
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.1f, 0.2f, 0.3f);
    glColor4f(0.9f, 0.8f, 0.7f, 0.6f);
    glVertex3f(-0.8f, -0.8f, 0.5f); glVertex3f(0.8f, -0.8f, 0.5f); glVertex3f(0.0f, 0.8f, 0.5f);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glEnd();
    gt_getf("current normal", GL_CURRENT_NORMAL, 3);
    gt_getf("current color", GL_CURRENT_COLOR, 4);
    glNormal3f(0, 0, -1);
    gt_getf("current normal outside", GL_CURRENT_NORMAL, 3);
    gt_err("readback");
    /* fastphong draws the batch when the depth buffer is asked for; Mesa
     * 22.3 returns it before its queued drawing is done (so there: after
     * glFinish) */
    if (!gt_is_fastphong()) glFinish();
    if (OSMesaGetDepthBuffer(ctx, &dw, &dh, &bpv, &depth) && depth && bpv == 4) {
        const GLuint *z = (const GLuint *)depth;
        printf("depth written at the centre: %d\n", z[(H / 2) * dw + W / 2] != z[0]);
    }
    gt_save_read("readback", W, H);
    glDisable(GL_DEPTH_TEST);
}

/* Display lists of pairs, and glCallList inside a pair. */
static void lists(void)
{
    GLuint l = glGenLists(2);
    frame();
    glNewList(l, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0); glVertex2f(-0.9f, -0.9f); glVertex2f(-0.1f, -0.9f); glVertex2f(-0.5f, -0.1f);
    glEnd();
    glEndList();
    glNewList(l + 1, GL_COMPILE);
    glColor3f(0, 0.6f, 1);
    glVertex2f(0.5f, 0.9f);
    glEndList();
    glCallList(l);
    glTranslatef(1.0f, 0.0f, 0.0f);
    glCallList(l);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1); glVertex2f(0.1f, 0.1f); glVertex2f(0.9f, 0.1f);
    glCallList(l + 1);
    glColor3f(0.5f, 1, 0.5f); glVertex2f(-0.9f, 0.1f); glVertex2f(-0.1f, 0.1f); glVertex2f(-0.5f, 0.9f);
    glEnd();
    glDeleteLists(l, 2);
    gt_err("lists");
    gt_save_read("lists", W, H);
}

/* Colour material with a colour per vertex over several pairs. */
static void color_material(void)
{
    GLfloat m[4];
    int i;
    frame();
    lit_state();
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    for (i = 0; i < 4; i++) {
        float x = -0.9f + 0.45f * (float)i;
        glBegin(GL_TRIANGLES);
        glNormal3f(0.1f * (float)i, 0, 1);
        glColor3f(1, 0.2f * (float)i, 0); glVertex2f(x, -0.8f);
        glColor3f(0, 1, 0.3f * (float)i); glVertex2f(x + 0.4f, -0.8f);
        glColor3f(0.3f, 0, 1); glVertex2f(x + 0.2f, 0.8f);
        glEnd();
    }
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    printf("tracked diffuse: %.4g %.4g %.4g %.4g\n", m[0], m[1], m[2], m[3]);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    gt_err("colormaterial");
    gt_save_read("colormaterial", W, H);
}

/* Repeated positions and normals with other colours; a pair of more
 * vertices than one batch; a long strip (few repeats). */
static void repeats(void)
{
    const int n = 96;   /* 96 x 96 cells x 2 triangles x 5 copies > 2^18 indices */
    int i, j, k;
    frame();
    glBegin(GL_TRIANGLES);
    for (k = 0; k < 5; k++)
        for (j = 0; j < n; j++)
            for (i = 0; i < n; i++) {
                float x0 = -1.0f + 1.2f * (float)i / n, y0 = -1.0f + 1.2f * (float)j / n;
                float x1 = x0 + 1.2f / n, y1 = y0 + 1.2f / n;
                float c = (float)((i + j + k) % 7) / 6.0f;
                glColor3f(c, 1.0f - c, (float)k / 4.0f);
                glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1);
                glColor3f(1.0f - c, (float)k / 4.0f, c);
                glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
            }
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 70000; i++) {
        float t = (float)i / 70000.0f;
        glColor3f(t, 0.5f, 1.0f - t);
        glVertex2f(0.3f + 0.6f * t, (i & 1) ? 0.9f : 0.5f + 0.1f * sinf(40.0f * t));
    }
    glEnd();
    /* a strip of more vertices than a batch keeps (it goes on in the
     * core's immediate mode): 1.1M vertices on two rows, flat colour */
    glShadeModel(GL_FLAT);
    glColor3f(0.9f, 0.3f, 0.6f);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 1100000; i++)
        glVertex2f(-0.95f + 0.5f * (float)(i / 2) / 550000.0f, (i & 1) ? 0.95f : 0.75f);
    glEnd();
    glShadeModel(GL_SMOOTH);
    gt_err("repeats");
    gt_save_read("repeats", W, H);
}

/* Errors inside a pair do not lose its vertices. */
static void errors(void)
{
    frame();
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.6f, 0.2f);
    glVertex2f(-0.8f, -0.8f); glVertex2f(0.8f, -0.8f);
    glBegin(GL_POINTS);           /* INVALID_OPERATION, ignored */
    glVertex2f(0.0f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT); /* INVALID_OPERATION, ignored */
    glEnd();
    gt_err("errors");
    glEnd();                      /* INVALID_OPERATION */
    gt_err("end twice");
    gt_save_read("errors", W, H);
}

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    merged_pairs();
    inside_pair();
    readback(ctx);
    lists();
    color_material();
    repeats();
    errors();
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
