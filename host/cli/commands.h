// The `luz` subcommands (shared/CLI.md fixes their spellings). Each returns the exit code:
// 0 success, 1 user error, 2 internal error, 3 `verify` over its thresholds, 130 interrupted.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace luz::cli {

// Options every rendering command shares.
struct SceneOptions {
    std::string scene;          // empty: the embedded default scene
    int width = 0, height = 0;  // 0: the scene's
    bool spd = false;
    std::string device;
    bool no_cache = false;
    bool quiet = false, verbose = false;
    double crease = -1.0;  // degrees; < 0: the default (LoadOptions)
    std::string up;        // "y" or "z" (OBJ framing), or "X,Y,Z" (the camera's up); empty: y
    // Camera and ray-tree overrides (empty or 0: the scene's), applied by the API's
    // apply_settings (host/api/scene_impl.h), as luz::api::Settings applies them.
    std::string eye, look_at;  // "X,Y,Z"
    double fov = 0.0;          // vertical degrees
    int samples = 0, max_depth = 0;
    double cutoff = -1.0;  // < 0: the scene's
};

void add_scene_options(CLI::App& cmd, SceneOptions& o, bool with_scene_argument = true);

// Where a subcommand's callback leaves its exit code for main().
int& exit_code();

// The arguments the process was started with, argv[1..] (main sets them).
std::vector<std::string>& command_line();

void add_render_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_devices_command(CLI::App& app);
void add_verify_command(CLI::App& app);
void add_bench_command(CLI::App& app);

}  // namespace luz::cli
