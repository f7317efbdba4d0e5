// The reference renderer: the oracle every OpenCL kernel is judged against.
//
// A scalar, recursive Whitted ray tracer that implements the seed's model (docs/model.md) with every
// convention of host/scene/scene.h, written for reading rather than speed. It shares the Scene
// description with the host and nothing else: no intersection, shading or sampling code.
//
// It is a template on the scalar type used for geometry. `Renderer<double>` is the oracle;
// `Renderer<float>` exists so that the error due to precision alone can be measured against it.
//
// Usage:
//   luz::ref::Renderer<double> renderer(scene);
//   luz::ref::RayCounts counts;
//   luz::Image image = renderer.render(&counts);      // all cores, rows split between threads
//
// The stage functions (camera_ray, intersect, occluded, shade_local, children, trace) are public
// so that the kernels' stage kernels can be cross-checked one by one. Pixel coordinates (px, py)
// are the address of the eye sample: they decide the mask (screen-door) pattern for every ray of
// that sample's tree.
#pragma once

#include "vec.h"

#include "image/image.h"
#include "scene/scene.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

namespace luz::ref {

// The ray counters of scene.h ("The ray tree and its counters"), the same the kernels keep.
struct RayCounts {
    std::uint64_t eye = 0;        // camera rays cast
    std::uint64_t eye_hit = 0;    // camera rays that hit a surface
    std::uint64_t shadow = 0;     // shadow ray segments traced
    std::uint64_t reflected = 0;  // mirror rays spawned (total internal reflection included)
    std::uint64_t refracted = 0;  // transmitted rays spawned (bent or straight)
    // Not rays: eye samples whose ray or colour was not finite (NaN or Inf) and were replaced by
    // black, plus shadow rays given up as blocked because they crossed more surfaces than the
    // scene has (which only a robustness bug could cause). Zero in a healthy render.
    std::uint64_t invalid = 0;

    std::uint64_t total() const { return eye + shadow + reflected + refracted; }
    RayCounts& operator+=(const RayCounts& o) {
        eye += o.eye;
        eye_hit += o.eye_hit;
        shadow += o.shadow;
        reflected += o.reflected;
        refracted += o.refracted;
        invalid += o.invalid;
        return *this;
    }
};

// Primitive kinds, in the order used to break ties between hits at exactly the same distance.
enum class Kind : std::uint8_t { Sphere, Triangle, Cone, Plane };

// A ray o + t·d with t in the open interval (tmin, tmax). The reference keeps d unit length.
template <class Real>
struct Ray {
    Vec3<Real> origin{0};
    Vec3<Real> direction{0, 0, -1};
    Real tmin = 0;
    Real tmax = std::numeric_limits<Real>::infinity();

    Vec3<Real> at(Real t) const { return origin + t * direction; }
};

// What a ray hit. Normals are those of the surface, not turned towards the ray: shading decides
// the side (scene.h: two-sided surfaces).
template <class Real>
struct Hit {
    Real t = 0;
    Kind kind = Kind::Sphere;
    int index = 0;  // into the Scene's array of that kind; triangles numbered over Scene::meshes
                    // in order, flattened (mesh 0's triangles first)
    Vec3<Real> point{0};
    Vec3<Real> geometric_normal{0};  // unit; spheres and cones outward, planes their normal,
                                     // triangles ±normalize(cross(p1 − p0, p2 − p0)) (triangle.cpp)
    Vec3<Real> shading_normal{0};    // unit; the interpolated vertex normal for triangles that
                                     // have vertex normals, else the geometric normal
    Real u = 0, v = 0;               // triangles: barycentrics of p1 and p2; spheres, cones and planes: uv
    Vec2<Real> uv{0};                // texture coordinates (scene.h's per-shape rule)
    // A conservative bound, per coordinate, on the rounding error of `point`: what the spawned
    // rays' origins are moved off the surface by (docs/reference.md, "Spawned rays").
    Vec3<Real> error{0};
    int material = 0;
};

// A secondary ray a hit spawns and the weight its colour is multiplied by at this hit.
template <class Real>
struct SecondaryRay {
    Ray<Real> ray;
    Color weight{0.0};
};

// How one hit combines its colour (scene.h "How a hit combines its local colour"):
//   I = local_weight·local + mirror.weight·I_mirror + transmitted.weight·I_transmitted
// A ray is present only where its weight at this hit has a positive channel; trace() also applies
// the depth limit and the cut-off to the accumulated weight before spawning it.
template <class Real>
struct Children {
    Color local_weight{1.0};
    std::optional<SecondaryRay<Real>> mirror;
    std::optional<SecondaryRay<Real>> transmitted;
    bool total_internal_reflection = false;  // the transmitted share went to the mirror ray
};

enum class Acceleration : std::uint8_t {
    Bvh,         // a binary BVH over spheres, triangles and cones (planes are always tested)
    BruteForce,  // every primitive for every ray: the BVH's own oracle
};

struct Options {
    Acceleration acceleration = Acceleration::Bvh;
    // render() also fills Image::alpha with each pixel's coverage: the fraction of its eye rays
    // that hit a surface (SpdCorners: the mean of its four corners'), as the kernels' film holds it.
    bool alpha = false;
};

template <class Real>
class World;  // the scene converted to Real, with its BVH (world.h)

template <class Real>
class Renderer {
public:
    // Converts the scene's geometry to Real and builds the BVH. The scene is copied: the
    // renderer does not refer to it afterwards. Expects a validated scene (validate_scene).
    explicit Renderer(const Scene& scene, Options options = {});
    ~Renderer();
    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;

    // The whole image, as the camera's sampling mode says (SpdCorners: each of the
    // (W+1)·(H+1) corners traced once). threads = 0: one per core. The result does not depend
    // on the number of threads. `counts` (optional) receives the sum over the image. `cancel`
    // (optional, e.g. set by Ctrl-C) stops at the next row: the rows done are kept, the rest stay
    // black, and *cancelled says whether that happened. `row_done` (optional) is called with each
    // finished row (of corners, for SpdCorners), on the thread that rendered it: several threads
    // may call it at once.
    Image render(RayCounts* counts = nullptr, int threads = 0, const std::atomic<bool>* cancel = nullptr,
                 bool* cancelled = nullptr, const std::function<void(int row)>& row_done = nullptr) const;

    // One pixel, bit for bit what render() stores for it (after conversion to float). For
    // SpdCorners it traces the pixel's four corners, so it counts 4 eye rays.
    Color render_pixel(int x, int y, RayCounts* counts = nullptr) const;

    // ---- stages ------------------------------------------------------------------------------
    // The eye ray through the image-plane point (sx, sy) in pixel units (scene.h's camera rule).
    Ray<Real> camera_ray(double sx, double sy) const;

    // The closest hit in (tmin, tmax), or none. Mask surfaces dropped at pixel (px, py) are
    // absent. Ties in t go to the smaller (kind, index), so the BVH and brute force agree exactly.
    std::optional<Hit<Real>> intersect(const Ray<Real>& ray, int px, int py) const;

    // Whether any opaque surface lies in (tmin, tmax). Transparent surfaces (those that let light
    // through, unless Scene::opaque_shadows) and dropped mask surfaces are not opaque.
    bool occluded(const Ray<Real>& ray, int px, int py) const;

    // The light that reaches `target` from `origin` (offset off its surface already) through the
    // scene: 1 when unblocked, 0 when an opaque surface is in the way, the product of kt (kt·Ot
    // for Filtered) over the transparent surfaces crossed otherwise. target_at_infinity: `target`
    // is a direction (directional lights). Counts one shadow ray per segment traced.
    Color shadow_transmission(const Vec3<Real>& origin, const Vec3<Real>& target, bool target_at_infinity, int px,
                              int py, RayCounts* counts) const;

    // Local colour at a hit: Ka·Ia + the sum over lights and their samples, with shadow rays
    // (Gouraud triangles: evaluated at the three vertices, then interpolated). No secondary rays.
    Color shade_local(const Ray<Real>& ray, const Hit<Real>& hit, int px, int py, RayCounts* counts) const;

    // The secondary rays of a hit and the weights of its combination rule.
    Children<Real> children(const Ray<Real>& ray, const Hit<Real>& hit) const;

    // The colour a ray of depth `depth` (eye ray = 1) carries, recursively; `weight` is its
    // accumulated weight (1 for an eye ray), used for the spawning rules of scene.h. A ray with a
    // NaN or Inf component or a zero direction counts as invalid and returns black.
    Color trace(const Ray<Real>& ray, int depth, const Color& weight, int px, int py, RayCounts* counts) const;

    // ---- facts -------------------------------------------------------------------------------
    const Scene& scene() const;
    std::size_t bvh_node_count() const;  // 0 with BruteForce

private:
    Color trace_eye(double sx, double sy, int px, int py, RayCounts* counts) const;

    std::unique_ptr<World<Real>> world_;
};

extern template class Renderer<float>;
extern template class Renderer<double>;

}  // namespace luz::ref
