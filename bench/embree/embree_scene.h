// Building (and releasing) the Embree world of a scene (embree_world.h): internal to bench/.
#pragma once

#include "embree/embree_world.h"

#include <atomic>
#include <memory>

namespace luz::bench::embree {

struct BuiltWorld {
    std::unique_ptr<World> world;
    std::unique_ptr<std::atomic<long long>> memory;  // Embree's live allocations, bytes
    double build_seconds = 0.0;                      // rtcCommitScene
};

// RTC_BUILD_QUALITY_HIGH (MEDIUM when !high_quality); robust: RTC_SCENE_FLAG_ROBUST. Throws
// UserError for screen-door masks.
BuiltWorld build_world(const Scene& scene, bool robust, bool high_quality = true);
void release_world(World& w);

}  // namespace luz::bench::embree
