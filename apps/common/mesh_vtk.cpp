/*
 * mesh_vtk.cpp - OBJ meshes through VTK's reader, see mesh_vtk.h.
 */
#include "mesh_vtk.h"

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a; d[1] = b; d[2] = c; d[3] = e;
}

/* Copies the triangles of poly (already triangulated) into s.  Returns 0,
 * or -1 with a message when the mesh is empty, too large or memory runs
 * out. */
int copy_mesh(vtkPolyData *poly, bool use_normals, const char *path,
              fp_scene *s)
{
    vtkIdType nv = poly->GetNumberOfPoints();
    vtkCellArray *polys = poly->GetPolys();
    vtkIdType nt = polys->GetNumberOfCells();

    if (nv <= 0 || nt <= 0) {
        std::fprintf(stderr, "%s: no triangles in the file\n", path);
        return -1;
    }
    if (nv > INT_MAX / 3 || nt > INT_MAX / 3) {
        std::fprintf(stderr, "%s: mesh too large\n", path);
        return -1;
    }
    s->positions = static_cast<float *>(std::malloc(sizeof(float) * 3 * nv));
    s->indices = static_cast<unsigned *>(std::malloc(sizeof(unsigned) * 3 * nt));
    if (use_normals)
        s->normals = static_cast<float *>(std::malloc(sizeof(float) * 3 * nv));
    if (!s->positions || !s->indices || (use_normals && !s->normals)) {
        std::fprintf(stderr, "%s: out of memory\n", path);
        return -1;
    }
    s->nvertices = static_cast<int>(nv);

    vtkDataArray *normals = poly->GetPointData()->GetNormals();
    for (vtkIdType i = 0; i < nv; i++) {
        double p[3];
        poly->GetPoint(i, p);
        for (int k = 0; k < 3; k++)
            s->positions[3 * i + k] = static_cast<float>(p[k]);
        if (use_normals) {
            double n[3];
            normals->GetTuple(i, n);
            double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (len > 0.0)
                n[0] /= len, n[1] /= len, n[2] /= len;
            for (int k = 0; k < 3; k++)
                s->normals[3 * i + k] = static_cast<float>(n[k]);
        }
    }

    vtkNew<vtkIdList> ids;
    int t = 0;
    polys->InitTraversal();
    while (polys->GetNextCell(ids)) {
        if (ids->GetNumberOfIds() != 3)   /* the triangle filter's output */
            continue;
        for (int k = 0; k < 3; k++)
            s->indices[3 * t + k] = static_cast<unsigned>(ids->GetId(k));
        t++;
    }
    s->ntriangles = t;
    if (t == 0) {
        std::fprintf(stderr, "%s: no triangles in the file\n", path);
        return -1;
    }
    return 0;
}

/* Key light, fill light, material, camera for an arbitrary mesh. */
void set_mesh_rig(fp_scene *s)
{
    /* A three-quarter view from the front right and above, y up, framed
     * first: the fill light is placed relative to the framed camera. */
    s->camera.eye[0] = 0.6f;
    s->camera.eye[1] = 0.4f;
    s->camera.eye[2] = 1.0f;
    fp_scene_frame_mesh(s, 1, 1);
    float dist = 0.0f;
    for (int k = 0; k < 3; k++) {
        float e = s->camera.eye[k] - s->camera.center[k];
        dist += e * e;
    }
    dist = std::sqrt(dist);

    /* The scene is empty of lights here, so both slots exist. */
    fp_scene_light *key = fp_scene_add_light(s);
    set4(key->diffuse, 0.85f, 0.85f, 0.85f, 1.0f);
    set4(key->position, -0.4f, 0.7f, 0.6f, 0.0f);   /* directional */

    fp_scene_light *fill = fp_scene_add_light(s);
    set4(fill->diffuse, 0.35f, 0.35f, 0.4f, 1.0f);
    set4(fill->specular, 0.5f, 0.5f, 0.55f, 1.0f);
    /* front right, slightly above, about as far as the camera */
    set4(fill->position, s->camera.center[0] + 0.75f * dist,
         s->camera.center[1] + 0.25f * dist,
         s->camera.center[2] + 0.6f * dist, 1.0f);

    set4(s->material.ambient, 0.55f, 0.6f, 0.7f, 1.0f);
    set4(s->material.diffuse, 0.55f, 0.6f, 0.7f, 1.0f);
    set4(s->material.specular, 0.6f, 0.6f, 0.6f, 1.0f);
    s->material.shininess = 40.0f;
    set4(s->global_ambient, 0.12f, 0.12f, 0.12f, 1.0f);
    set4(s->clear_color, 0.08f, 0.09f, 0.12f, 1.0f);
}

} // namespace

extern "C" int fp_scene_load_obj(const char *path, fp_scene *out)
{
    fp_scene_init(out);

    /* vtkOBJReader reports a missing file only through VTK's output
     * window; check it here for a clear message. */
    std::FILE *f = std::fopen(path, "rb");
    if (!f) {
        std::fprintf(stderr, "%s: cannot open\n", path);
        return -1;
    }
    std::fclose(f);

    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(path);
    reader->Update();
    bool has_normals = reader->GetOutput()->GetPointData()->GetNormals() != nullptr;

    /* The reader duplicates a vertex for every distinct texture coordinate
     * it carries, and files may repeat vertices; without file normals,
     * merge coincident points so computed normals are smooth across such
     * seams. */
    vtkSmartPointer<vtkAlgorithm> last = reader.Get();
    vtkNew<vtkCleanPolyData> clean;
    if (!has_normals) {
        clean->SetInputConnection(reader->GetOutputPort());
        clean->PointMergingOn();
        clean->SetTolerance(0.0);
        last = clean.Get();
    }
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputConnection(last->GetOutputPort());
    tri->PassVertsOff();
    tri->PassLinesOff();
    tri->Update();

    if (copy_mesh(tri->GetOutput(), has_normals, path, out) != 0) {
        fp_scene_free(out);
        return -1;
    }
    if (!has_normals && fp_mesh_compute_normals(out) != 0) {
        std::fprintf(stderr, "%s: out of memory computing normals\n", path);
        fp_scene_free(out);
        return -1;
    }

    const char *base = std::strrchr(path, '/');
    std::snprintf(out->name, sizeof out->name, "%s", base ? base + 1 : path);
    set_mesh_rig(out);
    return 0;
}
