/*
 * lighting.c - the OpenGL 1.x lighting equation (GL 1.5 spec, 2.14.1):
 *
 *   c = e_cm + a_cm a_cs
 *     + sum_i att_i spot_i [ a_cm a_cli + (n . VP_i)+ d_cm d_cli
 *                            + f_i (n . h_i)+^s_rm s_cm s_cli ]
 *
 * with (x)+ = max(x,0), f_i = 1 when n . VP_i > 0, h_i = VP_i + (0,0,1)
 * (infinite viewer) or VP_i + unit(-P) (local viewer), normalized.
 */
#include "lighting.h"

void fp_light_vectors(const fp_lightset *ls, const fp_light_eye *l,
                      const float p[3], float L[3], float H[3], float *att)
{
    fp_light_vectors_inline(ls, l, p, L, H, att, 0);
}

void fp_light_eval(const fp_lightset *ls, const fp_material *m,
                   const float n[3], const float p[3], float out[4])
{
    fp_light_eval_inline(ls, m, n, p, out, 0);
}

void fp_material_track(fp_material *m, unsigned mode, const float c[4])
{
    int k;
    for (k = 0; k < 4; k++) {
        switch (mode) {
        case 0x1200: m->ambient[k] = c[k]; break;                 /* AMBIENT */
        case 0x1201: m->diffuse[k] = c[k]; break;                 /* DIFFUSE */
        case 0x1202: m->specular[k] = c[k]; break;                /* SPECULAR */
        case 0x1600: m->emission[k] = c[k]; break;                /* EMISSION */
        default:     m->ambient[k] = m->diffuse[k] = c[k]; break; /* AMBIENT_AND_DIFFUSE */
        }
    }
}
