// The camera of scene.h: the frame, and the eye ray through a point of the image plane.
#include "world.h"

#include <cmath>

namespace luz::ref {

template <class Real>
CameraFrame<Real> camera_frame(const Camera& c) {
    CameraFrame<Real> f;
    f.eye = to_real<Real>(c.eye);
    f.forward = glm::normalize(to_real<Real>(c.look_at) - f.eye);
    f.right = glm::normalize(glm::cross(f.forward, to_real<Real>(c.up)));
    f.up = glm::cross(f.right, f.forward);
    const double pi = 3.14159265358979323846;
    f.tan_half_fov = Real(std::tan(c.fov_y_deg * pi / 360.0));
    f.aspect = Real(double(c.width) / double(c.height));
    return f;
}

template <class Real>
Ray<Real> Renderer<Real>::camera_ray(double sx, double sy) const {
    const CameraFrame<Real>& c = world_->camera;
    const Camera& cam = world_->scene.camera;
    // (2·sx/width − 1)·aspect·tan along right, (1 − 2·sy/height)·tan along u (y runs down)
    const Real x = (Real(2) * Real(sx) / Real(cam.width) - Real(1)) * c.aspect * c.tan_half_fov;
    const Real y = (Real(1) - Real(2) * Real(sy) / Real(cam.height)) * c.tan_half_fov;
    Ray<Real> ray;
    ray.origin = c.eye;
    ray.direction = glm::normalize(c.forward + x * c.right + y * c.up);
    return ray;
}

template CameraFrame<float> camera_frame(const Camera&);
template CameraFrame<double> camera_frame(const Camera&);
template Ray<float> Renderer<float>::camera_ray(double, double) const;
template Ray<double> Renderer<double>::camera_ray(double, double) const;

}  // namespace luz::ref
