// Two renders that miss the same cache entry at once (ctest -j, the MPI ranks of one node): one
// builds the kernels, the other waits for it and loads its binary (host/cl/program.cpp's entry
// lock), so the build is paid once.
#include "util/luz_cli.h"
#include "util/test_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace luz::test {
namespace {

namespace fs = std::filesystem;

nlohmann::json stats_of(const fs::path& file) {
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    return nlohmann::json::parse(last, nullptr, false);
}

TEST(ConcurrentBuild, TwoRendersMissingTheSameEntryBuildItOnce) {
    const fs::path dir = own_test_dir("cli", true);
    const std::string render = "env LUZ_WAIT_FOR_KERNELS=1 LUZ_CACHE_DIR=" + quoted((dir / "cache").string()) + " " +
                               quoted(LUZ_BINARY) + " render --width 32 --height 24 -o /dev/null --quiet --stats";
    const std::string both = "cd " + quoted(dir.string()) + " && { " + render + " > a.json 2> a.err & " + render +
                             " > b.json 2> b.err; wait $!; wait; }";
    ASSERT_EQ(std::system(both.c_str()), 0);
    const nlohmann::json a = stats_of(dir / "a.json"), b = stats_of(dir / "b.json");
    ASSERT_TRUE(a.is_object() && b.is_object()) << "a render failed: see " << dir;
    EXPECT_EQ(a["rays"], b["rays"]);
    const int built = !a["cache_hit"].get<bool>() + !b["cache_hit"].get<bool>();
    EXPECT_EQ(built, 1) << "renders that built the kernels themselves (the other should load its binary)";
}

}  // namespace
}  // namespace luz::test
