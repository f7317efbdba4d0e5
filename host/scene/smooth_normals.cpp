#include "smooth_normals.h"

#include "geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <utility>

namespace luz {

namespace {

// One directed edge of a triangle, from corner k to corner k + 1, keyed by its two vertices
// in increasing order so that the triangles on both sides of an edge sort next to each other.
struct HalfEdge {
    std::uint64_t key;
    std::uint32_t triangle;
    std::uint8_t corner;
    bool ascending;  // runs from the smaller vertex index to the larger
};

class CornerSets {  // union-find over the corners 3t + k
public:
    explicit CornerSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::uint32_t{0}); }
    std::uint32_t find(std::uint32_t i) {
        while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
        return i;
    }
    void join(std::uint32_t a, std::uint32_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent_[std::max(a, b)] = std::min(a, b);
    }

private:
    std::vector<std::uint32_t> parent_;
};

std::uint32_t corner(std::uint32_t triangle, int k) { return 3 * triangle + static_cast<std::uint32_t>(k); }

struct FaceNormals {
    std::vector<dvec3> area;  // twice the area times the face normal
    std::vector<dvec3> unit;  // the face normal; zero for a degenerate face (it shares no edge)
};

FaceNormals face_normals(const std::vector<dvec3>& positions, const std::vector<glm::ivec3>& triangles) {
    const std::size_t n = triangles.size();
    FaceNormals f{std::vector<dvec3>(n), std::vector<dvec3>(n)};
    for (std::size_t t = 0; t < n; ++t) {
        const auto p = [&](int k) { return positions[static_cast<std::size_t>(triangles[t][k])]; };
        f.area[t] = glm::cross(p(1) - p(0), p(2) - p(0));
        f.unit[t] = f.area[t];
        if (!normalize_safely(f.unit[t])) f.unit[t] = dvec3(0.0);
    }
    return f;
}

// The half-edges bucketed by their smaller vertex (a counting sort: linear, where a sort of
// all of them cost a tenth of a large OBJ's load), then each small bucket sorted by the other:
// the two sides of an edge end up next to each other.
std::vector<HalfEdge> sorted_half_edges(std::size_t vertices, const std::vector<glm::ivec3>& triangles) {
    const std::size_t n = triangles.size();
    const auto ends = [&](std::size_t t, int k) {
        const auto a = static_cast<std::uint32_t>(triangles[t][k]);
        const auto b = static_cast<std::uint32_t>(triangles[t][(k + 1) % 3]);
        return std::pair{a, b};
    };
    std::vector<std::uint32_t> start(vertices + 1, 0);
    for (std::size_t t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k) ++start[std::min(ends(t, k).first, ends(t, k).second) + 1];
    for (std::size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
    std::vector<HalfEdge> edges(3 * n);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < n; ++t) {
        for (int k = 0; k < 3; ++k) {
            const auto [a, b] = ends(t, k);
            const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
            edges[fill[lo]++] = {lo << 32 | hi, static_cast<std::uint32_t>(t), static_cast<std::uint8_t>(k), a < b};
        }
    }
    for (std::size_t v = 0; v < vertices; ++v) {
        std::sort(edges.begin() + start[v], edges.begin() + start[v + 1], [](const HalfEdge& x, const HalfEdge& y) {
            return x.key != y.key ? x.key < y.key : x.triangle < y.triangle;
        });
    }
    return edges;
}

// The fans: corners joined across every smooth edge.
CornerSets fans_across_smooth_edges(const std::vector<HalfEdge>& edges, const FaceNormals& faces,
                                    const std::vector<int>& groups, double crease_deg) {
    // At the crease angle itself an edge is still smooth; 180° smooths every edge of a group.
    const double min_cos = crease_deg >= 180.0 ? -2.0 : std::cos(crease_deg * std::numbers::pi / 180.0);
    const std::vector<dvec3>& unit = faces.unit;
    const auto smooth = [&](const HalfEdge& e, const HalfEdge& f) {
        const bool same_group = groups[e.triangle] >= 0 && groups[e.triangle] == groups[f.triangle];
        const bool both_have_area = unit[e.triangle] != dvec3(0.0) && unit[f.triangle] != dvec3(0.0);
        return e.ascending != f.ascending && same_group && both_have_area &&
               glm::dot(unit[e.triangle], unit[f.triangle]) >= min_cos;
    };
    CornerSets fans(3 * unit.size());
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i + 1;
        while (j < edges.size() && edges[j].key == edges[i].key) ++j;
        if (j - i == 2 && smooth(edges[i], edges[i + 1])) {
            // e runs from its corner k to k + 1 and f the other way: e's start is f's end.
            const HalfEdge &e = edges[i], &f = edges[i + 1];
            fans.join(corner(e.triangle, e.corner), corner(f.triangle, (f.corner + 1) % 3));
            fans.join(corner(e.triangle, (e.corner + 1) % 3), corner(f.triangle, f.corner));
        }
        i = j;
    }
    return fans;
}

// One normal per fan (indexed by its root corner): the sum of its faces' area normals, not yet
// normalised. Flat triangles (group < 0) keep (-1, -1, -1).
CornerNormals summed_fan_normals(CornerSets& fans, const FaceNormals& faces, const std::vector<int>& groups) {
    const std::size_t n = faces.area.size();
    CornerNormals out;
    out.triangles.assign(n, glm::ivec3(-1));
    std::vector<int> normal_of_root(3 * n, -1);
    for (std::uint32_t t = 0; t < n; ++t) {
        if (groups[t] < 0) continue;
        for (int k = 0; k < 3; ++k) {
            int& index = normal_of_root[fans.find(corner(t, k))];
            if (index < 0) {
                index = static_cast<int>(out.normals.size());
                out.normals.push_back(dvec3(0.0));
            }
            out.normals[static_cast<std::size_t>(index)] += faces.area[t];
            out.triangles[t][k] = index;
        }
    }
    return out;
}

// Normalises each fan's sum; where a fan's faces cancel, each of its corners takes its own face's
// normal instead.
void normalise_fans(CornerNormals& out, const FaceNormals& faces) {
    std::vector<bool> cancelled(out.normals.size());
    for (std::size_t i = 0; i < out.normals.size(); ++i) cancelled[i] = !normalize_safely(out.normals[i]);
    for (std::uint32_t t = 0; t < out.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            int& index = out.triangles[t][k];
            if (index < 0 || !cancelled[static_cast<std::size_t>(index)]) continue;
            index = static_cast<int>(out.normals.size());
            out.normals.push_back(faces.unit[t]);
        }
    }
}

}  // namespace

CornerNormals smooth_normals(const std::vector<dvec3>& positions, const std::vector<glm::ivec3>& triangles,
                             const std::vector<int>& groups, double crease_deg) {
    const FaceNormals faces = face_normals(positions, triangles);
    CornerSets fans =
        fans_across_smooth_edges(sorted_half_edges(positions.size(), triangles), faces, groups, crease_deg);
    CornerNormals out = summed_fan_normals(fans, faces, groups);
    normalise_fans(out, faces);
    return out;
}

}  // namespace luz
