// The embedded kernel tables hold exactly the files on disk, byte for byte. This is the test
// that the CMake embedding dependency is real: an embed that went stale fails it.
#include "cl/kernel_source.h"

#include "cl_test_support.h"

#include <gtest/gtest.h>

#include <set>

namespace luz {
namespace {

void expect_matches_disk(std::span<const EmbeddedFile> table, const std::string& prefix,
                         const std::filesystem::path& dir) {
    std::set<std::string> names;
    for (const EmbeddedFile& f : table) {
        const std::string name = f.name;
        EXPECT_TRUE(names.insert(name).second) << name << " is embedded twice";
        ASSERT_TRUE(name.starts_with(prefix)) << name;
        const std::filesystem::path path = dir / name.substr(prefix.size());
        ASSERT_TRUE(std::filesystem::is_regular_file(path)) << name << " is embedded but " << path << " does not exist";
        const std::string on_disk = test::read_file(path);
        EXPECT_EQ(f.size, on_disk.size())
            << name << ": the embedded copy is stale (rebuild, and check the CMake dependency)";
        EXPECT_TRUE(std::string(f.text, f.size) == on_disk)
            << name << ": the embedded copy differs from " << path << " (stale embed)";
        EXPECT_EQ(f.text[f.size], '\0') << name;
    }
}

TEST(EmbeddedKernels, MatchTheFilesOnDisk) {
    ASSERT_GT(embedded_kernels().size(), 0u);
    expect_matches_disk(embedded_kernels(), "kernels/", std::filesystem::path(LUZ_SOURCE_DIR) / "kernels");
}

TEST(EmbeddedKernels, HoldTheSharedHeaders) {
    std::set<std::string> names;
    for (const EmbeddedFile& f : embedded_kernels()) names.insert(f.name);
    EXPECT_TRUE(names.count("kernels/shared/types.h"));
    EXPECT_TRUE(names.count("kernels/shared/compat.h"));
}

// Every embedded .cl entry point assembles: no include of it names a file missing from the table.
TEST(EmbeddedKernels, EveryEntryPointAssembles) {
    for (const EmbeddedFile& f : embedded_kernels()) {
        const std::string name = f.name;
        if (!name.ends_with(".cl")) continue;
        EXPECT_NO_THROW(assemble_kernel_source(name, KernelFiles::embedded(embedded_kernels()))) << name;
    }
}

TEST(EmbeddedTestKernels, MatchTheFilesOnDisk) {
    const std::span<const EmbeddedFile> table(luz_test_cl_kernels, luz_test_cl_kernels_count);
    ASSERT_GT(table.size(), 0u);
    expect_matches_disk(table, "kernels/test/", std::filesystem::path(LUZ_SOURCE_DIR) / "tests/cl/kernels");
}

}  // namespace
}  // namespace luz
