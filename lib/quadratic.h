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

/* Set up the fast-Phong shading of triangle t (face 0 front, 1 back):
 * quadratics, folding, registers; with a tolerance, estimate the error and
 * refuse.  Returns 1 when set up, 0 when the triangle must be shaded
 * exactly (*why: 1 quadratic out of range or degenerate normal, 2 error
 * estimate above the tolerance, 3 too small to be worth a quadratic). */
int fp_quadratic_setup(const struct fp_context *ctx, struct fp_tri *t,
                       const struct fp_wvert *w[3], const double q[3],
                       int face, fp_fallback *why);

#endif
