// extern "C" shim over OpenImageIO 2.4 (see image_io.h). No exception may
// cross into C: every entry point catches everything.
#include "image_io.h"

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <string>

namespace {

void set_err(char *err, size_t errn, const std::string &msg) {
    if (!err || errn == 0)
        return;
    std::snprintf(err, errn, "%s", msg.c_str());
}

// OIIO keeps per-object and per-thread error queues; always drain them so
// no stale message is reported later (or printed by OIIO at exit).
std::string take_global_error() { return OIIO::geterror(); }

// OIIO messages may span lines ("Read error...\nPNG library error"): make
// them one line, joined by "; ", for our one-line diagnostics.
std::string or_default(const std::string &raw, const char *fallback) {
    std::string msg;
    bool pending_sep = false;
    for (char c : raw) {
        if (c == '\n' || c == '\r') {
            pending_sep = !msg.empty();
            continue;
        }
        if (pending_sep) {
            msg += "; ";
            pending_sep = false;
        }
        msg += c;
    }
    while (!msg.empty() && msg.back() == ' ')
        msg.pop_back();
    return msg.empty() ? std::string(fallback) : msg;
}

bool read_u8(const char *path, unsigned char **pixels, int *w, int *h, int *channels,
             std::string &msg) {
    if (!path || !*path) {
        msg = "no input path";
        return false;
    }
    // Keep alpha as the file stores it (PNG, TGA, ... are unassociated);
    // by default OIIO premultiplies on read.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(std::string(path), &config);
    if (!in) {
        msg = std::string("cannot read ") + path + ": " +
              or_default(take_global_error(), "not an image OIIO can read");
        return false;
    }
    const OIIO::ImageSpec &spec = in->spec();
    if (spec.deep) {
        msg = std::string("cannot read ") + path + ": deep images are not supported";
        in->close();
        return false;
    }
    if (spec.width <= 0 || spec.height <= 0 || spec.depth > 1 || spec.nchannels <= 0) {
        msg = std::string("cannot read ") + path + ": unsupported image shape " +
              std::to_string(spec.width) + "x" + std::to_string(spec.height) + "x" +
              std::to_string(spec.depth) + ", " + std::to_string(spec.nchannels) +
              " channels";
        in->close();
        return false;
    }
    int nch = spec.nchannels < 4 ? spec.nchannels : 4;
    size_t sw = (size_t)spec.width, sh = (size_t)spec.height;
    if (sw > std::numeric_limits<size_t>::max() / sh / (size_t)nch) {
        msg = std::string("cannot read ") + path + ": image too large";
        in->close();
        return false;
    }
    size_t bytes = sw * sh * (size_t)nch;
    // Owned until success, so an exception from read_image cannot leak it.
    std::unique_ptr<unsigned char, void (*)(void *)> buf(
        static_cast<unsigned char *>(std::malloc(bytes)), std::free);
    if (!buf) {
        msg = std::string("cannot read ") + path + ": out of memory";
        in->close();
        return false;
    }
    // Subimage 0, MIP level 0, channels [0, nch), converted to uint8 with
    // contiguous strides, rows top to bottom (OIIO's native order).
    if (!in->read_image(0, 0, 0, nch, OIIO::TypeDesc::UINT8, buf.get())) {
        msg = std::string("cannot read ") + path + ": " +
              or_default(in->geterror(), "read failed");
        in->close();
        return false;
    }
    in->close();
    (void)in->geterror();  // drain warnings, if any
    *pixels = buf.release();
    *w = spec.width;
    *h = spec.height;
    *channels = nch;
    return true;
}

}  // namespace

// The one symbol the library exports (image_library.c opens it).
extern "C" __attribute__((visibility("default"))) bool image_read_u8(const char *path, unsigned char **pixels, int *w, int *h,
                              int *channels, char *err, size_t errn) {
    if (!pixels || !w || !h || !channels) {
        set_err(err, errn, "image read: NULL output argument");
        return false;
    }
    *pixels = nullptr;
    *w = *h = *channels = 0;
    std::string msg;
    bool ok = false;
    try {
        ok = read_u8(path, pixels, w, h, channels, msg);
    } catch (const std::exception &e) {
        msg = std::string("image read: exception: ") + e.what();
        ok = false;
    } catch (...) {
        msg = "image read: unknown exception";
        ok = false;
    }
    if (!ok) {
        *pixels = nullptr;
        *w = *h = *channels = 0;
        try {
            (void)OIIO::geterror();
        } catch (...) {
        }
        set_err(err, errn, msg);
    }
    return ok;
}
