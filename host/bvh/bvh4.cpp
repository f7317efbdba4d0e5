#include "bvh4.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

namespace luz {

namespace {

struct Box {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()};
    glm::dvec3 hi{-std::numeric_limits<double>::infinity()};
    void grow(const Box& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    void grow(const glm::dvec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    bool empty() const { return lo.x > hi.x; }
    double area() const {
        if (empty()) return 0.0;
        const glm::dvec3 e = hi - lo;
        return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
    }
};

// Binary build node (temporary).
struct BuildNode {
    Box box;
    std::unique_ptr<BuildNode> left, right;
    int first = 0, count = 0;  // leaf: range in the permuted primitive list
    bool leaf() const { return !left; }
};

class BinaryBuilder {
public:
    BinaryBuilder(const std::vector<BvhPrimitive>& prims, const BvhBuildOptions& o)
        : prims_(prims), options_(o), index_(prims.size()), centroid_(prims.size()) {
        std::iota(index_.begin(), index_.end(), 0);
        for (std::size_t i = 0; i < prims.size(); ++i) centroid_[i] = 0.5 * (prims[i].lo + prims[i].hi);
    }

    std::unique_ptr<BuildNode> build() { return build(0, static_cast<int>(prims_.size())); }
    const std::vector<int>& permutation() const { return index_; }

private:
    const std::vector<BvhPrimitive>& prims_;
    BvhBuildOptions options_;
    std::vector<int> index_;  // permutation of the primitives; leaves are ranges of it
    std::vector<glm::dvec3> centroid_;

    Box bounds(int first, int count) const {
        Box b;
        for (int i = first; i < first + count; ++i) {
            const BvhPrimitive& p = prims_[static_cast<std::size_t>(index_[static_cast<std::size_t>(i)])];
            b.grow(Box{p.lo, p.hi});
        }
        return b;
    }

    bool one_kind(int first, int count) const {
        const int k = prims_[static_cast<std::size_t>(index_[static_cast<std::size_t>(first)])].kind;
        for (int i = first + 1; i < first + count; ++i)
            if (prims_[static_cast<std::size_t>(index_[static_cast<std::size_t>(i)])].kind != k) return false;
        return true;
    }

    std::unique_ptr<BuildNode> make_leaf(int first, int count, const Box& box) {
        auto n = std::make_unique<BuildNode>();
        n->box = box;
        n->first = first;
        n->count = count;
        return n;
    }

    std::unique_ptr<BuildNode> make_inner(int first, int mid, int end, const Box& box) {
        auto n = std::make_unique<BuildNode>();
        n->box = box;
        n->left = build(first, mid - first);
        n->right = build(mid, end - mid);
        return n;
    }

    std::unique_ptr<BuildNode> build(int first, int count) {
        const Box box = bounds(first, count);
        const int end = first + count;
        const bool homogeneous = one_kind(first, count);
        if (count == 1) return make_leaf(first, count, box);

        // Small mixed sets: separate the kinds (leaves must hold one kind).
        if (count <= options_.max_leaf && !homogeneous) {
            auto begin = index_.begin();
            const int k = prims_[static_cast<std::size_t>(index_[static_cast<std::size_t>(first)])].kind;
            auto mid = std::stable_partition(begin + first, begin + end, [&](int i) {
                return prims_[static_cast<std::size_t>(i)].kind == k;
            });
            return make_inner(first, static_cast<int>(mid - begin), end, box);
        }

        Box centroids;
        for (int i = first; i < end; ++i) centroids.grow(centroid_[static_cast<std::size_t>(index_[static_cast<std::size_t>(i)])]);

        // Binned SAH: the cheapest plane between bins on any axis.
        const int bins = options_.bins;
        double best_cost = std::numeric_limits<double>::infinity();
        int best_axis = -1, best_split = -1;
        std::vector<Box> bin_box(static_cast<std::size_t>(bins));
        std::vector<int> bin_count(static_cast<std::size_t>(bins));
        std::vector<double> right_area(static_cast<std::size_t>(bins));
        std::vector<int> right_count(static_cast<std::size_t>(bins));
        for (int axis = 0; axis < 3; ++axis) {
            const double lo = centroids.lo[axis], extent = centroids.hi[axis] - lo;
            if (!(extent > 0.0)) continue;
            std::fill(bin_box.begin(), bin_box.end(), Box{});
            std::fill(bin_count.begin(), bin_count.end(), 0);
            for (int i = first; i < end; ++i) {
                const int p = index_[static_cast<std::size_t>(i)];
                const int b = bin_of(centroid_[static_cast<std::size_t>(p)][axis], lo, extent);
                bin_box[static_cast<std::size_t>(b)].grow(Box{prims_[static_cast<std::size_t>(p)].lo, prims_[static_cast<std::size_t>(p)].hi});
                ++bin_count[static_cast<std::size_t>(b)];
            }
            Box acc;
            int n = 0;
            for (int b = bins - 1; b > 0; --b) {
                acc.grow(bin_box[static_cast<std::size_t>(b)]);
                n += bin_count[static_cast<std::size_t>(b)];
                right_area[static_cast<std::size_t>(b)] = acc.area();
                right_count[static_cast<std::size_t>(b)] = n;
            }
            acc = Box{};
            n = 0;
            for (int b = 0; b < bins - 1; ++b) {  // split between bin b and b+1
                acc.grow(bin_box[static_cast<std::size_t>(b)]);
                n += bin_count[static_cast<std::size_t>(b)];
                const int nr = right_count[static_cast<std::size_t>(b + 1)];
                if (n == 0 || nr == 0) continue;
                const double cost = acc.area() * blocks(n) + right_area[static_cast<std::size_t>(b + 1)] * blocks(nr);
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = axis;
                    best_split = b;
                }
            }
        }

        const double area = box.area();
        const double leaf_cost = blocks(count);
        const double split_cost = options_.traversal_cost + (area > 0.0 ? best_cost / area : 0.0);
        if (count <= options_.max_leaf && homogeneous && (best_axis < 0 || leaf_cost <= split_cost))
            return make_leaf(first, count, box);

        int mid;
        if (best_axis >= 0) {
            const double lo = centroids.lo[best_axis], extent = centroids.hi[best_axis] - lo;
            auto it = std::partition(index_.begin() + first, index_.begin() + end, [&](int p) {
                return bin_of(centroid_[static_cast<std::size_t>(p)][best_axis], lo, extent) <= best_split;
            });
            mid = static_cast<int>(it - index_.begin());
        } else if (!homogeneous) {
            const int k = prims_[static_cast<std::size_t>(index_[static_cast<std::size_t>(first)])].kind;
            auto it = std::stable_partition(index_.begin() + first, index_.begin() + end,
                                            [&](int p) { return prims_[static_cast<std::size_t>(p)].kind == k; });
            mid = static_cast<int>(it - index_.begin());
        } else {
            mid = first + count / 2;  // every centroid coincides: any split is as good
        }
        return make_inner(first, mid, end, box);
    }

    // Leaves are tested four primitives at a time (kernels/geom/sphere4.h, triangle4.h), so the
    // SAH charges a set of n primitives for its ceil(n/4) leaf tests, not for n tests (the
    // blocked SAH of Wald et al. for SIMD leaves): leaves fill up to four.
    static double blocks(int n) { return static_cast<double>((n + 3) / 4); }

    int bin_of(double c, double lo, double extent) const {
        const int b = static_cast<int>(options_.bins * ((c - lo) / extent));
        return std::clamp(b, 0, options_.bins - 1);
    }
};

float round_down(double v) {
    float f = static_cast<float>(v);
    if (static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}

float round_up(double v) {
    float f = static_cast<float>(v);
    if (static_cast<double>(f) < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

void set_lane(float4& v, int lane, float x) {
    (lane == 0 ? v.x : lane == 1 ? v.y : lane == 2 ? v.z : v.w) = x;
}

class Collapser {
public:
    Collapser(const std::vector<BvhPrimitive>& prims, const std::vector<int>& perm, Bvh4& out)
        : prims_(prims), perm_(perm), out_(out) {}

    void run(const BuildNode& root) {
        root_area_ = root.box.area();
        out_.nodes.push_back(LuzBvhNode{});
        emit(root, 0, 1);
    }

private:
    const std::vector<BvhPrimitive>& prims_;
    const std::vector<int>& perm_;
    Bvh4& out_;
    double root_area_ = 0.0;

    double relative_area(const Box& b) const { return root_area_ > 0.0 ? b.area() / root_area_ : 1.0; }

    // Fills nodes[slot] with up to four children gathered from `node`'s binary subtree.
    void emit(const BuildNode& node, std::size_t slot, int depth) {
        out_.stats.depth = std::max(out_.stats.depth, depth);
        out_.stats.sah_cost += relative_area(node.box);  // one visit of this 4-wide node

        std::vector<const BuildNode*> children;
        if (node.leaf()) {
            children.push_back(&node);  // a root that is a leaf: one slot
        } else {
            children = {node.left.get(), node.right.get()};
            while (children.size() < 4) {
                // Open the inner child with the largest surface area.
                int widest = -1;
                double widest_area = -1.0;
                for (std::size_t i = 0; i < children.size(); ++i) {
                    if (!children[i]->leaf() && children[i]->box.area() > widest_area) {
                        widest_area = children[i]->box.area();
                        widest = static_cast<int>(i);
                    }
                }
                if (widest < 0) break;
                const BuildNode* open = children[static_cast<std::size_t>(widest)];
                children[static_cast<std::size_t>(widest)] = open->left.get();
                children.push_back(open->right.get());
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
        std::vector<std::pair<int, const BuildNode*>> inner;
        for (std::size_t i = 0; i < children.size(); ++i) {
            const BuildNode* c = children[i];
            const int lane = static_cast<int>(i);
            set_lane(n.lo_x, lane, round_down(c->box.lo.x));
            set_lane(n.lo_y, lane, round_down(c->box.lo.y));
            set_lane(n.lo_z, lane, round_down(c->box.lo.z));
            set_lane(n.hi_x, lane, round_up(c->box.hi.x));
            set_lane(n.hi_y, lane, round_up(c->box.hi.y));
            set_lane(n.hi_z, lane, round_up(c->box.hi.z));
            if (c->leaf()) {
                n.child[lane] = leaf_payload(*c);
                ++out_.stats.leaves;
                out_.stats.sah_cost += relative_area(c->box) * c->count;
            } else {
                inner.emplace_back(lane, c);
            }
        }
        out_.nodes[slot] = n;
        // Depth-first: each inner child's subtree follows it in the array.
        for (auto [lane, c] : inner) {
            const std::size_t child_slot = out_.nodes.size();
            out_.nodes.push_back(LuzBvhNode{});
            out_.nodes[slot].child[lane] = static_cast<int>(child_slot);
            emit(*c, child_slot, depth + 1);
        }
    }

    // Spheres and triangles go in blocks of four slots, one block per leaf (empty slots -1);
    // cones one slot each. The payload's `first` is the block or the first cone.
    int leaf_payload(const BuildNode& leaf) {
        const int kind = prims_[static_cast<std::size_t>(perm_[static_cast<std::size_t>(leaf.first)])].kind;
        std::vector<int>& order = out_.order[static_cast<std::size_t>(kind)];
        const bool blocked = kind != LUZ_KIND_CONE;
        const int first = static_cast<int>(blocked ? order.size() / 4 : order.size());
        for (int i = leaf.first; i < leaf.first + leaf.count; ++i)
            order.push_back(prims_[static_cast<std::size_t>(perm_[static_cast<std::size_t>(i)])].index);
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
        BinaryBuilder builder(primitives, options);
        const std::unique_ptr<BuildNode> root = builder.build();
        Collapser(primitives, builder.permutation(), bvh).run(*root);
    }
    bvh.stats.nodes = bvh.nodes.size();
    bvh.stats.build_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

}  // namespace luz
