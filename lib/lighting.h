/*
 * lighting.h - the OpenGL 1.x lighting equation (GL 1.5 spec, 2.14.1).
 *
 * One implementation serves per-vertex lighting (flat, Gouraud) and the
 * exact per-pixel Phong mode, so the two can differ only in where the
 * equation is evaluated.
 */
#ifndef FP_LIGHTING_H
#define FP_LIGHTING_H

#include <math.h>
#include "fpmath.h"

typedef struct fp_material {
    float ambient[4], diffuse[4], specular[4], emission[4];
    float shininess;
} fp_material;

/* An enabled light in eye space, derived by fp_validate(). */
typedef struct fp_light_eye {
    int positional;        /* position w != 0 */
    float pos[3];          /* positional: position / w; else unit direction */
    float halfway[3];      /* directional light, infinite viewer: unit h    */
    float ambient[4], diffuse[4], specular[4];
    int spot;              /* cutoff != 180 */
    float spot_dir[3];     /* unit */
    float spot_cos_cutoff, spot_exponent;
    int attenuated;        /* positional and (k0,k1,k2) != (1,0,0) */
    float k0, k1, k2;
} fp_light_eye;

typedef struct fp_lightset {
    int n;
    fp_light_eye l[8];
    float global_ambient[4];
    int local_viewer;
    int needs_eye_pos;     /* any positional light, spot, or local viewer */
    int any_spot;          /* any spot light (the SIMD exact-Phong spans
                              leave those to the scalar one) */
} fp_lightset;

/* Per-light geometric factors at an eye-space point p:
 * L (unit, towards the light), H (unit halfway vector) and att*spot.    */
void fp_light_vectors(const fp_lightset *ls, const fp_light_eye *l,
                      const float p[3], float L[3], float H[3], float *att);

/* Lit colour at eye-space point p with normal n, as GL: n is used as given
 * (GL_NORMALIZE decides whether it is unit); a zero normal yields
 * emission + ambient terms only.  Result clamped to [0,1]; alpha is the
 * material's diffuse alpha.                                                */
void fp_light_eval(const fp_lightset *ls, const fp_material *m,
                   const float n[3], const float p[3], float out[4]);

/* The same two as inline functions, for the per-pixel span functions
 * (identical arithmetic: one definition).  plain, a constant at each call:
 * the caller knows no light is a spot and the viewer is at infinity, and
 * those branches fold away (the exact-Phong span's common case). */
#if defined(__GNUC__)
#define FP_LIGHT_INLINE inline __attribute__((always_inline))
#else
#define FP_LIGHT_INLINE inline
#endif
static inline float fp_dot3(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void fp_normalize3(float v[3])
{
    float l2 = fp_dot3(v, v);
    if (l2 > 0.0f) {
        float s = 1.0f / sqrtf(l2);
        v[0] *= s; v[1] *= s; v[2] *= s;
    }
}

static FP_LIGHT_INLINE void fp_light_vectors_inline(const fp_lightset *ls,
                                                    const fp_light_eye *l, const float p[3],
                                                    float L[3], float H[3], float *att,
                                                    int plain)
{
    float a = 1.0f;
    if (l->positional) {
        float d2, d;
        L[0] = l->pos[0] - p[0];
        L[1] = l->pos[1] - p[1];
        L[2] = l->pos[2] - p[2];
        d2 = fp_dot3(L, L);
        d = sqrtf(d2);
        if (d > 0.0f) { L[0] /= d; L[1] /= d; L[2] /= d; }
        if (l->attenuated) {
            float den = l->k0 + l->k1 * d + l->k2 * d2;
            a = den > 0.0f ? 1.0f / den : 0.0f;
        }
    } else {
        L[0] = l->pos[0]; L[1] = l->pos[1]; L[2] = l->pos[2];
    }
    if (!plain && l->spot) {
        float c = -fp_dot3(L, l->spot_dir);
        if (c >= l->spot_cos_cutoff)
            a *= l->spot_exponent == 0.0f ? 1.0f
                 : powf(c > 0.0f ? c : 0.0f, l->spot_exponent);
        else
            a = 0.0f;
    }
    if (!plain && ls->local_viewer) {
        float v[3] = { -p[0], -p[1], -p[2] };
        fp_normalize3(v);
        H[0] = L[0] + v[0]; H[1] = L[1] + v[1]; H[2] = L[2] + v[2];
        fp_normalize3(H);
    } else if (l->positional) {
        H[0] = L[0]; H[1] = L[1]; H[2] = L[2] + 1.0f;
        fp_normalize3(H);
    } else {
        H[0] = l->halfway[0]; H[1] = l->halfway[1]; H[2] = l->halfway[2];
    }
    *att = a;
}

static inline float fp_clamp01(float x)
{
    return x > 1.0f ? 1.0f : (x > 0.0f ? x : 0.0f);
}

static FP_LIGHT_INLINE void fp_light_eval_inline(const fp_lightset *ls, const fp_material *m,
                                                 const float n[3], const float p[3],
                                                 float out[4], int plain)
{
    float r = m->emission[0] + m->ambient[0] * ls->global_ambient[0];
    float g = m->emission[1] + m->ambient[1] * ls->global_ambient[1];
    float b = m->emission[2] + m->ambient[2] * ls->global_ambient[2];
    int i;
    for (i = 0; i < ls->n; i++) {
        const fp_light_eye *l = &ls->l[i];
        float L[3], H[3], att, nl;
        fp_light_vectors_inline(ls, l, p, L, H, &att, plain);
        if (att == 0.0f) continue;
        nl = fp_dot3(n, L);
        r += att * m->ambient[0] * l->ambient[0];
        g += att * m->ambient[1] * l->ambient[1];
        b += att * m->ambient[2] * l->ambient[2];
        if (nl > 0.0f) {
            float nh = fp_dot3(n, H), s;
            r += att * nl * m->diffuse[0] * l->diffuse[0];
            g += att * nl * m->diffuse[1] * l->diffuse[1];
            b += att * nl * m->diffuse[2] * l->diffuse[2];
            s = nh > 0.0f ? fp_powf(nh, m->shininess) : 0.0f;   /* fpmath.h */
            if (s > 0.0f) {
                r += att * s * m->specular[0] * l->specular[0];
                g += att * s * m->specular[1] * l->specular[1];
                b += att * s * m->specular[2] * l->specular[2];
            }
        }
    }
    out[0] = fp_clamp01(r);
    out[1] = fp_clamp01(g);
    out[2] = fp_clamp01(b);
    out[3] = fp_clamp01(m->diffuse[3]);
}

/* Apply colour-material tracking: copy the colour into the tracked fields. */
void fp_material_track(fp_material *m, unsigned mode, const float c[4]);

#endif
