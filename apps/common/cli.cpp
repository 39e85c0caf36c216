/*
 * cli.cpp - helpers shared by the command-line tools.
 */
#include "cli.h"
#include "fastphong.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace fpcli {

bool parse_int(const char *s, int lo, int hi, int *out)
{
    char *end;
    long v = std::strtol(s, &end, 10);
    if (end == s || *end != '\0' || v < lo || v > hi)
        return false;
    *out = static_cast<int>(v);
    return true;
}

bool parse_size(const char *s, int *w, int *h)
{
    const char *x = std::strchr(s, 'x');
    if (!x)
        return false;
    std::string ws(s, x);
    return parse_int(ws.c_str(), 1, FP_MAX_SIZE, w) &&
           parse_int(x + 1, 1, FP_MAX_SIZE, h);
}

std::string json_string(const std::string &s)
{
    std::string r = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            r += '\\';
            r += static_cast<char>(c);
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            r += buf;
        } else {
            r += static_cast<char>(c);
        }
    }
    return r + "\"";
}

std::string json_string(const char *s)
{
    return json_string(std::string(s ? s : ""));
}

bool write_image(const char *tool, const std::string &path, const uint8_t *pixels,
                 int width, int height, int stride)
{
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        std::fprintf(stderr, "%s: %s: %s\n", tool, path.c_str(), OIIO::geterror().c_str());
        return false;
    }
    int channels = out->supports("alpha") ? 4 : 3;
    std::vector<uint8_t> rows(static_cast<size_t>(width) * height * channels);
    for (int y = 0; y < height; y++) {
        const uint8_t *src = pixels + static_cast<size_t>(height - 1 - y) * stride;
        uint8_t *dst = rows.data() + static_cast<size_t>(y) * width * channels;
        for (int x = 0; x < width; x++)
            for (int c = 0; c < channels; c++)
                dst[x * channels + c] = src[4 * x + c];
    }
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec) ||
        !out->write_image(OIIO::TypeDesc::UINT8, rows.data()) ||
        !out->close()) {
        std::fprintf(stderr, "%s: %s: %s\n", tool, path.c_str(), out->geterror().c_str());
        return false;
    }
    return true;
}

} // namespace fpcli
