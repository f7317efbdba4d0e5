// Settings (include/luz/luz.h) applied to a scene: resolution, sampling, ray tree and camera.
#include "api/scene_impl.h"

#include "scene/limits.h"
#include "scene/load.h"
#include "util/error.h"

#include <cmath>
#include <sstream>

namespace luz::api {

namespace {

using Namer = std::function<std::string(const char*)>;

[[noreturn]] void bad(const Namer& name, const char* field, const std::string& what) {
    throw UserError(name(field) + ": " + what);
}

void check_range(const Namer& name, const char* field, int v, int lo, int hi) {
    if (v < lo || v > hi)
        bad(name, field, "must be " + std::to_string(lo) + " to " + std::to_string(hi) + ", not " + std::to_string(v));
}

dvec3 point(const Namer& name, const char* field, const Vec3& v) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        bad(name, field, "must be three finite numbers");
    return {v.x, v.y, v.z};
}

}  // namespace

bool overrides_scene(const Settings& s) {
    return s.spd || s.width != 0 || s.height != 0 || s.samples != 0 || s.max_depth != 0 || s.cutoff || s.eye ||
           s.look_at || s.up || s.fov_deg;
}

luz::Scene apply_settings(const luz::Scene& original, const Settings& s, const Namer& name) {
    luz::Scene scene = original;
    if (s.spd) apply_spd_profile(scene);
    if (s.width != 0) check_range(name, "width", s.width, 1, limits::kMaxImageSide), scene.camera.width = s.width;
    if (s.height != 0) check_range(name, "height", s.height, 1, limits::kMaxImageSide), scene.camera.height = s.height;
    if (s.samples != 0) {
        check_range(name, "samples", s.samples, 1, limits::kMaxStratified);
        // One stratified sample lies at the pixel's centre: the centre mode, the same rays.
        scene.camera.sampling = s.samples == 1 ? PixelSampling::Centre : PixelSampling::Stratified;
        scene.camera.samples_per_axis = s.samples;
    }
    if (s.max_depth != 0)
        check_range(name, "max_depth", s.max_depth, 1, limits::kMaxDepth), scene.max_depth = s.max_depth;
    if (s.cutoff) {
        if (!(*s.cutoff >= 0.0 && *s.cutoff <= 1.0)) {
            std::ostringstream v;
            v << *s.cutoff;
            bad(name, "cutoff", "must be a weight in [0, 1] (0 turns the cut-off off), not " + v.str());
        }
        scene.cutoff = *s.cutoff;
    }
    if (s.eye) scene.camera.eye = point(name, "eye", *s.eye);
    if (s.look_at) scene.camera.look_at = point(name, "look_at", *s.look_at);
    if (s.up) scene.camera.up = point(name, "up", *s.up);
    if (s.fov_deg) {
        if (!(*s.fov_deg > 0.0 && *s.fov_deg < 180.0)) {
            std::ostringstream v;
            v << *s.fov_deg;
            bad(name, "fov", "must be a vertical angle in (0, 180) degrees, not " + v.str());
        }
        scene.camera.fov_y_deg = *s.fov_deg;
    }
    validate_scene(scene);  // what only the whole camera can tell: the eye on the target, up along the view
    return scene;
}

}  // namespace luz::api
