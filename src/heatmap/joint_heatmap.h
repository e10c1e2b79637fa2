#pragma once
// Joint SUPPLE heatmaps and their parsing (DESIGN 6, paper 3.3, Eqns. 6-8). Joints are given in
// canonical spherical coordinates; heatmaps are [3, rows, cols] laid out like the network's input
// images. Spherical frame (SUPPLE, profile/profile_grid.h): ray rows phi / cols theta, longitude
// rows rho / cols phi, latitude rows theta / cols rho; Gaussians wrap around in phi. Cartesian
// frame (the P_xyz baseline, profile/cartesian_profile.h): channel k rows axis (k+1) % 3, cols
// axis (k+2) % 3, each over [-1, 1]. In both, channel k lacks coordinate k and every coordinate
// appears in two channels; a coordinate c of range [lo, lo + R] maps to the continuous pixel
// position (c - lo) / R * n - 0.5 (pixel i's centre is at i).
#include <cstddef>
#include <optional>
#include <vector>

#include "core/image_stack.h"
#include "profile/profile_grid.h"
#include "profile/spherical_profile.h"

namespace supple {

/// Which images the heatmaps are aligned with.
enum class HeatmapFrame {
  spherical,  ///< SUPPLE images (every SUPPLE variant)
  cartesian,  ///< P_xyz orthographic depth images
};
/// The frame of the images a network takes: Cartesian for ProfileVariant::cartesian.
inline HeatmapFrame heatmap_frame(ProfileVariant v) {
  return v == ProfileVariant::cartesian ? HeatmapFrame::cartesian : HeatmapFrame::spherical;
}

struct HeatmapOptions {
  int rows = 128;       ///< Hb
  int cols = 128;       ///< Wb
  double sigma = 2.0;   ///< Gaussian standard deviation, pixels
  HeatmapFrame frame = HeatmapFrame::spherical;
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
/// single blob the result is Eqn. 8's. Cartesian points come back as their spherical coordinates.
ParsedJoint parse_joint(const ImageStack& heatmap, HeatmapFrame frame = HeatmapFrame::spherical);

/// A point moved to the nearest maximum of the product of its three channels (Gaussian fusion):
/// each coordinate appears in two channels, and each gives a log-parabola vertex along it
/// through the point's nearest pixel; the coordinate becomes their mean weighted by the
/// parabolas' curvatures (precisions), three rounds. Eqn. 8 keeps one channel's estimate of each
/// coordinate; for one Gaussian blob both agree and nothing moves. `start` comes back unchanged
/// when it would move more than `max_pixels` along any axis (pixels of the larger image side: a
/// point between blobs). Confidence kept.
ParsedJoint refine_joint(const ImageStack& heatmap, const ParsedJoint& start, double max_pixels = 1.5,
                         HeatmapFrame frame = HeatmapFrame::spherical);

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
std::optional<ParsedJoint> parse_joint_outside(const ImageStack& heatmap, const ExcludedRegion& region,
                                               HeatmapFrame frame = HeatmapFrame::spherical);

/// Every point parse_joint considers beyond Eqn. 8's: through each of each channel's `peaks`
/// strongest local maxima of at least `floor` times its peak, the third coordinate the best
/// along its axis; confidence = the three channels' mean there. Strongest first; points closer
/// than `merge` (canonical units) to a stronger one are left out.
std::vector<ParsedJoint> joint_candidates(const ImageStack& heatmap, double floor, std::size_t peaks, double merge,
                                          HeatmapFrame frame = HeatmapFrame::spherical);

/// How many of each channel's strongest local maxima parse_joint_with_candidates offers as
/// candidates (parse_joint itself looks through 4). Chosen on 120 validation-seed shapes
/// (`supple eval`, all passes), CDJ at 4 / 6 / 8 / 12: animals (the step-15000 model) 1.759 /
/// 1.736 / 1.729 / 1.719, bodies with hair and clothes 2.375 / 2.365 / 2.381 / 2.398, varied
/// hands 2.869 / 2.831 / 2.830 / 2.800, the hands' embedding 137 / 197 / - / 380 ms beside a
/// training run; at 4 / 6: animals with carried tails 2.039 / 2.009, beyond the breeds 2.311 /
/// 2.270, long-limbed bodies 1.524 / 1.518, chibi 1.869 / 1.872, symmetric 1.121 / 1.113, hands
/// 2.720 / 2.642. A floor of 0.15 instead of 0.25 changed CDJ by at most 0.014 either way.
constexpr std::size_t kCandidatePeaks = 6;

/// A joint's parse and its map's other blobs.
struct JointParse {
  ParsedJoint joint;                    ///< parse_joint's point
  std::vector<ParsedJoint> candidates;  ///< joint_candidates(heatmap, 0.25, kCandidatePeaks, merge)
};

/// parse_joint and joint_candidates (parse_joint's floor, kCandidatePeaks) from the maps.
JointParse parse_joint_with_candidates(const ImageStack& heatmap, double merge, HeatmapFrame frame = HeatmapFrame::spherical);

struct PeakOptions {
  double threshold = 0.3;  ///< a peak must exceed this value
  int radius = 3;          ///< and be the maximum of the (2 radius + 1)^2 window around it
};

/// Number of local maxima per channel; the largest of the three is the joint count (n_p).
int count_peaks(const ImageStack& heatmap, const PeakOptions& options = {}, HeatmapFrame frame = HeatmapFrame::spherical);

}  // namespace supple
