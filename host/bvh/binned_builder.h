// The binary binned-SAH build behind build_bvh4 (bvh4.cpp collapses its tree into 4-wide nodes),
// on the host's threads.
//
// Deterministic: the tree depends on the primitives alone, never on the thread count or on
// which thread finished first. Each node's split is computed from its range of primitives in
// one fixed order; threads only (a) bin a large range in chunks, whose bins merge by min, max,
// sum and or — exact and order-free operations — and (b) build the two subtrees of a node at
// the same time, each into its own part of the array and its own nodes.
#pragma once

#include "bvh/bvh4.h"
#include "bvh/float_box.h"

#include <memory>
#include <vector>

namespace luz::bvh {

struct BuildNode {
    FloatBox box;
    double area = 0.0;  // of box (the collapse compares it often)
    std::unique_ptr<BuildNode> left, right;
    int first = 0, count = 0;  // a leaf: its range of the permuted primitive list
    bool leaf() const { return !left; }
};

struct BinaryTree {
    std::unique_ptr<BuildNode> root;  // null when there are no primitives
    std::vector<PrimRef> prims;       // permuted: leaves are ranges of it
};

// `threads` <= 0: one per hardware thread.
BinaryTree build_binary(const std::vector<BvhPrimitive>& primitives, const BvhBuildOptions& options);

}  // namespace luz::bvh
