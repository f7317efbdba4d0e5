// The two kinds of failure the `luz` command distinguishes by exit code:
//   UserError     (exit 1): bad input or options; the message is one line that names the file
//                 and, where there is one, the line: "scene.nff:12: sphere radius must be > 0".
//   InternalError (exit 2): something that is not the user's fault (an OpenCL failure, a bug).
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace luz {

class UserError : public std::runtime_error {
public:
    explicit UserError(const std::string& message) : std::runtime_error(message) {}
    // "FILE:LINE: message" (LINE omitted when 0)
    UserError(const std::string& file, int line, const std::string& message)
        : std::runtime_error(located(file, line, message)) {}

    static std::string located(const std::string& file, int line, const std::string& message) {
        std::string s = file;
        if (line > 0) s.append(":").append(std::to_string(line));
        s.append(": ").append(message);
        return s;
    }
};

class InternalError : public std::runtime_error {
public:
    explicit InternalError(const std::string& message) : std::runtime_error(message) {}
};

// The message of a captured exception (a failed device's or rank's, reported on), which must be
// a std::exception.
inline std::string exception_message(const std::exception_ptr& e) {
    try {
        std::rethrow_exception(e);
    } catch (const std::exception& x) {
        return x.what();
    }
}

}  // namespace luz
