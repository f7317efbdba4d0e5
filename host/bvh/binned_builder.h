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
#include <bit>
#include <memory>
#include <new>
#include <vector>

namespace luz::bvh {

// 48 bytes, not 64: the range lives in the box's unused lanes and the area is computed from the
// box when it is asked for (the same double: FloatBox::area of the same floats). 3.6 M
// triangles make ~2 M of them, each first written into a freshly faulted huge page.
struct BuildNode {
    FloatBox box;  // lanes 0..2; lane 3 of lo and hi hold first() and count() as bit patterns
    BuildNode *left = nullptr, *right = nullptr;  // owned by the tree's arenas
    bool leaf() const { return !left; }
    double area() const { return box.area(); }
    // Its range of the permuted primitive list (a leaf's are its primitives).
    int first() const { return lane3(box.lo); }
    int count() const { return lane3(box.hi); }
    // Sets the box and the range (the box's lane 3 is the range's, whatever `b` had there).
    void set(const FloatBox& b, int first, int count) {
        box = b;
        box.lo[3] = from_bits(first);
        box.hi[3] = from_bits(count);
    }

private:
    static int lane3(f4 v) { return std::bit_cast<int>(float(v[3])); }
    static float from_bits(int i) { return std::bit_cast<float>(i); }
};
static_assert(sizeof(BuildNode) == 48);

// The nodes of one build thread, in chunks: a node is a pointer bump, not a malloc, and the
// tree is freed chunk by chunk (millions of nodes freed one by one took longer than the collapse).
// Chunks grow from 256 KB to 2 MB: a small subtree's arena stays small, and a large one's
// chunks are huge pages (util/large_memory.h).
class NodeArena {
public:
    NodeArena() = default;
    NodeArena(const NodeArena&) = delete;
    NodeArena& operator=(const NodeArena&) = delete;
    ~NodeArena() {
        for (const Chunk& c : chunks_) free_large(c.memory, c.bytes);
    }

    BuildNode* make() {
        if (used_ == capacity_) {
            const std::size_t bytes = chunks_.empty() ? kFirstChunk : std::min(2 * chunks_.back().bytes, kLargestChunk);
            chunks_.reserve(chunks_.size() + 1);  // so that the push cannot throw and lose the chunk
            chunks_.push_back(Chunk{allocate_large(bytes), bytes});
            capacity_ = bytes / sizeof(BuildNode);
            used_ = 0;
        }
        // Raw bytes in whole chunks (a 2 MB chunk is one huge page whatever the node's size),
        // each node constructed here, once, when it is taken: a chunk is not written when made.
        return ::new (static_cast<char*>(chunks_.back().memory) + used_++ * sizeof(BuildNode)) BuildNode;
    }

private:
    struct Chunk {
        void* memory;
        std::size_t bytes;
    };
    static constexpr std::size_t kFirstChunk = kHugePage / 8;
    static constexpr std::size_t kLargestChunk = kHugePage;
    static_assert(alignof(BuildNode) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);
    std::vector<Chunk> chunks_;
    std::size_t used_ = 0, capacity_ = 0;
};

struct BinaryTree {
    BuildNode* root = nullptr;                       // null when there are no primitives
    UninitLargeVector<PrimRef> prims;                // permuted: leaves are ranges of it (convert writes every one)
    std::vector<std::unique_ptr<NodeArena>> arenas;  // every node's storage
};

// `threads` <= 0: one per hardware thread. std::invalid_argument for a kind other than
// LUZ_KIND_SPHERE, LUZ_KIND_TRIANGLE or LUZ_KIND_CONE, or an index outside [0, 2^28) (a PrimRef's
// payload).
BinaryTree build_binary(const std::vector<BvhPrimitive>& primitives, const BvhBuildOptions& options);

}  // namespace luz::bvh
