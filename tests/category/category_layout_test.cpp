#include "category/category_layout.h"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "core/errors.h"

namespace supple {
namespace {

TEST(CategoryLayout, SizesRootsAndBranches) {
  const CategoryLayout body = category_layout(Category::body);
  EXPECT_EQ(body.num_joints(), 24);
  EXPECT_EQ(body.joint_names[body.root], "pelvis");
  EXPECT_EQ(body.num_branches(), 5);
  EXPECT_EQ(body.joint("left_wrist"), 20);  // SMPL order
  EXPECT_EQ(body.parents[body.joint("head")], body.joint("neck"));
  EXPECT_EQ(body.branch_names(), (std::vector<std::string>{"left_leg", "right_leg", "spine", "left_arm", "right_arm"}));

  const CategoryLayout hand = category_layout(Category::hand);
  EXPECT_EQ(hand.num_joints(), 25);
  EXPECT_EQ(hand.joint("index0"), 5);  // OpenXR order: wrist, thumb 1-4, index 0-4 from 5, ...
  EXPECT_EQ(hand.joint("pinky4"), 24);
  EXPECT_EQ(hand.parents[hand.joint("index1")], hand.joint("index0"));
  EXPECT_EQ(hand.parents[hand.joint("thumb1")], hand.joint("wrist"));
  EXPECT_EQ(hand.num_branches(), 5);

  const CategoryLayout quad = category_layout(Category::quadruped);
  EXPECT_EQ(quad.num_joints(), 38);
  EXPECT_EQ(quad.num_branches(), 9);
  EXPECT_EQ(quad.joint("tail6"), 31);  // the ears come last
  EXPECT_EQ(quad.parents[quad.joint("left_ear1")], quad.joint("head"));
}

TEST(CategoryLayout, FindJointIsMinusOneForAnUnknownName) {
  const CategoryLayout body = category_layout(Category::body);
  EXPECT_EQ(body.find_joint("left_wrist"), 20);
  EXPECT_EQ(body.find_joint("left_arm2_3"), -1);
  EXPECT_EQ(body.find_joint(""), -1);
  EXPECT_THROW(body.joint("left_arm2_3"), InvalidArgument);
}

TEST(CategoryLayout, BranchesCoverEveryJointExactlyOnce) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout l = category_layout(c);
    EXPECT_NO_THROW(validate_layout(l)) << category_name(c);
    std::vector<int> count(l.num_joints(), 0);
    for (const Branch& b : l.branches)
      for (int j : b.joints) ++count[j];
    for (int j = 0; j < l.num_joints(); ++j) EXPECT_EQ(count[j], j == l.root ? 0 : 1) << l.joint_names[j];
  }
}

TEST(CategoryLayout, ValidationCatchesBrokenLayouts) {
  CategoryLayout l = category_layout(Category::hand);
  l.branches[0].joints.pop_back();  // thumb4 uncovered
  EXPECT_THROW(validate_layout(l), InvalidArgument);
  l = category_layout(Category::hand);
  std::swap(l.branches[1].joints[0], l.branches[1].joints[1]);  // chain out of order
  EXPECT_THROW(validate_layout(l), InvalidArgument);
  l = category_layout(Category::hand);
  l.alike_branches = {{0, 5}};  // no branch 5
  EXPECT_THROW(validate_layout(l), InvalidArgument);
}

TEST(CategoryLayout, ParsesNames) {
  EXPECT_EQ(parse_category("quadruped"), Category::quadruped);
  EXPECT_THROW(parse_category("dragon"), InvalidArgument);
  EXPECT_STREQ(category_name(parse_category("hand")), "hand");
}

TEST(CategoryLayout, MirrorJointsSwapLeftAndRight) {
  const CategoryLayout body = category_layout(Category::body);
  const std::vector<int> m = mirror_joints(body);
  EXPECT_EQ(m[body.joint("left_hip")], body.joint("right_hip"));
  EXPECT_EQ(m[body.joint("right_hand")], body.joint("left_hand"));
  EXPECT_EQ(m[body.joint("pelvis")], body.joint("pelvis"));
  for (int j = 0; j < body.num_joints(); ++j) EXPECT_EQ(m[m[j]], j);  // an involution
  const CategoryLayout q = category_layout(Category::quadruped);
  EXPECT_EQ(mirror_joints(q)[q.joint("hind_left_paw")], q.joint("hind_right_paw"));
  EXPECT_EQ(mirror_joints(q)[q.joint("left_ear3")], q.joint("right_ear3"));
  const CategoryLayout h = category_layout(Category::hand);
  const std::vector<int> mh = mirror_joints(h);
  for (int j = 0; j < h.num_joints(); ++j) EXPECT_EQ(mh[j], j);  // a hand has no mirror joints
}

TEST(CategoryLayout, TheFingersAndTheFourLegsAreTheAlikeBranches) {
  const auto names = [](const CategoryLayout& l) {
    std::vector<std::string> n;
    for (int b : l.alike_branches.at(0)) n.push_back(l.branches[b].name);
    return n;
  };
  const CategoryLayout h = category_layout(Category::hand), q = category_layout(Category::quadruped);
  ASSERT_EQ(h.alike_branches.size(), 1u);
  EXPECT_EQ(names(h), (std::vector<std::string>{"thumb", "index", "middle", "ring", "pinky"}));
  ASSERT_EQ(q.alike_branches.size(), 1u);
  EXPECT_EQ(names(q), (std::vector<std::string>{"front_left_leg", "front_right_leg", "hind_left_leg", "hind_right_leg"}));
  // the body's alike branches are mirror pairs, which mirror_joints covers
  EXPECT_TRUE(category_layout(Category::body).alike_branches.empty());
}

TEST(CategoryLayout, ParentsFirstListsEveryJointOnceAfterItsParent) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout l = category_layout(c);
    const std::vector<int> order = parents_first(l);
    ASSERT_EQ(int(order.size()), l.num_joints());
    std::vector<int> position(l.num_joints(), -1);
    for (std::size_t k = 0; k < order.size(); ++k) {
      ASSERT_EQ(position[order[k]], -1) << "twice: " << l.joint_names[order[k]];
      position[order[k]] = int(k);
    }
    for (int j = 0; j < l.num_joints(); ++j) {
      if (l.parents[j] >= 0) {
        EXPECT_LT(position[l.parents[j]], position[j]) << l.joint_names[j];
      }
    }
  }
}

// Any forest by parent indices: two roots breadth-first in index order; a joint whose parent is
// out of range and the members of a cycle have no root above them and are left out.
TEST(CategoryLayout, ParentsFirstOfAForestSkipsJointsWithoutARoot) {
  //                          0   1  2  3  4  5  6   7
  const std::vector<int> parents = {-1, 0, 6, 0, 9, 7, 1, 5};
  // 6 hangs from 1, 2 from 6; 4's parent is out of range; 5 and 7 form a cycle
  EXPECT_EQ(parents_first(parents), (std::vector<int>{0, 1, 3, 6, 2}));
  EXPECT_EQ(parents_first(std::vector<int>{1, -1, -1, 2}), (std::vector<int>{1, 2, 0, 3}));
}

// Every zoom group is a bone of its layout, the child the joint's child, each group once; a
// hand's groups reach every fingertip; quadrupeds have none.
TEST(CategoryLayout, ZoomGroupsAreBonesOfTheLayout) {
  for (Category c : {Category::body, Category::hand}) {
    const CategoryLayout l = category_layout(c);
    const std::vector<ZoomGroup> groups = zoom_groups(c);
    ASSERT_FALSE(groups.empty());
    std::set<std::pair<std::string, std::string>> seen;
    for (const ZoomGroup& g : groups) {
      const int j = l.joint(g.joint), k = l.joint(g.child);
      ASSERT_GE(j, 0) << g.joint;
      ASSERT_GE(k, 0) << g.child;
      EXPECT_EQ(l.parents[std::size_t(k)], j) << g.joint << " " << g.child;
      EXPECT_TRUE(seen.insert({g.joint, g.child}).second) << g.joint;
    }
  }
  for (const char* tip : {"thumb4", "index4", "middle4", "ring4", "pinky4"}) {
    const std::vector<ZoomGroup> g = zoom_groups(Category::hand);
    EXPECT_EQ(std::count_if(g.begin(), g.end(), [&](const ZoomGroup& z) { return z.child == tip; }), 1) << tip;
  }
  EXPECT_TRUE(zoom_groups(Category::quadruped).empty());
}

}  // namespace
}  // namespace supple
