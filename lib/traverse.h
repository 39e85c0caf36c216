/*
 * traverse.h - triangle traversals.  Each visits positions of the box of
 * the triangle (fp_tri x0..x1, y0..y1), asks the boundary checking unit
 * whether they are inside, and hands runs of inside pixels to the
 * triangle's span function.  All produce the same pixels because the
 * interpolators are exact (interp.h), also on a box clipped to a tile.
 */
#ifndef FP_TRAVERSE_H
#define FP_TRAVERSE_H

struct fp_context;
struct fp_tri;

typedef void (*fp_traverse_fn)(struct fp_context *ctx, struct fp_tri *t);

/* The paper's traversal (Section III): start-vertex rule, scanline
 * interpolation, vertical and horizontal moves, direction determinator. */
void fp_traverse_cwh(struct fp_context *ctx, struct fp_tri *t);
/* Pineda's, as the paper describes it (Section II, Fig. 1). */
void fp_traverse_pineda(struct fp_context *ctx, struct fp_tri *t);
/* Every position of the bounding box, row by row. */
void fp_traverse_bbox(struct fp_context *ctx, struct fp_tri *t);

/* Steps a scanline takes one pixel at a time before it measures the rest of
 * its run by division (traverse.c; 8).  The same pixels and counts for any
 * value >= 0: tests/unit/test_scan.c sets it to compare. */
extern int fp_scan_steps;

#endif
