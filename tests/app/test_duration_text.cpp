// How `demcal validate --workers` writes a duration (app/plan_output.hpp): two significant digits in
// the unit that keeps the number under 100, never in exponent notation.
#include <gtest/gtest.h>

#include "app/plan_output.hpp"

namespace demcal::app {
namespace {

TEST(DurationText, KeepsTheNumberUnderAHundredInItsUnit) {
  EXPECT_EQ(duration_text(42.0), "42 s");
  EXPECT_EQ(duration_text(99.0), "99 s");
  EXPECT_EQ(duration_text(120.0), "2 min");  // read "1.2e+02 s" before
  EXPECT_EQ(duration_text(6900.0), "1.9 h");  // 115 min: read "1.2e+02 min" before
  EXPECT_EQ(duration_text(5900.0), "98 min");
  EXPECT_EQ(duration_text(3.5 * 3600.0), "3.5 h");
  EXPECT_EQ(duration_text(80.0 * 3600.0), "3.3 d");
}

}  // namespace
}  // namespace demcal::app
