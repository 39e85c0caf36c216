/*
 * test_stepping.c - the stepping vocabulary of interp.h against direct
 * evaluation (fp_lin_at, fp_quad_at), on random registers (full 64-bit
 * values: the arithmetic is modulo 2^64, so any values must work):
 *   - fp_lin_step / fp_quad_step_x / fp_quad_step_y, one pixel at a time
 *     along a random walk of +-x and +-y steps, give at every position the
 *     registers evaluated there directly; stepping back (dir -1) restores
 *     them exactly;
 *   - fp_lin_move and fp_quad_move_x by k (negative too) equal k steps;
 *   - the span forms: from the registers at (u, v) and direction dir,
 *     fp_lin_dir / fp_quad_span_d then n fp_quad_span_step calls give F at
 *     (u + n dir, v), and fp_quad_span_move by n gives the same in one go.
 */
#include "interp.h"
#include "fptest.h"

#include <stdint.h>

static uint64_t rnd(fpt_rng *r) { return (uint64_t)fpt_next(r); }

static int same_quad(const fp_quadreg *q, int64_t u, int64_t v, fp_reg f, fp_reg fx, fp_reg fy)
{
    fp_reg ef, efx, efy;
    fp_quad_at(q, u, v, &ef, &efx, &efy);
    return f == ef && fx == efx && fy == efy;
}

int main(void)
{
    fpt_rng rng = { 0x51d2e3f4a5b6c7d8ULL };
    long bad_walk = 0, bad_back = 0, bad_move = 0, bad_span = 0, checks = 0;
    int trial;
    for (trial = 0; trial < 2000; trial++) {
        fp_linreg l;
        fp_quadreg q;
        int64_t u = fpt_range(&rng, -300, 300), v = fpt_range(&rng, -300, 300), k;
        fp_reg x, f, fx, fy;
        int i;
        l.v = rnd(&rng); l.dx = rnd(&rng); l.dy = rnd(&rng);
        q.f = rnd(&rng); q.fx = rnd(&rng); q.fy = rnd(&rng);
        q.fxx = rnd(&rng); q.fxy = rnd(&rng); q.fyy = rnd(&rng);
        x = fp_lin_at(&l, u, v);
        fp_quad_at(&q, u, v, &f, &fx, &fy);
        /* a random walk, one pixel at a time */
        for (i = 0; i < 64; i++) {
            int dir = fpt_range(&rng, 0, 1) ? 1 : -1, iny = fpt_range(&rng, 0, 1);
            fp_reg x0 = x, f0 = f, fx0 = fx, fy0 = fy;
            if (iny) {
                fp_lin_step(&x, l.dy, dir);
                fp_quad_step_y(&f, &fx, &fy, &q, dir);
                v += dir;
            } else {
                fp_lin_step(&x, l.dx, dir);
                fp_quad_step_x(&f, &fx, &fy, &q, dir);
                u += dir;
            }
            checks++;
            if (x != fp_lin_at(&l, u, v) || !same_quad(&q, u, v, f, fx, fy)) bad_walk++;
            if (i % 8 == 0) {   /* and back again */
                fp_reg xb = x, fb = f, fxb = fx, fyb = fy;
                if (iny) {
                    fp_lin_step(&xb, l.dy, -dir);
                    fp_quad_step_y(&fb, &fxb, &fyb, &q, -dir);
                } else {
                    fp_lin_step(&xb, l.dx, -dir);
                    fp_quad_step_x(&fb, &fxb, &fyb, &q, -dir);
                }
                if (xb != x0 || fb != f0 || fxb != fx0 || fyb != fy0) bad_back++;
            }
        }
        /* moves by k */
        k = fpt_range(&rng, -200, 200);
        {
            fp_reg xm = x, fm = f, fxm = fx, fym = fy;
            fp_lin_move(&xm, l.dx, k);
            fp_quad_move_x(&fm, &fxm, &fym, &q, k);
            if (xm != fp_lin_at(&l, u + k, v) || !same_quad(&q, u + k, v, fm, fxm, fym))
                bad_move++;
        }
        /* span forms */
        {
            int dir = fpt_range(&rng, 0, 1) ? 1 : -1, n = (int)fpt_range(&rng, 0, 40), j;
            fp_reg sx = x, sd = fp_lin_dir(l.dx, dir);
            fp_reg sf = f, sq = fp_quad_span_d(fx, &q, dir), sdd = q.fxx;
            fp_reg mf = f, mq = sq, mx = x, ef, efx, efy;
            for (j = 0; j < n; j++) {
                fp_lin_step(&sx, sd, 1);
                fp_quad_span_step(&sf, &sq, sdd);
            }
            fp_lin_move(&mx, sd, n);
            fp_quad_span_move(&mf, &mq, sdd, n);
            fp_quad_at(&q, u + (int64_t)n * dir, v, &ef, &efx, &efy);
            if (sx != fp_lin_at(&l, u + (int64_t)n * dir, v) || sf != ef || mx != sx ||
                mf != sf || mq != sq ||
                sq != fp_quad_span_d(efx, &q, dir))   /* the difference at the end pixel */
                bad_span++;
        }
    }
    FPT_CHECK(bad_walk == 0, "%ld of %ld walk positions differ from direct evaluation",
              bad_walk, checks);
    FPT_CHECK(bad_back == 0, "%ld inverse steps did not restore the registers", bad_back);
    FPT_CHECK(bad_move == 0, "%ld moves by k differ from k steps", bad_move);
    FPT_CHECK(bad_span == 0, "%ld spans: steps, moves and direct evaluation differ", bad_span);
    printf("walk positions %ld, trials 2000\n", checks);
    return fpt_finish("test_stepping");
}
