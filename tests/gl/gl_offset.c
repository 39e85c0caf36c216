/* gl_offset: glPolygonOffset on a tilted perspective plane: decals drawn
 * coplanar with offset -1,-1 in front, a plane pushed back by +2,+4
 * behind an equal one, and the queries.  Then the same in polygon mode
 * LINE and POINT ("offset-unfilled"): a grid of quads drawn as lines over
 * the filled plane with GL_POLYGON_OFFSET_LINE pulled in front by the
 * slope term, another pushed behind it (hidden), their vertices as points
 * with GL_POLYGON_OFFSET_POINT, and lines with only GL_POLYGON_OFFSET_FILL
 * on, which GL does not offset (pushed-back fill in front of them). */
#include "gltest.h"

#define W 128
#define H 128

static void plane(float x0, float z0, float x1, float z1, float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex3f(x0, -1, z0); glVertex3f(x1, -1, z0); glVertex3f(x1, -1, z1); glVertex3f(x0, -1, z1);
    glEnd();
}

/* A grid of n x n quads over [x0, x1] x [z0, z1] on the plane y = -1. */
static void grid(float x0, float z0, float x1, float z1, int n, float r, float g, float b)
{
    int i, j;
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            float xa = x0 + (x1 - x0) * i / n, xb = x0 + (x1 - x0) * (i + 1) / n;
            float za = z0 + (z1 - z0) * j / n, zb = z0 + (z1 - z0) * (j + 1) / n;
            glVertex3f(xa, -1, za); glVertex3f(xb, -1, za); glVertex3f(xb, -1, zb); glVertex3f(xa, -1, zb);
        }
    glEnd();
}

static void unfilled(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPolygonOffset(0, 0);
    plane(-3, 1, 3, -15, 0.3f, 0.3f, 0.3f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    gt_geti("offset line", GL_POLYGON_OFFSET_LINE, 1);
    glPolygonOffset(-4, 0);
    grid(-2.5f, 0.5f, -0.2f, -8, 5, 1, 1, 1);        /* in front: visible */
    glPolygonOffset(4, 0);
    grid(0.2f, 0.5f, 2.5f, -8, 5, 1, 0.2f, 0.2f);    /* behind: hidden */
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glEnable(GL_POLYGON_OFFSET_POINT);
    gt_geti("offset point", GL_POLYGON_OFFSET_POINT, 1);
    glPolygonOffset(-4, 0);
    grid(-2.5f, -9, 2.5f, -14, 6, 0.2f, 1, 0.2f);    /* in front: visible */
    glDisable(GL_POLYGON_OFFSET_POINT);
    gt_geti("offset point off", GL_POLYGON_OFFSET_POINT, 0);
    /* lines with only OFFSET_FILL on (offset -4 if it wrongly applied to
     * them), then a filled plane with offset -2: it hides the lines only
     * if they were not offset */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-4, 0);
    grid(-1, -1, 1, -3, 2, 0.2f, 0.2f, 1);           /* not offset */
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPolygonOffset(-2, 0);
    plane(-1.2f, -0.8f, 1.2f, -3.2f, 0.9f, 0.6f, 0.1f);   /* covers them */
    glDisable(GL_POLYGON_OFFSET_FILL);
    gt_err("offset unfilled");
}

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -3);
    glRotatef(25, 1, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    plane(-3, 1, 3, -15, 0.3f, 0.3f, 0.3f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1, -1);
    plane(-1, 0, 0, -6, 0.9f, 0.2f, 0.1f);
    glPolygonOffset(-2, -64);
    plane(-0.5f, -1, 2, -3, 0.1f, 0.9f, 0.2f);
    glPolygonOffset(2, 4);
    plane(0.5f, 0.5f, 2.5f, -10, 0.1f, 0.2f, 0.9f);   /* hidden behind */
    gt_getf("offset factor", GL_POLYGON_OFFSET_FACTOR, 1);
    gt_getf("offset units", GL_POLYGON_OFFSET_UNITS, 1);
    gt_geti("offset fill", GL_POLYGON_OFFSET_FILL, 1);
    glDisable(GL_POLYGON_OFFSET_FILL);
    gt_err("offset");
    gt_save_read("offset", W, H);
    unfilled();
    gt_save_read("offset-unfilled", W, H);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
