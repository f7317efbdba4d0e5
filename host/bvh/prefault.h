// A vector of n elements whose pages are first touched on several threads.
//
// `resize` of a fresh std::vector writes its zeros on one thread, and each new 4 KiB page it
// meets is a page fault and the kernel's zeroing of that page: for the BVH's 53 MB node array
// (3.6 M triangles) that was most of the collapse's serial concatenation, about 7 % of the
// build's wall time on two cores. Here the storage is reserved (allocated, not touched), its
// pages are populated by the kernel (madvise MADV_POPULATE_WRITE, Linux 5.14) in one slice per
// thread at once, and only then resized: `resize` still writes its zeros, but into pages that
// are there. Where the kernel does not know the advice it fails and changes nothing: `resize`
// faults the pages in as before. The vector's type, capacity and contents are what
// `v.resize(n)` gives.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace luz::bvh {

// The whole pages inside [p, p + bytes), populated writable; a hint (nothing else depends on it).
inline void populate_pages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    static const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const std::uintptr_t lo = (reinterpret_cast<std::uintptr_t>(p) + page - 1) / page * page;
    const std::uintptr_t hi = (reinterpret_cast<std::uintptr_t>(p) + bytes) / page * page;
    if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_POPULATE_WRITE);
#else
    (void)p;
    (void)bytes;
#endif
}

// Each thread populates at least this many bytes (below it a thread's start costs more).
inline constexpr std::size_t kPopulateSlice = std::size_t{2} << 20;

// v.resize(n) for an empty v, its pages populated on up to `threads` threads first.
template <class T>
void resize_prefaulted(std::vector<T>& v, std::size_t n, int threads) {
    v.reserve(n);
    const std::size_t bytes = n * sizeof(T);
    char* const base = reinterpret_cast<char*>(v.data());
    const std::size_t parts =
        std::max<std::size_t>(1, std::min(static_cast<std::size_t>(std::max(1, threads)), bytes / kPopulateSlice));
    const auto slice = [&](std::size_t i) { return i == parts ? bytes : bytes / parts * i; };
    std::vector<std::thread> helpers;
    std::size_t started = 1;  // slices [1, started) have a thread of their own
    for (; started < parts; ++started) {
        try {
            helpers.emplace_back([&, i = started] { populate_pages(base + slice(i), slice(i + 1) - slice(i)); });
        } catch (...) {  // no thread to be had: the caller takes the rest (it is a hint all the same)
            break;
        }
    }
    populate_pages(base, slice(1));
    if (started < parts) populate_pages(base + slice(started), bytes - slice(started));
    for (std::thread& t : helpers) t.join();
    v.resize(n);
}

}  // namespace luz::bvh
