// util/large_memory.h: the image's and the film's memory. A large block is whole huge pages,
// 2 MiB-aligned (what transparent huge pages need to back it), a small one is ordinary, and an
// image made of it reads back what was written.
#include "image/image.h"
#include "util/large_memory.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

namespace luz {
namespace {

TEST(LargeMemory, LargeBlocksStartOnAHugePage) {
    for (std::size_t bytes : {kHugePage, kHugePage + 1, 3 * kHugePage + 17}) {
        void* p = allocate_large(bytes);
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % kHugePage, 0u) << bytes << " bytes";
        std::memset(p, 0x5a, bytes);  // every byte asked for is there
        free_large(p, bytes);
    }
}

TEST(LargeMemory, SmallBlocksAreOrdinaryAllocations) {
    EXPECT_FALSE(is_large_allocation(kHugePage - 1));
    EXPECT_TRUE(is_large_allocation(kHugePage));
    void* p = allocate_large(64);
    ASSERT_NE(p, nullptr);
    std::memset(p, 1, 64);
    free_large(p, 64);
}

TEST(LargeMemory, AnImageOfItHoldsItsPixels) {
    Image image(1024, 1024);  // 12 MiB of RGB: large
    image.add_alpha();        // 4 MiB: large
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(image.rgb.data()) % kHugePage, 0u);
    for (float v : image.rgb) ASSERT_EQ(v, 0.0f);
    image.pixel(1023, 1023)[2] = 0.25f;
    image.alpha.back() = 0.5f;
    Image copy = image;
    EXPECT_EQ(copy.pixel(1023, 1023)[2], 0.25f);
    EXPECT_EQ(copy.alpha.back(), 0.5f);
    EXPECT_EQ(copy.rgb, image.rgb);
}

// UninitLargeVector leaves only the elements made without a value unwritten: those given one
// (push_back, resize with a value, a copy) hold it, and a large one is still huge pages.
TEST(LargeMemory, AnUninitVectorHoldsEveryValueItIsGiven) {
    UninitLargeVector<int> v;
    v.push_back(7);
    v.resize(1 << 20, 3);  // 4 MiB: large
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % kHugePage, 0u);
    EXPECT_EQ(v[0], 7);
    for (std::size_t i = 1; i < v.size(); ++i) ASSERT_EQ(v[i], 3) << i;
    UninitLargeVector<int> w(1 << 20);  // unwritten: written in full before it is read
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = static_cast<int>(i);
    const UninitLargeVector<int> copy = w;
    for (std::size_t i = 0; i < copy.size(); ++i) ASSERT_EQ(copy[i], static_cast<int>(i)) << i;
}

}  // namespace
}  // namespace luz
