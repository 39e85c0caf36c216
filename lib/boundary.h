/*
 * boundary.h - the boundary checking unit (paper Section V): interpolates
 * the three edge functions E1..E3 and decides whether a position is inside.
 *
 * Edge functions are exact 64-bit integers in (1/256 pixel)^2 units, biased
 * at setup by the top-left rule so that "inside" is simply all three >= 0;
 * the sign test of the OR of the three is one instruction.
 */
#ifndef FP_BOUNDARY_H
#define FP_BOUNDARY_H

#include <stdint.h>

typedef struct fp_edges { int64_t e[3]; } fp_edges;

static inline int fp_bc_inside(const fp_edges *E)
{
    return (E->e[0] | E->e[1] | E->e[2]) >= 0;
}

/* Step by k pixels along x (k may be negative). */
static inline void fp_bc_step_x(fp_edges *E, const int64_t ex[3], int64_t k)
{
    E->e[0] += k * ex[0]; E->e[1] += k * ex[1]; E->e[2] += k * ex[2];
}

static inline void fp_bc_step_y(fp_edges *E, const int64_t ey[3], int64_t k)
{
    E->e[0] += k * ey[0]; E->e[1] += k * ey[1]; E->e[2] += k * ey[2];
}

#endif
