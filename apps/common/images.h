/*
 * images.h - the image work of the tools, tests and bench charts, done by
 * OpenImageIO in one translation unit (images.cpp, the static library
 * fpimages, apps/meson.build).
 *
 * OpenImageIO's headers take about 4 s of CPU to compile in every file
 * that includes them, whatever it calls (parsing and template
 * instantiation; the tools' own code is a small part).  This header does
 * not include them, so a file using it compiles in a fraction of that, and
 * the OpenImageIO headers are compiled once per build instead of once per
 * tool.  All the work is still OpenImageIO's: reading and writing files
 * (ImageBuf, ImageInput, ImageOutput), ImageBufAlgo::compare (the
 * comparison idiff makes), absdiff, computePixelStats, and the drawing of
 * the charts and the viewer's HUD (render_text, render_box, render_line,
 * fill).
 *
 * Pixel coordinates are OpenImageIO's: (0, 0) is the top-left pixel of a
 * file, rows run top-down.
 */
#ifndef FASTPHONG_APPS_IMAGES_H
#define FASTPHONG_APPS_IMAGES_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fpimg {

/* The storage type of an image's pixels (OpenImageIO's TypeDesc UINT8 or
 * FLOAT); as_stored, for writing, keeps the image's own. */
enum class pixels { as_stored, u8, f32 };

enum class align_x { left, center, right };

/* What compare() finds (ImageBufAlgo::CompareResults): per channel
 * |a - b|; the pixels with a channel over warn and over fail. */
struct compare_result {
    double meanerror = 0, rms_error = 0, PSNR = 0, maxerror = 0;
    int maxx = 0, maxy = 0, maxc = 0;
    unsigned long long nwarn = 0, nfail = 0;
};

/* An image in memory: an OpenImageIO ImageBuf that owns its pixels. */
class image {
public:
    image();
    /* w x h with nc channels of type t (u8 or f32), every value 0. */
    image(int w, int h, int nc, pixels t);
    ~image();
    image(image &&) noexcept;
    image &operator=(image &&) noexcept;
    image(const image &) = delete;
    image &operator=(const image &) = delete;

    /* Reads path in full (its first subimage), converted to t (u8 or f32)
     * or in the file's own type (as_stored).  false: error() says why. */
    bool read(const std::string &path, pixels t);
    /* Copies in w x h x nc pixels, top-down rows tightly packed. */
    void set(int w, int h, int nc, const uint8_t *px);
    void set(int w, int h, int nc, const float *px);

    int width() const;
    int height() const;
    int channels() const;
    /* The name of channel c ("R", "G", "B", "A" ...), or its number. */
    std::string channel_name(int c) const;
    /* The value of channel c of pixel (x, y), as a float (getchannel). */
    float value(int x, int y, int c) const;
    /* Every pixel converted to 8 bits / to float, top-down, all channels. */
    bool get(std::vector<uint8_t> *out) const;
    /* The pixels of columns x0..x1-1, rows y0..y1-1 as floats. */
    bool get(int x0, int x1, int y0, int y1, std::vector<float> *out) const;
    /* Each channel's minimum and maximum (computePixelStats). */
    bool channel_range(std::vector<float> *lo, std::vector<float> *hi) const;

    /* Writes the image to path, in the format its extension names (or
     * format, e.g. "png"), in pixels of type t (as_stored: the image's own).  false:
     * error() says why. */
    bool write(const std::string &path, pixels t = pixels::as_stored,
               const std::string &format = "") const;
    /* The last error of this image, and clears it ("" for none). */
    std::string error() const;

    /* Drawing (ImageBufAlgo::fill, render_box, render_line, render_text).
     * A colour has one float per channel of the image.  Text is drawn
     * from its baseline at y; a font name as find_font() gives. */
    void fill(const float *colour);
    void box(int x0, int y0, int x1, int y1, const float *colour, bool filled);
    void line(int x0, int y0, int x1, int y1, const float *colour);
    bool text(int x, int y, const std::string &s, int size, const std::string &font,
              const float *colour, align_x ax = align_x::left);

private:
    struct impl;
    std::unique_ptr<impl> p_;
    friend bool compare(const image &, const image &, float, float, int,
                        compare_result *, std::string *);
    friend bool absdiff(const image &, const image &, float, image *, std::string *);
};

/* The width in pixels of s drawn in font at size (ImageBufAlgo::text_size),
 * or -1 when the font cannot draw it. */
int text_width(const std::string &s, int size, const std::string &font);

/* The first font OpenImageIO can draw text with of DejaVu Sans by name, the
 * DejaVu Sans file of Debian's fonts-dejavu-core, and (with default_too)
 * OpenImageIO's default font "".  false when none can. */
bool find_font(bool default_too, std::string *font);

/* ImageBufAlgo::compare of a and b (idiff's comparison), of one size and
 * channel count; nthreads 0: OpenImageIO's
 * default.  false when the comparison itself failed (err says why). */
bool compare(const image &a, const image &b, float fail, float warn, int nthreads,
             compare_result *r, std::string *err);
/* |a - b| x scale (absdiff, then mul unless scale is 1), into out. */
bool absdiff(const image &a, const image &b, float scale, image *out, std::string *err);

/* OpenImageIO's global thread count ("threads" attribute); 1: no pool. */
void set_threads(int n);

/* The functions of fastphong-image.so (image_module.h): the number of channels an 8-bit image written to path gets (4 when the
 * format has alpha, else 3; 0 with err when OpenImageIO writes no such
 * format), writing top-down 8-bit rows, and reading a file back whole to
 * check its size and channels. */
int output_channels(const char *path, std::string *err);
bool write_rows(const char *path, const uint8_t *rows, int width, int height, int channels,
                std::string *err);
bool read_back(const char *path, int width, int height, int channels);

} // namespace fpimg

#endif
