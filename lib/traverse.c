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
 * pipeline.c, repeats exactly these operations).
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
#include "setup.h"
#include "traverse.h"
#include "boundary.h"
#include "pipeline.h"

#define FP_CWH_EXCEPTION_MIN_ROWS 8

/* Registers at the reference point: E1..E3, Z, linear attributes and the
 * quadratics' F, dF_x, dF_y (paper Fig. 5, X_ref of each interpolator). */
typedef struct fp_regs {
    fp_edges E;
    fp_reg z;
    fp_reg lin[FP_MAX_LIN];
    fp_reg qf[FP_MAX_QUAD], qx[FP_MAX_QUAD], qy[FP_MAX_QUAD];
} fp_regs;

/* Load the register block at pixel (x, y) (the geometry engine's start
 * values, in closed form). */
static void regs_at(const fp_tri *t, int x, int y, fp_regs *r)
{
    int64_t u = x - t->ox, v = y - t->oy;
    int k;
    for (k = 0; k < 3; k++) r->E.e[k] = t->e[k] + u * t->ex[k] + v * t->ey[k];
    r->z = fp_lin_at(&t->z, u, v);
    for (k = 0; k < t->nlin; k++) r->lin[k] = fp_lin_at(&t->lin[k], u, v);
    for (k = 0; k < t->nquad; k++) fp_quad_at(&t->quad[k], u, v, &r->qf[k], &r->qx[k], &r->qy[k]);
}

/* Horizontal move by k pixels: X_ref = X of the pixel k steps away.  The
 * closed form equals k scanline steps exactly (integer registers). */
static void regs_move_x(const fp_tri *t, fp_regs *r, int64_t k)
{
    int i;
    fp_reg kk = (fp_reg)k, tk = (fp_reg)((k * (k - 1)) / 2);
    fp_bc_step_x(&r->E, t->ex, k);
    r->z += kk * t->z.dx;
    for (i = 0; i < t->nlin; i++) r->lin[i] += kk * t->lin[i].dx;
    for (i = 0; i < t->nquad; i++) {
        const fp_quadreg *q = &t->quad[i];
        r->qf[i] += kk * r->qx[i] + tk * q->fxx;
        r->qx[i] += kk * q->fxx;
        r->qy[i] += kk * q->fxy;
    }
}

/* Vertical move: X_ref = X_ref +- dX_y (eq. 4/5 in y). */
static void regs_move_y(const fp_tri *t, fp_regs *r, int dir)
{
    int i;
    if (dir > 0) {
        fp_bc_step_y(&r->E, t->ey, 1);
        r->z += t->z.dy;
        for (i = 0; i < t->nlin; i++) r->lin[i] += t->lin[i].dy;
        for (i = 0; i < t->nquad; i++) {
            r->qf[i] += r->qy[i];
            r->qy[i] += t->quad[i].fyy;
            r->qx[i] += t->quad[i].fxy;
        }
    } else {
        fp_bc_step_y(&r->E, t->ey, -1);
        r->z -= t->z.dy;
        for (i = 0; i < t->nlin; i++) r->lin[i] -= t->lin[i].dy;
        for (i = 0; i < t->nquad; i++) {
            r->qx[i] -= t->quad[i].fxy;
            r->qy[i] -= t->quad[i].fyy;
            r->qf[i] -= r->qy[i];
        }
    }
}

/* Scanline interpolation of n pixels from the reference in direction dir:
 * X = X_ref (skip = 0) or X = X_ref +- dX_x (skip = 1), then X = X +- dX_x. */
static void emit_span(fp_context *ctx, fp_tri *t, const fp_regs *r, int x,
                      int y, int dir, int n, int skip)
{
    fp_span s;
    int k;
    if (n <= 0) return;
    s.x = x; s.y = y; s.dir = dir; s.n = n;
    s.z = r->z;
    s.dz = dir > 0 ? t->z.dx : (fp_reg)0 - t->z.dx;
    for (k = 0; k < t->nlin; k++) {
        s.lin[k] = r->lin[k];
        s.dlin[k] = dir > 0 ? t->lin[k].dx : (fp_reg)0 - t->lin[k].dx;
    }
    for (k = 0; k < t->nquad; k++) {
        /* difference towards the next pixel in dir: +x: dF_x; -x: -(dF_x
         * at x-1) = Fxx - dF_x.  Both then grow by Fxx per step. */
        s.qf[k] = r->qf[k];
        s.qd[k] = dir > 0 ? r->qx[k] : t->quad[k].fxx - r->qx[k];
        s.qdd[k] = t->quad[k].fxx;
    }
    if (skip) {
        s.x += dir;
        s.z += s.dz;
        for (k = 0; k < t->nlin; k++) s.lin[k] += s.dlin[k];
        for (k = 0; k < t->nquad; k++) { s.qf[k] += s.qd[k]; s.qd[k] += s.qdd[k]; }
    }
    t->span(&ctx->fb, t, &s);
}

/* Direction determinator (paper Fig. 6), for a traversal moving dy. */
enum { DIR_NONE = 0, DIR_END = 2 };
static int determinator(const fp_tri *t, const fp_edges *E, int dy)
{
    int k, d = DIR_NONE;
    for (k = 0; k < 3; k++) {
        int s;
        if (E->e[k] >= 0) continue;
        if (t->ex[k] == 0) {
            /* horizontal edge: passed (it only gets more negative) -> end;
             * not reached yet (a start row on an excluded edge) -> this
             * row is empty */
            if ((t->ey[k] > 0) != (dy > 0)) return DIR_END;
            return DIR_NONE;
        }
        s = t->ex[k] > 0 ? 1 : -1;
        if (d == DIR_NONE) d = s;
        else if (d != s) return DIR_NONE;      /* outside on both sides */
    }
    return d;
}

static void traverse_ref(fp_context *ctx, fp_tri *t, int paper)
{
    fp_triangle_stats *st = &t->st;
    fp_pipeline *pm = ctx->pm;
    fp_regs R;
    int top = 0, bot = 0, start, dy, y, yend, xr, k;
    int have_span = 0, sl = 0, sr = 0;
    int known = 0, known_in = 0;           /* ref already evaluated? */
    int lim_lo, lim_hi;                    /* known-outside bounds of the row */

    for (k = 1; k < 3; k++) {
        if (t->vy[k] > t->vy[top]) top = k;
        if (t->vy[k] < t->vy[bot]) bot = k;
    }
    start = top; dy = -1;
    if (paper) {
        int o1 = (bot + 1) % 3, o2 = (bot + 2) % 3;
        int32_t xb = t->vx[bot], xa = t->vx[o1], xc = t->vx[o2];
        int unique = t->vy[o1] != t->vy[bot] && t->vy[o2] != t->vy[bot];
        if (unique && t->y1 - t->y0 + 1 >= FP_CWH_EXCEPTION_MIN_ROWS &&
            ((xa < xb && xb < xc) || (xc < xb && xb < xa))) { start = bot; dy = 1; }
    }
    y = dy < 0 ? t->y1 : t->y0;
    yend = dy < 0 ? t->y0 : t->y1;
    xr = (int)fp_floor_div256(t->vx[start]);
    if (xr < t->x0) xr = t->x0;
    if (xr > t->x1) xr = t->x1;
    regs_at(t, xr, y, &R);
    if (pm) fp_pm_begin(pm, t, xr, y);
    lim_lo = t->x0 - 1;
    lim_hi = t->x1 + 1;

    for (;;) {
        int in, row = 1, next = y != yend, cand_in = 0, d = DIR_NONE;
        st->rows++;
        if (pm) fp_pm_row(pm);
        if (known) {
            in = known_in;
        } else {
            in = fp_bc_inside(&R.E);
            st->visited++;
            if (!in) st->visited_outside++;
        }
        if (pm) fp_pm_ref(pm, in, !known);
        if (!in) {
            /* reference outside: walk along the row with the determinator */
            int x = xr, dw = determinator(t, &R.E, dy);
            fp_edges E = R.E;
            st->ref_outside++;
            if (dw == DIR_END) break;
            row = 0;
            while (dw != DIR_NONE) {
                int inside;
                if (x + dw <= lim_lo || x + dw >= lim_hi) break;  /* known outside */
                x += dw;
                fp_bc_step_x(&E, t->ex, dw);
                st->visited++;
                inside = fp_bc_inside(&E);
                if (pm) fp_pm_step(pm, dw, inside);
                if (inside) { row = 1; break; }
                st->visited_outside++;
                {
                    int d2 = determinator(t, &E, dy);
                    if (d2 == DIR_END) goto done;
                    if (d2 != dw) break;
                }
            }
            if (row) {
                if (dw > 0) lim_lo = x - 1; else lim_hi = x + 1;
            }
            if (x != xr) {
                /* the reference follows the walk (the staircase along the
                 * edge), also when the row proved empty */
                regs_move_x(t, &R, x - xr);
                xr = x;
                st->horizontal_moves++;
                if (pm) fp_pm_hmove(pm, x);
            }
        }
        if (next) {
            /* candidate for the next row, checked before the scanline so
             * that the scan ends on the side the reference will move to */
            fp_edges C = R.E;
            fp_bc_step_y(&C, t->ey, dy);
            st->visited++;
            cand_in = fp_bc_inside(&C);
            if (pm) fp_pm_candidate(pm);
            if (!cand_in) {
                st->visited_outside++;
                d = determinator(t, &C, dy);
            }
        }
        if (row) {
            int xrt = xr, xlt = xr, side;
            for (side = 0; side < 2; side++) {
                /* scan away from the move direction first */
                int dir = (side == 0) == (d > 0) ? -1 : 1;
                fp_edges E = R.E;
                if (pm) fp_pm_scan(pm);
                if (dir > 0) {
                    while (xrt + 1 < lim_hi) {
                        int inside;
                        fp_bc_step_x(&E, t->ex, 1);
                        st->visited++;
                        inside = fp_bc_inside(&E);
                        if (pm) fp_pm_step(pm, 1, inside);
                        if (!inside) { st->visited_outside++; break; }
                        xrt++;
                    }
                } else {
                    while (xlt - 1 > lim_lo) {
                        int inside;
                        fp_bc_step_x(&E, t->ex, -1);
                        st->visited++;
                        inside = fp_bc_inside(&E);
                        if (pm) fp_pm_step(pm, -1, inside);
                        if (!inside) { st->visited_outside++; break; }
                        xlt--;
                    }
                }
            }
            st->covered += (uint32_t)(xrt - xlt + 1);
            emit_span(ctx, t, &R, xr, y, 1, xrt - xr + 1, 0);
            emit_span(ctx, t, &R, xr, y, -1, xr - xlt, 1);
            have_span = 1; sl = xlt; sr = xrt;
        } else {
            have_span = 0;
        }
        if (!next) break;

        /* horizontal move (the paper's traversal only), vertical move */
        lim_lo = t->x0 - 1;
        lim_hi = t->x1 + 1;
        known = 0;
        if (cand_in) {
            known = 1; known_in = 1;
        } else {
            if (d == DIR_END) break;
            if (paper && have_span && d != DIR_NONE && (d > 0 ? sr : sl) != xr) {
                int target = d > 0 ? sr : sl;
                if (d > 0) lim_lo = xr; else lim_hi = xr;
                regs_move_x(t, &R, target - xr);
                xr = target;
                st->horizontal_moves++;
                if (pm) fp_pm_hmove(pm, target);
            } else {
                known = 1; known_in = 0;
            }
        }
        regs_move_y(t, &R, dy);
        st->vertical_moves++;
        if (pm) fp_pm_vmove(pm, dy);
        y += dy;
    }
done:
    if (pm) fp_pm_end(pm, st);
}

void fp_traverse_cwh(fp_context *ctx, fp_tri *t)
{
    traverse_ref(ctx, t, 1);
}

void fp_traverse_pineda(fp_context *ctx, fp_tri *t)
{
    traverse_ref(ctx, t, 0);
}

void fp_traverse_bbox(fp_context *ctx, fp_tri *t)
{
    fp_triangle_stats *st = &t->st;
    fp_pipeline *pm = ctx->pm;
    int x, y;
    if (pm) fp_pm_begin(pm, t, t->x0, t->y0);
    for (y = t->y0; y <= t->y1; y++) {
        fp_edges E;
        int run = 0, in_run = 0;
        int64_t u = t->x0 - t->ox, v = y - t->oy;   /* the box may be a tile's */
        int k;
        st->rows++;
        if (pm) fp_pm_row(pm);
        for (k = 0; k < 3; k++) E.e[k] = t->e[k] + u * t->ex[k] + v * t->ey[k];
        for (x = t->x0; x <= t->x1 + 1; x++) {
            int in = 0;
            if (x <= t->x1) {
                in = fp_bc_inside(&E);
                st->visited++;
                if (!in) st->visited_outside++;
                if (pm) {
                    if (x == t->x0) fp_pm_ref(pm, in, 1);
                    else fp_pm_step(pm, 1, in);
                }
                fp_bc_step_x(&E, t->ex, 1);
            }
            if (in && !in_run) { run = x; in_run = 1; }
            if (!in && in_run) {
                fp_regs R;
                regs_at(t, run, y, &R);
                st->covered += (uint32_t)(x - run);
                emit_span(ctx, t, &R, run, y, 1, x - run, 0);
                in_run = 0;
            }
        }
        if (y < t->y1) {
            st->vertical_moves++;
            if (pm) fp_pm_vmove(pm, 1);
        }
    }
    if (pm) fp_pm_end(pm, st);
}
