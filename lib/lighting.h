/*
 * lighting.h - the OpenGL 1.x lighting equation (GL 1.5 spec, 2.14.1).
 *
 * One implementation serves per-vertex lighting (flat, Gouraud) and the
 * exact per-pixel Phong mode, so the two can differ only in where the
 * equation is evaluated.
 */
#ifndef FP_LIGHTING_H
#define FP_LIGHTING_H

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

/* Apply colour-material tracking: copy the colour into the tracked fields. */
void fp_material_track(fp_material *m, unsigned mode, const float c[4]);

#endif
