#include "kernel/scenes/lid_servo.hpp"

#include <algorithm>
#include <cmath>

namespace demcal {

void redirect_plane_wall(WallState& w, double t, const Vec3& velocity) {
  WallMotion& m = w.wall.motion;
  // The body frame moves with the pivot: shifting the pivot and the geometry by what the old motion
  // travelled keeps the wall where it is at t.
  const Vec3 shift = w.wall.pose_at(t).centre - m.pivot;
  m.pivot += shift;
  w.wall.point += shift;
  m.velocity = velocity;
  m.start_time = t;
  m.ramp_time = 0.0;
  m.angular_speed = 0.0;
}

double servo_speed(const WallState& lid, const LidServo& servo, double dt) {
  const WallCandidates& C = lid.candidates;
  double k = 0.0;
  for (size_t c = 0; c < C.particle.size(); ++c)
    for (int s = 0; s < C.active[c]; ++s) {
      const size_t at = c * size_t(C.slots) + size_t(s);
      if (C.overlap[at] > 0.0) k += std::abs(C.normal_force[at]) / C.overlap[at];
    }
  k *= 1.5;
  if (!(k > 0.0)) return -servo.approach_speed;
  const double dz = servo.fraction * (lid.force.z() - servo.target_force) / k;
  return std::clamp(dz / dt, -servo.max_speed, servo.max_speed);
}

double lid_height(const WallState& lid) {
  return (lid.pose.centre + lid.pose.rotation * (lid.wall.point - lid.wall.motion.pivot)).z();
}

}  // namespace demcal
