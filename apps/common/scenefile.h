/*
 * scenefile.h - scene description files (data/scenes/NAME.scene), read by
 * fastphong-render (libfastphong) and fastphong-ref (real Mesa), so both
 * draw exactly the same thing.  The format is documented in
 * data/scenes/README.md; in short, one directive per line:
 *
 *     scene 1                      first line: format and version
 *     root ../..                   base for relative mesh paths
 *     mesh builtin default         builtin default|sphere|torus, obj PATH,
 *     sphere  cx cy cz r slices stacks           or procedural pieces
 *     torus   cx cy cz R r major minor tilt
 *     grid    cx cy cz size n
 *     eye/center/up x y z, fovy deg, near n, far f, frame
 *     clear r g b a, global_ambient r g b a, local_viewer 0|1,
 *     two_side 0|1, cull 0|1, shading flat|gouraud|phong|fastphong
 *     material                     then ambient/diffuse/specular/emission
 *                                  r g b a, shininess s
 *     light directional x y z      (or point x y z, spot x y z dx dy dz
 *                                  cutoff exponent), then ambient/diffuse/
 *                                  specular r g b a, attenuation k0 k1 k2,
 *                                  position x y z w, spot_direction x y z,
 *                                  spot_cutoff deg, spot_exponent e
 *
 * Everything not given keeps the value of the mesh's rig (built-in scene
 * or OBJ rig, see scene.h and mesh_vtk.h) or GL's default; the first
 * `light` line drops the rig's lights.
 */
#ifndef FASTPHONG_APPS_SCENEFILE_H
#define FASTPHONG_APPS_SCENEFILE_H

#include "scene.h"
#include "opts.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FP_SCENE_PATH_MAX 1024

typedef struct fp_scene_file_info {
    int     frame;        /* 1: frame the camera at render size           */
    int     has_shading;  /* the file names a shading mode                */
    fp_enum shading;      /* FP_FLAT / FP_SMOOTH / FP_PHONG / FP_FASTPHONG */
    char    mesh_path[FP_SCENE_PATH_MAX]; /* resolved OBJ path, or ""     */
} fp_scene_file_info;

/* Parses the scene file at path into *out (and *info, which may be NULL).
 * Returns 0 on success.  On failure writes "file:line: reason" into err
 * (errlen bytes, may be NULL/0), leaves *out empty and returns -1; a
 * missing scene file or mesh file returns -2 (so callers can skip when
 * shared meshes are absent) with the same message.                                          */
int fp_scene_load_file(const char *path, fp_scene *out,
                       fp_scene_file_info *info, char *err, size_t errlen);

/* Shading names used by the tools and the file format: "flat", "gouraud",
 * "phong", "fastphong".  Return 0 and the value, or -1 when unknown.      */
int fp_scene_shading_from_name(const char *name, fp_enum *out);
const char *fp_scene_shading_name(fp_enum shading);

/* The scene options every rendering tool shares: --scene NAME,
 * --scene-file FILE, --mesh FILE, --flip-normals, --no-normals.  The
 * values land in *a (zero it first).                                      */
typedef struct fp_scene_args {
    const char *scene, *scene_file, *mesh;
    int scene_given, scene_file_given, mesh_given;
    int flip_normals, no_normals;
} fp_scene_args;

/* An option table (opts.h) that fills *a; one table per program (it is
 * static storage).                                                        */
const fp_opt *fp_scene_options(fp_scene_args *a);

/* Usage errors among the scene options (more than one source, mesh
 * options without --mesh, an unknown mesh extension): message through
 * fp_cli_error and FP_EXIT_USAGE; -1 when there is none.                  */
int fp_scene_args_check(const fp_scene_args *a);

/* fp_scene_args_check(), then loads the scene a asks for (the built-in
 * "default" when it asks for none), frames it for width x height where the
 * source asks for it, and runs fp_scene_check().  Returns the exit status:
 * FP_EXIT_OK, FP_EXIT_USAGE, FP_EXIT_NOINPUT (a file does not exist) or
 * FP_EXIT_FAILURE (any other error); messages through fp_cli_error's tool
 * name, naming the file (and line) and what is wrong.                     */
int fp_scene_args_load(const fp_scene_args *a, int width, int height,
                       fp_scene *out, fp_scene_file_info *info);

/* The one way both renderers get their scene: exactly one of builtin,
 * file and mesh is non-NULL/non-empty (builtin "default" when all are
 * empty).  Loads it and frames the camera for width x height where the
 * source asks for it (built-in scenes and OBJ meshes always; scene files
 * when they say `frame`), then runs fp_scene_check().  Returns 0, -1 on
 * error (message on stderr, prefixed by tool), or -2 when a mesh file
 * does not exist.  (fp_scene_args_load is the same with exit statuses.)   */
int fp_scene_load_source(const char *tool, const char *builtin,
                         const char *file, const char *mesh, int width,
                         int height, fp_scene *out, fp_scene_file_info *info);

#ifdef __cplusplus
}
#endif
#endif
