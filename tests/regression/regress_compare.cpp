/*
 * regress_compare - compares many image pairs in one process with
 * OpenImageIO's ImageBufAlgo::compare, the comparison idiff makes, so that
 * the regression suite pays OpenImageIO's start-up (about 0.5 s of CPU)
 * once per scene instead of once per image.  The OpenImageIO calls are
 * apps/common/images.h's (shared with tests/gl/glcompare).
 *
 *   regress_compare JOBS
 *
 * JOBS has one pair per line, fields separated by tabs:
 *   NAME A B FAIL FAILPERCENT WARN WARNPERCENT DIFF SCALE
 * FAIL and WARN are absolute per-channel thresholds (as idiff's -fail and
 * -warn), FAILPERCENT and WARNPERCENT the percentages of pixels allowed
 * above them (idiff's -failpercent, -warnpercent).  A pair fails when more
 * than FAILPERCENT % of the pixels have a channel differing by more than
 * FAIL, or when the sizes differ or an image cannot be read; it warns
 * likewise with WARN.  On a failure or a warning |A - B| x SCALE is written
 * to DIFF (idiff -abs -scale SCALE -o DIFF); DIFF "-" writes none.
 *
 * For each pair stdout gets idiff's report (mean, RMS, PSNR, max error and
 * where, the pixels over each threshold) and then one line
 *   NAME: PASS | WARNING | FAILURE[: reason]
 * Exit status: 0 no failure (warnings allowed), 1 a pair failed, 2 usage.
 */
#include "images.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> split_tabs(const std::string &line)
{
    std::vector<std::string> f;
    size_t start = 0;
    for (size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1)
        f.push_back(line.substr(start, tab - start));
    f.push_back(line.substr(start));
    return f;
}

bool to_double(const std::string &s, double *out)
{
    char *end = nullptr;
    *out = std::strtod(s.c_str(), &end);
    return !s.empty() && end && *end == '\0';
}

/* One pair; returns 0 pass, 1 warning, 2 failure (idiff's exit statuses). */
int compare_pair(const std::vector<std::string> &f)
{
    const std::string &name = f[0], &a_path = f[1], &b_path = f[2], &diff_path = f[7];
    double fail, failpct, warn, warnpct, scale;
    if (!to_double(f[3], &fail) || !to_double(f[4], &failpct) || !to_double(f[5], &warn) ||
        !to_double(f[6], &warnpct) || !to_double(f[8], &scale)) {
        std::printf("%s: FAILURE: bad threshold in the job line\n", name.c_str());
        return 2;
    }
    std::printf("Comparing \"%s\" and \"%s\"\n", a_path.c_str(), b_path.c_str());
    fpimg::image a, b;
    for (const std::string *path : { &a_path, &b_path }) {
        fpimg::image &img = path == &a_path ? a : b;
        if (!img.read(*path, fpimg::pixels::f32)) {
            std::printf("%s: FAILURE: cannot read %s: %s\n", name.c_str(), path->c_str(),
                        img.error().c_str());
            return 2;
        }
    }
    if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels()) {
        std::printf("%s: FAILURE: images differ in size: %dx%dx%d against %dx%dx%d\n",
                    name.c_str(), a.width(), a.height(), a.channels(), b.width(), b.height(),
                    b.channels());
        return 2;
    }
    fpimg::compare_result cr;
    std::string err;
    if (!fpimg::compare(a, b, static_cast<float>(fail), static_cast<float>(warn), 0, &cr,
                        &err)) {
        std::printf("%s: FAILURE: comparison failed: %s\n", name.c_str(), err.c_str());
        return 2;
    }
    const double npels = static_cast<double>(a.width()) * a.height();
    std::printf("  Mean error = %.6g\n  RMS error = %.6g\n  Peak SNR = %.6g\n"
                "  Max error  = %.6g", cr.meanerror, cr.rms_error, cr.PSNR, cr.maxerror);
    if (cr.maxerror != 0) {
        std::printf(" @ (%d, %d, %s)  values are", cr.maxx, cr.maxy,
                    a.channel_name(cr.maxc).c_str());
        for (const fpimg::image *img : { &a, &b }) {
            std::printf("%s", img == &b ? " vs" : "");
            for (int c = 0; c < a.channels(); c++)
                std::printf("%s%g", c ? ", " : " ", img->value(cr.maxx, cr.maxy, c));
        }
    }
    std::printf("\n  %llu pixels (%.3g%%) over %g\n  %llu pixels (%.3g%%) over %g\n",
                cr.nwarn, 100.0 * cr.nwarn / npels, warn, cr.nfail, 100.0 * cr.nfail / npels,
                fail);
    int result = 0;
    if (cr.nfail > failpct / 100.0 * npels)
        result = 2;
    else if (cr.nwarn > warnpct / 100.0 * npels)
        result = 1;
    if (result != 0 && diff_path != "-") {
        fpimg::image d;
        if (!fpimg::absdiff(a, b, static_cast<float>(scale), &d, &err) ||
            !d.write(diff_path))
            std::printf("  cannot write the difference image %s: %s\n", diff_path.c_str(),
                        err.empty() ? d.error().c_str() : err.c_str());
        else
            std::printf("  |difference| x%g written to %s\n", scale, diff_path.c_str());
    }
    std::printf("%s: %s\n", name.c_str(), result == 0 ? "PASS" : result == 1 ? "WARNING"
                                                                            : "FAILURE");
    return result;
}

} // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: regress_compare JOBS (see the source)\n");
        return 2;
    }
    std::ifstream in(argv[1]);
    if (!in) {
        std::fprintf(stderr, "regress_compare: cannot open %s\n", argv[1]);
        return 2;
    }
    int status = 0;
    int pairs = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#')
            continue;
        std::vector<std::string> f = split_tabs(line);
        if (f.size() != 9) {
            std::fprintf(stderr, "regress_compare: %s: want 9 tab-separated fields: %s\n",
                         argv[1], line.c_str());
            return 2;
        }
        if (compare_pair(f) == 2)
            status = 1;
        std::fflush(stdout);
        pairs++;
    }
    if (pairs == 0) {
        std::fprintf(stderr, "regress_compare: %s: no pairs\n", argv[1]);
        return 2;
    }
    return status;
}
