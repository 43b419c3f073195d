#pragma once
// Shapes shared by the geometry tests.
#include <array>
#include <utility>
#include <vector>

#include "kernel/common/vec.hpp"

namespace demcal::geometry::test_shapes {

// Cube [lo, lo + size]^3, each face split into n x n quads of two triangles, wound outwards.
inline std::vector<std::array<Vec3, 3>> cube_soup(int n, const Vec3& lo, double size) {
  std::vector<std::array<Vec3, 3>> soup;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Vec3 outward = Vec3::Zero();
      outward[axis] = side ? 1.0 : -1.0;
      auto corner = [&](int i, int j) {
        Vec3 p = lo;
        p[axis] += side * size;
        p[u] += static_cast<double>(i) / n * size;
        p[v] += static_cast<double>(j) / n * size;
        return p;
      };
      auto add = [&](const Vec3& a, Vec3 b, Vec3 c) {
        if ((b - a).cross(c - a).dot(outward) < 0.0) std::swap(b, c);
        soup.push_back({a, b, c});
      };
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          add(corner(i, j), corner(i + 1, j), corner(i + 1, j + 1));
          add(corner(i, j), corner(i + 1, j + 1), corner(i, j + 1));
        }
    }
  return soup;
}

}  // namespace demcal::geometry::test_shapes
