#include "scene/obj/obj_framing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace luz {

void frame_obj_scene(Scene& scene, UpAxis up_axis, int width, int height) {
    dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const Mesh& m : scene.meshes) {
        for (const dvec3& p : m.positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    if (!(lo.x <= hi.x)) lo = hi = dvec3(0.0);  // no geometry: validation reports it
    const dvec3 centre = 0.5 * (lo + hi);
    const double radius = std::max(0.5 * glm::length(hi - lo), 1e-6);

    Camera& cam = scene.camera;
    cam.width = width > 0 ? width : 640;
    cam.height = height > 0 ? height : 480;
    cam.fov_y_deg = 40.0;
    cam.sampling = PixelSampling::Centre;
    cam.samples_per_axis = 1;
    // Z up (Blender's and most CAD tools' convention) is Y up turned: its front is -Y.
    const bool z_up = up_axis == UpAxis::Z;
    cam.up = z_up ? dvec3(0.0, 0.0, 1.0) : dvec3(0.0, 1.0, 0.0);
    const dvec3 towards_eye = glm::normalize(z_up ? dvec3(0.5, -1.0, 0.35) : dvec3(0.5, 0.35, 1.0));
    // The sphere fits when its angular radius, asin(radius/distance), is at most the half field
    // of view in both directions: the horizontal one is the narrower for a tall image.
    const double half_fov_y = 0.5 * cam.fov_y_deg * std::numbers::pi / 180.0;
    const double aspect = static_cast<double>(cam.width) / cam.height;
    const double half_fov_x = std::atan(aspect * std::tan(half_fov_y));
    const double distance = 1.1 * radius / std::sin(std::min(half_fov_y, half_fov_x));
    cam.look_at = centre;
    cam.eye = centre + distance * towards_eye;

    // Camera frame (scene.h's convention) for placing the lights.
    const dvec3 d = -towards_eye;
    const dvec3 right = glm::normalize(glm::cross(d, cam.up));
    const dvec3 up = glm::cross(right, d);
    const dvec3 back = towards_eye;
    Light key;
    key.kind = LightKind::Point;
    key.position = centre + distance * glm::normalize(-0.6 * right + 0.8 * up + 0.6 * back);
    key.intensity = Color(0.8);
    Light fill;
    fill.kind = LightKind::Point;
    fill.position = centre + distance * glm::normalize(0.9 * right + 0.1 * up + 0.5 * back);
    fill.intensity = Color(0.3);
    scene.lights = {key, fill};
    scene.ambient = Color(0.1);
    scene.background = Color(0.05);
}

}  // namespace luz
