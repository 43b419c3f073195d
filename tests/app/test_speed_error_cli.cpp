// `demcal run` of a small fidelity ladder, then `demcal analyze DB --speed-error` as a person and
// as a program reads it, and the flag mistakes refused with exit code 2.
#include <gtest/gtest.h>

#include "app_test_support.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using demcal::app_test::run_demcal;

const fs::path kDir = fs::temp_directory_path() / ("demcal_speed_error_cli_test_" + std::to_string(getpid()));

// Two beads meeting on a floor; the ladder softens the glass to E/10 and E/100.
const char* kStudy = R"({
  "name": "speed_error_cli",
  "tests": [{"test": "custom", "duration": 0.01, "threads": 1,
    "materials": {"glass": {"density": 2500, "young": 5e7, "poisson": 0.25}},
    "interactions": [{"between": ["glass","glass"], "restitution": 0.5, "friction": 0.3}],
    "model": {"normal": "hertz", "tangential": "mindlin", "adhesion": "none", "rolling": "none"},
    "particles": [{"material": "glass", "radius": 0.005, "position": [0,0,0.005], "velocity": [0.5,0,0]},
                  {"material": "glass", "radius": 0.005, "position": [0.03,0,0.005], "velocity": [-0.5,0,0]}],
    "walls": [{"name": "floor", "type": "plane", "point": [0,0,0], "normal": [0,0,1]}]}],
  "models": [{"normal": "hertz", "tangential": "mindlin"}],
  "parameters": {"friction": {"path": "/interactions/0/friction", "value": 0.3}},
  "fidelity": {"levels": [{"name": "reference"},
    {"name": "soft10", "patches": [{"path": "/materials/glass/young", "multiply": 0.1}]},
    {"name": "soft100", "patches": [{"path": "/materials/glass/young", "multiply": 0.01}]}]},
  "jobs": 1
})";

class SpeedErrorCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::create_directories(kDir);
    std::ofstream(kDir / "study.json") << kStudy;
    fs::remove(kDir / "ladder.sqlite");
    const auto r = run_demcal("run " + (kDir / "study.json").string() + " --db " + (kDir / "ladder.sqlite").string());
    ASSERT_EQ(r.code, 0) << r.out;
  }
  static std::string db() { return (kDir / "ladder.sqlite").string(); }
};

TEST_F(SpeedErrorCli, PrintsATablePerMeasurementAndTheCheapestLevel) {
  const auto r = run_demcal("analyze " + db() + " --speed-error --max-error 0.05", demcal::app_test::Streams::stdout_only);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("contacts.max_overlap\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("soft100"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cheapest within 5.0 %: level "), std::string::npos) << r.out;
}

TEST_F(SpeedErrorCli, JsonNamesTheCheapestLevelWithinTheGivenError) {
  const auto r = run_demcal("analyze " + db() + " --speed-error --json --max-error 1e9", demcal::app_test::Streams::stdout_only);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["levels"], nlohmann::json({"reference", "soft10", "soft100"}));
  bool seen = false;
  for (const auto& m : j["measurements"]) {
    if (m["measurement"] != "contacts.max_overlap") continue;
    seen = true;
    ASSERT_EQ(m["levels"].size(), 3u);
    // Softer glass overlaps deeper: the error grows down the ladder.
    EXPECT_LT(m["levels"][1]["error"].get<double>(), m["levels"][2]["error"].get<double>());
    EXPECT_GT(m["levels"][2]["error"].get<double>(), 1.0);
    EXPECT_FALSE(m["cheapest_within"].is_null());
  }
  EXPECT_TRUE(seen) << r.out;
}

TEST_F(SpeedErrorCli, RefusesABadMaxError) {
  auto r = run_demcal("analyze " + db() + " --speed-error --max-error five");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "demcal analyze: --max-error: expected a fraction >= 0 (0.05 is 5 %), got 'five'\n");
  r = run_demcal("analyze " + db() + " --max-error 0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out,
            "demcal analyze: --max-error goes with --speed-error; usage: demcal analyze DB [--json] [--speed-error "
            "[--max-error FRACTION] | --conditions]\n");
}

}  // namespace
