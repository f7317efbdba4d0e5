// The scene's primitives converted to Real, and their intersection routines (one file each).
//
// Every routine comes in two halves, as in "Ray Tracing in One Weekend" plus pbrt's habit:
//   intersect_*  answers "where along the ray?" (the distance, and a triangle's barycentrics),
//                cheaply, for every candidate;
//   *_hit        fills the full Hit record for the one candidate that won: point, normals, uv
//                and the bound on the point's rounding error that spawned rays are offset by.
#pragma once

#include "reference.h"

#include <optional>

namespace luz::ref {

template <class Real>
struct SphereShape {
    Vec3<Real> centre{0};
    Real radius = 1;
    int material = 0;
};

template <class Real>
struct PlaneShape {
    Vec3<Real> point{0};
    Vec3<Real> normal{0, 1, 0};
    Vec3<Real> u_axis{1, 0, 0};
    Vec3<Real> v_axis{0, 0, 1};
    int material = 0;
};

template <class Real>
struct ConeShape {
    Vec3<Real> base{0};
    Vec3<Real> apex{0, 1, 0};
    Real base_radius = 1;
    Real apex_radius = 1;
    int material = 0;
};

// One triangle of a mesh, with what shading needs copied next to it.
template <class Real>
struct TriangleShape {
    Vec3<Real> p[3];
    bool has_normals = false;
    Vec3<Real> n[3];  // unit vertex normals, when has_normals
    // The vertex normals shade it (has_normals and a material that is not flat): the face normal
    // is then turned to the interpolated normal's side (triangle.cpp, pbrt's rule).
    bool smooth = false;
    bool has_uvs = false;
    glm::dvec2 uv[3]{};  // when has_uvs
    int material = 0;
};

// A candidate hit: the distance, and for triangles the barycentrics of p1 and p2.
template <class Real>
struct Candidate {
    Real t = 0;
    Real b1 = 0, b2 = 0;
};

template <class Real>
std::optional<Candidate<Real>> intersect_sphere(const SphereShape<Real>&, const Ray<Real>&);
template <class Real>
std::optional<Candidate<Real>> intersect_plane(const PlaneShape<Real>&, const Ray<Real>&);
template <class Real>
std::optional<Candidate<Real>> intersect_cone(const ConeShape<Real>&, const Ray<Real>&);
template <class Real>
std::optional<Candidate<Real>> intersect_triangle(const TriangleShape<Real>&, const Ray<Real>&);

template <class Real>
Hit<Real> sphere_hit(const SphereShape<Real>&, const Ray<Real>&, const Candidate<Real>&);
template <class Real>
Hit<Real> plane_hit(const PlaneShape<Real>&, const Ray<Real>&, const Candidate<Real>&);
template <class Real>
Hit<Real> cone_hit(const ConeShape<Real>&, const Ray<Real>&, const Candidate<Real>&);
template <class Real>
Hit<Real> triangle_hit(const TriangleShape<Real>&, const Ray<Real>&, const Candidate<Real>&);

// The rounding-error bound of a vertex position taken as a hit point (Gouraud's vertex shading
// casts shadow rays from the vertices): as if reconstructed from barycentrics (1, 0, 0).
template <class Real>
Vec3<Real> vertex_error(const Vec3<Real>& p);

}  // namespace luz::ref
