// What a scene uses, computed in one place: the kernels are compiled with exactly these
// features (host/render/build_options.cpp turns them into -D switches) and `luz info` prints them.
#pragma once

#include "scene.h"

#include <cstddef>
#include <string>
#include <vector>

namespace luz {

struct SceneFeatures {
    // counts
    std::size_t spheres = 0, planes = 0, cones = 0, triangles = 0, meshes = 0;
    std::size_t point_lights = 0, directional_lights = 0, rectangle_lights = 0, sphere_lights = 0;
    std::size_t materials = 0, textures = 0;

    // lighting
    bool phong = false, blinn = false;  // specular models in use (with Ks > 0)
    bool attenuation = false;           // some light has f(d) != 1
    // rays
    bool reflection = false;            // some material spawns a mirror ray
    bool refraction = false;            // some material refracts (Snell)
    bool interpolated = false, filtered = false, mask = false;  // transparency modes in use
    bool transparent_shadows = false;   // some occluder lets light through (and !opaque_shadows)
    bool cutoff = false;                // secondary rays below a weight are not traced
    // surfaces
    bool flat = false, gouraud = false, smooth = false;  // triangle shading modes in use
    bool image_textures = false, checker_textures = false;
    bool spd_combine = false;           // some material uses the SPD's additive weights

    PixelSampling sampling = PixelSampling::Centre;
    int max_depth = 1;
    int max_branching = 0;    // secondary rays one hit can spawn (0, 1 or 2)
    int ray_stack_depth = 1;  // entries the explicit ray stack needs: 1 + (depth-1)·(branching-1)

    std::size_t lights() const { return point_lights + directional_lights + rectangle_lights + sphere_lights; }
    bool area_lights() const { return rectangle_lights + sphere_lights > 0; }
    bool straight_transmission() const { return interpolated || filtered; }

    // One line per feature group, for `luz info` and `--verbose`.
    std::vector<std::string> describe() const;
};

SceneFeatures analyse_features(const Scene& scene);

}  // namespace luz
