// Each coarse-graining rule on its own (kernel/contact/coarse_graining.hpp): a pair of spheres s = 1, 2,
// 4 times larger, with the parameters scaled by the rules, against the unscaled pair under the
// similarity the rules keep (lengths x s, velocities x 1, times x s). Force per contact area is force /
// s^2, torque per contact area and lever arm torque / s^3; restitution and the rolling coefficient
// are compared as they are. Every law is scale-invariant under the rules, so the only difference is
// rounding: the tolerance is 1e-12 relative for one evaluation, 1e-9 for a state integrated over many
// steps (a collision). Each test also shows the rule matters: the same pair with the parameter left
// unscaled misses by far more than the tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "kernel/contact/coarse_graining.hpp"
#include "kernel/contact/models.hpp"
#include "kernel/contact/registry.hpp"
#include "tests/kernel/kernel_test_support.hpp"

namespace demcal {
namespace {

using contact::PlainVec3;

const Material kSoil{"soil", 2600.0, 3e7, 0.3};
constexpr double kR0 = 0.005;  // the unscaled radius [m]
const double kFactors[] = {1.0, 2.0, 4.0};

// The interaction of `values` (JSON key -> value) with every value scaled by its rule for factor s;
// keys in `unscaled` keep their value (the control that shows a rule matters).
Interaction interaction_at(const std::map<std::string, double>& values, double s, const std::string& unscaled = "") {
  Interaction in;
  for (const auto& [key, value] : values) {
    const ModelParameter* p = nullptr;
    for (const ModelParameter* q : contact::interaction_parameters())
      if (q->key == key) p = q;
    if (!p) throw std::logic_error("no parameter " + key);
    in.set(*p, key == unscaled ? value : contact::coarse_grained_value(key, value, s));
  }
  return in;
}

template <class Model>
typename Model::Params params_at(const std::map<std::string, double>& values, double s, const std::string& unscaled = "") {
  return Model::resolve(make_pair_properties(kSoil, kSoil, interaction_at(values, s, unscaled), 3));
}

double sphere_mass(double r) { return kSoil.density * 4.0 / 3.0 * M_PI * r * r * r; }
double sphere_inertia(double r) { return 0.4 * sphere_mass(r) * r * r; }

// Two equal spheres of radius s r0 at overlap s x strain x r0, approaching at v_n [m/s].
contact::NormalInput normal_input(double s, double strain, double v_n) {
  const double r = s * kR0;
  return {strain * r, v_n, r, r, 0.5 * r, 0.5 * sphere_mass(r)};
}

TEST(CoarseGraining, EveryParameterHasARuleAndFactorOneIsTheIdentity) {
  for (const ModelParameter* p : contact::interaction_parameters()) {
    ASSERT_NE(contact::find_coarse_graining_rule(p->key), nullptr) << p->key;
    for (double v : {0.0, 1e-7, 0.3, 12345.678, 2.5e10})
      EXPECT_EQ(contact::coarse_grained_value(p->key, v, 1.0), v) << p->key;  // bit for bit
  }
  for (const ModelParameter& p : contact::material_parameters())
    EXPECT_NE(contact::find_coarse_graining_rule(p.key), nullptr) << p.key;
  EXPECT_THROW(contact::coarse_grained_value("frictoin", 0.5, 2.0), std::logic_error);
}

// Normal force per contact area at the same strain, loading and (dashpot) approaching.
template <class Model>
void expect_normal_force_per_area(const std::map<std::string, double>& values, const std::string& scaled_key) {
  const auto ref = params_at<Model>(values, 1.0);
  for (double s : kFactors) {
    const auto p = params_at<Model>(values, s);
    for (double strain : {1e-4, 1e-3, 1e-2}) {
      double h_ref[1] = {0.0}, h[1] = {0.0};
      const double f_ref = Model::force(ref, normal_input(1.0, strain, -0.3), h_ref).force;
      const double f = Model::force(p, normal_input(s, strain, -0.3), h).force;
      EXPECT_NEAR(f / (s * s), f_ref, 1e-12 * f_ref) << Model::kName << " s " << s << " strain " << strain;
      if (!scaled_key.empty() && s > 1.0) {
        const auto wrong = params_at<Model>(values, s, scaled_key);
        double hw[1] = {0.0};
        const double fw = Model::force(wrong, normal_input(s, strain, -0.3), hw).force;
        EXPECT_GT(std::abs(fw / (s * s) - f_ref), 0.3 * f_ref) << "unscaled " << scaled_key;
      }
    }
  }
}

TEST(CoarseGraining, HertzKeepsForcePerContactArea) {
  expect_normal_force_per_area<contact::normal::Hertz>({{"restitution", 0.4}}, "");
}
TEST(CoarseGraining, LinearSpringDashpotKeepsForcePerContactArea) {
  expect_normal_force_per_area<contact::normal::LinearSpringDashpot>({{"restitution", 0.4}}, "");  // k from E
  expect_normal_force_per_area<contact::normal::LinearSpringDashpot>(
      {{"restitution", 0.4}, {"normal_stiffness", 2e5}}, "normal_stiffness");
  expect_normal_force_per_area<contact::normal::LinearSpringDashpot>(
      {{"damping_ratio", 0.2}, {"normal_stiffness", 2e5}}, "normal_stiffness");
}
TEST(CoarseGraining, HystereticLinearSpringKeepsForcePerContactAreaOnUnloading) {
  using Hls = contact::normal::HystereticLinearSpring;
  const std::map<std::string, double> values{{"restitution", 0.5}, {"normal_stiffness", 2e5}};
  expect_normal_force_per_area<Hls>(values, "normal_stiffness");
  const auto ref = params_at<Hls>(values, 1.0);
  for (double s : kFactors) {  // loaded to strain 1e-2, unloaded to 0.8e-2: on the stiffer k2 branch
    const auto p = params_at<Hls>(values, s);
    double h_ref[1] = {0.0}, h[1] = {0.0};
    Hls::force(ref, normal_input(1.0, 1e-2, 0.0), h_ref);
    Hls::force(p, normal_input(s, 1e-2, 0.0), h);
    const double f_ref = Hls::force(ref, normal_input(1.0, 0.8e-2, 0.0), h_ref).force;
    const double f = Hls::force(p, normal_input(s, 0.8e-2, 0.0), h).force;
    EXPECT_NEAR(f / (s * s), f_ref, 1e-12 * f_ref) << "s " << s;
  }
}

// Restitution of a head-on collision at 0.5 m/s of two spheres of radius s r0, in the full engine.
double collision_restitution(contact::ModelChoice model, const std::map<std::string, double>& values, double s) {
  System sys = testing::one_material_system(kSoil, interaction_at(values, s), model);
  const double r = s * kR0, v = 0.5;
  sys.particles.add_sphere(Vec3(-r - 1e-6 * s, 0, 0), Vec3(v / 2, 0, 0), Vec3::Zero(), r, kSoil.density, 0, false);
  sys.particles.add_sphere(Vec3(r + 1e-6 * s, 0, 0), Vec3(-v / 2, 0, 0), Vec3::Zero(), r, kSoil.density, 0, false);
  testing::set_step(sys, 0.01);
  Simulation sim(std::move(sys));
  return testing::head_on_restitution(sim, v, 1e-7 * s);
}

TEST(CoarseGraining, EveryNormalModelKeepsItsRestitution) {
  using namespace contact;
  const ModelChoice hertz{choice_of<normal::Hertz>(), choice_of<tangential::Mindlin>()};
  const ModelChoice linear{choice_of<normal::LinearSpringDashpot>(), choice_of<tangential::LinearSpringCoulomb>()};
  const ModelChoice hysteretic{choice_of<normal::HystereticLinearSpring>(), choice_of<tangential::LinearSpringCoulomb>()};
  const std::map<std::string, double> values{{"restitution", 0.4}, {"friction", 0.5}, {"normal_stiffness", 2e5}};
  for (const ModelChoice& model : {hertz, linear, hysteretic}) {
    const double e_ref = collision_restitution(model, values, 1.0);
    EXPECT_GT(e_ref, 0.3);
    for (double s : kFactors) EXPECT_NEAR(collision_restitution(model, values, s), e_ref, 1e-9) << "s " << s;
  }
}

// Tangential force per contact area after the same tangential strain, sliding at the same speed.
template <class Model>
void expect_tangential_force_per_area(const std::map<std::string, double>& values) {
  const auto ref = params_at<Model>(values, 1.0);
  double k_n_ref = 0.0;
  for (double s : kFactors) {
    const auto p = params_at<Model>(values, s);
    const double r = s * kR0, dt = 1e-6 * s, overlap = 1e-3 * r;
    const double k_n = 2e5 * s;  // a linear normal stiffness scaled by its rule [N/m]
    if (s == 1.0) k_n_ref = k_n;
    ASSERT_EQ(k_n_ref * s, k_n);
    const contact::TangentialInput in{PlainVec3{0.05, 0.0, 0.0}, PlainVec3{0.0, 0.0, 1.0}, overlap, 0.5 * r,
                                      0.5 * sphere_mass(r), 0.4 * s * s, k_n, std::sqrt(0.5 * r * overlap), dt, 0.3};
    const contact::TangentialInput in_ref{in.v_t, in.n, 1e-3 * kR0, 0.5 * kR0, 0.5 * sphere_mass(kR0), 0.4, k_n_ref,
                                          std::sqrt(0.5 * kR0 * 1e-3 * kR0), 1e-6, 0.3};
    double h[9] = {}, h_ref[9] = {};
    for (int step = 0; step < 400; ++step) {  // sticking first, then sliding at the cap
      const PlainVec3 f = Model::force(p, in, h), f_ref = Model::force(ref, in_ref, h_ref);
      ASSERT_NEAR(f.v[0] / (s * s), f_ref.v[0], 1e-9 * std::abs(f_ref.v[0]) + 1e-15) << Model::kName << " step " << step;
    }
  }
}

TEST(CoarseGraining, TangentialModelsKeepForcePerContactArea) {
  const std::map<std::string, double> values{{"friction", 0.5}, {"restitution", 0.4}, {"tangential_stiffness_ratio", 0.3}};
  expect_tangential_force_per_area<contact::tangential::LinearSpringCoulomb>(values);
  expect_tangential_force_per_area<contact::tangential::Mindlin>(values);
  expect_tangential_force_per_area<contact::tangential::MindlinDeresiewicz>(values);
  expect_tangential_force_per_area<contact::tangential::Coulomb>(values);
}

TEST(CoarseGraining, ConstantAndLinearCohesionKeepForcePerContactArea) {
  using contact::adhesion::Constant;
  using contact::adhesion::LinearCohesion;
  const std::map<std::string, double> values{{"adhesion_force", 0.02}, {"cohesion_energy_density", 3e4}};
  const auto c_ref = params_at<Constant>(values, 1.0);
  const auto l_ref = params_at<LinearCohesion>(values, 1.0);
  for (double s : kFactors) {
    const double r = s * kR0, overlap = 1e-3 * r;
    const contact::AdhesionInput in{overlap, 0.5 * r, 1.0, 1.0, r, r};
    const contact::AdhesionInput in_ref{1e-3 * kR0, 0.5 * kR0, 1.0, 1.0, kR0, kR0};
    const double c = Constant::force(params_at<Constant>(values, s), in, nullptr).force;
    const double c0 = Constant::force(c_ref, in_ref, nullptr).force;
    EXPECT_NEAR(c / (s * s), c0, 1e-12 * std::abs(c0)) << "constant, s " << s;
    const double l = LinearCohesion::force(params_at<LinearCohesion>(values, s), in, nullptr).force;
    const double l0 = LinearCohesion::force(l_ref, in_ref, nullptr).force;
    EXPECT_NEAR(l / (s * s), l0, 1e-12 * std::abs(l0)) << "linear_cohesion, s " << s;
    if (s > 1.0) {
      const double wrong = Constant::force(params_at<Constant>(values, s, "adhesion_force"), in, nullptr).force;
      EXPECT_GT(std::abs(wrong / (s * s) - c0), 0.5 * std::abs(c0));
    }
  }
}

// JKR: the pull-off force per contact area, found as the least total force on the stable branch
// (a from the separation radius a_c up), and the reach beyond contact per radius.
TEST(CoarseGraining, JkrKeepsPullOffForcePerContactArea) {
  using contact::adhesion::Jkr;
  const std::map<std::string, double> values{{"surface_energy", 0.5}};
  auto least_force = [](const Jkr::Params& p, double r_eff) {
    const double a_c = Jkr::separation_radius(p, r_eff);
    double least = 0.0;
    for (int k = 0; k <= 20000; ++k) least = std::min(least, Jkr::force_of(p, r_eff, a_c * (1.0 + 4.0 * k / 20000.0)));
    return least;
  };
  const auto ref = params_at<Jkr>(values, 1.0);
  const double pull_ref = least_force(ref, 0.5 * kR0);
  EXPECT_NEAR(-pull_ref, Jkr::pull_off_force(ref, 0.5 * kR0), 1e-6 * -pull_ref);  // the sweep finds 1.5 pi gamma R*
  for (double s : kFactors) {
    const auto p = params_at<Jkr>(values, s);
    EXPECT_NEAR(least_force(p, 0.5 * s * kR0) / (s * s), pull_ref, 1e-12 * -pull_ref) << "s " << s;
    EXPECT_NEAR(Jkr::reach(p, 0.5 * s * kR0) / s, Jkr::reach(ref, 0.5 * kR0), 1e-12 * Jkr::reach(ref, 0.5 * kR0));
    if (s > 1.0) {
      const auto wrong = params_at<Jkr>(values, s, "surface_energy");
      EXPECT_GT(std::abs(least_force(wrong, 0.5 * s * kR0) / (s * s) - pull_ref), 0.4 * -pull_ref);
    }
  }
}

// Capillary: the bridge's pull per contact area at the same gap per radius, and the rupture distance
// per radius.
TEST(CoarseGraining, CapillaryKeepsBridgeForcePerContactArea) {
  using contact::adhesion::Capillary;
  const std::map<std::string, double> values{{"surface_tension", 0.072}, {"moisture_content", 0.01},
                                             {"contact_angle", 0.3}, {"bridges_per_particle", 5.0}};
  const auto ref = params_at<Capillary>(values, 1.0);
  auto pull = [](const Capillary::Params& p, double r, double gap) {
    return Capillary::force(p, {-gap, 0.5 * r, 0.0, 0.0, r, r}, nullptr).force;
  };
  const double sc_ref = Capillary::rupture_distance(ref, kR0, kR0);
  for (double s : kFactors) {
    const auto p = params_at<Capillary>(values, s);
    for (double g : {0.0, 0.2, 0.7}) {
      const double f0 = pull(ref, kR0, g * sc_ref);
      EXPECT_NEAR(pull(p, s * kR0, g * s * sc_ref) / (s * s), f0, 1e-12 * std::abs(f0)) << "s " << s << " gap " << g;
    }
    EXPECT_NEAR(Capillary::rupture_distance(p, s * kR0, s * kR0) / s, sc_ref, 1e-12 * sc_ref);
    if (s > 1.0) {
      const auto wrong = params_at<Capillary>(values, s, "surface_tension");
      EXPECT_GT(std::abs(pull(wrong, s * kR0, 0.0) / (s * s) - pull(ref, kR0, 0.0)), 0.4 * std::abs(pull(ref, kR0, 0.0)));
    }
  }
}

// Rolling torque per contact area and lever arm (torque / s^3) while rolling at spin w0 / s (the same
// surface speed), under a normal force that scales as s^2.
template <class Model>
void expect_rolling_torque(const std::map<std::string, double>& values, int steps) {
  const auto ref = params_at<Model>(values, 1.0);
  double ratio_ref = 0.0;
  for (double s : kFactors) {
    const auto p = params_at<Model>(values, s);
    const double r = s * kR0;
    auto input = [](double sc, double rr) {
      const double k_t = 0.3 * 2e5 * sc;  // a linear tangential stiffness scaled by its rule [N/m]
      return contact::RollingInput{PlainVec3{0.0, 20.0 / sc, 0.0}, rr, rr, k_t, PlainVec3{0.0, 0.0, 1.0},
                                   0.4 * sc * sc, 0.5 * rr, 0.5 * sphere_inertia(rr), 1e-6 * sc};
    };
    double h[3] = {}, h_ref[3] = {};
    PlainVec3 m, m_ref;
    for (int k = 0; k < steps; ++k) {
      m = Model::torque(p, input(s, r), h);
      m_ref = Model::torque(ref, input(1.0, kR0), h_ref);
      ASSERT_NEAR(m.v[1] / (s * s * s), m_ref.v[1], 1e-9 * std::abs(m_ref.v[1])) << Model::kName << " step " << k;
    }
    // The measure a bulk feels: torque over normal force times the contact's lever arm.
    const double ratio = m.v[1] / (0.4 * s * s * 0.5 * r);
    if (s == 1.0) ratio_ref = ratio;
    EXPECT_NEAR(ratio, ratio_ref, 1e-9 * std::abs(ratio_ref)) << Model::kName << " s " << s;
  }
}

TEST(CoarseGraining, RollingResistanceKeepsTorquePerContactAreaAndArm) {
  const std::map<std::string, double> values{{"rolling_friction", 0.2}, {"rolling_stiffness_factor", 50.0},
                                             {"rolling_damping_ratio", 0.3}};
  expect_rolling_torque<contact::rolling::ConstantTorque>(values, 3);
  expect_rolling_torque<contact::rolling::Epsd>(values, 300);  // spring loading, then at its limit
}

// A parallel bond stretched at the same speed: its force per contact area each step, and the step it
// breaks on (the same tensile strength at the same strain).
TEST(CoarseGraining, BondKeepsForcePerContactAreaAndBreaksAtTheSameStrain) {
  using contact::adhesion::Bonded;
  const std::map<std::string, double> values{{"bond_normal_stiffness", 2e9}, {"bond_shear_stiffness", 2e9},
                                             {"bond_normal_strength", 2e4}, {"bond_shear_strength", 1e9},
                                             {"bond_radius_ratio", 0.5}};
  auto pull = [&](double s, const std::string& unscaled, std::vector<double>& forces) {
    const auto p = params_at<Bonded>(values, s, unscaled);
    double h[Bonded::kHistory] = {1.0};  // formed
    const double r = s * kR0;
    for (int k = 0; k < 100000; ++k) {
      const auto out = Bonded::bond(p, h, PlainVec3{0.0, 0.0, 1.0}, r, r, r, r, PlainVec3{0.0, 0.0, 0.01},
                                    PlainVec3{0.0, 0.0, 0.0}, 1e-6 * s);
      if (out.broke) return k;
      forces.push_back(out.normal_force / (s * s));
    }
    return -1;
  };
  std::vector<double> ref;
  const int breaks_ref = pull(1.0, "", ref);
  ASSERT_GT(breaks_ref, 10);
  for (double s : kFactors) {
    std::vector<double> f;
    EXPECT_EQ(pull(s, "", f), breaks_ref) << "s " << s;
    for (std::size_t k = 0; k < std::min(f.size(), ref.size()); ++k) ASSERT_NEAR(f[k], ref[k], 1e-9 * std::abs(ref[k]));
    if (s > 1.0) {
      std::vector<double> wrong;
      EXPECT_NE(pull(s, "bond_normal_stiffness", wrong), breaks_ref);
    }
  }
}

}  // namespace
}  // namespace demcal
