#pragma once
// Two small pieces of mirror-symmetry geometry shared by the frame (mirror images of shapes)
// and the skeleton (left/right joint pairs): reflection across a plane, and which of the two
// ways of matching two points with two others is shorter.
#include "core/mesh.h"

namespace supple {

/// x reflected across the plane through `origin` with unit normal n: x - 2 ((x - origin) . n) n.
inline Vec3 reflect_across_plane(const Vec3& x, const Vec3& origin, const Vec3& n) {
  return x - 2 * (x - origin).dot(n) * n;
}

/// Whether matching a with y and b with x is strictly shorter, in total distance, than matching
/// a with x and b with y (ties keep the direct matching).
inline bool crossed_matching_is_shorter(const Vec3& a, const Vec3& b, const Vec3& x, const Vec3& y) {
  return (a - y).norm() + (b - x).norm() < (a - x).norm() + (b - y).norm();
}

}  // namespace supple
