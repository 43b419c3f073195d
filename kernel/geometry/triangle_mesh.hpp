#pragma once
// A triangulated surface (a tool, a container wall) with the topology the contact search needs:
// welded vertices, unique edges and adjacency lists. Built once when a scene is loaded; read-only
// afterwards, so any number of threads may query it at the same time.
#include <array>
#include <span>
#include <vector>

#include "kernel/common/vec.hpp"

namespace demcal::geometry {

struct TriangleMesh {
  // Lengths below tolerance = relative_tolerance * (bounding-box diagonal of the input) count as zero:
  // STL stores each triangle's corners separately (in float), so shared corners must be merged, and
  // contact de-duplication needs the same notion of "the same point".
  static constexpr double relative_tolerance = 1e-9;

  std::vector<Vec3> vertices;                      // welded, numbered in order of first use
  std::vector<std::array<int, 3>> triangles;       // vertex ids, in the input's winding
  std::vector<std::array<int, 3>> triangle_edges;  // edge ids of (v0,v1), (v1,v2), (v2,v0)
  std::vector<std::array<int, 2>> edges;           // unique undirected edges, smaller vertex id first
  std::vector<Vec3> face_normals;                  // unit, right-hand rule of the vertex order

  // Adjacency as compressed rows, each row ascending: the triangles of edge e are
  // edge_triangle_list[edge_triangle_offsets[e] .. edge_triangle_offsets[e + 1]); likewise for the
  // triangles and the edges using a vertex. Use the accessors below.
  std::vector<int> edge_triangle_offsets, edge_triangle_list;
  std::vector<int> vertex_triangle_offsets, vertex_triangle_list;
  std::vector<int> vertex_edge_offsets, vertex_edge_list;

  Vec3 bbox_min = Vec3::Zero();  // of the welded vertices
  Vec3 bbox_max = Vec3::Zero();
  double tolerance = 0.0;  // [m], see relative_tolerance

  // Builds the topology from a triangle soup. Coincident corners (within tolerance) are merged;
  // triangles whose smallest height is within tolerance (zero area) are dropped, and so are vertices
  // only they used. Throws std::invalid_argument on a non-finite coordinate.
  static TriangleMesh from_triangles(const std::vector<std::array<Vec3, 3>>& soup);

  std::span<const int> triangles_of_edge(int e) const {
    return row(edge_triangle_offsets, edge_triangle_list, e);
  }
  std::span<const int> triangles_of_vertex(int v) const {
    return row(vertex_triangle_offsets, vertex_triangle_list, v);
  }
  std::span<const int> edges_of_vertex(int v) const { return row(vertex_edge_offsets, vertex_edge_list, v); }
  double bbox_diagonal() const { return (bbox_max - bbox_min).norm(); }

 private:
  static std::span<const int> row(const std::vector<int>& offsets, const std::vector<int>& list, int i) {
    return {list.data() + offsets[i], list.data() + offsets[i + 1]};
  }
};

}  // namespace demcal::geometry
