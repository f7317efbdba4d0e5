#include "cl/driver_settings.h"

#include <cstdlib>
#include <mutex>
#include <string_view>

namespace luz {

void apply_driver_settings() {
    static std::once_flag once;
    std::call_once(once, [] {
        // PoCL compiles a kernel's work-group function twice: once for any local size (which
        // clGetProgramInfo(CL_PROGRAM_BINARIES) needs for the binary cache, so it is always
        // built) and again at the first launch of each local size, global offset and grid
        // size. The second compile gains nothing for Luz's kernels: their work-items branch too
        // much for PoCL to vectorise across them, and the render's CPU time is the same either
        // way (teapot_s12 and balls_s4, packets on and off, within the noise). Without it,
        // every launch uses the binary's work-group function, and a cold build takes 9.5 s of
        // CPU instead of 15.1 for the packet kernel, 3.2 instead of 4.7 per pixel, on the 2-core
        // build machine (docs/bench.md, "Kernel build time"); nor does a new tile offset or
        // size compile again. PoCL's own name; other drivers ignore it.
        setenv("POCL_WORK_GROUP_SPECIALIZATION", "0", /*overwrite=*/0);
    });
}

bool pocl_specialises_work_groups() {
    const char* value = std::getenv("POCL_WORK_GROUP_SPECIALIZATION");
    return value == nullptr || std::string_view(value) != "0";
}

}  // namespace luz
