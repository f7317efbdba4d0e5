#include "image_io.h"

#include "image/exr_file.h"
#include "image/file_error.h"
#include "image/oiio_codec.h"
#include "image/png_file.h"
#include "image/replacing_file.h"
#include "util/error.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>

namespace luz {

namespace {

// The largest image read (256 M pixels: 3 GiB of floats).
constexpr long long kMaxReadPixels = 1LL << 28;

enum class Format { Png, Exr, OiioFloat, OiioBytes };

std::string lower_extension(const std::string& path);

Format format_of(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".png") return Format::Png;
    if (ext == ".exr") return Format::Exr;
    if (ext == ".hdr" || ext == ".pfm") return Format::OiioFloat;
    return Format::OiioBytes;
}

// The bit depth the file gets, or a UserError naming what the format takes.
int bit_depth_for(const std::string& path, const WriteOptions& options) {
    const Format f = format_of(path);
    const int asked = options.bit_depth;
    switch (f) {
        case Format::Png:
            if (asked == 0 || asked == 8 || asked == 16) return asked == 0 ? 8 : asked;
            throw UserError(path, 0, "PNG holds 8 or 16 bits per sample, not " + std::to_string(asked));
        case Format::Exr:
            if (asked == 0 || asked == 16 || asked == 32) return asked == 0 ? 32 : asked;
            throw UserError(path, 0,
                            "EXR holds 16-bit half or 32-bit float samples, not " + std::to_string(asked) + " bits");
        case Format::OiioFloat:
            if (asked == 0 || asked == 32) return 32;
            throw UserError(path, 0,
                            "this format is written as 32-bit float only, not " + std::to_string(asked) + " bits");
        case Format::OiioBytes:
            if (asked == 0 || asked == 8) return 8;
            throw UserError(path, 0, "this format is written with 8 bits per sample only (16: use .png)");
    }
    return 8;
}

// With alpha (a TIFF), RGBA: the alpha linear, as PNG's.
void write_with_oiio_as_bytes(const std::string& path, const Image& image, bool linear) {
    const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
    const std::size_t channels = image.has_alpha() ? 4 : 3;
    std::vector<std::uint8_t> bytes(pixels * channels);
    for (std::size_t p = 0; p < pixels; ++p) {
        for (std::size_t c = 0; c < 3; ++c) bytes[p * channels + c] = encode_8bit(image.rgb[p * 3 + c], linear);
        if (channels == 4) bytes[p * 4 + 3] = encode_8bit(image.alpha[p], true);
    }
    oiio_write(path, image.width, image.height, static_cast<int>(channels), false, bytes.data());
}

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

}  // namespace

bool format_holds_alpha(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".png" || ext == ".exr" || ext == ".tif" || ext == ".tiff";
}

void check_output_path(const std::string& path, const WriteOptions& options) {
    if (path == "/dev/null") return;
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw UserError(path, 0, "is a directory, not an image file");
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty() && !fs::is_directory(parent, ec))
        throw UserError(path, 0,
                        "cannot write: the folder " + parent.string() +
                            (!ec || ec == std::errc::no_such_file_or_directory ? std::string(" does not exist")
                                                                               : ": " + ec.message()));
    bit_depth_for(path, options);
}

void write_image(const std::string& path, const Image& image, const WriteOptions& options) {
    if (path == "/dev/null") return;
    check_output_path(path, options);
    const int bits = bit_depth_for(path, options);
    ReplacingFile file(path);
    try {
        switch (format_of(path)) {
            case Format::Png:
                write_png(file.temp_path(), image, bits, options.linear);
                break;
            case Format::Exr:
                write_exr(file.temp_path(), image, bits == 16);
                break;
            case Format::OiioFloat:
                if (image.has_alpha())
                    throw ImageFileError("this format cannot hold an alpha channel (PNG, EXR and TIFF can)");
                oiio_write(file.temp_path(), image.width, image.height, 3, true, image.rgb.data());
                break;
            case Format::OiioBytes:
                write_with_oiio_as_bytes(file.temp_path(), image, options.linear);
                break;
        }
    } catch (const ImageFileError& e) {
        throw UserError(path, 0, e.what());
    }
    file.commit();
}

Image read_image(const std::string& path, bool linear) {
    Image image;
    bool decode = false;
    try {
        if (has_png_signature(path)) {
            image = std::move(read_png(path, kMaxReadPixels).image);
            decode = !linear;
        } else {
            OiioContents c = oiio_read(path, kMaxReadPixels);
            image = std::move(c.image);
            decode = !linear && c.is_8bit;
        }
    } catch (const ImageFileError& e) {
        throw UserError(path, 0, e.what());
    }
    if (decode)
        for (float& v : image.rgb) v = srgb_decode(v);
    return image;
}

}  // namespace luz
