#include "bvh/binned_builder.h"

#include "bvh/round_outwards.h"
#include "bvh/thread_budget.h"
#include "util/work_progress.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace luz::bvh {

namespace {

constexpr int kMaxBins = 32;
// Ranges at least this long are binned into two sets of bins at once (Bins::add).
constexpr int kTwoWayBinning = 256;
// ... and at least this long into four (the merges cost less than the waits they save).
constexpr int kFourWayBinning = 2048;
// Ranges at least this long are binned in chunks on spare threads (below it a thread's start
// costs more than the pass).
constexpr int kParallelBinning = 1 << 16;
// Subtrees at least this large are built on a spare thread when one is free.
constexpr int kParallelSubtree = 1 << 12;
// Primitives reported to WorkProgress in subtrees of about this many.
constexpr int kProgressGrain = 1 << 14;

// What a node needs to know of its range before it splits it.
struct RangeInfo {
    FloatBox box;        // of the primitives
    FloatBox centroids;  // of their centroids
    unsigned kinds = 0;  // bit k: a primitive of kind k is in the range

    void merge(const RangeInfo& o) {
        box.grow(o.box);
        centroids.grow(o.centroids);
        kinds |= o.kinds;
    }
    void add(const PrimRef& p) {
        box.grow(p.box);
        centroids.grow(p.centroid());
        kinds |= 1u << p.kind();
    }
    bool homogeneous() const { return (kinds & (kinds - 1)) == 0; }
};

// Where a centroid falls among the bins, on the three axes at once. One function for binning
// and partitioning, so that both put every primitive on the same side.
struct Binning {
    f4 lo{}, scale{};  // per axis; scale 0: the axis has no extent (everything in bin 0, no split)
    f4 top{};          // the last bin
    int bins;

    Binning(const FloatBox& centroids, int bins_) : bins(bins_) {
        const float nb = static_cast<float>(bins);
        top = f4{nb - 1.0f, nb - 1.0f, nb - 1.0f, 0.0f};
        for (int a = 0; a < 3; ++a) {
            lo[a] = centroids.lo[a];
            const float extent = centroids.hi[a] - centroids.lo[a];
            const float s = nb / extent;
            scale[a] = extent > 0.0f && std::isfinite(s) ? s : 0.0f;
        }
    }
    // Clamped as floats, then truncated: the same bins as clamping the truncated integers.
    i4 bins_of(const PrimRef& p) const {
        const f4 t = vmin(vmax((p.centroid() - lo) * scale, f4{}), top);
        return __builtin_convertvector(t, i4);
    }
    int bin(const PrimRef& p, int axis) const { return bins_of(p)[axis]; }
};

struct Bins {
    // Plain vectors, and only the first `bins` of each axis set: the small nodes, most of the
    // tree, would otherwise spend their time clearing bins they never use.
    f4 lo[3][kMaxBins], hi[3][kMaxBins];
    int count[3][kMaxBins];
    unsigned kinds[3][kMaxBins];

    explicit Bins(int bins) { clear(bins); }
    // Bins left unset: a small range clears only the bins it fills (Builder::bin_small).
    struct Unset {};
    explicit Bins(Unset) {}
    void clear(int bins) {
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < bins; ++b) clear(a, b);
    }
    void clear(int a, int b) {
        const FloatBox empty;
        lo[a][b] = empty.lo;
        hi[a][b] = empty.hi;
        count[a][b] = 0;
        kinds[a][b] = 0;
    }
    FloatBox box(int a, int b) const {
        FloatBox r;
        r.lo = lo[a][b];
        r.hi = hi[a][b];
        return r;
    }

    // Kinds: whether to record the kinds per bin (a scene of one kind needs not).
    template <bool Kinds>
    void add_one(const Binning& g, const PrimRef& p) {
        add_at<Kinds>(g.bins_of(p), p);
    }
    template <bool Kinds>
    void add_at(const i4 b, const PrimRef& p) {
        for (int a = 0; a < 3; ++a) {
            lo[a][b[a]] = vmin(lo[a][b[a]], p.box.lo);
            hi[a][b[a]] = vmax(hi[a][b[a]], p.box.hi);
            ++count[a][b[a]];
            if (Kinds) kinds[a][b[a]] |= 1u << p.kind();
        }
    }
    // A long range alternates between this and a second set of bins, merged at the end:
    // neighbouring primitives of a mesh mostly fall in the same bins, and one set makes each
    // update wait for the previous one's store.
    template <bool Kinds>
    void add(const Binning& g, const PrimRef* p, const PrimRef* end) {
        if (end - p < kTwoWayBinning) {
            for (; p != end; ++p) add_one<Kinds>(g, *p);
            return;
        }
        if (end - p < kFourWayBinning) {
            Bins other(g.bins);
            for (; end - p >= 2; p += 2) {
                add_one<Kinds>(g, p[0]);
                other.add_one<Kinds>(g, p[1]);
            }
            if (p != end) add_one<Kinds>(g, *p);
            merge(other, g.bins);
            return;
        }
        Bins b1(g.bins), b2(g.bins), b3(g.bins);
        for (; end - p >= 4; p += 4) {
            add_one<Kinds>(g, p[0]);
            b1.add_one<Kinds>(g, p[1]);
            b2.add_one<Kinds>(g, p[2]);
            b3.add_one<Kinds>(g, p[3]);
        }
        for (; p != end; ++p) add_one<Kinds>(g, *p);
        merge(b1, g.bins);
        merge(b2, g.bins);
        merge(b3, g.bins);
    }
    void add(const Binning& g, const PrimRef* p, const PrimRef* end, bool kinds) {
        if (kinds)
            add<true>(g, p, end);
        else
            add<false>(g, p, end);
    }
    void merge(const Bins& o, int bins) {
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < bins; ++b) {
                lo[a][b] = vmin(lo[a][b], o.lo[a][b]);
                hi[a][b] = vmax(hi[a][b], o.hi[a][b]);
                count[a][b] += o.count[a][b];
                kinds[a][b] |= o.kinds[a][b];
            }
    }
};

// Ranges at most this long keep their primitives' bins (Builder::bin_small); bins fit a mask.
// 512, not 128: the ranges of 129-512 primitives were binned twice (the second time in the
// partition); keeping their bins took ~7 % off the binary build's thread CPU on benchy x 16
// (docs/bench.md; 1,024 and 2,048 did no better).
constexpr int kSmallNode = 512;
static_assert(kMaxBins <= 32);

// Per axis, the non-empty bins in order.
struct Used {
    int bin[3][kMaxBins];
    int count[3];
};

// The surface area of a box that is not empty, in float.
inline float area_of(f4 lo, f4 hi) {
    const f4 e = hi - lo;
    const f4 r = f4{e[1], e[2], e[0], 0.0f};
    const f4 p = e * r;
    return 2.0f * (p[0] + p[1] + p[2]);
}

// Leaves are tested four primitives at a time (kernels/geom/sphere4.h, triangle4.h), so the
// SAH charges a set of n primitives for its ceil(n/4) leaf tests, not for n tests (the blocked
// SAH of Wald et al. for SIMD leaves): leaves fill up to four.
double blocks(int n) { return static_cast<double>((n + 3) / 4); }

class Builder {
public:
    Builder(BinaryTree& tree, const BvhBuildOptions& o, ThreadBudget& budget, bool mixed)
        : tree_(tree), prims_(tree.prims), options_(o), budget_(budget), mixed_(mixed) {}

    BuildNode* build(int first, int count, const RangeInfo& info, NodeArena& arena) {
        const int end = first + count;
        const bool homogeneous = info.homogeneous();
        if (count == 1) return leaf(first, count, info, arena);

        // Small mixed sets: separate the kinds (leaves must hold one kind).
        if (count <= options_.max_leaf && !homogeneous) return split_by_kind(first, end, info, arena);
        // A leaf that costs no more than one node visit: no split can beat it (the split's
        // cost below is the visit plus a non-negative sum), so it needs no binning.
        if (count <= options_.max_leaf && blocks(count) <= options_.traversal_cost)
            return leaf(first, count, info, arena);

        const Binning g(info.centroids, options_.bins);
        // Per axis, the non-empty bins in order (the sweep evaluates only the planes after them).
        Used used;
        // A small range keeps each primitive's bins for its partition (it is most of the tree's
        // nodes, and clearing all the bins, gathering the non-empty ones and binning again in
        // the partition were most of their time).
        const bool small = count <= kSmallNode;
        // One per thread, not one per frame: needed from bin_small to the partition only, never
        // across the recursion, and 8 KB in every frame would deepen the stack of a deep tree.
        thread_local i4 small_bins[kSmallNode];
        Bins bins(Bins::Unset{});
        if (small) {
            bin_small(g, first, end, bins, used, small_bins);
        } else {
            bins.clear(options_.bins);
            bin(g, first, end, bins);
            gather_used(bins, used);
        }

        const Plane best = best_plane(g, bins, used);

        const double area = info.box.area();
        const double leaf_cost = blocks(count);
        const double split_cost = options_.traversal_cost + (area > 0.0 ? best.cost / area : 0.0);
        if (count <= options_.max_leaf && homogeneous && (best.axis < 0 || leaf_cost <= split_cost))
            return leaf(first, count, info, arena);

        if (best.axis < 0) {
            if (!homogeneous) return split_by_kind(first, end, info, arena);
            // Every centroid coincides: any split is as good.
            const int mid = first + count / 2;
            return inner(first, mid, end, info, range_info(first, mid), range_info(mid, end), arena);
        }

        // The children's centroid boxes come from the partition pass.
        RangeInfo left, right;
        sides(bins, used, best, info, left, right);
        const int mid =
            small ? partition_small(small_bins, best.axis, best.split, first, end, left.centroids, right.centroids)
                  : partition(g, best.axis, best.split, first, end, left.centroids, right.centroids);
        return inner(first, mid, end, info, left, right, arena);
    }

    RangeInfo range_info(int first, int end) const {
        RangeInfo r;
        for (int i = first; i < end; ++i) r.add(prims_[static_cast<std::size_t>(i)]);
        return r;
    }

private:
    BinaryTree& tree_;
    std::mutex arenas_mutex_;  // tree_.arenas, which the subtree threads add to
    UninitLargeVector<PrimRef>& prims_;
    const BvhBuildOptions& options_;
    ThreadBudget& budget_;
    bool mixed_;  // more than one kind: the bins record kinds (otherwise every range has the root's)

    // A split plane: after bin `split` on `axis`, and its SAH cost (area-weighted, unnormalised).
    struct Plane {
        double cost = std::numeric_limits<double>::infinity();
        int axis = -1, split = -1;
    };

    Plane best_plane(const Binning& g, const Bins& bins, const Used& used) const {
        // The cheapest plane between bins on any axis (ties: the first axis, the first plane).
        // Areas in float (the sweep is most of a small node's time); an empty side is skipped by
        // its count before its area is used.
        //
        // Only the planes right after a non-empty bin are evaluated: a plane after an empty bin
        // splits the same sets as the one before it, at the same cost, and the first of equal
        // planes is the one kept. A small node fills few of its bins, so this skips most of
        // its sweep, and the tree is the one a sweep over every plane gives.
        Plane best;
        std::array<float, kMaxBins> right_area;
        std::array<int, kMaxBins> right_count;
        for (int axis = 0; axis < 3; ++axis) {
            if (g.scale[axis] == 0.0f) continue;
            const int m = used.count[axis];
            const int* const u = used.bin[axis];
            if (m < 2) continue;
            // right_*[k]: the union of the used bins k..m-1.
            f4 lo = bins.lo[axis][u[m - 1]], hi = bins.hi[axis][u[m - 1]];
            int n = bins.count[axis][u[m - 1]];
            right_area[static_cast<std::size_t>(m - 1)] = area_of(lo, hi);
            right_count[static_cast<std::size_t>(m - 1)] = n;
            for (int k = m - 2; k > 0; --k) {
                const int b = u[k];
                lo = vmin(lo, bins.lo[axis][b]);
                hi = vmax(hi, bins.hi[axis][b]);
                n += bins.count[axis][b];
                right_area[static_cast<std::size_t>(k)] = area_of(lo, hi);
                right_count[static_cast<std::size_t>(k)] = n;
            }
            lo = bins.lo[axis][u[0]];
            hi = bins.hi[axis][u[0]];
            n = 0;
            for (int k = 0; k < m - 1; ++k) {  // the plane after used bin k
                const int b = u[k];
                if (k > 0) {
                    lo = vmin(lo, bins.lo[axis][b]);
                    hi = vmax(hi, bins.hi[axis][b]);
                }
                n += bins.count[axis][b];
                const int nr = right_count[static_cast<std::size_t>(k + 1)];
                const double cost = static_cast<double>(area_of(lo, hi)) * blocks(n) +
                                    static_cast<double>(right_area[static_cast<std::size_t>(k + 1)]) * blocks(nr);
                if (cost < best.cost) best = Plane{cost, axis, b};
            }
        }
        return best;
    }

    // The children's boxes and kinds: the bins' on either side of plane p.
    void sides(const Bins& bins, const Used& used, const Plane& p, const RangeInfo& info, RangeInfo& left,
               RangeInfo& right) const {
        // (The empty bins add nothing, and a small range's are unset: the used ones only.)
        for (int k = 0; k < used.count[p.axis]; ++k) {
            const int b = used.bin[p.axis][k];
            RangeInfo& side = b <= p.split ? left : right;
            side.box.grow(bins.box(p.axis, b));
            side.kinds |= mixed_ ? bins.kinds[p.axis][b] : info.kinds;
        }
    }

    BuildNode* leaf(int first, int count, const RangeInfo& info, NodeArena& arena) {
        BuildNode* n = arena.make();
        n->set(info.box, first, count);
        return n;
    }

    BuildNode* inner(int first, int mid, int end, const RangeInfo& info, const RangeInfo& left, const RangeInfo& right,
                     NodeArena& arena) {
        BuildNode* n = arena.make();
        n->set(info.box, first, end - first);  // the collapse cuts the tree by the count (bvh4.cpp)
        const int nl = mid - first, nr = end - mid;
        if (std::min(nl, nr) >= kParallelSubtree && budget_.acquire(1) == 1) {
            // The left subtree on a spare thread: its own range of the array, its own nodes.
            NodeArena* own = new_arena();
            ParallelTask task([&, own] { n->left = build(first, nl, left, *own); }, budget_);
            n->right = build(mid, nr, right, arena);
            task.join();
        } else {
            n->left = build(first, nl, left, arena);
            n->right = build(mid, nr, right, arena);
        }
        // Progress: each primitive counted once, by the largest subtree under the grain.
        const int count = end - first;
        if (count >= kProgressGrain) {
            if (nl < kProgressGrain) WorkProgress::global().advance(static_cast<std::size_t>(nl));
            if (nr < kProgressGrain) WorkProgress::global().advance(static_cast<std::size_t>(nr));
        }
        return n;
    }

    NodeArena* new_arena() {
        const std::lock_guard<std::mutex> lock(arenas_mutex_);
        tree_.arenas.push_back(std::make_unique<NodeArena>());
        return tree_.arenas.back().get();
    }

    // The kind of the range's first primitive first, the rest after (order kept).
    BuildNode* split_by_kind(int first, int end, const RangeInfo& info, NodeArena& arena) {
        auto begin = prims_.begin();
        const int k = prims_[static_cast<std::size_t>(first)].kind();
        auto it = std::stable_partition(begin + first, begin + end, [&](const PrimRef& p) { return p.kind() == k; });
        const int mid = static_cast<int>(it - begin);
        return inner(first, mid, end, info, range_info(first, mid), range_info(mid, end), arena);
    }

    void bin(const Binning& g, int first, int end, Bins& out) {
        const PrimRef* base = prims_.data();
        const int count = end - first;
        const int extra = count >= kParallelBinning ? budget_.acquire(std::min(count / kParallelBinning, 64) - 1) : 0;
        if (extra == 0) {
            out.add(g, base + first, base + end, mixed_);
            return;
        }
        // Chunks on the spare threads, merged exactly: the same bins for any number of chunks.
        const int chunks = extra + 1;
        std::vector<Bins> part(static_cast<std::size_t>(extra), Bins(g.bins));
        {
            std::deque<ParallelTask> tasks;
            const auto chunk_begin = [&](int c) {
                return first + static_cast<int>(static_cast<long long>(count) * c / chunks);
            };
            for (int c = 1; c < chunks; ++c) {
                Bins* b = &part[static_cast<std::size_t>(c - 1)];
                const int lo = chunk_begin(c), hi = chunk_begin(c + 1);
                tasks.emplace_back([this, b, &g, base, lo, hi] { b->add(g, base + lo, base + hi, mixed_); }, budget_);
            }
            out.add(g, base + first, base + chunk_begin(1), mixed_);
            for (ParallelTask& t : tasks) t.join();
        }
        for (const Bins& b : part) out.merge(b, g.bins);
    }

    void gather_used(const Bins& bins, Used& used) const {
        for (int axis = 0; axis < 3; ++axis) {
            // Without a branch: which bins are empty is as good as random to the predictor.
            int m = 0;
            for (int b = 0; b < options_.bins; ++b) {
                used.bin[axis][m] = b;
                m += bins.count[axis][b] != 0;
            }
            used.count[axis] = m;
        }
    }

    // A small range: each primitive's bins computed once (kept in `pb` for the partition), a
    // mask of the bins they fill per axis, only those bins cleared and binned into: the same
    // bins as Bins::add, and the same non-empty bins in order as gather_used.
    void bin_small(const Binning& g, int first, int end, Bins& bins, Used& used, i4* pb) const {
        const PrimRef* p = prims_.data() + first;
        const int n = end - first;
        unsigned filled[3] = {0, 0, 0};
        for (int i = 0; i < n; ++i) {
            pb[i] = g.bins_of(p[i]);
            for (int a = 0; a < 3; ++a) filled[a] |= 1u << pb[i][a];
        }
        for (int a = 0; a < 3; ++a) {
            int m = 0;
            for (unsigned f = filled[a]; f != 0; f &= f - 1) {
                const int b = __builtin_ctz(f);
                bins.clear(a, b);
                used.bin[a][m++] = b;
            }
            used.count[a] = m;
        }
        if (mixed_)
            for (int i = 0; i < n; ++i) bins.add_at<true>(pb[i], p[i]);
        else
            for (int i = 0; i < n; ++i) bins.add_at<false>(pb[i], p[i]);
    }

    // partition() with the bins bin_small kept, moved along with their primitives.
    int partition_small(i4* pb, int axis, int split, int first, int end, FloatBox& left, FloatBox& right) {
        PrimRef* p = prims_.data() + first;
        // The boxes grown in locals, written back once: grown through the references they were
        // stored and reloaded for every primitive (the swaps' stores may alias them), a chain of
        // store-to-load waits in the loop.
        FloatBox l = left, r = right;
        int i = 0, j = end - first - 1;
        for (;;) {
            while (i <= j && pb[i][axis] <= split) l.grow(p[i++].centroid());
            while (i <= j && pb[j][axis] > split) r.grow(p[j--].centroid());
            if (i > j) break;
            std::swap(p[i], p[j]);
            std::swap(pb[i], pb[j]);
            l.grow(p[i++].centroid());
            r.grow(p[j--].centroid());
        }
        left = l;
        right = r;
        return first + i;
    }

    // Hoare partition by the plane after bin `split`, growing each side's centroid box (in
    // locals, as in partition_small).
    int partition(const Binning& g, int axis, int split, int first, int end, FloatBox& left, FloatBox& right) {
        PrimRef* p = prims_.data();
        FloatBox l = left, r = right;
        int i = first, j = end - 1;
        for (;;) {
            while (i <= j && g.bin(p[i], axis) <= split) l.grow(p[i++].centroid());
            while (i <= j && g.bin(p[j], axis) > split) r.grow(p[j--].centroid());
            if (i > j) break;
            std::swap(p[i], p[j]);  // now p[i] belongs left and p[j] right
            l.grow(p[i++].centroid());
            r.grow(p[j--].centroid());
        }
        left = l;
        right = r;
        return i;
    }
};

// The builder's form of the input, and the root's range information, in parallel chunks.
// Throws std::invalid_argument when a primitive's kind or index does not fit a PrimRef.
RangeInfo convert(const std::vector<BvhPrimitive>& in, UninitLargeVector<PrimRef>& out, ThreadBudget& budget) {
    const int n = static_cast<int>(in.size());
    out.resize(in.size());
    const auto run = [&](int lo, int hi, RangeInfo& info, char& out_of_range) {
        unsigned wrong = 0;
        for (int i = lo; i < hi; ++i) {
            const BvhPrimitive& p = in[static_cast<std::size_t>(i)];
            wrong |= static_cast<unsigned>(p.kind > LUZ_KIND_CONE || p.kind < 0) |
                     static_cast<unsigned>(p.index < 0 || p.index > PrimRef::kPayloadMask);
            out[static_cast<std::size_t>(i)] =
                PrimRef::make(round_outwards(p.lo, p.hi), p.kind & 3, p.index & PrimRef::kPayloadMask);
            info.add(out[static_cast<std::size_t>(i)]);
        }
        out_of_range = wrong != 0;
    };
    const int extra = n >= kParallelBinning ? budget.acquire(std::min(n / kParallelBinning, 64) - 1) : 0;
    const int chunks = extra + 1;
    std::vector<RangeInfo> part(static_cast<std::size_t>(chunks));
    // Per chunk, whether a kind or an index was out of range (checked after the join, so that no
    // chunk throws while the others run).
    std::vector<char> bad(static_cast<std::size_t>(chunks), 0);
    {
        std::deque<ParallelTask> tasks;
        const auto chunk_begin = [&](int c) { return static_cast<int>(static_cast<long long>(n) * c / chunks); };
        for (int c = 1; c < chunks; ++c) {
            const int lo = chunk_begin(c), hi = chunk_begin(c + 1);
            RangeInfo* info = &part[static_cast<std::size_t>(c)];
            char* wrong = &bad[static_cast<std::size_t>(c)];
            tasks.emplace_back([&run, lo, hi, info, wrong] { run(lo, hi, *info, *wrong); }, budget);
        }
        run(0, chunk_begin(1), part[0], bad[0]);
        for (ParallelTask& t : tasks) t.join();
    }
    if (std::find(bad.begin(), bad.end(), 1) != bad.end())
        throw std::invalid_argument(
            "a BVH primitive's kind is not a sphere, triangle or cone, or its index is not in [0, 2^28)");
    RangeInfo root;
    for (const RangeInfo& r : part) root.merge(r);
    return root;
}

}  // namespace

BinaryTree build_binary(const std::vector<BvhPrimitive>& primitives, const BvhBuildOptions& options) {
    if (options.bins < 2 || options.bins > kMaxBins) throw std::invalid_argument("BVH bins must be 2 to 32");
    if (primitives.size() > static_cast<std::size_t>(PrimRef::kPayloadMask))
        throw std::invalid_argument("too many primitives for the BVH builder");
    BinaryTree tree;
    if (primitives.empty()) return tree;
    ThreadBudget budget(options.threads);
    const RangeInfo root = convert(primitives, tree.prims, budget);
    Builder builder(tree, options, budget, !root.homogeneous());
    tree.arenas.push_back(std::make_unique<NodeArena>());
    WorkProgress::global().begin("building the BVH", primitives.size());
    tree.root = builder.build(0, static_cast<int>(primitives.size()), root, *tree.arenas.front());
    WorkProgress::global().end();
    return tree;
}

}  // namespace luz::bvh
