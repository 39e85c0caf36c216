/*
 * pipeline.h - the cycle model of the paper's rasterizer pipeline
 * (Section V, Figs. 3-5).  See pipeline.c for the model and its defaults.
 *
 * The traversal reports its operations to the model as it performs them;
 * the model repeats them on its own interpolator registers (X_ref, X,
 * dX_x, dX_y of Fig. 5, the F blocks fed by the dF blocks), shades the
 * pixels from those registers into its own buffers, and times every
 * operation through the boundary-check, function-processing and
 * frame-buffer stages.
 */
#ifndef FP_PIPELINE_H
#define FP_PIPELINE_H

#include "fastphong.h"
#include "fbaccess.h"
#include "interp.h"
#include "funit.h"

struct fp_tri;

/* One interpolator of Fig. 5: reference and current registers. */
typedef struct fp_pm_reg { fp_reg ref, x; } fp_pm_reg;

/* When each stage can take the next item, and when the last item left FB. */
typedef struct fp_pm_clock { uint64_t free_bc, free_fp, free_add, free_fb, last; } fp_pm_clock;

typedef struct fp_pipeline {
    fp_pipeline_config cfg;
    fp_fb fb;                       /* the model's own buffers */
    uint8_t *color;
    uint32_t *depth;
    /* register file of the current triangle */
    const struct fp_tri *t;
    int x, y;                       /* position of X (current)   */
    int xref;                       /* position of X_ref          */
    fp_pm_reg z, lin[FP_MAX_LIN];
    fp_pm_reg f[FP_MAX_QUAD], fx[FP_MAX_QUAD], fy[FP_MAX_QUAD];
    /* timing of the current triangle on an empty pipeline */
    fp_pm_clock tri;
    uint64_t unpipelined;
    /* cfg.overlap: the clock shared by consecutive triangles, where the
     * current triangle started (ovl.last before it), and the frame's cycle
     * total expected at the next triangle (less: the stats were reset, the
     * chain restarts) */
    fp_pm_clock ovl;
    uint64_t ovl_start, ovl_expect;
    const fp_frame_stats *fs;
} fp_pipeline;

fp_pipeline *fp_pm_create(int width, int height, const fp_pipeline_config *cfg);
void fp_pm_destroy(fp_pipeline *pm);

/* Operations of the traversal, in the order it performs them. */
void fp_pm_begin(fp_pipeline *pm, const struct fp_tri *t, int x, int y);
void fp_pm_row(fp_pipeline *pm);
/* boundary check of X_ref (X = X_ref); pixel when inside */
void fp_pm_ref(fp_pipeline *pm, int inside, int checked);
/* X = X +- dX_x and its boundary check; pixel when inside */
void fp_pm_step(fp_pipeline *pm, int dir, int inside);
/* start a scanline from the reference: X = X_ref */
void fp_pm_scan(fp_pipeline *pm);
/* boundary check of the candidate X_ref +- dE_y (no register changes) */
void fp_pm_candidate(fp_pipeline *pm);
/* horizontal move: X_ref = X of the pixel at x */
void fp_pm_hmove(fp_pipeline *pm, int x);
/* vertical move: X_ref = X_ref +- dX_y */
void fp_pm_vmove(fp_pipeline *pm, int dy);
/* drain; store the triangle's cycle counts */
void fp_pm_end(fp_pipeline *pm, fp_triangle_stats *st);

#endif
