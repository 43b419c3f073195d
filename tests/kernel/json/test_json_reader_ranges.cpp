// Range messages say the range a user may give, never the sentinel behind an open end
// ("must be >= 0", not "must be in [0, 1e+300)"), and numbers must be finite.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "kernel/common/input_error.hpp"
#include "kernel/json/json_reader.hpp"

namespace demcal {
namespace {

using nlohmann::json;

std::string message_of(const JsonReader& r) {
  try {
    r.throw_if_errors();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonReaderRanges, OpenEndedRangeNamesOnlyItsBound) {
  JsonReader r("scene.json");
  const json obj = {{"force", -2.0}, {"gap", 0.0}};
  r.in_range(obj, "/load", "force", 0.0, kUnbounded, false, true, 1.0);
  r.in_range(obj, "/load", "gap", 0.0, 1e300, true, false, 1.0);
  EXPECT_EQ(message_of(r), "scene.json: /load/force: must be >= 0, got -2\nscene.json: /load/gap: must be > 0, got 0");
}

TEST(JsonReaderRanges, OpenEndedRangeTakesAnyLargeFiniteNumber) {
  JsonReader r("scene.json");
  EXPECT_EQ(r.in_range(json{{"force", 1e305}}, "", "force", 0.0, 1e300, false, true, 1.0), 1e305);
  EXPECT_TRUE(r.ok());
}

TEST(JsonReaderRanges, ClosedRangeKeepsBothEnds) {
  JsonReader r("scene.json");
  r.in_range(json{{"e", 1.5}}, "/interactions/0", "e", 0.0, 1.0, true, false, 0.5);
  EXPECT_EQ(message_of(r), "scene.json: /interactions/0/e: must be in (0, 1], got 1.5");
}

TEST(JsonReaderRanges, NonFiniteNumbersAreRefused) {
  JsonReader r("scene.json");
  r.number(json{{"v", std::numeric_limits<double>::infinity()}}, "/p", "v");
  EXPECT_EQ(message_of(r), "scene.json: /p/v: expected a finite number, got inf");
}

TEST(JsonReaderRanges, NumberBeyondADoubleIsMalformedJson) {
  const std::string path = (std::filesystem::temp_directory_path() / "demcal_overflow.json").string();
  std::ofstream(path) << R"({"position": [0, 0, 1e400]})";
  try {
    JsonReader::parse_file(path);
    FAIL() << "parsed 1e400";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": malformed JSON: ", 0), 0u) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace demcal
