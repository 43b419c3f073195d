// Bed preparation: deterministic by seed, cached on disk and reused bit for bit, and any parameter
// that shapes the bed changes the cache key.
#include <gtest/gtest.h>

#include <filesystem>

#include "kernel/scenes/bed.hpp"
#include "kernel/scenes/scene_parts.hpp"
#include "kernel_test_support.hpp"

namespace demcal {
namespace {

namespace fs = std::filesystem;

const Material kSoil{"soil", 2600.0, 5e6, 0.3};

System box_base(double friction) {
  Interaction in;
  in.restitution = 0.3;
  in.friction = friction;
  System s = testing::one_material_system(kSoil, in, {}, Vec3(0, 0, -9.81));
  s.walls.push_back(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ(), 0));
  s.walls.push_back(plane_wall("x_low", Vec3::Zero(), Vec3::UnitX(), 0));
  s.walls.push_back(plane_wall("x_high", Vec3(0.06, 0, 0), -Vec3::UnitX(), 0));
  s.walls.push_back(plane_wall("y_low", Vec3::Zero(), Vec3::UnitY(), 0));
  s.walls.push_back(plane_wall("y_high", Vec3(0, 0.06, 0), -Vec3::UnitY(), 0));
  // The critical step is the Rayleigh time of the bed's smallest sphere: resolve it with one in place.
  s.particles.add_sphere(Vec3(0.03, 0.03, 0.5), Vec3::Zero(), Vec3::Zero(), 0.0035, 2600.0, 0, false);
  testing::set_step(s, 0.2);
  s.particles = ParticleStore{};
  return s;
}

BedSpec spec(const std::string& cache_dir, std::uint64_t seed = 5) {
  BedSpec b;
  b.particles.r_lo = 0.0035;
  b.particles.r_hi = 0.0045;
  b.particles.count = 150;
  b.region.lo = Vec3(0, 0, 0);
  b.region.hi = Vec3(0.06, 0.06, 0.2);
  b.seed = seed;
  b.cache_dir = cache_dir;
  return b;
}

std::string fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(DEMCAL_BINARY_DIR) / "test-cache" / name;
  fs::remove_all(dir);
  return dir.string();
}

void expect_same_spheres(const System& a, const System& b) {
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (int i = 0; i < a.particles.size(); ++i) {
    ASSERT_EQ(a.particles.position.col(i), b.particles.position.col(i)) << i;
    ASSERT_EQ(a.particles.radius[i], b.particles.radius[i]) << i;
  }
}

TEST(Bed, SameSeedSameBedAndItSettles) {
  const System base = box_base(0.5);
  const Bed a = prepare_bed(base, spec(""));
  const Bed b = prepare_bed(base, spec(""));
  ASSERT_TRUE(a.status.stable) << a.status.reason;
  EXPECT_TRUE(a.settled);
  EXPECT_FALSE(a.from_cache);
  expect_same_spheres(a.system, b.system);
  EXPECT_EQ(a.metrics.particles, 150);
  // Random packings of frictional spheres in a small box: porosity between dense (0.36) and very loose.
  EXPECT_GT(a.metrics.porosity, 0.33);
  EXPECT_LT(a.metrics.porosity, 0.55);
  EXPECT_NEAR(a.metrics.bulk_density, 2600.0 * (1.0 - a.metrics.porosity), 1e-9);
  // No sphere left overlapping another by more than a few percent of its radius once settled.
  const ParticleStore& P = a.system.particles;
  for (int i = 0; i < P.size(); ++i)
    for (int j = i + 1; j < P.size(); ++j)
      EXPECT_GT((P.position.col(i) - P.position.col(j)).norm(), 0.95 * (P.radius[i] + P.radius[j]));
  const Bed other_seed = prepare_bed(base, spec("", 6));
  EXPECT_NE(other_seed.system.particles.position, a.system.particles.position);
}

TEST(Bed, CacheReturnsIdenticalBed) {
  const std::string dir = fresh_dir("identical");
  const System base = box_base(0.5);
  const Bed first = prepare_bed(base, spec(dir));
  ASSERT_TRUE(first.settled);
  EXPECT_FALSE(first.from_cache);
  ASSERT_TRUE(fs::exists(first.cache_file));
  const Bed second = prepare_bed(base, spec(dir));
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(second.key, first.key);
  EXPECT_EQ(second.settle_steps, 0);
  expect_same_spheres(first.system, second.system);
  EXPECT_EQ(second.metrics.porosity, first.metrics.porosity);
}

TEST(Bed, ChangedParameterMissesCache) {
  const std::string dir = fresh_dir("miss");
  const System base = box_base(0.5);
  const Bed first = prepare_bed(base, spec(dir));
  const std::string key = first.key;
  // Every one of these shapes the bed, so each must get its own key.
  EXPECT_NE(bed_key(box_base(0.4), spec(dir)), key);
  EXPECT_NE(bed_key(base, spec(dir, 9)), key);
  BedSpec more = spec(dir);
  more.particles.count = 151;
  EXPECT_NE(bed_key(base, more), key);
  BedSpec looser = spec(dir);
  looser.settle.ke_fraction = 1e-3;
  EXPECT_NE(bed_key(base, looser), key);
  System finer = base;
  finer.settings.time_step *= 0.5;
  EXPECT_NE(bed_key(finer, spec(dir)), key);
  System wider = base;
  wider.walls[2].wall.point.x() = 0.07;
  EXPECT_NE(bed_key(wider, spec(dir)), key);
  // And a changed parameter really settles a new bed instead of reusing the stored one.
  const Bed changed = prepare_bed(box_base(0.4), spec(dir));
  EXPECT_FALSE(changed.from_cache);
  EXPECT_NE(changed.key, key);
  EXPECT_TRUE(prepare_bed(base, spec(dir)).from_cache);
}

}  // namespace
}  // namespace demcal
