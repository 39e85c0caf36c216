/*
 * test_traversal_props.c - properties of the three traversals (traverse.c)
 * over many random triangles: tiny, one-pixel, general, slivers, nearly
 * degenerate, huge, flat-and-wide (shallow edges), axis-aligned with
 * vertices on pixel centres, boxes clamped by the clip rectangle, and
 * triangles about the origin of a clip rectangle reaching negative x, y.
 *
 * Each triangle is set up with fp_setup_edges() (no attributes) and handed
 * to fp_traverse_cwh, fp_traverse_pineda and fp_traverse_bbox with a span
 * function that only records the spans, in delivery order.  Per traversal:
 *
 *  P1 coverage   every pixel covered by an independent top-left test at
 *                pixel centres is delivered exactly once, nothing else is
 *                delivered; st.covered equals that count and
 *                visited - visited_outside == covered.
 *  P2 box        every delivered pixel lies in the (clamped) bounding box.
 *  P3 order      CWH: the first span lies on the first non-empty row met
 *                from the start vertex's row in the direction of the start
 *                rule (top vertex moving down; bottom vertex moving up when
 *                the lowest vertex is unique and strictly middle in x and
 *                the box has at least 8 rows), and
 *                rows then proceed monotonically in that direction; at most
 *                two spans per row.  Pineda's: the same from the top vertex
 *                moving down.  Bounding box: bottom row first, moving up.
 *  P4 termination  each call returns; visited <= bounding-box area (== for
 *                the bbox traversal), rows <= box height, vertical_moves ==
 *                rows - 1.
 *  P5 outside visits of the paper's traversal are bounded per row; Pineda's
 *                are not bounded that way (see below).
 *
 * The outside-visit bound (derived from traverse.c; also in lib/PIPELINE.md)
 *
 *   Notation.  Rows are numbered i = 0 .. rows-1 in traversal order.  I_i =
 *   [L_i, R_i] is row i's covered interval, clamped to the box; for an
 *   empty row (L_i > R_i, the edge limits crossed) its hull is [R_i, L_i].
 *   For an edge with A != 0 (E = A x + B y + C, 1/256-pixel units) the
 *   integer boundary x_k(y) = ceil(-(B y + C)/A) (A > 0) moves by at most
 *   s_k = ceil(|B/A|) pixels per row.
 *
 *   Per row the traversal makes these boundary checks outside the triangle:
 *     - the scanline's two ends: at most 2 (fewer where a bound already
 *       known to be outside stops the scan);
 *     - the candidate X_ref +- dE_y for the next row: at most 1;
 *     - the reference check and the determinator's walk: W_i, the distance
 *       from the reference's column x_i to I_i (ref and walk positions up to
 *       the first inside one); on an empty row the walk runs to the other
 *       edge's limit, at most dist(x_i, hull_i) + 2; on a row excluded by a
 *       horizontal edge it is 1 (the determinator ends or skips the row).
 *   so visited_outside <= sum_i (3 + W_i).
 *
 *   Where the reference is.  Row 0: the start vertex's column, clamped to
 *   the box: W_0 = dist(c, I_0).  Later rows: the start-vertex rule makes
 *   the end vertex x-extreme, so the boundary on its side (the far side)
 *   never moves inwards from row to row; a candidate can therefore only
 *   fail on an edge of the near side, the determinator then points to the
 *   far side, and the horizontal move puts X_ref on the far end of row
 *   i-1, which the far boundary of row i does not pass.  Hence for two
 *   non-empty rows W_i = the GAP between I_{i-1} and I_i (0 when they
 *   overlap): max(0, L_i - R_{i-1}, L_{i-1} - R_i).  After or at an empty
 *   row the reference can be anywhere in the previous hull (+-1 for a walk
 *   that stopped just past it): W_i <= max over those x of dist(x, I_i)
 *   (+2 if row i is empty).  Triangles of fewer than 8 box rows
 *   (FP_CWH_EXCEPTION_MIN_ROWS in traverse.c) whose lowest vertex is unique
 *   and strictly middle in x do not get the start exception: their end
 *   vertex is not x-extreme, the far side can move inwards, and they are
 *   held to the shift form below instead.
 *
 *     CWH bound      B_cwh = sum_i (3 + W_i), W_i = gap_i between two
 *                    non-empty rows, as above at row 0 and empty rows
 *
 *   Pineda's traversal has no horizontal move: after a walk the reference
 *   stays next to the edge it left through, so on the next row it walks
 *   the edge's whole shift again: W_i = max(0, L_i - L_{i-1}, R_{i-1} - R_i)
 *   (the SHIFT, not the gap).  Its valid bound is
 *
 *     shift bound    B_shift = sum_i (3 + W_i), W_i = shift_i between
 *                    two non-empty rows (holds for both traversals)
 *
 *   and since gap_i <= shift_i <= max_k s_k (L_i - R_{i-1} <= L_i - L_{i-1}
 *   <= the largest shift among the near-side edges), for a triangle whose
 *   box is not clamped and whose rows are all non-empty:
 *
 *     per-triangle   visited_outside <= rows * (3 + max_k s_k) + 1
 *
 *   (the +1: row 0's start column is up to half a pixel off the vertex,
 *   so W_0 <= ceil(|B/A|) + 1).  With empty rows (slivers) add 2 per empty
 *   row and 1 per row that follows one; clamped boxes have an unbounded
 *   W_0 (the start column may be far from row 0's interval).  That is the
 *   "walk bounded by the edge's horizontal shift per row, ceil(|B/A|)+1".
 *
 *   The test asserts visited_outside <= B_cwh for CWH on every triangle,
 *   <= B_shift for Pineda's, the per-triangle form for CWH (triangles it
 *   applies to), and that Pineda's exceeds B_cwh on some triangles (the
 *   paper's claim: on rows that overlap their neighbour CWH wastes at most
 *   3 checks, Pineda's the edge's shift plus up to 2).  It does not claim Pineda's
 *   exceeds the per-triangle form: its per-row waste is also bounded by the
 *   edge shift (it pays it on every row after leaving, CWH only on rows
 *   that do not overlap); the count of those that do is printed.
 *
 * Reported on stdout: by triangle size (largest box side), triangles, rows,
 * visited/covered, outside visits per row and ref_outside (rows whose
 * reference was outside) per triangle and per row, for each traversal.
 * FPT_VERBOSE=1 prints the triangles where Pineda's exceeds B_cwh 2x or
 * more; FPT_SEED=n changes the random triangles; FASTPHONG_TEST_SCALE=k
 * (tests/common/fptest.h) makes k times as many of each kind (at least 1).
 */
#include "context.h"
#include "setup.h"
#include "traverse.h"
#include "fptest.h"
#include "fpref.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CLIP 8191            /* clip rectangle [0, CLIP]^2 for most triangles */
#define MAXSPANS 4           /* per row; CWH and Pineda deliver <= 2 */

typedef void (*trav_fn)(fp_context *, fp_tri *);
static const trav_fn travs[3] = { fp_traverse_cwh, fp_traverse_pineda, fp_traverse_bbox };
static const char *const trav_names[3] = { "cwh", "pineda", "bbox" };

/* ---- span recorder --------------------------------------------------------- */

typedef struct rowrec { int n; int lo[MAXSPANS], hi[MAXSPANS]; } rowrec;

static struct {
    int y0, ny;              /* rows recorded: [y0, y0 + ny) */
    rowrec *rows;
    size_t cap;
    int nspans, first_y, last_y, order_bad, dir;   /* dir: observed row step sign */
    int outside_box, too_many;
    int x0, x1, by0, by1;    /* the box */
} R;

static void rec_reset(const fp_tri *t)
{
    size_t need = (size_t)(t->y1 - t->y0 + 1);
    if (need > R.cap) {
        free(R.rows);
        R.rows = (rowrec *)malloc(need * sizeof *R.rows);
        R.cap = need;
        if (!R.rows) { fprintf(stderr, "out of memory\n"); exit(1); }
    }
    memset(R.rows, 0, need * sizeof *R.rows);
    R.y0 = t->y0; R.ny = (int)need;
    R.nspans = 0; R.order_bad = 0; R.dir = 0; R.outside_box = 0; R.too_many = 0;
    R.x0 = t->x0; R.x1 = t->x1; R.by0 = t->y0; R.by1 = t->y1;
}

/* The span function: records [lo, hi] on its row and checks the order. */
static void rec_span(const fp_fb *fb, fp_tri *t, fp_span *s)
{
    int lo = s->dir > 0 ? s->x : s->x - s->n + 1, hi = lo + s->n - 1;
    rowrec *r;
    (void)fb; (void)t;
    if (s->n <= 0) return;
    if (s->y < R.by0 || s->y > R.by1 || lo < R.x0 || hi > R.x1) { R.outside_box++; return; }
    if (R.nspans == 0) {
        R.first_y = s->y;
    } else if (s->y != R.last_y) {
        int d = s->y > R.last_y ? 1 : -1;
        if (R.dir == 0) R.dir = d;
        else if (d != R.dir) R.order_bad++;
        /* a row left is never revisited */
        if (R.rows[s->y - R.y0].n) R.order_bad++;
    }
    R.last_y = s->y;
    R.nspans++;
    r = &R.rows[s->y - R.y0];
    if (r->n == MAXSPANS) { R.too_many++; return; }
    r->lo[r->n] = lo; r->hi[r->n] = hi; r->n++;
}

/* ---- independent coverage --------------------------------------------------- */


static int64_t floor_div(int64_t a, int64_t b)   /* b > 0 */
{
    int64_t q = a / b;
    if ((a % b != 0) && (a < 0)) q--;
    return q;
}

/* Row y's interval of inside centres, from the same definition solved for
 * x: lo..hi unclamped (lo > hi: empty, the edge limits crossed);
 * *hfail when a horizontal edge excludes the whole row. */
static void row_limits(const int32_t vx[3], const int32_t vy[3], int y,
                       int64_t *lo, int64_t *hi, int *hfail)
{
    int64_t py = 256 * (int64_t)y + 128;
    int i;
    *lo = INT64_MIN / 4; *hi = INT64_MAX / 4; *hfail = 0;
    for (i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        int64_t ex = (int64_t)vx[j] - vx[i], ey = (int64_t)vy[j] - vy[i];
        int tl = ey < 0 || (ey == 0 && ex > 0);
        /* c(x) = ex (py - vy_i) - ey (256 x + 128 - vx_i) >= (tl ? 0 : 1) */
        int64_t K = ex * (py - vy[i]) - ey * (128 - (int64_t)vx[i]);
        int64_t th = tl ? 0 : 1;
        if (ey == 0) {
            if (K < th) *hfail = 1;
        } else if (ey < 0) {   /* -256 ey x >= th - K */
            int64_t m = -(floor_div(-(th - K), -256 * ey));   /* ceil */
            if (m > *lo) *lo = m;
        } else {               /* 256 ey x <= K - th */
            int64_t m = floor_div(K - th, 256 * ey);
            if (m < *hi) *hi = m;
        }
    }
}

/* ---- triangles ----------------------------------------------------------------- */

static int64_t area2(const int32_t vx[3], const int32_t vy[3])
{
    return ((int64_t)vx[1] - vx[0]) * ((int64_t)vy[2] - vy[0]) -
           ((int64_t)vx[2] - vx[0]) * ((int64_t)vy[1] - vy[0]);
}

static double urange(fpt_rng *r, double lo, double hi) { return lo + (hi - lo) * fpt_uniform(r); }

enum { G_TINY, G_ONEPIX, G_GENERAL, G_SLIVER, G_THIN, G_HUGE, G_SHALLOW, G_AXIS,
       G_CLAMPED, G_NEGATIVE, G_COUNT };
static const char *const gen_names[G_COUNT] = {
    "tiny", "one-pixel", "general", "sliver", "near-degenerate", "huge", "shallow",
    "axis/centres", "clamped", "negative x,y"
};
static const int gen_count[G_COUNT] = { 6000, 3000, 5000, 3000, 2000, 12, 3000, 2000, 1500,
                                        1500 };

/* Clip rectangle for the clamped class; the negative class is clipped to
 * [NG0, NG1]^2 around the origin (pixel coordinates below 0). */
#define CL0 2000
#define CL1 3000
#define NG0 (-300)
#define NG1 300

static void gen_triangle(fpt_rng *r, int kind, int32_t vx[3], int32_t vy[3])
{
    int i;
    for (;;) {
        long ox, oy;
        double s;
        switch (kind) {
        case G_TINY: case G_GENERAL:
            s = kind == G_TINY ? urange(r, 0.3, 4.0) * 256.0
                               : pow(2.0, urange(r, 2.0, 10.0)) * 256.0;
            ox = fpt_range(r, 256, (long)((CLIP - 1) * 256.0 - s));
            oy = fpt_range(r, 256, (long)((CLIP - 1) * 256.0 - s));
            for (i = 0; i < 3; i++) {
                vx[i] = (int32_t)(ox + (long)(s * fpt_uniform(r)));
                vy[i] = (int32_t)(oy + (long)(s * fpt_uniform(r)));
            }
            break;
        case G_ONEPIX:
            ox = fpt_range(r, 256, (CLIP - 4) * 256L);
            oy = fpt_range(r, 256, (CLIP - 4) * 256L);
            for (i = 0; i < 3; i++) {
                vx[i] = (int32_t)(ox + fpt_range(r, 0, 300));
                vy[i] = (int32_t)(oy + fpt_range(r, 0, 300));
            }
            break;
        case G_SLIVER: {
            double len = pow(2.0, urange(r, 3.0, 11.0)) * 256.0, a = urange(r, 0, 6.283185307179586);
            double tt = fpt_uniform(r);
            int32_t dx = (int32_t)(len * cos(a)), dy = (int32_t)(len * sin(a));
            long w = (long)fpt_range(r, 1, 600);   /* apex off the line, 1/256 px */
            ox = fpt_range(r, 2100 * 256L, (CLIP - 2100) * 256L);
            oy = fpt_range(r, 2100 * 256L, (CLIP - 2100) * 256L);
            vx[0] = (int32_t)(ox - dx / 2); vy[0] = (int32_t)(oy - dy / 2);
            vx[1] = vx[0] + dx; vy[1] = vy[0] + dy;
            vx[2] = vx[0] + (int32_t)lrint(tt * dx - w * sin(a));
            vy[2] = vy[0] + (int32_t)lrint(tt * dy + w * cos(a));
            break;
        }
        case G_THIN: {   /* |area2| tiny: P, P + k d, P + m d + e */
            int32_t dx = (int32_t)fpt_range(r, -300, 300), dy = (int32_t)fpt_range(r, -300, 300);
            long k = fpt_range(r, 1, 12), m = fpt_range(r, -3, 14);
            ox = fpt_range(r, 8000, (CLIP - 32) * 256L);
            oy = fpt_range(r, 8000, (CLIP - 32) * 256L);
            vx[0] = (int32_t)ox; vy[0] = (int32_t)oy;
            vx[1] = (int32_t)(ox + k * dx); vy[1] = (int32_t)(oy + k * dy);
            vx[2] = (int32_t)(ox + m * dx + fpt_range(r, -1, 1));
            vy[2] = (int32_t)(oy + m * dy + fpt_range(r, -1, 1));
            break;
        }
        case G_HUGE:
            s = 4096.0 * 256.0;
            ox = fpt_range(r, 256, (CLIP - 4097) * 256L);
            oy = fpt_range(r, 256, (CLIP - 4097) * 256L);
            vx[0] = (int32_t)ox; vy[0] = (int32_t)(oy + fpt_range(r, 0, 256 * 64));
            vx[1] = (int32_t)(ox + s); vy[1] = (int32_t)(oy + fpt_range(r, 0, 256 * 2048));
            vx[2] = (int32_t)(ox + fpt_range(r, 0, (long)s)); vy[2] = (int32_t)(oy + s);
            break;
        case G_SHALLOW: {  /* wide and low: long edges with |B/A| >> 1 */
            double wd = pow(2.0, urange(r, 4.0, 11.0)) * 256.0;
            double ht = urange(r, 1.5, 40.0) * 256.0;
            ox = fpt_range(r, 256, (long)((CLIP - 1) * 256.0 - wd));
            oy = fpt_range(r, 256, (long)((CLIP - 1) * 256.0 - ht));
            for (i = 0; i < 3; i++) {
                vx[i] = (int32_t)(ox + (long)(wd * fpt_uniform(r)));
                vy[i] = (int32_t)(oy + (long)(ht * fpt_uniform(r)));
            }
            if (fpt_range(r, 0, 1)) {  /* transpose: tall and narrow */
                for (i = 0; i < 3; i++) { int32_t tmp = vx[i]; vx[i] = vy[i]; vy[i] = tmp; }
            }
            break;
        }
        case G_AXIS: {  /* half-pixel lattice: axis-aligned edges on centres */
            long sx = fpt_range(r, 1, 64) * 128, sy = fpt_range(r, 1, 64) * 128;
            long dx = fpt_range(r, 1, 64) * 128;
            ox = fpt_range(r, 10, 4000) * 256L + 128 * fpt_range(r, 0, 1);
            oy = fpt_range(r, 10, 4000) * 256L + 128 * fpt_range(r, 0, 1);
            switch (fpt_range(r, 0, 7)) {
            case 0: vx[0] = (int32_t)ox; vy[0] = (int32_t)oy; vx[1] = (int32_t)(ox + sx); vy[1] = (int32_t)oy;
                    vx[2] = (int32_t)ox; vy[2] = (int32_t)(oy + sy); break;
            case 1: vx[0] = (int32_t)ox; vy[0] = (int32_t)oy; vx[1] = (int32_t)(ox + sx); vy[1] = (int32_t)(oy + sy);
                    vx[2] = (int32_t)ox; vy[2] = (int32_t)(oy + sy); break;
            case 2: vx[0] = (int32_t)ox; vy[0] = (int32_t)oy; vx[1] = (int32_t)(ox + sx); vy[1] = (int32_t)oy;
                    vx[2] = (int32_t)(ox + sx / 2 / 128 * 128); vy[2] = (int32_t)(oy + sy); break;
            case 3: vx[0] = (int32_t)ox; vy[0] = (int32_t)(oy + sy); vx[1] = (int32_t)(ox + sx / 2 / 128 * 128);
                    vy[1] = (int32_t)oy; vx[2] = (int32_t)(ox + sx); vy[2] = (int32_t)(oy + sy); break;
            /* obtuse, horizontal base, apex beyond one end of it */
            case 4: vx[0] = (int32_t)(ox - dx); vy[0] = (int32_t)(oy + sy); vx[1] = (int32_t)ox;
                    vy[1] = (int32_t)oy; vx[2] = (int32_t)(ox + sx); vy[2] = (int32_t)oy; break;
            case 5: vx[0] = (int32_t)(ox + sx + dx); vy[0] = (int32_t)(oy + sy); vx[1] = (int32_t)ox;
                    vy[1] = (int32_t)oy; vx[2] = (int32_t)(ox + sx); vy[2] = (int32_t)oy; break;
            case 6: vx[0] = (int32_t)(ox - dx); vy[0] = (int32_t)oy; vx[1] = (int32_t)(ox + sx);
                    vy[1] = (int32_t)(oy + sy); vx[2] = (int32_t)ox; vy[2] = (int32_t)(oy + sy); break;
            default: vx[0] = (int32_t)(ox + sx + dx); vy[0] = (int32_t)oy; vx[1] = (int32_t)(ox + sx);
                    vy[1] = (int32_t)(oy + sy); vx[2] = (int32_t)ox; vy[2] = (int32_t)(oy + sy); break;
            }
            break;
        }
        case G_NEGATIVE:  /* about the origin, some straddling [NG0, NG1]^2 */
            s = pow(2.0, urange(r, 0.0, 9.0)) * 256.0;
            ox = fpt_range(r, (NG0 - 100) * 256L, (NG1 + 100) * 256L - (long)s);
            oy = fpt_range(r, (NG0 - 100) * 256L, (NG1 + 100) * 256L - (long)s);
            for (i = 0; i < 3; i++) {
                vx[i] = (int32_t)(ox + (long)(s * fpt_uniform(r)));
                vy[i] = (int32_t)(oy + (long)(s * fpt_uniform(r)));
            }
            break;
        default: {  /* G_CLAMPED: straddles the clip rectangle [CL0, CL1]^2 */
            s = pow(2.0, urange(r, 3.0, 10.0)) * 256.0;
            ox = (fpt_range(r, 0, 1) ? CL0 : CL1) * 256L - (long)(s / 2);
            oy = fpt_range(r, CL0 * 256L - (long)s, CL1 * 256L);
            if (fpt_range(r, 0, 1)) { long tmp = ox; ox = oy; oy = tmp; }
            for (i = 0; i < 3; i++) {
                vx[i] = (int32_t)(ox + (long)(s * fpt_uniform(r)));
                vy[i] = (int32_t)(oy + (long)(s * fpt_uniform(r)));
            }
            break;
        }
        }
        if (fpt_range(r, 0, 1)) {   /* rotate the vertex order */
            int32_t tx = vx[0], ty = vy[0];
            vx[0] = vx[1]; vy[0] = vy[1]; vx[1] = vx[2]; vy[1] = vy[2]; vx[2] = tx; vy[2] = ty;
        }
        {
            int64_t a = area2(vx, vy);
            if (a == 0) continue;
            if (a < 0) {
                int32_t tx = vx[1], ty = vy[1];
                vx[1] = vx[2]; vy[1] = vy[2]; vx[2] = tx; vy[2] = ty;
            }
        }
        return;
    }
}

/* ---- the start-vertex rule, as documented in traverse.c -------------------- */

#define EXCEPTION_MIN_ROWS 8   /* FP_CWH_EXCEPTION_MIN_ROWS in traverse.c */

/* *far_ok: the end vertex is x-extreme (or the end is a horizontal edge),
 * so the far side never moves inwards (see the bound above). */
static void start_rule(const int32_t vx[3], const int32_t vy[3], int paper, int box_rows,
                       int *start, int *dy, int *far_ok)
{
    int top = 0, bot = 0, k;
    for (k = 1; k < 3; k++) {
        if (vy[k] > vy[top]) top = k;
        if (vy[k] < vy[bot]) bot = k;
    }
    *start = top; *dy = -1; *far_ok = 1;
    if (paper) {
        int a = (bot + 1) % 3, c = (bot + 2) % 3;
        int unique = vy[a] != vy[bot] && vy[c] != vy[bot];
        int lo = vx[a] < vx[c] ? vx[a] : vx[c], hi = vx[a] < vx[c] ? vx[c] : vx[a];
        if (unique && lo < vx[bot] && vx[bot] < hi) {
            if (box_rows >= EXCEPTION_MIN_ROWS) { *start = bot; *dy = 1; }
            else *far_ok = 0;
        }
    }
}

static int floor256(int32_t v) { return v >= 0 ? v / 256 : -((-v + 255) / 256); }

/* ---- per-triangle bounds --------------------------------------------------------- */

typedef struct rowiv { int64_t lo, hi; int empty, hfail; } rowiv;

static rowiv *g_iv;
static size_t g_iv_cap;

static int64_t max64(int64_t a, int64_t b) { return a > b ? a : b; }
static int64_t min64(int64_t a, int64_t b) { return a < b ? a : b; }

/* distance from x to [lo, hi] (lo <= hi) */
static int64_t dist_iv(int64_t x, int64_t lo, int64_t hi)
{
    return x < lo ? lo - x : (x > hi ? x - hi : 0);
}

/* Walk term W_i of the documented bound, for row i (traversal order), with
 * the previous row prev (NULL for row 0, then the start column c).  gap:
 * the CWH form (reference on the far end), else the shift form. */
static int64_t walk_term(const rowiv *prev, const rowiv *cur, int c, int gap)
{
    int64_t hl = min64(cur->lo, cur->hi), hh = max64(cur->lo, cur->hi);
    if (cur->hfail) return 1;
    if (!prev) return cur->empty ? 2 + dist_iv(c, hl, hh) : dist_iv(c, cur->lo, cur->hi);
    if (!prev->empty && !cur->empty) {
        if (gap) return max64(0, max64(cur->lo - prev->hi, prev->lo - cur->hi));
        return max64(0, max64(cur->lo - prev->lo, prev->hi - cur->hi));
    }
    {
        /* the reference anywhere in the previous hull (+-1 after a walk) */
        int64_t pl = min64(prev->lo, prev->hi), ph = max64(prev->lo, prev->hi);
        if (prev->empty) { pl--; ph++; }
        if (cur->empty) return 2 + max64(dist_iv(pl, hl, hh), dist_iv(ph, hl, hh));
        return max64(dist_iv(pl, cur->lo, cur->hi), dist_iv(ph, cur->lo, cur->hi));
    }
}

/* ---- statistics by size ------------------------------------------------------------- */

#define NSIZE 6
static const char *const size_names[NSIZE] = { "<2", "2-8", "8-32", "32-128", "128-512", ">=512" };
typedef struct bucket {
    long long tris, rows[3], covered, visited[3], outside[3], ref_out[3], ref_out_tris[3];
    long long pineda_over_cwh;   /* Pineda's visited_outside > B_cwh */
} bucket;
static bucket B[NSIZE];
static bucket Bg[16];        /* by generator */
static int g_gen;            /* generator of the current triangle */

typedef struct totals {
    long long tris, empty_box, cover_bad, box_bad, order_bad, term_bad, stat_bad;
    long long cwh_bound_bad, shift_bound_bad, tri_bound_bad, tri_bound_checked;
    long long pineda_over_cwh, pineda_over_tri, bf_checked, bf_bad, cwh_shift_form;
    long long sum_bound, sum_cwh_out;
    double worst_excess;  /* Pineda's outside / B_cwh */
    int32_t worst_vx[3], worst_vy[3];
    long long worst_out, worst_bound, worst_rows;
} totals;

static int size_class(const fp_tri *t)
{
    int w = t->x1 - t->x0 + 1, h = t->y1 - t->y0 + 1, m = w > h ? w : h;
    return m < 2 ? 0 : m < 8 ? 1 : m < 32 ? 2 : m < 128 ? 3 : m < 512 ? 4 : 5;
}

static int verbose;

static void run_triangle(fp_context *ctx, const int32_t vx[3], const int32_t vy[3],
                         int cx0, int cy0, int cx1, int cy1, totals *tot)
{
    fp_tri base, t;
    int ti, y, nrows, i, clamped;
    long long bf = 0;
    int64_t area;
    int sc;
    long long B_cwh = 0, out[3] = { 0, 0, 0 };
    int64_t smax = 0;
    int empty_rows = 0, after_empty = 0;
    unsigned B_rows_cwh = 0, B_rows_pineda = 0;

    tot->tris++;
    if (!fp_setup_edges(&base, vx, vy, cx0, cy0, cx1, cy1)) {
        /* no centre in the box: nothing may be covered */
        int xs = floor256(vx[0]) - 3, ys = floor256(vy[0]) - 3, x;
        tot->empty_box++;
        for (y = ys; y < ys + 7; y++)
            for (x = xs; x < xs + 7; x++)
                if (x >= cx0 && y >= cy0 && x <= cx1 && y <= cy1 && fpref_inside(vx, vy, x, y))
                    tot->cover_bad++;
        return;
    }
    base.span = rec_span;
    nrows = base.y1 - base.y0 + 1;
    area = (int64_t)(base.x1 - base.x0 + 1) * nrows;
    clamped = floor256(vx[0]) < cx0 || floor256(vx[1]) < cx0 || floor256(vx[2]) < cx0 ||
              floor256(vy[0]) < cy0 || floor256(vy[1]) < cy0 || floor256(vy[2]) < cy0 ||
              vx[0] / 256 > cx1 || vx[1] / 256 > cx1 || vx[2] / 256 > cx1 ||
              vy[0] / 256 > cy1 || vy[1] / 256 > cy1 || vy[2] / 256 > cy1;
    sc = size_class(&base);
    B[sc].tris++;
    Bg[g_gen].tris++;

    /* independent intervals of every row of the box */
    if ((size_t)nrows > g_iv_cap) {
        free(g_iv);
        g_iv = (rowiv *)malloc((size_t)nrows * sizeof *g_iv);
        g_iv_cap = (size_t)nrows;
    }
    for (y = base.y0; y <= base.y1; y++) {
        rowiv *v = &g_iv[y - base.y0];
        int64_t lo, hi;
        int hf;
        row_limits(vx, vy, y, &lo, &hi, &hf);
        v->hfail = hf;
        v->lo = max64(lo, base.x0);
        v->hi = min64(hi, base.x1);
        v->empty = hf || v->lo > v->hi;
        if (hf) {                /* excluded by a horizontal edge: the whole box */
            v->lo = base.x0;
            v->hi = base.x1;
        } else if (v->empty) {   /* hull of an empty row, within the box */
            v->lo = min64(max64(lo, base.x0), base.x1);
            v->hi = max64(min64(hi, base.x1), base.x0);
        }
        if (!v->empty) bf += v->hi - v->lo + 1;
    }
    /* the intervals against the pixel test: every pixel of small boxes,
     * the interval ends and their neighbours of large ones */
    if (area <= 4096) {
        int x;
        for (y = base.y0; y <= base.y1; y++)
            for (x = base.x0; x <= base.x1; x++) {
                const rowiv *v = &g_iv[y - base.y0];
                int in = !v->empty && x >= v->lo && x <= v->hi;
                tot->bf_checked++;
                if (in != fpref_inside(vx, vy, x, y)) tot->bf_bad++;
            }
    } else {
        for (y = base.y0; y <= base.y1; y++) {
            const rowiv *v = &g_iv[y - base.y0];
            int64_t xs[4];
            int q;
            if (v->empty) continue;
            xs[0] = v->lo - 1; xs[1] = v->lo; xs[2] = v->hi; xs[3] = v->hi + 1;
            for (q = 0; q < 4; q++) {
                int expect = q == 1 || q == 2;
                if (xs[q] < base.x0 || xs[q] > base.x1) continue;
                tot->bf_checked++;
                if (fpref_inside(vx, vy, (int)xs[q], y) != expect) tot->bf_bad++;
            }
        }
    }

    for (i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        int64_t A = (int64_t)vy[i] - vy[j], Bc = (int64_t)vx[j] - vx[i];
        if (A != 0) {
            int64_t s = (llabs(Bc) + llabs(A) - 1) / llabs(A);   /* ceil |B/A| */
            if (s > smax) smax = s;
        }
    }

    for (ti = 0; ti < 3; ti++) {
        int start, dy, ystart, c, first_nonempty = 0, any_nonempty = 0, k, bad = 0, far_ok = 1;
        const fp_triangle_stats *st = &t.st;
        t = base;
        rec_reset(&t);
        travs[ti](ctx, &t);

        /* P1, P2 */
        for (y = t.y0; y <= t.y1; y++) {
            const rowiv *v = &g_iv[y - t.y0];
            rowrec *r = &R.rows[y - t.y0];
            int n = r->n, a, b;
            long long len = 0;
            int64_t lo = INT64_MAX, hi = INT64_MIN;
            for (a = 0; a < n; a++) {
                len += r->hi[a] - r->lo[a] + 1;
                lo = min64(lo, r->lo[a]); hi = max64(hi, r->hi[a]);
                for (b = 0; b < a; b++)
                    if (r->lo[a] <= r->hi[b] && r->lo[b] <= r->hi[a]) bad = 1;  /* overlap */
            }
            if (v->empty) { if (n) bad = 1; }
            else if (!n || lo != v->lo || hi != v->hi || len != v->hi - v->lo + 1) bad = 1;
        }
        if (R.too_many) bad = 1;
        if (bad) {
            tot->cover_bad++;
            if (tot->cover_bad <= 5)
                fprintf(stderr, "%s: coverage differs: (%d,%d) (%d,%d) (%d,%d) clip %d..%d\n",
                        trav_names[ti], vx[0], vy[0], vx[1], vy[1], vx[2], vy[2], cx0, cx1);
        }
        if (R.outside_box) tot->box_bad++;
        if ((long long)st->covered != bf || st->visited - st->visited_outside != st->covered ||
            st->visited < st->covered) {
            tot->stat_bad++;
            if (tot->stat_bad <= 5)
                fprintf(stderr, "%s: stats: covered %u (brute force %lld) visited %u outside %u\n",
                        trav_names[ti], st->covered, bf, st->visited, st->visited_outside);
        }

        /* P3 */
        if (ti == 2) { dy = 1; ystart = t.y0; start = -1; c = t.x0; }
        else {
            start_rule(vx, vy, ti == 0, nrows, &start, &dy, &far_ok);
            ystart = dy < 0 ? t.y1 : t.y0;
            c = floor256(vx[start]);
            if (c < t.x0) c = t.x0;
            if (c > t.x1) c = t.x1;
        }
        for (k = 0; k < nrows; k++) {
            int yy = ystart + k * dy;
            if (!g_iv[yy - t.y0].empty) { first_nonempty = yy; any_nonempty = 1; break; }
        }
        if (any_nonempty) {
            int ok = R.nspans > 0 && R.first_y == first_nonempty && !R.order_bad &&
                     (R.dir == 0 || R.dir == dy);
            for (y = t.y0; y <= t.y1 && ok; y++)
                if (R.rows[y - t.y0].n > (ti == 2 ? 1 : 2)) ok = 0;
            if (!ok) {
                tot->order_bad++;
                if (tot->order_bad <= 5)
                    fprintf(stderr, "%s: order: first span row %d, expected %d (dy %d), "
                            "observed step %d, order errors %d: (%d,%d) (%d,%d) (%d,%d)\n",
                            trav_names[ti], R.nspans ? R.first_y : -1, first_nonempty, dy,
                            R.dir, R.order_bad, vx[0], vy[0], vx[1], vy[1], vx[2], vy[2]);
            }
        } else if (R.nspans) {
            tot->order_bad++;
            if (tot->order_bad <= 5)
                fprintf(stderr, "%s: %d spans on a triangle that covers nothing\n",
                        trav_names[ti], R.nspans);
        }

        /* P4 */
        if ((int64_t)st->visited > area || (int)st->rows > nrows || st->rows < 1 ||
            st->vertical_moves + 1 != st->rows || (ti == 2 && (int64_t)st->visited != area)) {
            tot->term_bad++;
            if (tot->term_bad <= 5)
                fprintf(stderr, "%s: visited %u of box %lld, rows %u of %d, vmoves %u\n",
                        trav_names[ti], st->visited, (long long)area, st->rows, nrows,
                        st->vertical_moves);
        }
        out[ti] = st->visited_outside;
        if (ti == 0) B_rows_cwh = st->rows;
        if (ti == 1) B_rows_pineda = st->rows;
        {
            bucket *bk[2];
            int q;
            bk[0] = &B[sc]; bk[1] = &Bg[g_gen];
            for (q = 0; q < 2; q++) {
                bk[q]->rows[ti] += st->rows;
                bk[q]->visited[ti] += st->visited;
                bk[q]->outside[ti] += st->visited_outside;
                bk[q]->ref_out[ti] += st->ref_outside;
                bk[q]->ref_out_tris[ti] += st->ref_outside > 0;
                if (ti == 0) bk[q]->covered += st->covered;
            }
        }

        /* P5: bounds over the rows this traversal processed */
        if (ti < 2) {
            long long bnd_gap = 0, bnd_shift = 0;
            const rowiv *prev = NULL;
            for (k = 0; k < (int)st->rows; k++) {
                const rowiv *cur = &g_iv[ystart + k * dy - t.y0];
                bnd_gap += 3 + walk_term(prev, cur, c, far_ok);
                bnd_shift += 3 + walk_term(prev, cur, c, 0);
                if (ti == 0) {
                    if (cur->empty) empty_rows++;
                    else if (prev && prev->empty) after_empty++;
                }
                prev = cur;
            }
            if (ti == 0) {
                B_cwh = bnd_gap;
                tot->sum_bound += bnd_gap;
                tot->sum_cwh_out += st->visited_outside;
                if (!far_ok) tot->cwh_shift_form++;
                if ((long long)st->visited_outside > bnd_gap) {
                    tot->cwh_bound_bad++;
                    if (tot->cwh_bound_bad <= 5)
                        fprintf(stderr, "cwh: %u outside visits > bound %lld (%u rows): "
                                "(%d,%d) (%d,%d) (%d,%d) clip %d..%d\n", st->visited_outside,
                                bnd_gap, st->rows, vx[0], vy[0], vx[1], vy[1], vx[2], vy[2],
                                cx0, cx1);
                }
            }
            if ((long long)st->visited_outside > bnd_shift) {
                tot->shift_bound_bad++;
                if (tot->shift_bound_bad <= 5)
                    fprintf(stderr, "%s: %u outside visits > shift bound %lld (%u rows): "
                            "(%d,%d) (%d,%d) (%d,%d)\n", trav_names[ti], st->visited_outside,
                            bnd_shift, st->rows, vx[0], vy[0], vx[1], vy[1], vx[2], vy[2]);
            }
        }
    }

    /* per-triangle form for CWH: rows * (3 + max ceil|B/A|) + 1, plus 2 per
     * empty row and 1 per row after one; boxes that are not clamped */
    if (!clamped) {
        long long rows = (long long)B_rows_cwh;
        long long tb = rows * (3 + (long long)smax) + 1 + 2 * empty_rows + after_empty;
        tot->tri_bound_checked++;
        if (out[0] > tb) {
            tot->tri_bound_bad++;
            if (tot->tri_bound_bad <= 5)
                fprintf(stderr, "cwh: %lld outside visits > rows %lld * (3 + %lld) + 1 + %d: "
                        "(%d,%d) (%d,%d) (%d,%d)\n", out[0], rows, (long long)smax,
                        2 * empty_rows + after_empty, vx[0], vy[0], vx[1], vy[1], vx[2], vy[2]);
        }
        if (out[1] > tb) tot->pineda_over_tri++;
    }
    if (out[1] > B_cwh) {
        double ex = (double)out[1] / (double)B_cwh;
        tot->pineda_over_cwh++;
        B[sc].pineda_over_cwh++;
        Bg[g_gen].pineda_over_cwh++;
        if (ex > tot->worst_excess) {
            tot->worst_excess = ex;
            memcpy(tot->worst_vx, vx, sizeof tot->worst_vx);
            memcpy(tot->worst_vy, vy, sizeof tot->worst_vy);
            tot->worst_out = out[1]; tot->worst_bound = B_cwh; tot->worst_rows = B_rows_pineda;
        }
        if (verbose && ex > 2.0)
            printf("pineda %lld outside > B_cwh %lld (cwh %lld): (%d,%d) (%d,%d) (%d,%d)\n",
                   out[1], B_cwh, out[0], vx[0], vy[0], vx[1], vy[1], vx[2], vy[2]);
    }
}

/* ---- fixed cases ------------------------------------------------------------------ */

/* A wide, low triangle whose top vertex ends a shallow edge (8.25 pixels
 * per row): Pineda's reference line leaves through that edge at once and
 * walks its shift on each of the 40 rows (366 outside visits); CWH moves
 * the reference to the far (left) end of each row and stays inside (87). */
static void fixed_shallow(fp_context *ctx, totals *tot)
{
    int32_t vx[3] = { 420 * 256 + 18, 100 * 256 + 77, 90 * 256 + 26 };
    int32_t vy[3] = { 140 * 256 + 41, 130 * 256 + 102, 100 * 256 + 51 };
    long long before = tot->pineda_over_cwh;
    run_triangle(ctx, vx, vy, 0, 0, CLIP, CLIP, tot);
    FPT_CHECK(tot->pineda_over_cwh == before + 1,
              "the shallow fixed triangle: Pineda's within the CWH bound");
}

static void report(const char *what, const bucket *bk, const char *const *names, int n)
{
    int i;
    printf("by %s: cwh / pineda / bbox (ref_outside: cwh / pineda)\n", what);
    printf("%-16s %7s %10s | %-17s | %-19s | %-15s | %-15s | %s\n", what, "tris", "covered",
           "visited/covered", "outside per row", "ref_outside/tri", "ref_outside/row",
           "pineda>B_cwh");
    for (i = 0; i < n; i++) {
        const bucket *b = &bk[i];
        char c1[64], c2[64], c3[64], c4[64];
        if (!b->tris) continue;
        snprintf(c1, sizeof c1, "%.2f %.2f %.2f",
                 b->covered ? (double)b->visited[0] / b->covered : 0.0,
                 b->covered ? (double)b->visited[1] / b->covered : 0.0,
                 b->covered ? (double)b->visited[2] / b->covered : 0.0);
        snprintf(c2, sizeof c2, "%.2f %.2f %.2f", (double)b->outside[0] / b->rows[0],
                 (double)b->outside[1] / b->rows[1], (double)b->outside[2] / b->rows[2]);
        snprintf(c3, sizeof c3, "%.2f %.2f", (double)b->ref_out[0] / b->tris,
                 (double)b->ref_out[1] / b->tris);
        snprintf(c4, sizeof c4, "%.3f %.3f", (double)b->ref_out[0] / b->rows[0],
                 (double)b->ref_out[1] / b->rows[1]);
        printf("%-16s %7lld %10lld | %-17s | %-19s | %-15s | %-15s | %lld\n", names[i],
               b->tris, b->covered, c1, c2, c3, c4, b->pineda_over_cwh);
    }
}

int main(void)
{
    fp_enum err = 0;
    fp_context *ctx = fp_context_create(NULL, 16, 16, 0, &err);
    fpt_rng rng = { 0x7a3c5e9b1d2f4861ULL };
    totals tot;
    int g, n, sc, ti;
    const char *v = getenv("FPT_VERBOSE"), *seed = getenv("FPT_SEED");
    verbose = v && v[0] == '1';
    if (seed && seed[0]) rng.s = (strtoull(seed, NULL, 0) + 1) * 0x9E3779B97F4A7C15ULL;
    FPT_CHECK(ctx != NULL, "fp_context_create failed: 0x%x", err);
    if (!ctx) return fpt_finish("test_traversal_props");
    memset(&tot, 0, sizeof tot);

    for (g = 0; g < G_COUNT; g++) {
        long long t0 = tot.tris;
        long ng = fpt_scaled(gen_count[g], 1);
        for (n = 0; n < ng; n++) {
            int32_t vx[3], vy[3];
            gen_triangle(&rng, g, vx, vy);
            g_gen = g;
            if (g == G_CLAMPED) run_triangle(ctx, vx, vy, CL0, CL0, CL1, CL1, &tot);
            else if (g == G_NEGATIVE) run_triangle(ctx, vx, vy, NG0, NG0, NG1, NG1, &tot);
            else run_triangle(ctx, vx, vy, 0, 0, CLIP, CLIP, &tot);
        }
        printf("%-16s %lld triangles\n", gen_names[g], tot.tris - t0);
    }
    g_gen = G_COUNT;
    fixed_shallow(ctx, &tot);

    FPT_CHECK(tot.bf_bad == 0, "%lld of %lld interval checks disagree with the pixel test",
              tot.bf_bad, tot.bf_checked);
    FPT_CHECK(tot.cover_bad == 0, "%lld traversals deliver other pixels than the brute force",
              tot.cover_bad);
    FPT_CHECK(tot.box_bad == 0, "%lld traversals deliver pixels outside the box", tot.box_bad);
    FPT_CHECK(tot.stat_bad == 0, "%lld traversals with inconsistent covered/visited",
              tot.stat_bad);
    FPT_CHECK(tot.order_bad == 0, "%lld traversals break the start-vertex rule / row order",
              tot.order_bad);
    FPT_CHECK(tot.term_bad == 0, "%lld traversals exceed the box or miscount rows", tot.term_bad);
    FPT_CHECK(tot.cwh_bound_bad == 0, "%lld CWH traversals exceed the outside-visit bound",
              tot.cwh_bound_bad);
    FPT_CHECK(tot.shift_bound_bad == 0, "%lld traversals exceed the shift bound",
              tot.shift_bound_bad);
    FPT_CHECK(tot.tri_bound_bad == 0, "%lld of %lld CWH traversals exceed rows*(3+ceil|B/A|)+1",
              tot.tri_bound_bad, tot.tri_bound_checked);
    FPT_CHECK(tot.pineda_over_cwh > 0, "no triangle where Pineda's exceeds the CWH bound");

    printf("\n%lld triangles (%lld with no centre in the box); %lld interval checks\n",
           tot.tris, tot.empty_box, tot.bf_checked);
    printf("Pineda's outside visits exceed the CWH bound on %lld triangles (worst %.2fx: "
           "%lld > %lld over %lld rows, (%d,%d) (%d,%d) (%d,%d) in 1/256 px)\n",
           tot.pineda_over_cwh, tot.worst_excess, tot.worst_out, tot.worst_bound,
           tot.worst_rows, tot.worst_vx[0], tot.worst_vy[0], tot.worst_vx[1],
           tot.worst_vy[1], tot.worst_vx[2], tot.worst_vy[2]);
    printf("Pineda's exceed the per-triangle form rows*(3+ceil|B/A|)+1 on %lld of %lld "
           "(CWH: %lld)\n\n", tot.pineda_over_tri, tot.tri_bound_checked, tot.tri_bound_bad);

    printf("CWH outside visits: %lld, %.1f%% of the summed bound (%lld); the shift form "
           "was used on %lld short triangles without the start exception\n\n",
           tot.sum_cwh_out, tot.sum_bound ? 100.0 * tot.sum_cwh_out / tot.sum_bound : 0.0,
           tot.sum_bound, tot.cwh_shift_form);
    report("size", B, size_names, NSIZE);
    printf("\n");
    report("generator", Bg, gen_names, G_COUNT);
    for (ti = 0; ti < 2; ti++) {
        long long tr = 0, tw = 0;
        for (sc = 0; sc < NSIZE; sc++) { tr += B[sc].ref_out_tris[ti]; tw += B[sc].tris; }
        printf("%s: the reference left the triangle on some row in %lld of %lld triangles\n",
               trav_names[ti], tr, tw);
    }
    free(R.rows);
    free(g_iv);
    fp_context_destroy(ctx);
    return fpt_finish("test_traversal_props");
}
