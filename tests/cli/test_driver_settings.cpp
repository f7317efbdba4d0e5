// The driver settings Luz applies before its first OpenCL call (host/cl/driver_settings.cpp): on
// PoCL, every launch runs the work-group function the program binary already holds, so a render
// compiles no second one for its launch shapes; a value the user sets wins. Each test builds into
// caches of its own (PoCL's and Luz's), so what PoCL compiled is what the render asked for.
#include "util/luz_cli.h"
#include "util/test_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

namespace luz::test {
namespace {

namespace fs = std::filesystem;

// The launch shapes PoCL compiled luz_render for: the names of the folders in its cache under
// <program hash>/luz_render/ ("0-0-0" is the binary's, for any local size).
std::set<std::string> luz_render_variants(const fs::path& pocl_cache) {
    std::set<std::string> names;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(pocl_cache, ec); it != fs::recursive_directory_iterator(); ++it)
        if (it->is_directory() && it->path().parent_path().filename() == "luz_render")
            names.insert(it->path().filename().string());
    return names;
}

TEST(DriverSettings, PoclLaunchesUseTheBinarysWorkGroupFunctionUnlessTheUserSaysOtherwise) {
    const fs::path dir = own_test_dir("cli", true);
    const std::string caches =
        "POCL_CACHE_DIR=" + quoted((dir / "pocl").string()) + " LUZ_CACHE_DIR=" + quoted((dir / "luz").string());
    // Tiles of 32 on 96×72: launches at several global offsets and grid sizes.
    const std::string render = "render --width 96 --height 72 --tile 32 --packets off -o /dev/null --quiet";

    const LuzRun ours = luz(render, caches);
    ASSERT_EQ(ours.code, 0) << ours.err;
    EXPECT_EQ(luz_render_variants(dir / "pocl"), std::set<std::string>{"0-0-0"})
        << "the render compiled luz_render for its launch shapes (or the device is not PoCL's)";

    const LuzRun user = luz(render, caches + " POCL_WORK_GROUP_SPECIALIZATION=1");
    ASSERT_EQ(user.code, 0) << user.err;
    EXPECT_GT(luz_render_variants(dir / "pocl").size(), 1u)
        << "the user's POCL_WORK_GROUP_SPECIALIZATION=1 was overridden";
}

}  // namespace
}  // namespace luz::test
