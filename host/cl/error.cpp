#include "cl/error.h"

#include <string_view>

namespace luz {

const char* cl_error_name(cl_int code) {
    switch (code) {
#define LUZ_CL_CODE(name, value) \
    case value:                  \
        return #name;
        // OpenCL 1.2 (numbers rather than the header's macros: with CL_TARGET_OPENCL_VERSION=120
        // the headers leave out the later codes, and one list in one style is easier to check)
        LUZ_CL_CODE(CL_SUCCESS, 0)
        LUZ_CL_CODE(CL_DEVICE_NOT_FOUND, -1)
        LUZ_CL_CODE(CL_DEVICE_NOT_AVAILABLE, -2)
        LUZ_CL_CODE(CL_COMPILER_NOT_AVAILABLE, -3)
        LUZ_CL_CODE(CL_MEM_OBJECT_ALLOCATION_FAILURE, -4)
        LUZ_CL_CODE(CL_OUT_OF_RESOURCES, -5)
        LUZ_CL_CODE(CL_OUT_OF_HOST_MEMORY, -6)
        LUZ_CL_CODE(CL_PROFILING_INFO_NOT_AVAILABLE, -7)
        LUZ_CL_CODE(CL_MEM_COPY_OVERLAP, -8)
        LUZ_CL_CODE(CL_IMAGE_FORMAT_MISMATCH, -9)
        LUZ_CL_CODE(CL_IMAGE_FORMAT_NOT_SUPPORTED, -10)
        LUZ_CL_CODE(CL_BUILD_PROGRAM_FAILURE, -11)
        LUZ_CL_CODE(CL_MAP_FAILURE, -12)
        LUZ_CL_CODE(CL_MISALIGNED_SUB_BUFFER_OFFSET, -13)
        LUZ_CL_CODE(CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST, -14)
        LUZ_CL_CODE(CL_COMPILE_PROGRAM_FAILURE, -15)
        LUZ_CL_CODE(CL_LINKER_NOT_AVAILABLE, -16)
        LUZ_CL_CODE(CL_LINK_PROGRAM_FAILURE, -17)
        LUZ_CL_CODE(CL_DEVICE_PARTITION_FAILED, -18)
        LUZ_CL_CODE(CL_KERNEL_ARG_INFO_NOT_AVAILABLE, -19)
        LUZ_CL_CODE(CL_INVALID_VALUE, -30)
        LUZ_CL_CODE(CL_INVALID_DEVICE_TYPE, -31)
        LUZ_CL_CODE(CL_INVALID_PLATFORM, -32)
        LUZ_CL_CODE(CL_INVALID_DEVICE, -33)
        LUZ_CL_CODE(CL_INVALID_CONTEXT, -34)
        LUZ_CL_CODE(CL_INVALID_QUEUE_PROPERTIES, -35)
        LUZ_CL_CODE(CL_INVALID_COMMAND_QUEUE, -36)
        LUZ_CL_CODE(CL_INVALID_HOST_PTR, -37)
        LUZ_CL_CODE(CL_INVALID_MEM_OBJECT, -38)
        LUZ_CL_CODE(CL_INVALID_IMAGE_FORMAT_DESCRIPTOR, -39)
        LUZ_CL_CODE(CL_INVALID_IMAGE_SIZE, -40)
        LUZ_CL_CODE(CL_INVALID_SAMPLER, -41)
        LUZ_CL_CODE(CL_INVALID_BINARY, -42)
        LUZ_CL_CODE(CL_INVALID_BUILD_OPTIONS, -43)
        LUZ_CL_CODE(CL_INVALID_PROGRAM, -44)
        LUZ_CL_CODE(CL_INVALID_PROGRAM_EXECUTABLE, -45)
        LUZ_CL_CODE(CL_INVALID_KERNEL_NAME, -46)
        LUZ_CL_CODE(CL_INVALID_KERNEL_DEFINITION, -47)
        LUZ_CL_CODE(CL_INVALID_KERNEL, -48)
        LUZ_CL_CODE(CL_INVALID_ARG_INDEX, -49)
        LUZ_CL_CODE(CL_INVALID_ARG_VALUE, -50)
        LUZ_CL_CODE(CL_INVALID_ARG_SIZE, -51)
        LUZ_CL_CODE(CL_INVALID_KERNEL_ARGS, -52)
        LUZ_CL_CODE(CL_INVALID_WORK_DIMENSION, -53)
        LUZ_CL_CODE(CL_INVALID_WORK_GROUP_SIZE, -54)
        LUZ_CL_CODE(CL_INVALID_WORK_ITEM_SIZE, -55)
        LUZ_CL_CODE(CL_INVALID_GLOBAL_OFFSET, -56)
        LUZ_CL_CODE(CL_INVALID_EVENT_WAIT_LIST, -57)
        LUZ_CL_CODE(CL_INVALID_EVENT, -58)
        LUZ_CL_CODE(CL_INVALID_OPERATION, -59)
        LUZ_CL_CODE(CL_INVALID_GL_OBJECT, -60)
        LUZ_CL_CODE(CL_INVALID_BUFFER_SIZE, -61)
        LUZ_CL_CODE(CL_INVALID_MIP_LEVEL, -62)
        LUZ_CL_CODE(CL_INVALID_GLOBAL_WORK_SIZE, -63)
        LUZ_CL_CODE(CL_INVALID_PROPERTY, -64)
        LUZ_CL_CODE(CL_INVALID_IMAGE_DESCRIPTOR, -65)
        LUZ_CL_CODE(CL_INVALID_COMPILER_OPTIONS, -66)
        LUZ_CL_CODE(CL_INVALID_LINKER_OPTIONS, -67)
        LUZ_CL_CODE(CL_INVALID_DEVICE_PARTITION_COUNT, -68)
        // OpenCL 2.0 to 3.0: a 3.0 driver may return them even to a 1.2 host
        LUZ_CL_CODE(CL_INVALID_PIPE_SIZE, -69)
        LUZ_CL_CODE(CL_INVALID_DEVICE_QUEUE, -70)
        LUZ_CL_CODE(CL_INVALID_SPEC_ID, -71)
        LUZ_CL_CODE(CL_MAX_SIZE_RESTRICTION_EXCEEDED, -72)
        // Khronos and vendor extensions (cl_ext.h, cl_gl.h, cl_d3d*.h, cl_dx9*.h, cl_egl.h)
        LUZ_CL_CODE(CL_INVALID_GL_SHAREGROUP_REFERENCE_KHR, -1000)
        LUZ_CL_CODE(CL_PLATFORM_NOT_FOUND_KHR, -1001)
        LUZ_CL_CODE(CL_INVALID_D3D10_DEVICE_KHR, -1002)
        LUZ_CL_CODE(CL_INVALID_D3D10_RESOURCE_KHR, -1003)
        LUZ_CL_CODE(CL_D3D10_RESOURCE_ALREADY_ACQUIRED_KHR, -1004)
        LUZ_CL_CODE(CL_D3D10_RESOURCE_NOT_ACQUIRED_KHR, -1005)
        LUZ_CL_CODE(CL_INVALID_D3D11_DEVICE_KHR, -1006)
        LUZ_CL_CODE(CL_INVALID_D3D11_RESOURCE_KHR, -1007)
        LUZ_CL_CODE(CL_D3D11_RESOURCE_ALREADY_ACQUIRED_KHR, -1008)
        LUZ_CL_CODE(CL_D3D11_RESOURCE_NOT_ACQUIRED_KHR, -1009)
        LUZ_CL_CODE(CL_INVALID_DX9_MEDIA_ADAPTER_KHR, -1010)
        LUZ_CL_CODE(CL_INVALID_DX9_MEDIA_SURFACE_KHR, -1011)
        LUZ_CL_CODE(CL_DX9_MEDIA_SURFACE_ALREADY_ACQUIRED_KHR, -1012)
        LUZ_CL_CODE(CL_DX9_MEDIA_SURFACE_NOT_ACQUIRED_KHR, -1013)
        LUZ_CL_CODE(CL_DEVICE_PARTITION_FAILED_EXT, -1057)
        LUZ_CL_CODE(CL_INVALID_PARTITION_COUNT_EXT, -1058)
        LUZ_CL_CODE(CL_INVALID_PARTITION_NAME_EXT, -1059)
        LUZ_CL_CODE(CL_EGL_RESOURCE_NOT_ACQUIRED_KHR, -1092)
        LUZ_CL_CODE(CL_INVALID_EGL_OBJECT_KHR, -1093)
        LUZ_CL_CODE(CL_INVALID_ACCELERATOR_INTEL, -1094)
        LUZ_CL_CODE(CL_INVALID_ACCELERATOR_TYPE_INTEL, -1095)
        LUZ_CL_CODE(CL_INVALID_ACCELERATOR_DESCRIPTOR_INTEL, -1096)
        LUZ_CL_CODE(CL_ACCELERATOR_TYPE_NOT_SUPPORTED_INTEL, -1097)
        LUZ_CL_CODE(CL_INVALID_VA_API_MEDIA_ADAPTER_INTEL, -1098)
        LUZ_CL_CODE(CL_INVALID_VA_API_MEDIA_SURFACE_INTEL, -1099)
        LUZ_CL_CODE(CL_VA_API_MEDIA_SURFACE_ALREADY_ACQUIRED_INTEL, -1100)
        LUZ_CL_CODE(CL_VA_API_MEDIA_SURFACE_NOT_ACQUIRED_INTEL, -1101)
        LUZ_CL_CODE(CL_COMMAND_TERMINATED_ITSELF_WITH_FAILURE_ARM, -1108)
        LUZ_CL_CODE(CL_CONTEXT_TERMINATED_KHR, -1121)
        LUZ_CL_CODE(CL_INVALID_COMMAND_BUFFER_KHR, -1138)
        LUZ_CL_CODE(CL_INVALID_SYNC_POINT_WAIT_LIST_KHR, -1139)
        LUZ_CL_CODE(CL_INCOMPATIBLE_COMMAND_QUEUE_KHR, -1140)
        LUZ_CL_CODE(CL_INVALID_MUTABLE_COMMAND_KHR, -1141)
        LUZ_CL_CODE(CL_INVALID_SEMAPHORE_KHR, -1142)
        // Not in any header, but what NVIDIA's driver reports for an out-of-bounds access in a
        // kernel; naming it saves a search.
        LUZ_CL_CODE(NVIDIA_ILLEGAL_MEMORY_ACCESS, -9999)
#undef LUZ_CL_CODE
    }
    return "CL_UNKNOWN_ERROR";
}

std::string cl_call_name(const char* expression) {
    const std::string_view e(expression);
    return std::string(e.substr(0, e.find('(')));
}

namespace {

// Places under the source tree are shown relative to its root (LUZ_SOURCE_DIR, from CMake). A
// place compiled with a relative path (ccache's base_dir rewrites the compiler's paths to ones
// relative to the build folder: "../../../tests/cl/test_error.cpp") loses its leading "../".
std::string relative_to_source_tree(const char* file) {
    std::string_view f(file);
#ifdef LUZ_SOURCE_DIR
    constexpr std::string_view root = LUZ_SOURCE_DIR;
    if (f.starts_with(root)) f.remove_prefix(root.size());
#endif
    while (f.starts_with("../")) f.remove_prefix(3);
    return std::string(f);
}

std::string one_line(const std::string& call, cl_int code, const std::string& detail, const std::string& file,
                     unsigned line) {
    std::string s = call;
    if (!detail.empty()) s.append(" (").append(detail).append(")");
    s.append(" failed: ").append(cl_error_name(code));
    s.append(" (").append(std::to_string(code)).append(") at ");
    s.append(file).append(":").append(std::to_string(line));
    return s;
}

std::string logs_text(const std::vector<DeviceBuildLog>& logs) {
    std::string s;
    if (logs.empty()) s = "\n(the driver gave no build log)";
    for (const DeviceBuildLog& l : logs) {
        s.append("\nbuild log of device \"").append(l.device).append("\":\n");
        s.append(l.log.empty() ? std::string("(empty)") : l.log);
        if (!s.ends_with('\n')) s.push_back('\n');
    }
    while (s.ends_with('\n')) s.pop_back();
    return s;
}

}  // namespace

ClError::ClError(std::string call, cl_int code, std::string detail, std::source_location where)
    : ClError(std::move(call), code, std::move(detail), where, std::string()) {}

ClError::ClError(std::string call, cl_int code, std::string detail, std::source_location where,
                 const std::string& message_tail)
    : InternalError(one_line(call, code, detail, relative_to_source_tree(where.file_name()), where.line()) +
                    message_tail),
      call_(std::move(call)),
      code_(code),
      detail_(std::move(detail)),
      file_(relative_to_source_tree(where.file_name())),
      line_(where.line()) {}

ClBuildError::ClBuildError(cl_int code, std::vector<DeviceBuildLog> logs, std::string detail,
                           std::source_location where)
    : ClError("clBuildProgram", code, std::move(detail), where, logs_text(logs)), logs_(std::move(logs)) {}

}  // namespace luz
