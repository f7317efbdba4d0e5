// An allocator for the builder's large arrays that asks Linux for transparent huge pages.
//
// Why: the PrimRefs of 3.6 M triangles are 115 MB, touched for the first time by the build
// itself; in 4 KB pages that is 28,000 page faults, each zeroing a page under the process's
// memory lock (a tenth of the build's CPU time in `perf`, and the two build threads wait on
// each other there). With THP in "madvise" mode (Debian's default) the kernel gives 2 MB pages
// only to ranges that ask. Small arrays take the ordinary allocator: a huge page would be
// zeroed whole for a few bytes.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace luz::bvh {

template <class T>
struct HugePageAllocator {
    using value_type = T;
    static constexpr std::size_t kHugePage = std::size_t{2} << 20;
    static constexpr std::size_t kThreshold = 2 * kHugePage;  // smaller arrays: plain new

    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kThreshold) return static_cast<T*>(::operator new(bytes));
        const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
        void* p = std::aligned_alloc(kHugePage, rounded);
        if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
        madvise(p, rounded, MADV_HUGEPAGE);  // advice only: without THP, ordinary pages
#endif
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t n) {
        if (n * sizeof(T) < kThreshold) ::operator delete(p);
        else std::free(p);
    }
    template <class U>
    bool operator==(const HugePageAllocator<U>&) const { return true; }
};

template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace luz::bvh
