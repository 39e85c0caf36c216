/*
 * gleval.c - evaluators (GL 1.1 sec. 5.1): glMap1/glMap2, glMapGrid,
 * glEvalCoord, glEvalMesh, glEvalPoint and glGetMap.
 *
 * A map keeps its order, domain and control points (as float, packed).
 * glEvalCoord evaluates every enabled map at (u, v) by de Casteljau's
 * construction in double and issues the results as glColor, glNormal,
 * glTexCoord and (last) glVertex would, then restores the current colour,
 * normal and texture coordinates: as in GL (and Mesa), evaluation does not
 * change them.  GL_AUTO_NORMAL derives the normal of a MAP2 vertex map from
 * its partial derivatives, normalized as Mesa does.  glEvalMesh walks the
 * grid of glMapGrid with u += du, v += dv in float, and draws a filled
 * mesh as triangle strips, both as Mesa does, so that its vertices match
 * Mesa's.  Colour index maps are accepted and kept (index mode is not
 * supported).  Texture coordinate maps are evaluated and dropped with the
 * texture coordinates (texturing is out of scope).
 */
#include "glcontext.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

int fpgl_cap_enabled(fpgl_ctx *c, GLenum cap);   /* glstate.c */

/* targets in enum order: COLOR_4 INDEX NORMAL TEXTURE_COORD_1..4 VERTEX_3 VERTEX_4 */
#define NMAPS 9
static const int map_k[NMAPS] = { 4, 1, 3, 1, 2, 3, 4, 3, 4 };

typedef struct fpgl_map {
    int order[2];              /* u, v (map1: v order 1) */
    float dom[4];              /* u1 u2 v1 v2 */
    float *pts;                /* order[1] x order[0] x k floats (v major) */
} fpgl_map;

/* Evaluator state of a context (allocated at the first glMap). */
struct fpgl_eval {
    fpgl_map map[2][NMAPS];
    int grid_n[2][2];          /* MapGrid1: un; MapGrid2: un, vn */
    float grid[2][4];          /* u1 u2 (v1 v2) */
};

static struct fpgl_eval *state(fpgl_ctx *c)
{
    int d, i;
    if (c->eval) return c->eval;
    c->eval = (struct fpgl_eval *)calloc(1, sizeof *c->eval);
    if (!c->eval) return NULL;
    /* GL defaults: every map of order 1 over [0, 1] (the control point is
     * each attribute's default), grids of 1 segment over [0, 1] */
    for (d = 0; d < 2; d++) {
        for (i = 0; i < NMAPS; i++) {
            static const float def[NMAPS][4] = {
                { 1, 1, 1, 1 }, { 1 }, { 0, 0, 1 }, { 0 }, { 0, 0 }, { 0, 0, 0 },
                { 0, 0, 0, 1 }, { 0, 0, 0 }, { 0, 0, 0, 1 } };
            fpgl_map *m = &c->eval->map[d][i];
            m->order[0] = m->order[1] = 1;
            m->dom[1] = m->dom[3] = 1.0f;
            m->pts = (float *)malloc(4 * sizeof(float));
            if (m->pts) memcpy(m->pts, def[i], 4 * sizeof(float));
        }
        c->eval->grid_n[d][0] = c->eval->grid_n[d][1] = 1;
        c->eval->grid[d][1] = c->eval->grid[d][3] = 1.0f;
    }
    return c->eval;
}

void fpgl_eval_free(fpgl_ctx *c)
{
    int d, i;
    if (!c->eval) return;
    for (d = 0; d < 2; d++)
        for (i = 0; i < NMAPS; i++) free(c->eval->map[d][i].pts);
    free(c->eval);
    c->eval = NULL;
}

/* Index of a map target of dimension d (0: MAP1, 1: MAP2), or -1. */
static int map_index(int d, GLenum target)
{
    GLenum base = d ? GL_MAP2_COLOR_4 : GL_MAP1_COLOR_4;
    return target >= base && target < base + NMAPS ? (int)(target - base) : -1;
}

/* ---- glMap ------------------------------------------------------------------ */

static void replay_map(const fpgl_slot *a);

/* Set map (d, target) from points of stride ustride/vstride (in values). */
static void set_map(int d, GLenum target, double u1, double u2, GLint ustride, GLint uorder,
                    double v1, double v2, GLint vstride, GLint vorder,
                    const void *points, int dbl, const char *who)
{
    fpgl_ctx *c = fpgl_cur;
    struct fpgl_eval *e;
    int idx = map_index(d, target), k, i, j, n;
    float *pts;
    if (!c) return;
    if (idx < 0) { fpgl_error(GL_INVALID_ENUM, "%s: bad target %s", who, fpgl_enum_str(target)); return; }
    k = map_k[idx];
    if (!d) { vorder = 1; vstride = 0; v1 = 0.0; v2 = 1.0; }
    if (u1 == u2 || v1 == v2) { fpgl_error(GL_INVALID_VALUE, "%s: empty domain", who); return; }
    if (uorder < 1 || uorder > FPGL_MAX_EVAL_ORDER || vorder < 1 || vorder > FPGL_MAX_EVAL_ORDER) {
        fpgl_error(GL_INVALID_VALUE, "%s: order out of 1..%d", who, FPGL_MAX_EVAL_ORDER);
        return;
    }
    if (ustride < k || (d && vstride < k)) {
        fpgl_error(GL_INVALID_VALUE, "%s: stride below %d", who, k);
        return;
    }
    if (!points) { fpgl_error(GL_INVALID_VALUE, "%s: NULL points", who); return; }
    n = uorder * vorder * k;
    pts = (float *)malloc((size_t)n * sizeof(float));
    if (!pts) { fpgl_error(GL_OUT_OF_MEMORY, "%s", who); return; }
    for (j = 0; j < vorder; j++)
        for (i = 0; i < uorder; i++) {
            size_t src = (size_t)i * (size_t)ustride + (size_t)j * (size_t)vstride;
            int m;
            for (m = 0; m < k; m++)
                pts[(j * uorder + i) * k + m] = dbl ? (float)((const double *)points)[src + m]
                                                    : ((const float *)points)[src + m];
        }
    if (c->compiling) {
        /* the list keeps the packed points (GL 1.1 sec. 5.4) */
        unsigned char *data;
        fpgl_slot *a = fpgl_list_add(replay_map, 8, (size_t)n * sizeof(float), &data);
        if (a) {
            memcpy(data, pts, (size_t)n * sizeof(float));
            a[0].i = d; a[1].i = (int64_t)target; a[2].d = u1; a[3].d = u2;
            a[4].i = uorder; a[5].d = v1; a[6].d = v2; a[7].i = vorder;
        }
        if (!c->compile_execute) { free(pts); return; }
    }
    if (!(e = state(c))) { free(pts); fpgl_error(GL_OUT_OF_MEMORY, "%s", who); return; }
    free(e->map[d][idx].pts);
    e->map[d][idx].pts = pts;
    e->map[d][idx].order[0] = uorder;
    e->map[d][idx].order[1] = vorder;
    e->map[d][idx].dom[0] = (float)u1; e->map[d][idx].dom[1] = (float)u2;
    e->map[d][idx].dom[2] = (float)v1; e->map[d][idx].dom[3] = (float)v2;
}

static void replay_map(const fpgl_slot *a)
{
    int d = (int)a[0].i, k = map_k[map_index(d, (GLenum)a[1].i)];
    int uorder = (int)a[4].i;
    /* the packed points follow the 8 slots */
    set_map(d, (GLenum)a[1].i, a[2].d, a[3].d, k, uorder, a[5].d, a[6].d, k * uorder,
            (int)a[7].i, (const void *)(a + 8), 0, "glCallList(glMap)");
}

void fpgl_glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat *points)
{
    FPGL_SYNC(fpgl_cur);
    set_map(0, target, u1, u2, stride, order, 0, 1, 0, 1, points, 0, "glMap1f");
}

void fpgl_glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble *points)
{
    FPGL_SYNC(fpgl_cur);
    set_map(0, target, u1, u2, stride, order, 0, 1, 0, 1, points, 1, "glMap1d");
}

void fpgl_glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder,
                  GLfloat v1, GLfloat v2, GLint vstride, GLint vorder, const GLfloat *points)
{
    FPGL_SYNC(fpgl_cur);
    set_map(1, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points, 0, "glMap2f");
}

void fpgl_glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder,
                  GLdouble v1, GLdouble v2, GLint vstride, GLint vorder, const GLdouble *points)
{
    FPGL_SYNC(fpgl_cur);
    set_map(1, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points, 1, "glMap2d");
}

/* ---- evaluation ----------------------------------------------------------- */

/* de Casteljau along one parameter: n control points of k values at
 * stride s (values), at t in [0, 1]; out: value, and the derivative
 * (d/dt) when der is not NULL. */
static void casteljau(const double *p, int n, int k, int s, double t, double *out, double *der)
{
    double w[FPGL_MAX_EVAL_ORDER * 4];
    int i, j, m;
    for (i = 0; i < n; i++)
        for (m = 0; m < k; m++) w[i * k + m] = p[i * s + m];
    for (j = n - 1; j > 0; j--) {
        if (j == 1 && der)
            for (m = 0; m < k; m++) der[m] = (double)(n - 1) * (w[k + m] - w[m]);
        for (i = 0; i < j; i++)
            for (m = 0; m < k; m++) w[i * k + m] = (1.0 - t) * w[i * k + m] + t * w[(i + 1) * k + m];
    }
    if (der && n == 1)
        for (m = 0; m < k; m++) der[m] = 0.0;
    for (m = 0; m < k; m++) out[m] = w[m];
}

/* Value (and partial derivatives when du is not NULL) of a map at (u, v)
 * given in the map's own domain. */
static void eval_map(const fpgl_map *m, int k, double u, double v, double *out,
                     double *du, double *dv)
{
    double s = (u - m->dom[0]) / ((double)m->dom[1] - m->dom[0]);
    double t = (v - m->dom[2]) / ((double)m->dom[3] - m->dom[2]);
    int nu = m->order[0], nv = m->order[1], i, j;
    double rows[FPGL_MAX_EVAL_ORDER * 4], drows[FPGL_MAX_EVAL_ORDER * 4];
    double pts[FPGL_MAX_EVAL_ORDER * 4];
    /* along u in each row j, then along v */
    for (j = 0; j < nv; j++) {
        for (i = 0; i < nu * k; i++) pts[i] = m->pts[j * nu * k + i];
        casteljau(pts, nu, k, k, s, rows + j * k, du ? drows + j * k : NULL);
    }
    casteljau(rows, nv, k, k, t, out, dv);
    if (du) {
        double scale_u = 1.0 / ((double)m->dom[1] - m->dom[0]);
        double scale_v = 1.0 / ((double)m->dom[3] - m->dom[2]);
        casteljau(drows, nv, k, k, t, du, NULL);
        for (i = 0; i < k; i++) { du[i] *= scale_u; dv[i] *= scale_v; }
    }
}

/* glEvalCoord of dimension d at (u, v). */
static void eval_coord(fpgl_ctx *c, int d, double u, double v)
{
    struct fpgl_eval *e = state(c);
    GLenum base = d ? GL_MAP2_COLOR_4 : GL_MAP1_COLOR_4;
    float save_color[4], save_normal[3], save_tex[4];
    double r[4], du[4], dv[4];
    int vi, have_normal = 0;
    if (!e) { fpgl_error(GL_OUT_OF_MEMORY, "glEvalCoord"); return; }
    vi = fpgl_cap_enabled(c, base + 8) ? 8 : fpgl_cap_enabled(c, base + 7) ? 7 : -1;
    memcpy(save_color, c->cur_color, sizeof save_color);
    memcpy(save_normal, c->cur_normal, sizeof save_normal);
    memcpy(save_tex, c->cur_tex, sizeof save_tex);
    if (fpgl_cap_enabled(c, base + 0)) {
        eval_map(&e->map[d][0], 4, u, v, r, NULL, NULL);
        fpgl_attr_color((float)r[0], (float)r[1], (float)r[2], (float)r[3]);
    }
    {   /* texture coordinates: the highest enabled map */
        int t;
        for (t = 6; t >= 3; t--)
            if (fpgl_cap_enabled(c, base + (GLenum)t)) {
                double q[4] = { 0, 0, 0, 1 };
                eval_map(&e->map[d][t], map_k[t], u, v, q, NULL, NULL);
                fpgl_attr_texcoord(GL_TEXTURE0, (float)q[0], (float)q[1], (float)q[2], (float)q[3]);
                break;
            }
    }
    if (d && vi >= 0 && fpgl_cap_enabled(c, GL_AUTO_NORMAL)) {
        double p[4], n[3], len;
        eval_map(&e->map[d][vi], map_k[vi], u, v, p, du, dv);
        if (vi == 8) {   /* rational: derivatives of x/w */
            int m;
            for (m = 0; m < 3; m++) {
                du[m] = du[m] * p[3] - du[3] * p[m];
                dv[m] = dv[m] * p[3] - dv[3] * p[m];
            }
        }
        n[0] = du[1] * dv[2] - du[2] * dv[1];
        n[1] = du[2] * dv[0] - du[0] * dv[2];
        n[2] = du[0] * dv[1] - du[1] * dv[0];
        len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (len > 0.0) { n[0] /= len; n[1] /= len; n[2] /= len; }
        fpgl_attr_normal((float)n[0], (float)n[1], (float)n[2]);
        have_normal = 1;
    }
    if (!have_normal && fpgl_cap_enabled(c, base + 2)) {
        eval_map(&e->map[d][2], 3, u, v, r, NULL, NULL);
        fpgl_attr_normal((float)r[0], (float)r[1], (float)r[2]);
    }
    if (vi >= 0) {
        eval_map(&e->map[d][vi], map_k[vi], u, v, r, NULL, NULL);
        if (vi == 8) fpgl_attr_vertex((float)r[0], (float)r[1], (float)r[2], (float)r[3]);
        else fpgl_attr_vertex((float)r[0], (float)r[1], (float)r[2], 1.0f);
    }
    /* evaluation leaves the current values as they were */
    if (memcmp(save_color, c->cur_color, sizeof save_color))
        fpgl_attr_color(save_color[0], save_color[1], save_color[2], save_color[3]);
    if (memcmp(save_normal, c->cur_normal, sizeof save_normal))
        fpgl_attr_normal(save_normal[0], save_normal[1], save_normal[2]);
    memcpy(c->cur_tex, save_tex, sizeof save_tex);
}

void fpgl_glEvalCoord1f(GLfloat u) { if (fpgl_cur) eval_coord(fpgl_cur, 0, u, 0.0); }
void fpgl_glEvalCoord1d(GLdouble u) { if (fpgl_cur) eval_coord(fpgl_cur, 0, (float)u, 0.0); }
void fpgl_glEvalCoord1fv(const GLfloat *u)
{
    if (!u) { fpgl_error(GL_INVALID_VALUE, "glEvalCoord1fv: NULL"); return; }
    fpgl_glEvalCoord1f(u[0]);
}
void fpgl_glEvalCoord1dv(const GLdouble *u)
{
    if (!u) { fpgl_error(GL_INVALID_VALUE, "glEvalCoord1dv: NULL"); return; }
    fpgl_glEvalCoord1d(u[0]);
}
void fpgl_glEvalCoord2f(GLfloat u, GLfloat v) { if (fpgl_cur) eval_coord(fpgl_cur, 1, u, v); }
void fpgl_glEvalCoord2d(GLdouble u, GLdouble v) { if (fpgl_cur) eval_coord(fpgl_cur, 1, (float)u, (float)v); }
void fpgl_glEvalCoord2fv(const GLfloat *u)
{
    if (!u) { fpgl_error(GL_INVALID_VALUE, "glEvalCoord2fv: NULL"); return; }
    fpgl_glEvalCoord2f(u[0], u[1]);
}
void fpgl_glEvalCoord2dv(const GLdouble *u)
{
    if (!u) { fpgl_error(GL_INVALID_VALUE, "glEvalCoord2dv: NULL"); return; }
    fpgl_glEvalCoord2d(u[0], u[1]);
}

/* ---- grids and meshes ------------------------------------------------------- */

static void map_grid(int d, GLint un, double u1, double u2, GLint vn, double v1, double v2,
                     const char *who)
{
    fpgl_ctx *c = fpgl_cur;
    struct fpgl_eval *e;
    if (!c) return;
    if (un < 1 || (d && vn < 1)) { fpgl_error(GL_INVALID_VALUE, "%s: grid of no segments", who); return; }
    if (!(e = state(c))) { fpgl_error(GL_OUT_OF_MEMORY, "%s", who); return; }
    e->grid_n[d][0] = un;
    e->grid[d][0] = (float)u1; e->grid[d][1] = (float)u2;
    if (d) {
        e->grid_n[d][1] = vn;
        e->grid[d][2] = (float)v1; e->grid[d][3] = (float)v2;
    }
}

void fpgl_glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) { map_grid(0, un, u1, u2, 1, 0, 1, "glMapGrid1f"); }
void fpgl_glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) { map_grid(0, un, u1, u2, 1, 0, 1, "glMapGrid1d"); }
void fpgl_glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2)
{
    map_grid(1, un, u1, u2, vn, v1, v2, "glMapGrid2f");
}
void fpgl_glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2)
{
    map_grid(1, un, u1, u2, vn, v1, v2, "glMapGrid2d");
}

/* Grid step of dimension d, parameter p (0: u, 1: v), in float as Mesa. */
static float step(const struct fpgl_eval *e, int d, int p)
{
    return (e->grid[d][2 * p + 1] - e->grid[d][2 * p]) / (float)e->grid_n[d][p];
}

void fpgl_glEvalMesh1(GLenum mode, GLint i1, GLint i2)
{
    fpgl_ctx *c = fpgl_cur;
    struct fpgl_eval *e;
    float du, u;
    GLint i;
    if (!c) return;
    if (mode != GL_POINT && mode != GL_LINE) {
        fpgl_error(GL_INVALID_ENUM, "glEvalMesh1: bad mode %s", fpgl_enum_str(mode));
        return;
    }
    if (!(e = state(c))) { fpgl_error(GL_OUT_OF_MEMORY, "glEvalMesh1"); return; }
    du = step(e, 0, 0);
    u = e->grid[0][0] + (float)i1 * du;
    fpgl_glBegin(mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
    for (i = i1; i <= i2; i++, u += du) eval_coord(c, 0, u, 0.0);
    fpgl_glEnd();
}

void fpgl_glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    fpgl_ctx *c = fpgl_cur;
    struct fpgl_eval *e;
    float du, dv, u1, v1, u, v;
    GLint i, j;
    if (!c) return;
    if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) {
        fpgl_error(GL_INVALID_ENUM, "glEvalMesh2: bad mode %s", fpgl_enum_str(mode));
        return;
    }
    if (!(e = state(c))) { fpgl_error(GL_OUT_OF_MEMORY, "glEvalMesh2"); return; }
    du = step(e, 1, 0);
    dv = step(e, 1, 1);
    u1 = e->grid[1][0] + (float)i1 * du;
    v1 = e->grid[1][2] + (float)j1 * dv;
    switch (mode) {
    case GL_POINT:
        fpgl_glBegin(GL_POINTS);
        for (v = v1, j = j1; j <= j2; j++, v += dv)
            for (u = u1, i = i1; i <= i2; i++, u += du) eval_coord(c, 1, u, v);
        fpgl_glEnd();
        break;
    case GL_LINE:
        for (v = v1, j = j1; j <= j2; j++, v += dv) {
            fpgl_glBegin(GL_LINE_STRIP);
            for (u = u1, i = i1; i <= i2; i++, u += du) eval_coord(c, 1, u, v);
            fpgl_glEnd();
        }
        for (u = u1, i = i1; i <= i2; i++, u += du) {
            fpgl_glBegin(GL_LINE_STRIP);
            for (v = v1, j = j1; j <= j2; j++, v += dv) eval_coord(c, 1, u, v);
            fpgl_glEnd();
        }
        break;
    default:
        for (v = v1, j = j1; j < j2; j++, v += dv) {
            fpgl_glBegin(GL_TRIANGLE_STRIP);
            for (u = u1, i = i1; i <= i2; i++, u += du) {
                eval_coord(c, 1, u, v);
                eval_coord(c, 1, u, v + dv);
            }
            fpgl_glEnd();
        }
    }
}

void fpgl_glEvalPoint1(GLint i)
{
    fpgl_ctx *c = fpgl_cur;
    struct fpgl_eval *e;
    if (!c || !(e = state(c))) return;
    eval_coord(c, 0, (float)i * step(e, 0, 0) + e->grid[0][0], 0.0);
}

void fpgl_glEvalPoint2(GLint i, GLint j)
{
    fpgl_ctx *c = fpgl_cur;
    struct fpgl_eval *e;
    if (!c || !(e = state(c))) return;
    eval_coord(c, 1, (float)i * step(e, 1, 0) + e->grid[1][0],
               (float)j * step(e, 1, 1) + e->grid[1][2]);
}

/* ---- queries ---------------------------------------------------------------- */

/* Values of glGetMap (count, into v), or -1 after an error. */
static int get_map(GLenum target, GLenum query, double *v, int cap)
{
    fpgl_ctx *c = fpgl_cur;
    struct fpgl_eval *e;
    int d = map_index(0, target) >= 0 ? 0 : 1, idx = map_index(d, target), n, i;
    const fpgl_map *m;
    if (!c) return -1;
    if (idx < 0) { fpgl_error(GL_INVALID_ENUM, "glGetMap: bad target %s", fpgl_enum_str(target)); return -1; }
    if (!(e = state(c))) return -1;
    m = &e->map[d][idx];
    switch (query) {
    case GL_ORDER:
        v[0] = m->order[0];
        if (d) v[1] = m->order[1];
        return d ? 2 : 1;
    case GL_DOMAIN:
        for (i = 0; i < (d ? 4 : 2); i++) v[i] = m->dom[i];
        return d ? 4 : 2;
    case GL_COEFF:
        n = m->order[0] * m->order[1] * map_k[idx];
        for (i = 0; i < n && i < cap; i++) v[i] = m->pts[i];
        return n;
    default:
        fpgl_error(GL_INVALID_ENUM, "glGetMap: bad query %s", fpgl_enum_str(query));
        return -1;
    }
}

/* The caller's array holds as many values as GL says (order x k for
 * GL_COEFF); they are written from a buffer of that size. */
#define GET_MAP(T, conv)                                                      \
    double *buf = (double *)malloc(FPGL_MAX_EVAL_ORDER * FPGL_MAX_EVAL_ORDER * 4 * sizeof *buf); \
    int n, i;                                                                 \
    if (!v) { free(buf); fpgl_error(GL_INVALID_VALUE, "glGetMap: NULL"); return; } \
    if (!buf) { fpgl_error(GL_OUT_OF_MEMORY, "glGetMap"); return; }          \
    n = get_map(target, query, buf, FPGL_MAX_EVAL_ORDER * FPGL_MAX_EVAL_ORDER * 4); \
    for (i = 0; i < n; i++) v[i] = (T)conv(buf[i]);                           \
    free(buf)

static GLint to_int(double x) { return (GLint)lround(x); }
void fpgl_glGetMapdv(GLenum target, GLenum query, GLdouble *v) { GET_MAP(GLdouble, ); }
void fpgl_glGetMapfv(GLenum target, GLenum query, GLfloat *v) { GET_MAP(GLfloat, ); }
void fpgl_glGetMapiv(GLenum target, GLenum query, GLint *v) { GET_MAP(GLint, to_int); }

/* glGet of the grids (glget.c): count of values, 0 when not a grid pname. */
int fpgl_eval_values(fpgl_ctx *c, GLenum p, double *v)
{
    struct fpgl_eval *e;
    switch (p) {
    case GL_MAP1_GRID_DOMAIN: case GL_MAP1_GRID_SEGMENTS:
    case GL_MAP2_GRID_DOMAIN: case GL_MAP2_GRID_SEGMENTS: case GL_MAX_EVAL_ORDER:
        break;
    default:
        return 0;
    }
    if (p == GL_MAX_EVAL_ORDER) { v[0] = FPGL_MAX_EVAL_ORDER; return 1; }
    if (!(e = state(c))) return 0;
    switch (p) {
    case GL_MAP1_GRID_DOMAIN: v[0] = e->grid[0][0]; v[1] = e->grid[0][1]; return 2;
    case GL_MAP1_GRID_SEGMENTS: v[0] = e->grid_n[0][0]; return 1;
    case GL_MAP2_GRID_DOMAIN:
        v[0] = e->grid[1][0]; v[1] = e->grid[1][1]; v[2] = e->grid[1][2]; v[3] = e->grid[1][3];
        return 4;
    default: v[0] = e->grid_n[1][0]; v[1] = e->grid_n[1][1]; return 2;
    }
}
