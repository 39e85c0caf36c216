/*
 * cli.h - helpers shared by the command-line tools (C++17): image output
 * that never leaves a partial file, JSON strings.  The option parser and
 * the exit statuses are in opts.h (C, used by every tool).
 *
 * The image functions call OpenImageIO through fastphong-image.so
 * (image_module.h), loaded on first use: a program that links this but
 * not OpenImageIO pays OpenImageIO's start-up only when it checks an image
 * name or writes an image.  When the module cannot be loaded they fail
 * with "tool: cannot load the image module 'PATH': ...".
 */
#ifndef FASTPHONG_APPS_CLI_H
#define FASTPHONG_APPS_CLI_H

#include "opts.h"

#include <cstdint>
#include <cstdio>
#include <string>

namespace fpcli {

/* Decimal integer in [lo, hi], the whole string (fp_cli_parse_int). */
bool parse_int(const char *s, int lo, int hi, int *out);
/* "WxH", each 1..FP_MAX_SIZE (fp_cli_parse_size). */
bool parse_size(const char *s, int *w, int *h);
/* A JSON string literal (quotes, escapes); NULL gives "". */
std::string json_string(const std::string &s);
std::string json_string(const char *s);

/* Checks, before any work, that an image can be written to path: an
 * extension OpenImageIO writes, and an existing directory.  Errors go to
 * stderr as "tool: path: reason".  Returns the exit status to give up
 * with, or FP_EXIT_OK (0) when the path is fine: FP_EXIT_USAGE for a bad
 * name (no such format, no such directory), FP_EXIT_FAILURE when the image
 * module cannot be loaded (a broken installation, not a bad command line). */
int check_image_path(const char *tool, const std::string &path);
/* The format part of check_image_path (loads the image module). */
int check_image_format(const char *tool, const std::string &path);
/* The directory part of check_image_path, for any output file (true: fine;
 * a bad directory is a usage error). */
bool check_output_dir(const char *tool, const std::string &path);

/* Writes a bottom-up RGBA8 buffer (row 0 at the bottom, as GL) through
 * OpenImageIO, format from the extension; alpha is dropped for formats
 * without it.  The image goes to a temporary file in the same directory,
 * which is synced, read back in full (a short write, e.g. on a full disk,
 * fails here even where the format's writer does not report it) and only
 * then renamed onto path; on any failure the temporary file is removed,
 * path is left as it was, and the reason goes to stderr prefixed by tool. */
bool write_image(const char *tool, const std::string &path, const uint8_t *pixels,
                 int width, int height, int stride);
/* The same for top-down rows of `channels` 8-bit channels, tightly packed
 * (the file gets those channels).                                        */
bool write_image_rows(const char *tool, const std::string &path, const uint8_t *rows,
                      int width, int height, int channels);

/* Batch mode: `tool --batch FILE` runs the tool once per line of FILE in
 * this one process, so that a caller with many runs pays the process and
 * library start-up (OpenImageIO, Mesa) once.  A line holds one run's
 * arguments separated by tab characters; empty lines and lines starting
 * with '#' are skipped.  Every run prints what it would print alone (one
 * JSON line on stdout after a success); a run that fails prints
 * {"batch_line":N,"exit":STATUS} on stdout instead, so stdout has exactly
 * one line per run, in order.  run(argc, argv) is the tool's main without
 * batch mode; argv[0] is the tool's argv[0].
 * Returns -1 when argv is not `--batch FILE` (the caller goes on), else
 * the exit status: 0 when every run succeeded, FP_EXIT_FAILURE when one
 * failed, FP_EXIT_NOINPUT when FILE cannot be read.                       */
int run_batch(int argc, char **argv, int (*run)(int argc, char **argv));

/* A text output written the same way: open() creates the temporary file,
 * commit() flushes, syncs and renames it onto the path, and the destructor
 * (without commit) removes it.                                           */
class atomic_file {
public:
    atomic_file() = default;
    ~atomic_file();
    atomic_file(const atomic_file &) = delete;
    atomic_file &operator=(const atomic_file &) = delete;
    bool open(const char *tool, const std::string &path);
    std::FILE *get() const { return f_; }
    bool commit();
private:
    std::string tool_, path_, tmp_;
    std::FILE *f_ = nullptr;
};

} // namespace fpcli

#endif
