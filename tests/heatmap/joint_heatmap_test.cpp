#include "heatmap/joint_heatmap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "core/random.h"
#include "geometry/primitive_shapes.h"
#include "profile/cartesian_profile.h"

namespace supple {
namespace {

double wrapped(double a, double b, double period) {
  double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}

/// Two random points away from the poles and the sphere, at least `apart` from each other.
std::pair<Spherical, Spherical> two_points(Random& rng, double apart) {
  const auto draw = [&] { return Spherical{rng.uniform(0.2, 0.8), rng.uniform(0.3, M_PI - 0.3), rng.uniform(0, 2 * M_PI)}; };
  const Spherical a = draw();
  Spherical b = a;
  while ((to_cartesian(b) - to_cartesian(a)).norm() < apart) b = draw();
  return {a, b};
}

/// Pixel offsets of a from b per coordinate (rho, theta, phi) on o's grid, phi wrapped.
std::array<double, 3> pixel_offsets(const Spherical& a, const Spherical& b, const HeatmapOptions& o) {
  return {std::abs(a.rho - b.rho) * o.rows, std::abs(a.theta - b.theta) / M_PI * o.rows,
          wrapped(a.phi, b.phi, 2 * M_PI) / (2 * M_PI) * o.rows};
}

TEST(JointHeatmap, RoundTripWithinAQuarterPixel) {
  Random rng(11);
  const HeatmapOptions o;  // 128 x 128, sigma 2
  for (int trial = 0; trial < 300; ++trial) {
    Spherical j{rng.uniform(0.03, 0.97), rng.uniform(0.05, M_PI - 0.05), rng.uniform(0, 2 * M_PI)};
    if (trial < 10) j.phi = trial % 2 ? 0.001 * trial : 2 * M_PI - 0.001 * trial;  // across the seam
    const ParsedJoint p = parse_joint(joint_heatmap({j}, o));
    for (const double d : pixel_offsets(p.position, j, o)) EXPECT_LT(d, 0.25) << trial;
    EXPECT_GT(p.confidence, 0.85);
  }
}

// Two blobs: A at 0.9 in every channel, B at 0.5, 0.5 and 1.0. Eqn. 8 alone takes rho and theta
// from B's latitude peak and phi from A (a point near neither); the parse returns A, which all
// three channels support (sum 2.7 against B's 2.0).
TEST(JointHeatmap, ChannelsThatDisagreeGiveTheBestSupportedPoint) {
  const HeatmapOptions o;
  const Spherical a{0.4, 1.0, 1.0}, b{0.7, 2.2, 4.0};
  const ImageStack ha = joint_heatmap({a}, o), hb = joint_heatmap({b}, o);
  ImageStack h(3, o.rows, o.cols);
  const float wb[3] = {0.5f, 0.5f, 1.0f};
  for (int c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < std::size_t(o.rows) * o.cols; ++k)
      h.channel(c)[k] = std::max(0.9f * ha.channel(c)[k], wb[c] * hb.channel(c)[k]);
  const ParsedJoint p = parse_joint(h);
  for (const double d : pixel_offsets(p.position, a, o)) EXPECT_LT(d, 0.25);
  EXPECT_NEAR(p.confidence, 0.9, 0.03);  // nearest-pixel values, a little under the peaks
}

// One blob: from a point up to a pixel off in each coordinate (across the phi seam too), the
// refinement lands on the joint.
TEST(JointHeatmap, RefinementLandsOnASingleBlob) {
  Random rng(23);
  const HeatmapOptions o;
  for (int trial = 0; trial < 200; ++trial) {
    Spherical j{rng.uniform(0.05, 0.95), rng.uniform(0.1, M_PI - 0.1), rng.uniform(0, 2 * M_PI)};
    if (trial < 10) j.phi = trial % 2 ? 0.002 * trial : 2 * M_PI - 0.002 * trial;
    const double px = 1.0 / o.rows;
    const Spherical start{j.rho + rng.uniform(-1, 1) * px, j.theta + rng.uniform(-1, 1) * px * M_PI,
                          std::fmod(j.phi + rng.uniform(-1, 1) * px * 2 * M_PI + 2 * M_PI, 2 * M_PI)};
    const ParsedJoint r = refine_joint(joint_heatmap({j}, o), {start, 0.7});
    for (const double d : pixel_offsets(r.position, j, o)) EXPECT_LT(d, 0.02) << trial;
    EXPECT_EQ(r.confidence, 0.7);
  }
}

// Channels that place a coordinate differently: it ends at their precision-weighted mean (the
// maximum of the product of two Gaussians, sigma 2 and 3 pixels), where Eqn. 8 takes one.
TEST(JointHeatmap, RefinementWeighsTheTwoChannelsOfACoordinateByTheirSharpness) {
  HeatmapOptions sharp, wide;
  wide.sigma = 3;
  const double px = 1.0 / sharp.rows;
  const Spherical a{0.5, 1.5, 3.0}, b{0.5, 1.5 + 0.8 * px * M_PI, 3.0 + 0.9 * px * 2 * M_PI};
  // channel 0 (phi, theta) sharp at a; channels 1 (rho, phi) and 2 (theta, rho) wide at b
  const ImageStack ha = joint_heatmap({a}, sharp), hb = joint_heatmap({b}, wide);
  ImageStack h = hb;
  std::copy(ha.channel(0), ha.channel(0) + std::size_t(h.rows) * h.cols, h.channel(0));
  const ParsedJoint r = refine_joint(h, {a, 1.0});
  const double wa = 1 / (2.0 * 2.0), wb = 1 / (3.0 * 3.0);
  EXPECT_NEAR(r.position.rho, 0.5, 0.01 * px);
  EXPECT_NEAR(r.position.theta, (wa * a.theta + wb * b.theta) / (wa + wb), 0.02 * px * M_PI);
  EXPECT_NEAR(r.position.phi, (wa * a.phi + wb * b.phi) / (wa + wb), 0.02 * px * 2 * M_PI);
}

// A point whose refinement would move it farther than max_pixels (one between blobs) comes back
// unchanged; within reach it lands on the blob.
TEST(JointHeatmap, RefinementBeyondItsReachLeavesThePoint) {
  const HeatmapOptions o;
  const double px = 1.0 / o.rows;
  const Spherical a{0.5, 1.5, 3.0}, start{0.5 + 1.2 * px, 1.5 + 0.3 * px * M_PI, 3.0};
  const ImageStack h = joint_heatmap({a}, o);
  const ParsedJoint kept = refine_joint(h, {start, 0.4}, 1.0);
  EXPECT_EQ(kept.position.rho, start.rho);
  EXPECT_EQ(kept.position.theta, start.theta);
  EXPECT_EQ(kept.position.phi, start.phi);
  const ParsedJoint moved = refine_joint(h, {start, 0.4}, 1.5);
  for (const double d : pixel_offsets(moved.position, a, o)) EXPECT_LT(d, 0.02);
}

TEST(JointHeatmap, PeaksSitAtTheChannelPixelOfTheGrid) {
  Random rng(5);
  HeatmapOptions o;
  o.rows = 48, o.cols = 40;
  for (int trial = 0; trial < 50; ++trial) {
    const Spherical j{rng.uniform(0.05, 0.95), rng.uniform(0.1, M_PI - 0.1), rng.uniform(0.2, 2 * M_PI - 0.2)};
    const ImageStack h = joint_heatmap({j}, o);
    for (int c = 0; c < 3; ++c) {
      int best = 0;
      for (int p = 1; p < h.rows * h.cols; ++p)
        if (h.channel(c)[p] > h.channel(c)[best]) best = p;
      const PixelPosition q = channel_pixel(ProfileChannel(c), j, o.rows, o.cols);
      EXPECT_LE(std::abs(best % h.cols - q.x), 0.5 + 1e-9) << trial << " " << c;
      EXPECT_LE(std::abs(best / h.cols - q.y), 0.5 + 1e-9) << trial << " " << c;
    }
  }
}

TEST(JointHeatmap, GaussianValuesWrapInPhiAndPeakAtOne) {
  HeatmapOptions o;
  o.rows = o.cols = 64;
  const Spherical j{0.5, M_PI / 2, 0.01};  // right at the seam
  const ImageStack h = joint_heatmap({j}, o);
  // ray channel rows are phi: the last row is as hot as the first (both next to phi = 0)
  const int col = int(j.theta / M_PI * 64 - 0.5 + 0.5);
  EXPECT_GT(h.at(0, 63, col), 0.8f);
  EXPECT_GT(h.at(0, 0, col), 0.8f);
  float mx = 0;
  for (float v : h.data) mx = std::max(mx, v);
  EXPECT_LE(mx, 1.0f);
  EXPECT_GT(mx, 0.9f);
}

TEST(JointHeatmap, MaximumNotSumAndPeakCounting) {
  const std::vector<Spherical> joints = {{0.2, 0.8, 1.0}, {0.5, 1.6, 3.0}, {0.8, 2.4, 5.0}, {0.35, 1.2, 2.0}};
  const ImageStack h = joint_heatmap(joints);
  for (float v : h.data) EXPECT_LE(v, 1.0f);
  EXPECT_EQ(count_peaks(h), 4);
  EXPECT_EQ(count_peaks(joint_heatmap({joints[0]})), 1);
  EXPECT_EQ(count_peaks(joint_heatmap({})), 0);
}

// One map holding two equal blobs (a left and a right knee): outside a region around one, the
// parse returns the other to a quarter pixel; a region holding the whole ball leaves nothing.
TEST(JointHeatmap, ParseOutsideARegionFindsTheOtherBlob) {
  Random rng(5);
  const HeatmapOptions o;
  for (int trial = 0; trial < 40; ++trial) {
    const auto [a, b] = two_points(rng, 0.1);
    const ImageStack h = joint_heatmap({a, b}, o);
    const std::optional<ParsedJoint> p = parse_joint_outside(h, {to_cartesian(a), 0.05});
    ASSERT_TRUE(p.has_value()) << trial;
    for (const double d : pixel_offsets(p->position, b, o)) EXPECT_LT(d, 0.25) << trial;
    EXPECT_GT(p->confidence, 0.85) << trial;
  }
  EXPECT_FALSE(parse_joint_outside(joint_heatmap({{0.5, 1.0, 1.0}}, o), {Vec3::Zero(), 2.0}).has_value());
}

// Two blobs of different strength: both come back, the stronger first, each where it is and with
// its peak value; a blob nearer than `merge` to a stronger one is left out.
TEST(JointHeatmap, CandidatesAreTheBlobsStrongestFirst) {
  Random rng(8);
  const HeatmapOptions o;
  for (int trial = 0; trial < 20; ++trial) {
    const auto [a, b] = two_points(rng, 0.2);
    ImageStack h = joint_heatmap({a}, o);
    const ImageStack hb = joint_heatmap({b}, o);
    for (std::size_t i = 0; i < h.data.size(); ++i) h.data[i] = std::max(h.data[i], 0.6f * hb.data[i]);
    const std::vector<ParsedJoint> c = joint_candidates(h, 0.25, 4, 0.05);
    ASSERT_GE(c.size(), 2u) << trial;
    EXPECT_LT((to_cartesian(c[0].position) - to_cartesian(a)).norm(), 0.02) << trial;
    EXPECT_NEAR(c[0].confidence, 1.0, 0.05) << trial;
    bool found = false;
    for (std::size_t k = 1; k < c.size(); ++k)
      if ((to_cartesian(c[k].position) - to_cartesian(b)).norm() < 0.02) {
        found = true;
        EXPECT_NEAR(c[k].confidence, 0.6, 0.05) << trial;
      }
    EXPECT_TRUE(found) << trial;
    for (std::size_t k = 1; k < c.size(); ++k) EXPECT_LE(c[k].confidence, c[k - 1].confidence);
    for (const ParsedJoint& q : joint_candidates(h, 0.25, 4, 2.0))  // one merge radius over all
      EXPECT_LT((to_cartesian(q.position) - to_cartesian(a)).norm(), 0.02) << trial;
  }
}

// One search gives exactly what the two separate calls give, on maps of one, two and three blobs.
TEST(JointHeatmap, ParseWithCandidatesEqualsTheTwoCalls) {
  Random rng(9);
  const HeatmapOptions o;
  for (int trial = 0; trial < 10; ++trial) {
    const auto [a, b] = two_points(rng, 0.2);
    const Spherical c{rng.uniform(0.3, 0.9), rng.uniform(0.3, 2.8), rng.uniform(0.1, 6.2)};
    for (int blobs = 1; blobs <= 3; ++blobs) {
      std::vector<Spherical> set = {a, b, c};
      set.resize(blobs);
      ImageStack h = joint_heatmap(set, o);
      for (std::size_t i = 0; i < h.data.size(); i += 7) h.data[i] *= 0.9f;  // unequal blobs
      const JointParse both = parse_joint_with_candidates(h, 0.05);
      const ParsedJoint one = parse_joint(h);
      const std::vector<ParsedJoint> cands = joint_candidates(h, 0.25, kCandidatePeaks, 0.05);
      EXPECT_EQ(both.joint.position.rho, one.position.rho);
      EXPECT_EQ(both.joint.position.theta, one.position.theta);
      EXPECT_EQ(both.joint.position.phi, one.position.phi);
      EXPECT_EQ(both.joint.confidence, one.confidence);
      ASSERT_EQ(both.candidates.size(), cands.size()) << trial;
      for (std::size_t k = 0; k < cands.size(); ++k) {
        EXPECT_EQ(both.candidates[k].position.rho, cands[k].position.rho);
        EXPECT_EQ(both.candidates[k].position.theta, cands[k].position.theta);
        EXPECT_EQ(both.candidates[k].position.phi, cands[k].position.phi);
        EXPECT_EQ(both.candidates[k].confidence, cands[k].confidence);
      }
    }
  }
}

// Cartesian frame (P_xyz heatmaps): every axis over [-1, 1], pixel 2 / n wide, no wrap.
TEST(JointHeatmap, CartesianRoundTripWithinAQuarterPixel) {
  Random rng(12);
  HeatmapOptions o;
  o.frame = HeatmapFrame::cartesian;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 x(rng.uniform(-0.95, 0.95), rng.uniform(-0.95, 0.95), rng.uniform(-0.95, 0.95));
    const ParsedJoint p = parse_joint(joint_heatmap({to_spherical(x)}, o), HeatmapFrame::cartesian);
    const Vec3 y = to_cartesian(p.position);
    for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(y[k] - x[k]) / 2 * o.rows, 0.25) << trial << " axis " << k;
    EXPECT_GT(p.confidence, 0.85);
  }
}

// The refinement in the Cartesian frame: from a point up to a pixel off along each axis it
// lands on the blob (no axis wraps).
TEST(JointHeatmap, CartesianRefinementLandsOnASingleBlob) {
  Random rng(13);
  HeatmapOptions o;
  o.frame = HeatmapFrame::cartesian;
  const double px = 2.0 / o.rows;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 x(rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9));
    const Vec3 start = x + px * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const ParsedJoint r =
        refine_joint(joint_heatmap({to_spherical(x)}, o), {to_spherical(start), 0.5}, 1.5, HeatmapFrame::cartesian);
    const Vec3 y = to_cartesian(r.position);
    for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(y[k] - x[k]) / px, 0.02) << trial << " axis " << k;
  }
}

// The heatmap of a point sits where P_xyz images a small sphere around it: each channel's
// peak pixel is within half a pixel of the centroid of that channel's non-empty pixels.
TEST(JointHeatmap, CartesianPeaksSitWhereTheDepthImagesSeeThePoint) {
  Random rng(6);
  HeatmapOptions o;
  o.rows = 64, o.cols = 48;
  o.frame = HeatmapFrame::cartesian;
  for (int trial = 0; trial < 10; ++trial) {
    const Vec3 x(rng.uniform(-0.7, 0.7), rng.uniform(-0.7, 0.7), rng.uniform(-0.7, 0.7));
    const ImageStack images = convert_to_cartesian(make_icosphere(3, x, 0.1), {o.rows, o.cols});
    const ImageStack h = joint_heatmap({to_spherical(x)}, o);
    for (int c = 0; c < 3; ++c) {
      double r = 0, q = 0, n = 0;
      int best = 0;
      for (int p = 0; p < h.rows * h.cols; ++p) {
        if (images.channel(c)[p] > 0) r += p / h.cols, q += p % h.cols, ++n;
        if (h.channel(c)[p] > h.channel(c)[best]) best = p;
      }
      ASSERT_GT(n, 0) << trial;
      EXPECT_LE(std::abs(best / h.cols - r / n), 0.5 + 1e-9) << trial << " " << c;
      EXPECT_LE(std::abs(best % h.cols - q / n), 0.5 + 1e-9) << trial << " " << c;
    }
  }
}

TEST(JointHeatmap, CartesianMapsDoNotWrapAndCountTheirPeaks) {
  HeatmapOptions o;
  o.rows = o.cols = 64;
  o.frame = HeatmapFrame::cartesian;
  const Vec3 edge(0.0, -0.99, 0.3);  // y at the first rows of channel 0
  const ImageStack h = joint_heatmap({to_spherical(edge)}, o);
  const int col = int(std::lround((edge.z() + 1) / 2 * 64 - 0.5));
  EXPECT_GT(h.at(0, 0, col), 0.8f);
  EXPECT_EQ(h.at(0, 63, col), 0.0f);  // a spherical phi axis would wrap here
  const std::vector<Spherical> joints = {to_spherical(Vec3(0.5, 0.1, -0.2)), to_spherical(Vec3(-0.4, 0.6, 0.3)),
                                         to_spherical(Vec3(0.1, -0.5, 0.7))};
  EXPECT_EQ(count_peaks(joint_heatmap(joints, o), {}, HeatmapFrame::cartesian), 3);
  const std::optional<ParsedJoint> p =
      parse_joint_outside(joint_heatmap(joints, o), {to_cartesian(joints[0]), 0.05}, HeatmapFrame::cartesian);
  ASSERT_TRUE(p.has_value());
  EXPECT_GT((to_cartesian(p->position) - to_cartesian(joints[0])).norm(), 0.5);
}

}  // namespace
}  // namespace supple
