// The report draws a stored series against its abscissa, found by name: the store hands a series'
// arrays back in sorted key order, not in the order the scene wrote them.
#include <gtest/gtest.h>

#include "calibration/report/trace_abscissa.hpp"

namespace demcal::calibration {
namespace {

TEST(TraceAbscissa, EachScenesSeriesIsDrawnAgainstWhatItWasRecordedOver) {
  // Keys as they come back from the store (sorted), per scene.
  EXPECT_EQ(trace_abscissa({"Rx", "Ry", "Rz", "travel"}), 3);                    // draft: travel, not Rx
  EXPECT_EQ(trace_abscissa({"displacement", "lid_height", "sigma", "tau"}), 0);  // shear box
  EXPECT_EQ(trace_abscissa({"base_depth", "force_z"}), 0);                      // cone
  EXPECT_EQ(trace_abscissa({"bulk_density", "stress"}), 1);                     // confined compression
  EXPECT_EQ(trace_abscissa({"ovalisation", "surcharge_per_metre"}), 1);         // lining load curve
  EXPECT_EQ(trace_abscissa({"load_fraction", "ovalisation"}), 0);               // lining load stages
}

TEST(TraceAbscissa, ASeriesOfUnknownNamesKeepsItsFirstArray) {
  EXPECT_EQ(trace_abscissa({"a", "b"}), 0);
  EXPECT_EQ(trace_abscissa({}), 0);
}

}  // namespace
}  // namespace demcal::calibration
