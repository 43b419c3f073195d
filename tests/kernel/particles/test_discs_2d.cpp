// 2D plane-strain discs of unit thickness (seed 002): disc-disc restitution with the linear models,
// seed 002's stiffness rule (k_n,i = E_i A_i / d_i in series, A = d x 1 m) and damped critical step
// (eq. 16), and the refusal of 3D-only models.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/common/input_error.hpp"
#include "kernel/scenes/custom_scene.hpp"
#include "tests/kernel/kernel_test_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {
namespace {

const Material kGravel{"gravel", 2550.0, 9e6, 0.15};

System disc_pair(double restitution, std::optional<double> damping_ratio, double r, double v) {
  Interaction in;
  in.set(contact::param::restitution, restitution);
  if (damping_ratio) in.set(contact::param::damping_ratio, *damping_ratio);
  in.set(contact::param::friction, 0.3);
  in.set(contact::param::tangential_stiffness_ratio, 0.15);  // seed 002: k_s = k_n nu_c
  System s = testing::one_material_system(kGravel, in, contact::combination<contact::normal::LinearSpringDashpot,
                                                                            contact::tangential::LinearSpringCoulomb>());
  s.settings.dimension = 2;
  s.particles.add_disc(Vec3(-r - 1e-7, 0, 0), Vec3(v / 2, 0, 0), Vec3::Zero(), r, kGravel.density, 0, false);
  s.particles.add_disc(Vec3(r + 1e-7, 0, 0), Vec3(-v / 2, 0, 0), Vec3::Zero(), r, kGravel.density, 0, false);
  return s;
}

double measured_restitution(System s, double v) {
  testing::set_step(s, 0.005);
  Simulation sim(std::move(s));
  const double e = testing::head_on_restitution(sim, v, 1e-9);
  for (int k = 0; k < 2; ++k) EXPECT_EQ(sim.system().particles.position(2, k), 0.0);  // stays in the plane
  return e;
}

TEST(Discs2D, MassAndInertiaPerUnitThickness) {
  ParticleStore P;
  P.add_disc(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.001, 2550.0, 0, false);
  EXPECT_NEAR(P.mass[0], 2550.0 * std::numbers::pi * 1e-6, 1e-15);
  EXPECT_NEAR(P.inertia[0], 0.5 * P.mass[0] * 1e-6, 1e-21);
}

TEST(Discs2D, DiscDiscRestitutionFromRestitutionOrDampingRatio) {
  for (double e : {0.2, 0.6, 0.9}) EXPECT_NEAR(measured_restitution(disc_pair(e, std::nullopt, 0.00125, 0.2), 0.2) / e, 1.0, 0.01);
  // Seed 002's alpha_c = 0.5 of critical: e = exp(-pi zeta / sqrt(1 - zeta^2)) for the linear oscillator.
  const double zeta = 0.5, e = std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(measured_restitution(disc_pair(0.9, zeta, 0.00125, 0.2), 0.2) / e, 1.0, 0.01);
}

TEST(Discs2D, CriticalStepIsSeedTwoEquation16) {
  const double r = 0.00125, zeta = 0.5;
  System s = disc_pair(0.9, zeta, r, 0.1);
  const double m = kGravel.density * std::numbers::pi * r * r;
  const double k = kGravel.young / 2.0;  // E A / d = E per body, two in series
  const double omega = std::sqrt(k / (m / 2.0));
  const CriticalStep c = critical_time_step(s);
  EXPECT_EQ(c.rule, "seed002_damped_linear");
  EXPECT_NEAR(c.seconds / (2.0 / omega * (std::sqrt(1 + zeta * zeta) - zeta)), 1.0, 1e-12);
}

TEST(Discs2D, ThreeDimensionalModelsAreRefused) {
  nlohmann::json scene = {
      {"test", "custom"}, {"duration", 0.001}, {"dimension", 2},
      {"materials", {{"gravel", {{"density", 2550}, {"young", 9e6}, {"poisson", 0.15}}}}},
      {"interactions", nlohmann::json::array({{{"between", {"gravel", "gravel"}}}})},
      {"model", {{"normal", "hertz"}, {"tangential", "mindlin"}}},
      {"particles", nlohmann::json::array({{{"radius", 0.001}, {"position", {0, 0, 0}}}})}};
  try {
    read_custom_scene(scene, "discs.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("discs.json: /model: normal model 'hertz' is 3D-only"), std::string::npos) << e.what();
  }
  scene["model"] = {{"normal", "linear_spring_dashpot"}, {"tangential", "linear_spring_coulomb"}, {"rolling", "epsd"}};
  scene["particles"][0]["position"] = {0, 0, 0.01};
  try {
    read_custom_scene(scene, "discs.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/particles/0: 2D discs live in the x-y plane"), std::string::npos) << e.what();
  }
  scene["particles"][0]["position"] = {0, 0, 0};
  EXPECT_NO_THROW(read_custom_scene(scene, "discs.json"));
}

}  // namespace
}  // namespace demcal
