// Settings::crop: the pixels [x0,x1)×[y0,y1) of the full frame. The kernels render only the
// tiles that cover them (RenderSettings::region, the camera still the frame's); the reference
// renders the whole frame, which cut_region cuts. Shared with `luz render --crop`.
#pragma once

#include "image/image.h"
#include "luz/luz.h"
#include "render/renderer.h"

#include <string>

namespace luz::api {

// A UserError naming the region as `name` ("--crop", "settings.crop") when it is empty or
// leaves the width×height frame.
void check_crop(const Crop& c, int width, int height, const std::string& name);

PixelRegion region_of(const Crop& c);

// The region's pixels (and alpha) of a whole frame.
luz::Image cut_region(const luz::Image& full, const Crop& c);

}  // namespace luz::api
