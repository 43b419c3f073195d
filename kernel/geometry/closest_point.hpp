#pragma once
// Closest point on a triangle to a point, and the feature (face, edge, vertex) it lies on.
// Ericson, Real-Time Collision Detection (2005), section 5.1.5: the Voronoi regions of the triangle are
// tested in turn, at the cost of a few dot products and no square root. Header-only because it runs
// inside the per-particle contact loop and must inline there.
#include "kernel/common/vec.hpp"

namespace demcal::geometry {

// Which part of a surface a closest point lies on. Shared by the single-triangle query below (local
// indices) and the mesh contact search (global ids).
enum class MeshFeature { Face, Edge, Vertex };

struct TrianglePoint {
  Vec3 point;
  Vec3 barycentric;  // weights of a, b, c: point = u a + v b + w c, each in [0, 1], summing to 1
  MeshFeature feature;
  int index;  // Edge: 0 ab, 1 bc, 2 ca. Vertex: 0 a, 1 b, 2 c. Face: -1.
};

// Precondition: a, b, c are not collinear (TriangleMesh drops such triangles).
// A point exactly on a region border goes to the lower-dimensional feature (vertex before edge before
// face), so a centre exactly above a shared edge is reported as that edge by both triangles.
inline TrianglePoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, Vec3(1.0, 0.0, 0.0), MeshFeature::Vertex, 0};

  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, Vec3(0.0, 1.0, 0.0), MeshFeature::Vertex, 1};

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, Vec3(1.0 - v, v, 0.0), MeshFeature::Edge, 0};
  }

  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, Vec3(0.0, 0.0, 1.0), MeshFeature::Vertex, 2};

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, Vec3(1.0 - w, 0.0, w), MeshFeature::Edge, 2};
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), Vec3(0.0, 1.0 - w, w), MeshFeature::Edge, 1};
  }

  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom;
  const double w = vc * denom;
  return {a + v * ab + w * ac, Vec3(1.0 - v - w, v, w), MeshFeature::Face, -1};
}

}  // namespace demcal::geometry
