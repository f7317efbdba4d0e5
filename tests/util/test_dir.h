// A writable folder of the running test's own: LUZ_TEST_OUTPUT_DIR/<area>/<Suite>.<Test>. ctest
// runs every GoogleTest case as its own process and `ctest -j` runs several at once, so two tests
// must never write into the same folder (one's remove_all under the other's build is a random
// failure). Header-only: test executables that do not link luz_test_util use it too.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace luz::test {

// "Suite.Test" of the running GoogleTest case, parameterised names with '/' made '_';
// "no-test" outside one.
inline std::string current_test_name() {
    const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = t ? std::string(t->test_suite_name()) + "." + t->name() : "no-test";
    for (char& c : name)
        if (c == '/') c = '_';
    return name;
}

// LUZ_TEST_OUTPUT_DIR/<area>/<Suite>.<Test>[.<tag>], created; emptied first when `fresh`.
inline std::filesystem::path own_test_dir(const std::string& area, bool fresh, const std::string& tag = "") {
    std::string name = current_test_name();
    if (!tag.empty()) name += "." + tag;
    const std::filesystem::path dir = std::filesystem::path(LUZ_TEST_OUTPUT_DIR) / area / name;
    if (fresh) std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace luz::test
