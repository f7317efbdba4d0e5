#include "support/bench_scenes.h"

#include "scene/load.h"

#include <cstdlib>
#include <filesystem>

namespace luz::bench {

std::string shared_scenes_dir() {
    if (const char* dir = std::getenv("LUZ_SHARED_SCENES"); dir && *dir) return dir;
    return LUZ_SHARED_SCENES_DIR;
}

const std::vector<BenchSceneInfo>& bench_scenes() {
    static const std::vector<BenchSceneInfo> scenes = [] {
        const std::string spd = std::string(LUZ_SOURCE_DIR) + "/tests/scenes/spd/";
        const std::string models = shared_scenes_dir() + "/";
        return std::vector<BenchSceneInfo>{
            {"balls_s4", spd + "balls_s4.nff", true},   {"teapot_s12", spd + "teapot_s12.nff", true},
            {"tetra_s6", spd + "tetra_s6.nff", true},   {"bunny", models + "stanford-bunny.obj", false},
            {"benchy", models + "3dbenchy.obj", false},
        };
    }();
    return scenes;
}

const BenchSceneInfo* find_bench_scene(const std::string& name) {
    for (const BenchSceneInfo& s : bench_scenes())
        if (s.name == name) return &s;
    return nullptr;
}

void set_resolution(Scene& scene, int width, int height) {
    scene.camera.width = width;
    scene.camera.height = height;
}

std::optional<Scene> load_bench_scene(const BenchSceneInfo& info, int resolution, std::string* why_missing) {
    std::error_code ec;
    if (!std::filesystem::exists(info.path, ec)) {
        if (why_missing) *why_missing = info.path + " is missing (set LUZ_SHARED_SCENES to the folder of the models)";
        return std::nullopt;
    }
    Scene scene = load_scene(info.path);
    if (info.spd) apply_spd_profile(scene);
    if (resolution > 0) set_resolution(scene, resolution, info.spd ? resolution : std::max(1, resolution * 3 / 4));
    return scene;
}

}  // namespace luz::bench
