// The API's RGBA image (luz::api::Image) as the image writers take it (host/image): RGB, and
// the alpha channel only when the render asked for one (--alpha), so that a PNG stays RGB.
#pragma once

#include "image/image.h"
#include "luz/luz.h"

namespace luz::cli {

Image image_of(const api::Image& rgba, bool alpha);

}  // namespace luz::cli
