// What `luz render` and `luz verify` do the first time they meet a feature set: say what they
// wait for before the kernels compile, and (render) start the background builds that make the
// next such render start at once (background_build.h).
#pragma once

#include "luz/luz.h"
#include "render/device_program.h"

namespace luz::cli {

// --wait-for-kernels, or LUZ_WAIT_FOR_KERNELS set to anything but "" or "0": render with the
// scene's own kernels even when they must be built first, and start no background build (for
// timings, and for scripts that must leave no process behind).
bool wait_for_kernels(bool flag);

// The kernels about to be built are the universal kernel (`universal`) or the scene's own;
// `fallback`: the cached universal kernel may stand in for the scene's own.
ColdStart cold_start(bool universal, bool fallback, bool quiet);

// Starts the builds a render left to do on a device: its own kernels when the universal kernel
// stood in, the universal kernel when it was missing. Says so on stderr unless `quiet`.
void build_for_next_time(const api::PreparedDevice& device, bool quiet);

}  // namespace luz::cli
