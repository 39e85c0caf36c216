/* gl_scene: a scene of apps/common (built-in or a data/scenes file) drawn
 * the way a GL 1.x program draws a lit mesh: fixed-function state, then
 * glBegin(GL_TRIANGLES) with glNormal3fv/glVertex3fv per vertex.
 *
 *   gl_scene OUTDIR SOURCE WxH [FRAMES]
 *
 * SOURCE is builtin:NAME or a .scene file.  Writes OUTDIR/NAME.pix (gltest.h); with
 * FRAMES > 0 renders that many frames first and prints the median time of
 * one (clear, draw, glFinish) to stderr as "ms_per_frame: T" (bench/).
 * The scene library only describes the scene; every pixel comes from the
 * libOSMesa the program runs with. */
#define _POSIX_C_SOURCE 199309L
#include "gltest.h"
#include "scenefile.h"
#include <math.h>
#include <time.h>

static void mult_perspective(double fovy, double aspect, double n, double f)
{
    double t = n * tan(fovy * 3.14159265358979323846 / 360.0), r = t * aspect;
    glFrustum(-r, r, -t, t, n, f);
}

static void apply(const fp_scene *s, int w, int h)
{
    float view[16];
    int i;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    mult_perspective(s->camera.fovy_deg, (double)w / h, s->camera.znear, s->camera.zfar);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    fp_scene_view_matrix(&s->camera, view);
    glMultMatrixf(view);
    for (i = 0; i < s->nlights; i++) {
        const fp_scene_light *l = &s->lights[i];
        GLenum id = GL_LIGHT0 + (GLenum)i;
        glEnable(id);
        glLightfv(id, GL_AMBIENT, l->ambient);
        glLightfv(id, GL_DIFFUSE, l->diffuse);
        glLightfv(id, GL_SPECULAR, l->specular);
        glLightfv(id, GL_POSITION, l->position);
        glLightfv(id, GL_SPOT_DIRECTION, l->spot_direction);
        glLightf(id, GL_SPOT_EXPONENT, l->spot_exponent);
        glLightf(id, GL_SPOT_CUTOFF, l->spot_cutoff);
        glLightf(id, GL_CONSTANT_ATTENUATION, l->attenuation[0]);
        glLightf(id, GL_LINEAR_ATTENUATION, l->attenuation[1]);
        glLightf(id, GL_QUADRATIC_ATTENUATION, l->attenuation[2]);
    }
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s->global_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s->local_viewer);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s->two_side ? 1 : 0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, s->material.ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, s->material.diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s->material.specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, s->material.emission);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, s->material.shininess);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    if (s->no_cull) glDisable(GL_CULL_FACE); else glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glClearColor(s->clear_color[0], s->clear_color[1], s->clear_color[2], s->clear_color[3]);
}

static void draw(const fp_scene *s)
{
    int t, k;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (t = 0; t < s->ntriangles; t++)
        for (k = 0; k < 3; k++) {
            unsigned i = s->indices[3 * t + k];
            glNormal3fv(s->normals + 3 * i);
            glVertex3fv(s->positions + 3 * i);
        }
    glEnd();
    glFinish();
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
    fp_scene s;
    OSMesaContext ctx;
    unsigned char *buf;
    int w = 128, h = 128, frames = 0, rc, i;
    const char *src;
    if (argc < 4 || sscanf(argv[3], "%dx%d", &w, &h) != 2 || w < 1 || h < 1) {
        fprintf(stderr, "usage: gl_scene OUTDIR builtin:NAME|FILE.scene WxH [FRAMES]\n");
        return 2;
    }
    gt_init(argc, argv);
    if (argc > 4) frames = atoi(argv[4]);
    src = argv[2];
    if (strncmp(src, "builtin:", 8) == 0)
        rc = fp_scene_load_source("gl_scene", src + 8, NULL, NULL, w, h, &s, NULL);
    else
        rc = fp_scene_load_source("gl_scene", NULL, src, NULL, w, h, &s, NULL);
    if (rc == -2) return 77;   /* shared mesh absent: skip */
    if (rc) return 1;
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    buf = (unsigned char *)calloc((size_t)w * h, 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "gl_scene: no OSMesa context\n");
        return 1;
    }
    apply(&s, w, h);
    if (frames > 0) {
        double *t = (double *)malloc(sizeof(double) * (size_t)frames);
        draw(&s);   /* warm-up */
        for (i = 0; i < frames; i++) {
            double t0 = now_ms();
            draw(&s);
            t[i] = now_ms() - t0;
        }
        qsort(t, (size_t)frames, sizeof *t, cmp_d);
        fprintf(stderr, "ms_per_frame: %.3f\n", t[frames / 2]);
        free(t);
    } else {
        draw(&s);
    }
    gt_err("scene");
    gt_save_buffer(s.name, buf, w, h, 4, (size_t)w * 4, 1);
    OSMesaDestroyContext(ctx);
    free(buf);
    fp_scene_free(&s);
    return 0;
}
