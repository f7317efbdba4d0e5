#include "bvh.h"

#include <algorithm>
#include <numeric>

namespace luz::ref {

template <class Real>
void Bvh<Real>::build(std::vector<PrimRef> prims, std::vector<Box<Real>> boxes) {
    nodes_.clear();
    prims_ = std::move(prims);
    if (prims_.empty()) return;
    nodes_.reserve(2 * prims_.size() / 4 + 1);
    build_node(boxes, 0, static_cast<int>(prims_.size()));
}

template <class Real>
int Bvh<Real>::build_node(std::vector<Box<Real>>& boxes, int begin, int end) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Box<Real> bounds, centres;
    for (int i = begin; i < end; ++i) {
        bounds.grow(boxes[static_cast<std::size_t>(i)]);
        centres.grow(boxes[static_cast<std::size_t>(i)].centre());
    }
    nodes_[static_cast<std::size_t>(index)].box = bounds;
    if (end - begin <= 4) {
        nodes_[static_cast<std::size_t>(index)].first = begin;
        nodes_[static_cast<std::size_t>(index)].count = end - begin;
        return index;
    }
    const Vec3<Real> spread = centres.hi - centres.lo;
    const int axis = spread.x >= spread.y ? (spread.x >= spread.z ? 0 : 2) : (spread.y >= spread.z ? 1 : 2);

    // Partition the range's primitives (and their boxes) at the median centre along the axis.
    // Ties are broken by the reference, a strict total order, so each half holds the same
    // primitives whatever the standard library's algorithm.
    std::vector<int> order(static_cast<std::size_t>(end - begin));
    std::iota(order.begin(), order.end(), begin);
    const int mid = begin + (end - begin) / 2;
    auto before = [&](int a, int b) {
        const Real ca = boxes[static_cast<std::size_t>(a)].centre()[axis];
        const Real cb = boxes[static_cast<std::size_t>(b)].centre()[axis];
        if (ca != cb) return ca < cb;
        const PrimRef& pa = prims_[static_cast<std::size_t>(a)];
        const PrimRef& pb = prims_[static_cast<std::size_t>(b)];
        return pa.kind != pb.kind ? pa.kind < pb.kind : pa.index < pb.index;
    };
    std::nth_element(order.begin(), order.begin() + (mid - begin), order.end(), before);
    std::vector<PrimRef> prims;
    std::vector<Box<Real>> sorted;
    for (int i : order) {
        prims.push_back(prims_[static_cast<std::size_t>(i)]);
        sorted.push_back(boxes[static_cast<std::size_t>(i)]);
    }
    std::copy(prims.begin(), prims.end(), prims_.begin() + begin);
    std::copy(sorted.begin(), sorted.end(), boxes.begin() + begin);

    const int left = build_node(boxes, begin, mid);
    const int right = build_node(boxes, mid, end);
    Node& node = nodes_[static_cast<std::size_t>(index)];  // after the recursion: nodes_ grew
    node.left = left;
    node.right = right;
    node.axis = axis;
    return index;
}

template class Bvh<float>;
template class Bvh<double>;

}  // namespace luz::ref
