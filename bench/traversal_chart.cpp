// traversal_chart.cpp - grouped bar charts for bench/traversal, drawn with
// OpenImageIO's ImageBufAlgo (see traversal_chart.h; apps/common/images.h).
#include "traversal_chart.h"

#include "chart_common.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using fpchart::align_x;
using fpchart::image;
using fpchart::kBlack;
using fpchart::kGrid;
using fpchart::kRef;
using fpchart::Text;
using fpchart::find_font;
using fpchart::nice_step;
using fpchart::num_label;
using fpchart::hline_dashed;

extern "C" int fp_chart_write(const char *png, const char *legend_path, const char *title,
                              int ngroups, const char *const *group_labels, int nseries,
                              const char *const *series_names, int npanels,
                              const fp_chart_panel *panels, int *text_ok)
{
    const int left = 70, right = 20, top = 64, group_w = std::max(12 * nseries + 18, 56);
    const int plot_h = 300, panel_title = 28, labels_h = 46, gap = 16;
    const int W = std::max(left + ngroups * group_w + right, 720);
    const int panel_h = panel_title + plot_h + labels_h + gap;
    const int H = top + npanels * panel_h;
    const int bar_w = (group_w - 14) / std::max(nseries, 1);
    if (nseries > 4 || nseries < 1 || ngroups < 1) {
        std::fprintf(stderr, "chart: 1..4 series and at least one group\n");
        return -1;
    }
    image img(W, H, 3, fpimg::pixels::u8);
    const float white[3] = { 1.0f, 1.0f, 1.0f };
    img.fill(white);
    Text tx = find_font();
    if (text_ok) *text_ok = tx.ok;

    tx.draw(img, left, 26, title ? title : "", 18, kBlack);
    // legend of the series
    for (int s = 0, x = left; s < nseries; s++) {
        img.box(x, 38, x + 14, 52, fpchart::series_colour(s), true);
        tx.draw(img, x + 20, 51, series_names[s], 14, kBlack);
        x += 20 + 10 * (int)std::string(series_names[s]).size() + 30;
    }

    std::vector<std::string> legend;
    for (int p = 0; p < npanels; p++) {
        const fp_chart_panel &pn = panels[p];
        const int y0 = top + p * panel_h + panel_title;   // plot top
        const int yb = y0 + plot_h;                      // plot bottom (value 0)
        double maxv = pn.ref;
        for (int i = 0; i < ngroups * nseries; i++)
            if (std::isfinite(pn.values[i])) maxv = std::max(maxv, pn.values[i]);
        if (maxv <= 0) maxv = 1;
        double step = nice_step(maxv, 5), axis = std::ceil(maxv / step) * step;
        tx.draw(img, left, y0 - 9, pn.title ? pn.title : "", 15, kBlack);
        // grid and ticks
        for (double v = 0; v <= axis + step * 0.01; v += step) {
            int y = yb - (int)std::lround(v / axis * plot_h);
            img.line(left, y, W - right, y, kGrid);
            img.line(left - 5, y, left, y, kBlack);
            tx.draw(img, left - 8, y + 5, num_label(v), 12, kBlack, align_x::right);
        }
        img.line(left, y0, left, yb, kBlack);
        img.line(left, yb, W - right, yb, kBlack);
        // bars
        for (int g = 0; g < ngroups; g++) {
            int gx = left + g * group_w + 7;
            if (g > 0)
                img.line(left + g * group_w, yb, left + g * group_w, yb + 6, kBlack);
            for (int s = 0; s < nseries; s++) {
                double v = pn.values[g * nseries + s];
                if (!std::isfinite(v) || v <= 0) continue;
                int h = (int)std::lround(std::min(v, axis) / axis * plot_h);
                int x = gx + s * bar_w;
                if (h > 0)
                    img.box(x, yb - h, x + bar_w - 2, yb - 1, fpchart::series_colour(s), true);
            }
            // group label, up to two lines
            std::string lab = group_labels[g], l1 = lab, l2;
            size_t nl = lab.find('\n');
            if (nl != std::string::npos) { l1 = lab.substr(0, nl); l2 = lab.substr(nl + 1); }
            int cx = left + g * group_w + group_w / 2;
            tx.draw(img, cx, yb + 18, l1, 12, kBlack, align_x::center);
            tx.draw(img, cx, yb + 34, l2, 12, kBlack, align_x::center);
        }
        if (pn.ref > 0 && pn.ref <= axis) {
            int y = yb - (int)std::lround(pn.ref / axis * plot_h);
            hline_dashed(img, left, W - right, y, kRef);
            // its key on the panel's title line, after the title
            int kx = left + tx.width(pn.title ? pn.title : "", 15) + 30;
            hline_dashed(img, kx, kx + 24, y0 - 14, kRef);
            tx.draw(img, kx + 30, y0 - 9, pn.ref_label ? pn.ref_label : "", 12, kRef);
        }
        char buf[256];
        std::snprintf(buf, sizeof buf, "panel %d, %s: y from 0 (bottom) to %g, grid every %g",
                      p + 1, pn.title ? pn.title : "", axis, step);
        legend.push_back(buf);
        if (pn.ref > 0) {
            std::snprintf(buf, sizeof buf, "  red dashed line at %g: %s", pn.ref,
                          pn.ref_label ? pn.ref_label : "");
            legend.push_back(buf);
        }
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
        std::fprintf(f, "series, left to right within each group:\n");
        for (int s = 0; s < nseries; s++)
            std::fprintf(f, "  %s: %s\n", fpchart::series_colour_name(s), series_names[s]);
        std::fprintf(f, "\ngroups, left to right:\n");
        for (int g = 0; g < ngroups; g++) {
            std::string lab = group_labels[g];
            std::replace(lab.begin(), lab.end(), '\n', ' ');
            std::fprintf(f, "  %2d: %s\n", g + 1, lab.c_str());
        }
        std::fprintf(f, "\n");
        for (const std::string &l : legend) std::fprintf(f, "%s\n", l.c_str());
        std::fclose(f);
    }
    return 0;
}
