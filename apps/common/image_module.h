/*
 * image_module.h - the interface of fastphong-image.so, the one place the
 * command-line tools' image output (cli.h) calls OpenImageIO.
 *
 * Linking OpenImageIO costs every process that links it about half a
 * second of start-up on Debian (some 260 shared libraries, ~150k symbol
 * relocations), whether or not it touches an image.  So the tools that
 * only sometimes write an image (fastphong-render, fastphong-ref) do not
 * link it: cli.cpp dlopen()s this module the first time an image name is
 * checked or an image written, and a run that fails early, prints --help
 * or writes no image never loads it.  All image work is still OpenImageIO's.
 *
 * C ABI: the module exports fp_image_module_api(), returning a table of
 * version FP_IMAGE_MODULE_VERSION.  Every function returns nonzero on
 * success; on failure it writes a message (NUL-terminated, at most n
 * bytes) to err.
 */
#ifndef FASTPHONG_APPS_IMAGE_MODULE_H
#define FASTPHONG_APPS_IMAGE_MODULE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FP_IMAGE_MODULE_VERSION 1
#define FP_IMAGE_MODULE_SYMBOL "fp_image_module_api"

typedef struct fp_image_module {
    int version;
    /* The channels an 8-bit image written to path gets: 4 when the format
     * (from the extension) has alpha, else 3; 0 when OpenImageIO has no
     * writer for the name. */
    int (*output_channels)(const char *path, char *err, size_t n);
    /* Writes top-down rows of `channels` 8-bit channels, tightly packed,
     * to path in the format its extension names. */
    int (*write_rows)(const char *path, const uint8_t *rows, int width, int height,
                      int channels, char *err, size_t n);
    /* Reads path back in full and checks its size and channel count (a
     * writer that ignores a failed fwrite leaves a short file). */
    int (*read_back)(const char *path, int width, int height, int channels,
                     char *err, size_t n);
} fp_image_module;

typedef const fp_image_module *(*fp_image_module_fn)(void);

#ifdef __cplusplus
}
#endif

#endif
