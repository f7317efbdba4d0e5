// The ranges every loader and validate_scene enforce, in one place so that the documentation
// (docs/scene-format.md), the loaders' early checks and the final validation cannot disagree.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

namespace luz::limits {

// Image size: 16384 is the largest texture most GPUs take and well past any sane render;
// a larger value is far more likely a typo than a wish.
inline constexpr int kMaxImageSide = 16384;
// N×N stratified rays per pixel.
inline constexpr int kMaxStratified = 16;
// Ray-tree depth (eye ray = 1): the kernels size their explicit ray stack from it.
inline constexpr int kMaxDepth = 16;
// Sample points per area light.
inline constexpr int kMaxAreaSamples = 1024;
// Vertices of one polygon: ear clipping is quadratic to cubic in the count, and no real scene
// needs more (the SPD gears have 144).
inline constexpr std::size_t kMaxPolygonVertices = 1024;
// Largest image texture side.
inline constexpr int kMaxTextureSide = 16384;
// Scene files larger than this are refused before reading (a 1 GiB OBJ is ~30 M triangles).
inline constexpr std::size_t kMaxFileBytes = std::size_t(1) << 30;

// How far a vector the model calls "unit" may be from length 1, and how far from perpendicular
// two vectors the model calls perpendicular may be (|cos|). Loaders normalise, so only
// hand-built scenes come near these.
inline constexpr double kUnitTolerance = 1e-6;
// A triangle is degenerate when |cross(e1, e2)| <= kDegenerate · (longest edge)²: its normal
// would be dominated by rounding.
inline constexpr double kDegenerate = 1e-12;
// Polygons (JSON, NFF) must be planar: every vertex within this fraction of the polygon's
// largest extent from its plane.
inline constexpr double kPlanarity = 1e-4;
// The camera's up vector must make at least this sine with the view direction.
inline constexpr double kMinUpSine = 1e-6;

// The kernels compute in float: a finite double beyond float's range would reach them as an
// infinity. Loaders refuse such numbers with their line; validate_scene refuses what transforms
// or code put there.
inline bool within_float_range(double v) {
    return std::abs(v) <= static_cast<double>(std::numeric_limits<float>::max());
}
inline constexpr char kBeyondFloatRange[] =
    "is beyond float's range (magnitude at most 3.4e38), in which the kernels compute";

}  // namespace luz::limits
