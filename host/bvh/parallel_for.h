// A loop over [0, n) cut into one contiguous chunk per hardware thread, for the per-primitive
// passes around the BVH build (the device layout's bounds and packing): each index's work must
// be independent of the others', so the result is the same for any number of threads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace luz {

// body(lo, hi) over chunks whose starts are multiples of `align` (a block of four slots stays
// in one chunk); loops under `serial_below` indices run on the calling thread alone.
template <class Body>
void parallel_for(std::size_t n, Body&& body, std::size_t align = 1, std::size_t serial_below = 1 << 16) {
    const std::size_t threads = n < serial_below ? 1 : std::max(1u, std::thread::hardware_concurrency());
    if (threads == 1) {
        if (n > 0) body(std::size_t(0), n);
        return;
    }
    const std::size_t chunk = (n / threads + align) / align * align;
    std::exception_ptr error;
    std::mutex error_mutex;
    const auto run = [&](std::size_t lo) {
        try {
            body(lo, std::min(n, lo + chunk));
        } catch (...) {
            const std::lock_guard<std::mutex> lock(error_mutex);
            error = std::current_exception();
        }
    };
    std::vector<std::thread> helpers;
    for (std::size_t lo = chunk; lo < n; lo += chunk) helpers.emplace_back(run, lo);
    run(0);
    for (std::thread& t : helpers) t.join();
    if (error) std::rethrow_exception(error);
}

}  // namespace luz
