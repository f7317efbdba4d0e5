// Settings Luz gives OpenCL drivers through their environment, before the first OpenCL call.
#pragma once

namespace luz {

// Sets, once per process and only where the user has not set them, the driver variables that
// Luz's kernels are measured to want (driver_settings.cpp says which and why). list_devices()
// calls it; anything that calls clGetPlatformIDs itself should call it first.
void apply_driver_settings();

}  // namespace luz
