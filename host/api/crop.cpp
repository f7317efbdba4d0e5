#include "api/crop.h"

#include "util/error.h"

#include <algorithm>

namespace luz::api {

void check_crop(const Crop& c, int width, int height, const std::string& name) {
    const std::string region =
        std::to_string(c.x0) + "," + std::to_string(c.y0) + "," + std::to_string(c.x1) + "," + std::to_string(c.y1);
    if (c.x1 <= c.x0 || c.y1 <= c.y0)
        throw UserError(name + ": the region " + region + " is empty (X1 must exceed X0 and Y1 exceed Y0)");
    if (c.x0 < 0 || c.y0 < 0 || c.x1 > width || c.y1 > height)
        throw UserError(name + ": the region " + region + " leaves the " + std::to_string(width) + "x" +
                        std::to_string(height) + " frame");
}

PixelRegion region_of(const Crop& c) { return PixelRegion{c.x0, c.y0, c.x1, c.y1}; }

luz::Image cut_region(const luz::Image& full, const Crop& c) {
    luz::Image out(c.x1 - c.x0, c.y1 - c.y0);
    if (full.has_alpha()) out.add_alpha();
    for (int y = c.y0; y < c.y1; ++y) {
        std::copy(full.pixel(c.x0, y), full.pixel(c.x0, y) + 3 * out.width, out.pixel(0, y - c.y0));
        if (full.has_alpha())
            std::copy_n(&full.alpha[static_cast<std::size_t>(y) * full.width + c.x0], out.width,
                        &out.alpha[static_cast<std::size_t>(y - c.y0) * out.width]);
    }
    return out;
}

}  // namespace luz::api
