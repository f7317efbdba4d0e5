#include "cli/scene_options.h"

#include "scene/load.h"

#include <iostream>

namespace luz::cli {

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void add_scene_options(CLI::App& cmd, SceneOptions& o, bool with_scene_argument) {
    if (with_scene_argument)
        cmd.add_option("SCENE", o.scene, "Scene file (.json, .nff or .obj); none: the embedded default scene");
    cmd.add_option("--width", o.width, "Image width (the camera's vertical field of view stays)")->check(CLI::Range(1, 16384));
    cmd.add_option("--height", o.height, "Image height")->check(CLI::Range(1, 16384));
    cmd.add_flag("--spd", o.spd, "SPD testing profile: 512x512 from 513x513 corner rays, depth 5, no cut-off");
    cmd.add_option("--device", o.device, "OpenCL device: index, name substring, cpu or gpu (default: $LUZ_DEVICE, else the first GPU, else the first device)");
    cmd.add_flag("--no-cache", o.no_cache, "Build the kernels from source, bypassing the binary cache");
    cmd.add_option("--crease", o.crease, "OBJ normals computed: no smoothing across edges sharper than this (default 30)")
        ->check(CLI::Range(0.0, 180.0));
    cmd.add_option("--up", o.up, "OBJ scenes: the model's up axis, y (the OBJ convention, default) or z (Blender, CAD)")
        ->check(CLI::IsMember({"y", "z"}));
    CLI::Option* quiet = cmd.add_flag("-q,--quiet", o.quiet, "Nothing on stderr but errors");
    cmd.add_flag("-v,--verbose", o.verbose, "Print the feature analysis, the build options and timings")->excludes(quiet);
}

namespace {

// --crease and --up as the loaders take them; the OBJ camera frames for the final image size.
LoadOptions load_options(const SceneOptions& o) {
    LoadOptions l;
    if (o.crease >= 0.0) l.crease_deg = o.crease;
    if (o.up == "z") l.up = UpAxis::Z;
    l.width = o.width;
    l.height = o.height;
    return l;
}

// Options that only OBJ geometry reads, given for a scene that has none (NFF, the default
// scene) or, for --up, no OBJ framing (a JSON scene has its own camera).
void warn_unused_obj_options(const SceneOptions& o) {
    const std::string ext = scene_extension(o.scene);
    if (!o.up.empty() && ext != ".obj")
        std::cerr << "warning: --up frames OBJ scenes only; " << (o.scene.empty() ? "the default scene" : o.scene)
                  << " has its own camera\n";
    if (o.crease >= 0.0 && ext != ".obj" && ext != ".json")
        std::cerr << "warning: --crease applies to OBJ meshes only; "
                  << (o.scene.empty() ? "the default scene" : o.scene) << " has none\n";
}

}  // namespace

Scene load_scene_for(const SceneOptions& o, double* seconds, double* parse_seconds) {
    const auto start = std::chrono::steady_clock::now();
    if (!o.quiet) warn_unused_obj_options(o);
    Scene scene = o.scene.empty() ? default_scene() : load_scene(o.scene, load_options(o));
    if (parse_seconds) *parse_seconds = seconds_since(start);
    if (o.spd) apply_spd_profile(scene);
    if (o.width > 0) scene.camera.width = o.width;
    if (o.height > 0) scene.camera.height = o.height;
    validate_scene(scene);
    if (!o.quiet)
        for (const std::string& w : scene.warnings) std::cerr << "warning: " << w << '\n';
    if (seconds) *seconds = seconds_since(start);
    return scene;
}

}  // namespace luz::cli
