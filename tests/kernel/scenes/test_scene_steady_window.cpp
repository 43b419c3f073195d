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

// A line through the batch means of a ramp is the ramp: x = 100 + 0.1 i over 500 samples changes by
// 0.1 per sample, 50 over the window, whose mean is 124.95. Exact up to rounding.
TEST(WindowDrift, ARampIsMeasuredExactly) {
  std::vector<double> x;
  for (int i = 0; i < 500; ++i) x.push_back(100.0 + 0.1 * i);
  const WindowDrift d = window_drift(x, 0);
  EXPECT_NEAR(d.relative, 50.0 / 124.95, 1e-12);
  EXPECT_GT(d.t, 1e6);  // no residual but rounding
  // From sample 250 on: a change of 25 over a mean of 137.45.
  EXPECT_NEAR(window_drift(x, 250).relative, 25.0 / 137.45, 1e-12);
}

// Independent noise around a constant: the fitted change is of the order of the noise's standard error
// over the window (5 / sqrt(1000) / 100 ~ 1.6e-3, times about 3.5 for a slope over the whole window),
// and t is that of a slope that is not there (|t| < 4 for all but one run in ~10^4).
TEST(WindowDrift, SteadyNoiseHasNoDrift) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(100.0, 5.0);
  std::vector<double> x;
  for (int i = 0; i < 1000; ++i) x.push_back(noise(rng));
  const WindowDrift d = window_drift(x, 0);
  EXPECT_LT(std::abs(d.relative), 0.02);
  EXPECT_LT(std::abs(d.t), 4.0);
}

// A force that is still climbing where MSER accepts a window: a fast rise, then 0.5 per sample (175
// over the last 350 samples, about 16 % of the mean) under noise of 100. MSER takes some of these
// traces as steady; on every one it takes, the drift shows a climb of more than 5 %.
TEST(WindowDrift, ASlowClimbMSERAcceptsIsReported) {
  int accepted = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 100.0);
    std::vector<double> x;
    for (int i = 0; i < 400; ++i) x.push_back(1000.0 * (1.0 - std::exp(-i / 20.0)) + 0.5 * i + noise(rng));
    const SteadyWindow w = steady_window(x);
    if (!w.found) continue;
    ++accepted;
    const WindowDrift d = window_drift(x, w.first);
    EXPECT_GT(d.relative, 0.05) << "seed " << seed;
    EXPECT_GT(d.t, 2.0) << "seed " << seed;
  }
  EXPECT_GT(accepted, 0);  // the case this test is about occurs
}

TEST(WindowDrift, FewerThanThreeBatchesGiveNothing) {
  const WindowDrift d = window_drift(std::vector<double>(12, 1.0), 0);
  EXPECT_EQ(d.relative, 0.0);
  EXPECT_EQ(d.t, 0.0);
  EXPECT_EQ(window_drift(std::vector<double>(100, 1.0), 200).relative, 0.0);  // first past the end
}

}  // namespace
}  // namespace demcal
