// `luz render --crop X0,Y0,X1,Y1`: the pixels [X0,X1)×[Y0,Y1) of the full frame, rendered as
// api::Settings::crop renders them (host/api/crop.h): the kernels only the tiles that cover
// them, the same pixels bit for bit; the reference engine the whole frame, then cut.
#pragma once

#include "luz/luz.h"

#include <string>

namespace luz::cli {

// "X0,Y0,X1,Y1", four integers; "" when it is not that (the option's check).
bool parse_crop(const std::string& text, api::Crop& out);
std::string check_crop_text(const std::string& text);

// A UserError naming --crop when the region is empty or leaves the width×height frame.
void check_crop(const api::Crop& c, int width, int height);

}  // namespace luz::cli
