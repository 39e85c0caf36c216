/* gl_lighting: GLU quadrics (gluSphere, gluCylinder, gluDisk,
 * gluPartialDisk) lit by directional, positional and spot lights; two-sided
 * lighting, colour material, local viewer, emission, GL_NORMALIZE and
 * GL_RESCALE_NORMAL under scaling; glGetLight and glGetMaterial values. */
#include "gltest.h"
#include <GL/glu.h>

#define W 128
#define H 128

static void setup_view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 1.5, 6, 0, 0, 0, 0, 1, 0);
}

static void scene(GLUquadric *q)
{
    glPushMatrix();
    glTranslatef(-1.1f, 0.6f, 0);
    gluSphere(q, 0.8, 24, 16);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.1f, 0.0f, 0);
    glRotatef(-70, 1, 0, 0);
    gluCylinder(q, 0.6, 0.3, 1.4, 20, 4);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-0.9f, -1.2f, 0.5f);
    glRotatef(-60, 1, 0, 0);
    gluDisk(q, 0.2, 0.7, 20, 3);
    glTranslatef(1.5f, 0, 0);
    gluPartialDisk(q, 0.1, 0.6, 16, 2, 30, 240);
    glPopMatrix();
}

static void print_light(const char *tag, GLenum l)
{
    GLfloat v[4];
    GLint iv[4];
    glGetLightfv(l, GL_POSITION, v);
    printf("%s position: %.4g %.4g %.4g %.4g\n", tag, v[0], v[1], v[2], v[3]);
    glGetLightfv(l, GL_SPOT_DIRECTION, v);
    printf("%s spot dir: %.4g %.4g %.4g\n", tag, v[0], v[1], v[2]);
    glGetLightfv(l, GL_DIFFUSE, v);
    printf("%s diffuse: %.4g %.4g %.4g %.4g\n", tag, v[0], v[1], v[2], v[3]);
    glGetLightiv(l, GL_SPOT_CUTOFF, iv);
    printf("%s cutoff: %d\n", tag, iv[0]);
}

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    GLUquadric *q;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    q = gluNewQuadric();
    gluQuadricNormals(q, GLU_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    setup_view();

    /* 1: one directional white light, specular material */
    {
        const GLfloat pos[4] = { 1, 1, 1, 0 }, spec[4] = { 1, 1, 1, 1 }, diff[4] = { 0.8f, 0.3f, 0.2f, 1 };
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diff);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        scene(q);
        gt_err("directional");
        gt_save_read("directional", W, H);
        print_light("light0", GL_LIGHT0);
    }
    /* 2: positional + spot light, attenuation, local viewer, emission */
    {
        const GLfloat p1[4] = { -2, 2, 2, 1 }, d1[4] = { 0.2f, 0.5f, 1, 1 };
        const GLfloat p2[4] = { 0, 3, 1, 1 }, sd[3] = { 0, -1, -0.3f }, d2[4] = { 1, 1, 0.5f, 1 };
        const GLfloat em[4] = { 0.1f, 0, 0.05f, 1 }, amb[4] = { 0.1f, 0.1f, 0.1f, 1 };
        glLightfv(GL_LIGHT1, GL_POSITION, p1);
        glLightfv(GL_LIGHT1, GL_DIFFUSE, d1);
        glLightfv(GL_LIGHT1, GL_SPECULAR, d1);
        glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
        glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.02f);
        glEnable(GL_LIGHT1);
        glLightfv(GL_LIGHT2, GL_POSITION, p2);
        glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, sd);
        glLightfv(GL_LIGHT2, GL_DIFFUSE, d2);
        glLighti(GL_LIGHT2, GL_SPOT_CUTOFF, 35);
        glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 8);
        glEnable(GL_LIGHT2);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
        glMaterialfv(GL_FRONT, GL_EMISSION, em);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        scene(q);
        gt_err("lights");
        gt_save_read("lights", W, H);
        print_light("light1", GL_LIGHT1);
        print_light("light2", GL_LIGHT2);
        gt_geti("local viewer", GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
        gt_getf("model ambient", GL_LIGHT_MODEL_AMBIENT, 4);
        glDisable(GL_LIGHT1);
        glDisable(GL_LIGHT2);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    }
    /* 3: two-sided lighting on open cylinders seen inside, back material */
    {
        const GLfloat back[4] = { 0.2f, 0.8f, 0.3f, 1 };
        glMaterialfv(GL_BACK, GL_DIFFUSE, back);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glPushMatrix();
        glRotatef(-20, 1, 0, 0);
        glTranslatef(-1.1f, 0, -1);
        gluCylinder(q, 0.7, 0.7, 2.5, 24, 2);
        glTranslatef(2.2f, 0, 0);
        gluCylinder(q, 0.5, 0.9, 2.5, 24, 2);
        glPopMatrix();
        gt_err("twoside");
        gt_save_read("twoside", W, H);
        gt_geti("two side", GL_LIGHT_MODEL_TWO_SIDE, 1);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    }
    /* 4: colour material (ambient and diffuse, then specular) with
     * per-vertex colours; NORMALIZE and RESCALE_NORMAL under scaling */
    {
        GLfloat v[4];
        glEnable(GL_COLOR_MATERIAL);
        glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glColor3f(0.2f, 0.4f, 0.9f);
        glPushMatrix();
        glTranslatef(-1.1f, 0.6f, 0);
        glScalef(0.5f, 0.5f, 0.5f);
        glEnable(GL_NORMALIZE);
        gluSphere(q, 1.6, 24, 16);
        glDisable(GL_NORMALIZE);
        glPopMatrix();
        glColor3f(0.9f, 0.6f, 0.1f);
        glPushMatrix();
        glTranslatef(1.1f, 0.6f, 0);
        glScalef(2, 2, 2);
        glEnable(GL_RESCALE_NORMAL);
        gluSphere(q, 0.4, 24, 16);
        glDisable(GL_RESCALE_NORMAL);
        glPopMatrix();
        glColorMaterial(GL_FRONT, GL_SPECULAR);
        glColor3f(0.1f, 1.0f, 0.1f);
        glPushMatrix();
        glTranslatef(0, -1.1f, 0.5f);
        gluSphere(q, 0.6, 20, 12);
        glPopMatrix();
        glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
        glBegin(GL_TRIANGLES);
        glNormal3f(0, 0, 1);
        glColor3f(1, 0, 0); glVertex3f(-2.2f, -2.0f, -1);
        glColor3f(0, 1, 0); glVertex3f(-1.0f, -2.0f, -1);
        glColor3f(0, 0, 1); glVertex3f(-1.6f, -0.9f, -1);
        glEnd();
        gt_err("colormaterial");
        gt_save_read("colormaterial", W, H);
        glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
        printf("front diffuse: %.4g %.4g %.4g %.4g\n", v[0], v[1], v[2], v[3]);
        glGetMaterialfv(GL_FRONT, GL_SPECULAR, v);
        printf("front specular: %.4g %.4g %.4g %.4g\n", v[0], v[1], v[2], v[3]);
        glGetMaterialfv(GL_BACK, GL_DIFFUSE, v);
        printf("back diffuse: %.4g %.4g %.4g %.4g\n", v[0], v[1], v[2], v[3]);
        glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
        printf("shininess: %.4g\n", v[0]);
        gt_geti("cm face", GL_COLOR_MATERIAL_FACE, 1);
        gt_geti("cm param", GL_COLOR_MATERIAL_PARAMETER, 1);
        gt_geti("lighting", GL_LIGHTING, 1);
        gt_geti("light0", GL_LIGHT0, 1);
        gt_geti("light1", GL_LIGHT1, 1);
        gt_geti("max lights", GL_MAX_LIGHTS, 1);
        glDisable(GL_COLOR_MATERIAL);
    }
    /* 5: flat-shaded lit sphere, matrices queried */
    glShadeModel(GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene(q);
    gt_err("flat");
    gt_save_read("flat", W, H);
    gt_getf("modelview", GL_MODELVIEW_MATRIX, 16);
    gt_getf("projection", GL_PROJECTION_MATRIX, 16);
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
