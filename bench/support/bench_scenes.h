// The scenes the benchmarks run on: the SPD standard scenes in the SPD profile (from the
// repository's tests/scenes/spd/) and the bunny and 3DBenchy meshes (from ../shared, which may
// be absent: then the scene is reported missing, never silently replaced).
#pragma once

#include "scene/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace luz::bench {

struct BenchSceneInfo {
    std::string name;  // benchmark name part: "balls_s4", "bunny", ...
    std::string path;  // absolute
    bool spd = false;  // SPD standard scene: rendered in the SPD profile (corner rays, depth 5)
};

// All of them, SPD scenes first.
const std::vector<BenchSceneInfo>& bench_scenes();
const BenchSceneInfo* find_bench_scene(const std::string& name);

// Where the shared models are: $LUZ_SHARED_SCENES if set, else ../shared/scenes/models.
std::string shared_scenes_dir();

// Loads a bench scene. resolution > 0 overrides the image size (width = resolution, height =
// resolution for SPD scenes and 3/4 of it otherwise: quick runs only). When the file does not
// exist, returns nothing and says why.
std::optional<Scene> load_bench_scene(const BenchSceneInfo& info, int resolution, std::string* why_missing);

// The override above, for any scene.
void set_resolution(Scene& scene, int width, int height);

}  // namespace luz::bench
