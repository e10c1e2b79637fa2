#pragma once
// Canonicalization (DESIGN 4, paper Eqn. 5): input coordinates -> the canonical unit ball.
//   V_c = R * (V - c) / ((1 + eps) * s),  R = Lambda * A^T (default alignment)
// c: centre of N area-uniform samples; A: their principal axes as columns, by decreasing variance,
// each signed so the third moment along it is positive, the last one flipped if needed so that
// det(A) = +1; s: largest distance from c to a vertex used by a face.
#include <cstdint>

#include <Eigen/Geometry>

#include "core/mesh.h"

namespace supple {

enum class Alignment {
  lambda,  ///< R = Lambda * A^T: first principal axis to (1,1,1)/sqrt(3) (the paper's default)
  pca,     ///< R = A^T: first principal axis to +x
  none,    ///< R = I: only centre and scale
};

struct CanonicalOptions {
  std::size_t samples = 10000;  ///< area-uniform samples for c and A
  std::uint64_t seed = 0x5eed;
  double epsilon = 0.1;
  Alignment alignment = Alignment::lambda;
};

struct CanonicalFrame {
  Vec3 center = Vec3::Zero();    ///< c, input units
  Mat3 axes = Mat3::Identity();  ///< A, principal axes as columns (input frame)
  Mat3 lambda = Mat3::Identity();///< the fixed rotation applied after A^T (identity unless lambda)
  double radius = 1;             ///< s, input units
  double epsilon = 0.1;

  /// The full rotation R applied to (V - c).
  Mat3 rotation() const { return lambda * axes.transpose(); }
  double scale() const { return 1.0 / ((1.0 + epsilon) * radius); }
  Vec3 to_canonical(const Vec3& p) const { return scale() * (rotation() * (p - center)); }
  Vec3 to_input(const Vec3& q) const { return center + rotation().transpose() * q / scale(); }

  /// The canonical image of the third principal axis (unit). Reflecting the input along a
  /// principal axis leaves c, A (by the sign rules) and s unchanged, so the mirrored shape's
  /// canonical vertices are the canonical vertices reflected across the plane through the origin
  /// normal to this (mirror_reflection).
  Vec3 mirror_normal() const { return rotation() * axes.col(2); }
  /// The reflection of canonical points across the plane through the origin normal to
  /// mirror_normal(): symmetric, its own inverse.
  Mat3 mirror_reflection() const {
    const Vec3 n = mirror_normal();
    return Mat3::Identity() - 2 * n * n.transpose();
  }
  /// The rotation by `radians` about the canonical image of the first principal axis (the
  /// shape's long axis; (1,1,1)/sqrt(3) in the lambda alignment), right-handed.
  Mat3 long_axis_turn(double radians) const {
    return Eigen::AngleAxisd(radians, rotation() * axes.col(0)).toRotationMatrix();
  }
  /// The half turn about the canonical image of the second principal axis: the frame the shape
  /// would get with the first and third axes' signs flipped (an animal turned head for tail
  /// when its third moment points the other way). A proper rotation, its own inverse.
  Mat3 half_turn() const {
    const Vec3 a = rotation() * axes.col(1);
    return 2 * a * a.transpose() - Mat3::Identity();
  }
};

/// The matrix Lambda of paper Eqn. 5 (a proper rotation; Lambda * e_x = (1,1,1)/sqrt(3)).
Mat3 lambda_matrix();

/// Estimates the canonical frame of a mesh (input coordinates). Throws InvalidArgument for a
/// mesh without faces or with zero area.
CanonicalFrame estimate_canonical_frame(const Mesh& mesh, const CanonicalOptions& options = {});

/// The same for a point cloud: the points themselves are the samples (c, A) and give s.
/// Throws InvalidArgument for fewer than 4 points or zero extent.
CanonicalFrame estimate_canonical_frame(const std::vector<Vec3>& points, const CanonicalOptions& options = {});

/// Maps every vertex into the canonical frame; faces are kept.
Mesh to_canonical(const Mesh& mesh, const CanonicalFrame& frame);

}  // namespace supple
