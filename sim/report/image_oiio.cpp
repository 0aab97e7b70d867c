// image_oiio.cpp — the only C++ in pnsim: image files through the
// OpenImageIO 2.4 C++ API behind the extern "C" interface of image.h.
// Every exception stops here; errors become one "pnsim: cannot ..." line.
#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include <sys/stat.h>

extern "C" {
#include "util/afile.h"
#include "util/err.h"
#include "report/image.h"
}

namespace {

using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

// OIIO messages may span lines and name our temporary file: make them one
// line that names the file the user asked for.
std::string one_line(std::string s, const char *tmp, const char *path)
{
    if (tmp && *tmp) {
        const std::string t(tmp);
        for (size_t p; (p = s.find(t)) != std::string::npos;) s.replace(p, t.size(), path);
    }
    for (char &c : s)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s.empty() ? std::string("unknown OpenImageIO error") : s;
}

// tmp: the temporary this writer claimed and must discard, or nullptr.
int fail_write(const char *path, const char *tmp, const std::string &why, const char *written = nullptr)
{
    const char *shown = afile_shown(path);
    err_msg("cannot write %s: %s", shown, one_line(why, written ? written : tmp, shown).c_str());
    if (tmp && *tmp) afile_discard(tmp);
    return PN_EXIT_USAGE;
}

int fail_read(const char *path, const std::string &why)
{
    err_msg("cannot read %s: %s", path, one_line(why, nullptr, path).c_str());
    return PN_EXIT_USAGE;
}

bool dims_ok(int w, int h) { return w >= 1 && h >= 1 && w <= IMAGE_MAX_DIM && h <= IMAGE_MAX_DIM; }

// Writes spec + pixels (in format fmt, the file format from path) to
// target; false with the reason in why.
bool put(const char *path, const char *target, const ImageSpec &spec, TypeDesc fmt, const void *px,
         std::string &why)
{
    std::unique_ptr<ImageOutput> out = ImageOutput::create(path);
    if (!out) { why = OIIO::geterror(); return false; }
    if (!out->open(target, spec)) { why = out->geterror(); return false; }
    bool ok = out->write_image(fmt, px);
    if (!ok) why = out->geterror();
    if (!out->close() && ok) { why = out->geterror(); ok = false; }
    return ok;
}

// Writes to a temporary beside path, then renames; a path that is itself
// a live temporary (outset.h) is written in place, and messages name its
// destination.
int write_any(const char *path, const ImageSpec &spec, TypeDesc fmt, const void *px)
{
    char tmp[AFILE_PATH_MAX];
    const bool in_place = afile_dest(path) != nullptr;
    if (!in_place && afile_claim(path, tmp, sizeof tmp)) return PN_EXIT_USAGE;
    const char *target = in_place ? path : tmp;
    std::string why;
    bool ok = false;
    try {
        ok = put(path, target, spec, fmt, px, why);
    } catch (const std::exception &e) {
        why = e.what();
    } catch (...) {
        why = "unexpected exception";
    }
    if (!ok) return fail_write(path, in_place ? nullptr : tmp, why, target);
    if (in_place) return 0;
    return afile_rename(tmp, path) ? PN_EXIT_USAGE : 0;
}

// Opens path and reads subimage 0, all channels, as float into *px
// (malloc'd; freed here on failure).
int read_all(const char *path, ImageSpec &spec, float **px)
{
    *px = nullptr;
    struct stat sb;
    if (stat(path, &sb) != 0) return fail_read(path, std::strerror(errno));
    if (S_ISDIR(sb.st_mode)) return fail_read(path, std::strerror(EISDIR));
    FILE *probe = std::fopen(path, "rb");
    if (!probe) return fail_read(path, std::strerror(errno));
    std::fclose(probe);
    std::unique_ptr<ImageInput> in = ImageInput::open(path);
    if (!in) return fail_read(path, OIIO::geterror());
    spec = in->spec();
    if (spec.depth != 1) return fail_read(path, "volume images are not supported");
    if (!dims_ok(spec.width, spec.height))
        return fail_read(path, "image size " + std::to_string(spec.width) + "x" +
                                   std::to_string(spec.height) + " out of range");
    if (spec.nchannels < 1 || spec.nchannels > IMAGE_MAX_CH)
        return fail_read(path, std::to_string(spec.nchannels) + " channels (at most " +
                                   std::to_string(IMAGE_MAX_CH) + " supported)");
    const size_t n = (size_t)spec.width * (size_t)spec.height * (size_t)spec.nchannels;
    float *buf = (float *)std::malloc(n * sizeof(float));
    if (!buf) return fail_read(path, "out of memory");
    if (!in->read_image(0, 0, 0, spec.nchannels, TypeDesc::FLOAT, buf)) {
        std::free(buf);
        return fail_read(path, in->geterror());
    }
    in->close();
    *px = buf;
    return 0;
}

// The provenance attributes (image.h).
void put_meta(ImageSpec &spec, const image_meta *meta)
{
    if (!meta) return;
    for (int i = 0; i < meta->n; i++) spec.attribute(meta->name[i], meta->value[i]);
}

} // namespace

extern "C" int image_write_png8(const char *path, int w, int h, const unsigned char *rgb)
{
    return image_write_png8_meta(path, w, h, rgb, nullptr);
}

extern "C" int image_write_exr(const char *path, int w, int h, int nch, const char *const *names,
                               const float *pixels)
{
    return image_write_exr_meta(path, w, h, nch, names, pixels, nullptr);
}

extern "C" int image_write_png8_meta(const char *path, int w, int h, const unsigned char *rgb, const image_meta *meta)
{
    try {
        if (!dims_ok(w, h)) return fail_write(path, nullptr, "image size out of range");
        ImageSpec spec(w, h, 3, TypeDesc::UINT8);
        put_meta(spec, meta);
        return write_any(path, spec, TypeDesc::UINT8, rgb);
    } catch (const std::exception &e) {
        return fail_write(path, nullptr, e.what());
    } catch (...) {
        return fail_write(path, nullptr, "unexpected exception");
    }
}

extern "C" int image_write_exr_meta(const char *path, int w, int h, int nch, const char *const *names,
                                    const float *pixels, const image_meta *meta)
{
    try {
        if (!dims_ok(w, h)) return fail_write(path, nullptr, "image size out of range");
        if (nch < 1 || nch > IMAGE_MAX_CH) return fail_write(path, nullptr, "bad channel count");
        ImageSpec spec(w, h, nch, TypeDesc::FLOAT);
        spec.channelnames.clear();
        spec.alpha_channel = -1; // no channel gets special treatment
        spec.z_channel = -1;
        for (int c = 0; c < nch; c++) {
            const char *n = names[c];
            if (!n || !*n || std::strlen(n) >= IMAGE_CHNAME_MAX)
                return fail_write(path, nullptr, "bad channel name");
            for (int d = 0; d < c; d++)
                if (!std::strcmp(names[d], n))
                    return fail_write(path, nullptr, std::string("channel ") + n + " given twice");
            spec.channelnames.emplace_back(n);
        }
        /* OpenEXR output stamps the current time (capDate) unless a
         * DateTime is given; an empty one writes no date at all, so the
         * files stay deterministic without a made-up one. */
        spec.attribute("DateTime", "");
        put_meta(spec, meta);
        return write_any(path, spec, TypeDesc::FLOAT, pixels);
    } catch (const std::exception &e) {
        return fail_write(path, nullptr, e.what());
    } catch (...) {
        return fail_write(path, nullptr, "unexpected exception");
    }
}

extern "C" int image_read_exr(const char *path, image_f *img)
{
    std::memset(img, 0, sizeof *img);
    try {
        ImageSpec spec;
        float *px;
        if (int rc = read_all(path, spec, &px)) return rc;
        for (int c = 0; c < spec.nchannels; c++) {
            std::string n = c < (int)spec.channelnames.size() ? spec.channelnames[c] : std::string();
            if (n.empty() || n.size() >= IMAGE_CHNAME_MAX) {
                std::free(px);
                std::memset(img, 0, sizeof *img);
                return fail_read(path, "channel " + std::to_string(c) + " has no usable name");
            }
            std::memcpy(img->names[c], n.c_str(), n.size() + 1);
        }
        img->w = spec.width;
        img->h = spec.height;
        img->nch = spec.nchannels;
        img->px = px;
        return 0;
    } catch (const std::exception &e) {
        return fail_read(path, e.what());
    } catch (...) {
        return fail_read(path, "unexpected exception");
    }
}

extern "C" int image_read_rgb_float(const char *path, int *w, int *h, float **rgb)
{
    *rgb = nullptr;
    try {
        ImageSpec spec;
        float *px;
        if (int rc = read_all(path, spec, &px)) return rc;
        std::unique_ptr<float, void (*)(void *)> own(px, std::free);
        const int nch = spec.nchannels;
        int src[3];
        if (nch < 3) {
            src[0] = src[1] = src[2] = 0; // grey (with or without alpha)
        } else {
            // Prefer channels named R, G, B wherever they are; else the first three.
            const char *want[3] = {"R", "G", "B"};
            for (int k = 0; k < 3; k++) {
                src[k] = k;
                for (int c = 0; c < nch && c < (int)spec.channelnames.size(); c++)
                    if (spec.channelnames[c] == want[k]) src[k] = c;
            }
        }
        const size_t n = (size_t)spec.width * (size_t)spec.height;
        float *out = (float *)std::malloc(n * 3 * sizeof(float));
        if (!out) return fail_read(path, "out of memory");
        for (size_t i = 0; i < n; i++)
            for (int k = 0; k < 3; k++) out[i * 3 + k] = px[i * nch + src[k]];
        *w = spec.width;
        *h = spec.height;
        *rgb = out;
        return 0;
    } catch (const std::exception &e) {
        return fail_read(path, e.what());
    } catch (...) {
        return fail_read(path, "unexpected exception");
    }
}

extern "C" int image_channel(const image_f *img, const char *name)
{
    for (int c = 0; c < img->nch; c++)
        if (!std::strcmp(img->names[c], name)) return c;
    return -1;
}

extern "C" void image_free(image_f *img)
{
    std::free(img->px);
    std::memset(img, 0, sizeof *img);
}
