#include "bvh4.h"

#include "bvh/binned_builder.h"
#include "bvh/prefault.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <thread>

namespace luz {

namespace {

using bvh::BuildNode;
using bvh::FloatBox;
using bvh::PrimRef;
using bvh::resize_prefaulted;

void set_lane(float4& v, int lane, float x) { (lane == 0 ? v.x : lane == 1 ? v.y : lane == 2 ? v.z : v.w) = x; }

// One part of the 4-wide tree, emitted on its own: its nodes depth-first from index 0 (inner
// children by their index in `nodes`), its leaves' primitives in `order` (leaf payloads count
// from the start of this part's order arrays), and its share of the statistics.
struct Fragment {
    std::vector<LuzBvhNode> nodes;
    std::array<std::vector<int>, 3> order;
    double sah_cost = 0.0;
    std::size_t leaves = 0;
    int depth = 0;  // the deepest level, counted from the whole tree's root
};

// The binary children that become one 4-wide node's lanes: the node's two, then repeatedly the
// inner child with the largest surface area opened, up to four.
std::array<const BuildNode*, 4> gather_children(const BuildNode& node, std::size_t& count) {
    std::array<const BuildNode*, 4> children{};
    count = 0;
    if (node.leaf()) {
        children[count++] = &node;  // a root that is a leaf: one slot
        return children;
    }
    children[count++] = node.left;
    children[count++] = node.right;
    while (count < 4) {
        int widest = -1;
        double widest_area = -1.0;
        for (std::size_t i = 0; i < count; ++i) {
            if (!children[i]->leaf() && children[i]->area() > widest_area) {
                widest_area = children[i]->area();
                widest = static_cast<int>(i);
            }
        }
        if (widest < 0) break;
        const BuildNode* open = children[static_cast<std::size_t>(widest)];
        children[static_cast<std::size_t>(widest)] = open->left;
        children[count++] = open->right;
    }
    return children;
}

// Writes one 4-wide node's lane boxes and leaf payloads (leaves appended to out.order); returns
// the inner children by lane.
class Collapser {
public:
    Collapser(const UninitLargeVector<PrimRef>& perm, double root_area) : perm_(perm), root_area_(root_area) {}

    // The node `node` becomes nodes[slot] of `out`; inner lanes are left 0 for the caller.
    std::array<const BuildNode*, 4> make_node(const BuildNode& node, Fragment& out, std::size_t slot, int depth) const {
        out.depth = std::max(out.depth, depth);
        out.sah_cost += relative_area(node);  // one visit of this 4-wide node
        std::size_t child_count = 0;
        const std::array<const BuildNode*, 4> children = gather_children(node, child_count);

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
        std::array<const BuildNode*, 4> inner{};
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
                n.child[lane] = leaf_payload(*c, out);
                ++out.leaves;
                out.sah_cost += relative_area(*c) * c->count();
            } else {
                inner[i] = c;
            }
        }
        out.nodes[slot] = n;
        return inner;
    }

    // `node`'s whole subtree, depth-first: each inner child's subtree follows it in the array.
    void emit(const BuildNode& node, Fragment& out, std::size_t slot, int depth) const {
        const std::array<const BuildNode*, 4> inner = make_node(node, out, slot, depth);
        for (int lane = 0; lane < 4; ++lane) {
            if (!inner[static_cast<std::size_t>(lane)]) continue;
            const std::size_t child_slot = out.nodes.size();
            out.nodes.push_back(LuzBvhNode{});
            out.nodes[slot].child[lane] = static_cast<int>(child_slot);
            emit(*inner[static_cast<std::size_t>(lane)], out, child_slot, depth + 1);
        }
    }

    // The kind of a subtree's first primitive.
    int kind_of(const BuildNode& node) const { return perm_[static_cast<std::size_t>(node.first())].kind(); }

private:
    const UninitLargeVector<PrimRef>& perm_;
    double root_area_;

    double relative_area(const BuildNode& n) const { return root_area_ > 0.0 ? n.area() / root_area_ : 1.0; }

    // Spheres and triangles go in blocks of four slots, one block per leaf (empty slots -1);
    // cones one slot each. The payload's `first` is the block or the first cone.
    int leaf_payload(const BuildNode& leaf, Fragment& out) const {
        const int kind = perm_[static_cast<std::size_t>(leaf.first())].kind();
        std::vector<int>& order = out.order[static_cast<std::size_t>(kind)];
        const bool blocked = kind != LUZ_KIND_CONE;
        const int first = static_cast<int>(blocked ? order.size() / 4 : order.size());
        for (int i = leaf.first(), end = leaf.first() + leaf.count(); i < end; ++i)
            order.push_back(perm_[static_cast<std::size_t>(i)].index());
        if (blocked)
            while (order.size() % 4 != 0) order.push_back(-1);
        return ~((first << 4) | (kind << 2) | (leaf.count() - 1));
    }
};

// Subtrees under this many primitives are collapsed as one fragment each, on the build's
// threads; the nodes above them one by one. A fixed cut, so that the fragments, and the sum of
// the SAH cost in their order, are the same for any thread count.
constexpr int kFragment = 1 << 14;
// Trees under this many primitives are collapsed on the calling thread alone.
constexpr std::size_t kParallelCollapse = 1 << 16;

// The collapse in parts: the nodes above the cut, in the order the depth-first emission meets
// them, each a one-node fragment, and the subtrees below it, each a fragment emitted on any
// thread; then the parts concatenated in that order, their indices moved by what precedes them.
// The result is the array one depth-first emission writes.
class ParallelCollapse {
public:
    ParallelCollapse(const Collapser& c, int threads) : collapser_(c), threads_(threads) {}

    void run(const BuildNode& root, std::size_t primitives, Bvh4& out) {
        int threads = threads_ > 0 ? threads_ : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        if (primitives < kParallelCollapse) threads = 1;
        plan(root, 1);
        on_threads(threads, [this](std::size_t i) {
            if (parts_[i].job) emit_job(parts_[i]);
        });
        concatenate(out, threads);
    }

private:
    struct Part {
        const BuildNode* job = nullptr;  // a subtree below the cut (else a node above it)
        int depth = 0;
        std::array<int, 4> lane_part{-1, -1, -1, -1};  // a node above the cut: its inner lanes' parts
        Fragment fragment;
    };
    const Collapser& collapser_;
    int threads_;
    std::vector<Part> parts_;

    void plan(const BuildNode& node, int depth) {
        const std::size_t self = parts_.size();
        parts_.emplace_back();
        parts_[self].fragment.nodes.resize(1);
        const std::array<const BuildNode*, 4> inner = collapser_.make_node(node, parts_[self].fragment, 0, depth);
        for (int lane = 0; lane < 4; ++lane) {
            const BuildNode* c = inner[static_cast<std::size_t>(lane)];
            if (!c) continue;
            parts_[self].lane_part[static_cast<std::size_t>(lane)] = static_cast<int>(parts_.size());
            if (c->count() >= kFragment) {
                plan(*c, depth + 1);
            } else {
                Part job;
                job.job = c;
                job.depth = depth + 1;
                parts_.push_back(std::move(job));
            }
        }
    }

    // Room for what the subtree will likely take, so that the arrays are not grown by copying
    // them (the copies were a third of the build's page faults): 3.6 M triangles of benchy took
    // one 4-wide node per 7.6 primitives and 1.08 slots per primitive. Only a hint: a subtree
    // that needs more grows its arrays, and the pages reserved but not written cost nothing.
    void emit_job(Part& p) const {
        const std::size_t count = static_cast<std::size_t>(p.job->count());
        p.fragment.nodes.reserve(count / 4 + 1);
        p.fragment.order[static_cast<std::size_t>(collapser_.kind_of(*p.job))].reserve(count + count / 4 + 4);
        p.fragment.nodes.resize(1);
        collapser_.emit(*p.job, p.fragment, 0, p.depth);
    }

    // work(i) for every part i, each taken by the next free one of `threads` threads.
    template <class Work>
    void on_threads(int threads, const Work& work) const {
        std::atomic<std::size_t> next{0};
        std::exception_ptr error;
        std::mutex error_mutex;
        const auto loop = [&] {
            try {
                for (std::size_t i; (i = next.fetch_add(1)) < parts_.size();) work(i);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(error_mutex);
                error = std::current_exception();
            }
        };
        std::vector<std::thread> helpers;
        for (int t = 1; t < threads; ++t) helpers.emplace_back(loop);
        loop();
        for (std::thread& h : helpers) h.join();
        if (error) std::rethrow_exception(error);
    }

    // The parts in place in the final arrays, on the threads: sized first (part i's nodes start at
    // base[i], its kind-k order entries at order_base[i][k]), then each part's nodes and entries
    // written where they go by whichever thread takes it. The arrays' pages are populated on the
    // threads before they are sized (prefault.h): sizing a fresh 53 MB array on one thread, its
    // page faults and zeroing, was what made the serial concatenation cost (~7 % of the build).
    void concatenate(Bvh4& out, int threads) {
        std::vector<std::size_t> base(parts_.size());
        std::vector<std::array<std::size_t, 3>> order_base(parts_.size());
        std::size_t nodes = 0;
        std::array<std::size_t, 3> order_size{};
        for (std::size_t i = 0; i < parts_.size(); ++i) {
            const Fragment& f = parts_[i].fragment;
            base[i] = nodes;
            nodes += f.nodes.size();
            for (std::size_t k = 0; k < 3; ++k) {
                order_base[i][k] = order_size[k];
                order_size[k] += f.order[k].size();
            }
            // Summed in the parts' order: the same double for any thread count.
            out.stats.sah_cost += f.sah_cost;
            out.stats.leaves += f.leaves;
            out.stats.depth = std::max(out.stats.depth, f.depth);
        }
        resize_prefaulted(out.nodes, nodes, threads);
        for (std::size_t k = 0; k < 3; ++k) resize_prefaulted(out.order[k], order_size[k], threads);
        on_threads(threads, [&](std::size_t i) { place(i, base, order_base[i], out); });
    }

    // Part i's nodes and order entries at their place in `out`, its indices moved by what precedes
    // it; its own arrays freed (the parts and the final arrays together would double the peak).
    void place(std::size_t i, const std::vector<std::size_t>& base, const std::array<std::size_t, 3>& order_base,
               Bvh4& out) {
        Part& p = parts_[i];
        // A leaf's first block (spheres, triangles) or slot (cones) moves by what the parts before
        // this one put in its kind's order (a part's blocked orders are whole blocks).
        std::array<int, 3> leaf_shift{};
        for (std::size_t k = 0; k < 3; ++k)
            leaf_shift[k] = static_cast<int>(k == LUZ_KIND_CONE ? order_base[k] : order_base[k] / 4);
        LuzBvhNode* const to = out.nodes.data() + base[i];
        for (std::size_t n = 0; n < p.fragment.nodes.size(); ++n) {
            LuzBvhNode node = p.fragment.nodes[n];
            for (int lane = 0; lane < 4; ++lane) {
                int& c = node.child[lane];
                if (!p.job && p.lane_part[static_cast<std::size_t>(lane)] >= 0) {
                    c = static_cast<int>(base[static_cast<std::size_t>(p.lane_part[static_cast<std::size_t>(lane)])]);
                } else if (c > 0) {
                    c += static_cast<int>(base[i]);
                } else if (c < 0) {
                    const int payload = ~c;
                    const int kind = (payload >> 2) & 3;
                    c = ~((((payload >> 4) + leaf_shift[static_cast<std::size_t>(kind)]) << 4) | (payload & 15));
                }
            }
            to[n] = node;
        }
        for (std::size_t k = 0; k < 3; ++k)
            std::copy(p.fragment.order[k].begin(), p.fragment.order[k].end(),
                      out.order[k].begin() + static_cast<std::ptrdiff_t>(order_base[k]));
        p.fragment = Fragment{};
    }
};

}  // namespace

Bvh4 build_bvh4(const std::vector<BvhPrimitive>& primitives, const BvhBuildOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    Bvh4 bvh;
    bvh.stats.primitives = primitives.size();
    if (!primitives.empty()) {
        const bvh::BinaryTree tree = bvh::build_binary(primitives, options);
        const Collapser collapser(tree.prims, tree.root->area());
        ParallelCollapse(collapser, options.threads).run(*tree.root, primitives.size(), bvh);
    }
    bvh.stats.nodes = bvh.nodes.size();
    bvh.stats.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

}  // namespace luz
