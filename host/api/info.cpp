// luz::api::info (include/luz/info.h): what `luz info` prints, from host/scene's description and
// feature analysis and host/render's device layout (whose BVH decides the traversal stack, and so
// the build options).
#include "api/scene_impl.h"

#include "render/build_options.h"
#include "render/device_scene.h"
#include "scene/describe.h"
#include "scene/features.h"

namespace luz::api {

SceneInfo info(const Scene& s) {
    return guarded([&] {
        const luz::Scene& scene = s.impl().scene;
        SceneInfo out;
        for (const std::string& line : describe_scene(scene))
            if (line.rfind("scene: ", 0) != 0) out.description.push_back(line);  // Scene::source() names it
        const SceneFeatures f = analyse_features(scene);
        out.features = f.describe();
        out.primitives = f.spheres + f.triangles + f.cones + f.planes;
        const DeviceScene d = make_device_scene(scene);
        out.bvh_nodes = d.bvh.nodes, out.bvh_leaves = d.bvh.leaves, out.bvh_depth = d.bvh.depth;
        out.bvh_sah_cost = d.bvh.sah_cost, out.bvh_seconds = d.bvh.build_seconds;
        out.device_bytes = d.device_bytes();
        out.host_scene_bytes = scene_host_bytes(scene);
        out.host_layout_bytes = d.host_bytes();
        KernelConfig config;
        out.build_options = build_options(kernel_defines(f, f.ray_stack_depth, d.bvh_stack, config), config);
        return out;
    });
}

}  // namespace luz::api
