// The `luz` command as a user runs it: the built binary as a subprocess, stdout and stderr
// captured, its kernel-binary cache under LUZ_TEST_OUTPUT_DIR, run in a folder of its own per
// test (LUZ_TEST_OUTPUT_DIR/cli/<suite>.<test>).
#pragma once

#include <string>

namespace luz::test {

struct LuzRun {
    int code = -1;  // the exit status (the shell reports death by signal N as 128 + N)
    std::string out, err;
};

// Single-quoted for the shell.
std::string quoted(const std::string& s);

// Runs `binary args` with `env` ("NAME=value ...") added to the environment; LUZ_WAIT_FOR_KERNELS=1
// unless `env` says otherwise, so that no background kernel build outlives the test.
LuzRun run_luz(const std::string& binary, const std::string& args, const std::string& env = "");

#ifdef LUZ_BINARY  // the test target's $<TARGET_FILE:luz>
inline LuzRun luz(const std::string& args, const std::string& env = "") { return run_luz(LUZ_BINARY, args, env); }
#endif

// A file of the source tree (relative to its root), quoted for the shell.
std::string quoted_source(const std::string& relative);

}  // namespace luz::test
