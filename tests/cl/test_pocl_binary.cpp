// PoCL binaries kept without their bitcode (host/cl/pocl_binary.h): the cached entry has none,
// PoCL's own folder for the loaded program has none, the program still computes, and any binary
// the rewrite does not fully understand is left alone.
#include "cl/pocl_binary.h"

#include "cl/binary_cache.h"
#include "cl/error.h"
#include "cl/launch.h"
#include "cl/program.h"
#include "cl_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string_view>

namespace luz {
namespace {

constexpr std::size_t hash_at = 36, hash_bytes = 41;  // PoCL 3.1's header (pocl_binary.cpp)

bool contains(const std::vector<unsigned char>& bytes, std::string_view text) {
    return std::search(bytes.begin(), bytes.end(), text.begin(), text.end()) != bytes.end();
}

std::vector<unsigned char> driver_binary(cl_program program) {
    std::size_t size = 0;
    check(clGetProgramInfo(program, CL_PROGRAM_BINARY_SIZES, sizeof size, &size, nullptr), "clGetProgramInfo");
    std::vector<unsigned char> binary(size);
    unsigned char* data = binary.data();
    check(clGetProgramInfo(program, CL_PROGRAM_BINARIES, sizeof data, &data, nullptr), "clGetProgramInfo");
    return binary;
}

// PoCL's cache root as PoCL 3.1 chooses it (pocl_cache.c): POCL_CACHE_DIR as given, else
// $XDG_CACHE_HOME/pocl/kcache, else ~/.cache/pocl/kcache.
std::filesystem::path pocl_cache_root() {
    if (const char* dir = std::getenv("POCL_CACHE_DIR"); dir && *dir) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "pocl/kcache";
    const char* home = std::getenv("HOME");
    return std::filesystem::path(home ? home : "") / ".cache/pocl/kcache";
}

class PoclBinary : public ::testing::Test {
protected:
    void SetUp() override {
        source_ = assemble_kernel_source("kernels/test/vector_add.cl", test::test_kernel_files());
        key_ = program_cache_key(ctx_, source_, "");
    }
    bool pocl() const {
        return ctx_.device_info().platform_name.find("Portable Computing Language") != std::string::npos;
    }
    std::vector<unsigned char> from_source() const {
        return driver_binary(build_program(ctx_, source_, "", {false, ""}).program.get());
    }

    Context ctx_ = test::test_context();
    std::string source_;
    Digest key_{};
};

TEST_F(PoclBinary, CachedProgramLoadsWithoutBitcodeAndComputes) {
    const std::filesystem::path dir = test::fresh_output_dir();
    const BuildResult cold = build_program(ctx_, source_, "", {true, dir.string()});
    const CacheLoad entry = load_cache_entry(cold.cache_file, key_);
    ASSERT_EQ(entry.status, CacheLoad::Status::Ok) << entry.problem;
    const std::vector<unsigned char> driver = from_source();
    if (!pocl()) {
        EXPECT_EQ(entry.binary, driver) << "other drivers' binaries are cached as they give them";
        return;
    }
    ASSERT_TRUE(contains(driver, "/program.bc"));
    EXPECT_FALSE(contains(entry.binary, "/program.bc")) << "the cached PoCL binary still holds its bitcode";
    EXPECT_TRUE(contains(entry.binary, "/luz-no-program.bc"));
    EXPECT_LT(entry.binary.size(), driver.size());

    const BuildResult warm = build_program(ctx_, source_, "", {true, dir.string()});
    ASSERT_TRUE(warm.from_cache);
    // PoCL unpacked the program under the build hash the rewrite gave it: the kernel's code is
    // there, the bitcode (which PoCL would parse on every load) is not.
    const std::string hash(entry.binary.begin() + hash_at, entry.binary.begin() + hash_at + hash_bytes - 1);
    const std::filesystem::path folder = pocl_cache_root() / hash;
    EXPECT_TRUE(std::filesystem::exists(folder / "vector_add/0-0-0/vector_add.so")) << folder;
    EXPECT_FALSE(std::filesystem::exists(folder / "program.bc")) << folder;

    const int n = 1000;
    std::vector<float> a(n), b(n);
    for (int i = 0; i < n; ++i) a[i] = 0.25f * static_cast<float>(i), b[i] = 3.0f - static_cast<float>(i);
    const auto da = create_buffer(ctx_, "a", CL_MEM_READ_ONLY, a);
    const auto db = create_buffer(ctx_, "b", CL_MEM_READ_ONLY, b);
    const auto dc = create_buffer<float>(ctx_, "c", CL_MEM_WRITE_ONLY, n);
    const Kernel k = create_kernel(warm.program, "vector_add");
    set_args(k.get(), da, db, dc, n);
    const std::size_t global = 1024;
    launch(ctx_, k.get(), "vector_add", 1, &global, nullptr, nullptr);
    const std::vector<float> c = read_buffer(ctx_, dc);
    for (int i = 0; i < n; ++i) ASSERT_EQ(c[i], a[i] + b[i]) << i;
}

TEST_F(PoclBinary, WhatTheRewriteDoesNotKnowIsLeftAlone) {
    if (!pocl()) GTEST_SKIP() << "needs a PoCL binary to mutate";
    const std::vector<unsigned char> driver = from_source();
    const std::vector<unsigned char> lean = pocl_binary_without_bitcode(driver, key_);
    ASSERT_FALSE(lean.empty());
    EXPECT_EQ(pocl_binary_without_bitcode(driver, key_), lean) << "deterministic";
    EXPECT_TRUE(pocl_binary_without_bitcode(lean, key_).empty()) << "no bitcode left to drop";

    // Every cut of the binary, each byte within the header and a spread of the rest.
    for (std::size_t n = 0; n < driver.size(); n += (n < 256 ? 1 : 97))
        EXPECT_TRUE(pocl_binary_without_bitcode(std::span(driver).first(n), key_).empty()) << n;
    std::vector<unsigned char> longer = driver;
    longer.push_back(0);
    EXPECT_TRUE(pocl_binary_without_bitcode(longer, key_).empty()) << "a byte past the last kernel";

    std::vector<unsigned char> version = driver;
    version[16] += 1;
    EXPECT_TRUE(pocl_binary_without_bitcode(version, key_).empty()) << "another format version";

    // Without a kernel's generic work-group function PoCL would abort at its first launch.
    std::vector<unsigned char> no_generic = driver;
    const std::string_view generic = "/0-0-0/";
    auto at = std::search(no_generic.begin(), no_generic.end(), generic.begin(), generic.end());
    ASSERT_NE(at, no_generic.end());
    at[5] = '1';
    EXPECT_TRUE(pocl_binary_without_bitcode(no_generic, key_).empty());

    const std::string other = "NVIDIA's or anyone else's binary";
    EXPECT_TRUE(
        pocl_binary_without_bitcode(std::span(reinterpret_cast<const unsigned char*>(other.data()), other.size()), key_)
            .empty());
}

}  // namespace
}  // namespace luz
