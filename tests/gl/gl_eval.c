/* gl_eval: evaluators and GLU NURBS on them: glMap1/glMap2 (float and
 * double), glEvalCoord, glMapGrid with glEvalMesh (points, lines, fill)
 * and glEvalPoint, colour and normal maps, GL_AUTO_NORMAL on a lit
 * bicubic patch and on a rational one, glMap compiled into a list,
 * gluNurbsSurface and gluNurbsCurve; glGetMap and the grid queries; the
 * current colour left as it was; errors. */
#include "gltest.h"
#include <GL/glu.h>

#define W 128
#define H 128

static void frame(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

static void lit(void)
{
    static const GLfloat pos[4] = { 0.4f, 0.6f, 1.0f, 0.0f }, spec[4] = { 0.6f, 0.6f, 0.6f, 1 },
                         dif[4] = { 0.8f, 0.5f, 0.2f, 1 };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
}

static void unlit(void)
{
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
}

/* the bicubic patch of the GL red book's bezmesh */
static GLfloat patch[4][4][3] = {
    { { -1.5f, -1.5f, 4.0f }, { -0.5f, -1.5f, 2.0f }, { 0.5f, -1.5f, -1.0f }, { 1.5f, -1.5f, 2.0f } },
    { { -1.5f, -0.5f, 1.0f }, { -0.5f, -0.5f, 3.0f }, { 0.5f, -0.5f, 0.0f }, { 1.5f, -0.5f, -1.0f } },
    { { -1.5f, 0.5f, 4.0f }, { -0.5f, 0.5f, 0.0f }, { 0.5f, 0.5f, 3.0f }, { 1.5f, 0.5f, 4.0f } },
    { { -1.5f, 1.5f, -2.0f }, { -0.5f, 1.5f, -2.0f }, { 0.5f, 1.5f, 0.0f }, { 1.5f, 1.5f, -1.0f } } };

static void view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.0, 4.0, -4.0, 4.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(-55.0f, 1, 0, 0);
    glRotatef(20.0f, 0, 0, 1);
}

static void curves(void)
{
    static const GLfloat ctrl[4][3] = { { -0.9f, -0.8f, 0 }, { -0.4f, 0.9f, 0 }, { 0.3f, -0.9f, 0 }, { 0.9f, 0.7f, 0 } };
    static const GLdouble ctrld[3][3] = { { -0.9f, 0.9f, 0 }, { 0.0f, -0.2f, 0 }, { 0.9f, 0.9f, 0 } };
    static const GLfloat col[2][4] = { { 1, 0.2f, 0.1f, 1 }, { 0.1f, 0.4f, 1, 1 } };
    GLint order;
    GLfloat dom[2], cur[4];
    int i;
    frame();
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &ctrl[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, &col[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 40; i++) glEvalCoord1f((GLfloat)i / 40.0f);
    glEnd();
    gt_getf("current color after evaluation", GL_CURRENT_COLOR, 4);
    glMap1d(GL_MAP1_VERTEX_3, 2.0, 4.0, 3, 3, &ctrld[0][0]);
    glMapGrid1d(12, 2.0, 4.0);
    glEvalMesh1(GL_POINT, 0, 12);
    glEvalMesh1(GL_LINE, 3, 9);
    glBegin(GL_POINTS);
    glEvalPoint1(6);
    glEnd();
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
    glGetMapfv(GL_MAP1_VERTEX_3, GL_DOMAIN, dom);
    printf("map1 order %d domain %g %g\n", order, dom[0], dom[1]);
    glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF, &cur[0]);
    printf("map1 colour first coefficients %g %g %g %g\n", cur[0], cur[1], cur[2], cur[3]);
    gt_geti("map1 grid segments", GL_MAP1_GRID_SEGMENTS, 1);
    gt_getf("map1 grid domain", GL_MAP1_GRID_DOMAIN, 2);
    gt_geti("map1 vertex 3 enabled", GL_MAP1_VERTEX_3, 1);
    glDisable(GL_MAP1_VERTEX_3);
    glDisable(GL_MAP1_COLOR_4);
    gt_err("curves");
    gt_save_read("curves", W, H);
}

static void surface(void)
{
    frame();
    view();
    lit();
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patch[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(16, 0.0f, 1.0f, 16, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 16, 0, 16);
    gt_geti("map2 grid segments", GL_MAP2_GRID_SEGMENTS, 2);
    gt_getf("map2 grid domain", GL_MAP2_GRID_DOMAIN, 4);
    gt_geti("auto normal", GL_AUTO_NORMAL, 1);
    gt_err("surface");
    gt_save_read("surface", W, H);
    unlit();
}

/* a rational patch (MAP2_VERTEX_4), compiled into a list, drawn twice */
static void rational(void)
{
    GLdouble pts[3][3][4];
    GLuint l;
    int i, j;
    for (j = 0; j < 3; j++)
        for (i = 0; i < 3; i++) {
            double w = (i == 1 || j == 1) ? 0.7 : 1.0;
            pts[j][i][0] = (i - 1) * 1.6 * w;
            pts[j][i][1] = (j - 1) * 1.6 * w;
            pts[j][i][2] = ((i == 1) + (j == 1)) * 1.2 * w;
            pts[j][i][3] = w;
        }
    frame();
    view();
    lit();
    l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glMap2d(GL_MAP2_VERTEX_4, 0, 1, 4, 3, 0, 1, 12, 3, &pts[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2d(10, 0.0, 1.0, 8, 0.0, 1.0);
    glEvalMesh2(GL_FILL, 0, 10, 0, 8);
    glEndList();
    glTranslatef(-1.6f, 0, 0);
    glCallList(l);
    glTranslatef(3.2f, 0, 0);
    glCallList(l);
    glDeleteLists(l, 1);
    glDisable(GL_MAP2_VERTEX_4);
    gt_err("rational");
    gt_save_read("rational", W, H);
    unlit();
}

/* colour and normal maps; meshes of lines and points; glEvalPoint2 */
static void maps(void)
{
    static const GLfloat col[2][2][4] = { { { 1, 0, 0, 1 }, { 0, 1, 0, 1 } }, { { 0, 0, 1, 1 }, { 1, 1, 0, 1 } } };
    static const GLfloat nrm[2][2][3] = { { { -0.5f, -0.5f, 1 }, { 0.5f, -0.5f, 1 } }, { { -0.5f, 0.5f, 1 }, { 0.5f, 0.5f, 1 } } };
    static const GLfloat quad[2][2][3] = { { { -0.9f, -0.9f, 0 }, { 0.9f, -0.9f, 0 } }, { { -0.9f, 0.9f, 0 }, { 0.9f, 0.9f, 0 } } };
    frame();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &quad[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &col[0][0][0]);
    glMap2f(GL_MAP2_NORMAL, 0, 1, 3, 2, 0, 1, 6, 2, &nrm[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(8, 0.0f, 0.5f, 8, 0.0f, 0.5f);
    glEvalMesh2(GL_FILL, 0, 8, 0, 8);
    glMapGrid2f(6, 0.5f, 1.0f, 6, 0.5f, 1.0f);
    glEvalMesh2(GL_LINE, 0, 6, 0, 6);
    glMapGrid2f(6, 0.5f, 1.0f, 6, 0.0f, 0.5f);
    glEvalMesh2(GL_POINT, 0, 6, 0, 6);
    glDisable(GL_MAP2_COLOR_4);
    lit();
    glEnable(GL_MAP2_NORMAL);
    glMapGrid2f(8, 0.0f, 0.5f, 8, 0.5f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 8, 0, 8);
    unlit();
    glDisable(GL_MAP2_NORMAL);
    glColor3f(1, 1, 1);
    glBegin(GL_POINTS);
    glEvalPoint2(4, 4);
    glEnd();
    glDisable(GL_MAP2_VERTEX_3);
    gt_err("maps");
    gt_save_read("maps", W, H);
}

static void nurbs(void)
{
    static GLfloat knots[8] = { 0, 0, 0, 0, 1, 1, 1, 1 };
    static GLfloat cknots[8] = { 0, 0, 0, 0, 1, 1, 1, 1 };
    static GLfloat curve[4][3] = { { -3.5f, -3.5f, 0 }, { -1, 3.5f, 0 }, { 1, -3.5f, 0 }, { 3.5f, 3.5f, 0 } };
    GLUnurbsObj *n = gluNewNurbsRenderer();
    frame();
    view();
    lit();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);   /* GLU's normals face away here */
    glEnable(GL_AUTO_NORMAL);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(n, GLU_U_STEP, 12);
    gluNurbsProperty(n, GLU_V_STEP, 12);
    gluNurbsProperty(n, GLU_DISPLAY_MODE, GLU_FILL);
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, knots, 8, knots, 4 * 3, 3, &patch[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(n);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    unlit();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 0.3f);
    gluBeginCurve(n);
    gluNurbsCurve(n, 8, cknots, 3, &curve[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(n);
    gluDeleteNurbsRenderer(n);
    gt_err("nurbs");
    gt_save_read("nurbs", W, H);
}

static void errors(void)
{
    static const GLfloat p[6] = { 0, 0, 0, 1, 1, 0 };
    glMap1f(GL_TEXTURE_2D, 0, 1, 3, 2, p);   /* bad target */
    gt_err("map bad target");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, p);   /* order 0 */
    gt_err("map order 0");
    glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, p);   /* empty domain */
    gt_err("map empty domain");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, p);   /* stride below 3 */
    gt_err("map stride");
    glMapGrid1f(0, 0, 1);
    gt_err("grid of 0");
    glEvalMesh1(GL_FILL, 0, 1);
    gt_err("mesh1 fill");
    glEvalMesh2(GL_POLYGON, 0, 1, 0, 1);
    gt_err("mesh2 bad mode");
    glBegin(GL_POINTS);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, p);
    glEnd();
    gt_err("map inside begin");
}

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    curves();
    surface();
    rational();
    maps();
    nurbs();
    errors();
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
