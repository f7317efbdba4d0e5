// `luz bench` as a function: the standard scenes, embedded in libluz, rendered on each device
// chosen, each image judged as verify() judges one before its speed counts; a score per device,
// the geometric mean of its validated scenes' Mrays/s. Part of the C++ API (include/luz/luz.h
// includes it).
#pragma once

#include "luz/luz.h"

#include <functional>
#include <string>
#include <vector>

namespace luz::api {

struct BenchScene {
    std::string name;     // "balls", "teapot", "tetra", "cornell"
    std::string file;     // where it comes from in Luz's source tree (tests/scenes/...)
    std::string command;  // the `luz render` arguments that draw the same image at that size
};

// The standard scenes, in their order, at size×size.
LUZ_API std::vector<BenchScene> bench_scenes(int size = 512);
// One of them as a Scene at size×size, loaded as `luz render` loads BenchScene::command's file
// (the SPD profile for the SPD scenes, the OBJ framed for the size): the same rays.
LUZ_API Scene bench_scene(const BenchScene& scene, int size = 512);

struct BenchOptions {
    std::string device = "all";  // as Settings::device; every device named is benchmarked alone
    int size = 512;              // the image edge, 8 to 4096
    int repeat = 3;              // timed renders a scene after one warm-up, 1 to 100
    int verify_pixels = 1000;    // the judgement's sample (VerifyOptions::pixels)
    bool use_cache = true;       // the kernels' binary cache
    // Called before each scene renders on each device (a progress line).
    std::function<void(const BenchScene& scene, const Device& device)> on_scene;
};

struct BenchSceneResult {
    BenchScene scene;
    Stats stats;         // the fastest timed render's; its rays are every render's (checked)
    double seconds = 0;  // that render's (stats.render_seconds: the render alone, not the build)
    double mrays_per_s = 0;
    VerifyResult verdict;  // the last image judged
};

struct BenchDevice {
    Device device;
    std::vector<BenchSceneResult> scenes;
    std::size_t validated = 0;  // scenes whose verdict passed
    double score = 0;           // geometric mean of the validated scenes' Mrays/s; 0 when none
};

// Every device the spec names, one after another, each scene warmed up once and then rendered
// `repeat` times (its fastest counts). Errors: a bad option or device spec (user), a device
// that fails (internal).
LUZ_API std::vector<BenchDevice> bench(const BenchOptions& options = {});

}  // namespace luz::api
