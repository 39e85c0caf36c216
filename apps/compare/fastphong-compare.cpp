/*
 * fastphong-compare - difference statistics between two renders of the
 * same scene (usually fastphong-render against fastphong-ref), read through
 * OpenImageIO.
 *
 * Per pixel, d = max over R, G, B of |A - B| in 8-bit units.  Reported
 * over three pixel sets:
 *   all       every pixel of the image;
 *   both      pixels both renderers cover (needs coverage masks);
 *   interior  pixels of `both` whose 8 neighbours are in `both` too, i.e.
 *             away from silhouettes and coverage differences.
 * For each: pixels, differ (d > 0), over1 (d > 1), over2 (d > 2), max d,
 * mean d, as counts and percentages; where the maximum is (max_at: x, y
 * in the file's top-down pixel coordinates); and how many channel values
 * are higher / lower in A than in B (a bias shows as an imbalance);
 * over_pct: % of pixels with d > 4, 8, 16, 32, 64, 128.
 *
 * Coverage: --mask-a/--mask-b name images whose alpha is the coverage
 * (alpha > 127 = covered; render with --clear-alpha 0 to get them), or
 * --alpha-masks takes the alpha of A and B themselves.  Reports covered_a,
 * covered_b, only_a (A covers, B does not) and only_b.
 *
 * --diff FILE writes |A - B| (RGB) scaled by --diff-scale (default 16),
 * --coverage-diff FILE writes only_a in red, only_b in green, pixels both
 * cover in dark grey.  Prints one JSON line.
 */
#include "cli.h"
#include "images.h"

#include <sys/stat.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct image {
    int w = 0, h = 0;
    std::vector<uint8_t> rgba;   /* top-down, 4 channels */
};

bool load(const std::string &path, image *img)
{
    fpimg::image buf;
    std::vector<uint8_t> px;
    if (!buf.read(path, fpimg::pixels::u8) || !buf.get(&px)) {
        std::fprintf(stderr, "fastphong-compare: %s: %s\n", path.c_str(),
                     buf.error().c_str());
        return false;
    }
    img->w = buf.width();
    img->h = buf.height();
    int nc = buf.channels();
    img->rgba.assign(static_cast<size_t>(img->w) * img->h * 4, 255);
    for (size_t i = 0; i < static_cast<size_t>(img->w) * img->h; i++)
        for (int c = 0; c < 4; c++) {
            if (c < nc)
                img->rgba[4 * i + c] = px[i * nc + c];
            else if (c < 3)
                img->rgba[4 * i + c] = px[i * nc];   /* grey */
        }
    return true;
}

bool write_rgb(const std::string &path, int w, int h, const std::vector<uint8_t> &rgb)
{
    return fpcli::write_image_rows("fastphong-compare", path, rgb.data(), w, h, 3);
}

struct stats {
    uint64_t pixels = 0, differ = 0, over1 = 0, over2 = 0, sum = 0;
    uint64_t a_higher = 0, a_lower = 0;   /* channel values, A > B / A < B */
    static constexpr int nover = 6;
    static constexpr int over_t[nover] = { 4, 8, 16, 32, 64, 128 };
    uint64_t over[nover] = { 0 };         /* d > over_t[k] */
    int max = 0, max_x = -1, max_y = -1;
    void add(int d, int x, int y, int higher, int lower)
    {
        pixels++;
        sum += static_cast<uint64_t>(d);
        a_higher += static_cast<uint64_t>(higher);
        a_lower += static_cast<uint64_t>(lower);
        if (d > 0) differ++;
        if (d > 1) over1++;
        if (d > 2) over2++;
        if (d > max) { max = d; max_x = x; max_y = y; }
        for (int k = 0; k < nover; k++)
            over[k] += d > over_t[k];
    }
    std::string json() const
    {
        char b[768];
        double p = pixels ? 100.0 / static_cast<double>(pixels) : 0.0;
        std::string ov = ", \"over_pct\":{";
        for (int k = 0; k < nover; k++) {
            char t[64];
            std::snprintf(t, sizeof t, "%s\"%d\":%.4f", k ? ", " : "", over_t[k],
                          over[k] * (pixels ? 100.0 / static_cast<double>(pixels) : 0.0));
            ov += t;
        }
        ov += "}";
        std::snprintf(b, sizeof b,
                      "{\"pixels\":%llu, \"differ\":%llu, \"over1\":%llu, "
                      "\"over2\":%llu, \"differ_pct\":%.4f, \"over1_pct\":%.4f, "
                      "\"over2_pct\":%.4f, \"max\":%d, \"max_at\":[%d,%d], "
                      "\"mean\":%.5f, \"channels_a_higher\":%llu, "
                      "\"channels_a_lower\":%llu",
                      static_cast<unsigned long long>(pixels),
                      static_cast<unsigned long long>(differ),
                      static_cast<unsigned long long>(over1),
                      static_cast<unsigned long long>(over2),
                      differ * p, over1 * p, over2 * p, max, max_x, max_y,
                      pixels ? static_cast<double>(sum) / pixels : 0.0,
                      static_cast<unsigned long long>(a_higher),
                      static_cast<unsigned long long>(a_lower));
        return std::string(b) + ov + "}";
    }
};

/* FP_EXIT_NOINPUT when path does not exist (message printed), else -1. */
int exists(const char *path)
{
    struct stat st;
    if (path && stat(path, &st) != 0) {
        fp_cli_error("%s: cannot open: %s", path, std::strerror(errno));
        return errno == ENOENT || errno == ENOTDIR ? FP_EXIT_NOINPUT : FP_EXIT_FAILURE;
    }
    return -1;
}

} // namespace

int main(int argc, char **argv)
{
    const char *ma = nullptr, *mb = nullptr, *diff_c = nullptr, *covd = nullptr,
               *lab_c = nullptr;
    int alpha_masks = 0, scale = 16, npos = 0;
    const char *pos[2] = { nullptr, nullptr };
    const fp_opt opts[] = {
        { "--mask-a", FP_OPT_PATH, &ma, "FILE", "coverage mask of A (alpha > 127)",
          0, 0, nullptr, nullptr },
        { "--mask-b", FP_OPT_PATH, &mb, "FILE", "coverage mask of B", 0, 0, nullptr, nullptr },
        { "--alpha-masks", FP_OPT_FLAG, &alpha_masks, nullptr,
          "take coverage from A's and B's alpha", 0, 0, nullptr, nullptr },
        { "--diff", FP_OPT_PATH, &diff_c, "FILE", "write |A-B| * scale", 0, 0, nullptr, nullptr },
        { "--diff-scale", FP_OPT_INT, &scale, "S", "(default 16)", 1, 255, nullptr, nullptr },
        { "--coverage-diff", FP_OPT_PATH, &covd, "FILE",
          "red: only A covers, green: only B", 0, 0, nullptr, nullptr },
        { "--label", FP_OPT_STRING, &lab_c, "TEXT", "copied into the JSON", 0, 0,
          nullptr, nullptr },
        { nullptr, FP_OPT_FLAG, nullptr, nullptr, nullptr, 0, 0, nullptr, nullptr },
    };
    const fp_opt *tables[] = { opts, nullptr };
    fp_cli cli{};
    cli.tool = "fastphong-compare";
    cli.synopsis = "[options] A B";
    cli.about = "Difference statistics between two images of the same size.";
    cli.epilog = "Prints one JSON line of statistics (see the source's header).";
    cli.tables = tables;
    cli.positional = pos;
    cli.max_positional = 2;
    cli.npositional = &npos;
    int rc = fp_cli_parse(&cli, argc, argv);
    if (rc >= 0)
        return rc;
    if (npos != 2) {
        fp_cli_error("give two images A and B (see --help)");
        return FP_EXIT_USAGE;
    }
    if (!ma != !mb) {
        fp_cli_error("give both --mask-a and --mask-b, or neither");
        return FP_EXIT_USAGE;
    }
    if ((diff_c && (rc = fpcli::check_image_path("fastphong-compare", diff_c)) != 0) ||
        (covd && (rc = fpcli::check_image_path("fastphong-compare", covd)) != 0))
        return rc;
    for (const char *p : { pos[0], pos[1], ma, mb })
        if ((rc = exists(p)) >= 0)
            return rc;
    std::string a_path = pos[0], b_path = pos[1], ma_path = ma ? ma : "",
                mb_path = mb ? mb : "", diff_path = diff_c ? diff_c : "",
                cov_path = covd ? covd : "", label = lab_c ? lab_c : "";

    image A, B, MA, MB;
    if (!load(a_path, &A) || !load(b_path, &B))
        return 1;
    if (A.w != B.w || A.h != B.h) {
        std::fprintf(stderr, "fastphong-compare: sizes differ (%dx%d vs %dx%d)\n",
                     A.w, A.h, B.w, B.h);
        return 1;
    }
    bool masks = alpha_masks || !ma_path.empty();
    if (!ma_path.empty()) {
        if (!load(ma_path, &MA) || !load(mb_path, &MB))
            return 1;
        if (MA.w != A.w || MA.h != A.h || MB.w != A.w || MB.h != A.h) {
            std::fprintf(stderr, "fastphong-compare: mask sizes differ\n");
            return 1;
        }
    } else if (alpha_masks) {
        MA = A;
        MB = B;
    }

    const int w = A.w, h = A.h;
    const size_t n = static_cast<size_t>(w) * h;
    std::vector<uint8_t> ca(n, 1), cb(n, 1);
    if (masks)
        for (size_t i = 0; i < n; i++) {
            ca[i] = MA.rgba[4 * i + 3] > 127;
            cb[i] = MB.rgba[4 * i + 3] > 127;
        }

    stats all, both, interior;
    uint64_t cov_a = 0, cov_b = 0, only_a = 0, only_b = 0;
    std::vector<uint8_t> diff(n * 3), cov(n * 3, 0);
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            size_t i = static_cast<size_t>(y) * w + x;
            int d = 0, hi = 0, lo = 0;
            for (int c = 0; c < 3; c++) {
                int sd = static_cast<int>(A.rgba[4 * i + c]) -
                         static_cast<int>(B.rgba[4 * i + c]);
                int v = std::abs(sd);
                hi += sd > 0;
                lo += sd < 0;
                if (v > d) d = v;
                int s = v * scale;
                diff[3 * i + c] = static_cast<uint8_t>(s > 255 ? 255 : s);
            }
            all.add(d, x, y, hi, lo);
            cov_a += ca[i];
            cov_b += cb[i];
            if (ca[i] && !cb[i]) { only_a++; cov[3 * i] = 255; }
            if (!ca[i] && cb[i]) { only_b++; cov[3 * i + 1] = 255; }
            if (ca[i] && cb[i]) {
                cov[3 * i] = cov[3 * i + 1] = cov[3 * i + 2] = 64;
                both.add(d, x, y, hi, lo);
                bool in = x > 0 && y > 0 && x < w - 1 && y < h - 1;
                for (int dy = -1; in && dy <= 1; dy++)
                    for (int dx = -1; in && dx <= 1; dx++) {
                        size_t j = i + static_cast<size_t>(dy * w + dx);
                        in = ca[j] && cb[j];
                    }
                if (in)
                    interior.add(d, x, y, hi, lo);
            }
        }
    }
    if (!diff_path.empty() && !write_rgb(diff_path, w, h, diff))
        return 1;
    if (!cov_path.empty() && !write_rgb(cov_path, w, h, cov))
        return 1;

    double p = 100.0 / static_cast<double>(n);
    std::printf("{\"label\":%s, \"width\":%d, \"height\":%d, \"all\":%s",
                fpcli::json_string(label).c_str(), w, h, all.json().c_str());
    if (masks)
        std::printf(", \"both\":%s, \"interior\":%s, \"covered_a\":%llu, "
                    "\"covered_b\":%llu, \"only_a\":%llu, \"only_b\":%llu, "
                    "\"only_a_pct\":%.4f, \"only_b_pct\":%.4f",
                    both.json().c_str(), interior.json().c_str(),
                    static_cast<unsigned long long>(cov_a),
                    static_cast<unsigned long long>(cov_b),
                    static_cast<unsigned long long>(only_a),
                    static_cast<unsigned long long>(only_b),
                    only_a * p, only_b * p);
    std::printf("}\n");
    return 0;
}
