// image.cpp — the image module: reading, writing and comparing images with
// OpenImageIO, loaded by img.c on first use (see img_plugin.h).
//
// OpenImageIO pulls in some 250 shared libraries; linked into every program
// it cost each start a third of a second and a gigabyte of address space,
// though most runs never touch an image file. As a module, only the
// processes that read or write images pay for it.
//
// Everything here is reached from C, so no exception may leave an extern "C"
// function: each entry point catches everything and turns it into a logged
// error and a false/zeroed result. Logging and allocation go through the
// host program (the functions below forward to it), so that messages reach
// log_last_error() and images are freed by the host's img_free().

#include "img_plugin.h"
#include "shadelab/log.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdarg>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <cctype>
#include <vector>

#include <sys/stat.h>

using namespace OIIO;

namespace {

// OIIO messages may span lines and end with '\n'; our log lines are single.
std::string one_line(std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s.empty() ? std::string("unknown error") : s;
}

std::string lower_ext(const char *path) {
    const char *dot = std::strrchr(path, '.');
    const char *slash = std::strrchr(path, '/');
    if (!dot || (slash && dot < slash)) return "";
    std::string e(dot);
    for (char &c : e) c = (char)std::tolower((unsigned char)c);
    return e;
}

bool valid(const img_t *img) {
    return img && img->data && img->width > 0 && img->height > 0 && img->channels >= 1 && img->channels <= 4;
}

size_t pixel_count(const img_t *img) { return (size_t)img->width * (size_t)img->height; }

// Per-pixel error = max abs channel difference. Equal values (including equal
// infinities) are 0; a NaN against anything else counts as infinitely wrong,
// so a render that produces NaNs can never pass a threshold.
void pixel_errors(const img_t *a, const img_t *b, std::vector<double> &err) {
    const size_t n = pixel_count(a), c = (size_t)a->channels;
    err.resize(n);
    for (size_t i = 0; i < n; ++i) {
        double e = 0.0;
        for (size_t k = 0; k < c; ++k) {
            const float x = a->data[i * c + k], y = b->data[i * c + k];
            if (x == y) continue;
            double d = std::fabs((double)x - (double)y);
            if (std::isnan(d)) d = INFINITY;
            e = std::max(e, d);
        }
        err[i] = e;
    }
}

ImageSpec spec_of(const img_t *img) { return ImageSpec(img->width, img->height, img->channels, TypeDesc::FLOAT); }

} // namespace

namespace {
const img_host_t *host;
} // namespace

// The module is built with hidden visibility: these bind to themselves, not
// to the host's functions of the same name.
extern "C" {

void log_msg(log_level_t level, const char *file, int line, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    host->vlog(level, file, line, fmt, ap);
    va_end(ap);
}

bool img_alloc(img_t *img, int width, int height, int channels) { return host->alloc(img, width, height, channels); }
void img_free(img_t *img) { host->free(img); }

static bool image_read(img_t *img, const char *path) {
    if (!img || !path) {
        log_error("img_read: img and path must not be NULL");
        return false;
    }
    std::memset(img, 0, sizeof *img);
    const char *hint = "(check the path; supported: .png .exr .hdr .jpg)";
    try {
        struct stat st;
        if (stat(path, &st) != 0) {
            log_error("%s: cannot read image: no such file %s", path, hint);
            return false;
        }
        if (!S_ISREG(st.st_mode)) {
            log_error("%s: cannot read image: not a regular file %s", path, hint);
            return false;
        }
        // Keep straight (unassociated) alpha as stored: by default OIIO
        // premultiplies PNG colour by alpha on read, which would change values.
        ImageSpec config;
        config.attribute("oiio:UnassociatedAlpha", 1);
        auto in = ImageInput::open(path, &config);
        if (!in) {
            log_error("%s: cannot read image: %s %s", path, one_line(OIIO::geterror()).c_str(), hint);
            return false;
        }
        const ImageSpec &spec = in->spec();
        if (spec.depth > 1) {
            log_error("%s: cannot read image: volume images are not supported %s", path, hint);
            return false;
        }
        // More than four channels (e.g. EXR AOVs): keep the first four, which
        // OIIO orders R, G, B, A.
        const int channels = std::min(spec.nchannels, 4);
        img_t tmp = {0, 0, 0, nullptr};
        if (!img_alloc(&tmp, spec.width, spec.height, channels)) return false;
        if (!in->read_image(0, 0, 0, channels, TypeDesc::FLOAT, tmp.data) || in->has_error()) {
            log_error("%s: cannot read image: %s (the file may be truncated or corrupt)", path,
                      one_line(in->geterror()).c_str());
            img_free(&tmp);
            return false;
        }
        in->close();
        *img = tmp;
        return true;
    } catch (const std::exception &e) {
        log_error("%s: cannot read image: %s %s", path, e.what(), hint);
    } catch (...) {
        log_error("%s: cannot read image: unexpected exception %s", path, hint);
    }
    img_free(img);
    return false;
}

static bool image_write(const img_t *img, const char *path) {
    if (!path || !valid(img)) {
        log_error("%s: cannot write image: the image is empty or invalid (fill it with "
                  "img_alloc/img_read first)",
                  path ? path : "(null path)");
        return false;
    }
    try {
        const std::string ext = lower_ext(path);
        const bool png = ext == ".png", exr = ext == ".exr", hdr = ext == ".hdr";
        if (!png && !exr && !hdr) {
            log_error("%s: cannot write image: unsupported extension \"%s\" (use .png, .exr "
                      "or .hdr)",
                      path, ext.c_str());
            return false;
        }
        const size_t n = pixel_count(img);
        const int c = img->channels;
        ImageSpec spec = spec_of(img);
        std::vector<float> px(img->data, img->data + n * (size_t)c);
        if (png) {
            // Display values are written as they are: clamp (NaN -> 0) and let
            // OIIO quantise to 8 bits with rounding. Unassociated alpha stops
            // OIIO from dividing colour by alpha on the way out.
            for (float &v : px) v = std::isnan(v) ? 0.0f : std::min(1.0f, std::max(0.0f, v));
            spec.set_format(TypeDesc::UINT8);
            spec.attribute("oiio:UnassociatedAlpha", 1);
            spec.attribute("oiio:ColorSpace", "sRGB");
        } else if (hdr && c != 3) {
            // Radiance HDR stores RGB only: grey is replicated, alpha dropped.
            if (c == 4 || c == 2)
                log_warn("%s: .hdr has no alpha channel; alpha is dropped (write .exr to "
                         "keep it)",
                         path);
            std::vector<float> rgb(n * 3);
            for (size_t i = 0; i < n; ++i)
                for (int k = 0; k < 3; ++k) rgb[i * 3 + (size_t)k] = px[i * (size_t)c + (size_t)(c >= 3 ? k : 0)];
            px.swap(rgb);
            spec = ImageSpec(img->width, img->height, 3, TypeDesc::FLOAT);
        }
        // EXR keeps full 32-bit float so that a write/read round trip is exact.
        auto out = ImageOutput::create(path);
        if (!out) {
            log_error("%s: cannot write image: %s", path, one_line(OIIO::geterror()).c_str());
            return false;
        }
        if (!out->open(path, spec)) {
            log_error("%s: cannot write image: %s (check that the directory exists and is "
                      "writable; img_write creates no directories)",
                      path, one_line(out->geterror()).c_str());
            return false;
        }
        if (!out->write_image(TypeDesc::FLOAT, px.data()) || !out->close()) {
            log_error("%s: cannot write image: %s (disk full or no permission?)", path,
                      one_line(out->geterror()).c_str());
            return false;
        }
        return true;
    } catch (const std::exception &e) {
        log_error("%s: cannot write image: %s", path, e.what());
    } catch (...) {
        log_error("%s: cannot write image: unexpected exception", path);
    }
    return false;
}

static img_compare_t image_compare(const img_t *a, const img_t *b, double threshold, double percentile) {
    img_compare_t r;
    std::memset(&r, 0, sizeof r);
    if (!valid(a) || !valid(b) || a->width != b->width || a->height != b->height || a->channels != b->channels) {
        log_error("img_compare: images differ in size or channels (%dx%dx%d vs %dx%dx%d); "
                  "render at the reference's size and channel count",
                  a ? a->width : 0, a ? a->height : 0, a ? a->channels : 0, b ? b->width : 0, b ? b->height : 0,
                  b ? b->channels : 0);
        return r;
    }
    try {
        std::vector<double> err;
        pixel_errors(a, b, err);
        const size_t n = err.size();
        double sum = 0.0;
        size_t over = 0;
        for (double e : err) {
            sum += e;
            over += e > threshold;
        }
        // OIIO's compare gives the max abs channel difference over the image,
        // which is exactly the largest per-pixel error for finite data. Its
        // meanerror averages over channels, not pixels, so the mean documented
        // in img.h comes from our own per-pixel pass.
        const ImageSpec spec = spec_of(a);
        ImageBuf A(spec, a->data), B(spec, b->data);
        ImageBufAlgo::CompareResults cr = ImageBufAlgo::compare(A, B, (float)threshold, 0.0f);
        double max_err = *std::max_element(err.begin(), err.end());
        if (!cr.error && std::isfinite(max_err)) max_err = cr.maxerror;

        // Nearest-rank percentile: the smallest error that at least p% of the
        // pixels do not exceed.
        double p = std::min(100.0, std::max(0.0, std::isnan(percentile) ? 100.0 : percentile));
        size_t rank = (size_t)std::ceil(p / 100.0 * (double)n);
        size_t k = rank == 0 ? 0 : std::min(rank - 1, n - 1);
        std::nth_element(err.begin(), err.begin() + (ptrdiff_t)k, err.end());

        r.ok = true;
        r.mean_error = sum / (double)n;
        r.max_error = max_err;
        r.p_error = err[k];
        r.fraction_over = (double)over / (double)n;
    } catch (const std::exception &e) {
        log_error("img_compare: %s", e.what());
        std::memset(&r, 0, sizeof r);
    } catch (...) {
        log_error("img_compare: unexpected exception");
        std::memset(&r, 0, sizeof r);
    }
    return r;
}

__attribute__((visibility("default"))) const img_plugin_t *shadelab_image_plugin(const img_host_t *h) {
    static const img_plugin_t plugin = {IMG_PLUGIN_VERSION, image_read, image_write, image_compare};
    host = h;
    return &plugin;
}

} // extern "C"
