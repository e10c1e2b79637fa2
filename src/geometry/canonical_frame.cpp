#include "geometry/canonical_frame.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "geometry/surface_sampling.h"

namespace supple {

Mat3 lambda_matrix() {
  const double r3 = std::sqrt(3.0);
  Mat3 L;
  L << 1 / r3, -1 / r3, -1 / r3,
       1 / r3, (1 + r3) / (2 * r3), (1 - r3) / (2 * r3),
       1 / r3, (1 - r3) / (2 * r3), (1 + r3) / (2 * r3);
  return L;
}

namespace {

/// c and A from samples; s is left to the caller.
CanonicalFrame frame_of_samples(const std::vector<Vec3>& pts, const CanonicalOptions& options) {
  SUPPLE_CHECK(options.epsilon >= 0, "estimate_canonical_frame: epsilon must be >= 0");
  CanonicalFrame frame;
  frame.epsilon = options.epsilon;
  for (const Vec3& p : pts) frame.center += p;
  frame.center /= double(pts.size());

  if (options.alignment != Alignment::none) {
    Mat3 cov = Mat3::Zero();
    for (const Vec3& p : pts) cov += (p - frame.center) * (p - frame.center).transpose();
    cov /= double(pts.size());
    Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
    Mat3 axes;
    for (int k = 0; k < 3; ++k) axes.col(k) = eig.eigenvectors().col(2 - k);  // decreasing variance
    for (int k = 0; k < 3; ++k) {
      double m3 = 0;
      for (const Vec3& p : pts) m3 += std::pow((p - frame.center).dot(axes.col(k)), 3);
      if (m3 < 0) axes.col(k) = -axes.col(k);
    }
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    frame.axes = axes;
    if (options.alignment == Alignment::lambda) frame.lambda = lambda_matrix();
  }
  return frame;
}

}  // namespace

CanonicalFrame estimate_canonical_frame(const std::vector<Vec3>& points, const CanonicalOptions& options) {
  SUPPLE_CHECK(points.size() >= 4, "estimate_canonical_frame: need at least 4 points");
  CanonicalFrame frame = frame_of_samples(points, options);
  double s2 = 0;
  for (const Vec3& p : points) s2 = std::max(s2, (p - frame.center).squaredNorm());
  if (!(s2 > 0)) throw InvalidArgument("estimate_canonical_frame: the points have zero extent");
  frame.radius = std::sqrt(s2);
  return frame;
}

CanonicalFrame estimate_canonical_frame(const Mesh& mesh, const CanonicalOptions& options) {
  SUPPLE_CHECK(!mesh.faces.empty(), "estimate_canonical_frame: mesh has no faces");
  SUPPLE_CHECK(options.samples >= 4, "estimate_canonical_frame: need at least 4 samples");
  CanonicalFrame frame = frame_of_samples(sample_uniform(mesh, options.samples, options.seed), options);
  double s2 = 0;
  for (const Triangle& t : mesh.faces)
    for (int v : t) s2 = std::max(s2, (mesh.vertices[v] - frame.center).squaredNorm());
  if (!(s2 > 0)) throw InvalidArgument("estimate_canonical_frame: mesh has zero extent");
  frame.radius = std::sqrt(s2);
  return frame;
}

Mesh to_canonical(const Mesh& mesh, const CanonicalFrame& frame) {
  Mesh out;
  out.faces = mesh.faces;
  out.vertices.reserve(mesh.num_vertices());
  const Mat3 R = frame.rotation() * frame.scale();
  for (const Vec3& v : mesh.vertices) out.vertices.push_back(R * (v - frame.center));
  return out;
}

}  // namespace supple
