// Building OpenCL programs, through the persistent binary cache (binary_cache.h).
//   luz::BuildResult b = luz::build_program(ctx, source, "-DLUZ_HAS_CONES=1", {});
//   luz::Kernel k = luz::create_kernel(b.program, "render");
#pragma once

#include "cl/binary_cache.h"
#include "cl/context.h"
#include "cl/handle.h"

#include <functional>
#include <string>
#include <vector>

namespace luz {

struct BuildResult {
    Program program;
    bool from_cache = false;            // built from a cached binary
    double seconds = 0.0;               // the whole call: cache lookup, build, cache store
    std::string log;                    // the compiler's messages (warnings) for the device; often empty
    std::vector<std::string> warnings;  // cache trouble worth a line on stderr (unless --quiet):
                                        // a folder that cannot be made, a corrupt entry deleted
    std::string cache_file;             // the entry used, written, or (not built) missing; empty when not caching
};

// What build_program does when the cache has no good binary for the program.
struct OnCacheMiss {
    bool build = true;                   // false: return without a program (BuildResult::program empty)
    std::function<void()> before_build;  // called just before the build from source (a wait to announce)
};

// Builds source for the context's device with the given options. A cached binary for exactly
// this source, options, platform, device and driver is used when there is a good one; a bad one
// is deleted and the program built from source (and cached again). Cache trouble never fails
// the build. A failed source build throws ClBuildError holding every device's log.
BuildResult build_program(const Context& context, const std::string& source, const std::string& options,
                          const CacheOptions& cache = {}, const OnCacheMiss& miss = {});

// The binary cache's key for this program on the context's device, as build_program computes it.
Digest program_cache_key(const Context& context, const std::string& source, const std::string& options);

// A kernel of a built program; a missing name is a ClError naming it.
Kernel create_kernel(const Program& program, const char* name);

}  // namespace luz
