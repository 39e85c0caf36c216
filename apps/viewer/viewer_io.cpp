/*
 * viewer_io.cpp - HUD text and screenshots for fastphong-viewer, see
 * viewer_io.h.
 */
#include "viewer_io.h"
#include "cli.h"
#include "images.h"

#include <algorithm>
#include <string>
#include <vector>

namespace {

const int kSize = 13;   /* font size, pixels */
const int kLine = 16;   /* line height */
const int kPad = 6;

struct hud_cache {
    std::string text, font;
    bool font_tried = false, font_ok = false;
    int w = 0, h = 0;
    std::vector<uint8_t> rgba;   /* top-down, premultiplied by the panel */
};

hud_cache g_hud;

bool find_font()
{
    if (g_hud.font_tried)
        return g_hud.font_ok;
    g_hud.font_tried = true;
    g_hud.font_ok = fpimg::find_font(true, &g_hud.font);
    return g_hud.font_ok;
}

void render_panel(const std::string &text)
{
    std::vector<std::string> lines;
    size_t p = 0;
    while (p <= text.size()) {
        size_t nl = text.find('\n', p);
        if (nl == std::string::npos)
            nl = text.size();
        lines.push_back(text.substr(p, nl - p));
        p = nl + 1;
    }
    int tw = 0;
    for (const std::string &l : lines) {
        if (l.empty())
            continue;
        tw = std::max(tw, fpimg::text_width(l, kSize, g_hud.font));
    }
    g_hud.w = tw + 2 * kPad;
    g_hud.h = static_cast<int>(lines.size()) * kLine + 2 * kPad - (kLine - kSize) + 2;
    fpimg::image panel(g_hud.w, g_hud.h, 4, fpimg::pixels::u8);
    const float bg[4] = { 0.0f, 0.0f, 0.0f, 0.6f };
    panel.fill(bg);
    const float fg[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    for (size_t i = 0; i < lines.size(); i++)
        if (!lines[i].empty())
            panel.text(kPad, kPad + kSize + static_cast<int>(i) * kLine, lines[i], kSize,
                       g_hud.font, fg);
    panel.get(&g_hud.rgba);
    g_hud.text = text;
}

} // namespace

extern "C" int fpv_draw_hud(uint8_t *rgba, int w, int h, int stride, const char *text)
{
    if (!find_font())
        return -1;
    if (text != g_hud.text || g_hud.rgba.empty())
        render_panel(text);
    int pw = std::min(g_hud.w, w), ph = std::min(g_hud.h, h);
    for (int y = 0; y < ph; y++) {
        /* panel row y (top-down) onto image row h-1-y (bottom-up) */
        uint8_t *dst = rgba + static_cast<size_t>(h - 1 - y) * stride;
        const uint8_t *src = g_hud.rgba.data() + static_cast<size_t>(y) * g_hud.w * 4;
        for (int x = 0; x < pw; x++) {
            /* render_text blends the text over the panel: src alpha is the
             * panel's coverage; composite "over" in 8-bit integers */
            unsigned a = src[4 * x + 3];
            for (int c = 0; c < 3; c++)
                dst[4 * x + c] = static_cast<uint8_t>(
                    (src[4 * x + c] * a + dst[4 * x + c] * (255u - a) + 127u) / 255u);
        }
    }
    return 0;
}

extern "C" int fpv_save_image(const char *path, const uint8_t *rgba, int w, int h, int stride)
{
    return fpcli::write_image("fastphong-viewer", path, rgba, w, h, stride) ? 0 : -1;
}
