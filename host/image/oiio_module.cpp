// The OpenImageIO module (see oiio_module.h): the only code in Luz that touches OpenImageIO.
#include "image/oiio_module.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

int fail(const std::string& message, char* error, std::size_t size) {
    if (size > 0) {
        std::string one_line = message;
        std::replace(one_line.begin(), one_line.end(), '\n', ' ');
        std::strncpy(error, one_line.c_str(), size - 1);
        error[size - 1] = '\0';
    }
    return 1;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int luz_oiio_write_v2(const char* path, int width, int height,
                                                                        int channels, int floating, const void* pixels,
                                                                        char* error, std::size_t error_size) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return fail("cannot write images of this type (" + OIIO::geterror() + ")", error, error_size);
    const OIIO::TypeDesc type = floating ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(width, height, channels, type);
    if (channels == 4) {
        if (!out->supports("alpha")) return fail("this format cannot hold an alpha channel", error, error_size);
        spec.alpha_channel = 3;
    }
    if (!out->open(path, spec)) return fail("cannot open for writing: " + out->geterror(), error, error_size);
    if (!out->write_image(type, pixels) || !out->close())
        return fail("cannot write: " + out->geterror(), error, error_size);
    return 0;
}

extern "C" __attribute__((visibility("default"))) int luz_oiio_read_v2(const char* path, long long max_pixels,
                                                                       int* width, int* height, int* is_8bit,
                                                                       float** pixels, float** alpha, char* error,
                                                                       std::size_t error_size) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return fail("cannot read image: " + OIIO::geterror(), error, error_size);
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return fail("image has no pixels", error, error_size);
    if (static_cast<long long>(spec.width) * spec.height > max_pixels)
        return fail("image is too large (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ")",
                    error, error_size);
    const int channels = spec.nchannels;
    std::vector<float> data(static_cast<std::size_t>(spec.width) * spec.height * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data()))
        return fail("cannot read image: " + in->geterror(), error, error_size);
    const std::size_t n = static_cast<std::size_t>(spec.width) * spec.height;
    float* rgb = static_cast<float*>(std::malloc(n * 3 * sizeof(float)));
    if (!rgb) return fail("out of memory", error, error_size);
    // Grey (and grey + alpha) spreads its one channel to RGB; alpha is never colour.
    const bool grey = channels < 3;
    for (std::size_t p = 0; p < n; ++p)
        for (int c = 0; c < 3; ++c) rgb[p * 3 + c] = data[p * channels + (grey ? 0 : c)];
    *alpha = nullptr;
    if (spec.alpha_channel >= 0 && spec.alpha_channel < channels) {
        *alpha = static_cast<float*>(std::malloc(n * sizeof(float)));
        if (!*alpha) {
            std::free(rgb);
            return fail("out of memory", error, error_size);
        }
        for (std::size_t p = 0; p < n; ++p) (*alpha)[p] = data[p * channels + spec.alpha_channel];
    }
    *width = spec.width;
    *height = spec.height;
    *is_8bit = spec.format.basetype == OIIO::TypeDesc::UINT8 ? 1 : 0;
    *pixels = rgb;
    return 0;
}
