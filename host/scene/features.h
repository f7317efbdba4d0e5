// What a scene uses, computed in one place: the kernels are compiled with exactly these
// features (host/render/build_options.cpp turns them into -D switches) and `luz info` prints them.
#pragma once

#include "scene.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace luz {

struct SceneFeatures {
    // counts
    // triangles and meshes count those stored: the world's, and once each the meshes instances draw
    std::size_t spheres = 0, planes = 0, cones = 0, triangles = 0, meshes = 0;
    // instancing (LUZ_HAS_INSTANCES): instances of prototypes, the triangles stored once for them
    // (in `triangles` too) and those the instances draw (as if flattened)
    std::size_t instances = 0, prototype_triangles = 0, instanced_triangles = 0;
    std::size_t point_lights = 0, directional_lights = 0, rectangle_lights = 0, sphere_lights = 0;
    std::size_t materials = 0, textures = 0;

    // lighting
    bool phong = false, blinn = false;  // specular models in use (with Ks > 0)
    bool attenuation = false;           // some light has f(d) != 1
    // rays
    bool reflection = false;                                    // some material spawns a mirror ray
    bool refraction = false;                                    // some material refracts (Snell)
    bool interpolated = false, filtered = false, mask = false;  // transparency modes in use
    bool transparent_shadows = false;  // some occluder lets light through (and !opaque_shadows)
    bool cutoff = false;               // secondary rays below a weight are not traced
    // surfaces
    bool flat = false, gouraud = false, smooth = false;  // triangle shading modes in use
    bool image_textures = false, checker_textures = false;
    bool spd_combine = false;  // some material uses the SPD's additive weights

    // precision (docs/error-bounds.md): some sphere's float hit point would be off by more than
    // kPrecisionShare of the scene's smallest feature, so its kernels test and re-project
    // spheres in double (LUZ_SPHERE_FP64, on devices with cl_khr_fp64)
    bool sphere_fp64 = false;
    std::string precision_object;  // "<source>: sphere 3 (radius 1e+06, ...)": the worst sphere
    bool beyond_double = false;    // not even double places it within that share (validation
                                   // refuses such a scene: sphere_beyond_double below)

    // The same for triangles: the largest triangle's longest edge is over kTriangleFloatRatio
    // times the smallest of the other objects (spheres' radii, cones' and other meshes' and
    // instances' sizes; a ground polygon 2e8 across under a unit scene, or a unit tile an instance
    // scales by 1e8: instances are judged in world space), so its kernels test triangles and take
    // their hit points in double (LUZ_TRIANGLE_FP64, on devices with cl_khr_fp64). A triangle's own size, not its
    // distance from the origin: a mesh of 1e-3 edges at coordinates of 30 renders right in float.
    bool triangle_fp64 = false;
    std::string triangle_precision_object;  // "<source>: mesh 0 (\"ground\") triangle 1 (longest edge ...)"
    bool triangle_beyond_double = false;    // not even double places it (validation refuses such a
                                            // scene: triangle_beyond_double below)

    PixelSampling sampling = PixelSampling::Centre;
    int max_depth = 1;
    int max_branching = 0;    // secondary rays one hit can spawn (0, 1 or 2)
    int ray_stack_depth = 1;  // entries the explicit ray stack needs: 1 + (depth-1)·(branching-1)

    std::size_t lights() const { return point_lights + directional_lights + rectangle_lights + sphere_lights; }
    bool area_lights() const { return rectangle_lights + sphere_lights > 0; }
    bool straight_transmission() const { return interpolated || filtered; }

    // One line per feature group, for `luz info` and `--verbose`.
    std::vector<std::string> describe() const;
};

SceneFeatures analyse_features(const Scene& scene);

// The share of the scene's smallest feature (a sphere's radius, a cone's size, a triangle's
// longest edge) that a sphere's hit point may be off by before its kernels need double: 1e-3
// keeps a shadow's edge within a pixel of a 1000-pixel view of that feature.
inline constexpr double kPrecisionShare = 1e-3;

// How many times the smallest feature of the other objects a triangle's longest edge may be
// before the float kernels' image stops matching the reference: measured, not derived
// (docs/error-bounds.md, "Triangles in double"): grounds of half-size 1e3 ... 1e9 under a unit
// scene, right at ratio 4e4 (92.7 dB), under 40 dB at 4e5.
inline constexpr double kTriangleFloatRatio = 1e5;

// A sphere that not even double places within kPrecisionShare of the scene's smallest feature
// (a ground of radius 1e20 under a unit scene: double rounds o − c by u·1e20 = 1e4 units). The
// kernels and the reference would both render it wrong, so validation refuses the scene with
// what this says (host/scene/validate.cpp).
struct SphereBeyondDouble {
    std::size_t index = 0;
    double magnitude = 0;  // |c| + r
    double feature = 0;    // the scene's smallest feature other than the sphere itself
    double ratio = 0;      // magnitude / feature
    double max_ratio = 0;  // the largest ratio double places within kPrecisionShare
};
// The first such sphere, or none.
std::optional<SphereBeyondDouble> sphere_beyond_double(const Scene& scene);

// The same for triangles: a triangle whose longest edge (in world space) is over 1e13 times the
// smallest feature of the other objects (a ground polygon of half-size 1e13 under a unit scene
// renders at 35 dB even in double, docs/error-bounds.md). Refused by validation, as such spheres
// are: neither engine renders it right.
struct TriangleBeyondDouble {
    std::string where;   // where the loader read the mesh or instance ("scene.json: /objects/0"),
                         // or the scene's file where it does not say (NFF polygons, code)
    std::string object;  // "mesh 0 (\"ground\") triangle 1", "instance 2 (of \"tile\") triangle 0"
    double edge = 0;     // its longest edge in world space
    double feature = 0;  // the smallest feature of the other objects
    double ratio = 0;    // edge / feature
    double max_ratio = 0;
};
// The largest triangle, where it is beyond double, or none.
std::optional<TriangleBeyondDouble> triangle_beyond_double(const Scene& scene);

}  // namespace luz
