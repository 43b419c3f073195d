// The demcal program as a user meets it: bad input gives a message with the file and JSON path and a
// non-zero exit; the example custom scene runs.
#include <gtest/gtest.h>

#include "app_test_support.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sched.h>

#include <nlohmann/json.hpp>

#include "kernel/contact/registry.hpp"

namespace {

namespace fs = std::filesystem;

using demcal::app_test::Result;

Result run(const std::string& args) { return demcal::app_test::run_demcal(args); }

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "demcal_cli_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

const char* kScene = R"({"test": "custom", "duration": 0.0005,
  "materials": {"glass": {"density": 2500, "young": 4.8e10, "poisson": 0.2}},
  "interactions": [{"between": ["glass","glass"], "restitution": 0.5, "friction": 0.3}],
  "model": {"normal": "NORMAL", "tangential": "mindlin", "adhesion": "none", "rolling": "none"},
  "particles": [{"material": "glass", "radius": RADIUS, "position": [0,0,0.0051], "velocity": [0,0,-1]}],
  "walls": [{"name": "floor", "type": "plane", "point": [0,0,0], "normal": [0,0,1], "material": "glass"}WALLS]})";

std::string scene(const std::string& normal, const std::string& radius, const std::string& walls = "") {
  std::string s = kScene;
  s.replace(s.find("NORMAL"), 6, normal);
  s.replace(s.find("RADIUS"), 6, radius);
  s.replace(s.find("WALLS"), 5, walls);
  return s;
}

TEST(Cli, SimulateRunsAndPrintsJson) {
  const Result r = run("simulate " + write("ok.json", scene("hertz", "0.005")).string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("\"status\": \"complete\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"particle_steps_per_second\""), std::string::npos);
}

TEST(Cli, UnknownModelName) {
  const fs::path p = write("bad_model.json", scene("herz", "0.005"));
  const Result r = run("simulate " + p.string());
  EXPECT_NE(r.code, 0);
  // The whole message is the contract: program, file, JSON path, the bad value and what is known.
  EXPECT_EQ(r.out, "demcal simulate: " + p.string() + ": /model/normal: unknown normal model 'herz'; known: " +
                       demcal::contact::known_models(demcal::contact::Slot::Normal) + "\n");
}

TEST(Cli, NegativeRadius) {
  const fs::path p = write("bad_radius.json", scene("hertz", "-0.005"));
  const Result r = run("simulate " + p.string());
  EXPECT_NE(r.code, 0);
  EXPECT_EQ(r.out, "demcal simulate: " + p.string() + ": /particles/0/radius: must be > 0, got -0.005\n");
}

TEST(Cli, MissingStl) {
  const fs::path p = write("bad_stl.json", scene("hertz", "0.005", R"(, {"name": "tool", "type": "mesh", "stl": "missing.stl"})"));
  const Result r = run("simulate " + p.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find(p.string() + ": /walls/1/stl: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("missing.stl: cannot open"), std::string::npos) << r.out;
}

TEST(Cli, MalformedJson) {
  const fs::path p = write("malformed.json", "{\"test\": \"custom\", \"duration\": }");
  const Result r = run("simulate " + p.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find(p.string() + ": malformed JSON"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("line 1"), std::string::npos) << r.out;
}

TEST(Cli, ModelsListsEveryRegisteredModel) {
  const Result r = run("models --json");
  EXPECT_EQ(r.code, 0);
  for (const char* name : {"hertz", "linear_spring_dashpot", "mindlin", "linear_spring_coulomb", "constant_torque"})
    EXPECT_NE(r.out.find(std::string("\"") + name + "\""), std::string::npos) << name;
}

TEST(Cli, ValidateAndRunRefuseAMeasurementTheSceneDoesNotReport) {
  // The scene is a built-in one, whose measurement names are known before any run.
  const fs::path study = write("misspelt_target.json", R"({"name": "cone",
    "tests": [{"scene": ")" DEMCAL_SOURCE_DIR R"(/studies/scenes/penetration_cone.json"}],
    "models": {"normal": ["hertz"], "tangential": ["mindlin"]},
    "targets": [{"measurement": "max_force", "range": [0, 100]},
                {"measurement": "cone_index", "value": 900, "tolerance": 90}]})");
  const std::string message = study.string() +
                              ": /targets/1/measurement: unknown measurement 'cone_index'; known: base_area, "
                              "bulk_density, cone_index_kPa, cone_length, max_force, porosity, surface_height, "
                              "window_points\n";
  const Result validate = run("validate " + study.string());
  EXPECT_EQ(validate.code, 2);
  EXPECT_EQ(validate.out, "demcal validate: " + message);
  const fs::path db = study.parent_path() / "misspelt_target.sqlite";
  fs::remove(db);
  const Result campaign = run("run " + study.string() + " --db " + db.string());
  EXPECT_EQ(campaign.code, 2);
  EXPECT_EQ(campaign.out, "demcal run: " + message);
  EXPECT_FALSE(fs::exists(db));
}

// The probe reports every pair of the cores this process may use: pinned to one core none, pinned to
// two (the first two this test may use, when it may use two) exactly that pair.
TEST(Cli, BenchCoreToCoreReportsEachPairOfAllowedCores) {
  using demcal::app_test::run_shell, demcal::app_test::Streams;
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  std::vector<int> allowed;
  for (int c = 0; c < CPU_SETSIZE && allowed.size() < 2; ++c)
    if (CPU_ISSET(c, &set)) allowed.push_back(c);
  ASSERT_FALSE(allowed.empty());
  const std::string probe = std::string(DEMCAL_EXE) + " bench --core-to-core --rounds 1 --json";
  const Result one = run_shell("taskset -c " + std::to_string(allowed[0]) + " " + probe, Streams::stdout_only);
  ASSERT_EQ(one.code, 0) << one.out;
  EXPECT_EQ(nlohmann::json::parse(one.out), nlohmann::json::array());
  std::string list;
  for (int c : allowed) {
    if (!list.empty()) list += ',';
    list += std::to_string(c);
  }
  const Result some = run_shell("taskset -c " + list + " " + probe, Streams::stdout_only);
  ASSERT_EQ(some.code, 0) << some.out;
  const nlohmann::json pairs = nlohmann::json::parse(some.out);
  ASSERT_EQ(pairs.size(), allowed.size() - 1);  // two cores: one pair; a one-core machine: none
  for (const nlohmann::json& pair : pairs) {
    EXPECT_EQ(pair["core_a"], allowed[0]);
    EXPECT_EQ(pair["core_b"], allowed[1]);
    EXPECT_GT(pair["round_trip_ns"].get<double>(), 0.0);
  }
}

}  // namespace
