/*
 * funit.h - the function processing unit (paper Section V): per-triangle
 * shading set-up and the span functions that interpolate Z and the shading
 * quantities along a run of pixels and hand them to the frame-buffer
 * accessor.
 *
 * Span functions are chosen from a table keyed on state flags (shading
 * kind, perspective, depth mode, specular); the generic function at the
 * bottom of the table handles every state with run-time branches and gives
 * identical pixels, because every entry instantiates the same code with
 * different constants.
 */
#ifndef FP_FUNIT_H
#define FP_FUNIT_H

#include "tri.h"
#include "quadratic.h"

#define FP_POW_TABLE_SIZE 4096   /* intervals of the specular power table */

struct fp_context;
struct fp_tri;
struct fp_vertex;

/* Shading kinds, the function unit's top-level key. */
enum {
    FP_SK_FLAT = 0,   /* one colour                                      */
    FP_SK_LINEAR,     /* interpolated colour (Gouraud, or unlit smooth)  */
    FP_SK_PHONG,      /* exact per-pixel lighting                        */
    FP_SK_FASTPHONG,  /* quadratics (Bishop & Weimer / the paper)        */
    FP_SK_COUNT
};

/* Depth modes of the frame-buffer accessor. */
enum {
    FP_DM_OFF = 0,    /* no depth test, no depth write                   */
    FP_DM_LESS,       /* LESS with depth write (the common case)         */
    FP_DM_GENERIC,    /* any function, any mask                          */
    FP_DM_COUNT
};

/* Material fields that follow the colour under colour-material. */
enum { FP_TRK_AMBIENT = 1, FP_TRK_DIFFUSE = 2, FP_TRK_SPECULAR = 4, FP_TRK_EMISSION = 8 };





typedef struct fp_span_entry {
    int kind, persp, dm;
    int lights;                  /* fast Phong: per-pixel light terms */
                                 /* -1: any */
    fp_span_fn fn;
    const char *name;
    fp_runs_fn runs;             /* fn's batch form (tri.h), or NULL */
} fp_span_entry;

static inline float fp_pow_lookup(const float *tab, float s)
{
    float f;
    int i;
    if (!(s > 0.0f)) return 0.0f;
    if (s >= 1.0f) return tab[FP_POW_TABLE_SIZE];
    f = s * FP_POW_TABLE_SIZE;
    i = (int)f;
    if (i > FP_POW_TABLE_SIZE - 1) i = FP_POW_TABLE_SIZE - 1;   /* s*N rounded up to N */
    f -= (float)i;
    return tab[i] + f * (tab[i + 1] - tab[i]);
}

/* The fast-Phong colour from the quadratics' values qv (in register order)
 * and, under colour material, the pixel's colour c.  Shared by the span
 * functions and the error estimate, so both see the same colour. */
static inline void fp_fast_colour(const fp_shade *sh, const float *qv,
                                  const float *c, float rgba[4])
{
    float dr = 0, dg = 0, db = 0, sr = 0, sg = 0, sb = 0;
    int i;
    for (i = 0; i < sh->nl; i++) {
        const fp_fast_light *l = &sh->fl[i];
        float dv = l->qd >= 0 ? qv[l->qd] : 1.0f;
        if (!(dv > 0.0f)) continue;        /* GL: no light, no highlight */
        if (l->qd >= 0) {
            dr += l->dcol[0] * dv; dg += l->dcol[1] * dv; db += l->dcol[2] * dv;
        }
        if (l->qs >= 0) {
            float sv = qv[l->qs], sp;
            if (sh->spec_quadratic) sp = sv > 0.0f ? (sv < 1.0f ? sv : 1.0f) : 0.0f;
            else sp = fp_pow_lookup(sh->powtab, sv);
            sr += l->scol[0] * sp; sg += l->scol[1] * sp; sb += l->scol[2] * sp;
        }
    }
    rgba[0] = qv[0];
    rgba[1] = qv[1];
    rgba[2] = qv[2];
    rgba[3] = sh->alpha;
    if (c) {   /* colour material: the tracked fields are the pixel's colour */
        if (sh->trk & FP_TRK_DIFFUSE) { dr *= c[0]; dg *= c[1]; db *= c[2]; rgba[3] = c[3]; }
        if (sh->trk & FP_TRK_SPECULAR) { sr *= c[0]; sg *= c[1]; sb *= c[2]; }
        if (sh->trk & FP_TRK_AMBIENT) {
            rgba[0] += c[0] * sh->amb[0]; rgba[1] += c[1] * sh->amb[1]; rgba[2] += c[2] * sh->amb[2];
        }
        if (sh->trk & FP_TRK_EMISSION) { rgba[0] += c[0]; rgba[1] += c[1]; rgba[2] += c[2]; }
    }
    rgba[0] += dr + sr; rgba[1] += dg + sg; rgba[2] += db + sb;
}

/* The scalar span functions of the table (funit.c); the SIMD spans
 * (simd.h) hand them what they leave out, and spans too short to fill a
 * vector. */
#define FP_SCALAR_SPAN(name) \
    void fp_##name(const struct fp_fb *fb, struct fp_tri *t, fp_span *s);
FP_SCALAR_SPAN(span_flat_zless)
FP_SCALAR_SPAN(span_flat_noz)
FP_SCALAR_SPAN(span_linear_affine_zless)
FP_SCALAR_SPAN(span_linear_persp_zless)
FP_SCALAR_SPAN(span_linear_affine_noz)
FP_SCALAR_SPAN(span_linear_persp_noz)
FP_SCALAR_SPAN(span_phong_zless)
FP_SCALAR_SPAN(span_fast_folded_zless)
FP_SCALAR_SPAN(span_fast_lights_zless)
FP_SCALAR_SPAN(span_generic)
#undef FP_SCALAR_SPAN

/* Choose the span function for a triangle's key (fast paths first unless
 * disabled, the generic function last). */
const fp_span_entry *fp_choose_span(int kind, int persp, int dm, int lights,
                                    int fast_paths);

/* Function-unit set-up for a triangle whose geometry setup is done:
 * fills t->sh, the attribute registers and t->span.  Fast-Phong triangles
 * shaded exactly are counted in fs. */
struct fp_wvert;
struct fp_frame_stats;
void fp_funit_setup(const struct fp_context *ctx, struct fp_tri *t,
                    const struct fp_wvert *w[3], int front,
                    const struct fp_vertex *provoking, fp_frame_stats *fs);

/* Load a quadratic given about local point (ue,ve) into the next quadratic
 * register of t (re-expressed about the local origin, rounded to
 * FP_QFRAC).  Returns the register index, or -1 when its values could
 * exceed +-2^21 somewhere in the bounding box. */
struct fp_tri;
int fp_funit_load_quadratic(struct fp_tri *t, const double T[6], double ue,
                            double ve);

/* Build the power table s^p, s in [0,1], FP_POW_TABLE_SIZE+1 entries. */
void fp_build_pow_table(float *tab, float shininess);

#endif
