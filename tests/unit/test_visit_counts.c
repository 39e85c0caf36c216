/*
 * test_visit_counts.c - the traversals' per-triangle visit statistics and
 * spans, pinned on small triangles worked out by hand (traverse.c's rules).
 *
 * Pixel (x, y) has its centre at (x + 0.5, y + 0.5); y grows upwards.  The
 * top-left rule includes a centre on a left edge (interior to its right)
 * and excludes one on a right edge.  "v" counts boundary checks (visited),
 * "o" those outside.
 *
 * A: (0,0) (4,0) (0,4).  Covered: x + y < 3 (centre sum < 4; sum 4 is on
 *    the hypotenuse, a right edge): rows 0, 1, 2 hold x = 0..2, 0..1, 0,
 *    6 pixels; box [0,3] x [0,3].  Bottom vertices tie: start at the top
 *    vertex, column 0, row 3, moving down.
 *    Row 3: ref (0,3) on the hypotenuse: out (v1 o1, ref_outside); the
 *      determinator points -x, which is the box edge: row empty.  Candidate
 *      (0,2) in (v2).  Vertical move.
 *    Row 2: ref known inside; candidate (0,1) in (v3); scan +x: (1,2) out
 *      (v4 o2); -x is the box edge.  Span (0,2) n 1.
 *    Row 1: candidate (0,0) in (v5); +x: (1,1) in, (2,1) out (v7 o3).
 *    Row 0: last row, no candidate; +x: (1,0), (2,0) in, (3,0) out (v10 o4).
 *    Both traversals: visited 10, outside 4, rows 4, vertical moves 3, no
 *    horizontal move, ref_outside 1.  Bounding box: 16 visits, 10 outside.
 *
 * B: (0,6) (2,0) (6,0).  Left edge x = (6 - y)/3 (centres on it count),
 *    right edge x = 6 - y.  Rows 5..0 cover: none, x 0, x 1, x 1..2,
 *    x 1..3, x 2..4: 10 pixels; box [0,5] x [0,5].  Start (0,5) moving down.
 *    Row 5: ref (0,5) on the right edge: out (v1 o1, ref_outside 1), walk
 *      -x hits the box; candidate (0,4) in (v2).
 *    Row 4: candidate (0,3) out (v3 o2), determinator +x (the left edge);
 *      scan -x: box edge; +x: (1,4) on the right edge, out (v4 o3).  Span
 *      (0,4) n 1.  The horizontal move's target is the reference itself: none.
 *    Row 3: ref known outside (no check); walk +x: (1,3) in (v5,
 *      ref_outside 2): horizontal move 1.  Candidate (1,2) in (v6); +x:
 *      (2,3) out (v7 o4); -x stops at the walk's bound.  Span (1,3) n 1.
 *    Row 2: candidate (1,1) in (v8); +x: (2,2) in, (3,2) out (v10 o5); -x:
 *      (0,2) out (v11 o6).  Span (1,2) n 2.
 *    Row 1: candidate (1,0) out (v12 o7), determinator +x; scan -x first:
 *      (0,1) out (v13 o8); +x: (2,1), (3,1) in, (4,1) out (v16 o9).  Span
 *      (1,1) n 3.
 *      Paper's: horizontal move to the row's right end, x 3 (hm 2); row 0:
 *        ref (3,0) in (v17); +x: (4,0) in, (5,0) out (v19 o10); -x: (2,0)
 *        in (v20), then the move's bound.  ref_outside 2.
 *      Pineda's: no horizontal move; row 0: ref (1,0) known outside, walk
 *        +x: (2,0) in (v17, ref_outside 3, hm 2); +x: (3,0), (4,0) in,
 *        (5,0) out (v20 o10); -x: the walk's bound.
 *    Both: visited 20, outside 10, rows 6, vertical moves 5, horizontal
 *    moves 2; span (2,0) n 3 last.  Bounding box: 36 visits, 26 outside.
 *
 * C: (4,0) (9,10) (0,10), 10 rows: the lowest vertex is unique and middle
 *    in x, so the paper's traversal starts there, column 4, row 0, moving
 *    up (Pineda's from the top, row 9, moving down).  Row 0 holds no centre
 *    (x + 0.5 in [3.8, 4.25)), so the paper's first span is on row 1,
 *    Pineda's on row 9.  Checked: the first
 *    span's row, rows 10 and vertical moves 9 for both, covered against an
 *    independent centre test, visited == covered + visited_outside.  Their
 *    visit counts (not worked out by hand) are pinned as measured, so that
 *    a change in visit order shows.
 */
#include "context.h"
#include "setup.h"
#include "traverse.h"
#include "fptest.h"
#include "fpref.h"

#include <stdio.h>
#include <string.h>

#define MAXSPANS 64
typedef struct { int x, y, n; } span_rec;
static span_rec g_sp[MAXSPANS];
static int g_nsp;

static void rec_span(const fp_fb *fb, fp_tri *t, fp_span *s)
{
    (void)fb; (void)t;
    if (g_nsp < MAXSPANS) {
        /* as a run in +x, whatever direction it came in */
        int x = s->dir > 0 ? s->x : s->x - (s->n - 1);
        g_sp[g_nsp].x = x; g_sp[g_nsp].y = s->y; g_sp[g_nsp].n = s->n;
    }
    g_nsp++;
}

typedef struct {
    uint32_t visited, outside, covered, rows, vmoves, hmoves, ref_outside;
} expect;

static int run(fp_context *ctx, fp_traverse_fn fn, const int32_t px[3], const int32_t py[3],
               fp_tri *t)
{
    int32_t vx[3], vy[3];
    int i;
    for (i = 0; i < 3; i++) { vx[i] = 256 * px[i]; vy[i] = 256 * py[i]; }
    if (!fp_setup_edges(t, vx, vy, 0, 0, 15, 15)) return 0;
    t->span = rec_span;
    g_nsp = 0;
    fn(ctx, t);
    return 1;
}

static void check(const char *name, const char *trav, const fp_tri *t, const expect *e)
{
    const fp_triangle_stats *s = &t->st;
    FPT_CHECK(s->visited == e->visited && s->visited_outside == e->outside &&
              s->covered == e->covered && s->rows == e->rows &&
              s->vertical_moves == e->vmoves && s->horizontal_moves == e->hmoves &&
              s->ref_outside == e->ref_outside,
              "%s %s: visited %u outside %u covered %u rows %u vmoves %u hmoves %u "
              "ref_outside %u; expected %u %u %u %u %u %u %u", name, trav,
              s->visited, s->visited_outside, s->covered, s->rows, s->vertical_moves,
              s->horizontal_moves, s->ref_outside, e->visited, e->outside, e->covered,
              e->rows, e->vmoves, e->hmoves, e->ref_outside);
}

static void check_spans(const char *name, const char *trav, const span_rec *want, int n)
{
    int i, ok = g_nsp == n;
    for (i = 0; ok && i < n; i++)
        ok = g_sp[i].x == want[i].x && g_sp[i].y == want[i].y && g_sp[i].n == want[i].n;
    FPT_CHECK(ok, "%s %s: %d spans, first (%d,%d) n %d; expected %d", name, trav, g_nsp,
              g_nsp ? g_sp[0].x : 0, g_nsp ? g_sp[0].y : 0, g_nsp ? g_sp[0].n : 0, n);
}

static void box(const char *name, const fp_tri *t, int x0, int y0, int x1, int y1)
{
    FPT_CHECK(t->x0 == x0 && t->y0 == y0 && t->x1 == x1 && t->y1 == y1,
              "%s: box [%d,%d]x[%d,%d], expected [%d,%d]x[%d,%d]", name, t->x0, t->x1,
              t->y0, t->y1, x0, x1, y0, y1);
}

/* The three traversals on one triangle whose box is [0,bx1] x [0,by1]:
 * statistics e[cwh, pineda, bbox]; spans sp (cwh and Pineda's), spb the
 * bounding box's (NULL: not checked). */
static void three(fp_context *ctx, const char *name, const int32_t px[3], const int32_t py[3],
                  int bx1, int by1, const expect e[3], const span_rec *sp, int nsp,
                  const span_rec *spb)
{
    static const char *const names[3] = { "cwh", "pineda", "bbox" };
    const fp_traverse_fn fn[3] = { fp_traverse_cwh, fp_traverse_pineda, fp_traverse_bbox };
    fp_tri t;
    int i;
    for (i = 0; i < 3; i++) {
        FPT_CHECK(run(ctx, fn[i], px, py, &t), "%s: empty box", name);
        if (i == 0) box(name, &t, 0, 0, bx1, by1);
        check(name, names[i], &t, &e[i]);
        if (i < 2) check_spans(name, names[i], sp, nsp);
        else if (spb) check_spans(name, names[i], spb, nsp);
    }
}

int main(void)
{
    fp_enum err = 0;
    fp_context *ctx = fp_context_create(NULL, 16, 16, 0, &err);
    fp_tri t;
    FPT_CHECK(ctx != NULL, "fp_context_create failed: 0x%x", err);
    if (!ctx) return fpt_finish("test_visit_counts");

    {   /* A: the bounding box delivers its rows bottom-up */
        static const int32_t px[3] = { 0, 4, 0 }, py[3] = { 0, 0, 4 };
        static const expect e[3] = { { 10, 4, 6, 4, 3, 0, 1 }, { 10, 4, 6, 4, 3, 0, 1 },
                                     { 16, 10, 6, 4, 3, 0, 0 } };
        static const span_rec sp[] = { { 0, 2, 1 }, { 0, 1, 2 }, { 0, 0, 3 } };
        static const span_rec spb[] = { { 0, 0, 3 }, { 0, 1, 2 }, { 0, 2, 1 } };
        three(ctx, "A", px, py, 3, 3, e, sp, 3, spb);
    }
    {   /* B */
        static const int32_t px[3] = { 0, 2, 6 }, py[3] = { 6, 0, 0 };
        static const expect e[3] = { { 20, 10, 10, 6, 5, 2, 2 }, { 20, 10, 10, 6, 5, 2, 3 },
                                     { 36, 26, 10, 6, 5, 0, 0 } };
        static const span_rec sp[] = { { 0, 4, 1 }, { 1, 3, 1 }, { 1, 2, 2 }, { 1, 1, 3 },
                                       { 2, 0, 3 } };
        three(ctx, "B", px, py, 5, 5, e, sp, 5, NULL);
    }
    {   /* C */
        static const int32_t px[3] = { 4, 9, 0 }, py[3] = { 0, 10, 10 };
        int32_t vx[3], vy[3];
        uint32_t cov = 0;
        int i, x, y, ti;
        for (i = 0; i < 3; i++) { vx[i] = 256 * px[i]; vy[i] = 256 * py[i]; }
        for (y = 0; y < 16; y++)
            for (x = 0; x < 16; x++) cov += (uint32_t)fpref_inside(vx, vy, x, y);
        for (ti = 0; ti < 2; ti++) {
            /* pinned as measured (see the top) */
            static const uint32_t vis[2] = { 63, 63 };
            const char *name = ti == 0 ? "cwh" : "pineda";
            FPT_CHECK(run(ctx, ti == 0 ? fp_traverse_cwh : fp_traverse_pineda, px, py, &t),
                      "C: empty box");
            FPT_CHECK(t.st.covered == cov && t.st.visited == t.st.covered + t.st.visited_outside,
                      "C %s: covered %u (brute force %u), visited %u outside %u", name,
                      t.st.covered, cov, t.st.visited, t.st.visited_outside);
            FPT_CHECK(t.st.rows == 10 && t.st.vertical_moves == 9, "C %s: rows %u vmoves %u",
                      name, t.st.rows, t.st.vertical_moves);
            FPT_CHECK(g_nsp > 0 && g_sp[0].y == (ti == 0 ? 1 : 9), "C %s: first span row %d",
                      name, g_nsp ? g_sp[0].y : -1);
            FPT_CHECK(t.st.visited == vis[ti], "C %s: visited %u, pinned %u", name,
                      t.st.visited, vis[ti]);
        }
    }
    fp_context_destroy(ctx);
    return fpt_finish("test_visit_counts");
}
