/*
 * quadratic.h - construction of the fast-Phong quadratics (paper Section IV)
 * for one triangle, and their error estimate.
 *
 * A quadratic here is eq. (3) in double, in the triangle's local pixel
 * frame (u, v) = (x - ox, y - oy), pixel centres at integer u, v:
 *     F(u,v) = t[0] + t[1] u + t[2] v + t[3] u v + t[4] u^2 + t[5] v^2
 * funit.c rounds it into the integer interpolator registers (interp.h).
 */
#ifndef FP_QUADRATIC_H
#define FP_QUADRATIC_H

#include "tri.h"

typedef struct fp_quad { double t[6]; } fp_quad;

struct fp_context;
struct fp_tri;
struct fp_wvert;

double fp_quad_eval(const fp_quad *f, double u, double v);

/* Minimum and maximum of f over the triangle with local vertices (U[i],
 * V[i]): exact, from the vertices, the critical point of each edge and the
 * interior critical point. */
void fp_quad_range(const fp_quad *f, const double U[3], const double V[3],
                   double *fmin, double *fmax);

/* The quadratic through values at the vertices f[0..2] and the edge
 * midpoints f[3] (v0v1), f[4] (v1v2), f[5] (v2v0). */
void fp_quad_fit6(const double f[6], const double U[3], const double V[3],
                  fp_quad *out);

/* Bishop & Weimer's Taylor coefficients of N.L/|N| for the screen-linear
 * normal N = A du + B dv + C about (du,dv) = (0,0): T = T0..T5 of eq. (3)
 * (1, du, dv, du dv, du^2, dv^2).  Returns 0 if C is zero. */
int fp_bw_taylor(const double A[3], const double B[3], const double C[3],
                 const float L[3], double T[6]);

/* ---- the a-priori error bound of the error-bounded mode ----------------
 * Both unit vectors of the exact N.L (and N.H for a constant H) are the
 * normalized values of affine functions of the screen position:
 *   n = m/|m|,  m(u,v) = sum_i lambda_i(u,v) M[i],  M[i] = q_i N_i
 * (perspective-correct normals, normalized per pixel, as FP_PHONG does),
 * and for a positional light
 *   L = mL/|mL|, mL(u,v) = sum_i lambda_i(u,v) q_i (P_light - P_i)
 * (the perspective-correct eye position is p = sum w_i P_i with w_i
 * proportional to lambda_i q_i; normalizing cancels the sum of the w).
 * fp_dir_bound: for m = sum lambda_i M[i], the rate kappa = G / mmin, with
 *   G the largest singular value of [dm/du dm/dv] (so |dm/ds| <= G along
 *   any unit direction) and mmin = min_i M[i].d <= |m| (m is a convex combination
 *   of the M[i]), d the unit mean of the M[i]/|M[i]|; and the cap around d
 *   that holds every direction of m over the triangle: the cosine of its
 *   angular radius, min_i M[i].d/|M[i]| (a cap of radius below 90 degrees
 *   is convex on the sphere and holds the vertices' directions, so it
 *   holds their convex hull).  Returns 0 when m is not bounded away from 0
 *   or the cap reaches 90 degrees: no bound then.
 * fp_enclosing_radius: R and the centre c of the smallest circle holding
 *   the triangle (the circumcircle when acute, else the circle on the
 *   longest edge); c lies in the triangle.
 * fp_fit6_dot_bound: E = (1 + 5/3) / sqrt(3) ((kn + kl) R)^3, such that
 *   |fit6(n.l) - n.l| <= E over the triangle.  Proof: along a line, m(s) =
 *   m* + t a with m* perpendicular to a, and n = m/|m| turns on a great
 *   circle by phi = atan(w), w = t |a|/|m*|.  With k = |a|/|m(s)| this
 *   gives |n'| <= k, |n''| = k^2 sqrt(4w^2 + 1)/(1 + w^2) <= (2/sqrt 3) k^2
 *   and |n'''| = 3 k^3 sqrt(4w^4 + 1)/(1 + w^2)^(3/2) <= 3 k^3; the same
 *   for l, so |(n.l)'''| <= 2 sqrt(3) (kn + kl)^3 by Leibniz.  The Taylor
 *   remainder of order 2 about c is then at most ((kn + kl) R)^3 / sqrt 3
 *   (the triangle is convex: each segment from c stays inside).  The fit
 *   reproduces quadratics, so its error is the remainder minus the fit of
 *   the remainder: at most (1 + Lambda) times the remainder's bound, with
 *   Lambda = 5/3 the Lebesgue constant of quadratic interpolation at the
 *   vertices and edge midpoints.  tests/unit/test_fastphong_bound checks
 *   the bound against dense exact evaluation on random triangles. */
int fp_dir_bound(const double U[3], const double V[3], const double M[3][3],
                 double *kappa, double d[3], double *cosr);
double fp_enclosing_radius(const double U[3], const double V[3], double c[2]);
double fp_fit6_dot_bound(double kn, double kl, double R);

/* White-box tests only: 0 turns the sampled error estimate off, so that
 * in the error-bounded mode only the a-priori bound admits a triangle to
 * fast shading (the others are shaded exactly).  Default 1. */
void fp_quadratic_sampling(int on);

/* Set up the fast-Phong shading of triangle t (face 0 front, 1 back):
 * quadratics, folding, registers; with a tolerance, estimate the error and
 * refuse.  Returns 1 when set up, 0 when the triangle must be shaded
 * exactly (*why: 1 quadratic out of range or degenerate normal, 2 error
 * estimate above the tolerance, 3 too small to be worth a quadratic). */
int fp_quadratic_setup(const struct fp_context *ctx, struct fp_tri *t,
                       const struct fp_wvert *w[3], const double q[3],
                       int face, fp_fallback *why);

#endif
