#pragma once
// The 3-vector of the contact laws: three plain doubles with the Eigen method names the sub-models use
// (dot, cross, squaredNorm, norm, x(), Zero(), ...).
// Why not Eigen::Vector3d: Eigen's expression templates keep their temporaries in memory and hold
// them by reference, which stops GCC from vectorising a loop over contacts. With this type every
// temporary is a register, so the batch loop of ContactLoop runs several contacts per vector
// instruction. The arithmetic is the same, operation by operation, as Eigen's for a 3-vector.
#include <cmath>

#include "kernel/common/vec.hpp"

namespace demcal::contact {

struct PlainVec3 {
  double v[3];

  PlainVec3() = default;
  constexpr PlainVec3(double x, double y, double z) : v{x, y, z} {}
  explicit PlainVec3(const Vec3& e) : v{e.x(), e.y(), e.z()} {}
  static constexpr PlainVec3 Zero() { return {0.0, 0.0, 0.0}; }
  // Three consecutive doubles (a contact's history slots).
  static PlainVec3 load(const double* p) { return {p[0], p[1], p[2]}; }
  void store(double* p) const { p[0] = v[0], p[1] = v[1], p[2] = v[2]; }
  Vec3 eigen() const { return {v[0], v[1], v[2]}; }

  double& x() { return v[0]; }
  double& y() { return v[1]; }
  double& z() { return v[2]; }
  double x() const { return v[0]; }
  double y() const { return v[1]; }
  double z() const { return v[2]; }

  double dot(const PlainVec3& b) const { return v[0] * b.v[0] + v[1] * b.v[1] + v[2] * b.v[2]; }
  PlainVec3 cross(const PlainVec3& b) const {
    return {v[1] * b.v[2] - v[2] * b.v[1], v[2] * b.v[0] - v[0] * b.v[2], v[0] * b.v[1] - v[1] * b.v[0]};
  }
  double squaredNorm() const { return dot(*this); }
  double norm() const { return std::sqrt(squaredNorm()); }
  void setZero() { v[0] = v[1] = v[2] = 0.0; }

  PlainVec3 operator-() const { return {-v[0], -v[1], -v[2]}; }
  PlainVec3& operator+=(const PlainVec3& b) { return *this = {v[0] + b.v[0], v[1] + b.v[1], v[2] + b.v[2]}; }
  PlainVec3& operator-=(const PlainVec3& b) { return *this = {v[0] - b.v[0], v[1] - b.v[1], v[2] - b.v[2]}; }
  PlainVec3& operator*=(double s) { return *this = {v[0] * s, v[1] * s, v[2] * s}; }
};

inline PlainVec3 operator+(const PlainVec3& a, const PlainVec3& b) {
  return {a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2]};
}
inline PlainVec3 operator-(const PlainVec3& a, const PlainVec3& b) {
  return {a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]};
}
inline PlainVec3 operator*(double s, const PlainVec3& a) { return {s * a.v[0], s * a.v[1], s * a.v[2]}; }
inline PlainVec3 operator*(const PlainVec3& a, double s) { return {a.v[0] * s, a.v[1] * s, a.v[2] * s}; }
inline PlainVec3 operator/(const PlainVec3& a, double s) { return {a.v[0] / s, a.v[1] / s, a.v[2] / s}; }

// Per-component choice without a branch (compiles to a vector blend in the batch loop).
inline PlainVec3 select(bool take_a, const PlainVec3& a, const PlainVec3& b) {
  return {take_a ? a.v[0] : b.v[0], take_a ? a.v[1] : b.v[1], take_a ? a.v[2] : b.v[2]};
}

}  // namespace demcal::contact
