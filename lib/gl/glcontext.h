/*
 * glcontext.h - fastphong's GL 1.x layer: the state a GL context keeps on
 * top of its fp_context.
 *
 * The layer is a thin stage above the public fp_* API: every drawing
 * command becomes fp_* calls; what GL has and the core does not need
 * (query shadows, client arrays, display lists, the OSMesa buffer formats)
 * lives here.  Entry points are generated from gl.xml (gen_gl.py): each
 * exported glFoo() records itself into the list being compiled, applies
 * GL's glBegin/glEnd rule and calls fpgl_glFoo() of the files in lib/gl/.
 */
#ifndef FPGL_CONTEXT_H
#define FPGL_CONTEXT_H

#include "gl_gen.h"
#include "fastphong.h"

#define FPGL_MAX_LIST_NESTING 64
#define FPGL_MAX_ATTRIB_DEPTH 16
#define FPGL_MAX_EVAL_ORDER 30   /* GL_MAX_EVAL_ORDER, Mesa's value */
#define FPGL_MAX_PIXEL_MAP 256   /* GL_MAX_PIXEL_MAP_TABLE, Mesa's value */
#define FPGL_MAX_NAME_STACK 64   /* GL_MAX_NAME_STACK_DEPTH, Mesa's value */

/* One argument of a compiled command. */
typedef union fpgl_slot {
    int64_t i;
    double d;
    const void *p;
} fpgl_slot;

typedef void (*fpgl_replay_fn)(const fpgl_slot *args);

typedef struct fpgl_cmd {
    struct fpgl_cmd *next;
    fpgl_replay_fn fn;
    fpgl_slot a[1];        /* n arguments, then copied array data */
} fpgl_cmd;

typedef struct fpgl_list {
    GLuint name;
    int defined;           /* glEndList seen (or empty list created) */
    fpgl_cmd *head, *tail;
} fpgl_list;

typedef struct fpgl_array {
    int enabled;
    GLint size;
    GLenum type;
    GLsizei stride;
    const void *ptr;
} fpgl_array;

typedef struct fpgl_light_shadow {
    float ambient[4], diffuse[4], specular[4], position[4], spot_dir[3];
    float spot_exponent, spot_cutoff, k[3];
} fpgl_light_shadow;

/* Immediate-mode vertices not yet drawn (glbatch.c).  Vertex i given
 * (0 <= i < ni) is stored at vtx + i * VW as it comes; resolving (before a
 * draw) turns the first nres of them into nv distinct vertices at the
 * front of vtx and the index of each vertex given. */
typedef struct fpgl_batch {
    /* the calling thread's: appending */
    float *vtx;                  /* x y z, nx ny nz, r g b a per vertex */
    uint32_t *idx;               /* nres indices into the distinct vertices */
    int ni, capi, capv;          /* given, room for indices, for vertices */
    int ni_limit;                /* below it, a vertex needs no slow path (glbatch.c) */
    int post_at;                 /* given vertices at which to hand some to the resolver */
    GLenum mode;                 /* of every pair in the batch */
    int pair_start;              /* first index of the open pair */
    struct fpgl_resolver *rs;    /* the resolving thread, or NULL (glbatch.c) */
    int no_resolver;             /* it could not be started */
    uint32_t *tail_hash;         /* the calling thread's own table for the
                                    tail it resolves beside the resolver */
    int tail_cap;                /* its slots (a power of two), or 0 */
    char pad0[64];               /* the resolver's fields on cache lines of their own */
    /* resolving: the resolver's while it holds a range, else the calling thread's */
    int nv, nres;                /* distinct, resolved */
    float *soa;                  /* the distinct ones as the core's three arrays: */
    int capsoa, nsoa;            /* positions at soa, normals at soa + 3 capsoa,
                                    colours at soa + 6 capsoa; nsoa copied */
    uint32_t *hash;              /* open addressing: vertex + 1, 0 empty */
    int hmask, hshift, hused;    /* size - 1, 64 - log2(size), entries */
    int dedupe, hits;            /* repeats looked up / found */
    int soa_failed;              /* no memory for soa (this batch) */
    char pad1[64];
} fpgl_batch;

/* An OSMesa context with its GL state. */
typedef struct fpgl_ctx {
    fp_context *fp;              /* NULL until the first MakeCurrent */
    /* OSMesa */
    GLenum format;
    GLint depth_bits, stencil_bits, accum_bits;
    int16_t *accum;              /* the accumulation buffer (glaccum.c), RGBA shorts */
    GLint accum_w, accum_h;      /* its size */
    void *buffer;                /* the user's image */
    GLenum type;
    GLint width, height;
    GLint row_length, user_row_length;  /* pixels; user: 0 = width */
    GLint y_up;
    int direct;                  /* fp renders straight into buffer */
    uint8_t *rgba;               /* fp colour buffer when not direct */
    GLboolean color_clamp;

    /* GL errors of the layer (the core keeps its own, merged on read) */
    GLenum error;
    int in_begin;
    GLenum prim;

    /* shadows of state set through fp_* (for glGet*) */
    unsigned enables_bits;       /* see glstate.c */
    GLenum cap_extra[32];        /* accepted capabilities we do not apply */
    int n_extra;
    float clear_color[4];
    float clear_accum[4];        /* glClearAccum, clamped to [-1,1] */
    double clear_depth;
    GLint viewport[4], scissor[4];
    GLenum blend[2], alpha_func, logic_op;
    GLenum stencil_func, stencil_op[3];   /* op: fail, zfail, zpass */
    GLint stencil_ref, clear_stencil;
    GLuint stencil_vmask, stencil_wmask;
    float alpha_ref;
    GLboolean color_mask[4];
    GLenum draw_buffer, read_buffer;   /* glDrawBuffer, glReadBuffer (glstate.c) */
    float line_width, point_size, offset[2];
    GLboolean edge_flag;
    double depth_range[2];
    GLenum depth_func, cull_face, front_face, shade_model, matrix_mode;
    GLboolean depth_mask;
    GLenum cm_face, cm_mode;
    fpgl_light_shadow light[8];
    float mat[2][5][4];          /* ambient diffuse specular emission shininess */
    float lm_ambient[4];
    GLint lm_local, lm_two_side;
    int mv_depth, proj_depth;
    GLenum hint_phong;
    GLenum hint[5];              /* perspective, point, line, polygon, fog */
    float fog_index;             /* GL_FOG_INDEX (colour index mode only) */
    GLenum poly_mode[2];         /* glPolygonMode: front, back */
    GLubyte stipple[128];        /* glPolygonStipple, as the core has it (glstipple.c) */
    GLint stipple_factor;        /* glLineStipple, clamped */
    GLushort stipple_pattern;

    /* attribute stacks (glattrib.c), allocated at the first push */
    struct fpgl_attrib *attrib;
    struct fpgl_client_attrib *client_attrib;
    int attrib_depth, client_depth;

    /* current attributes */
    float cur_color[4], cur_normal[3], cur_tex[4];
    float cur_index;             /* glIndex (glindex.c) */
    GLuint index_mask;           /* glIndexMask */
    GLint clear_index;           /* glClearIndex, as Mesa keeps it */
    /* the current raster position (glraster.c; GL 1.1 sec. 2.12) */
    GLboolean raster_valid;
    float raster_pos[4];         /* window x, y, z, clip w */
    float raster_dist, raster_color[4], raster_tex[4];

    /* selection and feedback (glselect.c; GL 1.1 sec. 5.2, 5.3) */
    GLenum render_mode;          /* GL_RENDER (0 before the first MakeCurrent), _SELECT, _FEEDBACK */
    GLuint *sel_buf;
    GLsizei sel_size, sel_count; /* values room / written (past size: overflow) */
    GLint sel_hits;
    GLuint names[FPGL_MAX_NAME_STACK];
    int name_depth, hit;
    float hit_min, hit_max;
    GLfloat *fb_buf;
    GLsizei fb_size, fb_count;
    GLenum fb_type;

    /* evaluators (gleval.c), allocated at first use */
    struct fpgl_eval *eval;

    /* immediate-mode batching (glbatch.c) */
    fpgl_batch batch;
    int batch_pending;           /* vertices stored or attributes not given to fp */
    int batch_direct;            /* the open pair runs in the core's immediate mode */

    /* pixel store; pixel zoom (glraster.c) */
    GLint pack_alignment, unpack_alignment;
    GLint unpack_row_length, unpack_skip_rows, unpack_skip_pixels;
    GLboolean unpack_lsb_first, unpack_swap_bytes;
    GLint pack_row_length, pack_skip_rows, pack_skip_pixels;   /* glGetPolygonStipple */
    GLboolean pack_lsb_first, pack_swap_bytes;
    float zoom[2];
    /* pixel transfer (glraster.c): scale and bias of R, G, B, A, depth */
    float px_scale[5], px_bias[5];
    GLboolean map_color, map_stencil;
    GLint index_shift, index_offset;
    /* pixel maps I_TO_I .. A_TO_A (GL_PIXEL_MAP_I_TO_I + k), glPixelMap */
    float pmap[10][FPGL_MAX_PIXEL_MAP];
    GLint pmap_size[10];

    /* client arrays */
    fpgl_array va, na, ca, ta, ea;   /* ea: edge flags (GLboolean) */
    fpgl_array ia;               /* colour indices: kept, not drawn (glindex.c) */

    /* display lists */
    fpgl_list *lists;
    int nlists, cap_lists;
    GLuint list_base;
    int compiling;               /* a glNewList is open */
    int compile_execute;
    GLuint compile_name;
    fpgl_cmd *compile_head, *compile_tail;
    int call_depth;

    /* shading switches (FASTPHONG_SHADING / FASTPHONG_TOLERANCE) */
    GLenum smooth_as;            /* what GL_SMOOTH selects in the core */
    float tolerance;
} fpgl_ctx;

/* The current context (OSMesa contexts are current per process here). */
extern fpgl_ctx *fpgl_cur;

typedef void (*fpgl_proc)(void);
typedef struct fpgl_proc_entry { const char *name; fpgl_proc fn; } fpgl_proc_entry;
typedef struct fpgl_enum_name { unsigned value; const char *name; } fpgl_enum_name;
extern const fpgl_proc_entry fpgl_procs[];
extern const fpgl_enum_name fpgl_enum_names[];

/* Record a GL error on the current context (first sticks); prints nothing. */
void fpgl_error(GLenum code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* An entry point without an implementation was called. */
void fpgl_unimplemented(const char *name);
/* A one-line note on stderr, once per key, unless FASTPHONG_QUIET=1. */
void fpgl_note_once(const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
const char *fpgl_enum_str(GLenum e);
/* Move the core's recorded error (if any) into the layer's; returns it. */
GLenum fpgl_take(fp_context *fp);
/* Count of values of a glLight/glMaterial/glLightModel/glFog/... pname. */
size_t fpgl_pname_count(GLenum pname);
/* Append a command to the list being compiled: n argument slots and extra
 * bytes of copied data (*data).  NULL when out of memory (then recorded). */
fpgl_slot *fpgl_list_add(fpgl_replay_fn fn, int n, size_t extra,
                         unsigned char **data);
/* Free every list of a context. */
void fpgl_lists_free(fpgl_ctx *c);

/* Attribute sinks of the generated variants (glvertex.c). */
void fpgl_attr_vertex(float x, float y, float z, float w);
void fpgl_attr_normal(float x, float y, float z);
void fpgl_attr_color(float r, float g, float b, float a);
void fpgl_attr_texcoord(GLenum unit, float s, float t, float r, float q);

/* The generated glVertex and glNormal variants: the batching case inline
 * (the path of every vertex of a lit mesh), everything else through the
 * sinks above. */
void fpgl_batch_vertex(struct fpgl_ctx *c, float x, float y, float z);
#if defined(__GNUC__)
#define FPGL_INLINE static inline __attribute__((always_inline))
#else
#define FPGL_INLINE static inline
#endif
FPGL_INLINE void fpgl_fast_vertex(float x, float y, float z, float w)
{
    struct fpgl_ctx *c = fpgl_cur;
    if (c && c->in_begin && !c->batch_direct && w == 1.0f) fpgl_batch_vertex(c, x, y, z);
    else fpgl_attr_vertex(x, y, z, w);
}

FPGL_INLINE void fpgl_fast_normal(float x, float y, float z)
{
    struct fpgl_ctx *c = fpgl_cur;
    if (c && c->fp && !c->batch_direct) {
        c->cur_normal[0] = x; c->cur_normal[1] = y; c->cur_normal[2] = z;
        c->batch_pending = 1;
    } else {
        fpgl_attr_normal(x, y, z);
    }
}
void fpgl_rect(float x1, float y1, float x2, float y2);
/* The generated glRasterPos variants (glraster.c). */
void fpgl_raster_pos(float x, float y, float z, float w);
/* The pixel transfer of glDrawPixels, glCopyPixels and glReadPixels
 * (glraster.c): whether it changes colours (depth: depth values), and
 * applied to an RGBA colour or a depth value (not clamped). */
int fpgl_transfer_on(const fpgl_ctx *c, int depth);
void fpgl_transfer_color(const fpgl_ctx *c, float rgba[4]);
/* Components of a pixel format and where each goes: 0 R, 1 G, 2 B, 3 A,
 * 4 luminance, 5 depth; returns the count, 0 for a format that is not
 * GL's, -1 for GL's not implemented (glraster.c). */
int fpgl_format_layout(GLenum format, int dst[4]);
/* Unpack a w x h bitmap from client memory by the unpack state
 * (alignment, row length, skips, LSB first) into one byte per pixel, 0 or
 * 1, rows as given (glraster.c; glBitmap, glPolygonStipple). */
void fpgl_unpack_bits(const fpgl_ctx *c, GLsizei w, GLsizei h, const GLubyte *src,
                      unsigned char *out);
float fpgl_transfer_depth(const fpgl_ctx *c, float z);

/* Selection and feedback (glselect.c): the raster position's vertex or
 * hit for glRasterPos, glBitmap, glDrawPixels and glCopyPixels outside
 * GL_RENDER (token: 0 for glRasterPos, else GL_BITMAP_TOKEN, ...); 1 when
 * the caller draws nothing (not GL_RENDER). */
int fpgl_select_raster(fpgl_ctx *c, GLenum token);
/* glGet of the selection and feedback state: values in v, 0 if not one. */
int fpgl_select_values(fpgl_ctx *c, GLenum p, double *v);

/* Immediate-mode batching (glbatch.c). */
void fpgl_batch_begin(fpgl_ctx *c, GLenum mode);
void fpgl_batch_end(fpgl_ctx *c);
/* Draw what is stored (inside glBegin/glEnd: the open pair continues in
 * the core's immediate mode).  Called by every command but the vertex
 * attributes before it runs. */
void fpgl_batch_flush(fpgl_ctx *c);
void fpgl_batch_free(fpgl_ctx *c);
/* glEdgeFlag (glbatch.c). */
void fpgl_batch_edge_flag(fpgl_ctx *c, GLboolean flag);
#define FPGL_SYNC(c)                                                         \
    do {                                                                     \
        if ((c) && (c)->batch_pending) fpgl_batch_flush(c);                  \
    } while (0)

/* The accumulation buffer (glaccum.c): glClear's part, and freeing it. */
void fpgl_accum_clear(fpgl_ctx *c);
void fpgl_accum_free(fpgl_ctx *c);

/* Free the attribute stacks (glattrib.c). */
void fpgl_attrib_free(fpgl_ctx *c);

/* Evaluators (gleval.c): glGet* of the grids (count, 0 if not theirs). */
int fpgl_eval_values(fpgl_ctx *c, GLenum p, double *v);
void fpgl_eval_free(fpgl_ctx *c);

/* glGet* of the fog state (glfog.c): count of values, 0 if not fog's. */
int fpgl_fog_values(fpgl_ctx *c, GLenum p, double *v);

/* Copy the fp colour buffer into the user's image (formats, Y_UP). */
void fpgl_flush_to_user(fpgl_ctx *c);
/* Apply the shading switch after glShadeModel/glHint changes. */
void fpgl_apply_shading(fpgl_ctx *c);

/* The current context's fp_context, or NULL (then the call is ignored and
 * nothing else happens, as GL without a context). */
#define FPGL_FP(fpvar)                                                       \
    fpgl_ctx *c = fpgl_cur;                                                  \
    fp_context *fpvar = c ? c->fp : NULL;                                    \
    if (!fpvar) return

#endif
