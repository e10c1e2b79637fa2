#include "skeleton/anatomical_sides.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <vector>

#include "category/category_layout.h"

namespace supple {

namespace {

using Index = std::unordered_map<std::string, int>;

Index index_by_name(const Skeleton& s) {
  Index index;
  for (std::size_t j = 0; j < s.joints.size(); ++j) index.emplace(s.joints[j].name, int(j));
  return index;
}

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

std::optional<Vec3> body_left(const Skeleton& s, const Index& at) {
  for (const char* name : {"pelvis", "spine3"})
    if (!at.count(name)) return std::nullopt;
  const auto pos = [&](const std::string& name) { return s.joints[at.at(name)].pos; };
  Vec3 forward = Vec3::Zero();
  for (const std::string side : {"left_", "right_"}) {
    for (const char* leg : {"hip", "knee", "ankle", "foot"})
      if (!at.count(side + leg)) return std::nullopt;
    forward += pos(side + "foot") - pos(side + "ankle");
    forward += pos(side + "knee") - 0.5 * (pos(side + "hip") + pos(side + "ankle"));
  }
  return left_of(pos("spine3") - pos("pelvis"), forward);
}

std::optional<Vec3> quadruped_left(const Skeleton& s, const Index& at) {
  if (!at.count("pelvis") || !at.count("neck1")) return std::nullopt;
  const auto spine = mean_of(s, [](const std::string& n) { return n.rfind("spine", 0) == 0; });
  const auto paws = mean_of(s, [](const std::string& n) { return n.size() > 4 && n.compare(n.size() - 4, 4, "_paw") == 0; });
  if (!spine || !paws) return std::nullopt;
  return left_of(*spine - *paws, s.joints[at.at("neck1")].pos - s.joints[at.at("pelvis")].pos);
}

std::optional<Vec3> anatomical_left(const Skeleton& s, const Index& at) {
  if (s.category == "body") return body_left(s, at);
  if (s.category == "quadruped") return quadruped_left(s, at);
  return std::nullopt;
}

}  // namespace

std::optional<Vec3> anatomical_left(const Skeleton& s) { return anatomical_left(s, index_by_name(s)); }

std::optional<Handedness> hand_handedness(const Skeleton& s) {
  if (s.category != "hand") return std::nullopt;
  const Index at = index_by_name(s);
  for (const char* name : {"wrist", "thumb2", "index1", "middle1", "pinky1"})
    if (!at.count(name)) return std::nullopt;
  const auto pos = [&](const std::string& name) { return s.joints[at.at(name)].pos; };
  const Vec3 wrist = pos("wrist");
  const Vec3 normal = (pos("middle1") - wrist).cross(pos("index1") - pos("pinky1"));
  if (normal.norm() < 1e-12) return std::nullopt;
  const Vec3 n = normal.normalized();
  double sum = (pos("thumb2") - wrist).dot(n);
  for (const std::string finger : {"index", "middle", "ring", "pinky"}) {
    if (!at.count(finger + "1") || !at.count(finger + "4")) return std::nullopt;
    sum += (pos(finger + "4") - pos(finger + "1")).dot(n);
  }
  if (sum == 0) return std::nullopt;
  return sum > 0 ? Handedness::left : Handedness::right;
}

const char* handedness_name(Handedness h) { return h == Handedness::left ? "left" : "right"; }

int name_sides_anatomically(Skeleton& s) {
  const Index at = index_by_name(s);
  const std::optional<Vec3> left = anatomical_left(s, at);
  if (!left) return 0;
  const int n = int(s.joints.size());
  std::vector<std::vector<int>> children(n);
  for (int j = 0; j < n; ++j)
    if (s.joints[j].parent >= 0 && s.joints[j].parent < n) children[s.joints[j].parent].push_back(j);
  const auto partner = [&](int j) {
    const auto it = at.find(mirrored_name(s.joints[j].name));
    return it == at.end() || it->second == j ? -1 : it->second;
  };
  int swapped = 0;
  for (int a = 0; a < n; ++a) {
    const Joint& ja = s.joints[a];
    const int b = partner(a);
    if (b < 0 || ja.name.find("left") == std::string::npos || ja.parent < 0 || ja.parent >= n) continue;
    if (partner(ja.parent) >= 0 || s.joints[b].parent != ja.parent) continue;  // not a limb's first joint
    // the limb's first two joints against the partner's
    Vec3 side = ja.pos - s.joints[b].pos;
    for (int c : children[a])
      if (const int d = partner(c); d >= 0 && s.joints[d].parent == b) {
        side += s.joints[c].pos - s.joints[d].pos;
        break;
      }
    if (side.dot(*left) >= 0) continue;
    // swap the chains, parents first
    std::vector<int> stack = {a};
    while (!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      const int y = partner(x);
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
