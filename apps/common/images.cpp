/*
 * images.cpp - the one translation unit of the tools, tests and bench
 * charts that includes OpenImageIO's headers (images.h).
 */
#include "images.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>

namespace fpimg {

using namespace OIIO;

struct image::impl {
    ImageBuf buf;
};

namespace {

TypeDesc type_of(pixels t)
{
    return t == pixels::u8 ? TypeDesc::UINT8 : t == pixels::f32 ? TypeDesc::FLOAT
                                                                : TypeDesc::UNKNOWN;
}

cspan<float> colour_of(const ImageBuf &b, const float *colour)
{
    return cspan<float>(colour, b.nchannels());
}

ImageBufAlgo::TextAlignX align_of(align_x a)
{
    return a == align_x::center ? ImageBufAlgo::TextAlignX::Center
         : a == align_x::right  ? ImageBufAlgo::TextAlignX::Right
                                : ImageBufAlgo::TextAlignX::Left;
}

} // namespace

image::image() : p_(new impl) {}

image::image(int w, int h, int nc, pixels t) : p_(new impl)
{
    p_->buf.reset(ImageSpec(w, h, nc, type_of(t)), InitializePixels::Yes);
}

image::~image() = default;
image::image(image &&) noexcept = default;
image &image::operator=(image &&) noexcept = default;

bool image::read(const std::string &path, pixels t)
{
    p_->buf.reset(path);
    return p_->buf.read(0, 0, true, type_of(t));
}

void image::set(int w, int h, int nc, const uint8_t *px)
{
    p_->buf.reset(ImageSpec(w, h, nc, TypeDesc::UINT8));
    p_->buf.set_pixels(ROI(0, w, 0, h, 0, 1, 0, nc), TypeDesc::UINT8, px);
}

void image::set(int w, int h, int nc, const float *px)
{
    p_->buf.reset(ImageSpec(w, h, nc, TypeDesc::FLOAT));
    p_->buf.set_pixels(ROI(0, w, 0, h, 0, 1, 0, nc), TypeDesc::FLOAT, px);
}

int image::width() const { return p_->buf.spec().width; }
int image::height() const { return p_->buf.spec().height; }
int image::channels() const { return p_->buf.spec().nchannels; }

std::string image::channel_name(int c) const
{
    const ImageSpec &s = p_->buf.spec();
    return c >= 0 && c < static_cast<int>(s.channelnames.size()) ? s.channelnames[c]
                                                                 : std::to_string(c);
}

float image::value(int x, int y, int c) const { return p_->buf.getchannel(x, y, 0, c); }

bool image::get(std::vector<uint8_t> *out) const
{
    const ImageSpec &s = p_->buf.spec();
    out->resize(static_cast<size_t>(s.width) * s.height * s.nchannels);
    return p_->buf.get_pixels(ROI(0, s.width, 0, s.height, 0, 1, 0, s.nchannels),
                              TypeDesc::UINT8, out->data());
}

bool image::get(int x0, int x1, int y0, int y1, std::vector<float> *out) const
{
    out->resize(static_cast<size_t>(x1 - x0) * (y1 - y0) * channels());
    return p_->buf.get_pixels(ROI(x0, x1, y0, y1), TypeDesc::FLOAT, out->data());
}

bool image::channel_range(std::vector<float> *lo, std::vector<float> *hi) const
{
    ImageBufAlgo::PixelStats st = ImageBufAlgo::computePixelStats(p_->buf);
    if (p_->buf.has_error())
        return false;
    *lo = st.min;
    *hi = st.max;
    return true;
}

bool image::write(const std::string &path, pixels t, const std::string &format) const
{
    return p_->buf.write(path, type_of(t), format);
}

std::string image::error() const { return p_->buf.geterror(); }

void image::fill(const float *colour)
{
    ImageBufAlgo::fill(p_->buf, colour_of(p_->buf, colour));
}

void image::box(int x0, int y0, int x1, int y1, const float *colour, bool filled)
{
    ImageBufAlgo::render_box(p_->buf, x0, y0, x1, y1, colour_of(p_->buf, colour), filled);
}

void image::line(int x0, int y0, int x1, int y1, const float *colour)
{
    ImageBufAlgo::render_line(p_->buf, x0, y0, x1, y1, colour_of(p_->buf, colour));
}

bool image::text(int x, int y, const std::string &s, int size, const std::string &font,
                 const float *colour, align_x ax)
{
    return ImageBufAlgo::render_text(p_->buf, x, y, s, size, font, colour_of(p_->buf, colour),
                                     align_of(ax), ImageBufAlgo::TextAlignY::Baseline);
}

int text_width(const std::string &s, int size, const std::string &font)
{
    ROI r = ImageBufAlgo::text_size(s, size, font);
    return r.defined() ? r.width() : -1;
}

bool find_font(bool default_too, std::string *font)
{
    const char *cands[] = { "DejaVuSans", "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                            "" };
    const float black[3] = { 0.0f, 0.0f, 0.0f };
    ImageBuf probe(ImageSpec(64, 32, 3, TypeDesc::UINT8));
    for (int i = 0; i < (default_too ? 3 : 2); i++) {
        if (ImageBufAlgo::render_text(probe, 2, 20, "0.5", 12, cands[i],
                                      cspan<float>(black, 3))) {
            *font = cands[i];
            return true;
        }
        (void)probe.geterror();
    }
    return false;
}

bool compare(const image &a, const image &b, float fail, float warn, int nthreads,
             compare_result *r, std::string *err)
{
    ImageBufAlgo::CompareResults cr =
        ImageBufAlgo::compare(a.p_->buf, b.p_->buf, fail, warn, ROI(), nthreads);
    /* (cr.error is set whenever a pixel is over fail, in OpenImageIO 2.4:
     * an error of the comparison itself shows as an error message) */
    std::string e = OIIO::geterror();
    if (a.p_->buf.has_error() || b.p_->buf.has_error() || !e.empty()) {
        *err = e + a.p_->buf.geterror() + b.p_->buf.geterror();
        return false;
    }
    r->meanerror = cr.meanerror;
    r->rms_error = cr.rms_error;
    r->PSNR = cr.PSNR;
    r->maxerror = cr.maxerror;
    r->maxx = cr.maxx;
    r->maxy = cr.maxy;
    r->maxc = cr.maxc;
    r->nwarn = static_cast<unsigned long long>(cr.nwarn);
    r->nfail = static_cast<unsigned long long>(cr.nfail);
    return true;
}

bool absdiff(const image &a, const image &b, float scale, image *out, std::string *err)
{
    ImageBuf d = ImageBufAlgo::absdiff(a.p_->buf, b.p_->buf);
    if (scale != 1.0f)
        d = ImageBufAlgo::mul(d, scale);
    if (d.has_error()) {
        *err = d.geterror();
        return false;
    }
    out->p_->buf = std::move(d);
    return true;
}

void set_threads(int n) { OIIO::attribute("threads", n); }

int output_channels(const char *path, std::string *err)
{
    auto out = ImageOutput::create(path);
    if (!out) {
        *err = OIIO::geterror();
        return 0;
    }
    return out->supports("alpha") ? 4 : 3;
}

bool write_rows(const char *path, const uint8_t *rows, int width, int height, int channels,
                std::string *err)
{
    auto out = ImageOutput::create(path);
    if (!out) {
        *err = OIIO::geterror();
        return false;
    }
    ImageSpec spec(width, height, channels, TypeDesc::UINT8);
    if (!out->open(path, spec) || !out->write_image(TypeDesc::UINT8, rows) || !out->close()) {
        std::string why = out->geterror();
        *err = why.empty() ? "write failed" : why;
        return false;
    }
    return true;
}

bool read_back(const char *path, int width, int height, int channels)
{
    auto in = ImageInput::open(path);
    std::vector<uint8_t> back(static_cast<size_t>(width) * height * channels);
    bool ok = in && in->spec().width == width && in->spec().height == height &&
              in->spec().nchannels == channels &&
              in->read_image(0, 0, 0, channels, TypeDesc::UINT8, back.data());
    if (in)
        in->close();
    (void)OIIO::geterror();
    return ok;
}

} // namespace fpimg
