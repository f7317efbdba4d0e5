// Program builds: build logs that name the right file and line, and the binary cache on the
// real device (hit, miss on changed options, truncated and corrupted entries rebuilt, a folder
// that cannot be made), with the cached program shown to compute correctly.
#include "cl/program.h"

#include "cl/error.h"
#include "cl/launch.h"
#include "cl_test_support.h"
#include "kernels/shared/host_vector.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

using ::testing::HasSubstr;
using ::testing::IsEmpty;

namespace luz {
namespace {

std::string test_source(const std::string& name) {
    return assemble_kernel_source("kernels/test/" + name, test::test_kernel_files());
}

std::string test_kernel_text(const std::string& name) {
    return test::read_file(std::filesystem::path(LUZ_SOURCE_DIR) / "tests/cl/kernels" / name);
}

// Runs vector_add from the program and checks every element.
void expect_vector_add_works(const Context& ctx, const Program& program) {
    const int n = 1000;
    std::vector<float> a(n), b(n);
    for (int i = 0; i < n; ++i) {
        a[i] = 0.5f * static_cast<float>(i);
        b[i] = 1000.0f - 2.0f * static_cast<float>(i);
    }
    const auto da = create_buffer(ctx, "a", CL_MEM_READ_ONLY, a);
    const auto db = create_buffer(ctx, "b", CL_MEM_READ_ONLY, b);
    const auto dc = create_buffer<float>(ctx, "c", CL_MEM_WRITE_ONLY, n);
    const Kernel k = create_kernel(program, "vector_add");
    set_args(k.get(), da, db, dc, n);
    const std::size_t global = 1024;
    launch(ctx, k.get(), "vector_add", 1, &global, nullptr, nullptr);
    const std::vector<float> c = read_buffer(ctx, dc);
    ASSERT_EQ(c.size(), static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) ASSERT_EQ(c[i], a[i] + b[i]) << i;
}

std::size_t entries(const std::filesystem::path& dir) {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().extension() == ".clbin";
    return n;
}

TEST(BuildProgram, BrokenKernelLogNamesTheFileAndLine) {
    const Context ctx = test::test_context();
    const unsigned line = test::line_of(test_kernel_text("broken.cl"), "LUZ_BROKEN_LINE");
    ASSERT_GT(line, 0u);
    const std::filesystem::path dir = test::fresh_output_dir();
    try {
        build_program(ctx, test_source("broken.cl"), "", {true, dir.string()});
        ADD_FAILURE() << "the broken kernel built";
    } catch (const ClBuildError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.code(), CL_BUILD_PROGRAM_FAILURE);
        EXPECT_THAT(what, HasSubstr("kernels/test/broken.cl:" + std::to_string(line) + ":"));
        EXPECT_THAT(what, HasSubstr("undeclared_identifier"));
        EXPECT_THAT(what, HasSubstr(ctx.device_info().name));
        ASSERT_EQ(e.logs().size(), 1u);
        EXPECT_EQ(e.logs()[0].device, ctx.device_info().name);
    }
    EXPECT_EQ(entries(dir), 0u);  // nothing cached
}

// The markers after an include put the including file's lines right again.
TEST(BuildProgram, ErrorsInAHeaderAndAfterItNameBothPlaces) {
    const Context ctx = test::test_context();
    const unsigned header_line = test::line_of(test_kernel_text("broken_header.h"), "LUZ_BROKEN_HEADER_LINE");
    const unsigned after_line = test::line_of(test_kernel_text("broken_include.cl"), "LUZ_BROKEN_AFTER_INCLUDE");
    ASSERT_GT(header_line, 0u);
    ASSERT_GT(after_line, 0u);
    try {
        build_program(ctx, test_source("broken_include.cl"), "", {false, ""});
        ADD_FAILURE() << "the broken kernel built";
    } catch (const ClBuildError& e) {
        const std::string what = e.what();
        EXPECT_THAT(what, HasSubstr("kernels/test/broken_header.h:" + std::to_string(header_line) + ":"));
        EXPECT_THAT(what, HasSubstr("kernels/test/broken_include.cl:" + std::to_string(after_line) + ":"));
    }
}

TEST(BuildProgram, BadOptionsAreABuildError) {
    const Context ctx = test::test_context();
    EXPECT_THROW(build_program(ctx, test_source("vector_add.cl"), "-not-an-option-at-all", {false, ""}), ClBuildError);
}

TEST(BuildProgram, ABuildWithoutCacheRuns) {
    const Context ctx = test::test_context();
    const BuildResult b =
        build_program(ctx, test_source("vector_add.cl"), "", {false, "/nonexistent/should/not/be/made"});
    EXPECT_FALSE(b.from_cache);
    EXPECT_THAT(b.warnings, IsEmpty());  // --no-cache is not trouble
    EXPECT_EQ(b.cache_file, "");
    EXPECT_GT(b.seconds, 0.0);
    EXPECT_FALSE(std::filesystem::exists("/nonexistent/should/not/be/made"));
    expect_vector_add_works(ctx, b.program);
}

TEST(CreateKernel, UnknownNameIsAClErrorNamingIt) {
    const Context ctx = test::test_context();
    const BuildResult b = build_program(ctx, test_source("vector_add.cl"), "", {false, ""});
    try {
        create_kernel(b.program, "no_such_kernel");
        ADD_FAILURE() << "no throw";
    } catch (const ClError& e) {
        EXPECT_EQ(e.code(), CL_INVALID_KERNEL_NAME);
        EXPECT_THAT(e.what(), HasSubstr("clCreateKernel (no_such_kernel)"));
    }
}

class ProgramCache : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = test::fresh_output_dir();
        source_ = test_source("vector_add.cl");
    }
    BuildResult build(const std::string& options = "") const {
        return build_program(ctx_, source_, options, {true, dir_.string()});
    }
    Context ctx_ = test::test_context();
    std::filesystem::path dir_;
    std::string source_;
};

TEST_F(ProgramCache, ColdMissThenHit) {
    const BuildResult cold = build();
    EXPECT_FALSE(cold.from_cache);
    EXPECT_THAT(cold.warnings, IsEmpty());
    ASSERT_FALSE(cold.cache_file.empty());
    EXPECT_TRUE(std::filesystem::exists(cold.cache_file));
    EXPECT_EQ(std::filesystem::path(cold.cache_file).parent_path(), dir_);
    EXPECT_EQ(entries(dir_), 1u);
    expect_vector_add_works(ctx_, cold.program);

    const BuildResult warm = build();
    EXPECT_TRUE(warm.from_cache);
    EXPECT_THAT(warm.warnings, IsEmpty());
    EXPECT_EQ(warm.cache_file, cold.cache_file);
    EXPECT_EQ(entries(dir_), 1u);
    expect_vector_add_works(ctx_, warm.program);
}

TEST_F(ProgramCache, ChangedOptionsMiss) {
    const BuildResult a = build();
    const BuildResult b = build("-DLUZ_SOMETHING=1");
    EXPECT_FALSE(b.from_cache);
    EXPECT_NE(a.cache_file, b.cache_file);
    EXPECT_EQ(entries(dir_), 2u);
    EXPECT_TRUE(build("-DLUZ_SOMETHING=1").from_cache);
    EXPECT_TRUE(build().from_cache);
}

TEST_F(ProgramCache, ChangedSourceMisses) {
    build();
    source_ += "\n// an edit\n";
    EXPECT_FALSE(build().from_cache);
    EXPECT_EQ(entries(dir_), 2u);
}

TEST_F(ProgramCache, TruncatedEntryIsDeletedAndRebuilt) {
    const BuildResult cold = build();
    const auto size = std::filesystem::file_size(cold.cache_file);
    std::filesystem::resize_file(cold.cache_file, size / 2);

    const BuildResult again = build();
    EXPECT_FALSE(again.from_cache);
    ASSERT_EQ(again.warnings.size(), 1u);
    EXPECT_THAT(again.warnings[0], HasSubstr(cold.cache_file));
    EXPECT_THAT(again.warnings[0], HasSubstr("truncated"));
    EXPECT_EQ(std::filesystem::file_size(again.cache_file), size);  // written again, whole
    expect_vector_add_works(ctx_, again.program);

    const BuildResult warm = build();
    EXPECT_TRUE(warm.from_cache);
    expect_vector_add_works(ctx_, warm.program);
}

TEST_F(ProgramCache, CorruptedPayloadIsDeletedAndRebuilt) {
    const BuildResult cold = build();
    std::string bytes = test::read_file(cold.cache_file);
    const std::size_t middle = cache_header_bytes + (bytes.size() - cache_header_bytes) / 2;
    bytes[middle] = static_cast<char>(bytes[middle] ^ 0x5a);
    test::write_file(cold.cache_file, bytes);

    const BuildResult again = build();
    EXPECT_FALSE(again.from_cache);
    ASSERT_EQ(again.warnings.size(), 1u);
    EXPECT_THAT(again.warnings[0], HasSubstr("checksum"));
    expect_vector_add_works(ctx_, again.program);
    const BuildResult warm = build();
    EXPECT_TRUE(warm.from_cache);
    expect_vector_add_works(ctx_, warm.program);
}

// An entry whose checksum is right but whose binary the driver will not take (as after a driver
// change that kept its version string): deleted and rebuilt too.
TEST_F(ProgramCache, EntryTheDriverRejectsIsDeletedAndRebuilt) {
    const BuildResult cold = build();
    const CacheLoad good = load_cache_entry(cold.cache_file, program_cache_key(ctx_, source_, ""));
    ASSERT_EQ(good.status, CacheLoad::Status::Ok) << "the test computes the key as build_program does";
    std::vector<unsigned char> garbage(good.binary.size(), 0);
    for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<unsigned char>(i * 7 + 3);
    const std::vector<unsigned char> entry = encode_cache_entry(program_cache_key(ctx_, source_, ""), garbage);
    test::write_file(cold.cache_file, std::string(entry.begin(), entry.end()));

    const BuildResult again = build();
    EXPECT_FALSE(again.from_cache);
    ASSERT_EQ(again.warnings.size(), 1u);
    EXPECT_THAT(again.warnings[0], HasSubstr("driver"));
    expect_vector_add_works(ctx_, again.program);
    EXPECT_TRUE(build().from_cache);
}

TEST_F(ProgramCache, FolderThatCannotBeCreatedIsAWarningNotAnError) {
    const std::filesystem::path blocker = dir_ / "a-file";
    test::write_file(blocker, "not a folder");
    const BuildResult b = build_program(ctx_, source_, "", {true, (blocker / "cache").string()});
    EXPECT_FALSE(b.from_cache);
    ASSERT_EQ(b.warnings.size(), 1u);
    EXPECT_THAT(b.warnings[0], HasSubstr("cannot create the cache folder"));
    EXPECT_EQ(b.cache_file, "");
    expect_vector_add_works(ctx_, b.program);
}

TEST_F(ProgramCache, EnvironmentVariableMovesTheCache) {
    const std::filesystem::path env_dir = dir_ / "from-env";
    test::ScopedEnv env("LUZ_CACHE_DIR", env_dir.string());
    const BuildResult b = build_program(ctx_, source_, "", {});
    EXPECT_EQ(std::filesystem::path(b.cache_file).parent_path(), env_dir);
    EXPECT_TRUE(build_program(ctx_, source_, "", {}).from_cache);
}

// The medium kernel through the cache: a program from a cached binary computes the same hit
// distances as the host does in double precision.
TEST_F(ProgramCache, MediumKernelFromTheCacheComputesHits) {
    source_ = test_source("medium.cl");
    const BuildResult cold = build("-cl-std=CL1.2");
    const BuildResult warm = build("-cl-std=CL1.2");
    ASSERT_FALSE(cold.from_cache);
    ASSERT_TRUE(warm.from_cache);

    // Spheres along x, a floor triangle far below; rays from the origin at each sphere centre.
    const std::vector<float4> spheres = {{3, 0, 0, 1}, {0, 5, 0, 0.5f}, {0, 0, -9, 2}, {-4, -4, 4, 1.5f}};
    const std::vector<float4> triangles = {{-100, -50, -100, 0}, {100, -50, -100, 0}, {0, -50, 100, 0}};
    std::vector<float4> rays;
    for (const float4& s : spheres) {
        rays.push_back({0, 0, 0, 0});
        rays.push_back({s.x, s.y, s.z, INFINITY});
    }
    rays.push_back({0, 0, 0, 0});  // straight down to the floor
    rays.push_back({0, -1, 0, INFINITY});
    rays.push_back({0, 0, 0, 0});  // up and away: a miss
    rays.push_back({0.1f, 1, 0.2f, INFINITY});
    const int ray_count = static_cast<int>(rays.size() / 2);

    for (const BuildResult* b : {&cold, &warm}) {
        const auto ds = create_buffer(ctx_, "spheres", CL_MEM_READ_ONLY, spheres);
        const auto dt = create_buffer(ctx_, "triangles", CL_MEM_READ_ONLY, triangles);
        const auto dr = create_buffer(ctx_, "rays", CL_MEM_READ_ONLY, rays);
        const auto dh = create_buffer<float4>(ctx_, "hits", CL_MEM_WRITE_ONLY, ray_count);
        const auto dc = create_buffer<float4>(ctx_, "colours", CL_MEM_WRITE_ONLY, ray_count);
        const Kernel k = create_kernel(b->program, "medium_trace");
        set_args(k.get(), ds, static_cast<int>(spheres.size()), dt, 1, dr, ray_count, float4{5, 5, 5, 0},
                 float4{1, 1, 1, 0}, dh, dc);
        const std::size_t global = static_cast<std::size_t>(ray_count);
        launch(ctx_, k.get(), "medium_trace", 1, &global, nullptr, nullptr);
        const std::vector<float4> hits = read_buffer(ctx_, dh);
        const std::vector<float4> colours = read_buffer(ctx_, dc);
        for (std::size_t i = 0; i < spheres.size(); ++i) {
            const double cx = spheres[i].x, cy = spheres[i].y, cz = spheres[i].z;
            // The direction is the centre itself (not unit): t = 1 - r/|c|.
            const double expected = 1.0 - spheres[i].w / std::sqrt(cx * cx + cy * cy + cz * cz);
            // float32 through a dozen operations with the stable quadratic: a few ulps of t < 1.
            EXPECT_NEAR(hits[i].x, expected, 1e-6) << "sphere " << i;
            EXPECT_EQ(static_cast<int>(hits[i].y), static_cast<int>(i) * 2) << "sphere " << i;
        }
        EXPECT_NEAR(hits[4].x, 50.0, 50.0 * 1e-6);
        EXPECT_EQ(static_cast<int>(hits[4].y), 1);  // triangle 0
        EXPECT_TRUE(std::isinf(hits[5].x));
        EXPECT_EQ(static_cast<int>(hits[5].y), -1);
        for (const float4& c : colours) {
            EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
            EXPECT_GE(c.x, 0.0f);
            EXPECT_LT(c.x, 1.0f);
        }
    }
}

}  // namespace
}  // namespace luz
