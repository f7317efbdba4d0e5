// Checks of a long array of items (a mesh's positions, its triangles) on the host's threads, with
// the error a single thread gives: the first bad item in file order, whatever the thread count.
#pragma once

#include "bvh/parallel_for.h"

#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <utility>

namespace luz {

// Runs check(i) for i in [0, n), which throws for a bad item; rethrows what the least bad i
// threw. Each chunk stops at its first bad item, or as soon as an earlier one is known (the
// items after it cannot be the one reported).
template <class Check>
void check_in_order(std::size_t n, Check&& check) {
    std::atomic<std::size_t> first_bad{n};
    std::exception_ptr error;
    std::mutex error_mutex;
    parallel_for(n, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t i = lo; i < hi; ++i) {
            if ((i & 1023) == 0 && i >= first_bad.load(std::memory_order_relaxed)) return;
            try {
                check(i);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(error_mutex);
                if (i < first_bad.load()) {
                    first_bad.store(i);
                    error = std::current_exception();
                }
                return;
            }
        }
    });
    if (error) std::rethrow_exception(error);
}

// The sums over i in [0, n) of the two counts that counts(i) returns (a std::pair of integers),
// on the host's threads: integer sums, the same for any thread count.
template <class Counts>
std::pair<std::size_t, std::size_t> sum_in_parallel(std::size_t n, Counts&& counts) {
    std::atomic<std::size_t> first{0}, second{0};
    parallel_for(n, [&](std::size_t lo, std::size_t hi) {
        std::size_t a = 0, b = 0;
        for (std::size_t i = lo; i < hi; ++i) {
            const auto [da, db] = counts(i);
            a += da;
            b += db;
        }
        first.fetch_add(a);
        second.fetch_add(b);
    });
    return {first.load(), second.load()};
}

}  // namespace luz
