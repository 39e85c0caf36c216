/*
 * test_stats.cpp - tests of fastphong-stats (suite 'stats').  Each test
 * runs the tool into a fresh directory under the build tree and checks its
 * outputs:
 *
 *   coverage NAME ARGS...  per-triangle coverage against Mesa: fp_visible
 *          == mesa_visible on every triangle, except snapping ties, which
 *          the test names (pixel, both triangles) and bounds: the two
 *          triangles share an edge, the pixel centre lies within 1/256 px
 *          of it, a triangle differs by at most one pixel per tie and a
 *          scene has at most 4 ties.  llvmpipe computes window coordinates
 *          in float, fastphong in double, so a centre that close to an
 *          edge can snap to the other side (tests/regression/README.md,
 *          "Coverage").  Measured at 512x512 (Mesa 22.3.6, LLVM 15): spot 2
 *          ties, fandisk 2, teapot 1, cow, suzanne and the default scene 0.
 *   consistency ARGS...   the .vtp read back with vtkXMLPolyDataReader has
 *          one cell per triangle; its arrays sum to the JSON totals; the CSV
 *          holds the same values; visited >= covered for every traversal;
 *          overlapped cycles <= cycles on every triangle.  Then the PNGs:
 *          they exist, have the requested size, and the surface of the
 *          visits, cycles and error maps is not one colour.
 *   single OBJ            a mesh of one triangle with --overlap: the
 *          overlapped count equals the per-triangle bound.
 *   bad-input             no triangles, an unreadable and a missing file, a
 *          size over the maximum, no OSMesa (GALLIUM_DRIVER naming a driver
 *          it lacks), an output directory that does not exist: each exits
 *          non-zero with a message and leaves no output file behind.  (Each
 *          launch costs about 0.7 s of CPU in the dynamic loader and the
 *          libraries' start-up, so the cases are few.)
 *
 * Usage: test_stats TOOL WORKDIR MODE ARGS...  Exit 0 pass, 77 skip.
 */
#include "images.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

int failures = 0;

#define CHECK(cond, ...)                                                          \
    do {                                                                          \
        if (!(cond)) {                                                            \
            std::fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, \
                         #cond);                                                  \
            std::fprintf(stderr, __VA_ARGS__);                                    \
            std::fprintf(stderr, "\n");                                           \
            failures++;                                                           \
        }                                                                         \
    } while (0)

std::string tool, workdir;

const char *const suffixes[] = { ".vtp", ".csv", "-visits.png", "-cycles.png",
                                 "-error.png", "-mismatch.png", "-chart.png" };

struct result {
    int status = -1;
    std::string out, err;
};

std::string slurp(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

std::string quote(const std::string &s)
{
    std::string r = "'";
    for (char c : s) {
        if (c == '\'') r += "'\\''";
        else r += c;
    }
    return r + "'";
}

result run(const std::string &env, const std::vector<std::string> &args)
{
    std::string cmd = env + " " + quote(tool);
    for (const std::string &a : args)
        cmd += " " + quote(a);
    std::string o = workdir + "/stdout.txt", e = workdir + "/stderr.txt";
    cmd += " >" + quote(o) + " 2>" + quote(e);
    int st = std::system(cmd.c_str());
    result r;
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
    r.out = slurp(o);
    r.err = slurp(e);
    return r;
}

bool exists(const std::string &p)
{
    struct stat sb;
    return stat(p.c_str(), &sb) == 0;
}

/* ---- a little JSON: numbers by key, and the mismatch objects -------------------- */

bool json_number(const std::string &js, const std::string &key, double *v)
{
    std::string k = "\"" + key + "\":";
    size_t p = js.find(k);
    if (p == std::string::npos)
        return false;
    const char *s = js.c_str() + p + k.size();
    char *end;
    *v = std::strtod(s, &end);
    return end != s;
}

struct mismatch {
    int x, y;
    long fp, mesa;
    bool shared;
    double dist;
};

std::vector<mismatch> json_mismatches(const std::string &js)
{
    std::vector<mismatch> r;
    size_t p = js.find("\"mismatches\":[");
    if (p == std::string::npos)
        return r;
    size_t end = js.find(']', p);
    std::string list = js.substr(p, end - p);
    size_t q = 0;
    while ((q = list.find("{\"x\":", q)) != std::string::npos) {
        size_t e = list.find('}', q);
        std::string obj = list.substr(q, e - q + 1);
        mismatch m{};
        double v;
        json_number(obj, "x", &v); m.x = static_cast<int>(v);
        json_number(obj, "y", &v); m.y = static_cast<int>(v);
        json_number(obj, "fp", &v); m.fp = static_cast<long>(v);
        json_number(obj, "mesa", &v); m.mesa = static_cast<long>(v);
        m.shared = obj.find("\"shared_edge\":true") != std::string::npos;
        m.dist = json_number(obj, "edge_distance_px", &v) ? v : NAN;
        r.push_back(m);
        q = e;
    }
    return r;
}

/* ---- the CSV -------------------------------------------------------------------- */

struct csv {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    int col(const std::string &name) const
    {
        for (size_t i = 0; i < header.size(); i++)
            if (header[i] == name)
                return static_cast<int>(i);
        return -1;
    }
};

std::vector<std::string> split(const std::string &line)
{
    std::vector<std::string> r;
    std::string cur;
    for (char c : line) {
        if (c == ',') { r.push_back(cur); cur.clear(); }
        else cur += c;
    }
    r.push_back(cur);
    return r;
}

csv read_csv(const std::string &path)
{
    csv c;
    std::ifstream f(path);
    std::string line;
    if (std::getline(f, line))
        c.header = split(line);
    while (std::getline(f, line))
        c.rows.push_back(split(line));
    return c;
}

double num(const std::string &s)
{
    return s == "nan" ? NAN : std::strtod(s.c_str(), nullptr);
}

/* ---- modes ----------------------------------------------------------------------- */

std::string prefix_for(const std::string &name)
{
    return workdir + "/" + name;
}

int coverage(const std::string &name, const std::vector<std::string> &args)
{
    std::string prefix = prefix_for(name);
    std::vector<std::string> a = args;
    a.push_back("--out");
    a.push_back(prefix);
    result r = run("", a);
    if (r.status == 3) {
        std::fprintf(stderr, "SKIP: %s: shared mesh not found\n", name.c_str());
        return 77;
    }
    CHECK(r.status == 0, "%s: exit %d: %s", name.c_str(), r.status, r.err.c_str());
    if (r.status != 0)
        return 1;
    csv c = read_csv(prefix + ".csv");
    int cm = c.col("mesa_visible"), cf = c.col("fp_visible"), ct = c.col("triangle");
    CHECK(cm >= 0 && cf >= 0 && ct >= 0, "columns");
    if (cm < 0 || cf < 0 || ct < 0)
        return 1;
    std::vector<mismatch> mm = json_mismatches(r.out);
    double differ = -1, fg = 0, agree = 0;
    json_number(r.out, "pixels_differ", &differ);
    json_number(r.out, "pixels_same_triangle", &agree);
    fg = agree + differ;
    CHECK(fg > 1000, "%s: the scene covers %g pixels", name.c_str(), fg);
    CHECK(differ >= 0 && differ == static_cast<double>(mm.size()),
          "%s: %g pixels differ, %zu listed", name.c_str(), differ, mm.size());
    CHECK(mm.size() <= 4, "%s: %zu snapping ties, at most 4 expected", name.c_str(), mm.size());
    std::map<long, int> ties;   /* triangle -> pixels it is in a tie for */
    for (const mismatch &m : mm) {
        std::printf("%s: snapping tie at pixel (%d, %d): fastphong triangle %ld, Mesa "
                    "triangle %ld, %.5f px from their shared edge\n", name.c_str(), m.x, m.y,
                    m.fp, m.mesa, m.dist);
        CHECK(m.fp >= 0 && m.mesa >= 0 && m.shared,
              "%s: pixel (%d, %d) differs between triangles %ld and %ld that share no edge",
              name.c_str(), m.x, m.y, m.fp, m.mesa);
        CHECK(m.dist <= 1.0 / 256.0, "%s: pixel (%d, %d) lies %g px from the edge, not a tie",
              name.c_str(), m.x, m.y, m.dist);
        ties[m.fp]++;
        ties[m.mesa]++;
    }
    size_t ndiff = 0;
    for (const auto &row : c.rows) {
        long t = std::strtol(row[ct].c_str(), nullptr, 10);
        long d = std::labs(std::strtol(row[cf].c_str(), nullptr, 10) -
                           std::strtol(row[cm].c_str(), nullptr, 10));
        if (d == 0)
            continue;
        ndiff++;
        auto it = ties.find(t);
        CHECK(it != ties.end() && d <= it->second,
              "%s: triangle %ld: fp_visible %s, mesa_visible %s, not explained by a tie",
              name.c_str(), t, row[cf].c_str(), row[cm].c_str());
    }
    std::printf("%s: %zu of %zu triangles equal to Mesa, %zu differ by snapping ties; "
                "%g of %g pixels on the same triangle\n", name.c_str(), c.rows.size() - ndiff,
                c.rows.size(), ndiff, agree, fg);
    return 0;
}

bool png_check(const std::string &path, int w, int h, bool surface_varies)
{
    fpimg::image b;
    if (!b.read(path, fpimg::pixels::as_stored)) {
        CHECK(false, "%s: cannot read: %s", path.c_str(), b.error().c_str());
        return false;
    }
    const int width = b.width(), height = b.height();
    if (w > 0)
        CHECK(width == w && height == h, "%s: %dx%d, expected %dx%d", path.c_str(),
              width, height, w, h);
    std::vector<float> lo, hi;
    CHECK(b.channel_range(&lo, &hi), "%s: no pixel statistics: %s", path.c_str(),
          b.error().c_str());
    bool uniform = true;
    for (int c = 0; c < b.channels() && c < 3 && c < static_cast<int>(lo.size()); c++)
        uniform = uniform && lo[c] == hi[c];
    CHECK(!uniform, "%s is uniform", path.c_str());
    if (surface_varies) {
        /* the middle of the picture (no title, no colour bar): more than
         * two colours besides the white background */
        std::set<unsigned> colours;
        std::vector<float> px;
        b.get(width / 8, width - width / 8, height / 6, height - height / 6, &px);
        for (size_t i = 0; i + 2 < px.size(); i += 3) {
            unsigned k = static_cast<unsigned>(px[i] * 255.0f + 0.5f) << 16 |
                         static_cast<unsigned>(px[i + 1] * 255.0f + 0.5f) << 8 |
                         static_cast<unsigned>(px[i + 2] * 255.0f + 0.5f);
            if (k != 0xffffffu) colours.insert(k);
        }
        CHECK(colours.size() > 2, "%s: the surface has %zu colours", path.c_str(), colours.size());
    }
    return true;
}

int consistency(const std::vector<std::string> &args)
{
    std::string prefix = prefix_for("consistency");
    std::vector<std::string> a = args;
    a.push_back("--overlap");
    a.push_back("--out");
    a.push_back(prefix);
    result r = run("", a);
    CHECK(r.status == 0, "exit %d: %s", r.status, r.err.c_str());
    if (r.status != 0)
        return 1;
    double ntri = 0, w = 0, h = 0;
    CHECK(json_number(r.out, "triangles", &ntri) && ntri > 100, "triangles %g", ntri);
    json_number(r.out, "width", &w);
    json_number(r.out, "height", &h);

    vtkNew<vtkXMLPolyDataReader> rd;
    rd->SetFileName((prefix + ".vtp").c_str());
    rd->Update();
    vtkPolyData *pd = rd->GetOutput();
    CHECK(pd && pd->GetNumberOfCells() == static_cast<vtkIdType>(ntri),
          "vtp: %lld cells for %g triangles",
          pd ? static_cast<long long>(pd->GetNumberOfCells()) : -1LL, ntri);
    if (!pd || pd->GetNumberOfCells() != static_cast<vtkIdType>(ntri))
        return 1;
    vtkCellData *cd = pd->GetCellData();
    csv c = read_csv(prefix + ".csv");
    CHECK(c.rows.size() == static_cast<size_t>(ntri), "csv: %zu rows", c.rows.size());
    CHECK(c.header.size() >= 39, "csv: %zu columns", c.header.size());
    const char *required[] = {
        "covered", "visited", "visited_outside", "rows", "vertical_moves", "horizontal_moves",
        "ref_outside", "depth_rejected", "written", "cycles", "cycles_unpipelined",
        "quadratics", "exact", "x0", "y0", "x1", "y1", "visited_cwh", "visited_pineda",
        "visited_bbox", "cycles_per_pixel", "area_px", "mesa_visible", "fp_visible",
        "visible_diff", "error_max", "error_mean", "exact_reason", "cycles_overlapped",
        "cycles_overlapped_cwh", "cycles_overlapped_pineda", "cycles_overlapped_bbox",
    };
    for (const char *col : required)
        CHECK(c.col(col) >= 0, "csv has no column %s", col);
    size_t compared = 0;
    for (size_t k = 0; k + 1 < c.header.size(); k++) {   /* the last is exact_reason */
        const std::string &name = c.header[k];
        vtkDataArray *arr = cd->GetArray(name.c_str());
        CHECK(arr != nullptr, "vtp has no array %s", name.c_str());
        if (!arr)
            continue;
        CHECK(arr->GetNumberOfTuples() == static_cast<vtkIdType>(ntri), "%s: %lld tuples",
              name.c_str(), static_cast<long long>(arr->GetNumberOfTuples()));
        double sum = 0;
        int bad = 0;
        for (vtkIdType t = 0; t < arr->GetNumberOfTuples() && t < static_cast<vtkIdType>(c.rows.size()); t++) {
            double v = arr->GetTuple1(t), cv = num(c.rows[t][k]);
            bool same = (std::isnan(v) && std::isnan(cv)) ||
                        std::fabs(v - cv) <= 1e-6 * std::max(1.0, std::fabs(v));
            if (!same && bad++ < 3)
                CHECK(false, "%s row %lld: vtp %.17g, csv %s", name.c_str(),
                      static_cast<long long>(t), v, c.rows[t][k].c_str());
            if (!std::isnan(v)) sum += v;
        }
        compared++;
        double total;
        if (arr->GetDataType() != VTK_DOUBLE && json_number(r.out, name, &total)) {
            CHECK(sum == total, "%s: the vtp sums to %.17g, the JSON says %.17g", name.c_str(),
                  sum, total);
        }
    }
    CHECK(compared >= 38, "compared %zu arrays", compared);
    /* the JSON totals the test relies on are there */
    const char *totals[] = { "covered", "visited", "cycles", "cycles_overlapped", "visited_cwh",
                             "visited_pineda", "visited_bbox", "mesa_visible", "fp_visible" };
    for (const char *t : totals) {
        double v;
        CHECK(json_number(r.out, t, &v) && v > 0, "JSON total %s", t);
    }
    /* per row: visits cover the pixels, overlap stays under the bound */
    int cov = c.col("covered"), vis = c.col("visited"), cyc = c.col("cycles");
    int ovl = c.col("cycles_overlapped");
    const char *tr[] = { "cwh", "pineda", "bbox" };
    int vk[3], ck[3], ok_[3];
    for (int i = 0; i < 3; i++) {
        vk[i] = c.col(std::string("visited_") + tr[i]);
        ck[i] = c.col(std::string("cycles_") + tr[i]);
        ok_[i] = c.col(std::string("cycles_overlapped_") + tr[i]);
    }
    size_t saved = 0, rows_bad = 0;
    double cyc_sum = 0, ovl_sum = 0;
    for (const auto &row : c.rows) {
        const double covered = num(row[cov]);
        bool good = num(row[vis]) >= covered && num(row[ovl]) <= num(row[cyc]);
        for (int i = 0; i < 3; i++)
            good = good && num(row[vk[i]]) >= covered && num(row[ok_[i]]) <= num(row[ck[i]]) &&
                   (covered == 0 || num(row[ck[i]]) >= 3 * covered);
        if (!good && rows_bad++ < 3)
            CHECK(false, "row of triangle %s: visited >= covered or overlapped <= cycles fails",
                  row[0].c_str());
        saved += num(row[ovl]) < num(row[cyc]);
        cyc_sum += num(row[cyc]);
        ovl_sum += num(row[ovl]);
    }
    CHECK(saved > 0 && ovl_sum < cyc_sum, "overlap saves nothing: %g vs %g", ovl_sum, cyc_sum);
    double cov_sum = 0;
    for (const auto &row : c.rows)
        cov_sum += num(row[cov]);
    std::printf("consistency: %g triangles, %zu arrays compared, %.4f cycles per pixel, "
                "%.4f overlapped\n", ntri, compared, cyc_sum / std::max(1.0, cov_sum),
                ovl_sum / std::max(1.0, cov_sum));

    /* the pictures */
    for (int i = 2; i < 7; i++) {
        std::string p = prefix + suffixes[i];
        CHECK(exists(p), "%s missing", p.c_str());
        if (exists(p))
            png_check(p, i == 6 ? 0 : static_cast<int>(w), static_cast<int>(h),
                      i >= 2 && i <= 4);
    }
    return 0;
}

int single(const std::string &obj)
{
    std::string prefix = prefix_for("single");
    result r = run("", { "--mesh", obj, "--size", "64x64", "--overlap", "--out", prefix });
    CHECK(r.status == 0, "exit %d: %s", r.status, r.err.c_str());
    if (r.status != 0)
        return 1;
    csv c = read_csv(prefix + ".csv");
    CHECK(c.rows.size() == 1, "%zu rows", c.rows.size());
    if (c.rows.size() != 1)
        return 1;
    const auto &row = c.rows[0];
    CHECK(num(row[c.col("covered")]) > 500, "covered %s", row[c.col("covered")].c_str());
    const char *tr[] = { "cwh", "pineda", "bbox" };
    for (const char *t : tr) {
        double cy = num(row[c.col(std::string("cycles_") + t)]);
        double ov = num(row[c.col(std::string("cycles_overlapped_") + t)]);
        CHECK(cy > 0 && ov == cy, "%s: overlapped %g, bound %g", t, ov, cy);
    }
    CHECK(num(row[c.col("fp_visible")]) == num(row[c.col("mesa_visible")]), "coverage");
    return 0;
}

/* The run fails with a message on stderr that contains needle. */
void expect_failure(const std::string &what, const std::string &env,
                    const std::vector<std::string> &args, const std::string &prefix,
                    const std::string &needle)
{
    result r = run(env, args);
    CHECK(r.status != 0 && r.status < 128, "%s: exit status %d", what.c_str(), r.status);
    CHECK(r.err.find(needle) != std::string::npos,
          "%s: stderr does not say '%s': '%s'", what.c_str(), needle.c_str(), r.err.c_str());
    CHECK(r.out.empty(), "%s: stdout '%s'", what.c_str(), r.out.c_str());
    for (const char *s : suffixes) {
        CHECK(!exists(prefix + s), "%s: %s%s was written", what.c_str(), prefix.c_str(), s);
        std::string part = std::string(s);   /* the tool's temporary names */
        part = part.size() > 4 && part.compare(part.size() - 4, 4, ".png") == 0
                   ? part.substr(0, part.size() - 4) + ".part.png" : part + ".part";
        CHECK(!exists(prefix + part), "%s: partial output %s%s", what.c_str(), prefix.c_str(),
              part.c_str());
    }
    std::string first = r.err.substr(0, r.err.find('\n'));
    std::printf("%s: exit %d, \"%s\"\n", what.c_str(), r.status, first.c_str());
}

int bad_input(const std::string &srcdir)
{
    std::string p = prefix_for("bad");
    std::string junk = workdir + "/junk.obj";
    {
        std::ofstream f(junk, std::ios::binary);
        f << "\x7f" "ELF\x01\x02 this is not a mesh\n\x00\xff\xfe garbage\n";
    }
    expect_failure("mesh with no triangles", "",
                   { "--mesh", srcdir + "/no-triangles.obj", "--size", "32x32", "--out", p }, p,
                   "no-triangles.obj");
    expect_failure("unreadable mesh", "", { "--mesh", junk, "--size", "32x32", "--out", p }, p,
                   "junk.obj");
    expect_failure("missing mesh", "",
                   { "--mesh", workdir + "/does-not-exist.obj", "--size", "32x32", "--out", p }, p,
                   "does-not-exist.obj");
    expect_failure("size over the maximum", "", { "--size", "16385x16", "--out", p }, p,
                   "--size");
    expect_failure("no OSMesa", "GALLIUM_DRIVER=no-such-driver",
                   { "--size", "32x32", "--out", p }, p, "Mesa is not available");
    std::string nodir = workdir + "/no-such-dir/x";
    expect_failure("output directory missing", "", { "--size", "32x32", "--out", nodir }, nodir,
                   "cannot write");
    result h = run("", { "--help" });
    CHECK(h.status == 0 && h.out.find("--overlap") != std::string::npos, "--help");
    return 0;
}

} // namespace

int main(int argc, char **argv)
{
    if (argc < 4) {
        std::fprintf(stderr, "usage: test_stats TOOL WORKDIR MODE ARGS...\n");
        return 2;
    }
    tool = argv[1];
    workdir = argv[2];
    std::string mode = argv[3];
    std::string cmd = "rm -rf " + quote(workdir) + " && mkdir -p " + quote(workdir);
    if (std::system(cmd.c_str()) != 0) {
        std::fprintf(stderr, "cannot make %s\n", workdir.c_str());
        return 1;
    }
    std::vector<std::string> rest(argv + 4, argv + argc);
    int rc;
    if (mode == "coverage" && !rest.empty()) {
        std::string name = rest[0];
        rest.erase(rest.begin());
        for (std::string &a : rest)   /* shared meshes: FASTPHONG_SHARED_DATA */
            if (a.rfind("@shared/", 0) == 0) {
                const char *d = std::getenv("FASTPHONG_SHARED_DATA");
                a = std::string(d ? d : "../shared/data") + a.substr(7);
            }
        rc = coverage(name, rest);
    } else if (mode == "consistency") {
        rc = consistency(rest);
    } else if (mode == "single" && rest.size() == 1) {
        rc = single(rest[0]);
    } else if (mode == "bad-input" && rest.size() == 1) {
        rc = bad_input(rest[0]);
    } else {
        std::fprintf(stderr, "test_stats: unknown mode %s\n", mode.c_str());
        return 2;
    }
    if (rc == 77)
        return 77;
    if (failures) {
        std::fprintf(stderr, "test_stats %s: %d check(s) failed\n", mode.c_str(), failures);
        return 1;
    }
    std::printf("test_stats %s: all checks passed\n", mode.c_str());
    return rc;
}
