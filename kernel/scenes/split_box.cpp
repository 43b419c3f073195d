#include "kernel/scenes/split_box.hpp"

#include <array>
#include <vector>

namespace demcal {

namespace {

using Soup = std::vector<std::array<Vec3, 3>>;

// The rectangle a b c d (in order around it) as two triangles.
void quad(Soup& soup, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  soup.push_back({a, b, c});
  soup.push_back({a, c, d});
}

std::shared_ptr<const geometry::TriangleMesh> mesh(const Soup& s) {
  return std::make_shared<const geometry::TriangleMesh>(geometry::TriangleMesh::from_triangles(s));
}

// Side faces of one half over z in [z0, z1]: the ends at x = 0 and x = L, the sides y = 0 and y = L
// spanning x in [x_lo, x_hi].
std::shared_ptr<const geometry::TriangleMesh> sides(double L, double z0, double z1, double x_lo, double x_hi) {
  Soup s;
  quad(s, Vec3(0, 0, z0), Vec3(0, L, z0), Vec3(0, L, z1), Vec3(0, 0, z1));
  quad(s, Vec3(L, 0, z0), Vec3(L, 0, z1), Vec3(L, L, z1), Vec3(L, L, z0));
  quad(s, Vec3(x_lo, 0, z0), Vec3(x_lo, 0, z1), Vec3(x_hi, 0, z1), Vec3(x_hi, 0, z0));
  quad(s, Vec3(x_lo, L, z0), Vec3(x_hi, L, z0), Vec3(x_hi, L, z1), Vec3(x_lo, L, z1));
  return mesh(s);
}

// The horizontal flange at z over x in [x_lo, x_hi], y in [0, L].
std::shared_ptr<const geometry::TriangleMesh> flange(double L, double z, double x_lo, double x_hi) {
  Soup s;
  quad(s, Vec3(x_lo, 0, z), Vec3(x_hi, 0, z), Vec3(x_hi, L, z), Vec3(x_lo, L, z));
  return mesh(s);
}

}  // namespace

SplitBoxMeshes split_box_meshes(double L, double z_s, double z_top, double reach, double floor_z) {
  SplitBoxMeshes m;
  m.lower = sides(L, floor_z, z_s, 0.0, L + reach);
  m.lower_flange = flange(L, z_s, L, L + reach);
  m.upper = sides(L, z_s, z_top, -reach, L);
  m.upper_flange = flange(L, z_s, -reach, 0.0);
  return m;
}

std::shared_ptr<const geometry::TriangleMesh> interface_box_mesh(double L, double z_top, double floor_z) {
  return sides(L, floor_z, z_top, 0.0, L);
}

}  // namespace demcal
