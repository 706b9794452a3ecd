// huge_pages_test.cpp — reserve_huge keeps a vector's elements and gives it
// the room asked for in one allocation; the advice never changes contents.
#include <gtest/gtest.h>

#include "core/huge_pages.h"

using namespace vkray;

TEST(HugePages, ReserveKeepsTheElementsAndTheRoom) {
  std::vector<uint32_t> v = {7, 8, 9};
  reserve_huge(v, size_t(3) << 20); // 12 MiB: advised
  EXPECT_EQ(v, (std::vector<uint32_t>{7, 8, 9}));
  ASSERT_GE(v.capacity(), size_t(3) << 20);
  const uint32_t* data = v.data();
  v.resize(size_t(3) << 20, 5);
  EXPECT_EQ(v.data(), data) << "resizing within the reserved room reallocates nothing";
  EXPECT_EQ(v[2], 9u);
  EXPECT_EQ(v[3], 5u);
  EXPECT_EQ(v.back(), 5u);
  reserve_huge(v, 10); // already has room: unchanged
  EXPECT_EQ(v.data(), data);
}

TEST(HugePages, AdviceOnSmallOrNoMemoryIsHarmless) {
  advise_huge_pages(nullptr, size_t(1) << 30);
  std::vector<char> small(100, 'x');
  advise_huge_pages(small.data(), small.size());
  EXPECT_EQ(small[99], 'x');
}
