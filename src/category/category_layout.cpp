#include "category/category_layout.h"

#include <algorithm>

#include "core/errors.h"

namespace supple {

namespace {

/// Builds a layout from (name, parent name) pairs, in order, and branches given by joint names.
struct LayoutBuilder {
  CategoryLayout layout;
  explicit LayoutBuilder(Category c) { layout.category = c; }
  LayoutBuilder& joint(const std::string& name, const std::string& parent) {
    layout.joint_names.push_back(name);
    layout.parents.push_back(parent.empty() ? -1 : layout.joint(parent));
    return *this;
  }
  LayoutBuilder& branch(const std::string& name, const std::string& junction, const std::vector<std::string>& chain) {
    Branch b;
    b.name = name;
    b.junction = layout.joint(junction);
    for (const std::string& j : chain) b.joints.push_back(layout.joint(j));
    layout.branches.push_back(b);
    return *this;
  }
};

CategoryLayout body_layout() {
  LayoutBuilder b(Category::body);
  b.joint("pelvis", "").joint("left_hip", "pelvis").joint("right_hip", "pelvis").joint("spine1", "pelvis")
      .joint("left_knee", "left_hip").joint("right_knee", "right_hip").joint("spine2", "spine1")
      .joint("left_ankle", "left_knee").joint("right_ankle", "right_knee").joint("spine3", "spine2")
      .joint("left_foot", "left_ankle").joint("right_foot", "right_ankle").joint("neck", "spine3")
      .joint("left_collar", "spine3").joint("right_collar", "spine3").joint("head", "neck")
      .joint("left_shoulder", "left_collar").joint("right_shoulder", "right_collar")
      .joint("left_elbow", "left_shoulder").joint("right_elbow", "right_shoulder")
      .joint("left_wrist", "left_elbow").joint("right_wrist", "right_elbow")
      .joint("left_hand", "left_wrist").joint("right_hand", "right_wrist");
  b.branch("left_leg", "pelvis", {"left_hip", "left_knee", "left_ankle", "left_foot"})
      .branch("right_leg", "pelvis", {"right_hip", "right_knee", "right_ankle", "right_foot"})
      .branch("spine", "pelvis", {"spine1", "spine2", "spine3", "neck", "head"})
      .branch("left_arm", "spine3", {"left_collar", "left_shoulder", "left_elbow", "left_wrist", "left_hand"})
      .branch("right_arm", "spine3", {"right_collar", "right_shoulder", "right_elbow", "right_wrist", "right_hand"});
  return b.layout;
}

CategoryLayout hand_layout() {
  LayoutBuilder b(Category::hand);
  b.joint("wrist", "");
  // the thumb from its metacarpal's base (CMC), the fingers from theirs (0) through the
  // knuckle (1) to the tip (4): the OpenXR / WebXR hand joints less the palm
  const std::vector<std::pair<std::string, std::vector<std::string>>> fingers = {
      {"thumb", {"thumb1", "thumb2", "thumb3", "thumb4"}},
      {"index", {"index0", "index1", "index2", "index3", "index4"}},
      {"middle", {"middle0", "middle1", "middle2", "middle3", "middle4"}},
      {"ring", {"ring0", "ring1", "ring2", "ring3", "ring4"}},
      {"pinky", {"pinky0", "pinky1", "pinky2", "pinky3", "pinky4"}}};
  for (const auto& [finger, chain] : fingers) {
    std::string parent = "wrist";
    for (const std::string& j : chain) b.joint(j, parent), parent = j;
  }
  for (const auto& [finger, chain] : fingers) b.branch(finger, "wrist", chain);
  b.layout.alike_branches = {{0, 1, 2, 3, 4}};
  return b.layout;
}

CategoryLayout quadruped_layout() {
  LayoutBuilder b(Category::quadruped);
  b.joint("pelvis", "");
  std::string parent = "pelvis";
  for (int k = 1; k <= 6; ++k) b.joint("spine" + std::to_string(k), parent), parent = "spine" + std::to_string(k);
  b.joint("neck1", "spine6").joint("neck2", "neck1").joint("head", "neck2");
  const std::vector<std::pair<std::string, std::string>> legs = {
      {"front_left", "spine6"}, {"front_right", "spine6"}, {"hind_left", "pelvis"}, {"hind_right", "pelvis"}};
  for (const auto& [leg, at] : legs) {
    b.joint(leg + "_upper", at).joint(leg + "_lower", leg + "_upper").joint(leg + "_ankle", leg + "_lower")
        .joint(leg + "_paw", leg + "_ankle");
  }
  parent = "pelvis";
  for (int k = 1; k <= 6; ++k) b.joint("tail" + std::to_string(k), parent), parent = "tail" + std::to_string(k);
  // ears last (a model's record names its output maps, so a warm start matches them by name)
  for (const char* side : {"left", "right"}) {
    parent = "head";
    for (int k = 1; k <= 3; ++k) {
      const std::string j = std::string(side) + "_ear" + std::to_string(k);
      b.joint(j, parent), parent = j;
    }
  }
  b.branch("torso", "pelvis", {"spine1", "spine2", "spine3", "spine4", "spine5", "spine6"})
      .branch("head", "spine6", {"neck1", "neck2", "head"});
  for (const auto& [leg, at] : legs)
    b.branch(leg + "_leg", at, {leg + "_upper", leg + "_lower", leg + "_ankle", leg + "_paw"});
  b.branch("tail", "pelvis", {"tail1", "tail2", "tail3", "tail4", "tail5", "tail6"})
      .branch("left_ear", "head", {"left_ear1", "left_ear2", "left_ear3"})
      .branch("right_ear", "head", {"right_ear1", "right_ear2", "right_ear3"});
  b.layout.alike_branches = {{2, 3, 4, 5}};  // the four legs
  return b.layout;
}

}  // namespace

std::string mirrored_name(std::string name) {
  for (const auto& [a, b] : {std::pair<std::string, std::string>{"left", "right"}, {"right", "left"}}) {
    const auto pos = name.find(a);
    if (pos != std::string::npos) return name.replace(pos, a.size(), b);
  }
  return name;
}

std::vector<int> mirror_joints(const CategoryLayout& layout) {
  std::vector<int> mirror(layout.num_joints());
  for (int j = 0; j < layout.num_joints(); ++j) {
    const int m = layout.find_joint(mirrored_name(layout.joint_names[j]));
    mirror[j] = m < 0 ? j : m;
  }
  return mirror;
}

int CategoryLayout::find_joint(const std::string& name) const {
  const auto it = std::find(joint_names.begin(), joint_names.end(), name);
  return it == joint_names.end() ? -1 : int(it - joint_names.begin());
}

int CategoryLayout::joint(const std::string& name) const {
  const int j = find_joint(name);
  if (j < 0) throw InvalidArgument("no joint named '" + name + "' in the layout");
  return j;
}

CategoryLayout category_layout(Category c) {
  switch (c) {
    case Category::body: return body_layout();
    case Category::hand: return hand_layout();
    case Category::quadruped: return quadruped_layout();
  }
  throw InvalidArgument("unknown category");
}

std::optional<Category> find_category(const std::string& name) {
  if (name == "body") return Category::body;
  if (name == "hand") return Category::hand;
  if (name == "quadruped") return Category::quadruped;
  return std::nullopt;
}

Category parse_category(const std::string& name) {
  if (const std::optional<Category> c = find_category(name)) return *c;
  throw InvalidArgument("unknown category '" + name + "' (expected body, hand or quadruped)");
}

const char* category_name(Category c) {
  return c == Category::body ? "body" : c == Category::hand ? "hand" : "quadruped";
}

void validate_layout(const CategoryLayout& l) {
  const int n = l.num_joints();
  SUPPLE_CHECK(int(l.parents.size()) == n && n > 0, "layout: one parent per joint");
  SUPPLE_CHECK(l.root >= 0 && l.root < n && l.parents[l.root] == -1, "layout: the root has no parent");
  for (int j = 0; j < n; ++j) {
    SUPPLE_CHECK(j == l.root || (l.parents[j] >= 0 && l.parents[j] < j), "layout: parents precede children");
  }
  std::vector<int> seen(n, 0);
  for (const Branch& b : l.branches) {
    SUPPLE_CHECK(!b.joints.empty() && b.junction >= 0 && b.junction < n, "layout: branch without joints or junction");
    int prev = b.junction;
    for (int j : b.joints) {
      SUPPLE_CHECK(j >= 0 && j < n && l.parents[j] == prev, "layout: branch '" + b.name + "' does not follow parents");
      ++seen[j];
      prev = j;
    }
  }
  for (int j = 0; j < n; ++j)
    SUPPLE_CHECK(seen[j] == (j == l.root ? 0 : 1), "layout: joint '" + l.joint_names[j] + "' not in exactly one branch");
  for (const std::vector<int>& alike : l.alike_branches)
    for (int b : alike) SUPPLE_CHECK(b >= 0 && b < l.num_branches(), "layout: alike branch out of range");
}

std::vector<std::string> CategoryLayout::branch_names() const {
  std::vector<std::string> names;
  for (const Branch& b : branches) names.push_back(b.name);
  return names;
}

std::vector<int> parents_first(const std::vector<int>& parents) {
  std::vector<int> order;
  for (int j = 0; j < int(parents.size()); ++j)
    if (parents[j] < 0) order.push_back(j);
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int j = 0; j < int(parents.size()); ++j)
      if (parents[j] == order[k]) order.push_back(j);
  return order;
}

std::vector<int> parents_first(const CategoryLayout& layout) { return parents_first(layout.parents); }

std::vector<ZoomGroup> zoom_groups(Category c) {
  if (c == Category::hand) {
    std::vector<ZoomGroup> g = {{"thumb3", "thumb4"}};
    for (const char* f : {"index", "middle", "ring", "pinky"})
      for (int k : {3, 2}) g.push_back({f + std::to_string(k), f + std::to_string(k + 1)});
    return g;
  }
  if (c != Category::body) return {};
  return {{"left_wrist", "left_hand"}, {"right_wrist", "right_hand"}, {"left_ankle", "left_foot"}, {"right_ankle", "right_foot"}};
}

}  // namespace supple
