// The upload form of a Scene: float arrays in the layouts of kernels/shared/types.h, with the
// BVH built and the primitives in its leaf order, the material weights resolved, and the maps
// back to scene order that the cross-checks need.
#pragma once

#include "bvh/bvh4.h"
#include "scene/scene.h"
#include "shared/scene_arrays.h"
#include "shared/types.h"

#include <array>
#include <vector>

namespace luz {

struct DeviceScene {
    LuzGlobals globals{};
    // The scene arrays of kernels/shared/scene_arrays.h, by the same names.
#define LUZ_SCENE_ARRAY(type, name, what) std::vector<type> name;
    LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY)
#undef LUZ_SCENE_ARRAY

    // Slot -> scene index, per kind (triangles: over all meshes, flattened); -1 for an empty lane
    // of a block. Kernel primitive ids carry slots (shared/types.h).
    std::array<std::vector<int>, 3> order;
    BvhStats bvh;
    int bvh_stack = 1;  // entries the traversal stack needs

    // One slot's primitive, read back from its block (tests, benchmarks): xyz centre, w radius.
    float4 sphere(std::size_t slot) const;
    LuzTriangle triangle(std::size_t slot) const;
    std::size_t sphere_slots() const { return 4 * spheres.size(); }
    std::size_t triangle_slots() const { return 4 * triangles.size(); }

    std::size_t device_bytes() const;  // what the upload occupies on the device
    std::size_t host_bytes() const;    // what these arrays occupy on the host

    // Frees the arrays once they are uploaded (a large scene's layout is twice its Scene's
    // host memory); the globals, the BVH's figures and device_bytes() stay. Slots cannot be read
    // back after it (the tests that do keep their KernelRenderer's layout: only DeviceSet
    // releases it).
    void release_arrays();
    bool released() const { return released_bytes_ != 0; }

private:
    std::size_t released_bytes_ = 0;  // device_bytes() when released
};

// The device material for a scene material: the combination table of scene.h as weights.
LuzMaterial device_material(const Material& m, const Scene& scene);

// The LUZ_SAMPLING_* of a pixel sampling mode (LuzGlobals::sampling and the LUZ_SAMPLING build
// option).
int device_sampling(PixelSampling sampling);

DeviceScene make_device_scene(const Scene& scene);

// Camera and scene-wide values (also used alone when only the resolution changes).
LuzGlobals make_globals(const Scene& scene);

}  // namespace luz
