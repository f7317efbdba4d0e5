// What a scene holds, as `luz info` prints it: its description, the features the kernels are
// specialised for, the BVH and the memory it takes, and the kernels' build options. Part of the
// C++ API (include/luz/luz.h includes it); the wording of the text lines is not part of the API.
#pragma once

#include "luz/luz.h"

#include <cstdint>
#include <string>
#include <vector>

namespace luz::api {

struct SceneInfo {
    std::vector<std::string> description;  // camera, objects, triangles, lights, materials, ... one line each
    std::vector<std::string> features;     // the feature analysis the kernels are built for, one line each
    std::size_t primitives = 0;            // spheres, triangles, cones and planes stored
    std::size_t bvh_nodes = 0, bvh_leaves = 0;
    int bvh_depth = 0;
    double bvh_sah_cost = 0, bvh_seconds = 0;
    std::uint64_t device_bytes = 0;       // the scene's upload on a device
    std::uint64_t host_scene_bytes = 0;   // the loaded scene on the host
    std::uint64_t host_layout_bytes = 0;  // the device layout a renderer keeps beside it
    // What the kernels' compiler gets for this scene on any device (a device adds its own, e.g.
    // -DLUZ_FP64=1 with cl_khr_fp64: Renderer's Preparation::build_options).
    std::string build_options;
};

// Analyses the scene and builds its BVH and device layout (no device needed).
LUZ_API SceneInfo info(const Scene& scene);

}  // namespace luz::api
