/*
 * objcheck.h - the validation pass a Wavefront OBJ file goes through before
 * VTK's reader sees it (vtkOBJReader trusts its input: an index past the
 * end, or a normal index past the normals, makes it read out of bounds).
 */
#ifndef FASTPHONG_APPS_OBJCHECK_H
#define FASTPHONG_APPS_OBJCHECK_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Reads the OBJ file at path once and checks, line by line:
 *   v x y z [w] [r g b]  3 to 7 numbers, each finite and within float range;
 *   vn x y z             3 such numbers;
 *   vt u [v [w]]         1 to 3 such numbers;
 *   f / l / p            at least 3 / 2 / 1 references "v", "v/t", "v//n"
 *                        or "v/t/n"; each index a non-zero integer that
 *                        refers to an element already defined (negative:
 *                        counted back from the last one, as OBJ says);
 *                        all references of one face have the same form;
 *   lines of at most 64 KiB; other statements (o, g, s, usemtl, mtllib,
 *   ...) are ignored, as VTK ignores them.
 * Returns 0 when the file is fit for vtkOBJReader and *nfaces (may be NULL)
 * gets the number of `f` statements; otherwise writes "path:line: what is
 * wrong" into err and returns -1.                                         */
int fp_obj_check(const char *path, long *nfaces, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
