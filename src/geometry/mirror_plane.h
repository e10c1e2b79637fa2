#pragma once
// The mirror plane of a mirror-symmetric surface: game characters, scanned templates and
// animals are mostly delivered in a symmetric bind pose, and their skeletons should then be
// symmetric too (skeleton/mirror_symmetry.h). Frame and units: those of the mesh.
//
// Fit: area-uniform target samples and, apart from them, probe samples. Of the three principal
// planes through the target's centroid (a symmetric surface's mirror plane is one of them), the
// one whose mirror image of 500 probes lies nearest the target is refined by matching each
// probe's mirror image with its nearest target sample and taking the plane that bisects the
// matches (an ICP for reflections). The fit's score compares the mirrored probes' distances to the
// target with the probes' own: a surface's random points lie about as far from the target as
// their mirror images do exactly when the surface is its own mirror image, whatever the sampling
// density; a part that has no mirror image (a raised arm, a ponytail to one side) shows as the
// share of mirrored probes farther than any but the few farthest of the probes' own distances.
#include <cstdint>
#include <optional>

#include "core/mesh.h"
#include "geometry/mirror_geometry.h"

namespace supple {

/// The plane through `origin` with unit normal `normal`.
struct MirrorPlane {
  Vec3 origin = Vec3::Zero();
  Vec3 normal = Vec3::UnitX();
  /// x reflected across the plane.
  Vec3 reflect(const Vec3& x) const { return reflect_across_plane(x, origin, normal); }
  /// x moved onto the plane along the normal.
  Vec3 project(const Vec3& x) const { return x - (x - origin).dot(normal) * normal; }
};

struct MirrorPlaneOptions {
  std::size_t target_samples = 20000;  ///< area-uniform samples the mirrored probes are matched to
  std::size_t probe_samples = 2000;    ///< samples mirrored, drawn apart from the target
  int iterations = 10;                 ///< refinement steps at most (fewer once the matches settle)
  /// A mirrored probe is an outlier farther than this times the 95th percentile of the probes'
  /// own distances to the target.
  double outlier_factor = 2.0;
  /// The surface counts as symmetric when at most this share of the mirrored probes are
  /// outliers. Tests: bodies generated mirror-symmetric (`--symmetric-share`) have at most 1 %,
  /// the plain generator's posed bodies over 5 %, a ball whose ear (6.7 % of its area) is
  /// raised by its radius over 4 % (tests/synth/human_generator_test.cpp,
  /// tests/geometry/mirror_plane_test.cpp).
  double max_outlier_share = 0.03;
  std::uint64_t seed = 0x6d6972726f72;
};

struct MirrorFit {
  MirrorPlane plane;
  /// 75th percentile of the mirrored probes' distances to the target over that of the probes'
  /// own distances: about 1 for a symmetric surface, larger the less symmetric it is.
  double ratio = 0;
  /// The share of mirrored probes that are outliers (MirrorPlaneOptions::outlier_factor).
  double outlier_share = 0;
};

/// The refined plane and its scores. Throws InvalidArgument for a mesh with zero
/// or non-finite area.
MirrorFit fit_mirror_plane(const Mesh& mesh, const MirrorPlaneOptions& options = {});

/// fit_mirror_plane's plane when its outlier share is at most options.max_outlier_share; nullopt
/// otherwise.
std::optional<MirrorPlane> symmetry_plane(const Mesh& mesh, const MirrorPlaneOptions& options = {});

}  // namespace supple
