// luz info SCENE: what the scene holds, the features it uses and the kernel build options
// (luz::api::info, include/luz/info.h).
#include "cli/commands.h"
#include "cli/scene_options.h"

#include "luz/luz.h"

#include <iostream>
#include <memory>

namespace luz::cli {

namespace {

struct InfoCommand {
    SceneOptions scene;
};

int run(const InfoCommand& c) {
    double load_seconds = 0;
    const api::Scene scene = load_scene_for(c.scene, &load_seconds);
    const api::SceneInfo info = api::info(scene);
    std::cout << "scene: " << scene.source() << " (loaded in " << load_seconds << " s)\n";
    for (const std::string& line : info.description) std::cout << "  " << line << '\n';
    std::cout << "features:\n";
    for (const std::string& line : info.features) std::cout << "  " << line << '\n';
    std::cout << "bvh: " << info.bvh_nodes << " nodes, " << info.bvh_leaves << " leaves, depth " << info.bvh_depth
              << ", SAH cost " << info.bvh_sah_cost << ", built in " << info.bvh_seconds << " s\n";
    const std::size_t prims = info.primitives;
    std::cout << "device layout: " << info.device_bytes << " bytes";
    if (prims) std::cout << " (" << info.device_bytes / prims << " per primitive)";
    std::cout << '\n';
    // Host memory after loading: the Scene, and the device layout the renderer keeps beside it.
    std::cout << "host memory: scene " << info.host_scene_bytes << " bytes, device layout " << info.host_layout_bytes
              << " bytes";
    if (prims)
        std::cout << " (" << info.host_scene_bytes / prims << " + " << info.host_layout_bytes / prims
                  << " per primitive)";
    std::cout << '\n';
    std::cout
        << "kernel build options: " << info.build_options
        << "\n  (render adds the device's own, e.g. -DLUZ_FP64=1 where it has cl_khr_fp64: luz render --verbose)\n";
    return 0;
}

}  // namespace

void add_info_command(CLI::App& app) {
    auto c = std::make_shared<InfoCommand>();
    CLI::App* cmd = app.add_subcommand("info", "Describe a scene: counts, features, kernel build options");
    add_scene_options(*cmd, c->scene);
    // Accepted as by the other commands, but info uses no device and no cache: not listed.
    for (const char* unused : {"--device", "--no-cache"}) cmd->get_option(unused)->group("");
    cmd->callback([c] { exit_code() = run(*c); });
}

}  // namespace luz::cli
