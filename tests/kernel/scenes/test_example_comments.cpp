// Example scene files state measured numbers in their comment; those marked "ci" in their _measured
// block are run here and must still give them (the long ones: bench/example_comments.py). The record's
// rules themselves: a changed number and a hand-edited sentence are both reported, and regeneration
// clears both.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "kernel/scenes/example_record.hpp"
#include "kernel/scenes/scene_table.hpp"

namespace demcal {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json record_scene() {
  json scene = {{"comment", "A scene."},
                {"_measured",
                 {{"run", "ci"},
                  {"values", {{{"label", "angle"}, {"path", "/measurements/angle"}, {"value", 33.9}, {"unit", "deg"}},
                              {{"label", "steps"}, {"path", "/cost/steps"}, {"value", 32238}}}}}}};
  scene["comment"] = "A scene. " + example_sentence(scene["_measured"]);
  return scene;
}

TEST(ExampleComments, SentenceIsReadableAndRoundsToThreeDigits) {
  EXPECT_EQ(example_sentence(record_scene()["_measured"]),
            "Measured by `demcal simulate` (1 thread, no cache): angle 33.9 deg, steps 32238.");
  EXPECT_EQ(example_rounded(json(33.8712)), json(33.9));
  EXPECT_EQ(example_rounded(json(0.0501234)), json(0.0501));
  EXPECT_EQ(example_rounded(json(32238)), json(32238));
}

TEST(ExampleComments, StaleNumbersAndEditedSentencesAreReported) {
  const json scene = record_scene();
  const json same = {{"measurements", {{"angle", 33.94}}}, {"cost", {{"steps", 32238}}}};
  EXPECT_TRUE(example_stale(scene, same).empty());
  const json moved = {{"measurements", {{"angle", 27.2}}}, {"cost", {{"steps", 33210}}}};
  const std::vector<std::string> stale = example_stale(scene, moved);
  ASSERT_EQ(stale.size(), 2u);
  EXPECT_EQ(stale[0], "angle (/measurements/angle): the comment says 33.9, a run gives 27.2");
  json edited = scene;
  edited["comment"] = "A scene. Measured: angle 30 deg.";
  EXPECT_EQ(example_stale(edited, same).size(), 1u);
  // Regenerating from the run makes the file agree with it again, prose before the sentence kept.
  const json fixed = example_regenerated(edited, moved);
  EXPECT_TRUE(example_stale(fixed, moved).empty());
  EXPECT_EQ(fixed["comment"], "A scene. Measured: angle 30 deg. Measured by `demcal simulate` (1 thread, no cache): "
                              "angle 27.2 deg, steps 33210.");
  EXPECT_EQ(example_regenerated(fixed, moved)["comment"], fixed["comment"]);
}

// Every example file with a record names values its result has; the "ci" ones are run.
TEST(ExampleComments, CheapExamplesStateWhatTheyProduce) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(DEMCAL_SOURCE_DIR) / "studies" / "scenes")) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    const json scene = json::parse(in);
    if (!scene.contains("_measured")) continue;
    const json& record = scene["_measured"];
    ASSERT_TRUE(record.value("run", "") == "ci" || record.value("run", "") == "long") << entry.path();
    ASSERT_FALSE(record.value("values", json::array()).empty()) << entry.path();
    if (record["run"] != "ci") continue;
    const json result = run_scene_file(example_run_input(scene), entry.path().string());
    for (const std::string& line : example_stale(scene, result))
      ADD_FAILURE() << entry.path().filename().string() << ": " << line
                    << "\n  regenerate: bench/example_comments.py --write " << entry.path().filename().string();
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

}  // namespace
}  // namespace demcal
