/*
 * mesh_vtk.h - triangle meshes from files, read through VTK's readers.
 *
 * Only built when VTK is found; the build then defines FASTPHONG_HAVE_VTK
 * for everything that uses the scene library.
 */
#ifndef FASTPHONG_APPS_MESH_VTK_H
#define FASTPHONG_APPS_MESH_VTK_H

#include "scene.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Reads the mesh file at path into *out, the format chosen by the
 * extension (fp_mesh_format_from_path, scene.h): .obj (vtkOBJReader, after
 * the validation pass of objcheck.h), .ply (vtkPLYReader), .stl
 * (vtkSTLReader), .vtp (vtkXMLPolyDataReader), .vtk (vtkPolyDataReader,
 * legacy polydata).  The path must name a regular file.  Whatever the
 * reader returns is checked before use: every point finite and within
 * float range, every cell's point ids in range, file normals one finite
 * triple per point.  Polygons and strips are triangulated; lines and
 * vertices are dropped.  The file's point normals are used when it has
 * them, otherwise area-weighted normals are computed (coincident points,
 * e.g. ones split by texture coordinates, are merged first so the surface
 * stays smooth); opt (may be NULL) can flip or facet them (scene.h).
 *
 * The scene gets the default mesh rig: a white directional key light, a
 * dimmer positional fill light, a grey-blue material with shininess 40,
 * and a camera framed for a square image, looking from the front right
 * and above (direction (0.6, 0.4, 1), y up; call fp_scene_frame_mesh()
 * for other sizes).
 *
 * Returns 0 on success; -2 when the file does not exist; -1 for every
 * other failure.  On failure writes "path: what is wrong" (or
 * "path:line: ..." for OBJ) into err (errlen bytes; may be NULL/0) and
 * leaves *out empty.                                                      */
int fp_scene_load_mesh(const char *path, const fp_mesh_options *opt,
                       fp_scene *out, char *err, size_t errlen);

/* fp_scene_load_mesh(path, NULL, out, ...) printing the message on stderr;
 * returns 0 or -1 (any format, despite the name).                        */
int fp_scene_load_obj(const char *path, fp_scene *out);

#ifdef __cplusplus
}
#endif
#endif
