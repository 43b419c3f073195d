#include "kernel/walls/wall.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace demcal {

double WallMotion::speed_factor(double t) const {
  const double tau = t - start_time;
  if (tau <= 0.0) return 0.0;
  if (tau >= ramp_time) return 1.0;
  const double s = std::sin(0.5 * std::numbers::pi * tau / ramp_time);
  return s * s;
}

double WallMotion::travel_time(double t) const {
  const double tau = t - start_time;
  if (tau <= 0.0) return 0.0;
  if (tau >= ramp_time) return tau - 0.5 * ramp_time;
  return 0.5 * tau - ramp_time / (2.0 * std::numbers::pi) * std::sin(std::numbers::pi * tau / ramp_time);
}

WallPose Wall::pose_at(double t) const {
  WallPose p;
  const double travelled = motion.travel_time(t), factor = motion.speed_factor(t);
  p.centre = motion.pivot + motion.velocity * travelled;
  p.rotation = motion.angular_speed != 0.0 ? Mat3(Eigen::AngleAxisd(motion.angular_speed * travelled, motion.axis))
                                           : Mat3::Identity();
  p.velocity = motion.velocity * factor;
  p.angular_velocity = (motion.angular_speed * factor) * motion.axis;
  return p;
}

double Wall::extent(double domain_extent) const {
  if (kind != WallKind::Mesh || !mesh) return domain_extent;
  double r = 0.0;
  for (const Vec3& v : mesh->vertices) r = std::max(r, (v - motion.pivot).norm());
  return r;
}

namespace {
// World point -> body frame (the wall's pose before its motion starts), and back.
Vec3 to_body(const Wall& w, const WallPose& pose, const Vec3& x) {
  return w.motion.pivot + pose.rotation.transpose() * (x - pose.centre);
}
Vec3 to_world(const Wall& w, const WallPose& pose, const Vec3& xb) {
  return pose.centre + pose.rotation * (xb - w.motion.pivot);
}

// Signed distance of a body-frame centre from the plane, and the contact point.
bool plane_contact(const Wall& w, const Vec3& c, double radius, double reach, WallContactPoint& out) {
  const double d = (c - w.point).dot(w.normal);
  // Spheres behind the plane (d < 0) are pushed out too, as long as their centre is within one radius:
  // a plane is a half-space boundary, not a membrane.
  if (d >= radius + reach || d <= -radius) return false;
  out.point = c - d * w.normal;
  out.normal = w.normal;
  out.distance = d;
  return true;
}

// Inside surface of a finite cylinder, and the rims of its open ends. Between the ends the contact is
// with the surface (normal towards the axis); past an end the surface is gone and the closest wall
// point is on the rim circle, so the normal runs from that point to the centre: a sphere below the
// bottom edge, inside or outside the radius, is pushed away from the edge. The two agree at the end
// planes, so a sphere sliding out of the cylinder feels no jump.
bool cylinder_contact(const Wall& w, const Vec3& c, double radius, double reach, WallContactPoint& out) {
  const Vec3 rel = c - w.point;
  const double axial = rel.dot(w.axis_dir);
  if (axial <= -reach - radius || axial >= w.length + radius + reach) return false;
  const Vec3 radial = rel - axial * w.axis_dir;
  const double rho = radial.norm();
  const Vec3 outward = rho > 0.0 ? Vec3(radial / rho) : Vec3(w.axis_dir.unitOrthogonal());
  if (axial >= 0.0 && axial <= w.length) {
    // A thin shell: a centre inside the radius touches the inner face, one outside it the outer
    // face (a sphere below the lower rim and outside it that rises along the shell, say one pulled
    // onto the rim by a capillary bridge, must not be taken for one inside with an overlap past its
    // radius). Inside spheres never reach the surface with their centre: the watchdog stops a run
    // at an overlap of a quarter radius.
    const double gap = w.cyl_radius - rho;  // signed distance from the centre to the surface, > 0 inside
    if (std::abs(gap) >= radius + reach) return false;
    out.point = w.point + axial * w.axis_dir + w.cyl_radius * outward;
    out.normal = gap > 0.0 ? Vec3(-outward) : outward;
    out.distance = std::abs(gap);
    return true;
  }
  const double end = axial < 0.0 ? 0.0 : w.length;
  const Vec3 rim = w.point + end * w.axis_dir + w.cyl_radius * outward;
  const Vec3 d = c - rim;
  const double distance = d.norm();
  if (distance >= radius + reach) return false;
  out.point = rim;
  // A centre exactly on the rim circle has no direction: push it along the axis, out of the cylinder.
  out.normal = distance > 0.0 ? Vec3(d / distance) : Vec3((axial < 0.0 ? -1.0 : 1.0) * w.axis_dir);
  out.distance = distance;
  return true;
}
}  // namespace

bool wall_within_reach(const Wall& w, const WallPose& pose, const Vec3& centre, double radius, double reach) {
  const Vec3 c = to_body(w, pose, centre);
  WallContactPoint scratch;
  switch (w.kind) {
    case WallKind::Plane: return plane_contact(w, c, radius, reach, scratch);
    case WallKind::Cylinder: return cylinder_contact(w, c, radius, reach, scratch);
    case WallKind::Mesh: {
      std::vector<int> tris;
      mesh_candidates(w, pose, centre, radius, reach, tris);
      return !tris.empty();
    }
  }
  return false;
}

void mesh_candidates(const Wall& w, const WallPose& pose, const Vec3& centre, double radius, double reach,
                     std::vector<int>& out) {
  out.clear();
  if (w.kind != WallKind::Mesh || !w.grid) return;
  w.grid->query(to_body(w, pose, centre), radius + reach, out);
}

void wall_contacts(const Wall& w, const WallPose& pose, const Vec3& centre, double radius, const int* triangles,
                   int n_triangles, std::vector<geometry::MeshContact>& scratch, std::vector<WallContactPoint>& out) {
  const Vec3 c = to_body(w, pose, centre);
  WallContactPoint cp;
  switch (w.kind) {
    case WallKind::Plane:
    case WallKind::Cylinder: {
      const bool touching = w.kind == WallKind::Plane ? plane_contact(w, c, radius, 0.0, cp)
                                                      : cylinder_contact(w, c, radius, 0.0, cp);
      if (touching) {
        cp.point = to_world(w, pose, cp.point);
        cp.normal = pose.rotation * cp.normal;
        out.push_back(cp);
      }
      return;
    }
    case WallKind::Mesh:
      scratch.clear();
      geometry::sphere_mesh_contacts(*w.mesh, c, radius, triangles, n_triangles, scratch);
      for (const geometry::MeshContact& m : scratch) {
        cp.feature = (static_cast<int>(m.feature) << 28) | m.feature_id;
        cp.point = to_world(w, pose, m.point);
        cp.normal = pose.rotation * m.normal;
        cp.distance = m.distance;
        out.push_back(cp);
      }
      return;
  }
}

}  // namespace demcal
