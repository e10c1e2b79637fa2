#pragma once
// Joint SUPPLE heatmaps and their parsing (DESIGN 6, paper 3.3, Eqns. 6-8). Joints are given in
// canonical spherical coordinates; heatmaps are [3, rows, cols] with the channel layout of
// profile/profile_grid.h (ray: rows phi / cols theta; longitude: rows rho / cols phi; latitude:
// rows theta / cols rho). A coordinate c of range R maps to the continuous pixel position
// c / R * n - 0.5 (pixel i's centre is at i). Gaussians wrap around in phi.
#include <optional>
#include <vector>

#include "core/image_stack.h"
#include "profile/profile_grid.h"

namespace supple {

struct HeatmapOptions {
  int rows = 128;       ///< Hb
  int cols = 128;       ///< Wb
  double sigma = 2.0;   ///< Gaussian standard deviation, pixels
};

/// Eqn. 7: pixel-wise maximum of the joints' Gaussians (Eqn. 6). No joints: all zero.
ImageStack joint_heatmap(const std::vector<Spherical>& joints, const HeatmapOptions& options = {});

struct ParsedJoint {
  Spherical position;
  double confidence = 0;  ///< the larger channel peak used for each coordinate, averaged
};

/// Eqn. 8 with sub-pixel refinement: per channel the arg-max, refined by fitting a parabola to
/// the log values along each axis (exact for a sampled Gaussian), wrap-aware in phi; each of
/// rho, theta, phi is taken from the channel whose peak is larger. When the channels disagree
/// (their arg-maxes belong to different blobs, so Eqn. 8 mixes coordinates of two places), the
/// point with the largest sum of the three channels among those through one of each channel's
/// four strongest local maxima (third coordinate: the best along its axis) replaces it; for a
/// single blob the result is Eqn. 8's.
ParsedJoint parse_joint(const ImageStack& heatmap);

/// Points a parse must not return: those within `radius` of `centre` (canonical Cartesian).
struct ExcludedRegion {
  Vec3 centre = Vec3::Zero();
  double radius = 0;
};

/// parse_joint's choice restricted to points outside `region`: Eqn. 8's point when it lies
/// outside, else the best-supported point through one of each channel's six strongest local
/// maxima of at least a tenth of its peak (third coordinate: the best outside the region).
/// nullopt when every candidate lies inside. For the second of two joints whose maps hold the
/// same two blobs (mirror images: a left and a right knee).
std::optional<ParsedJoint> parse_joint_outside(const ImageStack& heatmap, const ExcludedRegion& region);

struct PeakOptions {
  double threshold = 0.3;  ///< a peak must exceed this value
  int radius = 3;          ///< and be the maximum of the (2 radius + 1)^2 window around it
};

/// Number of local maxima per channel; the largest of the three is the joint count (n_p).
int count_peaks(const ImageStack& heatmap, const PeakOptions& options = {});

}  // namespace supple
