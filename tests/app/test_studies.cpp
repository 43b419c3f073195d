// Every file under studies/ is loaded and checked, without running anything: each study with
// `demcal validate` (as a user checks one), each scene file under studies/scenes/ with the scene check
// a campaign runs before its first trial (calibration::check_scene). The files are listed when the test
// runs, so a file added to studies/ is checked with no edit here. A JSON file there with a top-level
// "$schema" key is a JSON Schema (studies/schema.json), not a study, and is only parsed.
#include <gtest/gtest.h>

#include "app_test_support.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibration/study/scene_runner.hpp"
#include "kernel/scenes/scene_table.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kStudies = fs::path(DEMCAL_SOURCE_DIR) / "studies";

// The *.json files directly in `dir`, sorted.
std::vector<fs::path> json_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

TEST(Studies, EveryStudyFilePassesValidate) {
  int studies = 0;
  for (const fs::path& file : json_files(kStudies)) {
    SCOPED_TRACE(file.string());
    nlohmann::json j;
    ASSERT_NO_THROW(j = read_json(file));
    if (j.is_object() && j.contains("$schema")) continue;  // a JSON Schema, not a study
    const demcal::app_test::Result r = demcal::app_test::run_demcal("validate " + file.string());
    EXPECT_EQ(r.code, 0) << r.out;
    // The summary's first line names the study (its "name", by default the file's stem).
    EXPECT_EQ(r.out.rfind(j.value("name", file.stem().string()) + ": ", 0), 0u) << r.out;
    ++studies;
  }
  EXPECT_GT(studies, 0);
}

TEST(Studies, EverySceneFilePassesTheSceneCheck) {
  const std::vector<fs::path> files = json_files(kStudies / "scenes");
  EXPECT_FALSE(files.empty());
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    try {
      demcal::calibration::check_scene(read_json(file), file.string());
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

}  // namespace

// The study schema's list of scene tests is the scene table's: a scene added to the table and not to
// the schema (or the other way round) fails here.
TEST(Studies, TheSchemaListsEveryKnownSceneTest) {
  std::ifstream in(kStudies / "schema.json");
  const nlohmann::json schema = nlohmann::json::parse(in);
  std::vector<std::string> listed = schema["$defs"]["scene"]["properties"]["test"]["enum"];
  std::vector<std::string> known;
  for (const demcal::SceneEntry& e : demcal::scene_table()) known.push_back(e.name);
  std::sort(listed.begin(), listed.end());
  std::sort(known.begin(), known.end());
  EXPECT_EQ(listed, known);
}
