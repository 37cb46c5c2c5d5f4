// Natural order: numbers inside labels compare by value, the rest as text.

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "util/natural_order.h"

namespace shaker {
namespace {

TEST(NaturalOrder, FrequenciesSortByValue) {
  std::vector<std::string> v = {"f=30 Hz", "f=5 Hz", "f=20 Hz", "f=10 Hz", "f=2.5 Hz"};
  std::sort(v.begin(), v.end(), natural_less);
  EXPECT_EQ(v, (std::vector<std::string>{"f=2.5 Hz", "f=5 Hz", "f=10 Hz", "f=20 Hz", "f=30 Hz"}));
}

TEST(NaturalOrder, TextDecidesWhereTheNumbersAgree) {
  EXPECT_TRUE(natural_less("a10b", "a10c"));
  EXPECT_FALSE(natural_less("a10c", "a10b"));
  EXPECT_TRUE(natural_less("a", "a1"));
  EXPECT_FALSE(natural_less("x", "x"));
}

}  // namespace
}  // namespace shaker
