/*
 * quadratic.c - the fast-Phong quadratics of one triangle (paper Section IV).
 *
 * Construction (fp_quadratic(), per context):
 *   TAYLOR_CENTROID / TAYLOR_VERTEX  Bishop & Weimer: the normal is modelled
 *       as linear in screen space, N = A u + B v + C, and (N.L)/|N| is
 *       replaced by its second-order Taylor series about the centroid or
 *       about the top vertex (the paper's start vertex).  L, H and the
 *       attenuation are taken at the expansion point.
 *   FIT6  the quadratic through the exact values at the three vertices and
 *       the three edge midpoints (Barrera, Hast & Bengtsson).  Exact values
 *       use the perspective-correct normal and eye position and, for
 *       positional lights or a local viewer, L and H at each sample.  Two
 *       triangles sharing an edge sample it at the same three points, and a
 *       quadratic on a line is fixed by three values, so neighbours agree
 *       along the edge: no seams.
 * Specular (fp_specular_mode()):
 *   POWER_TABLE  a quadratic S of N.H/|N|; the pixel takes pow(S) from a
 *       table (Bishop & Weimer).
 *   QUADRATIC    one quadratic G of the whole term (N.H/|N|)^p, as the paper
 *       reads ("by the same method"): for Taylor by the chain rule from S's
 *       series, for FIT6 through samples of the power.
 * Folding (skip what the scene does not need): when a light's diffuse
 *   quadratic D is positive over the whole triangle (its exact minimum over
 *   the triangle, fp_quad_range) no clamp is needed, so dcol*D (and with
 *   QUADRATIC specular scol*G, whose N.L > 0 gate is then always open) is
 *   added into the three per-channel quadratics F_R, F_G, F_B, which also
 *   carry the constant emission and ambient terms.  A triangle lit only by
 *   such lights costs three quadratics (six additions) per pixel whatever
 *   the number of lights: the paper's per-R,G,B function unit.  Lights that
 *   cross the terminator keep their own D (clamped per pixel) and S or G.
 *   With colour material the material varies per pixel: nothing folds.
 * Error-bounded mode (fp_tolerance(), in 1/255 units, > 0):
 *   triangles smaller than fp_fast_min_area pixels are shaded exactly (a
 *   quadratic's set-up, with the error check and the fallbacks it finds,
 *   costs more than exact shading saves on them), and so are those
 *   with a light whose specular term has its terminator inside the
 *   triangle (GL's N.L > 0 gate is a step there).  The others are checked
 *   in two steps:
 *   1. the a-priori bound (light_bound, quadratic.h), O(1): the 6-point
 *      fit's error from the vertex normals' rate of turn, the light
 *      direction's (positional lights) and the triangle's size; the
 *      highlight's from the shininess and the fit's range, or, for a
 *      positional light, from the cones that hold N and H.  It applies to
 *      the 6-point fit with an infinite viewer, no colour material and
 *      lights without spot or attenuation, and adds the registers'
 *      rounding and the power table's error.  A proof: a triangle it
 *      admits is within the tolerance at every pixel (up to the float
 *      arithmetic of both colours, 1e-5).
 *   2. where the bound does not admit the triangle: below
 *      FP_ESTIMATE_MIN_AREA pixels it is shaded exactly; larger ones are
 *      estimated by samples: the fast colour and the exact per-pixel Phong
 *      colour are compared at the 45 points of the order-8 barycentric
 *      lattice plus the interior critical point of every quadratic (where
 *      a highlight peaks or a terminator bends), and the triangle is shaded
 *      exactly when the largest channel difference exceeds the tolerance.
 *      This is an estimate, not a proof: the error between samples is
 *      bounded only by the smoothness of the shading over the lattice
 *      spacing (tests and bench/accuracy measure the result).
 */
#include "context.h"
#include "setup.h"
#include "quadratic.h"
#include <math.h>
#include <string.h>

/* FP_FAST_MIN_AREA (fastphong.h, fp_fast_min_area), the default of
 * ctx->fast_min_area: below it exact shading is cheaper.  Measured in
 * instructions (callgrind, fp_scene_draw, tolerance 1, one thread) with the
 * threshold swept over 24 ... 8000 and infinity: the total falls until
 * about 2000 on every scene (bunny 2048^2 756.7 M at 24, 467.6 M from 384
 * on; teapot 2048^2 220.1 M at 24, 164.2 M at 2000, 167.4 M at 8000;
 * default 4096^2 586.0 M at 24, 526.0 M at 2000, 546.6 M at 8000); the
 * triangles of the bunny at 1024^2 and 2048^2 and of spot and teapot at
 * 1024^2 all lie below it. */
/* pixels: below, a triangle the a-priori bound does not admit is shaded
 * exactly instead of estimated by samples (45 samples of both colours cost
 * more than exact shading of that many pixels).  Measured by instruction
 * count, bunny 2048^2, tolerance 1, one frame: 0 px (every triangle the
 * bound leaves is sampled) 1.85 G, 64 px 1.56 G, 96 px 1.42 G, 128 px and
 * 160 px 1.42 G. */
#define FP_ESTIMATE_MIN_AREA 128.0
/* Error estimate: the barycentric lattice of this order (45 points).
 * Measured at 1024^2 with tolerance 1: order 4 (15 points) let 3/255
 * through on the teapot with the 6-point fit and 7/255 with Taylor; order 6
 * held the fit to 1/255 but not Taylor; order 8 holds both to <= 2/255 on
 * every shared mesh and built-in scene. */
#define FP_ESTIMATE_ORDER 8
#define FP_ESTIMATE_POINTS ((FP_ESTIMATE_ORDER + 1) * (FP_ESTIMATE_ORDER + 2) / 2)

double fp_quad_eval(const fp_quad *f, double u, double v)
{
    const double *t = f->t;
    return t[0] + t[1] * u + t[2] * v + t[3] * u * v + t[4] * u * u + t[5] * v * v;
}

static void range_add(double x, double *mn, double *mx)
{
    if (x < *mn) *mn = x;
    if (x > *mx) *mx = x;
}

void fp_quad_range(const fp_quad *f, const double U[3], const double V[3],
                   double *fmin, double *fmax)
{
    const double *t = f->t;
    double mn = INFINITY, mx = -INFINITY, det;
    int i;
    for (i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        double du = U[j] - U[i], dv = V[j] - V[i];
        /* f(P_i + s d) = a s^2 + b s + c */
        double a = t[3] * du * dv + t[4] * du * du + t[5] * dv * dv;
        double b = t[1] * du + t[2] * dv + t[3] * (U[i] * dv + V[i] * du) +
                   2.0 * t[4] * U[i] * du + 2.0 * t[5] * V[i] * dv;
        range_add(fp_quad_eval(f, U[i], V[i]), &mn, &mx);
        if (a != 0.0) {
            double s = -b / (2.0 * a);
            if (s > 0.0 && s < 1.0)
                range_add(fp_quad_eval(f, U[i] + s * du, V[i] + s * dv), &mn, &mx);
        }
    }
    /* interior critical point: [2t4 t3; t3 2t5] x = -[t1; t2] */
    det = 4.0 * t[4] * t[5] - t[3] * t[3];
    if (det != 0.0) {
        double u = (-2.0 * t[5] * t[1] + t[3] * t[2]) / det;
        double v = (-2.0 * t[4] * t[2] + t[3] * t[1]) / det;
        double a2 = (U[1] - U[0]) * (V[2] - V[0]) - (U[2] - U[0]) * (V[1] - V[0]);
        double l1 = ((U[2] - U[0]) * (v - V[0]) - (u - U[0]) * (V[2] - V[0])) / -a2;
        double l2 = ((U[1] - U[0]) * (v - V[0]) - (u - U[0]) * (V[1] - V[0])) / a2;
        if (l1 >= 0.0 && l2 >= 0.0 && l1 + l2 <= 1.0)
            range_add(fp_quad_eval(f, u, v), &mn, &mx);
    }
    *fmin = mn;
    *fmax = mx;
}

/* (a u + b v + c) as an affine form */
typedef struct { double a, b, c; } affine;

static void quad_add_product(fp_quad *f, double k, affine p, affine r)
{
    f->t[0] += k * p.c * r.c;
    f->t[1] += k * (p.a * r.c + r.a * p.c);
    f->t[2] += k * (p.b * r.c + r.b * p.c);
    f->t[3] += k * (p.a * r.b + r.a * p.b);
    f->t[4] += k * p.a * r.a;
    f->t[5] += k * p.b * r.b;
}

/* Barycentric coordinates as affine forms of (u, v). */
static void barycentric_forms(const double U[3], const double V[3], affine l[3])
{
    double a2 = (U[1] - U[0]) * (V[2] - V[0]) - (U[2] - U[0]) * (V[1] - V[0]);
    int i;
    for (i = 0; i < 3; i++) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        /* lambda_i = area(P, Pj, Pk) / area */
        l[i].a = (V[j] - V[k]) / a2;
        l[i].b = (U[k] - U[j]) / a2;
        l[i].c = (U[j] * V[k] - U[k] * V[j]) / a2;
    }
}

/* fp_quad_fit6 with the barycentric forms given */
static void fit6_forms(const double f[6], const affine l[3], fp_quad *out)
{
    affine one = { 0, 0, 1 };
    int i;
    memset(out, 0, sizeof *out);
    for (i = 0; i < 3; i++) {
        int j = (i + 1) % 3;
        /* vertex basis lambda_i (2 lambda_i - 1), edge basis 4 lambda_i lambda_j */
        quad_add_product(out, 2.0 * f[i], l[i], l[i]);
        quad_add_product(out, -f[i], l[i], one);
        quad_add_product(out, 4.0 * f[3 + i], l[i], l[j]);
    }
}

void fp_quad_fit6(const double f[6], const double U[3], const double V[3],
                  fp_quad *out)
{
    affine l[3];
    barycentric_forms(U, V, l);
    fit6_forms(f, l, out);
}

#define FP_LEBESGUE_FIT6 (5.0 / 3.0)

int fp_dir_bound(const double U[3], const double V[3], const double M[3][3],
                 double *kappa, double d[3], double *cosr)
{
    affine l[3];
    double A[3] = { 0, 0, 0 }, B[3] = { 0, 0, 0 }, len[3], dl, mmin = INFINITY, cmin = INFINITY, G2;
    int i, k;
    barycentric_forms(U, V, l);
    d[0] = d[1] = d[2] = 0.0;
    for (i = 0; i < 3; i++) {
        len[i] = sqrt(M[i][0] * M[i][0] + M[i][1] * M[i][1] + M[i][2] * M[i][2]);
        if (!(len[i] > 0.0)) return 0;
        for (k = 0; k < 3; k++) {
            A[k] += l[i].a * M[i][k];
            B[k] += l[i].b * M[i][k];
            d[k] += M[i][k] / len[i];
        }
    }
    dl = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(dl > 0.0)) return 0;
    for (k = 0; k < 3; k++) d[k] /= dl;
    for (i = 0; i < 3; i++) {
        double md = M[i][0] * d[0] + M[i][1] * d[1] + M[i][2] * d[2];
        if (md < mmin) mmin = md;
        if (md / len[i] < cmin) cmin = md / len[i];
    }
    if (!(mmin > 0.0) || !(cmin > 0.0)) return 0;
    {   /* G: the largest singular value of [A B] */
        double aa = A[0] * A[0] + A[1] * A[1] + A[2] * A[2];
        double ab = A[0] * B[0] + A[1] * B[1] + A[2] * B[2];
        double bb = B[0] * B[0] + B[1] * B[1] + B[2] * B[2];
        double h = 0.5 * (aa - bb);
        G2 = 0.5 * (aa + bb) + sqrt(h * h + ab * ab);
    }
    *kappa = sqrt(G2) / mmin;
    *cosr = cmin > 1.0 ? 1.0 : cmin;
    return *kappa < INFINITY;   /* NaN, overflow: no bound */
}

double fp_enclosing_radius(const double U[3], const double V[3], double c[2])
{
    /* longest edge i -> i+1; the triangle is obtuse or right at the
     * opposite vertex when the angle there is >= 90 degrees */
    double e2[3], best = 0.0;
    int i, j = 0;
    for (i = 0; i < 3; i++) {
        int n = (i + 1) % 3;
        e2[i] = (U[n] - U[i]) * (U[n] - U[i]) + (V[n] - V[i]) * (V[n] - V[i]);
        if (e2[i] > e2[j]) j = i;
    }
    if (e2[j] >= e2[(j + 1) % 3] + e2[(j + 2) % 3]) {
        c[0] = 0.5 * (U[j] + U[(j + 1) % 3]);
        c[1] = 0.5 * (V[j] + V[(j + 1) % 3]);
    } else {   /* acute: the circumcentre */
        double bx = U[1] - U[0], by = V[1] - V[0], cx = U[2] - U[0], cy = V[2] - V[0];
        double d = 2.0 * (bx * cy - by * cx), b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
        c[0] = U[0] + (cy * b2 - by * c2) / d;
        c[1] = V[0] + (bx * c2 - cx * b2) / d;
    }
    for (i = 0; i < 3; i++) {
        double r2 = (U[i] - c[0]) * (U[i] - c[0]) + (V[i] - c[1]) * (V[i] - c[1]);
        if (r2 > best) best = r2;
    }
    return sqrt(best);
}

double fp_fit6_dot_bound(double kn, double kl, double R)
{
    /* (1 + Lambda) / sqrt(3) (x)^3: quadratic.h */
    double x = (kn + kl) * R, e = (1.0 + FP_LEBESGUE_FIT6) * 0.57735026918962584 * x * x * x;
    return e < INFINITY ? e : INFINITY;
}

static int sampling = 1;

void fp_quadratic_sampling(int on)
{
    sampling = on;
}

int fp_bw_taylor(const double A[3], const double B[3], const double C[3],
                 const float L[3], double T[6])
{
    double a = L[0] * A[0] + L[1] * A[1] + L[2] * A[2];
    double b = L[0] * B[0] + L[1] * B[1] + L[2] * B[2];
    double c = L[0] * C[0] + L[1] * C[1] + L[2] * C[2];
    double d = A[0] * A[0] + A[1] * A[1] + A[2] * A[2];
    double e = 2.0 * (A[0] * B[0] + A[1] * B[1] + A[2] * B[2]);
    double f = B[0] * B[0] + B[1] * B[1] + B[2] * B[2];
    double g = 2.0 * (A[0] * C[0] + A[1] * C[1] + A[2] * C[2]);
    double h = 2.0 * (B[0] * C[0] + B[1] * C[1] + B[2] * C[2]);
    double i = C[0] * C[0] + C[1] * C[1] + C[2] * C[2];
    double si, i15, i25;
    if (!(i > 1e-30)) return 0;
    si = sqrt(i);
    i15 = i * si;
    i25 = i15 * i;
    T[0] = c / si;
    T[1] = (a * i - c * g / 2.0) / i15;
    T[2] = (b * i - c * h / 2.0) / i15;
    T[3] = (3.0 * c * g * h - 2.0 * i * (a * h + b * g + c * e)) / (4.0 * i25);
    T[4] = (3.0 * c * g * g - 4.0 * i * (a * g + c * d)) / (8.0 * i25);
    T[5] = (3.0 * c * h * h - 4.0 * i * (b * h + c * f)) / (8.0 * i25);
    return 1;
}

/* Series T about (ue, ve) re-expressed in the local frame. */
static void shift_series(const double T[6], double ue, double ve, fp_quad *out)
{
    out->t[0] = T[0] - T[1] * ue - T[2] * ve + T[3] * ue * ve + T[4] * ue * ue + T[5] * ve * ve;
    out->t[1] = T[1] - T[3] * ve - 2.0 * T[4] * ue;
    out->t[2] = T[2] - T[3] * ue - 2.0 * T[5] * ve;
    out->t[3] = T[3];
    out->t[4] = T[4];
    out->t[5] = T[5];
}

/* Series of s^p from the series S of s (chain rule, second order). */
static void power_series(const double S[6], double p, double G[6])
{
    double s = S[0], su = S[1], sv = S[2], suv = S[3], suu = 2.0 * S[4], svv = 2.0 * S[5];
    double g0, g1, g2;
    if (!(s > 0.0)) { memset(G, 0, 6 * sizeof *G); return; }
    g0 = pow(s, p);
    g1 = p * g0 / s;                                  /* p s^(p-1)     */
    g2 = p * (p - 1.0) * g0 / (s * s);                /* p(p-1)s^(p-2) */
    G[0] = g0;
    G[1] = g1 * su;
    G[2] = g1 * sv;
    G[3] = g2 * su * sv + g1 * suv;
    G[4] = 0.5 * (g2 * su * su + g1 * suu);
    G[5] = 0.5 * (g2 * sv * sv + g1 * svv);
}

/* ---- exact values at a point: what FP_PHONG computes there ------------ */

typedef struct sampler {
    const fp_tri *t;
    const fp_wvert *const *w;
    const double *q;
    double sign;               /* -1 for the back face of two-sided lighting */
    affine l[3];               /* screen-space barycentrics */
} sampler;

static void sample_inputs(const sampler *s, double u, double v, float n[3],
                          float p[3], float c[4])
{
    double b[3], sum = 0.0, nn[3] = { 0, 0, 0 }, l2;
    int i, k;
    for (i = 0; i < 3; i++) {
        b[i] = (s->l[i].a * u + s->l[i].b * v + s->l[i].c) * s->q[i];
        sum += b[i];
    }
    for (i = 0; i < 3; i++) b[i] /= sum;
    for (k = 0; k < 3; k++) {
        double pk = 0.0;
        for (i = 0; i < 3; i++) {
            nn[k] += b[i] * s->w[i]->v->a[FP_VA_NORMAL + k];
            pk += b[i] * s->w[i]->v->a[FP_VA_EYE + k];
        }
        p[k] = (float)pk;
    }
    l2 = nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2];
    l2 = l2 > 0.0 ? s->sign / sqrt(l2) : 0.0;
    for (k = 0; k < 3; k++) n[k] = (float)(nn[k] * l2);
    if (c)
        for (k = 0; k < 4; k++) {
            double ck = 0.0;
            for (i = 0; i < 3; i++) ck += b[i] * s->w[i]->v->a[FP_VA_COLOR + k];
            c[k] = (float)ck;
        }
}

/* Exact N.L, N.H and the specular power for light l at a point with
 * normal n and eye position pos (sample_inputs). */
static void sample_light(const fp_lightset *ls, const fp_light_eye *l, const float n[3],
                         const float pos[3], double p, double *D, double *S, double *G)
{
    float L[3], H[3], att;
    fp_light_vectors_inline(ls, l, pos, L, H, &att, 0);
    *D = fp_dot3(n, L);
    *S = fp_dot3(n, H);
    if (G) *G = *S > 0.0 ? pow(*S, p) : 0.0;   /* only for QUADRATIC specular */
}

/* ---- the a-priori bound, per light (quadratic.h) ------------------------ */

static double clamp1(double x)
{
    return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x);
}

/* Adds light l's share of the bound to berr[3], per channel: dcol E for
 * the diffuse term, E = fp_fit6_dot_bound(kn, kl, R) plus the register
 * rounding.  The highlight: with H constant (directional light), p
 * s^(p-1) E with s at most the fit's maximum plus E, plus the power
 * table's error, and the N.L > 0 gate must agree with the exact one
 * (D's range mn, mx clear of 0 by E); with H varying (positional light),
 * only the bound on both sides' highlight values: the exact N.H is at
 * most cos(angle(d, Hc) - rn - rH) (the normals' cap of radius rn about d,
 * H within rH of Hc = H(dL): dH = (I - HH^T) dL / |L + z| and |L + z| =
 * 2 cos(alpha/2), alpha the angle between L and the viewer's +z), the
 * fast one at most the table at the fit's maximum.  Returns 0 when there
 * is no bound. */
static int light_bound(const fp_light_eye *l, const fp_wvert *const *w, const double q[3],
                       const double U[3], const double V[3], double kn, const double dn[3],
                       double cosn, double R, double qround, double shin, int has_s,
                       double mn, double mx, const fp_quad *Sq, const float dcol[3],
                       const float scol[3], double berr[3])
{
    double kl = 0.0, dl[3] = { 0, 0, 0 }, cosl = 1.0, E, es = 0.0, smn, smx;
    double tab = shin >= 2.0 ? shin * (shin - 1.0) / (8.0 * FP_POW_TABLE_SIZE * FP_POW_TABLE_SIZE)
                             : 0.0;
    int i, k;
    if (l->positional) {
        double ML[3][3];
        for (i = 0; i < 3; i++)
            for (k = 0; k < 3; k++) ML[i][k] = q[i] * (l->pos[k] - w[i]->v->a[FP_VA_EYE + k]);
        if (!fp_dir_bound(U, V, ML, &kl, dl, &cosl)) return 0;
    }
    E = fp_fit6_dot_bound(kn, kl, R) + qround;
    if (!(E < 1.0)) return 0;
    if (has_s) {
        fp_quad_range(Sq, U, V, &smn, &smx);
        if (!l->positional) {
            double smax = clamp1(smx + E);
            if (mn > 0.0 ? !(mn - E > 0.0) : !(mx + E < 0.0)) return 0;
            if (smax < 0.0) smax = 0.0;
            es = shin * (shin == 1.0 ? 1.0 : pow(smax, shin - 1.0)) * E + tab;
        } else {
            double rn = acos(cosn), rl = acos(cosl), amax = acos(clamp1(dl[2])) + rl;
            double hc[3], hl, th, shi = 1.0, sf = clamp1(smx + qround);
            if (amax < 3.0) {
                hc[0] = dl[0]; hc[1] = dl[1]; hc[2] = dl[2] + 1.0;
                hl = sqrt(hc[0] * hc[0] + hc[1] * hc[1] + hc[2] * hc[2]);
                th = acos(clamp1((dn[0] * hc[0] + dn[1] * hc[1] + dn[2] * hc[2]) / hl)) - rn -
                     rl / (2.0 * cos(0.5 * amax));
                if (th > 0.0) shi = cos(th);
            }
            if (sf < 0.0) sf = 0.0;
            es = pow(shi, shin);
            if (pow(sf, shin) + tab > es) es = pow(sf, shin) + tab;
        }
        es += 1e-6;
    }
    for (k = 0; k < 3; k++) berr[k] += dcol[k] * E + scol[k] * es;
    return 1;
}

/* ---- set-up ---------------------------------------------------------------- */

/* Load f into the next quadratic register of t; remember it for the error
 * estimate.  Returns the register, or -1 when out of range. */
static int load(fp_tri *t, const fp_quad *f, fp_quad *loaded)
{
    int r = fp_funit_load_quadratic(t, f->t, 0.0, 0.0);
    if (r >= 0) loaded[r] = *f;
    return r;
}

static int quadratic_setup(const fp_context *ctx, fp_tri *t, const fp_wvert *w[3],
                           const double q[3], int face, fp_fallback *why);

/* Too small (error-bounded mode only) is decided first, before the big
 * set-up's frame and initialisations: the area from the integer vertices.
 * Twice the area in 1/256-pixel units squared is exact in int64_t and in
 * a double (|coordinates| < 2^24, setup.c: below 2^53); quadratic_setup's
 * area from pixel-unit doubles is exact too (differences of multiples of
 * 1/256 below 2^25, products of 52 bits), so both give the same value and
 * the same decision. */
int fp_quadratic_setup(const fp_context *ctx, fp_tri *t, const fp_wvert *w[3],
                       const double q[3], int face, fp_fallback *why)
{
    if (ctx->tolerance > 0.0f) {
        const int64_t c2 = (int64_t)(t->vx[1] - t->vx[0]) * (t->vy[2] - t->vy[0]) -
                           (int64_t)(t->vx[2] - t->vx[0]) * (t->vy[1] - t->vy[0]);
        if (0.5 * ((double)c2 / 65536.0) < (double)ctx->fast_min_area) {
            *why = FP_FALLBACK_SMALL;
            return 0;
        }
    }
    return quadratic_setup(ctx, t, w, q, face, why);
}

static int quadratic_setup(const fp_context *ctx, fp_tri *t, const fp_wvert *w[3],
                           const double q[3], int face, fp_fallback *why)
{
    fp_shade *sh = &t->sh;
    const fp_derived *d = &ctx->derived;
    const fp_lightset *ls = &d->lights;
    const int fit = ctx->quadratic == FP_QUADRATIC_FIT6;
    const int spec_quad = ctx->specular_mode == FP_SPECULAR_QUADRATIC;
    const double shin = sh->mat.shininess;
    double U[3], V[3], ue, ve, A[3], B[3], Ce[3], P[3] = { 0, 0, 0 }, area;
    fp_quad F[3], Dq[FP_MAX_LIGHTS], Sq[FP_MAX_LIGHTS];
    int has_s[FP_MAX_LIGHTS], fold[FP_MAX_LIGHTS];
    float dcol[FP_MAX_LIGHTS][3], scol[FP_MAX_LIGHTS][3];
    fp_quad loaded[FP_MAX_QUAD];
    float sn[6][3], sp[6][3];
    sampler smp;
    int i, k, n = 0, bounded;
    double kn = 0.0, dn[3] = { 0, 0, 1 }, cosn = 1.0, R = 0.0, qround, berr[3] = { 0, 0, 0 };

    for (i = 0; i < 3; i++) {
        U[i] = t->vx[i] / 256.0 - (t->ox + 0.5);
        V[i] = t->vy[i] / 256.0 - (t->oy + 0.5);
    }
    area = 0.5 * ((U[1] - U[0]) * (V[2] - V[0]) - (U[2] - U[0]) * (V[1] - V[0]));
    smp.t = t; smp.w = w; smp.q = q; smp.sign = face ? -1.0 : 1.0;

    /* Error-bounded mode: the a-priori bound (quadratic.h) where it
     * applies: the 6-point fit, no colour material, an infinite viewer,
     * lights without spot or attenuation, the specular power from the
     * table with p = 1 or p >= 2 (the table's error is bounded there). */
    bounded = ctx->tolerance > 0.0f && fit && !spec_quad && !sh->cm && !ls->local_viewer &&
              (!sh->any_spec || shin == 1.0 || shin >= 2.0);
    for (i = 0; bounded && i < ls->n; i++)
        if (ls->l[i].spot || ls->l[i].attenuated) bounded = 0;
    if (bounded) {
        double M[3][3], cc[2];
        for (i = 0; i < 3; i++)
            for (k = 0; k < 3; k++) M[i][k] = smp.sign * q[i] * w[i]->v->a[FP_VA_NORMAL + k];
        bounded = fp_dir_bound(U, V, M, &kn, dn, &cosn);
        R = fp_enclosing_radius(U, V, cc);
    }
    /* No bound applies and the estimate would not be sampled: the end of
     * this function shades the triangle exactly whatever its quadratics,
     * so they are not built.  (Building them, a quadratic out of range
     * would have given FP_FALLBACK_RANGE; the pixels are the same.) */
    if (!bounded && ctx->tolerance > 0.0f && (area < FP_ESTIMATE_MIN_AREA || !sampling)) {
        *why = FP_FALLBACK_TOLERANCE;
        return 0;
    }
    {
        /* register rounding of a quadratic (interp.h) over the bounding
         * box, and the float conversion of its value */
        double bu = t->x1 - t->x0 + 1, bv = t->y1 - t->y0 + 1;
        qround = (1.0 + bu + bv + bu * bv + bu * bu + bv * bv) * (1.0 / 2199023255552.0) + 1e-6;
    }
    barycentric_forms(U, V, smp.l);

    /* expansion point (Taylor) and the point where L, H, att are taken */
    if (ctx->quadratic == FP_QUADRATIC_TAYLOR_VERTEX) {
        int e = 0;
        for (k = 1; k < 3; k++) if (t->vy[k] > t->vy[e]) e = k;
        ue = U[e]; ve = V[e];
    } else {
        ue = (U[0] + U[1] + U[2]) / 3.0;
        ve = (V[0] + V[1] + V[2]) / 3.0;
    }
    for (k = 0; k < 3; k++) {
        double Co;
        fp_setup_gradient(t, smp.sign * w[0]->v->a[FP_VA_NORMAL + k],
                          smp.sign * w[1]->v->a[FP_VA_NORMAL + k],
                          smp.sign * w[2]->v->a[FP_VA_NORMAL + k], &A[k], &B[k], &Co);
        Ce[k] = Co + A[k] * ue + B[k] * ve;
        if (ls->needs_eye_pos) {
            double gx, gy, o;
            fp_setup_gradient(t, w[0]->v->a[FP_VA_EYE + k], w[1]->v->a[FP_VA_EYE + k],
                              w[2]->v->a[FP_VA_EYE + k], &gx, &gy, &o);
            P[k] = o + gx * ue + gy * ve;
        }
    }

    if (fit) {
        /* the six samples' normals and eye positions, shared by the lights */
        static const double bu[6][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
                                         { .5, .5, 0 }, { 0, .5, .5 }, { .5, 0, .5 } };
        for (k = 0; k < 6; k++) {
            double u = bu[k][0] * U[0] + bu[k][1] * U[1] + bu[k][2] * U[2];
            double v = bu[k][0] * V[0] + bu[k][1] * V[1] + bu[k][2] * V[2];
            sample_inputs(&smp, u, v, sn[k], sp[k], NULL);
        }
    }
    for (k = 0; k < 3; k++) sh->amb[k] = ls->global_ambient[k];
    for (i = 0; i < ls->n; i++) {
        const fp_light_eye *l = &ls->l[i];
        float Pf[3], L[3], H[3], att;
        double T[6], Ts[6], mn, mx;
        Pf[0] = (float)P[0]; Pf[1] = (float)P[1]; Pf[2] = (float)P[2];
        fp_light_vectors(ls, l, Pf, L, H, &att);
        if (att == 0.0f) continue;
        for (k = 0; k < 3; k++) sh->amb[k] += att * l->ambient[k];
        has_s[n] = sh->any_spec && (l->specular[0] != 0.0f || l->specular[1] != 0.0f ||
                                    l->specular[2] != 0.0f);
        if (fit) {
            double fd[6], fs[6], fg[6];
            for (k = 0; k < 6; k++)
                sample_light(ls, l, sn[k], sp[k], shin, &fd[k], &fs[k], spec_quad ? &fg[k] : NULL);
            fit6_forms(fd, smp.l, &Dq[n]);
            fit6_forms(spec_quad ? fg : fs, smp.l, &Sq[n]);
        } else {
            if (!fp_bw_taylor(A, B, Ce, L, T)) { *why = FP_FALLBACK_RANGE; return 0; }
            shift_series(T, ue, ve, &Dq[n]);
            if (has_s[n]) {
                if (!fp_bw_taylor(A, B, Ce, H, Ts)) { *why = FP_FALLBACK_RANGE; return 0; }
                if (spec_quad) {
                    double G[6];
                    power_series(Ts, shin, G);
                    shift_series(G, ue, ve, &Sq[n]);
                } else {
                    shift_series(Ts, ue, ve, &Sq[n]);
                }
            }
        }
        for (k = 0; k < 3; k++) {
            dcol[n][k] = att * l->diffuse[k] * (sh->trk & FP_TRK_DIFFUSE ? 1.0f : sh->mat.diffuse[k]);
            scol[n][k] = att * l->specular[k] * (sh->trk & FP_TRK_SPECULAR ? 1.0f : sh->mat.specular[k]);
        }
        fp_quad_range(&Dq[n], U, V, &mn, &mx);
        fold[n] = !sh->cm && mn > 0.0;
        /* Error-bounded mode and a terminator inside the triangle with a
         * highlight term: GL switches the specular off where N.L <= 0, a
         * step that no sampling of the quadratic can bound (measured: 33/255
         * at shininess 1 in a one-pixel band).  Shade such triangles
         * exactly. */
        if (ctx->tolerance > 0.0f && has_s[n] && mn <= 0.0 && mx > 0.0) { *why = FP_FALLBACK_TOLERANCE; return 0; }
        if (bounded) bounded = light_bound(l, w, q, U, V, kn, dn, cosn, R, qround, shin,
                                           has_s[n], mn, mx, &Sq[n], dcol[n], scol[n], berr);
        n++;
    }

    /* F_R, F_G, F_B: constant terms plus every folded light */
    for (k = 0; k < 3; k++) {
        memset(&F[k], 0, sizeof F[k]);
        F[k].t[0] = (sh->trk & FP_TRK_EMISSION ? 0.0f : sh->mat.emission[k]) +
                    (sh->trk & FP_TRK_AMBIENT ? 0.0f : sh->mat.ambient[k] * sh->amb[k]);
    }
    for (i = 0; i < n; i++) {
        int j;
        if (!fold[i]) continue;
        for (k = 0; k < 3; k++)
            for (j = 0; j < 6; j++) {
                F[k].t[j] += dcol[i][k] * Dq[i].t[j];
                if (has_s[i] && spec_quad) F[k].t[j] += scol[i][k] * Sq[i].t[j];
            }
    }
    for (k = 0; k < 3; k++)
        if (load(t, &F[k], loaded) < 0) { *why = FP_FALLBACK_RANGE; return 0; }
    sh->nl = 0;
    for (i = 0; i < n; i++) {
        fp_fast_light *fl = &sh->fl[sh->nl];
        if (fold[i] && (!has_s[i] || spec_quad)) continue;
        fl->qd = -1;
        fl->qs = -1;
        if (!fold[i] && (fl->qd = load(t, &Dq[i], loaded)) < 0) { *why = FP_FALLBACK_RANGE; return 0; }
        if (has_s[i] && (fl->qs = load(t, &Sq[i], loaded)) < 0) { *why = FP_FALLBACK_RANGE; return 0; }
        memcpy(fl->dcol, dcol[i], sizeof fl->dcol);
        memcpy(fl->scol, scol[i], sizeof fl->scol);
        sh->nl++;
    }
    sh->spec_quadratic = spec_quad;
    sh->alpha = sh->mat.diffuse[3];

    if (bounded) {
        /* the folded quadratics F carry the constant terms: one more
         * rounding; 1e-5 for the float arithmetic of both colours */
        double err = 0.0;
        for (k = 0; k < 3; k++)
            if (berr[k] + qround + 1e-5 > err) err = berr[k] + qround + 1e-5;
        if (err * 255.0 <= ctx->tolerance) return 1;
    }
    /* not admitted by the bound: below FP_ESTIMATE_MIN_AREA exact shading
     * costs less than the sampled estimate */
    if (ctx->tolerance > 0.0f && (area < FP_ESTIMATE_MIN_AREA || !sampling)) {
        *why = FP_FALLBACK_TOLERANCE;
        return 0;
    }
    if (ctx->tolerance > 0.0f) {
        /* error estimate: order-8 lattice plus interior critical points */
        double pts[FP_ESTIMATE_POINTS + FP_MAX_QUAD][2], err = 0.0;
        int np = 0, a, b, m;
        for (a = 0; a <= FP_ESTIMATE_ORDER; a++)
            for (b = 0; a + b <= FP_ESTIMATE_ORDER; b++) {
                double l0 = (double)a / FP_ESTIMATE_ORDER, l1 = (double)b / FP_ESTIMATE_ORDER;
                double l2 = 1.0 - l0 - l1;
                pts[np][0] = l0 * U[0] + l1 * U[1] + l2 * U[2];
                pts[np][1] = l0 * V[0] + l1 * V[1] + l2 * V[2];
                np++;
            }
        for (m = 0; m < t->nquad; m++) {
            /* critical point of each loaded quadratic, when inside */
            const double *c = loaded[m].t;
            double det = 4.0 * c[4] * c[5] - c[3] * c[3];
            if (det != 0.0 && np < (int)(sizeof pts / sizeof pts[0])) {
                double u = (-2.0 * c[5] * c[1] + c[3] * c[2]) / det;
                double v = (-2.0 * c[4] * c[2] + c[3] * c[1]) / det;
                double l0 = smp.l[0].a * u + smp.l[0].b * v + smp.l[0].c;
                double l1 = smp.l[1].a * u + smp.l[1].b * v + smp.l[1].c;
                if (l0 >= 0.0 && l1 >= 0.0 && l0 + l1 <= 1.0) {
                    pts[np][0] = u; pts[np][1] = v; np++;
                }
            }
        }
        for (m = 0; m < np && !(err * 255.0 > ctx->tolerance); m++) {   /* stop once over */
            float qv[FP_MAX_QUAD], fast[4], exact[4], n3[3], p3[3], c4[4];
            double u = pts[m][0], v = pts[m][1];
            int r;
            for (r = 0; r < t->nquad; r++) qv[r] = (float)fp_quad_eval(&loaded[r], u, v);
            sample_inputs(&smp, u, v, n3, p3, sh->cm ? c4 : NULL);
            fp_fast_colour(sh, qv, sh->cm ? c4 : NULL, fast);
            if (sh->cm) {
                fp_material mt = sh->mat;
                fp_material_track(&mt, sh->cm_mode, c4);
                fp_light_eval(ls, &mt, n3, p3, exact);
            } else {
                fp_light_eval(ls, &sh->mat, n3, p3, exact);
            }
            for (k = 0; k < 3; k++) {
                double fk = fast[k] < 0.0f ? 0.0 : (fast[k] > 1.0f ? 1.0 : fast[k]);
                double e = fabs(fk - exact[k]);
                if (e > err) err = e;
            }
        }
        if (err * 255.0 > ctx->tolerance) { *why = FP_FALLBACK_TOLERANCE; return 0; }
    }
    return 1;
}
