#pragma once
// A rigid (or general affine) transform of 3D points: p -> A p + t.
#include "core/mesh.h"

namespace supple {

struct Affine {
  Mat3 A = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 operator()(const Vec3& p) const { return A * p + t; }
  Affine operator*(const Affine& o) const { return {A * o.A, A * o.t + t}; }
  /// Rotation R about the point c.
  static Affine rotation_about(const Vec3& c, const Mat3& R) { return {R, c - R * c}; }
};

}  // namespace supple
