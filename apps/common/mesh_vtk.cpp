/*
 * mesh_vtk.cpp - meshes through VTK's readers, see mesh_vtk.h.
 */
#include "mesh_vtk.h"
#include "objcheck.h"

#include <vtkAbstractPolyDataReader.h>
#include <vtkAlgorithm.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <sys/stat.h>

#include <cerrno>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

/* Collects the messages VTK objects report (instead of VTK's output
 * window, which would print them with source file and line). */
class error_catcher : public vtkCommand {
public:
    static error_catcher *New() { return new error_catcher; }
    void Execute(vtkObject *, unsigned long event, void *data) override
    {
        if (event != vtkCommand::ErrorEvent)
            return;
        failed = true;
        if (!message.empty() || !data)
            return;
        /* "ERROR: In FILE, line N\nCLASS (0x...): text\n\n": keep the text */
        std::string m = static_cast<const char *>(data);
        size_t p = m.find("): ");
        if (p != std::string::npos)
            m = m.substr(p + 3);
        while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
            m.pop_back();
        for (char &c : m)
            if (c == '\n')
                c = ' ';
        message = m;
    }
    bool failed = false;
    std::string message;
};

int fail(char *err, size_t errlen, const char *path, const char *fmt, ...)
{
    if (!err || errlen == 0)
        return -1;
    int n = std::snprintf(err, errlen, "%s: ", path);
    if (n >= 0 && static_cast<size_t>(n) < errlen) {
        va_list ap;
        va_start(ap, fmt);
        std::vsnprintf(err + n, errlen - static_cast<size_t>(n), fmt, ap);
        va_end(ap);
    }
    return -1;
}

void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a; d[1] = b; d[2] = c; d[3] = e;
}

/* Every point finite and a float; every cell's ids in range; normals (when
 * present) one finite triple per point.  Runs on the reader's output,
 * before any filter indexes points by those ids. */
int check_poly(vtkPolyData *poly, const char *path, char *err, size_t errlen)
{
    vtkIdType np = poly->GetNumberOfPoints();
    for (vtkIdType i = 0; i < np; i++) {
        double p[3];
        poly->GetPoint(i, p);
        for (int k = 0; k < 3; k++)
            if (!std::isfinite(p[k]) || std::fabs(p[k]) > FLT_MAX)
                return fail(err, errlen, path, "point %lld: coordinate %g is %s",
                            static_cast<long long>(i), p[k],
                            std::isfinite(p[k]) ? "too large for a float" : "not finite");
    }
    vtkCellArray *arrays[4] = { poly->GetVerts(), poly->GetLines(), poly->GetPolys(),
                                poly->GetStrips() };
    vtkNew<vtkIdList> ids;
    for (vtkCellArray *a : arrays) {
        if (!a)
            continue;
        a->InitTraversal();
        vtkIdType cell = 0;
        while (a->GetNextCell(ids)) {
            for (vtkIdType k = 0; k < ids->GetNumberOfIds(); k++) {
                vtkIdType id = ids->GetId(k);
                if (id < 0 || id >= np)
                    return fail(err, errlen, path, "cell %lld refers to point %lld, "
                                "but the file has %lld points",
                                static_cast<long long>(cell), static_cast<long long>(id),
                                static_cast<long long>(np));
            }
            cell++;
        }
    }
    vtkDataArray *n = poly->GetPointData()->GetNormals();
    if (n) {
        if (n->GetNumberOfComponents() != 3 || n->GetNumberOfTuples() != np)
            return fail(err, errlen, path, "normals: %lld tuples of %d components "
                        "for %lld points", static_cast<long long>(n->GetNumberOfTuples()),
                        n->GetNumberOfComponents(), static_cast<long long>(np));
        for (vtkIdType i = 0; i < np; i++) {
            double v[3];
            n->GetTuple(i, v);
            for (int k = 0; k < 3; k++)
                if (!std::isfinite(v[k]) || std::fabs(v[k]) > FLT_MAX)
                    return fail(err, errlen, path, "normal of point %lld is not finite",
                                static_cast<long long>(i));
        }
    }
    return 0;
}

/* Copies the triangles of poly (triangulated, checked) into s. */
int copy_mesh(vtkPolyData *poly, bool use_normals, const char *path,
              fp_scene *s, char *err, size_t errlen)
{
    vtkIdType nv = poly->GetNumberOfPoints();
    vtkCellArray *polys = poly->GetPolys();
    vtkIdType nt = polys->GetNumberOfCells();

    if (nv <= 0 || nt <= 0)
        return fail(err, errlen, path, "no triangles in the file");
    if (nv > INT_MAX / 3 || nt > INT_MAX / 3)
        return fail(err, errlen, path, "mesh too large");
    vtkDataArray *normals = poly->GetPointData()->GetNormals();
    if (use_normals && (!normals || normals->GetNumberOfTuples() != nv))
        use_normals = false;
    s->positions = static_cast<float *>(std::malloc(sizeof(float) * 3 * nv));
    s->indices = static_cast<unsigned *>(std::malloc(sizeof(unsigned) * 3 * nt));
    if (use_normals)
        s->normals = static_cast<float *>(std::malloc(sizeof(float) * 3 * nv));
    if (!s->positions || !s->indices || (use_normals && !s->normals))
        return fail(err, errlen, path, "out of memory");
    s->nvertices = static_cast<int>(nv);

    for (vtkIdType i = 0; i < nv; i++) {
        double p[3];
        poly->GetPoint(i, p);
        for (int k = 0; k < 3; k++)
            s->positions[3 * i + k] = static_cast<float>(p[k]);
        if (use_normals) {
            double n[3];
            normals->GetTuple(i, n);
            double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (len > 0.0 && std::isfinite(len))
                n[0] /= len, n[1] /= len, n[2] /= len;
            for (int k = 0; k < 3; k++)
                s->normals[3 * i + k] = static_cast<float>(n[k]);
        }
    }

    vtkNew<vtkIdList> ids;
    int t = 0;
    polys->InitTraversal();
    while (polys->GetNextCell(ids) && t < nt) {
        if (ids->GetNumberOfIds() != 3)   /* the triangle filter's output */
            continue;
        bool ok = true;
        for (int k = 0; k < 3; k++)
            ok = ok && ids->GetId(k) >= 0 && ids->GetId(k) < nv;
        if (!ok)
            return fail(err, errlen, path, "triangle %d refers to a point out of range", t);
        for (int k = 0; k < 3; k++)
            s->indices[3 * t + k] = static_cast<unsigned>(ids->GetId(k));
        t++;
    }
    s->ntriangles = t;
    if (t == 0)
        return fail(err, errlen, path, "no triangles in the file");
    return 0;
}

/* Key light, fill light, material, camera for an arbitrary mesh. */
int set_mesh_rig(fp_scene *s)
{
    /* A three-quarter view from the front right and above, y up, framed
     * first: the fill light is placed relative to the framed camera. */
    s->camera.eye[0] = 0.6f;
    s->camera.eye[1] = 0.4f;
    s->camera.eye[2] = 1.0f;
    if (fp_scene_frame_mesh(s, 1, 1) != 0)
        return -1;
    double dist = 0.0;
    for (int k = 0; k < 3; k++) {
        double e = static_cast<double>(s->camera.eye[k]) - s->camera.center[k];
        dist += e * e;
    }
    dist = std::sqrt(dist);
    double fill[3] = { s->camera.center[0] + 0.75 * dist, s->camera.center[1] + 0.25 * dist,
                       s->camera.center[2] + 0.6 * dist };
    for (double f : fill)
        if (!(std::fabs(f) <= FLT_MAX))
            return -1;

    /* The scene is empty of lights here, so both slots exist. */
    fp_scene_light *key = fp_scene_add_light(s);
    set4(key->diffuse, 0.85f, 0.85f, 0.85f, 1.0f);
    set4(key->position, -0.4f, 0.7f, 0.6f, 0.0f);   /* directional */

    fp_scene_light *fl = fp_scene_add_light(s);
    set4(fl->diffuse, 0.35f, 0.35f, 0.4f, 1.0f);
    set4(fl->specular, 0.5f, 0.5f, 0.55f, 1.0f);
    /* front right, slightly above, about as far as the camera */
    set4(fl->position, static_cast<float>(fill[0]), static_cast<float>(fill[1]),
         static_cast<float>(fill[2]), 1.0f);

    set4(s->material.ambient, 0.55f, 0.6f, 0.7f, 1.0f);
    set4(s->material.diffuse, 0.55f, 0.6f, 0.7f, 1.0f);
    set4(s->material.specular, 0.6f, 0.6f, 0.6f, 1.0f);
    s->material.shininess = 40.0f;
    set4(s->global_ambient, 0.12f, 0.12f, 0.12f, 1.0f);
    set4(s->clear_color, 0.08f, 0.09f, 0.12f, 1.0f);
    return 0;
}

vtkSmartPointer<vtkAlgorithm> make_reader(int format, const char *path)
{
    switch (format) {
    case FP_MESH_OBJ: {
        auto r = vtkSmartPointer<vtkOBJReader>::New();
        r->SetFileName(path);
        return r;
    }
    case FP_MESH_PLY: {
        auto r = vtkSmartPointer<vtkPLYReader>::New();
        r->SetFileName(path);
        return r;
    }
    case FP_MESH_STL: {
        auto r = vtkSmartPointer<vtkSTLReader>::New();
        r->SetFileName(path);
        return r;
    }
    case FP_MESH_VTP: {
        auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
        r->SetFileName(path);
        return r;
    }
    case FP_MESH_VTK: {
        auto r = vtkSmartPointer<vtkPolyDataReader>::New();
        r->SetFileName(path);
        return r;
    }
    }
    return nullptr;
}

const char *format_name(int format)
{
    static const char *const names[] = { "OBJ", "PLY", "STL", "VTK XML polydata",
                                         "VTK legacy polydata" };
    return format >= 0 && format <= FP_MESH_VTK ? names[format] : "mesh";
}

int load(const char *path, const fp_mesh_options *opt, fp_scene *out, char *err,
         size_t errlen)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        int e = errno;
        fail(err, errlen, path, "cannot open: %s", std::strerror(e));
        return e == ENOENT || e == ENOTDIR ? -2 : -1;
    }
    if (S_ISDIR(st.st_mode))
        return fail(err, errlen, path, "is a directory, not a mesh file");
    if (!S_ISREG(st.st_mode))
        return fail(err, errlen, path, "not a regular file (a pipe or a device?); "
                    "mesh files are read twice, give a file");
    std::FILE *f = std::fopen(path, "rb");
    if (!f)
        return fail(err, errlen, path, "cannot open: %s", std::strerror(errno));
    std::fclose(f);
    int format = fp_mesh_format_from_path(path);
    if (format == FP_MESH_UNKNOWN)
        return fail(err, errlen, path, "unknown mesh format (known: %s)",
                    fp_mesh_format_list());
    if (st.st_size == 0)
        return fail(err, errlen, path, "empty file");
    if (format == FP_MESH_OBJ && fp_obj_check(path, nullptr, err, errlen) != 0)
        return -1;

    /* VTK prints errors through its output window; collect them instead. */
    vtkObject::GlobalWarningDisplayOff();
    vtkNew<error_catcher> catcher;
    vtkSmartPointer<vtkAlgorithm> reader = make_reader(format, path);
    reader->AddObserver(vtkCommand::ErrorEvent, catcher);
    if (format == FP_MESH_VTK) {
        auto *legacy = vtkPolyDataReader::SafeDownCast(reader);
        if (!legacy->IsFilePolyData())
            return fail(err, errlen, path, "not a VTK legacy polydata file");
    }
    reader->Update();
    vtkPolyData *raw = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
    if (catcher->failed || !raw)
        return fail(err, errlen, path, "cannot read %s: %s", format_name(format),
                    catcher->message.empty() ? "the reader failed" : catcher->message.c_str());
    if (check_poly(raw, path, err, errlen) != 0)
        return -1;
    bool has_normals = raw->GetPointData()->GetNormals() != nullptr &&
                       !(opt && opt->faceted);

    /* Readers duplicate a point for every distinct texture coordinate or
     * normal, STL stores every triangle's corners, and files may repeat
     * points; without file normals, merge coincident points so computed
     * normals are smooth across such seams. */
    vtkSmartPointer<vtkAlgorithm> last = reader;
    vtkNew<vtkCleanPolyData> clean;
    if (!has_normals) {
        clean->SetInputConnection(reader->GetOutputPort());
        clean->PointMergingOn();
        clean->SetTolerance(0.0);
        clean->AddObserver(vtkCommand::ErrorEvent, catcher);
        last = clean.Get();
    }
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputConnection(last->GetOutputPort());
    tri->PassVertsOff();
    tri->PassLinesOff();
    tri->AddObserver(vtkCommand::ErrorEvent, catcher);
    tri->Update();
    if (catcher->failed)
        return fail(err, errlen, path, "cannot triangulate: %s", catcher->message.c_str());

    if (copy_mesh(tri->GetOutput(), has_normals, path, out, err, errlen) != 0)
        return -1;
    if (opt && opt->faceted) {
        if (fp_mesh_facet(out) != 0)
            return fail(err, errlen, path, "out of memory making faceted normals");
    } else if (!out->normals && fp_mesh_compute_normals(out) != 0) {
        return fail(err, errlen, path, "out of memory computing normals");
    }
    if (opt && opt->flip_normals)
        fp_mesh_flip(out);

    const char *base = std::strrchr(path, '/');
    std::snprintf(out->name, sizeof out->name, "%s", base ? base + 1 : path);
    if (set_mesh_rig(out) != 0)
        return fail(err, errlen, path, "coordinates too large: a camera framing "
                    "the mesh overflows float");
    return 0;
}

} // namespace

extern "C" int fp_scene_load_mesh(const char *path, const fp_mesh_options *opt,
                                  fp_scene *out, char *err, size_t errlen)
{
    fp_scene_init(out);
    if (err && errlen)
        err[0] = '\0';
    if (!path || !*path) {
        fail(err, errlen, "(mesh)", "empty path");
        return -1;
    }
    int rc = load(path, opt, out, err, errlen);
    if (rc != 0)
        fp_scene_free(out);
    return rc;
}

extern "C" int fp_scene_load_obj(const char *path, fp_scene *out)
{
    char err[1024];
    if (fp_scene_load_mesh(path, nullptr, out, err, sizeof err) != 0) {
        std::fprintf(stderr, "%s\n", err);
        return -1;
    }
    return 0;
}
