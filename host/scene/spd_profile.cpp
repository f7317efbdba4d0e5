// The SPD testing procedure (spd/README.md, "SPD testing conventions"). The rest of the
// procedure is in the renderers' rules (scene.h): every reflective hit spawns a mirror ray, a
// total internal reflection still reflects, no shadow ray when the surface faces away from
// the light; and in the NFF mapping (the ambient term, CombineRule::Spd).
#include "load.h"

namespace luz {

void apply_spd_profile(Scene& scene) {
    scene.camera.width = 512;
    scene.camera.height = 512;
    scene.camera.sampling = PixelSampling::SpdCorners;  // 513x513 corner rays, four per pixel
    scene.camera.samples_per_axis = 1;
    scene.max_depth = 5;  // the eye ray is depth 1
    scene.cutoff = 0.0;   // no adaptive depth cut-off
}

}  // namespace luz
