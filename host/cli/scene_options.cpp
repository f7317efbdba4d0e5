#include "cli/scene_options.h"

#include "api/scene_impl.h"
#include "scene/limits.h"
#include "scene/load.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>

namespace luz::cli {

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

namespace {

// "X,Y,Z": three finite numbers, or nothing.
std::optional<api::Vec3> parse_vec3(const std::string& s) {
    double v[3];
    const char* p = s.c_str();
    for (int i = 0; i < 3; ++i) {
        char* end = nullptr;
        v[i] = std::strtod(p, &end);
        if (end == p || !std::isfinite(v[i])) return std::nullopt;
        p = end;
        if (i < 2) {
            if (*p != ',') return std::nullopt;
            ++p;
        }
    }
    if (*p != '\0') return std::nullopt;
    return api::Vec3{v[0], v[1], v[2]};
}

bool is_obj_axis(const std::string& up) { return up == "y" || up == "z"; }

CLI::Validator vec3_check() {
    return CLI::Validator(
        [](const std::string& s) {
            return parse_vec3(s) ? std::string() : "expected X,Y,Z (three numbers), not '" + s + "'";
        },
        "X,Y,Z");
}

// A number in an open or half-open interval, with the message naming what it is.
CLI::Validator number_check(double lo, double hi, bool lo_open, const std::string& what, bool hi_closed = false) {
    return CLI::Validator(
        [=](const std::string& s) {
            char* end = nullptr;
            const double v = std::strtod(s.c_str(), &end);
            const bool ok = end != s.c_str() && *end == '\0' && (lo_open ? v > lo : v >= lo) &&
                            (hi_closed ? v <= hi : v < hi);  // NaN fails
            return ok ? std::string() : "must be " + what + ", not " + s;
        },
        "NUMBER");
}

}  // namespace

void add_scene_options(CLI::App& cmd, SceneOptions& o, bool with_scene_argument) {
    if (with_scene_argument)
        cmd.add_option("SCENE", o.scene, "Scene file (.json, .nff or .obj); none: the embedded default scene");
    cmd.add_option("--width", o.width, "Image width (the camera's vertical field of view stays)")
        ->check(CLI::Range(1, 16384));
    cmd.add_option("--height", o.height, "Image height")->check(CLI::Range(1, 16384));
    cmd.add_flag("--spd", o.spd, "SPD testing profile: 512x512 from 513x513 corner rays, depth 5, no cut-off");
    cmd.add_option("--device", o.device,
                   "OpenCL device: index, name substring, cpu or gpu (default: $LUZ_DEVICE, else the first GPU, else "
                   "the first device)");
    cmd.add_flag("--no-cache", o.no_cache, "Build the kernels from source, bypassing the binary cache");
    cmd.add_option("--crease", o.crease,
                   "OBJ normals computed: no smoothing across edges sharper than this (default 30)")
        ->check(CLI::Range(0.0, 180.0));
    cmd.add_option(
           "--up", o.up,
           "y or z: an OBJ model's up axis for its framing camera (y, the OBJ convention, default; z: Blender, CAD); "
           "X,Y,Z: the camera's up vector")
        ->check(CLI::Validator(
            [](const std::string& s) {
                return is_obj_axis(s) || parse_vec3(s) ? std::string()
                                                       : "expected y, z or X,Y,Z (three numbers), not '" + s + "'";
            },
            "y|z|X,Y,Z"));
    cmd.add_option("--eye", o.eye, "Camera position X,Y,Z (overrides the scene's)")->check(vec3_check());
    cmd.add_option("--look-at", o.look_at, "Camera target X,Y,Z (overrides the scene's)")->check(vec3_check());
    cmd.add_option("--fov", o.fov, "Vertical field of view in degrees, (0, 180) (overrides the scene's)")
        ->check(number_check(0.0, 180.0, true, "an angle in (0, 180) degrees"));
    cmd.add_option("--samples", o.samples, "N: N×N stratified samples per pixel (1: one through the centre)")
        ->check(CLI::Range(1, limits::kMaxStratified));
    cmd.add_option("--max-depth", o.max_depth, "The ray tree's depth, the eye ray counting 1 (overrides the scene's)")
        ->check(CLI::Range(1, limits::kMaxDepth));
    cmd.add_option("--cutoff", o.cutoff, "Secondary rays whose weight falls under W are not traced; 0 turns it off")
        ->check(number_check(0.0, 1.0, false, "a weight in [0, 1]", true));
    CLI::Option* quiet = cmd.add_flag("-q,--quiet", o.quiet, "Nothing on stderr but errors");
    cmd.add_flag("-v,--verbose", o.verbose, "Print the feature analysis, the build options and timings")
        ->excludes(quiet);
}

namespace {

// --crease and --up as the loaders take them; the OBJ camera frames for the final image size.
api::LoadOptions load_options(const SceneOptions& o) {
    api::LoadOptions l;
    if (o.crease >= 0.0) l.crease_deg = o.crease;
    l.z_up = o.up == "z";
    l.frame_width = o.width;
    l.frame_height = o.height;
    return l;
}

// Options that only OBJ geometry reads, given for a scene that has none (NFF, the default
// scene) or, for --up, no OBJ framing (a JSON scene has its own camera).
void warn_unused_obj_options(const SceneOptions& o) {
    const std::string ext = scene_extension(o.scene);
    if (is_obj_axis(o.up) && ext != ".obj")
        std::cerr << "warning: --up frames OBJ scenes only; " << (o.scene.empty() ? "the default scene" : o.scene)
                  << " has its own camera\n";
    if (o.crease >= 0.0 && ext != ".obj" && ext != ".json")
        std::cerr << "warning: --crease applies to OBJ meshes only; "
                  << (o.scene.empty() ? "the default scene" : o.scene) << " has none\n";
}

}  // namespace

api::Settings settings_for(const SceneOptions& o) {
    api::Settings s;
    s.spd = o.spd;
    s.width = o.width;
    s.height = o.height;
    s.samples = o.samples;
    s.max_depth = o.max_depth;
    if (o.cutoff >= 0.0) s.cutoff = o.cutoff;
    if (!o.eye.empty()) s.eye = parse_vec3(o.eye);
    if (!o.look_at.empty()) s.look_at = parse_vec3(o.look_at);
    if (!is_obj_axis(o.up) && !o.up.empty()) s.up = parse_vec3(o.up);
    if (o.fov > 0.0) s.fov_deg = o.fov;
    return s;
}

api::Scene load_scene_for(const SceneOptions& o, double* seconds, double* parse_seconds) {
    const auto start = std::chrono::steady_clock::now();
    if (!o.quiet) warn_unused_obj_options(o);
    const api::Scene loaded =
        o.scene.empty() ? api::Scene::default_scene() : api::Scene::from_file(o.scene, load_options(o));
    if (parse_seconds) *parse_seconds = seconds_since(start);
    // Without an override the loaded scene, validated by its loader, is the one to render: a copy
    // validated again was a fifth of the load of 16 flat benchies (3.6 M triangles).
    const api::Settings settings = settings_for(o);
    api::Scene scene =
        !api::overrides_scene(settings)
            ? loaded
            : api::Scene::Impl::wrap(api::apply_settings(loaded.impl().scene, settings, [](const char* field) {
                  std::string option = std::string("--") + field;
                  std::replace(option.begin(), option.end(), '_', '-');
                  return option;
              }));
    if (!o.quiet)
        for (const std::string& w : scene.warnings()) std::cerr << "warning: " << w << '\n';
    if (seconds) *seconds = seconds_since(start);
    return scene;
}

}  // namespace luz::cli
