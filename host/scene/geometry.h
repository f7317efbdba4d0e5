// Small geometric helpers the loaders share: degeneracy, polygon normals and plane texture axes
// (vertex normals for meshes that have none: smooth_normals.h).
#pragma once

#include "scene.h"

#include <span>

namespace luz {

// True when the triangle has no usable normal (see limits::kDegenerate), or a non-finite corner.
bool degenerate_triangle(const dvec3& a, const dvec3& b, const dvec3& c);

// Scales v to length 1 without overflow or underflow on the way (components near 1e300 or
// 1e-300 are fine); false, leaving v as it was, when v is zero or not finite.
bool normalize_safely(dvec3& v);

// Newell's normal of a closed polygon: twice its vector area. Robust for concave polygons and
// for nearly collinear leading vertices, unlike the normal of the first three.
dvec3 newell_normal(std::span<const dvec3> vertices);

// Sets plane.u_axis and plane.v_axis from plane.normal (unit), deterministically:
// u_axis = the world axis (X, then Y, then Z on ties) least aligned with the normal, made
// perpendicular to it and normalised; v_axis = cross(normal, u_axis).
// With `u_hint` (non-zero), u_axis is the hint made perpendicular to the normal instead;
// a hint (anti)parallel to the normal falls back to the default choice.
void assign_plane_axes(Plane& plane, const dvec3& u_hint = dvec3(0.0));

}  // namespace luz
