/*
 * fastphong-color-probe - measures, against real Mesa and against exact
 * arithmetic, the two colour steps that follow lighting: the float ->
 * unorm8 conversion and the interpolation of colours across a triangle.
 * Lighting is off in both renderers; 64 x 64 viewport, ortho(0,64,0,64).
 *
 *   unorm    a flat triangle of colour c for c near every rounding boundary
 *            (k + 1/2)/255, k = 0..254: the float nearest to it and the 4
 *            floats either side.  Reports how often fastphong's byte and
 *            Mesa's differ, and how often each differs from the exactly
 *            rounded value round-half-up(255 c) computed in double.
 *   affine   two triangles covering the viewport, smooth shading, vertex
 *            colours a + b x + c y (one plane for both triangles), w = 1:
 *            the exact colour at a pixel centre is the plane's value.
 *   persp    the same triangles with a random w per vertex (vertex
 *            (x w, y w, 0, w), same window position): the exact colour is
 *            the perspective-correct interpolation, computed in double.
 *   offgrid  one triangle with random float vertices (off the 1/256 grid),
 *            colours from a plane of window x, y, w = 1: the exact colour
 *            is the plane through the (unsnapped) vertices.
 * For affine, persp, offgrid: channel values where each renderer differs from
 * the exactly rounded value, by how much at most, and where the two
 * renderers differ from each other.  One JSON line per family.
 */
#include "glbackend.h"
#include "fastphong.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

using fpref::G;

const int N = 64;

struct vtx {
    double x, y, w;
    double c[3];
};

struct ctxs {
    fp_context *fp;
    std::vector<uint8_t> gl;
};

void draw(ctxs &r, const vtx *v, int n, bool flat)
{
    fp_shade_model(r.fp, flat ? FP_FLAT : FP_SMOOTH);
    G.glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    fp_clear(r.fp, FP_COLOR_BUFFER_BIT);
    G.glClear(GL_COLOR_BUFFER_BIT);
    fp_begin(r.fp, FP_TRIANGLES);
    G.glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; i++) {
        float x = static_cast<float>(v[i].x * v[i].w), y = static_cast<float>(v[i].y * v[i].w);
        float w = static_cast<float>(v[i].w);
        float c0 = static_cast<float>(v[i].c[0]), c1 = static_cast<float>(v[i].c[1]),
              c2 = static_cast<float>(v[i].c[2]);
        fp_color4f(r.fp, c0, c1, c2, 1.0f);
        fp_vertex4f(r.fp, x, y, 0.0f, w);
        G.glColor4f(c0, c1, c2, 1.0f);
        G.glVertex4f(x, y, 0.0f, w);
    }
    fp_end(r.fp);
    G.glEnd();
    G.glReadPixels(0, 0, N, N, GL_RGBA, GL_UNSIGNED_BYTE, r.gl.data());
}

int exact8(double c)
{
    if (c <= 0) return 0;
    if (c >= 1) return 255;
    return static_cast<int>(std::floor(c * 255.0 + 0.5));
}

struct interp_stats {
    const char *name;
    long channels = 0, fp_off = 0, gl_off = 0, fp_gl = 0;
    int fp_max = 0, gl_max = 0;
    void report() const
    {
        double p = channels ? 100.0 / channels : 0.0;
        std::printf("{\"family\":\"%s\", \"channels\":%ld, \"fastphong_off_exact_pct\":%.4f, "
                    "\"fastphong_max_off\":%d, \"mesa_off_exact_pct\":%.4f, "
                    "\"mesa_max_off\":%d, \"fastphong_vs_mesa_pct\":%.4f}\n",
                    name, channels, fp_off * p, fp_max, gl_off * p, gl_max, fp_gl * p);
    }
};

/* Two triangles covering the viewport corners (0,0) (64,0) (64,64) (0,64)
 * with colours from one plane; perspective when the w differ. */
void interp_case(ctxs &r, interp_stats &st, std::mt19937 &rng, bool persp)
{
    std::uniform_real_distribution<double> u(0.0, 1.0), ww(0.3, 3.0);
    vtx q[4] = { { 0, 0, 1, {} }, { N, 0, 1, {} }, { N, N, 1, {} }, { 0, N, 1, {} } };
    double a[3], b[3], c[3];
    for (int k = 0; k < 3; k++) {
        /* within [0.05, 0.95] everywhere: no clamping at the vertices */
        a[k] = 0.35 + 0.3 * u(rng);
        b[k] = (0.3 * u(rng) - 0.15) / N;
        c[k] = (0.3 * u(rng) - 0.15) / N;
    }
    for (int i = 0; i < 4; i++) {
        if (persp)
            q[i].w = ww(rng);
        for (int k = 0; k < 3; k++) {
            /* the float colour the renderers get, kept for the exact model */
            q[i].c[k] = static_cast<float>(a[k] + b[k] * q[i].x + c[k] * q[i].y);
        }
    }
    const vtx tris[6] = { q[0], q[1], q[2], q[0], q[2], q[3] };
    draw(r, tris, 6, false);
    const uint8_t *fpb = fp_color_buffer(r.fp, nullptr, nullptr, nullptr);
    for (int py = 0; py < N; py++) {
        for (int px = 0; px < N; px++) {
            double X = px + 0.5, Y = py + 0.5;
            /* which triangle: the diagonal q0-q2 is x = y */
            const vtx *t = X - Y >= 0 ? &tris[0] : &tris[3];
            double d = (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
            double l1 = ((X - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (Y - t[0].y)) / d;
            double l2 = ((t[1].x - t[0].x) * (Y - t[0].y) - (X - t[0].x) * (t[1].y - t[0].y)) / d;
            double l0 = 1.0 - l1 - l2;
            double ws[3] = { l0 / t[0].w, l1 / t[1].w, l2 / t[2].w };
            double den = ws[0] + ws[1] + ws[2];
            size_t i = static_cast<size_t>(py) * N + px;
            for (int k = 0; k < 3; k++) {
                double cv = (ws[0] * t[0].c[k] + ws[1] * t[1].c[k] + ws[2] * t[2].c[k]) / den;
                int e = exact8(cv);
                int f = fpb[4 * i + k], g = r.gl[4 * i + k];
                st.channels++;
                st.fp_off += f != e;
                st.gl_off += g != e;
                st.fp_gl += f != g;
                if (std::abs(f - e) > st.fp_max) st.fp_max = std::abs(f - e);
                if (std::abs(g - e) > st.gl_max) st.gl_max = std::abs(g - e);
            }
        }
    }
}

/* One triangle with random float vertices inside the viewport (so off
 * the 1/256 snapping grid) and colours from a plane of window x, y: the
 * exact colour at a covered pixel centre is the plane's value there. */
void offgrid_case(ctxs &r, interp_stats &st, std::mt19937 &rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0), pos(1.0, N - 1.0);
    double a[3], b[3], c[3];
    for (int k = 0; k < 3; k++) {
        a[k] = 0.35 + 0.3 * u(rng);
        b[k] = (0.3 * u(rng) - 0.15) / N;
        c[k] = (0.3 * u(rng) - 0.15) / N;
    }
    vtx t[3];
    for (int i = 0; i < 3; i++) {
        t[i].x = static_cast<float>(pos(rng));
        t[i].y = static_cast<float>(pos(rng));
        t[i].w = 1.0;
        for (int k = 0; k < 3; k++)
            t[i].c[k] = static_cast<float>(a[k] + b[k] * t[i].x + c[k] * t[i].y);
    }
    draw(r, t, 3, false);
    const uint8_t *fpb = fp_color_buffer(r.fp, nullptr, nullptr, nullptr);
    /* the plane through the float vertex colours, in double */
    double d = (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
    if (std::fabs(d) < 50.0)
        return;   /* skip slivers */
    for (int py = 0; py < N; py++) {
        for (int px = 0; px < N; px++) {
            size_t i = static_cast<size_t>(py) * N + px;
            if (fpb[4 * i + 3] == 0 || r.gl[4 * i + 3] == 0)
                continue;   /* not covered by both (clear alpha is 0) */
            double X = px + 0.5, Y = py + 0.5;
            double l1 = ((X - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (Y - t[0].y)) / d;
            double l2 = ((t[1].x - t[0].x) * (Y - t[0].y) - (X - t[0].x) * (t[1].y - t[0].y)) / d;
            double l0 = 1.0 - l1 - l2;
            for (int k = 0; k < 3; k++) {
                double cv = l0 * t[0].c[k] + l1 * t[1].c[k] + l2 * t[2].c[k];
                int e = exact8(cv);
                int f = fpb[4 * i + k], g = r.gl[4 * i + k];
                st.channels++;
                st.fp_off += f != e;
                st.gl_off += g != e;
                st.fp_gl += f != g;
                if (std::abs(f - e) > st.fp_max) st.fp_max = std::abs(f - e);
                if (std::abs(g - e) > st.gl_max) st.gl_max = std::abs(g - e);
            }
        }
    }
}

} // namespace

int main(int argc, char **argv)
{
    std::string be_name = "osmesa";
    int count = 100;
    bool verbose = false;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        if (a == "--backend" && i + 1 < argc) {
            be_name = argv[++i];
        } else if (a == "--count" && i + 1 < argc) {
            count = std::atoi(argv[++i]);
        } else if (a == "--verbose") {
            verbose = true;
        } else {
            std::fprintf(stderr, "usage: fastphong-color-probe [--backend osmesa|egl] "
                                 "[--count N] [--verbose]\n");
            return a == "--help" ? 0 : 2;
        }
    }
    int status = 0;
    auto be = fpref::open_backend(be_name, N, N, &status);
    if (!be)
        return status;

    ctxs r;
    r.gl.resize(N * N * 4);
    fp_enum err;
    r.fp = fp_context_create(nullptr, N, N, 0, &err);
    fp_viewport(r.fp, 0, 0, N, N);
    fp_matrix_mode(r.fp, FP_PROJECTION);
    fp_ortho(r.fp, 0, N, 0, N, -1, 1);
    fp_matrix_mode(r.fp, FP_MODELVIEW);
    fp_clear_color(r.fp, 0, 0, 0, 1);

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
    G.glClearColor(0, 0, 0, 1);
    G.glPixelStorei(GL_PACK_ALIGNMENT, 1);

    std::printf("{\"backend\":\"%s\", \"gl_renderer\":\"%s\"}\n", be_name.c_str(),
                reinterpret_cast<const char *>(G.glGetString(GL_RENDERER)));

    /* unorm: flat colour near each boundary */
    long values = 0, fp_gl = 0, fp_exact = 0, gl_exact = 0;
    for (int k = 0; k < 255; k++) {
        float c0 = static_cast<float>((k + 0.5) / 255.0);
        for (int d = -4; d <= 4; d++) {
            float c = c0;
            for (int s = 0; s < std::abs(d); s++)
                c = std::nextafter(c, d > 0 ? 2.0f : -1.0f);
            vtx t[3] = { { 0, 0, 1, { c, c, c } }, { 2.0 * N, 0, 1, { c, c, c } },
                         { 0, 2.0 * N, 1, { c, c, c } } };
            draw(r, t, 3, true);
            int f = fp_color_buffer(r.fp, nullptr, nullptr, nullptr)[4 * (5 * N + 5)];
            int g = r.gl[4 * (5 * N + 5)];
            int e = exact8(c);
            values++;
            fp_gl += f != g;
            fp_exact += f != e;
            gl_exact += g != e;
            if (verbose)
                std::fprintf(stderr, "unorm k %d ulps %+d c %.9g 255c %.9g fastphong %d mesa %d exact %d\n",
                             k, d, c, static_cast<double>(c) * 255.0, f, g, e);
        }
    }
    std::printf("{\"family\":\"unorm\", \"values\":%ld, \"fastphong_vs_mesa\":%ld, "
                "\"fastphong_vs_exact\":%ld, \"mesa_vs_exact\":%ld}\n",
                values, fp_gl, fp_exact, gl_exact);

    std::mt19937 rng(7);
    interp_stats aff{ "affine" }, per{ "persp" };
    for (int k = 0; k < count; k++)
        interp_case(r, aff, rng, false);
    aff.report();
    for (int k = 0; k < count; k++)
        interp_case(r, per, rng, true);
    per.report();
    /* clear alpha 0 so coverage is readable from alpha */
    fp_clear_color(r.fp, 0, 0, 0, 0);
    G.glClearColor(0, 0, 0, 0);
    interp_stats off{ "offgrid" };
    for (int k = 0; k < 4 * count; k++)
        offgrid_case(r, off, rng);
    off.report();
    fp_context_destroy(r.fp);
    return 0;
}
