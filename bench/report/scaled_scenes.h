// The report's self-intersection test scene: spheres and meshes (a floor quad and a flat-shaded
// icosphere) lit by a point light, at a given scale and translation, so that the ray-origin
// offset methods can be compared where fixed epsilons fail (tiny, huge and far-from-origin
// scenes). Also the shadow-mask variant whose pixels are lit (> 0) exactly where the eye hit's
// shadow ray reaches the light, for counting acne and leaks.
#pragma once

#include "scene/scene.h"

#include <string>
#include <vector>

namespace luz::report {

struct Placement {
    std::string name;  // "scale 1e-4", "translated 1e5", ...
    double scale = 1.0;
    glm::dvec3 translate{0.0};
};

// Scales 1e-4, 1, 1e4, 1e6, and scale 1 translated by 1e5 on every axis.
std::vector<Placement> standard_placements();

Scene offset_test_scene(const Placement& p, int width, int height);

// Every material white and diffuse (Kd = 1, no Ka, Ks, Kr, Kt), no ambient, no background,
// depth 1: a pixel is > 0 exactly where its eye hit sees a light.
Scene shadow_mask_scene(const Scene& scene);

}  // namespace luz::report
