/*
 * test_watertight.c - shared edges are owned by exactly one triangle.
 *
 * (a) 2-D: random triangle fans and randomly jittered triangulated grids
 *     with vertices shared exactly, drawn with exact window coordinates
 *     (exact2d.h), depth test and culling off, every write counted.
 *     Fans: centres strictly inside the outer polygon (exact winding
 *     number) are written exactly once, centres outside never, centres on
 *     the outer boundary at most once; and every pixel matches the sum of
 *     the independent per-triangle reference.  Grids: the outer boundary is
 *     an axis-aligned rectangle (often beyond the buffer), so the expected
 *     image is the rectangle's own fill rule: centre (cx, cy) is inside iff
 *     X0 <= cx < X1 and Y0 < cy <= Y1.  Submitted with fp_draw_elements
 *     (FP_TRIANGLES, FP_TRIANGLE_FAN, FP_TRIANGLE_STRIP) and with
 *     fp_begin (FP_TRIANGLES, FP_TRIANGLE_FAN, FP_TRIANGLE_STRIP, one strip
 *     joined by degenerate triangles), with random windings.
 *
 * (b) Closed meshes (spot, cow, fandisk from FASTPHONG_SHARED_DATA) with a
 *     perspective camera: a closed oriented surface crosses every ray from
 *     the eye equally often front- and back-facing.  With the top-left rule
 *     (equivalent to sampling at an infinitesimally displaced point) this
 *     holds exactly per pixel: with culling off every count is even, equals
 *     front + back, and front == back; so nothing is written outside the
 *     front-face silhouette.  Also for views where the mesh is clipped at
 *     the viewport edges (x/y clip planes, the near plane is never touched)
 *     and where the viewport is larger than and offset from the buffer.
 */
#include "fastphong.h"
#include "fptest.h"
#include "exact2d.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#ifdef FASTPHONG_HAVE_VTK
#include "mesh_vtk.h"
#endif

#define W 64
#define H 64

static uint32_t counts[W * H];
static uint32_t expect[W * H];

static long centre(long i) { return 256 * i + 128; }

/* ======================================================================
 * (a) fans
 * ==================================================================== */

#define FAN_MAX 48

typedef struct {
    long cx, cy;
    int n;
    long x[FAN_MAX], y[FAN_MAX];   /* outer polygon, counter-clockwise */
} fan_t;

static long clampk(long k)
{
    return k > FPX_KMAX ? FPX_KMAX : (k < -FPX_KMAX ? -FPX_KMAX : k);
}

/* A star-shaped polygon around (cx, cy): every fan triangle strictly CCW. */
static void gen_fan(fpt_rng *r, fan_t *f)
{
    for (;;) {
        double ang[FAN_MAX], a0;
        int i, ok = 1, on_grid = (int)fpt_range(r, 0, 2);
        double rmax = fpt_range(r, 0, 3) == 0 ? 4000.0 : (fpt_range(r, 0, 1) ? 60.0 : 8.0);
        f->n = (int)fpt_range(r, 3, FAN_MAX);
        f->cx = fpt_range(r, 0, 64 * 256);
        f->cy = fpt_range(r, 0, 64 * 256);
        if (on_grid) { f->cx = centre(f->cx / 256); f->cy = centre(f->cy / 256); }
        /* sorted angles with gaps < pi */
        a0 = fpt_uniform(r) * 6.283185307179586;
        for (i = 0; i < f->n; i++) ang[i] = a0 + 6.283185307179586 * (i + 0.8 * fpt_uniform(r)) / f->n;
        for (i = 0; i < f->n; i++) {
            double rad = 256.0 * (0.2 + fpt_uniform(r) * rmax);
            long x = f->cx + (long)floor(rad * cos(ang[i]));
            long y = f->cy + (long)floor(rad * sin(ang[i]));
            if (on_grid == 2) {            /* outer vertices on centres */
                x = centre((long)floor((x - 128) / 256.0 + 0.5));
                y = centre((long)floor((y - 128) / 256.0 + 0.5));
            }
            /* spokes along a row / column of centres */
            if (fpt_range(r, 0, 5) == 0) {
                if (fabs(cos(ang[i])) > 0.9) y = f->cy;
                else if (fabs(sin(ang[i])) > 0.9) x = f->cx;
            }
            f->x[i] = clampk(x);
            f->y[i] = clampk(y);
        }
        for (i = 0; i < f->n && ok; i++) {
            int j = (i + 1) % f->n;
            if (fpx_cross(f->cx, f->cy, f->x[i], f->y[i], f->x[j], f->y[j]) <= 0) ok = 0;
        }
        if (ok) return;
    }
}

/* Exact winding number of the outer polygon around p; *on = on boundary. */
static int winding(const fan_t *f, int64_t px, int64_t py, int *on)
{
    int i, wn = 0;
    *on = 0;
    for (i = 0; i < f->n; i++) {
        int j = (i + 1) % f->n;
        int64_t ax = f->x[i], ay = f->y[i], bx = f->x[j], by = f->y[j];
        int64_t c = fpx_cross(ax, ay, bx, by, px, py);
        if (c == 0 && px >= (ax < bx ? ax : bx) && px <= (ax > bx ? ax : bx) &&
            py >= (ay < by ? ay : by) && py <= (ay > by ? ay : by))
            *on = 1;
        if (ay <= py) { if (by > py && c > 0) wn++; }
        else          { if (by <= py && c < 0) wn--; }
    }
    return wn;
}

typedef struct {
    long fans, tris, inside_px, boundary_px, outside_px;
    long bad_inside, bad_outside, bad_boundary, bad_ref, bad_tiling;
} fan_tally;

static void draw_fan(fp_context *ctx, fpt_rng *r, const fan_t *f, int how)
{
    float pos[3 * (FAN_MAX + 1)];
    unsigned idx[3 * FAN_MAX + 2];
    int i, n = f->n, k = 0;
    pos[0] = fpx_f(f->cx); pos[1] = fpx_f(f->cy); pos[2] = 0.0f;
    for (i = 0; i < n; i++) {
        pos[3 * (i + 1)] = fpx_f(f->x[i]);
        pos[3 * (i + 1) + 1] = fpx_f(f->y[i]);
        pos[3 * (i + 1) + 2] = 0.0f;
    }
    switch (how) {
    case 0:   /* fp_begin(FP_TRIANGLE_FAN) */
        fp_begin(ctx, FP_TRIANGLE_FAN);
        fp_vertex3fv(ctx, &pos[0]);
        for (i = 0; i <= n; i++) fp_vertex3fv(ctx, &pos[3 * (1 + i % n)]);
        fp_end(ctx);
        break;
    case 1:   /* fp_draw_elements(FP_TRIANGLE_FAN), indexed */
        idx[k++] = 0;
        for (i = 0; i <= n; i++) idx[k++] = 1 + i % n;
        fp_draw_elements(ctx, FP_TRIANGLE_FAN, n + 1, pos, NULL, NULL, k, idx);
        break;
    case 2:   /* fp_draw_elements(FP_TRIANGLES), random winding and rotation */
    case 3:   /* fp_begin(FP_TRIANGLES), the same */
        for (i = 0; i < n; i++) {
            unsigned t[3] = { 0, (unsigned)(1 + i), (unsigned)(1 + (i + 1) % n) };
            int rot = (int)fpt_range(r, 0, 2), flip = (int)fpt_range(r, 0, 1), m;
            for (m = 0; m < 3; m++) {
                int mm = flip ? (3 - m) % 3 : m;
                idx[k++] = t[(mm + rot) % 3];
            }
        }
        if (how == 2) {
            fp_draw_elements(ctx, FP_TRIANGLES, n + 1, pos, NULL, NULL, k, idx);
        } else {
            fp_begin(ctx, FP_TRIANGLES);
            for (i = 0; i < k; i++) fp_vertex3fv(ctx, &pos[3 * idx[i]]);
            fp_end(ctx);
        }
        break;
    }
}

static const fp_enum traversals[3] = { FP_TRAVERSAL_CWH, FP_TRAVERSAL_PINEDA, FP_TRAVERSAL_BBOX };
static const char *trav_name[3] = { "CWH", "PINEDA", "BBOX" };

static void test_fans(fpt_rng *r, int nfans, int tv)
{
    static const char *how_name[4] = { "begin(FAN)", "elements(FAN)", "elements(TRIANGLES)",
                                       "begin(TRIANGLES)" };
    fan_tally T;
    fp_context *ctx = fpx_context(W, H, counts);
    int f, shown = 0;
    const char *tn = trav_name[tv];
    fp_traversal(ctx, traversals[tv]);
    memset(&T, 0, sizeof T);
    for (f = 0; f < nfans; f++) {
        fan_t fan;
        int how = f % 4, i, p;
        long bad = 0;
        gen_fan(r, &fan);
        memset(expect, 0, sizeof expect);
        for (i = 0; i < fan.n; i++) {
            int j = (i + 1) % fan.n;
            long xs[3] = { fan.cx, fan.x[i], fan.x[j] }, ys[3] = { fan.cy, fan.y[i], fan.y[j] };
            fpx_accumulate(xs, ys, W, H, expect);
        }
        memset(counts, 0, sizeof counts);
        draw_fan(ctx, r, &fan, how);
        T.fans++;
        T.tris += fan.n;
        for (p = 0; p < W * H; p++) {
            int on, wn = winding(&fan, centre(p % W), centre(p / W), &on);
            if (on) {
                T.boundary_px++;
                if (counts[p] > 1) { T.bad_boundary++; bad++; }
            } else if (wn != 0) {
                T.inside_px++;
                if (counts[p] != 1) { T.bad_inside++; bad++; }
                if (wn != 1 || expect[p] != 1) T.bad_tiling++;   /* test's own premise */
            } else {
                T.outside_px++;
                if (counts[p] != 0) { T.bad_outside++; bad++; }
            }
            if (counts[p] != expect[p]) { T.bad_ref++; bad++; }
        }
        if (bad && shown++ < 3) {
            fprintf(stderr, "  [%s] fan %d (%s): %ld bad pixels; centre (%ld,%ld), %d outer "
                    "vertices:", tn, f, how_name[how], bad, fan.cx, fan.cy, fan.n);
            for (i = 0; i < fan.n; i++) fprintf(stderr, " (%ld,%ld)", fan.x[i], fan.y[i]);
            fprintf(stderr, "\n");
        }
    }
    FPT_CHECK(T.bad_tiling == 0, "fan generator broken: %ld interior centres not tiled once",
              T.bad_tiling);
    FPT_CHECK(T.bad_inside == 0, "[%s] fans: %ld interior centres not written exactly once",
              tn, T.bad_inside);
    FPT_CHECK(T.bad_outside == 0, "[%s] fans: %ld exterior centres written", tn, T.bad_outside);
    FPT_CHECK(T.bad_boundary == 0, "[%s] fans: %ld boundary centres written more than once",
              tn, T.bad_boundary);
    FPT_CHECK(T.bad_ref == 0, "[%s] fans: %ld pixels differ from the per-triangle reference",
              tn, T.bad_ref);
    FPT_CHECK(T.inside_px > 100000 && T.boundary_px > 100 && T.outside_px > 100000,
              "fans exercise too little: %ld inside, %ld on the boundary, %ld outside",
              T.inside_px, T.boundary_px, T.outside_px);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "[%s] fans: unexpected error", tn);
    printf("[%-6s] fans: %ld fans, %ld triangles; centres inside %ld (bad %ld), on the outer "
           "boundary %ld (bad %ld), outside %ld (bad %ld); differing from the reference %ld\n",
           tn, T.fans, T.tris, T.inside_px, T.bad_inside, T.boundary_px, T.bad_boundary,
           T.outside_px, T.bad_outside, T.bad_ref);
    fp_context_destroy(ctx);
}

/* ======================================================================
 * (a) grids
 * ==================================================================== */

#define GMAX 200   /* vertices per side */

typedef struct {
    int nx, ny;
    long X0, Y0, X1, Y1;           /* outer rectangle */
    long *x, *y;                   /* (nx*ny) vertices, row-major */
    unsigned char *diag;           /* per cell: 0 = (i,j)-(i+1,j+1), 1 = other */
} grid_t;

static int grid_cell_tris(const grid_t *g, int i, int j, unsigned t[6])
{
    unsigned v00 = (unsigned)(j * g->nx + i), v10 = v00 + 1;
    unsigned v01 = v00 + (unsigned)g->nx, v11 = v01 + 1;
    if (g->diag[j * (g->nx - 1) + i] == 0) {
        t[0] = v00; t[1] = v10; t[2] = v11; t[3] = v00; t[4] = v11; t[5] = v01;
    } else {
        t[0] = v00; t[1] = v10; t[2] = v01; t[3] = v10; t[4] = v11; t[5] = v01;
    }
    return 2;
}

static int tri_ccw(const grid_t *g, const unsigned *t)
{
    return fpx_cross(g->x[t[0]], g->y[t[0]], g->x[t[1]], g->y[t[1]],
                     g->x[t[2]], g->y[t[2]]) > 0;
}

/* kind: 0 unjittered lines through centres, 1 fine jitter, 2 coarse jitter,
 * 3 jitter in x only (rows stay horizontal), 4 sub-pixel cells */
static void gen_grid(fpt_rng *r, grid_t *g, int kind, int fixed_diag)
{
    long s, jit;
    int i, j, ok;
    static const long cells[] = { 256, 512, 768, 1280, 2048, 3333, 4100 };
    if (kind == 4) s = fpt_range(r, 60, 250);
    else if (kind == 0) s = 256 * fpt_range(r, 1, 9);
    else s = cells[fpt_range(r, 0, 6)] + fpt_range(r, -50, 50);
    do {
        /* rectangle: beyond the buffer, or with edges inside it */
        int beyond = (int)fpt_range(r, 0, 1);
        if (beyond) {
            g->X0 = -fpt_range(r, 1, 3 * 256);
            g->Y0 = -fpt_range(r, 1, 3 * 256);
        } else {
            g->X0 = fpt_range(r, -8 * 256, 40 * 256);
            g->Y0 = fpt_range(r, -8 * 256, 40 * 256);
        }
        if (kind == 0) { g->X0 = centre(g->X0 / 256); g->Y0 = centre(g->Y0 / 256); }
        g->nx = (int)((64 * 256 + 3 * 256 - g->X0) / s) + 2;
        g->ny = (int)((64 * 256 + 3 * 256 - g->Y0) / s) + 2;
        if (!beyond) {
            g->nx = (int)fpt_range(r, 2, g->nx);
            g->ny = (int)fpt_range(r, 2, g->ny);
        }
    } while (g->nx > GMAX || g->ny > GMAX);
    g->X1 = g->X0 + (g->nx - 1) * s;
    g->Y1 = g->Y0 + (g->ny - 1) * s;
    jit = kind == 0 ? 0 : kind == 1 ? s / 16 : s / 4;
    if (kind == 4) jit = s / 5;
    for (;;) {
        for (j = 0; j < g->ny; j++)
            for (i = 0; i < g->nx; i++) {
                long x = g->X0 + i * s, y = g->Y0 + j * s;
                int edge_x = i == 0 || i == g->nx - 1, edge_y = j == 0 || j == g->ny - 1;
                /* boundary vertices may only slide along the boundary */
                if (!edge_x) x += fpt_range(r, -jit, jit);
                if (!edge_y && kind != 3) y += fpt_range(r, -jit, jit);
                g->x[j * g->nx + i] = x;
                g->y[j * g->nx + i] = y;
            }
        for (i = 0; i < (g->nx - 1) * (g->ny - 1); i++)
            g->diag[i] = fixed_diag ? 0 : (unsigned char)fpt_range(r, 0, 1);
        ok = 1;
        for (j = 0; j + 1 < g->ny && ok; j++)
            for (i = 0; i + 1 < g->nx && ok; i++) {
                unsigned t[6];
                grid_cell_tris(g, i, j, t);
                if (!tri_ccw(g, t) || !tri_ccw(g, t + 3)) ok = 0;
            }
        if (ok) return;
        jit = jit * 3 / 4;   /* an inverted triangle: less jitter */
    }
}

/* how: 0 elements(TRIANGLES), 1 begin(TRIANGLES), 2 begin(STRIP) per row,
 *      3 elements(STRIP) per row, 4 one begin(STRIP) joined by degenerate
 *      triangles.  Strips use the diagonal (i,j)-(i+1,j+1)... see below. */
static long draw_grid(fp_context *ctx, fpt_rng *r, grid_t *g, int how, float *pos,
                      unsigned *idx)
{
    int i, j, n = g->nx * g->ny, k = 0;
    long ntri = 0;
    for (i = 0; i < n; i++) {
        pos[3 * i] = fpx_f(g->x[i]);
        pos[3 * i + 1] = fpx_f(g->y[i]);
        pos[3 * i + 2] = 0.0f;
    }
    if (how <= 1) {
        for (j = 0; j + 1 < g->ny; j++)
            for (i = 0; i + 1 < g->nx; i++) {
                unsigned t[6];
                int q, m;
                grid_cell_tris(g, i, j, t);
                for (q = 0; q < 2; q++) {
                    int rot = (int)fpt_range(r, 0, 2), flip = (int)fpt_range(r, 0, 1);
                    for (m = 0; m < 3; m++) {
                        int mm = flip ? (3 - m) % 3 : m;
                        idx[k++] = t[3 * q + (mm + rot) % 3];
                    }
                    ntri++;
                }
            }
        if (how == 0) {
            fp_draw_elements(ctx, FP_TRIANGLES, n, pos, NULL, NULL, k, idx);
        } else {
            fp_begin(ctx, FP_TRIANGLES);
            for (i = 0; i < k; i++) fp_vertex3f(ctx, pos[3 * idx[i]], pos[3 * idx[i] + 1], 0.0f);
            fp_end(ctx);
        }
        return ntri;
    }
    /* Strips: row j of cells as (i,j+1), (i,j), (i+1,j+1), (i+1,j), ...:
     * the diagonal of every cell is (i,j)-(i+1,j+1).  The grid's diag
     * flags are set accordingly by the caller (validated CCW). */
    if (how == 4) fp_begin(ctx, FP_TRIANGLE_STRIP);
    for (j = 0; j + 1 < g->ny; j++) {
        k = 0;
        if (how == 4 && j > 0) {   /* join: repeat the next row's first vertex */
            fp_vertex3fv(ctx, &pos[3 * ((j + 1) * g->nx)]);
        }
        for (i = 0; i < g->nx; i++) {
            idx[k++] = (unsigned)((j + 1) * g->nx + i);
            idx[k++] = (unsigned)(j * g->nx + i);
        }
        ntri += 2 * (g->nx - 1);
        if (how == 3) {
            fp_draw_elements(ctx, FP_TRIANGLE_STRIP, n, pos, NULL, NULL, k, idx);
        } else {
            if (how == 2) fp_begin(ctx, FP_TRIANGLE_STRIP);
            for (i = 0; i < k; i++) fp_vertex3fv(ctx, &pos[3 * idx[i]]);
            if (how == 2) fp_end(ctx);
            if (how == 4 && j + 2 < g->ny)   /* join: repeat this row's last vertex */
                fp_vertex3fv(ctx, &pos[3 * idx[k - 1]]);
        }
    }
    if (how == 4) fp_end(ctx);
    return ntri;
}

static void test_grids(fpt_rng *r, int ngrids, int tv)
{
    static const char *how_name[5] = { "elements(TRIANGLES)", "begin(TRIANGLES)",
                                       "begin(STRIP) per row", "elements(STRIP) per row",
                                       "begin(STRIP) joined" };
    fp_context *ctx = fpx_context(W, H, counts);
    grid_t g;
    float *pos = (float *)malloc(sizeof(float) * 3 * GMAX * GMAX);
    unsigned *idx = (unsigned *)malloc(sizeof(unsigned) * 6 * GMAX * GMAX);
    long ntri = 0, bad_in = 0, bad_out = 0, px_in = 0, px_out = 0, bad_stats = 0;
    long per_how[5] = { 0 }, bad_how[5] = { 0 };
    int n, shown = 0;
    const char *tn = trav_name[tv];
    fp_traversal(ctx, traversals[tv]);
    g.x = (long *)malloc(sizeof(long) * GMAX * GMAX);
    g.y = (long *)malloc(sizeof(long) * GMAX * GMAX);
    g.diag = (unsigned char *)malloc(GMAX * GMAX);
    if (!pos || !idx || !g.x || !g.y || !g.diag) { fprintf(stderr, "out of memory\n"); exit(1); }
    for (n = 0; n < ngrids; n++) {
        int how = n % 5, kind = (n / 5) % 5, p;
        long bad = 0, drawn;
        fp_frame_stats st0, st1;
        /* strips fix the diagonal (i,j)-(i+1,j+1) */
        gen_grid(r, &g, kind, how >= 2);
        memset(counts, 0, sizeof counts);
        fp_get_stats(ctx, &st0);
        drawn = draw_grid(ctx, r, &g, how, pos, idx);
        fp_get_stats(ctx, &st1);
        ntri += drawn;
        per_how[how]++;
        for (p = 0; p < W * H; p++) {
            long cx = centre(p % W), cy = centre(p / W);
            int in = g.X0 <= cx && cx < g.X1 && g.Y0 <= cy && cy < g.Y1;
            if (in) { px_in++; if (counts[p] != 1) { bad_in++; bad++; } }
            else    { px_out++; if (counts[p] != 0) { bad_out++; bad++; } }
            expect[p] = (uint32_t)in;
        }
        {
            uint64_t want = 0;
            for (p = 0; p < W * H; p++) want += expect[p];
            if (st1.pixels_written - st0.pixels_written != want ||
                st1.covered - st0.covered != want)
                bad_stats++;
        }
        if (bad) {
            bad_how[how]++;
            if (shown++ < 3)
                fprintf(stderr, "  [%s] grid %d (%s, kind %d): %ld bad pixels; %dx%d vertices, "
                        "rectangle [%ld,%ld]x[%ld,%ld]/256\n", tn, n, how_name[how], kind, bad,
                        g.nx, g.ny, g.X0, g.X1, g.Y0, g.Y1);
        }
    }
    FPT_CHECK(bad_in == 0, "[%s] grids: %ld centres inside the rectangle not written exactly once",
              tn, bad_in);
    FPT_CHECK(bad_out == 0, "[%s] grids: %ld centres outside the rectangle written", tn, bad_out);
    FPT_CHECK(bad_stats == 0, "[%s] grids: %ld grids with covered/pixels_written != expected",
              tn, bad_stats);
    FPT_CHECK(px_in > 100000 && px_out > 10000, "grids exercise too little: %ld in, %ld out",
              px_in, px_out);
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "[%s] grids: unexpected error", tn);
    printf("[%-6s] grids: %d grids, %ld triangles; centres inside %ld (bad %ld), outside %ld "
           "(bad %ld)\n", tn, ngrids, ntri, px_in, bad_in, px_out, bad_out);
    for (n = 0; n < 5; n++)
        printf("  %-24s %ld grids, %ld with errors\n", how_name[n], per_how[n], bad_how[n]);
    free(g.x); free(g.y); free(g.diag); free(pos); free(idx);
    fp_context_destroy(ctx);
}

/* ======================================================================
 * (b) closed meshes
 * ==================================================================== */

#ifdef FASTPHONG_HAVE_VTK

#define MW 192
#define MH 160

typedef struct { unsigned a, b; } edge_t;

static int edge_cmp(const void *p, const void *q)
{
    const edge_t *x = (const edge_t *)p, *y = (const edge_t *)q;
    if (x->a != y->a) return x->a < y->a ? -1 : 1;
    if (x->b != y->b) return x->b < y->b ? -1 : 1;
    return 0;
}

/* Every directed edge once, and its reverse once: closed and oriented. */
static long open_edges(const fp_scene *s)
{
    long n = 3L * s->ntriangles, bad = 0, i;
    edge_t *e = (edge_t *)malloc(sizeof(edge_t) * (size_t)n);
    if (!e) return -1;
    for (i = 0; i < s->ntriangles; i++) {
        int k;
        for (k = 0; k < 3; k++) {
            e[3 * i + k].a = s->indices[3 * i + k];
            e[3 * i + k].b = s->indices[3 * i + (k + 1) % 3];
        }
    }
    qsort(e, (size_t)n, sizeof *e, edge_cmp);
    for (i = 0; i < n; i++) {
        edge_t rev;
        if (i + 1 < n && edge_cmp(&e[i], &e[i + 1]) == 0) { bad++; continue; }
        rev.a = e[i].b; rev.b = e[i].a;
        if (!bsearch(&rev, e, (size_t)n, sizeof *e, edge_cmp)) bad++;
    }
    free(e);
    return bad;
}

static void mat_mul4(const float a[16], const float b[16], float out[16])
{
    int r, c, k;
    for (c = 0; c < 4; c++)
        for (r = 0; r < 4; r++) {
            float v = 0.0f;
            for (k = 0; k < 4; k++) v += a[k * 4 + r] * b[c * 4 + k];
            out[c * 4 + r] = v;
        }
}

typedef struct {
    const char *name;
    float dir[3];        /* from the centre towards the eye */
    float clip_scale;    /* > 1: zoomed in, clipped by the viewport edges */
    float clip_dx, clip_dy;
    int big_viewport;    /* viewport larger than and offset from the buffer */
} view_t;

static uint32_t full_c[MW * MH], front_c[MW * MH], back_c[MW * MH];

static void render(fp_context *ctx, const fp_scene *s, int cull, fp_enum face,
                   uint32_t *cnt, fp_frame_stats *st)
{
    memset(cnt, 0, sizeof(uint32_t) * MW * MH);
    fp_set_write_counter(ctx, cnt);
    if (cull) { fp_enable(ctx, FP_CULL_FACE); fp_cull_face(ctx, face); }
    else fp_disable(ctx, FP_CULL_FACE);
    fp_reset_stats(ctx);
    fp_draw_elements(ctx, FP_TRIANGLES, s->nvertices, s->positions, NULL, NULL,
                     3 * s->ntriangles, s->indices);
    fp_get_stats(ctx, st);
    fp_set_write_counter(ctx, NULL);
}

static void test_mesh(const char *dir, const char *file, int tv)
{
    static const view_t views[] = {
        { "front", { 0, 0, 1 }, 1, 0, 0, 0 },
        { "back", { 0, 0, -1 }, 1, 0, 0, 0 },
        { "left", { -1, 0.1f, 0 }, 1, 0, 0, 0 },
        { "right", { 1, -0.1f, 0 }, 1, 0, 0, 0 },
        { "top", { 0.05f, 1, 0.1f }, 1, 0, 0, 0 },
        { "bottom", { -0.1f, -1, 0.05f }, 1, 0, 0, 0 },
        { "oblique1", { 0.6f, 0.5f, 0.62f }, 1, 0, 0, 0 },
        { "oblique2", { -0.7f, -0.3f, 0.4f }, 1, 0, 0, 0 },
        { "clipped-zoom", { 0.3f, 0.2f, 1 }, 2.5f, 0, 0, 0 },
        { "clipped-shift", { -0.5f, 0.3f, 0.8f }, 1.3f, 0.75f, -0.6f, 0 },
        { "clipped-corner", { 0.2f, -0.6f, 0.7f }, 1.8f, -0.9f, 0.9f, 0 },
        { "big-viewport", { 0.4f, 0.4f, 0.8f }, 1, 0, 0, 1 },
    };
    char path[4096];
    fp_scene s;
    fp_context *ctx;
    long open;
    int v;
    snprintf(path, sizeof path, "%s/%s", dir, file);
    if (fp_scene_load_obj(path, &s) != 0) {
        printf("mesh %s: cannot load (%s), skipped\n", file, path);
        FPT_CHECK(0, "mesh %s present but not loadable", file);
        return;
    }
    open = open_edges(&s);
    if (open != 0) {
        printf("mesh %s: %ld directed edges without a unique reverse: not closed, skipped\n",
               file, open);
        FPT_CHECK(0, "mesh %s is expected to be closed (%ld open edges)", file, open);
        fp_scene_free(&s);
        return;
    }
    ctx = fp_context_create(NULL, MW, MH, 0, NULL);
    if (!ctx) { FPT_CHECK(0, "context"); fp_scene_free(&s); return; }
    for (v = 0; v < (int)(sizeof views / sizeof views[0]); v++) {
        const view_t *vw = &views[v];
        float len = sqrtf(vw->dir[0] * vw->dir[0] + vw->dir[1] * vw->dir[1] +
                          vw->dir[2] * vw->dir[2]);
        float dist, up_y;
        fp_frame_stats sf, sb, sa;
        long odd = 0, sum_bad = 0, fb_bad = 0, outside_sil = 0, covered = 0, front_px = 0;
        uint32_t maxc = 0;
        int k, p;
        /* orbit the camera around the mesh's centre, then frame it */
        dist = 0.0f;
        for (k = 0; k < 3; k++) {
            float d = s.camera.eye[k] - s.camera.center[k];
            dist += d * d;
        }
        dist = sqrtf(dist);
        for (k = 0; k < 3; k++) s.camera.eye[k] = s.camera.center[k] + dist * vw->dir[k] / len;
        up_y = fabsf(vw->dir[1] / len) > 0.9f ? 0.0f : 1.0f;
        s.camera.up[0] = up_y == 0.0f ? 1.0f : 0.0f;
        s.camera.up[1] = up_y; s.camera.up[2] = 0.0f;
        fp_scene_frame_mesh(&s, MW, MH);
        fp_scene_apply(ctx, &s, MW, MH, FP_FLAT);
        fp_traversal(ctx, traversals[tv]);
        fp_disable(ctx, FP_LIGHTING);
        fp_disable(ctx, FP_DEPTH_TEST);
        if (vw->clip_scale != 1.0f || vw->clip_dx != 0.0f || vw->clip_dy != 0.0f) {
            /* clip-space zoom/shift: x and y only, so z (near/far) is
             * untouched and only the x/y planes (viewport edges) clip */
            float P[16], T[16] = { 0 }, R[16];
            T[0] = vw->clip_scale; T[5] = vw->clip_scale; T[10] = 1; T[15] = 1;
            T[12] = vw->clip_dx; T[13] = vw->clip_dy;
            fp_get_matrixf(ctx, FP_PROJECTION, P);
            mat_mul4(T, P, R);
            fp_matrix_mode(ctx, FP_PROJECTION);
            fp_load_matrixf(ctx, R);
            fp_matrix_mode(ctx, FP_MODELVIEW);
        }
        if (vw->big_viewport) fp_viewport(ctx, -MW / 3, -MH / 4, 2 * MW, 2 * MH);
        {
            /* premise: every vertex strictly between the near and far
             * planes, so only the x/y planes can clip */
            float mv[16];
            double zn = s.camera.znear, zf = s.camera.zfar;
            long outside_z = 0;
            fp_get_matrixf(ctx, FP_MODELVIEW, mv);
            for (p = 0; p < s.nvertices; p++) {
                const float *q = &s.positions[3 * p];
                double ze = -(mv[2] * q[0] + mv[6] * q[1] + mv[10] * q[2] + mv[14]);
                if (!(ze > zn * 1.01 && ze < zf * 0.99)) outside_z++;
            }
            FPT_CHECK(outside_z == 0, "%s/%s: %ld vertices near the near/far planes", file,
                      vw->name, outside_z);
        }
        render(ctx, &s, 0, FP_BACK, full_c, &sa);
        render(ctx, &s, 1, FP_BACK, front_c, &sf);   /* front faces only */
        render(ctx, &s, 1, FP_FRONT, back_c, &sb);   /* back faces only */
        for (p = 0; p < MW * MH; p++) {
            if (full_c[p] & 1) odd++;
            if (full_c[p] != front_c[p] + back_c[p]) sum_bad++;
            if (front_c[p] != back_c[p]) fb_bad++;
            if (full_c[p] && !front_c[p]) outside_sil++;
            if (full_c[p]) covered++;
            if (front_c[p]) front_px++;
            if (full_c[p] > maxc) maxc = full_c[p];
        }
        FPT_CHECK(odd == 0, "[%s] %s/%s: %ld pixels covered an odd number of times",
                  trav_name[tv], file, vw->name, odd);
        FPT_CHECK(sum_bad == 0, "%s/%s: %ld pixels where all != front + back", file, vw->name, sum_bad);
        FPT_CHECK(fb_bad == 0, "%s/%s: %ld pixels where front != back count", file, vw->name, fb_bad);
        FPT_CHECK(outside_sil == 0, "%s/%s: %ld pixels outside the front-face silhouette",
                  file, vw->name, outside_sil);
        FPT_CHECK(covered > MW * MH / 50, "%s/%s: only %ld pixels covered", file, vw->name, covered);
        FPT_CHECK(sa.triangles_in == (uint64_t)s.ntriangles && sf.triangles_in == sa.triangles_in,
                  "%s/%s: triangles_in %llu, want %d", file, vw->name,
                  (unsigned long long)sa.triangles_in, s.ntriangles);
        /* every non-degenerate (sub-)triangle is front or back facing */
        FPT_CHECK(sf.triangles_culled + sb.triangles_culled == sa.triangles_rasterized &&
                  sf.triangles_rasterized == sb.triangles_culled &&
                  sf.triangles_culled > 0 && sb.triangles_culled > 0,
                  "%s/%s: culled %llu (back) + %llu (front) vs %llu rasterized unculled",
                  file, vw->name, (unsigned long long)sf.triangles_culled,
                  (unsigned long long)sb.triangles_culled,
                  (unsigned long long)sa.triangles_rasterized);
        if (vw->clip_scale != 1.0f || vw->clip_dx != 0.0f)
            FPT_CHECK(sa.triangles_clipped > 0, "%s/%s: view meant to clip, clipped none",
                      file, vw->name);
        FPT_CHECK(sa.pixels_written == sf.pixels_written + sb.pixels_written,
                  "%s/%s: written %llu != %llu + %llu", file, vw->name,
                  (unsigned long long)sa.pixels_written, (unsigned long long)sf.pixels_written,
                  (unsigned long long)sb.pixels_written);
        printf("  %-6s %-8s %-15s covered %6ld px (front %6ld), max count %2u, writes %7llu = %llu front "
               "+ %llu back, clipped tris %5llu, degenerate %4llu; odd %ld, front!=back %ld, "
               "outside silhouette %ld\n",
               trav_name[tv], file, vw->name, covered, front_px, maxc, (unsigned long long)sa.pixels_written,
               (unsigned long long)sf.pixels_written, (unsigned long long)sb.pixels_written,
               (unsigned long long)sa.triangles_clipped,
               (unsigned long long)sa.triangles_degenerate, odd, fb_bad, outside_sil);
    }
    FPT_CHECK(fp_get_error(ctx) == FP_NO_ERROR, "%s: unexpected error", file);
    fp_context_destroy(ctx);
    fp_scene_free(&s);
}

/* Returns the number of meshes tested. */
static int test_meshes(void)
{
    static const char *files[] = { "spot.obj", "cow.obj", "fandisk.obj" };
    const char *dir = fpt_shared_data();
    int i, tv, n = 0;
    FILE *f;
    char path[4096];
    if (!dir) { printf("meshes: FASTPHONG_SHARED_DATA not set, mesh part skipped\n"); return 0; }
    for (i = 0; i < 3; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        f = fopen(path, "rb");
        if (!f) { printf("mesh %s: not found in %s, skipped\n", files[i], dir); continue; }
        fclose(f);
        for (tv = 0; tv < 3; tv++) test_mesh(dir, files[i], tv);
        n++;
    }
    return n;
}
#else
static int test_meshes(void)
{
    printf("meshes: built without VTK (no OBJ reader), mesh part skipped\n");
    return 0;
}
#endif

/* Usage: test_watertight [2d|meshes]; without an argument both parts.
 * "meshes" exits 77 (skip) when no mesh could be tested. */
int main(int argc, char **argv)
{
    const char *part = argc > 1 ? argv[1] : "all";
    int do2d = strcmp(part, "meshes") != 0, domesh = strcmp(part, "2d") != 0;
    if (strcmp(part, "all") && strcmp(part, "2d") && strcmp(part, "meshes")) {
        fprintf(stderr, "usage: %s [2d|meshes]\n", argv[0]);
        return 2;
    }
    if (do2d) {
        int tv;
        for (tv = 0; tv < 3; tv++) {
            /* the same fans and grids for each traversal */
            fpt_rng rng = { 0x77a7e471647ULL };
            /* at any FASTPHONG_TEST_SCALE: every fan drawing (f % 4) and
             * every grid kind x drawing ((n / 5) % 5, n % 5) */
            test_fans(&rng, (int)fpt_scaled(2400, 8), tv);
            test_grids(&rng, (int)fpt_scaled(500, 25), tv);
        }
    }
    if (domesh && test_meshes() == 0 && !do2d && fpt_failures == 0)
        FPT_SKIP("no closed mesh could be tested (VTK or FASTPHONG_SHARED_DATA missing)");
    return fpt_finish("test_watertight");
}
