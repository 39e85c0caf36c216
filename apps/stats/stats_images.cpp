/*
 * stats_images.cpp - heatmaps and the cycles-per-pixel chart of
 * fastphong-stats (stats_images.h).  Colours come from a vtkLookupTable;
 * OpenImageIO draws the text, lines and boxes and writes the PNGs
 * (images.h).
 */
#include "stats_images.h"

#include "images.h"

#include <vtkLookupTable.h>
#include <vtkNew.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fpstats {

using fpimg::align_x;
using fpimg::image;

namespace {

const float black[3] = { 0.0f, 0.0f, 0.0f };
const float grey[3] = { 0.55f, 0.55f, 0.55f };
const float light[3] = { 0.82f, 0.82f, 0.82f };
const float red[3] = { 0.85f, 0.1f, 0.1f };
const float background[3] = { 1.0f, 1.0f, 1.0f };

/* A font OpenImageIO can load (fonts-dejavu-core), or "" for none. */
const std::string &font()
{
    static std::string f;
    static bool probed = false;
    if (!probed) {
        probed = true;
        if (!fpimg::find_font(false, &f))
            std::fprintf(stderr, "fastphong-stats: no font found (fonts-dejavu-core); "
                                 "pictures without text\n");
    }
    return f;
}

void text(image &b, int x, int y, const std::string &s, int size, const float *col,
          align_x ax = align_x::left)
{
    if (!font().empty() && !s.empty())
        b.text(x, y, s, size, font(), col, ax);
}

void box(image &b, int x0, int y0, int x1, int y1, const float *col)
{
    b.box(x0, y0, x1, y1, col, true);
}

void line(image &b, int x0, int y0, int x1, int y1, const float *col, int thick)
{
    for (int d = 0; d < thick; d++)
        b.line(x0, y0 + d, x1, y1 + d, col);
}

std::string number(double v)
{
    char buf[32];
    if (std::fabs(v) >= 100 || v == std::floor(v))
        std::snprintf(buf, sizeof buf, "%.0f", v);
    else if (std::fabs(v) >= 10)
        std::snprintf(buf, sizeof buf, "%.1f", v);
    else
        std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

bool save(image &b, const std::string &path)
{
    if (!b.write(path, fpimg::pixels::u8, "png")) {
        std::fprintf(stderr, "fastphong-stats: cannot write %s: %s\n", path.c_str(),
                     b.error().c_str());
        return false;
    }
    return true;
}

} // namespace

bool write_heatmap(const heatmap &m, const std::string &path)
{
    const int w = m.width, h = m.height;
    vtkNew<vtkLookupTable> lut;
    if (m.categories > 0) {
        lut->SetNumberOfTableValues(m.categories);
        lut->SetTableRange(0.0, m.categories - 1.0);
        lut->Build();
        /* categories: light grey (agree), then strong colours */
        static const double cat[][3] = { { 0.80, 0.82, 0.86 }, { 0.85, 0.10, 0.10 },
                                         { 0.10, 0.35, 0.85 } };
        for (int i = 0; i < m.categories; i++)
            lut->SetTableValue(i, cat[i % 3][0], cat[i % 3][1], cat[i % 3][2], 1.0);
    } else {
        lut->SetHueRange(0.667, 0.0);   /* blue (low) to red (high) */
        lut->SetSaturationRange(1.0, 1.0);
        lut->SetValueRange(1.0, 1.0);
        lut->SetNumberOfTableValues(256);
        lut->SetTableRange(m.lo, m.hi > m.lo ? m.hi : m.lo + 1.0);
        lut->Build();
    }
    std::vector<float> px(static_cast<size_t>(w) * h * 3);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t src = static_cast<size_t>(y) * w + x;
            float *d = &px[3 * (static_cast<size_t>(h - 1 - y) * w + x)];
            if (!m.mask[src]) {
                d[0] = background[0]; d[1] = background[1]; d[2] = background[2];
                continue;
            }
            double c[3];
            lut->GetColor(static_cast<double>(m.value[src]), c);
            d[0] = static_cast<float>(c[0]);
            d[1] = static_cast<float>(c[1]);
            d[2] = static_cast<float>(c[2]);
        }
    image img;
    img.set(w, h, 3, px.data());

    const int fs = std::max(9, std::min(w / 34, h / 26));
    const int pad = std::max(2, fs / 2);
    const int r = std::max(3, std::min(w, h) / 120);
    for (size_t i = 0; i + 1 < m.marks.size(); i += 2) {
        int x = m.marks[i], y = h - 1 - m.marks[i + 1];
        for (int d = 0; d < 2; d++)
            img.box(x - r - d, y - r - d, x + r + d, y + r + d, red, false);
    }
    text(img, pad, pad + fs, m.title, fs, black);
    /* colour bar along the bottom */
    const int bx0 = w / 10, bx1 = w - w / 10;
    const int by1 = h - pad - fs - pad / 2, by0 = by1 - std::max(4, fs * 2 / 3);
    if (bx1 - bx0 >= 4 && by0 > pad + fs) {
        if (m.categories > 0) {
            int n = m.categories;
            for (int i = 0; i < n; i++) {
                int x0 = bx0 + (bx1 - bx0) * i / n, x1 = bx0 + (bx1 - bx0) * (i + 1) / n - 2;
                double c[3];
                lut->GetColor(static_cast<double>(i), c);
                const float cf[3] = { static_cast<float>(c[0]), static_cast<float>(c[1]),
                                      static_cast<float>(c[2]) };
                box(img, x0, by0, x1, by1, cf);
                text(img, (x0 + x1) / 2, h - pad, i < static_cast<int>(m.labels.size())
                     ? m.labels[i] : number(i), fs, black, align_x::center);
            }
        } else {
            for (int x = bx0; x <= bx1; x++) {
                double v = m.lo + (m.hi - m.lo) * (x - bx0) / std::max(1, bx1 - bx0), c[3];
                lut->GetColor(v, c);
                const float cf[3] = { static_cast<float>(c[0]), static_cast<float>(c[1]),
                                      static_cast<float>(c[2]) };
                box(img, x, by0, x, by1, cf);
            }
            img.box(bx0, by0, bx1, by1, black, false);
            for (int i = 0; i <= 4; i++) {
                int x = bx0 + (bx1 - bx0) * i / 4;
                std::string s = number(m.lo + (m.hi - m.lo) * i / 4.0);
                if (i == 4)
                    s = ">=" + s;   /* values above the range are clamped */
                text(img, x, h - pad, s, fs, black, align_x::center);
            }
        }
    }
    return save(img, path);
}

bool write_chart(const chart &c, const std::string &path)
{
    const int w = c.width, h = c.height;
    image img(w, h, 3, fpimg::pixels::f32);
    img.fill(background);
    const int fs = 14;
    const int left = 64, right = w - 170, top = 44, bottom = h - 56;
    if (c.bin_lo.empty())
        return save(img, path);
    const double lx0 = std::log2(c.bin_lo.front());
    const double lx1 = std::log2(c.bin_lo.back() * c.bin_ratio);
    double ymax = 4.0;
    for (const series &s : c.lines)
        for (double v : s.y)
            ymax = std::max(ymax, v);
    ymax = std::min(std::ceil(ymax + 0.5), 24.0);
    auto X = [&](double area) {
        return left + static_cast<int>((std::log2(area) - lx0) / (lx1 - lx0) * (right - left));
    };
    auto Y = [&](double v) {
        v = std::min(std::max(v, 0.0), ymax);
        return bottom - static_cast<int>(v / ymax * (bottom - top));
    };
    /* grid and axes */
    for (int k = static_cast<int>(std::ceil(lx0)); k <= static_cast<int>(std::floor(lx1)); k++) {
        int x = X(std::ldexp(1.0, k));
        line(img, x, top, x, bottom, light, 1);
        text(img, x, bottom + fs + 4, number(std::ldexp(1.0, k)), fs - 2, black,
             align_x::center);
    }
    double ystep = ymax > 12 ? 4 : ymax > 6 ? 2 : 1;
    for (double v = 0; v <= ymax + 1e-9; v += ystep) {
        line(img, left, Y(v), right, Y(v), light, 1);
        text(img, left - 6, Y(v) + 5, number(v), fs - 2, black, align_x::right);
    }
    img.box(left, top, right, bottom, black, false);
    /* the paper's 3 cycles per pixel */
    for (int x = left; x < right; x += 12)
        line(img, x, Y(3.0), std::min(x + 6, right), Y(3.0), red, 2);
    text(img, right - 4, Y(3.0) + fs + 2, "3 cycles/pixel (paper)", fs - 2, red,
         align_x::right);
    /* per-triangle points of the first series */
    for (size_t i = 0; i < c.px.size(); i++) {
        if (!(c.px[i] >= c.bin_lo.front()) || !(c.py[i] >= 0) || c.py[i] > ymax)
            continue;
        int x = X(c.px[i]), y = Y(c.py[i]);
        if (x >= left && x <= right)
            box(img, x, y, x, y, light);
    }
    /* the series */
    static const float cols[][3] = { { 0.12f, 0.47f, 0.71f }, { 1.0f, 0.5f, 0.05f },
                                     { 0.17f, 0.63f, 0.17f }, { 0.58f, 0.40f, 0.74f },
                                     { 0.55f, 0.34f, 0.29f }, { 0.09f, 0.75f, 0.81f } };
    for (size_t kk = c.lines.size(); kk-- > 0;) {   /* the first on top */
        const size_t k = kk;
        const series &s = c.lines[k];
        const float *col = cols[k % 6];
        int px = -1, py = -1;
        for (size_t b = 0; b < s.y.size() && b < c.bin_lo.size(); b++) {
            if (s.y[b] < 0) {
                px = -1;
                continue;
            }
            int x = X(c.bin_lo[b] * std::sqrt(c.bin_ratio)), y = Y(s.y[b]);
            if (px >= 0) {
                if (s.dashed) {
                    for (int t = 0; t < 8; t += 2) {
                        int xa = px + (x - px) * t / 8, ya = py + (y - py) * t / 8;
                        int xb = px + (x - px) * (t + 1) / 8, yb = py + (y - py) * (t + 1) / 8;
                        line(img, xa, ya, xb, yb, col, 2);
                    }
                } else {
                    line(img, px, py, x, y, col, 2);
                }
            }
            box(img, x - 2, y - 2, x + 2, y + 2, col);
            px = x;
            py = y;
        }
        int ly = top + 10 + 22 * static_cast<int>(k);
        line(img, right + 12, ly, right + 36, ly, col, 3);
        text(img, right + 42, ly + 5, s.name, fs - 1, black);
    }
    int ly = top + 10 + 22 * static_cast<int>(c.lines.size());
    box(img, right + 22, ly - 1, right + 24, ly + 1, grey);
    text(img, right + 42, ly + 5, "each triangle", fs - 1, black);
    text(img, left, top - 16, c.title, fs + 1, black);
    text(img, (left + right) / 2, h - 12, "triangle area in pixels (log scale)", fs, black,
         align_x::center);
    text(img, left + 4, top + fs + 2, "cycles per covered pixel", fs - 2, grey);
    return save(img, path);
}

} // namespace fpstats
