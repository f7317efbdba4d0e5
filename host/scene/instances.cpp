#include "instances.h"

#include "bvh/parallel_for.h"
#include "transform.h"

#include <utility>
#include <vector>

namespace luz {

void flatten_instances(Scene& scene) {
    // One job per (instance, mesh) in the order they are appended; the copies are independent,
    // so they are made on the host's threads when there is enough to copy (16 flat benchies:
    // 3.6 M triangles copied and transformed).
    struct Job {
        const Instance* instance;
        const Mesh* mesh;
    };
    std::vector<Job> jobs;
    std::size_t triangles = 0;
    for (const Instance& inst : scene.instances)
        for (const Mesh& m : scene.prototypes[static_cast<std::size_t>(inst.prototype)].meshes) {
            jobs.push_back({&inst, &m});
            triangles += m.triangles.size();
        }
    std::vector<Mesh> copies(jobs.size());
    const std::size_t serial_below = triangles < (std::size_t{1} << 16) ? jobs.size() + 1 : 2;
    parallel_for(
        jobs.size(),
        [&](std::size_t lo, std::size_t hi) {
            for (std::size_t j = lo; j < hi; ++j) {
                copies[j] = *jobs[j].mesh;
                transform_mesh(copies[j], Transform(jobs[j].instance->to_world));
                copies[j].where = jobs[j].instance->where;  // the copy is where the instance was read
            }
        },
        1, serial_below);
    scene.meshes.reserve(scene.meshes.size() + copies.size());
    for (Mesh& m : copies) scene.meshes.push_back(std::move(m));
    scene.instances.clear();
    scene.prototypes.clear();
}

Scene flattened(const Scene& scene) {
    Scene s = scene;
    flatten_instances(s);
    return s;
}

}  // namespace luz
