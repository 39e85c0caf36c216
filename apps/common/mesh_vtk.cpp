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
#include <vtkLogger.h>
#include <vtkOBJReader.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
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
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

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

/* VTK's output window, replaced while a file is read: messages that the
 * readers' helpers send there (PLY, STL) are kept for the error text
 * instead of printed. */
class capture_window : public vtkOutputWindow {
public:
    static capture_window *New() { return new capture_window; }
    void DisplayText(const char *t) override { keep(t); }
    void DisplayErrorText(const char *t) override { keep(t); }
    void DisplayWarningText(const char *t) override { keep(t); }
    void DisplayGenericWarningText(const char *t) override { keep(t); }
    void DisplayDebugText(const char *) override {}
    std::string first;
private:
    void keep(const char *t)
    {
        if (!first.empty() || !t)
            return;
        std::string m = t;
        size_t p = m.find("): ");
        if (p != std::string::npos)
            m = m.substr(p + 3);
        else if ((p = m.find("\n")) != std::string::npos && m.compare(0, 6, "ERROR:") == 0)
            m = m.substr(p + 1);
        while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
            m.pop_back();
        for (char &c : m)
            if (c == '\n')
                c = ' ';
        first = m;
    }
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

template <class R>
vtkSmartPointer<vtkAlgorithm> reader_for(const char *path)
{
    auto r = vtkSmartPointer<R>::New();
    r->SetFileName(path);
    return r;
}

vtkSmartPointer<vtkAlgorithm> make_reader(int format, const char *path)
{
    switch (format) {
    case FP_MESH_OBJ: return reader_for<vtkOBJReader>(path);
    case FP_MESH_PLY: return reader_for<vtkPLYReader>(path);
    case FP_MESH_STL: return reader_for<vtkSTLReader>(path);
    case FP_MESH_VTP: return reader_for<vtkXMLPolyDataReader>(path);
    case FP_MESH_VTK: return reader_for<vtkPolyDataReader>(path);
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
    vtkNew<capture_window> window;
    vtkOutputWindow::SetInstance(window);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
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
                    !catcher->message.empty() ? catcher->message.c_str()
                    : !window->first.empty() ? window->first.c_str() : "the reader failed");
    if (raw->GetNumberOfCells() == 0 && !window->first.empty())
        return fail(err, errlen, path, "cannot read %s: %s", format_name(format),
                    window->first.c_str());
    if (raw->GetNumberOfCells() == 0)
        return fail(err, errlen, path, "no triangles in the file (VTK's %s reader "
                    "found no cells)", format_name(format));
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

    return 0;
}

/* ---- the reader in a child process ---------------------------------------- */

/* VTK's readers trust their input (vtkPLYReader dereferences past the end
 * of a truncated ASCII file, for one), so each file is read in a forked
 * child; the parent gets the checked triangles through a pipe, or the
 * child's error text, or learns that the reader crashed. */
struct wire_header {
    int rc;
    int nvertices, ntriangles, has_normals;
    int errlen;
};

bool write_all(int fd, const void *p, size_t n)
{
    const char *c = static_cast<const char *>(p);
    while (n > 0) {
        ssize_t k = ::write(fd, c, n);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return false;
        c += k;
        n -= static_cast<size_t>(k);
    }
    return true;
}

bool read_all(int fd, void *p, size_t n)
{
    char *c = static_cast<char *>(p);
    while (n > 0) {
        ssize_t k = ::read(fd, c, n);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return false;
        c += k;
        n -= static_cast<size_t>(k);
    }
    return true;
}

[[noreturn]] void child_main(int fd, const char *path, const fp_mesh_options *opt)
{
    fp_scene s;
    char err[2048] = "";
    fp_scene_init(&s);
    wire_header h{};
    h.rc = load(path, opt, &s, err, sizeof err);
    if (h.rc == 0) {
        h.nvertices = s.nvertices;
        h.ntriangles = s.ntriangles;
        h.has_normals = s.normals != nullptr;
    }
    h.errlen = static_cast<int>(std::strlen(err));
    bool ok = write_all(fd, &h, sizeof h) && write_all(fd, err, static_cast<size_t>(h.errlen));
    if (ok && h.rc == 0) {
        size_t nv = static_cast<size_t>(s.nvertices) * 3, nt = static_cast<size_t>(s.ntriangles) * 3;
        ok = write_all(fd, s.positions, nv * sizeof(float)) &&
             (!h.has_normals || write_all(fd, s.normals, nv * sizeof(float))) &&
             write_all(fd, s.indices, nt * sizeof(unsigned));
    }
    ::close(fd);
    _exit(ok ? 0 : 1);
}

int load_isolated(const char *path, const fp_mesh_options *opt, fp_scene *out, char *err,
                  size_t errlen)
{
    int fds[2];
    if (pipe(fds) != 0)
        return load(path, opt, out, err, errlen);
    std::fflush(nullptr);
    pid_t pid = fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        return load(path, opt, out, err, errlen);
    }
    if (pid == 0) {
        ::close(fds[0]);
        child_main(fds[1], path, opt);
    }
    ::close(fds[1]);
    wire_header h{};
    int rc = -1;
    bool got = read_all(fds[0], &h, sizeof h) && h.errlen >= 0 && h.errlen < 4096;
    std::string text;
    if (got) {
        text.resize(static_cast<size_t>(h.errlen));
        got = read_all(fds[0], &text[0], text.size());
    }
    if (got && h.rc == 0) {
        got = h.nvertices > 0 && h.ntriangles > 0 && h.nvertices <= INT_MAX / 3 &&
              h.ntriangles <= INT_MAX / 3;
        size_t nv = static_cast<size_t>(h.nvertices) * 3, nt = static_cast<size_t>(h.ntriangles) * 3;
        if (got) {
            out->positions = static_cast<float *>(std::malloc(nv * sizeof(float)));
            out->normals = h.has_normals ? static_cast<float *>(std::malloc(nv * sizeof(float)))
                                         : nullptr;
            out->indices = static_cast<unsigned *>(std::malloc(nt * sizeof(unsigned)));
            out->nvertices = h.nvertices;
            out->ntriangles = h.ntriangles;
            got = out->positions && out->indices && (!h.has_normals || out->normals) &&
                  read_all(fds[0], out->positions, nv * sizeof(float)) &&
                  (!h.has_normals || read_all(fds[0], out->normals, nv * sizeof(float))) &&
                  read_all(fds[0], out->indices, nt * sizeof(unsigned));
        }
        rc = got ? 0 : -1;
    } else if (got) {
        rc = h.rc == -2 ? -2 : -1;
        std::snprintf(err, errlen, "%s", text.c_str());
    }
    ::close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFSIGNALED(status) || !got) {
        fp_scene_free(out);
        int format = fp_mesh_format_from_path(path);
        if (WIFSIGNALED(status))
            return fail(err, errlen, path, "VTK's %s reader crashed on this file (signal "
                        "%d): the file is broken", format_name(format), WTERMSIG(status));
        return fail(err, errlen, path, "VTK's %s reader failed on this file (exit status %d)",
                    format_name(format), WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    }
    return rc;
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
    int rc = load_isolated(path, opt, out, err, errlen);
    if (rc == 0) {
        const char *base = std::strrchr(path, '/');
        std::snprintf(out->name, sizeof out->name, "%s", base ? base + 1 : path);
        if (set_mesh_rig(out) != 0)
            rc = fail(err, errlen, path, "coordinates too large: a camera framing "
                      "the mesh overflows float");
    }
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
