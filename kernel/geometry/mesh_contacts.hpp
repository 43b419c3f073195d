#pragma once
// Narrow phase between a sphere and a triangle mesh. Each triangle near the sphere sees its own closest
// feature, so one physical contact on a shared edge or vertex is seen by several triangles, and a
// sphere on a finely tessellated flat face is "touched" by the edges of every triangle under it.
// Summing those as separate contacts multiplies the force; this module reports each physical contact once.
#include <vector>

#include "kernel/common/vec.hpp"
#include "kernel/geometry/closest_point.hpp"
#include "kernel/geometry/triangle_mesh.hpp"

namespace demcal::geometry {

struct MeshContact {
  int triangle;  // the triangle that reported it (lowest index among those reporting the feature)
  MeshFeature feature;
  int feature_id;   // triangle id for Face, global edge id for Edge, global vertex id for Vertex
  Vec3 point;       // closest point on the surface
  Vec3 normal;      // unit, from the surface point towards the sphere centre
  double distance;  // |centre - point| [m]; overlap = radius - distance
};

// Contacts of a sphere (centre, radius) with the candidate triangles of `mesh`, appended to `out`
// (the caller clears it; once its capacity suffices no call allocates). The candidates may contain all
// triangles, in any order; they must include every triangle closer than `radius` (TriangleGrid::query
// with reach >= radius guarantees that). A triangle touches when its distance is < radius.
//
// Each candidate reports its closest feature, then:
//  1. one contact per distinct feature (an edge seen by both faces, a vertex seen by six: once);
//  2. an Edge or Vertex contact is dropped unless its point is a local minimum of the distance over the
//     mesh surface, i.e. no adjacent face (for a vertex: no incident edge) leads closer to the centre.
//     This removes the edges and vertices of neighbouring triangles under a sphere that rests on a
//     tessellated flat face, and those of concave edges;
//  3. an Edge contact is dropped if a Face contact exists on a triangle adjacent to that edge, a Vertex
//     contact if a Face contact exists on a triangle using it or an Edge contact on an edge incident to it;
//  4. contacts whose points coincide (within a few mesh.tolerance) are one contact: Face is kept
//     before Edge before Vertex, then the lowest triangle.
// Rules 2 and 4 use mesh.tolerance as slack, so rounding cannot split or lose a contact whose centre
// sits exactly above a shared edge or vertex. Genuinely separate touches, such as the two faces of a
// concave corner, remain separate contacts. Output order: Face, Edge, Vertex, each by triangle index.
// Normals are (centre - point) / distance; when the centre lies on the surface (distance within
// mesh.tolerance) the reporting triangle's face normal is used instead.
void sphere_mesh_contacts(const TriangleMesh& mesh, const Vec3& centre, double radius, const int* candidates,
                          int n_candidates, std::vector<MeshContact>& out);

}  // namespace demcal::geometry
