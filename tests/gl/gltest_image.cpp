// gltest_image.cpp - image output of the differential GL programs
// (OpenImageIO).
#include <OpenImageIO/imageio.h>
#include <vector>
#include <cstring>

extern "C" int gt_write_image(const char *path, const unsigned char *px, int w, int h,
                              int nchan, size_t stride, int bottom_up)
{
    using namespace OIIO;
    std::vector<unsigned char> rows((size_t)w * h * nchan);
    for (int y = 0; y < h; y++) {
        const unsigned char *s = px + (size_t)(bottom_up ? h - 1 - y : y) * stride;
        std::memcpy(&rows[(size_t)y * w * nchan], s, (size_t)w * nchan);
    }
    auto out = ImageOutput::create(path);
    if (!out) return 0;
    ImageSpec spec(w, h, nchan, TypeDesc::UINT8);
    if (!out->open(path, spec)) return 0;
    bool ok = out->write_image(TypeDesc::UINT8, rows.data());
    out->close();
    return ok ? 1 : 0;
}
