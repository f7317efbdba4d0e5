#include "polygon.h"

#include "geometry.h"
#include "limits.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace luz {

namespace {

struct P2 {
    double x, y;
};

double cross2(const P2& o, const P2& a, const P2& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Inside or on the boundary of the counter-clockwise triangle (a, b, c), with tolerance eps on
// the edge functions.
bool in_triangle(const P2& p, const P2& a, const P2& b, const P2& c, double eps) {
    return cross2(a, b, p) >= -eps && cross2(b, c, p) >= -eps && cross2(c, a, p) >= -eps;
}

bool same_point(const P2& a, const P2& b) { return a.x == b.x && a.y == b.y; }

// The polygon's plane: its unit normal and size, or an error in out.error (too few vertices,
// non-finite, no area, or farther from planar than `planarity_tolerance`; out.non_planarity is set).
struct PolygonPlane {
    dvec3 normal{0.0};
    double extent = 0.0;
};

std::optional<PolygonPlane> polygon_plane(std::span<const dvec3> v, double planarity_tolerance, Triangulation& out) {
    if (v.size() < 3) {
        out.error = "has fewer than 3 vertices";
        return std::nullopt;
    }
    dvec3 lo = v[0], hi = v[0];
    for (const dvec3& p : v) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            out.error = "has a non-finite vertex";
            return std::nullopt;
        }
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    const dvec3 newell = newell_normal(v);
    const double area2 = glm::length(newell);
    if (!(extent > 0.0) || !(area2 > limits::kDegenerate * extent * extent) || !std::isfinite(area2)) {
        out.error = "has no area (its vertices are collinear or coincide)";
        return std::nullopt;
    }
    const dvec3 normal = newell / area2;

    // Planarity: distance of each vertex from the plane through the centroid.
    dvec3 centroid(0.0);
    for (const dvec3& p : v) centroid += p;
    centroid /= static_cast<double>(v.size());
    double worst = 0.0;
    for (const dvec3& p : v) worst = std::max(worst, std::abs(glm::dot(p - centroid, normal)));
    out.non_planarity = worst / extent;
    if (planarity_tolerance >= 0.0 && out.non_planarity > planarity_tolerance) {
        std::ostringstream s;
        s << "is not planar: a vertex is " << out.non_planarity << " of the polygon's size from its plane (at most "
          << planarity_tolerance << " allowed)";
        out.error = s.str();
        return std::nullopt;
    }
    return PolygonPlane{normal, extent};
}

// The vertices projected onto the coordinate plane the normal is most aligned with, keeping the
// winding counter-clockwise in 2D.
std::vector<P2> project(std::span<const dvec3> v, const dvec3& normal) {
    int drop = 2;
    if (std::abs(normal.x) >= std::abs(normal.y) && std::abs(normal.x) >= std::abs(normal.z))
        drop = 0;
    else if (std::abs(normal.y) >= std::abs(normal.z))
        drop = 1;
    const int ax = (drop + 1) % 3, ay = (drop + 2) % 3;
    const bool flip = normal[drop] < 0.0;
    std::vector<P2> p(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) p[i] = {v[i][ax], flip ? -v[i][ay] : v[i][ay]};
    return p;
}

// The ring of vertex indices, without consecutive repeats (nor the last repeating the first).
std::vector<int> vertex_ring(const std::vector<P2>& p) {
    std::vector<int> ring;
    ring.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!ring.empty() && same_point(p[static_cast<std::size_t>(ring.back())], p[i])) continue;
        ring.push_back(static_cast<int>(i));
    }
    while (ring.size() > 1 &&
           same_point(p[static_cast<std::size_t>(ring.front())], p[static_cast<std::size_t>(ring.back())])) {
        ring.pop_back();
    }
    return ring;
}

// Ear clipping over the ring (eps: the tolerance for a zero cross product); the triangles, or
// an error, into `out`.
void clip_ears(const std::vector<P2>& p, std::vector<int> ring, double eps, Triangulation& out) {
    auto at = [&](std::size_t k) -> const P2& { return p[static_cast<std::size_t>(ring[k])]; };
    // An ear at i contains no other remaining vertex (only reflex ones can be inside; a vertex
    // at the same place as a corner, as where a hole is bridged, does not count).
    auto is_ear = [&](std::size_t ip, std::size_t i, std::size_t in) {
        const std::size_t m = ring.size();
        for (std::size_t k = 0; k < m; ++k) {
            if (k == ip || k == i || k == in) continue;
            const P2& q = at(k);
            if (same_point(q, at(ip)) || same_point(q, at(i)) || same_point(q, at(in))) continue;
            const std::size_t kp = (k + m - 1) % m, kn = (k + 1) % m;
            if (cross2(at(kp), q, at(kn)) > eps) continue;  // convex: cannot be inside
            if (in_triangle(q, at(ip), at(i), at(in), eps)) return false;
        }
        return true;
    };
    std::size_t guard = 0;  // vertices examined since the last ear was cut
    std::size_t i = 0;
    while (ring.size() >= 3) {
        const std::size_t m = ring.size();
        const std::size_t ip = (i + m - 1) % m, in = (i + 1) % m;
        const double turn = cross2(at(ip), at(i), at(in));
        if (std::abs(turn) <= eps) {
            // Collinear (or a zero-width spike): the vertex adds no area; drop it.
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
            if (i >= ring.size()) i = 0;
            guard = 0;
            continue;
        }
        if (turn > 0.0 && is_ear(ip, i, in)) {
            out.triangles.push_back({ring[ip], ring[i], ring[in]});
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
            if (i >= ring.size())
                i = 0;
            else if (i > 0)
                --i;  // the previous vertex may have become an ear
            guard = 0;
            continue;
        }
        if (++guard > ring.size()) {
            out.triangles.clear();
            out.error = "intersects itself (no ear left to clip)";
            return;
        }
        i = (i + 1) % ring.size();
    }
}

}  // namespace

Triangulation triangulate_polygon(std::span<const dvec3> v, double planarity_tolerance) {
    Triangulation out;
    const std::optional<PolygonPlane> plane = polygon_plane(v, planarity_tolerance, out);
    if (!plane) return out;
    if (v.size() == 3) {
        if (degenerate_triangle(v[0], v[1], v[2]))
            out.error = "has no area (its vertices are collinear or coincide)";
        else
            out.triangles.push_back({0, 1, 2});
        return out;
    }
    const std::vector<P2> p = project(v, plane->normal);
    // Cross products scale with the square of the size: one tolerance for "zero".
    const double eps = limits::kDegenerate * plane->extent * plane->extent;
    clip_ears(p, vertex_ring(p), eps, out);
    if (out.triangles.empty() && out.error.empty()) out.error = "has no area (its vertices are collinear or coincide)";
    return out;
}

}  // namespace luz
