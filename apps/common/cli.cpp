/*
 * cli.cpp - helpers shared by the command-line tools, see cli.h.
 */
#include "cli.h"
#include "image_module.h"
#include "fastphong.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace fpcli {

bool parse_int(const char *s, int lo, int hi, int *out)
{
    return fp_cli_parse_int(s, lo, hi, out) == 0;
}

bool parse_size(const char *s, int *w, int *h)
{
    return fp_cli_parse_size(s, 1, FP_MAX_SIZE, w, h) == 0;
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

namespace {

std::string dir_of(const std::string &path)
{
    size_t slash = path.rfind('/');
    if (slash == std::string::npos)
        return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

/* Creates dir/.base.XXXXXX.ext (same extension, so format plug-ins that
 * look at the name see the right one) with the permissions a new file
 * would get.  Returns the open descriptor, or -1 with errno set. */
int make_temp(const std::string &path, std::string *tmp)
{
    size_t slash = path.rfind('/');
    std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    size_t dot = base.rfind('.');
    std::string ext = dot == std::string::npos ? "" : base.substr(dot);
    std::string stem = dot == std::string::npos ? base : base.substr(0, dot);
    std::string name = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) +
                       "." + stem + ".XXXXXX" + ext;
    std::vector<char> buf(name.begin(), name.end());
    buf.push_back('\0');
    int fd = mkstemps(buf.data(), static_cast<int>(ext.size()));
    if (fd < 0)
        return -1;
    mode_t mask = umask(0);
    umask(mask);
    if (fchmod(fd, 0666 & ~mask) != 0) {
        int e = errno;
        close(fd);
        unlink(buf.data());
        errno = e;
        return -1;
    }
    *tmp = buf.data();
    return fd;
}

/* The image module (image_module.h), loaded on first use.  Its path:
 * $FASTPHONG_IMAGE_MODULE if set; else the installed module when this
 * program runs from the installed bindir; else the one in the build tree
 * (FP_IMAGE_MODULE_BUILD, set by apps/meson.build). */
const fp_image_module *image_module(const char *tool)
{
    static const fp_image_module *api = nullptr;
    if (api)
        return api;
    std::string path;
    const char *env = std::getenv("FASTPHONG_IMAGE_MODULE");
    if (env && *env) {
        path = env;
    } else {
        path = FP_IMAGE_MODULE_BUILD;
        char exe[PATH_MAX];
        if (realpath("/proc/self/exe", exe) && dir_of(exe) == FP_INSTALL_BINDIR)
            path = FP_IMAGE_MODULE_INSTALL;
    }
    void *h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    const char *why = nullptr;
    if (!h) {
        why = dlerror();
    } else {
        auto fn = reinterpret_cast<fp_image_module_fn>(dlsym(h, FP_IMAGE_MODULE_SYMBOL));
        const fp_image_module *m = fn ? fn() : nullptr;
        if (m && m->version == FP_IMAGE_MODULE_VERSION)
            api = m;
        else
            why = fn ? "wrong module version" : "not a fastphong image module";
    }
    if (!api)
        std::fprintf(stderr, "%s: cannot load the image module '%s' (image output through "
                     "OpenImageIO): %s; FASTPHONG_IMAGE_MODULE may name its path\n",
                     tool, path.c_str(), why ? why : "unknown error");
    return api;
}

bool sync_file(const std::string &path)
{
    int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0)
        return false;
    bool ok = fsync(fd) == 0;
    return close(fd) == 0 && ok;
}

} // namespace

bool check_output_dir(const char *tool, const std::string &path)
{
    struct stat st;
    std::string dir = dir_of(path);
    if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
        std::fprintf(stderr, "%s: %s: directory '%s' does not exist\n", tool,
                     path.c_str(), dir.c_str());
        return false;
    }
    if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
        std::fprintf(stderr, "%s: %s: is a directory\n", tool, path.c_str());
        return false;
    }
    return true;
}

int check_image_format(const char *tool, const std::string &path)
{
    const fp_image_module *m = image_module(tool);
    if (!m)
        return FP_EXIT_FAILURE;
    char e[512] = "";
    if (!m->output_channels(path.c_str(), e, sizeof e)) {
        std::fprintf(stderr, "%s: %s: no image format for this name%s%s\n", tool,
                     path.c_str(), *e ? ": " : "", e);
        return FP_EXIT_USAGE;
    }
    return FP_EXIT_OK;
}

int check_image_path(const char *tool, const std::string &path)
{
    int rc = check_image_format(tool, path);
    if (rc == FP_EXIT_OK && !check_output_dir(tool, path))
        rc = FP_EXIT_USAGE;
    return rc;
}

int run_batch(int argc, char **argv, int (*run)(int argc, char **argv))
{
    if (argc < 2 || std::strcmp(argv[1], "--batch") != 0)
        return -1;
    if (argc != 3) {
        fp_cli_error("--batch takes one file and nothing else");
        return FP_EXIT_USAGE;
    }
    std::FILE *f = std::fopen(argv[2], "r");
    if (!f) {
        fp_cli_error("%s: cannot open: %s", argv[2], std::strerror(errno));
        return FP_EXIT_NOINPUT;
    }
    int status = FP_EXIT_OK;
    std::string line;
    int lineno = 0;
    for (int c = 0; c != EOF;) {
        line.clear();
        while ((c = std::fgetc(f)) != EOF && c != '\n')
            line += static_cast<char>(c);
        if (c == EOF && line.empty())
            break;
        lineno++;
        if (line.empty() || line[0] == '#')
            continue;
        /* argv for this run: the tool's name, then the tab-separated fields */
        std::vector<std::string> words;
        size_t start = 0;
        for (size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1)
            words.push_back(line.substr(start, tab - start));
        words.push_back(line.substr(start));
        std::vector<char *> args;
        args.push_back(argv[0]);
        for (std::string &w : words)
            args.push_back(&w[0]);
        args.push_back(nullptr);
        int rc = run(static_cast<int>(args.size()) - 1, args.data());
        if (rc != 0) {
            std::printf("{\"batch_line\":%d, \"exit\":%d}\n", lineno, rc);
            status = FP_EXIT_FAILURE;
        }
        std::fflush(stdout);
        std::fflush(stderr);
    }
    std::fclose(f);
    return status;
}

bool write_image(const char *tool, const std::string &path, const uint8_t *pixels,
                 int width, int height, int stride)
{
    const fp_image_module *m = image_module(tool);
    if (!m)
        return false;
    char e[512] = "";
    int channels = m->output_channels(path.c_str(), e, sizeof e);
    if (!channels) {
        std::fprintf(stderr, "%s: %s: %s\n", tool, path.c_str(), e);
        return false;
    }
    std::vector<uint8_t> rows(static_cast<size_t>(width) * height * channels);
    for (int y = 0; y < height; y++) {
        const uint8_t *src = pixels + static_cast<size_t>(height - 1 - y) * stride;
        uint8_t *dst = rows.data() + static_cast<size_t>(y) * width * channels;
        for (int x = 0; x < width; x++)
            for (int c = 0; c < channels; c++)
                dst[x * channels + c] = src[4 * x + c];
    }
    return write_image_rows(tool, path, rows.data(), width, height, channels);
}

bool write_image_rows(const char *tool, const std::string &path, const uint8_t *rows,
                      int width, int height, int channels)
{
    const fp_image_module *m = image_module(tool);
    if (!m)
        return false;
    char e[512] = "";
    if (!m->output_channels(path.c_str(), e, sizeof e)) {
        std::fprintf(stderr, "%s: %s: %s\n", tool, path.c_str(), e);
        return false;
    }
    std::string tmp;
    int fd = make_temp(path, &tmp);
    if (fd < 0) {
        std::fprintf(stderr, "%s: %s: cannot create a file in '%s': %s\n", tool,
                     path.c_str(), dir_of(path).c_str(), std::strerror(errno));
        return false;
    }
    close(fd);

    std::string why;
    if (!m->write_rows(tmp.c_str(), rows, width, height, channels, e, sizeof e))
        why = *e ? e : "write failed";
    if (why.empty() && !sync_file(tmp))
        why = std::string("cannot sync: ") + std::strerror(errno);
    if (why.empty()) {
        /* read it back: writers that ignore a failed fwrite (PNG) leave a
         * truncated file that only a reader notices */
        if (!m->read_back(tmp.c_str(), width, height, channels, e, sizeof e))
            why = e;
    }
    if (why.empty() && std::rename(tmp.c_str(), path.c_str()) != 0)
        why = std::string("cannot rename into place: ") + std::strerror(errno);
    if (!why.empty()) {
        unlink(tmp.c_str());
        std::fprintf(stderr, "%s: %s: %s\n", tool, path.c_str(), why.c_str());
        return false;
    }
    return true;
}

atomic_file::~atomic_file()
{
    if (f_) {
        std::fclose(f_);
        unlink(tmp_.c_str());
    }
}

bool atomic_file::open(const char *tool, const std::string &path)
{
    tool_ = tool;
    path_ = path;
    int fd = make_temp(path, &tmp_);
    if (fd < 0) {
        std::fprintf(stderr, "%s: %s: cannot create a file in '%s': %s\n", tool,
                     path.c_str(), dir_of(path).c_str(), std::strerror(errno));
        return false;
    }
    f_ = fdopen(fd, "w");
    if (!f_) {
        close(fd);
        unlink(tmp_.c_str());
        std::fprintf(stderr, "%s: %s: %s\n", tool, path.c_str(), std::strerror(errno));
        return false;
    }
    return true;
}

bool atomic_file::commit()
{
    if (!f_)
        return false;
    bool ok = std::fflush(f_) == 0 && !std::ferror(f_) && fsync(fileno(f_)) == 0;
    int e = errno;
    ok = std::fclose(f_) == 0 && ok;
    f_ = nullptr;
    if (ok && std::rename(tmp_.c_str(), path_.c_str()) != 0) {
        e = errno;
        ok = false;
    }
    if (!ok) {
        unlink(tmp_.c_str());
        std::fprintf(stderr, "%s: %s: write failed: %s\n", tool_.c_str(), path_.c_str(),
                     std::strerror(e ? e : EIO));
    }
    return ok;
}

} // namespace fpcli
