/*
 * fptest_mesh.h - a shared mesh (FASTPHONG_SHARED_DATA/<name>.obj) loaded
 * and framed for a size x size image, or a skip message.  Needs the scene
 * library (apps/common/scene.h) with the VTK mesh reader; defined only
 * where FASTPHONG_HAVE_VTK is.
 */
#ifndef FPTEST_MESH_H
#define FPTEST_MESH_H

#include "fptest.h"
#include "scene.h"

#ifdef FASTPHONG_HAVE_VTK
#include "mesh_vtk.h"

/* 0 and *sc loaded and framed; -1 after printing why it was skipped. */
static inline int fpt_load_shared_mesh(const char *prog, const char *name, int size,
                                       fp_scene *sc)
{
    const char *data = fpt_shared_data();
    char path[4096];
    if (!data) {
        fprintf(stderr, "%s: no FASTPHONG_SHARED_DATA: %s skipped\n", prog, name);
        return -1;
    }
    snprintf(path, sizeof path, "%s/%s.obj", data, name);
    if (fp_scene_load_obj(path, sc) != 0) {
        fprintf(stderr, "%s: %s not loaded: skipped\n", prog, path);
        return -1;
    }
    fp_scene_frame_mesh(sc, size, size);
    return 0;
}
#endif /* FASTPHONG_HAVE_VTK */

#endif
