// The `luz` command renders through the API, whose errors (luz::api::Error) carry the engine's
// own exception (host/api/guarded.h). The command reports that one, as it always has: a build
// failure with every device's log, a user error with exit 1, an OpenCL error with exit 2.
#pragma once

#include "luz/luz.h"

#include <exception>

namespace luz::cli {

// f(), an api::Error from it rethrown as the exception nested in it (if any).
template <class F>
auto engine_errors(F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const api::Error& e) {
        std::rethrow_if_nested(e);
        throw;
    }
}

}  // namespace luz::cli
