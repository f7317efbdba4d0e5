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
#include "util/large_memory.h"

#include <algorithm>
#include <memory>
#include <vector>

namespace luz::bvh {

struct BuildNode {
    FloatBox box;
    double area = 0.0;  // of box (the collapse compares it often)
    BuildNode *left = nullptr, *right = nullptr;  // owned by the tree's arenas
    int first = 0, count = 0;  // its range of the permuted primitive list (a leaf's are its primitives)
    bool leaf() const { return !left; }
};

// The nodes of one build thread, in chunks: a node is a pointer bump, not a malloc, and the
// tree is freed chunk by chunk (millions of nodes freed one by one took longer than the collapse).
// Chunks grow from 256 KB to 2 MB: a small subtree's arena stays small, and a large one's
// chunks are huge pages (util/large_memory.h).
class NodeArena {
public:
    BuildNode* make() {
        if (used_ == size_) {
            size_ = chunks_.empty() ? kFirstChunk : std::min(2 * size_, kLargestChunk);
            chunks_.emplace_back(size_);
            used_ = 0;
        }
        return &chunks_.back()[used_++];
    }

private:
    static constexpr std::size_t kFirstChunk = 1 << 12;
    static constexpr std::size_t kLargestChunk = 1 << 15;  // 2 MB of 64-byte nodes
    std::vector<LargeVector<BuildNode>> chunks_;
    std::size_t used_ = 0, size_ = 0;
};

struct BinaryTree {
    BuildNode* root = nullptr;   // null when there are no primitives
    LargeVector<PrimRef> prims;   // permuted: leaves are ranges of it
    std::vector<std::unique_ptr<NodeArena>> arenas;  // every node's storage
};

// `threads` <= 0: one per hardware thread.
BinaryTree build_binary(const std::vector<BvhPrimitive>& primitives, const BvhBuildOptions& options);

}  // namespace luz::bvh
