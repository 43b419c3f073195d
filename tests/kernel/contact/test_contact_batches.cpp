// The contact loop handles particle pairs in batches (gather, laws over the batch, add up; see
// ContactLoop::Batch). Its bookkeeping is checked against the simplest path there is: every pair of a
// dense, moving, sheared cluster computed on its own, in a system of just those two spheres.
//  - Pair histories after the step are bit for bit those of the lone pairs: each contact's arithmetic
//    does not depend on its place in a batch or on the vector width the batch loop runs at.
//  - Particle forces and torques equal the sums of the lone pairs' to 1e-12 of the largest force:
//    the same terms, added in another order (a sum of ~10 doubles differs by a few ulps at most).
// On one thread and on two, where the second thread's contributions to the first one's particles go
// through the `foreign` queue.
#include <gtest/gtest.h>

#include <omp.h>

#include <random>

#include "tests/kernel/kernel_test_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {
namespace {

constexpr double kRadius = 0.005, kDensity = 2600.0;

// 13^3 spheres on a jittered lattice 2 % tighter than touching (so most neighbours overlap), with
// random velocities and spins, stepped a few times so that the friction and rolling histories are live.
System sheared_cluster(const contact::ModelChoice& model) {
  Interaction in;
  in.set(contact::param::restitution, 0.5);
  in.set(contact::param::friction, 0.4);
  in.set(contact::param::rolling_friction, 0.1);
  in.set(contact::param::rolling_stiffness_factor, 0.5);
  System s = testing::one_material_system({"grain", kDensity, 5e7, 0.3}, in, model);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.002 * kRadius, 0.002 * kRadius), speed(-0.05, 0.05);
  const double spacing = 1.98 * kRadius;
  for (int ix = 0; ix < 13; ++ix)
    for (int iy = 0; iy < 13; ++iy)
      for (int iz = 0; iz < 13; ++iz) {
        const Vec3 x(ix * spacing + jitter(rng), iy * spacing + jitter(rng), iz * spacing + jitter(rng));
        const Vec3 v(speed(rng), speed(rng), speed(rng)), w(speed(rng) / kRadius, speed(rng) / kRadius, 0.0);
        s.particles.add_sphere(x, v, w, kRadius, kDensity, 0, false);
      }
  testing::set_step(s, 0.1);
  Simulation sim(std::move(s));
  sim.keep_pair_forces(true);  // read after each step
  sim.run(5);
  EXPECT_TRUE(sim.status().stable) << sim.status().reason;
  return sim.system();
}

// The system of particles i and j of `s` alone, with the pair list holding their pair k as it is in s.
System lone_pair(const System& s, int i, int j, int k) {
  System two;
  two.materials = s.materials;
  two.model = s.model;
  two.settings = s.settings;
  two.time = s.time;
  const ParticleStore& P = s.particles;
  for (int q : {i, j})
    two.particles.add_sphere(P.position.col(q), P.velocity.col(q), P.angular_velocity.col(q), P.radius[q], kDensity,
                             P.material[q], false);
  PairList& L = two.pairs;
  L.stride = s.pairs.stride;
  L.offsets = {0, 1, 1};
  L.neighbor = {1};
  L.history.assign(s.pairs.history.begin() + size_t(k) * L.stride, s.pairs.history.begin() + size_t(k + 1) * L.stride);
  L.touching = {s.pairs.touching[k]};
  L.normal_force = {s.pairs.normal_force[k]};
  L.overlap = {s.pairs.overlap[k]};
  return two;
}

void expect_batches_match_lone_pairs(const contact::ModelChoice& model, int threads) {
  const System before = sheared_cluster(model);
  System all = before;
  const int saved_threads = omp_get_max_threads();
  omp_set_num_threads(threads);
  contact::make_force_engine(all)->compute(all);
  omp_set_num_threads(saved_threads);

  const ParticleStore& P = before.particles;
  Eigen::Matrix3Xd force = Eigen::Matrix3Xd::Zero(3, P.size()), torque = force;
  int touching = 0, history_mismatches = 0;
  const int stride = before.pairs.stride;
  for (int i = 0; i < P.size(); ++i)
    for (int k = before.pairs.offsets[i]; k < before.pairs.offsets[i + 1]; ++k) {
      const int j = before.pairs.neighbor[k];
      System two = lone_pair(before, i, j, k);
      contact::make_force_engine(two)->compute(two);
      force.col(i) += two.particles.force.col(0);
      force.col(j) += two.particles.force.col(1);
      torque.col(i) += two.particles.torque.col(0);
      torque.col(j) += two.particles.torque.col(1);
      touching += two.pairs.touching[0];
      ASSERT_EQ(all.pairs.touching[k], two.pairs.touching[0]) << "pair " << k;
      EXPECT_EQ(all.pairs.normal_force[k], two.pairs.normal_force[0]) << "pair " << k;
      for (int q = 0; q < stride; ++q)
        history_mismatches += all.pairs.history[size_t(k) * stride + q] != two.pairs.history[q] ? 1 : 0;
    }
  EXPECT_GT(touching, 2 * P.size()) << "the cluster must be dense: many batches, rows split across them";
  EXPECT_EQ(history_mismatches, 0);
  const double f_scale = force.cwiseAbs().maxCoeff(), t_scale = torque.cwiseAbs().maxCoeff();
  EXPECT_LE((all.particles.force - force).cwiseAbs().maxCoeff(), 1e-12 * f_scale);
  EXPECT_LE((all.particles.torque - torque).cwiseAbs().maxCoeff(), 1e-12 * t_scale);
}

const contact::ModelChoice kHertzMindlinRolling = contact::combination<contact::normal::Hertz,
                                                                       contact::tangential::Mindlin,
                                                                       contact::adhesion::None,
                                                                       contact::rolling::ConstantTorque>();
const contact::ModelChoice kLinearEpsd = contact::combination<contact::normal::LinearSpringDashpot,
                                                              contact::tangential::LinearSpringCoulomb,
                                                              contact::adhesion::None, contact::rolling::Epsd>();

const contact::ModelChoice kHertzMindlinDeresiewicz = contact::combination<contact::normal::Hertz,
                                                                           contact::tangential::MindlinDeresiewicz,
                                                                           contact::adhesion::None,
                                                                           contact::rolling::ConstantTorque>();

TEST(ContactBatches, HertzMindlinRollingMatchesLonePairsOnOneThread) {
  expect_batches_match_lone_pairs(kHertzMindlinRolling, 1);
}
TEST(ContactBatches, HertzMindlinRollingMatchesLonePairsOnTwoThreads) {
  expect_batches_match_lone_pairs(kHertzMindlinRolling, 2);
}
TEST(ContactBatches, LinearEpsdMatchesLonePairs) { expect_batches_match_lone_pairs(kLinearEpsd, 2); }
// Mindlin-Deresiewicz's load history runs in the vector loop too (selects, not branches).
TEST(ContactBatches, MindlinDeresiewiczMatchesLonePairs) { expect_batches_match_lone_pairs(kHertzMindlinDeresiewicz, 2); }

}  // namespace
}  // namespace demcal
