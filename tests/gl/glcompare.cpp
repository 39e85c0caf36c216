// glcompare.cpp - the image comparisons of one differential GL test, in one
// process (OpenImageIO's ImageBufAlgo::compare, the test idiff runs).
//
//   glcompare [--keep DIR] CASE...
//   CASE = NAME=OURS,REF,FAIL,PERCENT
//
// OURS and REF are pixel dumps of the GL programs (gltest.h: a line
// "fpgl-pixels W H C", then the rows top-down) or image files OpenImageIO
// reads.  A pixel fails when one of its channels differs by more than
// FAIL/255; the case fails when more than PERCENT per cent of its pixels
// fail (idiff's -fail and -failpercent).  Each case prints one line with
// the errors.  A failing case writes DIR/NAME-ours.png, DIR/NAME-ref.png
// and DIR/NAME-diff.png (|ours - ref| x 16, idiff's -abs -scale 16).
// Exit: 0 when every case passes, 1 otherwise.  The OpenImageIO calls are
// apps/common/images.h's (shared with tests/regression/regress_compare).
#include "images.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using fpimg::image;

// A pixel dump, or any image file, as an image; false with a message.
static bool load(const std::string &path, image &out, std::string &err)
{
    FILE *f = std::fopen(path.c_str(), "rb");
    if (!f) { err = path + ": cannot open"; return false; }
    int w = 0, h = 0, c = 0;
    if (std::fscanf(f, "fpgl-pixels %d %d %d", &w, &h, &c) == 3 && std::fgetc(f) == '\n') {
        if (w < 1 || h < 1 || c < 1 || c > 4) { std::fclose(f); err = path + ": bad size"; return false; }
        std::vector<unsigned char> px((size_t)w * h * c);
        size_t got = std::fread(px.data(), 1, px.size(), f);
        std::fclose(f);
        if (got != px.size()) { err = path + ": truncated"; return false; }
        out.set(w, h, c, px.data());
        return true;
    }
    std::fclose(f);
    if (!out.read(path, fpimg::pixels::u8)) { err = path + ": " + out.error(); return false; }
    return true;
}

static void keep(const image &a, const image &b, const std::string &dir,
                 const std::string &name, std::string &where)
{
    std::string o = dir + "/" + name + "-ours.png", r = dir + "/" + name + "-ref.png",
                d = dir + "/" + name + "-diff.png";
    a.write(o);
    b.write(r);
    image diff;
    std::string err;
    if (a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels() &&
        fpimg::absdiff(a, b, 16.0f, &diff, &err)) {
        diff.write(d, fpimg::pixels::u8);
        where = o + ", " + r + " and |difference| x16 " + d;
    } else {
        where = o + " and " + r;
    }
}

int main(int argc, char **argv)
{
    std::string dir = ".";
    int ok = 1, ncase = 0;
    fpimg::set_threads(1);   // small images: no thread pool
    for (int i = 1; i < argc; i++) {
        if (!std::strcmp(argv[i], "--keep") && i + 1 < argc) { dir = argv[++i]; continue; }
        std::string arg = argv[i];
        size_t eq = arg.find('=');
        std::vector<std::string> f;
        if (eq != std::string::npos) {
            size_t p = eq + 1, q;
            while ((q = arg.find(',', p)) != std::string::npos) { f.push_back(arg.substr(p, q - p)); p = q + 1; }
            f.push_back(arg.substr(p));
        }
        if (f.size() != 4) {
            std::fprintf(stderr, "usage: glcompare [--keep DIR] NAME=OURS,REF,FAIL,PERCENT...\n");
            return 2;
        }
        std::string name = arg.substr(0, eq), err;
        double fail = std::atof(f[2].c_str()), pct = std::atof(f[3].c_str());
        ncase++;
        image a, b;
        if (!load(f[0], a, err) || !load(f[1], b, err)) {
            std::printf("FAIL image %s: %s\n", name.c_str(), err.c_str());
            ok = 0;
            continue;
        }
        if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels()) {
            std::string where;
            keep(a, b, dir, name, where);
            std::printf("FAIL image %s: %dx%dx%d against %dx%dx%d\n  kept %s\n", name.c_str(),
                        a.width(), a.height(), a.channels(), b.width(), b.height(), b.channels(),
                        where.c_str());
            ok = 0;
            continue;
        }
        // (CompareResults::error is set when some pixel fails; the sizes
        // were checked above)
        fpimg::compare_result cr;
        if (!fpimg::compare(a, b, (float)(fail / 255.0), 1e-6f, 1, &cr, &err)) {
            std::printf("FAIL image %s: the comparison failed: %s\n", name.c_str(), err.c_str());
            ok = 0;
            continue;
        }
        double npx = (double)a.width() * a.height();
        bool pass = (double)cr.nfail <= pct / 100.0 * npx;
        char line[512];
        std::snprintf(line, sizeof line,
                      "image %s: %s (fail > %g/255 on > %g%%) mean error %.3g, max %.0f/255 "
                      "at (%d, %d, channel %d), %llu pixels (%.3g%%) differ, %llu (%.3g%%) over the threshold",
                      name.c_str(), pass ? "pass" : "FAIL", fail, pct, cr.meanerror,
                      cr.maxerror * 255.0, cr.maxx, cr.maxy, cr.maxc,
                      cr.nwarn, 100.0 * cr.nwarn / npx, cr.nfail, 100.0 * cr.nfail / npx);
        if (pass) {
            std::printf("%s\n", line);
        } else {
            std::string where;
            keep(a, b, dir, name, where);
            std::printf("%s\n  kept %s\n", line, where.c_str());
            ok = 0;
        }
    }
    if (!ncase) std::printf("no images\n");
    return ok ? 0 : 1;
}
