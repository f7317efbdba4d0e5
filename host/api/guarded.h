// luz::api::guarded: the engine's exceptions as api::Error, so that a library user catches one
// type and still tells bad input (user()) from an internal failure. The engine's exception is
// nested in it (std::nested_exception): the `luz` command, which renders through the API,
// rethrows it (std::rethrow_if_nested) and reports it as it always has (a build log, exit 2).
#pragma once

#include "luz/luz.h"
#include "util/error.h"

#include <exception>

namespace luz::api {

template <class F>
auto guarded(F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const Error&) {
        throw;
    } catch (const luz::UserError& e) {
        std::throw_with_nested(Error(e.what(), true));
    } catch (const std::exception& e) {
        std::throw_with_nested(Error(e.what(), false));
    }
}

}  // namespace luz::api
