// What a new user meets first: `luz --help` ends with first steps and the exit codes, every
// command's --help exits 0 naming its options, `luz --version` is the library's, and
// `luz verify -v` adds the kernels' preparation on stderr without changing the report.
#include "util/luz_cli.h"

#include <gtest/gtest.h>

#include <string>

namespace luz::test {
namespace {

TEST(CliHelp, TopLevelHelpEndsWithFirstStepsAndTheExitCodes) {
    const LuzRun r = luz("--help");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("First steps:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("luz render -o out.png"), std::string::npos);
    EXPECT_NE(r.out.find("3 verify over its thresholds"), std::string::npos);
    // The command list keeps one line a command: bench's details are in its own --help.
    const std::size_t bench = r.out.find("  bench ");
    ASSERT_NE(bench, std::string::npos);
    EXPECT_LT(r.out.find('\n', bench) - bench, 140u) << r.out.substr(bench, 300);
}

TEST(CliHelp, EachCommandsHelpExitsZero) {
    for (const char* command : {"render", "info", "devices", "verify", "bench"}) {
        const LuzRun r = luz(std::string(command) + " --help");
        EXPECT_EQ(r.code, 0) << command << ": " << r.err;
        EXPECT_NE(r.out.find("Usage:"), std::string::npos) << command;
        EXPECT_EQ(r.out.find("First steps:"), std::string::npos) << command << " repeats the top-level footer";
    }
    EXPECT_NE(luz("verify --help").out.find("3 on FAIL"), std::string::npos);
    EXPECT_NE(luz("bench --help").out.find("geometric mean"), std::string::npos);
    // info ignores the device and the cache: not listed, still accepted by scripts.
    EXPECT_EQ(luz("info --help").out.find("--no-cache"), std::string::npos);
    EXPECT_EQ(luz("info --device 0 --no-cache --quiet").code, 0);
}

TEST(CliHelp, VersionIsTheLibrarys) {
    const LuzRun r = luz("--version");
    ASSERT_EQ(r.code, 0);
    EXPECT_EQ(r.out.rfind("luz 0.", 0), 0u) << r.out;
}

TEST(CliHelp, VerifyVerboseAddsThePreparationOnStderrAndTheSameReport) {
    const std::string args = "verify --pixels 50 --width 24 --height 18 --worst 3";
    const LuzRun plain = luz(args);
    const LuzRun verbose = luz(args + " -v");
    ASSERT_EQ(plain.code, 0) << plain.err;
    ASSERT_EQ(verbose.code, 0) << verbose.err;
    EXPECT_NE(verbose.err.find("build options: -DLUZ_HAS_SPHERES=1"), std::string::npos) << verbose.err;
    EXPECT_NE(verbose.err.find("program: the specialised kernel"), std::string::npos) << verbose.err;
    // The report's lines but the timings ("kernels: ... s; reference: ...") are the same.
    auto without_timings = [](const std::string& out) {
        std::string kept;
        std::size_t at = 0;
        while (at < out.size()) {
            const std::size_t end = out.find('\n', at);
            const std::string line = out.substr(at, end - at);
            if (line.rfind("kernels: ", 0) != 0) kept += line + '\n';
            at = end == std::string::npos ? out.size() : end + 1;
        }
        return kept;
    };
    EXPECT_EQ(without_timings(verbose.out), without_timings(plain.out));
}

}  // namespace
}  // namespace luz::test
