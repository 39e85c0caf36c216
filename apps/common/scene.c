/*
 * scene.c - procedural scenes and the code that loads a scene description
 * into a fastphong context.  See scene.h for the conventions.
 */
#include "scene.h"

#include <ctype.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI_D 3.14159265358979323846

/* ---- small vector helpers ---------------------------------------------- */

static void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a; d[1] = b; d[2] = c; d[3] = e;
}

static void set3(float d[3], float a, float b, float c)
{
    d[0] = a; d[1] = b; d[2] = c;
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Normalizes v in place; a zero vector stays zero.  Returns the length. */
static double normalize3(double v[3])
{
    double len = sqrt(dot3(v, v));
    if (len > 0.0) {
        v[0] /= len; v[1] /= len; v[2] /= len;
    }
    return len;
}

/* ---- scene lifetime ------------------------------------------------------ */

/* GL's defaults for LIGHT0: white, directional from +z, no spot. */
static void light_init(fp_scene_light *l)
{
    memset(l, 0, sizeof *l);
    set4(l->ambient, 0.0f, 0.0f, 0.0f, 1.0f);
    set4(l->diffuse, 1.0f, 1.0f, 1.0f, 1.0f);
    set4(l->specular, 1.0f, 1.0f, 1.0f, 1.0f);
    set4(l->position, 0.0f, 0.0f, 1.0f, 0.0f);
    set3(l->spot_direction, 0.0f, 0.0f, -1.0f);
    l->spot_cutoff = 180.0f;
    l->attenuation[0] = 1.0f;
}

void fp_scene_init(fp_scene *s)
{
    int i;

    memset(s, 0, sizeof *s);
    for (i = 0; i < FP_SCENE_MAX_LIGHTS; i++)
        light_init(&s->lights[i]);
    /* A valid camera even before framing: at +z looking at the origin. */
    set3(s->camera.eye, 0.0f, 0.0f, 5.0f);
    set3(s->camera.up, 0.0f, 1.0f, 0.0f);
    s->camera.fovy_deg = 30.0f;
    s->camera.znear = 1.0f;
    s->camera.zfar = 10.0f;
    /* GL defaults for the material and the light model. */
    set4(s->material.ambient, 0.2f, 0.2f, 0.2f, 1.0f);
    set4(s->material.diffuse, 0.8f, 0.8f, 0.8f, 1.0f);
    set4(s->material.specular, 0.0f, 0.0f, 0.0f, 1.0f);
    set4(s->material.emission, 0.0f, 0.0f, 0.0f, 1.0f);
    set4(s->global_ambient, 0.2f, 0.2f, 0.2f, 1.0f);
    set4(s->clear_color, 0.0f, 0.0f, 0.0f, 1.0f);
}

void fp_scene_free(fp_scene *s)
{
    free(s->positions);
    free(s->normals);
    free(s->indices);
    fp_scene_init(s);
}

/* Allocates the mesh arrays for nv vertices and nt triangles. */
static int mesh_alloc(fp_scene *s, int nv, int nt)
{
    s->positions = (float *)malloc((size_t)nv * 3 * sizeof(float));
    s->normals = (float *)malloc((size_t)nv * 3 * sizeof(float));
    s->indices = (unsigned *)malloc((size_t)nt * 3 * sizeof(unsigned));
    if (!s->positions || !s->normals || !s->indices)
        return -1;
    s->nvertices = 0;   /* the generators below append */
    s->ntriangles = 0;
    return 0;
}

fp_scene_light *fp_scene_add_light(fp_scene *s)
{
    fp_scene_light *l;
    if (s->nlights >= FP_SCENE_MAX_LIGHTS)
        return NULL;
    l = &s->lights[s->nlights++];
    light_init(l);
    return l;
}

/* ---- procedural meshes --------------------------------------------------- */

static void put_vertex(fp_scene *s, const double p[3], const double n[3])
{
    float *pp = s->positions + 3 * s->nvertices;
    float *nn = s->normals + 3 * s->nvertices;
    int k;
    for (k = 0; k < 3; k++) {
        pp[k] = (float)p[k];
        nn[k] = (float)n[k];
    }
    s->nvertices++;
}

static void put_triangle(fp_scene *s, int a, int b, int c)
{
    unsigned *t = s->indices + 3 * s->ntriangles;
    t[0] = (unsigned)a; t[1] = (unsigned)b; t[2] = (unsigned)c;
    s->ntriangles++;
}

/* UV sphere unit normal at longitude phi (0 faces +z, grows towards +x)
 * and latitude theta (+pi/2 is the +y pole). */
static void sphere_normal(double phi, double theta, double n[3])
{
    n[0] = cos(theta) * sin(phi);
    n[1] = sin(theta);
    n[2] = cos(theta) * cos(phi);
}

static void sphere_counts(int slices, int stacks, int *nv, int *nt)
{
    *nv += 2 + slices * (stacks - 1);
    *nt += 2 * slices * (stacks - 1);
}

/* UV sphere with single pole vertices (no degenerate triangles):
 * ring k (latitude -90 + 180 k/stacks degrees) has `slices` vertices at
 * longitudes 360 i/slices; ring 0 and ring `stacks` are the poles.  The
 * quad between rings k, k+1 and longitudes i, i+1 is split along the
 * diagonal (i,k)-(i+1,k+1) into (i,k),(i+1,k),(i+1,k+1) and
 * (i,k),(i+1,k+1),(i,k+1), both counter-clockwise seen from outside. */
static void add_sphere(fp_scene *s, const double center[3], double radius,
                       int slices, int stacks)
{
    int base = s->nvertices;
    int north = base + 1 + slices * (stacks - 1);
    int i, k;
    double n[3], p[3];

#define SPHERE_VID(i, k) ((k) == 0 ? base : (k) == stacks ? north : \
                          base + 1 + ((k) - 1) * slices + (i) % slices)
    for (k = 0; k <= stacks; k++) {
        double theta = -PI_D / 2 + PI_D * k / stacks;
        int count = (k == 0 || k == stacks) ? 1 : slices;
        for (i = 0; i < count; i++) {
            int c;
            if (count == 1) {            /* exact pole normals */
                n[0] = 0.0;
                n[1] = k == 0 ? -1.0 : 1.0;
                n[2] = 0.0;
            } else {
                sphere_normal(2.0 * PI_D * i / slices, theta, n);
            }
            for (c = 0; c < 3; c++)
                p[c] = center[c] + radius * n[c];
            put_vertex(s, p, n);
        }
    }
    for (k = 0; k < stacks; k++) {
        for (i = 0; i < slices; i++) {
            int a = SPHERE_VID(i, k), b = SPHERE_VID(i + 1, k);
            int c = SPHERE_VID(i + 1, k + 1), d = SPHERE_VID(i, k + 1);
            if (k != 0)          /* a == b at the south pole */
                put_triangle(s, a, b, c);
            if (k + 1 != stacks) /* c == d at the north pole */
                put_triangle(s, a, c, d);
        }
    }
#undef SPHERE_VID
}

static void torus_counts(int major, int minor, int *nv, int *nt)
{
    *nv += major * minor;
    *nt += 2 * major * minor;
}

/* Torus around the y axis (ring radius R, tube radius r), then rotated by
 * tilt_deg about the x axis and moved to center.  Vertex (i,j) sits at
 * u = 2 pi i/major around the axis and v = 2 pi j/minor around the tube:
 *   n = (cos v cos u, sin v, cos v sin u),  p = (R (cos u, 0, sin u) + r n).
 * Since dp/dv x dp/du points along +n, the triangles (i,j),(i,j+1),
 * (i+1,j+1) and (i,j),(i+1,j+1),(i+1,j) are counter-clockwise from
 * outside. */
static void add_torus(fp_scene *s, const double center[3], double R, double r,
                      int major, int minor, double tilt_deg)
{
    int base = s->nvertices;
    double ct = cos(tilt_deg * PI_D / 180.0), st = sin(tilt_deg * PI_D / 180.0);
    int i, j;

    for (i = 0; i < major; i++) {
        double u = 2.0 * PI_D * i / major;
        for (j = 0; j < minor; j++) {
            double v = 2.0 * PI_D * j / minor;
            double n0[3], p0[3], n[3], p[3];
            n0[0] = cos(v) * cos(u);
            n0[1] = sin(v);
            n0[2] = cos(v) * sin(u);
            p0[0] = R * cos(u) + r * n0[0];
            p0[1] = r * n0[1];
            p0[2] = R * sin(u) + r * n0[2];
            /* rotation about x: y' = y cos - z sin, z' = y sin + z cos */
            n[0] = n0[0];
            n[1] = n0[1] * ct - n0[2] * st;
            n[2] = n0[1] * st + n0[2] * ct;
            p[0] = center[0] + p0[0];
            p[1] = center[1] + p0[1] * ct - p0[2] * st;
            p[2] = center[2] + p0[1] * st + p0[2] * ct;
            put_vertex(s, p, n);
        }
    }
    for (i = 0; i < major; i++) {
        int i1 = (i + 1) % major;
        for (j = 0; j < minor; j++) {
            int j1 = (j + 1) % minor;
            int a = base + i * minor + j, b = base + i * minor + j1;
            int c = base + i1 * minor + j1, d = base + i1 * minor + j;
            put_triangle(s, a, b, c);
            put_triangle(s, a, c, d);
        }
    }
}

/* ---- appending procedural geometry --------------------------------------- */

/* Grows the mesh arrays by nv vertices and nt triangles (contents kept). */
static int mesh_grow(fp_scene *s, int nv, int nt)
{
    size_t v = (size_t)s->nvertices + (size_t)nv;
    size_t t = (size_t)s->ntriangles + (size_t)nt;
    float *p, *n;
    unsigned *ix;
    if (v > 0x7fffffff / 3 || t > 0x7fffffff / 3)
        return -1;
    p = (float *)realloc(s->positions, v * 3 * sizeof(float));
    if (!p) return -1;
    s->positions = p;
    n = (float *)realloc(s->normals, v * 3 * sizeof(float));
    if (!n) return -1;
    if (!s->normals && s->nvertices > 0)   /* keep normals defined */
        memset(n, 0, (size_t)s->nvertices * 3 * sizeof(float));
    s->normals = n;
    ix = (unsigned *)realloc(s->indices, t * 3 * sizeof(unsigned));
    if (!ix) return -1;
    s->indices = ix;
    return 0;
}

int fp_scene_append_sphere(fp_scene *s, const double center[3], double radius,
                           int slices, int stacks)
{
    int nv = 0, nt = 0;
    if (slices < 3 || stacks < 2 || !(radius > 0.0) || slices > 4096 ||
        stacks > 4096)
        return -1;
    sphere_counts(slices, stacks, &nv, &nt);
    if (mesh_grow(s, nv, nt)) return -1;
    add_sphere(s, center, radius, slices, stacks);
    return 0;
}

int fp_scene_append_torus(fp_scene *s, const double center[3], double R,
                          double r, int major, int minor, double tilt_deg)
{
    int nv = 0, nt = 0;
    if (major < 3 || minor < 3 || major > 4096 || minor > 4096 ||
        !(R > 0.0) || !(r > 0.0))
        return -1;
    torus_counts(major, minor, &nv, &nt);
    if (mesh_grow(s, nv, nt)) return -1;
    add_torus(s, center, R, r, major, minor, tilt_deg);
    return 0;
}

int fp_scene_append_grid(fp_scene *s, const double center[3], double size,
                         int n)
{
    static const double up[3] = { 0.0, 1.0, 0.0 };
    int base, i, j;
    if (n < 1 || n > 4096 || !(size > 0.0))
        return -1;
    if (mesh_grow(s, (n + 1) * (n + 1), 2 * n * n)) return -1;
    base = s->nvertices;
    /* vertex (i, j) at x = -size/2 + size i/n, z = -size/2 + size j/n */
    for (j = 0; j <= n; j++) {
        for (i = 0; i <= n; i++) {
            double p[3];
            p[0] = center[0] - 0.5 * size + size * i / n;
            p[1] = center[1];
            p[2] = center[2] - 0.5 * size + size * j / n;
            put_vertex(s, p, up);
        }
    }
    /* seen from +y (looking down -y, x right, z towards the viewer's
     * bottom), (i,j),(i,j+1),(i+1,j+1) is counter-clockwise */
    for (j = 0; j < n; j++) {
        for (i = 0; i < n; i++) {
            int a = base + j * (n + 1) + i, b = a + (n + 1);
            put_triangle(s, a, b, b + 1);
            put_triangle(s, a, b + 1, a + 1);
        }
    }
    return 0;
}

/* ---- built-in scenes ------------------------------------------------------ */

/* Smooth torus (left, tilted towards the viewer) and sphere (right), one
 * white directional key light from the upper left and one warm positional
 * light at the front right, moderate shininess. */
static int build_default(fp_scene *s)
{
    static const double torus_c[3] = { -1.15, 0.0, 0.0 };
    static const double sphere_c[3] = { 1.25, 0.0, 0.0 };
    int nv = 0, nt = 0;
    fp_scene_light *l;

    torus_counts(64, 32, &nv, &nt);
    sphere_counts(48, 32, &nv, &nt);
    if (mesh_alloc(s, nv, nt))
        return -1;
    add_torus(s, torus_c, 0.75, 0.3, 64, 32, 55.0);
    add_sphere(s, sphere_c, 0.8, 48, 32);

    set3(s->camera.eye, 0.0f, 1.0f, 5.0f);   /* slightly from above */

    l = fp_scene_add_light(s);                            /* white key, directional */
    set4(l->diffuse, 0.8f, 0.8f, 0.8f, 1.0f);
    set4(l->position, -0.5f, 0.8f, 0.6f, 0.0f);

    l = fp_scene_add_light(s);                            /* warm fill, positional */
    set4(l->diffuse, 0.9f, 0.5f, 0.2f, 1.0f);
    set4(l->specular, 1.0f, 0.7f, 0.4f, 1.0f);
    set4(l->position, 3.0f, 1.0f, 2.5f, 1.0f);
    set3(l->attenuation, 1.0f, 0.05f, 0.02f);

    set4(s->material.ambient, 0.35f, 0.55f, 0.85f, 1.0f);
    set4(s->material.diffuse, 0.35f, 0.55f, 0.85f, 1.0f);
    set4(s->material.specular, 0.9f, 0.9f, 0.9f, 1.0f);
    s->material.shininess = 40.0f;
    set4(s->global_ambient, 0.15f, 0.15f, 0.15f, 1.0f);
    set4(s->clear_color, 0.08f, 0.09f, 0.12f, 1.0f);
    return 0;
}

/* Coarse sphere (10 slices, 6 stacks) seen along -z.  The directional
 * light is the mirror image of the view direction V = +z about
 * H = normalize(na + nc + nd), the centroid direction of the triangle
 * a = (lon 0, lat 0), c = (lon 36, lat 30), d = (lon 0, lat 30).  With the
 * (default) infinite viewer the half vector is H everywhere, so N.H peaks
 * at 1 inside that triangle while its vertices see N.H ~ 0.92, i.e. a
 * specular term 0.92^60 ~ 0.005: Gouraud misses the highlight entirely.
 * The camera frames the sphere from +z with y up, so eye and world axes
 * agree and V = +z holds in world space. */
static int build_sphere(fp_scene *s)
{
    static const double origin[3] = { 0.0, 0.0, 0.0 };
    const int slices = 10, stacks = 6;
    double na[3], nc[3], nd[3], h[3], hv;
    int nv = 0, nt = 0, k;
    fp_scene_light *l;

    sphere_counts(slices, stacks, &nv, &nt);
    if (mesh_alloc(s, nv, nt))
        return -1;
    add_sphere(s, origin, 1.0, slices, stacks);

    sphere_normal(0.0, 0.0, na);
    sphere_normal(2.0 * PI_D / slices, PI_D / stacks, nc);
    sphere_normal(0.0, PI_D / stacks, nd);
    for (k = 0; k < 3; k++)
        h[k] = na[k] + nc[k] + nd[k];
    normalize3(h);
    hv = h[2];                                 /* H . V with V = (0,0,1) */

    l = fp_scene_add_light(s);
    set4(l->position, (float)(2.0 * hv * h[0]), (float)(2.0 * hv * h[1]),
         (float)(2.0 * hv * h[2] - 1.0), 0.0f);

    set4(s->material.ambient, 0.8f, 0.25f, 0.2f, 1.0f);
    set4(s->material.diffuse, 0.8f, 0.25f, 0.2f, 1.0f);
    set4(s->material.specular, 1.0f, 1.0f, 1.0f, 1.0f);
    s->material.shininess = 60.0f;
    set4(s->global_ambient, 0.1f, 0.1f, 0.1f, 1.0f);
    set4(s->clear_color, 0.08f, 0.09f, 0.12f, 1.0f);
    return 0;
}

/* Coarse torus (16 x 8), tilted towards the viewer, one directional light. */
static int build_torus(fp_scene *s)
{
    static const double origin[3] = { 0.0, 0.0, 0.0 };
    int nv = 0, nt = 0;
    fp_scene_light *l;

    torus_counts(16, 8, &nv, &nt);
    if (mesh_alloc(s, nv, nt))
        return -1;
    add_torus(s, origin, 1.0, 0.4, 16, 8, 50.0);

    l = fp_scene_add_light(s);
    set4(l->position, -0.3f, 0.6f, 0.75f, 0.0f);

    set4(s->material.ambient, 0.85f, 0.65f, 0.2f, 1.0f);
    set4(s->material.diffuse, 0.85f, 0.65f, 0.2f, 1.0f);
    set4(s->material.specular, 1.0f, 1.0f, 1.0f, 1.0f);
    s->material.shininess = 40.0f;
    set4(s->global_ambient, 0.1f, 0.1f, 0.1f, 1.0f);
    set4(s->clear_color, 0.08f, 0.09f, 0.12f, 1.0f);
    return 0;
}

static const char *const builtin_names[] = { "default", "sphere", "torus", NULL };

const char *const *fp_scene_builtin_names(void)
{
    return builtin_names;
}

int fp_scene_builtin(const char *name, fp_scene *out)
{
    int rc;

    fp_scene_init(out);
    if (!name)
        return -1;
    if (strcmp(name, "default") == 0)
        rc = build_default(out);
    else if (strcmp(name, "sphere") == 0)
        rc = build_sphere(out);
    else if (strcmp(name, "torus") == 0)
        rc = build_torus(out);
    else
        return -1;
    if (rc) {
        fp_scene_free(out);
        return -1;
    }
    strncpy(out->name, name, FP_SCENE_NAME_MAX - 1);
    fp_scene_frame_mesh(out, 1, 1);
    return 0;
}

/* ---- normals, camera ----------------------------------------------------- */

int fp_mesh_compute_normals(fp_scene *s)
{
    double *acc;
    float *normals;
    int i, k;

    for (i = 0; i < 3 * s->ntriangles; i++)
        if (s->indices[i] >= (unsigned)s->nvertices)
            return -1;
    if (s->nvertices <= 0)
        return 0;
    acc = (double *)calloc((size_t)s->nvertices * 3, sizeof(double));
    normals = s->normals ? s->normals
                         : (float *)malloc((size_t)s->nvertices * 3 * sizeof(float));
    if (!acc || !normals) {
        free(acc);
        if (normals != s->normals)
            free(normals);
        return -1;
    }
    for (i = 0; i < s->ntriangles; i++) {
        const unsigned *t = s->indices + 3 * i;
        const float *p0 = s->positions + 3 * t[0];
        const float *p1 = s->positions + 3 * t[1];
        const float *p2 = s->positions + 3 * t[2];
        double e1[3], e2[3], n[3];
        for (k = 0; k < 3; k++) {
            e1[k] = (double)p1[k] - p0[k];
            e2[k] = (double)p2[k] - p0[k];
        }
        cross3(e1, e2, n);   /* length = twice the area: area weighting */
        for (k = 0; k < 3; k++) {
            acc[3 * t[0] + k] += n[k];
            acc[3 * t[1] + k] += n[k];
            acc[3 * t[2] + k] += n[k];
        }
    }
    for (i = 0; i < s->nvertices; i++) {
        normalize3(acc + 3 * i);
        for (k = 0; k < 3; k++)
            normals[3 * i + k] = (float)acc[3 * i + k];
    }
    free(acc);
    s->normals = normals;
    return 0;
}

int fp_scene_frame_mesh(fp_scene *s, int width, int height)
{
    fp_scene_camera *c = &s->camera;
    double lo[3], hi[3], ctr[3], dir[3], r2 = 0.0, r, half_v, half_h, d;
    double eye[3];
    int i, k;

    if (s->nvertices <= 0 || width <= 0 || height <= 0)
        return -1;
    for (k = 0; k < 3; k++)
        lo[k] = hi[k] = s->positions[k];
    for (i = 1; i < s->nvertices; i++) {
        for (k = 0; k < 3; k++) {
            double v = s->positions[3 * i + k];
            if (v < lo[k]) lo[k] = v;
            if (v > hi[k]) hi[k] = v;
        }
    }
    for (k = 0; k < 3; k++)
        ctr[k] = 0.5 * (lo[k] + hi[k]);
    for (i = 0; i < s->nvertices; i++) {
        double q[3], q2;
        for (k = 0; k < 3; k++)
            q[k] = s->positions[3 * i + k] - ctr[k];
        q2 = dot3(q, q);
        if (q2 > r2)
            r2 = q2;
    }
    r = r2 > 0.0 ? sqrt(r2) : 1.0;   /* a single point still gets a view */

    for (k = 0; k < 3; k++)
        dir[k] = (double)c->eye[k] - c->center[k];
    if (normalize3(dir) == 0.0)
        dir[0] = 0.0, dir[1] = 0.0, dir[2] = 1.0;

    /* The sphere fits a cone of half-angle a at distance r / sin(a). */
    half_v = 0.5 * 30.0 * PI_D / 180.0;
    half_h = atan(tan(half_v) * width / height);
    d = r / sin(half_v < half_h ? half_v : half_h);
    for (k = 0; k < 3; k++)
        eye[k] = ctr[k] + d * dir[k];
    /* every value stored must be a finite float (huge meshes overflow) */
    if (!(d + 2.0 * r <= FLT_MAX) || !(0.5 * (d - r) > 0.0) ||
        !(fabs(eye[0]) <= FLT_MAX && fabs(eye[1]) <= FLT_MAX && fabs(eye[2]) <= FLT_MAX))
        return -1;
    c->fovy_deg = 30.0f;
    for (k = 0; k < 3; k++) {
        c->center[k] = (float)ctr[k];
        c->eye[k] = (float)eye[k];
    }
    c->znear = (float)(0.5 * (d - r));
    c->zfar = (float)(d + 2.0 * r);
    return 0;
}

void fp_scene_view_matrix(const fp_scene_camera *c, float m[16])
{
    double f[3], up[3], sd[3], u[3], eye[3];
    int k;

    for (k = 0; k < 3; k++) {
        f[k] = (double)c->center[k] - c->eye[k];
        up[k] = c->up[k];
        eye[k] = c->eye[k];
    }
    normalize3(f);
    cross3(f, up, sd);
    normalize3(sd);
    cross3(sd, f, u);
    /* rows s, u, -f; then translation by -eye */
    for (k = 0; k < 3; k++) {
        m[4 * k + 0] = (float)sd[k];
        m[4 * k + 1] = (float)u[k];
        m[4 * k + 2] = (float)-f[k];
        m[4 * k + 3] = 0.0f;
    }
    m[12] = (float)-dot3(sd, eye);
    m[13] = (float)-dot3(u, eye);
    m[14] = (float)dot3(f, eye);
    m[15] = 1.0f;
}

/* ---- applying and drawing ------------------------------------------------ */

void fp_scene_apply(fp_context *ctx, const fp_scene *s, int width, int height,
                    fp_enum shade_model)
{
    const fp_scene_material *mat = &s->material;
    float view[16];
    int i;

    fp_viewport(ctx, 0, 0, width, height);
    fp_matrix_mode(ctx, FP_PROJECTION);
    fp_load_identity(ctx);
    fp_perspective(ctx, s->camera.fovy_deg, (double)width / height,
                   s->camera.znear, s->camera.zfar);

    fp_matrix_mode(ctx, FP_MODELVIEW);
    fp_load_identity(ctx);
    fp_scene_view_matrix(&s->camera, view);
    fp_mult_matrixf(ctx, view);

    /* With the view matrix current, positions and spot directions given
     * in world space end up in eye space, as GL does it. */
    for (i = 0; i < FP_SCENE_MAX_LIGHTS; i++) {
        const fp_scene_light *l = &s->lights[i];
        fp_enum id = FP_LIGHT0 + (fp_enum)i;
        if (i >= s->nlights) {
            fp_disable(ctx, id);
            continue;
        }
        fp_enable(ctx, id);
        fp_lightfv(ctx, id, FP_AMBIENT, l->ambient);
        fp_lightfv(ctx, id, FP_DIFFUSE, l->diffuse);
        fp_lightfv(ctx, id, FP_SPECULAR, l->specular);
        fp_lightfv(ctx, id, FP_POSITION, l->position);
        fp_lightfv(ctx, id, FP_SPOT_DIRECTION, l->spot_direction);
        fp_lightf(ctx, id, FP_SPOT_EXPONENT, l->spot_exponent);
        fp_lightf(ctx, id, FP_SPOT_CUTOFF, l->spot_cutoff);
        fp_lightf(ctx, id, FP_CONSTANT_ATTENUATION, l->attenuation[0]);
        fp_lightf(ctx, id, FP_LINEAR_ATTENUATION, l->attenuation[1]);
        fp_lightf(ctx, id, FP_QUADRATIC_ATTENUATION, l->attenuation[2]);
    }
    fp_light_modelfv(ctx, FP_LIGHT_MODEL_AMBIENT, s->global_ambient);
    fp_light_modeli(ctx, FP_LIGHT_MODEL_LOCAL_VIEWER, s->local_viewer);
    fp_light_modeli(ctx, FP_LIGHT_MODEL_TWO_SIDE, s->two_side ? 1 : 0);

    fp_disable(ctx, FP_COLOR_MATERIAL);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_AMBIENT, mat->ambient);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_DIFFUSE, mat->diffuse);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_SPECULAR, mat->specular);
    fp_materialfv(ctx, FP_FRONT_AND_BACK, FP_EMISSION, mat->emission);
    fp_materialf(ctx, FP_FRONT_AND_BACK, FP_SHININESS, mat->shininess);

    fp_enable(ctx, FP_LIGHTING);
    fp_enable(ctx, FP_NORMALIZE);
    fp_enable(ctx, FP_DEPTH_TEST);
    fp_depth_func(ctx, FP_LESS);
    fp_depth_mask(ctx, 1);
    if (s->no_cull)
        fp_disable(ctx, FP_CULL_FACE);
    else
        fp_enable(ctx, FP_CULL_FACE);
    fp_cull_face(ctx, FP_BACK);
    fp_front_face(ctx, FP_CCW);
    fp_shade_model(ctx, shade_model);

    fp_clear_color(ctx, s->clear_color[0], s->clear_color[1],
                   s->clear_color[2], s->clear_color[3]);
    fp_clear_depth(ctx, 1.0);
}

void fp_scene_draw(fp_context *ctx, const fp_scene *s)
{
    fp_draw_elements(ctx, FP_TRIANGLES, s->nvertices, s->positions,
                     s->normals, NULL, 3 * s->ntriangles, s->indices);
}

/* ---- checks and mesh operations ------------------------------------------ */

static int check_fail(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    if (err && errlen) {
        va_start(ap, fmt);
        vsnprintf(err, errlen, fmt, ap);
        va_end(ap);
    }
    return -1;
}

static int finite3(const float v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

int fp_scene_check(const fp_scene *s, int width, int height, char *err,
                   size_t errlen)
{
    const fp_scene_camera *c = &s->camera;
    double f[3], up[3], side[3], lf, lu, ls, h, lo[3], hi[3], bound = 0.0;
    float view[16];
    int i, k;

    if (err && errlen)
        err[0] = '\0';
    if (width <= 0 || height <= 0)
        return check_fail(err, errlen, "image size %dx%d", width, height);
    if (s->nvertices <= 0 || s->ntriangles <= 0 || !s->positions || !s->indices)
        return check_fail(err, errlen, "no triangles");
    for (i = 0; i < 3 * s->ntriangles; i++)
        if (s->indices[i] >= (unsigned)s->nvertices)
            return check_fail(err, errlen, "triangle %d refers to vertex %u of %d",
                              i / 3, s->indices[i], s->nvertices);
    for (i = 0; i < s->nvertices; i++) {
        if (!finite3(s->positions + 3 * i))
            return check_fail(err, errlen, "vertex %d is not finite", i);
        if (s->normals && !finite3(s->normals + 3 * i))
            return check_fail(err, errlen, "the normal of vertex %d is not finite", i);
    }
    if (!finite3(c->eye) || !finite3(c->center) || !finite3(c->up))
        return check_fail(err, errlen, "camera eye, center or up is not finite");
    for (k = 0; k < 3; k++) {
        f[k] = (double)c->center[k] - c->eye[k];
        up[k] = c->up[k];
    }
    lf = sqrt(dot3(f, f));
    lu = sqrt(dot3(up, up));
    if (!(lf > 0.0))
        return check_fail(err, errlen, "camera eye and center coincide");
    if (!(lu > 0.0))
        return check_fail(err, errlen, "camera up vector is zero");
    cross3(f, up, side);
    ls = sqrt(dot3(side, side));
    /* sin of the angle between up and the view direction */
    if (!(ls > 1e-6 * lf * lu))
        return check_fail(err, errlen, "camera up vector (%g %g %g) is parallel "
                          "to the view direction", up[0], up[1], up[2]);
    if (!(c->fovy_deg > 0.0f && c->fovy_deg < 180.0f))
        return check_fail(err, errlen, "fovy %g is not in (0, 180)", c->fovy_deg);
    if (!(c->znear > 0.0f) || !(c->zfar > c->znear) || !isfinite(c->zfar))
        return check_fail(err, errlen, "near %g and far %g: want 0 < near < far",
                          c->znear, c->zfar);
    /* fp_perspective's matrix in double: each entry must be a float */
    h = c->znear * tan(c->fovy_deg * PI_D / 360.0);
    {
        double n = c->znear, fa = c->zfar, a = (double)width / height;
        double e[4] = { n / (h * a), n / h, (fa + n) / (fa - n), 2.0 * fa * n / (fa - n) };
        for (k = 0; k < 4; k++)
            if (!(fabs(e[k]) <= FLT_MAX))
                return check_fail(err, errlen, "the projection (near %g, far %g, "
                                  "fovy %g) overflows float", n, fa, c->fovy_deg);
    }
    fp_scene_view_matrix(c, view);
    for (k = 0; k < 16; k++)
        if (!isfinite(view[k]))
            return check_fail(err, errlen, "the view matrix is not finite");
    /* the mesh's bounding box in eye space: each eye coordinate is linear,
     * so its largest magnitude is at a corner */
    for (k = 0; k < 3; k++)
        lo[k] = hi[k] = s->positions[k];
    for (i = 1; i < s->nvertices; i++)
        for (k = 0; k < 3; k++) {
            double v = s->positions[3 * i + k];
            if (v < lo[k]) lo[k] = v;
            if (v > hi[k]) hi[k] = v;
        }
    for (i = 0; i < 8; i++) {
        double p[3];
        int r;
        p[0] = i & 1 ? hi[0] : lo[0];
        p[1] = i & 2 ? hi[1] : lo[1];
        p[2] = i & 4 ? hi[2] : lo[2];
        for (r = 0; r < 3; r++) {
            double e = view[r] * p[0] + view[4 + r] * p[1] + view[8 + r] * p[2] +
                       view[12 + r];
            if (!isfinite(e))
                bound = HUGE_VAL;
            else if (fabs(e) > bound)
                bound = fabs(e);
        }
    }
    for (k = 0; k < 3; k++)
        if (fabs((double)c->eye[k]) > bound)
            bound = fabs((double)c->eye[k]);
    if (!(bound <= FP_SCENE_MAX_COORD))
        return check_fail(err, errlen, "coordinates too large: the mesh reaches "
                          "%g in eye space (at most %g)", bound, FP_SCENE_MAX_COORD);
    return 0;
}

static const char *const mesh_exts[] = { "obj", "ply", "stl", "vtp", "vtk" };

int fp_mesh_format_from_path(const char *path)
{
    const char *dot, *slash;
    size_t i;
    if (!path)
        return FP_MESH_UNKNOWN;
    dot = strrchr(path, '.');
    slash = strrchr(path, '/');
    if (!dot || (slash && dot < slash) || strlen(dot + 1) != 3)
        return FP_MESH_UNKNOWN;
    for (i = 0; i < sizeof mesh_exts / sizeof *mesh_exts; i++) {
        int k, same = 1;
        for (k = 0; k < 3; k++)
            same = same && tolower((unsigned char)dot[1 + k]) == mesh_exts[i][k];
        if (same)
            return (int)i;
    }
    return FP_MESH_UNKNOWN;
}

const char *fp_mesh_format_list(void)
{
    return ".obj, .ply, .stl, .vtp, .vtk";
}

void fp_mesh_flip(fp_scene *s)
{
    int i;
    for (i = 0; i < s->ntriangles; i++) {
        unsigned t = s->indices[3 * i + 1];
        s->indices[3 * i + 1] = s->indices[3 * i + 2];
        s->indices[3 * i + 2] = t;
    }
    if (s->normals)
        for (i = 0; i < 3 * s->nvertices; i++)
            s->normals[i] = -s->normals[i];
}

int fp_mesh_facet(fp_scene *s)
{
    size_t nv;
    float *p, *n;
    unsigned *ix;
    int t, k, c;
    if (s->ntriangles <= 0 || s->ntriangles > 0x7fffffff / 9)
        return s->ntriangles <= 0 ? 0 : -1;
    nv = (size_t)s->ntriangles * 3;
    p = (float *)malloc(nv * 3 * sizeof(float));
    n = (float *)malloc(nv * 3 * sizeof(float));
    ix = (unsigned *)malloc(nv * sizeof(unsigned));
    if (!p || !n || !ix) {
        free(p); free(n); free(ix);
        return -1;
    }
    for (t = 0; t < s->ntriangles; t++) {
        const unsigned *tri = s->indices + 3 * t;
        double e1[3], e2[3], fn[3];
        for (c = 0; c < 3; c++)
            for (k = 0; k < 3; k++)
                p[9 * t + 3 * c + k] = s->positions[3 * tri[c] + k];
        for (k = 0; k < 3; k++) {
            e1[k] = (double)p[9 * t + 3 + k] - p[9 * t + k];
            e2[k] = (double)p[9 * t + 6 + k] - p[9 * t + k];
        }
        cross3(e1, e2, fn);
        normalize3(fn);
        for (c = 0; c < 3; c++) {
            for (k = 0; k < 3; k++)
                n[9 * t + 3 * c + k] = (float)fn[k];
            ix[3 * t + c] = (unsigned)(3 * t + c);
        }
    }
    free(s->positions);
    free(s->normals);
    free(s->indices);
    s->positions = p;
    s->normals = n;
    s->indices = ix;
    s->nvertices = (int)nv;
    return 0;
}
