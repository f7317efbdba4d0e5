// Instances (Scene::prototypes, Scene::instances) turned into world-space copies: the form every
// consumer that does not walk two levels reads (JSON "instancing": false, the verifier's probes,
// the benchmarks' other renderers), and the form the instanced image must equal (scene.h).
#pragma once

#include "scene.h"

namespace luz {

// Appends each instance's meshes to scene.meshes, in instance order, with its transform baked in
// (positions, normals by the inverse transpose, windings swapped where it mirrors); clears the
// prototypes and instances.
void flatten_instances(Scene& scene);

// A copy of `scene` with its instances flattened (the scene itself when it has none).
Scene flattened(const Scene& scene);

}  // namespace luz
