// What a render's caller watches it by (Settings::progress, Settings::cancel), as the engines
// take it: one cancel flag that they look at between tiles or rows, and a tile/row callback.
// The caller's callback may throw (a Python exception): the render is then cancelled and the
// exception rethrown once the engine has stopped, never thrown through the engine.
#pragma once

#include "luz/luz.h"

#include <atomic>
#include <exception>
#include <functional>

namespace luz::api {

class Watcher {
public:
    explicit Watcher(const Settings& s) : fn_(s.progress), outside_(s.cancel) {}

    // The flag the engine looks at: the caller's own when there is no callback to call (the
    // engine then sees it between tiles as it would without the API), else this watcher's,
    // which the caller's flag and callback set after each tile or row.
    const std::atomic<bool>* cancel() const { return outside_ && !fn_ ? outside_ : &cancel_; }

    void operator()(std::size_t done, std::size_t total) {
        if (outside_ && outside_->load()) cancel_ = true;
        if (!fn_ || cancel_) return;
        try {
            if (!fn_(done, total)) cancel_ = true;
        } catch (...) {
            error_ = std::current_exception();
            cancel_ = true;
        }
    }

    // Before each render (a Renderer renders again): nothing cancelled, nothing thrown yet.
    void reset() {
        cancel_ = false;
        error_ = nullptr;
    }

    // The callback's own exception (a Python one), rethrown as it was, outside guarded().
    bool failed() const { return error_ != nullptr; }
    void rethrow() const {
        if (error_) std::rethrow_exception(error_);
    }

private:
    std::function<bool(std::size_t, std::size_t)> fn_;
    const std::atomic<bool>* outside_;
    std::atomic<bool> cancel_{false};
    std::exception_ptr error_;
};

}  // namespace luz::api
