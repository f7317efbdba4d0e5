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

}  // namespace
}  // namespace luz
