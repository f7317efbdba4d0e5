// How far the current long step has got (reading a scene's objects, building the BVH), for the
// command line to show on a terminal while it waits (cli/leave_on_interrupt.h). The steps
// report through relaxed atomics, a few hundred times per step at most: nothing they compute
// depends on it, and it costs them nothing measurable.
#pragma once

#include <atomic>
#include <cstddef>

namespace luz {

class WorkProgress {
public:
    static WorkProgress& global() {
        static WorkProgress p;
        return p;
    }
    // `what` must outlive the step (a string literal).
    void begin(const char* what, std::size_t total) {
        done_.store(0, std::memory_order_relaxed);
        total_.store(total, std::memory_order_relaxed);
        what_.store(what, std::memory_order_release);
    }
    void advance(std::size_t n) { done_.fetch_add(n, std::memory_order_relaxed); }
    void end() { what_.store(nullptr, std::memory_order_release); }

    struct Snapshot {
        const char* what;  // null: no step is reporting
        std::size_t done, total;
    };
    Snapshot snapshot() const {
        return {what_.load(std::memory_order_acquire), done_.load(std::memory_order_relaxed),
                total_.load(std::memory_order_relaxed)};
    }

private:
    std::atomic<const char*> what_{nullptr};
    std::atomic<std::size_t> done_{0}, total_{0};
};

}  // namespace luz
