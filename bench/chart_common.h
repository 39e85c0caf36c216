// chart_common.h - drawing helpers shared by the bench charts
// (traversal_chart.cpp, accuracy_chart.cpp): colours, the DejaVu Sans font
// through OpenImageIO's text rendering (apps/common/images.h), axis steps
// and labels, dashed lines.  C++ only; everything is inline so each chart
// file includes it directly.
#ifndef FP_BENCH_CHART_COMMON_H
#define FP_BENCH_CHART_COMMON_H

#include "images.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace fpchart {

using fpimg::align_x;
using fpimg::image;

inline const float (&series_colour(int i))[3]
{
    static const float k[][3] = {
        { 0.12f, 0.47f, 0.71f },   // blue
        { 1.00f, 0.50f, 0.05f },   // orange
        { 0.60f, 0.60f, 0.60f },   // grey
        { 0.17f, 0.63f, 0.17f },   // green
        { 0.84f, 0.15f, 0.16f },   // red
        { 0.58f, 0.40f, 0.74f },   // purple
        { 0.55f, 0.34f, 0.29f },   // brown
        { 0.89f, 0.47f, 0.76f },   // pink
        { 0.74f, 0.74f, 0.13f },   // olive
        { 0.09f, 0.75f, 0.81f },   // cyan
        { 0.00f, 0.00f, 0.50f },   // navy
        { 0.50f, 0.00f, 0.00f },   // maroon
        { 0.00f, 0.40f, 0.30f },   // teal
    };
    return k[i % 13];
}
inline const char *series_colour_name(int i)
{
    static const char *n[] = { "blue", "orange", "grey", "green", "red", "purple",
                               "brown", "pink", "olive", "cyan", "navy", "maroon", "teal" };
    return n[i % 13];
}
const float kBlack[3] = { 0.0f, 0.0f, 0.0f };
const float kGrid[3] = { 0.88f, 0.88f, 0.88f };
const float kRef[3] = { 0.80f, 0.10f, 0.10f };
const float kWhite[3] = { 1.0f, 1.0f, 1.0f };

struct Text {
    std::string font;
    bool ok = false;
    int width(const std::string &s, int size) const
    {
        if (!ok || s.empty()) return 0;
        return std::max(fpimg::text_width(s, size, font), 0);
    }
    void draw(image &b, int x, int y, const std::string &s, int size,
              const float *col, align_x ax = align_x::left)
    {
        if (ok && !s.empty())
            b.text(x, y, s, size, font, col, ax);
    }
};

// A font OpenImageIO can load: its default needs a font of its own; the
// Debian font packages put DejaVu Sans under /usr/share/fonts.
inline Text find_font()
{
    Text t;
    t.ok = fpimg::find_font(true, &t.font);
    return t;
}

inline double nice_step(double maxv, int want)
{
    double raw = maxv / want, p = std::pow(10.0, std::floor(std::log10(raw))), f = raw / p;
    return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * p;
}

inline std::string num_label(double v)
{
    char buf[32];
    if (v == std::floor(v)) std::snprintf(buf, sizeof buf, "%.0f", v);
    else if (std::fabs(v) >= 0.1) std::snprintf(buf, sizeof buf, "%.1f", v);
    else std::snprintf(buf, sizeof buf, "%.2g", v);
    return buf;
}

inline void hline_dashed(image &b, int x0, int x1, int y, const float *col)
{
    for (int x = x0; x < x1; x += 10)
        b.line(x, y, std::min(x + 5, x1), y, col);
}

inline void vline_dashed(image &b, int x, int y0, int y1, const float *col)
{
    for (int y = y0; y < y1; y += 10)
        b.line(x, y, x, std::min(y + 5, y1), col);
}

}  // namespace fpchart
#endif
