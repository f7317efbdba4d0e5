#include "instances.h"

#include "transform.h"

namespace luz {

void flatten_instances(Scene& scene) {
    for (const Instance& inst : scene.instances) {
        const Transform t(inst.to_world);
        for (const Mesh& m : scene.prototypes[static_cast<std::size_t>(inst.prototype)].meshes) {
            Mesh copy = m;
            transform_mesh(copy, t);
            scene.meshes.push_back(std::move(copy));
        }
    }
    scene.instances.clear();
    scene.prototypes.clear();
}

Scene flattened(const Scene& scene) {
    Scene s = scene;
    flatten_instances(s);
    return s;
}

}  // namespace luz
