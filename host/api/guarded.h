// luz::api::guarded: the engine's exceptions as api::Error, so that a library user catches one
// type and still tells bad input (user()) from an internal failure.
#pragma once

#include "luz/luz.h"
#include "util/error.h"

namespace luz::api {

template <class F> auto guarded(F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const Error&) {
        throw;
    } catch (const luz::UserError& e) {
        throw Error(e.what(), true);
    } catch (const std::exception& e) {
        throw Error(e.what(), false);
    }
}

}  // namespace luz::api
