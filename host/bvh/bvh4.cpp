#include "bvh4.h"

#include "bvh/binned_builder.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

namespace luz {

namespace {

using bvh::BuildNode;
using bvh::FloatBox;
using bvh::PrimRef;

void set_lane(float4& v, int lane, float x) {
    (lane == 0 ? v.x : lane == 1 ? v.y : lane == 2 ? v.z : v.w) = x;
}

class Collapser {
public:
    Collapser(const std::vector<BvhPrimitive>& prims, const std::vector<PrimRef>& perm, Bvh4& out)
        : prims_(prims), perm_(perm), out_(out) {}

    void run(const BuildNode& root) {
        root_area_ = root.area;
        out_.nodes.push_back(LuzBvhNode{});
        emit(root, 0, 1);
    }

private:
    const std::vector<BvhPrimitive>& prims_;
    const std::vector<PrimRef>& perm_;
    Bvh4& out_;
    double root_area_ = 0.0;

    double relative_area(const BuildNode& n) const { return root_area_ > 0.0 ? n.area / root_area_ : 1.0; }

    // Fills nodes[slot] with up to four children gathered from `node`'s binary subtree.
    void emit(const BuildNode& node, std::size_t slot, int depth) {
        out_.stats.depth = std::max(out_.stats.depth, depth);
        out_.stats.sah_cost += relative_area(node);  // one visit of this 4-wide node

        std::array<const BuildNode*, 4> children{};
        std::size_t child_count = 0;
        if (node.leaf()) {
            children[child_count++] = &node;  // a root that is a leaf: one slot
        } else {
            children[child_count++] = node.left.get();
            children[child_count++] = node.right.get();
            while (child_count < 4) {
                // Open the inner child with the largest surface area.
                int widest = -1;
                double widest_area = -1.0;
                for (std::size_t i = 0; i < child_count; ++i) {
                    if (!children[i]->leaf() && children[i]->area > widest_area) {
                        widest_area = children[i]->area;
                        widest = static_cast<int>(i);
                    }
                }
                if (widest < 0) break;
                const BuildNode* open = children[static_cast<std::size_t>(widest)];
                children[static_cast<std::size_t>(widest)] = open->left.get();
                children[child_count++] = open->right.get();
            }
        }

        LuzBvhNode n{};
        const float inf = std::numeric_limits<float>::infinity();
        for (int lane = 0; lane < 4; ++lane) {
            set_lane(n.lo_x, lane, inf);
            set_lane(n.lo_y, lane, inf);
            set_lane(n.lo_z, lane, inf);
            set_lane(n.hi_x, lane, -inf);
            set_lane(n.hi_y, lane, -inf);
            set_lane(n.hi_z, lane, -inf);
            n.child[lane] = 0;
        }
        std::array<std::pair<int, const BuildNode*>, 4> inner;
        std::size_t inner_count = 0;
        for (std::size_t i = 0; i < child_count; ++i) {
            const BuildNode* c = children[i];
            const int lane = static_cast<int>(i);
            // Already floats rounded outwards (float_box.h).
            set_lane(n.lo_x, lane, c->box.lo[0]);
            set_lane(n.lo_y, lane, c->box.lo[1]);
            set_lane(n.lo_z, lane, c->box.lo[2]);
            set_lane(n.hi_x, lane, c->box.hi[0]);
            set_lane(n.hi_y, lane, c->box.hi[1]);
            set_lane(n.hi_z, lane, c->box.hi[2]);
            if (c->leaf()) {
                n.child[lane] = leaf_payload(*c);
                ++out_.stats.leaves;
                out_.stats.sah_cost += relative_area(*c) * c->count;
            } else {
                inner[inner_count++] = {lane, c};
            }
        }
        out_.nodes[slot] = n;
        // Depth-first: each inner child's subtree follows it in the array.
        for (std::size_t i = 0; i < inner_count; ++i) {
            const auto [lane, c] = inner[i];
            const std::size_t child_slot = out_.nodes.size();
            out_.nodes.push_back(LuzBvhNode{});
            out_.nodes[slot].child[lane] = static_cast<int>(child_slot);
            emit(*c, child_slot, depth + 1);
        }
    }

    // Spheres and triangles go in blocks of four slots, one block per leaf (empty slots -1);
    // cones one slot each. The payload's `first` is the block or the first cone.
    int leaf_payload(const BuildNode& leaf) {
        const int kind = perm_[static_cast<std::size_t>(leaf.first)].kind();
        std::vector<int>& order = out_.order[static_cast<std::size_t>(kind)];
        const bool blocked = kind != LUZ_KIND_CONE;
        const int first = static_cast<int>(blocked ? order.size() / 4 : order.size());
        for (int i = leaf.first; i < leaf.first + leaf.count; ++i)
            order.push_back(prims_[static_cast<std::size_t>(perm_[static_cast<std::size_t>(i)].input())].index);
        if (blocked)
            while (order.size() % 4 != 0) order.push_back(-1);
        return ~((first << 4) | (kind << 2) | (leaf.count - 1));
    }
};

}  // namespace

Bvh4 build_bvh4(const std::vector<BvhPrimitive>& primitives, const BvhBuildOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    Bvh4 bvh;
    bvh.stats.primitives = primitives.size();
    if (!primitives.empty()) {
        const bvh::BinaryTree tree = bvh::build_binary(primitives, options);
        Collapser(primitives, tree.prims, bvh).run(*tree.root);
    }
    bvh.stats.nodes = bvh.nodes.size();
    bvh.stats.build_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

}  // namespace luz
