/*
 * image_module.cpp - fastphong-image.so: the tools' image output through
 * OpenImageIO (image_module.h), loaded by cli.cpp when first needed.  The
 * OpenImageIO calls are those of images.cpp (linked into the module).
 */
#include "image_module.h"
#include "images.h"

#include <cstdio>
#include <string>

namespace {

void set_err(char *err, size_t n, const std::string &why)
{
    if (n > 0)
        std::snprintf(err, n, "%s", why.c_str());
}

int output_channels(const char *path, char *err, size_t n)
{
    std::string why;
    int channels = fpimg::output_channels(path, &why);
    if (!channels)
        set_err(err, n, why);
    return channels;
}

int write_rows(const char *path, const uint8_t *rows, int width, int height, int channels,
               char *err, size_t n)
{
    std::string why;
    if (!fpimg::write_rows(path, rows, width, height, channels, &why)) {
        set_err(err, n, why);
        return 0;
    }
    return 1;
}

int read_back(const char *path, int width, int height, int channels, char *err, size_t n)
{
    if (!fpimg::read_back(path, width, height, channels)) {
        set_err(err, n, "the written file does not read back whole (disk full?)");
        return 0;
    }
    return 1;
}

const fp_image_module api = { FP_IMAGE_MODULE_VERSION, output_channels, write_rows, read_back };

} // namespace

extern "C" __attribute__((visibility("default"))) const fp_image_module *fp_image_module_api(void)
{
    return &api;
}
