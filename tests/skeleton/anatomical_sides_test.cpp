#include "skeleton/anatomical_sides.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "category/category_layout.h"
#include "core/random.h"
#include "../test_geometry.h"

namespace supple {
namespace {

/// A layout skeleton with positions by name (metres, +y up, +z forward, the character's left +x).
Skeleton layout_skeleton(Category category, const std::map<std::string, Vec3>& at) {
  const CategoryLayout layout = category_layout(category);
  Skeleton s;
  s.category = category_name(category);
  for (int j = 0; j < layout.num_joints(); ++j)
    s.joints.push_back({layout.joint_names[j], layout.parents[j], at.at(layout.joint_names[j]), true, 0.01 * j});
  return s;
}

/// Standing, knees a little bent forward, feet forward; the left limbs at +x.
Skeleton standing_body() {
  std::map<std::string, Vec3> at = {{"pelvis", {0, 1.0, 0}},  {"spine1", {0, 1.1, 0}}, {"spine2", {0, 1.2, 0}},
                                    {"spine3", {0, 1.35, 0}}, {"neck", {0, 1.5, 0}},  {"head", {0, 1.65, 0}}};
  for (const auto& [side, x] : {std::pair<std::string, double>{"left_", 1.0}, {"right_", -1.0}}) {
    at[side + "hip"] = {0.1 * x, 0.95, 0};
    at[side + "knee"] = {0.1 * x, 0.5, 0.03};
    at[side + "ankle"] = {0.1 * x, 0.08, 0};
    at[side + "foot"] = {0.1 * x, 0.02, 0.12};
    at[side + "collar"] = {0.05 * x, 1.4, 0};
    at[side + "shoulder"] = {0.18 * x, 1.42, 0};
    at[side + "elbow"] = {0.2 * x, 1.15, -0.02};
    at[side + "wrist"] = {0.22 * x, 0.9, 0.02};
    at[side + "hand"] = {0.22 * x, 0.82, 0.03};
  }
  return layout_skeleton(Category::body, at);
}

/// Standing on all fours along +z (head forward), back up; the left legs and ear at +x.
Skeleton standing_animal() {
  std::map<std::string, Vec3> at;
  at["pelvis"] = {0, 0.6, -0.4};
  for (int k = 1; k <= 6; ++k) at["spine" + std::to_string(k)] = {0, 0.62, -0.4 + 0.12 * k};
  at["neck1"] = {0, 0.7, 0.4}, at["neck2"] = {0, 0.8, 0.45}, at["head"] = {0, 0.9, 0.5};
  for (int k = 1; k <= 6; ++k) at["tail" + std::to_string(k)] = {0, 0.6 - 0.05 * k, -0.45 - 0.06 * k};
  for (const auto& [side, x] : {std::pair<std::string, double>{"left", 1.0}, {"right", -1.0}}) {
    for (const auto& [leg, z] : {std::pair<std::string, double>{"front_", 0.32}, {"hind_", -0.4}}) {
      at[leg + side + "_upper"] = {0.1 * x, 0.55, z};
      at[leg + side + "_lower"] = {0.1 * x, 0.35, z};
      at[leg + side + "_ankle"] = {0.1 * x, 0.12, z};
      at[leg + side + "_paw"] = {0.1 * x, 0.02, z + 0.04};
    }
    for (int k = 1; k <= 3; ++k) at[side + "_ear" + std::to_string(k)] = {0.04 * x * k, 0.95 + 0.03 * k, 0.48};
  }
  return layout_skeleton(Category::quadruped, at);
}

/// A random proper similarity of space: rotation, scale 0.1-10, shift within +-5.
struct Similarity {
  Mat3 rotation;
  double scale;
  Vec3 shift;
  Vec3 operator()(const Vec3& p) const { return scale * (rotation * p) + shift; }
};

Similarity random_similarity(Random& rng) {
  Similarity m;
  m.rotation = test::random_rotation(rng);
  m.scale = rng.uniform(0.1, 10);
  m.shift = Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
  return m;
}

/// The skeleton with every left/right pair's positions and confidences swapped (mirror-named).
Skeleton mirror_named(Skeleton s) {
  const Skeleton original = s;
  for (Joint& j : s.joints) {
    const std::string m = mirrored_name(j.name);
    for (const Joint& o : original.joints)
      if (o.name == m) j.pos = o.pos, j.confidence = o.confidence;
  }
  return s;
}

void expect_same(const Skeleton& a, const Skeleton& b) {
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    EXPECT_EQ(a.joints[j].name, b.joints[j].name);
    EXPECT_EQ(a.joints[j].parent, b.joints[j].parent);
    EXPECT_LT((a.joints[j].pos - b.joints[j].pos).norm(), 1e-12) << a.joints[j].name;
    EXPECT_DOUBLE_EQ(a.joints[j].confidence, b.joints[j].confidence) << a.joints[j].name;
  }
}

TEST(AnatomicalSides, TheLeftOfAStandingBodyAndAnimalIsPlusX) {
  for (const Skeleton& s : {standing_body(), standing_animal()}) {
    const auto left = anatomical_left(s);
    ASSERT_TRUE(left.has_value()) << s.category;
    EXPECT_LT((*left - Vec3(1, 0, 0)).norm(), 1e-9) << s.category;
  }
}

TEST(AnatomicalSides, RightlyNamedSkeletonsStayAsTheyAre) {
  for (const Skeleton& s : {standing_body(), standing_animal()}) {
    Skeleton t = s;
    EXPECT_EQ(name_sides_anatomically(t), 0);
    expect_same(t, s);
  }
}

// Mirror-named skeletons in any proper pose of the frame (rotation, scale, shift) get their
// names back: body 2 limb pairs (legs, arms), animal 3 (front legs, hind legs, ears).
TEST(AnatomicalSides, MirrorNamedSkeletonsAreRenamedInAnyFrame) {
  Random rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Similarity move = random_similarity(rng);
    for (const auto& [s, pairs] : {std::pair{standing_body(), 2}, {standing_animal(), 3}}) {
      Skeleton moved = s;
      for (Joint& j : moved.joints) j.pos = move(j.pos);
      Skeleton t = mirror_named(moved);
      EXPECT_EQ(name_sides_anatomically(t), pairs) << s.category;
      expect_same(t, moved);
    }
  }
}

// A limb pair named the wrong way round on its own (only the arms): only that pair swaps.
TEST(AnatomicalSides, EachLimbPairIsJudgedOnItsOwn) {
  const Skeleton s = standing_body();
  Skeleton t = s;
  for (const char* joint : {"collar", "shoulder", "elbow", "wrist", "hand"}) {
    Joint& l = t.joints[category_layout(Category::body).joint(std::string("left_") + joint)];
    Joint& r = t.joints[category_layout(Category::body).joint(std::string("right_") + joint)];
    std::swap(l.pos, r.pos);
  }
  EXPECT_EQ(name_sides_anatomically(t), 1);
  for (std::size_t j = 0; j < s.joints.size(); ++j) EXPECT_LT((t.joints[j].pos - s.joints[j].pos).norm(), 1e-12);
}

// An animal's front lower legs parsed across each other, the rest of the legs where they belong:
// judged by the whole chains, nothing swaps (by the first two joints alone the pair would).
TEST(AnatomicalSides, AnAnimalsLegPairIsJudgedByItsWholeChains) {
  Skeleton s = standing_animal();
  const CategoryLayout layout = category_layout(Category::quadruped);
  s.joints[layout.joint("front_left_lower")].pos.x() = -0.15;
  s.joints[layout.joint("front_right_lower")].pos.x() = 0.15;
  Skeleton t = s;
  EXPECT_EQ(name_sides_anatomically(t), 0);
  expect_same(t, s);
}

// Mirror images (a reflection, not a rotation) are a character whose left limbs lie on the other
// side: they swap.
TEST(AnatomicalSides, AReflectedSkeletonSwapsItsLimbs) {
  Skeleton t = standing_body();
  for (Joint& j : t.joints) j.pos.x() = -j.pos.x();
  EXPECT_EQ(name_sides_anatomically(t), 2);
  EXPECT_GT(t.joints[category_layout(Category::body).joint("left_hip")].pos.x(), 0);
}

/// A chibi-like body: nearly straight legs, knees a hair ahead of the hip-ankle line, and the foot
/// joints under the ankles, a little behind them: the two joint cues disagree and together point
/// backwards (-z).
Skeleton body_with_misleading_feet() {
  Skeleton s = standing_body();
  for (const std::string side : {"left_", "right_"}) {
    const CategoryLayout layout = category_layout(Category::body);
    Joint& knee = s.joints[layout.joint(side + "knee")];
    Joint& ankle = s.joints[layout.joint(side + "ankle")];
    knee.pos.z() = 0.005;
    s.joints[layout.joint(side + "foot")].pos = ankle.pos + Vec3(0, -0.06, -0.01);
  }
  return s;
}

/// Its surface: per leg a block for the foot reaching from behind the ankle to the toes (+z) and a
/// column for the shin above the ankle, the shin's a little behind the joints (points on a grid,
/// metres).
std::vector<Vec3> feet_and_shins_surface() {
  std::vector<Vec3> points;
  for (const double x : {-0.1, 0.1}) {
    for (int i = -2; i <= 2; ++i)  // foot: x +-0.04, y 0..0.06, z -0.04..0.16
      for (int j = 0; j <= 3; ++j)
        for (int k = -2; k <= 8; ++k) points.emplace_back(x + 0.02 * i, 0.02 * j, 0.02 * k);
    for (int i = -1; i <= 1; ++i)  // shin: x +-0.03, y 0.1..0.24, z -0.05..0.01
      for (int j = 0; j <= 7; ++j)
        for (int k = 0; k <= 3; ++k) points.emplace_back(x + 0.03 * i, 0.1 + 0.02 * j, -0.05 + 0.02 * k);
  }
  return points;
}

// The joint cues disagree and alone would put the left at -x (the failure on chibi characters);
// the feet's surface ahead of the shins' puts it back at +x, in any proper frame, and renames a mirror-named skeleton.
TEST(AnatomicalSides, TheFeetsSurfaceOutweighsFootJointsUnderTheAnkles) {
  const Skeleton s = body_with_misleading_feet();
  const std::vector<Vec3> surface = feet_and_shins_surface();
  const auto joints_only = anatomical_left(s);
  ASSERT_TRUE(joints_only.has_value());
  EXPECT_LT(joints_only->x(), -0.9);
  Random rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    const Similarity move = random_similarity(rng);
    Skeleton moved = s;
    for (Joint& j : moved.joints) j.pos = move(j.pos);
    std::vector<Vec3> moved_surface = surface;
    for (Vec3& p : moved_surface) p = move(p);
    const auto left = anatomical_left(moved, moved_surface);
    ASSERT_TRUE(left.has_value());
    EXPECT_GT(left->dot(move.rotation * Vec3(1, 0, 0)), 0.99);
    Skeleton t = moved;
    EXPECT_EQ(name_sides_anatomically(t, moved_surface), 0);
    expect_same(t, moved);
    t = mirror_named(moved);
    EXPECT_EQ(name_sides_anatomically(t, moved_surface), 2);
    expect_same(t, moved);
  }
}

// Where the feet and the knees agree the surface is not asked: toes drawn backwards change nothing.
TEST(AnatomicalSides, AgreeingJointCuesOutweighTheSurface) {
  std::vector<Vec3> backwards = feet_and_shins_surface();
  for (Vec3& p : backwards) p.z() = -p.z();
  const auto left = anatomical_left(standing_body(), backwards);
  ASSERT_TRUE(left.has_value());
  EXPECT_LT((*left - Vec3(1, 0, 0)).norm(), 1e-9);
}

/// A left hand held up, palm towards +z, fingers up (+y) and bent a little towards the palm, the
/// thumb on the -x side standing out to the palm.
Skeleton left_hand() {
  std::map<std::string, Vec3> at = {{"wrist", {0, 0, 0}}};
  const std::pair<std::string, double> fingers[] = {{"index", -0.02}, {"middle", 0}, {"ring", 0.02}, {"pinky", 0.04}};
  for (const auto& [finger, x] : fingers) {
    at[finger + std::string("0")] = {x / 2, 0.04, 0};  // the metacarpal base
    for (int k = 1; k <= 4; ++k) at[finger + std::to_string(k)] = {x, 0.09 + 0.02 * k, 0.008 * (k - 1)};
  }
  for (int k = 1; k <= 4; ++k) at["thumb" + std::to_string(k)] = {-0.03 - 0.015 * k, 0.02 + 0.015 * k, 0.01 * k};
  return layout_skeleton(Category::hand, at);
}

TEST(AnatomicalSides, WhichHandInAnyFrame) {
  Random rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const Mat3 r = test::random_rotation(rng);
    Skeleton left = left_hand(), right = left_hand();
    for (Joint& j : left.joints) j.pos = 3 * (r * j.pos) + Vec3(1, 2, 3);
    for (Joint& j : right.joints) j.pos = 3 * (r * Vec3(-j.pos.x(), j.pos.y(), j.pos.z())) + Vec3(1, 2, 3);
    EXPECT_EQ(hand_handedness(left), Handedness::left);
    EXPECT_EQ(hand_handedness(right), Handedness::right);
  }
  EXPECT_STREQ(handedness_name(Handedness::left), "left");
  EXPECT_STREQ(handedness_name(Handedness::right), "right");
  Skeleton flat = left_hand();  // thumb and fingers in the palm's plane: no answer
  for (Joint& j : flat.joints) j.pos.z() = 0;
  EXPECT_FALSE(hand_handedness(flat).has_value());
  Skeleton body = standing_body();
  EXPECT_FALSE(hand_handedness(body).has_value());
}

TEST(AnatomicalSides, NoAnswerLeavesTheSkeletonAlone) {
  // a hand has no left/right pairs; a body without its feet has no forward; a straight-up
  // body with straight legs and flat feet pointing nowhere is degenerate
  Skeleton hand;
  hand.category = "hand";
  hand.joints = {{"wrist", -1, Vec3(0, 0, 0), true, 1}};
  EXPECT_FALSE(anatomical_left(hand).has_value());
  Skeleton footless = standing_body();
  for (Joint& j : footless.joints)
    if (j.name == "left_foot") j.name = "joint_10";
  EXPECT_FALSE(anatomical_left(footless).has_value());
  const Skeleton before = mirror_named(footless);
  Skeleton t = before;
  EXPECT_EQ(name_sides_anatomically(t), 0);
  expect_same(t, before);
  Skeleton flat = standing_body();
  for (Joint& j : flat.joints) j.pos.z() = 0;
  EXPECT_FALSE(anatomical_left(flat).has_value());
}

}  // namespace
}  // namespace supple
