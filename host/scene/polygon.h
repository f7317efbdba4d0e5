// Triangulation of planar polygons (convex or concave) by ear clipping, for JSON polygons, NFF
// `p`/`pp` and OBJ faces with more than three vertices.
#pragma once

#include "scene.h"

#include <span>
#include <string>
#include <vector>

namespace luz {

struct Triangulation {
    // Index triples into the input vertices, wound like the polygon (their geometric normals
    // point the way of the polygon's Newell normal). Collinear and repeated vertices are used
    // by no triangle, so every triangle has a usable normal.
    std::vector<glm::ivec3> triangles;
    // Empty when the polygon was triangulated; otherwise why not ("is not planar: ...",
    // "has no area", "intersects itself"). triangles is then empty.
    std::string error;
    // Distance of the farthest vertex from the polygon's plane, relative to the polygon's
    // largest extent (0 for triangles).
    double non_planarity = 0.0;
};

// `planarity_tolerance` is the largest non_planarity accepted (limits::kPlanarity for JSON and
// NFF); pass a negative value to triangulate non-planar polygons anyway (OBJ faces, which are
// often slightly warped quads), projected onto the plane of their Newell normal.
// At most limits::kMaxPolygonVertices vertices; callers check the count first.
Triangulation triangulate_polygon(std::span<const dvec3> vertices, double planarity_tolerance);

}  // namespace luz
