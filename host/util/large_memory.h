// Memory for large arrays written from end to end soon after they are made (the film the kernels
// write, the image it is read back into, the BVH builder's primitive references and nodes):
// 2 MiB-aligned and, on Linux, advised for transparent huge pages, so that touching it the first
// time costs one page fault per 2 MiB instead of one per 4 KiB (Debian's THP default, "madvise",
// gives huge pages only to ranges that ask). Measured in the build machine's VM (Linux 6.18): the
// 33 MB film of a 1920×1080 render took 45 ms of page faults in 4 KiB pages and 3–7 ms in huge
// pages, about a fifth of that render's CPU time; the 115 MB of PrimRefs for 3.6 M triangles
// were 28,000 faults, a tenth of the build's CPU. Where the kernel gives no huge pages the
// advice does nothing.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace luz {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

// Below one huge page the allocation is an ordinary one (an aligned one would waste most of it).
inline bool is_large_allocation(std::size_t bytes) { return bytes >= kHugePage; }

// bytes rounded up to whole huge pages, 2 MiB-aligned; std::bad_alloc when there is none.
inline void* allocate_large(std::size_t bytes) {
    if (!is_large_allocation(bytes)) return ::operator new(bytes);
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE);  // advice: its failure (no THP) changes nothing else
#endif
    return p;
}

// `bytes` as given to allocate_large.
inline void free_large(void* p, std::size_t bytes) noexcept {
    if (!p) return;
    if (is_large_allocation(bytes))
        std::free(p);
    else
        ::operator delete(p);
}

// std::allocator's interface over allocate_large, for the vectors of the image.
template <class T>
struct LargeAllocator {
    static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__, "small blocks come from operator new");
    using value_type = T;
    LargeAllocator() = default;
    template <class U>
    LargeAllocator(const LargeAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
        return static_cast<T*>(allocate_large(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) noexcept { free_large(p, n * sizeof(T)); }
    template <class U>
    bool operator==(const LargeAllocator<U>&) const noexcept {
        return true;
    }
};

template <class T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

// LargeAllocator whose elements made without a value (`resize(n)`, `vector(n)`) are left
// unwritten (default-initialised, as `new T[n]` of a trivial type): for arrays whose owner
// writes every element before it reads it (the BVH builder's primitive references), where
// writing each one twice, the value-initialisation and then the real value, was a pass over
// 115 MB for 3.6 M triangles. Elements given a value are constructed as usual.
template <class T>
struct UninitLargeAllocator : LargeAllocator<T> {
    template <class U>
    struct rebind {
        using other = UninitLargeAllocator<U>;
    };
    UninitLargeAllocator() = default;
    template <class U>
    UninitLargeAllocator(const UninitLargeAllocator<U>&) noexcept {}
    template <class U>
    void construct(U*) noexcept {
        static_assert(std::is_trivially_copyable_v<U> && std::is_trivially_destructible_v<U>,
                      "only elements that need no construction may be left unwritten");
    }
    template <class U, class A0, class... A>
    void construct(U* p, A0&& a0, A&&... a) {
        ::new (static_cast<void*>(p)) U(std::forward<A0>(a0), std::forward<A>(a)...);
    }
};

// Written in full by its owner before it is read (see UninitLargeAllocator).
template <class T>
using UninitLargeVector = std::vector<T, UninitLargeAllocator<T>>;

}  // namespace luz
