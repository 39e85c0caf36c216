/* gl_offset: glPolygonOffset on a tilted perspective plane: decals drawn
 * coplanar with offset -1,-1 in front, a plane pushed back by +2,+4
 * behind an equal one, and the queries. */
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
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
