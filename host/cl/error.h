// OpenCL failures as exceptions that say what failed, how and where:
//   "clEnqueueNDRangeKernel (render) failed: CL_OUT_OF_RESOURCES (-5) at host/render/tile.cpp:42"
// They are luz::InternalError (exit 2): an OpenCL failure is never the user's fault, except the
// few cases the layer turns into a UserError itself (no device matches --device, a buffer larger
// than the device allows).
#pragma once

#include "util/error.h"

#include <CL/cl.h>

#include <source_location>
#include <string>
#include <vector>

namespace luz {

// The macro name of an OpenCL error code ("CL_INVALID_VALUE"): every code of OpenCL 1.2, the
// codes later versions added and the common extension codes; "CL_UNKNOWN_ERROR" otherwise.
const char* cl_error_name(cl_int code);

class ClError : public InternalError {
public:
    // call: the failing function ("clBuildProgram"); detail: what it was working on, e.g. the
    // kernel's name (may be empty); where: the caller's place.
    ClError(std::string call, cl_int code, std::string detail = {},
            std::source_location where = std::source_location::current());

    const std::string& call() const { return call_; }
    cl_int code() const { return code_; }
    const char* code_name() const { return cl_error_name(code_); }
    const std::string& detail() const { return detail_; }
    const std::string& file() const { return file_; }  // relative to the source tree when inside it
    unsigned line() const { return line_; }

protected:
    // For subclasses that append to the one-line message (the build logs).
    ClError(std::string call, cl_int code, std::string detail, std::source_location where,
            const std::string& message_tail);

private:
    std::string call_;
    cl_int code_;
    std::string detail_;
    std::string file_;
    unsigned line_;
};

// One device's build log.
struct DeviceBuildLog {
    std::string device;  // the device's name
    std::string log;     // the compiler's output, verbatim (its "kernels/x.cl:12:3: error" lines)
};

// A program that failed to build: the message holds the log of every device of the program.
class ClBuildError : public ClError {
public:
    ClBuildError(cl_int code, std::vector<DeviceBuildLog> logs, std::string detail = {},
                 std::source_location where = std::source_location::current());

    const std::vector<DeviceBuildLog>& logs() const { return logs_; }

private:
    std::vector<DeviceBuildLog> logs_;
};

// Throws ClError unless code is CL_SUCCESS.
inline void check(cl_int code, const char* call, std::source_location where = std::source_location::current()) {
    if (code != CL_SUCCESS) throw ClError(call, code, {}, where);
}
// The same, naming what the call was working on (a kernel, a buffer).
inline void check(cl_int code, const char* call, const std::string& detail,
                  std::source_location where = std::source_location::current()) {
    if (code != CL_SUCCESS) throw ClError(call, code, detail, where);
}

// The function name of a stringified call: "clFinish(queue)" -> "clFinish".
std::string cl_call_name(const char* expression);

}  // namespace luz

// LUZ_CL_CHECK(clFinish(queue)): runs the call and throws ClError naming "clFinish" and this
// line unless it returns CL_SUCCESS.
#define LUZ_CL_CHECK(call)                                                                                          \
    do {                                                                                                            \
        const cl_int luz_cl_check_code_ = (call);                                                                   \
        if (luz_cl_check_code_ != CL_SUCCESS) throw ::luz::ClError(::luz::cl_call_name(#call), luz_cl_check_code_); \
    } while (0)
