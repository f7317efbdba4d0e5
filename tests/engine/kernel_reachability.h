// Which functions of a built program a kernel can reach: the program's source as the device
// compiled it (DeviceProgram::source) run through the C preprocessor with the program's -D
// options, then the calls followed from the kernel's body. Branches whose condition is a false
// constant after preprocessing (`if (0 && ...)`, what a feature gate `if (LUZ_HAS_X && ...)`
// becomes) are not followed, as the compiler removes them; `#if` gates are gone already.
//   const std::set<std::string> f = reachable_functions(preprocess_kernel(p.source, p.options), "luz_render");
#pragma once

#include <set>
#include <string>

namespace luz::test {

// The source with every macro expanded and every #if resolved, by the C preprocessor the tests
// were built with (LUZ_PREPROCESSOR), as OpenCL C (__OPENCL_VERSION__ defined) with the -D
// options of `options`. Throws std::runtime_error when the preprocessor fails.
std::string preprocess_kernel(const std::string& source, const std::string& options, const std::string& scratch_dir);

// The functions defined in `preprocessed` that `entry` calls, directly or not (entry included).
std::set<std::string> reachable_functions(const std::string& preprocessed, const std::string& entry);

}  // namespace luz::test
