// One image across MPI ranks: every rank loads the scene and prepares its own devices (a
// DeviceSet); rank 0 renders with its devices and, on a thread of its own, hands tiles to the
// other ranks one at a time as they ask (a faster rank takes more), gathers their samples and
// ray counts into its film, finishes the image and reports every rank's devices; the workers
// render what they are given and send it back (protocol.h). Only built with MPI.
#pragma once

#include "mpi/session.h"
#include "render/device_set.h"
#include "util/error.h"

namespace luz::mpi {

// A worker rank's error, as rank 0 reports it: "rank 2 on node7 failed: ...".
class RankFailure : public InternalError {
public:
    using InternalError::InternalError;
};

// Rank 0: its devices' image with every other rank's tiles in it; the tile edge is its own
// (shared_tile_edge), sent to the workers with their tiles.
Image render_coordinator(const Session& session, const DeviceSet& set, const RenderSettings& settings,
                         KernelRenderStats* stats);

// Every other rank: returns once rank 0 has no tile left for it. An error (all its devices
// failed) goes to rank 0 (Session::fail).
void render_worker(const Session& session, const DeviceSet& set, const RenderSettings& settings);

}  // namespace luz::mpi
