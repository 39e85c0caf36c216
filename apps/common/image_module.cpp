/*
 * image_module.cpp - fastphong-image.so: the tools' image output through
 * OpenImageIO (image_module.h), loaded by cli.cpp when first needed.
 */
#include "image_module.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

void set_err(char *err, size_t n, const std::string &why)
{
    if (n > 0)
        std::snprintf(err, n, "%s", why.c_str());
}

int output_channels(const char *path, char *err, size_t n)
{
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        set_err(err, n, OIIO::geterror());
        return 0;
    }
    return out->supports("alpha") ? 4 : 3;
}

int write_rows(const char *path, const uint8_t *rows, int width, int height, int channels,
               char *err, size_t n)
{
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        set_err(err, n, OIIO::geterror());
        return 0;
    }
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, rows) ||
        !out->close()) {
        std::string why = out->geterror();
        set_err(err, n, why.empty() ? "write failed" : why);
        return 0;
    }
    return 1;
}

int read_back(const char *path, int width, int height, int channels, char *err, size_t n)
{
    auto in = OIIO::ImageInput::open(path);
    std::vector<uint8_t> back(static_cast<size_t>(width) * height * channels);
    bool ok = in && in->spec().width == width && in->spec().height == height &&
              in->spec().nchannels == channels &&
              in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, back.data());
    if (in)
        in->close();
    (void)OIIO::geterror();
    if (!ok)
        set_err(err, n, "the written file does not read back whole (disk full?)");
    return ok ? 1 : 0;
}

const fp_image_module api = { FP_IMAGE_MODULE_VERSION, output_channels, write_rows, read_back };

} // namespace

extern "C" __attribute__((visibility("default"))) const fp_image_module *fp_image_module_api(void)
{
    return &api;
}
