#pragma once
// Shapes shared by the geometry tests.
#include <array>
#include <utility>
#include <vector>

#include "bench/hard_cases/systems.hpp"
#include "kernel/common/vec.hpp"

namespace demcal::geometry::test_shapes {

// Cube [lo, lo + size]^3, each face split into n x n quads of two triangles, wound outwards.
inline std::vector<std::array<Vec3, 3>> cube_soup(int n, const Vec3& lo, double size) {
  return hard_cases::box_soup(lo, lo + Vec3::Constant(size), n);
}

}  // namespace demcal::geometry::test_shapes
