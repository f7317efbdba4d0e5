// Settings Luz gives OpenCL drivers through their environment, before the first OpenCL call.
#pragma once

namespace luz {

// Sets, once per process and only where the user has not set them, the driver variables that
// Luz's kernels are measured to want (driver_settings.cpp says which and why). list_devices()
// calls it; anything that calls clGetPlatformIDs itself should call it first.
void apply_driver_settings();

// Whether PoCL may compile work-group functions for launch shapes (the user's
// POCL_WORK_GROUP_SPECIALIZATION, anything but "0", or unset before apply_driver_settings). Such
// a PoCL needs the program's bitcode, so cached binaries keep it (pocl_binary.h).
bool pocl_specialises_work_groups();

}  // namespace luz
