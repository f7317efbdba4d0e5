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

// No progress bar, the tests' own binary cache, and render-only programs (luz_render and
// luz_resolve_corners, as `luz render` and the API build them): the image and ray-count tests
// run nothing else, and a scene's render-only program is then the one its CLI tests build too.
// Cold, PoCL compiles a work-group function for every kernel of a program, so the four stage
// kernels and the layout probe would cost each of those programs more than half its build.
RenderSettings test_settings();

// test_settings() with the stage kernels and the layout probe in the program (KernelConfig::
// render_only off): for the tests that run them (test::StageRunner's generate, closest, any and
// shade), and for the tests that share one program with such a test of the same scene.
RenderSettings stage_settings();

}  // namespace luz::test
