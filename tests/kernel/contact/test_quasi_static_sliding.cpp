// A contact sliding slowly while its normal load rises and falls by 30 %: both incremental tangential
// laws must hold the friction force at mu F_n at every step once the spring has loaded (quasi-static
// Coulomb sliding has no other answer). This is the single-contact check behind the direct shear box:
// there, at equal friction, mindlin and linear_spring_coulomb give the same strength without rolling
// resistance (docs/soil-mechanics.md), so a difference between them would show here first.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/contact/tangential/linear_spring_coulomb.hpp"
#include "kernel/contact/tangential/mindlin.hpp"

namespace demcal {
namespace {

// Hertz against a flat (R* = 1 mm, E* = 10 MPa), overlap 10 um +- 30 %, one period of 20 000 steps
// of 1 us; the contact slides 10 nm a step (0.01 m/s). The spring reaches the cap within 200 steps
// (mindlin) or 1 700 (linear_spring_coulomb's k_t = 2/7 k_n is 3.5 times softer), so the check starts
// at step 3 000; the spring's growth per step is at least 6 times the cap's fastest, so the contact
// never sticks. No dashpot: the law's spring and cap alone.
constexpr double kR = 1e-3, kEStar = 1e7, kGStar = 4e6, kMu = 0.5, kDt = 1e-6, kV = 0.01;
constexpr int kSteps = 20000, kLoaded = 3000;

template <class Law, class Params>
double worst_shortfall(const Params& p) {
  double history[3] = {0.0, 0.0, 0.0}, worst = 0.0;
  for (int step = 0; step < kSteps; ++step) {
    const double overlap = 1e-5 * (1.0 + 0.3 * std::sin(2.0 * std::numbers::pi * step / kSteps));
    const double a = std::sqrt(kR * overlap);
    const double f_n = 4.0 / 3.0 * kEStar * std::sqrt(kR) * std::pow(overlap, 1.5);
    const contact::TangentialInput in{{kV, 0, 0}, {0, 0, 1}, overlap, kR, 1e-6, f_n, 2.0 * kEStar * a, a, kDt, 0.0};
    const double f_t = Law::force(p, in, history).norm();
    if (step >= kLoaded) worst = std::max(worst, std::abs(f_t / (kMu * f_n) - 1.0));
  }
  return worst;
}

TEST(QuasiStaticSliding, BothTangentialLawsHoldMuFnWhileTheLoadVaries) {
  // 1e-12: the capped force is mu F_n times a unit vector, rounding only.
  EXPECT_LT(worst_shortfall<contact::tangential::Mindlin>(contact::tangential::Mindlin::Params{kGStar, kMu, 0.0}),
            1e-12);
  EXPECT_LT(worst_shortfall<contact::tangential::LinearSpringCoulomb>(
                contact::tangential::LinearSpringCoulomb::Params{kMu, 2.0 / 7.0}),
            1e-12);
}

}  // namespace
}  // namespace demcal
