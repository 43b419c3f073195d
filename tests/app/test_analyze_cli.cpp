// `demcal analyze` and an optimizer `demcal run` from the command line: a small design campaign
// analysed as JSON (one surface per combination and measurement, friction the only parameter), a
// usage mistake refused with exit code 2, and an optimizer study whose second run replays
// everything and runs nothing.
#include <gtest/gtest.h>

#include "app_test_support.hpp"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::temp_directory_path() / ("demcal_analyze_cli_test_" + std::to_string(getpid()));

// Two beads bouncing on a floor for 20 ms; 3 friction levels x 2 tangential models.
nlohmann::json study() {
  return nlohmann::json::parse(R"({
  "name": "analyze_cli",
  "tests": [{"test": "custom", "duration": 0.02, "threads": 1,
    "materials": {"glass": {"density": 2500, "young": 5e7, "poisson": 0.25}},
    "interactions": [{"between": ["glass","glass"], "restitution": 0.5, "friction": 0.3}],
    "model": {"normal": "hertz", "tangential": "mindlin", "adhesion": "none", "rolling": "none"},
    "particles": [{"material": "glass", "radius": 0.005, "position": [0,0,0.005], "velocity": [0.5,0,0]},
                  {"material": "glass", "radius": 0.005, "position": [0.03,0,0.005], "velocity": [-0.5,0,0]}],
    "walls": [{"name": "floor", "type": "plane", "point": [0,0,0], "normal": [0,0,1]}]}],
  "models": {"normal": ["hertz"], "tangential": ["mindlin", "linear_spring_coulomb"]},
  "parameters": {"friction": {"path": "/interactions/0/friction", "low": 0.1, "high": 0.5}},
  "design": {"type": "full_factorial", "levels": 3},
  "targets": [{"measurement": "particles.mean_speed", "value": 0.4, "tolerance": 0.01}],
  "jobs": 2
})");
}

using demcal::app_test::Result;

// stdout only, or stdout and stderr with `both`.
Result run(const std::string& args, bool both = false) {
  return demcal::app_test::run_demcal(args, both ? demcal::app_test::Streams::both : demcal::app_test::Streams::stdout_only);
}

fs::path write_study(const std::string& name, const nlohmann::json& j) {
  fs::create_directories(kDir);
  const fs::path p = kDir / name;
  std::ofstream(p) << j.dump();
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(kDir / (p.stem().string() + ".sqlite" + suffix));
  return p;
}

TEST(AnalyzeCli, JsonHasOneSurfacePerCombinationAndMeasurement) {
  const fs::path s = write_study("analyze.json", study());
  const fs::path db = kDir / "analyze.sqlite";
  ASSERT_EQ(run("run " + s.string() + " --db " + db.string()).code, 0);
  const Result r = run("analyze " + db.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  for (const auto& c : j) {
    EXPECT_EQ(c["points"], 3);
    EXPECT_EQ(c["parameters"], nlohmann::json::array({"friction"}));
    bool speed = false;
    for (const auto& m : c["measurements"])
      if (m["measurement"] == "particles.mean_speed") {
        speed = true;
        EXPECT_EQ(m["surface"], "quadratic");  // 3 points, 3 terms in one dimension
        EXPECT_EQ(m["parameters"][0]["name"], "friction");
      }
    EXPECT_TRUE(speed) << c.dump();
  }
  const Result table = run("analyze " + db.string());
  EXPECT_EQ(table.code, 0);
  EXPECT_NE(table.out.find("particles.mean_speed: quadratic surface"), std::string::npos) << table.out;
}

TEST(AnalyzeCli, UsageMistakesExitWith2) {
  EXPECT_EQ(run("analyze").code, 2);
  EXPECT_EQ(run("analyze a.sqlite --csv").code, 2);
  const Result missing = run("analyze " + (kDir / "none.sqlite").string(), true);
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(missing.out, "demcal analyze: " + (kDir / "none.sqlite").string() +
                            ": no demcal results store here (missing or empty file)\n");
}

TEST(OptimizerCli, SecondRunReplaysAndRunsNothing) {
  auto j = study();
  j.erase("design");
  j["models"]["tangential"] = {"mindlin"};
  j["optimizer"] = {{"method", "nlopt:LN_COBYLA"}, {"max_evaluations", 6}};
  const fs::path s = write_study("optimizer.json", j);
  const fs::path db = kDir / "optimizer.sqlite";
  const Result first = run("run " + s.string() + " --db " + db.string(), true);
  ASSERT_EQ(first.code, 0) << first.out;
  EXPECT_NE(first.out.find("nlopt:LN_COBYLA on hertz mindlin none none: max_evaluations after 6 evaluation(s)"),
            std::string::npos)
      << first.out;
  const Result second = run("run " + s.string() + " --db " + db.string(), true);
  ASSERT_EQ(second.code, 0) << second.out;
  EXPECT_NE(second.out.find("6 trial(s) already stored"), std::string::npos) << second.out;
  EXPECT_NE(second.out.find(", 0 run now"), std::string::npos) << second.out;
}

}  // namespace
