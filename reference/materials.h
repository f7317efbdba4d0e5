// The material rules of scene.h that do not depend on geometry: how a hit combines its rays,
// what an occluder lets through, and the mask (screen-door) pattern.
#pragma once

#include "scene/scene.h"

namespace luz::ref {

// I = local·I_local + mirror·I_mirror + transmitted·I_transmitted (scene.h's table).
struct Combination {
    Color local{1.0};
    Color mirror{0.0};
    Color transmitted{0.0};
    bool refracts = false;  // the transmitted ray bends (Snell) rather than going straight on
};
Combination combination(const Material& m);

// The share of light one crossing of this surface lets through a shadow ray: 0 for an opaque
// surface (and for every surface under Scene::opaque_shadows), kt for Interpolated and
// Refractive, kt·Ot for Filtered. A Mask surface is opaque where it is drawn.
Color shadow_filter(const Material& m, bool opaque_shadows);

// Whether the mask pattern drops this material's surface from the rays of eye sample (x, y):
//   (bayer4[y mod 4][x mod 4] + 0.5)/16 < kt
bool mask_drops(const Material& m, int x, int y);

bool any_positive(const Color& c);

}  // namespace luz::ref
