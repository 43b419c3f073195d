// MSER-5 steady-window detection: a start-up transient is cut off, a drifting signal is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kernel/scenes/steady_window.hpp"

namespace demcal {
namespace {

TEST(SteadyWindow, CutsTheTransientAndFindsTheMean) {
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0.0, 5.0);
  std::vector<double> x;
  for (int i = 0; i < 1000; ++i) x.push_back(100.0 * (1.0 - std::exp(-i / 40.0)) + noise(rng));
  const SteadyWindow w = steady_window(x);
  ASSERT_TRUE(w.found);
  // The transient is within 1 % of its final value after 4.6 time constants (184 samples); MSER stops
  // cutting once the remaining bias is small against the noise.
  EXPECT_GT(w.first, 80);
  EXPECT_LT(w.first, 400);
  EXPECT_NEAR(w.mean, 100.0, 1.0);
  EXPECT_NEAR(w.std, 5.0, 0.6);
  EXPECT_NEAR(w.cv, w.std / w.mean, 1e-12);
  EXPECT_GT(w.standard_error, 0.05);
  EXPECT_LT(w.standard_error, 0.5);
}

TEST(SteadyWindow, SteadyFromTheStart) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(50.0, 2.0);
  std::vector<double> x;
  for (int i = 0; i < 500; ++i) x.push_back(noise(rng));
  const SteadyWindow w = steady_window(x);
  ASSERT_TRUE(w.found);
  EXPECT_LT(w.first, 250);
  EXPECT_NEAR(w.mean, 50.0, 0.5);
}

TEST(SteadyWindow, DriftingSignalHasNoSteadyWindow) {
  std::vector<double> x;
  for (int i = 0; i < 500; ++i) x.push_back(0.1 * i);
  EXPECT_FALSE(steady_window(x).found);
  EXPECT_FALSE(steady_window(std::vector<double>(12, 1.0)).found);
}

}  // namespace
}  // namespace demcal
