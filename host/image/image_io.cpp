#include "image_io.h"

#include "util/error.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

namespace luz {

float srgb_encode(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

}  // namespace

void write_image(const std::string& path, const Image& image, bool linear_png) {
    if (path == "/dev/null") return;
    const std::string ext = lower_extension(path);
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw UserError(path, 0, "cannot write images of this type (" + OIIO::geterror() + ")");

    const bool floating = ext == ".exr" || ext == ".hdr" || ext == ".pfm";
    OIIO::ImageSpec spec(image.width, image.height, 3, floating ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    bool ok = false;
    if (!out->open(path, spec)) throw UserError(path, 0, "cannot open for writing: " + out->geterror());
    if (floating) {
        ok = out->write_image(OIIO::TypeDesc::FLOAT, image.rgb.data());
    } else {
        std::vector<std::uint8_t> bytes(image.rgb.size());
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            const float c = std::clamp(image.rgb[i], 0.0f, 1.0f);
            const float v = linear_png ? c : srgb_encode(c);
            bytes[i] = static_cast<std::uint8_t>(std::lround(255.0f * v));
        }
        ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
    }
    if (!ok || !out->close()) throw UserError(path, 0, "cannot write: " + out->geterror());
}

Image read_image(const std::string& path, bool linear) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw UserError(path, 0, "cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw UserError(path, 0, "image has no pixels");
    if (static_cast<long long>(spec.width) * spec.height > (1LL << 28))
        throw UserError(path, 0, "image is too large (" + std::to_string(spec.width) + "x" +
                                     std::to_string(spec.height) + ")");
    const int channels = spec.nchannels;
    std::vector<float> data(static_cast<std::size_t>(spec.width) * spec.height * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data()))
        throw UserError(path, 0, "cannot read image: " + in->geterror());
    const bool decode = !linear && spec.format.basetype == OIIO::TypeDesc::UINT8;
    Image image(spec.width, spec.height);
    for (std::size_t p = 0; p < static_cast<std::size_t>(spec.width) * spec.height; ++p) {
        for (int c = 0; c < 3; ++c) {
            const float v = data[p * channels + std::min(c, channels - 1)];
            image.rgb[p * 3 + c] = decode ? srgb_decode(v) : v;
        }
    }
    return image;
}

}  // namespace luz
