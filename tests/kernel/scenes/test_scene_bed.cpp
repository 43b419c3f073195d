// Bed preparation: deterministic by seed, cached on disk and reused bit for bit, and any parameter
// that shapes the bed changes the cache key; size fractions split the mass as stated; clump beds settle
// and cache like sphere beds; a compaction lid raises the bulk density; bad particle specs are named; a
// bed filled to a height settles to that height whatever its friction; clumps are inserted without
// overlap into a dense column and seed 000's clumps pour at the seed's own size under the default
// overlap limit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "kernel/json/json_reader.hpp"

#include "kernel/scenes/bed.hpp"
#include "kernel/scenes/bed_bodies.hpp"
#include "kernel/scenes/scene_parts.hpp"
#include "tests/kernel/kernel_test_support.hpp"
#include "kernel/contact/models.hpp"

namespace demcal {
namespace {

namespace fs = std::filesystem;

const Material kSoil{"soil", 2600.0, 5e6, 0.3};

System box_base(double friction) {
  Interaction in;
  in.set(contact::param::restitution, 0.3);
  in.set(contact::param::friction, friction);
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
  // That reuse came from this process's layer; a file another process wrote (here: a copy in another
  // folder) is read from disk, with the same bed.
  const std::string other = fresh_dir("identical_copy");
  fs::create_directories(other);
  fs::copy_file(first.cache_file, fs::path(other) / fs::path(first.cache_file).filename());
  const Bed third = prepare_bed(base, spec(other));
  EXPECT_TRUE(third.from_cache);
  expect_same_spheres(first.system, third.system);
  EXPECT_EQ(third.metrics.porosity, first.metrics.porosity);
  // The process keeps a bed only while its file is there: without it the bed is prepared again.
  fs::remove(first.cache_file);
  const Bed fourth = prepare_bed(base, spec(dir));
  EXPECT_FALSE(fourth.from_cache);
  EXPECT_GT(fourth.settle_steps, 0);
  expect_same_spheres(first.system, fourth.system);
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

TEST(Bed, SizeFractionsSplitTheMassAsStated) {
  // Insertion only (no settling): 2000 bodies, 30 % of the mass in r = 2 mm and 70 % in r = 4 mm, so by
  // number p_small = (0.3/8) / (0.3/8 + 0.7/64) = 0.774. The sampled mass fraction of the small size has
  // a binomial spread of about 0.012 at this count; 0.04 is over three of those.
  BedSpec b = spec("");
  b.particles.sizes = {{0.002, 0.002, 0.3}, {0.004, 0.004, 0.7}};
  b.particles.r_lo = 0.002;
  b.particles.r_hi = 0.004;
  b.particles.count = 2000;
  b.region.hi = Vec3(0.2, 0.2, 1.0);
  const auto templates = body_templates(b.particles);
  const std::vector<BedBody> bodies = insert_bodies(b, templates);
  ASSERT_EQ(bodies.size(), 2000u);
  double small = 0.0, total = 0.0;
  for (const BedBody& body : bodies) {
    const double m = std::pow(body.radius, 3);
    total += m;
    if (body.radius < 0.003) small += m;
  }
  EXPECT_NEAR(small / total, 0.3, 0.04);
  // Number-weighted mean diameter: 2 (0.774 x 2 mm + 0.226 x 4 mm) = 4.90 mm.
  const double p_small = (0.3 / 8.0) / (0.3 / 8.0 + 0.7 / 64.0);
  EXPECT_NEAR(b.particles.mean_diameter(), 2.0 * (p_small * 0.002 + (1.0 - p_small) * 0.004), 1e-12);
}

TEST(Bed, ClumpBedSettlesAndIsCachedBitForBit) {
  const std::string dir = fresh_dir("clumps");
  const System base = box_base(0.5);
  BedSpec b = spec(dir);
  b.particles.r_lo = b.particles.r_hi = 0.003;
  b.particles.shapes = {{"chain4", 1.0}, {"triangle3", 1.0}, {"sphere", 1.0}};
  b.particles.count = 60;
  const Bed first = prepare_bed(base, b);
  ASSERT_TRUE(first.status.stable) << first.status.reason;
  EXPECT_TRUE(first.settled);
  EXPECT_EQ(first.metrics.bodies, 60);
  EXPECT_GT(first.system.clumps.size(), 25);  // about 40 of the 60 are clumps
  EXPECT_GT(first.metrics.particles, 60 + 2 * first.system.clumps.size() - 1);
  // Solid volume counts overlapping members once: porosity stays a physical packing value.
  EXPECT_GT(first.metrics.porosity, 0.3);
  EXPECT_LT(first.metrics.porosity, 0.75);
  for (int i = 0; i < first.system.particles.size(); ++i) EXPECT_GT(first.system.particles.position(2, i), 0.0);
  const Bed second = prepare_bed(base, b);
  EXPECT_TRUE(second.from_cache);
  expect_same_spheres(first.system, second.system);
  ASSERT_EQ(second.system.clumps.size(), first.system.clumps.size());
  for (int c = 0; c < first.system.clumps.size(); ++c) {
    EXPECT_EQ(second.system.clumps.position[c], first.system.clumps.position[c]);
    EXPECT_EQ(second.system.clumps.orientation[c].coeffs(), first.system.clumps.orientation[c].coeffs());
  }
  BedSpec other = b;
  other.particles.shapes = {{"chain4", 1.0}};
  EXPECT_NE(bed_key(base, other), first.key);
}

TEST(Bed, CompactionLidRaisesTheBulkDensity) {
  const System base = box_base(0.3);
  const Bed loose = prepare_bed(base, spec(""));
  ASSERT_TRUE(loose.settled);
  // A target 5 % above the loose bed: reachable for soft (5 MPa) spheres at this friction.
  BedSpec pressed = spec("");
  pressed.compaction.bulk_density = 1.05 * loose.metrics.bulk_density;
  pressed.compaction.speed = 0.05;
  pressed.compaction.max_pressure = 1e6;
  const Bed dense = prepare_bed(base, pressed);
  ASSERT_TRUE(dense.status.stable) << dense.status.reason;
  EXPECT_TRUE(dense.compaction.done);
  EXPECT_TRUE(dense.compaction.target_reached);
  EXPECT_GE(dense.compaction.lid_density, pressed.compaction.bulk_density);
  EXPECT_TRUE(dense.settled);
  // After the lid is lifted the bed springs back a little but stays denser than it was poured.
  EXPECT_GT(dense.metrics.bulk_density, 1.01 * loose.metrics.bulk_density);
  EXPECT_NE(bed_key(base, pressed), loose.key);

  // A solid-density target cannot be reached: the lid stops at its pressure cap, and the run stays stable.
  BedSpec impossible = spec("");
  impossible.compaction.bulk_density = 2600.0;
  impossible.compaction.max_pressure = 2e3;
  const Bed capped = prepare_bed(base, impossible);
  ASSERT_TRUE(capped.status.stable) << capped.status.reason;
  EXPECT_FALSE(capped.compaction.target_reached);
  EXPECT_GE(capped.compaction.lid_pressure, 2e3);
}

// A bed filled to a height stands at that height once settled, however loosely its friction lets it
// pack: the first pour alone (sized at a solid fraction of 0.6) stood 18-36 % too high. One test per
// friction, so each stays a few seconds.
void expect_fill_height_reached(double friction) {
  const System base = box_base(friction);
  BedSpec b = spec("");
  b.particles.count = 0;
  b.particles.fill_height = 0.05;
  const Bed bed = prepare_bed(base, b);
  ASSERT_TRUE(bed.status.stable) << bed.status.reason;
  EXPECT_TRUE(bed.settled);
  // The preparation stops once within half a mean diameter (8 mm spheres), and only then.
  const double d = b.particles.mean_diameter();
  EXPECT_NEAR(bed.metrics.surface_height, 0.05, 0.5 * d) << "friction " << friction;
  EXPECT_GE(bed.strike_offs + bed.top_ups, 1) << "the first pour alone should miss the height";
}

TEST(Bed, FillHeightIsReachedAtLowFriction) { expect_fill_height_reached(0.3); }
TEST(Bed, FillHeightIsReachedAtHighFriction) { expect_fill_height_reached(0.9); }

TEST(Bed, ClumpsAreInsertedWithoutOverlapIntoADenseColumn) {
  BedSpec b = spec("");
  b.particles.r_lo = b.particles.r_hi = 0.003;
  b.particles.shapes = {{"chain4", 1.0}, {"triangle3", 1.0}, {"sphere", 1.0}};
  b.particles.count = 400;
  const auto templates = body_templates(b.particles);
  const std::vector<BedBody> bodies = insert_bodies(b, templates);
  ASSERT_EQ(bodies.size(), 400u);
  System s = with_bodies(box_base(0.5), b, templates, bodies);
  const ParticleStore& P = s.particles;
  double top = 0.0, volume = 0.0;
  for (int i = 0; i < P.size(); ++i) {
    // Inside the box, members of different bodies at least 5 % of their radius sum apart.
    EXPECT_GE(P.position(0, i) - P.radius[i], -1e-12);
    EXPECT_LE(P.position(0, i) + P.radius[i], 0.06 + 1e-12);
    EXPECT_GE(P.position(2, i) - P.radius[i], -1e-12);
    top = std::max(top, P.position(2, i) + P.radius[i]);
    for (int j = i + 1; j < P.size(); ++j) {
      if (P.body[i] >= 0 && P.body[i] == P.body[j]) continue;
      EXPECT_GE((P.position.col(i) - P.position.col(j)).norm(), 1.05 * (P.radius[i] + P.radius[j]) - 1e-12);
    }
  }
  for (const BedBody& body : bodies)
    volume += (body.shape < 0 ? 4.0 / 3.0 * M_PI : templates[body.shape].unit_volume) * std::pow(body.radius, 3);
  // A lattice of cells sized by the chain's bounding sphere held this mix at 4 % solid: the column was
  // 17 times the settled bed. Random sequential insertion reaches several times that.
  EXPECT_GT(volume / (0.06 * 0.06 * top), 0.12);
}

// Seed 000's soil at the seed's own size (1 mm spheres, E = 30 MPa, 2600 kg/m^3, friction 0.5,
// rolling resistance 0.9, k_t/k_n 0.8) in its three shapes, one third each, poured into a small box
// under the default watchdog (overlap limit 0.25 of the smaller radius).
TEST(Bed, SeedClumpsPourAtTheirOwnSizeUnderTheDefaultOverlapLimit) {
  const Material soil{"soil", 2600.0, 30e6, 0.3};
  Interaction in;
  in.set(contact::param::restitution, 0.3);
  in.set(contact::param::friction, 0.5);
  in.set(contact::param::rolling_friction, 0.9);
  in.set(contact::param::tangential_stiffness_ratio, 0.8);
  System base = testing::one_material_system(soil, in, contact::combination<contact::normal::Hertz, contact::tangential::Mindlin, contact::adhesion::None,
                                                                                contact::rolling::ConstantTorque>(), Vec3(0, 0, -9.81));
  const double w = 0.01;  // [m], 10 diameters
  base.walls.push_back(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ(), 0));
  base.walls.push_back(plane_wall("x_low", Vec3::Zero(), Vec3::UnitX(), 0));
  base.walls.push_back(plane_wall("x_high", Vec3(w, 0, 0), -Vec3::UnitX(), 0));
  base.walls.push_back(plane_wall("y_low", Vec3::Zero(), Vec3::UnitY(), 0));
  base.walls.push_back(plane_wall("y_high", Vec3(0, w, 0), -Vec3::UnitY(), 0));
  base.particles.add_sphere(Vec3(0.5 * w, 0.5 * w, 0.05), Vec3::Zero(), Vec3::Zero(), 0.0005, 2600.0, 0, false);
  testing::set_step(base, 0.2);
  base.particles = ParticleStore{};
  ASSERT_EQ(base.settings.watchdog.max_overlap_fraction, 0.25);
  BedSpec b;
  b.particles.r_lo = b.particles.r_hi = 0.0005;
  b.particles.shapes = {{"sphere", 1.0}, {"triangle3", 1.0}, {"chain4", 1.0}};
  b.particles.fill_height = 0.004;
  b.region.lo = Vec3::Zero();
  b.region.hi = Vec3(w, w, 0.1);
  b.seed = 1;
  b.cache_dir = "";
  const Bed bed = prepare_bed(base, b);
  ASSERT_TRUE(bed.status.stable) << bed.status.reason;
  EXPECT_TRUE(bed.settled);
  EXPECT_GT(bed.system.clumps.size(), 20);
  EXPECT_LT(bed.peak_overlap_fraction, 0.25);
  EXPECT_NEAR(bed.metrics.surface_height, 0.004, 0.5 * b.particles.mean_diameter());
  std::cout << "seed 000 clumps at 1 mm: " << bed.metrics.bodies << " bodies, peak overlap "
            << bed.peak_overlap_fraction << " of the smaller radius, " << bed.settle_steps << " steps\n";
}

std::string bed_spec_errors(const std::string& text) {
  MaterialTable table;
  table.add_material(kSoil);
  JsonReader r("bed.json");
  read_bed_spec(r, nlohmann::json::parse(text), table);
  try {
    r.throw_if_errors();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Bed, BadParticleSpecsAreNamed) {
  EXPECT_NE(bed_spec_errors(R"({"particles": {"radius": 0.002, "shape": "cube", "count": 5}})")
                .find("bed.json: /particles/shape: unknown shape 'cube'; known: sphere, single, triangle3, chain4"),
            std::string::npos);
  EXPECT_NE(bed_spec_errors(R"({"particles": {"fractions": [{"radius": 0.002, "mass_fraction": -1}], "count": 5}})")
                .find("bed.json: /particles/fractions/0/mass_fraction"),
            std::string::npos);
  EXPECT_NE(bed_spec_errors(R"({"particles": {"radius": 0.002, "radius_range": [0.001, 0.002], "count": 5}})")
                .find("bed.json: /particles: give one of 'radius'"),
            std::string::npos);
  EXPECT_NE(bed_spec_errors(R"({"particles": {"radius": 0.002, "count": 5}, "compact": {"speed": 0.1}})")
                .find("bed.json: /compact: expected 'bulk_density'"),
            std::string::npos);
  EXPECT_EQ(bed_spec_errors(R"({"particles": {"fractions": [{"radius": 0.002, "mass_fraction": 0.4},
                                {"radius_range": [0.003, 0.004], "mass_fraction": 0.6}],
                                "shapes": [{"shape": "chain4", "fraction": 1}], "count": 5},
                                "compact": {"bulk_density": 1500}})"),
            "");
}

}  // namespace
}  // namespace demcal
