// The scene as the reference renderer holds it: geometry converted to Real, the BVH over it,
// the camera frame, and every light's sample points (the same for every shading point, so
// computed once). Built once by the Renderer's constructor, read-only afterwards.
#pragma once

#include "bvh.h"
#include "shapes.h"

#include <vector>

namespace luz::ref {

// A point light as the shading loop sees it. Area lights become `samples` of these.
template <class Real>
struct LightPoint {
    Vec3<Real> position{0};  // at_infinity: the unit direction towards the light instead
    bool at_infinity = false;
    Color intensity{0.0};     // Il of this point: the light's, divided by its sample count
    Attenuation attenuation;  // not used at infinity (f = 1)
};

template <class Real>
struct CameraFrame {
    Vec3<Real> eye{0};
    Vec3<Real> forward{0, 0, -1};  // d
    Vec3<Real> right{1, 0, 0};
    Vec3<Real> up{0, 1, 0};  // u = cross(right, d)
    Real tan_half_fov = 1;
    Real aspect = 1;
};

template <class Real>
class World {
public:
    World(const Scene& scene, Options options);

    Scene scene;  // materials, textures, lights and settings (geometry is used in Real below)
    Options options;
    CameraFrame<Real> camera;
    std::vector<SphereShape<Real>> spheres;
    std::vector<TriangleShape<Real>> triangles;  // Scene::meshes flattened in order
    std::vector<ConeShape<Real>> cones;
    std::vector<PlaneShape<Real>> planes;
    std::vector<LightPoint<Real>> light_points;
    Bvh<Real> bvh;  // over spheres, triangles and cones; planes are unbounded and always tested
    // A straight shadow ray crosses a sphere or cone at most twice and a triangle or plane once:
    // more segments than this can only be a robustness bug, and end the ray (as blocked).
    std::size_t max_shadow_segments = 0;
    // Whether some material lets light through a shadow ray. When none does, a shadow ray's
    // first segment decides, and the cheaper any-hit query answers it.
    bool transparent_occluders = false;
};

// The camera frame of scene.h: d = normalize(look_at − eye), right = normalize(cross(d, up)),
// u = cross(right, d), the image edges spanning the vertical field of view.
template <class Real>
CameraFrame<Real> camera_frame(const Camera& camera);

// Rectangle and sphere emitters at their Hammersley points, point and directional lights as one
// point each (scene.h, "Lights").
template <class Real>
std::vector<LightPoint<Real>> sample_light(const Light& light);

// The radical inverse of i in base 2 (van der Corput), the second Hammersley coordinate.
double radical_inverse_base2(std::uint32_t i);

extern template class World<float>;
extern template class World<double>;

}  // namespace luz::ref
