// Multi-sphere clumps: mass and inertia of the templates against independent numbers, torque-free
// rotation of an asymmetric clump, and a clump dropped on a plane coming to rest without drift.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/kernel/kernel_test_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ClumpMass, SingleSphereIsExact) {
  const double r = 0.01;
  const MassProperties m = mass_properties(clump_template("single", r));
  EXPECT_NEAR(m.volume / (4.0 / 3.0 * kPi * r * r * r), 1.0, 0.003);
  EXPECT_NEAR(m.inertia(0, 0) / (0.4 * m.volume * r * r), 1.0, 0.006);
  EXPECT_NEAR(m.centroid.norm(), 0.0, 1e-9);
}

TEST(ClumpMass, OverlapsCountOnceAgainstTheLensFormula) {
  // Two spheres of radius r at distance d: volume 2 V - lens, lens = pi (4 r + d)(2 r - d)^2 / 12.
  const double r = 0.01, d = 1.5 * r;
  const MassProperties m = mass_properties({{Vec3(-d / 2, 0, 0), Vec3(d / 2, 0, 0)}, {r, r}});
  const double lens = kPi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0;
  EXPECT_NEAR(m.volume / (2 * 4.0 / 3.0 * kPi * r * r * r - lens), 1.0, 0.003);
}

TEST(ClumpMass, ChainOfTouchingSpheresMatchesParallelAxes) {
  // Four touching (not overlapping) spheres in a row 2 r apart: I_axis = 4 (2/5) m r^2,
  // I_perp = 4 (2/5) m r^2 + m sum x_k^2 with x = +-r, +-3r.
  const double r = 0.01;
  const MassProperties m = mass_properties({{Vec3(-3 * r, 0, 0), Vec3(-r, 0, 0), Vec3(r, 0, 0), Vec3(3 * r, 0, 0)}, {r, r, r, r}}, 200);
  const double v1 = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(m.volume / (4 * v1), 1.0, 0.003);
  EXPECT_NEAR(m.inertia(0, 0) / (4 * 0.4 * v1 * r * r), 1.0, 0.01);
  EXPECT_NEAR(m.inertia(1, 1) / (4 * 0.4 * v1 * r * r + v1 * 20 * r * r), 1.0, 0.01);
}

TEST(ClumpMass, TemplatesAreSymmetricWhereTheirShapeIs) {
  const double r = 0.01;
  for (const auto& name : clump_template_names()) {
    const MassProperties m = mass_properties(clump_template(name, r));
    EXPECT_GT(m.volume, 0.0) << name;
    EXPECT_NEAR(m.inertia(0, 1), 0.0, 1e-3 * m.inertia.norm()) << name;  // mirror symmetry in x
    EXPECT_NEAR(m.inertia(0, 2), 0.0, 1e-3 * m.inertia.norm()) << name;
  }
  // triangle3: the centroid sits between the base and the apex, on the symmetry axis.
  const MassProperties t = mass_properties(clump_template("triangle3", r));
  EXPECT_NEAR(t.centroid.x(), 0.0, 1e-4 * r);
  EXPECT_GT(t.centroid.y(), 0.0);
  EXPECT_LT(t.centroid.y(), 1.2 * r);
}

TEST(ClumpMotion, FreeRotationConservesAngularMomentumAndEnergy) {
  Interaction in;
  System s = testing::one_material_system(testing::kGlass, in, {});
  // An asymmetric clump spinning about an axis that is not principal: it tumbles.
  add_clump(s.clumps, s.particles, clump_template("triangle3", 0.01), Vec3::Zero(), Eigen::Quaterniond::Identity(),
            Vec3(0.1, 0, 0), Vec3(3.0, 7.0, 11.0), 2500.0, 0);
  testing::set_step(s, 0.2);
  s.settings.time_step = 1e-5;
  Simulation sim(std::move(s));
  const Vec3 L0 = sim.system().clumps.angular_momentum[0];
  const double E0 = sim.system().clumps.rotational_energy(0);
  for (int k = 0; k < 20000; ++k) ASSERT_TRUE(sim.step());
  const ClumpStore& C = sim.system().clumps;
  EXPECT_LT((C.angular_momentum[0] - L0).norm(), 1e-12 * L0.norm());
  EXPECT_NEAR(C.rotational_energy(0) / E0, 1.0, 1e-4);  // midpoint quaternion drift over 0.2 s of tumbling
  EXPECT_NEAR(C.position[0].x(), 0.1 * 0.2, 1e-9);
  // Members follow the body: their distances from the centroid are unchanged.
  const auto& P = sim.system().particles;
  for (int i = 0; i < P.size(); ++i)
    EXPECT_NEAR((Vec3(P.position.col(i)) - C.position[0]).norm(), Vec3(P.body_offset.col(i)).norm(), 1e-12);
}

TEST(ClumpMotion, DroppedClumpComesToRestWithoutDrift) {
  const Material soft{"soft", 2500.0, 1e7, 0.3};
  Interaction in;
  in.set(contact::param::restitution, 0.3);
  in.set(contact::param::friction, 0.5);
  in.set(contact::param::rolling_friction, 0.1);
  System s = testing::one_material_system(soft, in, contact::combination<contact::normal::Hertz,
                                                                         contact::tangential::Mindlin,
                                                                         contact::adhesion::None,
                                                                         contact::rolling::ConstantTorque>(),
                                          Vec3(0, 0, -9.81));
  testing::add_plane(s, Vec3::Zero(), Vec3::UnitZ());
  add_clump(s.clumps, s.particles, clump_template("chain4", 0.005), Vec3(0, 0, 0.03),
            Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized())), Vec3::Zero(), Vec3::Zero(), 2500.0, 0);
  testing::set_step(s, 0.2);
  Simulation sim(std::move(s));
  while (sim.system().time < 1.0) ASSERT_TRUE(sim.step()) << sim.status().reason;
  const Vec3 rest = sim.system().clumps.position[0];
  for (int k = 0; k < 4000; ++k) ASSERT_TRUE(sim.step());
  const ClumpStore& C = sim.system().clumps;
  EXPECT_LT(C.velocity[0].norm(), 1e-4);
  EXPECT_LT((C.position[0] - rest).norm(), 1e-5);
  // Lying on the plane: every member at or above its radius (minus a small Hertz overlap).
  const auto& P = sim.system().particles;
  for (int i = 0; i < P.size(); ++i) EXPECT_GT(P.position(2, i), 0.005 * 0.95);
}

TEST(ClumpMotion, MembersOfOneClumpAreNeverPaired) {
  Interaction in;
  System s = testing::one_material_system(testing::kGlass, in, {});
  add_clump(s.clumps, s.particles, clump_template("chain4", 0.01), Vec3::Zero(), Eigen::Quaterniond::Identity(),
            Vec3::Zero(), Vec3::Zero(), 2500.0, 0);
  testing::set_step(s, 0.2);
  Simulation sim(std::move(s));
  EXPECT_EQ(sim.system().pairs.pairs(), 0);
}

}  // namespace
}  // namespace demcal

#include "kernel/common/input_error.hpp"
#include "kernel/scenes/custom_scene.hpp"

namespace demcal {
namespace {

TEST(ClumpScene, ClumpsFromJsonRunAndReport) {
  nlohmann::json scene = {
      {"test", "custom"}, {"duration", 0.05},
      {"materials", {{"clod", {{"density", 2600}, {"young", 3e7}, {"poisson", 0.3}}}}},
      {"interactions", nlohmann::json::array({{{"between", {"clod", "clod"}}, {"restitution", 0.3}, {"friction", 0.5}}})},
      {"clumps", nlohmann::json::array({{{"template", "triangle3"}, {"radius", 0.005}, {"position", {0, 0, 0.02}}},
                                        {{"spheres", nlohmann::json::array({{{"position", {0, 0, 0}}, {"radius", 0.004}},
                                                                            {{"position", {0.005, 0, 0}}, {"radius", 0.003}}})},
                                         {"position", {0.03, 0, 0.02}}, {"orientation", {1, 0, 0, 0}}}})},
      {"walls", nlohmann::json::array({{{"name", "floor"}, {"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}}})},
      {"output", {{"contacts", false}}}};
  const nlohmann::json out = run_custom_scene(read_custom_scene(scene, "clumps.json"));
  EXPECT_EQ(out["status"], "complete") << out.value("reason", "");
  ASSERT_EQ(out["clumps"].size(), 2u);
  EXPECT_EQ(out["particles"].size(), 5u);
  EXPECT_LT(out["clumps"][0]["position"][2].get<double>(), 0.02);  // fell
  scene["clumps"][0]["template"] = "tetra";
  try {
    read_custom_scene(scene, "clumps.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "clumps.json: /clumps/0/template: unknown clump template 'tetra'; known: single, triangle3, chain4");
  }
}

}  // namespace
}  // namespace demcal
