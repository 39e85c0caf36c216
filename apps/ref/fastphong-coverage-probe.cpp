/*
 * fastphong-coverage-probe - determines real Mesa's triangle coverage rule
 * empirically and compares libfastphong's with it.
 *
 * Both renderers draw the same single triangles, unlit white on black,
 * no depth test, no culling, in a 64 x 64 viewport with
 * ortho(0, 64, 0, 64, -1, 1): window coordinates equal the vertex
 * coordinates exactly (64 is a power of two, so every dyadic coordinate
 * survives the float transform unrounded).  Coverage is R > 127.
 *
 * Case families:
 *   ties     right triangles with legs and hypotenuse through pixel centres,
 *            in the eight orientations/windings: every centre on an edge
 *            is a tie, reported per edge as owned / not owned.
 *   grid     random triangles with vertices on the 1/256 sub-pixel grid.
 *   half     random triangles with vertices on the half-pixel grid
 *            (pixel centres and pixel corners: many ties).
 *   snap     random vertices 1/512 off the sub-pixel grid (exactly half a
 *            sub-pixel step): shows the snapping's rounding of ties.
 *   float    random float vertices: snapping in general.
 *   persp    the same with random w in [0.3, 3] (vertex (x w, y w, 0, w)):
 *            the perspective divide and viewport transform round.
 *   round    edges exactly half a sub-pixel step off a column/row of pixel
 *            centres (x0 = 8.5 + k/512, k odd): which way each renderer
 *            snaps such a vertex, read from whether the centres are owned.
 * For each family: triangles drawn, triangles whose coverage differs,
 * pixels only fastphong covers, pixels only Mesa covers; and the same for
 * `proposed`, an exact software model of the rule proposed for
 * lib/setup.c (fastphong's snapping and edge functions, with the tie
 * owned by left edges and by horizontal edges with the interior ABOVE,
 * i.e. bias 0 when A > 0 || (A == 0 && B > 0)), evaluated with several
 * models of the vertex transform (proposed_differ_by_model, see below).
 * --verbose lists the differing triangles.  Prints a JSON line per family
 * on stdout.  --check: exit 1 when fastphong's coverage differs from
 * Mesa's anywhere (the regression test coverage-rule), else 0; 77 without
 * the backend.
 */
#include "glbackend.h"
#include "fastphong.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace {

using fpref::G;

const int N = 64;

/* Vertex i is drawn as (x w, y w, 0, w): window position (x, y) up to
 * rounding; w = 1 unless the family varies it. */
struct tri {
    double x[3], y[3];
    double w[3] = { 1.0, 1.0, 1.0 };
};

/* The proposed rule: vertices snapped as fastphong snaps them
 * (lrint(x * 256), round half to even), integer edge functions at centres
 * 256 p + 128, ties owned by edges with A > 0, or A == 0 and B > 0. */
/* Vertex transform models, from the vertex (X, Y, 0, W) = (x w, y w, 0, w)
 * through ortho(0, N, 0, N, -1, 1) to snapped window coordinates:
 *   clip = ortho * v in float (one rounding: 2/N X is exact), then
 *   double  fastphong's: 1/w and the viewport in double
 *   rcp     1.0f / w, x * (1/w), x * scale + translate: all float
 *   rcpfma  the same with the viewport fused (fmaf)
 *   divfma  x / w in float, the viewport fused
 * each either straight (y up, as GL and an FBO) or with y flipped
 * (scale_y = -N/2, translate_y = N/2: gallium's view of a window-system
 * buffer such as OSMesa's), flipped back after snapping.  Snap:
 * lrint(window * 256), round half to even. */
enum { VM_DOUBLE, VM_RCP, VM_RCPFMA, VM_DIVFMA, VM_KINDS };
const char *const vm_names[2 * VM_KINDS] = {
    "double", "rcp", "rcpfma", "divfma",
    "double-flip", "rcp-flip", "rcpfma-flip", "divfma-flip",
};
const int VM_MODELS = 2 * VM_KINDS;

int64_t snap_axis(float clip, float w, int kind, bool flip)
{
    const float h = 0.5f * N;
    const float sc = flip ? -h : h, tr = h;
    double win;
    switch (kind) {
    case VM_DOUBLE: {
        double n = (double)clip * (1.0 / (double)w);
        win = flip ? N - (n + 1.0) * 0.5 * N : (n + 1.0) * 0.5 * N;
        break;
    }
    case VM_RCP: {
        volatile float r = 1.0f / w;
        volatile float n = clip * r;
        volatile float p = n * sc;
        win = (float)(p + tr);
        break;
    }
    case VM_RCPFMA: {
        volatile float r = 1.0f / w;
        volatile float n = clip * r;
        win = std::fmaf(n, sc, tr);
        break;
    }
    default: {
        volatile float n = clip / w;
        win = std::fmaf(n, sc, tr);
        break;
    }
    }
    int64_t v = std::lrint(win * 256.0);
    return flip ? 256 * N - v : v;
}

void mask_proposed(const tri &t, std::vector<uint8_t> &m, int model = VM_DOUBLE)
{
    int64_t vx[3], vy[3];
    for (int i = 0; i < 3; i++) {
        float w = static_cast<float>(t.w[i]);
        volatile float X = static_cast<float>(t.x[i] * t.w[i]);
        volatile float Y = static_cast<float>(t.y[i] * t.w[i]);
        volatile float px = (2.0f / N) * X, py = (2.0f / N) * Y;
        volatile float cx = px + -w, cy = py + -w;
        int kind = model % VM_KINDS;
        vx[i] = snap_axis(cx, w, kind, false);
        vy[i] = snap_axis(cy, w, kind, model >= VM_KINDS);
    }
    int64_t area = (vx[1] - vx[0]) * (vy[2] - vy[0]) - (vx[2] - vx[0]) * (vy[1] - vy[0]);
    std::fill(m.begin(), m.end(), 0);
    if (area == 0)
        return;
    if (area < 0) {
        std::swap(vx[1], vx[2]);
        std::swap(vy[1], vy[2]);
    }
    for (int py = 0; py < N; py++)
        for (int px = 0; px < N; px++) {
            bool in = true;
            for (int i = 0; i < 3 && in; i++) {
                int j = (i + 1) % 3;
                int64_t A = vy[i] - vy[j], B = vx[j] - vx[i];
                int64_t e = A * (256 * px + 128 - vx[i]) + B * (256 * py + 128 - vy[i]);
                bool owner = A > 0 || (A == 0 && B > 0);
                in = owner ? e >= 0 : e > 0;
            }
            m[py * N + px] = in;
        }
}

struct renderers {
    fp_context *fp = nullptr;
    std::vector<uint8_t> px;

    void mask_fp(const tri &t, std::vector<uint8_t> &m)
    {
        fp_clear(fp, FP_COLOR_BUFFER_BIT);
        fp_begin(fp, FP_TRIANGLES);
        for (int i = 0; i < 3; i++)
            fp_vertex4f(fp, static_cast<float>(t.x[i] * t.w[i]),
                        static_cast<float>(t.y[i] * t.w[i]), 0.0f,
                        static_cast<float>(t.w[i]));
        fp_end(fp);
        const uint8_t *c = fp_color_buffer(fp, nullptr, nullptr, nullptr);
        for (int i = 0; i < N * N; i++)
            m[i] = c[4 * i] > 127;
    }
    void mask_gl(const tri &t, std::vector<uint8_t> &m)
    {
        G.glClear(GL_COLOR_BUFFER_BIT);
        G.glBegin(GL_TRIANGLES);
        for (int i = 0; i < 3; i++)
            G.glVertex4f(static_cast<float>(t.x[i] * t.w[i]),
                         static_cast<float>(t.y[i] * t.w[i]), 0.0f,
                         static_cast<float>(t.w[i]));
        G.glEnd();
        G.glReadPixels(0, 0, N, N, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        for (int i = 0; i < N * N; i++)
            m[i] = px[4 * i] > 127;
    }
};

struct family {
    const char *name;
    int tris = 0, differ = 0, p_differ = 0;
    long only_fp = 0, only_gl = 0, p_only = 0, p_only_gl = 0;
    int vm_differ[VM_MODELS] = { 0 };
    void proposed(const tri &t, const std::vector<uint8_t> &gl)
    {
        std::vector<uint8_t> p(N * N);
        for (int m = 1; m < VM_MODELS; m++) {
            mask_proposed(t, p, m);
            vm_differ[m] += p != gl;
        }
        mask_proposed(t, p);
        vm_differ[0] += p != gl;
        bool d = false;
        for (int i = 0; i < N * N; i++) {
            p_only += p[i] && !gl[i];
            p_only_gl += !p[i] && gl[i];
            d = d || p[i] != gl[i];
        }
        p_differ += d;
    }
};

void report(const family &f)
{
    std::printf("{\"family\":\"%s\", \"triangles\":%d, \"differ\":%d, "
                "\"only_fastphong\":%ld, \"only_mesa\":%ld, "
                "\"proposed_differ\":%d, \"only_proposed\":%ld, "
                "\"only_mesa_vs_proposed\":%ld, \"proposed_differ_by_model\":{",
                f.name, f.tris, f.differ, f.only_fp, f.only_gl, f.p_differ,
                f.p_only, f.p_only_gl);
    for (int m = 0; m < VM_MODELS; m++)
        std::printf("%s\"%s\":%d", m ? ", " : "", vm_names[m], f.vm_differ[m]);
    std::printf("}}\n");
}

void print_tri(const tri &t)
{
    std::fprintf(stderr, "  tri (%.9g,%.9g) (%.9g,%.9g) (%.9g,%.9g)", t.x[0], t.y[0],
                 t.x[1], t.y[1], t.x[2], t.y[2]);
}

bool run(renderers &r, family &f, const tri &t, bool verbose)
{
    std::vector<uint8_t> a(N * N), b(N * N);
    r.mask_fp(t, a);
    r.mask_gl(t, b);
    f.tris++;
    f.proposed(t, b);
    long ofp = 0, ogl = 0;
    for (int i = 0; i < N * N; i++) {
        ofp += a[i] && !b[i];
        ogl += !a[i] && b[i];
    }
    f.only_fp += ofp;
    f.only_gl += ogl;
    if (ofp || ogl) {
        f.differ++;
        if (verbose) {
            print_tri(t);
            std::fprintf(stderr, ": only fastphong");
            for (int i = 0; i < N * N; i++)
                if (a[i] && !b[i]) std::fprintf(stderr, " (%d,%d)", i % N, i / N);
            std::fprintf(stderr, "; only mesa");
            for (int i = 0; i < N * N; i++)
                if (!a[i] && b[i]) std::fprintf(stderr, " (%d,%d)", i % N, i / N);
            std::fprintf(stderr, "\n");
        }
    }
    return ofp || ogl;
}

/* Pixel centres (px + 0.5, py + 0.5) exactly on segment a-b, excluding
 * the end points. */
bool on_segment(double ax, double ay, double bx, double by, double cx, double cy)
{
    double cr = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (cr != 0.0)
        return false;
    double d = (cx - ax) * (bx - ax) + (cy - ay) * (by - ay);
    double l = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
    return d > 0.0 && d < l;
}

/* Describes edge a->b of a triangle whose third vertex is c, in GL window
 * coordinates (y up): horizontal/vertical/diagonal and the side the
 * interior is on. */
std::string edge_name(double ax, double ay, double bx, double by, double cx, double cy)
{
    /* interior side: sign of the cross product towards c */
    double cr = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    double nx = -(by - ay), ny = bx - ax;   /* left normal of a->b */
    if (cr < 0) { nx = -nx; ny = -ny; }     /* points to the interior */
    std::string s;
    if (ay == by)
        s = ny > 0 ? "horizontal, interior above (a bottom edge)"
                   : "horizontal, interior below (a top edge)";
    else if (ax == bx)
        s = nx > 0 ? "vertical, interior to the right (a left edge)"
                   : "vertical, interior to the left (a right edge)";
    else {
        s = "diagonal, interior ";
        s += ny > 0 ? "above" : "below";
        s += nx > 0 ? "-right" : "-left";
    }
    return s;
}

void tie_cases(renderers &r, family &f, bool verbose)
{
    /* The four right triangles of a square with corners on pixel centres,
     * each in both windings. */
    const double lo = 8.5, hi = 16.5;
    const double sq[4][2] = { { lo, lo }, { hi, lo }, { hi, hi }, { lo, hi } };
    const int corners[4][3] = { { 0, 1, 3 }, { 1, 2, 0 }, { 2, 3, 1 }, { 3, 0, 2 } };
    std::vector<uint8_t> a(N * N), b(N * N);
    for (int k = 0; k < 4; k++) {
        for (int wind = 0; wind < 2; wind++) {
            tri t;
            for (int i = 0; i < 3; i++) {
                int c = corners[k][wind ? 2 - i : i];
                t.x[i] = sq[c][0];
                t.y[i] = sq[c][1];
            }
            r.mask_fp(t, a);
            r.mask_gl(t, b);
            f.tris++;
            f.proposed(t, b);
            bool d = false;
            for (int i = 0; i < N * N; i++) {
                f.only_fp += a[i] && !b[i];
                f.only_gl += !a[i] && b[i];
                d = d || a[i] != b[i];
            }
            f.differ += d;
            if (!verbose)
                continue;
            print_tri(t);
            std::fprintf(stderr, " (%s)\n", wind ? "clockwise" : "counter-clockwise");
            for (int e = 0; e < 3; e++) {
                int e1 = (e + 1) % 3, e2 = (e + 2) % 3;
                int own_fp = 0, own_gl = 0, ties = 0;
                for (int py = 0; py < N; py++)
                    for (int px = 0; px < N; px++)
                        if (on_segment(t.x[e], t.y[e], t.x[e1], t.y[e1], px + 0.5, py + 0.5)) {
                            ties++;
                            own_fp += a[py * N + px];
                            own_gl += b[py * N + px];
                        }
                std::fprintf(stderr, "    edge %s: %d centres on it; fastphong "
                             "owns %d, mesa owns %d\n",
                             edge_name(t.x[e], t.y[e], t.x[e1], t.y[e1], t.x[e2], t.y[e2]).c_str(),
                             ties, own_fp, own_gl);
            }
            for (int v = 0; v < 3; v++) {
                int px = static_cast<int>(t.x[v]), py = static_cast<int>(t.y[v]);
                std::fprintf(stderr, "    vertex (%g,%g): fastphong %d, mesa %d\n",
                             t.x[v], t.y[v], a[py * N + px], b[py * N + px]);
            }
        }
    }
}

/* Vertical left edge at x0 = 8.5 + k/512 and horizontal bottom edge at
 * y0 = 8.5 + k/512: prints the 1/256-unit position each renderer must have
 * snapped to, given its (measured) ownership of left and bottom edges. */
void round_cases(renderers &r, family &f)
{
    std::vector<uint8_t> a(N * N), b(N * N);
    for (int k = -7; k <= 7; k += 2) {
        double off = 8.5 + k / 512.0;
        for (int axis = 0; axis < 2; axis++) {
            tri t;
            /* axis 0: A(x0, 8.25) B(x0 + 6, 12) C(x0, 16.25), edge C->A is
             * a left edge on x = x0.  axis 1: mirrored about y = x, made
             * counter-clockwise: bottom edge on y = y0. */
            double px[3] = { off, off + 6, off }, py[3] = { 8.25, 12, 16.25 };
            for (int i = 0; i < 3; i++) {
                t.x[i] = axis ? py[2 - i] : px[i];
                t.y[i] = axis ? px[2 - i] : py[i];
            }
            r.mask_fp(t, a);
            r.mask_gl(t, b);
            f.tris++;
            f.proposed(t, b);
            int cf = 0, cg = 0;
            for (int j = 8; j <= 15; j++) {
                int i = axis ? 8 * N + j : j * N + 8;
                cf += a[i];
                cg += b[i];
            }
            bool d = false;
            for (int i = 0; i < N * N; i++) {
                f.only_fp += a[i] && !b[i];
                f.only_gl += !a[i] && b[i];
                d = d || a[i] != b[i];
            }
            f.differ += d;
            std::fprintf(stderr, "  %s edge at %s = 8.5%+d/512 (x256 = %.1f): centres "
                         "on 8.5 owned: fastphong %d/8, mesa %d/8\n",
                         axis ? "bottom" : "left", axis ? "y" : "x", k, off * 256, cf, cg);
        }
    }
}

} // namespace

int main(int argc, char **argv)
{
    std::string be_name = "osmesa";
    bool verbose = false, check = false;
    int count = 3000;
    unsigned seed = 1;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        if (a == "--backend" && i + 1 < argc) {
            be_name = argv[++i];
        } else if (a == "--check") {
            check = true;
        } else if (a == "--verbose") {
            verbose = true;
        } else if (a == "--count" && i + 1 < argc) {
            count = std::atoi(argv[++i]);
        } else if (a == "--seed" && i + 1 < argc) {
            seed = static_cast<unsigned>(std::atoi(argv[++i]));
        } else {
            std::fprintf(stderr, "usage: fastphong-coverage-probe [--backend osmesa|egl] "
                                 "[--count N] [--seed S] [--check] [--verbose]\n");
            return a == "--help" ? 0 : 2;
        }
    }
    int status = 0;
    auto be = fpref::open_backend(be_name, N, N, &status);
    if (!be)
        return check ? 77 : status;

    renderers r;
    r.px.resize(N * N * 4);
    fp_enum err;
    r.fp = fp_context_create(nullptr, N, N, 0, &err);
    if (!r.fp) {
        std::fprintf(stderr, "fastphong-coverage-probe: fp_context_create failed\n");
        return 1;
    }
    fp_viewport(r.fp, 0, 0, N, N);
    fp_matrix_mode(r.fp, FP_PROJECTION);
    fp_load_identity(r.fp);
    fp_ortho(r.fp, 0, N, 0, N, -1, 1);
    fp_matrix_mode(r.fp, FP_MODELVIEW);
    fp_load_identity(r.fp);
    fp_clear_color(r.fp, 0, 0, 0, 1);
    fp_color4f(r.fp, 1, 1, 1, 1);
    fp_shade_model(r.fp, FP_FLAT);

    G.glViewport(0, 0, N, N);
    G.glMatrixMode(GL_PROJECTION);
    G.glLoadIdentity();
    G.glOrtho(0, N, 0, N, -1, 1);
    G.glMatrixMode(GL_MODELVIEW);
    G.glLoadIdentity();
    G.glDisable(GL_LIGHTING);
    G.glDisable(GL_DEPTH_TEST);
    G.glDisable(GL_CULL_FACE);
    G.glDisable(GL_DITHER);
    G.glShadeModel(GL_FLAT);
    G.glClearColor(0, 0, 0, 1);
    G.glColor4f(1, 1, 1, 1);
    G.glPixelStorei(GL_PACK_ALIGNMENT, 1);

    std::printf("{\"backend\":\"%s\", \"gl_renderer\":\"%s\", \"gl_version\":\"%s\"}\n",
                be_name.c_str(), reinterpret_cast<const char *>(G.glGetString(GL_RENDERER)),
                reinterpret_cast<const char *>(G.glGetString(GL_VERSION)));

    family ties{ "ties" };
    tie_cases(r, ties, verbose);
    report(ties);

    family rnd{ "round" };
    round_cases(r, rnd);
    report(rnd);

    std::mt19937 rng(seed);
    auto uni = [&](int lo, int hi) {
        return std::uniform_int_distribution<int>(lo, hi)(rng);
    };
    /* vertices in [4, 60) pixels, triangles of size up to 12 pixels */
    auto gen = [&](double step, double offset) {
        tri t;
        int span = static_cast<int>(12 / step);
        int base_x = uni(static_cast<int>(4 / step), static_cast<int>(48 / step));
        int base_y = uni(static_cast<int>(4 / step), static_cast<int>(48 / step));
        for (int i = 0; i < 3; i++) {
            t.x[i] = (base_x + uni(0, span)) * step + offset;
            t.y[i] = (base_y + uni(0, span)) * step + offset;
        }
        return t;
    };
    family grid{ "grid" }, half{ "half" }, snap{ "snap" }, flt{ "float" };
    for (int k = 0; k < count; k++)
        run(r, grid, gen(1.0 / 256, 0.0), verbose);
    report(grid);
    for (int k = 0; k < count; k++)
        run(r, half, gen(0.5, 0.0), verbose);
    report(half);
    for (int k = 0; k < count; k++)
        run(r, snap, gen(1.0 / 256, 1.0 / 512), verbose);
    report(snap);
    for (int k = 0; k < count; k++) {
        tri t;
        /* inside the viewport: no clipping (fastphong clips at the
         * viewport, llvmpipe rasterizes within a guard band) */
        std::uniform_real_distribution<float> d(8.0f, 56.0f);
        std::uniform_real_distribution<float> e(-6.0f, 6.0f);
        double cx = d(rng), cy = d(rng);
        for (int i = 0; i < 3; i++) {
            t.x[i] = static_cast<float>(cx + e(rng));
            t.y[i] = static_cast<float>(cy + e(rng));
        }
        run(r, flt, t, verbose);
    }
    report(flt);
    family persp{ "persp" };
    for (int k = 0; k < count; k++) {
        tri t;
        std::uniform_real_distribution<float> d(8.0f, 56.0f);
        std::uniform_real_distribution<float> e(-6.0f, 6.0f);
        std::uniform_real_distribution<float> ww(0.3f, 3.0f);
        double cx = d(rng), cy = d(rng);
        for (int i = 0; i < 3; i++) {
            t.x[i] = static_cast<float>(cx + e(rng));
            t.y[i] = static_cast<float>(cy + e(rng));
            t.w[i] = ww(rng);
        }
        run(r, persp, t, verbose);
    }
    report(persp);
    fp_context_destroy(r.fp);
    int differ = ties.differ + rnd.differ + grid.differ + half.differ +
                 snap.differ + flt.differ + persp.differ;
    if (check)
        std::printf("%s: fastphong's coverage differs from Mesa's on %d "
                    "triangles\n", differ ? "FAIL" : "PASS", differ);
    return check && differ ? 1 : 0;
}
