/*
 * glscene.h - a fp_scene (apps/common/scene.h) drawn on real Mesa, the way
 * fastphong-ref draws it (see fastphong-ref.cpp's header for the
 * conventions), and the ID pass of fastphong-stats.  Needs a current
 * context from open_backend() (glbackend.h).
 */
#ifndef FASTPHONG_APPS_GLSCENE_H
#define FASTPHONG_APPS_GLSCENE_H

#include "glbackend.h"
#include "scene.h"

#include <cstdint>
#include <vector>

namespace fpref {

/* The projection matrix exactly as fp_perspective() builds it. */
void projection_matrix(const fp_scene_camera &c, double aspect, float m[16]);

/* GLSL 1.20 per-fragment Phong of the scene's fixed-function state (for
 * shading phong and fastphong); 0 on failure (message on stderr). */
GLuint phong_program(const fp_scene &s);

/* Loads the scene state (viewport, matrices, lights, material, depth test,
 * culling, shade model, clear colour, vertex arrays) for a w x h image. */
void apply_scene(const fp_scene &s, int w, int h, fp_enum shading);

/* ID encoding of the ID pass: triangle t is drawn in colour t + 1 (24 bits,
 * R low byte), exact in RGBA8 (k/255 converts back to k); 0 is the
 * background.  fastphong-stats draws the same colours with libfastphong. */
inline void id_colour(uint32_t t, float rgb[3])
{
    uint32_t k = t + 1;
    rgb[0] = static_cast<float>(k & 0xff) / 255.0f;
    rgb[1] = static_cast<float>((k >> 8) & 0xff) / 255.0f;
    rgb[2] = static_cast<float>((k >> 16) & 0xff) / 255.0f;
}
/* The triangle index + 1 of an RGBA8 pixel, 0 for the background. */
inline uint32_t id_decode(const uint8_t *px)
{
    return static_cast<uint32_t>(px[0]) | static_cast<uint32_t>(px[1]) << 8 |
           static_cast<uint32_t>(px[2]) << 16;
}
/* Most triangles the encoding holds. */
const int id_max_triangles = 0xfffffe;

/* The ID pass: the scene's geometry, culling and depth test as
 * apply_scene() sets them, unlit, flat, no dithering, each triangle in its
 * id_colour(); reads back w x h ids (bottom row first, as GL).  Leaves
 * lighting off.  Returns false on a GL error (message on stderr). */
bool draw_id_pass(const fp_scene &s, int w, int h, std::vector<uint32_t> *ids);

} // namespace fpref

#endif
