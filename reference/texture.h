// Texture lookups (scene.h, "Textures"): the colour that multiplies Ka and Kd at (u, v).
#pragma once

#include "scene/scene.h"

namespace luz::ref {

// Image: bilinear between texel centres, repeat wrapping; Checker: colour_a on even squares.
Color texture_colour(const Texture& texture, const glm::dvec2& uv);

}  // namespace luz::ref
