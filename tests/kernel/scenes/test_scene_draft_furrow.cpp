// An open furrow beside the draft_force tool (draft_furrow.hpp): where it lies by default (a plow
// body's: one working width to the right of its cut, the scene's depth), what it refuses, and what it
// does to a run: the spheres in it are gone, the bed settles again, and a blade beside the open
// furrow draws less, because the soil it pushes has a free side.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "kernel/common/input_error.hpp"
#include "kernel/scenes/draft_force.hpp"
#include "kernel/scenes/scene_table.hpp"
#include "tests/kernel/scenes/scene_test_support.hpp"

namespace demcal {
namespace {

namespace fs = std::filesystem;

nlohmann::json plow_scene() {
  return {{"test", "draft_force"},
          {"materials", {{"soil", {{"density", 1400}, {"young", 1e7}, {"poisson", 0.3}}},
                         {"steel", {{"density", 7800}, {"young", 2e11}, {"poisson", 0.3}}}}},
          {"interactions", {{{"between", {"soil", "soil"}}, {"restitution", 0.3}, {"friction", 0.5}},
                            {{"between", {"soil", "steel"}}, {"restitution", 0.3}, {"friction", 0.4}}}},
          {"particles", {{"material", "soil"}, {"radius_range", {0.036, 0.044}}}},
          {"tool", {{"type", "plow_body"}, {"width", 0.35}, {"material", "steel"}}},
          {"depth", 0.27},
          {"furrow", true},
          {"cache", false}};
}

std::string read_error(const nlohmann::json& scene) {
  try {
    read_draft_force(scene, "plow.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DraftFurrow, APlowBodysFurrowIsTheSliceOfTheBodyAheadOfIt) {
  // The body cuts y in [-0.35, 0] (landside at y = 0, share wing tip at -width); the body ahead of it
  // on a multi-body plow cut the next 0.35 m to the right, to the same depth.
  const DraftForceScene sc = read_draft_force(plow_scene(), "plow.json");
  ASSERT_TRUE(sc.furrow.enabled);
  EXPECT_DOUBLE_EQ(sc.furrow.width, 0.35);
  EXPECT_DOUBLE_EQ(sc.furrow.depth, 0.27);
  EXPECT_DOUBLE_EQ(sc.furrow.y_hi, -0.35);
  EXPECT_DOUBLE_EQ(sc.furrow.y_lo, -0.70);
  // The default bin leaves the soil beyond the furrow that it leaves beyond a lone body's throw.
  EXPECT_GT(sc.furrow.y_lo, sc.bin.y_lo + 0.08);
  nlohmann::json s = plow_scene();
  s["furrow"] = {{"width", 0.2}, {"depth", 0.1}};
  const DraftForceScene narrow = read_draft_force(s, "plow.json");
  EXPECT_DOUBLE_EQ(narrow.furrow.y_lo, -0.55);
  EXPECT_DOUBLE_EQ(narrow.furrow.depth, 0.1);
  s["furrow"] = false;
  EXPECT_FALSE(read_draft_force(s, "plow.json").furrow.enabled);
}

TEST(DraftFurrow, RefusesAFurrowItCannotCutNamingThePath) {
  nlohmann::json s = plow_scene();
  s["furrow"] = 3;
  EXPECT_EQ(read_error(s), "plow.json: /furrow: expected true, false or {\"width\": m, \"depth\": m}");
  s["furrow"] = {{"width", 2.0}};
  EXPECT_NE(read_error(s).find("plow.json: /furrow/width: must leave a particle diameter to the bin's right wall: at most "),
            std::string::npos)
      << read_error(s);
  s["furrow"] = {{"depth", 5.0}};
  EXPECT_NE(read_error(s).find("plow.json: /furrow/depth: must leave a particle diameter of soil on the floor"), std::string::npos)
      << read_error(s);
  s["furrow"] = {{"wdth", 0.3}};
  EXPECT_EQ(read_error(s), "plow.json: /furrow/wdth: unknown key 'wdth'; known: width, depth");
  s = plow_scene();
  s["tool"] = {{"type", "wide_blade"}, {"material", "steel"}};
  s["depth"] = 0.1;
  EXPECT_EQ(read_error(s), "plow.json: /furrow: a wide blade spans the bin from wall to wall: there is no side for a furrow");
}

std::string cache_dir() {
  return (fs::path(DEMCAL_BINARY_DIR) / ("test-furrow-cache-" + std::to_string(getpid()))).string();
}

// The draft tests' tine in a bin widened to hold a furrow of 3 grains beside it.
nlohmann::json tine_scene(bool furrow) {
  nlohmann::json s = testing::small_tine_draft_scene(0.05, 1.5, cache_dir(), 0.16);
  if (furrow) s["furrow"] = {{"width", 0.04}};
  return s;
}

TEST(DraftFurrow, ABladeBesideAnOpenFurrowDrawsLess) {
  const nlohmann::json plain = run_scene_file(tine_scene(false), "tine.json");
  const nlohmann::json cut = run_scene_file(tine_scene(true), "tine.json");
  std::error_code ec;
  fs::remove_all(cache_dir(), ec);
  // The same cached bed, less the furrow's spheres, settled again with its clock back at the bed's.
  ASSERT_TRUE(cut.contains("furrow")) << cut.dump(1).substr(0, 1500);
  const int removed = cut["furrow"]["removed"].get<int>();
  EXPECT_GT(removed, 300);  // 0.04 x 0.62 x 0.05 m of a bed of 12 mm spheres at about 60 % solids
  EXPECT_TRUE(cut["furrow"]["settled"].get<bool>());
  EXPECT_GT(cut["furrow"]["settle_time"].get<double>(), 0.2);  // not judged before twice the fall time
  EXPECT_EQ(cut["cost"]["bed_particles"].get<int>(), plain["cost"]["bed_particles"].get<int>());
  EXPECT_DOUBLE_EQ(cut["measurements"]["travel"].get<double>(), plain["measurements"]["travel"].get<double>());
  // Seeds 5-7 measured 35 / 32 / 34 N beside solid soil and 21 / 20 / 22 N beside the furrow: the
  // passive wedge ahead of the blade loses its right flank. Bound: a fifth less, and more than three
  // standard errors of the difference (the two means' in quadrature; seed 5 gives four).
  const double rx = plain["measurements"]["Rx"]["mean"].get<double>(), rx_cut = cut["measurements"]["Rx"]["mean"].get<double>();
  const double se = std::hypot(plain["measurements"]["Rx"]["standard_error"].get<double>(),
                               cut["measurements"]["Rx"]["standard_error"].get<double>());
  EXPECT_LT(rx_cut, 0.8 * rx);
  EXPECT_GT(rx - rx_cut, 3.0 * se);
}

}  // namespace
}  // namespace demcal
