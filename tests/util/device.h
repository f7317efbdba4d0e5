// The OpenCL device the cross-check and hard-case tests run on, and the render settings they
// use: PoCL's CPU device by default (CI has no GPU), LUZ_TEST_DEVICE to point the same tests at
// another device, and a kernel-binary cache under LUZ_TEST_OUTPUT_DIR (never the user's), so
// that each test process after the first loads its programs instead of compiling them.
#pragma once

#include "cl/context.h"
#include "render/renderer.h"

namespace luz::test {

// One context per test process, created on first use.
const Context& test_device();

// No progress bar, the tests' own binary cache.
RenderSettings test_settings();

}  // namespace luz::test
