// Vertex normals for meshes that have none, computed as modelling tools do: smoothing groups and
// a crease angle (Blender's auto-smooth) decide which faces around a vertex share a normal, so
// that a sharp CAD edge or a box corner stays sharp while a curved surface is smoothed.
#pragma once

#include "scene.h"

#include <vector>

namespace luz {

struct CornerNormals {
    std::vector<dvec3> normals;         // unit
    std::vector<glm::ivec3> triangles;  // per triangle, its corners' normals; (-1, -1, -1) when flat
};

// An edge is smooth when exactly two triangles share it, running opposite ways (consistent
// winding), both in the same smoothing group (groups[t] >= 0; -1 marks a flat triangle), with
// face normals at most crease_deg apart. Boundary, non-manifold and inconsistently wound edges
// are sharp, as in Blender. The corners around a vertex that smooth edges connect form a fan
// and share one normal: the normalised sum of the fan's unnormalised cross products (face
// normals weighted by area); where that sum vanishes each corner takes its own face normal.
// Triangles must not be degenerate (the loaders skip those).
CornerNormals smooth_normals(const std::vector<dvec3>& positions, const std::vector<glm::ivec3>& triangles,
                             const std::vector<int>& groups, double crease_deg);

}  // namespace luz
