// The BVH the kernels traverse: parallel binned SAH (binned_builder.h) over the bounded primitives (spheres, triangles,
// cones; infinite planes stay outside), built as a binary tree and collapsed into 4-wide nodes
// whose child boxes are tested together with float4 slab arithmetic on the device.
//
// Leaves hold 1..4 primitives of ONE kind, so the kernel's leaf loop needs no per-primitive
// type switch; the kind and the position of the leaf's first primitive in that kind's array
// are packed into the child slot (kernels/shared/types.h).
#pragma once

#include "shared/types.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <vector>

namespace luz {

struct BvhPrimitive {
    glm::dvec3 lo, hi;  // bounds; the builder rounds them outwards to float
    int kind;           // LUZ_KIND_SPHERE, LUZ_KIND_TRIANGLE or LUZ_KIND_CONE
    int index;          // the primitive's index in its kind's scene array
};

struct BvhBuildOptions {
    int bins = 16;                // SAH bins per axis
    int max_leaf = LUZ_LEAF_MAX;  // primitives per leaf
    double traversal_cost = 1.0;  // SAH cost of visiting a node, relative to one intersection
    int threads = 0;              // build threads; 0: one per hardware thread (the tree is the
                                  // same for any number)
};

struct BvhStats {
    std::size_t primitives = 0;
    std::size_t nodes = 0;  // 4-wide nodes
    std::size_t leaves = 0;
    int depth = 0;          // 4-wide levels, root = 1
    double sah_cost = 0.0;  // expected node visits + intersections per ray (SAH model)
    double build_seconds = 0.0;
};

struct Bvh4 {
    std::vector<LuzBvhNode> nodes;  // nodes[0] is the root; empty when no primitives
    // Per kind: slot -> scene index. Spheres and triangles: slot = block·4 + lane, -1 for the
    // empty lanes of a leaf's block; cones: one slot per cone.
    std::array<std::vector<int>, 3> order;
    BvhStats stats;

    // Entries the device's traversal stack needs: each level pushes at most 3 siblings.
    int stack_size() const { return 3 * stats.depth + 1; }
};

Bvh4 build_bvh4(const std::vector<BvhPrimitive>& primitives, const BvhBuildOptions& options = {});

}  // namespace luz
