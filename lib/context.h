/*
 * context.h - the context: GL-style state, dirty bits and derived state.
 *
 * Setters only store state and mark dirty bits; fp_validate() (validate.c)
 * derives everything the pipeline needs (matrix products, eye-space light
 * data, power tables, the span function) once, before primitives run.
 */
#ifndef FP_CONTEXT_H
#define FP_CONTEXT_H

#include "fastphong.h"
#include "geometry.h"
#include "funit.h"
#include "fbaccess.h"
#include "traverse.h"
#include "raster.h"
#include "setup.h"

/* Derived state used by the geometry stage and the rasterizer. */
typedef struct fp_derived {
    float mvp[16];
    float normal_matrix[9];     /* inverse transpose of the modelview 3x3 */
    int normal_matrix_ok;
    fp_lightset lights;
    int lighting;               /* lighting enabled and used */
    int vertex_lighting;        /* lit colours are computed per vertex */
    int two_side;
    fp_vertices_fn vertices;    /* fp_draw_elements' vertex phase (geometry.h) */
    fp_planes_fn planes;        /* the function unit's planes (setup.h) */
    /* rasterizer state, keyed for the span table */
    int kind;                   /* FP_SK_* */
    int dm;                     /* FP_DM_* */
    int spec[2];                /* specular work needed, per face */
    const struct fp_span_entry *span[2][2];   /* [persp][spec] */
    const struct fp_span_entry *span_fallback[2]; /* [persp]: exact Phong
                                   for fast-Phong triangles shaded exactly */
    fp_traverse_fn traverse;    /* the context's traversal */
    /* face culling for set-up's face test (setup.c), by orientation
     * ccw = 1 (counter-clockwise in the window) or 0: */
    unsigned cull;              /* bit ccw: that orientation is culled */
    int front_ccw;              /* 1: counter-clockwise is the front face */
    int clip[4];                /* set-up's clip box (fp_setup_clip_box) */
    fp_raster_fn raster;        /* window-space triangles from geometry:
                                   drawn now, or queued for the threads */
    float powtab[2][4097];      /* s^shininess per face (fast Phong) */
    float powtab_shin[2];       /* shininess the tables were built for */
} fp_derived;

/* enable bits */
enum {
    FP_EN_LIGHTING   = 1u << 0,
    FP_EN_DEPTH_TEST = 1u << 1,
    FP_EN_CULL       = 1u << 2,
    FP_EN_NORMALIZE  = 1u << 3,
    FP_EN_COLOR_MATERIAL = 1u << 4,
    FP_EN_SCISSOR    = 1u << 5,
    FP_EN_BLEND      = 1u << 6,
    FP_EN_ALPHA_TEST = 1u << 7,
    FP_EN_POLYGON_OFFSET_FILL = 1u << 8,
    FP_EN_FOG        = 1u << 9,
    FP_EN_CLIP_PLANE0 = 1u << 10,  /* .. 1u << (10 + FP_MAX_CLIP_PLANES - 1) */
    FP_EN_CLIP_USER  = ((1u << FP_MAX_CLIP_PLANES) - 1) << 10,
    FP_EN_POLYGON_OFFSET_LINE = 1u << (10 + FP_MAX_CLIP_PLANES),
    FP_EN_POLYGON_OFFSET_POINT = 1u << (11 + FP_MAX_CLIP_PLANES),
    FP_EN_STENCIL_TEST = 1u << (12 + FP_MAX_CLIP_PLANES),
    FP_EN_COLOR_LOGIC_OP = 1u << (13 + FP_MAX_CLIP_PLANES),
    FP_EN_POLYGON_STIPPLE = 1u << (14 + FP_MAX_CLIP_PLANES),
    FP_EN_LINE_STIPPLE = 1u << (15 + FP_MAX_CLIP_PLANES)
};

/* Per-fragment operations state (fragment.c). */
typedef struct fp_fragment {
    fp_enum sfactor, dfactor;   /* blend factors */
    fp_enum alpha_func;
    float alpha_ref;
    int mask[4];                /* colour mask R, G, B, A */
    fp_enum fog_mode;           /* FP_LINEAR, FP_EXP, FP_EXP2 */
    float fog_density, fog_start, fog_end, fog_color[4];
    float fog_k[4];             /* derived: linear scale and offset,
                                   density/ln 2, density/sqrt(ln 2) */
    fp_enum stencil_func, stencil_op[3];   /* op: fail, zfail, zpass */
    int stencil_ref;            /* as given; clamped to 0..255 where used */
    unsigned stencil_vmask, stencil_wmask;
    int clear_stencil;
    fp_enum logic_op;           /* fp_logic_op */
    uint8_t stipple[128];       /* fp_polygon_stipple: 32 rows of 4 bytes, bottom-up */
    int blend, alpha, masked, fog;   /* derived: which operations are on */
    int logic;                  /* derived: the logic op is on (blending then off) */
    int stencil;                /* derived: the test is on and there is a buffer */
    int stippled;               /* derived: the polygon stipple is on */
    uint32_t *scratch;          /* write counter of the span being drawn */
    size_t scratch_n;
} fp_fragment;

/* dirty bits */
enum {
    FP_DIRTY_MATRIX   = 1u << 0,
    FP_DIRTY_LIGHT    = 1u << 1,
    FP_DIRTY_MATERIAL = 1u << 2,
    FP_DIRTY_RASTER   = 1u << 3,
    FP_DIRTY_ALL      = 0xffu
};

typedef struct fp_light {
    int enabled;
    float ambient[4], diffuse[4], specular[4];
    float position[4];      /* eye space (transformed when set, as GL) */
    float spot_dir[3];      /* eye space */
    float spot_exponent, spot_cutoff;
    float k0, k1, k2;       /* constant, linear, quadratic attenuation */
} fp_light;

struct fp_context {
    /* buffers */
    uint8_t *color;
    int width, height, stride;
    int owns_color;
    uint32_t *depth;
    uint8_t *stencil;       /* fp_stencil_buffer, NULL without one */
    fp_fb fb;               /* the frame-buffer accessor's target */
    struct fp_pipeline *pm; /* cycle model, NULL when off */

    /* frame state */
    int vp_x, vp_y, vp_w, vp_h;
    double depth_near, depth_far;
    float clear_color[4];
    double clear_depth;

    /* per-fragment operations (fragment.c) */
    fp_fragment frag;

    /* user clip planes (geometry.c): eye space, as GL stores them */
    double clip_plane[FP_MAX_CLIP_PLANES][4];

    /* polygon modes (polymode.c): [0] front, [1] back */
    fp_enum poly_mode[2];
    int poly_unfilled;      /* a mode is not FP_FILL */

    /* polygon offset (offset.c) */
    float offset_factor, offset_units;

    /* scissor box (scissor.c) */
    int sc_x, sc_y, sc_w, sc_h;
    int sc_set;             /* 0: the initial box, the whole buffer */

    /* raster state */
    unsigned enables;
    fp_enum depth_func;
    int depth_mask;
    fp_enum cull_mode, front_face, shade_model, traversal, quadratic;
    fp_enum specular_mode;
    float tolerance;
    float fast_min_area;          /* fp_fast_min_area */
    int fast_paths;
    int simd;               /* FP_SIMD_* level of the span functions (simd.c) */
    int nthreads;           /* rasterizer threads (raster.c) */
    struct fp_raster *raster; /* queue and thread pool, NULL until needed */

    /* matrices */
    fp_enum matrix_mode;
    float modelview[FP_MAX_MODELVIEW_DEPTH][16];
    float projection[FP_MAX_PROJECTION_DEPTH][16];
    int mv_top, proj_top;

    /* lighting */
    fp_light light[FP_MAX_LIGHTS];
    float global_ambient[4];
    int local_viewer, two_side;
    fp_material material[2];          /* 0 front, 1 back */
    fp_enum cm_face, cm_mode;

    /* current vertex attributes */
    float cur_normal[3];
    float cur_color[4];
    int edge_flag;                    /* fp_edge_flag: 1 boundary (initial) */
    int line_width;                   /* fp_line_width, rounded: 1 .. FP_MAX_LINE_WIDTH */
    int point_size;                   /* fp_point_size, rounded: 1 .. FP_MAX_LINE_WIDTH */
    int stipple_factor;               /* fp_line_stipple: 1 .. 256 */
    unsigned stipple_pattern;         /* its 16 bits */
    uint32_t stipple_counter;         /* GL's s: fragments of the line so far (lines.c) */
    long stipple_at;                  /* the assembler's count at the last line */
    int stipple_restart;              /* a primitive began (fp_validate) */
    fp_feedback_fn feedback_fn;       /* fp_feedback: the sink, or NULL (feedback.c) */
    void *feedback_user;

    /* immediate mode */
    int in_begin;
    fp_enum prim_mode;
    fp_assembler asm_state;

    /* errors */
    fp_enum error;
    char errmsg[200];

    /* derived */
    unsigned dirty;
    fp_derived derived;

    /* statistics */
    fp_frame_stats stats;
    fp_triangle_stats_fn tri_cb;
    void *tri_user;
};

/* Record an error (the first one sticks until fp_get_error). */
void fp_set_error(fp_context *ctx, fp_enum code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* State calls are not allowed between fp_begin and fp_end (GL): they
 * record FP_INVALID_OPERATION and return.  A NULL context is ignored.
 * OUTSIDE_BEGIN also draws the queued triangles first (raster.c), since
 * their set-up reads the state; OUTSIDE_BEGIN_KEEP is for calls the queued
 * triangles do not depend on (matrices: they are in window space). */
#define OUTSIDE_BEGIN_KEEP(ctx, name)                                         \
    do {                                                                      \
        if (!(ctx)) return;                                                   \
        if ((ctx)->in_begin) {                                                \
            fp_set_error((ctx), FP_INVALID_OPERATION,                         \
                         "%s called between fp_begin and fp_end", name);      \
            return;                                                           \
        }                                                                     \
    } while (0)
#define OUTSIDE_BEGIN(ctx, name)                                              \
    do {                                                                      \
        OUTSIDE_BEGIN_KEEP(ctx, name);                                        \
        fp_raster_flush(ctx);                                                 \
    } while (0)

/* Scissor test (scissor.c): clamp a pixel box [x0,x1] x [y0,y1] to the
 * scissor box when the test is on; fp_clear of the scissor box only. */
void fp_scissor_clamp(const fp_context *ctx, int *x0, int *y0, int *x1, int *y1);
void fp_scissor_clear(fp_context *ctx, unsigned mask);
/* The buffers of mask that fp_clear writes under the writemasks, and the
 * colour channels the colour mask keeps (context.c). */
unsigned fp_clear_writable(const fp_context *ctx, unsigned mask, uint8_t keep[4], int *partial);

/* Per-fragment operations (fragment.c): defaults, derive fb.frag after a
 * change, the span wrapper and the single-pixel form (points, lines;
 * returns 0 when the alpha test rejects). */
struct fp_tri;
struct fp_span;
void fp_fragment_defaults(fp_fragment *f);
void fp_fragment_update(fp_context *ctx);
void fp_fragment_span(const fp_fb *fb, struct fp_tri *t, struct fp_span *s);
int fp_fragment_pixel(const fp_fragment *f, uint8_t *px, const float c[4], float fogc);
/* One fragment at pixel (x, y) of the buffer (the caller clips) with
 * window depth z (clamped to [0,1]), colour c and fog coordinate fogc
 * through the whole accessor: stencil, depth test, fog, alpha test,
 * blending, colour mask, writes, counted in the frame statistics (points,
 * lines, fp_draw_fragments). */
void fp_fragment_write(fp_context *ctx, int x, int y, double z, const float c[4], float fogc);
/* The same with the stencil test on (f->stencil): fragment of depth d at
 * buffer index idx (colour px), depth-tested against fb->depth when
 * depth_on; updates the stencil and returns 1 when the colour was written
 * (the caller writes depth), 0 when the alpha test dropped it, 3 when the
 * stencil test did, 2 when the depth test failed. */
int fp_fragment_pixel_stencil(const fp_fb *fb, size_t idx, uint8_t *px, const float c[4],
                              float fogc, uint32_t d, int depth_on);
/* Fog (fragment.c): the fog coordinate's planes of a set-up triangle, for
 * fp_fragment_span; a no-op while fog is off. */
struct fp_wvert;
void fp_fragment_setup(const fp_context *ctx, struct fp_tri *t, const struct fp_wvert *w[3]);

/* Polygon modes (polymode.c): vertex k of a polygon primitive while a
 * mode is not FP_FILL (from fp_assemble), and the end of a primitive. */
void fp_assemble_unfilled(fp_context *ctx, fp_enum mode, long k);
void fp_assemble_unfilled_close(fp_context *ctx, fp_enum mode);

/* Polygon offset of one set-up triangle's depth (offset.c). */
void fp_offset_triangle(const fp_context *ctx, struct fp_tri *t);

/* Derive state marked dirty. */
void fp_validate(fp_context *ctx);

#endif
