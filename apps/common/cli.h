/*
 * cli.h - helpers shared by the command-line tools (C++17, OpenImageIO).
 */
#ifndef FASTPHONG_APPS_CLI_H
#define FASTPHONG_APPS_CLI_H

#include <cstdint>
#include <string>

namespace fpcli {

/* Decimal integer in [lo, hi], the whole string. */
bool parse_int(const char *s, int lo, int hi, int *out);
/* "WxH", each 1..FP_MAX_SIZE. */
bool parse_size(const char *s, int *w, int *h);
/* A JSON string literal (quotes, escapes); NULL gives "". */
std::string json_string(const std::string &s);
std::string json_string(const char *s);
/* Write a bottom-up RGBA8 buffer (row 0 at the bottom, as GL) through
 * OpenImageIO, format from the extension; alpha is dropped for formats
 * without it.  Errors go to stderr prefixed with tool.  */
bool write_image(const char *tool, const std::string &path, const uint8_t *pixels,
                 int width, int height, int stride);

} // namespace fpcli

#endif
