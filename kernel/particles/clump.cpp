#include "kernel/particles/clump.hpp"

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace demcal {

const std::vector<std::string>& clump_template_names() {
  static const std::vector<std::string> names{"single", "triangle3", "chain4"};
  return names;
}

ClumpShape clump_template(const std::string& name, double r) {
  if (name == "single") return {{Vec3::Zero()}, {r}};
  if (name == "triangle3") return {{Vec3(-0.75 * r, 0, 0), Vec3(0.75 * r, 0, 0), Vec3(0, 1.2 * r, 0)}, {r, r, r}};
  if (name == "chain4")
    return {{Vec3(-2.25 * r, 0, 0), Vec3(-0.75 * r, 0, 0), Vec3(0.75 * r, 0, 0), Vec3(2.25 * r, 0, 0)}, {r, r, r, r}};
  throw std::invalid_argument("unknown clump template '" + name + "'; known: single, triangle3, chain4");
}

MassProperties mass_properties(const ClumpShape& shape, int cells) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (size_t k = 0; k < shape.centres.size(); ++k) {
    lo = lo.cwiseMin(shape.centres[k] - Vec3::Constant(shape.radii[k]));
    hi = hi.cwiseMax(shape.centres[k] + Vec3::Constant(shape.radii[k]));
  }
  const Vec3 h = (hi - lo) / cells;
  const double dv = h.prod();
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();  // sum of p p^T dv
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k) {
        const Vec3 p = lo + Vec3((i + 0.5) * h.x(), (j + 0.5) * h.y(), (k + 0.5) * h.z());
        bool inside = false;
        for (size_t m = 0; m < shape.centres.size() && !inside; ++m)
          inside = (p - shape.centres[m]).squaredNorm() <= shape.radii[m] * shape.radii[m];
        if (!inside) continue;
        volume += dv;
        first += dv * p;
        second += dv * p * p.transpose();
      }
  MassProperties out;
  out.volume = volume;
  out.centroid = first / volume;
  const Mat3 about_centroid = second - volume * out.centroid * out.centroid.transpose();
  out.inertia = about_centroid.trace() * Mat3::Identity() - about_centroid;
  return out;
}

Vec3 ClumpStore::angular_velocity(int c) const {
  const Mat3 R = orientation[c].toRotationMatrix();
  return R * (R.transpose() * angular_momentum[c]).cwiseQuotient(inertia[c]);
}

Mat3 principal_axes(const MassProperties& mp) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig(mp.inertia);
  Mat3 axes = eig.eigenvectors();  // columns: principal axes in the shape frame
  if (axes.determinant() < 0) axes.col(2) *= -1.0;
  return axes;
}

int add_clump(ClumpStore& clumps, ParticleStore& particles, const ClumpShape& shape, const Vec3& position,
              const Eigen::Quaterniond& orientation, const Vec3& velocity, const Vec3& angular_velocity,
              double density, int material) {
  const MassProperties mp = mass_properties(shape);
  return add_clump(clumps, particles, shape, mp, principal_axes(mp), position, orientation, velocity,
                   angular_velocity, density, material);
}

int add_clump(ClumpStore& clumps, ParticleStore& particles, const ClumpShape& shape, const MassProperties& mp,
              const Mat3& axes, const Vec3& position, const Eigen::Quaterniond& orientation, const Vec3& velocity,
              const Vec3& angular_velocity, double density, int material) {
  const int c = clumps.size();
  const double mass = density * mp.volume;
  const Vec3 inertia = density * (axes.transpose() * mp.inertia * axes).diagonal();
  const Eigen::Quaterniond q = (orientation * Eigen::Quaterniond(axes)).normalized();
  clumps.position.push_back(position);
  clumps.velocity.push_back(velocity);
  clumps.orientation.push_back(q);
  clumps.mass.push_back(mass);
  clumps.inertia.push_back(inertia);
  const Mat3 R = q.toRotationMatrix();
  clumps.angular_momentum.push_back(R * inertia.cwiseProduct(R.transpose() * angular_velocity));
  clumps.force.push_back(Vec3::Zero());
  clumps.torque.push_back(Vec3::Zero());
  const int members = static_cast<int>(shape.centres.size());
  for (int m = 0; m < members; ++m) {
    const Vec3 offset = axes.transpose() * (shape.centres[m] - mp.centroid);
    const int k = particles.add_sphere(position + R * offset, velocity, angular_velocity, shape.radii[m], density, material, false);
    // A member's gravity is its share of the clump's; contacts see the clump's mass and smallest
    // principal inertia as the member's, for the damping and rolling-limit constants.
    particles.mass[k] = mass / members;
    particles.inv_mass[k] = 1.0 / mass;
    particles.inertia[k] = inertia.minCoeff();
    particles.inv_inertia[k] = 1.0 / inertia.minCoeff();
    particles.body[k] = c;
    particles.body_offset.col(k) = offset;
  }
  return c;
}

void place_members(const ClumpStore& clumps, ParticleStore& P) {
  if (clumps.size() == 0) return;
  std::vector<Mat3> R(clumps.size());
  std::vector<Vec3> w(clumps.size());
  for (int c = 0; c < clumps.size(); ++c) {
    R[c] = clumps.orientation[c].toRotationMatrix();
    w[c] = clumps.angular_velocity(c);
  }
  for (int i = 0; i < P.size(); ++i) {
    const int c = P.body[i];
    if (c < 0) continue;
    const Vec3 arm = R[c] * P.body_offset.col(i);
    P.position.col(i) = clumps.position[c] + arm;
    P.velocity.col(i) = clumps.velocity[c] + w[c].cross(arm);
    P.angular_velocity.col(i) = w[c];
  }
}

void gather_member_loads(ClumpStore& clumps, const ParticleStore& P) {
  for (int c = 0; c < clumps.size(); ++c) {
    clumps.force[c].setZero();
    clumps.torque[c].setZero();
  }
  for (int i = 0; i < P.size(); ++i) {
    const int c = P.body[i];
    if (c < 0) continue;
    clumps.force[c] += P.force.col(i);
    clumps.torque[c] += (Vec3(P.position.col(i)) - clumps.position[c]).cross(Vec3(P.force.col(i))) + Vec3(P.torque.col(i));
  }
}

void kick_clumps(ClumpStore& clumps, double half_dt) {
  for (int c = 0; c < clumps.size(); ++c) {
    clumps.velocity[c] += (half_dt / clumps.mass[c]) * clumps.force[c];
    clumps.angular_momentum[c] += half_dt * clumps.torque[c];
  }
}

void drift_clumps(ClumpStore& clumps, double dt) {
  for (int c = 0; c < clumps.size(); ++c) {
    clumps.position[c] += dt * clumps.velocity[c];
    // Midpoint rule for the rotation: omega evaluated at the orientation turned by half a step.
    const Eigen::Quaterniond q0 = clumps.orientation[c];
    const Vec3 w0 = clumps.angular_velocity(c);
    const double a0 = w0.norm();
    if (a0 == 0.0) continue;
    clumps.orientation[c] = (Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * dt * a0, w0 / a0)) * q0).normalized();
    const Vec3 w_half = clumps.angular_velocity(c);
    const double a = w_half.norm();
    clumps.orientation[c] = (Eigen::Quaterniond(Eigen::AngleAxisd(dt * a, w_half / a)) * q0).normalized();
  }
}

}  // namespace demcal
