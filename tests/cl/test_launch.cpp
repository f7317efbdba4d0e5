// Launches, kernel arguments and buffers through the helpers, end to end on the device.
#include "cl/launch.h"

#include "cl/error.h"
#include "cl/program.h"
#include "cl_test_support.h"
#include "kernels/shared/types.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

using ::testing::HasSubstr;

namespace luz {
namespace {

class Launch : public ::testing::Test {
protected:
    void SetUp() override {
        const std::string source = assemble_kernel_source("kernels/test/vector_add.cl", test::test_kernel_files());
        program_ = build_program(ctx_, source, "", {true, test::fresh_output_dir().string()}).program;
        kernel_ = create_kernel(program_, "vector_add");
    }
    Context ctx_ = test::test_context();
    Program program_;
    Kernel kernel_;
};

TEST_F(Launch, VectorAddEndToEnd) {
    const int n = 4099;  // not a multiple of any work-group size
    std::vector<float> a(n), b(n);
    for (int i = 0; i < n; ++i) {
        a[i] = std::sin(static_cast<float>(i));
        b[i] = static_cast<float>(i) * 0.25f;
    }
    const DeviceBuffer<float> da = create_buffer(ctx_, "a", CL_MEM_READ_ONLY, a);
    const DeviceBuffer<float> db = create_buffer(ctx_, "b", CL_MEM_READ_ONLY, b);
    const DeviceBuffer<float> dc = create_buffer<float>(ctx_, "c", CL_MEM_WRITE_ONLY, n);
    EXPECT_EQ(da.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(da.bytes(), n * sizeof(float));
    EXPECT_EQ(dc.name(), "c");
    set_args(kernel_.get(), da, db, dc, n);
    const std::size_t local = 64;
    const std::size_t global = (n + local - 1) / local * local;
    const Event e = launch(ctx_, kernel_.get(), "vector_add", 1, &global, &local, nullptr);
    const double seconds = event_seconds(e);
    EXPECT_TRUE(std::isfinite(seconds));
    EXPECT_GE(seconds, 0.0);
    const std::vector<float> c = read_buffer(ctx_, dc);
    ASSERT_EQ(c.size(), a.size());
    for (int i = 0; i < n; ++i) ASSERT_EQ(c[i], a[i] + b[i]) << i;
}

// A film's buffer (create_written_buffer): on a CPU device, host memory of its own on a huge
// page boundary that the device writes in place; elsewhere an ordinary buffer. Either way what
// the kernel writes reads back, and a small one is always an ordinary buffer.
TEST_F(Launch, WrittenBufferIsTheDevicesOwnOrHugePageHostMemory) {
    const int n = 1 << 20;  // 4 MiB of floats
    const DeviceBuffer<float> da = create_buffer(ctx_, "a", CL_MEM_READ_ONLY, std::vector<float>(n, 1.5f));
    const DeviceBuffer<float> dc = create_written_buffer<float>(ctx_, "c", CL_MEM_READ_WRITE, n);
    EXPECT_EQ(dc.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(dc.name(), "c");
    cl_mem_flags flags = 0;
    void* host = nullptr;
    ASSERT_EQ(clGetMemObjectInfo(dc.get(), CL_MEM_FLAGS, sizeof flags, &flags, nullptr), CL_SUCCESS);
    ASSERT_EQ(clGetMemObjectInfo(dc.get(), CL_MEM_HOST_PTR, sizeof host, &host, nullptr), CL_SUCCESS);
    if (ctx_.device_info().type == "cpu") {
        EXPECT_TRUE(flags & CL_MEM_USE_HOST_PTR);
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(host) % (std::size_t{2} << 20), 0u);
        EXPECT_EQ(host, dc.host_memory().get());
    } else {
        EXPECT_FALSE(flags & CL_MEM_USE_HOST_PTR);
    }
    set_args(kernel_.get(), da, da, dc, n);
    const std::size_t global = static_cast<std::size_t>(n), local = 64;
    launch(ctx_, kernel_.get(), "vector_add (written buffer)", 1, &global, &local, nullptr);
    const std::vector<float> c = read_buffer(ctx_, dc);
    for (int i = 0; i < n; ++i) ASSERT_EQ(c[i], 3.0f) << i;

    const DeviceBuffer<float> small = create_written_buffer<float>(ctx_, "small", CL_MEM_READ_WRITE, 256);
    ASSERT_EQ(clGetMemObjectInfo(small.get(), CL_MEM_FLAGS, sizeof flags, &flags, nullptr), CL_SUCCESS);
    EXPECT_FALSE(flags & CL_MEM_USE_HOST_PTR);
    EXPECT_EQ(small.host_memory(), nullptr);
}

TEST_F(Launch, OffsetAndPartialWritesAndReads) {
    const int n = 256;
    const auto da = create_buffer<float>(ctx_, "a", CL_MEM_READ_WRITE, n);
    const auto db = create_buffer<float>(ctx_, "b", CL_MEM_READ_WRITE, n);
    const auto dc = create_buffer(ctx_, "c", CL_MEM_READ_WRITE, std::vector<float>(n, -1.0f));
    write_buffer(ctx_, da, std::vector<float>(n, 1.0f));
    write_buffer(ctx_, db, std::vector<float>(n, 2.0f));
    write_buffer(ctx_, db, std::vector<float>(16, 10.0f), 100);  // elements 100..115
    set_args(kernel_.get(), da, db, dc, n);
    const std::size_t global = 128, offset = 64;  // items 64..191
    launch(ctx_, kernel_.get(), "vector_add (offset)", 1, &global, nullptr, &offset);
    std::vector<float> part(8);
    read_buffer(ctx_, dc, std::span<float>(part), 96);
    EXPECT_EQ(part, (std::vector<float>{3, 3, 3, 3, 11, 11, 11, 11}));
    const std::vector<float> c = read_buffer(ctx_, dc);
    EXPECT_EQ(c[63], -1.0f);
    EXPECT_EQ(c[64], 3.0f);
    EXPECT_EQ(c[191], 3.0f);
    EXPECT_EQ(c[192], -1.0f);
}

TEST_F(Launch, BadWorkGroupSizeNamesTheLaunchAndItsSizes) {
    const auto d = create_buffer<float>(ctx_, "x", CL_MEM_READ_WRITE, 100);
    set_args(kernel_.get(), d, d, d, 100);
    const std::size_t global = 100, local = 7;  // 100 is not a multiple of 7 (OpenCL 1.2)
    try {
        launch(ctx_, kernel_.get(), "vector_add tile 3", 1, &global, &local, nullptr);
        ADD_FAILURE() << "no throw";
    } catch (const ClError& e) {
        EXPECT_EQ(e.call(), "clEnqueueNDRangeKernel");
        EXPECT_EQ(e.code(), CL_INVALID_WORK_GROUP_SIZE);
        EXPECT_THAT(e.what(), HasSubstr("vector_add tile 3, global 100, local 7"));
    }
}

TEST_F(Launch, BadDimensionsAreAnInternalError) {
    const std::size_t global[4] = {1, 1, 1, 1};
    EXPECT_THROW(launch(ctx_, kernel_.get(), "x", 0, global, nullptr, nullptr), InternalError);
    EXPECT_THROW(launch(ctx_, kernel_.get(), "x", 4, global, nullptr, nullptr), InternalError);
}

TEST_F(Launch, BadArgumentNamesTheKernelAndIndex) {
    try {
        set_arg(kernel_.get(), 3, 1.0);  // a double where the kernel takes an int
        ADD_FAILURE() << "no throw";
    } catch (const ClError& e) {
        EXPECT_EQ(e.call(), "clSetKernelArg");
        EXPECT_EQ(e.code(), CL_INVALID_ARG_SIZE);
        EXPECT_THAT(e.what(), HasSubstr("vector_add, argument 3"));
    }
    try {
        set_arg(kernel_.get(), 9, 1);
        ADD_FAILURE() << "no throw";
    } catch (const ClError& e) {
        EXPECT_EQ(e.code(), CL_INVALID_ARG_INDEX);
        EXPECT_THAT(e.what(), HasSubstr("vector_add, argument 9"));
    }
}

TEST_F(Launch, BufferLargerThanTheDeviceAllowsNamesItAndBothSizes) {
    const std::uint64_t limit = ctx_.device_info().max_allocation;
    try {
        create_buffer<LuzBvhNode>(ctx_, "bvh nodes", CL_MEM_READ_ONLY, limit / sizeof(LuzBvhNode) + 1);
        ADD_FAILURE() << "no throw";
    } catch (const UserError& e) {
        const std::string what = e.what();
        EXPECT_THAT(what, HasSubstr("buffer \"bvh nodes\""));
        EXPECT_THAT(what, HasSubstr(std::to_string((limit / sizeof(LuzBvhNode) + 1) * sizeof(LuzBvhNode)) + " bytes"));
        EXPECT_THAT(what, HasSubstr(std::to_string(limit) + " bytes"));
        EXPECT_THAT(what, HasSubstr(ctx_.device_info().name));
        EXPECT_EQ(what.find('\n'), std::string::npos);
    }
    // An element count whose byte size overflows is refused before any arithmetic wraps.
    EXPECT_THROW(create_buffer<LuzBvhNode>(ctx_, "huge", CL_MEM_READ_ONLY, SIZE_MAX / 2), UserError);
}

TEST_F(Launch, EmptyBuffersAreAllowed) {
    const auto empty = create_buffer(ctx_, "cones", CL_MEM_READ_ONLY, std::vector<LuzCone>{});
    EXPECT_EQ(empty.size(), 0u);
    EXPECT_NE(empty.get(), nullptr);  // a real buffer the kernel can be given
    EXPECT_TRUE(read_buffer(ctx_, empty).empty());
    EXPECT_NO_THROW(set_arg(kernel_.get(), 0, empty));
}

TEST_F(Launch, OutOfRangeReadsAndWritesAreInternalErrors) {
    const auto d = create_buffer<float>(ctx_, "film", CL_MEM_READ_WRITE, 10);
    std::vector<float> eleven(11);
    EXPECT_THROW(write_buffer(ctx_, d, eleven), InternalError);
    EXPECT_THROW(read_buffer(ctx_, d, std::span<float>(eleven)), InternalError);
    std::vector<float> two(2);
    EXPECT_THROW(read_buffer(ctx_, d, std::span<float>(two), 9), InternalError);
    EXPECT_NO_THROW(read_buffer(ctx_, d, std::span<float>(two), 8));
    try {
        write_buffer(ctx_, d, eleven);
    } catch (const InternalError& e) {
        EXPECT_THAT(e.what(), HasSubstr("\"film\""));
    }
}

// The real headers (types.h, compat.h) assemble from the embedded table and compile for the
// device, and the device agrees with the host on every struct's size.
TEST(LayoutProbe, DeviceSizesMatchTheHost) {
    const Context ctx = test::test_context();
    const std::string source = assemble_kernel_source("kernels/test/layout_probe.cl", test::test_kernel_files());
    const BuildResult b = build_program(ctx, source, "", {false, ""});
    const Kernel k = create_kernel(b.program, "layout_probe");
    std::vector<int> host;
#define HOST_SIZE(type, bytes) host.push_back(int(sizeof(type)));
#define HOST_NO_FIELD(type, field, bytes)
    LUZ_LAYOUTS(HOST_SIZE, HOST_NO_FIELD)
#undef HOST_SIZE
#undef HOST_NO_FIELD
    host.push_back(-12345);
    const auto out = create_buffer<int>(ctx, "sizes", CL_MEM_WRITE_ONLY, 64);
    set_args(k.get(), out);
    const std::size_t one = 1;
    launch(ctx, k.get(), "layout_probe", 1, &one, nullptr, nullptr);
    std::vector<int> device(host.size());
    read_buffer(ctx, out, std::span<int>(device));
    EXPECT_EQ(device, host);
}

}  // namespace
}  // namespace luz
