// accuracy_chart.cpp - image reading and the time-against-error chart of
// bench/accuracy, drawn with OpenImageIO's ImageBufAlgo (accuracy_chart.h,
// through apps/common/images.h).
#include "accuracy_chart.h"
#include "chart_common.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace fpchart;

extern "C" int fp_acc_read_image(const char *path, int size, unsigned char *rgba)
{
    fpimg::image in;
    if (!in.read(path, fpimg::pixels::u8)) {
        std::fprintf(stderr, "accuracy: %s: %s\n", path, in.error().c_str());
        return -1;
    }
    if (in.width() != size || in.height() != size || in.channels() < 3) {
        std::fprintf(stderr, "accuracy: %s: %dx%d with %d channels, expected %dx%d RGB(A)\n",
                     path, in.width(), in.height(), in.channels(), size, size);
        return -1;
    }
    int nc = in.channels();
    std::vector<unsigned char> px;
    if (!in.get(&px)) {
        std::fprintf(stderr, "accuracy: %s: %s\n", path, in.error().c_str());
        return -1;
    }
    for (int y = 0; y < size; y++) {
        const unsigned char *src = px.data() + (size_t)(size - 1 - y) * size * nc;
        unsigned char *dst = rgba + (size_t)y * size * 4;
        for (int x = 0; x < size; x++) {
            for (int c = 0; c < 3; c++) dst[4 * x + c] = src[nc * x + c];
            dst[4 * x + 3] = nc >= 4 ? src[nc * x + 3] : 255;
        }
    }
    return 0;
}

namespace {

// x axis: log2 of the error, 0 drawn at 2^-1
const double kXMin = 0.5, kXMax = 256.0;
double xpos(double e) { return std::log2(std::max(e, kXMin) / kXMin) / std::log2(kXMax / kXMin); }

}  // namespace

extern "C" int fp_acc_chart_write(const char *png, const char *legend_path, const char *title,
                                  const char *x_label, int nscenes,
                                  const char *const *scene_names, int nmodes,
                                  const char *const *mode_names,
                                  const char *const *short_names, int npoints,
                                  const fp_acc_point *pts, int *text_ok)
{
    const int cols = 3, pw = 400, ph = 250, left = 60, right = 16, ptitle = 26, below = 40;
    const int legend_rows = (nmodes + 3) / 4, top = 40 + 20 * legend_rows + 10;
    const int cell_w = left + pw + right, cell_h = ptitle + ph + below;
    const int rows = (nscenes + cols - 1) / cols;
    const int W = cols * cell_w, H = top + rows * cell_h + 10;
    if (nscenes < 1 || nmodes < 1) {
        std::fprintf(stderr, "chart: nothing to draw\n");
        return -1;
    }
    image img(W, H, 3, fpimg::pixels::u8);
    img.fill(kWhite);
    Text tx = find_font();
    if (text_ok) *text_ok = tx.ok;
    tx.draw(img, 16, 26, title ? title : "", 18, kBlack);
    for (int m = 0; m < nmodes; m++) {
        int x = 16 + (m % 4) * (W - 32) / 4, y = 40 + 20 * (m / 4);
        img.box(x, y, x + 10, y + 10, series_colour(m), true);
        tx.draw(img, x + 16, y + 10, std::string(short_names[m]) + " = " + mode_names[m], 12, kBlack);
    }
    std::vector<std::string> legend;
    for (int s = 0; s < nscenes; s++) {
        const int cx = (s % cols) * cell_w, cy = top + (s / cols) * cell_h;
        const int x0 = cx + left, x1 = x0 + pw, y0 = cy + ptitle, y1 = y0 + ph;
        std::vector<fp_acc_point> p;
        for (int i = 0; i < npoints; i++)
            if (pts[i].scene == s && std::isfinite(pts[i].ms) && pts[i].err >= 0) p.push_back(pts[i]);
        double maxv = 0;
        for (const fp_acc_point &q : p) maxv = std::max(maxv, q.ms);
        if (maxv <= 0) maxv = 1;
        double step = nice_step(maxv, 4), axis = std::ceil(maxv / step) * step;
        if (axis < maxv * 1.05) axis += step;
        tx.draw(img, x0, y0 - 8, scene_names[s], 15, kBlack);
        for (double v = 0; v <= axis + step * 0.01; v += step) {
            int y = y1 - (int)std::lround(v / axis * ph);
            img.line(x0, y, x1, y, kGrid);
            img.line(x0 - 4, y, x0, y, kBlack);
            tx.draw(img, x0 - 7, y + 4, num_label(v), 11, kBlack, align_x::right);
        }
        const double xt[] = { 0, 1, 2, 4, 8, 16, 32, 64, 128, 255 };
        for (double e : xt) {
            int x = x0 + (int)std::lround(xpos(e) * pw);
            img.line(x, y0, x, y1, kGrid);
            img.line(x, y1, x, y1 + 4, kBlack);
            tx.draw(img, x, y1 + 16, num_label(e), 11, kBlack, align_x::center);
        }
        // 1/255: where the error-bounded modes aim
        vline_dashed(img, x0 + (int)std::lround(xpos(1) * pw), y0, y1, kRef);
        img.line(x0, y0, x0, y1, kBlack);
        img.line(x0, y1, x1, y1, kBlack);
        tx.draw(img, x1, y1 + 32, x_label ? x_label : "", 11, kBlack, align_x::right);
        tx.draw(img, x0, y1 + 32, "y: ms/frame", 11, kBlack);
        auto px = [&](const fp_acc_point &q) { return x0 + (int)std::lround(xpos(q.err) * pw); };
        auto py = [&](const fp_acc_point &q) { return y1 - (int)std::lround(q.ms / axis * ph); };
        // Pareto front: no other point at most as large in both and smaller in one
        std::vector<fp_acc_point> front;
        for (const fp_acc_point &a : p) {
            bool dom = false;
            for (const fp_acc_point &b : p)
                if (b.err <= a.err && b.ms <= a.ms && (b.err < a.err || b.ms < a.ms)) dom = true;
            if (!dom) front.push_back(a);
        }
        std::sort(front.begin(), front.end(),
                  [](const fp_acc_point &a, const fp_acc_point &b) { return a.err < b.err; });
        for (size_t i = 1; i < front.size(); i++)
            img.line(px(front[i - 1]), py(front[i - 1]), px(front[i]), py(front[i]), kBlack);
        for (const fp_acc_point &q : p) {
            int x = px(q), y = py(q);
            img.box(x - 4, y - 4, x + 4, y + 4, series_colour(q.mode), true);
        }
        char buf[512];
        std::snprintf(buf, sizeof buf, "panel %d, %s: y 0..%g ms; Pareto front:", s + 1,
                      scene_names[s], axis);
        std::string line = buf;
        for (const fp_acc_point &q : front) {
            int x = px(q), y = py(q);
            img.box(x - 5, y - 5, x + 5, y + 5, kBlack, false);
            tx.draw(img, x + 7, y - 6, short_names[q.mode], 11, kBlack);
            std::snprintf(buf, sizeof buf, " %s (%g, %.2f ms)", mode_names[q.mode], q.err, q.ms);
            line += buf;
        }
        legend.push_back(line);
    }
    if (!img.write(png)) {
        std::fprintf(stderr, "chart: cannot write %s: %s\n", png, img.error().c_str());
        return -1;
    }
    if (!tx.ok && legend_path) {
        FILE *f = std::fopen(legend_path, "w");
        if (!f) {
            std::fprintf(stderr, "chart: cannot write %s\n", legend_path);
            return -1;
        }
        std::fprintf(f, "%s\n(no font for text: labels are listed here)\n\n", title ? title : "");
        for (int m = 0; m < nmodes; m++)
            std::fprintf(f, "  %s: %s (%s)\n", series_colour_name(m), mode_names[m], short_names[m]);
        std::fprintf(f, "\npanels left to right, top to bottom:\n");
        for (const std::string &l : legend) std::fprintf(f, "%s\n", l.c_str());
        std::fclose(f);
    }
    return 0;
}
