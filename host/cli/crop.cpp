#include "cli/crop.h"

#include "util/error.h"

#include <algorithm>
#include <cstdio>

namespace luz::cli {

bool parse_crop(const std::string& text, Crop& out) {
    int v[4];
    int consumed = 0;
    if (std::sscanf(text.c_str(), "%d,%d,%d,%d%n", &v[0], &v[1], &v[2], &v[3], &consumed) != 4 ||
        consumed != static_cast<int>(text.size()))
        return false;
    out = {v[0], v[1], v[2], v[3]};
    return true;
}

std::string check_crop_text(const std::string& text) {
    Crop c;
    return parse_crop(text, c) ? std::string() : "expected X0,Y0,X1,Y1 (four integers), not '" + text + "'";
}

void check_crop(const Crop& c, int width, int height) {
    const std::string region = std::to_string(c.x0) + "," + std::to_string(c.y0) + "," + std::to_string(c.x1) + "," +
                               std::to_string(c.y1);
    if (c.empty()) throw UserError("--crop: the region " + region + " is empty (X1 must exceed X0 and Y1 exceed Y0)");
    if (c.x0 < 0 || c.y0 < 0 || c.x1 > width || c.y1 > height)
        throw UserError("--crop: the region " + region + " leaves the " + std::to_string(width) + "x" + std::to_string(height) +
                        " frame");
}

Image crop_image(const Image& full, const Crop& c) {
    Image out(c.x1 - c.x0, c.y1 - c.y0);
    if (full.has_alpha()) out.add_alpha();
    for (int y = c.y0; y < c.y1; ++y) {
        std::copy(full.pixel(c.x0, y), full.pixel(c.x0, y) + 3 * out.width, out.pixel(0, y - c.y0));
        if (full.has_alpha())
            std::copy_n(&full.alpha[static_cast<std::size_t>(y) * full.width + c.x0], out.width,
                        &out.alpha[static_cast<std::size_t>(y - c.y0) * out.width]);
    }
    return out;
}

}  // namespace luz::cli
