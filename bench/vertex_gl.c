/*
 * vertex_gl.c - the llvmpipe side of bench/vertex: the workload of
 * vertex_common.h through real Mesa (OSMesa, fixed-function lighting),
 * glBegin/glNormal3f/glVertex3f or glDrawElements.  Mesa's thread count
 * comes from LP_NUM_THREADS in the environment (bench/vertex sets it).
 *
 *   vertex_gl --mode immediate|elements [--frames N]
 *
 * Prints "ms_per_frame: X" (the median; a frame is clear, draw, glFinish).
 */
#include "vertex_common.h"
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

static vx_mesh mesh;

static void draw_frame(int elements)
{
    int k, t;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (k = 0; k < VX_COPIES; k++) {
        float x, y;
        vx_offset(k, &x, &y);
        glLoadIdentity();
        glTranslatef(x, y, 0.0f);
        if (elements) {
            glDrawElements(GL_TRIANGLES, VX_NT * 3, GL_UNSIGNED_INT, mesh.idx);
        } else {
            glBegin(GL_TRIANGLES);
            for (t = 0; t < VX_NT * 3; t++) {
                const float *n = &mesh.nrm[3 * mesh.idx[t]], *p = &mesh.pos[3 * mesh.idx[t]];
                glNormal3f(n[0], n[1], n[2]);
                glVertex3f(p[0], p[1], p[2]);
            }
            glEnd();
        }
    }
    glFinish();
}

int main(int argc, char **argv)
{
    int frames = 15, elements = -1, i;
    OSMesaContext ctx;
    unsigned char *buf;
    double *ms;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--mode") && i + 1 < argc) {
            i++;
            elements = !strcmp(argv[i], "elements") ? 1 : !strcmp(argv[i], "immediate") ? 0 : -1;
        } else if (!strcmp(argv[i], "--frames") && i + 1 < argc) {
            frames = atoi(argv[++i]);
        } else {
            elements = -1;
            break;
        }
    }
    if (elements < 0 || frames < 1) {
        fprintf(stderr, "usage: vertex_gl --mode immediate|elements [--frames N]\n");
        return 2;
    }
    vx_mesh_build(&mesh);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    buf = malloc((size_t)VX_SIZE * VX_SIZE * 4);
    ms = malloc(sizeof(double) * (size_t)frames);
    if (!ctx || !buf || !ms || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, VX_SIZE, VX_SIZE)) {
        fprintf(stderr, "vertex_gl: no OSMesa context\n");
        return 1;
    }
    glViewport(0, 0, VX_SIZE, VX_SIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, vx_key_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, vx_key_dif);
    glLightfv(GL_LIGHT0, GL_SPECULAR, vx_black);
    glLightfv(GL_LIGHT1, GL_POSITION, vx_fill_pos);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, vx_fill_dif);
    glLightfv(GL_LIGHT1, GL_SPECULAR, vx_fill_spec);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, vx_mat_dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, vx_mat_spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, vx_shininess);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.pos);
    glNormalPointer(GL_FLOAT, 0, mesh.nrm);
    draw_frame(elements);   /* warm-up: shader compilation */
    for (i = 0; i < frames; i++) {
        double t0 = vx_now_ms();
        draw_frame(elements);
        ms[i] = vx_now_ms() - t0;
    }
    printf("ms_per_frame: %.4f\n", vx_median(ms, frames));
    OSMesaDestroyContext(ctx);
    free(buf);
    free(ms);
    return 0;
}
