#include "skeleton/anatomical_sides.h"

#include <algorithm>
#include <array>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "category/category_layout.h"
#include "skeleton/limb_pairs.h"

namespace supple {

namespace {

/// Mean position of the joints whose name passes `keep`; nullopt when there are none.
template <class Keep>
std::optional<Vec3> mean_of(const Skeleton& s, Keep keep) {
  Vec3 sum = Vec3::Zero();
  int n = 0;
  for (const Joint& j : s.joints)
    if (keep(j.name)) sum += j.pos, ++n;
  if (n == 0) return std::nullopt;
  return sum / n;
}

/// up x forward, forward made orthogonal to up first; nullopt when degenerate.
std::optional<Vec3> left_of(const Vec3& up_raw, const Vec3& forward_raw) {
  if (up_raw.norm() < 1e-12) return std::nullopt;
  const Vec3 up = up_raw.normalized();
  const Vec3 forward = forward_raw - forward_raw.dot(up) * up;
  if (forward.norm() < 1e-9 * std::max(1.0, forward_raw.norm())) return std::nullopt;
  return up.cross(forward).normalized();
}

/// Each point's nearest joint (index into s.joints).
std::vector<int> nearest_joints(const Skeleton& s, const std::vector<Vec3>& points) {
  std::vector<int> nearest(points.size(), -1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < s.joints.size(); ++j)
      if (const double d = (points[i] - s.joints[j].pos).squaredNorm(); d < best) best = d, nearest[i] = int(j);
  }
  return nearest;
}

/// The mean, across the unit `axis`, of the offsets from `origin` of the points whose nearest
/// joint is one of `owners` and that lie beyond the plane through `origin` normal to `axis`
/// (`beyond`) or before it (!`beyond`); nullopt when there are none.
std::optional<Vec3> mean_offset_across(const std::vector<Vec3>& points, const std::vector<int>& nearest,
                                       std::initializer_list<int> owners, const Vec3& origin, const Vec3& axis,
                                       bool beyond) {
  Vec3 sum = Vec3::Zero();
  int n = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (std::find(owners.begin(), owners.end(), nearest[i]) == owners.end()) continue;
    const Vec3 d = points[i] - origin;
    if ((d.dot(axis) >= 0) != beyond) continue;
    sum += d - d.dot(axis) * axis, ++n;
  }
  if (n == 0) return std::nullopt;
  return Vec3(sum / n);
}

/// The unit vector from a to b; zero when they coincide.
Vec3 direction(const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  return d.norm() > 0 ? Vec3(d.normalized()) : Vec3::Zero();
}

/// Where the feet's surface lies off the shins' (`legs`: knee, ankle, foot per leg): per leg
/// the mean offset across knee -> ankle of the points nearest the ankle or foot joint beyond the
/// ankle, less that of the points nearest the ankle before it (so that a joint off the limb's
/// axis does not count), summed.
Vec3 feet_surface_lean(const Skeleton& s, const std::vector<std::array<int, 3>>& legs, const std::vector<Vec3>& surface) {
  const std::vector<int> nearest = nearest_joints(s, surface);
  Vec3 lean = Vec3::Zero();
  for (const auto& [knee, ankle, foot] : legs) {
    const Vec3& at = s.joints[ankle].pos;
    const Vec3 shin = direction(s.joints[knee].pos, at);
    const auto foot_part = mean_offset_across(surface, nearest, {ankle, foot}, at, shin, true);
    const auto shin_part = mean_offset_across(surface, nearest, {ankle}, at, shin, false);
    if (foot_part && shin_part) lean += *foot_part - *shin_part;
  }
  return lean;
}

std::optional<Vec3> body_left(const Skeleton& s, const std::vector<Vec3>& surface) {
  const int pelvis = s.find_joint("pelvis"), spine3 = s.find_joint("spine3");
  if (pelvis < 0 || spine3 < 0) return std::nullopt;
  const auto pos = [&](int j) { return s.joints[j].pos; };
  std::vector<std::array<int, 3>> legs;
  Vec3 feet = Vec3::Zero(), knees = Vec3::Zero();
  for (const std::string side : {"left_", "right_"}) {
    const int hip = s.find_joint(side + "hip"), knee = s.find_joint(side + "knee");
    const int ankle = s.find_joint(side + "ankle"), foot = s.find_joint(side + "foot");
    if (hip < 0 || knee < 0 || ankle < 0 || foot < 0) return std::nullopt;
    legs.push_back({knee, ankle, foot});
    feet += pos(foot) - pos(ankle);
    knees += pos(knee) - 0.5 * (pos(hip) + pos(ankle));
  }
  const Vec3 up = direction(pos(pelvis), pos(spine3));
  const auto across_up = [&](const Vec3& v) { return Vec3(v - v.dot(up) * up); };
  Vec3 forward = feet + knees;
  if (across_up(feet).dot(across_up(knees)) <= 0) forward += feet_surface_lean(s, legs, surface);
  return left_of(pos(spine3) - pos(pelvis), forward);
}

std::optional<Vec3> quadruped_left(const Skeleton& s) {
  const int pelvis = s.find_joint("pelvis"), neck1 = s.find_joint("neck1");
  if (pelvis < 0 || neck1 < 0) return std::nullopt;
  const auto spine = mean_of(s, [](const std::string& n) { return n.rfind("spine", 0) == 0; });
  const auto paws = mean_of(s, [](const std::string& n) { return n.size() > 4 && n.compare(n.size() - 4, 4, "_paw") == 0; });
  if (!spine || !paws) return std::nullopt;
  return left_of(*spine - *paws, s.joints[neck1].pos - s.joints[pelvis].pos);
}

}  // namespace

std::optional<Vec3> anatomical_left(const Skeleton& s, const std::vector<Vec3>& surface) {
  if (s.category == "body") return body_left(s, surface);
  if (s.category == "quadruped") return quadruped_left(s);
  return std::nullopt;
}

std::optional<Handedness> hand_handedness(const Skeleton& s) {
  if (s.category != "hand") return std::nullopt;
  for (const char* name : {"wrist", "thumb2", "index1", "middle1", "pinky1"})
    if (s.find_joint(name) < 0) return std::nullopt;
  const auto pos = [&](const std::string& name) { return s.joints[s.find_joint(name)].pos; };
  const Vec3 wrist = pos("wrist");
  const Vec3 normal = (pos("middle1") - wrist).cross(pos("index1") - pos("pinky1"));
  if (normal.norm() < 1e-12) return std::nullopt;
  const Vec3 n = normal.normalized();
  double sum = (pos("thumb2") - wrist).dot(n);
  for (const std::string finger : kHandFingers) {
    if (s.find_joint(finger + "1") < 0 || s.find_joint(finger + "4") < 0) return std::nullopt;
    sum += (pos(finger + "4") - pos(finger + "1")).dot(n);
  }
  if (sum == 0) return std::nullopt;
  return sum > 0 ? Handedness::left : Handedness::right;
}

const char* handedness_name(Handedness h) { return h == Handedness::left ? "left" : "right"; }

int name_sides_anatomically(Skeleton& s, const std::vector<Vec3>& surface) {
  const std::optional<Vec3> left = anatomical_left(s, surface);
  if (!left) return 0;
  const int n = int(s.joints.size());
  const std::vector<std::vector<int>> children = s.children();
  const LimbPairs limbs = find_limb_pairs(s);
  const std::vector<int>& partner = limbs.partner;
  // joints compared per limb: a body's first two (its arms may cross the midline further down),
  // an animal's whole chains
  const int depth = s.category == "quadruped" ? n : 2;
  int swapped = 0;
  for (const auto& [a, b] : limbs.roots) {
    Vec3 side = Vec3::Zero();
    for (int x = a, y = b, k = 0; x >= 0 && y >= 0 && k < depth; ++k) {
      side += s.joints[x].pos - s.joints[y].pos;
      int next_x = -1, next_y = -1;
      for (int c : children[x])
        if (const int d = partner[c]; d >= 0 && s.joints[d].parent == y) {
          next_x = c, next_y = d;
          break;
        }
      x = next_x, y = next_y;
    }
    if (side.dot(*left) >= 0) continue;
    // swap the chains, parents first
    std::vector<int> stack = {a};
    while (!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      const int y = partner[x];
      if (y < 0) continue;
      std::swap(s.joints[x].pos, s.joints[y].pos);
      std::swap(s.joints[x].confidence, s.joints[y].confidence);
      for (int c : children[x]) stack.push_back(c);
    }
    ++swapped;
  }
  return swapped;
}

}  // namespace supple
