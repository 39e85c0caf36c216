/*
 * stats_images.h - the PNG pictures of fastphong-stats: image-space
 * heatmaps (colours from a VTK lookup table, title and colour bar drawn
 * with OpenImageIO) and the chart of cycles per pixel against triangle
 * area.
 */
#ifndef FASTPHONG_APPS_STATS_IMAGES_H
#define FASTPHONG_APPS_STATS_IMAGES_H

#include <string>
#include <vector>

namespace fpstats {

/* A w x h map, bottom row first (as GL).  Pixels with mask 0 are
 * background. */
struct heatmap {
    int width = 0, height = 0;
    std::vector<float> value;
    std::vector<unsigned char> mask;
    std::string title;
    double lo = 0.0, hi = 1.0;    /* colour range; values are clamped      */
    int categories = 0;           /* > 0: integer values 0..categories-1,
                                     one colour each, labelled below       */
    std::vector<std::string> labels;
    /* pixels (x, y bottom-up) to mark with a square: single pixels would
     * not show */
    std::vector<int> marks;
};

/* Writes the map as a w x h PNG: lookup-table colours, a title and a
 * colour bar.  Returns false with a message on stderr. */
bool write_heatmap(const heatmap &m, const std::string &path);

/* One series of the chart: per area bin, cycles / covered pixels. */
struct series {
    std::string name;
    std::vector<double> y;      /* per bin; < 0: no triangle in the bin */
    bool dashed = false;
};

struct chart {
    int width = 900, height = 560;
    std::string title;
    std::vector<double> bin_lo;   /* lower edge of each bin (pixels), log2 steps */
    double bin_ratio = 2.0;
    std::vector<series> lines;
    /* per-triangle points of the first series: area, cycles per pixel */
    std::vector<double> px, py;
};

bool write_chart(const chart &c, const std::string &path);

} // namespace fpstats

#endif
