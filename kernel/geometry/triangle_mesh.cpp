#include "kernel/geometry/triangle_mesh.hpp"

#include <Eigen/Geometry>  // cross()
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace demcal::geometry {
namespace {

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};

struct CellKeyHash {
  std::size_t operator()(const CellKey& k) const noexcept {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ULL;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4FULL + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ULL + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

// Merges points closer than `tol` to an earlier kept point; returns the kept id of every input point.
// Hash cells are 4 tol wide, so the +-tol neighbourhood of a point usually lies in its own cell and
// never spans more than 2 cells per axis.
std::vector<int> weld(const std::vector<Vec3>& points, const Vec3& origin, double tol,
                      std::vector<Vec3>& kept) {
  const double cell = 4.0 * tol;
  auto cell_index = [&](double x, int axis) {
    return static_cast<std::int64_t>(std::floor((x - origin[axis]) / cell));
  };
  std::unordered_map<CellKey, int, CellKeyHash> head;  // cell -> last kept point in it
  std::vector<int> next;                               // kept point -> previous kept point in its cell
  head.reserve(points.size());
  std::vector<int> id_of(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    int found = -1;
    std::int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = cell_index(p[a] - tol, a);
      hi[a] = cell_index(p[a] + tol, a);
    }
    for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
          const auto it = head.find({x, y, z});
          if (it == head.end()) continue;
          for (int k = it->second; k >= 0; k = next[k])
            if ((kept[k] - p).norm() <= tol && (found < 0 || k < found)) found = k;
        }
    if (found < 0) {
      found = static_cast<int>(kept.size());
      kept.push_back(p);
      const CellKey key{cell_index(p[0], 0), cell_index(p[1], 1), cell_index(p[2], 2)};
      const auto [it, inserted] = head.try_emplace(key, found);
      next.push_back(inserted ? -1 : it->second);
      it->second = found;
    }
    id_of[i] = found;
  }
  return id_of;
}

// Fills compressed rows from (row, value) pairs; `for_each_pair` must yield them in the same order
// on both passes, and values ascending so that each row comes out ascending.
template <class ForEachPair>
void build_rows(std::size_t n_rows, ForEachPair for_each_pair, std::vector<int>& offsets,
                std::vector<int>& list) {
  offsets.assign(n_rows + 1, 0);
  for_each_pair([&](int row, int) { ++offsets[row + 1]; });
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  list.resize(offsets.back());
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for_each_pair([&](int row, int value) { list[fill[row]++] = value; });
}

}  // namespace

TriangleMesh TriangleMesh::from_triangles(const std::vector<std::array<Vec3, 3>>& soup) {
  TriangleMesh mesh;
  if (soup.empty()) return mesh;

  std::vector<Vec3> corners;
  corners.reserve(3 * soup.size());
  for (std::size_t t = 0; t < soup.size(); ++t)
    for (const Vec3& p : soup[t]) {
      if (!p.allFinite())
        throw std::invalid_argument("TriangleMesh::from_triangles: triangle " + std::to_string(t) +
                                    " has a non-finite coordinate");
      corners.push_back(p);
    }
  Vec3 lo = corners.front(), hi = corners.front();
  for (const Vec3& p : corners) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double tol = relative_tolerance * (hi - lo).norm();
  mesh.tolerance = tol;
  if (tol == 0.0) return mesh;  // every corner at one point: every triangle is degenerate

  std::vector<Vec3> welded;
  const std::vector<int> welded_id = weld(corners, lo, tol, welded);

  // Keep triangles with non-zero area and renumber the vertices they use in order of first use.
  std::vector<int> final_id(welded.size(), -1);
  for (std::size_t t = 0; t < soup.size(); ++t) {
    const std::array<int, 3> w{welded_id[3 * t], welded_id[3 * t + 1], welded_id[3 * t + 2]};
    if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) continue;
    const Vec3& a = welded[w[0]];
    const Vec3& b = welded[w[1]];
    const Vec3& c = welded[w[2]];
    const Vec3 twice_area = (b - a).cross(c - a);
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    // |twice_area| / longest edge is the smallest height of the triangle.
    if (twice_area.norm() <= tol * longest) continue;
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      if (final_id[w[k]] < 0) {
        final_id[w[k]] = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(welded[w[k]]);
      }
      tri[k] = final_id[w[k]];
    }
    mesh.triangles.push_back(tri);
    mesh.face_normals.push_back(twice_area.normalized());
  }
  if (mesh.triangles.empty()) return mesh;

  mesh.bbox_min = mesh.bbox_max = mesh.vertices.front();
  for (const Vec3& p : mesh.vertices) {
    mesh.bbox_min = mesh.bbox_min.cwiseMin(p);
    mesh.bbox_max = mesh.bbox_max.cwiseMax(p);
  }

  std::unordered_map<std::uint64_t, int> edge_id;
  edge_id.reserve(2 * mesh.triangles.size());
  mesh.triangle_edges.resize(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int u = mesh.triangles[t][k];
      const int v = mesh.triangles[t][(k + 1) % 3];
      const std::array<int, 2> e{std::min(u, v), std::max(u, v)};
      const std::uint64_t key = (static_cast<std::uint64_t>(e[0]) << 32) | static_cast<std::uint32_t>(e[1]);
      const auto [it, inserted] = edge_id.try_emplace(key, static_cast<int>(mesh.edges.size()));
      if (inserted) mesh.edges.push_back(e);
      mesh.triangle_edges[t][k] = it->second;
    }
  }

  const int n_tri = static_cast<int>(mesh.triangles.size());
  build_rows(
      mesh.edges.size(),
      [&](auto emit) {
        for (int t = 0; t < n_tri; ++t)
          for (int e : mesh.triangle_edges[t]) emit(e, t);
      },
      mesh.edge_triangle_offsets, mesh.edge_triangle_list);
  build_rows(
      mesh.vertices.size(),
      [&](auto emit) {
        for (int t = 0; t < n_tri; ++t)
          for (int v : mesh.triangles[t]) emit(v, t);
      },
      mesh.vertex_triangle_offsets, mesh.vertex_triangle_list);
  build_rows(
      mesh.vertices.size(),
      [&](auto emit) {
        for (int e = 0; e < static_cast<int>(mesh.edges.size()); ++e)
          for (int v : mesh.edges[e]) emit(v, e);
      },
      mesh.vertex_edge_offsets, mesh.vertex_edge_list);
  return mesh;
}

}  // namespace demcal::geometry
