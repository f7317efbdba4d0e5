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
// run nothing else, and a scene's render-only program is then the one its CLI tests build too
// (one cold build between them). Cold, PoCL compiles a work-group function for every kernel of
// a program: the stage kernels and the layout probe add about a tenth to a packet program.
RenderSettings test_settings();

// test_settings() with the stage kernels and the layout probe in the program (KernelConfig::
// render_only off), for the tests that run only those (test::StageRunner's generate, closest,
// any and shade): luz_render per pixel, since the stage kernels are the same code either way
// (kernels/luz.cl) and the packet kernel, which such a test never launches, is most of a cold
// build (spd_teapot_s3's program: 4.4 s of CPU so, 11.5 s with the packet kernel).
RenderSettings stage_settings();

// Every kernel as the device has them: the stages beside luz_render with packets on a CPU. For a
// test that runs both, or that shares its program with one that does.
RenderSettings full_program_settings();

}  // namespace luz::test
