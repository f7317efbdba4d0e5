// `luz render --crop X0,Y0,X1,Y1`: the pixels [X0,X1)×[Y0,Y1) of the full frame. The kernels
// render only the tiles that cover them (RenderSettings::region, the camera the full frame's),
// the same pixels bit for bit; the reference engine renders the whole frame, which crop_image
// cuts.
#pragma once

#include "image/image.h"

#include <string>

namespace luz::cli {

struct Crop {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
};

// "X0,Y0,X1,Y1", four integers; "" when it is not that (the option's check).
bool parse_crop(const std::string& text, Crop& out);
std::string check_crop_text(const std::string& text);

// A UserError naming --crop when the region is empty or leaves the width×height frame.
void check_crop(const Crop& c, int width, int height);

Image crop_image(const Image& full, const Crop& c);

}  // namespace luz::cli
