/*
 * traverse.c - the paper's triangle traversal (Section III), Pineda's as the
 * paper describes it (Section II), and a bounding-box traversal.
 *
 * The paper's traversal, with the points it leaves open settled:
 *
 *  Start vertex.  The vertex of largest y; the traversal moves down (-y).
 *    If the vertex of smallest y is unique and has the middle x of the three
 *    (strictly between the others), start there and move up (+y) instead,
 *    so the end vertex is always x-extreme.  (A horizontal bottom edge has
 *    no single end vertex to converge to: no exception.)  The exception
 *    serves convergence over many rows; on a triangle of fewer than
 *    FP_CWH_EXCEPTION_MIN_ROWS rows it only moves the start to a column the
 *    first row often misses, so it is not applied there.  Measured (random
 *    triangles 3-8 px across): with the exception on every triangle the
 *    paper's traversal visits 0.35-0.5% more positions than Pineda's, all
 *    of the excess on bottom-start triangles; with the 8-row threshold it
 *    is within 0.1% on such tiny triangles and ahead on every shared mesh
 *    at 1024^2 and 2048^2.  Ties in y for the top vertex take the lower
 *    vertex index.
 *    The reference starts in the start vertex's pixel column, clamped to the
 *    bounding box, on the first row of pixel centres inside the triangle's
 *    y-range (the bounding box's top or bottom row).
 *
 *  Scanline interpolation.  From the reference, step +x one pixel at a time
 *    until the boundary checking unit says outside (or the bounding box
 *    ends), then -x likewise.  The first outside position on each side is
 *    a visit outside the triangle: at most two per row, plus those below.
 *
 *  Vertical move with the direction determinator.  Before moving to the
 *    next row the boundary unit checks the candidate X_ref +- dX_y.  When it
 *    is outside, the edge(s) with negative function decide the direction:
 *    an edge E = A x + B y + C grows along sign(A), so the reference first
 *    moves horizontally to the last pixel of the current row on that side
 *    (the paper's "horizontal move"), then vertically.  This is the paper's
 *    slope rule (moving -y: slope > 0 -> -x, slope < 0 -> +x; moving +y the
 *    reverse) written without dividing: for an inside-positive edge sign(A)
 *    equals both.  A vertical edge (B = 0) has a definite A and is no
 *    special case; a horizontal edge (A = 0) that is negative and falls
 *    further behind with each row means the traversal has passed the end
 *    side: it terminates.  One not reached yet (the first row lies on an
 *    excluded horizontal edge) only makes that row empty.  Two
 *    negative edges agreeing in sign(A) give that direction; disagreeing,
 *    no horizontal move (the next row is empty at that column).
 *
 *  Reference outside.  Near the end vertex (and near the start vertex, whose
 *    pixel column need not contain a covered centre) the reference can be
 *    outside, as the paper's caveat says.  Then the determinator walks along
 *    the row, one visit per position, until a centre is inside (the new
 *    reference) or the row is proven empty: an edge with the opposite sign
 *    of A turns negative, or the walk reaches the bounding box or a position
 *    already known to be outside.  The reference stays where the walk
 *    stopped (next to the edge), so on a sliver whose rows hold no centre
 *    the next row's walk starts there, not back at the start column.
 *    Counted as ref_outside.
 *
 *  Termination.  After the row of the last pixel centre in the triangle's
 *    y-range (the end row of the bounding box), or earlier when a
 *    horizontal edge is passed.  Every loop is bounded by the bounding box.
 *
 * Order within a row: the reference's check (or walk), then the candidate
 * for the next row, then the scanline, first away from the side the
 * determinator chose and then towards it, so that X ends next to the pixel
 * the horizontal move makes the new X_ref (the register-level model,
 * pipeline.c, repeats exactly these operations on the paper's X_ref and X
 * registers; here only the edge functions follow the reference, and each
 * row's covered run goes to the span function as one span in +x, with the
 * attribute registers moved to its first pixel: see fp_walk; or, when the
 * span function has a batch form, fp_tri.runs, the runs of up to
 * FP_WALK_RUNS rows go to it in one call, and it makes the registers).
 *
 * Positions known to be outside are not evaluated twice: a candidate that
 * failed bounds the scan of the next row, and a walk bounds the scan behind
 * it.  So every covered pixel is visited exactly once.
 *
 * Pineda's traversal is the same machine without the start-vertex rule
 * (always from the top vertex, moving down) and without horizontal moves:
 * the reference line goes straight down and, when it leaves the triangle,
 * walks back along the row to the edge (the "staircase"), visiting the
 * positions in between outside the triangle.
 */
#include "context.h"
#include "traverse.h"
#include "boundary.h"
#include "pipeline.h"

#define FP_CWH_EXCEPTION_MIN_ROWS 8

/* The traversal's state.  The boundary checking unit's registers E1..E3
 * are at the reference (xr, y) and move as the paper's X_ref does.  The
 * attribute registers of a run of covered pixels are made at its first
 * pixel, equal bit for bit to what the paper's scanline steps reach there
 * (interp.h): linear ones (Z, colours, normals, ...) in closed form from
 * the local origin (fp_lin_at: two products, cheaper than keeping them
 * stepped), the quadratics' F, dF_x, dF_y from the row's anchor at column
 * ox (u = 0), which moves only with the vertical moves (fp_quad_step_y),
 * by fp_quad_move_x.  The cycle model (pipeline.c) keeps the paper's full
 * X_ref and X register set. */
typedef struct fp_walk {
    fp_context *ctx;
    fp_tri *t;
    fp_triangle_stats cnt;     /* the traversal's counts, in the walk (a local:
                                  not reloaded around the span calls), added
                                  to t->st at the end (walk_end) */
    fp_pipeline *pm;           /* NULL: the cycle model is off (a constant in
                                  traverse_ref's instantiation without it) */
    fp_edges E;                /* at (xr, y) */
    int xr, y, dy;
    int ystart;                /* the first row */
    int lim_lo, lim_hi;        /* known-outside bounds of the row */
    int steps;                 /* fp_scan_steps */
    fp_reg *qf, *qx, *qy;      /* the quadratics at (ox, y), in an fp_walkq
                                  beside the walk, so that the walk's scalars
                                  can live in registers */
    fp_span *s;                /* the span handed on, in the fp_walkq: its
                                  increments (dz, dlin, qdd) and direction are
                                  the triangle's, set once by walk_init (no
                                  span function writes them), the rest per
                                  span by emit_span */
    fp_run *runs;              /* batch: the runs held (in the fp_walkq) */
    int nruns;
} fp_walk;

/* Runs held for a batch span function (fp_tri.runs) before it is called:
 * a triangle of the shared meshes has a few rows, a larger one hands its
 * rows on in groups of this many. */
#define FP_WALK_RUNS 32

typedef struct fp_walkq {
    fp_reg qf[FP_MAX_QUAD], qx[FP_MAX_QUAD], qy[FP_MAX_QUAD];
    fp_span s;
    fp_run runs[FP_WALK_RUNS];
    fp_gather g;               /* pixels the span function queued (tri.h) */
} fp_walkq;

#if defined(__GNUC__)
#define FP_TRAV_INLINE inline __attribute__((always_inline))
#else
#define FP_TRAV_INLINE inline
#endif

/* The span handed on and the quadratics at (ox, y) (for each row to the
 * span function; a batch span function's triangle is linear). */
static FP_TRAV_INLINE void walk_init_span(fp_walk *w, fp_walkq *q, fp_context *ctx, fp_tri *t,
                                          int y, const int batch)
{
    int64_t v = y - t->oy;
    int k;
    w->qf = q->qf; w->qx = q->qx; w->qy = q->qy;
    w->s = &q->s;
    q->s.gather = &q->g;
    q->g.n = 0;
    w->ctx = ctx; w->t = t;
    if (!batch) {
        q->s.dir = 1;
        q->s.dz = t->z.dx;
        for (k = 0; k + 1 < t->nlin; k += 2) {
            q->s.dlin[k] = t->lin[k].dx;
            q->s.dlin[k + 1] = t->lin[k + 1].dx;
        }
        if (k < t->nlin) q->s.dlin[k] = t->lin[k].dx;
        for (k = 0; k < t->nquad; k++) q->s.qdd[k] = t->quad[k].fxx;
        for (k = 0; k < t->nquad; k++)
            fp_quad_at(&t->quad[k], 0, v, &w->qf[k], &w->qx[k], &w->qy[k]);
    }
}

/* The start: edge functions at (xr, y), quadratics at (ox, y). */
static FP_TRAV_INLINE void walk_init(fp_walk *w, fp_walkq *q, fp_context *ctx, fp_tri *t,
                                     int xr, int y, int dy, int model, const int batch)
{
    int64_t u = xr - t->ox, v = y - t->oy;
    int k;
    walk_init_span(w, q, ctx, t, y, batch);
    w->runs = q->runs;
    w->nruns = 0;
    w->pm = model ? ctx->pm : NULL;
    w->cnt.covered = w->cnt.visited = w->cnt.visited_outside = w->cnt.rows = 0;
    w->cnt.vertical_moves = w->cnt.horizontal_moves = w->cnt.ref_outside = 0;
    w->xr = xr; w->y = y; w->dy = dy;
    w->ystart = y;
    w->lim_lo = t->x0 - 1;
    w->lim_hi = t->x1 + 1;
    w->steps = fp_scan_steps;
    for (k = 0; k < 3; k++) w->E.e[k] = t->e[k] + u * t->ex[k] + v * t->ey[k];
    if (w->pm) fp_pm_begin(w->pm, t, xr, y);
}

/* The end: the queued pixels drawn (fp_gather), the counts into t->st,
 * then the model's drain.  Without the
 * model three counts are not kept but derived here: every row but the
 * last ends with a vertical move, so there were |y - ystart| of them and
 * one more row; and a position found inside is a covered pixel (the
 * reference's, the candidate's, which is the next row's reference, and a
 * scan's or a walk's steps inside all lie in their row's run), visited
 * once, so the visits are the covered pixels and the ones outside. */
static FP_TRAV_INLINE void walk_end(fp_walk *w, const int model)
{
    fp_triangle_stats *st = &w->t->st;
    fp_gather_drain(w->t, w->s->gather);
    if (!model) {
        w->cnt.vertical_moves = (uint32_t)((w->y - w->ystart) * w->dy);
        w->cnt.rows = w->cnt.vertical_moves + 1;
        w->cnt.visited = w->cnt.covered + w->cnt.visited_outside;
    }
    st->covered += w->cnt.covered;
    st->visited += w->cnt.visited;
    st->visited_outside += w->cnt.visited_outside;
    st->rows += w->cnt.rows;
    st->vertical_moves += w->cnt.vertical_moves;
    st->horizontal_moves += w->cnt.horizontal_moves;
    st->ref_outside += w->cnt.ref_outside;
    if (model && w->pm) fp_pm_end(w->pm, st);
}

/* The boundary check of one position, counted as a visit (without the
 * model only the visits outside: walk_end). */
static FP_TRAV_INLINE int visit(fp_walk *w, const fp_edges *E, const int model)
{
    int in = fp_bc_inside(E);
    if (model) w->cnt.visited++;
    if (!in) w->cnt.visited_outside++;
    return in;
}

/* Scanline step: X = X +- dX_x, and its boundary check. */
static FP_TRAV_INLINE int step_visit(fp_walk *w, fp_edges *E, int dir, const int model)
{
    int in;
    fp_bc_step_x(E, w->t->ex, dir);
    in = visit(w, E, model);
    if (model && w->pm) fp_pm_step(w->pm, dir, in);
    return in;
}

/* Horizontal move: X_ref = X of the pixel at x. */
static FP_TRAV_INLINE void hmove(fp_walk *w, int x, const int model)
{
    fp_bc_step_x(&w->E, w->t->ex, x - w->xr);
    w->xr = x;
    w->cnt.horizontal_moves++;
    if (model && w->pm) fp_pm_hmove(w->pm, x);
}

/* Vertical move: X_ref = X_ref +- dX_y (eq. 4/5 in y).  vmove_dir is
 * inlined with a constant dy, so its loops carry no branch. */
static FP_TRAV_INLINE void vmove_dir(fp_walk *w, int dy, const int model, const int batch)
{
    const fp_tri *t = w->t;
    int k;
    fp_bc_step_y(&w->E, t->ey, dy);
    if (!batch)   /* no quadratics (walk_init) */
        for (k = 0; k < t->nquad; k++)
            fp_quad_step_y(&w->qf[k], &w->qx[k], &w->qy[k], &t->quad[k], dy);
    w->y += dy;
    if (model) w->cnt.vertical_moves++;   /* else walk_end */
    if (model && w->pm) fp_pm_vmove(w->pm, dy);
}

static FP_TRAV_INLINE void vmove(fp_walk *w, const int model, const int batch)
{
    if (w->dy > 0) vmove_dir(w, 1, model, batch); else vmove_dir(w, -1, model, batch);
}

/* Hand the n covered pixels of row y from x on (in +x) to the span
 * function, with the registers at x (the quadratics' anchor at row y). */
static FP_TRAV_INLINE void emit_span_at(fp_walk *w, int x, int y, int n)
{
    fp_tri *t = w->t;
    fp_span *s = w->s;
    int64_t u = x - t->ox, v = y - t->oy;
    int k;
    s->x = x; s->y = y; s->n = n;
    s->z = fp_lin_at(&t->z, u, v);
    for (k = 0; k + 1 < t->nlin; k += 2) {   /* two a step: half the loop's count */
        s->lin[k] = fp_lin_at(&t->lin[k], u, v);
        s->lin[k + 1] = fp_lin_at(&t->lin[k + 1], u, v);
    }
    if (k < t->nlin) s->lin[k] = fp_lin_at(&t->lin[k], u, v);
    for (k = 0; k < t->nquad; k++) {
        fp_reg f = w->qf[k], fx = w->qx[k], fy = w->qy[k];
        fp_quad_move_x(&f, &fx, &fy, &t->quad[k], u);
        s->qf[k] = f;
        s->qd[k] = fp_quad_span_d(fx, &t->quad[k], 1);
    }
    t->span(&w->ctx->fb, t, s);
}

/* The same on the walk's row, counted as covered. */
static FP_TRAV_INLINE void emit_span(fp_walk *w, int x, int n)
{
    w->cnt.covered += (uint32_t)n;
    emit_span_at(w, x, w->y, n);
}

/* The runs held so far to the batch span function. */
static FP_TRAV_INLINE void flush_runs(fp_walk *w)
{
    if (w->nruns) w->t->runs(&w->ctx->fb, w->t, w->runs, w->nruns);
    w->nruns = 0;
}

/* The n covered pixels of the row from x on: to the span function now,
 * or (batch) held for the batch span function, which makes the registers
 * itself. */
static FP_TRAV_INLINE void emit_run(fp_walk *w, int x, int n, const int batch)
{
    if (batch) {
        fp_run *r = &w->runs[w->nruns++];
        w->cnt.covered += (uint32_t)n;
        r->x = x; r->y = w->y; r->n = n;
        if (w->nruns == FP_WALK_RUNS) flush_runs(w);
    } else {
        emit_span(w, x, n);
    }
}

/* Direction determinator (paper Fig. 6), for a traversal moving dy. */
enum { DIR_NONE = 0, DIR_END = 2 };
/* Edge k of the determinator, in the order of the paper's checks: 0 to
 * go on to the next edge, else the result plus one. */
static FP_TRAV_INLINE int det_edge(const fp_tri *t, const fp_edges *E, const int k, int dy,
                                   int *d)
{
    int s;
    if (E->e[k] >= 0) return 0;
    if (t->ex[k] == 0) {
        /* horizontal edge: passed (it only gets more negative) -> end;
         * not reached yet (a start row on an excluded edge) -> this
         * row is empty */
        if ((t->ey[k] > 0) != (dy > 0)) return DIR_END + 1;
        return DIR_NONE + 1;
    }
    s = t->ex[k] > 0 ? 1 : -1;
    if (*d == DIR_NONE) *d = s;
    else if (*d != s) return DIR_NONE + 1;      /* outside on both sides */
    return 0;
}

/* The three edges written out (a loop's counter costs as much as a check). */
static FP_TRAV_INLINE int determinator(const fp_tri *t, const fp_edges *E, int dy)
{
    int d = DIR_NONE, r;
    if ((r = det_edge(t, E, 0, dy, &d)) != 0) return r - 1;
    if ((r = det_edge(t, E, 1, dy, &d)) != 0) return r - 1;
    if ((r = det_edge(t, E, 2, dy, &d)) != 0) return r - 1;
    return d;
}

/* Reference outside: walk along the row with the determinator.  Returns 1
 * when a centre inside was found (the new reference), 0 when the row is
 * empty, -1 when the traversal has passed the end. */
static FP_TRAV_INLINE int walk_row(fp_walk *w, const int model, const int dy)
{
    const fp_tri *t = w->t;
    int x = w->xr, dw = determinator(t, &w->E, dy), row = 0;
    fp_edges E = w->E;
    w->cnt.ref_outside++;
    if (dw == DIR_END) return -1;
    while (dw != DIR_NONE) {
        int d2;
        if (x + dw <= w->lim_lo || x + dw >= w->lim_hi) break;   /* known outside */
        x += dw;
        if (step_visit(w, &E, dw, model)) { row = 1; break; }
        d2 = determinator(t, &E, dy);
        if (d2 == DIR_END) return -1;
        if (d2 != dw) break;
    }
    if (row) {
        if (dw > 0) w->lim_lo = x - 1; else w->lim_hi = x + 1;
    }
    /* the reference follows the walk (the staircase along the edge), also
     * when the row proved empty */
    if (x != w->xr) hmove(w, x, model);
    return row;
}

/* Scanline interpolation from the reference in dir up to the row's
 * known-outside bound: X = X_ref, then X = X +- dX_x while inside.
 * Returns the last pixel inside.
 *
 * With the cycle model on, every step goes through step_visit, which the
 * model follows.  Otherwise the run is measured on local registers and
 * counted once: the positions a scan checks are the covered ones it steps
 * onto plus, unless the known-outside bound ends it, the first one outside,
 * so visited grows by steps + out and visited_outside by out, the counts of
 * one visit() per position.  After fp_scan_steps steps the rest of the run
 * is found by division instead: an edge E >= 0 that falls by -d per step
 * stays >= 0 for exactly floor(E / -d) more steps (exact integers), so the
 * last pixel, and the counts, are the ones stepping would reach
 * (tests/unit/test_scan.c compares both on random triangles). */
int fp_scan_steps = 8;

static int scan_model(fp_walk *w, int dir)
{
    fp_edges E = w->E;
    int x = w->xr;
    fp_pm_scan(w->pm);
    while ((dir > 0 ? x + 1 < w->lim_hi : x - 1 > w->lim_lo) && step_visit(w, &E, dir, 1))
        x += dir;
    return x;
}

static FP_TRAV_INLINE int scan(fp_walk *w, int dir, const int model)
{
    const int64_t *ex = w->t->ex;
    int64_t e0 = w->E.e[0], e1 = w->E.e[1], e2 = w->E.e[2];
    const int64_t d0 = dir > 0 ? ex[0] : -ex[0], d1 = dir > 0 ? ex[1] : -ex[1],
                  d2 = dir > 0 ? ex[2] : -ex[2];
    const int room = dir > 0 ? w->lim_hi - 1 - w->xr : w->xr - 1 - w->lim_lo;
    const int steps = room < w->steps ? room : w->steps;
    int n = 0, out = 0;
    if (model && w->pm) return scan_model(w, dir);
    while (n < steps) {
        e0 += d0; e1 += d1; e2 += d2;
        if ((e0 | e1 | e2) < 0) { out = 1; break; }
        n++;
    }
    if (!out && n < room) {
        /* the rest by division: room - n more steps at most */
        int64_t m = room - n;
        if (d0 < 0 && e0 / -d0 < m) m = e0 / -d0;
        if (d1 < 0 && e1 / -d1 < m) m = e1 / -d1;
        if (d2 < 0 && e2 / -d2 < m) m = e2 / -d2;
        out = m < room - n;
        n += (int)m;
    }
    if (model) w->cnt.visited += (uint32_t)(n + out);   /* else walk_end */
    w->cnt.visited_outside += (uint32_t)out;
    return w->xr + dir * n;
}

/* The start-vertex rule (see the top of this file): the reference column
 * and the direction; the first row is the box's top or bottom. */
static FP_TRAV_INLINE int start_column(const fp_tri *t, int paper, int *dy)
{
    int top = 0, bot = 0, start, k, xr;
    for (k = 1; k < 3; k++) {
        if (t->vy[k] > t->vy[top]) top = k;
        if (t->vy[k] < t->vy[bot]) bot = k;
    }
    start = top; *dy = -1;
    if (paper && t->y1 - t->y0 + 1 >= FP_CWH_EXCEPTION_MIN_ROWS) {
        int o1 = (bot + 1) % 3, o2 = (bot + 2) % 3;
        int32_t xb = t->vx[bot], xa = t->vx[o1], xc = t->vx[o2];
        int unique = t->vy[o1] != t->vy[bot] && t->vy[o2] != t->vy[bot];
        if (unique && ((xa < xb && xb < xc) || (xc < xb && xb < xa))) { start = bot; *dy = 1; }
    }
    xr = (int)fp_floor_div256(t->vx[start]);
    if (xr < t->x0) xr = t->x0;
    if (xr > t->x1) xr = t->x1;
    return xr;
}

/* The traversal from column xr of the first row in direction dy, a
 * constant in each instantiation (traverse_ref): with the cycle model
 * (model = 1); traverse_fast below does the same without it. */
static FP_TRAV_INLINE void traverse_dir(fp_context *ctx, fp_tri *t, int xr, const int dy,
                                        const int paper, const int model, const int batch)
{
    fp_walk w;
    fp_walkq q;
    const int yend = dy < 0 ? t->y0 : t->y1;
    int known = 0, known_in = 0;           /* reference already checked? */
    const int box_lo = t->x0 - 1, box_hi = t->x1 + 1;   /* a row's bounds */

    walk_init(&w, &q, ctx, t, xr, dy < 0 ? t->y1 : t->y0, dy, model, batch);
    for (;;) {
        int in, row = 1, next = w.y != yend, cand_in = 0, d = DIR_NONE, sl = 0, sr = 0;
        if (model) w.cnt.rows++;   /* else walk_end */
        if (model && w.pm) fp_pm_row(w.pm);
        in = known ? known_in : visit(&w, &w.E, model);
        if (model && w.pm) fp_pm_ref(w.pm, in, !known);
        if (!in && (row = walk_row(&w, model, dy)) < 0) break;
        if (next) {
            /* candidate for the next row, checked before the scanline so
             * that the scan ends on the side the reference will move to */
            fp_edges C = w.E;
            fp_bc_step_y(&C, t->ey, dy);
            cand_in = visit(&w, &C, model);
            if (model && w.pm) fp_pm_candidate(w.pm);
            if (!cand_in) d = determinator(t, &C, dy);
        }
        if (row) {
            if (model && w.pm) {   /* away from the move first, as the model steps */
                if (d > 0) { sl = scan(&w, -1, model); sr = scan(&w, 1, model); }
                else { sr = scan(&w, 1, model); sl = scan(&w, -1, model); }
            } else {               /* the scans share nothing: any order */
                sl = scan(&w, -1, model);
                sr = scan(&w, 1, model);
            }
            emit_run(&w, sl, sr - sl + 1, batch);
        }
        if (!next) break;

        /* horizontal move (the paper's traversal only), vertical move */
        w.lim_lo = box_lo;
        w.lim_hi = box_hi;
        known = 1; known_in = cand_in;
        if (!cand_in) {
            int target = d > 0 ? sr : sl;
            if (d == DIR_END) break;
            if (paper && row && d != DIR_NONE && target != w.xr) {
                if (d > 0) w.lim_lo = w.xr; else w.lim_hi = w.xr;
                hmove(&w, target, model);
                known = 0;
            }
        }
        vmove_dir(&w, dy, model, batch);
    }
    if (batch) flush_runs(&w);
    walk_end(&w, model);
}

/* ---- without the cycle model ----
 *
 * traverse_dir's operations with model = 0 on local scalars: the edge
 * functions at the reference, the reference's column, the row's bounds and
 * the counts (fp_fast, beside the row's locals), so that they stay in
 * registers rather than in the walk's arrays.  The same positions are
 * checked, the same runs handed on in the same order and the same counts
 * kept (tests/unit/test_scan.c compares them with the cycle model's
 * instantiation); only the candidate is checked after the row's scans
 * rather than before, which without the model changes nothing (the scans
 * do not read it), and keeps fewer values live across the scans.  Two
 * things are cheaper without changing a value: the candidate's edge
 * functions, moved by the horizontal move when there is one, are the next
 * row's reference (E + dX_y + k dX_x in either order, exact integers), and
 * a walk's edge functions are the reference's after its horizontal move. */
typedef struct fp_fast {
    int64_t e0, e1, e2;        /* E1..E3 at (xr, the row) */
    int xr;
    int lim_lo, lim_hi;        /* known-outside bounds of the row */
    uint32_t vout, refout, hmoves;   /* visited_outside, ref_outside,
                                        horizontal_moves */
} fp_fast;

static FP_TRAV_INLINE int fast_inside(int64_t e0, int64_t e1, int64_t e2)
{
    return (e0 | e1 | e2) >= 0;
}

static FP_TRAV_INLINE int fast_det(const fp_tri *t, int64_t e0, int64_t e1, int64_t e2, int dy)
{
    fp_edges E;
    E.e[0] = e0; E.e[1] = e1; E.e[2] = e2;
    return determinator(t, &E, dy);
}

/* walk_row on fp_fast. */
static FP_TRAV_INLINE int fast_walk(fp_fast *f, const fp_tri *t, const int dy)
{
    int64_t e0 = f->e0, e1 = f->e1, e2 = f->e2;
    int x = f->xr, dw = fast_det(t, e0, e1, e2, dy), row = 0;
    f->refout++;
    if (dw == DIR_END) return -1;
    while (dw != DIR_NONE) {
        int d2;
        if (x + dw <= f->lim_lo || x + dw >= f->lim_hi) break;   /* known outside */
        x += dw;
        if (dw > 0) { e0 += t->ex[0]; e1 += t->ex[1]; e2 += t->ex[2]; }
        else { e0 -= t->ex[0]; e1 -= t->ex[1]; e2 -= t->ex[2]; }
        if (fast_inside(e0, e1, e2)) { row = 1; break; }
        f->vout++;
        d2 = fast_det(t, e0, e1, e2, dy);
        if (d2 == DIR_END) return -1;
        if (d2 != dw) break;
    }
    if (row) {
        if (dw > 0) f->lim_lo = x - 1; else f->lim_hi = x + 1;
    }
    if (x != f->xr) {   /* hmove: the walk's edge functions are the moved ones */
        f->e0 = e0; f->e1 = e1; f->e2 = e2;
        f->xr = x;
        f->hmoves++;
    }
    return row;
}

/* scan on fp_fast (dir a constant), steps = fp_scan_steps: the last pixel
 * inside, the visit outside (if any) counted.  narrow: the box is at most
 * steps + 1 pixels wide, so no run is long enough to be divided (a
 * constant in each instantiation). */
static FP_TRAV_INLINE int fast_scan(fp_fast *f, const fp_tri *t, const int dir, int steps,
                                    const int narrow)
{
    const int64_t *ex = t->ex;
    int64_t e0 = f->e0, e1 = f->e1, e2 = f->e2;
    const int room = dir > 0 ? f->lim_hi - 1 - f->xr : f->xr - 1 - f->lim_lo;
    int n = 0;
    if (narrow) {
        while (n < room) {
            if (dir > 0) { e0 += ex[0]; e1 += ex[1]; e2 += ex[2]; }
            else { e0 -= ex[0]; e1 -= ex[1]; e2 -= ex[2]; }
            if ((e0 | e1 | e2) < 0) { f->vout++; break; }
            n++;
        }
        return f->xr + dir * n;
    }
    if (steps > room) steps = room;
    for (;;) {
        if (n == steps) {
            if (n < room) {
                /* the rest by division: room - n more steps at most */
                const int64_t d0 = dir > 0 ? ex[0] : -ex[0], d1 = dir > 0 ? ex[1] : -ex[1],
                              d2 = dir > 0 ? ex[2] : -ex[2];
                int64_t m = room - n;
                if (d0 < 0 && e0 / -d0 < m) m = e0 / -d0;
                if (d1 < 0 && e1 / -d1 < m) m = e1 / -d1;
                if (d2 < 0 && e2 / -d2 < m) m = e2 / -d2;
                f->vout += (uint32_t)(m < room - n);
                n += (int)m;
            }
            break;
        }
        if (dir > 0) { e0 += ex[0]; e1 += ex[1]; e2 += ex[2]; }
        else { e0 -= ex[0]; e1 -= ex[1]; e2 -= ex[2]; }
        if ((e0 | e1 | e2) < 0) { f->vout++; break; }
        n++;
    }
    return f->xr + dir * n;
}

static FP_TRAV_INLINE void traverse_fast(fp_context *ctx, fp_tri *t, int xr, const int dy,
                                         const int paper, const int batch, const int narrow)
{
    fp_walk w;
    fp_walkq q;
    fp_fast f;
    fp_triangle_stats *st = &t->st;
    const int ystart = dy < 0 ? t->y1 : t->y0, yend = dy < 0 ? t->y0 : t->y1;
    const int box_lo = t->x0 - 1, box_hi = t->x1 + 1;   /* a row's bounds */
    const int steps = fp_scan_steps;
    int y = ystart, known = 0, known_in = 0, k;
    uint32_t covered = 0, vm;
    fp_run *rp = q.runs;       /* batch: the next run held */

    {
        const int64_t u = xr - t->ox, v = y - t->oy;
        f.e0 = t->e[0] + u * t->ex[0] + v * t->ey[0];
        f.e1 = t->e[1] + u * t->ex[1] + v * t->ey[1];
        f.e2 = t->e[2] + u * t->ex[2] + v * t->ey[2];
    }
    f.xr = xr;
    f.lim_lo = box_lo;
    f.lim_hi = box_hi;
    f.vout = f.refout = f.hmoves = 0;
    if (!batch) walk_init_span(&w, &q, ctx, t, y, 0);
    for (;;) {
        int row = 1, next = y != yend, cand_in, d = DIR_NONE, sl = 0, sr = 0;
        int64_t c0, c1, c2;
        if (!known) {
            known_in = fast_inside(f.e0, f.e1, f.e2);
            if (!known_in) f.vout++;
        }
        if (!known_in && (row = fast_walk(&f, t, dy)) < 0) break;
        if (row) {   /* the scans before the candidate: nothing shared */
            int n;
            sl = fast_scan(&f, t, -1, steps, narrow);
            sr = fast_scan(&f, t, 1, steps, narrow);
            n = sr - sl + 1;
            covered += (uint32_t)n;
            if (batch) {
                rp->x = sl; rp->y = y; rp->n = n;
                if (++rp == q.runs + FP_WALK_RUNS) {
                    t->runs(&ctx->fb, t, q.runs, FP_WALK_RUNS);
                    rp = q.runs;
                }
            } else {
                emit_span_at(&w, sl, y, n);
            }
        }
        if (!next) break;
        /* candidate for the next row */
        if (dy > 0) { c0 = f.e0 + t->ey[0]; c1 = f.e1 + t->ey[1]; c2 = f.e2 + t->ey[2]; }
        else { c0 = f.e0 - t->ey[0]; c1 = f.e1 - t->ey[1]; c2 = f.e2 - t->ey[2]; }
        cand_in = fast_inside(c0, c1, c2);
        if (!cand_in) {
            f.vout++;
            d = fast_det(t, c0, c1, c2, dy);
        }

        /* horizontal move (the paper's traversal only), vertical move */
        f.lim_lo = box_lo;
        f.lim_hi = box_hi;
        known = 1; known_in = cand_in;
        if (!cand_in) {
            int target = d > 0 ? sr : sl;
            if (d == DIR_END) break;
            if (paper && row && d != DIR_NONE && target != f.xr) {
                const int64_t m = target - f.xr;
                if (d > 0) f.lim_lo = f.xr; else f.lim_hi = f.xr;
                c0 += m * t->ex[0]; c1 += m * t->ex[1]; c2 += m * t->ex[2];
                f.xr = target;
                f.hmoves++;
                known = 0;
            }
        }
        f.e0 = c0; f.e1 = c1; f.e2 = c2;
        y += dy;
        if (!batch)
            for (k = 0; k < t->nquad; k++)
                fp_quad_step_y(&w.qf[k], &w.qx[k], &w.qy[k], &t->quad[k], dy);
    }
    if (batch) {
        if (rp != q.runs) t->runs(&ctx->fb, t, q.runs, (int)(rp - q.runs));
    } else {
        fp_gather_drain(t, &q.g);
    }
    /* walk_end's counts: every row but the last ends with a vertical move,
     * and the visits are the covered pixels and the ones outside */
    vm = (uint32_t)((y - ystart) * dy);
    st->covered += covered;
    st->visited += covered + f.vout;
    st->visited_outside += f.vout;
    st->rows += vm + 1;
    st->vertical_moves += vm;
    st->horizontal_moves += f.hmoves;
    st->ref_outside += f.refout;
}

static FP_TRAV_INLINE void traverse_ref(fp_context *ctx, fp_tri *t, const int paper,
                                        const int model, const int batch)
{
    int dy, xr = start_column(t, paper, &dy);
    if (model) {
        if (dy < 0) traverse_dir(ctx, t, xr, -1, paper, 1, batch);
        else traverse_dir(ctx, t, xr, 1, paper, 1, batch);
    } else if (t->x1 - t->x0 <= fp_scan_steps) {   /* a run has room <= steps */
        if (dy < 0) traverse_fast(ctx, t, xr, -1, paper, batch, 1);
        else traverse_fast(ctx, t, xr, 1, paper, batch, 1);
    } else {
        if (dy < 0) traverse_fast(ctx, t, xr, -1, paper, batch, 0);
        else traverse_fast(ctx, t, xr, 1, paper, batch, 0);
    }
}

/* Each traversal in three instantiations: with the cycle model
 * (traverse_dir), and without it (traverse_fast: no model calls, the
 * counts in registers) handing each row to the span function, or the rows
 * in batches to its batch form when it has one (fp_tri.runs; the same
 * pixels, the pixels of one triangle being distinct); the latter two each
 * also for a narrow box (fast_scan). */
void fp_traverse_cwh(fp_context *ctx, fp_tri *t)
{
    if (ctx->pm) traverse_ref(ctx, t, 1, 1, 0);
    else if (t->runs) traverse_ref(ctx, t, 1, 0, 1);
    else traverse_ref(ctx, t, 1, 0, 0);
}

void fp_traverse_pineda(fp_context *ctx, fp_tri *t)
{
    if (ctx->pm) traverse_ref(ctx, t, 0, 1, 0);
    else if (t->runs) traverse_ref(ctx, t, 0, 0, 1);
    else traverse_ref(ctx, t, 0, 0, 0);
}

void fp_traverse_bbox(fp_context *ctx, fp_tri *t)
{
    fp_walk w;
    fp_walkq q;
    walk_init(&w, &q, ctx, t, t->x0, t->y0, 1, 1, 0);   /* the box may be a tile's */
    while (w.y <= t->y1) {
        fp_edges E = w.E;
        int x, run = 0, in_run = 0;
        w.cnt.rows++;
        if (w.pm) fp_pm_row(w.pm);
        for (x = t->x0; x <= t->x1 + 1; x++) {
            int in = 0;
            if (x <= t->x1) {
                in = visit(&w, &E, 1);
                if (w.pm) {
                    if (x == t->x0) fp_pm_ref(w.pm, in, 1);
                    else fp_pm_step(w.pm, 1, in);
                }
                fp_bc_step_x(&E, t->ex, 1);
            }
            if (in && !in_run) { run = x; in_run = 1; }
            if (!in && in_run) {
                emit_span(&w, run, x - run);
                in_run = 0;
            }
        }
        if (w.y == t->y1) break;
        vmove(&w, 1, 0);
    }
    walk_end(&w, 1);
}
