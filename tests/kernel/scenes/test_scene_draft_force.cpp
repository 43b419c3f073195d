// A vertical blade (tine) pulled through a tiny, coarse, soft, cohesionless bed: about 2000 spheres
// of 12 mm (E = 10 MPa) in one bin shared by every run (bin dimensions given, so one cached bed
// serves them all). Rx is positive and grows with depth and with speed; the symmetric blade's mean
// lateral force is small against Rx; a run stops on precision once it is loose enough.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

#include "kernel/scenes/draft_force.hpp"
#include "kernel/scenes/scene_table.hpp"
#include "tests/kernel/scenes/scene_test_support.hpp"

namespace demcal {
namespace {

namespace fs = std::filesystem;

std::string cache_dir() {
  // One folder per process, so parallel test runs never share a half-written cache.
  return (fs::path(DEMCAL_BINARY_DIR) / ("test-draft-cache-" + std::to_string(getpid()))).string();
}

nlohmann::json tine_scene(double depth, double speed) {
  return testing::small_tine_draft_scene(depth, speed, cache_dir());
}

class DraftForce : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shallow = run_scene_file(tine_scene(0.03, 1.5), "shallow.json");
    deep = run_scene_file(tine_scene(0.05, 1.5), "deep.json");
    slow = run_scene_file(tine_scene(0.05, 0.75), "slow.json");
    std::error_code ec;
    fs::remove_all(cache_dir(), ec);
  }
  static inline nlohmann::json shallow, deep, slow;
};

double mean(const nlohmann::json& run, const char* c) { return run["measurements"][c]["mean"].get<double>(); }

TEST_F(DraftForce, RunsCoverTheTravelAndShareOneBed) {
  for (const auto* run : {&shallow, &deep, &slow}) {
    // The precision asked is out of reach, so each run ends at max_travel with its numbers: steady
    // ("not_converged") or, over five depths of travel of a coarse bed, possibly still drifting
    // ("drifting": a window with a clear trend; "no_steady_window": none, statistics past
    // min_travel); never unstable.
    const std::string status = (*run)["status"];
    EXPECT_TRUE(status == "not_converged" || status == "drifting" || status == "no_steady_window") << status << ": " << (*run)["reason"];
    EXPECT_EQ((*run)["measurements"]["stopped_on_precision"], 0);
    EXPECT_NEAR((*run)["measurements"]["travel"].get<double>(), 0.25, 1e-3);
    EXPECT_GT((*run)["measurements"]["steady_samples"].get<int>(), 20);
    EXPECT_GT((*run)["measurements"]["steady_start_travel"].get<double>(), 0.0);
    testing::expect_declared_measurements(tine_scene(0.05, 1.5), *run);
  }
  EXPECT_EQ(shallow["bed"]["key"], deep["bed"]["key"]);
  EXPECT_TRUE(deep["bed"]["from_cache"].get<bool>());
  // Pruning removed spheres the blade had left behind.
  EXPECT_GT(slow["measurements"]["particles_removed"].get<int>(), 0);
}

TEST_F(DraftForce, ReportsTheLargestOverlapOfTheTravel) {
  // The margin to the watchdog's limit while the tool moves: some contact is pressed (above zero),
  // the runs stayed stable (within the default limit), and the peak lies within the travel.
  for (const auto* run : {&shallow, &deep, &slow}) {
    const auto& o = (*run)["travel_overlap"];
    EXPECT_GT(o["peak_fraction"].get<double>(), 0.0);
    EXPECT_LE(o["peak_fraction"].get<double>(), o["limit"].get<double>());
    EXPECT_EQ(o["limit"].get<double>(), 0.25);
    EXPECT_GT(o["at_travel"].get<double>(), 0.0);
    EXPECT_LE(o["at_travel"].get<double>(), (*run)["measurements"]["travel"].get<double>() + 1e-9);
  }
}

TEST_F(DraftForce, RxIsPositiveAndGrowsWithDepth) {
  // Passive earth pressure on a blade grows roughly with the square of its depth; going from 0.03 to
  // 0.05 m must at least raise the mean by half (a loose bound: the coarse bed has 2.5 to 5 grains over the
  // blade's depth, and the shallow run's mean is over a noisy, surface-dominated trace).
  EXPECT_GT(mean(shallow, "Rx"), 0.0);
  EXPECT_GT(mean(deep, "Rx"), 1.5 * mean(shallow, "Rx"));
}

TEST_F(DraftForce, RxGrowsWithSpeed) {
  // At 1.5 m/s the soil the blade sets moving carries rho v^2 (about 3 kPa at a bulk density of
  // 1300 kg/m3, four times what it carries at 0.75 m/s, against a few kPa of static passive pressure
  // at this depth): the mean must rise by at least a fifth from 0.75 to 1.5 m/s, and by more than
  // twice the two runs' standard errors together.
  const double se = deep["measurements"]["Rx"]["standard_error"].get<double>() + slow["measurements"]["Rx"]["standard_error"].get<double>();
  EXPECT_GT(mean(deep, "Rx"), 1.2 * mean(slow, "Rx"));
  EXPECT_GT(mean(deep, "Rx") - mean(slow, "Rx"), 2.0 * se);
}

TEST_F(DraftForce, SymmetricBladeHasSmallMeanLateralForce) {
  // A vertical tine is mirror-symmetric about y = 0, so the expected Ry is zero; what remains is the
  // bed's random packing (a few grains across the blade) and finite travel. Bound: |Ry mean| under
  // 15 % of Rx mean, a tenth of what a plow body shows (seed 001: n = Ry / Rx = 0.30), and within
  // four of its own standard errors plus 5 % of Rx.
  for (const auto* run : {&deep, &slow}) {
    const double ry = mean(*run, "Ry"), rx = mean(*run, "Rx");
    EXPECT_LT(std::abs(ry), 0.15 * rx) << run->dump(1).substr(0, 2000);
    EXPECT_LT(std::abs(ry), 4.0 * (*run)["measurements"]["Ry"]["standard_error"].get<double>() + 0.05 * rx);
    EXPECT_LT(std::abs((*run)["measurements"]["upsilon_deg"].get<double>()), 9.0);
  }
}

// What a run that reached the end of its travel is called, from its Rx trace (draft_travel_status), over
// 40 noise seeds: a climb that is still going (0.5 per sample, 10 % or more over any window MSER takes)
// ends "drifting" at precision 0.02, never with the numbers of a steady run; a flat noisy trace,
// searched from sample 100 (past its start-up, as the scene searches from min_travel), "complete"; the
// same flat trace with the precision set out of reach (to cover a fixed travel) "not_converged" with
// its numbers, and "drifting" only where its fitted slope happens to be 3 of its standard errors
// (white noise: about one window in 300).
TEST(DraftStatus, ARisingTraceDriftsAndAFlatOneIsComplete) {
  int rising_windows = 0, flat_windows = 0, out_of_reach_drifting = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 100.0);
    std::vector<double> rising, flat;
    for (int i = 0; i < 500; ++i) {
      rising.push_back(1000.0 * (1.0 - std::exp(-i / 20.0)) + 0.5 * i + noise(rng));
      flat.push_back(1000.0 * (1.0 - std::exp(-i / 20.0)) + noise(rng));
    }
    if (const SteadyCheck up = check_steady(rising, 0.02); up.window.found) {
      ++rising_windows;
      EXPECT_LT(up.window.standard_error, 0.02 * up.window.mean) << "seed " << seed;  // the old rule's "complete"
      EXPECT_EQ(draft_travel_status(up), "drifting") << "seed " << seed;
    }
    const SteadyCheck level = check_steady(flat, 0.05, 100);
    if (!level.window.found) continue;
    ++flat_windows;
    EXPECT_EQ(draft_travel_status(level), "complete") << "seed " << seed;
    const std::string out_of_reach = draft_travel_status(check_steady(flat, 1e-6, 100));
    EXPECT_TRUE(out_of_reach == "not_converged" || out_of_reach == "drifting") << "seed " << seed;
    out_of_reach_drifting += out_of_reach == "drifting";
  }
  EXPECT_GE(rising_windows, 10);
  EXPECT_GE(flat_windows, 30);
  EXPECT_LE(out_of_reach_drifting, 2);
  std::vector<double> ramp;
  for (int i = 0; i < 400; ++i) ramp.push_back(i);
  EXPECT_EQ(draft_travel_status(check_steady(ramp, 0.05)), "no_steady_window");
}

}  // namespace
}  // namespace demcal
