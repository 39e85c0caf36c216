/* gl_threads: immediate-mode batches resolved on the batch's own thread
 * (lib/gl/glbatch.c, "The resolver") give the pixels and depths of the
 * calling thread resolving alone.  Linked straight to fastphong's
 * libOSMesa.so.8 (no Mesa, no image files), so the sanitizer stages run
 * it too (suites 'sanitize' and 'thread').
 *
 * One program draws the same frames in contexts made with
 * FASTPHONG_THREADS=1 (no resolver: the calling thread resolves), 2 and 3,
 * and with 1 and 2 under FASTPHONG_RESOLVE_SPLIT=1 (every resolve split in
 * two parts looked up apart, the second appended), and compares the
 * colour and depth buffers byte for byte.  The frames
 * hand the resolver ranges and then touch the batch while it may hold
 * one: a lit mesh of 120k vertices with repeats (the look-ups), colours
 * changing between repeats of a position, a glReadPixels and glGet of the
 * current normal between two pairs of one batch, a glMaterial inside a pair (the
 * pair goes on in the core's immediate mode), a long strip (few repeats:
 * the look-up stops), many short pairs, and a context destroyed in the
 * middle of a pair.  Each frame must also cover a minimum of pixels, so
 * that a frame drawing nothing cannot pass. */
#define _POSIX_C_SOURCE 200809L
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 160
#define H 160
#define NF 5           /* frames */
#define SEG 100        /* the sphere's grid: SEG x SEG quads as triangles */

static int failures;

#define CHECK(cond, ...)                                                      \
    do {                                                                      \
        if (!(cond)) { printf("FAIL %s:%d: ", __FILE__, __LINE__);            \
                       printf(__VA_ARGS__); printf("\n"); failures++; }       \
    } while (0)

static void sphere_vertex(int i, int j, float r)
{
    const float pi = 3.14159265f;
    float th = pi * (float)i / SEG, ph = 2 * pi * (float)j / SEG;
    float x = sinf(th) * cosf(ph), y = cosf(th), z = sinf(th) * sinf(ph);
    glNormal3f(x, y, z);
    glVertex3f(r * x, r * y, r * z);
}

/* SEG x SEG quads as GL_TRIANGLES: 6 SEG^2 vertices, each position given
 * about six times.  mid: what happens halfway through the pair. */
static void sphere(float r, int mid)
{
    int i, j;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < SEG; i++) {
        if (i == SEG / 2) {
            if (mid == 1) {
                /* between two pairs of one batch: both read what was given */
                GLfloat n[4];
                unsigned char probe[4];
                glEnd();
                glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, probe);
                glGetFloatv(GL_CURRENT_NORMAL, n);
                CHECK(probe[0] | probe[1] | probe[2], "half a sphere drawn: centre not drawn");
                CHECK(fabsf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2] - 1) < 1e-5f,
                      "current normal (%g %g %g) is not the last one given", n[0], n[1], n[2]);
                glBegin(GL_TRIANGLES);
            } else if (mid == 2) {
                static const GLfloat red[4] = { 0.9f, 0.2f, 0.1f, 1 };
                glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
            }
        }
        for (j = 0; j < SEG; j++) {
            if (i > SEG / 3 && i < SEG / 3 + 8) glColor3f(0.2f + 0.01f * j, 0.5f, 0.7f);
            sphere_vertex(i, j, r);     sphere_vertex(i + 1, j, r); sphere_vertex(i + 1, j + 1, r);
            sphere_vertex(i, j, r);     sphere_vertex(i + 1, j + 1, r); sphere_vertex(i, j + 1, r);
        }
    }
    glEnd();
}

/* A strip of 2 * 15000 vertices, none repeated. */
static void strip(void)
{
    int k;
    glBegin(GL_TRIANGLE_STRIP);
    for (k = 0; k < 15000; k++) {
        float x = -0.95f + 1.9f * (float)k / 15000;
        glColor3f((float)(k % 7) / 7, 0.3f, 0.6f);
        glNormal3f(0, 0, 1);
        glVertex3f(x, -0.95f, 0.5f);
        glVertex3f(x + 0.0001f, -0.8f + 0.05f * sinf(0.01f * (float)k), 0.5f);
    }
    glEnd();
}

/* Many short pairs of one mode: one batch, hand-offs between pairs. */
static void short_pairs(void)
{
    int k;
    for (k = 0; k < 6000; k++) {
        float x = -0.9f + 1.8f * (float)(k % 60) / 60, y = 0.6f + 0.3f * (float)(k / 60) / 100;
        glBegin(GL_TRIANGLES);
        glColor3f(0.9f, (float)(k % 11) / 11, 0.2f);
        glNormal3f(0, 0, 1);
        glVertex3f(x, y, 0.2f); glVertex3f(x + 0.03f, y, 0.2f); glVertex3f(x, y + 0.03f, 0.2f);
        glEnd();
    }
}

static void state(void)
{
    static const GLfloat pos[4] = { 0.4f, 0.6f, 1.0f, 0.0f }, spec[4] = { 1, 1, 1, 1 };
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Frame f into rgba and depth; the number of pixels not of the clear
 * colour. */
static int frame(int f, unsigned char *rgba, unsigned *depth)
{
    int k, drawn = 0;
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    switch (f) {
    case 0: sphere(0.9f, 0); break;
    case 1: sphere(0.85f, 1); break;   /* radii differ: no frame's vertices */
    case 2: sphere(0.8f, 2); break;    /* are those left in memory by the last */
    case 3: strip(); short_pairs(); break;
    case 4:
        glEnable(GL_COLOR_MATERIAL);   /* every glEnd draws its pair */
        sphere(0.7f, 0);
        glDisable(GL_COLOR_MATERIAL);
        short_pairs();
        break;
    }
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
    CHECK(glGetError() == GL_NO_ERROR, "frame %d: GL error", f);
    for (k = 0; k < W * H; k++) drawn += rgba[4 * k] | rgba[4 * k + 1] | rgba[4 * k + 2] ? 1 : 0;
    return drawn;
}

/* thread counts, and whether FASTPHONG_RESOLVE_SPLIT=1 forces the split
 * resolve (glbatch.c: a tail resolved with a table of its own, then
 * appended) */
#define NRUN 5
static const char *const thread_counts[NRUN] = { "1", "2", "3", "1", "2" };
static const int split_run[NRUN] = { 0, 0, 0, 1, 1 };
static const int min_drawn[NF] = { 15000, 14000, 12000, 2500, 12000 };

int main(void)
{
    static unsigned char buf[W * H * 4], rgba[NRUN][NF][W * H * 4];
    static unsigned depth[NRUN][NF][W * H];
    int t, f;
    for (t = 0; t < NRUN; t++) {
        OSMesaContext ctx;
        setenv("FASTPHONG_THREADS", thread_counts[t], 1);
        if (split_run[t]) setenv("FASTPHONG_RESOLVE_SPLIT", "1", 1);
        else unsetenv("FASTPHONG_RESOLVE_SPLIT");
        ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
        CHECK(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "context");
        if (!ctx) return 1;
        state();
        for (f = 0; f < NF; f++) {
            int drawn = frame(f, rgba[t][f], depth[t][f]);
            CHECK(drawn >= min_drawn[f], "threads %s%s frame %d: %d pixels drawn, want >= %d",
                  thread_counts[t], split_run[t] ? " split" : "", f, drawn, min_drawn[f]);
        }
        /* destroyed in the middle of a pair, with ranges handed off */
        glBegin(GL_TRIANGLES);
        for (f = 0; f < 3 * 20000; f++) { glNormal3f(0, 0, 1); glVertex3f(0.001f * (f % 997), 0, 0); }
        OSMesaDestroyContext(ctx);
    }
    for (t = 1; t < NRUN; t++)
        for (f = 0; f < NF; f++) {
            int k, nc = 0, nd = 0;
            for (k = 0; k < W * H * 4; k++) nc += rgba[t][f][k] != rgba[0][f][k];
            for (k = 0; k < W * H; k++) nd += depth[t][f][k] != depth[0][f][k];
            CHECK(nc == 0 && nd == 0, "threads %s%s frame %d: %d colour bytes, %d depths differ from 1 thread",
                  thread_counts[t], split_run[t] ? " split" : "", f, nc, nd);
        }
    if (failures) printf("%d failures\n", failures);
    else printf("gl_threads: ok\n");
    return failures != 0;
}
