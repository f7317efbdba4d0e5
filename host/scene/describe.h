// What `luz info` prints about a scene (the feature analysis, features.h, adds the rest).
#pragma once

#include "scene.h"

#include <string>
#include <vector>

namespace luz {

// One line each: source, camera and resolution, objects by kind, triangles, lights by kind,
// materials, textures, ray-tree settings, and the number of loader warnings.
std::vector<std::string> describe_scene(const Scene& scene);

// The bytes the scene's arrays hold on the host (capacities: what was allocated).
std::size_t scene_host_bytes(const Scene& scene);

}  // namespace luz
