// The standard scenes of `luz bench`, embedded in the binary from tests/scenes (SPD balls, teapot
// and tetra at their small sizes, and the Cornell box mesh), so that every luz benchmarks the same
// images whatever folder it runs in.
#pragma once

#include "scene/scene.h"

#include <string>
#include <vector>

namespace luz::cli {

struct BenchScene {
    std::string name;     // "balls", "teapot", "tetra", "cornell"
    std::string file;     // where it comes from in the source tree (tests/scenes/...)
    std::string command;  // the `luz render` arguments that draw the same image at `size`
};

// The scenes in their order.
std::vector<BenchScene> bench_scenes(int size);

// The scene at size×size as `luz render` loads it from its file with bench_scenes' arguments
// (the SPD profile for the SPD scenes, the OBJ framed for the size), so that both trace the same
// rays.
Scene load_bench_scene(const BenchScene& scene, int size);

}  // namespace luz::cli
