// luz info SCENE: what the scene holds, the features it uses and the kernel build options.
#include "cli/commands.h"
#include "cli/scene_options.h"

#include "api/scene_impl.h"

#include "render/build_options.h"
#include "render/device_scene.h"
#include "scene/describe.h"
#include "scene/features.h"

#include <iostream>
#include <memory>

namespace luz::cli {

namespace {

struct InfoCommand {
    SceneOptions scene;
};

int run(const InfoCommand& c) {
    double load_seconds = 0;
    const api::Scene loaded = load_scene_for(c.scene, &load_seconds);
    const Scene& scene = loaded.impl().scene;
    std::cout << "scene: " << scene.source << " (loaded in " << load_seconds << " s)\n";
    for (const std::string& line : describe_scene(scene))
        if (line.rfind("scene: ", 0) != 0) std::cout << "  " << line << '\n';  // named above
    const SceneFeatures f = analyse_features(scene);
    std::cout << "features:\n";
    for (const std::string& line : f.describe()) std::cout << "  " << line << '\n';
    // The BVH decides the traversal stack, so the build options need the device layout.
    const DeviceScene d = make_device_scene(scene);
    std::cout << "bvh: " << d.bvh.nodes << " nodes, " << d.bvh.leaves << " leaves, depth " << d.bvh.depth << ", SAH cost "
              << d.bvh.sah_cost << ", built in " << d.bvh.build_seconds << " s\n";
    std::cout << "device layout: " << d.device_bytes() << " bytes";
    const std::size_t prims = f.spheres + f.triangles + f.cones + f.planes;
    if (prims) std::cout << " (" << d.device_bytes() / prims << " per primitive)";
    std::cout << '\n';
    // Host memory after loading: the Scene, and the device layout the renderer keeps beside it.
    const std::size_t scene_bytes = scene_host_bytes(scene), layout_bytes = d.host_bytes();
    std::cout << "host memory: scene " << scene_bytes << " bytes, device layout " << layout_bytes << " bytes";
    if (prims) std::cout << " (" << scene_bytes / prims << " + " << layout_bytes / prims << " per primitive)";
    std::cout << '\n';
    KernelConfig config;
    std::cout << "kernel build options: " << build_options(kernel_defines(f, f.ray_stack_depth, d.bvh_stack, config), config)
              << "\n  (render adds the device's own, e.g. -DLUZ_FP64=1 where it has cl_khr_fp64: luz render --verbose)\n";
    return 0;
}

}  // namespace

void add_info_command(CLI::App& app) {
    auto c = std::make_shared<InfoCommand>();
    CLI::App* cmd = app.add_subcommand("info", "Describe a scene: counts, features, kernel build options");
    add_scene_options(*cmd, c->scene);
    cmd->callback([c] { exit_code() = run(*c); });
}

}  // namespace luz::cli
