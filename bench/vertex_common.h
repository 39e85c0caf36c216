/*
 * vertex_common.h - the workload of bench/vertex, shared by the fastphong
 * program (vertex.c) and the OSMesa one (vertex_gl.c), so that both submit
 * the same vertices through the same kind of calls:
 *
 *   a sphere of VX_SLICES x VX_STACKS quads (two triangles each), unit
 *   normals, lit by a directional key light and a positional fill light with
 *   a specular term (GL 1.x fixed-function lighting, per vertex, Gouraud),
 *   drawn VX_COPIES times per frame at slightly different places into a
 *   VX_SIZE^2 window: the triangles cover few pixels, so the frame time is
 *   the vertex path's (transform, lighting, clipping, set-up).
 *
 * Two ways in, counted the same way (indices, i.e. 3 per triangle, per
 * second):
 *   immediate  glBegin(GL_TRIANGLES), glNormal3f + glVertex3f per corner
 *   elements   glDrawElements(GL_TRIANGLES) on shared vertex arrays
 */
#ifndef FP_BENCH_VERTEX_COMMON_H
#define FP_BENCH_VERTEX_COMMON_H

#include <math.h>
#include <stdlib.h>
#include <time.h>

#define VX_SLICES 96
#define VX_STACKS 64
#define VX_COPIES 4
#define VX_SIZE 256
#define VX_NV ((VX_SLICES + 1) * (VX_STACKS + 1))
#define VX_NT (2 * VX_SLICES * VX_STACKS)

typedef struct vx_mesh {
    float pos[VX_NV * 3], nrm[VX_NV * 3];
    unsigned idx[VX_NT * 3];
} vx_mesh;

static inline void vx_mesh_build(vx_mesh *m)
{
    const double pi = 3.14159265358979323846;
    int i, j, v = 0, t = 0;
    for (j = 0; j <= VX_STACKS; j++)
        for (i = 0; i <= VX_SLICES; i++) {
            double th = 2.0 * pi * i / VX_SLICES, ph = pi * j / VX_STACKS;
            double n[3] = { sin(ph) * cos(th), cos(ph), sin(ph) * sin(th) };
            int k;
            for (k = 0; k < 3; k++) {
                m->nrm[3 * v + k] = (float)n[k];
                m->pos[3 * v + k] = (float)(0.2 * n[k]);
            }
            v++;
        }
    for (j = 0; j < VX_STACKS; j++)
        for (i = 0; i < VX_SLICES; i++) {
            unsigned a = (unsigned)(j * (VX_SLICES + 1) + i), b = a + 1;
            unsigned c = a + VX_SLICES + 1, d = c + 1;
            m->idx[t++] = a; m->idx[t++] = c; m->idx[t++] = b;
            m->idx[t++] = b; m->idx[t++] = c; m->idx[t++] = d;
        }
}

/* Copy k of the frame: its offset in eye space (x, y). */
static inline void vx_offset(int k, float *x, float *y)
{
    *x = -0.5f + 0.33f * (float)(k % 4);
    *y = 0.25f * (float)(k / 4) - 0.1f;
}

/* Lights and material (GL 1.x parameters). */
static const float vx_key_pos[4] = { -0.4f, 0.7f, 0.6f, 0.0f };
static const float vx_key_dif[4] = { 0.85f, 0.85f, 0.85f, 1.0f };
static const float vx_fill_pos[4] = { 1.5f, 0.5f, 1.2f, 1.0f };
static const float vx_fill_dif[4] = { 0.35f, 0.35f, 0.4f, 1.0f };
static const float vx_fill_spec[4] = { 0.5f, 0.5f, 0.55f, 1.0f };
static const float vx_black[4] = { 0.0f, 0.0f, 0.0f, 1.0f };
static const float vx_mat_dif[4] = { 0.55f, 0.6f, 0.7f, 1.0f };
static const float vx_mat_spec[4] = { 0.6f, 0.6f, 0.6f, 1.0f };
static const float vx_shininess = 40.0f;

static inline double vx_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static inline int vx_cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static inline double vx_median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, vx_cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Million indices per second from the median frame time. */
static inline double vx_rate(double ms)
{
    return ms > 0.0 ? (double)VX_NT * 3 * VX_COPIES / (ms * 1e3) : 0.0;
}

#endif
