// The BVH builder: every primitive in exactly one leaf, leaves of one kind and at most four
// primitives, every box containing what lies below it, and the SAH cost of a well-built tree
// clearly below that of a degenerate one.
#include "bvh/binned_builder.h"
#include "bvh/bvh4.h"
#include "bvh/prefault.h"
#include "bvh/round_outwards.h"
#include "child_box.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

namespace luz {
namespace {

bool contains(const ChildBox& outer, const glm::dvec3& lo, const glm::dvec3& hi) {
    for (int a = 0; a < 3; ++a)
        if (!(outer.lo[a] <= lo[a] && hi[a] <= outer.hi[a])) return false;
    return true;
}

std::vector<BvhPrimitive> random_primitives(int n, unsigned seed, bool mixed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-100.0, 100.0), size(0.01, 3.0);
    std::vector<BvhPrimitive> prims;
    int counters[3] = {0, 0, 0};
    for (int i = 0; i < n; ++i) {
        const glm::dvec3 c(pos(rng), pos(rng), pos(rng));
        const glm::dvec3 e(size(rng), size(rng), size(rng));
        const int kind = mixed ? i % 3 : LUZ_KIND_TRIANGLE;
        prims.push_back(BvhPrimitive{c - e, c + e, kind, counters[kind]++});
    }
    return prims;
}

// Walks the tree, checking structure; returns the (kind, index) pairs of all leaves.
void check_node(const Bvh4& bvh, const std::vector<BvhPrimitive>& prims, int node, int depth, int& max_depth,
                std::vector<std::pair<int, int>>& seen) {
    ASSERT_GE(node, 0);
    ASSERT_LT(static_cast<std::size_t>(node), bvh.nodes.size());
    max_depth = std::max(max_depth, depth);
    const LuzBvhNode& n = bvh.nodes[static_cast<std::size_t>(node)];
    for (int lane = 0; lane < 4; ++lane) {
        const ChildBox box = child_box(n, lane);
        const int child = n.child[lane];
        if (box.lo[0] > box.hi[0]) {  // empty slot
            EXPECT_EQ(child, 0);
            continue;
        }
        if (child > 0) {
            EXPECT_GT(child, node) << "depth-first order: children follow their parent";
            // The child's own lanes must lie inside this box.
            const LuzBvhNode& c = bvh.nodes[static_cast<std::size_t>(child)];
            for (int l = 0; l < 4; ++l) {
                const ChildBox cb = child_box(c, l);
                if (cb.lo[0] > cb.hi[0]) continue;
                EXPECT_TRUE(
                    contains(box, glm::dvec3(cb.lo[0], cb.lo[1], cb.lo[2]), glm::dvec3(cb.hi[0], cb.hi[1], cb.hi[2])));
            }
            check_node(bvh, prims, child, depth + 1, max_depth, seen);
            continue;
        }
        ASSERT_LT(child, 0);
        const int payload = ~child;
        const int kind = (payload >> 2) & 3, count = (payload & 3) + 1, first = payload >> 4;
        ASSERT_LT(kind, 3);
        // Spheres and triangles: `first` is a block of four slots; cones: the first slot.
        const int slot0 = kind == LUZ_KIND_CONE ? first : 4 * first;
        const auto& order = bvh.order[static_cast<std::size_t>(kind)];
        ASSERT_LE(static_cast<std::size_t>(slot0 + count), order.size());
        if (kind != LUZ_KIND_CONE) {
            for (int i = slot0 + count; i < slot0 + 4; ++i)
                EXPECT_EQ(order[static_cast<std::size_t>(i)], -1) << "an empty lane";
        }
        for (int i = slot0; i < slot0 + count; ++i) {
            const int index = order[static_cast<std::size_t>(i)];
            const auto it = std::find_if(prims.begin(), prims.end(),
                                         [&](const BvhPrimitive& p) { return p.kind == kind && p.index == index; });
            ASSERT_NE(it, prims.end());
            EXPECT_TRUE(contains(box, it->lo, it->hi)) << "a leaf box must contain its primitives";
            seen.emplace_back(kind, index);
        }
    }
}

class BvhStructure : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(BvhStructure, EveryPrimitiveOnceInAContainingLeafOfItsKind) {
    const auto [n, mixed] = GetParam();
    const auto prims = random_primitives(n, 1234u + static_cast<unsigned>(n), mixed);
    const Bvh4 bvh = build_bvh4(prims);
    ASSERT_FALSE(bvh.nodes.empty());
    std::vector<std::pair<int, int>> seen;
    int depth = 0;
    check_node(bvh, prims, 0, 1, depth, seen);
    EXPECT_EQ(depth, bvh.stats.depth);
    EXPECT_EQ(seen.size(), prims.size());
    std::set<std::pair<int, int>> unique(seen.begin(), seen.end());
    EXPECT_EQ(unique.size(), prims.size()) << "no primitive may appear twice";
    EXPECT_GT(bvh.stats.sah_cost, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Sizes, BvhStructure,
                         ::testing::Combine(::testing::Values(1, 2, 3, 4, 5, 17, 100, 5000), ::testing::Bool()));

// The parallel build forks only where a thread is spare, so a different thread count forks
// elsewhere: the tree must not notice. 150,000 primitives exceed both the parallel binning and
// the parallel subtree thresholds (binned_builder.cpp), and clusters make uneven splits.
class BvhThreads : public ::testing::TestWithParam<bool> {};

TEST_P(BvhThreads, TheSameTreeByteForByteForAnyThreadCount) {
    const bool mixed = GetParam();
    auto prims = random_primitives(150000, 99u, mixed);
    for (std::size_t i = 0; i < prims.size(); i += 7) {  // a dense cluster among the scatter
        prims[i].lo *= 0.01;
        prims[i].hi *= 0.01;
    }
    BvhBuildOptions one;
    one.threads = 1;
    const Bvh4 serial = build_bvh4(prims, one);
    for (int threads : {2, 3, 8}) {
        BvhBuildOptions many;
        many.threads = threads;
        const Bvh4 parallel = build_bvh4(prims, many);
        ASSERT_EQ(parallel.nodes.size(), serial.nodes.size()) << threads << " threads";
        EXPECT_EQ(std::memcmp(parallel.nodes.data(), serial.nodes.data(), serial.nodes.size() * sizeof(LuzBvhNode)), 0)
            << threads << " threads: the node arrays differ";
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(parallel.order[static_cast<std::size_t>(k)], serial.order[static_cast<std::size_t>(k)])
                << threads << " threads, kind " << k;
        EXPECT_EQ(parallel.stats.sah_cost, serial.stats.sah_cost);
        EXPECT_EQ(parallel.stats.depth, serial.stats.depth);
    }
    // And the tree is a sound one (the structure checks above, on a tree this size, cost
    // seconds in the linear primitive look-up; the counts suffice here).
    std::size_t slots = 0;
    for (int k = 0; k < 3; ++k)
        for (int index : serial.order[static_cast<std::size_t>(k)]) slots += index >= 0;
    EXPECT_EQ(slots, prims.size());
}

INSTANTIATE_TEST_SUITE_P(Kinds, BvhThreads, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Mixed" : "Triangles"; });

TEST(Bvh, EmptyInputGivesEmptyTree) {
    const Bvh4 bvh = build_bvh4({});
    EXPECT_TRUE(bvh.nodes.empty());
    EXPECT_EQ(bvh.stats.primitives, 0u);
}

TEST(Bvh, CoincidentPrimitivesStillSplitIntoSmallLeaves) {
    std::vector<BvhPrimitive> prims;
    for (int i = 0; i < 64; ++i) prims.push_back(BvhPrimitive{glm::dvec3(-1), glm::dvec3(1), LUZ_KIND_SPHERE, i});
    const Bvh4 bvh = build_bvh4(prims);
    std::vector<std::pair<int, int>> seen;
    int depth = 0;
    check_node(bvh, prims, 0, 1, depth, seen);
    EXPECT_EQ(seen.size(), prims.size());
    EXPECT_LE(depth, 4) << "median splits of identical boxes stay logarithmic";
}

TEST(Bvh, SahCostOfAGridBeatsTheWorstCase) {
    // 4096 unit boxes on a grid: a good tree touches a handful of leaves per ray, far fewer than
    // the 4096 intersections of a flat list.
    std::vector<BvhPrimitive> prims;
    int i = 0;
    for (int x = 0; x < 16; ++x)
        for (int y = 0; y < 16; ++y)
            for (int z = 0; z < 16; ++z) {
                const glm::dvec3 c(3.0 * x, 3.0 * y, 3.0 * z);
                prims.push_back(BvhPrimitive{c - 0.5, c + 0.5, LUZ_KIND_TRIANGLE, i++});
            }
    const Bvh4 bvh = build_bvh4(prims);
    EXPECT_LT(bvh.stats.sah_cost, 100.0);
    EXPECT_LE(bvh.stats.depth, 10);
}

// A leaf's order entries come from the builder's PrimRefs, which carry the kind and the scene
// index in 28 bits: what does not fit is an error, not a wrong slot. The long input is converted in
// chunks on two threads, with the bad primitive in the last one.
TEST(Bvh, AKindOrIndexThePrimRefCannotCarryIsRejected) {
    const auto with = [](int kind, int index, int count) {
        std::vector<BvhPrimitive> prims;
        for (int i = 0; i < count; ++i)
            prims.push_back(BvhPrimitive{glm::dvec3(i), glm::dvec3(i + 1), LUZ_KIND_TRIANGLE, i});
        prims.back().kind = kind;
        prims.back().index = index;
        BvhBuildOptions two;
        two.threads = 2;
        return build_bvh4(prims, two);
    };
    for (int count : {1, 70000}) {
        EXPECT_THROW(with(LUZ_KIND_TRIANGLE, -1, count), std::invalid_argument) << count;
        EXPECT_THROW(with(LUZ_KIND_TRIANGLE, 1 << 28, count), std::invalid_argument) << count;
        EXPECT_THROW(with(LUZ_KIND_PLANE, 0, count), std::invalid_argument) << count;
        EXPECT_THROW(with(-1, 0, count), std::invalid_argument) << count;
        const Bvh4 largest = with(LUZ_KIND_TRIANGLE, (1 << 28) - 1, count);
        EXPECT_EQ(
            std::count(largest.order[LUZ_KIND_TRIANGLE].begin(), largest.order[LUZ_KIND_TRIANGLE].end(), (1 << 28) - 1),
            1)
            << count;
    }
}

TEST(Bvh, BoxesAreRoundedOutwardsToFloat) {
    // A box whose double bounds are not floats must still contain them after conversion.
    const double lo = 0.1, hi = 0.3;  // neither is a float
    const Bvh4 bvh = build_bvh4({BvhPrimitive{glm::dvec3(lo), glm::dvec3(hi), LUZ_KIND_SPHERE, 0}});
    const ChildBox box = child_box(bvh.nodes[0], 0);
    for (int a = 0; a < 3; ++a) {
        EXPECT_LE(static_cast<double>(box.lo[a]), lo);
        EXPECT_GE(static_cast<double>(box.hi[a]), hi);
    }
}

// The four-lane rounding of the builder's input is the next float on the outside of each double:
// the nearest float where it is on the outside already, else std::nextafter of it outwards. On
// the edges (zeros, the denormals, the largest float, overflow, infinities, NaN) and on random
// bit patterns of every exponent; bit for bit, lane 3 zero.
TEST(Bvh, OutwardRoundingIsTheNextFloatOnTheOutside) {
    const auto down = [](double v) {
        const float f = static_cast<float>(v);
        return static_cast<double>(f) > v ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
    };
    const auto up = [](double v) {
        const float f = static_cast<float>(v);
        return static_cast<double>(f) < v ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
    };
    const auto bits = [](float f) { return std::bit_cast<std::uint32_t>(f); };
    const auto check = [&](const glm::dvec3& v) {
        const bvh::FloatBox b = bvh::round_outwards(v, v);
        for (int a = 0; a < 3; ++a) {
            ASSERT_EQ(bits(b.lo[a]), bits(down(v[a]))) << std::hexfloat << v[a];
            ASSERT_EQ(bits(b.hi[a]), bits(up(v[a]))) << std::hexfloat << v[a];
        }
        ASSERT_EQ(bits(b.lo[3]), 0u);
        ASSERT_EQ(bits(b.hi[3]), 0u);
    };
    const double inf = std::numeric_limits<double>::infinity();
    const double fmax = std::numeric_limits<float>::max(), fmin = std::numeric_limits<float>::denorm_min();
    const double edges[] = {0.0,
                            -0.0,
                            std::numeric_limits<double>::denorm_min(),
                            fmin / 3,
                            -fmin / 3,
                            fmin,
                            -fmin,
                            fmin * 1.5,
                            -fmin * 1.5,
                            1e-40,
                            -1e-40,
                            0.1,
                            -0.1,
                            1.0,
                            -1.0,
                            16777217.0,
                            -16777217.0,
                            fmax,
                            -fmax,
                            fmax * 1.0000001,
                            -fmax * 1.0000001,
                            1e39,
                            -1e39,
                            inf,
                            -inf,
                            std::nan("")};
    for (double x : edges)
        for (double y : edges) check(glm::dvec3(x, y, -x));
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < 200000; ++i) {
        const double any = std::bit_cast<double>(rng());  // every exponent, NaNs and infinities
        const double scaled = std::ldexp(unit(rng), static_cast<int>(rng() % 300) - 150);
        check(glm::dvec3(any, scaled, static_cast<float>(scaled)));
    }
}

// resize_prefaulted is `resize`: the size, the zeros, the capacity, for one and several threads,
// below and above the size at which the threads share the populating.
TEST(Bvh, APrefaultedVectorIsAResizedOne) {
    for (std::size_t n :
         {std::size_t{0}, std::size_t{1}, std::size_t{1000}, (std::size_t{5} << 20) / sizeof(LuzBvhNode) + 3}) {
        for (int threads : {1, 2, 3}) {
            std::vector<LuzBvhNode> v;
            bvh::resize_prefaulted(v, n, threads);
            ASSERT_EQ(v.size(), n);
            EXPECT_EQ(v.capacity(), n);
            const LuzBvhNode zero{};
            std::size_t nonzero = 0;
            for (const LuzBvhNode& node : v) nonzero += std::memcmp(&node, &zero, sizeof zero) != 0;
            EXPECT_EQ(nonzero, 0u) << n << " nodes, " << threads << " threads";
        }
    }
}

// The builder's node keeps its range in its box's unused lanes: any range of the builder's
// limit reads back exactly (small ints are denormal bit patterns, large ones normal floats),
// and the box's own lanes and area are the box's.
TEST(Bvh, BuildNodeKeepsItsRangeBesideItsBox) {
    bvh::FloatBox box;
    box.lo = bvh::f4{-1.5f, 0.25f, 3.0f, 7.0f};
    box.hi = bvh::f4{2.0f, 0.5f, 3.125f, -9.0f};
    for (const int value : {0, 1, 5, (1 << 23) - 1, 1 << 23, 0x0FFFFFFF}) {
        bvh::BuildNode node;
        node.set(box, value, 0x0FFFFFFF - value);
        EXPECT_EQ(node.first(), value);
        EXPECT_EQ(node.count(), 0x0FFFFFFF - value);
        for (int a = 0; a < 3; ++a) {
            EXPECT_EQ(node.box.lo[a], box.lo[a]);
            EXPECT_EQ(node.box.hi[a], box.hi[a]);
        }
        EXPECT_EQ(node.area(), box.area());
        EXPECT_EQ(node.area(), 2.0 * (3.5 * 0.25 + 0.25 * 0.125 + 0.125 * 3.5));
        EXPECT_TRUE(node.leaf());
    }
}

}  // namespace
}  // namespace luz
