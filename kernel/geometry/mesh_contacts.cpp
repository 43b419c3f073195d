#include "kernel/geometry/mesh_contacts.hpp"

#include <Eigen/Geometry>  // cross()
#include <algorithm>
#include <cmath>
#include <tuple>

namespace demcal::geometry {
namespace {

// Marks a contact removed during de-duplication (no triangle has a negative index).
constexpr int kRemoved = -1;

// Rule 4 tolerance, in units of mesh.tolerance. Larger than the slack of rule 2, so a contact kept by
// rule 2 only thanks to that slack always lies close enough to the genuine contact to be merged here.
constexpr double kCoincidentFactor = 4.0;

// Rule 2 for an edge: moving from the edge point into an adjacent face must not approach the centre.
bool edge_is_local_minimum(const TriangleMesh& mesh, int e, const Vec3& to_centre, double slack) {
  for (const int t : mesh.triangles_of_edge(e)) {
    const auto& tri = mesh.triangles[t];
    const auto& tri_edges = mesh.triangle_edges[t];
    const int k = tri_edges[0] == e ? 0 : (tri_edges[1] == e ? 1 : 2);
    const Vec3 along = mesh.vertices[tri[(k + 1) % 3]] - mesh.vertices[tri[k]];
    // Normal x edge (in the triangle's winding) lies in the face and points into it.
    const Vec3 inward = mesh.face_normals[t].cross(along);
    if (to_centre.dot(inward) > slack * inward.norm()) return false;
  }
  return true;
}

// Rule 2 for a vertex: every face around it is spanned by its incident edges, so checking that no
// edge leads towards the centre covers every direction along the surface.
bool vertex_is_local_minimum(const TriangleMesh& mesh, int v, const Vec3& to_centre, double slack) {
  for (const int e : mesh.edges_of_vertex(v)) {
    const int other = mesh.edges[e][0] == v ? mesh.edges[e][1] : mesh.edges[e][0];
    const Vec3 along = mesh.vertices[other] - mesh.vertices[v];
    if (to_centre.dot(along) > slack * along.norm()) return false;
  }
  return true;
}

bool triangle_has_edge(const TriangleMesh& mesh, int t, int e) {
  const auto& te = mesh.triangle_edges[t];
  return te[0] == e || te[1] == e || te[2] == e;
}

bool triangle_has_vertex(const TriangleMesh& mesh, int t, int v) {
  const auto& tv = mesh.triangles[t];
  return tv[0] == v || tv[1] == v || tv[2] == v;
}

bool edge_has_vertex(const TriangleMesh& mesh, int e, int v) {
  return mesh.edges[e][0] == v || mesh.edges[e][1] == v;
}

bool alive(const MeshContact& c) { return c.triangle != kRemoved; }

auto order_key(const MeshContact& c) { return std::make_tuple(c.feature, c.triangle, c.feature_id); }

}  // namespace

void sphere_mesh_contacts(const TriangleMesh& mesh, const Vec3& centre, double radius, const int* candidates,
                          int n_candidates, std::vector<MeshContact>& out) {
  const auto first = static_cast<std::ptrdiff_t>(out.size());
  const double tol = mesh.tolerance;

  for (int i = 0; i < n_candidates; ++i) {
    const int t = candidates[i];
    const auto& tri = mesh.triangles[t];
    const Vec3& a = mesh.vertices[tri[0]];
    const Vec3& n = mesh.face_normals[t];
    // The plane is never farther than the triangle: a cheap rejection for most candidates.
    if (std::abs((centre - a).dot(n)) >= radius) continue;
    const TrianglePoint cp =
        closest_point_on_triangle(centre, a, mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
    const Vec3 to_centre = centre - cp.point;
    const double dist2 = to_centre.squaredNorm();
    if (dist2 >= radius * radius) continue;

    MeshContact c;
    c.triangle = t;
    c.feature = cp.feature;
    c.feature_id = cp.feature == MeshFeature::Face   ? t
                   : cp.feature == MeshFeature::Edge ? mesh.triangle_edges[t][cp.index]
                                                     : tri[cp.index];
    c.point = cp.point;
    c.distance = std::sqrt(dist2);
    c.normal = c.distance > tol ? Vec3(to_centre / c.distance) : n;
    out.push_back(c);
  }

  const auto begin = out.begin() + first;
  const auto end = out.end();

  // 1. One contact per feature, from the lowest reporting triangle.
  for (auto i = begin; i != end; ++i)
    for (auto j = begin; j != i; ++j)
      if (alive(*j) && j->feature == i->feature && j->feature_id == i->feature_id) {
        if (i->triangle < j->triangle) *j = *i;
        i->triangle = kRemoved;
        break;
      }

  // 2. Edges and vertices that are not local minima of the distance.
  for (auto i = begin; i != end; ++i) {
    if (!alive(*i) || i->feature == MeshFeature::Face) continue;
    const Vec3 to_centre = centre - i->point;
    const bool genuine = i->feature == MeshFeature::Edge
                             ? edge_is_local_minimum(mesh, i->feature_id, to_centre, tol)
                             : vertex_is_local_minimum(mesh, i->feature_id, to_centre, tol);
    if (!genuine) i->triangle = kRemoved;
  }

  // 3. Edges next to a touching face.
  for (auto i = begin; i != end; ++i) {
    if (!alive(*i) || i->feature != MeshFeature::Edge) continue;
    for (auto j = begin; j != end; ++j)
      if (alive(*j) && j->feature == MeshFeature::Face &&
          triangle_has_edge(mesh, j->feature_id, i->feature_id)) {
        i->triangle = kRemoved;
        break;
      }
  }
  // ... then vertices next to a touching face or a surviving edge.
  for (auto i = begin; i != end; ++i) {
    if (!alive(*i) || i->feature != MeshFeature::Vertex) continue;
    for (auto j = begin; j != end; ++j) {
      if (!alive(*j)) continue;
      const bool covers =
          (j->feature == MeshFeature::Face && triangle_has_vertex(mesh, j->feature_id, i->feature_id)) ||
          (j->feature == MeshFeature::Edge && edge_has_vertex(mesh, j->feature_id, i->feature_id));
      if (covers) {
        i->triangle = kRemoved;
        break;
      }
    }
  }

  out.erase(std::remove_if(begin, end, [](const MeshContact& c) { return !alive(c); }), end);

  // A fixed order makes the force sum independent of the candidates' order; insertion sort suits the
  // handful of contacts a sphere has.
  for (auto i = out.begin() + first; i != out.end(); ++i)
    for (auto j = i; j != out.begin() + first && order_key(*j) < order_key(*(j - 1)); --j)
      std::iter_swap(j, j - 1);

  // 4. Coincident points: the first in the order above (highest-dimensional feature) is kept.
  const double coincident = kCoincidentFactor * tol;
  auto kept = out.begin() + first;
  for (auto i = out.begin() + first; i != out.end(); ++i) {
    bool duplicate = false;
    for (auto j = out.begin() + first; j != kept; ++j)
      if ((i->point - j->point).norm() <= coincident) {
        duplicate = true;
        break;
      }
    if (!duplicate) *kept++ = *i;
  }
  out.erase(kept, out.end());
}

}  // namespace demcal::geometry
