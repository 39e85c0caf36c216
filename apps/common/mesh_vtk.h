/*
 * mesh_vtk.h - triangle meshes from files, read through VTK.
 *
 * Only built when VTK is found; the build then defines FASTPHONG_HAVE_VTK
 * for everything that uses the scene library.
 */
#ifndef FASTPHONG_APPS_MESH_VTK_H
#define FASTPHONG_APPS_MESH_VTK_H

#include "scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Reads a Wavefront OBJ file into *out (polygons are triangulated).  The
 * file's vertex normals are used when it has them, otherwise area-weighted
 * normals are computed (coincident vertices, e.g. ones split by texture
 * coordinates, are merged first so the surface stays smooth).  The scene
 * gets the default mesh rig: a white directional key light, a dimmer
 * positional fill light, a grey-blue material with shininess 40, and a
 * camera framed for a square image, looking from the front right and above
 * (direction (0.6, 0.4, 1), y up; call fp_scene_frame_mesh() for other
 * sizes).  Returns 0 on success; on failure prints the reason to stderr,
 * returns -1 and leaves *out empty.                                        */
int fp_scene_load_obj(const char *path, fp_scene *out);

#ifdef __cplusplus
}
#endif
#endif
