#include "cli/api_image.h"

namespace luz::cli {

Image image_of(const api::Image& rgba, bool alpha) {
    Image out(rgba.width, rgba.height);
    if (alpha) out.add_alpha();
    for (std::size_t p = 0, n = static_cast<std::size_t>(rgba.width) * rgba.height; p < n; ++p) {
        for (int c = 0; c < 3; ++c) out.rgb[p * 3 + c] = rgba.rgba[p * 4 + c];
        if (alpha) out.alpha[p] = rgba.rgba[p * 4 + 3];
    }
    return out;
}

}  // namespace luz::cli
