#pragma once
// Joint layouts of the three categories and their split into branches (DESIGN 8, paper Fig. 4),
// as data in one place; the generator, heatmaps, networks, names and metrics all read it.
//   body:      the SMPL 24-joint layout, root pelvis, 5 branches
//   hand:      25 joints, the OpenXR / WebXR hand less its palm and in its order: the wrist, the
//              thumb's CMC, MCP, IP and tip (thumb1-4), each finger's metacarpal base, MCP, PIP,
//              DIP and tip (index0-4, ...); root wrist, 5 branches
//   quadruped: a SMAL-style 38-joint layout (spine, neck and head, 4 legs with paws, tail,
//              two ears of 3 joints, as game rigs have them; no joint in the muzzle, which no
//              rig of real animals has), root at the pelvis, 9 branches; the tail's length is free
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace supple {

enum class Category { body, hand, quadruped };

/// A non-overlapping proximal-to-distal chain of joints hanging from a junction joint.
struct Branch {
  std::string name;
  int junction = -1;           ///< the joint the chain attaches to (not part of the chain)
  std::vector<int> joints;     ///< chain, proximal first; each joint's parent is the previous one
};

struct CategoryLayout {
  Category category;
  std::vector<std::string> joint_names;
  std::vector<int> parents;    ///< per joint, -1 for the root
  int root = 0;
  std::vector<Branch> branches;
  /// Branches that look alike beyond mirror pairs, by index into `branches` (the hand's five
  /// fingers, the quadruped's four legs; none for the body).
  std::vector<std::vector<int>> alike_branches;

  int num_joints() const { return int(joint_names.size()); }
  int num_branches() const { return int(branches.size()); }
  /// The branches' names in layout order (the channel groups of a LocNet's maps).
  std::vector<std::string> branch_names() const;
  /// Index of a joint by name; throws InvalidArgument if absent.
  int joint(const std::string& name) const;
  /// The same without throwing: -1 if absent (a generic name of an adaptive chain).
  int find_joint(const std::string& name) const;
};

/// The name of a joint's mirror image: the first "left" becomes "right" or the first "right"
/// "left"; other names stay.
std::string mirrored_name(std::string name);

/// The hand layout's four fingers after the thumb, by branch name in layout order (their joints
/// are <finger>0, the metacarpal base, to <finger>4, the tip).
inline constexpr std::array<const char*, 4> kHandFingers = {"index", "middle", "ring", "pinky"};

/// Per joint, its mirror image's index (left_* <-> right_*, *_left_* <-> *_right_*), itself for
/// joints on the midline. A canonical frame cannot tell a nearly symmetric shape's left from its
/// right, so training may compare against the mirrored labelling too.
std::vector<int> mirror_joints(const CategoryLayout& layout);

/// Every joint of the layout, each parent before its children (breadth-first from the root).
std::vector<int> parents_first(const CategoryLayout& layout);

/// The same for any forest given by parent indices (-1: a root): breadth-first from the roots
/// in index order. Joints with no root above them (a parent out of range, a cycle) are left out.
std::vector<int> parents_first(const std::vector<int>& parents);

/// A joint whose place a closer view of the surface about it refines (profile/zoom_view.h, the
/// zoom module of train/training_sample.h), with a second joint that view also sees (its
/// "child": a neighbour along the limb, which may lie outside the view).
struct ZoomGroup {
  std::string joint, child;
};
/// body: each wrist with its hand, each ankle with its foot; hand: each finger's last two joints
/// but the tip (thumb3; index2 and index3 ...) with the next one; none for quadrupeds.
std::vector<ZoomGroup> zoom_groups(Category category);

/// The layout of a category (built once per call; cheap).
CategoryLayout category_layout(Category category);

/// "body" | "hand" | "quadruped" -> Category; throws InvalidArgument naming the accepted values.
Category parse_category(const std::string& name);
/// The same without throwing: nullopt for any other name (a skeleton's empty category).
std::optional<Category> find_category(const std::string& name);
const char* category_name(Category category);

/// Checks the layout's invariants (tree rooted at `root`, branches cover every non-root joint
/// exactly once, chains follow parents, junctions precede their chains, alike branches exist and
/// have equal lengths); throws InvalidArgument.
void validate_layout(const CategoryLayout& layout);

}  // namespace supple
