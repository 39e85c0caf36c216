/*
 * test_forward_diff.c - the interpolator registers (interp.h) stepped by the
 * three traversals (traverse.c) against direct evaluation.
 *
 * For random counter-clockwise triangles (1 to 4096 pixels, slivers, one-pixel
 * and near-degenerate ones, axis-aligned ones with vertices on pixel centres,
 * boxes clamped to the buffer) the test loads
 *   - NQ quadratic registers with fp_funit_load_quadratic() from random double
 *     coefficients T about a random expansion point (ue, ve),
 *   - NL linear registers with fp_setup_plane() (FP_LFRAC),
 *   - the Z register with fp_setup_plane() (FP_ZFRAC, z * (2^32 - 1)),
 * replaces the span function by a checker and runs fp_traverse_cwh,
 * fp_traverse_pineda and fp_traverse_bbox.  For every pixel delivered:
 *   - the quadratic register equals, bit for bit, the integer polynomial
 *     t0 + t1 u + t2 v + t3 uv + t4 u^2 + t5 v^2 of its own (rounded)
 *     coefficients and fp_quad_at(); its difference register equals
 *     F(u+dir,v) - F(u,v); its second difference is Fxx;
 *   - |F/2^40 - T(u-ue, v-ve)| <= 2^-41 (1+|u|+|v|+|uv|+u^2+v^2)  (interp.h),
 *     the reference evaluated in long double, plus an allowance for the
 *     double-precision re-expansion in fp_funit_load_quadratic (2^-50 times
 *     the magnitudes of its terms; the pure bound is exceeded by it on a few
 *     pixels by ~0.2%, which is printed);
 *   - linear registers equal fp_lin_at() bit for bit and are within
 *     2^-33 (1+|u|+|v|) of the exact plane through the vertex values (long
 *     double barycentrics at the pixel centre);
 *   - Z likewise, within 2^-25 (1+|u|+|v|) plus an allowance for the double
 *     arithmetic of fp_setup_gradient (2^-49 times its terms' magnitudes:
 *     on slivers the documented bound alone is exceeded by up to ~1e4, i.e.
 *     a few hundredths of a depth unit; printed), and never saturated: a
 *     steep plane whose fixed-point registers clip at +-2^62 gives wrong
 *     depths (checked on the random set and on a deterministic edge-on
 *     sliver);
 * and per traversal:
 *   - every pixel covered by an independent brute-force top-left test is
 *     delivered exactly once, nothing else is delivered;
 *   - st.covered equals the brute-force count; visited >= covered;
 *     visited == covered + visited_outside; visited <= bounding-box area,
 *     and == bounding-box area for the bbox traversal;
 *   - the three traversals deliver identical register values (per-pixel
 *     comparison for boxes up to 2^20 pixels, an order-independent hash of
 *     (x, y, registers) for all).
 * Also: zero-area input terminates and covers nothing; an obtuse triangle
 * whose horizontal base lies on pixel centres (the CWH start-vertex
 * exception) is covered completely; a quadratic reaching 2^22 in its box is
 * refused by fp_funit_load_quadratic.  FPT_VERBOSE=1 prints triangles whose
 * traversal visits more than 4x (covered + 2 rows).
 */
#include "context.h"
#include "setup.h"
#include "traverse.h"
#include "funit.h"
#include "interp.h"
#include "fptest.h"
#include "fpref.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define NQ 3
#define NL 2
#define NREG (1 + NL + NQ)  /* z, lin, quad */
#define W 4608
#define H 4608

typedef void (*trav_fn)(fp_context *, fp_tri *);
static const trav_fn travs[3] = { fp_traverse_cwh, fp_traverse_pineda, fp_traverse_bbox };
static const char *const trav_names[3] = { "cwh", "pineda", "bbox" };

/* ---- state shared with the span checker ------------------------------------ */

static struct {
    const fp_tri *t;
    long double T[NQ][6];
    double ue[NQ], ve[NQ];
    double lv[NL][3];        /* linear vertex values */
    double zv[3];            /* z * (2^32-1) vertex values */
    int64_t D;               /* 2 * area in (1/256)^2 */
    int bw, bh;              /* bounding box size */
    uint8_t *count;          /* per bbox pixel: deliveries */
    uint64_t *store;         /* per bbox pixel: NREG values of traversal 0 */
    uint8_t *stored;         /* per bbox pixel: store holds a value */
    int store_cmp;           /* 0: write store, 1: compare with it */
    uint64_t hash;
    long long delivered, limit;
    int aborted;
    /* measurements */
    long long pixels_checked;
    double q_ratio, l_ratio, z_ratio;   /* max error / documented bound */
    double q_err, l_err, z_err;         /* max absolute errors */
    long long q_over, l_over, z_over;   /* pixels above the documented bound */
    long long z_over_slack, q_over_slack;  /* above bound + set-up double error */
    long long z_over_sat, z_sat_tris;      /* Z registers saturated by fp_fix */
    int z_sat;
    double z_err_ns, z_ratio_ns;           /* Z, triangles without saturation */
    long long exact_bad, diff_bad, cross_bad, outside_box;
    int tri_index;
    int check_values;                          /* 0: coverage only */
    int check_error;                           /* compare with long double */
    int clip[4];                               /* clamp rectangle */
    double zs_o, zs_gx, zs_gy, zs_x0, zs_y0;   /* Z set-up rounding model */
    double qs[NQ][3];                          /* quadratic re-expansion terms */
    int z_worst_tri, z_worst_x, z_worst_y;
    int32_t z_worst_v[6];
    double z_worst_zv[3], z_worst_got, z_worst_ref;
} S;

FPREF_ORACLE static uint64_t mix64(uint64_t x)
{
    x ^= x >> 33; x *= 0xff51afd7ed558ccdULL;
    x ^= x >> 33; x *= 0xc4ceb9fe1a85ec53ULL;
    x ^= x >> 33;
    return x;
}

/* Integer polynomial of a quadratic register from its own coefficients,
 * written independently of fp_quad_at: t4 = Fxx/2, t1 = Fx(0,0) - t4, ... */
FPREF_ORACLE static fp_reg quad_poly(const fp_quadreg *q, int64_t u, int64_t v)
{
    fp_reg t4 = (fp_reg)((int64_t)q->fxx / 2), t5 = (fp_reg)((int64_t)q->fyy / 2);
    fp_reg t3 = q->fxy, t1 = q->fx - t4, t2 = q->fy - t5, t0 = q->f;
    fp_reg uu = (fp_reg)u, vv = (fp_reg)v;
    return t0 + t1 * uu + t2 * vv + t3 * uu * vv + t4 * uu * uu + t5 * vv * vv;
}



FPREF_ORACLE static void check_pixel(const fp_tri *t, int x, int y, int dir, const fp_reg *z,
                        const fp_reg *lin, const fp_reg *qf, const fp_reg *qd,
                        const fp_reg *qdd, fp_reg dz, const fp_reg *dlin)
{
    int64_t u = x - t->ox, v = y - t->oy;
    size_t idx;
    fp_reg vals[NREG];
    int k;
    int64_t n[3];
    double au = fabs((double)u), av = fabs((double)v);
    /* linear planes are anchored at the pixel next to vertex 0 (setup.c):
     * their documented bound grows with the distance from it */
    double X0 = t->vx[0] / 256.0 - (t->ox + 0.5), Y0 = t->vy[0] / 256.0 - (t->oy + 0.5);
    double lu = fabs((double)u - floor(X0 + 0.5)), lv = fabs((double)v - floor(Y0 + 0.5));

    if (x < t->x0 || x > t->x1 || y < t->y0 || y > t->y1) {
        S.outside_box++;
        return;
    }
    idx = (size_t)(y - t->y0) * (size_t)S.bw + (size_t)(x - t->x0);
    if (S.count[idx] < 255) S.count[idx]++;
    S.pixels_checked++;
    if (S.check_error) fpref_bary(t->vx, t->vy, x, y, n);

    /* Z */
    vals[0] = *z;
    if (fp_lin_at(&t->z, u, v) != *z) S.exact_bad++;
    if (dz != (dir > 0 ? t->z.dx : (fp_reg)0 - t->z.dx)) S.diff_bad++;
    if (S.check_error) {
        long double ref = fpref_plane(n, S.D, S.zv);
        double got = fp_unfix(*z, FP_ZFRAC);
        double err = fabs((double)((long double)got - ref));
        double bound = ldexp(1.0, -(FP_ZFRAC + 1)) * (1.0 + lu + lv);
        /* set-up works in double (fp_setup_gradient): allowance for its
         * rounding, from the magnitudes of the terms it combines */
        double slack = ldexp(1.0, -49) * (S.zs_o + S.zs_gx * (au + S.zs_x0) +
                                          S.zs_gy * (av + S.zs_y0));
        if (err > S.z_err) {
            S.z_err = err;
            S.z_worst_tri = S.tri_index;
            S.z_worst_x = x; S.z_worst_y = y;
            S.z_worst_got = got; S.z_worst_ref = (double)ref;
            memcpy(S.z_worst_v, t->vx, sizeof t->vx);
            memcpy(S.z_worst_v + 3, t->vy, sizeof t->vy);
            memcpy(S.z_worst_zv, S.zv, sizeof S.zv);
        }
        if (err / bound > S.z_ratio) S.z_ratio = err / bound;
        if (err > bound) S.z_over++;
        if (err > bound + slack && S.z_sat) S.z_over_sat++;
        if (!S.z_sat) {
            if (err > S.z_err_ns) S.z_err_ns = err;
            if (err / bound > S.z_ratio_ns) S.z_ratio_ns = err / bound;
        }
        if (err > bound + slack && !S.z_sat) {
            if (S.z_over_slack < 5)
                fprintf(stderr, "tri %d: Z at (%d,%d) err %.3g bound %.3g slack %.3g\n",
                        S.tri_index, x, y, err, bound, slack);
            S.z_over_slack++;
        }
    }
    /* linear attributes */
    for (k = 0; k < NL; k++) {
        vals[1 + k] = lin[k];
        if (fp_lin_at(&t->lin[k], u, v) != lin[k]) S.exact_bad++;
        if (dlin[k] != (dir > 0 ? t->lin[k].dx : (fp_reg)0 - t->lin[k].dx)) S.diff_bad++;
        if (S.check_error) {
            long double ref = fpref_plane(n, S.D, S.lv[k]);
            double got = fp_unfix(lin[k], FP_LFRAC);
            double err = fabs((double)((long double)got - ref));
            double bound = ldexp(1.0, -(FP_LFRAC + 1)) * (1.0 + lu + lv);
            if (err > S.l_err) S.l_err = err;
            if (err / bound > S.l_ratio) S.l_ratio = err / bound;
            if (err > bound) {
                if (S.l_over < 5)
                    fprintf(stderr, "tri %d: lin%d at (%d,%d) err %.3g bound %.3g\n",
                            S.tri_index, k, x, y, err, bound);
                S.l_over++;
            }
        }
    }
    /* quadratics */
    for (k = 0; k < NQ; k++) {
        const fp_quadreg *q = &t->quad[k];
        fp_reg f, fx, fy, f2, fx2, fy2, p = quad_poly(q, u, v);
        vals[1 + NL + k] = qf[k];
        fp_quad_at(q, u, v, &f, &fx, &fy);
        fp_quad_at(q, u + dir, v, &f2, &fx2, &fy2);
        if (p != qf[k] || f != qf[k]) {
            if (S.exact_bad < 5)
                fprintf(stderr, "tri %d: quad%d at (%d,%d) register %lld, polynomial %lld, "
                        "fp_quad_at %lld\n", S.tri_index, k, x, y, (long long)qf[k],
                        (long long)p, (long long)f);
            S.exact_bad++;
        }
        if (qd[k] != f2 - f || qdd[k] != q->fxx) S.diff_bad++;
        if (S.check_error) {
            long double du = (long double)u - S.ue[k], dv = (long double)v - S.ve[k];
            const long double *T = S.T[k];
            long double ref = T[0] + T[1] * du + T[2] * dv + T[3] * du * dv +
                              T[4] * du * du + T[5] * dv * dv;
            double got = fp_unfix(qf[k], FP_QFRAC);
            double err = fabs((double)((long double)got - ref));
            double bound = ldexp(1.0, -41) * (1.0 + au + av + au * av + au * au + av * av);
            /* fp_funit_load_quadratic re-expands T in double before rounding */
            double slack = ldexp(1.0, -50) * (S.qs[k][0] + S.qs[k][1] * au + S.qs[k][2] * av);
            if (err > S.q_err) S.q_err = err;
            if (err / bound > S.q_ratio) S.q_ratio = err / bound;
            if (err > bound) S.q_over++;
            if (err > bound + slack) {
                if (S.q_over_slack < 5)
                    fprintf(stderr, "tri %d: quad%d at (%d,%d) err %.3g bound %.3g slack %.3g\n",
                            S.tri_index, k, x, y, err, bound, slack);
                S.q_over_slack++;
            }
        }
    }
    /* cross-traversal identity: each register mixed on its own (no chain
     * from one register's mix to the next, so they run side by side), the
     * pixel's position mixed in last */
    {
        uint64_t a = 0;
        for (k = 0; k < NREG; k++) a ^= mix64(vals[k] + (uint64_t)(k + 1) * 0x9e3779b97f4a7c15ULL);
        S.hash += mix64(a ^ mix64((uint64_t)x * 0x9e3779b97f4a7c15ULL ^ (uint64_t)y));
    }
    if (S.store) {
        uint64_t *st = S.store + idx * NREG;
        if (!S.store_cmp) { memcpy(st, vals, sizeof vals); S.stored[idx] = 1; }
        else if (S.stored[idx] && memcmp(st, vals, sizeof vals) != 0) S.cross_bad++;
    }
}

FPREF_ORACLE static void test_span(const fp_fb *fb, fp_tri *t, fp_span *s)
{
    int i, k;
    (void)fb;
    if (S.aborted) return;
    S.delivered += s->n;
    if (S.delivered > S.limit) { S.aborted = 1; return; }
    if (s->dir != 1 && s->dir != -1) { S.diff_bad++; return; }
    for (i = 0; i < s->n; i++) {
        int x = s->x + i * s->dir;
        if (!S.check_values) {   /* coverage only */
            if (x >= t->x0 && x <= t->x1 && s->y >= t->y0 && s->y <= t->y1) {
                size_t idx = (size_t)(s->y - t->y0) * (size_t)S.bw + (size_t)(x - t->x0);
                if (S.count[idx] < 255) S.count[idx]++;
            } else {
                S.outside_box++;
            }
            continue;
        }
        check_pixel(t, x, s->y, s->dir, &s->z, s->lin, s->qf, s->qd,
                    s->qdd, s->dz, s->dlin);
        s->z += s->dz;
        for (k = 0; k < t->nlin; k++) s->lin[k] += s->dlin[k];
        for (k = 0; k < t->nquad; k++) { s->qf[k] += s->qd[k]; s->qd[k] += s->qdd[k]; }
    }
}

/* ---- triangle generation ------------------------------------------------------- */

static int64_t area2(const int32_t vx[3], const int32_t vy[3])
{
    return ((int64_t)vx[1] - vx[0]) * ((int64_t)vy[2] - vy[0]) -
           ((int64_t)vx[2] - vx[0]) * ((int64_t)vy[1] - vy[0]);
}

static double urange(fpt_rng *r, double lo, double hi)
{
    return lo + (hi - lo) * fpt_uniform(r);
}

enum { G_GENERAL, G_SLIVER, G_ONEPIX, G_THIN, G_HUGE, G_AXIS, G_CLAMPED, G_COUNT };
static const char *const gen_names[G_COUNT] = {
    "general", "sliver", "one-pixel", "near-degenerate", "huge", "axis/centres", "clamped"
};

static void gen_triangle(fpt_rng *r, int kind, int32_t vx[3], int32_t vy[3])
{
    int i;
    for (;;) {
        double s;
        long ox, oy;
        switch (kind) {
        case G_GENERAL:
        case G_CLAMPED:
            s = pow(2.0, urange(r, 0.0, kind == G_CLAMPED ? 12.0 : 10.0)) * 256.0;
            if (kind == G_CLAMPED) {  /* straddle an edge of the buffer */
                ox = fpt_range(r, 0, 1) ? -(long)(s / 2) : W * 256L - (long)(s / 2);
                oy = fpt_range(r, 0, 1) ? -(long)(s / 2) : fpt_range(r, 0, (H - 1) * 256L);
                if (fpt_range(r, 0, 1)) { long tmp = ox; ox = oy; oy = tmp; }
            } else {
                ox = fpt_range(r, 0, (long)(W * 256.0 - s - 1));
                oy = fpt_range(r, 0, (long)(H * 256.0 - s - 1));
            }
            for (i = 0; i < 3; i++) {
                vx[i] = (int32_t)(ox + (long)(s * fpt_uniform(r)));
                vy[i] = (int32_t)(oy + (long)(s * fpt_uniform(r)));
            }
            break;
        case G_HUGE:
            s = 4096.0 * 256.0;
            ox = fpt_range(r, 0, (W - 4097) * 256L);
            oy = fpt_range(r, 0, (H - 4097) * 256L);
            /* two corners of the square and a point on the far side */
            vx[0] = (int32_t)ox; vy[0] = (int32_t)(oy + fpt_range(r, 0, 256 * 64));
            vx[1] = (int32_t)(ox + s); vy[1] = (int32_t)(oy + fpt_range(r, 0, 256 * 2048));
            vx[2] = (int32_t)(ox + fpt_range(r, 0, (long)s)); vy[2] = (int32_t)(oy + s);
            break;
        case G_SLIVER: {
            double len = pow(2.0, urange(r, 3.0, 12.0)) * 256.0, a = urange(r, 0, 6.283185307179586);
            double tt = fpt_uniform(r);
            int32_t dx = (int32_t)(len * cos(a)), dy = (int32_t)(len * sin(a));
            ox = fpt_range(r, 4100 * 256L / 8, (W - 4100 / 8) * 256L);
            oy = fpt_range(r, 4100 * 256L / 8, (H - 4100 / 8) * 256L);
            ox = fpt_range(r, 0, 1) ? ox : W * 128L;  /* long ones in the middle */
            oy = fpt_range(r, 0, 1) ? oy : H * 128L;
            vx[0] = (int32_t)(ox - dx / 2); vy[0] = (int32_t)(oy - dy / 2);
            vx[1] = vx[0] + dx; vy[1] = vy[0] + dy;
            vx[2] = vx[0] + (int32_t)lrint(tt * dx) + (int32_t)fpt_range(r, -4, 4);
            vy[2] = vy[0] + (int32_t)lrint(tt * dy) + (int32_t)fpt_range(r, -4, 4);
            break;
        }
        case G_THIN: {   /* |area2| tiny: P, P + k d, P + m d + e */
            int32_t dx = (int32_t)fpt_range(r, -300, 300), dy = (int32_t)fpt_range(r, -300, 300);
            long k = fpt_range(r, 1, 8), m = fpt_range(r, -2, 10);
            ox = fpt_range(r, 8000, (W - 32) * 256L);
            oy = fpt_range(r, 8000, (H - 32) * 256L);
            vx[0] = (int32_t)ox; vy[0] = (int32_t)oy;
            vx[1] = (int32_t)(ox + k * dx); vy[1] = (int32_t)(oy + k * dy);
            vx[2] = (int32_t)(ox + m * dx + fpt_range(r, -1, 1));
            vy[2] = (int32_t)(oy + m * dy + fpt_range(r, -1, 1));
            break;
        }
        case G_ONEPIX:
            ox = fpt_range(r, 256, (W - 4) * 256L);
            oy = fpt_range(r, 256, (H - 4) * 256L);
            for (i = 0; i < 3; i++) {
                vx[i] = (int32_t)(ox + fpt_range(r, 0, 300));
                vy[i] = (int32_t)(oy + fpt_range(r, 0, 300));
            }
            break;
        default: {  /* G_AXIS: vertices on the 1/2-pixel lattice, axis-aligned edges */
            long sx = fpt_range(r, 1, 64) * 128, sy = fpt_range(r, 1, 64) * 128;
            ox = fpt_range(r, 10, W - 80) * 256L + 128 * fpt_range(r, 0, 1);
            oy = fpt_range(r, 10, H - 80) * 256L + 128 * fpt_range(r, 0, 1);
            long dx = fpt_range(r, 1, 64) * 128;
            switch (fpt_range(r, 0, 7)) {
            case 0: vx[0] = (int32_t)ox; vy[0] = (int32_t)oy; vx[1] = (int32_t)(ox + sx); vy[1] = (int32_t)oy;
                    vx[2] = (int32_t)ox; vy[2] = (int32_t)(oy + sy); break;
            case 1: vx[0] = (int32_t)ox; vy[0] = (int32_t)oy; vx[1] = (int32_t)(ox + sx); vy[1] = (int32_t)(oy + sy);
                    vx[2] = (int32_t)ox; vy[2] = (int32_t)(oy + sy); break;
            case 2: vx[0] = (int32_t)ox; vy[0] = (int32_t)oy; vx[1] = (int32_t)(ox + sx); vy[1] = (int32_t)oy;
                    vx[2] = (int32_t)(ox + sx / 2 / 128 * 128); vy[2] = (int32_t)(oy + sy); break;
            case 3: vx[0] = (int32_t)ox; vy[0] = (int32_t)(oy + sy); vx[1] = (int32_t)(ox + sx / 2 / 128 * 128);
                    vy[1] = (int32_t)oy; vx[2] = (int32_t)(ox + sx); vy[2] = (int32_t)(oy + sy); break;
            /* obtuse, horizontal base, apex beyond one end of it (the
             * lowest/highest vertex then has the middle x) */
            case 4: vx[0] = (int32_t)(ox - dx); vy[0] = (int32_t)(oy + sy); vx[1] = (int32_t)ox;
                    vy[1] = (int32_t)oy; vx[2] = (int32_t)(ox + sx); vy[2] = (int32_t)oy; break;
            case 5: vx[0] = (int32_t)(ox + sx + dx); vy[0] = (int32_t)(oy + sy); vx[1] = (int32_t)ox;
                    vy[1] = (int32_t)oy; vx[2] = (int32_t)(ox + sx); vy[2] = (int32_t)oy; break;
            case 6: vx[0] = (int32_t)(ox - dx); vy[0] = (int32_t)oy; vx[1] = (int32_t)(ox + sx);
                    vy[1] = (int32_t)(oy + sy); vx[2] = (int32_t)ox; vy[2] = (int32_t)(oy + sy); break;
            default: vx[0] = (int32_t)(ox + sx + dx); vy[0] = (int32_t)oy; vx[1] = (int32_t)(ox + sx);
                    vy[1] = (int32_t)(oy + sy); vx[2] = (int32_t)ox; vy[2] = (int32_t)(oy + sy); break;
            }
            if (fpt_range(r, 0, 1)) {   /* rotate the vertex order */
                int32_t tx = vx[0], ty = vy[0];
                vx[0] = vx[1]; vy[0] = vy[1]; vx[1] = vx[2]; vy[1] = vy[2]; vx[2] = tx; vy[2] = ty;
            }
            break;
        }
        }
        {
            int64_t a = area2(vx, vy);
            if (a == 0) continue;
            if (a < 0) {  /* make it counter-clockwise */
                int32_t tx = vx[1], ty = vy[1];
                vx[1] = vx[2]; vy[1] = vy[2]; vx[2] = tx; vy[2] = ty;
            }
        }
        return;
    }
}

/* Random quadratic of moderate size over the box (values O(mag)). */
static void gen_quadratic(fpt_rng *r, const fp_tri *t, double mag, double T[6],
                          double *ue, double *ve)
{
    double U = t->x1 - t->x0 + 1, V = t->y1 - t->y0 + 1, Sz = U > V ? U : V;
    *ue = urange(r, -0.5, U - 0.5);
    *ve = urange(r, -0.5, V - 0.5);
    T[0] = mag * urange(r, -1, 1);
    T[1] = mag * urange(r, -1, 1) / Sz;
    T[2] = mag * urange(r, -1, 1) / Sz;
    T[3] = mag * urange(r, -1, 1) / (Sz * Sz);
    T[4] = mag * urange(r, -1, 1) / (Sz * Sz);
    T[5] = mag * urange(r, -1, 1) / (Sz * Sz);
}

/* ---- one triangle through all traversals ------------------------------------ */

typedef struct {
    long long tris, covered, visited[3], bbox_area;
    long long stat_bad, cover_bad, hash_bad, coef_bad, aborted, cwh_more;
    double coef_ratio;
} totals;

static uint8_t *g_inside;
static size_t g_inside_cap;

static void run_triangle(fp_context *ctx, fpt_rng *r, const int32_t vx[3],
                         const int32_t vy[3], int cx0, int cy0, int cx1, int cy1,
                         totals *tot, int with_z)
{
    fp_tri base;
    int ti, k, x, y;
    long long bf = 0;
    size_t area;
    uint64_t hash0 = 0;
    uint32_t vis[3] = { 0, 0, 0 };
    int cover_ok[3] = { 0, 0, 0 };

    if (!fp_setup_edges(&base, vx, vy, cx0, cy0, cx1, cy1)) {
        /* no pixel centre in the clamped box: brute force must agree on
         * the pixel range around the triangle */
        int xs = vx[0] / 256 - 2, ys = vy[0] / 256 - 2;
        for (y = ys; y < ys + 5; y++)
            for (x = xs; x < xs + 5; x++)
                if (x >= cx0 && y >= cy0 && x <= cx1 && y <= cy1 && fpref_inside(vx, vy, x, y))
                    tot->cover_bad++;
        return;
    }
    S.t = &base;
    S.bw = base.x1 - base.x0 + 1;
    S.bh = base.y1 - base.y0 + 1;
    area = (size_t)S.bw * (size_t)S.bh;
    S.D = area2(vx, vy);
    if (area > g_inside_cap) {
        free(g_inside);
        g_inside = (uint8_t *)malloc(area);
        free(S.count);
        S.count = (uint8_t *)malloc(area);
        g_inside_cap = area;
    }
    for (y = base.y0; y <= base.y1; y++)
        for (x = base.x0; x <= base.x1; x++) {
            int in = fpref_inside(vx, vy, x, y);
            g_inside[(size_t)(y - base.y0) * S.bw + (x - base.x0)] = (uint8_t)in;
            bf += in;
        }

    /* registers */
    for (k = 0; k < 3; k++) S.zv[k] = with_z ? fpt_uniform(r) * 4294967295.0 : 0.5 * 4294967295.0;
    base.z = fp_setup_plane(&base, S.zv[0], S.zv[1], S.zv[2], FP_ZFRAC);
    {
        double cx = base.ox + 0.5, cy = base.oy + 0.5;
        double x0 = vx[0] / 256.0 - cx, y0 = vy[0] / 256.0 - cy;
        double d1x = (vx[1] - vx[0]) / 256.0, d1y = (vy[1] - vy[0]) / 256.0;
        double d2x = (vx[2] - vx[0]) / 256.0, d2y = (vy[2] - vy[0]) / 256.0;
        double det = fabs(d1x * d2y - d2x * d1y);
        double am = fmax(fabs(S.zv[0]), fmax(fabs(S.zv[1]), fabs(S.zv[2])));
        double da1 = fabs(S.zv[1] - S.zv[0]) + ldexp(am, -52);
        double da2 = fabs(S.zv[2] - S.zv[0]) + ldexp(am, -52);
        S.zs_gx = (da1 * fabs(d2y) + da2 * fabs(d1y)) / det;
        S.zs_gy = (da2 * fabs(d1x) + da1 * fabs(d2x)) / det;
        S.zs_x0 = fabs(x0); S.zs_y0 = fabs(y0);
        S.zs_o = am;
    }
    /* fp_fix saturates at +-2^62: the plane cannot be represented */
    S.z_sat = (int64_t)base.z.dx == INT64_C(4611686018427387904) ||
              (int64_t)base.z.dx == -INT64_C(4611686018427387904) ||
              (int64_t)base.z.dy == INT64_C(4611686018427387904) ||
              (int64_t)base.z.dy == -INT64_C(4611686018427387904) ||
              (int64_t)base.z.v == INT64_C(4611686018427387904) ||
              (int64_t)base.z.v == -INT64_C(4611686018427387904);
    if (S.z_sat) {
        S.z_sat_tris++;
        if (S.z_sat_tris <= 3)
            fprintf(stderr, "tri %d (%d,%d %d,%d %d,%d), z*(2^32-1) %.17g %.17g %.17g: "
                    "Z plane register saturates (v %lld dx %lld dy %lld)\n", S.tri_index,
                    vx[0], vy[0], vx[1], vy[1], vx[2], vy[2], S.zv[0], S.zv[1], S.zv[2],
                    (long long)base.z.v, (long long)base.z.dx, (long long)base.z.dy);
    }
    for (k = 0; k < NL; k++) {
        int j;
        for (j = 0; j < 3; j++) S.lv[k][j] = urange(r, -1.0, 1.0);
        base.lin[k] = fp_setup_plane(&base, S.lv[k][0], S.lv[k][1], S.lv[k][2], FP_LFRAC);
    }
    base.nlin = NL;
    base.nquad = 0;
    for (k = 0; k < NQ; k++) {
        double T[6], ue, ve, mag = k == 0 ? 1.0 : (k == 1 ? 4.0 : 16.0);
        int j, idx;
        gen_quadratic(r, &base, mag, T, &ue, &ve);
        idx = fp_funit_load_quadratic(&base, T, ue, ve);
        if (idx != k) {
            fprintf(stderr, "tri %d: fp_funit_load_quadratic returned %d for a moderate "
                    "quadratic (expected %d)\n", S.tri_index, idx, k);
            tot->coef_bad++;
            return;
        }
        for (j = 0; j < 6; j++) S.T[k][j] = T[j];
        S.ue[k] = ue; S.ve[k] = ve;
        /* the rounded coefficients against the exact re-expansion */
        {
            const fp_quadreg *q = &base.quad[k];
            long double U = ue, V = ve;
            long double c[6], sa[6];
            double got[6];
            int m;
            c[0] = S.T[k][0] - S.T[k][1] * U - S.T[k][2] * V + S.T[k][3] * U * V +
                   S.T[k][4] * U * U + S.T[k][5] * V * V;
            c[1] = S.T[k][1] - S.T[k][3] * V - 2 * S.T[k][4] * U;
            c[2] = S.T[k][2] - S.T[k][3] * U - 2 * S.T[k][5] * V;
            c[3] = S.T[k][3]; c[4] = S.T[k][4]; c[5] = S.T[k][5];
            got[4] = fp_unfix((fp_reg)((int64_t)q->fxx / 2), FP_QFRAC);
            got[5] = fp_unfix((fp_reg)((int64_t)q->fyy / 2), FP_QFRAC);
            got[3] = fp_unfix(q->fxy, FP_QFRAC);
            got[1] = fp_unfix(q->fx - (fp_reg)((int64_t)q->fxx / 2), FP_QFRAC);
            got[2] = fp_unfix(q->fy - (fp_reg)((int64_t)q->fyy / 2), FP_QFRAC);
            got[0] = fp_unfix(q->f, FP_QFRAC);
            if ((q->fxx & 1) || (q->fyy & 1)) tot->coef_bad++;
            /* magnitudes of the re-expansion's terms: its double rounding */
            sa[0] = fabsl(S.T[k][0]) + fabsl(S.T[k][1] * U) + fabsl(S.T[k][2] * V) +
                    fabsl(S.T[k][3] * U * V) + fabsl(S.T[k][4] * U * U) + fabsl(S.T[k][5] * V * V);
            sa[1] = fabsl(S.T[k][1]) + fabsl(S.T[k][3] * V) + fabsl(2 * S.T[k][4] * U);
            sa[2] = fabsl(S.T[k][2]) + fabsl(S.T[k][3] * U) + fabsl(2 * S.T[k][5] * V);
            sa[3] = sa[4] = sa[5] = 0;
            S.qs[k][0] = (double)sa[0]; S.qs[k][1] = (double)sa[1]; S.qs[k][2] = (double)sa[2];
            for (m = 0; m < 6; m++) {
                double e = fabs((double)((long double)got[m] - c[m]));
                double r0 = e / ldexp(1.0, -41);
                if (r0 > tot->coef_ratio) tot->coef_ratio = r0;
                /* 2^-41 rounding plus the double re-expansion */
                if (e > ldexp(1.0, -41) + ldexp((double)sa[m], -50)) {
                    if (tot->coef_bad < 5)
                        fprintf(stderr, "tri %d: quad%d coefficient %d off by %.3g\n",
                                S.tri_index, k, m, e);
                    tot->coef_bad++;
                }
            }
        }
    }

    S.store = NULL;
    if (area <= (1u << 20)) {
        S.store = (uint64_t *)malloc(area * NREG * sizeof(uint64_t));
        S.stored = (uint8_t *)calloc(area, 1);
    }

    for (ti = 0; ti < 3; ti++) {
        fp_tri t = base;
        size_t i;
        long long delivered_in = 0;
        memset(&t.st, 0, sizeof t.st);
        t.span = test_span;
        memset(S.count, 0, area);
        S.hash = 0;
        S.delivered = 0;
        S.limit = 4 * (long long)area + 16;
        S.aborted = 0;
        S.store_cmp = ti > 0;
        /* values are checked bit for bit against the integer polynomial in
         * every traversal; against the exact reference once, in the bbox
         * traversal (identical registers give identical errors) */
        S.check_error = ti == 2;
        travs[ti](ctx, &t);
        S.check_error = 0;
        if (S.aborted) {
            fprintf(stderr, "tri %d: %s delivered more than 4x the box: aborted\n",
                    S.tri_index, trav_names[ti]);
            tot->aborted++;
            continue;
        }
        cover_ok[ti] = 1;
        for (i = 0; i < area; i++) {
            if (S.count[i] != g_inside[i]) {
                cover_ok[ti] = 0;
                if (tot->cover_bad < 10)
                    fprintf(stderr, "tri %d (%d,%d %d,%d %d,%d) clip [%d,%d]x[%d,%d]: %s "
                            "delivered pixel (%d,%d) %d times, brute force inside=%d\n",
                            S.tri_index, vx[0], vy[0], vx[1], vy[1], vx[2], vy[2],
                            S.clip[0], S.clip[2], S.clip[1], S.clip[3], trav_names[ti],
                            t.x0 + (int)(i % S.bw), t.y0 + (int)(i / S.bw), S.count[i],
                            g_inside[i]);
                tot->cover_bad++;
            }
            delivered_in += S.count[i];
        }
        if ((long long)t.st.covered != bf || delivered_in != bf ||
            t.st.visited < t.st.covered ||
            t.st.visited != t.st.covered + t.st.visited_outside ||
            (long long)t.st.visited > (long long)area ||
            (ti == 2 && (long long)t.st.visited != (long long)area)) {
            if (tot->stat_bad < 10)
                fprintf(stderr, "tri %d (%d,%d %d,%d %d,%d): %s stats covered %u (brute "
                        "force %lld, delivered %lld) visited %u outside %u box %zu\n",
                        S.tri_index, vx[0], vy[0], vx[1], vy[1], vx[2], vy[2],
                        trav_names[ti], t.st.covered, bf, delivered_in, t.st.visited,
                        t.st.visited_outside, area);
            tot->stat_bad++;
        }
        if (getenv("FPT_VERBOSE") && t.st.visited > 4 * (t.st.covered + 2 * (uint32_t)S.bh))
            printf("tri %d (%d,%d %d,%d %d,%d): %s visited %u covered %u rows %u box %dx%d "
                   "ref_outside %u hmoves %u\n", S.tri_index, vx[0], vy[0], vx[1], vy[1],
                   vx[2], vy[2], trav_names[ti], t.st.visited, t.st.covered, t.st.rows,
                   S.bw, S.bh, t.st.ref_outside, t.st.horizontal_moves);
        tot->visited[ti] += t.st.visited;
        vis[ti] = t.st.visited;
        /* same pixel set: same registers (differing sets are reported above) */
        if (ti == 0) hash0 = S.hash;
        else if (cover_ok[0] && cover_ok[ti] && S.hash != hash0) tot->hash_bad++;
    }
    free(S.store);
    free(S.stored);
    S.store = NULL;
    S.stored = NULL;
    if (vis[0] > vis[1]) tot->cwh_more++;
    tot->tris++;
    tot->covered += bf;
    tot->bbox_area += (long long)area;
}

/* Zero-area input: not produced by fp_setup_triangle, but the traversals
 * must still terminate and cover nothing. */
static void run_collinear(fp_context *ctx, totals *tot)
{
    static const int32_t cases[][6] = {
        { 1000, 1000, 5000, 5000, 3000, 3000 },
        { 1000, 1000, 9000, 1000, 5000, 1000 },
        { 1000, 1000, 1000, 9000, 1000, 4000 },
        { 128 + 2560, 128 + 2560, 128 + 2560 + 25600, 128 + 2560 + 12800,
          128 + 2560 + 51200, 128 + 2560 + 25600 },
    };
    size_t c;
    for (c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        int32_t vx[3] = { cases[c][0], cases[c][2], cases[c][4] };
        int32_t vy[3] = { cases[c][1], cases[c][3], cases[c][5] };
        int ti;
        fp_tri base;
        size_t area;
        if (!fp_setup_edges(&base, vx, vy, 0, 0, W - 1, H - 1)) continue;
        area = (size_t)(base.x1 - base.x0 + 1) * (size_t)(base.y1 - base.y0 + 1);
        if (area > g_inside_cap) continue;
        for (ti = 0; ti < 3; ti++) {
            fp_tri t = base;
            t.span = test_span;
            S.t = &t;
            S.bw = base.x1 - base.x0 + 1;
            S.bh = base.y1 - base.y0 + 1;
            S.D = 1;
            memset(S.count, 0, area);
            S.delivered = 0; S.limit = 4 * (long long)area + 16; S.aborted = 0;
            S.store = NULL;
            S.check_values = 0;
            travs[ti](ctx, &t);
            S.check_values = 1;
            FPT_CHECK(S.delivered == 0 && t.st.covered == 0,
                      "collinear case %zu: %s delivered %lld pixels", c, trav_names[ti],
                      S.delivered);
            FPT_CHECK(t.st.visited <= area, "collinear case %zu: %s visited %u > box %zu",
                      c, trav_names[ti], t.st.visited, area);
        }
    }
    (void)tot;
}

int main(void)
{
    /* random triangles per kind at FASTPHONG_TEST_SCALE=1 (fpt_scaled: at
     * least 1 of each kind, 2 clamped ones so that both the clipped and the
     * unclipped variant run, at any scale) */
    static const int counts[G_COUNT] = { 1500, 400, 600, 400, 2, 400, 600 };
    static const int min_counts[G_COUNT] = { 1, 1, 1, 1, 1, 1, 2 };
    fpt_rng rng = { 0x5eed1234abcdULL };
    fp_enum err;
    fp_context *ctx = fp_context_create(NULL, W, H, 0, &err);
    totals tot[G_COUNT];
    int g, n, tri = 0;
    double cov_ratio_max = 0;

    FPT_CHECK(ctx != NULL, "fp_context_create failed: 0x%x", err);
    if (!ctx) return fpt_finish("test_forward_diff");
    memset(&S, 0, sizeof S);
    S.check_values = 1;
    memset(tot, 0, sizeof tot);

    for (g = 0; g < G_COUNT; g++) {
        long ng = fpt_scaled(counts[g], min_counts[g]);
        clock_t t0 = clock();
        for (n = 0; n < ng; n++) {
            int32_t vx[3], vy[3];
            int c0x = 0, c0y = 0, c1x = W - 1, c1y = H - 1;
            gen_triangle(&rng, g, vx, vy);
            if (g == G_CLAMPED && n % 2) {
                /* a clip rectangle (viewport) cutting the triangle: each side
                 * of the pixel box moved inwards with probability 1/2 */
                int k, bx0 = W, by0 = H, bx1 = 0, by1 = 0;
                for (k = 0; k < 3; k++) {
                    int px = vx[k] / 256, py = vy[k] / 256;
                    if (px < bx0) bx0 = px;
                    if (px > bx1) bx1 = px;
                    if (py < by0) by0 = py;
                    if (py > by1) by1 = py;
                }
                if (bx0 < 0) bx0 = 0;
                if (by0 < 0) by0 = 0;
                if (bx1 > W - 1) bx1 = W - 1;
                if (by1 > H - 1) by1 = H - 1;
                if (bx1 > bx0 && by1 > by0) {
                    if (fpt_range(&rng, 0, 1)) c0x = (int)fpt_range(&rng, bx0, bx1);
                    if (fpt_range(&rng, 0, 1)) c1x = (int)fpt_range(&rng, c0x > bx0 ? c0x : bx0, bx1);
                    if (fpt_range(&rng, 0, 1)) c0y = (int)fpt_range(&rng, by0, by1);
                    if (fpt_range(&rng, 0, 1)) c1y = (int)fpt_range(&rng, c0y > by0 ? c0y : by0, by1);
                }
            }
            S.tri_index = tri++;
            S.clip[0] = c0x; S.clip[1] = c0y; S.clip[2] = c1x; S.clip[3] = c1y;
            run_triangle(ctx, &rng, vx, vy, c0x, c0y, c1x, c1y, &tot[g], 1);
        }
        printf("%-16s %5ld random triangles, %.2f s\n", gen_names[g], ng,
               (double)(clock() - t0) / CLOCKS_PER_SEC);
    }
    run_collinear(ctx, &tot[0]);

    /* The paper's traversal on an obtuse triangle whose horizontal base
     * lies on a row of pixel centres (excluded by the top-left rule) and
     * whose lower-index base vertex has the middle x: it starts on the base
     * row moving up (the start-vertex exception), finds the reference
     * outside that horizontal edge and terminates (DIR_END) at once.
     * Public API: fp_ortho(0,64,0,64,-1,1), vertices (10,40) (20,10.5)
     * (50,10.5): CWH writes 0 pixels, Pineda and bbox 426. */
    {
        int32_t vx[3] = { 10 * 256, 20 * 256, 50 * 256 }, vy[3] = { 40 * 256, 2688, 2688 };
        int ti, x, y;
        long bf = 0;
        fp_tri base;
        fp_setup_edges(&base, vx, vy, 0, 0, W - 1, H - 1);
        for (y = base.y0; y <= base.y1; y++)
            for (x = base.x0; x <= base.x1; x++) bf += fpref_inside(vx, vy, x, y);
        for (ti = 0; ti < 3; ti++) {
            fp_tri t = base;
            size_t area = (size_t)(t.x1 - t.x0 + 1) * (size_t)(t.y1 - t.y0 + 1);
            t.nlin = t.nquad = 0;
            t.z.v = t.z.dx = t.z.dy = 0;
            t.span = test_span;
            S.t = &t; S.bw = t.x1 - t.x0 + 1; S.bh = t.y1 - t.y0 + 1; S.D = area2(vx, vy);
            memset(S.count, 0, area);
            S.store = NULL; S.delivered = 0; S.limit = 4 * (long long)area; S.aborted = 0;
            S.check_values = 0;
            travs[ti](ctx, &t);
            S.check_values = 1;
            printf("obtuse triangle, horizontal base on pixel centres: %s covered %u "
                   "(brute force %ld)\n", trav_names[ti], t.st.covered, bf);
            FPT_CHECK((long)t.st.covered == bf && S.delivered == bf,
                      "obtuse triangle with a horizontal base on pixel centres: %s covers %u "
                      "pixels, delivers %lld, brute force %ld", trav_names[ti], t.st.covered,
                      S.delivered, bf);
        }
    }

    /* Z saturation, deterministic: a sliver 1/256 px wide whose depth
     * goes from 0.95 on its long edge to 0.05 at the opposite vertex (an
     * edge-on triangle).  Every covered centre lies on the long edge, so its
     * depth is 0.95 (the same through the public API: fp_ortho(0,1024,0,1024,
     * -1,1), vertices (10.5,10.5,-0.9) (1010.5,510.5,-0.9) (510.5+1/256,260.5,
     * 0.9) leave depth 0 in 250 of the 374 pixels written). */
    {
        int32_t vx[3] = { 2688, 130689, 258688 }, vy[3] = { 2688, 66688, 130688 };
        double zv[3] = { 0.95 * 4294967295.0, 0.05 * 4294967295.0, 0.95 * 4294967295.0 };
        fp_tri t;
        int x, y, covered = 0, wrong = 0;
        double worst = 0;
        FPT_CHECK(area2(vx, vy) > 0, "steep sliver is not counter-clockwise");
        fp_setup_edges(&t, vx, vy, 0, 0, W - 1, H - 1);
        t.z = fp_setup_plane(&t, zv[0], zv[1], zv[2], FP_ZFRAC);
        for (y = t.y0; y <= t.y1; y++)
            for (x = t.x0; x <= t.x1; x++) {
                double z, e;
                if (!fpref_inside(vx, vy, x, y)) continue;
                covered++;
                z = fp_unfix(fp_lin_at(&t.z, x - t.ox, y - t.oy), FP_ZFRAC);
                e = fabs(z - zv[0]);
                if (e > worst) worst = e;
                if (e > 1.0) wrong++;   /* one depth unit */
            }
        printf("steep sliver: %d covered, %d with |Z error| > 1 depth unit (worst %.3g)\n",
               covered, wrong, worst);
        FPT_CHECK(covered > 300, "steep sliver covers %d pixels", covered);
        FPT_CHECK(wrong == 0, "steep sliver: %d of %d covered pixels have a wrong Z "
                  "(worst error %.3g depth units): Z plane saturated", wrong, covered, worst);
    }

    /* a quadratic that does exceed 2^21 in the box must be refused */
    {
        int32_t vx[3] = { 0, 4096 * 256, 0 }, vy[3] = { 0, 0, 4096 * 256 };
        fp_tri t;
        double T[6] = { 0, 0, 0, 0, 0.25, 0 };  /* 0.25 * 4096^2 = 2^22 */
        double T2[6] = { 0, 0, 0, 0, 0.1, 0 };  /* 0.1 * 4096^2 < 2^21 */
        fp_setup_edges(&t, vx, vy, 0, 0, W - 1, H - 1);
        FPT_CHECK(fp_funit_load_quadratic(&t, T, 0, 0) == -1,
                  "a quadratic reaching 2^22 in the box was accepted");
        FPT_CHECK(fp_funit_load_quadratic(&t, T2, 0, 0) == 0,
                  "a quadratic within 2^21 in the box was refused");
    }

    printf("%-16s %6s %10s %12s %12s %12s %12s %9s\n", "kind", "tris", "covered",
           "visited-cwh", "visited-pin", "visited-bbox", "bbox-area", "cwh>pin");
    for (g = 0; g < G_COUNT; g++) {
        totals *t = &tot[g];
        printf("%-16s %6lld %10lld %12lld %12lld %12lld %12lld %9lld\n", gen_names[g], t->tris,
               t->covered, t->visited[0], t->visited[1], t->visited[2], t->bbox_area,
               t->cwh_more);
        FPT_CHECK(t->tris > 0, "%s: no triangle had a pixel centre", gen_names[g]);
        FPT_CHECK(t->cover_bad == 0, "%s: %lld pixels delivered != once-if-inside",
                  gen_names[g], t->cover_bad);
        FPT_CHECK(t->stat_bad == 0, "%s: %lld triangle(s) with wrong stats", gen_names[g],
                  t->stat_bad);
        FPT_CHECK(t->hash_bad == 0, "%s: %lld traversal(s) with different registers",
                  gen_names[g], t->hash_bad);
        FPT_CHECK(t->aborted == 0, "%s: %lld runaway traversal(s)", gen_names[g], t->aborted);
        FPT_CHECK(t->coef_bad == 0, "%s: %lld quadratic coefficient(s) off by > 2^-41",
                  gen_names[g], t->coef_bad);
        if (t->coef_ratio > cov_ratio_max) cov_ratio_max = t->coef_ratio;
    }
    printf("pixel deliveries checked: %lld (all traversals)\n", S.pixels_checked);
    printf("quadratics: max |err| %.3g, max err/bound %.4f, over bound %lld; "
           "coefficient rounding max %.4f x 2^-41\n",
           S.q_err, S.q_ratio, S.q_over, cov_ratio_max);
    printf("linear:     max |err| %.3g, max err/bound %.4f, over bound %lld\n",
           S.l_err, S.l_ratio, S.l_over);
    printf("quadratics over bound + re-expansion rounding: %lld\n", S.q_over_slack);
    printf("Z:          max |err| %.3g depth units, max err/bound %.4g, over documented "
           "bound %lld, over bound+set-up slack %lld\n",
           S.z_err, S.z_ratio, S.z_over, S.z_over_slack);
    printf("Z worst: tri %d (%d,%d) (%d,%d) (%d,%d) [1/256 px], z*(2^32-1) = %.17g %.17g %.17g,\n"
           "  pixel (%d,%d): register %.17g, exact %.17g\n", S.z_worst_tri,
           S.z_worst_v[0], S.z_worst_v[3], S.z_worst_v[1], S.z_worst_v[4], S.z_worst_v[2],
           S.z_worst_v[5], S.z_worst_zv[0], S.z_worst_zv[1], S.z_worst_zv[2], S.z_worst_x,
           S.z_worst_y, S.z_worst_got, S.z_worst_ref);
    FPT_CHECK(S.exact_bad == 0, "%lld register values differ from the integer polynomial",
              S.exact_bad);
    FPT_CHECK(S.diff_bad == 0, "%lld difference registers wrong", S.diff_bad);
    FPT_CHECK(S.cross_bad == 0, "%lld pixels with registers differing between traversals",
              S.cross_bad);
    FPT_CHECK(S.outside_box == 0, "%lld pixels delivered outside the bounding box",
              S.outside_box);
    FPT_CHECK(S.q_over_slack == 0, "%lld quadratic values beyond 2^-41 (1+|u|+|v|+|uv|+u^2+v^2)"
              " + re-expansion rounding", S.q_over_slack);
    FPT_CHECK(S.l_over == 0, "%lld linear values beyond 2^-33 (1+|u|+|v|)", S.l_over);
    printf("Z without saturation: max |err| %.3g depth units, max err/documented bound %.4g\n",
           S.z_err_ns, S.z_ratio_ns);
    printf("Z planes saturated by fp_fix: %lld triangles, %lld pixels wrong there\n",
           S.z_sat_tris, S.z_over_sat);
    FPT_CHECK(S.z_over_slack == 0, "%lld Z values beyond 2^-(FP_ZFRAC+1) (1+|u-ua|+|v-va|) + set-up "
              "rounding", S.z_over_slack);
    FPT_CHECK(S.z_over_sat == 0, "%lld Z values wrong on %lld steep slivers whose Z "
              "increments saturate at 2^62 (fp_setup_plane/fp_fix, FP_ZFRAC)",
              S.z_over_sat, S.z_sat_tris);
    free(g_inside);
    free(S.count);
    fp_context_destroy(ctx);
    return fpt_finish("test_forward_diff");
}
