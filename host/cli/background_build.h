// Kernels built for next time by a detached `luz` process: the first render of a new feature set
// renders with the cached universal kernel and leaves its own kernels to this, so that it does
// not wait for the compiler (docs: README, "Start-up").
//
// The builder is this executable again, with the render's own arguments and the hidden option
// --build-kernels specialised|universal: it loads the scene, builds that program through the
// binary cache (with the warm-up launch that fills the driver's cache), and exits. It runs in
// its own session (a Ctrl-C in the terminal does not reach it), at low priority, with stdin and
// stdout on /dev/null. A lock beside the entry (<entry>.building, flock) keeps two renders from
// starting two builders of one program; the builder's stderr goes into it, and the builder
// removes it once the entry is stored: a lock file left behind holds why a build failed.
#pragma once

#include <string>
#include <vector>

namespace luz::cli {

// The hidden option and its values.
inline constexpr const char* kBuildKernelsOption = "--build-kernels";
inline constexpr const char* kBuildSpecialised = "specialised";
inline constexpr const char* kBuildUniversal = "universal";

// Starts a builder of `kind` for the cache entry `entry` with the render's arguments (argv[1..]),
// unless one holds the entry's lock. Returns what went wrong (empty: started, or one is running).
std::string start_background_build(const std::vector<std::string>& render_args, const std::string& kind,
                                   const std::string& entry);

// The builder's side: drops its priority. And, after the build, removes the entry's lock file.
void lower_build_priority();
void release_build_lock(const std::string& entry);

}  // namespace luz::cli
