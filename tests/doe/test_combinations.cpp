#include "doe/combinations.hpp"

#include <gtest/gtest.h>

namespace demcal::doe {
namespace {

using Combos = std::vector<std::vector<std::string>>;

TEST(CrossProduct, LexicographicInInputOrder) {
  const Combos result = cross_product({{"hertz", "hooke"}, {"mindlin", "coulomb"}, {"jkr"}});
  const Combos expected = {{"hertz", "mindlin", "jkr"},
                           {"hertz", "coulomb", "jkr"},
                           {"hooke", "mindlin", "jkr"},
                           {"hooke", "coulomb", "jkr"}};
  EXPECT_EQ(result, expected);
}

TEST(CrossProduct, SizeIsProductOfSlotSizes) {
  const Combos result = cross_product(
      {{"a", "b", "c"}, {"x", "y"}, {"none", "jkr", "dmt", "sjkr"}, {"none", "epsd"}});
  EXPECT_EQ(result.size(), 3U * 2U * 4U * 2U);
  EXPECT_EQ(result.front(), (std::vector<std::string>{"a", "x", "none", "none"}));
  EXPECT_EQ(result[1], (std::vector<std::string>{"a", "x", "none", "epsd"}));
  EXPECT_EQ(result.back(), (std::vector<std::string>{"c", "y", "sjkr", "epsd"}));
}

TEST(CrossProduct, EmptyCases) {
  EXPECT_EQ(cross_product({}), (Combos{{}}));
  EXPECT_TRUE(cross_product({{"a", "b"}, {}}).empty());
}

}  // namespace
}  // namespace demcal::doe
