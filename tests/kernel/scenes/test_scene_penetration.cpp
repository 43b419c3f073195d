// The cone penetrometer on a tiny bed (about 1700 spheres of 6 mm around a 20.27 mm cone): no force
// before the apex reaches the bed, force growing with depth, and a heavier bed resisting more.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "kernel/geometry/triangle_mesh.hpp"
#include "kernel/scenes/penetration.hpp"
#include "kernel/scenes/scene_table.hpp"
#include "tests/kernel/scenes/scene_test_support.hpp"

namespace demcal {
namespace {

namespace fs = std::filesystem;

const double kDiameter = 0.006;  // mean particle diameter [m]

nlohmann::json penetration_scene(double density, const std::string& csv) {
  nlohmann::json scene = {
      {"test", "penetration"},
      {"materials", {{"soil", {{"density", density}, {"young", 5e6}, {"poisson", 0.3}}},
                     {"steel", {{"density", 7800}, {"young", 2e11}, {"poisson", 0.3}}}}},
      {"interactions", {{{"between", {"soil", "soil"}}, {"restitution", 0.3}, {"friction", 0.5}, {"rolling_friction", 0.1}},
                        {{"between", {"soil", "steel"}}, {"restitution", 0.3}, {"friction", 0.3}, {"rolling_friction", 0.05}}}},
      {"model", {{"rolling", "constant_torque"}}},
      {"particles", {{"material", "soil"}, {"radius_range", {0.0027, 0.0033}}}},
      {"cone", {{"material", "steel"}}},
      {"container", {{"diameter", 0.07}}},
      {"max_depth", 0.01},
      {"speed", 0.1},
      {"seed", 3},
      {"cache", false}};
  if (!csv.empty()) scene["output"] = {{"csv", csv}};
  return scene;
}

class Penetration : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    csv_path = (fs::path(DEMCAL_BINARY_DIR) / "test-penetration.csv").string();
    light = run_scene_file(penetration_scene(2600.0, csv_path), "light.json");
    heavy = run_scene_file(penetration_scene(5200.0, ""), "heavy.json");
  }
  static inline nlohmann::json light, heavy;
  static inline std::string csv_path;
};

TEST_F(Penetration, NoForceBeforeContactThenGrowingWithDepth) {
  ASSERT_EQ(light["status"], "complete") << light.dump(1);
  testing::expect_declared_measurements(penetration_scene(2600.0, ""), light);
  const auto& points = light["curve"]["points"];
  ASSERT_GT(points.size(), 20u);
  // The same curve as arrays for campaigns to store (base depth, force).
  const auto& series = light["series"]["force_depth"];
  ASSERT_EQ(series["force_z"].size(), points.size());
  EXPECT_EQ(series["base_depth"][5].get<double>(), points[5][1].get<double>());
  EXPECT_EQ(series["force_z"].back().get<double>(), points.back()[2].get<double>());
  // Above the bed (apex more than a diameter over the mean surface, and the start is clear of every
  // sphere) there is nothing to push against.
  int above = 0;
  for (const auto& p : points)
    if (p[0].get<double>() < -0.5 * kDiameter) {
      EXPECT_EQ(p[2].get<double>(), 0.0) << p.dump();
      ++above;
    }
  EXPECT_GE(above, 1);
  // In the bed, the mean force over each quarter of the apex's travel exceeds the one before.
  const double last = points.back()[0].get<double>();
  double sum[4] = {0, 0, 0, 0};
  int n[4] = {0, 0, 0, 0};
  for (const auto& p : points) {
    const double depth = p[0].get<double>();
    if (depth <= 0.0) continue;
    const int q = std::min(3, int(4.0 * depth / last));
    sum[q] += p[2].get<double>();
    ++n[q];
  }
  for (int q = 0; q < 4; ++q) ASSERT_GT(n[q], 0) << q;
  for (int q = 1; q < 4; ++q) EXPECT_GT(sum[q] / n[q], sum[q - 1] / n[q - 1]) << q;
  const auto& m = light["measurements"];
  EXPECT_GT(m["cone_index_kPa"].get<double>(), 0.0);
  EXPECT_GE(m["max_force"].get<double>(), m["cone_index_kPa"].get<double>() * 1000.0 * m["base_area"].get<double>());
  // The CSV holds the same curve: a header and one row per point.
  std::ifstream csv(csv_path);
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, int(points.size()) + 1);
}

TEST_F(Penetration, HeavierBedGivesHigherConeIndex) {
  ASSERT_EQ(heavy["status"], "complete") << heavy.dump(1);
  ASSERT_EQ(light["status"], "complete");
  // Doubling the grain density doubles the bulk density and, in a frictional bed, roughly the
  // stresses the cone meets.
  EXPECT_GT(heavy["measurements"]["bulk_density"].get<double>(), 1.8 * light["measurements"]["bulk_density"].get<double>());
  EXPECT_GT(heavy["measurements"]["cone_index_kPa"].get<double>(), 1.4 * light["measurements"]["cone_index_kPa"].get<double>());
}

TEST(PenetrometerMesh, ThirtyDegreeConeOfGivenBase) {
  const auto mesh = cone_penetrometer_mesh(0.02027, 0.01588, 0.05);
  const double length = 0.010135 / std::tan(15.0 * M_PI / 180.0);
  EXPECT_NEAR(mesh.bbox_min.z(), 0.0, 1e-12);
  EXPECT_NEAR(mesh.bbox_max.z(), length + 0.05, 1e-12);
  EXPECT_NEAR(mesh.bbox_max.x(), 0.010135, 1e-12);
  // Closed surface: every edge is shared by exactly two triangles; the flank faces out and down.
  for (size_t e = 0; e < mesh.edges.size(); ++e) EXPECT_EQ(mesh.triangles_of_edge(int(e)).size(), 2u);
  // A flank facet is a chord of the cone: its plane lies R cos(pi / 32) from the axis at the base.
  const Vec3 n = mesh.face_normals[0];
  const double half = std::atan(0.010135 * std::cos(M_PI / 32) / length);
  EXPECT_NEAR(n.z(), -std::sin(half), 1e-9);
  EXPECT_NEAR(n.x(), std::cos(half) * std::cos(M_PI / 32), 1e-9);
}

}  // namespace
}  // namespace demcal
