#include "skeleton/limb_centring.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "category/bone_lengths.h"
#include "geometry/triangle_distance.h"

namespace supple {

namespace {

struct Segment {
  Vec2 a, b;  // in the plane's coordinates about p
};

/// Per point of `points`, the faces of `mesh` that come within `reach` of it, found from each
/// face's bounding sphere about its first corner in one pass over the faces.
std::vector<std::vector<std::size_t>> faces_near(const Mesh& mesh, const std::vector<Vec3>& points, double reach) {
  std::vector<std::vector<std::size_t>> out(points.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto [a, b, c] = mesh.corners(f);
    const double within = reach + std::sqrt(std::max((b - a).squaredNorm(), (c - a).squaredNorm()));
    for (std::size_t i = 0; i < points.size(); ++i)
      if ((points[i] - a).squaredNorm() <= within * within) out[i].push_back(f);
  }
  return out;
}

/// The pieces of the surface (the faces `near`) in the plane through p normal to the unit
/// `axis`, within `reach` of p, in coordinates (e1, e2) about p.
std::vector<Segment> section_segments(const Mesh& mesh, const std::vector<std::size_t>& near, const Vec3& p,
                                      const Vec3& axis, const Vec3& e1, const Vec3& e2, double reach) {
  const auto plane = [&](const Vec3& x) { return Vec2((x - p).dot(e1), (x - p).dot(e2)); };
  std::vector<Segment> out;
  for (std::size_t f : near) {
    const std::array<Vec3, 3> v = mesh.corners(f);
    const double h[3] = {(v[0] - p).dot(axis), (v[1] - p).dot(axis), (v[2] - p).dot(axis)};
    if ((h[0] > 0 && h[1] > 0 && h[2] > 0) || (h[0] < 0 && h[1] < 0 && h[2] < 0)) continue;
    Vec3 ends[2];
    int found = 0;
    for (int i = 0; i < 3 && found < 2; ++i) {
      const int k = (i + 1) % 3;
      if ((h[i] < 0) == (h[k] < 0) && h[i] != 0) continue;  // no crossing on this edge
      const double d = h[i] - h[k];
      const Vec3 q = v[i] + (d == 0 ? 0 : h[i] / d) * (v[k] - v[i]);
      if (found == 1 && q == ends[0]) continue;
      ends[found++] = q;
    }
    // the crossing lies in the plane through p, so its distance to p is the section's
    if (found < 2 || (closest_point_on_segment(p, ends[0], ends[1]) - p).squaredNorm() > reach * reach) continue;
    out.push_back({plane(ends[0]), plane(ends[1])});
  }
  return out;
}

/// Distance along the unit direction u from the origin to the nearest segment; +inf if none.
double nearest_hit(const std::vector<Segment>& segments, const Vec2& u) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& g : segments) {
    // origin + t u = a + s (b - a)
    const Vec2 ab = g.b - g.a;
    const double den = u.x() * ab.y() - u.y() * ab.x();
    if (den == 0) continue;
    const double t = (g.a.x() * ab.y() - g.a.y() * ab.x()) / den;
    const double s = (g.a.x() * u.y() - g.a.y() * u.x()) / den;
    if (t > 0 && s >= 0 && s <= 1 && t < best) best = t;
  }
  return best;
}

/// One round of cross_section_centre over the faces `near`.
Vec3 centre_among(const Mesh& mesh, const std::vector<std::size_t>& near, const Vec3& p, const Vec3& axis,
                  const LimbCentringOptions& options) {
  const Vec3 n = axis.normalized();
  const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  const std::vector<Segment> segments = section_segments(mesh, near, p, n, e1, e2, options.max_hit);
  const int pairs = options.rays / 2;
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Vec2 rhs = Vec2::Zero();
  int hits = 0;
  for (int k = 0; k < pairs; ++k) {
    const double a = M_PI * k / pairs;
    const Vec2 u(std::cos(a), std::sin(a));
    const double forward = nearest_hit(segments, u), backward = nearest_hit(segments, -u);
    if (!(forward <= options.max_hit && backward <= options.max_hit)) continue;
    normal += u * u.transpose();
    rhs += 0.5 * (forward - backward) * u;
    ++hits;
  }
  if (hits < options.min_pairs) return p;
  const Vec2 c = normal.ldlt().solve(rhs);
  return p + c.x() * e1 + c.y() * e2;
}

}  // namespace

Vec3 cross_section_centre(const Mesh& mesh, const Vec3& p, const Vec3& axis, const LimbCentringOptions& options) {
  return centre_among(mesh, faces_near(mesh, {p}, options.max_hit)[0], p, axis, options);
}

std::vector<std::string> axial_joints(Category category) {
  switch (category) {
    case Category::body:
      return {"left_knee",  "right_knee",  "left_ankle", "right_ankle", "left_elbow",
              "right_elbow", "left_wrist", "right_wrist", "left_hand",  "right_hand"};
    case Category::hand: {
      std::vector<std::string> out = {"thumb3", "thumb4"};
      for (const char* finger : kHandFingers)
        for (int k = 2; k <= 4; ++k) out.push_back(finger + std::to_string(k));
      return out;
    }
    case Category::quadruped: {
      std::vector<std::string> out;
      for (const char* leg : {"front_left", "front_right", "hind_left", "hind_right"})
        for (const char* joint : {"_lower", "_ankle", "_paw"}) out.push_back(std::string(leg) + joint);
      for (int k = 2; k <= 6; ++k) out.push_back("tail" + std::to_string(k));
      return out;
    }
  }
  return {};
}

int centre_joints_in_limbs(Skeleton& s, const Mesh& mesh, const LimbCentringOptions& options) {
  const std::optional<Category> category = find_category(s.category);
  if (!category) return 0;
  const std::vector<std::string> names = axial_joints(*category);
  const CategoryLayout layout = category_layout(*category);
  const std::vector<BendLead> leads = bend_leads(*category);
  const int n = int(s.joints.size());
  const std::vector<std::vector<int>> children = s.children();
  // the joints to centre and their axes: the mean direction of their bones
  std::vector<int> centred;
  std::vector<Vec3> starts, axes, leans;  // leans: the lead's offset from the centre
  for (int j = 0; j < n; ++j) {
    const int parent = s.joints[j].parent;
    if (parent < 0 || parent >= n || std::find(names.begin(), names.end(), s.joints[j].name) == names.end()) continue;
    const Vec3 in = (s.joints[j].pos - s.joints[parent].pos).normalized();
    const Vec3 out = children[j].size() == 1 ? (s.joints[children[j][0]].pos - s.joints[j].pos).normalized() : in;
    const Vec3 axis = in + out;
    if (!axis.allFinite() || axis.squaredNorm() < 1e-12) continue;
    // toward the outside of the bend, normal to the axis (in - out is, both being unit)
    const Vec3 outside = in - out;
    const double bend = std::acos(std::clamp(in.dot(out), -1.0, 1.0));
    const int l = layout.find_joint(s.joints[j].name);  // -1 for a generic name (no lead)
    const double lead = l >= 0 ? leads[l].at(bend) : 0.0;
    const Vec3 lean = outside.norm() > 1e-9 ? lead * outside.normalized() : Vec3::Zero().eval();
    centred.push_back(j), starts.push_back(s.joints[j].pos), axes.push_back(axis), leans.push_back(lean);
  }
  // every round stays within `reach` of the start, so its sections lie among these faces
  const std::vector<std::vector<std::size_t>> near = faces_near(mesh, starts, options.max_hit + options.reach);
  int moved = 0;
  for (std::size_t i = 0; i < centred.size(); ++i) {
    Vec3 p = starts[i];
    for (int r = 0; r < options.rounds && (p - starts[i]).norm() <= options.reach; ++r)
      p = centre_among(mesh, near[i], p, axes[i], options);
    if (p == starts[i] || (p - starts[i]).norm() > options.reach) continue;
    s.joints[centred[i]].pos = p + leans[i];
    ++moved;
  }
  return moved;
}

}  // namespace supple
