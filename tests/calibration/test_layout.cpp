// calibration/ is laid out in rooms (calibration/CMakeLists.txt) whose includes go one way: a room may
// include the rooms before it in kRooms and never one after it. Read from the sources themselves, so
// an include that points up fails here, naming the file, the line and the include.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace demcal::calibration {
namespace {

namespace fs = std::filesystem;

// Lowest first: each room builds only on those before it.
constexpr std::array<std::string_view, 6> kRooms{"study", "scoring", "optimizers", "campaign", "analysis", "report"};

std::string room_list() {
  std::string s;
  for (std::string_view r : kRooms) s += (s.empty() ? "" : ", ") + std::string(r);
  return s;
}

// The rank of the room `path` ("calibration/<room>/...") sits in; -1 for none.
int room_rank(std::string_view path) {
  constexpr std::string_view prefix = "calibration/";
  if (path.substr(0, prefix.size()) != prefix) return -1;
  path.remove_prefix(prefix.size());
  const auto slash = path.find('/');
  if (slash == std::string_view::npos) return -1;
  const auto it = std::find(kRooms.begin(), kRooms.end(), path.substr(0, slash));
  return it == kRooms.end() ? -1 : static_cast<int>(it - kRooms.begin());
}

// The quoted path of an `#include "..."` line; empty for any other line.
std::string included_path(const std::string& line) {
  std::size_t k = line.find_first_not_of(" \t");
  if (k == std::string::npos || line[k] != '#') return {};
  k = line.find_first_not_of(" \t", k + 1);
  if (k == std::string::npos || line.compare(k, 7, "include") != 0) return {};
  const std::size_t open = line.find('"', k + 7);
  if (open == std::string::npos) return {};
  const std::size_t close = line.find('"', open + 1);
  if (close == std::string::npos) return {};
  return line.substr(open + 1, close - open - 1);
}

// What is wrong with the includes of `file` (a path relative to the source root) holding `text`, one
// message per bad include.
std::vector<std::string> layout_violations(const std::string& file, const std::string& text) {
  std::vector<std::string> out;
  const int own = room_rank(file);
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string inc = included_path(line);
    if (inc.rfind("calibration/", 0) != 0) continue;
    const std::string where = file + ":" + std::to_string(number) + ": includes \"" + inc + "\"";
    const int theirs = room_rank(inc);
    if (theirs < 0)
      out.push_back(where + ", which is in no room (rooms: " + room_list() + ")");
    else if (own >= 0 && theirs > own)
      out.push_back(where + ": room " + std::string(kRooms[own]) + " may not include room " +
                    std::string(kRooms[theirs]) + ", which comes after it (rooms in order: " + room_list() + ")");
  }
  return out;
}

// Every C++ source under calibration/, relative to the source root, sorted.
std::vector<std::string> calibration_sources() {
  const fs::path root = DEMCAL_SOURCE_DIR;
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root / "calibration")) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".hpp" || ext == ".cpp" || ext == ".h"))
      files.push_back(fs::relative(e.path(), root).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string read_text(const std::string& relative) {
  std::ifstream in(fs::path(DEMCAL_SOURCE_DIR) / relative, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

TEST(CalibrationLayout, EverySourceSitsInARoomAndEveryRoomHoldsSources) {
  const std::vector<std::string> files = calibration_sources();
  std::array<int, kRooms.size()> per_room{};
  std::vector<std::string> homeless;
  for (const std::string& f : files) {
    const int r = room_rank(f);
    if (r < 0)
      homeless.push_back(f + ": in no room (rooms: " + room_list() + ")");
    else
      ++per_room[r];
  }
  EXPECT_TRUE(homeless.empty()) << joined(homeless);
  for (std::size_t r = 0; r < kRooms.size(); ++r)
    EXPECT_GT(per_room[r], 0) << "calibration/" << kRooms[r] << "/ holds no sources";
}

TEST(CalibrationLayout, RoomsIncludeOnlyRoomsBeforeThem) {
  const std::vector<std::string> files = calibration_sources();
  ASSERT_FALSE(files.empty()) << "no sources under " << DEMCAL_SOURCE_DIR << "/calibration";
  std::vector<std::string> bad;
  int includes = 0;
  for (const std::string& f : files) {
    const std::string text = read_text(f);
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) includes += included_path(line).rfind("calibration/", 0) == 0;
    const std::vector<std::string> v = layout_violations(f, text);
    bad.insert(bad.end(), v.begin(), v.end());
  }
  EXPECT_GT(includes, 0) << "read no calibration includes: is the scan reading the sources?";
  EXPECT_TRUE(bad.empty()) << joined(bad);
}

// The check itself, on made-up sources, so that it cannot quietly stop finding anything.
TEST(CalibrationLayout, AnUpwardIncludeIsNamedWithItsFileAndLine) {
  const std::string text =
      "#include \"calibration/study/study.hpp\"\n"
      "\n"
      "#include <string>\n"
      "#include \"calibration/study/plan.hpp\"\n"
      "  #  include \"calibration/campaign/trial_runner.hpp\"  // why not\n";
  EXPECT_EQ(joined(layout_violations("calibration/scoring/scoring.cpp", text)),
            "calibration/scoring/scoring.cpp:5: includes \"calibration/campaign/trial_runner.hpp\": room scoring "
            "may not include room campaign, which comes after it (rooms in order: study, scoring, optimizers, "
            "campaign, analysis, report)\n");
}

TEST(CalibrationLayout, AnIncludeOutsideTheRoomsIsNamed) {
  EXPECT_EQ(joined(layout_violations("calibration/report/svg_plot.cpp", "#include \"calibration/svg_plot.hpp\"\n")),
            "calibration/report/svg_plot.cpp:1: includes \"calibration/svg_plot.hpp\", which is in no room (rooms: "
            "study, scoring, optimizers, campaign, analysis, report)\n");
}

TEST(CalibrationLayout, SameRoomAndLowerRoomsAreAllowed) {
  const std::string text =
      "#include \"calibration/report/svg_plot.hpp\"\n"
      "#include \"calibration/analysis/speed_error.hpp\"\n"
      "#include \"calibration/study/study.hpp\"\n"
      "#include \"db/store.hpp\"\n"
      "// #include \"calibration/nowhere.hpp\" is a comment, not an include\n";
  EXPECT_TRUE(layout_violations("calibration/report/report_html.cpp", text).empty());
}

}  // namespace
}  // namespace demcal::calibration
