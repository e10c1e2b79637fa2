#include "synth/human_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numeric>

#include <Eigen/Geometry>

#include "../test_geometry.h"
#include "drawn_apart.h"
#include "geometry/mirror_plane.h"
#include "geometry/triangle_distance.h"
#include "skeleton/metacarpal_row.h"
#include "synth/shape_source.h"

namespace supple {
namespace {

const std::filesystem::path kMakeHuman = std::filesystem::path(SUPPLE_SOURCE_DIR) / ".." / "shared" / "makehuman";

const MakeHumanModel& model() {
  static const MakeHumanModel m = MakeHumanModel::load(kMakeHuman);
  return m;
}

/// The SMPL body's limbs as (top, middle, end) joints: the legs (hip, knee, ankle) and the arms
/// (shoulder, elbow, wrist), left then right.
constexpr std::array<std::array<int, 3>, 4> kLimbs = {{{1, 4, 7}, {2, 5, 8}, {16, 18, 20}, {17, 19, 21}}};

/// A limb's length along its two bones.
double limb_length(const GeneratedShape& s, const std::array<int, 3>& limb) {
  const auto& j = s.skeleton.joints;
  return (j[limb[1]].pos - j[limb[0]].pos).norm() + (j[limb[2]].pos - j[limb[1]].pos).norm();
}

#define REQUIRE_MAKEHUMAN() \
  if (!std::filesystem::exists(kMakeHuman / "base.obj")) GTEST_SKIP() << "../shared/makehuman not present"

TEST(MakeHumanModel, RestShapeAndRig) {
  REQUIRE_MAKEHUMAN();
  const auto v = model().shape({});
  EXPECT_EQ(model().bones().size(), 163u);
  double ymin = 1e9, ymax = -1e9;
  for (const Triangle& t : model().body_faces())
    for (int k : t) ymin = std::min(ymin, v[k].y()), ymax = std::max(ymax, v[k].y());
  EXPECT_NEAR(ymax - ymin, 16.5, 1.5);  // decimetres
  // identity rotations leave the mesh as it is
  const auto j = model().joint_positions(v);
  const auto tr = model().bone_transforms(j, std::vector<Mat3>(model().bones().size(), Mat3::Identity()));
  const auto s = model().skin(v, tr);
  for (std::size_t k = 0; k < v.size(); k += 97) EXPECT_NEAR((s[k] - v[k]).norm(), 0, 1e-9);
}

TEST(MakeHumanModel, AnatomicalRotationDirections) {
  REQUIRE_MAKEHUMAN();
  const auto v = model().shape({});
  const auto j = model().joint_positions(v);
  auto moved = [&](const std::string& bone, const Mat3& R, const std::string& probe) {
    std::vector<Mat3> rot(model().bones().size(), Mat3::Identity());
    rot[model().bone(bone)] = R;
    const auto tr = model().bone_transforms(j, rot);
    const int p = model().bone(probe);
    return Vec3(tr[p](j[model().bones()[p].head]) - j[model().bones()[p].head]);
  };
  const Mat3 flex_neg = Eigen::AngleAxisd(-0.8, Vec3::UnitX()).toRotationMatrix();
  const Mat3 flex_pos = Eigen::AngleAxisd(0.8, Vec3::UnitX()).toRotationMatrix();
  EXPECT_GT(moved("upperleg01.L", flex_neg, "lowerleg01.L").z(), 0.5);  // hip flexion: knee forward
  EXPECT_LT(moved("lowerleg01.L", flex_pos, "foot.L").z(), -0.5);      // knee flexion: ankle back
  EXPECT_GT(moved("lowerarm01.L", flex_neg, "wrist.L").z(), 0.15);     // elbow flexion: hand forward
}

TEST(HumanGenerator, BodiesHaveSmplJointsInsideAndAreDeterministic) {
  REQUIRE_MAKEHUMAN();
  const HumanGenerator gen(model());
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const GeneratedShape s = gen.body(seed);
    ASSERT_EQ(s.skeleton.joints.size(), 24u);
    EXPECT_GT(s.mesh.num_vertices(), 10000u);
    int inside = 0;
    for (const Joint& jt : s.skeleton.joints) inside += test::inside_by_ray_parity(s.mesh, jt.pos);
    EXPECT_GE(inside, 22) << "seed " << seed;  // the mesh is open at eyes and mouth
  }
  const GeneratedShape a = gen.body(3), b = gen.body(3);
  EXPECT_EQ(a.mesh.vertices, b.mesh.vertices);
  EXPECT_NE(a.mesh.vertices, gen.body(4).mesh.vertices);
}

/// Metres: a hand's inner joints lie within a wrist's radius of its (open) surface, its
/// fingertips (the layout's leaves) within a fingertip's.
double hand_joint_depth_bound(int joint) {
  const std::vector<int>& parents = category_layout(Category::hand).parents;
  const bool leaf = std::find(parents.begin(), parents.end(), joint) == parents.end();
  return leaf ? 0.006 : 0.02;
}

TEST(HumanGenerator, HandsHave25JointsNearTheSurface) {
  REQUIRE_MAKEHUMAN();
  const HumanGenerator gen(model());
  const CategoryLayout layout = category_layout(Category::hand);
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const GeneratedShape s = gen.hand(seed);
    ASSERT_EQ(s.skeleton.joints.size(), 25u);
    EXPECT_GT(s.mesh.num_vertices(), 1000u);
    for (std::size_t j = 0; j < s.skeleton.joints.size(); ++j) {
      const Joint& jt = s.skeleton.joints[j];
      EXPECT_EQ(jt.name, layout.joint_names[j]);
      EXPECT_EQ(jt.parent, layout.parents[j]);
      EXPECT_LT(test::distance_to_mesh(s.mesh, jt.pos), hand_joint_depth_bound(int(j))) << jt.name << " seed " << seed;
    }
  }
}

// Each fingertip label is the centre of its fingertip (kFingertipInset): on the distal bone's
// axis, about one finger radius (the distal joint's distance to the skin) from the skin, where
// MakeHuman's bone ends lie on it (under 0.3 mm).
TEST(HumanGenerator, HandFingertipsLieOneFingerRadiusInsideTheSkin) {
  REQUIRE_MAKEHUMAN();
  const HumanGenerator gen(model());
  const CategoryLayout layout = category_layout(Category::hand);
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const GeneratedShape s = gen.hand(seed);
    for (const char* finger : {"thumb", "index", "middle", "ring", "pinky"}) {
      const Vec3 tip = s.skeleton.joints[layout.joint(finger + std::string("4"))].pos;
      const Vec3 distal = s.skeleton.joints[layout.joint(finger + std::string("3"))].pos;
      const double radius = test::distance_to_mesh(s.mesh, distal), depth = test::distance_to_mesh(s.mesh, tip);
      EXPECT_GT(depth, 0.5 * radius) << finger << " seed " << seed;
      EXPECT_LT(depth, 1.2 * radius) << finger << " seed " << seed;
      EXPECT_GT(depth, 0.002) << finger << " seed " << seed;  // metres
      EXPECT_GT((tip - distal).norm(), 0.004) << finger << " seed " << seed;
    }
  }
}

// Each finger's metacarpal base lies in the palm, between the wrist and the finger's knuckle:
// nearer the wrist than the knuckle is, and its metacarpal 4-8 cm long (MakeHuman's adult
// hands; anatomy gives 5-7 cm for the index to little fingers).
TEST(HumanGenerator, HandMetacarpalBasesLieBetweenTheWristAndTheKnuckles) {
  REQUIRE_MAKEHUMAN();
  const HumanGenerator gen(model());
  const CategoryLayout layout = category_layout(Category::hand);
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const std::vector<Joint> j = gen.hand(seed).skeleton.joints;
    const Vec3 wrist = j[layout.joint("wrist")].pos;
    for (const char* finger : {"index", "middle", "ring", "pinky"}) {
      const Vec3 base = j[layout.joint(finger + std::string("0"))].pos, knuckle = j[layout.joint(finger + std::string("1"))].pos;
      EXPECT_LT((base - wrist).norm(), (knuckle - wrist).norm()) << finger << " seed " << seed;
      EXPECT_GT((knuckle - base).norm(), 0.04) << finger << " seed " << seed;
      EXPECT_LT((knuckle - base).norm(), 0.08) << finger << " seed " << seed;
    }
  }
  // in the rest pose, with no bone-length jitter, the bases' row is the knuckles' scaled
  HumanGeneratorOptions rest;
  rest.pose_strength = 0;
  rest.bone_jitter = 0;
  const std::vector<Joint> j = HumanGenerator(model(), rest).hand(3).skeleton.joints;
  const auto at = [&](const std::string& name) { return j[layout.joint(name)].pos; };
  for (const auto& [a, b] : {std::pair<std::string, std::string>{"index", "middle"}, {"middle", "ring"}, {"ring", "pinky"}, {"index", "pinky"}}) {
    const Vec3 bases = at(a + "0") - at(b + "0");
    const Vec3 knuckles = at(a + "1") - at(b + "1");
    EXPECT_LT((bases - kMetacarpalBaseSpread * knuckles).norm(), 1e-9) << a << " " << b;
  }
}

// The inference's metacarpal-row prior (skeleton/metacarpal_row.h) describes these labels:
// laying the row from a posed hand's true wrist and knuckles moves its true bases by under 6 % of
// the wrist-knuckle distance (2 % on average).
TEST(HumanGenerator, HandMetacarpalBasesFollowTheRowPrior) {
  REQUIRE_MAKEHUMAN();
  const HumanGenerator gen(model());
  const CategoryLayout layout = category_layout(Category::hand);
  double sum = 0;
  int count = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Skeleton truth = gen.hand(seed).skeleton;
    Skeleton laid = truth;
    ASSERT_TRUE(lay_metacarpal_row(laid)) << "seed " << seed;
    const Vec3 wrist = truth.joints[layout.joint("wrist")].pos;
    for (const char* finger : {"index", "middle", "ring", "pinky"}) {
      const int b = layout.joint(finger + std::string("0")), k = layout.joint(finger + std::string("1"));
      const double moved = (laid.joints[b].pos - truth.joints[b].pos).norm() / (truth.joints[k].pos - wrist).norm();
      EXPECT_LT(moved, 0.06) << finger << " seed " << seed;
      sum += moved;
      ++count;
    }
  }
  EXPECT_LT(sum / count, 0.02);
}

// The knuckles sit where anatomy puts them: in the rest pose, with no bone-length jitter, each
// of the index to little fingers' proximal phalanges is kProximalToMiddlePhalanx times as long
// as its middle one (MakeHuman's own rig gives 1.1-1.5).
TEST(HumanGenerator, HandKnucklesHaveAnatomicalProportions) {
  REQUIRE_MAKEHUMAN();
  HumanGeneratorOptions rest;
  rest.pose_strength = 0;
  rest.bone_jitter = 0;
  const std::vector<Joint> j = HumanGenerator(model(), rest).hand(3).skeleton.joints;
  for (int k = 6; k <= 21; k += 5)  // index1, middle1, ring1, pinky1
    EXPECT_NEAR((j[k].pos - j[k + 1].pos).norm() / (j[k + 1].pos - j[k + 2].pos).norm(), kProximalToMiddlePhalanx, 1e-9)
        << j[k].name;
}

// Rigged hand assets and scans usually come in a flat bind pose, so the pose mix keeps a share of
// open hands whose fingers fan out from the middle one: their fingertips are further apart than
// their knuckles (ratio about 1.7; 1.3 if the fan turned the fingers toward each other).
TEST(HumanGenerator, HandPoseMixHasOpenFannedHands) {
  REQUIRE_MAKEHUMAN();
  const HumanGenerator gen(model());
  const CategoryLayout layout = category_layout(Category::hand);
  const auto straightness = [](const std::vector<Joint>& j, int k) {  // k: a finger's knuckle
    double len = 0;
    for (int i = 0; i < 3; ++i) len += (j[k + i + 1].pos - j[k + i].pos).norm();
    return (j[k + 3].pos - j[k].pos).norm() / len;
  };
  std::vector<double> gap;
  const int n = 120;
  for (std::uint64_t seed = 1; seed <= std::uint64_t(n); ++seed) {
    const std::vector<Joint> j = gen.hand(seed).skeleton.joints;
    const int index = layout.joint("index1"), pinky = layout.joint("pinky1");
    if (straightness(j, index) > 0.97 && straightness(j, pinky) > 0.97)  // index and little finger straight
      gap.push_back((j[index + 3].pos - j[pinky + 3].pos).norm() / (j[index].pos - j[pinky].pos).norm());
  }
  EXPECT_GE(gap.size(), std::size_t(n / 4));
  ASSERT_FALSE(gap.empty());
  std::nth_element(gap.begin(), gap.begin() + gap.size() / 2, gap.end());
  EXPECT_GT(gap[gap.size() / 2], 1.5);
}

// Stylised bodies: the head grows by a factor in [1.1, max_head_scale] about the level of its
// lowest point; with full-length limbs the skeleton and everything below the neck stay as they are.
TEST(HumanGenerator, StylisedBodiesHaveLargerHeadsAndTheSameSkeleton) {
  REQUIRE_MAKEHUMAN();
  HumanGeneratorOptions plain, stylised;
  plain.stylised_share = 0;
  stylised.stylised_share = 1;
  stylised.min_limb_scale = 1;
  const HumanGenerator a(model(), plain), b(model(), stylised);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const GeneratedShape s0 = a.body(seed), s1 = b.body(seed);
    ASSERT_EQ(s0.mesh.num_vertices(), s1.mesh.num_vertices());
    for (std::size_t j = 0; j < s0.skeleton.joints.size(); ++j) EXPECT_EQ(s0.skeleton.joints[j].pos, s1.skeleton.joints[j].pos);
    // head height: from its lowest moved vertex to its top, along neck -> head
    const Vec3 head = s0.skeleton.joints[15].pos, up = (head - s0.skeleton.joints[12].pos).normalized();
    double top0 = -1e9, top1 = -1e9, low0 = 1e9, low1 = 1e9;
    std::size_t unchanged = 0;
    for (std::size_t v = 0; v < s0.mesh.num_vertices(); ++v) {
      const Vec3 &p0 = s0.mesh.vertices[v], &p1 = s1.mesh.vertices[v];
      unchanged += p0 == p1;
      top0 = std::max(top0, (p0 - head).dot(up)), top1 = std::max(top1, (p1 - head).dot(up));
      if ((p1 - p0).norm() > 0.05 * (p1 - head).norm()) low0 = std::min(low0, (p0 - head).dot(up)), low1 = std::min(low1, (p1 - head).dot(up));
    }
    const double growth = (top1 - low1) / (top0 - low0);
    EXPECT_GT(growth, 1.1 - 0.02) << seed;
    EXPECT_LT(growth, stylised.max_head_scale + 0.02) << seed;
    EXPECT_GT(low1, low0 - 0.2 * (top0 - low0)) << seed;              // the chin does not sink into the chest
    EXPECT_GT(unchanged, s0.mesh.num_vertices() / 2) << seed;  // the face is a third of the mesh
  }
}

// Stylised bodies' legs (hip -> ankle) and arms (shoulder -> wrist) are shortened by factors in
// [min_limb_scale, 1], each limb pair on its own.
TEST(HumanGenerator, StylisedBodiesHaveShorterLimbs) {
  REQUIRE_MAKEHUMAN();
  HumanGeneratorOptions plain, stylised;
  plain.stylised_share = 0;
  stylised.stylised_share = 1;
  const HumanGenerator a(model(), plain), b(model(), stylised);
  double shortest = 1;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const GeneratedShape s0 = a.body(seed), s1 = b.body(seed);
    for (const auto& [from, to] : std::vector<std::pair<int, int>>{{1, 7}, {2, 8}, {16, 20}, {17, 21}}) {
      const auto length = [&](const GeneratedShape& s) {
        return (s.skeleton.joints[to].pos - s.skeleton.joints[from].pos).norm();
      };
      const double r = length(s1) / length(s0);
      EXPECT_GT(r, stylised.min_limb_scale - 0.02) << seed << " " << from;
      EXPECT_LT(r, 1.0 + 1e-9) << seed << " " << from;
      shortest = std::min(shortest, r);
    }
  }
  EXPECT_LT(shortest, 0.85);
}

// Chibi bodies come from their own random stream: with chibi_share 0.5 the other bodies are
// exactly the plain generator's; the chibi ones have clearly shorter arms and legs (0.4-0.7
// of the first bone's length, carried down the limb) and a head at least twice as tall.
TEST(HumanGenerator, ChibiBodiesAreDrawnApartWithBigHeadsAndShortLimbs) {
  REQUIRE_MAKEHUMAN();
  HumanGeneratorOptions plain, chibi;
  plain.stylised_share = chibi.stylised_share = 0;
  chibi.chibi_share = 0.5;
  const HumanGenerator a(model(), plain), b(model(), chibi);
  const auto plain_body = [&](std::uint64_t seed) { return a.body(seed); };
  const auto chibi_body = [&](std::uint64_t seed) { return b.body(seed); };
  test::expect_drawn_apart(10, plain_body, chibi_body, [](const GeneratedShape& s0, const GeneratedShape& s1, std::uint64_t seed) {
    ASSERT_EQ(s0.mesh.num_vertices(), s1.mesh.num_vertices());
    // limb lengths along the bones (the poses differ: chibi bodies stand in the bind pose)
    for (const auto& limb : kLimbs) {
      const double r = limb_length(s1, limb) / limb_length(s0, limb);
      EXPECT_GT(r, 0.4 - 0.02) << seed << " " << limb[0];
      EXPECT_LT(r, 0.9) << seed << " " << limb[0];
    }
    const auto head_top = [](const GeneratedShape& s) {
      const Vec3 head = s.skeleton.joints[15].pos, up = (head - s.skeleton.joints[12].pos).normalized();
      double top = -1e9;
      for (const Vec3& v : s.mesh.vertices) top = std::max(top, (v - head).dot(up));
      return top;
    };
    EXPECT_GT(head_top(s1), 2 * head_top(s0)) << seed;
  });
}

// Blocky chibi bodies come from their own random stream: with blocky_share 0.5 the other chibi
// bodies are exactly the plain chibi generator's; a blocky one has its neck (neck joint to head
// joint) 0.1-0.5 times as long and a head that fills its bounding box: the head's vertices
// above the head joint reach farther into the box's corners (in half-extents) than the round
// head does.
TEST(HumanGenerator, BlockyChibiBodiesAreDrawnApartWithBoxHeadsOnShortNecks) {
  REQUIRE_MAKEHUMAN();
  HumanGeneratorOptions chibi, blocky;
  chibi.chibi_share = blocky.chibi_share = 1;
  blocky.blocky_share = 0.5;
  const HumanGenerator a(model(), chibi), b(model(), blocky);
  // the shapes of a run's seeds (nearby raw seeds start mt19937_64 streams alike)
  const auto plain = [&](std::uint64_t i) { return a.body(ShapeSource::shape_seed(1, i)); };
  const auto drawn = [&](std::uint64_t i) { return b.body(ShapeSource::shape_seed(1, i)); };
  test::expect_drawn_apart(8, plain, drawn, [](const GeneratedShape& s0, const GeneratedShape& s1, std::uint64_t seed) {
    const auto neck = [](const GeneratedShape& s) { return (s.skeleton.joints[15].pos - s.skeleton.joints[12].pos).norm(); };
    EXPECT_GT(neck(s1), (kBlockyNeckMin - 0.01) * neck(s0)) << seed;
    EXPECT_LT(neck(s1), (kBlockyNeckMax + 0.01) * neck(s0)) << seed;
    // the farthest reach of the head into its box's corners (1 on the box's faces' middles,
    // sqrt 3 at its corners)
    const auto corner_reach = [](const GeneratedShape& s) {
      const Vec3 head = s.skeleton.joints[15].pos, up = (head - s.skeleton.joints[12].pos).normalized();
      std::vector<Vec3> top;
      for (const Vec3& v : s.mesh.vertices)
        if ((v - head).dot(up) > 0) top.push_back(v);
      Vec3 lo = Vec3::Constant(1e300), hi = -lo;
      for (const Vec3& v : top) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
      double reach = 0;
      for (const Vec3& v : top) reach = std::max(reach, ((v - 0.5 * (lo + hi)).cwiseQuotient(0.5 * (hi - lo))).norm());
      return reach;
    };
    EXPECT_GT(corner_reach(s1), corner_reach(s0) + 0.08) << seed;
  });
}

// Long-limbed chibi bodies come from their own random stream: with long_limbed_share 0.5 the
// other chibi bodies are exactly the plain chibi generator's; a long-limbed one keeps the chibi
// head but has arms and legs kLongLimbMin-1 times as long as the plain generator's body of its
// seed (along the bones), so longer than the short chibi limbs, and thinner ones: the chibi's
// limbs are 1.2-1.8 times as thick, these kLongLimbThickMin-Max (the two stand in the same
// pose; thickness: the mean distance from the bone of the vertices about the middle of the
// thigh or upper arm; 1/1.5 on average).
TEST(HumanGenerator, LongLimbedChibiBodiesAreDrawnApartWithLimbsOfNearOrdinaryLength) {
  REQUIRE_MAKEHUMAN();
  HumanGeneratorOptions plain, chibi, long_limbed;
  plain.stylised_share = chibi.stylised_share = long_limbed.stylised_share = 0;
  chibi.chibi_share = long_limbed.chibi_share = 1;
  long_limbed.long_limbed_share = 0.5;
  const HumanGenerator p(model(), plain), a(model(), chibi), b(model(), long_limbed);
  const auto chibi_body = [&](std::uint64_t i) { return a.body(ShapeSource::shape_seed(1, i)); };
  const auto long_body = [&](std::uint64_t i) { return b.body(ShapeSource::shape_seed(1, i)); };
  std::vector<double> thinner;  // thickness over the chibi's, each limb
  test::expect_drawn_apart(8, chibi_body, long_body, [&](const GeneratedShape& s0, const GeneratedShape& s1, std::uint64_t i) {
    const GeneratedShape ordinary = p.body(ShapeSource::shape_seed(1, i));
    for (const auto& limb : kLimbs) {
      const int top = limb[0], mid = limb[1];
      const double r = limb_length(s1, limb) / limb_length(ordinary, limb);
      EXPECT_GT(r, kLongLimbMin - 0.02) << i << " " << top;
      EXPECT_LT(r, 1.02) << i << " " << top;
      EXPECT_GT(limb_length(s1, limb), 0.99 * limb_length(s0, limb)) << i << " " << top;
      // thickness: the vertices whose nearest bone is this one, about its middle
      const auto thickness = [top, mid](const GeneratedShape& s) {
        const auto& j = s.skeleton.joints;
        const Vec3 a0 = j[top].pos, bone = j[mid].pos - a0;
        double sum = 0;
        int n = 0;
        for (const Vec3& v : s.mesh.vertices) {
          double best = 1e300;
          std::size_t nearest = 0;
          for (std::size_t k = 0; k < j.size(); ++k) {
            if (j[k].parent < 0) continue;
            const double d = (v - closest_point_on_segment(v, j[j[k].parent].pos, j[k].pos)).norm();
            if (d < best) best = d, nearest = k;
          }
          const double t = (v - a0).dot(bone) / bone.squaredNorm();
          if (nearest == std::size_t(mid) && t > 0.3 && t < 0.7) sum += best, ++n;
        }
        return n > 0 ? sum / n : 0.0;
      };
      ASSERT_EQ(s1.skeleton.joints[mid].parent, top);
      const double ratio = thickness(s1) / thickness(s0);
      thinner.push_back(ratio);
      EXPECT_LT(ratio, 1.02) << i << " " << top;
      EXPECT_GT(ratio, 0.4) << i << " " << top;
    }
  });
  // on average about 1 / 1.5
  ASSERT_FALSE(thinner.empty());
  EXPECT_LT(std::accumulate(thinner.begin(), thinner.end(), 0.0) / double(thinner.size()), 0.85);
}

// Hair comes from its own random stream: with hair_share 0.5 the other bodies are exactly the
// plain generator's; a haired body keeps its skeleton and gains closed shells (642 vertices each)
// around its head, above the crown.
TEST(HumanGenerator, HairIsDrawnApartAroundTheHead) {
  REQUIRE_MAKEHUMAN();
  HumanGeneratorOptions haired;
  haired.hair_share = 0.5;
  const HumanGenerator a(model()), b(model(), haired);
  const auto plain = [&](std::uint64_t seed) { return a.body(seed); };
  const auto drawn = [&](std::uint64_t seed) { return b.body(seed); };
  test::expect_drawn_apart(8, plain, drawn, [](const GeneratedShape& s0, const GeneratedShape& s1, std::uint64_t seed) {
    ASSERT_EQ(s0.skeleton.joints.size(), s1.skeleton.joints.size());
    for (std::size_t j = 0; j < s0.skeleton.joints.size(); ++j) EXPECT_EQ(s0.skeleton.joints[j].pos, s1.skeleton.joints[j].pos);
    const std::size_t extra = s1.mesh.num_vertices() - s0.mesh.num_vertices();
    EXPECT_GT(extra, 0u);
    EXPECT_EQ(extra % 642, 0u) << seed;
    // the crown: the highest point along the neck-to-head line within 12 cm of it (a raised
    // hand may reach higher, farther out)
    const auto crown = [](const GeneratedShape& s) {
      const Vec3 head = s.skeleton.joints[15].pos, up = (head - s.skeleton.joints[12].pos).normalized();
      double top = -1e9;
      for (const Vec3& v : s.mesh.vertices) {
        const Vec3 d = v - head;
        if ((d - d.dot(up) * up).norm() < 0.12) top = std::max(top, d.dot(up));
      }
      return top;
    };
    EXPECT_GT(crown(s1), crown(s0) + 0.005) << seed;  // metres
  });
}

// Splayed hands come from their own random stream: with splayed_share 0.5 the other hands are
// exactly the plain generator's; a splayed hand opens its index and little fingers at least 12
// degrees wider than the same hand in the rest pose (8-15 degrees per finger from the middle).
TEST(HumanGenerator, SplayedHandsAreDrawnApartAndSpreadWide) {
  REQUIRE_MAKEHUMAN();
  HumanGeneratorOptions splay, rest_pose;
  splay.splayed_share = 0.5;
  rest_pose.pose_strength = 0;
  rest_pose.splayed_share = 0.5;
  const HumanGenerator plain(model()), splayed(model(), splay), rest(model(), rest_pose);
  // angle between the proximal phalanges of the index and the little finger
  const int index = category_layout(Category::hand).joint("index1"), pinky = category_layout(Category::hand).joint("pinky1");
  const auto spread = [&](const GeneratedShape& s) {
    const auto& j = s.skeleton.joints;
    const Vec3 a = (j[index + 1].pos - j[index].pos).normalized(), b = (j[pinky + 1].pos - j[pinky].pos).normalized();
    return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180 / M_PI;
  };
  const auto open = [&](std::uint64_t seed) { return plain.hand(seed); };
  const auto drawn = [&](std::uint64_t seed) { return splayed.hand(seed); };
  test::expect_drawn_apart(10, open, drawn, [&](const GeneratedShape&, const GeneratedShape& s1, std::uint64_t seed) {
    EXPECT_GT(spread(s1), spread(rest.hand(seed)) + 12) << seed;
  });
}

// Varied hands come from their own random stream: with varied_share 0.5 the other hands are
// exactly the plain generator's; a varied hand's middle finger (knuckle to tip) against its palm
// (wrist to knuckle) is the plain hand's times the hand's and the finger's factors, within
// [0.95 kVariedFingerMin, 1.05 kVariedFingerMax] (the finger's bones bend, the stretch runs along
// the proximal bone: a little less when curled), and its joints stay near the surface.
TEST(HumanGenerator, VariedHandsAreDrawnApartWithLongerOrShorterFingers) {
  REQUIRE_MAKEHUMAN();
  HumanGeneratorOptions varied_options;
  varied_options.varied_share = 0.5;
  const HumanGenerator plain(model()), varied(model(), varied_options);
  const int knuckle = category_layout(Category::hand).joint("middle1");
  const auto finger_to_palm = [&](const GeneratedShape& s) {
    const auto& j = s.skeleton.joints;
    double finger = 0;
    for (int k = knuckle; k < knuckle + 3; ++k) finger += (j[k + 1].pos - j[k].pos).norm();
    return finger / (j[knuckle].pos - j[0].pos).norm();
  };
  const auto plain_hand = [&](std::uint64_t seed) { return plain.hand(seed); };
  const auto varied_hand = [&](std::uint64_t seed) { return varied.hand(seed); };
  int longer = 0;
  test::expect_drawn_apart(10, plain_hand, varied_hand, [&](const GeneratedShape& a, const GeneratedShape& b, std::uint64_t seed) {
    const double ratio = finger_to_palm(b) / finger_to_palm(a);
    EXPECT_GT(ratio, 0.94 * kVariedFingerMin) << seed;
    EXPECT_LT(ratio, 1.06 * kVariedFingerMax) << seed;
    longer += ratio > 1.05;
    ASSERT_EQ(b.skeleton.joints.size(), 25u);
    for (std::size_t j = 0; j < b.skeleton.joints.size(); ++j)  // as HandsHave25JointsNearTheSurface
      EXPECT_LT(test::distance_to_mesh(b.mesh, b.skeleton.joints[j].pos), hand_joint_depth_bound(int(j))) << j << " seed " << seed;
  });
  EXPECT_GE(longer, 1);
}

// Most hand scans and assets include some forearm: 60 % of the generated hands keep it up to
// 2-9 cm from the wrist (more than 2 cm of it away from the middle finger's knuckle in most).
TEST(HumanGenerator, SomeHandsKeepPartOfTheForearm) {
  REQUIRE_MAKEHUMAN();
  const HumanGenerator gen(model());
  int with_forearm = 0;
  const int n = 40;
  for (std::uint64_t seed = 1; seed <= std::uint64_t(n); ++seed) {
    const GeneratedShape s = gen.hand(seed);
    const Vec3 wrist = s.skeleton.joints[0].pos;
    const Vec3 up = (s.skeleton.joints[category_layout(Category::hand).joint("middle1")].pos - wrist).normalized();
    double beyond = 0;
    for (const Vec3& v : s.mesh.vertices) beyond = std::max(beyond, -(v - wrist).dot(up));
    EXPECT_LT(beyond, 0.1) << seed;  // metres
    with_forearm += beyond > 0.02;
  }
  EXPECT_GT(with_forearm, n / 4);
  EXPECT_LT(with_forearm, n * 9 / 10);
}

// Symmetric bodies come from their own random stream: with symmetric_share 0.5 the other bodies
// are exactly the plain generator's; a symmetric body is its own mirror image through x = 0
// (its surface, found by fit_mirror_plane, and its skeleton, joint by joint), while the plain
// posed bodies are far from theirs.
TEST(HumanGenerator, SymmetricBodiesAreDrawnApartAsTheirOwnMirrorImage) {
  REQUIRE_MAKEHUMAN();
  HumanGeneratorOptions symmetric;
  symmetric.symmetric_share = 0.5;
  const HumanGenerator a(model()), b(model(), symmetric);
  const auto plain = [&](std::uint64_t seed) { return a.body(seed); };
  const auto drawn = [&](std::uint64_t seed) { return b.body(seed); };
  const CategoryLayout layout = category_layout(Category::body);
  const std::vector<int> mirror = mirror_joints(layout);
  test::expect_drawn_apart(12, plain, drawn, [&](const GeneratedShape& s0, const GeneratedShape& s1, std::uint64_t seed) {
    const MirrorFit fit = fit_mirror_plane(s1.mesh);
    EXPECT_LE(fit.outlier_share, 0.01) << seed;
    EXPECT_GT(std::abs(fit.plane.normal.x()), std::cos(M_PI / 180)) << seed;
    EXPECT_LT(std::abs(fit.plane.origin.x()), 1e-3) << seed;
    EXPECT_GT(fit_mirror_plane(s0.mesh).outlier_share, 0.05) << seed;
    const auto& j = s1.skeleton.joints;
    for (int k = 0; k < layout.num_joints(); ++k) {
      const Vec3 image(-j[k].pos.x(), j[k].pos.y(), j[k].pos.z());
      EXPECT_NEAR((image - j[mirror[k]].pos).norm(), 0, 1e-9) << seed << " " << j[k].name;
    }
  });
}

// Arms-down bodies come from their own random stream: with arms_down_share 0.5 the other bodies
// are exactly the plain generator's; a drawn body's upper arms hang within 45 degrees of the
// trunk (pelvis to neck) and its forearms bend forward, never back, while the plain bodies hold
// their arms out from the trunk.
TEST(HumanGenerator, ArmsDownBodiesAreDrawnApartWithArmsAgainstTheTrunk) {
  REQUIRE_MAKEHUMAN();
  HumanGeneratorOptions hanging;
  hanging.arms_down_share = 0.5;
  const HumanGenerator a(model()), b(model(), hanging);
  const auto plain = [&](std::uint64_t seed) { return a.body(seed); };
  const auto drawn = [&](std::uint64_t seed) { return b.body(seed); };
  const CategoryLayout layout = category_layout(Category::body);
  const auto at = [&](const GeneratedShape& s, const char* name) { return s.skeleton.joints[layout.joint(name)].pos; };
  // the widest angle of an upper arm from the trunk's down direction, in degrees
  const auto widest = [&](const GeneratedShape& s) {
    const Vec3 down = (at(s, "pelvis") - at(s, "neck")).normalized();
    double w = 0;
    for (const std::string side : {"left", "right"}) {
      const Vec3 arm = (at(s, (side + "_elbow").c_str()) - at(s, (side + "_shoulder").c_str())).normalized();
      w = std::max(w, std::acos(std::clamp(arm.dot(down), -1.0, 1.0)) * 180 / M_PI);
    }
    return w;
  };
  int plain_out = 0, checked = 0;
  test::expect_drawn_apart(12, plain, drawn, [&](const GeneratedShape& s0, const GeneratedShape& s1, std::uint64_t seed) {
    ++checked;
    plain_out += widest(s0) > 45;
    EXPECT_LT(widest(s1), 45) << seed;
    const Vec3 up = (at(s1, "neck") - at(s1, "pelvis")).normalized();
    const Vec3 forward = (at(s1, "left_shoulder") - at(s1, "right_shoulder")).cross(up).normalized();
    for (const std::string side : {"left", "right"}) {
      const Vec3 fore = (at(s1, (side + "_wrist").c_str()) - at(s1, (side + "_elbow").c_str())).normalized();
      EXPECT_GT(fore.dot(forward), -0.3) << seed << " " << side;
    }
  });
  EXPECT_GE(plain_out, checked / 2);
}

}  // namespace
}  // namespace supple
