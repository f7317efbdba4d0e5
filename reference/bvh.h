// A binary bounding-volume hierarchy over primitive references, as simple as it can be: each
// node splits its primitives at the median of their box centres along the axis where those
// centres spread most; leaves hold at most four. Median splits halve the count at every level,
// so the depth is at most log2(n) + 1 whatever the input (no degenerate case to guard).
// It only prunes: the primitive tests are the same with and without it (Acceleration::BruteForce).
#pragma once

#include "box.h"

#include <cstddef>
#include <vector>

namespace luz::ref {

struct PrimRef {
    Kind kind = Kind::Sphere;
    int index = 0;
};

template <class Real>
class Bvh {
public:
    // boxes[i] bounds prims[i] (already padded).
    void build(std::vector<PrimRef> prims, std::vector<Box<Real>> boxes);

    // Calls visit(prim) for each primitive in a leaf whose box the ray overlaps within
    // [ray.tmin, tmax]; `tmax` is read again at every box, so a closest-hit visitor can shrink
    // it as it goes. Stops as soon as visit returns true (any-hit queries).
    template <class Visit>
    void traverse(const Ray<Real>& ray, const Real& tmax, Visit&& visit) const;

    std::size_t node_count() const { return nodes_.size(); }

private:
    struct Node {
        Box<Real> box;
        int first = 0;  // leaf: the primitives prims_[first, first + count)
        int count = 0;  // 0 for an inner node
        int left = -1, right = -1;
        int axis = 0;  // inner node: the split axis (visit the nearer child first)
    };
    int build_node(std::vector<Box<Real>>& boxes, int begin, int end);

    std::vector<Node> nodes_;
    std::vector<PrimRef> prims_;
};

template <class Real>
template <class Visit>
void Bvh<Real>::traverse(const Ray<Real>& ray, const Real& tmax, Visit&& visit) const {
    if (nodes_.empty()) return;
    const Vec3<Real> inv_dir = Real(1) / ray.direction;
    int stack[128];  // the depth is at most log2(primitives) + 1 (see above)
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
        if (!hit_box(node.box, ray, inv_dir, tmax)) continue;
        if (node.count > 0) {
            for (int i = node.first; i < node.first + node.count; ++i)
                if (visit(prims_[static_cast<std::size_t>(i)])) return;
            continue;
        }
        const bool left_first = ray.direction[node.axis] >= 0;  // the left child lies lower
        stack[top++] = left_first ? node.right : node.left;
        stack[top++] = left_first ? node.left : node.right;
    }
}

extern template class Bvh<float>;
extern template class Bvh<double>;

}  // namespace luz::ref
