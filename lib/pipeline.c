/*
 * pipeline.c - a cycle-level model of the paper's rasterizer (Section V).
 *
 * Registers.  Every interpolated quantity has the two registers of Fig. 5,
 * X_ref and X, and steps by its dX_x and dX_y.  For a quadratic the F
 * block's increments are the current outputs of its dF_x and dF_y blocks,
 * which are interpolators themselves (constants Fxx, Fxy, Fyy), as in
 * Fig. 3's Fd / dxFd / dyFd.  The model repeats the traversal's operations
 * on these registers:
 *   scanline start    X = X_ref
 *   scanline step     X = X +- dX_x       (with the boundary check)
 *   horizontal move   X = X +- dX_x back to the chosen end pixel, X_ref = X
 *   vertical move     X_ref = X_ref +- dX_y
 * and shades each covered pixel from X through the triangle's span function
 * into the model's own colour and depth buffers.  Because the registers are
 * exact integers, its image equals the context's bit for bit (a test checks).
 *
 * Timing.  Three stages, no buffering between them (an item leaves a stage
 * only when the next one takes it):
 *   BC  boundary checking unit     bc_cycles per position checked   (1)
 *   FP  function processing unit   fp_cycles per pixel              (3)
 *   FB  frame-buffer accessor      fb_cycles per pixel              (3)
 * so covered pixels stream at one per max(bc, fp, fb) = 3 cycles, as
 * Fig. 4.  A position found outside costs only its BC cycle, hidden while
 * FP is busy with an earlier pixel.  Depth-rejected pixels still cost FB
 * (the accessor reads and compares Z).  Moves of the reference occupy BC
 * and FP for vmove_cycles / hmove_cycles (default 1): every interpolator
 * has a single ALU (Fig. 5) that updates X_ref between pixels.  A row
 * start may cost row_cycles (default 0: its first step is an ordinary
 * scanline step), a triangle triangle_cycles (default 0: loading the
 * register block is not charged).  ambient_adder adds the paper's variant
 * with one more adder stage (1 cycle) between FP and FB: same throughput,
 * one more cycle of latency.  Each triangle is timed on its own: it starts
 * on an empty pipeline and ends when its last pixel leaves FB, so fill and
 * drain (6 cycles with the defaults) are charged to every triangle.  For a
 * machine that overlaps consecutive triangles the count is an upper bound;
 * on large triangles the difference vanishes, on one-pixel triangles it
 * dominates.  cycles_unpipelined adds every stage's cycles of every
 * operation without overlap.
 *
 * Overlap (cfg.overlap).  A second clock runs beside the per-triangle one
 * and is not reset between triangles: the next triangle's first boundary
 * check enters BC as soon as BC has passed the previous triangle's last
 * position on (after triangle_cycles more), while the previous triangle's
 * last pixels are still in FP and FB (the register block is taken to be
 * double-buffered).  A triangle's cycles_overlapped is how much later the
 * last item leaves FB because of it: ovl.last after it minus ovl.last
 * before it, so the counts of a frame add up to its overlapped length.
 * The stage times are max-plus expressions, monotone in the times at
 * which the stages become free; those times are all <= ovl.last before
 * the triangle, so cycles_overlapped <= cycles, with equality for the
 * first triangle, which starts on an empty pipeline.  The chain starts
 * empty when the model is turned on and after fp_reset_stats(): the frame
 * total of cycles is then lower than the chain expects.
 */
#include "tri.h"
#include "pipeline.h"
#include <stdlib.h>
#include <string.h>

void fp_pipeline_defaults(fp_pipeline_config *c)
{
    if (!c) return;
    c->bc_cycles = 1;
    c->fp_cycles = 3;
    c->fb_cycles = 3;
    c->vmove_cycles = 1;
    c->hmove_cycles = 1;
    c->row_cycles = 0;
    c->triangle_cycles = 0;
    c->ambient_adder = 0;
    c->overlap = 0;
}

fp_pipeline *fp_pm_create(int width, int height, const fp_pipeline_config *cfg)
{
    fp_pipeline *pm = (fp_pipeline *)calloc(1, sizeof *pm);
    size_t n = (size_t)width * (size_t)height;
    if (!pm) return NULL;
    pm->cfg = *cfg;
    pm->color = (uint8_t *)calloc(n, 4);
    pm->depth = (uint32_t *)malloc(n * sizeof(uint32_t));
    if (!pm->color || !pm->depth) { fp_pm_destroy(pm); return NULL; }
    memset(pm->depth, 0xff, n * sizeof(uint32_t));
    pm->fb.color = pm->color;
    pm->fb.stride = 4 * (size_t)width;
    pm->fb.depth = pm->depth;
    pm->fb.dstride = (size_t)width;
    return pm;
}

void fp_pm_destroy(fp_pipeline *pm)
{
    if (!pm) return;
    free(pm->color);
    free(pm->depth);
    free(pm);
}

static uint64_t max64(uint64_t a, uint64_t b) { return a > b ? a : b; }

/* One operation through the stages of clock k: bc cycles in BC, then fp in
 * FP (0: leaves after BC), and for a pixel the (adder and) accessor. */
static void clock_item(fp_pm_clock *k, const fp_pipeline_config *c, unsigned bc,
                       unsigned fp, int pixel)
{
    uint64_t done = k->free_bc + bc, s;
    if (fp == 0) {
        k->free_bc = done;
        k->last = max64(k->last, done);
        return;
    }
    s = max64(done, k->free_fp);           /* enters FP */
    k->free_bc = s;
    done = s + fp;
    if (!pixel) {
        k->free_fp = done;
        k->last = max64(k->last, done);
        return;
    }
    if (c->ambient_adder) {
        s = max64(done, k->free_add);
        k->free_fp = s;
        done = s + 1;
        s = max64(done, k->free_fb);
        k->free_add = s;
    } else {
        s = max64(done, k->free_fb);
        k->free_fp = s;
    }
    k->free_fb = s + c->fb_cycles;
    k->last = max64(k->last, k->free_fb);
}

static void item(fp_pipeline *pm, unsigned bc, unsigned fp, int pixel)
{
    const fp_pipeline_config *c = &pm->cfg;
    pm->unpipelined += bc;
    if (fp) pm->unpipelined += fp + (pixel ? c->fb_cycles + (c->ambient_adder ? 1u : 0u) : 0u);
    clock_item(&pm->tri, c, bc, fp, pixel);
    if (c->overlap) clock_item(&pm->ovl, c, bc, fp, pixel);
}

/* Shade the pixel at X into the model's buffers (the span function with
 * one pixel; the triangle's own counters are left alone). */
static void pixel(fp_pipeline *pm)
{
    fp_tri *t = (fp_tri *)pm->t;
    fp_span s;
    uint32_t written = t->st.written, rejected = t->st.depth_rejected;
    uint32_t arejected = t->st.alpha_rejected, srejected = t->st.stencil_rejected;
    uint32_t prejected = t->st.stipple_rejected;
    int k;
    s.x = pm->x; s.y = pm->y; s.dir = 1; s.n = 1;
    s.gather = NULL;   /* drawn now: the model reads the pixel back */
    s.z = pm->z.x; s.dz = 0;
    for (k = 0; k < t->nlin; k++) { s.lin[k] = pm->lin[k].x; s.dlin[k] = 0; }
    for (k = 0; k < t->nquad; k++) { s.qf[k] = pm->f[k].x; s.qd[k] = 0; s.qdd[k] = 0; }
    t->span(&pm->fb, t, &s);
    t->st.written = written;
    t->st.depth_rejected = rejected;
    t->st.alpha_rejected = arejected;
    t->st.stencil_rejected = srejected;
    t->st.stipple_rejected = prejected;
    item(pm, 0, pm->cfg.fp_cycles, 1);
}

void fp_pm_begin(fp_pipeline *pm, const fp_tri *t, int x, int y)
{
    int64_t u = x - t->ox, v = y - t->oy;
    int k;
    pm->t = t;
    pm->x = pm->xref = x;
    pm->y = y;
    pm->z.ref = pm->z.x = fp_lin_at(&t->z, u, v);
    for (k = 0; k < t->nlin; k++) pm->lin[k].ref = pm->lin[k].x = fp_lin_at(&t->lin[k], u, v);
    for (k = 0; k < t->nquad; k++) {
        fp_quad_at(&t->quad[k], u, v, &pm->f[k].ref, &pm->fx[k].ref, &pm->fy[k].ref);
        pm->f[k].x = pm->f[k].ref;
        pm->fx[k].x = pm->fx[k].ref;
        pm->fy[k].x = pm->fy[k].ref;
    }
    pm->tri.free_bc = pm->tri.free_fp = pm->tri.free_add = pm->tri.free_fb =
        pm->tri.last = pm->cfg.triangle_cycles;
    pm->unpipelined = pm->cfg.triangle_cycles;
    if (pm->cfg.overlap) {
        uint64_t frame = pm->fs ? pm->fs->cycles : 0;
        if (frame < pm->ovl_expect || (frame == 0 && pm->ovl_expect == 0)) {
            pm->ovl = pm->tri;              /* first triangle: an empty pipeline */
            pm->ovl_start = 0;
        } else {
            pm->ovl_start = pm->ovl.last;   /* BC starts once it has passed on */
            pm->ovl.free_bc += pm->cfg.triangle_cycles;   /* the last position */
        }
        pm->ovl_expect = frame;
    }
}

void fp_pm_row(fp_pipeline *pm)
{
    if (pm->cfg.row_cycles) item(pm, pm->cfg.row_cycles, 0, 0);
}

static void load_x(fp_pipeline *pm)
{
    const fp_tri *t = pm->t;
    int k;
    pm->x = pm->xref;
    pm->z.x = pm->z.ref;
    for (k = 0; k < t->nlin; k++) pm->lin[k].x = pm->lin[k].ref;
    for (k = 0; k < t->nquad; k++) {
        pm->f[k].x = pm->f[k].ref;
        pm->fx[k].x = pm->fx[k].ref;
        pm->fy[k].x = pm->fy[k].ref;
    }
}

/* X = X +- dX_x in every interpolator (eq. 4/5). */
static void step_x(fp_pipeline *pm, int dir)
{
    const fp_tri *t = pm->t;
    int k;
    fp_lin_step(&pm->z.x, t->z.dx, dir);
    for (k = 0; k < t->nlin; k++) fp_lin_step(&pm->lin[k].x, t->lin[k].dx, dir);
    for (k = 0; k < t->nquad; k++)
        fp_quad_step_x(&pm->f[k].x, &pm->fx[k].x, &pm->fy[k].x, &t->quad[k], dir);
    pm->x += dir;
}

void fp_pm_ref(fp_pipeline *pm, int inside, int checked)
{
    load_x(pm);
    if (checked) item(pm, pm->cfg.bc_cycles, 0, 0);
    if (inside) pixel(pm);
}

void fp_pm_scan(fp_pipeline *pm)
{
    load_x(pm);
}

void fp_pm_step(fp_pipeline *pm, int dir, int inside)
{
    step_x(pm, dir);
    item(pm, pm->cfg.bc_cycles, 0, 0);
    if (inside) pixel(pm);
}

void fp_pm_candidate(fp_pipeline *pm)
{
    item(pm, pm->cfg.bc_cycles, 0, 0);
}

void fp_pm_hmove(fp_pipeline *pm, int x)
{
    const fp_tri *t = pm->t;
    int k;
    while (pm->x != x) step_x(pm, x > pm->x ? 1 : -1);
    pm->xref = x;
    pm->z.ref = pm->z.x;
    for (k = 0; k < t->nlin; k++) pm->lin[k].ref = pm->lin[k].x;
    for (k = 0; k < t->nquad; k++) {
        pm->f[k].ref = pm->f[k].x;
        pm->fx[k].ref = pm->fx[k].x;
        pm->fy[k].ref = pm->fy[k].x;
    }
    item(pm, pm->cfg.hmove_cycles, pm->cfg.hmove_cycles, 0);
}

void fp_pm_vmove(fp_pipeline *pm, int dy)
{
    const fp_tri *t = pm->t;
    int k;
    fp_lin_step(&pm->z.ref, t->z.dy, dy);
    for (k = 0; k < t->nlin; k++) fp_lin_step(&pm->lin[k].ref, t->lin[k].dy, dy);
    for (k = 0; k < t->nquad; k++)
        fp_quad_step_y(&pm->f[k].ref, &pm->fx[k].ref, &pm->fy[k].ref, &t->quad[k], dy);
    pm->y += dy;
    item(pm, pm->cfg.vmove_cycles, pm->cfg.vmove_cycles, 0);
}

void fp_pm_end(fp_pipeline *pm, fp_triangle_stats *st)
{
    st->cycles = pm->tri.last;
    st->cycles_unpipelined = pm->unpipelined;
    if (pm->cfg.overlap) {
        st->cycles_overlapped = pm->ovl.last - pm->ovl_start;
        pm->ovl_expect += st->cycles;
    }
    pm->t = NULL;
}
