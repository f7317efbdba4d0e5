// The OpenCL error types: what their messages say.
#include "cl/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

using ::testing::HasSubstr;
using ::testing::Not;

namespace luz {
namespace {

TEST(ClErrorName, NamesKnownCodes) {
    EXPECT_STREQ(cl_error_name(CL_SUCCESS), "CL_SUCCESS");
    EXPECT_STREQ(cl_error_name(CL_OUT_OF_RESOURCES), "CL_OUT_OF_RESOURCES");
    EXPECT_STREQ(cl_error_name(CL_BUILD_PROGRAM_FAILURE), "CL_BUILD_PROGRAM_FAILURE");
    EXPECT_STREQ(cl_error_name(CL_INVALID_WORK_GROUP_SIZE), "CL_INVALID_WORK_GROUP_SIZE");
    EXPECT_STREQ(cl_error_name(CL_INVALID_DEVICE_PARTITION_COUNT), "CL_INVALID_DEVICE_PARTITION_COUNT");
    EXPECT_STREQ(cl_error_name(-72), "CL_MAX_SIZE_RESTRICTION_EXCEEDED");
    EXPECT_STREQ(cl_error_name(-1001), "CL_PLATFORM_NOT_FOUND_KHR");
}

// Every code OpenCL 1.2 defines (0, -1..-19, -30..-68) has its own name, so no case of the table
// was forgotten or duplicated.
TEST(ClErrorName, CoversEveryOpenCl12Code) {
    std::set<std::string> names;
    auto expect_named = [&](cl_int code) {
        const std::string name = cl_error_name(code);
        EXPECT_NE(name, "CL_UNKNOWN_ERROR") << code;
        EXPECT_TRUE(name.starts_with("CL_")) << code;
        EXPECT_TRUE(names.insert(name).second) << name << " names two codes";
    };
    expect_named(0);
    for (cl_int c = -1; c >= -19; --c) expect_named(c);
    for (cl_int c = -30; c >= -68; --c) expect_named(c);
}

TEST(ClErrorName, UnknownCodes) {
    EXPECT_STREQ(cl_error_name(-20), "CL_UNKNOWN_ERROR");
    EXPECT_STREQ(cl_error_name(1), "CL_UNKNOWN_ERROR");
    EXPECT_STREQ(cl_error_name(-123456), "CL_UNKNOWN_ERROR");
}

TEST(ClError, MessageHoldsCallCodeNameAndPlace) {
    const unsigned line = __LINE__ + 1;
    const ClError e("clEnqueueNDRangeKernel", CL_OUT_OF_RESOURCES, "render");
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("clEnqueueNDRangeKernel"));
    EXPECT_THAT(what, HasSubstr("(render)"));
    EXPECT_THAT(what, HasSubstr("CL_OUT_OF_RESOURCES (-5)"));
    EXPECT_THAT(what, HasSubstr("tests/cl/test_error.cpp:" + std::to_string(line)));
    // The place is relative to the source tree, not an absolute path of the build machine.
    EXPECT_THAT(what, Not(HasSubstr(LUZ_SOURCE_DIR "/tests")));
    EXPECT_EQ(what.find('\n'), std::string::npos);
    EXPECT_EQ(e.call(), "clEnqueueNDRangeKernel");
    EXPECT_EQ(e.code(), CL_OUT_OF_RESOURCES);
    EXPECT_STREQ(e.code_name(), "CL_OUT_OF_RESOURCES");
    EXPECT_EQ(e.file(), "tests/cl/test_error.cpp");
    EXPECT_EQ(e.line(), line);
}

TEST(ClError, IsAnInternalError) {
    try {
        throw ClError("clFinish", CL_INVALID_COMMAND_QUEUE);
    } catch (const InternalError& e) {
        EXPECT_THAT(e.what(), HasSubstr("clFinish failed: CL_INVALID_COMMAND_QUEUE (-36)"));
        return;
    }
    ADD_FAILURE() << "ClError is not caught as InternalError";
}

TEST(Check, PassesSuccessAndThrowsWithTheCallersPlace) {
    EXPECT_NO_THROW(check(CL_SUCCESS, "clFlush"));
    const unsigned line = __LINE__ + 2;
    try {
        check(CL_INVALID_VALUE, "clGetDeviceInfo", "CL_DEVICE_NAME");
        ADD_FAILURE() << "no throw";
    } catch (const ClError& e) {
        EXPECT_EQ(e.call(), "clGetDeviceInfo");
        EXPECT_EQ(e.code(), CL_INVALID_VALUE);
        EXPECT_EQ(e.detail(), "CL_DEVICE_NAME");
        EXPECT_EQ(e.line(), line);
        EXPECT_EQ(e.file(), "tests/cl/test_error.cpp");
    }
}

cl_int returns(cl_int code, int) { return code; }

TEST(LuzClCheck, NamesTheFunctionOfTheCall) {
    EXPECT_NO_THROW(LUZ_CL_CHECK(returns(CL_SUCCESS, 1)));
    const unsigned line = __LINE__ + 2;
    try {
        LUZ_CL_CHECK(returns(CL_INVALID_KERNEL_ARGS, 2));
        ADD_FAILURE() << "no throw";
    } catch (const ClError& e) {
        EXPECT_EQ(e.call(), "returns");
        EXPECT_EQ(e.code(), CL_INVALID_KERNEL_ARGS);
        EXPECT_EQ(e.line(), line);
        EXPECT_THAT(e.what(), HasSubstr("returns failed: CL_INVALID_KERNEL_ARGS (-52)"));
    }
}

TEST(ClCallName, StripsTheArguments) {
    EXPECT_EQ(cl_call_name("clFinish(ctx.queue())"), "clFinish");
    EXPECT_EQ(cl_call_name("clFinish"), "clFinish");
}

TEST(ClBuildError, MessageHoldsEveryDevicesLogVerbatim) {
    const std::vector<DeviceBuildLog> logs = {
        {"gpu-one", "kernels/render.cl:12:5: error: use of undeclared identifier 'x'"},
        {"cpu-two", "kernels/geom/sphere.h:3:1: warning: something\nkernels/geom/sphere.h:4:2: error: else"},
    };
    const ClBuildError e(CL_BUILD_PROGRAM_FAILURE, logs, "options: -DLUZ=1");
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("clBuildProgram (options: -DLUZ=1) failed: CL_BUILD_PROGRAM_FAILURE (-11)"));
    EXPECT_THAT(what, HasSubstr("gpu-one"));
    EXPECT_THAT(what, HasSubstr("kernels/render.cl:12:5: error: use of undeclared identifier 'x'"));
    EXPECT_THAT(what, HasSubstr("cpu-two"));
    EXPECT_THAT(what,
                HasSubstr("kernels/geom/sphere.h:3:1: warning: something\nkernels/geom/sphere.h:4:2: error: else"));
    ASSERT_EQ(e.logs().size(), 2u);
    EXPECT_EQ(e.logs()[1].device, "cpu-two");
    EXPECT_EQ(e.code(), CL_BUILD_PROGRAM_FAILURE);
    const ClError& base = e;  // caught as a ClError like any other OpenCL failure
    EXPECT_EQ(base.call(), "clBuildProgram");
}

TEST(ClBuildError, SaysWhenThereIsNoLog) {
    const ClBuildError e(CL_INVALID_BUILD_OPTIONS, {});
    EXPECT_THAT(e.what(), HasSubstr("CL_INVALID_BUILD_OPTIONS"));
    EXPECT_THAT(e.what(), HasSubstr("no build log"));
}

}  // namespace
}  // namespace luz
