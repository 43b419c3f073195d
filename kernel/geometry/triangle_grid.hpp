#pragma once
// Broad phase for sphere-mesh contacts: a uniform grid over the triangles' bounding boxes, in the
// mesh's own frame (move the sphere centre into that frame, not the mesh). Built once per mesh;
// queries are const and allocate nothing once the output vector has grown, so threads may share it.
#include <array>
#include <vector>

#include "kernel/common/vec.hpp"
#include "kernel/geometry/triangle_mesh.hpp"

namespace demcal::geometry {

class TriangleGrid {
 public:
  // cell_size > 0: that cell edge [m] (e.g. the largest particle diameter). Otherwise the mean of the
  // triangles' largest bounding-box extents. Either is enlarged if the grid would have far more cells
  // than the mesh has triangles, so a tiny cell size cannot exhaust memory on a large, coarse mesh.
  explicit TriangleGrid(const TriangleMesh& mesh, double cell_size = 0.0);

  // Replaces out_triangles with the triangles whose bounding box, grown by `reach` on every side,
  // contains `centre`: ascending, without repeats.
  void query(const Vec3& centre, double reach, std::vector<int>& out_triangles) const;

  double cell_size() const { return cell_; }
  const std::array<int, 3>& dims() const { return dims_; }

 private:
  std::array<int, 3> cell_of(const Vec3& p) const;  // clamped into the grid

  Vec3 origin_ = Vec3::Zero();
  Vec3 extent_max_ = Vec3::Zero();  // upper corner of the union of triangle boxes
  double cell_ = 1.0;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<Vec3> box_min_, box_max_;           // per triangle
  std::vector<std::array<int, 3>> first_cell_;    // per triangle: cell_of(box_min_)
  std::vector<int> cell_start_, cell_triangles_;  // compressed rows, one per cell, ascending
};

}  // namespace demcal::geometry
