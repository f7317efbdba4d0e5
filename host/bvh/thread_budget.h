// How many more threads the BVH build may start, and a task that runs on one of them.
//
// The build forks where a fork pays (a large subtree, a long binning pass) and only when a
// thread is spare, so a build never runs more threads than it was given; a task gives its
// thread back as soon as its work is done, so the next fork can use it.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <utility>

namespace luz::bvh {

class ThreadBudget {
public:
    // threads <= 0: one per hardware thread.
    explicit ThreadBudget(int threads) {
        if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        spare_.store(threads - 1);
    }
    // Takes up to n spare threads; returns how many it took (0 when none is spare).
    int acquire(int n) {
        if (n <= 0) return 0;
        int have = spare_.load();
        while (have > 0) {
            const int take = std::min(have, n);
            if (spare_.compare_exchange_weak(have, have - take)) return take;
        }
        return 0;
    }
    void release(int n) { spare_.fetch_add(n); }

private:
    std::atomic<int> spare_{0};
};

// Runs `work` on a new thread that one acquire() paid for; join() waits and rethrows what the
// work threw.
class ParallelTask {
public:
    template <class Work>
    ParallelTask(Work&& work, ThreadBudget& budget)
        : thread_([this, w = std::forward<Work>(work), &budget]() mutable {
              try {
                  w();
              } catch (...) {
                  error_ = std::current_exception();
              }
              budget.release(1);
          }) {}
    ParallelTask(ParallelTask&& o) noexcept = delete;
    ParallelTask(const ParallelTask&) = delete;
    ~ParallelTask() {
        if (thread_.joinable()) thread_.join();
    }
    void join() {
        thread_.join();
        if (error_) std::rethrow_exception(error_);
    }

private:
    std::exception_ptr error_;
    std::thread thread_;
};

}  // namespace luz::bvh
