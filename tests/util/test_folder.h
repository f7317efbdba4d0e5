// A folder of the running test's own under LUZ_TEST_OUTPUT_DIR, for what it writes: no two
// tests (nor two runs of one) share one. Header-only: test targets that do not link
// luz_test_util use it too.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace luz::test {

// LUZ_TEST_OUTPUT_DIR/<area>/<suite>.<test> ('/' of parameterised names as '_'), emptied.
inline std::filesystem::path fresh_test_folder(const std::string& area) {
    const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(t->test_suite_name()) + "." + t->name();
    for (char& c : name)
        if (c == '/') c = '_';
    const std::filesystem::path dir = std::filesystem::path(LUZ_TEST_OUTPUT_DIR) / area / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace luz::test
